"""Reference implementations of the curvature tensor estimators (§5.7.1), face by face and vertex by vertex.

Plain numpy: per-face formulas on (m, 3) arrays of the face's vectors (every
face at once, no blocks, no coordinate-major layout), sums at the vertices
by ``np.add.at`` or by Python loops over vertices and edges. Each function
follows its formula line by line so that the blocked kernels of
:mod:`curvlib._rusink_core` (and the public functions built on them) can be
checked against it at rounding level; meant for meshes of a few thousand
faces.

The thresholds are those of the kernels (:mod:`curvlib._tol`), so that both
skip the same degenerate faces and ill-conditioned fits. Tangent frames at
the vertices are curvlib's (:func:`curvlib._tensor_frames.tangent_frames`),
so that a vertex tensor can be compared entry by entry; the eigenvectors are
those of :func:`numpy.linalg.eigh`, which may differ from the library's by a
sign.

Examples
--------
>>> import numpy as np, curvlib
>>> from curvlib.testing.reference import tensor
>>> s = curvlib.shapes.icosphere(2, radius=2.0)
>>> c = tensor.rusinkiewicz_curvature(s.V, s.F)
>>> bool(np.allclose(c.kmin, 0.5) and np.allclose(c.kmax, 0.5))
True
"""

import numpy as np

from ... import _tol
from ..._areas import corner_area_array
from ..._tensor_frames import Curvature, tangent_frames
from ...vertex_normals import vertex_normals

__all__ = ["face_second_fundamental_forms", "rotate_frame", "rusinkiewicz_tensors", "rusinkiewicz_curvature",
           "taubin_curvature", "corrected_measures", "corrected_curvature"]


def _unit(x):
    return x / np.linalg.norm(x, axis=-1, keepdims=True)


def _dot(a, b):
    return np.einsum("...k,...k->...", a, b)


def _principal(a, b, c, t1, t2):
    """kmin, kmax and their 3D directions from the 2x2 tensors [[a, b], [b, c]] in the frames (t1, t2)."""
    w, U = np.linalg.eigh(np.stack([np.stack([a, b], -1), np.stack([b, c], -1)], -2))
    dmin = U[:, 0, :1] * t1 + U[:, 1, :1] * t2
    dmax = U[:, 0, 1:] * t1 + U[:, 1, 1:] * t2
    return w[:, 0], w[:, 1], dmin, dmax


def _result(kmin, kmax, dmin, dmax, valid):
    """A Curvature, NaN where not `valid`."""
    kmin, kmax = np.where(valid, kmin, np.nan), np.where(valid, kmax, np.nan)
    dmin, dmax = np.where(valid[:, None], dmin, np.nan), np.where(valid[:, None], dmax, np.nan)
    return Curvature(kmin * kmax, (kmin + kmax) / 2, kmin, kmax, dmin, dmax)


def face_second_fundamental_forms(V, F, N, typeset=False):
    """Reference for :func:`curvlib.face_second_fundamental_forms` and ``_rusink_core.face_forms``.

    For every face ``(x0, x1, x2)`` with vertex normals ``(n0, n1, n2)``: the
    edges ``e_i`` opposite vertex i (``e0 = x2 - x1``, ``e1 = x0 - x2``,
    ``e2 = x1 - x0``), the frame ``u = e0 / |e0|``, ``v = n_f x u`` and the
    least-squares solution (the pseudo-inverse, by SVD) of the six equations
    ``II (e_i . u, e_i . v) = (dn_i . u, dn_i . v)``, ``dn_i`` the same
    differences of the normals. With ``typeset=True`` the second components
    are the chapter's misprint ``n_a . n_b`` (errata 5). All faces at once.

    Returns ``(II, T, B)``: (m, 2, 2) forms, NaN where the face is degenerate
    or its normal equations are ill-conditioned (the kernel's thresholds),
    and the (m, 3) frames u, v (NaN on degenerate faces).
    """
    x, n = V[F], N[F]                                      # (m, 3 corners, 3)
    nxt, prv = [2, 0, 1], [1, 2, 0]
    e = x[:, nxt] - x[:, prv]                              # e_i = x_{i+2} - x_{i+1}
    dn = n[:, nxt] - n[:, prv]
    c = np.cross(e[:, 0], e[:, 1])
    good = ~_tol.degenerate(np.linalg.norm(c, axis=1), _dot(e, e).max(axis=1))
    with np.errstate(invalid="ignore", divide="ignore"):
        nf = _unit(c)
        u = _unit(e[:, 0])
    v = np.cross(nf, u)
    eu, ev = _dot(e, u[:, None]), _dot(e, v[:, None])     # (m, 3): e_i . u, e_i . v
    M = np.zeros((len(F), 6, 3))
    M[:, :3, 0], M[:, :3, 1], M[:, 3:, 1], M[:, 3:, 2] = eu, ev, eu, ev
    second = _dot(n[:, nxt], n[:, prv]) if typeset else _dot(dn, v[:, None])
    y = np.concatenate([_dot(dn, u[:, None]), second], axis=1)
    A = np.einsum("fri,frj->fij", M[good], M[good])
    good[good] = np.abs(np.linalg.det(A)) > _tol.FACE_FORM_CONDITION * A[:, 1, 1] ** 3
    efg = np.full((len(F), 3), np.nan)
    efg[good] = np.einsum("fir,fr->fi", np.linalg.pinv(M[good]), y[good])
    II = efg[:, [[0, 1], [1, 2]]]
    bad = ~_tol.degenerate(np.linalg.norm(c, axis=1), _dot(e, e).max(axis=1))
    T, B = np.where(bad[:, None], u, np.nan), np.where(bad[:, None], v, np.nan)
    return II, T, B


