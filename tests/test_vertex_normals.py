"""vertex_normals: four weightings; Max exact on a sphere; awkward meshes give zero vectors, not NaN."""

import numpy as np
import pytest

import curvlib
from ._discrete_meshes import bumpy_sphere, flat_patch, random_rotation, tetrahedron, rng_fixture  # noqa: F401 (fixture)

WEIGHTINGS = curvlib.VERTEX_NORMAL_WEIGHTINGS


@pytest.mark.parametrize("weighting", WEIGHTINGS)
def test_flat_patch_is_plus_z(rng, weighting):
    V, F = flat_patch(rng)
    np.testing.assert_allclose(curvlib.vertex_normals(V, F, weighting), np.tile([0, 0, 1.0], (len(V), 1)), atol=1e-15)


@pytest.mark.parametrize("weighting", WEIGHTINGS)
def test_tetrahedron_vertex_normals_point_at_the_vertex(weighting):
    V, F = tetrahedron()  # symmetric: every weighting gives the radial direction
    np.testing.assert_allclose(curvlib.vertex_normals(V, F, weighting), V / np.sqrt(3), atol=1e-15)


def test_max_weighting_exact_on_sphere_others_not():
    s = curvlib.shapes.icosphere(3, radius=0.7)
    # Max's weights are exact for vertices whose neighbours lie on a sphere: measured 6e-16 (a few ulps)
    assert np.abs(curvlib.vertex_normals(s.V, s.F, "max") - s.N).max() < 1e-14
    # the other weightings are off by O(h^2) at the valence-5/6 transition: measured 5e-3 .. 1.1e-2 at level 3
    for w in ("area", "angle", "uniform"):
        assert np.abs(curvlib.vertex_normals(s.V, s.F, w) - s.N).max() > 1e-3


def test_max_weighting_hand_computed_corner():
    # vertex 0 with two faces: edges (1,0,0),(0,1,0) and (0,1,0),(0,0,2)
    V = np.array([[0.0, 0, 0], [1, 0, 0], [0, 1, 0], [0, 0, 2]])
    F = [[0, 1, 2], [0, 2, 3]]
    # face 0: a x b = (0,0,1), weight 1/(1*1); face 1: (0,1,0)x(0,0,2) = (2,0,0), weight 1/(1*4)
    expected = np.array([0.5, 0, 1]) / np.linalg.norm([0.5, 0, 1])
    np.testing.assert_allclose(curvlib.vertex_normals(V, F, "max")[0], expected, rtol=1e-15)
    # area weighting: (0,0,1) + (2,0,0); angle: both right angles; uniform: equal
    np.testing.assert_allclose(curvlib.vertex_normals(V, F, "area")[0], np.array([2, 0, 1]) / np.sqrt(5), rtol=1e-15)
    np.testing.assert_allclose(curvlib.vertex_normals(V, F, "angle")[0], np.array([1, 0, 1]) / np.sqrt(2), rtol=1e-15)


@pytest.mark.parametrize("weighting", WEIGHTINGS)
def test_rigid_motion_scale_and_flip(rng, weighting):
    V, F = bumpy_sphere(rng)
    N = curvlib.vertex_normals(V, F, weighting)
    Q = random_rotation(rng)
    for s in (1e-8, 1.0, 1e8):
        np.testing.assert_allclose(curvlib.vertex_normals(s * (V @ Q.T) + 3 * s, F, weighting), N @ Q.T, atol=1e-12)
    np.testing.assert_allclose(curvlib.vertex_normals(V, F[:, ::-1], weighting), -N, atol=1e-15)


@pytest.mark.parametrize("weighting", WEIGHTINGS)
def test_unreferenced_degenerate_and_cancelling_vertices_get_zero(weighting):
    V = np.array([[0.0, 0, 0], [1, 0, 0], [0, 1, 0],   # a triangle
                  [5, 5, 5],                           # 3: unreferenced
                  [7, 0, 0], [8, 0, 0], [9, 0, 0],     # 4-6: only a collinear face
                  [0, 0, 3], [1, 0, 3], [0, 1, 3]])    # 7-9: a face and its reverse
    F = [[0, 1, 2], [4, 5, 6], [7, 8, 9], [7, 9, 8]]
    N = curvlib.vertex_normals(V, F, weighting)
    assert np.isfinite(N).all()
    np.testing.assert_array_equal(N[3:], 0)
    np.testing.assert_allclose(N[:3], [[0, 0, 1]] * 3, atol=1e-15)


def test_unknown_weighting_is_named():
    with pytest.raises(curvlib.MeshError, match=r"unknown vertex normal weighting 'mean'; choose one of area, angle, max, uniform"):
        curvlib.vertex_normals(*tetrahedron(), weighting="mean")
