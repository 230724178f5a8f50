"""Rusinkiewicz's estimator in blocks of faces (private).

The per-face work (edges, Max's normal weights, corner areas, the face frame,
the 3x3 normal equations, the minimal rotation of the three vertex frames and
the tensor in the rotated frames) is done on blocks of :data:`BLOCK` faces in
the coordinate-major layout: every quantity is a contiguous (b,) array that
stays in cache while it is used, instead of dozens of (m,) or (m, 3, 3)
temporaries streamed through memory. Only the per-corner results are written
to (3, m) arrays, which are summed at the vertices by ``np.bincount`` in the
same order as before. The values equal those of the whole-array formulas up
to rounding: one cross product per face serves the normal weights and the
areas of all three corners (the corner cross products of
:mod:`curvlib._corners` are the same vector), ``e0 . T`` and ``e0 . B`` are
taken as ``|e0|`` and 0, and a few products are reassociated.

Edges follow :mod:`curvlib.face_second_fundamental_forms` (``e_i`` opposite
corner i: ``e0 = p2 - p1, e1 = p0 - p2, e2 = p1 - p0``). The corner edge
vectors of :mod:`curvlib._corners` are these up to sign (``a_i = e_{i+2}``,
``b_i = -e_{i+1}``), so its corner dot products are ``-(e_{i+1} . e_{i+2})``.
"""

import numpy as np

from . import _tol
from ._cm import axpy as _axpy, cross as _cross, dot as _dot, edges as _edges, gather as _gather  # noqa: F401 (re-exported until every kernel imports _cm)

BLOCK = 1 << 14
"""Faces per block: about 60 live (b,) float arrays of 128 kB fit in the L2/L3 caches."""


def _blocks(m):
    for s in range(0, m, BLOCK):
        yield slice(s, min(s + BLOCK, m))


def max_normals(VT, FT, n):
    """``vertex_normals(V, F, "max")`` (unit rows, zero where undefined) as a (3, n) array.

    `VT` (3, n) float64 and `FT` (3, m) int64 are the transposed, contiguous
    vertices and faces. Max's weight of corner i is the face's cross product
    (one per face: ``(v1 - v0) x (v2 - v0)``, equal at the three corners up
    to rounding) over the squared lengths of the two edges at i.
    """
    m = FT.shape[1]
    W = np.empty((4, 3, m))  # x, y, z, |.| of every corner's weighted normal, corner-major
    for s in _blocks(m):
        e = _edges(VT, FT, s)
        l2 = [_dot(x, x) for x in e]                     # |e0|^2, |e1|^2, |e2|^2
        c = _cross(e[1], e[2])                           # corner 0: (v1 - v0) x (v2 - v0)
        cn = np.sqrt(_dot(c, c))
        ok = ~(cn <= _tol.DEGENERATE * np.maximum(np.maximum(l2[0], l2[1]), l2[2]))
        c = [np.where(ok, x, 0.0) for x in c]
        cn = np.where(ok, cn, 0.0)
        for i in range(3):
            # |a_i|^2 |b_i|^2 = |e_{i+2}|^2 |e_{i+1}|^2 (1 on degenerate faces, whose c is 0)
            d = np.where(ok, l2[(i + 2) % 3] * l2[(i + 1) % 3], 1.0)
            for k in range(3):
                np.divide(c[k], d, out=W[k, i, s])
            np.divide(cn, d, out=W[3, i, s])
    f = FT.ravel()
    N = np.empty((3, n))
    for k in range(3):
        N[k] = np.bincount(f, weights=W[k].ravel(), minlength=n)
    total = np.bincount(f, weights=W[3].ravel(), minlength=n)
    norm = np.sqrt(_dot(N, N))
    good = norm > 1e-14 * total
    N /= np.where(good, norm, 1.0)
    N[:, ~good] = 0.0
    return N


