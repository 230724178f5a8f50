"""The differential of a map on a parametric surface (Definition 5.1, Proposition 5.1)."""

import sympy as sp

from ..check_mesh import MeshError
from ._simplify import tidy

__all__ = ["differential", "differential_along_curve", "gauss_map_differential"]


def _components(phi):
    try:
        return sp.Matrix([sp.sympify(c) for c in phi])
    except (TypeError, sp.SympifyError) as err:
        raise MeshError(f"phi must be a sequence of sympy expressions in the surface parameters; {err}") from None


def differential(phi, S):
    """Differential ``d(phi)`` of a map on a surface, as a Jacobian in coordinates.

    `phi` is given through the parametrisation, i.e. as ``phi o X``: a
    sequence of expressions in ``S.u, S.v``. With 3 components it is a map
    into R^3 (e.g. the Gauss map ``S.n``); with 2 components they are the
    parameters of the image point on another parametrised surface. The
    result ``J`` (``len(phi) x 2``) acts on parameter-space coordinates:
    ``d(phi)(a X_u + b X_v) = J (a, b)^T``, which is Proposition 5.1 in a
    chart: (5.1) is linear and depends only on the velocity.

    Parameters
    ----------
    phi : sequence of sympy expressions in the parameters of `S`
    S : ParametricSurface

    Returns
    -------
    (k, 2) sympy Matrix

    Examples
    --------
    >>> from curvlib.smooth import catalogue, differential
    >>> s = catalogue.sphere(1)
    >>> differential(s.n, s) == differential(s.X, s)   # unit sphere: n = X
    True
    """
    return _components(phi).jacobian(sp.Matrix(S.params)).applyfunc(lambda e: tidy(e, S.positive))


def differential_along_curve(phi, S, gamma, t):
    """``(phi o gamma)'(0)`` for a curve ``gamma(t) = X(u(t), v(t))``: the right side of (5.1).

    Substitutes the curve into `phi` and differentiates at ``t = 0``, with
    no Jacobian in sight, so that two curves with the same point and velocity
    can be compared (Proposition 5.1).

    Parameters
    ----------
    phi : sequence of sympy expressions in the parameters of `S`
    S : ParametricSurface
    gamma : pair of sympy expressions in `t`
        The curve in parameter space, ``(u(t), v(t))``.
    t : sympy Symbol

    Returns
    -------
    (k, 1) sympy Matrix

    Examples
    --------
    >>> import sympy as sp
    >>> from curvlib.smooth import catalogue, differential_along_curve
    >>> s = catalogue.sphere(1); t = sp.Symbol("t", real=True)
    >>> line = (sp.pi / 2 + t, t)                          # through (1, 0, 0), velocity (1, 1)
    >>> bent = (sp.pi / 2 + sp.sin(t) + t**2, t - 5 * t**3)  # same point, same velocity
    >>> differential_along_curve(s.n, s, line, t) == differential_along_curve(s.n, s, bent, t)
    True
    """
    try:
        cu, cv = (sp.sympify(g) for g in gamma)
    except (TypeError, ValueError) as err:
        raise MeshError(f"gamma must be a pair (u(t), v(t)); {err}") from None
    composed = _components(phi).subs({S.u: cu, S.v: cv}, simultaneous=True)
    return composed.diff(t).subs(t, 0).applyfunc(sp.simplify)


def gauss_map_differential(S):
    """The differential of the Gauss map, ``dn``, as a matrix in the basis ``(X_u, X_v)``.

    Solves ``[n_u n_v] = [X_u X_v] C`` for ``C = I^-1 [X_u X_v]^T [n_u n_v]``,
    computed from the derivatives of ``S.n`` (not from ``II``): it equals the
    shape operator ``S.S``, the curvlib convention ``S = dn`` (Proposition 5.2:
    ``dn`` maps the tangent plane into itself).

    Examples
    --------
    >>> from curvlib.smooth import catalogue, gauss_map_differential
    >>> t = catalogue.torus(2, 1)
    >>> gauss_map_differential(t) == t.S
    True
    """
    J = sp.Matrix.hstack(S.Xu, S.Xv)
    dn = differential(S.n, S)
    return (S.I.inv() * (J.T * dn)).applyfunc(lambda e: tidy(e, S.positive))
