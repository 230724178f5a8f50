"""Integrated dihedral (edge) mean curvature at the vertices, on half-edges (private).

``sum over the edges e at v of l_e theta_e / 4`` (``mean_curvature(method="dihedral")``),
without a unique-edge table: every face gives each of its three half-edges the
angle between its own normal and the normal of the face across
(:func:`curvlib._halfedge.dihedral_block`), and ``l theta / 8`` to each end
point; the two half-edges of an edge see the same angle to the last bit, so
the sums equal those over :func:`curvlib.dihedral_angles`. Edges without an
angle there (boundary, non-manifold, inconsistently oriented, next to a
degenerate face) have no twin or no normal here, and contribute 0.
"""

import numpy as np

from ._cm import blocks
from ._halfedge import dihedral_block, twins
from ._normals import unit_face_normals

BLOCK = 1 << 14
"""Faces per block."""


def dihedral_hint(VT, FT, n):
    """(n,) integrated dihedral mean curvature of a checked mesh (`VT`, `FT`: coordinate-major copies)."""
    m = FT.shape[1]
    twin = twins(FT, n)[0]
    nf, _ = unit_face_normals(VT, FT)  # 0 on degenerate faces (as face_normals)
    fok = (nf[0] != 0) | (nf[1] != 0) | (nf[2] != 0)
    corner = np.empty((3, m))
    for s in blocks(m, BLOCK):
        _, lengths, angles = dihedral_block(VT, FT, nf, fok, twin, s)
        w = [lengths[i] * angles[i] / 8.0 for i in range(3)]
        # corner j is an end of half-edges j+1 and j+2 (half-edge i runs from corner i+1 to i+2)
        for j in range(3):
            np.add(w[(j + 1) % 3], w[(j + 2) % 3], out=corner[j, s])
    return np.bincount(FT.ravel(), weights=corner.ravel(), minlength=n)
