"""Tests of curvlib.point_cloud_curvature: PCA normals, their orientation, and the jet / quadric fits on points.

Errors are RMS over the points of kmin and kmax together, relative to the largest |k| of the
surface, as in tests/test_jet_curvature.py. Rates are slopes p of log(error) against log(number
of points): with a fixed k the neighbourhood's size falls like N^(-1/2), so p = -1 is second order
in the spacing. Measured values are quoted beside each bound.
"""

import functools

import numpy as np
import pytest

import curvlib


def _sphere_points(n, seed, radius=2.0):
    rng = np.random.default_rng(seed)
    P = rng.normal(size=(n, 3))
    return P * (radius / np.linalg.norm(P, axis=1, keepdims=True))


def _rel_rms(c, kmin, kmax):
    scale = np.max(np.maximum(np.abs(kmin), np.abs(kmax)))
    e = np.r_[c.kmin - kmin, c.kmax - kmax] / scale
    assert np.isfinite(e).all()
    return float(np.sqrt(np.mean(e * e)))


def _rate(ns, errs):
    return float(np.polyfit(np.log(ns), np.log(errs), 1)[0])


@pytest.mark.parametrize("method", ["jet", "quadric"])
def test_random_points_on_a_sphere_converge_second_order(method):
    # uniform random points on a sphere of radius 2 (an unorganised cloud: no grid): measured relative
    # RMS error 1.47e-2 / 3.61e-3 / 9.03e-4 (jet) and 8.72e-3 / 2.22e-3 / 5.48e-4 (quadric) at 1000,
    # 4000, 16000 points, slopes -1.01 and -1.00 (second order in the spacing); bounds 1.3x the finest
    ns = (1000, 4000, 16000)
    errs = []
    for n in ns:
        P = _sphere_points(n, seed=n)
        c = curvlib.point_cloud_curvature(P, method=method)
        errs.append(_rel_rms(c, np.full(n, 0.5), np.full(n, 0.5)))
        assert (np.einsum("ij,ij->i", c.normals, P) > 0).all()    # outward
        assert np.allclose(c.H, (c.kmin + c.kmax) / 2) and np.allclose(c.K, c.kmin * c.kmax)
    assert _rate(ns, errs) < -0.85, errs
    assert errs[-1] < 1.3 * {"jet": 9.03e-4, "quadric": 5.48e-4}[method], errs


@functools.lru_cache(maxsize=None)
def _exact_cloud(name, res):
    """Points of a jittered (0.45 grid spacings) catalogue sample, shuffled, and their exact curvature."""
    from curvlib.smooth import catalogue

    S = catalogue.ellipsoid(1.5, 1.0, 0.75) if name == "ellipsoid" else catalogue.torus(2, 1)
    dom, per = catalogue.DOMAINS[name]
    dom = tuple((float(a), float(b)) for a, b in dom)
    m = curvlib.shapes.sample(S, dom, (res, 2 * res), periodic=per, seed=1, jitter=0.45)
    p = np.random.default_rng(2).permutation(len(m.V))
    return m.V[p], m.kmin[p], m.kmax[p], m.N[p]


#: (surface, method) -> measured slope and relative RMS error at the finest cloud (res 96, ~18k points)
TABLE = {("ellipsoid", "jet"): (-0.987, 9.10e-4), ("torus", "jet"): (-1.027, 3.30e-3),
         ("ellipsoid", "quadric"): (-0.664, 1.78e-3), ("torus", "quadric"): (-0.651, 7.55e-3)}


@pytest.mark.slow   # the symbolic surfaces' first evaluation takes ~40 s (sympy lambdify)
@pytest.mark.parametrize("name, method", sorted(TABLE))
def test_convergence_table_on_exact_shapes(name, method):
    """Error against the number of points on the ellipsoid (1.5, 1, 0.75) and the torus (2, 1), jittered
    samples shuffled into unorganised clouds of ~1.1k, 4.4k, 18k points. The cubic jet is second order
    (slope -0.99, -1.03); the quadric's cubic terms alias on the lopsided neighbourhoods of irregular
    points and it falls towards first order (slope -0.66, -0.65), as on jittered meshes. Bounds: slope
    within 0.12 of the measured one, finest error 1.3x the measured."""
    ns, errs = [], []
    for res in (24, 48, 96):
        P, kmin, kmax, N = _exact_cloud(name, res)
        c = curvlib.point_cloud_curvature(P, method=method)
        assert (np.einsum("ij,ij->i", c.normals, N) > 0).all()      # orientation: outward everywhere
        ns.append(len(P))
        errs.append(_rel_rms(c, kmin, kmax))
    p0, e0 = TABLE[(name, method)]
    assert _rate(ns, errs) < p0 + 0.12, (ns, errs)
    assert errs[-1] < 1.3 * e0, (ns, errs)


