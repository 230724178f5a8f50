"""angle_defect and angle_defect_intrinsic: hand meshes, Gauss-Bonnet, invariances, errors."""

import numpy as np
import pytest

import curvlib
from curvlib import MeshError, shapes

from ._discrete_meshes import random_rotation

EPS = np.finfo(float).eps


def _fan_faces(n):
    return np.array([[0, i, i % n + 1] for i in range(1, n + 1)])


# --- hand-computable meshes ---------------------------------------------------------

def test_cube_corner_is_pi_over_2(cube_corner):
    V, F = cube_corner
    d = curvlib.angle_defect(V, F)
    # six 45-degree angles: 2 pi - 3 pi/2; atan2 of exact integers, measured error 0
    assert abs(d[0] - np.pi / 2) <= 4 * EPS
    np.testing.assert_array_equal(d[1:], 0.0)  # boundary vertices get 0


def test_closed_cube_corner_tetrahedron():
    V = np.array([[0.0, 0, 0], [1, 0, 0], [0, 1, 0], [0, 0, 1]])
    F = [[0, 2, 1], [0, 3, 2], [0, 1, 3], [1, 2, 3]]
    d = curvlib.angle_defect(V, F)
    # vertex 0: three right angles -> pi/2; vertices 1..3: 45 + 45 + 60 degrees -> 2 pi - 5 pi/6 = 7 pi/6;
    # total pi/2 + 7 pi/2 = 4 pi (chi = 2)
    np.testing.assert_allclose(d, [np.pi / 2, 7 * np.pi / 6, 7 * np.pi / 6, 7 * np.pi / 6], rtol=4 * EPS)


def test_regular_tetrahedron_has_defect_pi_everywhere(tetrahedron):
    V, F = tetrahedron
    np.testing.assert_allclose(curvlib.angle_defect(V, F), np.pi, rtol=4 * EPS)


def test_flat_fan_has_zero_defect(flat_fan):
    V, F = flat_fan
    d = curvlib.angle_defect(V, F)
    # six angles of pi/3 computed by atan2 from rounded cos/sin positions: measured |d[0]| = 0
    assert abs(d[0]) <= 8 * EPS
    np.testing.assert_array_equal(d[1:], 0.0)


@pytest.mark.parametrize("n", range(3, 11))
def test_equilateral_n_fan_intrinsic(n):
    # n unit equilateral triangles glued around vertex 0 (no embedding needed: lengths only).
    # n < 6 is a cone (positive), n = 6 flat, n > 6 a saddle (negative): 2 pi - n pi/3.
    F = _fan_faces(n)
    d = curvlib.angle_defect_intrinsic(np.ones((n, 3)), F)
    assert d.shape == (n + 1,)
    assert abs(d[0] - (2 * np.pi - n * np.pi / 3)) <= 8 * EPS  # n roundings of pi/3, measured <= 8.9e-16 = 4 eps
    np.testing.assert_array_equal(d[1:], 0.0)  # the rim is boundary
    assert np.sign(np.round(d[0], 12)) == np.sign(6 - n)


def test_embedded_saddle_fan_is_negative():
    # a ring z = 0.5 cos(2 phi) over the unit circle around a flat centre: an ordinary (two-fold) saddle
    phi = 2 * np.pi * np.arange(12) / 12
    V = np.vstack([[0.0, 0, 0], np.c_[np.cos(phi), np.sin(phi), 0.5 * np.cos(2 * phi)]])
    d = curvlib.angle_defect(V, _fan_faces(12))
    assert d[0] < -0.5  # the angles at the centre add up to more than 2 pi; measured -0.85


def test_unreferenced_vertex_gets_zero(tetrahedron):
    V, F = tetrahedron
    V = np.vstack([V, [[10.0, 10, 10]]])
    d = curvlib.angle_defect(V, F)
    assert d.shape == (5,) and d[4] == 0.0
    assert curvlib.angle_defect_intrinsic(curvlib.edge_lengths(V, F, squared=True), F, n=5)[4] == 0.0


# --- Gauss-Bonnet -------------------------------------------------------------------

def _gb_meshes():
    meshes = {
        "icosphere": (shapes.icosphere(3).V, shapes.icosphere(3).F),
        "torus": (shapes.torus(n_major=32).V, shapes.torus(n_major=32).F),
        "spherical_cap": (shapes.spherical_cap(3).V, shapes.spherical_cap(3).F),
    }
    for g in (1, 2, 3):
        meshes[f"holed_plate({g})"] = shapes.holed_plate(g)
    return meshes


GB = _gb_meshes()


@pytest.mark.parametrize("noise", [0.0, 0.01], ids=["exact", "noisy"])
@pytest.mark.parametrize("name", GB)
def test_gauss_bonnet_is_exact(name, noise, rng):
    V, F = GB[name]
    V = V + noise * np.abs(V).max() * rng.normal(size=V.shape)
    chi = curvlib.euler_characteristic(V, F)
    total = curvlib.angle_defect(V, F).sum() + curvlib.boundary_geodesic_curvature(V, F).sum()
    # The identity is exact; what is left is the rounding of 3|F| angles (each < pi) summed
    # against 2 pi |V|. Measured |error| <= 5e-17 * pi |F| (<= 3e-13 absolute) on all of these,
    # so 1e-15 * pi |F| (about 1e-12 relative to the total angle) leaves a margin of 20.
    assert abs(total - 2 * np.pi * chi) <= 1e-15 * np.pi * len(F)
    # the same from lengths alone
    l_sq = curvlib.edge_lengths(V, F, squared=True)
    d_i = curvlib.angle_defect_intrinsic(l_sq, F, n=len(V))
    total_i = d_i.sum() + curvlib.boundary_geodesic_curvature(V, F).sum()
    assert abs(total_i - 2 * np.pi * chi) <= 1e-15 * np.pi * len(F)


