"""Tests of curvlib.taubin_curvature (Taubin 1995; errata 3, 9, 10, 12)."""

import numpy as np

import curvlib

from ._curvature_meshes import check_frames, cylinder, interior_mask, measured_order, torus


def test_isotropic_neighbourhood_is_exact():
    # a vertex whose 12 neighbours lie evenly on a circle of a sphere: sum T T^T is
    # isotropic, kappa = 1/R along every edge, so 3 l1 - l2 = 1/R exactly
    R, k = 2.0, 12
    phi = 2 * np.pi * np.arange(k) / k
    a = 0.3
    ring = np.c_[R * np.sin(a) * np.cos(phi), R * np.sin(a) * np.sin(phi), np.full(k, R * np.cos(a))]
    V = np.vstack([[0, 0, R], ring])
    F = np.array([[0, 1 + i, 1 + (i + 1) % k] for i in range(k)])
    c = curvlib.taubin_curvature(V, F)
    np.testing.assert_allclose([c.kmin[0], c.kmax[0]], 1 / R, rtol=1e-12)


def test_sphere_mean_curvature_good_principal_biased():
    s = curvlib.shapes.icosphere(4, radius=2.0)
    c = curvlib.taubin_curvature(s.V, s.F)
    np.testing.assert_allclose(c.H, 0.5, rtol=0.01)
    check_frames(c, curvlib.vertex_normals(s.V, s.F))


def test_regular_grid_bias_does_not_go_away():
    # errata 12: on the regular torus grid (edge directions 0, 90 and the diagonal)
    # sum w T T^T is anisotropic: the error stays ~1 at every resolution
    p, errors = measured_order(curvlib.taubin_curvature, "torus")
    assert min(errors) > 0.5 and abs(p) < 0.3, (p, errors)
    # the same on the cylinder: kmin is not 0 at any interior vertex
    m = cylinder()
    i = interior_mask(m, "cylinder")
    c = curvlib.taubin_curvature(m.V, m.F)
    assert np.abs(c.kmin[i]).min() > 0.05
    np.testing.assert_allclose(c.H[i], 0.25, rtol=0.06)     # H much less so (4.7 %)


def test_directions_on_the_torus_are_close():
    m = torus(24)
    c = curvlib.taubin_curvature(m.V, m.F)
    assert np.abs(np.einsum("ij,ij->i", c.dmax, m.dmax)).min() > 0.9


def _taubin_at(V, F, N, i):
    """Taubin's estimate at vertex i, straight from the definition: unique neighbours u, weights
    the summed area of the faces at edge iu, M restricted to a tangent basis, k = 3 l1 - l2, 3 l2 - l1."""
    area = 0.5 * np.linalg.norm(np.cross(V[F[:, 1]] - V[F[:, 0]], V[F[:, 2]] - V[F[:, 0]]), axis=1)
    n = N[i]
    t1 = np.cross(n, [1.0, 0, 0] if abs(n[0]) < 0.9 else [0, 1.0, 0])
    t1 /= np.linalg.norm(t1)
    t2 = np.cross(n, t1)
    M, total = np.zeros((2, 2)), 0.0
    for u in np.unique(F[(F == i).any(axis=1)]):
        if u == i:
            continue
        w = area[((F == i).any(axis=1)) & ((F == u).any(axis=1))].sum()
        d = V[u] - V[i]
        t = np.array([d @ t1, d @ t2])
        kappa = -2 * (d @ n) / (d @ d)
        M += w * kappa * np.outer(t, t) / (t @ t)
        total += w
    l1, l2 = np.linalg.eigvalsh(M / total)
    return 3 * l1 - l2, 3 * l2 - l1


def test_agrees_with_the_definition_vertex_by_vertex():
    """The vectorised estimator (each face adds the terms of its corners' two edges, weighted by
    its area) equals the per-vertex definition over unique neighbours (1e-12; measured 1e-15), on
    a noisy closed mesh and an open cap, boundary vertices included."""
    rng = np.random.default_rng(4)
    s = curvlib.shapes.icosphere(2)
    cap = curvlib.shapes.spherical_cap(3)
    for V, F in [(s.V * (1 + 0.05 * rng.uniform(-1, 1, (len(s.V), 1))), s.F), (cap.V, cap.F)]:
        c = curvlib.taubin_curvature(V, F)
        N = curvlib.vertex_normals(V, F, "area")
        for i in rng.choice(len(V), 12, replace=False):
            np.testing.assert_allclose([c.kmin[i], c.kmax[i]], _taubin_at(V, F, N, i), rtol=1e-12, atol=1e-12)
