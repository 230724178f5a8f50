"""Geodesic circles: closed forms, the Jacobi series, and the limits (5.9), (5.10) that give back K."""

import pytest
import sympy as sp

from curvlib import MeshError
from curvlib.smooth import (catalogue, curvature_from_area, curvature_from_circumference, geodesic_circle,
                            geodesic_circle_of_revolution, geodesic_circle_series, jacobi_series)

r = sp.Symbol("r", positive=True)
R = sp.Symbol("R", positive=True)
a = sp.Symbol("a", positive=True)


@pytest.mark.parametrize("K, C_expected", [
    (1 / R ** 2, 2 * sp.pi * R * sp.sin(r / R)),            # sphere
    (-1 / a ** 2, 2 * sp.pi * a * sp.sinh(r / a)),          # hyperbolic plane of curvature -1/a^2
    (-1, 2 * sp.pi * sp.sinh(r)),                            # pseudosphere (small circles)
    (0, 2 * sp.pi * r),
])
def test_closed_forms_and_both_limits_give_K(K, C_expected):
    C, A = geodesic_circle(K, r)
    assert sp.simplify(C - C_expected) == 0
    assert sp.simplify(sp.diff(A, r) - C) == 0 and A.subs(r, 0) == 0      # A' = C
    assert sp.simplify(curvature_from_circumference(C, r) - K) == 0
    assert sp.simplify(curvature_from_area(A, r) - K) == 0


def test_pseudosphere_curvature_is_that_of_the_hyperbolic_plane():
    assert catalogue.pseudosphere().K == -1


def test_series_matches_the_sphere_closed_form():
    C, A = geodesic_circle(1 / R ** 2, r)
    Cs, As = geodesic_circle_series(1 / R ** 2, r, 8)
    assert sp.expand(sp.series(C, r, 0, 8).removeO() - Cs) == 0
    assert sp.expand(sp.series(A, r, 0, 9).removeO() - As) == 0


def test_bertrand_diquet_puiseux_coefficients():
    K = sp.Symbol("K")
    C, A = geodesic_circle_series(K, r, 4)
    assert sp.expand(C - (2 * sp.pi * r - sp.pi * K * r ** 3 / 3)) == 0
    assert sp.expand(A - (sp.pi * r ** 2 - sp.pi * K * r ** 4 / 12)) == 0
    assert curvature_from_circumference(C, r) == K and curvature_from_area(A, r) == K


def test_jacobi_series_solves_the_jacobi_equation_with_variable_K():
    K = 1 + 2 * r + 3 * r ** 2
    g = jacobi_series(K, r, 7)
    residual = sp.expand(sp.diff(g, r, 2) + sp.series(K, r, 0, 7).removeO() * g)
    assert all(residual.coeff(r, i) == 0 for i in range(5))
    assert g.coeff(r, 1) == 1 and g.coeff(r, 0) == 0
    assert curvature_from_circumference(2 * sp.pi * g, r) == 1       # only K(0) survives the limit


def test_paraboloid_pole_limits():
    """z = x^2 + y^2 at its vertex (rotationally symmetric, non-constant K): the limits give K(0) = 4."""
    t = sp.Symbol("t", positive=True)
    rr, C, A = geodesic_circle_of_revolution(t, t ** 2, t)
    K0 = catalogue.elliptic_paraboloid(1, 1).K.subs({catalogue.elliptic_paraboloid(1, 1).u: 0,
                                                    catalogue.elliptic_paraboloid(1, 1).v: 0})
    assert K0 == 4
    assert curvature_from_circumference(C, rr, t) == K0
    assert curvature_from_area(A, rr, t) == K0


def test_errors():
    with pytest.raises(MeshError, match="sign of K"):
        geodesic_circle(sp.Symbol("K"), r)
    with pytest.raises(MeshError, match="order must be"):
        jacobi_series(1, r, 1)
    with pytest.raises(MeshError, match="start on the axis"):
        geodesic_circle_of_revolution(1 + r, r, r)