def face_forms_block(VT, NT, FT, s, typeset=False):
    """Face frames and second fundamental forms of the faces in block s.

    Returns a dict: the edges ``e`` and squared lengths ``l2``, twice the
    area ``cn`` (and ``scn``: 1 on degenerate faces), the unit normal ``nf``,
    frame ``T``, ``B`` (tuples of three (b,) coordinate arrays), ``ef, ff,
    gf`` and the mask ``ok`` of faces with a well-posed fit, and the corner
    normals ``nc``, as :func:`curvlib.face_second_fundamental_forms`.
    """
    e = _edges(VT, FT, s)
    nc = [_gather(NT, FT[i, s]) for i in range(3)]
    l2 = [_dot(x, x) for x in e]
    cr = _cross(e[0], e[1])
    cn = np.sqrt(_dot(cr, cr))
    ok = ~(cn <= _tol.DEGENERATE * np.maximum(np.maximum(l2[0], l2[1]), l2[2]))
    scn = np.where(ok, cn, 1.0)
    for x in cr:
        x /= scn
    nf = cr
    lt = np.sqrt(np.where(l2[0] > 0, l2[0], 1.0))
    T = tuple(x / lt for x in e[0])
    B = _cross(nf, T)
    # e0 along T: u0 = |e0|, v0 = 0 (what e0 . T, e0 . B give up to rounding)
    u = [np.sqrt(l2[0]), _dot(e[1], T), _dot(e[2], T)]
    v = [None, _dot(e[1], B), _dot(e[2], B)]
    dn = [tuple(nc[b][k] - nc[a][k] for k in range(3)) for a, b in ((1, 2), (2, 0), (0, 1))]
    rt = [_dot(x, T) for x in dn]
    if typeset:
        # the chapter's equations as typeset (errata 5): second components "(n_a . n_b) . v",
        # computed as the scalar n_a . n_b (about 1; the ". v" cannot apply to a scalar).
        # Any reading that loses the difference n_a - n_b behaves the same: least squares
        # then sees no turning of the normal along B, and a sphere of radius 2 gives
        # about (0.175, 0.325) instead of (0.5, 0.5) after the vertex averaging.
        rb = [_dot(nc[a], nc[b]) for a, b in ((2, 1), (0, 2), (1, 0))]
    else:
        rb = [_dot(x, B) for x in dn]
    # normal equations of  [u v 0; 0 u v] (e f g) = (rt, rb)  over the three edges:
    # A = [[uu, uv, 0], [uv, uu + vv, uv], [0, uv, vv]], solved by the adjugate
    uu = _dot((l2[0], u[1], u[2]), (1.0, u[1], u[2]))
    uv = _dot(u[1:], v[1:])
    vv = _dot(v[1:], v[1:])
    r1 = _dot(u, rt)
    r2 = u[0] * rb[0]
    r2 += _dot((v[1], u[1]), (rt[1], rb[1]))
    r2 += _dot((v[2], u[2]), (rt[2], rb[2]))
    r3 = _dot(v[1:], rb[1:])
    a22 = uu + vv
    c11 = a22 * vv - uv * uv
    c12 = -(uv * vv)
    c13 = uv * uv
    c22 = uu * vv
    c23 = -(uu * uv)
    c33 = uu * a22 - uv * uv
    det = uu * c11 + uv * c12
    t = np.maximum(a22, 1e-300)
    ok &= np.abs(det) > 1e-14 * (t * t * t)
    sdet = np.where(ok, det, 1.0)
    r = (r1, r2, r3)
    ef, ff, gf = _dot((c11, c12, c13), r), _dot((c12, c22, c23), r), _dot((c13, c23, c33), r)
    ef /= sdet
    ff /= sdet
    gf /= sdet
    return dict(e=e, l2=l2, cn=cn, scn=scn, nf=nf, T=T, B=B, ef=ef, ff=ff, gf=gf, ok=ok, nc=nc)


def _corner_areas_block(r, kind):
    """(3,) list of (b,) corner areas of ``vertex_areas._corner_areas`` (mixed or barycentric)
    from the block dict `r` of :func:`face_forms_block`; arbitrary on its degenerate faces
    (the caller zeroes every face that is not ``ok``)."""
    e, l2, cn = r["e"], r["l2"], r["cn"]
    area = 0.5 * cn
    if kind == "barycentric":
        return [area / 3.0] * 3
    a2 = (l2[2], l2[0], l2[1])                            # |a_i|^2 = |e_{i+2}|^2
    dot = [-_dot(e[(i + 1) % 3], e[(i + 2) % 3]) for i in range(3)]  # a_i . b_i
    cot = [d / r["scn"] for d in dot]
    C = [_dot((a2[i], a2[(i + 2) % 3]), (cot[(i + 2) % 3], cot[(i + 1) % 3])) for i in range(3)]
    for x in C:
        x /= 8.0
    obtuse = [d < 0 for d in dot]
    any_obtuse = obtuse[0] | obtuse[1] | obtuse[2]
    half, quarter = area / 2.0, area / 4.0
    return [np.where(any_obtuse, np.where(obtuse[i], half, quarter), C[i]) for i in range(3)]


