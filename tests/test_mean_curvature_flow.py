"""mean_curvature_flow / MeanCurvatureFlow: sphere law, area decrease, cMCF rounding, degeneracy, reuse, errors."""

import numpy as np
import pytest

import curvlib
from ._discrete_meshes import bumpy_sphere, flat_patch, rng  # noqa: F401 (fixture)


def _radius(Xs):
    return np.linalg.norm(Xs, axis=-1).mean(axis=-1)


def _spread(X):
    """Relative spread of the distances to the centroid (0 for a round sphere)."""
    d = np.linalg.norm(X - X.mean(axis=0), axis=1)
    return d.std() / d.mean()


@pytest.mark.parametrize("scheme, dt, tol", [
    # measured on icosphere(3) up to t = 0.2 (R = 0.447): explicit 1.8e-3 (all schemes lag behind
    # the exact law, backward Euler by a further O(dt)), implicit and conformal 5.3e-3; the conformal flow equals the
    # implicit one on a sphere (cotangents are scale-invariant)
    ("explicit", 1e-3, 3e-3),
    ("implicit", 1e-3, 8e-3),
    ("conformal", 1e-3, 8e-3),
])
def test_sphere_radius_law(scheme, dt, tol):
    s = curvlib.shapes.icosphere(3)
    Xs = curvlib.mean_curvature_flow(s.V, s.F, dt=dt, steps=200, scheme=scheme, return_steps=True)
    t = dt * np.arange(201)
    assert np.abs(_radius(Xs) - np.sqrt(1 - 4 * t)).max() < tol
    # it stays round (measured spread < 3e-6)
    assert max(_spread(X) for X in Xs) < 1e-4


def test_velocity_is_minus_two_H_n():
    s = curvlib.shapes.icosphere(4)
    L, M = curvlib.cotan_laplacian(s.V, s.F), curvlib.mass_matrix(s.V, s.F, "mixed")
    v = (L @ s.V) / M.diagonal()[:, None]
    # unit sphere: -2 H n = -2 V; measured max deviation 4e-3 on icosphere(4) (1.5e-2 on level 3)
    assert np.abs(v + 2 * s.V).max() < 1e-2


def test_first_step_explicit_by_hand(rng):
    V, F = bumpy_sphere(rng)
    L, m = curvlib.cotan_laplacian(V, F), curvlib.mass_matrix(V, F).diagonal()
    X = curvlib.mean_curvature_flow(V, F, dt=1e-4, steps=1, scheme="explicit")
    np.testing.assert_allclose(X, V + 1e-4 * (L @ V) / m[:, None], rtol=0, atol=1e-15)


def test_implicit_area_decreases_every_step(rng):
    V, F = bumpy_sphere(rng)
    V = V * np.array([1.5, 1.0, 0.7])
    Xs = curvlib.mean_curvature_flow(V, F, dt=0.005, steps=30, return_steps=True)
    A = np.array([curvlib.face_areas(X, F).sum() for X in Xs])
    assert (np.diff(A) < 0).all()
    assert A[-1] < 0.6 * A[0]


def test_conformal_rounds_a_bumpy_ellipsoid(rng):
    V, F = bumpy_sphere(rng)
    V = V * np.array([1.5, 1.0, 0.7])
    Xs = curvlib.mean_curvature_flow(V, F, dt=0.1, steps=20, scheme="conformal", normalize="area",
                                     return_steps=True)
    spread = np.array([_spread(X) for X in Xs])
    # measured: 0.207 -> 0.053, decreasing at every step
    assert (np.diff(spread) < 0).all() and spread[-1] < 0.3 * spread[0]
    A0 = curvlib.face_areas(V, F).sum()
    np.testing.assert_allclose([curvlib.face_areas(X, F).sum() for X in Xs], A0, rtol=1e-12)
    np.testing.assert_allclose(Xs[-1].mean(axis=0), 0, atol=0.05)     # recentred (area-weighted centroid)


def test_volume_normalisation_keeps_volume(rng):
    V, F = bumpy_sphere(rng)
    from curvlib.mean_curvature_flow import _volume
    X = curvlib.mean_curvature_flow(V, F, dt=0.01, steps=10, normalize="volume")
    np.testing.assert_allclose(_volume(X, F), _volume(V, F), rtol=1e-12)


def test_degenerate_step_raises(rng):
    V, F = bumpy_sphere(rng)
    with pytest.raises(curvlib.MeshError, match=r"explicit, dt=1\) degenerated at step 1: .*faces") as info:
        curvlib.mean_curvature_flow(V, F, dt=1.0, steps=10, scheme="explicit")
    assert info.value.step == 1 and len(info.value.faces) > 0
    np.testing.assert_array_equal(info.value.X, V)        # the last good state


