"""Tests of curvlib.corrected_curvature (interpolated corrected curvature measures)."""

import numpy as np
import pytest

import curvlib
from curvlib.testing.reference import tensor as reference

from ._curvature_meshes import check_cylinder, check_frames, measured_order


def test_sphere_exact_normals():
    s = curvlib.shapes.icosphere(3, radius=2.0)
    c = curvlib.corrected_curvature(s.V, s.F, normals=s.N, hk="measures")
    np.testing.assert_allclose(c.H, 0.5, rtol=1e-12)        # mu1 = 2 mu0 / R exactly
    np.testing.assert_allclose(c.K, 0.25, rtol=2e-3)
    np.testing.assert_allclose([c.kmin, c.kmax], 0.5, rtol=0.01)
    check_frames(c, s.N)


def test_total_gaussian_measure_converges_to_4_pi():
    # sum of mu2 = sum of the planar triangles' "areas" u0.(u1 x u2)/2 of the Gauss
    # image: it tends to 4 pi, second order (ratio ~4 per level)
    gaps = []
    for level in (2, 3, 4):
        s = curvlib.shapes.icosphere(level)
        gaps.append(4 * np.pi - reference.corrected_measures(s.V, s.F, s.N)[2].sum())
    assert gaps[0] / gaps[1] > 3.5 and gaps[1] / gaps[2] > 3.5 and 0 < gaps[2] < 0.03, gaps


def test_cylinder():
    check_cylinder(curvlib.corrected_curvature, atol=0.01, dir_tol=1e-10)


@pytest.mark.parametrize("name", ["torus", "paraboloid"])
def test_second_order_convergence(name):
    # measured 1.98 (torus), 1.84 (paraboloid)
    p, errors = measured_order(curvlib.corrected_curvature, name)
    assert p > 1.6, (p, errors)


def test_hk_option():
    s = curvlib.shapes.icosphere(3, radius=2.0)
    rng = np.random.default_rng(2)
    V = s.V * (1 + 0.05 * rng.uniform(-1, 1, (len(s.V), 1)))
    c = curvlib.corrected_curvature(V, s.F)                    # default: hk="tensor"
    for x, y in zip(c, curvlib.corrected_curvature(V, s.F, hk="tensor")):
        np.testing.assert_array_equal(x, y)
    np.testing.assert_allclose(c.K, c.kmin * c.kmax, rtol=1e-15)
    np.testing.assert_allclose(c.H, (c.kmin + c.kmax) / 2, rtol=1e-15)
    m = curvlib.corrected_curvature(V, s.F, hk="measures")    # the scalar measures: same tensor
    np.testing.assert_array_equal(m.kmin, c.kmin)
    np.testing.assert_array_equal(m.dmax, c.dmax)
    # on a noisy mesh they are not the tensor's trace and determinant (measured: up to 0.18 in H)
    assert np.abs(m.H - c.H).max() > 0.01
    with pytest.raises(curvlib.MeshError, match="unknown hk 'both'; choose one of tensor, measures"):
        curvlib.corrected_curvature(s.V, s.F, hk="both")


def test_measures_and_tensor_differ_on_a_real_mesh():
    """The docstring's example: on pyvista's airplane the scalar measures' H is up to 3.9 away from
    the tensor's (measured 3.93, where the measures' |H| peaks at 5.80)."""
    examples = pytest.importorskip("pyvista.examples")
    V, F = curvlib.read_mesh(examples.planefile)
    a = curvlib.corrected_curvature(V, F)
    b = curvlib.corrected_curvature(V, F, hk="measures")
    assert 3.8 < np.nanmax(np.abs(a.H - b.H)) < 4.0 and 5.7 < np.nanmax(np.abs(b.H)) < 5.9
    np.testing.assert_allclose(a.H, (a.kmin + a.kmax) / 2, rtol=1e-15)


# --- a metric radius instead of rings (radius=) ---------------------------------------------------

def _mean_edge(V, F):
    return float(np.linalg.norm(V[F] - V[np.roll(F, 1, axis=1)], axis=2).mean())


