"""Brioschi's formula, Christoffel symbols and Laplace–Beltrami from a metric alone (curvlib.smooth.metric)."""

import numpy as np
import pytest
import sympy as sp

from curvlib import MeshError
from curvlib.smooth import (MetricError, catalogue, christoffel_symbols, gaussian_curvature_from_metric, graph,
                            laplace_beltrami, metric_of)

x, y = sp.symbols("x y", real=True)
R = sp.Symbol("R", positive=True)


@pytest.mark.parametrize("E, F, G, K", [
    (1 / y ** 2, 0, 1 / y ** 2, -1),                                          # hyperbolic half-plane
    (4 / (1 + x ** 2 + y ** 2) ** 2, 0, 4 / (1 + x ** 2 + y ** 2) ** 2, 1),   # stereographic unit sphere
    (4 / (1 - x ** 2 - y ** 2) ** 2, 0, 4 / (1 - x ** 2 - y ** 2) ** 2, -1),  # Poincare disc
    (4 * R ** 2 / (1 + x ** 2 + y ** 2) ** 2, 0, 4 * R ** 2 / (1 + x ** 2 + y ** 2) ** 2, 1 / R ** 2),
    (1, 1, 2, 0),                                                             # sheared plane, F != 0
    (1, sp.cos(x), 1, None),                                                  # Chebyshev net: K = -(angle)_xy / sin
])
def test_metrics_without_embedding(E, F, G, K):
    got = gaussian_curvature_from_metric(E, F, G, x, y)
    if K is None:   # Chebyshev net with angle w(x, y) = x: K = -w_xy / sin w = 0
        K = 0
    assert sp.simplify(got - K) == 0


def test_chebyshev_net_with_varying_angle():
    """E = G = 1, F = cos w: K = -w_xy / sin(w) (Hazzidakis), here w = x*y."""
    w = x * y
    got = gaussian_curvature_from_metric(1, sp.cos(w), 1, x, y)
    expected = -sp.diff(w, x, y) / sp.sin(w)
    pts = np.random.default_rng(3).uniform(0.3, 1.2, size=(5, 2))
    for a, b in pts:
        assert abs(float((got - expected).subs({x: a, y: b}))) < 1e-12


@pytest.mark.parametrize("S", [catalogue.torus(2, 1), catalogue.catenoid(), catalogue.sphere(R),
                               catalogue.monkey_saddle(), catalogue.helicoid()], ids=lambda S: S.name)
def test_equals_det_of_shape_operator_on_catalogue_surfaces(S):
    assert sp.simplify(gaussian_curvature_from_metric(*metric_of(S)) - S.K) == 0


@pytest.mark.slow  # sympy simplification, ~5 s
def test_non_orthogonal_graph_without_symmetry():
    """z = f(x, y) with no symmetry: F = f_x f_y != 0; Brioschi equals det(I^-1 II) at random points."""
    f = x ** 2 / 3 + x * y / 5 - y ** 2 + x ** 3 / 7 + x * y ** 2 / 2 - y ** 3 / 4
    S = graph(f, x, y)
    assert S.I[0, 1] != 0
    KB = sp.lambdify((x, y), gaussian_curvature_from_metric(*metric_of(S)))
    KS = sp.lambdify((x, y), S.K)
    pts = np.random.default_rng(0).uniform(-1.5, 1.5, size=(20, 2))
    vals = np.array([KB(a, b) for a, b in pts])
    assert np.abs(vals).max() > 0.1 and (vals > 0).any() and (vals < 0).any()   # not a test of 0 == 0
    # both are rational expressions of the same derivatives: they agree to rounding (measured ~1e-16)
    assert np.allclose(vals, [KS(a, b) for a, b in pts], rtol=1e-12, atol=1e-14)


