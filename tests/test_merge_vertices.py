"""merge_vertices: exact and tolerance welding, index maps; the triangle-soup MeshWarning of curvature()."""

import warnings

import numpy as np
import pytest

import curvlib
from curvlib import MeshError


def _soup(s):
    return s.V[s.F].reshape(-1, 3), np.arange(3 * len(s.F)).reshape(-1, 3)


def test_soup_welds_back_to_the_mesh():
    s = curvlib.shapes.icosphere(2)
    V, F = _soup(s)
    W, G, vmap = curvlib.merge_vertices(V, F)
    assert len(W) == len(s.V)
    np.testing.assert_array_equal(W[G], V[F])            # same triangles, same corner order
    np.testing.assert_array_equal(W[vmap], V)           # the map sends each old vertex onto its copy
    _, first = np.unique(s.F.ravel(), return_index=True)
    np.testing.assert_array_equal(W, s.V[s.F.ravel()[np.sort(first)]])   # order of first occurrence


def test_no_duplicates_is_the_identity_and_negative_zero_merges():
    s = curvlib.shapes.icosphere(1)
    W, G, vmap = curvlib.merge_vertices(s.V, s.F)
    assert W is not None and (W == s.V).all() and (G == s.F).all() and (vmap == np.arange(len(s.V))).all()
    V = np.array([[0.0, 0, 0], [-0.0, 0, 0], [1, 0, 0]])
    assert curvlib.merge_vertices(V, [[0, 1, 2]]).vertex_map.tolist() == [0, 0, 1]


def test_hash_collisions_fall_back_to_exact_comparison(monkeypatch):
    import importlib

    welding = importlib.import_module("curvlib._welding")   # the kernel of merge_vertices

    monkeypatch.setattr(welding, "MIX", (np.uint64(0), np.uint64(0), np.uint64(0)))   # every row hashes to 0
    V = np.array([[0.0, 0, 0], [1, 0, 0], [0, 0, 0], [0, 1, 0], [1, 0, 0]])
    assert curvlib.merge_vertices(V, [[0, 1, 3]]).vertex_map.tolist() == [0, 1, 0, 2, 1]


def test_tolerance_merges_near_points_transitively():
    V = np.array([[0.0, 0, 0], [1e-7, 0, 0], [2e-7, 0, 0], [1, 0, 0], [0, 1, 0]])
    assert curvlib.merge_vertices(V, [[0, 3, 4]], tol=0).vertex_map.tolist() == [0, 1, 2, 3, 4]
    W, _, vmap = curvlib.merge_vertices(V, [[0, 3, 4]], tol=1.5e-7)
    assert vmap.tolist() == [0, 0, 0, 1, 2] and (W[0] == 0).all()   # a chain, first coordinates kept


def test_errors():
    with pytest.raises(MeshError, match=r"tol must be a non-negative finite distance; got -1"):
        curvlib.merge_vertices(np.eye(3), [[0, 1, 2]], tol=-1)
    with pytest.raises(MeshError, match=r"F references vertex 3 \(face 0: \[0, 1, 3\]\), but V has only 3 vertices"):
        curvlib.merge_vertices(np.eye(3), [[0, 1, 3]])
    with pytest.raises(MeshError, match=r"V must have shape \(n, 3\)"):
        curvlib.merge_vertices(np.eye(2), [[0, 1, 1]])


def test_exact_merge_on_a_large_input():
    # its speed is measured in benchmarks/io_benchmark.py (the welded STL rows), not asserted here
    rng = np.random.default_rng(1)
    V = rng.random((500_000, 3))
    V = np.r_[V, V[:100_000]]
    W, _, vmap = curvlib.merge_vertices(V, np.zeros((0, 3), int))
    assert len(W) == 500_000 and (vmap[500_000:] == np.arange(100_000)).all()


# ---- triangle soups warn in curvature() ----------------------------------------------------------

@pytest.mark.parametrize("method", curvlib.METHODS)
def test_curvature_warns_on_a_triangle_soup(method):
    s = curvlib.shapes.icosphere(2)
    with warnings.catch_warnings():
        warnings.simplefilter("ignore", RuntimeWarning)
        with pytest.warns(curvlib.MeshWarning, match=r"100% of the edges are boundary edges and 100% of their vertices "
                                                     r"have an exactly coincident twin: a triangle soup"):
            try:
                curvlib.curvature(*_soup(s), method=method)
            except MeshError:
                pass   # some estimators cannot work on separate triangles at all; the warning came first


def test_no_warning_on_ordinary_meshes_with_boundary_or_unused_vertices():
    grid = curvlib.shapes.icosphere(2)
    keep = grid.F[grid.V[grid.F].mean(axis=1)[:, 2] > 0.3]          # a cap: open, with unused vertices
    with warnings.catch_warnings():
        warnings.simplefilter("error", curvlib.MeshWarning)
        curvlib.curvature(grid.V, keep, method="cotan")
        V = np.array([[0.0, 0, 0], [1, 0, 0], [0, 1, 0], [5, 5, 5], [6, 6, 6]])
        curvlib.curvature(V, [[0, 1, 2]], method="cotan")           # all boundary, but no coincident twins


def test_soup_check_counts_no_edges_on_closed_meshes(monkeypatch):
    import curvlib._mesh_warning as mw

    calls = []
    real = mw.soup_fraction
    monkeypatch.setattr(mw, "soup_fraction", lambda V, F: calls.append(1) or real(V, F))
    s = curvlib.shapes.icosphere(6)        # 40962 vertices < 81920 faces: the constant-time precheck returns
    mw.warn_if_soup(s.V, s.F)
    assert calls == []                     # no edge was counted
    soup = s.V[s.F[:100]].reshape(-1, 3), np.arange(300).reshape(-1, 3)
    with pytest.warns(curvlib.MeshWarning):
        mw.warn_if_soup(*soup)             # more vertices than faces: now the edges are counted
    assert calls == [1]
