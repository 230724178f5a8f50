"""face_normals: unit right-hand normals, zero for degenerate faces."""

import numpy as np

import curvlib
from ._discrete_meshes import random_rotation, tetrahedron, rng_fixture  # noqa: F401 (fixture)


def test_one_triangle_right_hand_rule():
    V = np.array([[0.0, 0, 0], [1, 0, 0], [0, 1, 0]])
    np.testing.assert_array_equal(curvlib.face_normals(V, [[0, 1, 2]]), [[0, 0, 1]])
    np.testing.assert_array_equal(curvlib.face_normals(V, [[0, 2, 1]]), [[0, 0, -1]])


def test_tetrahedron_outward_and_unit():
    V, F = tetrahedron()
    N = curvlib.face_normals(V, F)
    np.testing.assert_allclose(np.linalg.norm(N, axis=1), 1, rtol=1e-15)
    # outward: the normal points away from the centroid (origin); regular tetrahedron: n = -opposite vertex / sqrt 3
    opposite = np.array([np.setdiff1d(np.arange(4), f)[0] for f in F])
    np.testing.assert_allclose(N, -V[opposite] / np.sqrt(3), atol=1e-15)


def test_rigid_motion_and_scale(rng):
    V, F = rng.normal(size=(30, 3)), rng.integers(0, 10, (20, 3))
    F = F[(F[:, 0] != F[:, 1]) & (F[:, 1] != F[:, 2]) & (F[:, 0] != F[:, 2])]
    Q = random_rotation(rng)
    N = curvlib.face_normals(V, F)
    for s in (1e-8, 1e8):
        np.testing.assert_allclose(curvlib.face_normals(s * V @ Q.T + 5 * s, F), N @ Q.T, atol=1e-12)


def test_degenerate_faces_get_zero_not_nan():
    # collinear face, zero-length edge (two vertices at the same point), and a fine face; at 1e-8 scale too
    V = np.array([[0.0, 0, 0], [1, 0, 0], [2, 0, 0], [0, 1, 0], [0, 1, 0]])
    F = [[0, 1, 2], [0, 3, 4], [0, 1, 3]]
    for s in (1.0, 1e-8, 1e8):
        N = curvlib.face_normals(s * V, F)
        np.testing.assert_array_equal(N, [[0, 0, 0], [0, 0, 0], [0, 0, 1]])
