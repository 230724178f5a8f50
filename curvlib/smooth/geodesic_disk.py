"""Geodesic circles about any point of any surface: the series from the metric, and numerically shot geodesics.

:func:`geodesic_circle_at` computes the circumference ``C(r)`` and area
``A(r)`` of the geodesic circle of radius r about a point p as polynomials
in r, from the first fundamental form only (no symmetry assumed);
:func:`shoot_geodesic_circle` measures the same two numbers by integrating
the geodesic equations and the Jacobi equation with scipy, for checking the
series and for drawing the geodesics.
"""

from fractions import Fraction
from math import factorial
from typing import NamedTuple

import numpy as np
import sympy as sp

from .geodesic_circle import GeodesicCircle
from ._metric_det import det_W
from .metric import MetricError, christoffel_symbols, metric_of

__all__ = ["geodesic_circle_at", "shoot_geodesic_circle", "ShotGeodesicCircle"]


# --- truncated polynomials: {exponent tuple: coefficient} ------------------------------------------------------

def _add(p, q, c=1):
    out = dict(p)
    for e, a in q.items():
        out[e] = out.get(e, 0) + c * a
    return out


def _mul(p, q, keep):
    out = {}
    for e1, a in p.items():
        for e2, b in q.items():
            e = tuple(i + j for i, j in zip(e1, e2))
            if keep(e):
                out[e] = out.get(e, 0) + a * b
    return out


def _scale(p, c):
    return {e: c * a for e, a in p.items()}


def _diff(p, k):
    out = {}
    for e, a in p.items():
        if e[k]:
            f = list(e)
            f[k] -= 1
            out[tuple(f)] = out.get(tuple(f), 0) + e[k] * a
    return out


def _const(c, nvars):
    return {(0,) * nvars: c}


def _inverse(p, keep, order, one):
    """1/p as a truncated series (p has a nonzero constant term)."""
    n = len(next(iter(p)))
    zero = (0,) * n
    p0 = p[zero]
    delta = {e: a / p0 for e, a in p.items() if e != zero}
    out, term = _const(one, n), _const(one, n)
    for _ in range(order):
        term = _scale(_mul(term, delta, keep), -1)
        out = _add(out, term)
    return _scale(out, one / p0)


def _compose(jet, gx, gy, keep):
    """jet(x, y) with x -> gx, y -> gy (series in (s, a1, a2) without constant term)."""
    deg = max((sum(e) for e in jet), default=0)
    one = _const(1, 3)
    xp, yp = [one], [one]
    for _ in range(deg):
        xp.append(_mul(xp[-1], gx, keep))
        yp.append(_mul(yp[-1], gy, keep))
    out = {}
    for (i, j), c in jet.items():
        out = _add(out, _mul(xp[i], yp[j], keep), c)
    return out


def _integrate_twice(p):
    """s-series p -> its double integral from 0 (variable 0 is s)."""
    return {(e[0] + 2,) + e[1:]: a / ((e[0] + 1) * (e[0] + 2)) for e, a in p.items()}


# --- the series ----------------------------------------------------------------------------------------------

def _jet(expr, u, v, point, deg, number):
    """Taylor coefficients of expr at point up to total degree deg: {(i, j): c} for x^i y^j."""
    out = {}
    du = sp.sympify(expr)
    for i in range(deg + 1):
        dv = du
        for j in range(deg + 1 - i):
            c = dv.subs({u: point[0], v: point[1]}, simultaneous=True) / (factorial(i) * factorial(j))
            c = number(c)
            if c != 0:
                out[(i, j)] = c
            dv = dv.diff(v)
        du = du.diff(u)
    return out


def _number_exact(c):
    c = sp.nsimplify(c) if isinstance(c, sp.Float) else sp.sympify(c)
    if c.has(sp.zoo, sp.nan, sp.oo, -sp.oo):
        raise MetricError("the metric or its derivatives are not finite at the point")
    if c.is_Rational:
        return Fraction(int(c.p), int(c.q))
    return sp.expand(c)


def _number_float(c):
    try:
        return float(sp.sympify(c).evalf(20))
    except TypeError:
        raise MetricError(f"cannot evaluate {c} to a float: give numbers for all symbols, or use exact=True") from None


def _to_sympy(c):
    if isinstance(c, Fraction):
        return sp.Rational(c.numerator, c.denominator)
    if isinstance(c, float):
        return sp.Integer(int(c)) if c.is_integer() else sp.Float(c)
    return sp.simplify(c)


