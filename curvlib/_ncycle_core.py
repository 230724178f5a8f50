"""The normal-cycle tensor in blocks of faces, on half-edges (private).

No unique-edge table is needed for the per-face sums: every face adds, for
each of its three half-edges, the edge tensor ``beta d d^T / (l count)``
computed from its own edge vector and the normal of the face across (its
*twin*). The dihedral angle seen from either face of an edge is the same
number (the cross product and the edge vector both change sign), so each
face's share equals that of :func:`curvlib.dihedral_angles` on the unique
edges. Twins are found with two counting sorts (scipy's CSR construction)
instead of a comparison sort, so the cost does not depend on the vertex order.
The per-face work runs on blocks of faces in the coordinate-major layout, as
in :mod:`curvlib._rusink_core`.
"""

import numpy as np
import scipy.sparse as sp

from . import _tol
from ._rusink_core import _blocks, _cross, _dot, _edges


def halfedge_twins(F, n):
    """Twins and edge counts of the half-edges, and the unique edges.

    Half-edge ``h = 3 f + i`` of face f is opposite corner i and runs from
    ``F[f, i+1]`` to ``F[f, i+2]``. Returns ``(twin, count, lo, hi)``: the
    other half-edge of h's edge where the edge has exactly two half-edges
    running opposite ways (consistently oriented faces), else -1; the number
    of half-edges of h's edge (1 boundary, 2 manifold, more non-manifold),
    both (m, 3); and the unique undirected edges ``lo < hi``, sorted.
    """
    m = len(F)
    it = np.int32 if max(n, 3 * m) < 2**31 - 1 else np.int64
    tail = F[:, [1, 2, 0]].ravel()
    head = F[:, [2, 0, 1]].ravel()
    lo = np.minimum(tail, head).astype(it)
    hi = np.maximum(tail, head).astype(it)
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
    rs = indptr[:-1][np.diff(indptr) > 0]
    new[rs] = True
    starts = np.flatnonzero(new)
    gcount = np.diff(np.append(starts, k))
    count = np.empty(3 * m, dtype=np.int64)
    count[order] = np.repeat(gcount, gcount)
    twin = np.full(3 * m, -1, dtype=np.int64)
    pair = starts[gcount == 2]
    a, b = order[pair], order[pair + 1]
    keep = tail[a] != tail[b]  # misoriented pairs (the same direction twice) get no twin
    a, b = a[keep], b[keep]
    twin[a], twin[b] = b, a
    row = np.repeat(np.arange(n, dtype=it), np.diff(indptr))
    return twin.reshape(m, 3), count.reshape(m, 3), row[starts], col[starts]


def face_normals_and_area_normals(VT, FT, n):
    """Unit face normals (3, m) (0 on degenerate faces), twice the face areas (m,), and the
    area-weighted unit vertex normals (3, n) of ``vertex_normals(V, F, "area")``."""
    m = FT.shape[1]
    nfT = np.empty((3, m))
    cn0 = np.empty(m)
    W = np.empty((4, 3, m))  # x, y, z, |.| of each corner's cross product, corner-major
    for s in _blocks(m):
        e = _edges(VT, FT, s)
        l2 = [_dot(x, x) for x in e]
        c = [_cross(e[(i + 1) % 3], e[(i + 2) % 3]) for i in range(3)]  # corner i
        cn = np.sqrt(_dot(c[0], c[0]))
        ok = ~(cn <= _tol.DEGENERATE * np.maximum(np.maximum(l2[0], l2[1]), l2[2]))
        cn0[s] = cn
        scn = np.where(ok, cn, 1.0)
        for k in range(3):
            nfT[k, s] = np.where(ok, c[0][k] / scn, 0.0)
        for i in range(3):
            w = [np.where(ok, c[i][k], 0.0) for k in range(3)]
            for k in range(3):
                W[k, i, s] = w[k]
            W[3, i, s] = np.sqrt(_dot(w, w))
    f = FT.ravel()
    N = np.empty((3, n))
    for k in range(3):
        N[k] = np.bincount(f, weights=W[k].ravel(), minlength=n)
    total = np.bincount(f, weights=W[3].ravel(), minlength=n)
    norm = np.sqrt(_dot(N, N))
    good = norm > 1e-14 * total
    N /= np.where(good, norm, 1.0)
    N[:, ~good] = 0.0
    return nfT, cn0, N


def face_tensors(VT, FT, nfT, cn0, twin, count):
    """(m, 7): each face's share ``sum_i beta_i d_i d_i^T / (l_i count_i)`` of its edges'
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
        acc = None
        for i in range(3):
            d = e[i]
            h = twin[s, i]
            has = h >= 0
            gf = np.where(has, h, 0) // 3
            valid = has & fok[s] & fok[gf]
            nt = (nfT[0][gf], nfT[1][gf], nfT[2][gf])
            y = _dot(_cross(no, nt), d)
            l = np.sqrt(_dot(d, d))
            x = _dot(no, nt) * l
            theta = np.where(valid, np.arctan2(y, x), 0.0)
            sc = theta / np.where(l > 0, l, 1.0)
            cnt = np.maximum(count[s, i], 1)
            te = [sc * (d[a] * d[b]) / cnt for a, b in ((0, 0), (0, 1), (0, 2), (1, 1), (1, 2), (2, 2))]
            acc = te if acc is None else [p + q for p, q in zip(acc, te)]
        for k in range(6):
            Tf[s, k] = acc[k]
        Tf[s, 6] = 0.5 * cn0[s]
    return Tf


def star_sums(Fr, lo, hi, n, rings, X):
    """``face_star(F, n, rings) @ X`` for (m, k) face values X.

    rings=1: the incident faces, by ``np.bincount``. Otherwise the
    (rings-1)-ring of every vertex from the unique edges ``lo, hi``, then the
    faces touching it (a boolean sparse product), then one sparse product.
    """
    m = len(X)
    Fr = Fr.ravel()
    if rings == 1:
        out = np.empty((X.shape[1], n))
        Xf = np.repeat(X, 3, axis=0)  # face-major, as F.ravel()
        for k in range(X.shape[1]):
            out[k] = np.bincount(Fr, weights=Xf[:, k], minlength=n)
        return out
    it = lo.dtype
    ar = np.arange(n, dtype=it)
    R1 = sp.csr_matrix((np.ones(2 * len(lo) + n), (np.concatenate([lo, hi, ar]), np.concatenate([hi, lo, ar]))),
                       shape=(n, n))
    Rk = R1
    for _ in range(rings - 2):
        Rk = Rk @ R1
        Rk.data[:] = 1.0
    FV = sp.csr_matrix((np.ones(3 * m), Fr.astype(it), np.arange(0, 3 * m + 1, 3, dtype=it)), shape=(m, n))
    S = Rk @ FV.T.tocsr()
    S.data[:] = 1.0
    return np.ascontiguousarray((S @ X).T)
