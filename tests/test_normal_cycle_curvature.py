"""Tests of curvlib.normal_cycle_curvature (Cohen-Steiner & Morvan 2003)."""

import numpy as np
import pytest

import curvlib

from ._curvature_meshes import check_cylinder, check_frames, measured_order


def test_sphere():
    s = curvlib.shapes.icosphere(4, radius=2.0)
    c = curvlib.normal_cycle_curvature(s.V, s.F)
    np.testing.assert_allclose([c.kmin, c.kmax], 0.5, rtol=0.03)
    check_frames(c, curvlib.vertex_normals(s.V, s.F))


def test_cylinder_directions_are_swapped_right():
    # the bending edges run along the axis, yet dmin must be the axis
    check_cylinder(curvlib.normal_cycle_curvature, atol=0.01, dir_tol=1e-10)


def test_trace_is_the_dihedral_mean_curvature():
    # tr(T) = sum beta l / |B| over the one-ring star = 2 H_dihedral * (A_mixed / (A_star / 3))
    s = curvlib.shapes.icosphere(3, radius=2.0)
    c = curvlib.normal_cycle_curvature(s.V, s.F, rings=1)
    Hd = curvlib.mean_curvature(s.V, s.F, method="dihedral", integrated=True)
    star = np.bincount(s.F.ravel(), weights=np.repeat(curvlib.face_areas(s.V, s.F), 3))
    # edges at the vertex count fully (4 Hd = sum l beta), rim edges by half: compare the totals
    assert abs((c.H * star).sum() / 3 - Hd.sum() * 2 / 2) / Hd.sum() < 0.05


@pytest.mark.parametrize("name", ["torus", "paraboloid"])
def test_convergence(name):
    # measured 1.76 (torus), 1.75 (paraboloid) on regular grids
    p, errors = measured_order(curvlib.normal_cycle_curvature, name)
    assert p > 1.5, (p, errors)


def test_rings():
    s = curvlib.shapes.icosphere(3)
    c1 = curvlib.normal_cycle_curvature(s.V, s.F, rings=1)
    c3 = curvlib.normal_cycle_curvature(s.V, s.F, rings=3)
    assert np.abs(c1.H - 1).max() < 0.1 and np.abs(c3.H - 1).max() < 0.1
