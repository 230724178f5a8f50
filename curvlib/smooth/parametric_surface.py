"""A parametric surface ``X(u, v)`` in R^3 and its curvature, symbolically (sympy)."""

from functools import cached_property

import numpy as np
import sympy as sp

from ..check_mesh import MeshError
from ._simplify import sqrt_of, tidy

__all__ = ["ParametricSurface", "graph", "surface_of_revolution"]

_NUMERIC_NAMES = ("X", "Xu", "Xv", "n", "I", "II", "S", "K", "H", "kmin", "kmax", "area_element")


class ParametricSurface:
    """A surface patch ``X(u, v) = (x, y, z)`` with its fundamental forms and curvatures.

    Every attribute is a sympy object computed (and simplified) the first time
    it is asked for, then cached. The sign convention is curvlib's (see the
    book's conventions page): the unit normal is ``n = X_u x X_v / |X_u x X_v|``,
    the shape operator is ``S = dn`` and the second fundamental form is
    ``II(a, b) = a . dn(b)`` -- *without* the minus sign of the chapter's
    Definition 5.2. In coordinates

    ``II_ij = X_i . n_j = -(X_ij . n)``,

    so a sphere whose normal points outward has ``kmin = kmax = H = 1/R`` and
    ``K = 1/R^2``. Flipping the normal (e.g. swapping u and v) flips ``H``,
    ``kmin``, ``kmax`` and leaves ``K`` alone. ``H = (kmin + kmax) / 2`` and
    ``kmin <= kmax`` by value. The formulas use ``I^-1 II`` (erratum 22), so
    they hold for non-orthogonal parametrisations (``F != 0``) too.

    Parameters
    ----------
    X : sequence of 3 sympy expressions
        ``(x(u, v), y(u, v), z(u, v))``.
    params : pair of sympy Symbols
        The parameters ``(u, v)``; declare them ``real=True`` (or
        ``positive=True``) so that ``sqrt(f**2)`` simplifies to ``Abs(f)``.
    positive : sequence of sympy expressions, optional
        Expressions known to be positive on the parameter domain (e.g.
        ``sin(u)`` for a sphere with polar angle ``0 < u < pi``); their
        absolute values are replaced by themselves, which turns
        ``|X_u x X_v| = R**2 * Abs(sin(u))`` into ``R**2 * sin(u)``.
    name : str, optional
        Used in ``repr`` and in the names of sampled meshes.

    Attributes
    ----------
    X, Xu, Xv, Xuu, Xuv, Xvv : (3, 1) sympy Matrix
        Position and its partial derivatives.
    normal_vector : (3, 1) sympy Matrix
        ``X_u x X_v`` (not normalised).
    area_element : sympy expression
        ``|X_u x X_v| = sqrt(EG - F^2)``, so ``dA = area_element du dv``.
    n : (3, 1) sympy Matrix
        Unit normal.
    I, II : (2, 2) sympy Matrix
        First and second fundamental forms in the basis ``(X_u, X_v)``.
    S : (2, 2) sympy Matrix
        Shape operator ``I^-1 II``: ``dn(X_j) = S[0, j] X_u + S[1, j] X_v``.
    K, H, kmin, kmax : sympy expression
        Gaussian, mean and principal curvatures (pointwise, units 1/length^2
        and 1/length).
    dmin_uv, dmax_uv : (2, 1) sympy Matrix
        Principal directions as parameter-space vectors (not normalised).
    dmin, dmax : (3, 1) sympy Matrix
        Unit principal directions in R^3.

    Examples
    --------
    >>> import sympy as sp
    >>> from curvlib.smooth import ParametricSurface
    >>> u, v = sp.symbols("u v", real=True)
    >>> R = sp.Symbol("R", positive=True)
    >>> sphere = ParametricSurface(
    ...     (R * sp.sin(u) * sp.cos(v), R * sp.sin(u) * sp.sin(v), R * sp.cos(u)), (u, v),
    ...     positive=[sp.sin(u)])
    >>> sphere.K, sphere.H, sphere.kmin, sphere.kmax
    (R**(-2), 1/R, 1/R, 1/R)
    >>> sphere.I
    Matrix([
    [R**2,                0],
    [   0, R**2*sin(u)**2]])
    """

    def __init__(self, X, params, *, positive=(), name=""):
        try:
            X = [sp.sympify(c) for c in X]
            u, v = params
        except (TypeError, ValueError, sp.SympifyError) as err:
            raise MeshError(f"ParametricSurface needs X = (x, y, z) and params = (u, v); {err}") from None
        if len(X) != 3:
            raise MeshError(f"X must have 3 components (x, y, z); got {len(X)}")
        if not (isinstance(u, sp.Symbol) and isinstance(v, sp.Symbol)) or u == v:
            raise MeshError(f"params must be two distinct sympy Symbols; got {params!r}")
        self.u, self.v = u, v
        self.params = (u, v)
        self.positive = tuple(sp.sympify(p) for p in positive)
        self.name = name or "ParametricSurface"
        self._X = sp.Matrix(X)
        self._numeric_cache = {}

    def __repr__(self):
        return f"ParametricSurface({self.name}: {tuple(self._X)}, params={self.params})"

    # --- derivatives -------------------------------------------------------
    def _t(self, expr):
        return tidy(expr, self.positive)

    @property
    def X(self):
        """Position ``(x, y, z)`` as a (3, 1) Matrix."""
        return self._X

    @cached_property
    def Xu(self):
        """``dX/du``."""
        return self._X.diff(self.u).applyfunc(self._t)

    @cached_property
    def Xv(self):
        """``dX/dv``."""
        return self._X.diff(self.v).applyfunc(self._t)

    @cached_property
    def Xuu(self):
        """``d^2X/du^2``."""
        return self.Xu.diff(self.u)

    @cached_property
    def Xuv(self):
        """``d^2X/du dv``."""
        return self.Xu.diff(self.v)

    @cached_property
    def Xvv(self):
        """``d^2X/dv^2``."""
        return self.Xv.diff(self.v)

    @cached_property
    def normal_vector(self):
        """``X_u x X_v`` (not normalised)."""
        return self.Xu.cross(self.Xv).applyfunc(self._t)

    # --- first fundamental form -------------------------------------------
    @cached_property
    def I(self):  # noqa: E743 (the maths' name)
        """First fundamental form ``[[E, F], [F, G]]``."""
        E = self._t(self.Xu.dot(self.Xu))
        F = self._t(self.Xu.dot(self.Xv))
        G = self._t(self.Xv.dot(self.Xv))
        return sp.Matrix([[E, F], [F, G]])

    @cached_property
    def _W2(self):
        """``EG - F^2 = |X_u x X_v|^2``."""
        I = self.I
        return sp.factor(self._t(I[0, 0] * I[1, 1] - I[0, 1] ** 2))

    @cached_property
    def area_element(self):
        """``sqrt(EG - F^2)``: ``dA = area_element du dv``."""
        return sqrt_of(self._W2, self.positive)

    @cached_property
    def n(self):
        """Unit normal ``X_u x X_v / |X_u x X_v|``."""
        return (self.normal_vector / self.area_element).applyfunc(self._t)

    # --- second fundamental form ------------------------------------------
    @cached_property
    def _II_scaled(self):
        """``|X_u x X_v| * II``: entries ``-(X_ij . (X_u x X_v))``, free of square roots."""
        N = self.normal_vector
        L = self._t(-self.Xuu.dot(N))
        M = self._t(-self.Xuv.dot(N))
        Nn = self._t(-self.Xvv.dot(N))
        return sp.Matrix([[L, M], [M, Nn]])

    @cached_property
    def II(self):
        """Second fundamental form ``II_ij = X_i . n_j = -(X_ij . n)`` (curvlib sign)."""
        return (self._II_scaled / self.area_element).applyfunc(self._t)

    @cached_property
    def S(self):
        """Shape operator ``dn`` in the basis ``(X_u, X_v)``: ``I^-1 II``."""
        I, Q = self.I, self._II_scaled
        adj = sp.Matrix([[I[1, 1], -I[0, 1]], [-I[0, 1], I[0, 0]]])
        return (adj * Q / (self._W2 * self.area_element)).applyfunc(self._t)

    @cached_property
    def K(self):
        """Gaussian curvature ``det(I^-1 II) = (LN - M^2) / (EG - F^2)``."""
        return self._t(self._II_scaled.det() / self._W2 ** 2)

    @cached_property
    def _two_H_num(self):
        I, Q = self.I, self._II_scaled
        return self._t(I[0, 0] * Q[1, 1] - 2 * I[0, 1] * Q[0, 1] + I[1, 1] * Q[0, 0])

    @cached_property
    def H(self):
        """Mean curvature ``tr(I^-1 II) / 2 = (EN - 2FM + GL) / (2 (EG - F^2))``."""
        return self._t(self._two_H_num / (2 * self._W2 * self.area_element))

    @cached_property
    def _half_gap(self):
        """``(kmax - kmin) / 2 = sqrt(H^2 - K) >= 0``."""
        disc = self._t(self._two_H_num ** 2 - 4 * self._W2 * self._II_scaled.det())
        return self._t(sqrt_of(disc, self.positive) / (2 * self._W2 * self.area_element))

    @cached_property
    def kmin(self):
        """Smaller principal curvature ``H - sqrt(H^2 - K)``."""
        return self._t(self.H - self._half_gap)

    @cached_property
    def kmax(self):
        """Larger principal curvature ``H + sqrt(H^2 - K)``."""
        return self._t(self.H + self._half_gap)

    # --- principal directions ---------------------------------------------
    def _eigvec(self, k):
        S = self.S
        a, b, c, d = S[0, 0], S[0, 1], S[1, 0], S[1, 1]
        for cand in (sp.Matrix([b, k - a]), sp.Matrix([k - d, c])):
            cand = cand.applyfunc(self._t)
            if not all(e == 0 for e in cand):
                return cand
        return cand

    @cached_property
    def dmin_uv(self):
        """Parameter-space principal direction of ``kmin`` (zero vector where undefined).

        Built from a column of ``S - kmin * Id``: it vanishes at umbilics (where
        the principal directions are undefined) and may vanish at isolated
        points where that column does; it is not normalised.
        """
        if sp.simplify(self.S[0, 1]) == 0 and sp.simplify(self.S[1, 0]) == 0:
            return self._axis_direction(self.kmin)
        return self._eigvec(self.kmin)

    @cached_property
    def dmax_uv(self):
        """Parameter-space principal direction of ``kmax`` (see :attr:`dmin_uv`)."""
        if sp.simplify(self.S[0, 1]) == 0 and sp.simplify(self.S[1, 0]) == 0:
            return self._axis_direction(self.kmax)
        return self._eigvec(self.kmax)

    def _axis_direction(self, k):
        """Diagonal shape operator: the coordinate axis whose eigenvalue is `k`."""
        if self._t(self.S[0, 0] - k) == 0:
            return sp.Matrix([1, 0])
        if self._t(self.S[1, 1] - k) == 0:
            return sp.Matrix([0, 1])
        return self._eigvec(k)

    def _to_3d(self, a):
        w = self.Xu * a[0] + self.Xv * a[1]
        return (w / sp.sqrt(w.dot(w))).applyfunc(self._t)

    @cached_property
    def dmin(self):
        """Unit principal direction of ``kmin`` in R^3 (undefined at umbilics)."""
        return self._to_3d(self.dmin_uv)

    @cached_property
    def dmax(self):
        """Unit principal direction of ``kmax`` in R^3 (undefined at umbilics)."""
        return self._to_3d(self.dmax_uv)

    # --- normal curvature ---------------------------------------------------
    def tangent_frame(self):
        """Orthonormal tangent frame ``e1 = X_u/|X_u|``, ``e2 = n x e1`` as parameter vectors.

        Returns
        -------
        c1, c2 : (2, 1) sympy Matrix
            ``e_k = c_k[0] X_u + c_k[1] X_v``.

        Examples
        --------
        >>> from curvlib.smooth import catalogue
        >>> c1, c2 = catalogue.cylinder(2).tangent_frame()
        >>> c1.T, c2.T
        (Matrix([[1/2, 0]]), Matrix([[0, 1]]))
        """
        E, F = self.I[0, 0], self.I[0, 1]
        sE, W = sqrt_of(E, self.positive), self.area_element
        c1 = sp.Matrix([1 / sE, 0])
        c2 = sp.Matrix([-F / (sE * W), sE / W]).applyfunc(self._t)
        return c1, c2

    def normal_curvature(self, direction):
        """Normal curvature ``II(w, w) / I(w, w)`` in a tangent direction.

        Curvlib sign: positive where the surface bends away from the normal's
        side, e.g. ``1/R`` on an outward-oriented sphere. (Meusnier: the
        curvature vector ``k`` of a curve with unit tangent ``w`` has
        ``k . n = -II(w, w)``.)

        Parameters
        ----------
        direction : pair, triple or scalar
            A pair ``(a, b)`` means ``w = a X_u + b X_v``; a triple is a 3D
            tangent vector (its normal component is ignored); a scalar
            ``theta`` means ``cos(theta) e1 + sin(theta) e2`` in the frame of
            :meth:`tangent_frame`, the ``kappa(theta)`` of (5.8).

        Returns
        -------
        sympy expression

        Examples
        --------
        >>> import sympy as sp
        >>> from curvlib.smooth import catalogue
        >>> cyl = catalogue.cylinder(2)
        >>> cyl.normal_curvature((1, 0)), cyl.normal_curvature((0, 1))
        (1/2, 0)
        >>> t = sp.Symbol("theta", real=True)
        >>> cyl.normal_curvature(t)
        cos(theta)**2/2
        """
        if isinstance(direction, (sp.Matrix, list, tuple, np.ndarray)):
            w = [sp.sympify(c) for c in (list(direction) if not isinstance(direction, sp.Matrix) else list(direction))]
            if len(w) == 3:
                J = sp.Matrix.hstack(self.Xu, self.Xv)
                a = self.I.inv() * (J.T * sp.Matrix(w))
            elif len(w) == 2:
                a = sp.Matrix(w)
            else:
                raise MeshError(f"direction must have 2 (parameter) or 3 (R^3) components; got {len(w)}")
        else:
            theta = sp.sympify(direction)
            c1, c2 = self.tangent_frame()
            a = c1 * sp.cos(theta) + c2 * sp.sin(theta)
        return self._t((a.T * self.II * a)[0, 0] / (a.T * self.I * a)[0, 0])

    # --- numbers ------------------------------------------------------------
    def _expr(self, name_or_expr):
        if isinstance(name_or_expr, str):
            if name_or_expr not in _NUMERIC_NAMES + ("dmin", "dmax", "dmin_uv", "dmax_uv", "normal_vector"):
                raise MeshError(f"unknown quantity {name_or_expr!r}; use one of {', '.join(_NUMERIC_NAMES)} "
                                "or a sympy expression in the parameters")
            return getattr(self, name_or_expr)
        return sp.sympify(name_or_expr)

    def numeric(self, name_or_expr):
        """A vectorised numpy function ``f(u, v)`` of a quantity (the lambdify bridge).

        Parameters
        ----------
        name_or_expr : str or sympy expression / Matrix
            ``"K"``, ``"H"``, ``"kmin"``, ``"kmax"``, ``"X"``, ``"Xu"``,
            ``"Xv"``, ``"n"``, ``"I"``, ``"II"``, ``"S"``, ``"area_element"``
            (also ``"dmin"``, ``"dmax"``), or any expression in the
            parameters.

        Returns
        -------
        callable
            ``f(u, v)`` taking array_likes that broadcast together and
            returning a float array of their broadcast shape (scalars), with
            a trailing axis of 3 (vectors) or trailing ``(2, 2)`` (matrices).
            Constants are broadcast to that shape.

        Raises
        ------
        MeshError
            If the expression has free symbols other than the parameters
            (give them numbers first, e.g. with ``.subs``).

        Examples
        --------
        >>> import numpy as np
        >>> from curvlib.smooth import catalogue
        >>> K = catalogue.sphere(2).numeric("K")
        >>> K(np.linspace(0.1, 3, 4), 0.0).tolist()
        [0.25, 0.25, 0.25, 0.25]
        >>> catalogue.sphere(2).numeric("X")(np.pi / 2, 0.0).round(12).tolist()
        [2.0, 0.0, 0.0]
        """
        key = name_or_expr if isinstance(name_or_expr, str) else sp.srepr(name_or_expr)
        if key in self._numeric_cache:
            return self._numeric_cache[key]
        expr = self._expr(name_or_expr)
        shape = expr.shape if isinstance(expr, sp.MatrixBase) else ()
        if shape and 1 in shape:
            shape = (max(shape),)
        comps = list(expr) if shape else [expr]
        free = set().union(*(sp.sympify(c).free_symbols for c in comps)) - set(self.params)
        if free:
            names = ", ".join(sorted(str(s) for s in free))
            raise MeshError(f"cannot evaluate numerically: free symbols {names} besides the parameters "
                            f"{self.u}, {self.v}; substitute numbers for them first")
        f = sp.lambdify(self.params, comps, modules="numpy", cse=True)

        def evaluate(u, v):
            u = np.asarray(u, dtype=float)
            v = np.asarray(v, dtype=float)
            bshape = np.broadcast_shapes(u.shape, v.shape)
            with np.errstate(all="ignore"):
                vals = f(u, v)
            out = np.stack([np.broadcast_to(np.asarray(c, dtype=float), bshape) for c in vals], axis=-1)
            return out.reshape(bshape + shape) if shape else out[..., 0]

        self._numeric_cache[key] = evaluate
        return evaluate

    def evaluate(self, name_or_expr, u, v):
        """Evaluate a quantity at parameter arrays: ``numeric(name_or_expr)(u, v)``.

        Examples
        --------
        >>> from curvlib.smooth import catalogue
        >>> float(catalogue.torus(2, 1).evaluate("K", 0.0, 0.0))   # outer equator: 1/(r (R + r))
        0.3333333333333333
        """
        return self.numeric(name_or_expr)(u, v)

    def subs(self, *args, **kwargs):
        """A new surface with ``X.subs(...)`` (e.g. numbers for symbolic parameters).

        Examples
        --------
        >>> import sympy as sp
        >>> from curvlib.smooth import catalogue
        >>> R = sp.Symbol("R", positive=True)
        >>> catalogue.sphere(R).subs(R, 3).K
        1/9
        """
        X = self._X.subs(*args, **kwargs)
        pos = [sp.sympify(p).subs(*args, **kwargs) for p in self.positive]
        return ParametricSurface(tuple(X), self.params, positive=pos, name=self.name)