# --- scope of geodesic_circle_series: K a function of the distance from the centre only -----------------------

def test_series_is_right_about_the_pole_of_a_surface_of_revolution():
    """z = x^2 + y^2 at its vertex: K along a meridian, as a function of arc length, in geodesic_circle_series
    gives the same C and A as geodesic_circle_at (which follows every direction)."""
    from curvlib.smooth import geodesic_circle_at, graph
    x, y = sp.symbols("x y", real=True)
    rho = sp.Symbol("rho", positive=True)
    K_rho = 4 / (1 + 4 * rho ** 2) ** 2                    # K of the paraboloid at distance rho from the axis
    s_rho = sp.integrate(sp.series(sp.sqrt(1 + 4 * rho ** 2), rho, 0, 10).removeO(), (rho, 0, rho))
    # invert the arc length s(rho) = rho + 2 rho^3 / 3 + ... as a series rho(s), by fixed point
    rho_s = r
    for _ in range(5):
        rho_s = sp.series(r - (s_rho - rho).subs(rho, rho_s), r, 0, 9).removeO()
    K_r = sp.series(K_rho.subs(rho, rho_s), r, 0, 8).removeO()
    assert all(K_r.coeff(r, k) == 0 for k in (1, 3, 5, 7))    # a radial function is even in r
    C, A = geodesic_circle_series(K_r, r, 8)
    C2, A2 = geodesic_circle_at(graph(x ** 2 + y ** 2, x, y), (0, 0), r, 7)
    assert sp.expand(C - C2) == 0 and sp.expand(A - A2) == 0


@pytest.mark.slow  # sympy series of a general surface, ~8 s loaded
def test_series_from_one_ray_of_a_general_surface_has_a_spurious_r4_term():
    """Why geodesic_circle_series is restricted: K sampled along one geodesic of a surface without symmetry.

    With K(s) = K0 + K1 s along the ray in the direction e1, the model's circumference has an r^4 term
    -pi K1 / 6; the true C (geodesic_circle_at, and geodesics shot numerically) has none, and the model's
    error shrinks only like r^4.
    """
    import numpy as np
    from curvlib.smooth import geodesic_circle_at, graph, shoot_geodesic_circle
    x, y = sp.symbols("x y", real=True)
    S = graph(x ** 2 / 2 + x * y / 3 - y ** 2 + x ** 3 / 5 + x * y ** 2 / 7, x, y)
    p = {x: sp.Rational(1, 3), y: -sp.Rational(1, 5)}
    K0 = S.K.subs(p)
    K1 = (sp.diff(S.K, x) / sp.sqrt(S.I[0, 0])).subs(p)      # dK(e1), e1 = X_x / |X_x|: K's slope along the ray
    assert abs(float(K1)) > 0.1
    model = geodesic_circle_series(K0 + K1 * r, r, 5)
    assert sp.simplify(model.C.coeff(r, 4) + sp.pi * K1 / 6) == 0
    true = geodesic_circle_at(S, (p[x], p[y]), r, 5)
    assert true.C.coeff(r, 4) == 0 and sp.simplify(true.C.coeff(r, 3) - model.C.coeff(r, 3)) == 0
    radii = np.array([0.05, 0.1, 0.2])
    shot = shoot_geodesic_circle(S, (1 / 3, -1 / 5), radii)
    err_model = np.abs(shot.C - np.array([float(model.C.subs(r, q)) for q in radii]))
    err_true = np.abs(shot.C - np.array([float(true.C.subs(r, q)) for q in radii]))
    slope = np.log2(err_model[1:] / err_model[:-1])
    assert np.all(np.abs(slope - 4) < 0.3), slope           # measured 4.0: the error is the r^4 term
    assert np.all(err_true < err_model / 20)                # measured ratios 3500, 440, 55
