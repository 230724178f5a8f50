"""curvlib.smooth.catalogue: every surface's K, H, kmin, kmax against textbook formulas; orientation."""

import numpy as np
import pytest
import sympy as sp

from curvlib.smooth import catalogue

u, v = sp.symbols("u v", real=True)
x, y = sp.symbols("x y", real=True)


def _points(S, name, rng, n=40, shrink=0.02):
    """Random parameter points strictly inside the surface's catalogue domain."""
    (u0, u1), (v0, v1) = (tuple(float(t) for t in side) for side in catalogue.DOMAINS[name][0])
    du, dv = shrink * (u1 - u0), shrink * (v1 - v0)
    return rng.uniform(u0 + du, u1 - du, n), rng.uniform(v0 + dv, v1 - dv, n)


def _check(S, name, truth, rng):
    """Compare S's K, H, kmin, kmax with `truth` (name -> sympy expression in S's params)."""
    U, W = _points(S, name, rng)
    for q, expr in truth.items():
        expected = sp.lambdify(S.params, expr, "numpy")(U, W) * np.ones_like(U)
        got = S.numeric(q)(U, W)
        np.testing.assert_allclose(got, expected, rtol=1e-11, atol=1e-12, err_msg=f"{S.name}: {q}")
    assert np.all(S.numeric("kmin")(U, W) <= S.numeric("kmax")(U, W) + 1e-14)
    K = S.numeric("K")(U, W)
    np.testing.assert_allclose(S.numeric("kmin")(U, W) * S.numeric("kmax")(U, W), K, rtol=1e-10, atol=1e-13)


def _monge(f, S):
    """Textbook (Monge patch) curvature of z = f(x, y) with the upward normal, curvlib sign."""
    p, q = sp.diff(f, x), sp.diff(f, y)
    r, s, t = sp.diff(f, x, 2), sp.diff(f, x, y), sp.diff(f, y, 2)
    w = 1 + p ** 2 + q ** 2
    K = (r * t - s ** 2) / w ** 2
    H = -((1 + q ** 2) * r - 2 * p * q * s + (1 + p ** 2) * t) / (2 * w ** sp.Rational(3, 2))
    gap = sp.sqrt(H ** 2 - K)
    return {"K": K, "H": H, "kmin": H - gap, "kmax": H + gap}


def test_sphere(rng):
    R = sp.Rational(3, 2)
    _check(catalogue.sphere(R), "sphere", {"K": 1 / R ** 2, "H": 1 / R, "kmin": 1 / R, "kmax": 1 / R}, rng)


def test_sphere_symbolic_radius():
    R = sp.Symbol("R", positive=True)
    S = catalogue.sphere(R)
    assert (S.K, S.H, S.kmin, S.kmax) == (1 / R ** 2, 1 / R, 1 / R, 1 / R)


def test_torus(rng):
    R, r = 3, sp.Rational(4, 5)
    rho = R + r * sp.cos(v)
    truth = {"K": sp.cos(v) / (r * rho), "H": (R + 2 * r * sp.cos(v)) / (2 * r * rho),
             "kmin": sp.cos(v) / rho, "kmax": 1 / r}
    _check(catalogue.torus(R, r), "torus", truth, rng)


@pytest.mark.slow  # sympy on a general ellipsoid, ~30 s loaded (the doctest of catalogue.ellipsoid stays fast)
def test_ellipsoid(rng):
    a, b, c = 1, sp.Rational(3, 2), sp.Rational(5, 2)
    S = catalogue.ellipsoid(a, b, c)
    X, Y, Z = S.X
    h2 = X ** 2 / a ** 4 + Y ** 2 / b ** 4 + Z ** 2 / c ** 4
    K = 1 / (a * b * c) ** 2 / h2 ** 2
    H = (a ** 2 + b ** 2 + c ** 2 - X ** 2 - Y ** 2 - Z ** 2) / (2 * (a * b * c) ** 2 * h2 ** sp.Rational(3, 2))
    gap = sp.sqrt(H ** 2 - K)
    _check(S, "ellipsoid", {"K": K, "H": H, "kmin": H - gap, "kmax": H + gap}, rng)


def test_cylinder_and_cone(rng):
    _check(catalogue.cylinder(2), "cylinder", {"K": 0, "H": sp.Rational(1, 4), "kmin": 0, "kmax": sp.Rational(1, 2)}, rng)
    alpha = sp.pi / 6
    S = catalogue.cone(alpha)
    _check(S, "cone", {"K": 0, "kmin": 0, "kmax": sp.cot(alpha) / S.v, "H": sp.cot(alpha) / (2 * S.v)}, rng)


