"""Blocked, vectorised kernels of :func:`curvlib.quadric_curvature` (private).

The k-ring neighbourhoods come from :mod:`curvlib._neighbourhoods`. The fit visits the vertices grouped by neighbourhood size: a block of
vertices with (nearly) the same count is laid out as a padded ``(K, nb)``
table of neighbour indices, padded with the vertex itself (a zero offset, so
the padding adds exact zeros to every sum); the 17 distinct moments of the
normal equations are fused product-sums over the K axis, and the 5x5 systems
are factored and solved column-wise (one array per matrix entry). Blocks
hold about :data:`_BLOCK_PAIRS` (vertex, neighbour) pairs so that the
reused work buffers stay in cache. The conditioning test of each fit is
decided from its LDL^T factorisation where bounds suffice (see
:func:`fit_block`).
"""

import numpy as np

from . import _tol

_BLOCK_PAIRS = 1 << 15   # (vertex, neighbour) pairs per block: work buffers of ~0.25 MB each
_MIN_BLOCK = 16          # vertices per block at least (huge neighbourhoods: bounded work buffers)
_FIT_BLOCK = 1 << 13     # vertices per block of the column-wise 5x5 solves

# conditioning test on the Jacobi-scaled normal matrix Mn (unit diagonal,
# so 1 <= lam_max <= trace = 5): a vertex passes iff lam_min > _COND * lam_max.
_COND = 1e-10


def dot3(a, b):
    """Dot product over the first axis (coordinates first), as :func:`curvlib._corners.dot3`."""
    out = a[0] * b[0]
    out += a[1] * b[1]
    out += a[2] * b[2]
    return out


def angle_normals(V, F, normals=True):
    """Angle-weighted unit vertex normals and the mean edge length h of a checked mesh.

    Equal (to rounding) to ``vertex_normals(V, F, "angle")`` and to the mean
    over the faces of their three side lengths, from one face cross product
    per face instead of one per corner (the weights and the degenerate-face
    and cancellation tests are those of :func:`curvlib.vertex_normals`;
    ``tests/test_quadric_curvature.py`` checks the agreement). With
    ``normals=False`` only h is computed (``(None, h)``).
    """
    n = len(V)
    VT = np.ascontiguousarray(V.T)
    FT = np.ascontiguousarray(F.T)
    e = np.empty((3, 3, len(F)))   # e[k, i] = coordinate k of P[i+1] - P[i]
    for k in range(3):
        p0, p1, p2 = VT[k][FT[0]], VT[k][FT[1]], VT[k][FT[2]]
        np.subtract(p1, p0, out=e[k, 0])
        np.subtract(p2, p1, out=e[k, 1])
        np.subtract(p0, p2, out=e[k, 2])
    l2 = dot3(e, e)                 # (3, m) squared side lengths
    h = float(np.sqrt(l2).mean())
    if not normals:
        return None, h
    # corner i: a = e_i, b = -e_{i-1}; the face normal a x b at corner 0, as curvlib._corners orders it
    a, b = e[:, 0], -e[:, 2]
    c = np.empty((3, len(F)))
    np.subtract(a[1] * b[2], a[2] * b[1], out=c[0])
    np.subtract(a[2] * b[0], a[0] * b[2], out=c[1])
    np.subtract(a[0] * b[1], a[1] * b[0], out=c[2])
    cn = np.sqrt(dot3(c, c))
    ok = ~(cn <= _tol.DEGENERATE * np.max(l2, axis=0))   # curvlib._degenerate.degenerate_faces
    cos = np.empty((3, len(F)))       # a . b = -e_i . e_{i-1} at the three corners
    for i in range(3):
        cos[i] = -dot3(e[:, i], e[:, i - 1])
    theta = np.arctan2(cn, cos)       # interior angles (3, m)
    theta *= ok                       # degenerate faces are skipped
    unit = c / np.where(ok, cn, 1.0)
    f = FT.ravel()
    N = np.empty((3, n))
    for k in range(3):
        N[k] = np.bincount(f, weights=(theta * unit[k]).ravel(), minlength=n)
    total = np.bincount(f, weights=theta.ravel(), minlength=n)   # the weights' norms (|unit| = 1)
    norm = np.sqrt(dot3(N, N))
    good = norm > 1e-14 * total
    N *= np.where(good, 1.0 / np.where(good, norm, 1.0), 0.0)
    out = np.ascontiguousarray(N.T)
    return out, h


