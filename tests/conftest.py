"""Small hand-checkable meshes shared by the tests.

Each fixture returns ``(V, F)`` as float64 / int64 arrays, outward (or +z)
oriented, with the hand-computable facts the tests rely on in its docstring.
"""

import numpy as np
import pytest

from curvlib.shapes import grid_faces

from . import _discrete_meshes


@pytest.fixture
def rng():
    """A seeded generator, so that every "random" test is reproducible."""
    return np.random.default_rng(20240501)


@pytest.fixture
def tetrahedron():
    """Regular tetrahedron inscribed in the cube [-1, 1]^3, outward faces.

    Every corner angle is pi/3, so every vertex has defect 2 pi - 3 pi/3 = pi.
    """
    return _discrete_meshes.tetrahedron()


@pytest.fixture
def cube_corner():
    """The three unit squares of the cube [0, 1]^3 that meet at the origin (an open disk).

    Vertex 0 (the corner) is interior with six 45-degree angles: defect pi/2.
    The other six vertices form the boundary hexagon. Normals point out of
    the cube (-x, -y, -z). chi = 7 - 12 + 6 = 1.
    """
    V = np.array([[0.0, 0, 0],
                  [1, 0, 0], [1, 1, 0], [0, 1, 0], [0, 1, 1], [0, 0, 1], [1, 0, 1]])
    F = np.array([[0, 2, 1], [0, 3, 2],    # z = 0, normal -z
                  [0, 4, 3], [0, 5, 4],    # x = 0, normal -x
                  [0, 6, 5], [0, 1, 6]])   # y = 0, normal -y
    return V, F


@pytest.fixture
def flat_fan():
    """A regular hexagon of six equilateral triangles around vertex 0, in z = 0, normals +z.

    Interior vertex 0: defect 0. Boundary vertices 1..6 (counter-clockwise):
    two 60-degree angles each, so a turning angle of pi - 2 pi/3 = pi/3.
    """
    phi = np.arange(6) * np.pi / 3
    V = np.vstack([[0.0, 0, 0], np.c_[np.cos(phi), np.sin(phi), np.zeros(6)]])
    F = np.array([[0, i, i % 6 + 1] for i in range(1, 7)])
    return V, F


@pytest.fixture
def annulus():
    """A flat ring 1 <= |x| <= 2 in z = 0 (3 radii x 24 angles), normals +z.

    Vertex ``i * 24 + j`` has radius ``1 + i/2`` and angle ``2 pi j / 24``.
    Two boundary curves, chi = 0; the outer curve turns by +2 pi, the inner by -2 pi.
    """
    n_r, n_phi = 3, 24
    r = np.linspace(1.0, 2.0, n_r)
    phi = 2 * np.pi * np.arange(n_phi) / n_phi
    Rr, P = np.meshgrid(r, phi, indexing="ij")
    V = np.stack([Rr * np.cos(P), Rr * np.sin(P), np.zeros_like(P)], axis=2).reshape(-1, 3)
    F = grid_faces(n_r, n_phi, periodic_u=False, periodic_v=True)  # u = radius, v = angle: normal e_r x e_phi = +z
    return V, F
