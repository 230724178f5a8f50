"""Unique undirected edges of a triangle mesh and how faces use them."""

from typing import NamedTuple

import numpy as np

from .check_mesh import _check_face_array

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
    F = _check_face_array(F)
    # edge opposite corner i joins corners i+1 and i+2
    half = np.stack([np.roll(F, -1, axis=1), np.roll(F, -2, axis=1)], axis=2).reshape(-1, 2)
    lo, hi = half.min(axis=1), half.max(axis=1)
    n = int(F.max()) + 1 if F.size else 1
    keys, inverse, count = np.unique(lo * n + hi, return_inverse=True, return_counts=True)
    E = np.stack([keys // n, keys % n], axis=1)
    return EdgeTopology(E, inverse.reshape(F.shape).astype(np.int64), count.astype(np.int64))
