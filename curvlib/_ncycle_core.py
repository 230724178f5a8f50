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
import scipy.sparse as sp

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


def ring1_pattern(lo, hi, n, dtype=np.int8):
    """(n, n) canonical CSR of ones: the vertex adjacency of the unique edges ``lo < hi``
    (sorted by ``(lo, hi)``, as :func:`curvlib._halfedge.twins` returns them) plus the diagonal.

    Assembled row by row (lower neighbours, the vertex, upper neighbours)
    without a COO conversion.
    """
    it = lo.dtype
    k = len(lo)
    U = sp.csr_matrix((np.ones(k, dtype=np.int8), hi, np.concatenate([[0], np.cumsum(np.bincount(lo, minlength=n))]).astype(it)),
                      shape=(n, n))
    L = U.T.tocsr()  # lower part, rows sorted (a counting sort)
    du, dl = np.diff(U.indptr), np.diff(L.indptr)
    indptr = np.zeros(n + 1, dtype=it)
    np.cumsum(du + dl + 1, out=indptr[1:])
    start = indptr[:-1]
    indices = np.empty(2 * k + n, dtype=it)
    indices[start + dl] = np.arange(n, dtype=it)
    offl = np.repeat(start - L.indptr[:-1], dl)
    indices[np.arange(k, dtype=it) + offl] = L.indices
    offu = np.repeat(start + dl + 1 - U.indptr[:-1], du)
    indices[np.arange(k, dtype=it) + offu] = hi
    return sp.csr_matrix((np.ones(2 * k + n, dtype=dtype), indices, indptr), shape=(n, n))


def star_sums(Fr, lo, hi, n, rings, X):
    """``face_star(F, n, rings) @ X`` for (m, k) face values X, as a (k, n) array.

    rings=1: the incident faces, by ``np.bincount``. Otherwise the
    (rings-1)-ring of every vertex from the unique edges ``lo, hi``, then the
    faces touching it (boolean sparse products, int8), then one sparse product.
    """
    m = len(X)
    Fr = Fr.ravel()
    if rings == 1:
        out = np.empty((X.shape[1], n))
        for k in range(X.shape[1]):  # weights face-major, as F.ravel()
            out[k] = np.bincount(Fr, weights=np.repeat(X[:, k], 3), minlength=n)
        return out
    it = lo.dtype
    R1 = ring1_pattern(lo, hi, n, np.int32)  # int32: products count paths, which overflow int8 at valence 255
    Rk = R1
    for _ in range(rings - 2):
        Rk = Rk @ R1
        Rk.data[:] = 1
    # the (m, n) face-vertex matrix is CSR as it stands; the star's transpose (face f: the
    # vertices whose ring f touches) is its boolean product with the ring pattern
    FV = sp.csr_matrix((np.ones(3 * m, dtype=np.int8), Fr.astype(it), np.arange(0, 3 * m + 1, 3, dtype=it)), shape=(m, n))
    ST = FV @ Rk
    ST = sp.csr_matrix((np.ones(ST.nnz), ST.indices, ST.indptr), shape=ST.shape)
    return np.ascontiguousarray((ST.T @ X).T)