def rotate_frame(t1, t2, n_from, n_to):
    """The frames (t1, t2) turned by the smallest rotation that takes the unit `n_from` to `n_to`.

    Rodrigues' formula about the axis ``n_from x n_to`` by the angle between
    the two normals (rows: one frame each); where they are opposite
    (``n_from . n_to <= -1 + 1e-15``, the kernel's test) the frame is
    flipped, as trimesh2's ``rot_coord_sys``.
    """
    c = _dot(n_from, n_to)[:, None]
    k = np.cross(n_from, n_to)
    s = np.linalg.norm(k, axis=1, keepdims=True)
    k = k / np.where(s > 0, s, 1.0)

    def rot(x):
        r = x * c + np.cross(k, x) * s + k * _dot(k, x)[:, None] * (1.0 - c)
        return np.where(c <= -1.0 + 1e-15, -x, r)

    return rot(t1), rot(t2)


def _corner_areas(V, F, area):
    if area in ("mixed", "barycentric", "circumcentric"):
        from ...vertex_areas import corner_areas

        return corner_areas(V, F, area)
    return corner_area_array(V, F, area)


def rusinkiewicz_tensors(V, F, N, area="mixed", forms=None):
    """Reference for ``_rusink_core.rusinkiewicz_tensors``: the vertex sums before the division.

    At every vertex p with normal n_p and frame ``(t1, t2) =
    tangent_frames(N)``: for every face f around p with a form (the ones
    :func:`face_second_fundamental_forms` does not skip), the frame turned
    into the face's plane by :func:`rotate_frame` (from n_p to the face
    normal), ``r1, r2``, and the sums

    ``ka = sum_f A_{f,p} II_f(r1, r1)``, ``kb = sum_f A_{f,p} II_f(r1, r2)``,
    ``kc = sum_f A_{f,p} II_f(r2, r2)``, ``A = sum_f A_{f,p}``,

    with ``II_f(a, b) = (a.u, a.v) II_f (b.u, b.v)^T`` in the face frame and
    ``A_{f,p}`` the corner area (`area`: ``"mixed"``, ``"barycentric"``,
    ``"circumcentric"`` or ``"voronoi"``). `forms` replaces the face forms
    by a given ``(II, T, B)`` (NaN rows skipped). A loop over the corners
    of the faces, each adding to its vertex.

    Returns ``(ka, kb, kc, A)``, each (n,).
    """
    n = len(V)
    II, T, B = face_second_fundamental_forms(V, F, N) if forms is None else forms
    C = _corner_areas(V, F, area)
    T1, T2 = tangent_frames(N)
    good = ~np.isnan(II).any(axis=(1, 2))
    f_ok = np.flatnonzero(good)
    ka, kb, kc, A = np.zeros(n), np.zeros(n), np.zeros(n), np.zeros(n)
    u, v = T[f_ok], B[f_ok]
    nf = np.cross(u, v)
    for j in range(3):                                      # corner j of every face
        p = F[f_ok, j]
        r1, r2 = rotate_frame(T1[p], T2[p], N[p], nf)
        a1 = np.stack([_dot(r1, u), _dot(r1, v)], axis=1)
        a2 = np.stack([_dot(r2, u), _dot(r2, v)], axis=1)
        w = C[f_ok, j]
        form = II[f_ok]
        np.add.at(ka, p, w * np.einsum("fi,fij,fj->f", a1, form, a1))
        np.add.at(kb, p, w * np.einsum("fi,fij,fj->f", a1, form, a2))
        np.add.at(kc, p, w * np.einsum("fi,fij,fj->f", a2, form, a2))
        np.add.at(A, p, w)
    return ka, kb, kc, A


