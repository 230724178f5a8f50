"""Intrinsic geometry from the first fundamental form alone: Brioschi's K, Christoffel symbols, Laplace–Beltrami.

Everything here takes a metric ``E du^2 + 2 F du dv + G dv^2`` given by its
three coefficients (sympy expressions in the two parameters ``u, v``); no
embedding in R^3 is needed, so the hyperbolic half-plane
``(dx^2 + dy^2) / y^2`` is as good an input as the first fundamental form
``S.I`` of a :class:`~curvlib.smooth.ParametricSurface` (use
:func:`metric_of` to get ``(E, F, G, u, v)`` from a surface). That K can be
computed this way is Gauss's Theorema Egregium (§5.5).
"""

import sympy as sp

from ..check_mesh import MeshError
from ._metric_det import det_W
from ._simplify import tidy

__all__ = ["MetricError", "metric_of", "gaussian_curvature_from_metric", "christoffel_symbols",
           "laplace_beltrami", "geodesic_curvature_from_metric"]


class MetricError(MeshError):
    """Raised for an unusable metric (bad parameters, ``EG - F^2`` identically 0, ...).

    A subclass of :class:`curvlib.MeshError` and so of :class:`ValueError`.

    Examples
    --------
    >>> import sympy as sp
    >>> from curvlib.smooth import MetricError, gaussian_curvature_from_metric
    >>> u, v = sp.symbols("u v", real=True)
    >>> try:
    ...     gaussian_curvature_from_metric(1, 1, 1, u, v)
    ... except MetricError as err:
    ...     print(err)
    degenerate metric: EG - F^2 = 0 identically (E = 1, F = 1, G = 1)
    """


def metric_of(S):
    """``(E, F, G, u, v)`` of a ParametricSurface, or a 5-sequence checked and passed through.

    Parameters
    ----------
    S : ParametricSurface or sequence ``(E, F, G, u, v)``

    Returns
    -------
    tuple
        ``(E, F, G, u, v)`` with E, F, G sympy expressions and u, v distinct Symbols.

    Raises
    ------
    MetricError
        If `S` is neither, or the parameters are not two distinct sympy Symbols.

    Examples
    --------
    >>> from curvlib.smooth import catalogue, metric_of
    >>> metric_of(catalogue.cylinder(2))
    (4, 0, 1, u, v)
    """
    if hasattr(S, "I") and hasattr(S, "params"):
        I = S.I
        return I[0, 0], I[0, 1], I[1, 1], S.u, S.v
    try:
        E, F, G, u, v = S
    except (TypeError, ValueError):
        raise MetricError("expected a ParametricSurface or a metric (E, F, G, u, v); "
                          f"got {type(S).__name__}") from None
    return _check(E, F, G, u, v)


def _check(E, F, G, u, v):
    if not (isinstance(u, sp.Symbol) and isinstance(v, sp.Symbol)) or u == v:
        raise MetricError(f"the parameters u, v must be two distinct sympy Symbols; got {u!r}, {v!r}")
    out = []
    for name, c in (("E", E), ("F", F), ("G", G)):
        try:
            c = sp.sympify(c)
        except (sp.SympifyError, TypeError):
            raise MetricError(f"{name} must be a sympy expression in {u}, {v}; got {c!r}") from None
        if not isinstance(c, sp.Expr) or getattr(c, "is_Matrix", False) or c.has(sp.zoo, sp.nan):
            raise MetricError(f"{name} must be a scalar sympy expression in {u}, {v}; got {c!r}")
        out.append(c)
    return (*out, u, v)


