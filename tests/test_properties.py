"""Property-based tests (hypothesis) over generated meshes: invariances and exact identities.

A pool of small meshes (closed and open, genus 0 to 3, regular and irregular)
is built once; hypothesis draws a mesh from it and the parameters of a
transformation (rigid motion, permutation, scale, orientation flip). The
profile is derandomized and database-free, so CI sees the same examples on
every run.
"""

import functools

import numpy as np
import pytest
from hypothesis import HealthCheck, given, settings
from hypothesis import strategies as st

import curvlib
from curvlib import shapes

from ._curvature_meshes import away_from_boundary

PROFILE = dict(deadline=None, derandomize=True, database=None, suppress_health_check=[HealthCheck.too_slow])


@functools.lru_cache(maxsize=None)
def pool():
    """Name -> (V, F, closed): small meshes of several genera, regular and irregular."""
    from curvlib.smooth import catalogue

    out = {}
    s = shapes.icosphere(2, radius=1.3)
    out["icosphere"] = (s.V, s.F)
    t = shapes.torus(1.0, 0.4, 16, 8)
    out["torus"] = (t.V, t.F)
    c = shapes.spherical_cap(2, angle=1.0)
    out["spherical cap"] = (c.V, c.F)
    for g in (1, 2, 3):
        out[f"holed plate g={g}"] = shapes.holed_plate(g, subdivisions=0, smoothing=5)
    for name, res in (("monkey_saddle", 9), ("catenoid", (12, 7)), ("ellipsoid", (9, 12))):
        dom, per = catalogue.DOMAINS[name]
        m = shapes.sample(getattr(catalogue, name)(), dom, res, periodic=per, irregular=True, jitter=0.3, seed=7)
        out[f"{name} (irregular)"] = (m.V, m.F)
    return out


NAMES = [
    "catenoid (irregular)", "ellipsoid (irregular)", "holed plate g=1", "holed plate g=2", "holed plate g=3",
    "icosphere", "monkey_saddle (irregular)", "spherical cap", "torus"]
meshes = st.sampled_from(NAMES)
methods = st.sampled_from(curvlib.METHODS)


def _rotation(q):
    q = np.asarray(q, dtype=float)
    q = q / np.linalg.norm(q)
    w, x, y, z = q
    return np.array([[1 - 2 * (y * y + z * z), 2 * (x * y - z * w), 2 * (x * z + y * w)],
                     [2 * (x * y + z * w), 1 - 2 * (x * x + z * z), 2 * (y * z - x * w)],
                     [2 * (x * z - y * w), 2 * (y * z + x * w), 1 - 2 * (x * x + y * y)]])


def _close(a, b, scale, rtol=1e-7):
    """Equal up to rounding relative to the size of the values (curvatures of order 1 on these meshes)."""
    return np.allclose(a, b, rtol=rtol, atol=rtol * scale, equal_nan=True)


quats = st.tuples(*[st.floats(-1, 1) for _ in range(4)]).filter(lambda q: np.linalg.norm(q) > 0.1)
shifts = st.tuples(*[st.floats(-10, 10) for _ in range(3)])


@pytest.mark.slow  # 25 examples x every method, ~18 s loaded
@settings(max_examples=25, **PROFILE)
@given(name=meshes, method=methods, q=quats, shift=shifts)
def test_rigid_motion_invariance(name, method, q, shift):
    V, F = pool()[name]
    Q = _rotation(q)
    a = curvlib.curvature(V, F, method=method)
    b = curvlib.curvature(V @ Q.T + np.array(shift), F, method=method)
    scale = np.nanmax(np.abs(a.kmax[np.isfinite(a.kmax)])) + 1
    # rounding after a rotation and a shift of up to 10: 1e-7 relative is generous (measured ~1e-12)
    for x, y in ((a.K, b.K), (a.H, b.H), (a.kmin, b.kmin), (a.kmax, b.kmax)):
        assert _close(x, y, scale, rtol=1e-6)


