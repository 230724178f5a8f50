"""curvlib.shapes.sample: topology (gluing, poles), orientation, truth vs the symbolic surface, jitter, noise,
seeds, errors; and the existing shapes.torus / icosphere agree with curvlib.smooth (one source of truth)."""

import numpy as np
import pytest
import sympy as sp

import curvlib
from curvlib import MeshError, shapes
from curvlib.smooth import catalogue

TWO_PI = 2 * np.pi
SPHERE_DOM, TORUS_DOM = ((0, np.pi), (0, TWO_PI)), ((0, TWO_PI), (0, TWO_PI))


def _closed_and_consistent(F):
    topo = curvlib.edges(F)
    half = np.stack([F, np.roll(F, -1, axis=1)], axis=2).reshape(-1, 2)
    directed_unique = len(np.unique(half, axis=0)) == len(half)   # each directed edge once: consistent
    return bool(np.all(topo.count == 2)), directed_unique


def _face_normal_agreement(m):
    a, b, c = m.V[m.F[:, 0]], m.V[m.F[:, 1]], m.V[m.F[:, 2]]
    fn = np.cross(b - a, c - a)
    return np.einsum("ij,ij->i", fn, m.N[m.F].sum(axis=1))


@pytest.mark.parametrize("S, dom, per, chi", [
    (catalogue.sphere(1.5), SPHERE_DOM, (False, True), 2),
    pytest.param(catalogue.ellipsoid(1, 2, 3), SPHERE_DOM, (False, True), 2, marks=pytest.mark.slow),  # sympy, ~10 s
    pytest.param(catalogue.torus(2, 0.7), TORUS_DOM, (True, True), 0, marks=pytest.mark.slow),  # sympy, ~45 s loaded
])
@pytest.mark.parametrize("irregular", [False, True])
def test_closed_surfaces_are_closed_oriented_outward(S, dom, per, chi, irregular):
    m = shapes.sample(S, dom, (14, 18), periodic=per, irregular=irregular, jitter=0.2 * irregular, seed=3)
    assert curvlib.boundary_loops(m.F) == []
    assert _closed_and_consistent(m.F) == (True, True)
    assert curvlib.euler_characteristic(m.V, m.F) == chi
    assert np.all(_face_normal_agreement(m) > 0)
    # no duplicate seam or pole vertices
    d = np.linalg.norm(m.V[:, None] - m.V[None], axis=-1) + np.eye(len(m.V))
    assert d.min() > 1e-3
    # angle-defect Gauss-Bonnet
    assert abs(curvlib.angle_defect(m.V, m.F).sum() - 2 * np.pi * chi) < 1e-9


def test_sphere_poles_collapse_to_single_vertices():
    m = shapes.sample(catalogue.sphere(1), SPHERE_DOM, (10, 12), periodic=(False, True))
    assert len(m.V) == (10 - 2) * 12 + 2
    poles = np.flatnonzero(np.abs(np.abs(m.V[:, 2]) - 1) < 1e-12)
    assert len(poles) == 2
    valence = np.bincount(m.F.ravel(), minlength=len(m.V))
    assert valence[poles].tolist() == [12, 12]


@pytest.mark.parametrize("S, dom, per, chi, loops", [
    (catalogue.cylinder(1), ((0, TWO_PI), (-1, 1)), (True, False), 0, 2),
    (catalogue.catenoid(1), ((0, TWO_PI), (-1, 1)), (True, False), 0, 2),
    (catalogue.monkey_saddle(), ((-1, 1), (-1, 1)), (False, False), 1, 1),
])
def test_open_surfaces_and_gauss_bonnet_with_boundary(S, dom, per, chi, loops):
    m = shapes.sample(S, dom, (12, 9), periodic=per, irregular=True, seed=0)
    assert len(curvlib.boundary_loops(m.F)) == loops
    assert curvlib.euler_characteristic(m.V, m.F) == chi
    total = curvlib.angle_defect(m.V, m.F).sum() + curvlib.boundary_geodesic_curvature(m.V, m.F).sum()
    assert abs(total - 2 * np.pi * chi) < 1e-9


@pytest.mark.slow  # sympy on a new torus, ~20 s loaded
def test_truth_matches_the_symbolic_surface_at_random_vertices(rng):
    """Recover each vertex's parameters from its position and compare with sympy's own evaluation."""
    S = catalogue.torus(2, 0.75)
    m = shapes.sample(S, TORUS_DOM, (20, 12), periodic=(True, True), irregular=True, jitter=0.4, seed=7)
    for i in rng.choice(len(m.V), 6, replace=False):
        x, y, z = m.V[i]
        uu, vv = np.arctan2(y, x), np.arctan2(z, np.hypot(x, y) - 2)
        at = {S.u: uu, S.v: vv}
        for q in ("K", "H", "kmin", "kmax"):
            assert abs(float(getattr(S, q).subs(at)) - getattr(m, q)[i]) < 1e-12, q
        np.testing.assert_allclose(m.N[i], np.array(S.n.subs(at).evalf(), dtype=float).ravel(), atol=1e-12)