def _series_coefficients(E, F, G, u, v, point, order, exact):
    """Mean of sqrt(G_polar)(s, theta) over theta, coefficients of s^0 .. s^order, and K(p)."""
    number = _number_exact if exact else _number_float
    norm = (lambda c: sp.expand(c) if isinstance(c, sp.Expr) else c)
    D, M = order - 1, order - 3
    jets = [_jet(c, u, v, point, D, number) for c in (E, F, G)]
    zero2 = (0, 0)
    E0, F0, G0 = (j.get(zero2, 0) for j in jets)
    W0 = norm(E0 * G0 - F0 * F0)
    if W0 == 0 or (not isinstance(W0, sp.Expr) and (W0 < 0 or E0 <= 0)) or (
            isinstance(W0, sp.Expr) and W0.is_positive is False):
        raise MetricError(f"the metric is not positive definite at the point {tuple(point)} "
                          f"(E = {E0}, F = {F0}, G = {G0})")
    one = Fraction(1) if exact else 1.0

    def keep_xy(d):
        return lambda e: e[0] + e[1] <= d

    def nrm(p):
        return {e: norm(a) for e, a in p.items() if norm(a) != 0}

    # Brioschi's formula on the jets, truncated to degree M
    Ej, Fj, Gj = jets
    k = keep_xy(M)

    def m(*ps):
        out = ps[0]
        for q in ps[1:]:
            out = _mul(out, q, k)
        return out

    def det3(A):
        return _add(_add(m(A[0][0], _add(m(A[1][1], A[2][2]), m(A[1][2], A[2][1]), -1)),
                         m(A[0][1], _add(m(A[1][0], A[2][2]), m(A[1][2], A[2][0]), -1)), -1),
                    m(A[0][2], _add(m(A[1][0], A[2][1]), m(A[1][1], A[2][0]), -1)))

    half = one / 2
    Eu, Ev, Fu, Fv, Gu, Gv = _diff(Ej, 0), _diff(Ej, 1), _diff(Fj, 0), _diff(Fj, 1), _diff(Gj, 0), _diff(Gj, 1)
    a11 = _add(_add(_scale(_diff(Ev, 1), -half), _diff(Fu, 1)), _scale(_diff(Gu, 0), -half))
    M1 = [[a11, _scale(Eu, half), _add(Fu, Ev, -half)],
          [_add(Fv, Gu, -half), Ej, Fj],
          [_scale(Gv, half), Fj, Gj]]
    M2 = [[{}, _scale(Ev, half), _scale(Gu, half)],
          [_scale(Ev, half), Ej, Fj],
          [_scale(Gu, half), Fj, Gj]]
    Wj = nrm(_add(m(Ej, Gj), m(Fj, Fj), -1))
    Kj = nrm(m(_add(det3(M1), det3(M2), -1), _inverse(nrm(m(Wj, Wj)), k, M, one)))
    K0 = Kj.get(zero2, 0)

    # Christoffel symbols' jets to degree M - 2
    keep_s = (lambda d: (lambda e: e[0] <= d))
    a1, a2 = {(0, 1, 0): one}, {(0, 0, 1): one}
    s1 = {(1, 0, 0): one}
    gamma = [m3 for m3 in (_mul(s1, a1, keep_s(M)), _mul(s1, a2, keep_s(M)))]
    if M >= 2:
        kk = keep_xy(M - 2)
        Winv = _inverse(Wj, kk, M - 2, one)
        g = [[Ej, Fj], [Fj, Gj]]
        ginv = [[_mul(Gj, Winv, kk), _scale(_mul(Fj, Winv, kk), -1)],
                [_scale(_mul(Fj, Winv, kk), -1), _mul(Ej, Winv, kk)]]
        dg = [[[_diff(g[i][j], q) for q in range(2)] for j in range(2)] for i in range(2)]
        first = [[[_scale(_add(_add(dg[j][l][i], dg[i][l][j]), dg[i][j][l], -1), half) for l in range(2)]
                  for j in range(2)] for i in range(2)]
        Gam = [[[nrm(_add(_mul(ginv[kq][0], first[i][j][0], kk), _mul(ginv[kq][1], first[i][j][1], kk)))
                 for j in range(2)] for i in range(2)] for kq in range(2)]
        # geodesic through p with initial velocity a = (a1, a2): gamma'' = -Gamma(gamma)(gamma', gamma')
        ka = keep_s(M - 2)
        for _ in range(M - 1):
            dgam = [_diff(c, 0) for c in gamma]
            G_at = [[[_compose(Gam[kq][i][j], gamma[0], gamma[1], ka) for j in range(2)] for i in range(2)]
                    for kq in range(2)]
            new = []
            for kq in range(2):
                acc = {}
                for i in range(2):
                    for j in range(2):
                        acc = _add(acc, _mul(_mul(G_at[kq][i][j], dgam[i], ka), dgam[j], ka), -1)
                new.append(nrm(_add(_mul(s1, [a1, a2][kq], keep_s(M)), _integrate_twice(acc))))
            gamma = new
    kappa = nrm(_compose(Kj, gamma[0], gamma[1], keep_s(M)))

    # Jacobi equation f'' + K(gamma(s)) f = 0, f(0) = 0, f'(0) = 1, as a series in s to s^order
    kf = keep_s(order)
    f = s1
    for _ in range(order):
        f = nrm(_add(s1, _integrate_twice(_mul(kappa, f, keep_s(order - 2))), -1))
        f = {e: c for e, c in f.items() if kf(e)}

    # mean over the unit circle of the metric at p: a homogeneous P of degree 2k averages to
    # (h^ij d_i d_j)^k P / (4^k k!^2), h = g(p)^-1  (theta = angle in an orthonormal frame)
    h00, h01, h11 = G0 / W0, -F0 / W0, E0 / W0

    def lap(p):
        return _add(_add(_scale(_diff(_diff(p, 1), 1), h00), _scale(_diff(_diff(p, 1), 2), 2 * h01)),
                    _scale(_diff(_diff(p, 2), 2), h11))

    means = []
    for n in range(order + 1):
        total = 0
        for d in range(0, n + 1, 2):
            P = {e: c for e, c in f.items() if e[0] == n and e[1] + e[2] == d}
            if not P:
                continue
            kd = d // 2
            for _ in range(kd):
                P = lap(P)
            total = norm(total + P.get((n, 0, 0), 0) / (4 ** kd * factorial(kd) ** 2))
        means.append(total)
    return means, K0


