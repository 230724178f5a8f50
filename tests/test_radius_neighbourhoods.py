"""Metric-radius neighbourhoods (``radius=``) of the fitting estimators, and the ball pattern behind them."""

import numpy as np
import pytest

import curvlib
from curvlib._neighbourhoods import ball_pattern, knn_pattern

FITS = [curvlib.quadric_curvature, curvlib.jet_curvature]


def _mean_edge(s):
    return float(np.linalg.norm(s.V[s.F] - s.V[np.roll(s.F, 1, axis=1)], axis=2).mean())


def test_ball_pattern_is_the_brute_force_ball(rng):
    P = rng.random((300, 3))
    keep = rng.random(300) < 0.8
    B = ball_pattern(P, 0.2, keep).toarray().astype(bool)
    D = np.linalg.norm(P[:, None] - P[None], axis=2)
    want = (D <= 0.2) & keep[:, None] & keep[None]
    assert np.array_equal(B, want)
    assert B[keep, keep].all() and not B[~keep].any()


def test_knn_pattern_holds_each_point_and_its_k_nearest(rng):
    P = rng.random((200, 3))
    M = knn_pattern(P, 7)
    assert np.array_equal(np.diff(M.indptr), np.full(200, 8))
    D = np.linalg.norm(P[:, None] - P[None], axis=2)
    want = np.argsort(D, axis=1)[:, :8]
    for i in (0, 57, 199):   # a few rows against the brute-force sort (distinct random distances: no ties)
        assert set(M[i].indices) == set(want[i])


@pytest.mark.parametrize("fn", FITS + [curvlib.normal_cycle_curvature, curvlib.corrected_curvature])
@pytest.mark.parametrize("bad", [0, -1.0, np.nan, np.inf, True, "1"])
def test_bad_radius_is_a_value_error_naming_it(fn, bad):
    s = curvlib.shapes.icosphere(2)
    with pytest.raises(curvlib.MeshError, match="radius must be a positive finite number") as info:
        fn(s.V, s.F, radius=bad)
    assert isinstance(info.value, ValueError)


@pytest.mark.parametrize("method", ["quadric", "jet", "normal_cycle", "corrected"])
def test_rings_and_radius_together_are_refused(method):
    s = curvlib.shapes.icosphere(2)
    with pytest.raises(curvlib.MeshError, match="give rings or radius, not both"):
        curvlib.curvature(s.V, s.F, method=method, rings=2, radius=0.3)


@pytest.mark.parametrize("method", ["quadric", "jet", "normal_cycle", "corrected"])
def test_curvature_passes_radius_through(method):
    s = curvlib.shapes.torus(1.0, 0.4, 32)
    r = 2 * _mean_edge(s)
    a = curvlib.curvature(s.V, s.F, method=method, radius=r)
    b = getattr(curvlib, f"{method}_curvature")(s.V, s.F, radius=r)
    for x, y in zip(a, b):
        assert np.array_equal(x, y, equal_nan=True)
    assert not np.array_equal(a.H, curvlib.curvature(s.V, s.F, method=method).H)   # not the 2-ring result


@pytest.mark.parametrize("fn", FITS)
def test_radius_matches_ring_accuracy_and_converges_on_spheres(fn):
    # icospheres of levels 3-5: a ball of twice the mean edge length holds ~16 vertices, the 2-ring ~19.
    # Measured: the ball's max |H error| is 0.79-0.90 times the 2-ring's, both falling 3.9-4.1x per level
    # (order 2 in h).
    ring_err, ball_err = [], []
    for level in (3, 4, 5):
        s = curvlib.shapes.icosphere(level, radius=2.0)
        ring_err.append(np.abs(fn(s.V, s.F).H - s.H).max())
        ball_err.append(np.abs(fn(s.V, s.F, radius=2 * _mean_edge(s)).H - s.H).max())
    ring_err, ball_err = np.array(ring_err), np.array(ball_err)
    assert (ball_err <= ring_err).all(), (ball_err, ring_err)
    assert (ball_err[:-1] / ball_err[1:] > 3.5).all(), ball_err     # order > 1.8 (h halves per level)


@pytest.mark.parametrize("fn", FITS)
def test_radius_converges_on_a_torus(fn):
    # a ball of 4 mean edge lengths on tori of 48, 96, 192 major steps: measured RMS |H error| falls
    # 4.0-4.7x per doubling (order 2; at 3 edge lengths the jet's fell only 2.7x once, from 96 to 192);
    # the grid's spacing varies 3x between the inner and outer equator, which a fixed radius does
    # not follow, so no comparison with rings here.
    err = []
    for n in (48, 96, 192):
        s = curvlib.shapes.torus(1.0, 0.4, n)
        c = fn(s.V, s.F, radius=4 * _mean_edge(s))
        assert np.isfinite(c.H).all()
        err.append(np.sqrt(np.mean((c.H - s.H) ** 2)))
        assert np.allclose(c.K, c.kmin * c.kmax) and np.allclose(c.H, (c.kmin + c.kmax) / 2)
    err = np.array(err)
    assert (err[:-1] / err[1:] > 3.5).all(), err