def rusinkiewicz_curvature(V, F, normals=None, area="mixed", forms=None):
    """Reference for :func:`curvlib.rusinkiewicz_curvature`.

    The normals default to Max's (``vertex_normals(V, F, "max")``); the
    vertex tensor is ``(ka, kb, kc) / A`` of :func:`rusinkiewicz_tensors`,
    diagonalised by :func:`numpy.linalg.eigh`. NaN where ``A <= 0`` or the
    normal is undefined. `forms` (``(II, T, B)``) replaces the face forms,
    e.g. by the misprinted ones of errata 5.
    """
    V, F = np.asarray(V, dtype=np.float64), np.asarray(F)
    N = vertex_normals(V, F, "max") if normals is None else np.asarray(normals, dtype=np.float64)
    ka, kb, kc, A = rusinkiewicz_tensors(V, F, N, area, forms)
    T1, T2 = tangent_frames(N)
    valid = (A > 0) & (np.linalg.norm(N, axis=1) > 0.5)
    sA = np.where(valid, A, 1.0)
    return _result(*_principal(ka / sA, kb / sA, kc / sA, T1, T2), valid)


def taubin_curvature(V, F):
    """Reference for :func:`curvlib.taubin_curvature` (Taubin 1995), one vertex at a time.

    At vertex p with area-weighted unit normal n (``vertex_normals(V, F,
    "area")``) and every neighbour q: ``d = q - p``, the unit tangent
    ``t = (I - n n^T) d / |(I - n n^T) d|``, the normal curvature
    ``kappa = -2 n.d / |d|^2`` and the weight ``w_pq`` = the area of the one
    or two faces at the edge pq, normalised to sum 1 at p. An edge along
    the normal (``|(I - n n^T) d|^2 <= 1e-24 |d|^2``) gets no weight.
    ``M = sum_q w_pq kappa t t^T`` in the tangent frame; its eigenvalues
    ``l1 <= l2`` give ``kmin = 3 l1 - l2``, ``kmax = 3 l2 - l1``.
    """
    V, F = np.asarray(V, dtype=np.float64), np.asarray(F)
    n = len(V)
    N = vertex_normals(V, F, "area")
    T1, T2 = tangent_frames(N)
    w = {}                                   # (p, q) -> the area of the faces at the edge
    for face, area in zip(F.tolist(), 0.5 * np.linalg.norm(np.cross(V[F[:, 1]] - V[F[:, 0]], V[F[:, 2]] - V[F[:, 0]]), axis=1)):
        for j in range(3):
            for q in (face[(j + 1) % 3], face[(j + 2) % 3]):
                w[face[j], q] = w.get((face[j], q), 0.0) + area
    (p, q), wpq = np.array(list(w)).T, np.array(list(w.values()))
    d = V[q] - V[p]
    dt = d - _dot(N[p], d)[:, None] * N[p]
    keep = (_dot(dt, dt) > 1e-24 * _dot(d, d)) & (_dot(d, d) > 0)
    p, d, dt, wpq = p[keep], d[keep], dt[keep], wpq[keep]
    t = _unit(dt)
    kappa = -2.0 * _dot(N[p], d) / _dot(d, d)
    M, total = np.zeros((n, 3, 3)), np.zeros(n)
    for i in range(len(p)):                  # one edge at a time
        M[p[i]] += wpq[i] * kappa[i] * np.outer(t[i], t[i])
        total[p[i]] += wpq[i]
    valid = (total > 0) & (np.linalg.norm(N, axis=1) > 0.5)
    M /= np.where(valid, total, 1.0)[:, None, None]
    a, b, c = (np.einsum("pi,pij,pj->p", x, M, y) for x, y in ((T1, T1), (T1, T2), (T2, T2)))
    l1, l2, d1, d2 = _principal(a, b, c, T1, T2)
    return _result(3 * l1 - l2, 3 * l2 - l1, d1, d2, valid)


