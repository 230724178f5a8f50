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
from ._simplify import drop_abs, tidy

__all__ = ["total_gaussian_curvature", "total_geodesic_curvature", "Integral", "gauss_bonnet_of_revolution",
           "GaussBonnetOfRevolution"]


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


class GaussBonnetOfRevolution(NamedTuple):
    """The pieces of Gauss–Bonnet on a surface of revolution (:func:`gauss_bonnet_of_revolution`)."""

    K: sp.Expr
    """Gaussian curvature ``-rho''/rho``, from the metric ``ds^2 + rho^2 dtheta^2`` (Brioschi)."""
    area_element: sp.Expr
    """``sqrt(EG - F^2) = rho``: ``dA = rho ds dtheta``."""
    total_K: sp.Expr
    """``integral of K dA = 2 pi (rho'(a) - rho'(b))``."""
    boundary: sp.Expr
    """``integral of kappa_g ds`` over the boundary parallels (the ends off the axis), oriented as in (5.16)."""
    total: sp.Expr
    """``total_K + boundary``, with ``rho' = 1`` at a pole at a and ``-1`` at b for a symbolic rho: ``2 pi chi``."""
    chi: int
    """Euler characteristic of the piece: the number of ends on the axis (annulus 0, disk 1, sphere 2)."""


def _end_derivative(rho, s, c):
    return sp.diff(rho, s).subs(s, c)


