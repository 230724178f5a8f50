"""The blocked least-squares fit of a height-function polynomial (private toolkit).

The one fitting core of :func:`curvlib.quadric_curvature` (degree 2) and
:func:`curvlib.jet_curvature` (degree 2, 3 or 4), and of
:func:`curvlib.point_cloud_curvature`. At a vertex p with frame (t1, t2, n)
the neighbours are written in local coordinates ``(u, v, z)`` and
``z = sum c_ij u^i v^j`` (``1 <= i + j <= degree``, plus a constant with
``interpolate=False``) is fitted by least squares; :func:`shape_operator`
turns the first and second derivatives into the fitted graph's shape
operator.

Layout: the vertices are sorted by neighbourhood size; blocks of about
:data:`_BLOCK_PAIRS` (vertex, neighbour) pairs are laid out as a padded
``(K, nb)`` table of neighbour indices, padded with the vertex itself (a
zero offset: the padding adds exact zeros to every sum; the constant's
moments are not formed from the padded table). Per block, the local
coordinates are divided by a length (the quadric's global mean edge length
h, or each vertex's RMS neighbour distance for the jet) so every moment is of
order one, the monomials are formed once, and the distinct moments of the
normal equations are fused product-sums over the K axis (:func:`moments`).
The ``n x n`` systems (n = 5, 9, 14 unknowns, one more with a constant) are
Jacobi-scaled, factored by LDL^T and solved in blocks of :data:`_FIT_BLOCK`
vertices, one ``(n, nb)`` row of arrays per step (:func:`solve`); the
conditioning test ``lam_min > 1e-10 lam_max`` is decided from the
factorisation where its bounds suffice. From :data:`_THREADED` vertices on,
two threads share the work of the jet fits (halves of the sorted vertices,
disjoint outputs; numpy releases the GIL in its array loops); the quadric's
lighter fits (a global length h, :data:`_THREADED_H`) run in one thread, as
two gained nothing on a 1M-face torus.
"""

import functools
from concurrent.futures import ThreadPoolExecutor

import numpy as np

_BLOCK_PAIRS = 1 << 15   # (vertex, neighbour) pairs per block of moments: work buffers of ~0.25 MB each
_MIN_BLOCK = 16          # vertices per block at least (huge neighbourhoods: bounded work buffers)
_FIT_BLOCK = 1 << 13     # vertices per block of the n x n solves
_THREADED = 1 << 15      # from this many vertices on, two threads share the fits (per-vertex scales: the jet)
_THREADED_H = 1 << 62    # the same with a global length h (the quadric): never (measured: no gain, 1.08x slower)

# conditioning test on the Jacobi-scaled normal matrix Mn (unit diagonal, so
# 1 <= lam_max <= n): a vertex passes iff lam_min > _COND * lam_max.
_COND = 1e-10

#: The degrees of the fitted polynomial.
DEGREES = (2, 3, 4)


@functools.lru_cache(maxsize=None)
def layout(degree, constant=False):
    """The monomials, moments and index tables of the degree-`degree` jet.

    Returns a dict: ``exps`` the unknowns' exponents ``(i, j)`` (degree 1
    first: ``u, v, u^2, uv, v^2, u^3, ...``; with `constant`, the constant
    ``(0, 0)`` last), ``pairs`` the distinct matrix moments of degree 2 to
    ``2 degree``, each as a pair of monomial indices whose product it is
    (with `constant`, the moments ``sum u, sum v`` and the point count
    follow them in ``mom``, not formed from pairs), ``M`` the (n, n) table
    of moment indices of the normal matrix, ``n`` the number of unknowns,
    ``nmom`` the number of matrix moments, ``npairs`` of those formed from
    pairs.
    """
    exps = [(d - j, j) for d in range(1, degree + 1) for j in range(d + 1)]
    where = {e: k for k, e in enumerate(exps)}
    mom = [(d - j, j) for d in range(2, 2 * degree + 1) for j in range(d + 1)]
    pairs = []
    for i, j in mom:
        d1 = (i + j) // 2
        i1 = min(i, d1)
        pairs.append((where[(i1, d1 - i1)], where[(i - i1, j - (d1 - i1))]))
    npairs = len(mom)
    if constant:
        exps.append((0, 0))
        mom += [(1, 0), (0, 1), (0, 0)]
    mwhere = {e: k for k, e in enumerate(mom)}
    M = np.array([[mwhere[(a[0] + b[0], a[1] + b[1])] for b in exps] for a in exps])
    return {"exps": exps, "pairs": pairs, "M": M, "n": len(exps), "nmom": len(mom), "npairs": npairs,
            "constant": constant}