def test_error_names_the_step_of_the_solver(rng):
    V, F = bumpy_sphere(rng)
    flow = curvlib.MeanCurvatureFlow(V, F, dt=1e-4, scheme="explicit")
    X = flow.step(flow.step(V))
    flow.dt = 1.0                                           # then a step far too large
    with pytest.raises(curvlib.MeshError, match="degenerated at step 3") as info:
        flow.step(X)
    assert info.value.step == 3 and flow.steps_taken == 2


def test_collapse_past_extinction_raises():
    s = curvlib.shapes.icosphere(2)
    # the unit sphere vanishes at t = 1/4; the explicit flow overshoots through the centre
    with pytest.raises(curvlib.MeshError, match="degenerated at step"):
        curvlib.mean_curvature_flow(s.V, s.F, dt=0.01, steps=40, scheme="explicit")


def test_solver_reuse_equals_function(rng):
    V, F = bumpy_sphere(rng)
    for kw in (dict(scheme="implicit"), dict(scheme="conformal", normalize="area"),
               dict(scheme="implicit", fixed=True), dict(scheme="explicit", fixed=True)):
        flow = curvlib.MeanCurvatureFlow(V, F, dt=2e-3, **kw)
        X = V
        for _ in range(5):
            X = flow.step(X)
        assert flow.steps_taken == 5
        np.testing.assert_allclose(flow.run(V, 5), X, rtol=0, atol=0)
        np.testing.assert_allclose(curvlib.mean_curvature_flow(V, F, dt=2e-3, steps=5, **kw), X, atol=1e-14)


def test_fixed_operator_is_linear_smoothing(rng):
    import scipy.sparse.linalg as spla
    V, F = bumpy_sphere(rng)
    L, M = curvlib.cotan_laplacian(V, F), curvlib.mass_matrix(V, F)
    X = curvlib.mean_curvature_flow(V, F, dt=0.01, steps=1, fixed=True)
    np.testing.assert_allclose(X, spla.spsolve((M - 0.01 * L).tocsc(), M @ V), atol=1e-12)


def test_zero_steps_and_progress(rng, capsys):
    V, F = bumpy_sphere(rng)
    np.testing.assert_array_equal(curvlib.mean_curvature_flow(V, F, dt=0.01, steps=0), V)
    seen = []
    curvlib.mean_curvature_flow(V, F, dt=1e-3, steps=3, progress=lambda k, n, X: seen.append((k, n)))
    assert seen == [(1, 3), (2, 3), (3, 3)]
    curvlib.mean_curvature_flow(V, F, dt=1e-3, steps=3, progress=True)
    assert "step 3/3 (100%)" in capsys.readouterr().err


def test_errors(rng):
    V, F = bumpy_sphere(rng)
    with pytest.raises(curvlib.MeshError, match="unknown scheme 'heat'"):
        curvlib.mean_curvature_flow(V, F, dt=0.1, steps=1, scheme="heat")
    with pytest.raises(curvlib.MeshError, match="unknown normalize"):
        curvlib.mean_curvature_flow(V, F, dt=0.1, steps=1, normalize="length")
    for dt in (0, -1, np.inf, "x"):
        with pytest.raises(curvlib.MeshError, match="dt must be a positive"):
            curvlib.mean_curvature_flow(V, F, dt=dt, steps=1)
    for steps in (-1, 1.5, True):
        with pytest.raises(curvlib.MeshError, match="steps must be a non-negative integer"):
            curvlib.mean_curvature_flow(V, F, dt=0.1, steps=steps)
    with pytest.raises(curvlib.MeshError, match="progress must be"):
        curvlib.mean_curvature_flow(V, F, dt=0.1, steps=1, progress="yes")
    with pytest.raises(curvlib.MeshError, match=r"X must have shape \(162, 3\)"):
        curvlib.MeanCurvatureFlow(V, F, dt=0.1).step(V[:5])
    with pytest.raises(curvlib.MeshError, match="vertices 162 have no area"):
        curvlib.mean_curvature_flow(np.vstack([V, [5.0, 5, 5]]), F, dt=0.1, steps=1)
    P, G = flat_patch(rng)
    with pytest.raises(curvlib.MeshError, match="needs a closed mesh"):
        curvlib.mean_curvature_flow(P, G, dt=0.1, steps=1, normalize="volume")
    with pytest.raises(curvlib.MeshError, match="F must have shape"):
        curvlib.mean_curvature_flow(V, F[:, :2], dt=0.1, steps=1)
