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


# --- Gauss-Bonnet derived on an arbitrary surface of revolution (unit-speed profile) ------------------------

rho_f = sp.Function("rho", positive=True)
z_f = sp.Function("z")
A_, B_ = sp.symbols("a b", real=True)


@pytest.mark.slow  # sympy integrals, ~12 s loaded
def test_revolution_K_and_total_K_for_an_arbitrary_profile():
    from curvlib.smooth import gauss_bonnet_of_revolution, surface_of_revolution
    rho, z = rho_f(s), z_f(s)
    gb = gauss_bonnet_of_revolution(rho, z, s, A_, B_)
    assert sp.simplify(gb.K + rho.diff(s, 2) / rho) == 0 and gb.area_element == rho
    d = rho.diff(s)
    assert sp.simplify(gb.total_K - 2 * PI * (d.subs(s, A_) - d.subs(s, B_))) == 0
    # the same K from the embedding (det I^-1 II), once z' = sqrt(1 - rho'^2) imposes unit speed
    zp = sp.sqrt(1 - d ** 2)
    K_emb = surface_of_revolution(rho, z, s).K.subs(z.diff(s, 2), zp.diff(s)).subs(z.diff(s), zp)
    assert sp.simplify(K_emb - gb.K) == 0


@pytest.mark.parametrize("poles, chi", [((), 0), ("a", 1), ("b", 1), ("ab", 2)])
def test_revolution_total_is_2_pi_chi(poles, chi):
    """Band (chi 0), cap at either end (chi 1), closed surface (chi 2): the rho' terms cancel."""
    from curvlib.smooth import gauss_bonnet_of_revolution
    gb = gauss_bonnet_of_revolution(rho_f(s), z_f(s), s, A_, B_, poles=poles)
    assert gb.chi == chi and gb.total == 2 * PI * chi
    if poles == ():
        assert gb.boundary != 0 and sp.simplify(gb.boundary + gb.total_K) == 0
    if poles == "ab":
        assert gb.boundary == 0


@pytest.mark.slow  # sympy integrals, ~11 s loaded
def test_revolution_concrete_profiles_agree_with_the_integrals():
    """Unit sphere cap (pole found from rho(0) = 0), a torus band, a cone: against the 2-D integrals above."""
    from curvlib.smooth import gauss_bonnet_of_revolution
    cap = gauss_bonnet_of_revolution(sp.sin(s), sp.cos(s), s, 0, 1)
    area_term = total_gaussian_curvature(catalogue.sphere(1), ((0, 1), (0, 2 * PI)))
    boundary = total_geodesic_curvature(catalogue.sphere(1), (1, s), s, (0, 2 * PI))
    assert cap.chi == 1 and cap.total == 2 * PI
    assert sp.simplify(cap.total_K - area_term.value) == 0 and sp.simplify(cap.boundary - boundary.value) == 0
    band = gauss_bonnet_of_revolution(2 + sp.cos(s), sp.sin(s), s, -PI / 3, PI / 2)   # outer part of a torus
    assert band.chi == 0 and band.total == 0 and sp.simplify(band.total_K) != 0
    # a cone point: rho'(0) = sin(alpha) < 1, so the total falls short of 2 pi by the angle defect
    alpha = PI / 6
    cone = gauss_bonnet_of_revolution(s * sp.sin(alpha), s * sp.cos(alpha), s, 0, 1)
    assert cone.chi == 1 and cone.total_K == 0
    assert sp.simplify(2 * PI - cone.total - 2 * PI * (1 - sp.sin(alpha))) == 0


def test_revolution_bad_input():
    from curvlib.smooth import MetricError, gauss_bonnet_of_revolution
    with pytest.raises(MetricError, match="unit speed"):
        gauss_bonnet_of_revolution(s, s, s, 0, 1)
    with pytest.raises(MetricError, match="poles"):
        gauss_bonnet_of_revolution(rho_f(s), z_f(s), s, 0, 1, poles="c")
    with pytest.raises(MetricError, match="Symbol"):
        gauss_bonnet_of_revolution(rho_f(s), z_f(s), 1, 0, 1)