class Workspace:
    """Reused block buffers: fresh (K, nb) temporaries would be mmap'ed and page-faulted every block."""

    def __init__(self, nmono):
        self.size = 0
        self.nmono = nmono

    def get(self, K, nb):
        """Views ``D`` (3, K, nb), ``z`` (K, nb), ``mono`` (nmono, K, nb) float and ``idx, pos`` (K, nb) intp."""
        sz = K * nb
        if sz > self.size:
            self.size = sz
            self.f = np.empty((4 + self.nmono) * sz)
            self.i = np.empty(2 * sz, dtype=np.intp)
        D = self.f[:3 * sz].reshape(3, K, nb)
        z = self.f[3 * sz:4 * sz].reshape(K, nb)
        mono = self.f[4 * sz:(4 + self.nmono) * sz].reshape(self.nmono, K, nb)
        return D, z, mono, self.i[:sz].reshape(K, nb), self.i[sz:2 * sz].reshape(K, nb)


def moments(idx, rows, npts, Vc, frames, lay, out, scale, D, z, mono, h=None):
    """The distinct sums of one block into `out` (nmom + n, nb) and the vertices' scales into `scale` (nb,).

    `frames` (3, 3, nb) are (t1, t2, n) of the block's vertices (frame,
    coordinate), `npts` their neighbour counts (the vertex itself excluded).
    The local coordinates are divided by `h` (a global length, the quadric's
    mean edge length) if given, else by each vertex's RMS neighbour distance.
    With a constant term (``lay["constant"]``) the constant monomial is not
    formed (the padding would count in it): its moments ``sum u``,
    ``sum v``, ``sum z`` are sums of the other monomials (to which the
    padding adds zero) and the point count ``npts + 1`` is given.
    """
    for k in range(3):   # offsets q - p
        np.take(Vc[k], idx, out=D[k], mode="clip")   # (valid indices; 'raise' would buffer out)
        D[k] -= Vc[k][rows]
    if h is None:
        r2 = np.einsum("ckn,ckn->n", D, D)
        s = np.sqrt(r2 / np.maximum(npts, 1))
        s[~(s > 0)] = 1.0      # all neighbours on p: a zero matrix, rejected by the fit
        scale[:] = s
        fs = frames / s          # (3, 3, nb)
    else:
        scale[:] = h
        fs = frames / h
    np.einsum("ckn,cn->kn", D, fs[0], out=mono[0])   # u / s
    np.einsum("ckn,cn->kn", D, fs[1], out=mono[1])   # v / s
    np.einsum("ckn,cn->kn", D, fs[2], out=z)         # z / s
    exps = lay["exps"]
    nm = lay["n"] - lay["constant"]   # monomials formed (the constant is not)
    for k in range(2, nm):   # u^i v^j = u^(i-1) v^j * u (or u^0 v^(j-1) * v)
        i, j = exps[k]
        prev, f = (exps.index((i - 1, j)), 0) if i else (exps.index((i, j - 1)), 1)
        np.multiply(mono[prev], mono[f], out=mono[k])
    for k, (a, b) in enumerate(lay["pairs"]):
        np.einsum("kn,kn->n", mono[a], mono[b], out=out[k])
    m = lay["nmom"]
    for k in range(nm):
        np.einsum("kn,kn->n", z, mono[k], out=out[m + k])
    if lay["constant"]:
        p = lay["npairs"]
        np.einsum("kn->n", mono[0], out=out[p])       # sum u
        np.einsum("kn->n", mono[1], out=out[p + 1])   # sum v
        np.add(npts, 1, out=out[p + 2])               # the points, the vertex included
        np.einsum("kn->n", z, out=out[m + nm])        # sum z