def graph(f, x, y, *, name=""):
    """The graph ``z = f(x, y)``, parametrised by ``(x, y)``, normal pointing up (+z).

    With the upward normal an upward-opening bowl (``z = x^2 + y^2``) has
    *negative* curvatures in the curvlib convention (the normal points into
    the convex side); ``K`` does not care.

    Parameters
    ----------
    f : sympy expression in x and y
    x, y : sympy Symbol

    Returns
    -------
    ParametricSurface

    Examples
    --------
    >>> import sympy as sp
    >>> from curvlib.smooth import graph
    >>> x, y = sp.symbols("x y", real=True)
    >>> bowl = graph(x**2 + y**2, x, y)
    >>> bowl.K.subs({x: 0, y: 0}), bowl.H.subs({x: 0, y: 0})
    (4, -2)
    """
    return ParametricSurface((x, y, sp.sympify(f)), (x, y), name=name or f"graph(z={f})")


def surface_of_revolution(rho, z, t, *, angle=None, positive=(), name=""):
    """Rotate the profile ``(rho(t), z(t))`` in the xz-plane about the z-axis.

    ``X(phi, t) = (rho cos phi, rho sin phi, z)``, parameters ``(phi, t)``.
    The normal ``X_phi x X_t`` is ``rho * (z' cos phi, z' sin phi, -rho')``:
    it points away from the axis where the profile goes up (``z' > 0``).

    Parameters
    ----------
    rho, z : sympy expressions in `t`
        Distance from the axis (``rho > 0``) and height.
    t : sympy Symbol
        Profile parameter.
    angle : sympy Symbol, optional
        Rotation angle symbol; default ``phi`` (real).
    positive : sequence, optional
        Expressions positive on the domain (``rho`` is added automatically).

    Returns
    -------
    ParametricSurface

    Examples
    --------
    >>> import sympy as sp
    >>> from curvlib.smooth import surface_of_revolution
    >>> t = sp.Symbol("t", real=True)
    >>> cylinder = surface_of_revolution(sp.Integer(3), t, t)
    >>> cylinder.kmin, cylinder.kmax, cylinder.K
    (0, 1/3, 0)
    """
    phi = angle if angle is not None else sp.Symbol("phi", real=True)
    rho, z = sp.sympify(rho), sp.sympify(z)
    return ParametricSurface((rho * sp.cos(phi), rho * sp.sin(phi), z), (phi, t),
                             positive=(rho, *positive), name=name or f"revolution(rho={rho}, z={z})")
