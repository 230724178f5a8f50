"""oriented_faces: consistent per component, closed components outward; awkward cases."""

import numpy as np

import curvlib
from ._discrete_meshes import flat_patch, rng_fixture  # noqa: F401 (fixture)


def _scramble(F, rng):
    flip = rng.random(len(F)) < 0.5
    return np.where(flip[:, None], F[:, [1, 0, 2]], F)


def test_sphere_and_torus_restored_outward(rng):
    for s in (curvlib.shapes.icosphere(3), curvlib.shapes.torus(1.0, 0.4, 24)):
        G = curvlib.oriented_faces(_scramble(s.F, rng), s.V)
        assert curvlib.orientation_consistent(G)
        np.testing.assert_allclose(curvlib.face_normals(s.V, G), curvlib.face_normals(s.V, s.F), atol=1e-15)  # a cyclic shift: rounding


def test_inward_closed_mesh_turned_outward():
    s = curvlib.shapes.icosphere(1)
    G = curvlib.oriented_faces(s.F[:, ::-1], s.V)
    np.testing.assert_allclose(curvlib.face_normals(s.V, G), curvlib.face_normals(s.V, s.F), atol=1e-15)  # a cyclic shift: rounding
    # without V there is no outside: consistent already, nothing changes
    np.testing.assert_array_equal(curvlib.oriented_faces(s.F[:, ::-1]), s.F[:, ::-1])


def test_open_component_follows_its_first_face(rng):
    V, F = flat_patch(rng)
    Fs = _scramble(F, rng)
    G = curvlib.oriented_faces(Fs, V)
    N = curvlib.face_normals(V, G)
    np.testing.assert_allclose(N, np.tile(curvlib.face_normals(V, Fs[:1]), (len(F), 1)), atol=1e-15)


def test_components_oriented_independently(rng):
    a, b = curvlib.shapes.icosphere(1), curvlib.shapes.icosphere(2)
    V = np.vstack([a.V, b.V + 5.0, [[9.0, 9, 9]]])       # two spheres and an unreferenced vertex
    F = np.vstack([a.F[:, ::-1], b.F + len(a.V)])         # the first one inward
    G = curvlib.oriented_faces(_scramble(F, rng), V)
    np.testing.assert_allclose(curvlib.face_normals(V, G), curvlib.face_normals(V, np.vstack([a.F, b.F + len(a.V)])), atol=1e-15)


def test_single_faces_and_non_manifold_edges():
    # a triangle soup: every face its own component, unchanged
    F = np.array([[0, 1, 2], [3, 4, 5], [6, 7, 8]])
    np.testing.assert_array_equal(curvlib.oriented_faces(F), F)
    # three pages on edge 0-1: no manifold edge, so three components, unchanged
    F = np.array([[0, 1, 2], [0, 1, 3], [1, 0, 4]])
    np.testing.assert_array_equal(curvlib.oriented_faces(F), F)


def test_deep_bfs_tree_long_strip():
    # a 2 x 401 strip: BFS depth ~ 800, exercises the pointer jumping
    F = curvlib.shapes.grid_faces(2, 401, periodic_u=False, periodic_v=False)
    j, i = np.meshgrid(np.arange(401.0), np.arange(2.0))
    V = np.stack([i.ravel(), j.ravel(), np.zeros(802)], axis=1)   # vertex i * 401 + j at (i, j, 0)
    G = curvlib.oriented_faces(_scramble(F, np.random.default_rng(1)))
    assert curvlib.orientation_consistent(G)
    N = curvlib.face_normals(V, G)
    np.testing.assert_array_equal(N, np.tile(N[:1], (len(F), 1)))
