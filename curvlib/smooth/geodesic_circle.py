"""Circumference and area of geodesic circles, and the curvature limits (5.9), (5.10).

The limits are the Bertrand–Diquet–Puiseux theorem (1848): with ``C(r)`` and
``A(r)`` the circumference and area of the geodesic circle of radius r
about a point of Gaussian curvature K,

``C(r) = 2 pi r - pi K r^3 / 3 + O(r^5)``,  ``A(r) = pi r^2 - pi K r^4 / 12 + O(r^6)``

on every smooth surface (the r^4 term of C and the r^5 term of A vanish;
:func:`~curvlib.smooth.geodesic_circle_at` gives the next terms).

In geodesic polar coordinates ``(r, theta)`` the metric is
``dr^2 + G(r, theta) dtheta^2`` and, along each geodesic from the centre,
``sqrt(G)`` solves the Jacobi equation ``(sqrt G)'' + K sqrt(G) = 0`` with
``sqrt(G)(0) = 0``, ``(sqrt G)'(0) = 1``;
:func:`jacobi_series` solves it as a power series along one geodesic.
:func:`geodesic_circle_series` turns that into C and A when K depends on
the distance from the centre only (a rotationally symmetric surface about
its pole); about a general point of a general surface use
:func:`~curvlib.smooth.geodesic_circle_at`, which follows every direction.
"""

from typing import NamedTuple

import sympy as sp

from ..check_mesh import MeshError

__all__ = ["geodesic_circle", "geodesic_circle_series", "jacobi_series", "geodesic_circle_of_revolution",
           "curvature_from_circumference", "curvature_from_area", "GeodesicCircle"]


class GeodesicCircle(NamedTuple):
    """Circumference ``C`` and enclosed area ``A`` of a geodesic circle (sympy expressions)."""

    C: sp.Expr
    A: sp.Expr


def geodesic_circle(K, r):
    """Exact ``C(r)`` and ``A(r)`` on a surface of constant Gaussian curvature K.

    Sphere of radius R (``K = 1/R^2``): ``C = 2 pi R sin(r/R)``,
    ``A = 2 pi R^2 (1 - cos(r/R))``; plane: ``2 pi r``, ``pi r^2``;
    hyperbolic plane of curvature ``K = -1/a^2`` (and, for circles that do
    not wrap around, the pseudosphere with ``a = 1``):
    ``C = 2 pi a sinh(r/a)``, ``A = 2 pi a^2 (cosh(r/a) - 1)``.

    Parameters
    ----------
    K : number or sympy expression
        The curvature; its sign must be known to sympy (a number, or a
        symbol declared positive/negative, or ``1/R**2`` with R positive).
    r : sympy Symbol or expression
        Geodesic radius.

    Returns
    -------
    GeodesicCircle
        Named tuple ``(C, A)``.

    Raises
    ------
    MeshError
        If the sign of K is unknown.

    Examples
    --------
    >>> import sympy as sp
    >>> from curvlib.smooth import geodesic_circle
    >>> r, R = sp.symbols("r R", positive=True)
    >>> geodesic_circle(1 / R**2, r).C
    2*pi*R*sin(r/R)
    >>> geodesic_circle(-1, r)
    GeodesicCircle(C=2*pi*sinh(r), A=2*pi*(cosh(r) - 1))
    """
    K = sp.sympify(K)
    if K.is_zero:
        return GeodesicCircle(2 * sp.pi * r, sp.pi * r ** 2)
    if K.is_positive:
        a = 1 / sp.sqrt(K)
        return GeodesicCircle(2 * sp.pi * a * sp.sin(r / a), 2 * sp.pi * a ** 2 * (1 - sp.cos(r / a)))
    if K.is_negative:
        a = 1 / sp.sqrt(-K)
        return GeodesicCircle(2 * sp.pi * a * sp.sinh(r / a), 2 * sp.pi * a ** 2 * (sp.cosh(r / a) - 1))
    raise MeshError(f"the sign of K = {K} is unknown; declare its symbols positive or negative")


