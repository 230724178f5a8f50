"""Which vertices lie on the boundary of a mesh."""

import numpy as np

from .check_mesh import MeshError
from ._validate import check_face_array
from ._halfedge import edge_counts

__all__ = ["boundary_vertices", "boundary_edge_count"]


def boundary_edge_count(F, n):
    """Number of boundary edges (edges used by exactly one face) at each vertex.

    Parameters
    ----------
    F : (m, 3) int array
        Triangles.
    n : int
        Number of vertices (length of the result).

    Returns
    -------
    b : (n,) int64 ndarray
        2 at an ordinary boundary vertex, 0 in the interior, 4 or more where
        several boundary curves pass through one vertex.

    Examples
    --------
    >>> import curvlib
    >>> curvlib.boundary_edge_count([[0, 1, 2], [0, 2, 3]], 4).tolist()
    [2, 2, 2, 2]
    """
    F = check_face_array(F)
    if len(F) and F.max() >= n:
        f = int(np.flatnonzero((F >= n).any(axis=1))[0])
        raise MeshError(f"F references vertex {int(F[f].max())} (face {f}: {F[f].tolist()}), but n = {n} vertices")
    if F.size == 0:
        return np.zeros(n, dtype=np.int64)
    E, count, _ = edge_counts(F.astype(np.int64, copy=False))
    E = E[count == 1]
    return np.bincount(E.ravel(), minlength=n).astype(np.int64)


def boundary_vertices(F, n):
    """Boolean mask of the vertices that lie on a boundary edge.

    A boundary edge is an edge used by exactly one face.

    Parameters
    ----------
    F : (m, 3) int array
        Triangles.
    n : int
        Number of vertices (length of the mask).

    Returns
    -------
    mask : (n,) bool ndarray

    Examples
    --------
    >>> import curvlib
    >>> F = [[0, 1, 2], [0, 2, 3], [0, 3, 4], [0, 4, 1]]  # a fan around vertex 0
    >>> curvlib.boundary_vertices(F, 5).tolist()
    [False, True, True, True, True]
    """
    return boundary_edge_count(F, n) > 0
