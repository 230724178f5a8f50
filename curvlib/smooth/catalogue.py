"""A catalogue of classical parametric surfaces, each a :class:`ParametricSurface`.

Parameters may be numbers or sympy symbols (declare them ``positive=True``).
Each function documents its parametrisation, the parameter domain on which
the surface is regular, and the orientation of ``n = X_u x X_v / |.|``:
closed surfaces (sphere, ellipsoid, torus) are oriented outward, so convex
parts have positive curvature (curvlib convention). The constructors are
memoised: the same arguments return the same surface object, whose
simplified quantities are cached, so asking twice costs nothing (treat the
surfaces as immutable). :data:`DOMAINS` gives a
``(u, v)`` rectangle and the periodic flags for meshing with
:func:`curvlib.shapes.sample`.
"""

from functools import lru_cache

import sympy as sp

from .parametric_surface import ParametricSurface, graph, surface_of_revolution

__all__ = ["sphere", "cylinder", "cone", "torus", "ellipsoid", "elliptic_paraboloid",
           "hyperbolic_paraboloid", "monkey_saddle", "catenoid", "helicoid", "enneper",
           "pseudosphere", "catenoid_helicoid", "DOMAINS"]

_u, _v = sp.symbols("u v", real=True)
_vp = sp.Symbol("v", positive=True)
_x, _y = sp.symbols("x y", real=True)
_pi = sp.pi

DOMAINS = {
    "sphere": (((0, _pi), (0, 2 * _pi)), (False, True)),
    "ellipsoid": (((0, _pi), (0, 2 * _pi)), (False, True)),
    "torus": (((0, 2 * _pi), (0, 2 * _pi)), (True, True)),
    "cylinder": (((0, 2 * _pi), (-1, 1)), (True, False)),
    "cone": (((0, 2 * _pi), (sp.Rational(1, 2), 1)), (True, False)),
    "catenoid": (((0, 2 * _pi), (-1, 1)), (True, False)),
    "helicoid": (((-_pi, _pi), (-1, 1)), (False, False)),
    "catenoid_helicoid": (((-_pi, _pi), (-1, 1)), (False, False)),
    "pseudosphere": (((0, 2 * _pi), (sp.Rational(1, 5), 2)), (True, False)),
    "enneper": (((-1, 1), (-1, 1)), (False, False)),
    "elliptic_paraboloid": (((-1, 1), (-1, 1)), (False, False)),
    "hyperbolic_paraboloid": (((-1, 1), (-1, 1)), (False, False)),
    "monkey_saddle": (((-1, 1), (-1, 1)), (False, False)),
}
"""name -> (((u0, u1), (v0, v1)), (periodic_u, periodic_v)): a regular domain for sampling."""


def _s(x):
    return sp.sympify(x)


def _f(x):
    """Short text for a parameter in a name: 0.7, not 0.700000000000000."""
    return f"{float(x):g}" if isinstance(x, sp.Float) else str(x)


@lru_cache(maxsize=None)
def sphere(R=1):
    """Sphere of radius R, ``R (sin u cos v, sin u sin v, cos u)``; u polar, v azimuth.

    Regular for ``0 < u < pi``; outward normal; ``K = 1/R^2``,
    ``H = kmin = kmax = 1/R`` (umbilic everywhere).

    Examples
    --------
    >>> from curvlib.smooth import catalogue
    >>> s = catalogue.sphere(2)
    >>> s.K, s.H, s.n.T
    (1/4, 1/2, Matrix([[sin(u)*cos(v), sin(u)*sin(v), cos(u)]]))
    """
    R = _s(R)
    return ParametricSurface((R * sp.sin(_u) * sp.cos(_v), R * sp.sin(_u) * sp.sin(_v), R * sp.cos(_u)),
                             (_u, _v), positive=[sp.sin(_u), R], name=f"sphere(R={_f(R)})")


@lru_cache(maxsize=None)
def ellipsoid(a=1, b=1, c=1):
    """Ellipsoid ``(a sin u cos v, b sin u sin v, c cos u)`` with semi-axes a, b, c.

    Regular for ``0 < u < pi``; outward normal;
    ``K = 1 / (a b c)^2 / (x^2/a^4 + y^2/b^4 + z^2/c^4)^2``.

    Examples
    --------
    >>> from curvlib.smooth import catalogue
    >>> e = catalogue.ellipsoid(1, 2, 3)
    >>> e.K.subs({e.u: 0, e.v: 0})       # at the pole (0, 0, c): c^2 / (a b)^2
    9/4
    """
    a, b, c = _s(a), _s(b), _s(c)
    return ParametricSurface((a * sp.sin(_u) * sp.cos(_v), b * sp.sin(_u) * sp.sin(_v), c * sp.cos(_u)),
                             (_u, _v), positive=[sp.sin(_u), a, b, c], name=f"ellipsoid(a={_f(a)}, b={_f(b)}, c={_f(c)})")