def jacobi_series(K, r, order=6):
    """Power series of ``g = sqrt(G)`` solving ``g'' + K(r) g = 0``, ``g(0) = 0``, ``g'(0) = 1``.

    Parameters
    ----------
    K : sympy expression
        Gaussian curvature along one radial geodesic, as a function of the
        arc length `r` from the centre: a constant (symbol) or an
        expression in `r` (it is expanded as a Taylor series in r). The
        result is ``sqrt(G)`` along that geodesic only; on a surface
        without rotational symmetry it differs from one direction to the
        next (see :func:`geodesic_circle_series`).
    r : sympy Symbol
    order : int, optional
        The result is exact up to, not including, ``r**order``.

    Returns
    -------
    sympy expression
        A polynomial in `r` of degree ``order - 1``.

    Examples
    --------
    >>> import sympy as sp
    >>> from curvlib.smooth import jacobi_series
    >>> r, K = sp.symbols("r K")
    >>> jacobi_series(K, r, 6)
    K**2*r**5/120 - K*r**3/6 + r
    """
    if not isinstance(order, int) or order < 2:
        raise MeshError(f"order must be an integer >= 2; got {order!r}")
    K = sp.sympify(K)
    if K.has(r):
        Kc = [sp.series(K, r, 0, order).removeO().coeff(r, i) if i else K.subs(r, 0) for i in range(order)]
    else:
        Kc = [K] + [sp.Integer(0)] * (order - 1)
    g = [sp.Integer(0), sp.Integer(1)] + [sp.Integer(0)] * (order - 2)
    for k in range(order - 2):   # (k+2)(k+1) g_{k+2} = -sum_{i+j=k} K_i g_j
        g[k + 2] = sp.expand(-sum(Kc[i] * g[k - i] for i in range(k + 1)) / ((k + 2) * (k + 1)))
    return sp.expand(sum(c * r ** i for i, c in enumerate(g)))


def geodesic_circle_series(K, r, order=6):
    """``C(r)`` and ``A(r)`` when K depends only on the distance r from the centre (rotational symmetry).

    ``C(r) = 2 pi sqrt(G)(r)`` with ``sqrt(G)`` from :func:`jacobi_series`
    and ``A(r) = integral of C`` from 0 to r. This is exact only when
    ``sqrt(G)`` is the same in every direction, i.e. when K is a function
    of the geodesic distance from the centre alone: a surface of
    constant curvature, or a surface of revolution about its pole. For
    constant K it gives ``C = 2 pi r - pi K r^3 / 3 + ...``,
    ``A = pi r^2 - pi K r^4 / 12 + ...`` (Bertrand–Diquet–Puiseux).

    Scope. On a smooth rotationally symmetric surface K is an *even*
    function of r (``K0 + K2 r^2 + ...``: a radial function is smooth at
    the pole only if it is even). An odd term ``K1 r`` has no smooth
    surface behind it, and it produces an ``r^4`` term ``-pi K1 r^4 / 6`` in
    C. In particular K sampled along one geodesic from a point of a
    general surface is *not* a valid input: there the linear part of K
    averages out over the directions and the r^4 coefficient of C is
    zero. For a general point of a general surface use
    :func:`~curvlib.smooth.geodesic_circle_at`. Only ``K(0)`` enters the
    limits (5.9) and (5.10), so they come out right either way.

    Parameters
    ----------
    K : sympy expression
        Constant, or an expression in `r`: the curvature at geodesic
        distance r from the centre, the same in every direction.
    r : sympy Symbol
    order : int, optional
        C is exact up to, not including, ``r**order`` (as :func:`jacobi_series`).

    Returns
    -------
    GeodesicCircle
        ``(C, A)``, polynomials in `r`.

    Raises
    ------
    MeshError
        If `order` is not an integer >= 2.

    Examples
    --------
    >>> import sympy as sp
    >>> from curvlib.smooth import geodesic_circle_series
    >>> r, K = sp.symbols("r K")
    >>> geodesic_circle_series(K, r, 4)
    GeodesicCircle(C=-pi*K*r**3/3 + 2*pi*r, A=-pi*K*r**4/12 + pi*r**2)

    A radial curvature ``K = 1 + K2 r^2`` (a surface of revolution about its
    pole); ``Delta K = 4 K2`` there, and the r^5 term is the
    ``pi K^2 / 60 - pi Delta K / 40`` of :func:`~curvlib.smooth.geodesic_circle_at`:

    >>> K2 = sp.Symbol("K2")
    >>> geodesic_circle_series(1 + K2 * r**2, r, 6).C
    -pi*K2*r**5/10 + pi*r**5/60 - pi*r**3/3 + 2*pi*r
    """
    g = jacobi_series(K, r, order)
    rr = sp.Dummy("rr")
    C = sp.expand(2 * sp.pi * g)
    A = sp.expand(sp.integrate(C.subs(r, rr), (rr, 0, r)))
    return GeodesicCircle(C, A)