def _reference_corrected(V, F, star):
    """The corrected curvatures from the reference measures (testing.reference.tensor) summed over the
    faces marked in the dense (n, m) 0/1 `star`: returns (tensor result, H and K of the measures)."""
    from curvlib._tensor_frames import Curvature, principal_from_tensor, tangent_frames

    U = curvlib.vertex_normals(V, F, weighting="max")
    mu0, mu1, mu2, muXY = reference.corrected_measures(V, F, U)
    S = star @ np.c_[mu0, mu1, mu2, muXY.reshape(-1, 9)]
    valid = (S[:, 0] > 0) & (np.einsum("ij,ij->i", U, U) > 0.25)
    s0 = np.where(valid, S[:, 0], 1.0)
    M = S[:, 3:].reshape(-1, 3, 3)
    M = 0.5 * (M + np.swapaxes(M, 1, 2))
    T1, T2 = tangent_frames(np.where(valid[:, None], U, [0.0, 0.0, 1.0]))
    ab = [-np.einsum("ni,nij,nj->n", P, M, Q) / s0 for P, Q in ((T1, T1), (T1, T2), (T2, T2))]
    kmin, kmax, dmin, dmax = principal_from_tensor(*ab, T1, T2)
    nan = lambda x: np.where(valid if x.ndim == 1 else valid[:, None], x, np.nan)  # noqa: E731
    tensor = Curvature(nan(kmin * kmax), nan((kmin + kmax) / 2), nan(kmin), nan(kmax), nan(dmin), nan(dmax))
    return tensor, nan(S[:, 1] / (2 * s0)), nan(S[:, 2] / s0)


def test_radius_ball_is_the_brute_force_ball():
    """radius=r sums the measures over the faces with a vertex within r of the vertex, and its own
    faces (brute force: dense distances), on meshes with boundaries, noise, misoriented and degenerate
    faces, a fin and an unreferenced vertex (nobody's neighbour, NaN). 1e-9 relative: the sums run
    in another order (measured agreement 1.5e-15)."""
    from ._curvature_meshes import assert_same_curvature, awkward_meshes

    for name, V, F in awkward_meshes():
        V, F = curvlib.check_mesh(V, F)
        n = len(V)
        r = 2.5 * _mean_edge(V, F)
        referenced = np.bincount(F.ravel(), minlength=n) > 0
        near = (np.linalg.norm(V[:, None] - V[None], axis=2) <= r) & referenced[None] & referenced[:, None]
        near |= np.eye(n, dtype=bool)
        star = near[:, F].any(axis=2).astype(float)          # (n, m): a vertex of face f is near i
        ref, H, K = _reference_corrected(V, F, star)
        assert_same_curvature(curvlib.corrected_curvature(V, F, radius=r), ref)
        m = curvlib.corrected_curvature(V, F, radius=r, hk="measures")
        np.testing.assert_allclose(m.H, H, rtol=1e-9, atol=1e-9, err_msg=name)
        np.testing.assert_allclose(m.K, K, rtol=1e-9, atol=1e-9, err_msg=name)
        assert all(np.isnan(x[~referenced]).all() for x in m), name
        # the ball is wider than the 1-ring here: not the ring result
        assert not np.allclose(ref.H, curvlib.corrected_curvature(V, F).H, equal_nan=True), name


def test_radius_below_every_edge_is_the_one_ring():
    # a ball holding only the vertex: its incident faces, as rings=1 (to rounding: another summation order)
    from ._curvature_meshes import assert_same_curvature

    s = curvlib.shapes.torus(1.0, 0.4, 32)
    tiny = 0.01 * _mean_edge(s.V, s.F)
    assert_same_curvature(curvlib.corrected_curvature(s.V, s.F, radius=tiny), curvlib.corrected_curvature(s.V, s.F))
    a = curvlib.corrected_curvature(s.V, s.F, radius=tiny, hk="measures")
    b = curvlib.corrected_curvature(s.V, s.F, rings=1, hk="measures")
    np.testing.assert_allclose(a.H, b.H, rtol=1e-12)
    np.testing.assert_allclose(a.K, b.K, rtol=1e-12)
    c = curvlib.curvature(s.V, s.F, "corrected", radius=0.2)          # curvature() passes radius through
    for x, y in zip(c, curvlib.corrected_curvature(s.V, s.F, radius=0.2)):
        assert np.array_equal(x, y, equal_nan=True)
    assert not np.allclose(c.H, b.H)                                   # 0.2 is past the 1-ring


def test_radius_options_are_checked():
    s = curvlib.shapes.icosphere(2)
    with pytest.raises(curvlib.MeshError, match="give rings or radius, not both"):
        curvlib.corrected_curvature(s.V, s.F, rings=1, radius=0.2)
    for bad in (0, -1.0, np.nan, np.inf, True, "1"):
        with pytest.raises(curvlib.MeshError, match="radius must be a positive finite number") as info:
            curvlib.corrected_curvature(s.V, s.F, radius=bad)
        assert isinstance(info.value, ValueError)
    for x, y in zip(curvlib.corrected_curvature(s.V, s.F), curvlib.corrected_curvature(s.V, s.F, rings=1)):
        assert np.array_equal(x, y, equal_nan=True)      # the default is still exactly the 1-ring
