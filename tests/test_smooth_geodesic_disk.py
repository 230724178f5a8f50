"""Geodesic circles about a general point (geodesic_circle_at) against geodesics shot with scipy."""

import numpy as np
import pytest
import sympy as sp

from curvlib.smooth import (MetricError, catalogue, geodesic_circle_at, graph, laplace_beltrami, metric_of,
                            shoot_geodesic_circle)

x, y = sp.symbols("x y", real=True)
r = sp.Symbol("r", positive=True)
# a graph with no symmetry at all (F = f_x f_y != 0: a non-orthogonal chart), at a point where K < 0
BUMPY = graph(x ** 2 / 2 + x * y / 3 - y ** 2 + x ** 3 / 5 + x * y ** 2 / 7 - y ** 3 / 4 + x ** 2 * y ** 2 / 3, x, y)
P = (sp.Rational(1, 3), -sp.Rational(1, 5))
RADII = np.array([0.1, 0.2, 0.4])


def _at(expr, radii):
    return np.array([float(expr.subs(r, q)) for q in radii])


def _shot_vs_series(S, point, exact):
    shot = shoot_geodesic_circle(S, [float(c) for c in point], RADII)
    C5, A5 = geodesic_circle_at(S, point, r, 5, exact=exact)
    C7, A7 = geodesic_circle_at(S, point, r, 7, exact=exact)
    return shot, (C5, A5), (C7, A7)


@pytest.mark.slow  # convergence study: observed orders against geodesics shot at 3 radii, ~9 s quiet
@pytest.mark.parametrize("S, point, exact", [
    (BUMPY, P, True),                                                    # exact rationals, F != 0, K < 0
    pytest.param(catalogue.ellipsoid(1, 2, 3), (sp.Rational(1, 2), sp.Rational(1, 3)), False,   # general point, floats
                 marks=pytest.mark.slow),                                 # sympy and shooting, ~4 s
], ids=["graph", "ellipsoid"])
def test_series_agrees_with_shot_geodesics_to_the_next_term(S, point, exact):
    shot, (C5, A5), (C7, A7) = _shot_vs_series(S, point, exact)
    errC, errA = shot.C - _at(C5, RADII), shot.A - _at(A5, RADII)
    # observed order of C - series (order 5): 7, since the r^6 term vanishes; of A: 8 (measured 6.84-6.99
    # and 7.89-7.99 on the graph, closer on the ellipsoid; radius 0.4 already feels the next terms)
    slopeC = np.log2(np.abs(errC[1:] / errC[:-1]))
    slopeA = np.log2(np.abs(errA[1:] / errA[:-1]))
    assert np.all(np.abs(slopeC - 7) < 0.3), slopeC
    assert np.all(np.abs(slopeA - 8) < 0.3), slopeA
    # and the error is the next term of the series: ratio to c7 r^7 (a8 r^8) measured 0.999 at r = 0.1,
    # 0.989 at 0.2 (graph); 1.002, 1.006 (ellipsoid)
    assert np.allclose(errC[:2] / _at(C7.coeff(r, 7) * r ** 7, RADII[:2]), 1, atol=0.02)
    assert np.allclose(errA[:2] / _at(A7.coeff(r, 8) * r ** 8, RADII[:2]), 1, atol=0.02)
    # order 7 is better still (measured on the graph: 2e-10 vs 2e-7 at r = 0.1, 2e-7 vs 2e-5 at r = 0.2)
    assert np.all(np.abs(shot.C[:2] - _at(C7, RADII[:2])) < np.abs(errC[:2]) / 20)


def test_coefficients_are_K_and_laplace_beltrami_of_K():
    """r^2 and r^4 vanish, r^3 is -pi K / 3, r^5 is pi K^2 / 60 - pi Delta K / 40 (Delta K computed separately)."""
    S = graph(x ** 2 / 2 + x * y / 3 - y ** 2 + x ** 3 / 5 + x * y ** 2 / 7, x, y)
    C, A = geodesic_circle_at(S, P, r, 5)
    K = S.K.subs({x: P[0], y: P[1]})
    LK = laplace_beltrami(S.K, *metric_of(S), at=P)
    assert LK != 0 and K != 0
    assert C.coeff(r, 0) == C.coeff(r, 2) == C.coeff(r, 4) == 0 and C.coeff(r, 1) == 2 * sp.pi
    assert sp.simplify(C.coeff(r, 3) + sp.pi * K / 3) == 0
    assert sp.simplify(C.coeff(r, 5) - (sp.pi * K ** 2 / 60 - sp.pi * LK / 40)) == 0
    assert sp.expand(sp.diff(A, r) - C) == 0 and A.coeff(r, 0) == 0