@lru_cache(maxsize=None)
def torus(R=2, r=1):
    """Torus ``((R + r cos v) cos u, (R + r cos v) sin u, r sin v)``, as :func:`curvlib.shapes.torus`.

    u goes around the axis, v around the tube; outward normal
    ``(cos v cos u, cos v sin u, sin v)``; ``kmax = 1/r`` (tube),
    ``kmin = cos v / (R + r cos v)`` (parallels), ``K = cos v / (r (R + r cos v))``.
    Needs ``0 < r < R``.

    Examples
    --------
    >>> from curvlib.smooth import catalogue
    >>> t = catalogue.torus(2, 1)
    >>> t.kmin, t.kmax
    (cos(v)/(cos(v) + 2), 1)
    """
    R, r = _s(R), _s(r)
    rho = R + r * sp.cos(_v)
    return ParametricSurface((rho * sp.cos(_u), rho * sp.sin(_u), r * sp.sin(_v)), (_u, _v),
                             positive=[rho, R, r], name=f"torus(R={_f(R)}, r={_f(r)})")


@lru_cache(maxsize=None)
def cylinder(R=1):
    """Cylinder ``(R cos u, R sin u, v)``; outward normal; ``kmin = K = 0``, ``kmax = 1/R``.

    Examples
    --------
    >>> from curvlib.smooth import catalogue
    >>> c = catalogue.cylinder(2)
    >>> c.K, c.H, c.kmin, c.kmax
    (0, 1/4, 0, 1/2)
    """
    R = _s(R)
    return ParametricSurface((R * sp.cos(_u), R * sp.sin(_u), _v), (_u, _v), positive=[R],
                             name=f"cylinder(R={_f(R)})")


@lru_cache(maxsize=None)
def cone(alpha=sp.pi / 4):
    """Cone of half-angle alpha, ``v (sin(alpha) cos u, sin(alpha) sin u, cos(alpha))``, ``v > 0``.

    Normal points away from the axis; ``K = kmin = 0``,
    ``kmax = cot(alpha) / v`` (along the parallels).

    Examples
    --------
    >>> import sympy as sp
    >>> from curvlib.smooth import catalogue
    >>> catalogue.cone(sp.pi / 4).kmax
    1/v
    """
    a = _s(alpha)
    return ParametricSurface((_vp * sp.sin(a) * sp.cos(_u), _vp * sp.sin(a) * sp.sin(_u), _vp * sp.cos(a)),
                             (_u, _vp), positive=[sp.sin(a), sp.cos(a)], name=f"cone(alpha={_f(a)})")


@lru_cache(maxsize=None)
def elliptic_paraboloid(a=1, b=1):
    """Graph ``z = x^2/a^2 + y^2/b^2``, upward normal (into the bowl: negative H).

    Examples
    --------
    >>> from curvlib.smooth import catalogue
    >>> p = catalogue.elliptic_paraboloid(1, 2)
    >>> o = {p.u: 0, p.v: 0}
    >>> p.K.subs(o), p.kmin.subs(o), p.kmax.subs(o)
    (1, -2, -1/2)
    """
    a, b = _s(a), _s(b)
    return graph(_x ** 2 / a ** 2 + _y ** 2 / b ** 2, _x, _y, name=f"elliptic_paraboloid(a={_f(a)}, b={_f(b)})")


@lru_cache(maxsize=None)
def hyperbolic_paraboloid(a=1, b=1):
    """Graph ``z = x^2/a^2 - y^2/b^2`` (a saddle), upward normal.

    Examples
    --------
    >>> from curvlib.smooth import catalogue
    >>> h = catalogue.hyperbolic_paraboloid(1, 1)
    >>> h.K.subs({h.u: 0, h.v: 0})
    -4
    """
    a, b = _s(a), _s(b)
    return graph(_x ** 2 / a ** 2 - _y ** 2 / b ** 2, _x, _y, name=f"hyperbolic_paraboloid(a={_f(a)}, b={_f(b)})")


@lru_cache(maxsize=None)
def monkey_saddle():
    """Graph ``z = x^3 - 3 x y^2``, upward normal; a flat umbilic (``K = H = 0``) at the origin.

    Examples
    --------
    >>> from curvlib.smooth import catalogue
    >>> m = catalogue.monkey_saddle()
    >>> m.K.subs({m.u: 0, m.v: 0}), m.H.subs({m.u: 0, m.v: 0})
    (0, 0)
    """
    return graph(_x ** 3 - 3 * _x * _y ** 2, _x, _y, name="monkey_saddle")


