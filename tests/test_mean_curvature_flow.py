"""mean_curvature_flow / MeanCurvatureFlow: sphere law, area decrease, cMCF rounding, degeneracy, reuse, errors."""

import numpy as np
import pytest

import curvlib
from ._discrete_meshes import bumpy_sphere, flat_patch, rng_fixture  # noqa: F401 (fixture)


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
    pytest.param("implicit", 1e-3, 8e-3, marks=pytest.mark.slow),   # 200 sparse solves, ~7 s loaded
    pytest.param("conformal", 1e-3, 8e-3, marks=pytest.mark.slow),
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
               dict(scheme="implicit", freeze_operator=True), dict(scheme="explicit", freeze_operator=True)):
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
    X = curvlib.mean_curvature_flow(V, F, dt=0.01, steps=1, freeze_operator=True)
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
    with pytest.raises(curvlib.MeshError, match="unknown on_degenerate 'skip'"):
        curvlib.mean_curvature_flow(V, F, dt=0.1, steps=1, on_degenerate="skip")
    for bad, msg in ((np.array([0, 162]), "holds 162, not a vertex index"), ([-1], "holds -1"),
                     ("rim", "must be None, 'boundary'"), ([0.5], "integer vertex indices"),
                     (np.zeros(5, bool), r"mask must have shape \(162,\)")):
        with pytest.raises(curvlib.MeshError, match=msg):
            curvlib.mean_curvature_flow(V, F, dt=0.1, steps=1, fixed_vertices=bad)
    with pytest.raises(curvlib.MeshError, match="cannot hold fixed_vertices"):
        curvlib.mean_curvature_flow(V, F, dt=0.1, steps=1, fixed_vertices=[0], normalize="area")
    P, G = flat_patch(rng)
    with pytest.raises(curvlib.MeshError, match="needs a closed mesh"):
        curvlib.mean_curvature_flow(P, G, dt=0.1, steps=1, normalize="volume")
    with pytest.raises(curvlib.MeshError, match="F must have shape"):
        curvlib.mean_curvature_flow(V, F[:, :2], dt=0.1, steps=1)


def test_fixed_is_a_deprecated_name_of_freeze_operator(rng):
    V, F = bumpy_sphere(rng)
    want = curvlib.mean_curvature_flow(V, F, dt=0.01, steps=2, freeze_operator=True)
    with pytest.warns(DeprecationWarning, match="freeze_operator"):
        got = curvlib.mean_curvature_flow(V, F, dt=0.01, steps=2, fixed=True)
    np.testing.assert_array_equal(got, want)
    with pytest.warns(DeprecationWarning, match="freeze_operator"):
        flow = curvlib.MeanCurvatureFlow(V, F, dt=0.01, fixed=True)
    assert flow.freeze_operator and flow.fixed


def _dirichlet_step(V, F, dt, held, m, L):
    """One implicit step with the held rows and columns removed (the reference, by spsolve)."""
    import scipy.sparse as sp
    import scipy.sparse.linalg as spla
    U, C = np.flatnonzero(~held), np.flatnonzero(held)
    L = sp.csr_matrix(L)
    A = (sp.diags(m[U]) - dt * L[U][:, U]).tocsc()
    X = V.copy()
    X[U] = spla.spsolve(A, m[U, None] * V[U] + dt * (L[U][:, C] @ V[C]))
    return X


@pytest.mark.parametrize("scheme", ["explicit", "implicit", "conformal"])
@pytest.mark.parametrize("freeze", [False, True])
def test_fixed_vertices_are_dirichlet_conditions(rng, scheme, freeze):
    V, F = bumpy_sphere(rng)
    held = np.zeros(len(V), bool)
    held[[0, 5, 17, 40]] = True
    L, m = curvlib.cotan_laplacian(V, F), curvlib.mass_matrix(V, F).diagonal()
    X1 = curvlib.mean_curvature_flow(V, F, dt=2e-3, steps=1, scheme=scheme, freeze_operator=freeze,
                                     fixed_vertices=np.flatnonzero(held))
    if scheme == "explicit":
        want = V + 2e-3 * (L @ V) / m[:, None]
        want[held] = V[held]
    else:   # the first step of every implicit scheme uses the initial L and M
        want = _dirichlet_step(V, F, 2e-3, held, m, L)
    np.testing.assert_allclose(X1, want, rtol=0, atol=1e-13)
    # a reset after a free step is not the same: the neighbours of a held vertex feel it
    free = curvlib.mean_curvature_flow(V, F, dt=2e-3, steps=1, scheme=scheme, freeze_operator=freeze)
    if scheme != "explicit":
        assert np.abs(X1[~held] - free[~held]).max() > 1e-6
    # over many steps the held vertices do not move at all; the mask form is the same
    Xs = curvlib.mean_curvature_flow(V, F, dt=2e-3, steps=10, scheme=scheme, freeze_operator=freeze,
                                     fixed_vertices=held, return_steps=True)
    assert (Xs[:, held] == V[held]).all() and np.abs(Xs[-1, ~held] - V[~held]).min() > 0


