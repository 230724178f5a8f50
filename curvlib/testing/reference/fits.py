"""Reference implementations of the height-function fits: the quadric and the jet, one vertex at a time.

Each function follows the method as the papers state it (Panozzo et al. 2010
for the quadric, Cazals & Pouget 2003 for the jet): at a vertex p with unit
normal n and tangent frame (t1, t2) the neighbours are written in local
coordinates ``(u, v, z)``, the polynomial ``z = sum c_ij u^i v^j`` is fitted
by ``np.linalg.lstsq`` (an SVD of the design matrix, no normal equations),
and the fitted graph's shape operator ``I^-1 II`` is expressed in
the vertex frame rotated minimally onto the fitted normal. Loops over the
vertices and Python sets for the neighbourhoods: slow on purpose, for
checking the blocked kernel :mod:`curvlib._polyfit` and the neighbourhood
patterns of :mod:`curvlib._neighbourhoods`.
"""

import numpy as np

#: A fit is accepted iff its normal matrix, scaled to a unit diagonal, has ``lam_min > COND * lam_max``.
COND = 1e-10


def exponents(degree, constant=False):
    """The fitted monomials' exponents ``(i, j)``: ``1 <= i + j <= degree`` (and ``(0, 0)`` with `constant`).

    Examples
    --------
    >>> exponents(2)
    [(1, 0), (0, 1), (2, 0), (1, 1), (0, 2)]
    >>> len(exponents(3)), len(exponents(4, constant=True))
    (9, 15)
    """
    exps = [(d - j, j) for d in range(1, degree + 1) for j in range(d + 1)]
    return exps + [(0, 0)] if constant else exps


def one_rings(F, n):
    """The one-ring of every vertex as a list of sets: the vertices sharing a face with it (itself if referenced)."""
    ring = [set() for _ in range(n)]
    for face in F:
        for i in face:
            ring[i].update(int(j) for j in face)
    return ring


def rings(F, n, k):
    """The `k`-ring of every vertex (itself included if referenced), as a list of sets.

    Examples
    --------
    >>> F = [[0, 1, 2], [1, 3, 2], [3, 4, 2]]
    >>> [sorted(r) for r in rings(F, 6, 1)]
    [[0, 1, 2], [0, 1, 2, 3], [0, 1, 2, 3, 4], [1, 2, 3, 4], [2, 3, 4], []]
    >>> sorted(rings(F, 6, 2)[0])
    [0, 1, 2, 3, 4]
    """
    one = one_rings(F, n)
    return [grow(r, one, k - 1) for r in one]


def grow(r, one, times):
    """The set `r` grown by `times` rings of the one-rings `one`."""
    r = set(r)
    for _ in range(times):
        r = set().union(r, *(one[j] for j in r))
    return r


def balls(V, F, radius):
    """The referenced vertices within distance `radius` of every referenced vertex (itself included), as sets."""
    V = np.asarray(V, dtype=float)
    referenced = np.zeros(len(V), dtype=bool)
    referenced[np.asarray(F).ravel()] = True
    ids = np.flatnonzero(referenced)
    out = [set() for _ in range(len(V))]
    for i in ids:
        d = np.linalg.norm(V[ids] - V[i], axis=1)
        out[i] = {int(j) for j in ids[d <= radius]} | {int(i)}
    return out


def tangent_frame(n):
    """An orthonormal tangent frame (t1, t2) with ``t1 x t2 = n``: t1 from the axis least aligned with n."""
    a = np.zeros(3)
    a[np.argmin(np.abs(n))] = 1.0
    t1 = a - (a @ n) * n
    t1 /= np.linalg.norm(t1)
    return t1, np.cross(n, t1)


def fit_vertex(P, p, t1, t2, n, degree=2, interpolate=True):
    """The shape operator ``(s11, s12, s22)`` in the frame (t1, t2) of the fit at p to the points `P`, or None.

    The polynomial of degree `degree` without (``interpolate=True``) or with
    a constant term is fitted to the points ``P`` (p itself among them, or
    not: a zero offset adds nothing without a constant term) by
    ``np.linalg.lstsq``. None when the fit is singular: the normal matrix
    scaled to a unit diagonal has ``lam_min <= COND lam_max``.
    Also returns that matrix's condition number ``lam_max / lam_min``.

    Examples
    --------
    >>> import numpy as np
    >>> u, v = np.meshgrid(np.linspace(-1, 1, 5), np.linspace(-1, 1, 5))
    >>> P = np.c_[u.ravel(), v.ravel(), 0.5 * u.ravel() ** 2 + 1.5 * v.ravel() ** 2]   # k = -1, -3 (+dn)
    >>> S, cond = fit_vertex(P, np.zeros(3), np.array([1.0, 0, 0]), np.array([0.0, 1, 0]), np.array([0.0, 0, 1]))
    >>> np.round(S, 12).tolist()
    [-1.0, 0.0, -3.0]
    """
    D = np.asarray(P, dtype=float) - p
    # lengths in units of the RMS neighbour distance s: a design of order one, which lstsq's SVD
    # solves to working accuracy at any scale of the mesh (raw u^4 next to u would not be)
    s = np.sqrt((D * D).sum() / max(len(D) - 1, 1)) or 1.0
    u, v, z = D @ t1 / s, D @ t2 / s, D @ n / s
    exps = exponents(degree, not interpolate)
    Phi = np.stack([u ** i * v ** j for i, j in exps], axis=1)
    M = Phi.T @ Phi
    dg = np.sqrt(np.diag(M))
    if not (dg > 0).all():
        return None, np.inf
    lam = np.linalg.eigvalsh(M / np.outer(dg, dg))
    if not lam[0] > COND * lam[-1]:
        return None, np.inf
    # back to the mesh's unit: z = sum c_ij u^i v^j scales as c_ij -> c_ij s^(1 - i - j)
    c = {(i, j): cij * s ** (1 - i - j) for (i, j), cij in zip(exps, np.linalg.lstsq(Phi, z, rcond=None)[0])}
    return shape_operator(c[(2, 0)], c[(1, 1)], c[(0, 2)], c[(1, 0)], c[(0, 1)]), lam[-1] / lam[0]