@pytest.mark.slow  # 25 examples x every method, ~6 s
@settings(max_examples=25, **PROFILE)
@given(name=meshes, method=methods, seed=st.integers(0, 2**32 - 1))
def test_vertex_face_and_corner_permutations(name, method, seed):
    V, F = pool()[name]
    rng = np.random.default_rng(seed)
    p = rng.permutation(len(V))  # new vertex i is old vertex p[i]
    inv = np.argsort(p)
    G = inv[F][rng.permutation(len(F))]                       # remap, shuffle the rows
    G = np.take_along_axis(G, (np.arange(3) + rng.integers(0, 3, (len(G), 1))) % 3, axis=1)  # rotate corners
    a = curvlib.curvature(V, F, method=method)
    b = curvlib.curvature(V[p], G, method=method)
    scale = np.nanmax(np.abs(a.kmax[np.isfinite(a.kmax)])) + 1
    for x, y in ((a.K, b.K), (a.H, b.H), (a.kmin, b.kmin), (a.kmax, b.kmax)):
        assert _close(x[p], y, scale, rtol=1e-8)


@settings(max_examples=25, **PROFILE)
@given(name=meshes, method=methods, e=st.floats(-8, 8))
def test_scaling(name, method, e):
    V, F = pool()[name]
    s = 10.0 ** e
    a = curvlib.curvature(V, F, method=method)
    b = curvlib.curvature(s * V, F, method=method)
    scale = np.nanmax(np.abs(a.kmax[np.isfinite(a.kmax)])) + 1
    assert _close(a.K / s**2, b.K, scale / s**2, rtol=1e-7)
    assert _close(a.H / s, b.H, scale / s, rtol=1e-7)
    assert _close(a.kmin / s, b.kmin, scale / s, rtol=1e-7)
    assert np.allclose(curvlib.angle_defect(V, F), curvlib.angle_defect(s * V, F), atol=1e-12)
    assert np.isclose(curvlib.gaussian_curvature(V, F, integrated=True).sum(),
                      curvlib.gaussian_curvature(s * V, F, integrated=True).sum(), atol=1e-10)


@settings(max_examples=30, **PROFILE)
@given(name=meshes, method=methods)
def test_orientation_flip(name, method):
    V, F = pool()[name]
    a = curvlib.curvature(V, F, method=method)
    b = curvlib.curvature(V, F[:, ::-1], method=method)
    scale = np.nanmax(np.abs(a.kmax[np.isfinite(a.kmax)])) + 1
    assert _close(a.K, b.K, scale, rtol=1e-8)
    assert _close(a.H, -b.H, scale, rtol=1e-8)
    assert _close(a.kmin, -b.kmax, scale, rtol=1e-8)
    assert _close(a.kmax, -b.kmin, scale, rtol=1e-8)


@settings(max_examples=30, **PROFILE)
@given(name=meshes, q=quats, e=st.floats(-3, 3))
def test_discrete_gauss_bonnet_with_boundary(name, q, e):
    V, F = pool()[name]
    V = 10.0**e * V @ _rotation(q).T
    chi = curvlib.euler_characteristic(V, F)
    total = curvlib.angle_defect(V, F).sum() + curvlib.boundary_geodesic_curvature(V, F).sum()
    # a sum of ~3|F| angles, each exact to ~1e-16: 1e-9 leaves three orders of margin
    assert abs(total - 2 * np.pi * chi) < 1e-9


def test_pool_covers_genera_and_boundaries():
    chis = {name: curvlib.euler_characteristic(*pool()[name]) for name in NAMES}
    assert set(NAMES) == set(pool())
    assert {2, 0, 1, -2, -4} <= set(chis.values())
    assert any(curvlib.boundary_vertices(F, len(V)).any() for V, F in pool().values())


@settings(max_examples=15, **PROFILE)
@given(name=meshes)
def test_laplacian_identities(name):
    V, F = pool()[name]
    L = curvlib.cotan_laplacian(V, F)
    d = abs(L).max()
    assert abs(L - L.T).max() <= 1e-14 * d                      # symmetric to rounding
    assert np.abs(L @ np.ones(len(V))).max() <= 1e-12 * d       # constants in the kernel
    w = np.linalg.eigvalsh(L.toarray())
    assert w.max() <= 1e-10 * d                                 # negative semidefinite


@settings(max_examples=30, **PROFILE)
@given(name=meshes, method=methods)
def test_finite_at_interior_vertices(name, method):
    V, F = pool()[name]
    c = curvlib.curvature(V, F, method=method)
    inner = away_from_boundary(F, len(V))
    for x in (c.K, c.H, c.kmin, c.kmax):
        assert len(x) == len(V)
        assert np.isfinite(x[inner]).all()
    if method not in ("cotan", "dihedral"):
        assert np.isfinite(c.dmin[inner]).all()
