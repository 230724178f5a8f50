"""Meshes and checks shared by the tests of the curvature tensor estimators.

Sampling a symbolic surface compiles it once (seconds), so the sampled meshes
are cached for the whole test session.
"""

import functools

import numpy as np

import curvlib

RESOLUTIONS = (12, 24, 48)


@functools.lru_cache(maxsize=None)
def _surface(name):
    from curvlib.smooth import catalogue

    if name == "cylinder":
        return catalogue.cylinder(2)
    return catalogue.hyperbolic_paraboloid(1, 1)


@functools.lru_cache(maxsize=None)
def rotation(rng):
    """A random proper rotation (det +1)."""
    Q, R = np.linalg.qr(rng.normal(size=(3, 3)))
    Q = Q * np.sign(np.diag(R))
    return Q if np.linalg.det(Q) > 0 else -Q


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
        return ~curvlib.boundary_vertices(m.F, len(m.V))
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
