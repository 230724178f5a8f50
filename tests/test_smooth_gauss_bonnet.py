"""Gauss-Bonnet (5.11), (5.16): total curvature of closed surfaces and caps with their boundary term."""

import numpy as np
import pytest
import sympy as sp

from curvlib import MeshError
from curvlib.smooth import catalogue, total_gaussian_curvature, total_geodesic_curvature

PI = sp.pi
s = sp.Symbol("s", real=True)


@pytest.mark.parametrize("S, chi", [(catalogue.sphere(2), 2), (catalogue.torus(3, 1), 0)])
def test_closed_surfaces_exact(S, chi):
    res = total_gaussian_curvature(S, catalogue.DOMAINS[S.name.split("(")[0]][0])
    assert res.exact and sp.simplify(res.value - 2 * PI * chi) == 0


def test_ellipsoid_by_quadrature():
    res = total_gaussian_curvature(catalogue.ellipsoid(1, 2, 3), ((0, PI), (0, 2 * PI)))
    assert not res.exact
    assert abs(res.value - 4 * np.pi) < 1e-10 and res.error < 1e-8


def test_spherical_cap_with_boundary_term():
    alpha = sp.Symbol("alpha", positive=True)
    S = catalogue.sphere(sp.Symbol("R", positive=True))
    area_term = total_gaussian_curvature(S, ((0, alpha), (0, 2 * PI)))
    boundary = total_geodesic_curvature(S, (alpha, s), s, (0, 2 * PI))
    assert area_term.exact and sp.simplify(area_term.value - 2 * PI * (1 - sp.cos(alpha))) == 0
    assert boundary.exact and sp.simplify(boundary.value - 2 * PI * sp.cos(alpha)) == 0
    assert sp.simplify(area_term.value + boundary.value) == 2 * PI


def test_ellipsoid_cap_numeric_gauss_bonnet():
    E = catalogue.ellipsoid(1, 2, 3)
    area_term = total_gaussian_curvature(E, ((0, 1), (0, 2 * PI)))
    boundary = total_geodesic_curvature(E, (1, s), s, (0, 2 * PI), method="numeric")
    assert not area_term.exact and not boundary.exact
    assert abs(area_term.value + boundary.value - 2 * np.pi) < 1e-9


def test_catenoid_band_has_chi_zero():
    C = catalogue.catenoid(1)
    area_term = total_gaussian_curvature(C, ((0, 2 * PI), (-1, 1)), method="numeric")
    # boundaries with the band on their left: n x X_u points to increasing v
    top = total_geodesic_curvature(C, (-s, 1), s, (0, 2 * PI))
    bottom = total_geodesic_curvature(C, (s, -1), s, (0, 2 * PI))
    assert top.exact and sp.simplify(top.value - 2 * PI * sp.tanh(1)) == 0
    assert abs(area_term.value + float(top.value) + float(bottom.value)) < 1e-9


def test_errors():
    S = catalogue.sphere(1)
    with pytest.raises(MeshError, match="method must be"):
        total_gaussian_curvature(S, ((0, 1), (0, 1)), method="magic")
    with pytest.raises(MeshError, match=r"domain\[0\] must be a pair"):
        total_gaussian_curvature(S, (0, 1))
    with pytest.raises(MeshError, match="curve must be a pair"):
        total_geodesic_curvature(S, (s,), s, (0, 1))
