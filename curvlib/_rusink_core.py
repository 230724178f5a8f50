"""Blocked per-face kernels of the curvature tensor estimators (private).

Rusinkiewicz's face forms and vertex tensors, Taubin's edge tensors and the
corrected curvature measures, each computed on blocks of :data:`BLOCK` faces
in the coordinate-major layout of :mod:`curvlib._cm`: every quantity is a
contiguous (b,) array that stays in cache while it is used, instead of dozens
of (m,) or (m, 3, 3) temporaries streamed through memory. Only per-corner
results are written to (3, m) arrays, which are summed at the vertices by
``np.bincount``. Edges follow the one convention of :mod:`curvlib._cm`
(``e_i`` opposite corner i). The values equal those of the whole-array
formulas of :mod:`curvlib.testing.reference.tensor` up to rounding: one cross
product per face serves the normal weights and the areas of all three
corners, ``e0 . T`` and ``e0 . B`` are taken as ``|e0|`` and 0, and a few
products are reassociated.

Threshold: the per-face fit is skipped where its normal equations are
ill-conditioned (:data:`curvlib._tol.FACE_FORM_CONDITION`).
"""

import numpy as np

from . import _tol
from ._areas import corner_areas_block
from ._cm import axpy, blocks, cross, dot, edges, gather

BLOCK = 1 << 14
"""Faces per block: about 60 live (b,) float arrays of 128 kB fit in the L2/L3 caches."""


def face_forms_block(VT, NT, FT, s):
    """Face frames and second fundamental forms of the faces in block s.

    Returns a dict: the edges ``e`` and squared lengths ``l2``, twice the
    area ``cn`` (and ``scn``: 1 on degenerate faces), the unit normal ``nf``,
    frame ``T``, ``B`` (tuples of three (b,) coordinate arrays), ``ef, ff,
    gf`` and the mask ``ok`` of faces with a well-posed fit, and the corner
    normals ``nc``, as :func:`curvlib.face_second_fundamental_forms`.
    """
    e = edges(VT, FT, s)
    nc = [gather(NT, FT[i, s]) for i in range(3)]
    l2 = [dot(x, x) for x in e]
    cr = cross(e[0], e[1])
    cn = np.sqrt(dot(cr, cr))
    ok = ~_tol.degenerate(cn, np.maximum(np.maximum(l2[0], l2[1]), l2[2]))
    scn = np.where(ok, cn, 1.0)
    for x in cr:
        x /= scn
    nf = cr
    lt = np.sqrt(np.where(l2[0] > 0, l2[0], 1.0))
    T = tuple(x / lt for x in e[0])
    B = cross(nf, T)
    # e0 along T: u0 = |e0|, v0 = 0 (what e0 . T, e0 . B give up to rounding)
    u = [np.sqrt(l2[0]), dot(e[1], T), dot(e[2], T)]
    v = [None, dot(e[1], B), dot(e[2], B)]
    dn = [tuple(nc[b][k] - nc[a][k] for k in range(3)) for a, b in ((1, 2), (2, 0), (0, 1))]
    rt = [dot(x, T) for x in dn]
    rb = [dot(x, B) for x in dn]
    # normal equations of  [u v 0; 0 u v] (e f g) = (rt, rb)  over the three edges:
    # A = [[uu, uv, 0], [uv, uu + vv, uv], [0, uv, vv]], solved by the adjugate
    uu = dot((l2[0], u[1], u[2]), (1.0, u[1], u[2]))
    uv = dot(u[1:], v[1:])
    vv = dot(v[1:], v[1:])
    r1 = dot(u, rt)
    r2 = u[0] * rb[0]
    r2 += dot((v[1], u[1]), (rt[1], rb[1]))
    r2 += dot((v[2], u[2]), (rt[2], rb[2]))
    r3 = dot(v[1:], rb[1:])
    a22 = uu + vv
    c11 = a22 * vv - uv * uv
    c12 = -(uv * vv)
    c13 = uv * uv
    c22 = uu * vv
    c23 = -(uu * uv)
    c33 = uu * a22 - uv * uv
    det = uu * c11 + uv * c12
    t = np.maximum(a22, 1e-300)
    ok &= np.abs(det) > _tol.FACE_FORM_CONDITION * (t * t * t)
    sdet = np.where(ok, det, 1.0)
    r = (r1, r2, r3)
    ef, ff, gf = dot((c11, c12, c13), r), dot((c12, c22, c23), r), dot((c13, c23, c33), r)
    ef /= sdet
    ff /= sdet
    gf /= sdet
    return dict(e=e, l2=l2, cn=cn, scn=scn, nf=nf, T=T, B=B, ef=ef, ff=ff, gf=gf, ok=ok, nc=nc)


