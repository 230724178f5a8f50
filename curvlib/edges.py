"""Unique undirected edges of a triangle mesh and how faces use them."""

from typing import NamedTuple

import numpy as np
import scipy.sparse as sp

from ._validate import check_face_array

__all__ = ["edges", "EdgeTopology"]


class EdgeTopology(NamedTuple):
    """Result of :func:`edges`."""

    E: np.ndarray
    """(k, 2) int64: unique undirected edges, ``E[:, 0] < E[:, 1]``, sorted."""
    face_edge: np.ndarray
    """(m, 3) int64: ``face_edge[f, i]`` indexes the edge of face f opposite corner i."""
    count: np.ndarray
    """(k,) int64: number of faces using each edge (1 = boundary, 2 = interior, >2 = non-manifold)."""


def edges(F):
    """Unique undirected edges of a triangle mesh, with face incidence.

    Parameters
    ----------
    F : (m, 3) int array
        Triangles (validated for shape and dtype, not against a vertex count).

    Returns
    -------
    EdgeTopology
        Named tuple ``(E, face_edge, count)``; see :class:`EdgeTopology`.

    Examples
    --------
    >>> import curvlib
    >>> topo = curvlib.edges([[0, 1, 2], [0, 2, 3]])
    >>> topo.E.tolist()
    [[0, 1], [0, 2], [0, 3], [1, 2], [2, 3]]
    >>> topo.count.tolist()   # the diagonal 0-2 is shared
    [1, 2, 1, 1, 1]
    """
    F = check_face_array(F)
    n = int(F.max()) + 1 if F.size else 1
    if F.size == 0:
        return EdgeTopology(np.zeros((0, 2), np.int64), np.zeros(F.shape, np.int64), np.zeros(0, np.int64))
    # edge opposite corner i joins corners i+1 and i+2
    tail, head = F[:, [1, 2, 0]].ravel(), F[:, [2, 0, 1]].ravel()
    lo, hi = np.minimum(tail, head), np.maximum(tail, head)
    # unique (lo, hi) pairs through a CSR matrix (a counting sort by row, then tiny
    # per-row sorts; several times faster than np.unique on int64 keys), same order
    A = sp.csr_matrix((np.ones(len(lo), dtype=np.int64), (lo, hi)), shape=(n, n))
    A.sum_duplicates()
    count = A.data.astype(np.int64)
    E = np.empty((len(count), 2), dtype=np.int64)
    E[:, 0] = np.repeat(np.arange(n), np.diff(A.indptr))
    E[:, 1] = A.indices
    A.data = np.arange(len(count), dtype=np.int64)
    face_edge = np.asarray(A[lo, hi], dtype=np.int64).reshape(F.shape)
    return EdgeTopology(E, face_edge, count)