def test_closed_meshes_follow_2_V_minus_F_equals_2_chi():
    # erratum 13: on a closed triangle mesh 2|V| - |F| = 2 chi (not chi), since 3|F| = 2|E|
    for V, F in [(shapes.icosphere(2).V, shapes.icosphere(2).F), shapes.holed_plate(2)]:
        assert 2 * len(V) - len(F) == 2 * curvlib.euler_characteristic(V, F)


# --- intrinsic == extrinsic, invariances ------------------------------------------------

@pytest.mark.parametrize("name", GB)
def test_intrinsic_matches_extrinsic(name, rng):
    V, F = GB[name]
    V = V + 0.01 * np.abs(V).max() * rng.normal(size=V.shape)
    d = curvlib.angle_defect(V, F)
    d_i = curvlib.angle_defect_intrinsic(curvlib.edge_lengths(V, F, squared=True), F, n=len(V))
    # measured max difference 1.3e-14 (sums of ~6 angles, each as in test_internal_angles)
    np.testing.assert_allclose(d_i, d, rtol=0, atol=1e-13)


def test_isometric_folding_keeps_the_defect():
    # a flat 5x5 grid folded by 90 degrees along the line x = 2 is an isometry: every defect stays 0
    n = 5
    x, y = np.meshgrid(np.arange(n, dtype=float), np.arange(n, dtype=float), indexing="ij")
    V = np.c_[x.ravel(), y.ravel(), np.zeros(n * n)]
    F = shapes.grid_faces(n, n, periodic_u=False, periodic_v=False)
    folded = V.copy()
    far = V[:, 0] > 2
    folded[far, 0], folded[far, 2] = 2.0, V[far, 0] - 2.0
    l_flat = curvlib.edge_lengths(V, F, squared=True)
    np.testing.assert_allclose(curvlib.edge_lengths(folded, F, squared=True), l_flat, rtol=0, atol=1e-15)
    # integer lattice: angles of 45/90 degrees, measured |defect| = 0
    np.testing.assert_allclose(curvlib.angle_defect(folded, F), 0.0, atol=8 * EPS)
    np.testing.assert_allclose(curvlib.angle_defect(folded, F), curvlib.angle_defect(V, F), atol=8 * EPS)


@pytest.mark.parametrize("name", ["icosphere", "torus", "holed_plate(2)"])
def test_rigid_motion_scale_and_orientation_invariance(name, rng):
    V, F = GB[name]
    d = curvlib.angle_defect(V, F)
    W = 3.7 * V @ random_rotation(rng).T + [1.0, -2.0, 3.0]
    # moving the points rounds them: measured max change 2.6e-14 (holed_plate, the largest coordinates)
    np.testing.assert_allclose(curvlib.angle_defect(W, F), d, rtol=0, atol=1e-13)
    # a power-of-two scale is exact in floating point, so the defect (dimensionless) is bit-identical
    np.testing.assert_array_equal(curvlib.angle_defect(0.125 * V, F), d)
    # reversing every face flips the normals but no angle; the rounding moves: a face's one cross
    # product is formed from other edges, and its third angle (pi minus the other two) sits at
    # another corner (measured max change 3.6e-15, 4 ulps of 2 pi)
    np.testing.assert_allclose(curvlib.angle_defect(V, F[:, ::-1]), d, rtol=0, atol=1e-14)
    # a mirror image (improper rotation) too
    np.testing.assert_allclose(curvlib.angle_defect(V * [-1, 1, 1], F), d, rtol=0, atol=1e-13)


# --- errors of the intrinsic entry point -------------------------------------------

def test_intrinsic_face_shape_error():
    with pytest.raises(MeshError, match=r"F must be an \(m, 3\) integer array; got shape \(2, 4\) and dtype int64"):
        curvlib.angle_defect_intrinsic(np.ones((2, 4)), np.zeros((2, 4), dtype=np.int64))
    with pytest.raises(MeshError, match=r"F must be an \(m, 3\) integer array; got shape \(1, 3\) and dtype float64"):
        curvlib.angle_defect_intrinsic(np.ones((1, 3)), [[0.0, 1.0, 2.0]])


def test_intrinsic_length_shape_error():
    with pytest.raises(MeshError, match=r"l_sq must have the shape of F, \(6, 3\); got \(5, 3\)"):
        curvlib.angle_defect_intrinsic(np.ones((5, 3)), _fan_faces(6))


def test_intrinsic_index_range_error():
    with pytest.raises(MeshError, match=r"F has vertex indices outside 0\.\.4"):
        curvlib.angle_defect_intrinsic(np.ones((6, 3)), _fan_faces(6), n=5)
    F = _fan_faces(6)
    F[0, 0] = -1
    with pytest.raises(MeshError, match=r"F has vertex indices outside 0\.\.6"):
        curvlib.angle_defect_intrinsic(np.ones((6, 3)), F)


def test_intrinsic_triangle_inequality_error():
    l_sq = np.ones((6, 3))
    l_sq[2] = [9.0, 1.0, 1.0]
    with pytest.raises(MeshError, match=r"violate the triangle inequality in 1 face\(s\): \[2\]"):
        curvlib.angle_defect_intrinsic(l_sq, _fan_faces(6))