def face_forms(V, F, N):
    """(e, f, g), T, B, nf (each (m,) or (m, 3)) and the mask of well-posed faces, for the whole mesh.

    :func:`face_forms_block` over all blocks, for (n, 3) vertices `V`,
    (m, 3) faces `F` and (n, 3) vertex normals `N`.
    """
    VT, NT, FT = np.ascontiguousarray(V.T), np.ascontiguousarray(N.T), np.ascontiguousarray(F.T)
    m = len(F)
    ef, ff, gf = np.empty(m), np.empty(m), np.empty(m)
    ok = np.empty(m, dtype=bool)
    T, B, nf = np.empty((m, 3)), np.empty((m, 3)), np.empty((m, 3))
    for s in blocks(m, BLOCK):
        r = face_forms_block(VT, NT, FT, s)
        ef[s], ff[s], gf[s], ok[s] = r["ef"], r["ff"], r["gf"], r["ok"]
        for k in range(3):
            T[s, k], B[s, k], nf[s, k] = r["T"][k], r["B"][k], r["nf"][k]
    return ef, ff, gf, T, B, nf, ok


def misprinted_face_forms(V, F, N):
    """:func:`face_forms` with the chapter's equations as typeset (errata 5), for the book's exercises.

    The second components of the right-hand sides read ``(n_a . n_b) . v``;
    the ``. v`` cannot apply to a scalar, so they are taken as the scalar
    ``n_a . n_b`` (about 1). Any reading that loses the difference
    ``n_a - n_b`` behaves the same: least squares sees no turning of the
    normal along B (a sphere of radius 2 gives about (0.175, 0.325) after
    the vertex averaging instead of (0.5, 0.5)). The frame and the mask are
    those of the correct fit; the 6 x 3 systems are solved whole-array by
    their normal equations.
    """
    ef, ff, gf, T, B, nf, ok = face_forms(V, F, N)
    P, Q = V[F], N[F]
    nxt, prv = [2, 0, 1], [1, 2, 0]                          # e_i = p_{i+2} - p_{i+1}
    e, dn = P[:, nxt] - P[:, prv], Q[:, nxt] - Q[:, prv]
    u, v = np.einsum("fik,fk->fi", e, T), np.einsum("fik,fk->fi", e, B)
    M = np.zeros((len(F), 6, 3))
    M[:, :3, 0], M[:, :3, 1], M[:, 3:, 1], M[:, 3:, 2] = u, v, u, v
    y = np.concatenate([np.einsum("fik,fk->fi", dn, T), np.einsum("fik,fik->fi", Q[:, nxt], Q[:, prv])], axis=1)
    A = np.einsum("fri,frj->fij", M[ok], M[ok])
    efg = np.full((len(F), 3), np.nan)
    efg[ok] = np.linalg.solve(A, np.einsum("fri,fr->fi", M[ok], y[ok])[..., None])[..., 0]
    return efg[:, 0], efg[:, 1], efg[:, 2], T, B, nf, ok


def _corner_areas_block(r, kind):
    """(3,) list of (b,) corner areas (mixed or barycentric) from the block dict `r` of
    :func:`face_forms_block`, by :func:`curvlib._areas.corner_areas_block`; 0 on the faces that are
    not ``ok`` (which the caller zeroes too)."""
    e = r["e"]
    d = [0.0 - dot(e[(i + 1) % 3], e[(i + 2) % 3]) for i in range(3)]
    return corner_areas_block(d, r["cn"], r["l2"], r["ok"], kind)


def rusinkiewicz_tensors(VT, FT, NT, T1T, T2T, area, Cvor=None):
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
    for s in blocks(m, BLOCK):
        r = face_forms_block(VT, NT, FT, s)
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
            T1, T2 = gather(T1T, vj), gather(T2T, vj)
            # rotate_frames(T1, T2, No, nf)
            # (arithmetic in place: every temporary is a fresh (b,) array reused at once)
            ndot = dot(No, nf)
            perp = [axpy(-1.0, ndot, No[k], nf[k]) for k in range(3)]     # nf - ndot No
            opposite = ndot <= -1.0 + 1e-15
            den = ndot + 1.0
            den[opposite] = 1.0
            dperp = []
            for k in range(3):
                t = No[k] + nf[k]
                t /= den
                dperp.append(t)
            p1, p2 = dot(T1, perp), dot(T2, perp)
            R1 = [axpy(-1.0, dperp[k], p1, T1[k]) for k in range(3)]      # T1 - dperp (T1 . perp)
            R2 = [axpy(-1.0, dperp[k], p2, T2[k]) for k in range(3)]
            if opposite.any():
                R1 = [np.where(opposite, -T1[k], R1[k]) for k in range(3)]
                R2 = [np.where(opposite, -T2[k], R2[k]) for k in range(3)]
            u1, v1 = dot(R1, T), dot(R1, B)
            u2, v2 = dot(R2, T), dot(R2, B)
            # w II(R_a, R_b): (1, 1), (1, 2), (2, 2)
            w = Cb[j]
            ew, fw, gw = w * e_, w * f_, w * g_
            p, q = dot((ew, fw), (u1, v1)), dot((fw, gw), (u1, v1))    # w II R1
            dot((u1, v1), (p, q), out=K[0, j, s])
            dot((u2, v2), (p, q), out=K[1, j, s])
            p, q = dot((ew, fw), (u2, v2)), dot((fw, gw), (u2, v2))
            dot((u2, v2), (p, q), out=K[2, j, s])
    A = np.bincount(FT.T.ravel(), weights=C.ravel(), minlength=n)
    out = []
    for q in range(3):
        acc = np.zeros(n)
        for j in range(3):
            acc += np.bincount(FT[j], weights=K[q, j], minlength=n)
        out.append(acc)
    return out[0], out[1], out[2], A


