"""Weld coincident vertices: curvlib.merge_vertices."""

from typing import NamedTuple

import numpy as np

from .check_mesh import MeshError, _check_face_array, _check_vertices

__all__ = ["merge_vertices", "MergedVertices"]


class MergedVertices(NamedTuple):
    """Result of :func:`merge_vertices`."""

    #: (k, 3) float64: one vertex per group of coincident input vertices, in order of first occurrence.
    V: np.ndarray
    #: (m, 3) int64: the faces, renumbered (a face may now repeat a vertex: see :func:`clean_mesh`).
    F: np.ndarray
    #: (n,) int64: for every input vertex, its index in the new V (so ``V_new[vertex_map] ~ V_old``).
    vertex_map: np.ndarray


_MIX = (np.uint64(0x9E3779B97F4A7C15), np.uint64(0xC2B2AE3D27D4EB4F), np.uint64(0x165667B19E3779F9))


def _exact_groups(V):
    """For (n, 3) float V: ``(rep, k)``, rep[i] = smallest index with bitwise-equal coordinates (-0.0 == 0.0).

    float32 input (STL's corners) is compared on its own 32-bit patterns,
    anything else as float64. One 64-bit hash per vertex, one sort of the
    hashes (with the index packed in their low bits); rows that share a hash
    are compared exactly, and the runs where a hash collision joined
    different rows are sorted again exactly. ``k`` is the number of
    distinct rows.
    """
    V = np.asarray(V)
    dt, ut = (np.float32, np.uint32) if V.dtype == np.float32 else (np.float64, np.uint64)
    n = len(V)
    C = np.empty((3, n), dt)                                  # coordinate-major: contiguous columns
    np.add(V.T, dt(0.0), out=C)                               # -0.0 + 0.0 == +0.0: one bit pattern for zero
    U = C.view(ut)
    h = np.empty(n, np.uint64)
    b = np.empty(n, np.uint64)
    t = np.empty(n, np.uint64)
    for k in range(3):   # splitmix-style mixing of each coordinate (modulo 2**64), then a polynomial combination
        if ut is np.uint64:
            np.right_shift(U[k], np.uint64(31), out=b)
            b ^= U[k]
            b *= _MIX[k]
        else:
            np.multiply(U[k], _MIX[k], out=b)                 # widened to 64 bits
        np.right_shift(b, np.uint64(29), out=t)
        b ^= t
        if k == 0:
            h[:] = b
        else:
            h *= _MIX[0]
            h += b
    np.right_shift(h, np.uint64(32), out=t)
    h ^= t
    del b, t
    # sort (hash, index) pairs packed in one uint64 (a plain sort is several times faster than an argsort):
    # the top 64 - bits bits of the hash, the index below
    bits = np.uint64(max(1, (n - 1).bit_length()))
    h >>= bits
    h <<= bits
    h |= np.arange(n, dtype=np.uint64)
    h.sort()
    ks = h
    order = (ks & ((np.uint64(1) << bits) - np.uint64(1))).astype(np.int64)
    ks >>= bits
    start = np.empty(n, bool)
    start[:1] = True
    np.not_equal(ks[1:], ks[:-1], out=start[1:])
    del ks, h
    if start.all():
        return np.arange(n), n
    run = np.cumsum(start) - 1
    first = order[start][run]                                 # (hash, index) order: the smallest index of each run
    rep = np.empty(n, np.int64)
    rep[order] = first
    differ = np.zeros(n, bool)                                # a row unlike the previous one within its run
    for k in range(3):
        c = U[k][order]
        differ[1:] |= c[1:] != c[:-1]
    differ[start] = False
    if differ.any():                                          # collisions: different rows, same hash
        members = np.isin(run, run[differ])                   # only the runs with a collision, compared exactly
        idx = order[members]
        _, inv = np.unique(U[:, idx].T, axis=0, return_inverse=True)
        inv = inv.ravel()
        first_of = np.full(int(inv.max()) + 1, n, np.int64)
        np.minimum.at(first_of, inv, idx)
        rep[idx] = first_of[inv]
        return rep, int((rep == np.arange(n)).sum())
    return rep, int(start.sum())


