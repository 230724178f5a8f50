"""Welding vertices: groups of coincident or nearby vertices and the renumbering (private toolkit).

The kernels of :func:`curvlib.merge_vertices`, shared with the readers
(:func:`curvlib.read_mesh`, :func:`curvlib.as_mesh`) and the soup warning.
"""

import numpy as np

from ._validate import MeshError

__all__ = ["check_tolerance", "exact_groups", "groups_within", "renumber", "weld"]

MIX = (np.uint64(0x9E3779B97F4A7C15), np.uint64(0xC2B2AE3D27D4EB4F), np.uint64(0x165667B19E3779F9))


def exact_groups(V):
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
            b *= MIX[k]
        else:
            np.multiply(U[k], MIX[k], out=b)                 # widened to 64 bits
        np.right_shift(b, np.uint64(29), out=t)
        b ^= t
        if k == 0:
            h[:] = b
        else:
            h *= MIX[0]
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


def groups_within(V, tol):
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


def renumber(rep):
    """``(vertex_map, keep)`` from representatives `rep`: the representatives `keep` keep their order."""
    n = len(rep)
    is_rep = rep == np.arange(n)
    new = np.cumsum(is_rep) - 1
    return new[rep], np.flatnonzero(is_rep)


def check_tolerance(tol):
    """The welding distance `tol` as a float, or a MeshError unless it is non-negative and finite."""
    try:
        tol = float(tol)
    except (TypeError, ValueError):
        raise MeshError(f"tol must be a non-negative distance; got {tol!r}") from None
    if not (tol >= 0 and np.isfinite(tol)):
        raise MeshError(f"tol must be a non-negative finite distance; got {tol!r}")
    return tol


def weld(V, F, tol):
    """``(V, F, vertex_map)`` with the vertices within `tol` (exact duplicates for 0) welded; inputs checked."""
    rep = exact_groups(V)[0] if tol == 0 else groups_within(V, tol)
    vmap, keep = renumber(rep)
    if len(keep) == len(V):
        return V, F, vmap
    return V[keep], vmap[F], vmap