def rusinkiewicz_tensors(VT, FT, NT, T1T, T2T, area, Cvor=None, typeset=False):
    """Vertex tensors ``(ka, kb, kc)`` (not yet divided by the area) and vertex areas A.

    `NT`, `T1T`, `T2T`: (3, n) vertex normals and tangent frames; `area` one
    of "mixed", "barycentric", "voronoi" (then `Cvor` is the (m, 3) corner
    area array). Each face tensor is moved to its corners by the minimal
    rotation of the vertex frame into the face plane (trimesh2's
    ``rot_coord_sys``) and weighted by its corner area.
    """
    m = FT.shape[1]
    n = NT.shape[1]
    C = np.empty((m, 3))
    K = np.empty((3, 3, m))  # (ka, kb, kc) x corner
    for s in _blocks(m):
        r = face_forms_block(VT, NT, FT, s, typeset)
        ok, nf, T, B = r["ok"], r["nf"], r["T"], r["B"]
        if area == "voronoi":
            Cb = [np.where(ok, Cvor[s, j], 0.0) for j in range(3)]
        else:
            Cb = [np.where(ok, x, 0.0) for x in _corner_areas_block(r, area)]
        e_, f_, g_ = np.where(ok, r["ef"], 0.0), np.where(ok, r["ff"], 0.0), np.where(ok, r["gf"], 0.0)
        for j in range(3):
            C[s, j] = Cb[j]
            vj = FT[j, s]
            No = r["nc"][j]
            T1, T2 = _gather(T1T, vj), _gather(T2T, vj)
            # rotate_frames(T1, T2, No, nf)
            # (arithmetic in place: every temporary is a fresh (b,) array reused at once)
            ndot = _dot(No, nf)
            perp = [_axpy(-1.0, ndot, No[k], nf[k]) for k in range(3)]     # nf - ndot No
            opposite = ndot <= -1.0 + 1e-15
            den = ndot + 1.0
            den[opposite] = 1.0
            dperp = []
            for k in range(3):
                t = No[k] + nf[k]
                t /= den
                dperp.append(t)
            p1, p2 = _dot(T1, perp), _dot(T2, perp)
            R1 = [_axpy(-1.0, dperp[k], p1, T1[k]) for k in range(3)]      # T1 - dperp (T1 . perp)
            R2 = [_axpy(-1.0, dperp[k], p2, T2[k]) for k in range(3)]
            if opposite.any():
                R1 = [np.where(opposite, -T1[k], R1[k]) for k in range(3)]
                R2 = [np.where(opposite, -T2[k], R2[k]) for k in range(3)]
            u1, v1 = _dot(R1, T), _dot(R1, B)
            u2, v2 = _dot(R2, T), _dot(R2, B)
            # w II(R_a, R_b): (1, 1), (1, 2), (2, 2)
            w = Cb[j]
            ew, fw, gw = w * e_, w * f_, w * g_
            p, q = _dot((ew, fw), (u1, v1)), _dot((fw, gw), (u1, v1))    # w II R1
            _dot((u1, v1), (p, q), out=K[0, j, s])
            _dot((u2, v2), (p, q), out=K[1, j, s])
            p, q = _dot((ew, fw), (u2, v2)), _dot((fw, gw), (u2, v2))
            _dot((u2, v2), (p, q), out=K[2, j, s])
    A = np.bincount(FT.T.ravel(), weights=C.ravel(), minlength=n)
    out = []
    for q in range(3):
        acc = np.zeros(n)
        for j in range(3):
            acc += np.bincount(FT[j], weights=K[q, j], minlength=n)
        out.append(acc)
    return out[0], out[1], out[2], A
