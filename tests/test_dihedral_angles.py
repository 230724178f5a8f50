"""dihedral_angles: signed bending angles per unique edge; 0 where undefined."""

import numpy as np

import curvlib
from ._discrete_meshes import bumpy_sphere, flat_patch, rng_fixture, tetrahedron  # noqa: F401 (fixture)


def test_tetrahedron_all_convex():
    V, F = tetrahedron()
    # interior dihedral angle arccos(1/3); the normal turns by pi - arccos(1/3) at every edge
    np.testing.assert_allclose(curvlib.dihedral_angles(V, F), np.pi - np.arccos(1 / 3), rtol=1e-14)
    np.testing.assert_allclose(curvlib.dihedral_angles(V, F[:, ::-1]), -(np.pi - np.arccos(1 / 3)), rtol=1e-14)


def test_hinge_sign_ridge_and_valley():
    t = 0.3
    # faces on either side of the x-axis; vertex 3 bent down (ridge, convex for +z normals) or up (valley)
    for z, sign in ((-1.0, 1.0), (1.0, -1.0)):
        V = np.array([[0.0, 0, 0], [1, 0, 0], [0.5, 1, 0], [0.5, -np.cos(t), z * np.sin(t)]])
        F = [[0, 1, 2], [1, 0, 3]]
        theta = curvlib.dihedral_angles(V, F)
        E = curvlib.edges(F).E
        k = np.flatnonzero((E == [0, 1]).all(axis=1))[0]
        np.testing.assert_allclose(theta[k], sign * t, rtol=1e-14)
        assert np.count_nonzero(theta) == 1      # the four boundary edges are 0


def test_flat_patch_zero(rng):
    V, F = flat_patch(rng)
    np.testing.assert_array_equal(curvlib.dihedral_angles(V, F), 0)


def test_aligned_with_edges_and_invariant(rng):
    V, F = bumpy_sphere(rng)
    theta = curvlib.dihedral_angles(V, F)
    assert theta.shape == (len(curvlib.edges(F).E),)
    for s in (1e-8, 1e8):   # angles have no unit; measured 2e-15
        np.testing.assert_allclose(curvlib.dihedral_angles(s * V + 1 * s, F), theta, atol=1e-12)


def test_non_manifold_misoriented_and_degenerate_edges_are_zero():
    V = np.array([[0.0, 0, 0], [1, 0, 0], [0.5, 1, 0], [0.5, -1, 0.3], [0.5, -1, -0.4],
                  [3, 0, 0], [4, 0, 0], [3.5, 1, 0], [3.5, -1, 0.5],
                  [6, 0, 0], [7, 0, 0], [8, 0, 0], [6.5, -1, 0.2]])
    F = np.array([[0, 1, 2], [1, 0, 3], [1, 0, 4],          # edge 0-1 used by 3 faces
                  [5, 6, 7], [5, 6, 8],                     # edge 5-6 traversed the same way twice
                  [9, 10, 11], [10, 9, 12]])                # edge 9-10 next to a collinear face
    theta = curvlib.dihedral_angles(V, F)
    assert np.isfinite(theta).all()
    np.testing.assert_array_equal(theta, 0)