@pytest.mark.parametrize("name, make, f", [
    ("elliptic_paraboloid", lambda: catalogue.elliptic_paraboloid(1, 2), x ** 2 + y ** 2 / 4),
    ("hyperbolic_paraboloid", lambda: catalogue.hyperbolic_paraboloid(2, 1), x ** 2 / 4 - y ** 2),
    ("monkey_saddle", catalogue.monkey_saddle, x ** 3 - 3 * x * y ** 2),
])
def test_graphs_match_monge_formulas(name, make, f, rng):
    S = make()
    _check(S, name, _monge(f, S), rng)


@pytest.mark.slow  # sympy, ~20 s loaded (catalogue doctests and test_smooth_metric keep them in the fast set)
def test_catenoid_and_helicoid(rng):
    c = sp.Rational(3, 2)
    k = 1 / (c * sp.cosh(v) ** 2)
    truth = {"K": -k ** 2, "H": 0, "kmin": -k, "kmax": k}
    _check(catalogue.catenoid(c), "catenoid", truth, rng)
    _check(catalogue.helicoid(c), "helicoid", truth, rng)


@pytest.mark.slow  # sympy, ~13 s loaded (the doctest of catalogue.enneper stays fast)
def test_enneper(rng):
    w = 1 + u ** 2 + v ** 2
    _check(catalogue.enneper(), "enneper", {"K": -4 / w ** 4, "H": 0, "kmin": -2 / w ** 2, "kmax": 2 / w ** 2}, rng)


def test_pseudosphere(rng):
    S = catalogue.pseudosphere()
    t = S.v
    _check(S, "pseudosphere", {"K": -1, "kmin": -1 / sp.sinh(t), "kmax": sp.sinh(t),
                               "H": (sp.sinh(t) - 1 / sp.sinh(t)) / 2}, rng)


# --- orientation: outward on closed surfaces ----------------------------------------

@pytest.mark.parametrize("name, S, centre", [
    ("sphere", catalogue.sphere(2), lambda X, U, W: 0 * X),
    ("ellipsoid", catalogue.ellipsoid(1, 2, 3), lambda X, U, W: 0 * X),
    ("torus", catalogue.torus(2, 1), lambda X, U, W: 2 * np.stack([np.cos(U), np.sin(U), 0 * U], -1)),
])
def test_closed_surfaces_are_outward(name, S, centre, rng):
    U, W = _points(S, name, rng, n=200)
    X, n = S.numeric("X")(U, W), S.numeric("n")(U, W)
    assert np.all(np.einsum("ij,ij->i", n, X - centre(X, U, W)) > 0)
    np.testing.assert_allclose(np.linalg.norm(n, axis=1), 1.0, rtol=1e-14)


def test_ellipsoid_normal_is_gradient_direction(rng):
    a, b, c = 1.0, 2.0, 3.0
    S = catalogue.ellipsoid(a, b, c)
    U, W = _points(S, "ellipsoid", rng)
    X = S.numeric("X")(U, W)
    g = X / np.array([a, b, c]) ** 2
    np.testing.assert_allclose(S.numeric("n")(U, W), g / np.linalg.norm(g, axis=1, keepdims=True), atol=1e-14)


# --- the catenoid-helicoid family (erratum 19) ---------------------------------------

@pytest.mark.slow  # sympy over the family, ~35 s loaded (its doctest stays fast)
def test_catenoid_helicoid_family_same_I_K_H_different_II():
    t = sp.Symbol("t", real=True)
    fam = catalogue.catenoid_helicoid(t)
    assert fam.I.diff(t).applyfunc(sp.simplify) == sp.zeros(2, 2)
    assert sp.simplify(fam.K.diff(t)) == 0
    assert fam.H == 0
    assert fam.II.diff(t).applyfunc(sp.simplify) != sp.zeros(2, 2)
    hel, cat = catalogue.helicoid(), catalogue.catenoid()
    assert (fam.subs(t, 0).X - hel.X).applyfunc(sp.simplify) == sp.zeros(3, 1)
    assert (fam.subs(t, sp.pi / 2).X - cat.X).applyfunc(sp.simplify) == sp.zeros(3, 1)
    assert (hel.I - cat.I).applyfunc(sp.simplify) == sp.zeros(2, 2)
    assert (hel.II - cat.II).applyfunc(sp.simplify) != sp.zeros(2, 2)


def test_catalogue_domains_cover_every_surface():
    names = set(catalogue.__all__) - {"DOMAINS"}
    assert names <= set(catalogue.DOMAINS)