def _conjugate_pair(c):
    helicoid = sp.Matrix([sp.sinh(_v) * sp.sin(_u), -sp.sinh(_v) * sp.cos(_u), _u]) * c
    catenoid = sp.Matrix([sp.cosh(_v) * sp.cos(_u), sp.cosh(_v) * sp.sin(_u), _v]) * c
    return helicoid, catenoid


@lru_cache(maxsize=None)
def catenoid(c=1):
    """Catenoid ``c (cosh v cos u, cosh v sin u, v)``; normal away from the axis; minimal (H = 0).

    ``I = c^2 cosh^2 v (du^2 + dv^2)``, ``K = -1 / (c^2 cosh^4 v)``. Equals
    ``catenoid_helicoid(pi/2)`` scaled by c.

    Examples
    --------
    >>> from curvlib.smooth import catalogue
    >>> c = catalogue.catenoid()
    >>> c.H, c.K
    (0, -1/cosh(v)**4)
    """
    c = _s(c)
    return ParametricSurface(tuple(_conjugate_pair(c)[1]), (_u, _v), positive=[sp.cosh(_v), c],
                             name=f"catenoid(c={_f(c)})")


@lru_cache(maxsize=None)
def helicoid(c=1):
    """Helicoid ``c (sinh v sin u, -sinh v cos u, u)`` (conjugate to :func:`catenoid`); minimal.

    Same first fundamental form and ``K`` as the catenoid (the two are
    locally isometric), but a different second fundamental form.

    Examples
    --------
    >>> from curvlib.smooth import catalogue
    >>> h = catalogue.helicoid()
    >>> h.H, h.K
    (0, -1/cosh(v)**4)
    """
    c = _s(c)
    return ParametricSurface(tuple(_conjugate_pair(c)[0]), (_u, _v), positive=[sp.cosh(_v), c],
                             name=f"helicoid(c={_f(c)})")


@lru_cache(maxsize=None)
def catenoid_helicoid(t):
    """The associate family ``X_t = cos(t) helicoid + sin(t) catenoid`` (c = 1).

    ``t = 0`` is the helicoid, ``t = pi/2`` the catenoid. For every t:
    ``I = cosh^2 v (du^2 + dv^2)``, ``K = -1/cosh^4 v`` and ``H = 0`` are the
    same, while ``II = [[sin t, -cos t], [-cos t, -sin t]]`` (curvlib sign)
    changes with t: K and H do not determine a surface (erratum 19).

    Examples
    --------
    >>> import sympy as sp
    >>> from curvlib.smooth import catalogue
    >>> s = catalogue.catenoid_helicoid(sp.pi / 3)
    >>> s.H, s.K
    (0, -1/cosh(v)**4)
    """
    t = _s(t)
    hel, cat = _conjugate_pair(1)
    X = hel * sp.cos(t) + cat * sp.sin(t)
    return ParametricSurface(tuple(X), (_u, _v), positive=[sp.cosh(_v)], name=f"catenoid_helicoid(t={_f(t)})")


@lru_cache(maxsize=None)
def enneper():
    """Enneper's minimal surface ``(u - u^3/3 + u v^2, v - v^3/3 + v u^2, u^2 - v^2)``.

    ``I = (1 + u^2 + v^2)^2 (du^2 + dv^2)``, ``K = -4 / (1 + u^2 + v^2)^4``, ``H = 0``.

    Examples
    --------
    >>> from curvlib.smooth import catalogue
    >>> e = catalogue.enneper()
    >>> e.H, e.K.subs({e.u: 0, e.v: 0})
    (0, -4)
    """
    X = (_u - _u ** 3 / 3 + _u * _v ** 2, _v - _v ** 3 / 3 + _v * _u ** 2, _u ** 2 - _v ** 2)
    return ParametricSurface(X, (_u, _v), positive=[1 + _u ** 2 + _v ** 2], name="enneper")


@lru_cache(maxsize=None)
def pseudosphere():
    """Beltrami's pseudosphere ``(sech v cos u, sech v sin u, v - tanh v)``, ``v > 0``.

    The tractrix rotated about its asymptote; ``K = -1`` everywhere. The
    normal points away from the axis; ``kmin = -1/sinh v`` (meridians),
    ``kmax = sinh v`` (parallels).

    Examples
    --------
    >>> from curvlib.smooth import catalogue
    >>> ps = catalogue.pseudosphere()
    >>> ps.K, ps.kmin, ps.kmax
    (-1, -1/sinh(v), sinh(v))
    """
    return surface_of_revolution(1 / sp.cosh(_vp), _vp - sp.tanh(_vp), _vp, angle=_u,
                                 positive=[sp.sinh(_vp), sp.tanh(_vp)], name="pseudosphere")