def geodesic_circle_at(S, point, r, order=5, *, exact=True):
    """Circumference and area of the geodesic circle of radius r about any point of any surface, as series in r.

    In geodesic polar coordinates ``(s, theta)`` about ``p = point`` the
    metric is ``ds^2 + g(s, theta)^2 dtheta^2`` and, along the geodesic
    ``gamma_theta`` leaving p in the direction ``cos(theta) e1 + sin(theta) e2``
    (an orthonormal frame of the metric at p), ``g`` solves the Jacobi
    equation ``g'' + K(gamma_theta(s)) g = 0``, ``g(0) = 0``, ``g'(0) = 1``.
    This function expands, from the metric alone: the metric's Taylor
    polynomial at p, K's by Brioschi's formula, the Christoffel symbols',
    each geodesic ``gamma_theta(s)`` from the geodesic equations, then
    ``K(gamma_theta(s))`` and ``g``; finally ``C(r) = integral of g(r, theta)
    dtheta`` over ``[0, 2 pi]`` and ``A(r) = integral of C`` from 0 to r.
    (The mean over theta of a polynomial in the direction is taken
    exactly, by a Laplacian of the metric at p, so no frame and no square
    root is ever formed.) Nothing assumes symmetry, and K is not sampled
    along one ray.

    The result (Bertrand–Diquet–Puiseux and its next term):

    ``C(r) = 2 pi r - (pi K / 3) r^3 + (pi K^2 / 60 - pi Delta K / 40) r^5 + O(r^7)``,
    ``A(r) = pi r^2 - (pi K / 12) r^4 + (pi K^2 / 360 - pi Delta K / 240) r^6 + O(r^8)``,

    with K and the Laplace–Beltrami ``Delta K`` (div grad, see
    :func:`laplace_beltrami`) at p. Every even power of r in C (odd in A)
    vanishes on every smooth surface: its coefficient is an odd polynomial
    in the direction, which averages to zero. (The r^5 term: along
    ``gamma_theta``, ``K = K + s dK(a) + s^2 Hess K(a, a) / 2 + ...`` and the
    Jacobi recursion gives ``g_5 = (K^2 / 6 - Hess K(a, a) / 2) / 20``, whose
    mean over the directions a is ``K^2 / 120 - Delta K / 80``.)

    Parameters
    ----------
    S : ParametricSurface, or a metric ``(E, F, G, u, v)``
        Only the first fundamental form is used; a bare metric (e.g. the
        hyperbolic half-plane) works the same way.
    point : pair
        Parameter values ``(u0, v0)`` of p, where the metric must be
        positive definite. Exact numbers (integers, rationals, ``pi/3``)
        keep ``exact=True`` exact.
    r : sympy Symbol
        The radius symbol of the returned polynomials.
    order : int, optional
        Highest power of r kept in C (``>= 3``; default 5); A is kept to
        ``r**(order + 1)``. C - series is ``O(r**(order + 2))`` for odd
        order (the next, even, term is zero). Orders 5 to 9 take one to
        three seconds on a polynomial graph at a general point.
    exact : bool, optional
        True (default): sympy arithmetic throughout. Rational data (a
        polynomial graph at a rational point) stay in exact fractions and
        are fast; other numbers (``sqrt(3)``, ``sin(1/2)``) or symbols are
        carried symbolically and each coefficient is simplified at the end,
        which can be slow. False: the metric's derivatives at p are
        evaluated to floats first and the coefficients are floats times
        ``pi``; use this for transcendental points such as a general point
        of an ellipsoid.

    Returns
    -------
    GeodesicCircle
        ``(C, A)``: polynomials in `r` (sympy expressions).

    Raises
    ------
    MetricError
        Bad surface/metric, order, radius symbol, or a point where the
        metric is singular.

    See Also
    --------
    shoot_geodesic_circle : the same C and A measured by integrating geodesics.
    geodesic_circle_series : the rotationally symmetric model (K depending on the distance only).

    Examples
    --------
    A graph with no symmetry, at a rational point, exactly:

    >>> import sympy as sp
    >>> from curvlib.smooth import graph, geodesic_circle_at
    >>> x, y, r = sp.symbols("x y r", real=True)
    >>> S = graph(x**2 / 2 + x * y / 3 - y**2 + x**3 / 5, x, y)
    >>> C, A = geodesic_circle_at(S, (0, 0), r)
    >>> C
    -4997*pi*r**5/4860 + 19*pi*r**3/27 + 2*pi*r
    >>> sp.expand(-3 * C.coeff(r, 3) / sp.pi) == S.K.subs({x: 0, y: 0})
    True

    The sphere of radius 2 (any point) and the hyperbolic half-plane, a
    metric without embedding:

    >>> from curvlib.smooth import catalogue
    >>> geodesic_circle_at(catalogue.sphere(2), (sp.pi / 3, 1), r, order=5).C
    pi*r**5/960 - pi*r**3/12 + 2*pi*r
    >>> geodesic_circle_at((1 / y**2, 0, 1 / y**2, x, y), (0, 1), r, order=5).A
    pi*r**6/360 + pi*r**4/12 + pi*r**2
    """
    E, F, G, u, v = metric_of(S)
    if not isinstance(order, int) or isinstance(order, bool) or order < 3:
        raise MetricError(f"order must be an integer >= 3; got {order!r}")
    if not isinstance(r, sp.Symbol):
        raise MetricError(f"r must be a sympy Symbol; got {r!r}")
    try:
        u0, v0 = (sp.sympify(c) for c in point)
    except (TypeError, ValueError, sp.SympifyError):
        raise MetricError(f"point must be a pair (u0, v0); got {point!r}") from None
    det_W(E, F, G)
    means, _ = _series_coefficients(E, F, G, u, v, (u0, v0), order, exact)
    coef = [_to_sympy(c) for c in means]
    C = sp.expand(2 * sp.pi * sum(c * r ** n for n, c in enumerate(coef)))
    A = sp.expand(2 * sp.pi * sum(c * r ** (n + 1) / (n + 1) for n, c in enumerate(coef)))
    return GeodesicCircle(C, A)


