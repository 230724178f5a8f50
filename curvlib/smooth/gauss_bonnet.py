"""Integrals for Gauss–Bonnet (5.11), (5.16): total Gaussian curvature and boundary geodesic curvature.

For a compact surface patch M with boundary curves oriented so that M lies
to their left (seen from the side the normal points to),

``integral_M K dA + integral_dM kappa_g ds = 2 pi chi(M)``.
"""

from typing import NamedTuple

import sympy as sp
from scipy import integrate as _integrate
from scipy.special import roots_legendre

from ..check_mesh import MeshError
from ._simplify import tidy

__all__ = ["total_gaussian_curvature", "total_geodesic_curvature", "Integral"]


class Integral(NamedTuple):
    """Result of :func:`total_gaussian_curvature` / :func:`total_geodesic_curvature`."""

    value: object
    """sympy expression if ``exact``, else float."""
    exact: bool
    """True if sympy integrated in closed form; False if computed by quadrature (scipy)."""
    error: float
    """0 if exact, else an estimate of the quadrature error."""


def _interval(pair, what):
    try:
        a, b = (sp.sympify(x) for x in pair)
    except (TypeError, ValueError, sp.SympifyError):
        raise MeshError(f"{what} must be a pair (start, end); got {pair!r}") from None
    return a, b


def _has_root(expr):
    return any(not p.exp.is_Integer for p in expr.atoms(sp.Pow))


def _try_exact(expr, *limits):
    if _has_root(expr):
        return None
    res = sp.integrate(expr, *limits)
    if res.has(sp.Integral):
        return None
    return sp.simplify(res)


def _gauss_rect(f, u0, u1, v0, v1, n):
    x, w = roots_legendre(n)
    U = 0.5 * (u1 - u0) * x + 0.5 * (u1 + u0)
    V = 0.5 * (v1 - v0) * x + 0.5 * (v1 + v0)
    vals = f(U[:, None], V[None, :])
    return float(0.25 * (u1 - u0) * (v1 - v0) * (w @ vals @ w))


def total_gaussian_curvature(S, domain, *, method="auto", n=200):
    """``integral of K dA`` over a parameter rectangle, exactly if possible.

    Parameters
    ----------
    S : ParametricSurface
        Without free symbols besides the parameters if quadrature is needed.
    domain : ((u0, u1), (v0, v1))
        Parameter rectangle (numbers or sympy expressions).
    method : {"auto", "exact", "numeric"}, optional
        ``"auto"`` asks sympy when the integrand ``K * area_element`` has no
        square roots (and falls back to quadrature when sympy returns an
        unevaluated integral), otherwise uses tensor Gauss–Legendre
        quadrature with `n` nodes per direction.
    n : int, optional
        Quadrature nodes per direction; the error estimate compares with
        ``n // 2`` nodes.

    Returns
    -------
    Integral
        ``(value, exact, error)``: ``exact`` says which method gave `value`.

    Examples
    --------
    >>> import sympy as sp
    >>> from curvlib.smooth import catalogue, total_gaussian_curvature
    >>> total_gaussian_curvature(catalogue.torus(3, 1), ((0, 2 * sp.pi), (0, 2 * sp.pi)))
    Integral(value=0, exact=True, error=0.0)
    >>> res = total_gaussian_curvature(catalogue.ellipsoid(1, 2, 3), ((0, sp.pi), (0, 2 * sp.pi)))
    >>> res.exact, round(res.value / (4 * float(sp.pi)), 10)
    (False, 1.0)
    """
    if method not in ("auto", "exact", "numeric"):
        raise MeshError(f"method must be 'auto', 'exact' or 'numeric'; got {method!r}")
    try:
        (u0, u1), (v0, v1) = _interval(domain[0], "domain[0]"), _interval(domain[1], "domain[1]")
    except (TypeError, IndexError):
        raise MeshError(f"domain must be ((u0, u1), (v0, v1)); got {domain!r}") from None
    integrand = tidy(S.K * S.area_element, S.positive)
    if method != "numeric":
        res = None if (method == "auto" and _has_root(integrand)) else \
            _try_exact(integrand, (S.v, v0, v1), (S.u, u0, u1)) if method == "auto" else \
            sp.simplify(sp.integrate(integrand, (S.v, v0, v1), (S.u, u0, u1)))
        if res is not None and not res.has(sp.Integral):
            return Integral(res, True, 0.0)
        if method == "exact":
            raise MeshError("sympy could not integrate K dA in closed form; use method='numeric'")
    f = S.numeric(integrand)
    lims = [float(x) for x in (u0, u1, v0, v1)]
    q = _gauss_rect(f, *lims, n)
    q2 = _gauss_rect(f, *lims, max(n // 2, 2))
    return Integral(q, False, abs(q - q2))


def total_geodesic_curvature(S, curve, s, interval, *, method="auto"):
    """``integral of kappa_g ds`` along a curve ``s -> X(u(s), v(s))`` on the surface.

    The geodesic curvature is signed: positive when the curve turns towards
    ``n x T`` (to its left seen from the normal's side), so a boundary
    traversed with the surface on its left enters Gauss–Bonnet with a plus:
    ``integral K dA + integral kappa_g ds = 2 pi chi``. The integrand is
    ``gamma'' . (n x gamma') / |gamma'|^2`` (any parametrisation speed).

    Parameters
    ----------
    S : ParametricSurface
    curve : pair of sympy expressions in `s`
        ``(u(s), v(s))``.
    s : sympy Symbol
    interval : (s0, s1)
    method : {"auto", "exact", "numeric"}, optional
        As in :func:`total_gaussian_curvature`; numeric uses ``scipy.integrate.quad``.

    Returns
    -------
    Integral

    Examples
    --------
    >>> import sympy as sp
    >>> from curvlib.smooth import catalogue, total_geodesic_curvature
    >>> s = sp.Symbol("s", real=True)
    >>> a = sp.pi / 3                      # circle of latitude at polar angle a, unit sphere
    >>> total_geodesic_curvature(catalogue.sphere(1), (a, s), s, (0, 2 * sp.pi)).value
    pi
    """
    if method not in ("auto", "exact", "numeric"):
        raise MeshError(f"method must be 'auto', 'exact' or 'numeric'; got {method!r}")
    s0, s1 = _interval(interval, "interval")
    try:
        cu, cv = (sp.sympify(c) for c in curve)
    except (TypeError, ValueError):
        raise MeshError(f"curve must be a pair (u(s), v(s)); got {curve!r}") from None
    at = {S.u: cu, S.v: cv}
    g = S.X.subs(at, simultaneous=True)
    g1, g2 = g.diff(s), g.diff(s, 2)
    n = S.n.subs(at, simultaneous=True)
    integrand = sp.simplify(g2.dot(n.cross(g1)) / g1.dot(g1))
    if method != "numeric":
        res = _try_exact(integrand, (s, s0, s1)) if method == "auto" else \
            sp.simplify(sp.integrate(integrand, (s, s0, s1)))
        if res is not None and not res.has(sp.Integral):
            return Integral(res, True, 0.0)
        if method == "exact":
            raise MeshError("sympy could not integrate kappa_g ds in closed form; use method='numeric'")
    free = integrand.free_symbols - {s}
    if free:
        raise MeshError(f"cannot integrate numerically with free symbols {sorted(map(str, free))}")
    f = sp.lambdify(s, integrand, modules="numpy")
    val, err = _integrate.quad(lambda x: float(f(x)), float(s0), float(s1), limit=200)
    return Integral(val, False, err)