def test_boundary_held_and_unreferenced_vertices_stay(rng):
    P, G = flat_patch(rng)
    P = P + np.c_[0 * P[:, :2], 0.02 * rng.normal(size=len(P))]
    rim = curvlib.boundary_vertices(G, len(P))
    extra = np.vstack([P, [[5.0, 5, 5], [-1, 2, 3]]])        # two unreferenced vertices
    for scheme in curvlib.FLOW_SCHEMES:
        X = curvlib.mean_curvature_flow(extra, G, dt=1e-3, steps=5, scheme=scheme, fixed_vertices="boundary")
        np.testing.assert_array_equal(X[-2:], extra[-2:])
        np.testing.assert_array_equal(X[:-2][rim], P[rim])
        np.testing.assert_allclose(X[:-2], curvlib.mean_curvature_flow(P, G, dt=1e-3, steps=5, scheme=scheme,
                                                                       fixed_vertices="boundary"), atol=1e-14)
    V, F = bumpy_sphere(rng)
    W = np.vstack([V, [5.0, 5, 5]])
    X = curvlib.mean_curvature_flow(W, F, dt=0.01, steps=3, scheme="conformal", normalize="area")
    np.testing.assert_array_equal(X[-1], [5.0, 5, 5])
    np.testing.assert_allclose(X[:-1], curvlib.mean_curvature_flow(V, F, dt=0.01, steps=3, scheme="conformal",
                                                                   normalize="area"), atol=1e-13)


def test_on_degenerate_goes_on(rng):
    import warnings
    V, F = bumpy_sphere(rng)
    with pytest.warns(curvlib.MeshWarning, match=r"explicit, dt=1\): 3 steps of 3 degenerated, first at step 1"):
        X = curvlib.mean_curvature_flow(V, F, dt=1.0, steps=3, scheme="explicit", on_degenerate="warn")
    assert np.isfinite(X).all()
    flow = curvlib.MeanCurvatureFlow(V, F, dt=1.0, scheme="explicit", on_degenerate="ignore")
    with warnings.catch_warnings():
        warnings.simplefilter("error")
        Y = flow.run(V, 3)
    np.testing.assert_array_equal(X, Y)
    assert [r[0] for r in flow.degenerate_steps] == [1, 2, 3] and all(r[1] > 0 for r in flow.degenerate_steps)
    with pytest.warns(curvlib.MeshWarning, match="1 step degenerated"):   # one step: one warning
        curvlib.MeanCurvatureFlow(V, F, dt=1.0, scheme="explicit", on_degenerate="warn").step(V)


def test_vertex_only_in_degenerate_faces(rng):
    V, F = bumpy_sphere(rng)
    W = np.vstack([V, (V[F[0, 0]] + V[F[0, 1]]) / 2])          # on the edge 0-1 of face 0
    G = np.vstack([F, [[F[0, 0], F[0, 1], len(V)]]])            # a zero-area face
    with pytest.raises(curvlib.MeshError, match=r"vertices 162 have no area .*on_degenerate='warn'"):
        curvlib.mean_curvature_flow(W, G, dt=1e-3, steps=1)
    with pytest.warns(curvlib.MeshWarning, match=r"1 vertex \(162\) lie only in degenerate faces"):
        X = curvlib.mean_curvature_flow(W, G, dt=1e-3, steps=3, on_degenerate="warn")
    np.testing.assert_array_equal(X[-1], W[-1])
    assert np.isfinite(X).all()


def _noisy_plane(rng, n=41, sigma=0.5):
    from curvlib.shapes import grid_faces
    x, y = np.meshgrid(np.linspace(0, 1, n), np.linspace(0, 1, n), indexing="ij")
    V = np.stack([x, y, np.zeros_like(x)], axis=2).reshape(-1, 3)
    F = grid_faces(n, n, periodic_u=False, periodic_v=False)
    V[:, 2] = sigma / (n - 1) * rng.normal(size=len(V))      # a range scan of a plane, noise sigma * h
    V[curvlib.boundary_vertices(F, len(V)), 2] = 0.0           # its rim registered to the plane (held)
    return V, F


def test_smoothing_a_noisy_scan(rng):
    V, F = _noisy_plane(rng)
    rim = curvlib.boundary_vertices(F, len(V))
    h = 1 / 40
    rms0 = np.sqrt(np.mean(V[:, 2] ** 2))
    for scheme in ("implicit", "conformal"):
        X = curvlib.mean_curvature_flow(V, F, dt=h * h, steps=20, scheme=scheme, fixed_vertices="boundary",
                                        on_degenerate="warn")
        np.testing.assert_array_equal(X[rim], V[rim])
        # measured: the rms height falls from 1.2e-2 to 4.1e-4 (implicit) and 4.0e-4 (conformal)
        assert np.sqrt(np.mean(X[:, 2] ** 2)) < 0.1 * rms0


def test_real_mesh_with_noise_goes_on_past_flipped_faces():
    examples = pytest.importorskip("pyvista.examples")
    V, F = curvlib.read_mesh(examples.planefile)          # pyvista's airplane: slivers, one non-manifold edge
    rng = np.random.default_rng(1)
    h = curvlib.edge_lengths(V, F).mean()
    Vn = V + 0.2 * h * rng.normal(size=(len(V), 1)) * curvlib.vertex_normals(V, F)
    dt = 0.01 * h * h
    with pytest.raises(curvlib.MeshError, match=r"degenerated at step 1: \d+ faces flipped"):
        curvlib.mean_curvature_flow(Vn, F, dt=dt, steps=10)
    with pytest.warns(curvlib.MeshWarning, match="degenerated"):
        X = curvlib.mean_curvature_flow(Vn, F, dt=dt, steps=10, fixed_vertices="boundary", on_degenerate="warn")
    rim = curvlib.boundary_vertices(F, len(V))
    assert np.isfinite(X).all() and (X[rim] == Vn[rim]).all()
    rms = lambda X: np.sqrt(np.mean(np.sum((X - V) ** 2, axis=1)))  # noqa: E731
    # measured: the rms distance to the clean airplane falls from 8.05 to 7.41 (its slivers limit the step)
    assert rms(X) < 0.95 * rms(Vn)