def solve(S, lay, work=None):
    """Solve the Jacobi-scaled normal equations of one block (moments `S` (nmom + n, nb)).

    Returns ``(coef5, ok)``: the coefficients of ``u^2, uv, v^2, u, v``
    (the order of :func:`shape_operator`) (5, nb), and
    the vertices whose Jacobi-scaled normal matrix has
    ``lam_min > 1e-10 lam_max``. That test is
    decided from the LDL^T factorisation (pivots ``d_j >= lam_min``,
    ``1 / trace(Mn^-1) <= lam_min <= n / trace(Mn^-1)``, ``1 <= lam_max <= n``);
    the vertices the bounds leave undecided get an eigenvalue computation.
    `work` is an optional dict of reused buffers (only ever written below
    the diagonal, so their zero upper triangles stay zero).
    """
    n = lay["n"]
    Mi = lay["M"]
    nb = S.shape[1]
    diag = S[np.diagonal(Mi)]               # (n, nb): the normal matrix's diagonal
    dg = np.sqrt(diag)
    dg[dg == 0] = 1.0                       # (zero rows: a zero pivot below, rejected)
    idg = 1.0 / dg
    diag *= idg * idg                       # the scaled diagonal: 1 (to rounding), or 0
    b = S[lay["nmom"]:] * idg
    # L holds the scaled matrix's strict lower triangle, overwritten column by column by L of LDL^T
    if work is None:
        work = {}
    if work.get("nb", 0) < nb:
        work.update(nb=nb, L=np.zeros((n, n, nb)), X=np.zeros((n, n, nb)))
        work["X"][np.arange(n), np.arange(n)] = 1.0
    L = work["L"][:, :, :nb]
    X = work["X"][:, :, :nb]
    for j in range(n - 1):
        for i in range(j + 1, n):
            np.multiply(S[Mi[i, j]], idg[i], out=L[i, j])
            L[i, j] *= idg[j]
    Dp = np.empty((n, nb))
    W = np.empty((n, nb))
    tmp = np.empty((n, nb))
    with np.errstate(divide="ignore", invalid="ignore", over="ignore"):
        Dp[0] = diag[0]
        for j in range(n):
            if j:
                np.multiply(L[j, :j], Dp[:j], out=W[:j])
                Dp[j] = diag[j] - np.einsum("kn,kn->n", L[j, :j], W[:j])
            if j < n - 1:
                c = L[j + 1:, j]
                for k in range(j):
                    np.multiply(L[j + 1:, k], W[k], out=tmp[:n - j - 1])
                    c -= tmp[:n - j - 1]
                c /= Dp[j]
        pivots_ok = (Dp > 0.5 * _COND).all(axis=0)
        # X = L^-1 (unit lower triangular), row by row
        for k in range(1, n):   # (X's diagonal is 1, its upper triangle 0: never written)
            row = X[k, :k]
            np.negative(L[k, :k], out=row)
            for j in range(1, k):
                np.multiply(L[k, j], X[j, :j], out=tmp[:j])
                row[:j] -= tmp[:j]
        q = np.einsum("kin,kin->kn", X, X)
        tr = (q / Dp).sum(axis=0)                                           # trace(Mn^-1)
        ok = pivots_ok & (tr < 0.5 / (n * _COND))          # lam_min >= 1/tr > 2 n _COND >= _COND lam_max
        ambiguous = pivots_ok & ~ok & ~(tr > 2.0 * n / _COND)   # else lam_min <= n/tr < _COND/2: fails
        # w = Mn^-1 b = X^T D^-1 X b; only the first five unknowns are needed
        y = np.einsum("kin,in->kn", X, b) / Dp
        w = np.einsum("kin,kn->in", X[:, :5], y)
        coef = w * idg[:5]
    if ambiguous.any():
        where = np.flatnonzero(ambiguous)
        g = idg[:, where].T                                    # (na, n)
        Mn = S[:, where][Mi].transpose(2, 0, 1) * g[:, :, None] * g[:, None, :]
        lam = np.linalg.eigvalsh(Mn)
        passed = lam[:, 0] > _COND * lam[:, -1]
        ok[where[passed]] = True
        if passed.any():
            sol = np.linalg.solve(Mn[passed], b[:, where[passed]].T[:, :, None])[:, :5, 0]
            coef[:, where[passed]] = sol.T * idg[:5, where[passed]]
    # (u, v, u^2, uv, v^2) -> (a, b, c, d, e) of z = a u^2 + b uv + c v^2 + d u + e v
    return coef[[2, 3, 4, 0, 1]], ok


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