def test_a_ball_too_small_falls_back_like_the_rings():
    # a radius below every edge length holds only the vertex: like a ring neighbourhood with too few
    # points it is grown by 3 rings, so it gives the 3-ring fit (to rounding: sums in another order)
    s = curvlib.shapes.torus(1.0, 0.4, 32)
    tiny = 0.1 * _mean_edge(s)
    for fn in FITS:
        a = fn(s.V, s.F, radius=tiny)
        b = fn(s.V, s.F, rings=3)
        assert np.isfinite(a.H).all()
        assert np.allclose(a.kmin, b.kmin, rtol=1e-9, atol=1e-12)
        assert np.allclose(a.kmax, b.kmax, rtol=1e-9, atol=1e-12)


def test_unreferenced_vertices_are_nan_and_not_neighbours():
    s = curvlib.shapes.torus(1.0, 0.4, 32)
    r = 2 * _mean_edge(s)
    extra = s.V[:5] * 1.01          # unreferenced vertices right next to the surface
    V = np.vstack([s.V, extra])
    for fn in FITS:
        a = fn(V, s.F, radius=r)
        b = fn(s.V, s.F, radius=r)
        assert np.isnan(a.H[len(s.V):]).all()
        assert np.array_equal(a.H[:len(s.V)], b.H)


@pytest.mark.parametrize("fn", FITS)
def test_rings_default_is_two_rings_exactly(fn):
    s = curvlib.shapes.torus(1.0, 0.4, 24)
    a, b = fn(s.V, s.F), fn(s.V, s.F, rings=2)
    for x, y in zip(a, b):
        assert np.array_equal(x, y, equal_nan=True)


@pytest.mark.parametrize("method, quantities", [("corrected", ("H", "kmin", "kmax", "K")),
                                                ("normal_cycle", ("H", "kmin", "kmax"))])
def test_ball_measures_converge_on_a_torus(method, quantities):
    # a ball of 2 mean edge lengths on tori of 48, 96, 192 major steps: measured RMS errors fall 3.7-4.0x
    # (corrected: H, kmin, kmax, K) and 3.6-4.0x (normal_cycle: H, kmin, kmax) per doubling (order 2 in h, as
    # with rings); demand 3.2x
    err = []
    for n in (48, 96, 192):
        s = curvlib.shapes.torus(1.0, 0.4, n)
        c = curvlib.curvature(s.V, s.F, method, radius=2 * _mean_edge(s))
        assert np.isfinite(c.H).all()
        np.testing.assert_allclose(c.H, (c.kmin + c.kmax) / 2, rtol=1e-12, atol=1e-12)
        np.testing.assert_allclose(c.K, c.kmin * c.kmax, rtol=1e-12, atol=1e-12)
        err.append([np.sqrt(np.mean((getattr(c, q) - getattr(s, q)) ** 2)) for q in quantities])
    err = np.array(err)
    assert (err[:-1] / err[1:] > 3.2).all(), err


@pytest.mark.parametrize("method", ["quadric", "jet"])
def test_constant_term_is_more_accurate_on_a_noisy_sphere(method):
    """Icosphere(4) of radius 2 with normal noise of 0.05 mean edge lengths (the benchmark's), balls of 5h
    and of 0.4 (~2.6h): the RMS error of kmin, kmax with the constant term is 0.50 and 0.61 (quadric), 0.51
    and 0.62 (jet) of the default's (measured, seeds 1-3: 0.50-0.52 and 0.60-0.62); asserted < 0.65, < 0.75."""
    s = curvlib.shapes.icosphere(4, radius=2.0)
    h = curvlib.edge_lengths(s.V, s.F).mean()
    V = s.V + (0.05 * h * np.random.default_rng(1).standard_normal(len(s.V)))[:, None] * (s.V / 2.0)
    for radius, bound in ((5 * h, 0.65), (0.4, 0.75)):
        e = []
        for interpolate in (True, False):
            c = curvlib.curvature(V, s.F, method, radius=radius, interpolate=interpolate)
            e.append(np.sqrt(np.mean(np.r_[c.kmin - 0.5, c.kmax - 0.5] ** 2)))
        assert e[1] < bound * e[0], (radius, e)