class _Workspace:
    """Reused block buffers: fresh (K, nb) temporaries of ~0.25 MB each would be mmap'ed and page-faulted every block."""

    def __init__(self):
        self.size = 0

    def get(self, K, nb):
        """Views ``D, P`` (3, K, nb) float and ``idx, pos`` (K, nb) intp."""
        sz = K * nb
        if sz > self.size:
            self.size = sz
            self.f = np.empty(6 * sz)
            self.i = np.empty(2 * sz, dtype=np.intp)
        return (self.f[:3 * sz].reshape(3, K, nb), self.f[3 * sz:6 * sz].reshape(3, K, nb),
                self.i[:sz].reshape(K, nb), self.i[sz:2 * sz].reshape(K, nb))


def _moments(idx, rows, Vc, frames, out, D, P, count=None):
    """The 17 distinct neighbourhood sums of one block into `out` (17, nb), from the padded index table `idx` (K, nb).

    `frames` (3, 3, nb) are (t1, t2, n) / h of the block's vertices (frame,
    coordinate); `Vc` the 3 coordinate arrays of all vertices; `D`, `P`
    (3, K, nb) work buffers. With `count` (nb,) (the points of each
    neighbourhood, the vertex included: the fit with a constant term),
    `out` is (21, nb) and its last rows are ``sum x, sum y, count, sum z``
    (the padding adds zero to the first two and the last; the count is
    given, not summed).
    """
    for k in range(3):   # offsets q - p
        np.take(Vc[k], idx, out=D[k], mode="clip")   # (valid indices; 'raise' would buffer out)
        D[k] -= Vc[k][rows]
    for f in range(3):   # local coordinates (x, y, z) / h
        np.einsum("ckn,cn->kn", D, frames[f], out=P[f])
    x, y, z = P
    x2, xy, y2 = D
    np.multiply(x, x, out=x2)
    np.multiply(x, y, out=xy)
    np.multiply(y, y, out=y2)
    pairs = ((x2, x2), (x2, xy), (x2, y2), (xy, y2), (y2, y2),   # x^4 x^3y x^2y^2 xy^3 y^4
             (x2, x), (x2, y), (xy, y), (y2, y),               # x^3 x^2y xy^2 y^3
             (x, x), (x, y), (y, y),                           # x^2 xy y^2
             (x2, z), (xy, z), (y2, z), (x, z), (y, z))        # x^2z xyz y^2z xz yz
    for k, (a, b) in enumerate(pairs):
        np.einsum("kn,kn->n", a, b, out=out[k])
    if count is not None:   # the moments of the constant column
        np.einsum("kn->n", x, out=out[17])
        np.einsum("kn->n", y, out=out[18])
        out[19] = count
        np.einsum("kn->n", z, out=out[20])


