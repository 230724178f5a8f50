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


def test_generic_surface_paraboloid_pole():
    """z = x^2 + y^2 at its vertex: non-constant K, the limits give K(0) = 4."""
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