def gauss_bonnet_of_revolution(rho, z, s, a, b, *, poles=None):
    """Gauss–Bonnet (5.11), (5.16) derived on an arbitrary surface of revolution with a unit-speed profile.

    The profile ``s -> (rho(s), z(s))``, ``a <= s <= b``, with
    ``rho'^2 + z'^2 = 1``, turns about the z-axis into
    ``X(s, theta) = (rho cos theta, rho sin theta, z)``. Sympy does each step:

    - the first fundamental form of X is ``E = rho'^2 + z'^2 = 1``,
      ``F = 0``, ``G = rho^2``, so ``dA = rho ds dtheta``;
    - Brioschi's formula (:func:`gaussian_curvature_from_metric`) on it gives
      ``K = -rho''/rho``;
    - ``integral of K dA = -2 pi integral_a^b rho'' ds = 2 pi (rho'(a) - rho'(b))``;
    - a boundary parallel ``s = c`` off the axis, traversed with the surface
      on its left (:func:`geodesic_curvature_from_metric`, orientation of the
      chart ``(s, theta)``), has ``kappa_g = -rho'(a)/rho(a)`` at ``c = a``
      and ``+rho'(b)/rho(b)`` at ``c = b``, and length ``2 pi rho(c)``;
    - an end on the axis (``rho = 0``, a pole) is a point, not a boundary;
      the surface is smooth there only if the profile meets the axis at a
      right angle, ``rho'(a) = 1`` (``rho'(b) = -1``).

    So the ``rho'`` terms cancel in pairs and the total is
    ``2 pi chi``: 0 for a band (both ends are boundaries), ``2 pi`` for a
    cap (one pole), ``4 pi`` for a closed surface (two poles). If a pole
    has ``0 < rho' < 1`` (a cone point), the total falls short
    by ``2 pi (1 - rho')``, the angle defect that (5.17) assigns to the
    vertex of a mesh.

    Parameters
    ----------
    rho, z : sympy expressions in `s`
        The profile; undefined functions (``sp.Function("rho")(s)``) are
        welcome, in which case unit speed is assumed. Concrete profiles
        must have ``rho'^2 + z'^2 = 1``.
    s : sympy Symbol
        Arc length of the profile.
    a, b : numbers or sympy expressions
        The ends, ``a < b``.
    poles : iterable of {"a", "b"}, optional
        Which ends lie on the axis. Default: the ends where ``rho``
        simplifies to 0 (none, for an undefined rho).

    Returns
    -------
    GaussBonnetOfRevolution
        ``(K, area_element, total_K, boundary, total, chi)``.

    Raises
    ------
    MetricError
        If `s` is not a Symbol, the profile is not unit speed, or `poles`
        names something other than "a" and "b".

    Examples
    --------
    >>> import sympy as sp
    >>> from curvlib.smooth import gauss_bonnet_of_revolution
    >>> s, a, b = sp.symbols("s a b", real=True)
    >>> rho, z = sp.Function("rho", positive=True)(s), sp.Function("z")(s)
    >>> gb = gauss_bonnet_of_revolution(rho, z, s, a, b)          # a band: two boundary parallels
    >>> gb.K
    -Derivative(rho(s), (s, 2))/rho(s)
    >>> gb.total_K
    2*pi*(Derivative(rho(a), a) - Derivative(rho(b), b))
    >>> gb.total, gb.chi
    (0, 0)
    >>> gauss_bonnet_of_revolution(rho, z, s, a, b, poles="ab").total       # a closed surface
    4*pi

    A concrete cap: the unit sphere's profile from the north pole to the
    polar angle 1.

    >>> cap = gauss_bonnet_of_revolution(sp.sin(s), sp.cos(s), s, 0, 1)
    >>> cap.total_K, cap.boundary, cap.total, cap.chi
    (2*pi*(1 - cos(1)), 2*pi*cos(1), 2*pi, 1)
    """
    from .metric import MetricError, gaussian_curvature_from_metric, geodesic_curvature_from_metric

    if not isinstance(s, sp.Symbol):
        raise MetricError(f"s must be a sympy Symbol; got {s!r}")
    try:
        rho, z, a, b = (sp.sympify(e) for e in (rho, z, a, b))
    except (sp.SympifyError, TypeError):
        raise MetricError("rho, z must be sympy expressions in s and a, b numbers or expressions") from None
    theta = sp.Dummy("theta", real=True)
    X = sp.Matrix([rho * sp.cos(theta), rho * sp.sin(theta), z])
    Xs, Xt = X.diff(s), X.diff(theta)
    E, F, G = (sp.simplify(e) for e in (Xs.dot(Xs), Xs.dot(Xt), Xt.dot(Xt)))
    speed2 = sp.diff(rho, s) ** 2 + sp.diff(z, s) ** 2
    symbolic = bool(rho.atoms(sp.core.function.AppliedUndef) | z.atoms(sp.core.function.AppliedUndef))
    if symbolic:
        E = sp.simplify(E.subs(speed2, 1))            # unit speed, assumed
    elif sp.simplify(speed2 - 1) != 0:
        raise MetricError(f"the profile must have unit speed: rho'^2 + z'^2 = {sp.simplify(speed2)}, not 1")
    if E != 1:
        raise MetricError(f"the profile must have unit speed: E = rho'^2 + z'^2 = {E}, not 1")
    K = gaussian_curvature_from_metric(E, F, G, s, theta)
    dA = drop_abs(sp.sqrt(E * G - F ** 2).simplify(), [rho])
    # fundamental theorem of calculus by hand (an antiderivative, then its ends), so that the rho'(end)
    # terms carry the variable s and not an integration dummy
    primitive = sp.integrate(sp.integrate(K * dA, (theta, 0, 2 * sp.pi)), s)
    if primitive.has(sp.Integral):
        raise MetricError(f"sympy could not integrate K dA = {K * dA} ds dtheta in closed form")
    total_K = primitive.subs(s, b) - primitive.subs(s, a)
    total_K = sp.factor_terms(total_K) if symbolic else sp.simplify(total_K)

    if poles is None:
        poles = [name for name, c in (("a", a), ("b", b)) if sp.simplify(rho.subs(s, c)) == 0]
    poles = set(poles)
    if not poles <= {"a", "b"}:
        raise MetricError(f"poles must name the ends 'a' and/or 'b'; got {sorted(poles)}")
    t = sp.Dummy("t", real=True)
    boundary = sp.Integer(0)
    for name, c, curve in (("a", a, (a, -t)), ("b", b, (b, t))):
        if name in poles:
            continue
        kg = geodesic_curvature_from_metric(E, F, G, s, theta, curve, t)
        length_element = sp.sqrt(G.subs(s, c))
        kg, length_element = (drop_abs(e, [rho.subs(s, c)]) for e in (kg, length_element))
        boundary += sp.integrate(sp.simplify(kg * length_element), (t, 0, 2 * sp.pi))
    total = total_K + boundary
    if symbolic:
        # smoothness at a pole: the profile meets the axis at a right angle
        total = total.xreplace({_end_derivative(rho, s, a): 1} if "a" in poles else {})
        total = total.xreplace({_end_derivative(rho, s, b): -1} if "b" in poles else {})
    return GaussBonnetOfRevolution(K, dA, total_K, sp.simplify(boundary), sp.simplify(total), len(poles))
