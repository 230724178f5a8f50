"""curvlib.manifold: non-manifold edges (more than two faces) and vertices (faces not one fan)."""

import numpy as np
import pytest

import curvlib


def test_closed_and_open_meshes_are_manifold():
    s = curvlib.shapes.icosphere(2)
    cap = curvlib.shapes.spherical_cap(3)
    for F, n in ((s.F, len(s.V)), (cap.F, len(cap.V))):
        r = curvlib.manifold(F, n)
        assert r.is_manifold and r.edges.shape == (0, 2) and len(r.vertices) == 0


def test_three_faces_on_an_edge():
    s = curvlib.shapes.icosphere(1)
    e = curvlib.edges(s.F).E[0]
    F = np.vstack([s.F, [e[0], e[1], len(s.V)]])        # a fin on edge e
    r = curvlib.manifold(F, len(s.V) + 1)
    assert not r.is_manifold
    np.testing.assert_array_equal(r.edges, [sorted(e)])
    np.testing.assert_array_equal(r.edge_faces, [3])
    np.testing.assert_array_equal(r.vertices, sorted(e))


def test_bow_tie_and_two_spheres_touching():
    s = curvlib.shapes.icosphere(1)
    n = len(s.V)
    # a second sphere whose vertex 0 is glued to the first sphere's vertex 0: edges stay manifold
    F2 = np.where(s.F == 0, 0, s.F + n)
    r = curvlib.manifold(np.vstack([s.F, F2]), 2 * n)
    assert not r.is_manifold and len(r.edges) == 0
    np.testing.assert_array_equal(r.vertices, [0])
    # unreferenced vertices are not reported
    assert curvlib.manifold(s.F, n + 3).is_manifold


def test_airplane_has_one_nonmanifold_edge():
    examples = pytest.importorskip("pyvista.examples")
    V, F = curvlib.read_mesh(examples.planefile)
    r = curvlib.manifold(F, len(V))
    assert len(r.edges) == 1 and r.edge_faces.tolist() == [3]
    assert set(r.edges[0]) <= set(r.vertices.tolist())
    # the Gauss-Bonnet gap is -(c - 2) pi summed over the non-manifold edges
    chi = curvlib.euler_characteristic(V, F)
    total = curvlib.angle_defect(V, F).sum() + curvlib.boundary_geodesic_curvature(V, F).sum()
    assert abs(total - 2 * np.pi * chi + np.pi * (r.edge_faces - 2).sum()) < 1e-9


def test_errors():
    with pytest.raises(curvlib.MeshError, match="F references vertex 5"):
        curvlib.manifold([[0, 1, 5]], 3)
    r = curvlib.manifold(np.zeros((0, 3), int))
    assert r.is_manifold
