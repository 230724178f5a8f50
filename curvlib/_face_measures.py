"""Per-face measures of a checked mesh: unit normals, areas, edge lengths (private toolkit).

The unchecked kernels of :func:`curvlib.face_normals`, :func:`curvlib.face_areas`
and :func:`curvlib.edge_lengths`, for functions that have validated the mesh
already and build on these measures.
"""

import numpy as np

from . import _tol

__all__ = ["areas", "normals", "opposite_lengths"]


def normals(cs):
    """(m, 3) unit face normals from the mesh's :class:`curvlib._corners.Corners`; zero rows on degenerate faces."""
    c = cs.cross[:, 0].T  # (v1 - v0) x (v2 - v0), the cross product at corner 0
    norm = cs.cross_norm[0]
    bad = _tol.degenerate(norm, cs.a2.max(axis=0))
    N = np.zeros(c.shape)
    good = ~bad
    N[good] = c[good] / norm[good, None]
    return N


def areas(V, F):
    """(m,) triangle areas ``|(v1 - v0) x (v2 - v0)| / 2`` of a checked mesh."""
    P = V[F]
    return 0.5 * np.linalg.norm(np.cross(P[:, 1] - P[:, 0], P[:, 2] - P[:, 0]), axis=1)


def opposite_lengths(V, F, squared=False):
    """(m, 3) length (or squared length) of the edge opposite each corner, ``|V[F[f, i+1]] - V[F[f, i+2]]|``."""
    P = V[F]
    d = np.roll(P, -2, axis=1) - np.roll(P, -1, axis=1)
    l_sq = np.einsum("fij,fij->fi", d, d)
    return l_sq if squared else np.sqrt(l_sq)
