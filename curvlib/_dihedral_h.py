"""Integrated dihedral (edge) mean curvature at the vertices, on half-edges (private).

``sum over the edges e at v of l_e theta_e / 4`` (``mean_curvature(method="dihedral")``),
without a unique-edge table: every face gives each of its three half-edges the
angle between its own normal and the normal of the face across (the half-edge's
twin, found by two counting sorts in :func:`curvlib._ncycle_core.halfedge_twins`),
and ``l theta / 8`` to each end point; the two half-edges of an edge see the
same angle to the last bit (both the cross product and the edge vector change
sign), so the sums equal those over :func:`curvlib.dihedral_angles`. Edges
without an angle there (boundary, non-manifold, inconsistently oriented, next
to a degenerate face) have no twin or no normal here, and contribute 0.
"""

import numpy as np

from . import _tol
from ._ncycle_core import halfedge_twins
from ._rusink_core import _blocks, _cross, _dot, _edges


def dihedral_hint(VT, FT, n):
    """(n,) integrated dihedral mean curvature of a checked mesh (`VT`, `FT`: coordinate-major copies)."""
    m = FT.shape[1]
    twin = halfedge_twins(FT, n)[0]
    nf = np.empty((3, m))  # unit face normals, 0 on degenerate faces (as face_normals)
    for s in _blocks(m):
        e = _edges(VT, FT, s)
        c = _cross(e[1], e[2])  # (v1 - v0) x (v2 - v0)
        cn = np.sqrt(_dot(c, c))
        ok = cn > _tol.DEGENERATE * np.maximum(np.maximum(_dot(e[0], e[0]), _dot(e[1], e[1])), _dot(e[2], e[2]))
        scale = np.where(ok, 1.0 / np.where(ok, cn, 1.0), 0.0)
        for k in range(3):
            nf[k, s] = c[k] * scale
    fok = (nf[0] != 0) | (nf[1] != 0) | (nf[2] != 0)
    corner = np.empty((3, m))
    for s in _blocks(m):
        e = _edges(VT, FT, s)
        own = (nf[0, s], nf[1, s], nf[2, s])
        w = []
        for i in range(3):  # half-edge i runs from corner i+1 to corner i+2 along e_i
            gf = twin[i, s]  # -1 (no twin) gathers the last face: masked below
            across = (nf[0][gf], nf[1][gf], nf[2][gf])
            d = e[i]
            length = np.sqrt(_dot(d, d))
            y = _dot(_cross(own, across), d)
            x = _dot(own, across)
            x *= length
            theta = np.where((gf >= 0) & fok[s] & fok[gf], np.arctan2(y, x), 0.0)
            w.append(length * theta / 8.0)
        # corner j is an end of half-edges j+1 and j+2
        for j in range(3):
            np.add(w[(j + 1) % 3], w[(j + 2) % 3], out=corner[j, s])
    return np.bincount(FT.ravel(), weights=corner.ravel(), minlength=n)