def corrected_measures(V, F, U):
    """Reference for ``_rusink_core.corrected_measures``: the corrected curvature measures of every face.

    With the normals u linearly interpolated on the face ``(x0, x1, x2)``,
    ``ub = (u0 + u1 + u2) / 3``, ``x0j = xj - x0`` and ``u0j = uj - u0``
    (Lachaud et al. 2020):

    - ``mu0 = ½ ub.(x01 x x02)``,
    - ``mu1 = ½ ub.((u2 - u1) x x0 + (u0 - u2) x x1 + (u1 - u0) x x2)``,
    - ``mu2 = ½ u0.(u1 x u2)``,
    - ``muXY[X, Y] = ½ ub.(u02[Y] (X x x01) - u01[Y] (X x x02))`` for the
      coordinate axes X, Y.

    Returns ``mu0, mu1, mu2`` (m,) and ``muXY`` (m, 3, 3), not symmetrised;
    all faces at once.
    """
    x0, x1, x2 = V[F[:, 0]], V[F[:, 1]], V[F[:, 2]]
    u0, u1, u2 = U[F[:, 0]], U[F[:, 1]], U[F[:, 2]]
    ub = (u0 + u1 + u2) / 3.0
    x01, x02 = x1 - x0, x2 - x0
    mu0 = 0.5 * _dot(ub, np.cross(x01, x02))
    mu1 = 0.5 * _dot(ub, np.cross(u2 - u1, x0) + np.cross(u0 - u2, x1) + np.cross(u1 - u0, x2))
    mu2 = 0.5 * _dot(u0, np.cross(u1, u2))
    muXY = np.empty((len(F), 3, 3))
    for X, axis in enumerate(np.eye(3)):
        for Y in range(3):
            muXY[:, X, Y] = 0.5 * _dot(ub, (u2 - u0)[:, Y, None] * np.cross(axis, x01)
                                       - (u1 - u0)[:, Y, None] * np.cross(axis, x02))
    return mu0, mu1, mu2, muXY


def _k_ring(F, n, k):
    """The k-ring of every vertex (itself included), by breadth-first search over the edges."""
    nbr = [set() for _ in range(n)]
    for a, b, c in F:
        nbr[a] |= {b, c}
        nbr[b] |= {a, c}
        nbr[c] |= {a, b}
    rings = []
    for p in range(n):
        ring, front = {p}, {p}
        for _ in range(k):
            front = set().union(*(nbr[q] for q in front)) - ring
            ring |= front
        rings.append(ring)
    return rings


def corrected_curvature(V, F, normals=None, rings=1, hk="tensor"):
    """Reference for :func:`curvlib.corrected_curvature` with `rings` (not `radius`), one vertex at a time.

    At vertex p the measures of :func:`corrected_measures` are summed over
    the faces with a vertex in the ``(rings - 1)``-ring of p. The principal
    curvatures and directions are the eigenpairs of ``-sym(sum muXY) / sum
    mu0`` restricted to the tangent plane of u_p (frame ``tangent_frames``);
    ``hk="measures"`` puts ``sum mu1 / (2 sum mu0)`` and ``sum mu2 / sum
    mu0`` in H and K. NaN where ``sum mu0 <= 0`` or u_p is undefined.
    """
    V, F = np.asarray(V, dtype=np.float64), np.asarray(F)
    n = len(V)
    U = vertex_normals(V, F, "max") if normals is None else np.asarray(normals, dtype=np.float64)
    mu0, mu1, mu2, muXY = corrected_measures(V, F, U)
    near = _k_ring(F, n, rings - 1)
    star = [[] for _ in range(n)]                 # the faces around every vertex
    for f, face in enumerate(F.tolist()):
        for q in face:
            star[q].append(f)
    S0, S1, S2, SXY = np.zeros(n), np.zeros(n), np.zeros(n), np.zeros((n, 3, 3))
    for p in range(n):
        faces = sorted(set().union(*(star[q] for q in near[p])))
        S0[p], S1[p], S2[p], SXY[p] = mu0[faces].sum(), mu1[faces].sum(), mu2[faces].sum(), muXY[faces].sum(axis=0)
    valid = (S0 > 0) & (_dot(U, U) > 0.25)
    s0 = np.where(valid, S0, 1.0)
    M = -(SXY + SXY.transpose(0, 2, 1)) / 2 / s0[:, None, None]
    T1, T2 = tangent_frames(U)
    a, b, c = (np.einsum("pi,pij,pj->p", x, M, y) for x, y in ((T1, T1), (T1, T2), (T2, T2)))
    out = _result(*_principal(a, b, c, T1, T2), valid)
    if hk == "tensor":
        return out
    H, K = np.where(valid, S1 / (2 * s0), np.nan), np.where(valid, S2 / s0, np.nan)
    return Curvature(K, H, out.kmin, out.kmax, out.dmin, out.dmax)