@pytest.mark.slow  # sympy sampling of a new surface (the ellipsoid's truth), ~15 s
def test_jittered_ellipsoid_truth_and_pole_limits():
    """Jittered vertices stay on the ellipsoid; K matches the implicit formula at the moved points (poles too)."""
    a, b, c = 1.0, 2.0, 3.0
    m = shapes.sample(catalogue.ellipsoid(a, b, c), SPHERE_DOM, (16, 20), periodic=(False, True),
                      jitter=0.45, irregular=True, seed=11)
    X = m.V
    np.testing.assert_allclose(((X / [a, b, c]) ** 2).sum(1), 1.0, atol=1e-12)
    h2 = ((X / np.array([a, b, c]) ** 2) ** 2).sum(1)
    np.testing.assert_allclose(m.K, 1 / (a * b * c) ** 2 / h2 ** 2, rtol=1e-9)
    g = X / np.array([a, b, c]) ** 2
    np.testing.assert_allclose(m.N, g / np.linalg.norm(g, axis=1, keepdims=True), atol=1e-9)
    np.testing.assert_allclose(m.kmin * m.kmax, m.K, rtol=1e-9)
    ok = ~np.isnan(m.dmin[:, 0])
    assert ok.sum() >= len(m.V) - 2
    np.testing.assert_allclose(np.einsum("ij,ij->i", m.dmin[ok], m.N[ok]), 0, atol=1e-9)
    np.testing.assert_allclose(np.einsum("ij,ij->i", m.dmin[ok], m.dmax[ok]), 0, atol=1e-9)


@pytest.mark.slow  # sympy sampling of two new surfaces, ~14 s
def test_noise_moves_along_the_normal_and_keeps_the_truth():
    S = catalogue.torus(2, 0.7)
    clean = shapes.sample(S, TORUS_DOM, (16, 10), periodic=(True, True), jitter=0.2, seed=5)
    noisy = shapes.sample(S, TORUS_DOM, (16, 10), periodic=(True, True), jitter=0.2, noise=0.1, seed=5)
    np.testing.assert_array_equal(noisy.K, clean.K)
    np.testing.assert_array_equal(noisy.F, clean.F)
    d = noisy.V - clean.V
    np.testing.assert_allclose(np.cross(d, clean.N), 0, atol=1e-12)
    h = np.linalg.norm(clean.V[clean.F] - clean.V[np.roll(clean.F, -1, axis=1)], axis=-1).mean()
    assert 0.03 * h < np.linalg.norm(d, axis=1).mean() < 0.3 * h


def test_seed_reproducibility():
    S = catalogue.sphere(1)
    a = shapes.sample(S, SPHERE_DOM, 10, periodic=(False, True), irregular=True, jitter=0.3, seed=1)
    b = shapes.sample(S, SPHERE_DOM, 10, periodic=(False, True), irregular=True, jitter=0.3, seed=1)
    c = shapes.sample(S, SPHERE_DOM, 10, periodic=(False, True), irregular=True, jitter=0.3, seed=2)
    np.testing.assert_array_equal(a.V, b.V)
    np.testing.assert_array_equal(a.F, b.F)
    assert not np.array_equal(a.V, c.V)


@pytest.mark.slow  # convergence study, and sympy sampling of torus(2, 0.7) (~20 s; its other tests are slow too)
def test_pointwise_angle_defect_converges_to_the_truth():
    S = catalogue.torus(2, 0.7)
    errs = []
    for n in (16, 32):
        m = shapes.sample(S, TORUS_DOM, (2 * n, n), periodic=(True, True))
        errs.append(np.abs(curvlib.gaussian_curvature(m.V, m.F) - m.K).max())
    assert errs[1] < errs[0] / 2


def test_sample_of_catalogue_torus_is_shapes_torus():
    """shapes.torus and curvlib.smooth agree: same grid, same faces, same truth."""
    t = shapes.torus(R=2.0, r=0.5, n_major=24, n_minor=12)
    m = shapes.sample(catalogue.torus(2, sp.Rational(1, 2)), TORUS_DOM, (24, 12), periodic=(True, True))
    np.testing.assert_array_equal(m.F, t.F)
    np.testing.assert_allclose(m.V, t.V, atol=1e-14)
    for q in ("K", "H", "kmin", "kmax", "N"):
        np.testing.assert_allclose(getattr(m, q), getattr(t, q), rtol=1e-13, atol=1e-14, err_msg=q)
    for q in ("dmin", "dmax"):
        np.testing.assert_allclose(np.abs(np.einsum("ij,ij->i", getattr(m, q), getattr(t, q))), 1, atol=1e-12)


def test_icosphere_truth_agrees_with_smooth_sphere():
    ico = shapes.icosphere(2, radius=3.0)
    S = catalogue.sphere(3)
    uu = np.arccos(np.clip(ico.V[:, 2] / 3, -1, 1))
    vv = np.arctan2(ico.V[:, 1], ico.V[:, 0])
    inner = (uu > 1e-3) & (uu < np.pi - 1e-3)
    for q in ("K", "H", "kmin", "kmax"):
        np.testing.assert_allclose(getattr(ico, q)[inner], S.numeric(q)(uu[inner], vv[inner]), rtol=1e-14)
    np.testing.assert_allclose(ico.N[inner], S.numeric("n")(uu[inner], vv[inner]), atol=1e-12)


def test_errors_name_the_problem():
    S = catalogue.sphere(1)
    with pytest.raises(MeshError, match="resolution nu must be an integer >= 3"):
        shapes.sample(S, SPHERE_DOM, (2, 5))
    with pytest.raises(MeshError, match="jitter must be in"):
        shapes.sample(S, SPHERE_DOM, 5, jitter=0.5)
    with pytest.raises(MeshError, match="noise must be"):
        shapes.sample(S, SPHERE_DOM, 5, noise=-1)
    with pytest.raises(MeshError, match="u0 < u1"):
        shapes.sample(S, ((1, 0), (0, 1)), 5)
    with pytest.raises(MeshError, match="free symbols R"):
        shapes.sample(catalogue.sphere(sp.Symbol("R", positive=True)), SPHERE_DOM, 5)
    with pytest.raises(MeshError, match="singular"):
        shapes.sample(catalogue.pseudosphere(), ((0, TWO_PI), (0, 1)), 6, periodic=(True, False))