def shape_operator(a, b, c, d, e):
    """``(s11, s12, s22)`` of the graph ``z = a u^2 + b u v + c v^2 + d u + e v + ...`` at the origin.

    ``I = [[1 + d^2, d e], [d e, 1 + e^2]]`` and (curvlib's sign, +dn)
    ``II = -[[2a, b], [b, 2c]] / sqrt(1 + d^2 + e^2)`` in the parameters;
    the operator ``I^-1 II`` is returned in the orthonormal basis of the
    graph's tangent plane that is the frame rotated minimally onto the
    graph's normal ``m = (-d, -e, 1) / W`` (the parameter-space images of
    that basis are the columns of J below, so the operator is ``J^T II J``).
    """
    W = np.sqrt(1.0 + d * d + e * e)
    m = np.array([-d, -e, 1.0]) / W
    # the minimal rotation taking (0, 0, 1) to m, applied to (1, 0, 0) and (0, 1, 0), projected to (u, v)
    J = np.array([[1.0 - m[0] * m[0] / (1.0 + m[2]), -m[0] * m[1] / (1.0 + m[2])],
                  [-m[0] * m[1] / (1.0 + m[2]), 1.0 - m[1] * m[1] / (1.0 + m[2])]])
    II = -np.array([[2.0 * a, b], [b, 2.0 * c]]) / W
    S = J.T @ II @ J
    return np.array([S[0, 0], S[0, 1], S[1, 1]])


def fit_all(V, neighbourhoods, N, degree=2, interpolate=True, need=None):
    """Shape operators (3, n), validity (n,) and condition numbers (n,) of the fits at every vertex.

    `neighbourhoods` are sets (the vertex included), `N` (n, 3) unit normals
    (zero rows: no fit). A vertex is fitted if it has at least `need`
    neighbours besides itself (default: the unknowns and one spare). The
    frames are :func:`tangent_frame` of the normals.
    """
    V = np.asarray(V, dtype=float)
    n = len(V)
    need = len(exponents(degree)) + 1 if need is None else need
    S = np.zeros((3, n))
    valid = np.zeros(n, dtype=bool)
    cond = np.full(n, np.inf)
    for i in range(n):
        if len(neighbourhoods[i] - {i}) < need or not np.linalg.norm(N[i]) > 0.5:
            continue
        t1, t2 = tangent_frame(N[i])
        s, cond[i] = fit_vertex(V[sorted(neighbourhoods[i])], V[i], t1, t2, N[i], degree, interpolate)
        if s is not None:
            S[:, i], valid[i] = s, True
    return S, valid, cond


def principal(S, N):
    """kmin, kmax (n,) of the shape operators S (3, n) in the :func:`tangent_frame` of N; NaN where S is NaN."""
    kmin, kmax = np.full(S.shape[1], np.nan), np.full(S.shape[1], np.nan)
    for i in range(S.shape[1]):
        if np.isfinite(S[:, i]).all():
            kmin[i], kmax[i] = np.linalg.eigvalsh(np.array([[S[0, i], S[1, i]], [S[1, i], S[2, i]]]))
    return kmin, kmax


def quadric_curvature(V, F, N, rings_=2, radius=None, interpolate=True):
    """kmin, kmax of :func:`curvlib.quadric_curvature`, one vertex at a time, with the given normals `N`.

    The neighbourhood is the `rings_`-ring (or the ball of `radius`); one
    with fewer than 6 points besides the vertex is grown by 3 rings. NaN
    where the fit is singular or has too few points. Also returns the fits'
    condition numbers (:func:`fit_vertex`).

    Examples
    --------
    >>> import numpy as np, curvlib
    >>> s = curvlib.shapes.icosphere(3, radius=2.0)
    >>> kmin, kmax, cond = quadric_curvature(s.V, s.F, s.V / 2.0)   # a sphere of radius 2: k = 1/2
    >>> bool(np.allclose(kmin, 0.5, rtol=0.03) and np.allclose(kmax, 0.5, rtol=0.03))
    True
    """
    n = len(V)
    one = one_rings(F, n)
    nb = balls(V, F, radius) if radius is not None else rings(F, n, rings_)
    nb = [grow(r, one, 3) if len(r - {i}) < 6 else r for i, r in enumerate(nb)]
    S, valid, cond = fit_all(V, nb, N, 2, interpolate, need=6)
    S[:, ~valid] = np.nan
    return (*principal(S, N), cond)