def _fit(S):
    """Solve the Jacobi-scaled 5x5 (or, with a constant term, 6x6) normal equations of one block, column-wise.

    Returns ``(coef, ok, ambiguous, Mn, rn, dg)``: the coefficients (a, b, c,
    d, e) (5, nb) (and the constant f, (6, nb), when `S` has the 21 rows of
    the fit with a constant term), the vertices that certainly pass the
    conditioning test, those the cheap bounds cannot decide (their scaled
    matrix Mn (n_amb, nu, nu) and right-hand side rn (n_amb, nu) for an exact
    test, else None), and the Jacobi scaling dg (nu, nb); see
    :func:`fit_block`. The bounds hold for ``nu = 6`` too (``lam_max <= 6``).
    """
    s40, s31, s22, s13, s04, s30, s21, s12, s03, s20, s11, s02 = S[:12]
    # phi = (x^2, xy, y^2, x, y)
    M = [[s40, s31, s22, s30, s21],
         [s31, s22, s13, s21, s12],
         [s22, s13, s04, s12, s03],
         [s30, s21, s12, s20, s11],
         [s21, s12, s03, s11, s02]]
    r = S[12:17]
    nu = 5
    if len(S) == 21:   # phi = (x^2, xy, y^2, x, y, 1)
        s10, s01, s00 = S[17:20]
        last = [s20, s11, s02, s10, s01]
        for i in range(5):
            M[i].append(last[i])
        M.append(last + [s00])
        r = S[[12, 13, 14, 15, 16, 20]]
        nu = 6
    dg = np.sqrt(np.array([M[i][i] for i in range(nu)]))
    dg[dg == 0] = 1.0   # (zero rows: a zero pivot below, rejected)
    idg = 1.0 / dg
    A = [[None] * nu for _ in range(nu)]
    for i in range(nu):
        for j in range(i + 1):
            A[i][j] = A[j][i] = M[i][j] * (idg[i] * idg[j])
    b = r * idg
    # LDL^T without pivoting; pivots d_j >= lam_min (Schur complements of leading blocks)
    L = [[None] * nu for _ in range(nu)]
    LD = [[None] * nu for _ in range(nu)]   # L[i][k] * D[k]
    D = [None] * nu
    with np.errstate(divide="ignore", invalid="ignore", over="ignore"):
        for j in range(nu):
            dj = A[j][j].copy()
            for k in range(j):
                dj -= L[j][k] * LD[j][k]
            D[j] = dj
            for i in range(j + 1, nu):
                lij = A[i][j].copy()
                for k in range(j):
                    lij -= L[i][k] * LD[j][k]
                LD[i][j] = lij
                L[i][j] = lij / dj
        Dm = np.array(D)
        pivots_ok = (Dm > 0.5 * _COND).all(axis=0)   # else lam_min <= min pivot < _COND <= _COND lam_max: fails
        # trace of Mn^-1 = sum_k |row k of L^-1|^2 / d_k >= 1 / lam_min
        X = [[None] * nu for _ in range(nu)]
        tr = 1.0 / D[0]
        for k in range(1, nu):
            acc = 1.0
            for i in range(k):
                xki = -L[k][i]
                for j in range(i + 1, k):
                    xki = xki - L[k][j] * X[j][i]
                X[k][i] = xki
                acc = acc + xki * xki
            tr = tr + acc / D[k]
        # lam_min >= 1/tr, lam_max <= nu <= 6: tr < 1e9 passes; lam_min <= nu/tr, lam_max >= 1: tr > 1e11 fails
        ok = pivots_ok & (tr < 0.1 / _COND)
        ambiguous = pivots_ok & ~ok & ~(tr > 10.0 / _COND)
        # solve L D L^T w = b
        y = [None] * nu
        for i in range(nu):
            yi = b[i].copy()
            for k in range(i):
                yi -= L[i][k] * y[k]
            y[i] = yi
        w = [None] * nu
        for i in range(nu - 1, -1, -1):
            wi = y[i] / D[i]
            for k in range(i + 1, nu):
                wi -= L[k][i] * w[k]
            w[i] = wi
        coef = np.array(w) / dg
    Mn = rn = None
    if ambiguous.any():
        Mn = np.array([[A[i][j][ambiguous] for j in range(nu)] for i in range(nu)]).transpose(2, 0, 1)
        rn = b[:, ambiguous].T
    return coef, ok, ambiguous, Mn, rn, dg


def fit_block(S):
    """Coefficients (5, nb) and the validity mask of one block's normal-equation sums `S` (17, nb).

    The exact test of the fit (``lam_min > 1e-10 lam_max`` of the
    Jacobi-scaled normal matrix) is decided from the LDL^T factorisation
    (pivots, ``trace(Mn^-1)``) where those bounds decide it; only the rare
    vertices these bounds leave undecided (``1e9 <= trace(Mn^-1) <= 1e11``)
    get an eigenvalue pass (and, if they pass, an LU solve).
    """
    coef, ok, ambiguous, Mn, rn, dg = _fit(S)
    if Mn is not None:
        lam = np.linalg.eigvalsh(Mn)
        passed = lam[:, 0] > _COND * lam[:, -1]
        where = np.flatnonzero(ambiguous)
        ok[where[passed]] = True
        if passed.any():
            coef[:, where[passed]] = (np.linalg.solve(Mn[passed], rn[passed][:, :, None])[:, :, 0] / dg[:, where[passed]].T).T
    return coef, ok


