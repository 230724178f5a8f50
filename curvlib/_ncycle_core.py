"""The normal-cycle tensor in blocks of faces, on half-edges (private).

No unique-edge table is needed for the per-face sums: every face adds, for
each of its three half-edges, its half ``beta d d^T / (2 l)`` of the edge
tensor, computed from its own edge vector and the normal of the face across
(its *twin*; edges without a twin have no angle). The dihedral angle seen
from either face of an edge is the same number (the cross product and the
edge vector both change sign), so each face's share equals that of
:func:`curvlib.dihedral_angles` on the unique edges. Twins are found with two counting sorts (scipy's CSR construction)
instead of a comparison sort, so the cost does not depend on the vertex order.
The per-face work runs on blocks of faces in the coordinate-major layout, as
in :mod:`curvlib._rusink_core`.
"""

import numpy as np
import scipy.sparse as sp

from ._normals import vertex_normals_cm
from ._rusink_core import _blocks, _cross, _dot, _edges


def halfedge_twins(FT, n):
    """Twins of the half-edges, and the unique edges.

    Half-edge ``h = i m + f`` (corner-major) of face f is opposite corner i
    and runs from ``F[f, i+1]`` to ``F[f, i+2]``; `FT` is the (3, m)
    transposed faces. Returns ``(twin, lo, hi)``: the (3, m) face of the
    other half-edge of h's edge where the edge has exactly two half-edges
    running opposite ways (consistently oriented faces), else -1 (boundary,
    non-manifold and misoriented edges); and the unique undirected edges
    ``lo < hi``, sorted.
    """
    m = FT.shape[1]
    it = np.int32 if max(n, 3 * m) < 2**31 - 1 else np.int64
    F32 = FT.astype(it)
    tail = F32[[1, 2, 0]].ravel()
    head = F32[[2, 0, 1]].ravel()
    lo = np.minimum(tail, head)
    hi = np.maximum(tail, head)
    hid = np.arange(3 * m, dtype=it)
    # counting sort by lo (stable), then the short rows sorted by hi
    P = sp.csr_matrix((hi, (lo, hid)), shape=(n, 3 * m))
    Q = sp.csr_matrix((P.indices, P.data, P.indptr), shape=(n, n))
    Q.sort_indices()
    order, col, indptr = Q.data, Q.indices, Q.indptr
    k = len(order)
    new = np.empty(k, dtype=bool)
    new[0] = True
    np.not_equal(col[1:], col[:-1], out=new[1:])
    new[indptr[:-1][np.diff(indptr) > 0]] = True
    starts = np.flatnonzero(new)
    gcount = np.diff(np.append(starts, k))
    twin = np.full(3 * m, -1, dtype=it)
    pair = starts[gcount == 2]
    a, b = order[pair], order[pair + 1]
    keep = tail[a] != tail[b]  # misoriented pairs (the same direction twice) get no twin
    a, b = a[keep], b[keep]
    twin[a], twin[b] = b % m, a % m
    row = np.repeat(np.arange(n, dtype=it), np.diff(indptr))
    return twin.reshape(3, m), row[starts], col[starts]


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
    for s in _blocks(m):
        e = _edges(VT, FT, s)
        no = (nfT[0, s], nfT[1, s], nfT[2, s])
        acc = []
        for i in range(3):
            d = e[i]
            gf = twin[i, s]                     # -1 (no twin) gathers the last face: masked
            valid = (gf >= 0) & fok[s] & fok[gf]
            nt = (nfT[0][gf], nfT[1][gf], nfT[2][gf])
            y = _dot(_cross(no, nt), d)
            l = np.sqrt(_dot(d, d))
            x = _dot(no, nt)
            x *= l
            theta = np.where(valid, np.arctan2(y, x), 0.0)
            sc = theta / (np.where(l > 0, l, 1.0) * 2.0)  # an edge with an angle has two faces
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
