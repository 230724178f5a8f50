"""mean_curvature_normal: the area gradient -(L V), integrated 2 H n A."""

import numpy as np

import curvlib
from ._discrete_meshes import bumpy_sphere, flat_patch, random_rotation, rng_fixture, tetrahedron  # noqa: F401 (fixture)


def test_equals_minus_L_V(rng):
    V, F = bumpy_sphere(rng)
    HN = curvlib.mean_curvature_normal(V, F)
    # summed as differences (more accurate), so equal to -(L V) only up to rounding: measured 2e-16 of |HN|
    np.testing.assert_allclose(HN, -(curvlib.cotan_laplacian(V, F) @ V), atol=1e-14 * np.abs(HN).max())


def test_tetrahedron_by_hand():
    V, F = tetrahedron()  # L = (1 - 4 I)/sqrt 3, centroid 0: -(L V)_i = 4 V_i / sqrt 3
    np.testing.assert_allclose(curvlib.mean_curvature_normal(V, F), 4 * V / np.sqrt(3), rtol=1e-14)


def test_sums_to_zero_and_is_translation_invariant(rng):
    V, F = bumpy_sphere(rng)
    HN = curvlib.mean_curvature_normal(V, F)
    # translating the whole mesh does not change the area: the gradients sum to 0 (measured 1e-16)
    assert np.abs(HN.sum(axis=0)).max() < 1e-13
    Q = random_rotation(rng)
    np.testing.assert_allclose(curvlib.mean_curvature_normal(V @ Q.T + 100.0, F), HN @ Q.T, atol=1e-12)


def test_flat_patch_interior_zero_boundary_tangential(rng):
    V, F = flat_patch(rng)
    HN = curvlib.mean_curvature_normal(V, F)
    interior = ~curvlib.boundary_vertices(F, len(V))
    np.testing.assert_allclose(HN[interior], 0, atol=1e-15)
    assert np.abs(HN[~interior, :2]).max() > 0.1      # the boundary is pulled inward, in the plane
    np.testing.assert_array_equal(HN[:, 2], 0)


def test_scale_linear_in_s():
    s = curvlib.shapes.icosphere(2)
    HN = curvlib.mean_curvature_normal(s.V, s.F)
    for scale in (1e-8, 1e8):  # an area gradient has units of length
        np.testing.assert_allclose(curvlib.mean_curvature_normal(scale * s.V, s.F) / scale, HN, atol=1e-13)