def taubin_sums(VT, FT, NT, T1T, T2T, dbl):
    """Taubin's per-vertex sums ``(sum w, sum w kappa x^2, sum w kappa x y, sum w kappa y^2)``.

    `NT`, `T1T`, `T2T`: (3, n) unit vertex normals and tangent frames, `dbl`
    (m,) twice the face areas. Every face adds, at each corner v and for
    both of its edges vu (``u - v = e_{j+2}`` and ``-e_{j+1}`` at corner j),
    the term of the pair (v, u) weighted by the face's area: summed over the
    one or two faces at the edge, that is Taubin's ``w_vu`` times the term,
    with no edge table. ``x, y`` are the coordinates of ``u - v`` in the
    vertex frame, ``kappa = -2 n.(u - v) / |u - v|^2``; an edge along the
    normal (tangent part below 1e-12 of its length) or of zero length adds
    nothing.
    """
    m, n = FT.shape[1], NT.shape[1]
    S = np.empty((4, 3, m))  # per corner: sum of weights, and the tensor entries a, b, c
    for blk in blocks(m, BLOCK):
        e = edges(VT, FT, blk)
        area = 0.5 * dbl[blk]
        for j in range(3):
            fv = FT[j, blk]
            nv, t1, t2 = gather(NT, fv), gather(T1T, fv), gather(T2T, fv)
            acc = None
            for d in (e[(j + 2) % 3], tuple(-x for x in e[(j + 1) % 3])):  # u - v for both edges at v
                d2, dn = dot(d, d), dot(d, nv)
                x, y = dot(d, t1), dot(d, t2)
                tt = x * x + y * y
                ok = (tt > 1e-24 * d2) & (d2 > 0)
                w = np.where(ok, area, 0.0)
                wk = w * (-2.0 * dn / np.where(ok, d2, 1.0)) / np.where(ok, tt, 1.0)
                terms = (w, wk * x * x, wk * x * y, wk * y * y)
                acc = terms if acc is None else tuple(a + t for a, t in zip(acc, terms))
            for r in range(4):
                S[r, j, blk] = acc[r]
    f = FT.ravel()
    return tuple(np.bincount(f, weights=S[r].ravel(), minlength=n) for r in range(4))


def corrected_measures(VT, FT, UT):
    """(9, m): mu0, mu1, mu2 and the symmetrised anisotropic measure (xx, xy, xz, yy, yz, zz) of
    every face (the formulas of :func:`curvlib.corrected_curvature`), for (3, n) normals `UT`.

    With ``x01 = x1 - x0 = e2``, ``x02 = x2 - x0 = -e1`` and the same
    differences of the corner normals.
    """
    m = FT.shape[1]
    X = np.empty((9, m))
    for s in blocks(m, BLOCK):
        e = edges(VT, FT, s)
        u0, u1, u2 = (gather(UT, FT[i, s]) for i in range(3))
        ub = tuple((u0[k] + u1[k] + u2[k]) / 3.0 for k in range(3))
        x01 = e[2]
        x02 = tuple(-x for x in e[1])
        u01 = tuple(u1[k] - u0[k] for k in range(3))
        u02 = tuple(u2[k] - u0[k] for k in range(3))
        X[0, s] = 0.5 * dot(ub, cross(x01, x02))
        u20 = tuple(u0[k] - u2[k] for k in range(3))
        t = cross(u20, x01)
        t2 = cross(u01, x02)
        X[1, s] = 0.5 * dot(ub, tuple(t[k] + t2[k] for k in range(3)))
        X[2, s] = 0.5 * dot(u0, cross(u1, u2))
        a, b = cross(x01, ub), cross(x02, ub)
        for r, (i, j) in enumerate(((0, 0), (0, 1), (0, 2), (1, 1), (1, 2), (2, 2))):
            # sym(muXY)[i, j] with muXY[X, Y] = (a[X] u02[Y] - b[X] u01[Y]) / 2
            X[3 + r, s] = 0.25 * ((a[i] * u02[j] - b[i] * u01[j]) + (a[j] * u02[i] - b[j] * u01[i]))
    return X