def mean_side_length(V, F):
    """The mean over the faces of their three side lengths: the length h that scales the quadric's fit."""
    P = [V[F[:, i]] for i in range(3)]
    l2 = np.array([((P[(i + 1) % 3] - P[i]) ** 2).sum(axis=1) for i in range(3)])
    return float(np.sqrt(l2).mean())


def fit_all(V, starts, counts, indices, candidates, T1, T2, N, degree, interpolate=True, h=None):
    """Shape operators ``(3, n)`` and validity of the polynomial fits at the `candidates`.

    Row i's neighbourhood (i itself included) is ``indices[starts[i]:starts[i] + counts[i]]``.
    With ``interpolate=False`` the polynomial has a constant term (one unknown
    more, the vertex one of the data points; the constant is the last
    unknown, so the first five are still ``u, v, u^2, uv, v^2``). `h`: the
    length the local coordinates are divided by (None: each vertex's RMS
    neighbour distance).
    """
    lay = layout(degree, not interpolate)
    nv = len(V)
    Vc = [np.ascontiguousarray(V[:, k]) for k in range(3)]
    order = candidates[np.argsort(counts[candidates], kind="stable")]
    Fs = np.empty((3, 3, len(order)))   # (frame, coordinate, vertex)
    for f, X in enumerate((T1, T2, N)):
        for k in range(3):
            Fs[f, k] = np.ascontiguousarray(X[:, k])[order]
    csorted = counts[order]
    ssorted = starts[order]
    total = len(order)
    out = np.zeros((3, nv))
    valid = np.zeros(nv, dtype=bool)

    def run(lo, hi):
        """Moments and fits of the sorted vertices lo:hi (disjoint output columns per call)."""
        S = np.empty((lay["nmom"] + lay["n"], hi - lo))
        scale = np.empty(hi - lo)
        ws = Workspace(lay["n"] - lay["constant"])
        work = {}
        i = lo
        while i < hi:
            nb = max(_MIN_BLOCK, _BLOCK_PAIRS // int(csorted[i]))
            j = min(i + nb, hi)
            rows = order[i:j]
            K = int(csorted[j - 1])
            D, z, mono, idx, pos = ws.get(K, j - i)
            slot = np.arange(K)[:, None]
            if csorted[i] == K:   # one size (sorted: the usual case)
                np.add(slot, ssorted[i:j], out=pos)
                np.take(indices, pos, out=idx, mode="clip")
            else:                 # pad with the vertex itself: a zero offset, exact zeros in every sum
                c = csorted[i:j]
                np.add(np.minimum(slot, c - 1), ssorted[i:j], out=pos)
                np.take(indices, pos, out=idx, mode="clip")
                np.copyto(idx, rows, where=slot >= c)
            moments(idx, rows, csorted[i:j] - 1, Vc, Fs[:, :, i:j], lay, S[:, i - lo:j - lo], scale[i - lo:j - lo],
                    D, z, mono, h)
            i = j
        for i in range(lo, hi, _FIT_BLOCK):
            j = min(i + _FIT_BLOCK, hi)
            coef, ok = solve(S[:, i - lo:j - lo], lay, work)
            coef[:, ~ok] = 0.0
            rows = order[i:j]
            for k, sk in enumerate(shape_operator(coef, scale[i - lo:j - lo])):
                out[k, rows] = sk
            valid[rows] = ok

    if total >= (_THREADED if h is None else _THREADED_H):   # two threads, one half of the vertices each
        half = total // 2
        with ThreadPoolExecutor(max_workers=2) as pool:
            for f in [pool.submit(run, 0, half), pool.submit(run, half, total)]:
                f.result()
    else:
        run(0, total)
    return out, valid