def geodesic_circle_of_revolution(rho, z, t):
    """Geodesic circles about the pole of a surface of revolution, parametrised by the profile.

    The profile ``(rho(t), z(t))`` starts on the axis (``rho(0) = 0``); the
    geodesic circles about the pole are the parallels. Returns the geodesic
    radius ``r(t)`` (arc length of the profile), ``C(t) = 2 pi rho(t)`` and
    ``A(t)``, so the limits (5.9), (5.10) can be taken in t without
    inverting ``r(t)``.

    Returns
    -------
    r, C, A : sympy expressions in `t`

    Examples
    --------
    >>> import sympy as sp
    >>> from curvlib.smooth import geodesic_circle_of_revolution, curvature_from_circumference
    >>> t = sp.Symbol("t", positive=True)
    >>> r, C, A = geodesic_circle_of_revolution(sp.sin(t), 1 - sp.cos(t), t)  # unit sphere
    >>> r, C
    (t, 2*pi*sin(t))
    """
    rho, z = sp.sympify(rho), sp.sympify(z)
    if sp.simplify(rho.subs(t, 0)) != 0:
        raise MeshError(f"the profile must start on the axis: rho(0) = {rho.subs(t, 0)}, not 0")
    s = sp.Dummy("s", positive=True)
    ds = sp.sqrt(sp.diff(rho, t) ** 2 + sp.diff(z, t) ** 2)
    ds = sp.simplify(ds)
    r = sp.simplify(sp.integrate(ds.subs(t, s), (s, 0, t)))
    A = sp.simplify(sp.integrate((2 * sp.pi * rho * ds).subs(t, s), (s, 0, t)))
    return r, 2 * sp.pi * rho, A


def curvature_from_circumference(C, r, t=None):
    """(5.9): ``K = lim_{r -> 0+} 3 (2 pi r - C(r)) / (pi r^3)``.

    Parameters
    ----------
    C : sympy expression
        Circumference, as a function of `r` (or of `t` if given).
    r : sympy Symbol, or an expression in `t`
        The geodesic radius.
    t : sympy Symbol, optional
        Parameter in which C and r are given; the limit is then ``t -> 0+``.

    Examples
    --------
    >>> import sympy as sp
    >>> from curvlib.smooth import curvature_from_circumference, geodesic_circle
    >>> r, R = sp.symbols("r R", positive=True)
    >>> curvature_from_circumference(geodesic_circle(1 / R**2, r).C, r)
    R**(-2)
    """
    var = r if t is None else t
    return sp.simplify(sp.limit(3 * (2 * sp.pi * r - C) / (sp.pi * r ** 3), var, 0, "+"))


def curvature_from_area(A, r, t=None):
    """(5.10): ``K = lim_{r -> 0+} 12 (pi r^2 - A(r)) / (pi r^4)``; arguments as :func:`curvature_from_circumference`.

    Examples
    --------
    >>> import sympy as sp
    >>> from curvlib.smooth import curvature_from_area, geodesic_circle
    >>> r = sp.Symbol("r", positive=True)
    >>> curvature_from_area(geodesic_circle(-1, r).A, r)
    -1
    """
    var = r if t is None else t
    return sp.simplify(sp.limit(12 * (sp.pi * r ** 2 - A) / (sp.pi * r ** 4), var, 0, "+"))
