"""Small meshes for the tests of the discrete core (normals, Laplacian, mean curvature, I/O)."""

import numpy as np
import pytest

import curvlib
from curvlib.shapes import grid_faces


def tetrahedron():
    """Regular tetrahedron inscribed in [-1, 1]^3, outward faces; edge length 2 sqrt(2)."""
    V = np.array([[1.0, 1, 1], [1, -1, -1], [-1, 1, -1], [-1, -1, 1]])
    F = np.array([[0, 1, 2], [0, 3, 1], [0, 2, 3], [1, 3, 2]])
    return V, F


def flat_patch(rng, n=7):
    """An n x n grid in z = 0 with jittered interior vertices, normals +z (H = 0)."""
    x, y = np.meshgrid(np.linspace(0, 1, n), np.linspace(0, 1, n), indexing="ij")
    V = np.stack([x, y, np.zeros_like(x)], axis=2).reshape(-1, 3)
    interior = (x.ravel() > 0) & (x.ravel() < 1) & (y.ravel() > 0) & (y.ravel() < 1)
    V[interior, :2] += rng.uniform(-0.2, 0.2, (interior.sum(), 2)) / (n - 1)
    return V, grid_faces(n, n, periodic_u=False, periodic_v=False)


def bumpy_sphere(rng, level=2, amplitude=0.1):
    """An icosphere with random radial noise: closed, outward, irregular (some obtuse angles)."""
    s = curvlib.shapes.icosphere(level)
    return s.V * (1 + amplitude * rng.uniform(-1, 1, (len(s.V), 1))), s.F


def random_rotation(rng):
    Q, R = np.linalg.qr(rng.normal(size=(3, 3)))
    Q = Q * np.sign(np.diag(R))
    return Q if np.linalg.det(Q) > 0 else -Q


@pytest.fixture(name="rng")
def rng_fixture():
    """A seeded generator (the tests' own, so they do not depend on conftest).

    Import it as ``rng_fixture``: pytest knows it as ``rng``, and a test's ``rng`` argument
    then does not shadow an imported name."""
    return np.random.default_rng(5)