def gaussian_curvature_from_metric(E, F, G, u, v):
    """Gaussian curvature from ``E, F, G`` alone, by Brioschi's formula.

    ``K = (det M1 - det M2) / (EG - F^2)^2`` with

    ``M1 = [[-E_vv/2 + F_uv - G_uu/2, E_u/2, F_u - E_v/2], [F_v - G_u/2, E, F], [G_v/2, F, G]]``,
    ``M2 = [[0, E_v/2, G_u/2], [E_v/2, E, F], [G_u/2, F, G]]``.

    Only the metric and its first and second derivatives enter, so K is
    intrinsic (Theorema Egregium, §5.5); the formula holds for
    non-orthogonal charts (``F != 0``). On a :class:`ParametricSurface` it
    equals ``S.K = det(I^-1 II)``.

    Parameters
    ----------
    E, F, G : sympy expressions in `u`, `v`
        The coefficients of the metric ``E du^2 + 2 F du dv + G dv^2``.
        Other symbols (e.g. a radius) may appear.
    u, v : sympy Symbol
        The two (distinct) parameters.

    Returns
    -------
    sympy expression
        K, simplified with ``sympy.simplify`` when that is cheap (small
        expressions), otherwise as a cancelled quotient.

    Raises
    ------
    MetricError
        If `u`, `v` are not two distinct Symbols, a coefficient is not a
        scalar expression, or ``EG - F^2`` vanishes identically.

    Examples
    --------
    The hyperbolic half-plane and the sphere in stereographic coordinates
    (metrics with no embedding given):

    >>> import sympy as sp
    >>> from curvlib.smooth import gaussian_curvature_from_metric
    >>> x, y = sp.symbols("x y", real=True)
    >>> gaussian_curvature_from_metric(1 / y**2, 0, 1 / y**2, x, y)
    -1
    >>> w = 4 / (1 + x**2 + y**2)**2
    >>> gaussian_curvature_from_metric(w, 0, w, x, y)
    1

    A non-orthogonal chart of the plane (a shear) is flat:

    >>> gaussian_curvature_from_metric(1, 1, 2, x, y)
    0
    """
    E, F, G, u, v = _check(E, F, G, u, v)
    W = det_W(E, F, G)
    Eu, Ev, Fu, Fv, Gu, Gv = E.diff(u), E.diff(v), F.diff(u), F.diff(v), G.diff(u), G.diff(v)
    M1 = sp.Matrix([[-E.diff(v, 2) / 2 + F.diff(u, v) - G.diff(u, 2) / 2, Eu / 2, Fu - Ev / 2],
                    [Fv - Gu / 2, E, F],
                    [Gv / 2, F, G]])
    M2 = sp.Matrix([[0, Ev / 2, Gu / 2],
                    [Ev / 2, E, F],
                    [Gu / 2, F, G]])
    num = M1.det(method="berkowitz") - M2.det(method="berkowitz")
    K = num / W ** 2
    if K.is_rational_function(u, v):
        K = sp.cancel(sp.together(K))
    return tidy(K)


def christoffel_symbols(E, F, G, u, v):
    """Christoffel symbols of the second kind ``Gamma[k][i][j]`` of the metric.

    ``Gamma^k_ij = g^kl (d_i g_jl + d_j g_il - d_l g_ij) / 2`` with
    ``(x^0, x^1) = (u, v)``; the geodesic equations are
    ``x^k'' + Gamma^k_ij x^i' x^j' = 0``.

    Parameters
    ----------
    E, F, G, u, v
        As in :func:`gaussian_curvature_from_metric`.

    Returns
    -------
    list of 2 (2, 2) sympy Matrix
        ``Gamma[k][i, j]``, not simplified (they are meant for series
        expansion and lambdify).

    Examples
    --------
    >>> import sympy as sp
    >>> from curvlib.smooth import christoffel_symbols
    >>> x, y = sp.symbols("x y", real=True)
    >>> G = christoffel_symbols(1 / y**2, 0, 1 / y**2, x, y)   # hyperbolic half-plane
    >>> [sp.simplify(G[0][0, 1]), sp.simplify(G[1][0, 0]), sp.simplify(G[1][1, 1])]
    [-1/y, 1/y, -1/y]
    """
    E, F, G, u, v = _check(E, F, G, u, v)
    W = det_W(E, F, G)
    g = sp.Matrix([[E, F], [F, G]])
    ginv = sp.Matrix([[G, -F], [-F, E]]) / W
    x = (u, v)
    dg = [[[g[i, j].diff(x[k]) for k in range(2)] for j in range(2)] for i in range(2)]   # dg[i][j][k] = d_k g_ij
    first = [[[(dg[j][l][i] + dg[i][l][j] - dg[i][j][l]) / 2 for l in range(2)] for j in range(2)]
             for i in range(2)]
    return [sp.Matrix(2, 2, lambda i, j: sum(ginv[k, l] * first[i][j][l] for l in range(2)))
            for k in range(2)]