def test_torus_normals_are_oriented_outwards():
    # a non-convex closed surface: the spanning-tree propagation must carry the sign through the hole
    s = curvlib.shapes.torus(1.0, 0.4, 64)
    p = np.random.default_rng(5).permutation(len(s.V))
    c = curvlib.point_cloud_curvature(s.V[p])
    cos = np.einsum("ij,ij->i", c.normals, s.N[p])
    assert (cos > 0.99).all(), cos.min()      # measured min 0.9995 (PCA normals on a 64 x 51 grid)


def test_given_normals_set_the_sign():
    P = _sphere_points(3000, seed=7)
    out = P / 2.0
    a = curvlib.point_cloud_curvature(P, normals=out)
    b = curvlib.point_cloud_curvature(P, normals=-out)
    assert np.allclose(a.normals, out, rtol=0, atol=1e-15) and np.allclose(a.H, 0.5, rtol=0.02)
    assert np.allclose(b.H, -a.H, rtol=1e-9) and np.allclose(b.kmin, -a.kmax, rtol=1e-9)


def test_point_order_does_not_matter():
    P = _sphere_points(2000, seed=8)
    p = np.random.default_rng(9).permutation(len(P))
    a = curvlib.point_cloud_curvature(P)
    b = curvlib.point_cloud_curvature(P[p])
    assert np.allclose(a.H[p], b.H, rtol=1e-9) and np.allclose(a.normals[p], b.normals)


def test_quadric_is_the_degree_2_jet():
    P = _sphere_points(2000, seed=10)
    a = curvlib.point_cloud_curvature(P, method="quadric")
    b = curvlib.point_cloud_curvature(P, degree=2)
    assert np.allclose(a.kmin, b.kmin, rtol=1e-8) and np.allclose(a.kmax, b.kmax, rtol=1e-8)


def test_radius_neighbourhoods_and_their_fallback():
    P = _sphere_points(4000, seed=11)
    c = curvlib.point_cloud_curvature(P, radius=0.3)
    assert np.allclose(c.H, 0.5, rtol=0.014)          # measured max relative error 1.06 %
    # a radius holding no neighbours falls back to the default k nearest points (20 for the cubic jet)
    tiny = curvlib.point_cloud_curvature(P, radius=1e-6)
    default = curvlib.point_cloud_curvature(P)
    assert np.allclose(tiny.kmin, default.kmin, rtol=1e-9) and np.allclose(tiny.kmax, default.kmax, rtol=1e-9)
    # so does a k below what the fit needs (10 points for the cubic jet)
    small = curvlib.point_cloud_curvature(P, k=4)
    assert np.allclose(small.kmax, default.kmax, rtol=1e-9)


def test_points_on_a_line_give_nan_not_an_error():
    P = np.c_[np.linspace(0, 1, 50), np.zeros(50), np.zeros(50)]
    c = curvlib.point_cloud_curvature(P)
    assert np.isnan(c.H).all() and np.isnan(c.dmin).all()


@pytest.mark.parametrize("kwargs, match", [
    ({"k": 10, "radius": 0.1}, "give k or radius, not both"),
    ({"k": 0}, "k must be a positive integer"),
    ({"k": 2.5}, "k must be a positive integer"),
    ({"k": True}, "k must be a positive integer"),
    ({"k": 100}, "k must be smaller than the number of points"),
    ({"radius": -1.0}, "radius must be a positive finite number"),
    ({"radius": np.nan}, "radius must be a positive finite number"),
    ({"method": "taubin"}, "unknown point-cloud method 'taubin'"),
    ({"degree": 5}, "degree must be one of 2, 3, 4"),
    ({"normals": np.ones((3, 3))}, "normals must have shape"),
])
def test_bad_arguments_are_value_errors(kwargs, match):
    P = _sphere_points(100, seed=12)
    with pytest.raises(curvlib.MeshError, match=match) as info:
        curvlib.point_cloud_curvature(P, **kwargs)
    assert isinstance(info.value, ValueError)


@pytest.mark.parametrize("P, match", [(np.zeros((10, 2)), "P must have shape"),
                                      (np.full((30, 3), np.nan), "P must be finite"),
                                      (np.zeros((5, 3)), "needs at least 11 points")])
def test_bad_points(P, match):
    with pytest.raises(curvlib.MeshError, match=match):
        curvlib.point_cloud_curvature(P)