def test_negative_curvature_point_has_circumference_above_2_pi_r():
    C, _ = geodesic_circle_at(BUMPY, P, r, 5)
    assert C.coeff(r, 3) > 0                    # -pi K / 3 > 0: K < 0 at P (K itself is checked above)
    shot = shoot_geodesic_circle(BUMPY, [float(c) for c in P], RADII)
    assert np.all(shot.C > 2 * np.pi * RADII) and np.all(_at(C, RADII) > 2 * np.pi * RADII)


@pytest.mark.parametrize("metric, point, C_exact, A_exact", [
    (metric_of(catalogue.sphere(2)), (sp.pi / 3, 1), 4 * sp.pi * sp.sin(r / 2), 8 * sp.pi * (1 - sp.cos(r / 2))),
    # the unit sphere in a sheared, non-orthogonal chart X(u, v + u): F != 0, K = 1
    (metric_of(catalogue.sphere(1).subs(sp.Symbol("v", real=True), sp.Symbol("v", real=True)
                                         + sp.Symbol("u", real=True))),
     (sp.Rational(1, 2), 0), 2 * sp.pi * sp.sin(r), 2 * sp.pi * (1 - sp.cos(r))),
    ((1 / y ** 2, 0, 1 / y ** 2, x, y), (0, 1), 2 * sp.pi * sp.sinh(r), 2 * sp.pi * (sp.cosh(r) - 1)),
    ((1, 0, x ** 2, x, y), (1, 0), 2 * sp.pi * r, sp.pi * r ** 2),      # the plane in polar coordinates
    (metric_of(catalogue.cylinder(3)), (0, 0), 2 * sp.pi * r, sp.pi * r ** 2),
], ids=["sphere", "sheared-sphere", "half-plane", "polar-plane", "cylinder"])
def test_constant_curvature_is_exact(metric, point, C_exact, A_exact):
    if metric[1] != 0:
        assert sp.simplify(metric[1]) != 0       # really a non-orthogonal chart
    C, A = geodesic_circle_at(metric, point, r, 7)
    assert sp.expand(sp.series(C_exact, r, 0, 8).removeO() - C) == 0
    assert sp.expand(sp.series(A_exact, r, 0, 9).removeO() - A) == 0


def test_shooting_is_exact_on_the_sphere_and_returns_the_circle():
    radii = np.array([0.0, 0.5, 1.0])
    shot = shoot_geodesic_circle(catalogue.sphere(1), (1.2, 0.5), radii, n_theta=48)
    # limited by solve_ivp's rtol = 1e-12 (measured 1e-13)
    assert np.allclose(shot.C, 2 * np.pi * np.sin(radii), rtol=1e-10, atol=1e-12)
    assert np.allclose(shot.A, 2 * np.pi * (1 - np.cos(radii)), rtol=1e-10, atol=1e-12)
    assert shot.uv.shape == (3, 48, 2) and shot.xyz.shape == (3, 48, 3)
    centre = catalogue.sphere(1).numeric("X")(1.2, 0.5)
    # the circle of radius 1 lies at chordal distance 2 sin(1/2) from the centre, on the unit sphere
    assert np.allclose(np.linalg.norm(shot.xyz[2] - centre, axis=1), 2 * np.sin(0.5), atol=1e-10)
    assert np.allclose(np.linalg.norm(shot.xyz[2], axis=1), 1, atol=1e-12)
    assert np.allclose(shot.xyz[0], centre)


def test_bare_metric_shooting():
    shot = shoot_geodesic_circle((1 / y ** 2, 0, 1 / y ** 2, x, y), (0.0, 1.0), [0.3])
    assert shot.xyz is None
    assert np.allclose(shot.C, 2 * np.pi * np.sinh(0.3), rtol=1e-10)


def test_bad_input():
    S = catalogue.sphere(1)
    with pytest.raises(MetricError, match="order"):
        geodesic_circle_at(S, (1, 0), r, 2)
    with pytest.raises(MetricError, match="Symbol"):
        geodesic_circle_at(S, (1, 0), 0.5)
    with pytest.raises(MetricError, match="positive definite"):
        geodesic_circle_at(S, (0, 0), r)                       # the pole: G = sin(u)^2 = 0
    with pytest.raises(MetricError, match="point must be"):
        geodesic_circle_at(S, 1, r)
    with pytest.raises(MetricError, match="free symbols"):
        shoot_geodesic_circle(catalogue.sphere(sp.Symbol("R", positive=True)), (1, 0), 0.1)
    with pytest.raises(MetricError, match="positive definite"):
        shoot_geodesic_circle(S, (0, 0), 0.1)
    with pytest.raises(MetricError, match="r must be"):
        shoot_geodesic_circle(S, (1, 0), -0.1)
