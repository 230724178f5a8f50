"""Non-manifold edges and vertices of a triangle mesh."""

from typing import NamedTuple

import numpy as np

from ._validate import check_face_array
from ._halfedge import edge_face_pairs
from .edges import edges

__all__ = ["Manifold", "manifold"]


class Manifold(NamedTuple):
    """Result of :func:`manifold`."""

    is_manifold: bool
    """True when there is no non-manifold edge and no non-manifold vertex."""
    edges: np.ndarray
    """(k, 2) int64: the edges used by more than two faces (``edges[:, 0] < edges[:, 1]``)."""
    edge_faces: np.ndarray
    """(k,) int64: how many faces use each of those edges (3 or more)."""
    vertices: np.ndarray
    """(j,) int64: the vertices whose faces do not form a single fan (sorted)."""


def manifold(F, n=None):
    """Find the non-manifold edges and vertices of a triangle mesh.

    An edge is non-manifold when more than two faces use it. A vertex is
    non-manifold when its faces do not form one fan: walking from face to
    face across the edges at the vertex that have exactly two faces does not
    reach all of them. That is the case at a "bow tie" (two cones touching
    at a vertex) and at the end points of every non-manifold edge.
    Unreferenced vertices are not reported (they have no faces). Only the
    connectivity is used.

    Parameters
    ----------
    F : (m, 3) int array
        Triangles.
    n : int, optional
        Number of vertices (to validate the indices); default ``F.max() + 1``.

    Returns
    -------
    Manifold
        Named tuple ``(is_manifold, edges, edge_faces, vertices)``.

    Notes
    -----
    Why it matters: on a non-manifold mesh the discrete Gauss-Bonnet
    identity (angle defect plus boundary turning equals ``2 pi chi``) does
    not hold; an edge with ``c`` faces shifts the sum by ``-(c - 2) pi``
    (the Euler characteristic counts the edge once, the angles of all its
    faces). Curvature estimators still run, each face seeing its own
    neighbours, but the values at non-manifold vertices mix sheets that
    meet there.

    The fans are the connected components of a graph on the corners: the
    two corners at each end of an edge with two faces are joined
    (:func:`curvlib._halfedge.edge_face_pairs`).

    Examples
    --------
    >>> import curvlib
    >>> F = [[0, 1, 2], [1, 0, 3], [0, 1, 4]]              # edge 0-1 has three faces
    >>> r = curvlib.manifold(F)
    >>> r.is_manifold, r.edges.tolist(), r.edge_faces.tolist(), r.vertices.tolist()
    (False, [[0, 1]], [3], [0, 1])
    >>> bow_tie = [[0, 1, 2], [0, 3, 4]]                   # two triangles sharing vertex 0 only
    >>> curvlib.manifold(bow_tie).vertices.tolist()
    [0]
    >>> s = curvlib.shapes.icosphere(2)
    >>> curvlib.manifold(s.F, len(s.V)).is_manifold
    True
    """
    import scipy.sparse as sp
    from scipy.sparse.csgraph import connected_components

    F = check_face_array(F, n)
    m = len(F)
    if m == 0:
        z = np.zeros(0, np.int64)
        return Manifold(True, np.zeros((0, 2), np.int64), z, z.copy())
    topo = edges(F)
    bad = topo.count > 2
    # corners (node 3 f + j) at the same vertex are joined across every edge with exactly two faces
    _, f1, i1, f2, i2, _ = edge_face_pairs(F, topo)
    a1, b1 = 3 * f1 + (i1 + 1) % 3, 3 * f1 + (i1 + 2) % 3       # the edge's two corners in face f1
    p2, q2 = 3 * f2 + (i2 + 1) % 3, 3 * f2 + (i2 + 2) % 3
    flat = F.ravel()
    same = flat[a1] == flat[p2]
    a2, b2 = np.where(same, p2, q2), np.where(same, q2, p2)
    rows = np.concatenate([a1, b1])
    cols = np.concatenate([a2, b2])
    graph = sp.coo_matrix((np.ones(len(rows), np.int8), (rows, cols)), shape=(3 * m, 3 * m))
    _, label = connected_components(graph, directed=False)
    # one (vertex, corner fan) pair per fan, as one int64 key: np.unique on rows (axis=0) is about 20x slower
    keys = np.unique(flat.astype(np.int64) * (3 * m) + label)
    fans = np.bincount(keys // (3 * m))
    vertices = np.flatnonzero(fans > 1).astype(np.int64)
    return Manifold(bool(not bad.any() and len(vertices) == 0), topo.E[bad], topo.count[bad], vertices)