def _groups_within(V, tol):
    """rep[i] = smallest index of the vertices linked to i by chains of distances <= tol."""
    import scipy.sparse as sp
    from scipy.sparse.csgraph import connected_components
    from scipy.spatial import cKDTree

    n = len(V)
    pairs = cKDTree(V).query_pairs(tol, output_type="ndarray")
    if len(pairs) == 0:
        return np.arange(n)
    A = sp.coo_matrix((np.ones(len(pairs)), (pairs[:, 0], pairs[:, 1])), shape=(n, n))
    k, lab = connected_components(A, directed=False)
    first_of = np.full(k, n, np.int64)
    np.minimum.at(first_of, lab, np.arange(n))
    return first_of[lab]


def _renumber(rep):
    """vertex_map from representatives: representatives keep their order."""
    n = len(rep)
    is_rep = rep == np.arange(n)
    new = np.cumsum(is_rep) - 1
    return new[rep], np.flatnonzero(is_rep)


def merge_vertices(V, F, tol=0.0):
    """Weld coincident vertices into one and renumber the faces.

    With ``tol=0`` (default) vertices are merged when their coordinates are
    bitwise equal (``-0.0`` equals ``0.0``): the duplicates that mesh tools
    create when they split a surface at texture seams, normal creases or
    per-face storage (STL). With ``tol > 0``, vertices closer than `tol`
    (Euclidean distance ``<= tol``) are merged, and so, transitively, are
    chains of such vertices; each group keeps the coordinates of its first
    vertex (no averaging).

    Parameters
    ----------
    V : (n, 3) float array
    F : (m, 3) int array
        Faces; repeated vertices are allowed here (this is a cleaning tool).
    tol : float, optional
        Distance below which vertices are merged; 0 (default) merges
        exact duplicates only.

    Returns
    -------
    MergedVertices
        Named tuple ``(V, F, vertex_map)``: the k distinct vertices in
        order of first occurrence, the renumbered faces, and for each input
        vertex its new index. Without duplicates, V and F come back equal
        to the input and ``vertex_map`` is ``arange(n)``. Faces are not
        removed: a face whose corners were merged now repeats a vertex;
        :func:`clean_mesh` also drops those.

    Raises
    ------
    MeshError
        For invalid V (:func:`check_mesh`'s rules), F that is not an (m, 3)
        integer array of indices into V, or a negative or non-finite `tol`.

    See Also
    --------
    clean_mesh, read_mesh

    Notes
    -----
    Exact merging costs one 64-bit hash per vertex and one sort (about
    0.1 s for a million vertices); merging within a tolerance uses a
    k-d tree (:class:`scipy.spatial.cKDTree`).

    Examples
    --------
    A square stored as two separate triangles (six corners, four points):

    >>> import numpy as np, curvlib
    >>> V = np.array([[0., 0, 0], [1, 0, 0], [1, 1, 0], [0, 0, 0], [1, 1, 0], [0, 1, 0]])
    >>> F = np.array([[0, 1, 2], [3, 4, 5]])
    >>> W, G, vmap = curvlib.merge_vertices(V, F)
    >>> len(W), G.tolist(), vmap.tolist()
    (4, [[0, 1, 2], [0, 2, 3]], [0, 1, 2, 0, 2, 3])
    """
    V = _check_vertices(V)
    F = _check_face_array(F)
    if len(F) and F.max() >= len(V):
        f = int(np.flatnonzero((F >= len(V)).any(axis=1))[0])
        raise MeshError(f"F references vertex {int(F[f].max())} (face {f}: {F[f].tolist()}), but V has only {len(V)} vertices")
    try:
        tol = float(tol)
    except (TypeError, ValueError):
        raise MeshError(f"tol must be a non-negative distance; got {tol!r}") from None
    if not (tol >= 0 and np.isfinite(tol)):
        raise MeshError(f"tol must be a non-negative finite distance; got {tol!r}")
    rep = _exact_groups(V)[0] if tol == 0 else _groups_within(V, tol)
    vmap, keep = _renumber(rep)
    if len(keep) == len(V):
        return MergedVertices(V, F, vmap)
    return MergedVertices(V[keep], vmap[F], vmap)
