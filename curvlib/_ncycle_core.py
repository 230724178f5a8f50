"""The normal-cycle tensor in blocks of faces, on half-edges (private).

No unique-edge table is needed for the per-face sums: every face adds, for
each of its three half-edges, its half ``beta d d^T / (2 l)`` of the edge
tensor, computed from its own edge vector and the normal of the face across
(its twin, :func:`curvlib._halfedge.twins`; edges without a twin have no
angle). The dihedral angle seen from either face of an edge is the same
number, so each face's share equals that of :func:`curvlib.dihedral_angles`
on the unique edges. The per-face work runs on blocks of :data:`BLOCK` faces
in the coordinate-major layout of :mod:`curvlib._cm`.
"""

import numpy as np

from ._cm import blocks
from ._halfedge import dihedral_block
from ._normals import vertex_normals_cm

BLOCK = 1 << 14
"""Faces per block of :func:`face_tensors`."""


def face_normals_and_area_normals(VT, FT, n):
    """Unit face normals (3, m) (0 on degenerate faces), twice the face areas (m,), and the
    area-weighted unit vertex normals (3, n) of ``vertex_normals(V, F, "area")``, from
    :func:`curvlib._normals.vertex_normals_cm` in one pass.
    """
    NT, nfT, cn0 = vertex_normals_cm(VT, FT, n, "area", faces=True)
    return nfT, cn0, NT


def face_tensors(VT, FT, nfT, cn0, twin):
    """(m, 7): each face's share ``sum_i beta_i d_i d_i^T / (2 l_i)`` of its edges'
    tensors (xx, xy, xz, yy, yz, zz) and its area.

    beta is 0 on boundary and non-manifold edges, on edges whose faces are
    inconsistently oriented, and next to degenerate faces (as
    :func:`curvlib.dihedral_angles`).
    """
    m = FT.shape[1]
    Tf = np.empty((m, 7))
    fok = (nfT[0] != 0) | (nfT[1] != 0) | (nfT[2] != 0)
    for s in blocks(m, BLOCK):
        e, lengths, angles = dihedral_block(VT, FT, nfT, fok, twin, s)
        acc = []
        for i in range(3):
            d, length = e[i], lengths[i]
            sc = angles[i] / (np.where(length > 0, length, 1.0) * 2.0)  # an edge with an angle has two faces
            for k, (a, b) in enumerate(((0, 0), (0, 1), (0, 2), (1, 1), (1, 2), (2, 2))):
                t = d[a] * d[b]
                t *= sc
                if i == 0:
                    acc.append(t)
                else:
                    acc[k] += t
        for k in range(6):
            Tf[s, k] = acc[k]
        Tf[s, 6] = 0.5 * cn0[s]
    return Tf
