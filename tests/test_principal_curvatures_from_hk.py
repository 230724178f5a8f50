"""principal_curvatures_from_hk: exact inversion of H, K; clamping; orientation; errors."""

import numpy as np
import pytest

import curvlib


def test_inverts_h_and_k(rng=np.random.default_rng(3)):
    k1, k2 = rng.normal(size=(2, 100))
    kmin, kmax = np.minimum(k1, k2), np.maximum(k1, k2)
    got = curvlib.principal_curvatures_from_hk((kmin + kmax) / 2, kmin * kmax)
    # measured 4e-15 here; near umbilics sqrt(H^2 - K) amplifies rounding (error ~ sqrt(eps) |H|), hence 1e-7
    np.testing.assert_allclose(got.kmin, kmin, atol=1e-7)
    np.testing.assert_allclose(got.kmax, kmax, atol=1e-7)
    assert (got.kmin <= got.kmax).all()


def test_torus_from_exact_h_k():
    t = curvlib.shapes.torus(1.0, 0.4, 16)
    k = curvlib.principal_curvatures_from_hk(t.H, t.K)
    np.testing.assert_allclose(k.kmin, t.kmin, atol=1e-12)
    np.testing.assert_allclose(k.kmax, t.kmax, atol=1e-12)


def test_sphere_estimates_are_clamped_to_the_umbilic():
    s = curvlib.shapes.icosphere(3)
    H, K = curvlib.mean_curvature(s.V, s.F), curvlib.gaussian_curvature(s.V, s.F)
    k = curvlib.principal_curvatures_from_hk(H, K)
    assert (H**2 < K).any()                     # the discrete H and K are not compatible everywhere
    np.testing.assert_array_equal(k.kmin[H**2 < K], H[H**2 < K])
    assert np.isfinite(k.kmin).all() and (k.kmin <= k.kmax).all()


def test_orientation_flip_negates_and_swaps():
    k = curvlib.principal_curvatures_from_hk([0.5], [-0.75])
    f = curvlib.principal_curvatures_from_hk([-0.5], [-0.75])
    assert (k.kmin[0], k.kmax[0]) == (-f.kmax[0], -f.kmin[0]) == (-0.5, 1.5)


def test_errors():
    with pytest.raises(curvlib.MeshError, match=r"H and K must have the same shape; got \(2,\) and \(3,\)"):
        curvlib.principal_curvatures_from_hk([1, 2], [1, 2, 3])
    with pytest.raises(curvlib.MeshError, match=r"H and K must be finite; entries \[1\] are not"):
        curvlib.principal_curvatures_from_hk([1, np.nan], [1, 2])