def test_christoffel_symbols_of_the_sphere():
    S = catalogue.sphere(1)
    u, v = S.params
    Gam = christoffel_symbols(*metric_of(S))
    assert sp.simplify(Gam[0][1, 1] + sp.sin(u) * sp.cos(u)) == 0       # Gamma^u_vv = -sin cos
    assert sp.simplify(Gam[1][0, 1] - sp.cos(u) / sp.sin(u)) == 0       # Gamma^v_uv = cot
    assert all(sp.simplify(e) == 0 for e in (Gam[0][0, 0], Gam[0][0, 1], Gam[1][0, 0], Gam[1][1, 1]))


def test_laplace_beltrami():
    S = catalogue.sphere(1)
    u, v = S.params
    z = sp.cos(u)          # the height is a first spherical harmonic: Delta z = -2 z
    assert sp.simplify(laplace_beltrami(z, *metric_of(S)) + 2 * z) == 0
    # sheared chart of the plane, X = (x + y, y): Delta of the Euclidean coordinate X_1^2 is 2
    assert sp.simplify(laplace_beltrami((x + y) ** 2, 1, 1, 2, x, y)) == 2
    # at= substitutes the point first and gives the same value
    full = laplace_beltrami(z ** 3, *metric_of(S))
    at = laplace_beltrami(z ** 3, *metric_of(S), at=(sp.pi / 3, 1))
    assert sp.simplify(full.subs({u: sp.pi / 3, v: 1}) - at) == 0 and at != 0


def test_bad_input():
    assert issubclass(MetricError, MeshError) and issubclass(MetricError, ValueError)
    with pytest.raises(MetricError, match="two distinct"):
        gaussian_curvature_from_metric(1, 0, 1, x, x)
    with pytest.raises(MetricError, match="two distinct"):
        gaussian_curvature_from_metric(1, 0, 1, x, 2)
    with pytest.raises(MetricError, match="degenerate"):
        gaussian_curvature_from_metric(1, x, x ** 2, x, y)
    with pytest.raises(MetricError, match="degenerate"):
        gaussian_curvature_from_metric(sp.sin(x) ** 2, 1 - sp.cos(x) ** 2, sp.sin(x) ** 2, x, y)   # 0 by trig
    with pytest.raises(MetricError, match="scalar"):
        gaussian_curvature_from_metric(sp.Matrix([1, 2]), 0, 1, x, y)
    with pytest.raises(MetricError, match="ParametricSurface or a metric"):
        metric_of(3)


def test_geodesic_curvature_from_metric_equals_the_embedded_one():
    """Signed kappa_g from E, F, G alone vs gamma'' . (n x gamma') / |gamma'|^3 in R^3, on a non-orthogonal chart."""
    from curvlib.smooth import geodesic_curvature_from_metric
    t = sp.Symbol("t", real=True)
    S = graph(x ** 2 / 3 + x * y / 5 - y ** 2 + x ** 3 / 7, x, y)
    curve = (t, t ** 2 / 2 - sp.Rational(3, 10))
    kg = sp.lambdify(t, geodesic_curvature_from_metric(*metric_of(S), curve, t))
    at = {x: curve[0], y: curve[1]}
    g = S.X.subs(at, simultaneous=True)
    g1, g2, n = g.diff(t), g.diff(t, 2), S.n.subs(at, simultaneous=True)
    kg3 = sp.lambdify(t, g2.dot(n.cross(g1)) / g1.dot(g1) ** sp.Rational(3, 2))
    ts = np.linspace(-1, 1, 9)
    vals = np.array([kg(q) for q in ts])
    assert np.abs(vals).min() > 0.1                       # not a comparison of zeros
    assert np.allclose(vals, [kg3(q) for q in ts], rtol=1e-12, atol=1e-14)   # same quantity, rounding only
    # reversing the curve flips the sign
    back = geodesic_curvature_from_metric(*metric_of(S), (-t, t ** 2 / 2 - sp.Rational(3, 10)), t)
    assert np.isclose(float(back.subs(t, -0.4)), -kg(0.4), rtol=1e-12)
