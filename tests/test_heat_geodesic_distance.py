"""heat_geodesic_distance: sphere and plane against exact distances, convergence, invariants, errors."""

import numpy as np
import pytest

import curvlib


def _sphere_error(level):
    s = curvlib.shapes.icosphere(level)
    phi = curvlib.heat_geodesic_distance(s.V, s.F, 0)
    exact = np.arccos(np.clip(s.V @ s.V[0], -1, 1))
    return np.abs(phi - exact).max()


def test_sphere_converges():
    # measured max errors 0.051, 0.029, 0.019 for levels 3, 4, 5: roughly O(h)
    e3, e4 = _sphere_error(3), _sphere_error(4)
    assert e4 < 0.035 and e4 < 0.7 * e3


def test_flat_grid_close_to_euclidean():
    n = 41
    x, y = np.meshgrid(np.linspace(-1, 1, n), np.linspace(-1, 1, n), indexing="ij")
    V = np.c_[x.ravel(), y.ravel(), np.zeros(n * n)]
    F = curvlib.shapes.grid_faces(n, n, periodic_u=False, periodic_v=False)
    c = (n // 2) * n + n // 2
    phi = curvlib.heat_geodesic_distance(V, F, c)
    exact = np.linalg.norm(V - V[c], axis=1)
    inner = exact < 0.8                           # away from the Neumann boundary
    assert abs(phi[c]) < 1e-12
    assert np.abs(phi - exact)[inner].max() < 0.05 * 0.8


def test_rigid_motion_and_scale():
    s = curvlib.shapes.icosphere(3)
    phi = curvlib.heat_geodesic_distance(s.V, s.F, [5])
    Q, _ = np.linalg.qr(np.random.default_rng(0).standard_normal((3, 3)))
    W = 2.5 * s.V @ Q.T + np.array([1.0, -2.0, 3.0])
    np.testing.assert_allclose(curvlib.heat_geodesic_distance(W, s.F, [5]), 2.5 * phi, atol=1e-9)


def test_several_sources_give_the_nearest():
    s = curvlib.shapes.icosphere(4)
    a, b = 0, int(np.argmin(s.V @ s.V[0]))       # antipodal pair
    phi = curvlib.heat_geodesic_distance(s.V, s.F, [a, b])
    exact = np.minimum(np.arccos(np.clip(s.V @ s.V[a], -1, 1)), np.arccos(np.clip(s.V @ s.V[b], -1, 1)))
    assert np.abs(phi - exact).max() < 0.06


@pytest.mark.parametrize("sources, match", [([], "sources"), ([10**6], "sources"), ([0.5], "sources")])
def test_bad_sources(sources, match):
    s = curvlib.shapes.icosphere(1)
    with pytest.raises(curvlib.MeshError, match=match):
        curvlib.heat_geodesic_distance(s.V, s.F, sources)


def test_bad_time():
    s = curvlib.shapes.icosphere(1)
    with pytest.raises(curvlib.MeshError, match="t must be"):
        curvlib.heat_geodesic_distance(s.V, s.F, 0, t=-1.0)
