"""Tests of curvlib.quadric_curvature (height-function fit)."""

import numpy as np
import pytest

import curvlib

from ._curvature_meshes import check_cylinder, check_frames, measured_order


def test_sphere_converges_second_order():
    errors = []
    for level in (2, 3, 4):
        s = curvlib.shapes.icosphere(level, radius=2.0)
        c = curvlib.quadric_curvature(s.V, s.F)
        errors.append(max(np.abs(c.kmin - 0.5).max(), np.abs(c.kmax - 0.5).max()))
        check_frames(c, curvlib.vertex_normals(s.V, s.F, "angle"))
    # halving h divides the error by ~4 (measured 4.2 and 3.9)
    assert errors[0] / errors[1] > 3.3 and errors[1] / errors[2] > 3.3, errors


def test_exact_on_a_quadric_graph():
    # z = 0.3 x^2 - 0.2 y^2 is in the fitted family: exact at the origin
    x, y = np.meshgrid(np.linspace(-1, 1, 9), np.linspace(-1, 1, 9), indexing="ij")
    V = np.c_[x.ravel(), y.ravel(), (0.3 * x * x - 0.2 * y * y).ravel()]
    F = curvlib.shapes.grid_faces(9, 9, periodic_u=False, periodic_v=False)
    N = np.zeros_like(V)
    N[:, 2] = 1.0
    c = curvlib.quadric_curvature(V, F, normals=N)
    o = 40   # the origin
    # graph with upward normal: II = -Hess in curvlib's sign
    np.testing.assert_allclose([c.kmin[o], c.kmax[o]], [-0.6, 0.4], atol=1e-12)
    np.testing.assert_allclose(np.abs(c.dmax[o]), [0, 1, 0], atol=1e-12)


def test_cylinder():
    check_cylinder(curvlib.quadric_curvature, atol=0.01, dir_tol=1e-6)


@pytest.mark.parametrize("name", ["torus", "paraboloid"])
def test_second_order_convergence(name):
    # measured 2.10 (torus), 1.96 (paraboloid)
    p, errors = measured_order(curvlib.quadric_curvature, name)
    assert p > 1.7, (p, errors)


def test_rings_option_and_small_neighbourhoods():
    # a tetrahedron: every vertex has 3 neighbours, < 6 at any ring: NaN, documented
    V = np.array([[1.0, 1, 1], [1, -1, -1], [-1, 1, -1], [-1, -1, 1]])
    F = np.array([[0, 1, 2], [0, 3, 1], [0, 2, 3], [1, 3, 2]])
    c = curvlib.quadric_curvature(V, F)
    assert np.isnan(c.kmin).all() and np.isnan(c.dmax).all()
    # an icosahedron's 1-ring has 5 neighbours: grown to the 2-ring (11), finite
    s = curvlib.shapes.icosphere(0)
    c = curvlib.quadric_curvature(s.V, s.F, rings=1)
    assert np.isfinite(c.kmin).all()
    s = curvlib.shapes.icosphere(3)
    assert np.abs(curvlib.quadric_curvature(s.V, s.F, rings=3).H - 1).max() < 0.05


def test_errors():
    s = curvlib.shapes.icosphere(1)
    for bad in (0, 1.5, True):
        with pytest.raises(curvlib.MeshError, match="rings must be a positive integer"):
            curvlib.quadric_curvature(s.V, s.F, rings=bad)
