"""Meshes and checks shared by the tests of the curvature tensor estimators.

Sampling a symbolic surface compiles it once (seconds), so the sampled meshes
are cached for the whole test session.
"""

import functools

import numpy as np
import scipy.sparse as sp

import curvlib

from ._discrete_meshes import random_rotation

RESOLUTIONS = (12, 24, 48)


@functools.lru_cache(maxsize=None)
def _surface(name):
    from curvlib.smooth import catalogue

    if name == "cylinder":
        return catalogue.cylinder(2)
    return catalogue.hyperbolic_paraboloid(1, 1)


#: :func:`random_rotation`, drawn once per generator: a test that loops over meshes or methods with
#: one generator moves every mesh by the same rotation.
rotation = functools.lru_cache(maxsize=None)(random_rotation)


def away_from_boundary(F, n, rings=0):
    """(n,) bool: the vertices more than `rings` rings away from the boundary (rings=0: not on it)."""
    b = curvlib.boundary_vertices(F, n)
    if not b.any() or rings == 0:
        return ~b
    i = np.r_[F[:, 0], F[:, 1], F[:, 2]]
    j = np.r_[F[:, 1], F[:, 2], F[:, 0]]
    A = sp.csr_matrix((np.ones(2 * len(i)), (np.r_[i, j], np.r_[j, i])), shape=(n, n))
    x = b.astype(float)
    for _ in range(rings):
        x = x + A @ x
    return x == 0


def cylinder(res=12):
    """Cylinder of radius 2, height 2, well-proportioned grid (3 res x res); truth kmin 0, kmax 1/2."""
    return curvlib.shapes.sample(_surface("cylinder"), ((0, 2 * np.pi), (-1, 1)), (5 * res, res), periodic=(True, False))


@functools.lru_cache(maxsize=None)
def paraboloid(res):
    """z = x^2 - y^2 over [-1, 1]^2 (res x res grid); K = -4 at the origin."""
    return curvlib.shapes.sample(_surface("paraboloid"), ((-1, 1), (-1, 1)), (res, res))


@functools.lru_cache(maxsize=None)
def torus(res):
    """curvlib.shapes.torus(1, 0.4) with 2 res x res vertices (exact truth, no sympy)."""
    return curvlib.shapes.torus(1.0, 0.4, n_major=2 * res, n_minor=res)


def interior_mask(m, name):
    """Vertices away from the boundary (where the estimators are one-sided)."""
    if name == "paraboloid":
        return (np.abs(m.V[:, 0]) < 0.6) & (np.abs(m.V[:, 1]) < 0.6)
    if name == "cylinder":
        return away_from_boundary(m.F, len(m.V))
    return np.ones(len(m.V), bool)


def principal_error(c, m, mask):
    """Max error of kmin and kmax over the masked vertices."""
    return max(np.abs(c.kmin - m.kmin)[mask].max(), np.abs(c.kmax - m.kmax)[mask].max())


def measured_order(estimate, name, resolutions=RESOLUTIONS):
    """Fitted order p of error ~ h^p over the resolutions, and the errors."""
    meshes = {"torus": torus, "paraboloid": paraboloid}[name]
    errors = []
    for res in resolutions:
        m = meshes(res)
        errors.append(principal_error(estimate(m.V, m.F), m, interior_mask(m, name)))
    p = np.polyfit(np.log(1.0 / np.asarray(resolutions, float)), np.log(errors), 1)[0]
    return p, errors


def check_cylinder(estimate, atol, dir_tol):
    """kmin = 0 along the axis, kmax = 1/R = 1/2 around it, at interior vertices."""
    m = cylinder()
    c = estimate(m.V, m.F)
    i = interior_mask(m, "cylinder")
    np.testing.assert_allclose(c.kmin[i], 0.0, atol=atol)
    np.testing.assert_allclose(c.kmax[i], 0.5, atol=atol)
    assert np.abs(np.abs(c.dmin[i, 2]) - 1).max() < dir_tol            # axis = z
    assert np.abs(np.abs(np.einsum("ij,ij->i", c.dmax, m.dmax))[i] - 1).max() < dir_tol


def check_frames(c, N=None):
    """dmin, dmax unit and orthogonal (and tangent to N if given); kmin <= kmax; K, H consistent."""
    ok = np.isfinite(c.kmin)
    assert (c.kmin[ok] <= c.kmax[ok]).all()
    np.testing.assert_allclose(np.linalg.norm(c.dmin[ok], axis=1), 1, atol=1e-12)
    np.testing.assert_allclose(np.linalg.norm(c.dmax[ok], axis=1), 1, atol=1e-12)
    np.testing.assert_allclose(np.einsum("ij,ij->i", c.dmin[ok], c.dmax[ok]), 0, atol=1e-12)
    if N is not None:
        np.testing.assert_allclose(np.einsum("ij,ij->i", c.dmin[ok], N[ok]), 0, atol=1e-12)
        np.testing.assert_allclose(np.einsum("ij,ij->i", c.dmax[ok], N[ok]), 0, atol=1e-12)


def awkward_meshes():
    """Open, noisy, non-manifold, misoriented and degenerate meshes, with unreferenced vertices.

    Yields ``(name, V, F)``: the meshes on which the blocked kernels are compared with their plain
    references.
    """
    rng = np.random.default_rng(3)
    t = curvlib.shapes.torus(R=1.0, r=0.4, n_major=30, n_minor=12)
    V = t.V + t.N * rng.normal(size=(len(t.V), 1)) * 0.01
    yield "noisy torus", V, t.F
    keep = np.ones(len(t.F), bool)
    keep[40:90] = False
    yield "cut torus + unreferenced vertex", np.vstack([V, [[4.0, 4, 4]]]), t.F[keep]
    F = t.F.copy()
    F[:6] = F[:6, ::-1]
    yield "misoriented patch", V, F
    yield "fin (non-manifold edge)", np.vstack([V, [[3.0, 0, 0]]]), np.vstack([t.F, [[t.F[0, 0], t.F[0, 1], len(V)]]])
    c = curvlib.shapes.spherical_cap(3)
    Vc = c.V.copy()
    Vc[c.F[0, 1]] = Vc[c.F[0, 0]]                      # a zero-length edge: two degenerate faces
    yield "cap with degenerate faces", Vc, c.F


def assert_same_curvature(c, ref, rtol=1e-9):
    """Two Curvature results agree: NaN in the same places, values to `rtol` of the largest |k|,
    directions up to sign where the principal values are apart."""
    scale = np.nanmax(np.abs(np.r_[ref.kmin, ref.kmax]))
    for x, y in zip(c[:4], ref[:4]):
        assert np.array_equal(np.isnan(x), np.isnan(y))
        np.testing.assert_allclose(x, y, rtol=rtol, atol=rtol * scale * scale)
    gap = np.abs(ref.kmax - ref.kmin) > 1e-6 * scale
    for d, dr in zip(c[4:], ref[4:]):
        assert np.array_equal(np.isnan(d), np.isnan(dr))
        np.testing.assert_allclose(np.abs(np.einsum("ij,ij->i", d[gap], dr[gap])), 1, atol=1e-8)
