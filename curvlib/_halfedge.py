"""Half-edges, edges and their faces: the one topology toolkit (private).

Half-edge ``h = i m + f`` (corner-major) of face f is opposite corner i and
runs from ``F[f, i+1]`` to ``F[f, i+2]``: in the edge convention of
:mod:`curvlib._cm` it is the edge vector ``e_i`` of the face. Two faces
sharing an edge are consistently oriented when they traverse it in opposite
directions (their right-hand normals then point to the same side); that is
the one orientation rule here, used by :func:`twins`, :func:`edge_face_pairs`
and :func:`misoriented`.

The signed dihedral angle of a half-edge with unit normal ``n`` on its own
face and ``n'`` on its twin's is

    theta = atan2((n x n') . e, (n . n') |e|)

(the angle by which the normal turns across the edge; positive at a ridge).
Both half-edges of an edge see the same number to the last bit: the cross
product and the edge vector both change sign.
"""

import numpy as np
import scipy.sparse as sp

from ._cm import blocks, cross, dot, edges, gather
from ._normals import unit_face_normals
from .check_mesh import MeshError
from ._validate import some

BLOCK = 1 << 14
"""Faces per block of :func:`edge_dihedral_angles`."""


def twins(FT, n):
    """Twins of the half-edges, and the unique edges.

    `FT` is the (3, m) transposed faces, `n` the number of vertices. Returns
    ``(twin, lo, hi)``: the (3, m) face of the other half-edge of h's edge
    where the edge has exactly two half-edges running opposite ways
    (consistently oriented faces), else -1 (boundary, non-manifold and
    misoriented edges); and the unique undirected edges ``lo < hi``, sorted.
    Two counting sorts (scipy's CSR construction) instead of a comparison
    sort, so the cost does not depend on the vertex order.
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


def dihedral_block(VT, FT, nfT, fok, twin, s):
    """Signed dihedral angles of the three half-edges of the faces ``FT[:, s]``.

    `nfT` are the (3, m) unit face normals, `fok` the faces that have one
    (non-degenerate), `twin` from :func:`twins`. Returns ``(e, l, theta)``:
    the block's edges (:func:`curvlib._cm.edges`), their lengths and angles
    (lists of three (b,) arrays, half-edge i along ``e_i``); theta is 0 where
    the half-edge has no twin or either face no normal.
    """
    e = edges(VT, FT, s)
    own = (nfT[0, s], nfT[1, s], nfT[2, s])
    lengths, angles = [], []
    for i in range(3):
        d = e[i]
        gf = twin[i, s]  # -1 (no twin) gathers the last face: masked
        across = gather(nfT, gf)
        length = np.sqrt(dot(d, d))
        y = dot(cross(own, across), d)
        x = dot(own, across)
        x *= length
        angles.append(np.where((gf >= 0) & fok[s] & fok[gf], np.arctan2(y, x), 0.0))
        lengths.append(length)
    return e, lengths, angles


def edge_dihedral_angles(VT, FT, face_edge, k):
    """(k,) signed dihedral angle of every unique edge, from the half-edges.

    `face_edge` is :func:`curvlib.edges`' (m, 3) edge index of every half-edge
    and k the number of unique edges. The two half-edges of an edge carry
    the same angle bit for bit, so either one's is the edge's; 0 where
    :func:`dihedral_block` gives none.
    """
    n = VT.shape[1]
    m = FT.shape[1]
    nf, _ = unit_face_normals(VT, FT)
    fok = (nf[0] != 0) | (nf[1] != 0) | (nf[2] != 0)
    twin = twins(FT, n)[0]
    theta = np.zeros(k)
    for s in blocks(m, BLOCK):
        _, _, angles = dihedral_block(VT, FT, nf, fok, twin, s)
        for i in range(3):
            has = twin[i, s] >= 0
            theta[face_edge[s, i][has]] = angles[i][has]
    return theta


def stable_order(keys, k):
    """``np.argsort(keys, kind="stable")`` for integer keys in ``0..k-1``, by a counting sort (scipy)."""
    m = len(keys)
    G = sp.csr_matrix((np.ones(m, dtype=np.int8), (keys, np.arange(m))), shape=(k, m))
    return G.indices.astype(np.int64)


def edge_face_pairs(F, topo):
    """For every manifold edge (used by exactly two faces): its two half-edges.

    `topo` is :func:`curvlib.edges` of the (m, 3) int64 faces F. Returns
    ``(edge, f1, i1, f2, i2, same)``: edge index into ``topo.E``; the faces
    and corners (the half-edge of face f opposite corner i runs from
    ``F[f, i+1]`` to ``F[f, i+2]``), ``f1 < f2``; and whether both faces
    traverse the edge in the same direction (misoriented).
    """
    F = np.asarray(F, dtype=np.int64)
    fe = topo.face_edge.ravel()
    order = stable_order(fe, len(topo.E))  # half-edges grouped by edge, faces ascending
    start = np.cumsum(topo.count) - topo.count
    edge = np.flatnonzero(topo.count == 2)
    h1, h2 = order[start[edge]], order[start[edge] + 1]
    f1, i1, f2, i2 = h1 // 3, h1 % 3, h2 // 3, h2 % 3
    tail1 = F[f1, (i1 + 1) % 3]
    tail2 = F[f2, (i2 + 1) % 3]
    return edge, f1, i1, f2, i2, tail1 == tail2


_FORWARD = 1 << 32  # packs "half-edges running from the smaller vertex" above the count


def edge_counts(F):
    """Unique edges with their face count and forward half-edge count, without face_edge (F int64, non-empty).

    Returns ``(E, count, forward)``: as :func:`curvlib.edges`' E and count,
    and how many of the half-edges of each edge run from ``E[:, 0]`` to
    ``E[:, 1]`` (an edge of two consistently oriented faces has exactly 1).
    One CSR build: the data ``1 + 2^32 [tail < head]`` sums to both counts
    at once.
    """
    n = int(F.max()) + 1
    # scipy's index type where it fits (spares it a checked conversion), coordinate-major copies
    FT = np.ascontiguousarray(F.T, dtype=np.int32 if n < 2**31 - 1 else np.int64)
    tail, head = FT[[1, 2, 0]].ravel(), FT[[2, 0, 1]].ravel()
    fwd = tail < head
    lo, hi = np.minimum(tail, head), np.maximum(tail, head)
    data = fwd.astype(np.int64)
    data <<= 32
    data += 1
    A = sp.csr_matrix((data, (lo, hi)), shape=(n, n))
    A.sum_duplicates()
    E = np.empty((len(A.data), 2), dtype=np.int64)
    E[:, 0] = csr_rows(A.indptr, len(A.data))
    E[:, 1] = A.indices
    return E, A.data & (_FORWARD - 1), A.data >> 32


def csr_rows(indptr, nnz):
    """Row of every stored entry of a CSR matrix (``np.repeat(arange, diff(indptr))``, faster)."""
    starts = np.bincount(indptr[1:-1], minlength=nnz + 1)[:nnz]
    return np.cumsum(starts, dtype=np.int64)


def misoriented(counts):
    """Mask of the unique edges of :func:`edge_counts` whose two faces traverse them the same way."""
    _, count, forward = counts
    return (count == 2) & (forward != 1)


def check_oriented(F, counts, what="mean curvature"):
    """Raise the MeshError for inconsistently oriented faces, from ``edge_counts(F)``."""
    if misoriented(counts).any():
        from .orientation_consistent import misoriented_edges  # the edges and faces, for the message

        bad = misoriented_edges(F)
        raise MeshError(
            f"the faces are not consistently oriented: {len(bad.edge)} edge(s) are traversed in the same "
            f"direction by both their faces, e.g. edge {bad.E[0].tolist()} of faces {bad.faces[0].tolist()} "
            f"(faces {some(np.unique(bad.faces))}); {what} has no sign there. "
            "Fix with F = curvlib.oriented_faces(F, V)"
        )