def laplace_beltrami(f, E, F, G, u, v, *, at=None):
    """Laplace–Beltrami operator of the metric applied to a function ``f(u, v)``.

    ``Delta f = (1 / sqrt W) [d_u (sqrt W (g^uu f_u + g^uv f_v)) + d_v (sqrt W (g^uv f_u + g^vv f_v))]``
    with ``W = EG - F^2``: the divergence of the gradient, so ``Delta (x^2 + y^2) = 4``
    in the Euclidean plane (the analyst's sign, non-positive spectrum).
    It is computed in the square-root-free form
    ``g^ij f_ij - g^ij Gamma^k_ij f_k``.

    Parameters
    ----------
    f : sympy expression in `u`, `v`
    E, F, G, u, v
        As in :func:`gaussian_curvature_from_metric`.
    at : pair, optional
        A point ``(u0, v0)``: return the value there, substituted before
        any simplification (much faster than simplifying ``Delta f`` of a
        large expression such as the K of a graph).

    Returns
    -------
    sympy expression (simplified when cheap)

    Examples
    --------
    >>> import sympy as sp
    >>> from curvlib.smooth import laplace_beltrami
    >>> x, y = sp.symbols("x y", real=True)
    >>> laplace_beltrami(x**2 + y**2, 1, 0, 1, x, y)
    4
    >>> laplace_beltrami(sp.log(y), 1 / y**2, 0, 1 / y**2, x, y)   # hyperbolic half-plane
    -1
    >>> laplace_beltrami(x**3 * y, 1, 0, 1, x, y, at=(1, 2))
    12
    """
    E, F, G, u, v = _check(E, F, G, u, v)
    f = sp.sympify(f)
    W = det_W(E, F, G)
    ginv = sp.Matrix([[G, -F], [-F, E]]) / W
    Gam = christoffel_symbols(E, F, G, u, v)
    x = (u, v)
    if at is not None:
        try:
            pt = dict(zip(x, (sp.sympify(c) for c in at), strict=True))
        except (TypeError, ValueError, sp.SympifyError):
            raise MetricError(f"at must be a pair (u0, v0); got {at!r}") from None

        def here(e):
            return sp.sympify(e).subs(pt, simultaneous=True)
    else:
        def here(e):
            return e
    grad = [here(f.diff(x[k])) for k in range(2)]
    hess = [[here(f.diff(x[i], x[j])) for j in range(2)] for i in range(2)]
    ginv = ginv.applyfunc(here)
    Gam = [m.applyfunc(here) for m in Gam]
    out = sum(ginv[i, j] * (hess[i][j] - sum(Gam[k][i, j] * grad[k] for k in range(2)))
              for i in range(2) for j in range(2))
    if at is not None:
        return tidy(out)
    return tidy(sp.cancel(sp.together(out)) if out.is_rational_function(u, v) else out)


def geodesic_curvature_from_metric(E, F, G, u, v, curve, t):
    """Signed geodesic curvature of a curve ``t -> (u(t), v(t))`` from the metric alone.

    ``kappa_g = <nabla_T T, J T>`` with ``T`` the unit tangent and ``J`` the
    rotation by +90 degrees in the orientation of the chart ``(u, v)`` (for
    a ParametricSurface: seen from the side ``n = X_u x X_v`` points to),
    so it is positive when the curve turns to its left, as in
    :func:`~curvlib.smooth.total_geodesic_curvature`. In coordinates,
    with ``w = (u', v')`` and ``a = w' + Gamma(w, w)`` (the covariant
    acceleration),

    ``kappa_g = sqrt(EG - F^2) (w^1 a^2 - w^2 a^1) / |w|^3``.

    Parameters
    ----------
    E, F, G, u, v
        As in :func:`gaussian_curvature_from_metric`.
    curve : pair of sympy expressions in `t`
    t : sympy Symbol

    Returns
    -------
    sympy expression in `t` (simplified when cheap)

    Examples
    --------
    The circle of latitude at polar angle ``pi/3`` on the unit sphere,
    traversed eastward, turns north (to its left) with ``kappa_g = cot(pi/3)``:

    >>> import sympy as sp
    >>> from curvlib.smooth import catalogue, geodesic_curvature_from_metric, metric_of
    >>> t = sp.Symbol("t", real=True)
    >>> geodesic_curvature_from_metric(*metric_of(catalogue.sphere(1)), (sp.pi / 3, t), t)
    sqrt(3)/3
    """
    E, F, G, u, v = _check(E, F, G, u, v)
    W = det_W(E, F, G)
    try:
        cu, cv = (sp.sympify(c) for c in curve)
    except (TypeError, ValueError, sp.SympifyError):
        raise MetricError(f"curve must be a pair (u(t), v(t)); got {curve!r}") from None
    at = {u: cu, v: cv}
    Gam = [m.subs(at, simultaneous=True) for m in christoffel_symbols(E, F, G, u, v)]
    w = [cu.diff(t), cv.diff(t)]
    acc = [w[k].diff(t) + sum(Gam[k][i, j] * w[i] * w[j] for i in range(2) for j in range(2)) for k in range(2)]
    g = [c.subs(at, simultaneous=True) for c in (E, F, G)]
    speed2 = g[0] * w[0] ** 2 + 2 * g[1] * w[0] * w[1] + g[2] * w[1] ** 2
    out = sp.sqrt(W.subs(at, simultaneous=True)) * (w[0] * acc[1] - w[1] * acc[0]) / speed2 ** sp.Rational(3, 2)
    return tidy(out)
