"""gaussian_curvature: integrated vs pointwise, convergence to the exact K, scale, errors."""

import numpy as np
import pytest

import curvlib
from curvlib import VERTEX_AREA_KINDS, MeshError, shapes


def _order(h, err):
    """Least-squares slope of log(err) against log(h)."""
    return np.polyfit(np.log(h), np.log(err), 1)[0]


def test_integrated_is_the_angle_defect(cube_corner):
    V, F = cube_corner
    np.testing.assert_array_equal(curvlib.gaussian_curvature(V, F, integrated=True), curvlib.angle_defect(V, F))


@pytest.mark.parametrize("area", VERTEX_AREA_KINDS)
def test_pointwise_is_defect_over_area(area, rng):
    s = shapes.icosphere(2)
    V = s.V + 0.01 * rng.normal(size=s.V.shape)
    K = curvlib.gaussian_curvature(V, s.F, area=area)
    np.testing.assert_array_equal(K, curvlib.angle_defect(V, s.F) / curvlib.vertex_areas(V, s.F, area))


def test_tetrahedron_by_hand(tetrahedron):
    V, F = tetrahedron
    # defect pi at each vertex; equilateral faces of side 2 sqrt 2 (area 2 sqrt 3), a third each
    K = curvlib.gaussian_curvature(V, F, area="barycentric")
    np.testing.assert_allclose(K, np.pi / (3 * 2 * np.sqrt(3) / 3), rtol=1e-15)
    # equilateral: mixed = circumcentric = barycentric
    np.testing.assert_allclose(curvlib.gaussian_curvature(V, F), K, rtol=1e-15)


def test_boundary_vertices_get_zero_and_unreferenced_nan(cube_corner):
    V, F = cube_corner
    V = np.vstack([V, [[3.0, 3, 3]]])
    K = curvlib.gaussian_curvature(V, F)
    assert K[0] > 0
    np.testing.assert_array_equal(K[1:-1], 0.0)
    assert np.isnan(K[-1])                                             # no surface there: NaN, as curvature()
    assert curvlib.gaussian_curvature(V, F, integrated=True)[-1] == 0  # the integral over an empty cell


# --- convergence to the exact curvature --------------------------------------------------

def test_converges_on_the_icosphere():
    h, err = [], []
    for level in range(1, 6):
        s = shapes.icosphere(level, radius=2.0)
        K = curvlib.gaussian_curvature(s.V, s.F)
        h.append(curvlib.edge_lengths(s.V, s.F).mean())
        err.append(np.abs(K - s.K).max() / s.K[0])
    # measured max relative error 0.080, 0.020, 0.0055, 0.0014, 0.00036 (levels 1..5):
    # fitted order 1.97, pairwise 1.90..2.06. The angle defect over the mixed area is second
    # order on these nearly regular meshes, valence-5 vertices included. Asserting >= 1.8
    # leaves 0.1 for the scatter of the pairwise orders and still rules out first order.
    assert _order(h, err) >= 1.8
    assert err[-1] < 5e-4


@pytest.mark.parametrize("area", VERTEX_AREA_KINDS)
def test_converges_on_the_torus(area):
    h, err = [], []
    for n in (16, 32, 64, 128):
        t = shapes.torus(R=1.0, r=0.4, n_major=n)
        K = curvlib.gaussian_curvature(t.V, t.F, area=area)
        h.append(curvlib.edge_lengths(t.V, t.F).mean())
        err.append(np.abs(K - t.K).max())
    # measured max error (mixed) 0.12, 0.035, 0.0090, 0.0023: fitted orders 1.94 (mixed),
    # 1.95 (circumcentric), 1.86 (barycentric, whose cells are off by O(h^2) on the
    # sheared grid triangles). Second order in theory; >= 1.75 leaves room for the
    # coarsest grid (pairwise order 1.84 there) and still rules out first order.
    assert _order(h, err) >= 1.75
    assert err[-1] < 5e-3  # absolute; K ranges over [-4.17, 1.79]


# --- invariants ---------------------------------------------------------------------

def test_scale_gives_k_over_s_squared():
    s = shapes.icosphere(3)
    K = curvlib.gaussian_curvature(s.V, s.F)
    for scale in (1e-3, 3.0, 1e4):
        Ks = curvlib.gaussian_curvature(scale * s.V, s.F)
        # the defects (~0.02) carry absolute rounding ~1e-15, so K only to ~1e-13 relative
        # (measured 1.8e-13)
        np.testing.assert_allclose(Ks * scale**2, K, rtol=1e-11)


def test_rigid_motion(rng):
    t = shapes.torus(n_major=24)
    K = curvlib.gaussian_curvature(t.V, t.F)
    Q, _ = np.linalg.qr(rng.normal(size=(3, 3)))
    # rounding of the moved points; measured 1e-13 absolute (K is O(1) here)
    np.testing.assert_allclose(curvlib.gaussian_curvature(t.V @ Q.T + [1.0, 2.0, 3.0], t.F), K, rtol=0, atol=1e-11)


def test_orientation_does_not_change_the_sign():
    t = shapes.torus(n_major=24)
    K = curvlib.gaussian_curvature(t.V, t.F)
    # the same defects to a few ulps of 2 pi (see test_angle_defect: measured 3.6e-15), the areas to
    # rounding (their corner terms are summed in another order: measured 4.4e-16 relative)
    A = curvlib.vertex_areas(t.V, t.F)
    np.testing.assert_allclose(curvlib.gaussian_curvature(t.V, t.F[:, ::-1]) * A, K * A, rtol=0, atol=1e-14)
    assert K.max() > 0 > K.min()  # outer part convex, inner part saddle


# --- errors -------------------------------------------------------------------------

def test_zero_area_dual_cell_error_but_integrated_works():
    # vertex 3 lies on the edge 0-1 and is used only by the flat face [0, 1, 3]
    V = np.array([[0.0, 0, 0], [2, 0, 0], [0, 1, 0], [1, 0, 0]])
    F = [[0, 1, 2], [0, 1, 3]]
    with pytest.raises(MeshError, match=r"vertices 3 have a mixed dual cell of area <= 0, so their pointwise curvature is undefined \(all their faces are degenerate: .*or use integrated=True\)"):
        curvlib.gaussian_curvature(V, F)
    assert np.isfinite(curvlib.gaussian_curvature(V, F, integrated=True)).all()


def test_negative_circumcentric_cell_error():
    V = np.array([[0.0, 0, 0], [4, 0, 0], [2, 1, 0]])  # apex 127 degrees: negative cells at 0 and 1
    with pytest.raises(MeshError, match=r"vertices 0, 1 have a circumcentric dual cell of area <= 0"):
        curvlib.gaussian_curvature(V, [[0, 1, 2]], area="circumcentric")
    curvlib.gaussian_curvature(V, [[0, 1, 2]])  # the mixed default is fine


def test_unknown_area_kind_error():
    with pytest.raises(MeshError, match=r"unknown area 'cell'; choose one of mixed, barycentric, circumcentric, voronoi"):
        curvlib.gaussian_curvature(np.eye(3), [[0, 1, 2]], area="cell")
