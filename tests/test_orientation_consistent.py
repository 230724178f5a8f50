"""orientation_consistent and misoriented_edges: detection of faces that disagree with a neighbour."""

import numpy as np

import curvlib
from ._discrete_meshes import tetrahedron


def test_consistent_meshes():
    assert curvlib.orientation_consistent(tetrahedron()[1])
    s = curvlib.shapes.torus(1.0, 0.4, 12)
    assert curvlib.orientation_consistent(s.F)
    bad = curvlib.misoriented_edges(s.F)
    assert bad.edge.shape == (0,) and bad.E.shape == (0, 2) and bad.faces.shape == (0, 2)


def test_one_flipped_face_reports_its_three_edges():
    s = curvlib.shapes.icosphere(1)
    F = s.F.copy()
    F[7] = F[7, [0, 2, 1]]
    assert not curvlib.orientation_consistent(F)
    bad = curvlib.misoriented_edges(F)
    assert len(bad.edge) == 3 and (bad.faces == 7).any(axis=1).all()
    topo = curvlib.edges(F)
    np.testing.assert_array_equal(topo.E[bad.edge], bad.E)
    np.testing.assert_array_equal(np.sort(bad.E.ravel()), np.sort(np.repeat(F[7], 2)))


def test_boundary_and_non_manifold_edges_are_not_reported():
    # three faces on edge 0-1 (any orientation): non-manifold, not checked; all others are boundary
    F = [[0, 1, 2], [0, 1, 3], [1, 0, 4]]
    assert curvlib.orientation_consistent(F)


def test_mobius_strip_is_never_consistent():
    n = 8  # a band of 2n triangles whose ends are glued with a half twist
    top, bot = np.arange(n), np.arange(n, 2 * n)
    i = np.arange(n - 1)
    F = np.concatenate([np.stack([top[i], bot[i], bot[i + 1]], 1), np.stack([top[i], bot[i + 1], top[i + 1]], 1),
                        [[top[n - 1], bot[n - 1], top[0]], [top[n - 1], top[0], bot[0]]]])
    assert not curvlib.orientation_consistent(F)
    assert not curvlib.orientation_consistent(curvlib.oriented_faces(F))
