"""The normal-cycle tensor in blocks of faces, on half-edges (private).

No unique-edge table is needed for the per-face sums: every face adds, for
each of its three half-edges, its half ``beta d d^T / (2 l)`` of the edge
tensor, computed from its own edge vector and the normal of the face across
(its twin, :func:`curvlib._halfedge.twins`; edges without a twin have no
angle). The dihedral angle seen from either face of an edge is the same
number, so each face's share equals that of :func:`curvlib.dihedral_angles`
on the unique edges. The per-face work runs on blocks of :data:`BLOCK` faces
in the coordinate-major layout of :mod:`curvlib._cm`; the face shares are
summed over the neighbourhoods by :mod:`curvlib._neighbourhoods`.
"""

import numpy as np

from ._cm import blocks, dot
from ._halfedge import dihedral_block, twins
from ._neighbourhoods import ball_face_sums, star_sums
from ._normals import vertex_normals_cm
from ._tensor_frames import principal_from_tensor, tangent_frames_cm

BLOCK = 1 << 14
"""Faces per block of :func:`face_tensors`."""


def normal_cycle(V, F, rings, radius):
    """``(kmin, kmax, dmin, dmax, valid)`` of :func:`curvlib.normal_cycle_curvature` on a checked mesh.

    `rings` (checked) is used when `radius` is None. Steps: half-edge twins,
    unit face normals and area-weighted vertex normals (one pass), each
    face's share of the edge tensors and its area, their sums over the
    neighbourhoods, then ``tr(T) I - T`` restricted to the vertex tangent
    planes and its eigen-decomposition.
    """
    n = len(V)
    VT, FT = np.ascontiguousarray(V.T), np.ascontiguousarray(F.T)
    twin, lo, hi = twins(FT, n)
    NT, nfT, cn0 = vertex_normals_cm(VT, FT, n, "area", faces=True)
    Tf = face_tensors(VT, FT, nfT, cn0, twin)     # (m, 7): each face's tensor share (6) and area
    if radius is None:
        S = star_sums(F, n, rings, Tf, edges=(lo, hi))    # (7, n): their sums over the neighbourhoods
    else:
        S = ball_face_sums(V, F, radius, Tf)
    Av = S[6]
    valid = (Av > 0) & (np.sqrt(dot(NT, NT)) > 0.5)
    Tv = S[:6] / np.where(valid, Av, 1.0)
    T1, T2 = tangent_frames_cm(NT)
    xx, xy, xz, yy, yz, zz = Tv
    rows = ((xx, xy, xz), (xy, yy, yz), (xz, yz, zz))
    MT1 = [r[0] * T1[0] + r[1] * T1[1] + r[2] * T1[2] for r in rows]
    MT2 = [r[0] * T2[0] + r[1] * T2[1] + r[2] * T2[2] for r in rows]
    a = dot(T1, MT1)
    b = dot(T2, MT1)
    c = dot(T2, MT2)
    kmin, kmax, dmin, dmax = principal_from_tensor(c, -b, a, T1.T, T2.T)   # tr(T) I - T
    return kmin, kmax, dmin, dmax, valid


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