def shape_operator(coef, h):
    """The fitted graph's shape operator ``(s11, s12, s22)`` in the minimally rotated vertex frame, divided by h."""
    a, b, c, d, e = coef
    W = np.sqrt(1.0 + d * d + e * e)
    mx, my, mz = -d / W, -e / W, 1.0 / W
    # parameter coordinates of the minimally rotated frame (tangent to the graph)
    j11 = 1.0 - mx * mx / (1.0 + mz)
    j12 = -mx * my / (1.0 + mz)
    j22 = 1.0 - my * my / (1.0 + mz)
    # II = -Hess / W in parameter coordinates, then J^T II J (orthonormal basis)
    h11, h12, h22 = -2.0 * a / W, -b / W, -2.0 * c / W
    s11 = j11 * (h11 * j11 + h12 * j12) + j12 * (h12 * j11 + h22 * j12)
    s12 = j11 * (h11 * j12 + h12 * j22) + j12 * (h12 * j12 + h22 * j22)
    s22 = j12 * (h11 * j12 + h12 * j22) + j22 * (h12 * j12 + h22 * j22)
    return s11 / h, s12 / h, s22 / h


def fit_all(V, starts, counts, indices, candidates, T1, T2, N, h, interpolate=True):
    """Shape operators ``(3, n)`` and validity of the quadric fits at the `candidates`.

    Row i's neighbourhood (i itself included) is ``indices[starts[i]:starts[i] + counts[i]]``.
    With ``interpolate=False`` the fit has a constant term (6 unknowns, the
    vertex one of the data points); the shape operator of the fitted graph
    above the vertex depends on its first and second derivatives only, so
    :func:`shape_operator` is the same.
    The moments are gathered in blocks of about :data:`_BLOCK_PAIRS` pairs,
    the 5x5 systems solved in blocks of :data:`_FIT_BLOCK` vertices.
    """
    n = len(V)
    Vc = [np.ascontiguousarray(V[:, k]) for k in range(3)]
    order = candidates[np.argsort(counts[candidates], kind="stable")]
    Fs = np.empty((3, 3, len(order)))   # (frame, coordinate, vertex), divided by h
    for f, X in enumerate((T1, T2, N)):
        for k in range(3):
            np.divide(np.ascontiguousarray(X[:, k])[order], h, out=Fs[f, k])
    csorted = counts[order]
    ssorted = starts[order]
    total = len(order)
    S = np.empty((17 if interpolate else 21, total))
    ws = _Workspace()
    i = 0
    while i < total:
        nb = max(_MIN_BLOCK, _BLOCK_PAIRS // int(csorted[i]))
        j = min(i + nb, total)
        rows = order[i:j]
        K = int(csorted[j - 1])
        D, P, idx, pos = ws.get(K, j - i)
        slot = np.arange(K)[:, None]
        if csorted[i] == K:   # one size (sorted: the usual case)
            np.add(slot, ssorted[i:j], out=pos)
            np.take(indices, pos, out=idx, mode="clip")
        else:                 # pad with the vertex itself: a zero offset, exact zeros in every sum
            c = csorted[i:j]
            np.add(np.minimum(slot, c - 1), ssorted[i:j], out=pos)
            np.take(indices, pos, out=idx, mode="clip")
            np.copyto(idx, rows, where=slot >= c)
        _moments(idx, rows, Vc, Fs[:, :, i:j], S[:, i:j], D, P, None if interpolate else csorted[i:j])
        i = j
    shape = np.empty((3, total))
    ok = np.empty(total, dtype=bool)
    for i in range(0, total, _FIT_BLOCK):
        j = min(i + _FIT_BLOCK, total)
        coef, ok[i:j] = fit_block(S[:, i:j])
        coef[:, ~ok[i:j]] = 0.0
        shape[:, i:j] = shape_operator(coef[:5], h)
    out = np.zeros((3, n))
    out[:, order] = shape
    valid = np.zeros(n, dtype=bool)
    valid[order] = ok
    return out, valid