# --- numerical shooting ------------------------------------------------------------------------------------

class ShotGeodesicCircle(NamedTuple):
    """Result of :func:`shoot_geodesic_circle` (numpy arrays; ``m`` radii, ``n`` directions)."""

    r: np.ndarray
    """(m,) the radii."""
    C: np.ndarray
    """(m,) circumference of the geodesic circle of each radius."""
    A: np.ndarray
    """(m,) area of the geodesic disk of each radius."""
    theta: np.ndarray
    """(n,) direction angles in the orthonormal frame ``e1 = X_u / |X_u|``, ``e2`` (as ``S.tangent_frame()``)."""
    uv: np.ndarray
    """(m, n, 2) parameters of ``exp_p(r (cos theta e1 + sin theta e2))``."""
    xyz: object
    """(m, n, 3) the same points in R^3 for a ParametricSurface, None for a bare metric."""


def shoot_geodesic_circle(S, point, r, *, n_theta=64, rtol=1e-12, atol=1e-13):
    """Measure C(r) and A(r) by shooting geodesics from the point (scipy ``solve_ivp``).

    For ``n_theta`` equally spaced directions ``a(theta) = cos(theta) e1 +
    sin(theta) e2`` (orthonormal for the metric at p) this integrates, in
    parameter coordinates, the geodesic equations
    ``x'' + Gamma(x)(x', x') = 0`` together with the variation in theta,
    the Jacobi field ``J = d gamma / d theta``
    (``J'' = -dGamma(J)(x', x') - 2 Gamma(x', J')``, ``J(0) = 0``,
    ``J'(0) = a'(theta)``), and ``|J|`` along s. Then ``C(r) = integral of
    |J(r)| dtheta`` and ``A(r) = integral of integral |J| ds dtheta``, by the
    trapezoid rule in theta (spectrally accurate: the integrand is smooth
    and periodic). One ``solve_ivp`` call (DOP853) integrates all directions.

    Parameters
    ----------
    S : ParametricSurface or metric ``(E, F, G, u, v)``
        Numbers only (no free symbols besides the parameters).
    point : pair of numbers
    r : float or array_like of floats >= 0
        Radii; pass ``np.linspace(0, R, k)`` to get points along each
        geodesic for drawing it.
    n_theta : int, optional
        Number of directions (default 64).
    rtol, atol : float, optional
        Tolerances of ``solve_ivp``.

    Returns
    -------
    ShotGeodesicCircle
        ``(r, C, A, theta, uv, xyz)``.

    Raises
    ------
    MetricError
        Bad input, free symbols, a singular metric at the point, or a
        geodesic that leaves the domain where the metric is finite.

    Examples
    --------
    >>> import numpy as np, sympy as sp
    >>> from curvlib.smooth import catalogue, shoot_geodesic_circle
    >>> shot = shoot_geodesic_circle(catalogue.sphere(1), (1.2, 0.5), [0.5, 1.0])   # stays off the poles
    >>> np.allclose(shot.C, 2 * np.pi * np.sin([0.5, 1.0]), rtol=1e-10)
    True
    >>> np.allclose(shot.A, 2 * np.pi * (1 - np.cos([0.5, 1.0])), rtol=1e-10)
    True
    >>> shot.xyz.shape
    (2, 64, 3)
    """
    from scipy.integrate import solve_ivp

    E, F, G, u, v = metric_of(S)
    radii = np.atleast_1d(np.asarray(r, dtype=float))
    if radii.ndim != 1 or not np.all(np.isfinite(radii)) or (radii < 0).any():
        raise MetricError(f"r must be a number or 1-D array of numbers >= 0; got {r!r}")
    if not isinstance(n_theta, (int, np.integer)) or n_theta < 3:
        raise MetricError(f"n_theta must be an integer >= 3; got {n_theta!r}")
    try:
        u0, v0 = (float(c) for c in point)
    except (TypeError, ValueError):
        raise MetricError(f"point must be a pair of numbers (u0, v0); got {point!r}") from None
    free = set().union(*(sp.sympify(c).free_symbols for c in (E, F, G))) - {u, v}
    if free:
        raise MetricError(f"cannot shoot geodesics numerically with free symbols {sorted(map(str, free))}")
    Gam = christoffel_symbols(E, F, G, u, v)
    comps = [Gam[k][i, j] for k in range(2) for i in range(2) for j in range(i, 2)]
    dcomps = [c.diff(w) for c in comps for w in (u, v)]
    fG = sp.lambdify((u, v), comps, modules="numpy", cse=True)
    fdG = sp.lambdify((u, v), dcomps, modules="numpy", cse=True)
    fg = sp.lambdify((u, v), [E, F, G], modules="numpy", cse=True)
    g0 = np.array([float(c) for c in np.broadcast_arrays(*fg(u0, v0))], dtype=float).ravel()
    W0 = g0[0] * g0[2] - g0[1] ** 2
    if not (np.isfinite(W0) and W0 > 0 and g0[0] > 0):
        raise MetricError(f"the metric is not positive definite at the point ({u0}, {v0}): E, F, G = {g0}")
    # orthonormal frame at p: e1 = X_u / sqrt(E), e2 = (-F, E) / (sqrt(E) sqrt(W))
    c1 = np.array([1 / np.sqrt(g0[0]), 0.0])
    c2 = np.array([-g0[1], g0[0]]) / (np.sqrt(g0[0]) * np.sqrt(W0))
    theta = 2 * np.pi * np.arange(n_theta) / n_theta
    a = np.outer(np.cos(theta), c1) + np.outer(np.sin(theta), c2)
    da = np.outer(-np.sin(theta), c1) + np.outer(np.cos(theta), c2)
    n = n_theta
    ones = np.ones(n)

    def sym(vals):       # [G000, G001, G011, G100, G101, G111] -> (2, 2, 2, n) Gamma[k, i, j]
        out = np.empty((2, 2, 2, n))
        it = iter(vals)
        for k in range(2):
            for i in range(2):
                for j in range(i, 2):
                    out[k, i, j] = out[k, j, i] = np.asarray(next(it)) * ones
        return out

    def rhs(_, y):
        X, P, J, Q = y[0:2], y[2:4], y[4:6], y[6:8]
        with np.errstate(all="ignore"):
            Gm = sym(fG(X[0], X[1]))
            d = [np.asarray(c) * ones for c in fdG(X[0], X[1])]
            gg = [np.asarray(c) * ones for c in fg(X[0], X[1])]
        dG = np.empty((2, 2, 2, 2, n))     # dG[k, i, j, w] = d_w Gamma^k_ij
        it = iter(d)
        for k in range(2):
            for i in range(2):
                for j in range(i, 2):
                    for w in range(2):
                        dG[k, i, j, w] = dG[k, j, i, w] = next(it)
        acc = -np.einsum("kijn,in,jn->kn", Gm, P, P)
        jacc = -np.einsum("kijwn,wn,in,jn->kn", dG, J, P, P) - 2 * np.einsum("kijn,in,jn->kn", Gm, P, Q)
        norm2 = gg[0] * J[0] ** 2 + 2 * gg[1] * J[0] * J[1] + gg[2] * J[1] ** 2
        return np.concatenate([P, acc, Q, jacc, np.sqrt(np.maximum(norm2, 0))[None]]).ravel()

    y0 = np.concatenate([np.full((1, n), u0), np.full((1, n), v0), a.T, np.zeros((2, n)), da.T,
                         np.zeros((1, n))]).ravel()
    rmax = float(radii.max())
    if rmax > 0:
        sol = solve_ivp(lambda t, y: rhs(t, y.reshape(9, n)), (0.0, rmax), y0, method="DOP853",
                        t_eval=np.unique(radii), rtol=rtol, atol=atol)
        if sol.status != 0 or not np.all(np.isfinite(sol.y)):
            raise MetricError(f"geodesic integration failed ({sol.message}); the geodesics may leave the "
                              "region where the metric is regular: use a smaller r")
        ys = {t: sol.y[:, i].reshape(9, n) for i, t in enumerate(sol.t)}
    else:
        ys = {}
    ys[0.0] = y0.reshape(9, n)
    Y = np.stack([ys[float(t)] for t in radii])              # (m, 9, n)
    X, J, Aint = Y[:, 0:2], Y[:, 4:6], Y[:, 8]
    gg = [np.asarray(c) * np.ones_like(X[:, 0]) for c in fg(X[:, 0], X[:, 1])]
    norm = np.sqrt(np.maximum(gg[0] * J[:, 0] ** 2 + 2 * gg[1] * J[:, 0] * J[:, 1] + gg[2] * J[:, 1] ** 2, 0))
    C = 2 * np.pi * norm.mean(axis=1)
    A = 2 * np.pi * Aint.mean(axis=1)
    uv = np.moveaxis(X, 1, 2)                                 # (m, n, 2)
    xyz = S.numeric("X")(uv[..., 0], uv[..., 1]) if hasattr(S, "numeric") else None
    return ShotGeodesicCircle(radii, C, A, theta, uv, xyz)
