"""Tests of curvlib.corrected_curvature (interpolated corrected curvature measures)."""

import sys

import numpy as np
import pytest

import curvlib

from ._curvature_meshes import check_cylinder, check_frames, measured_order


def test_sphere_exact_normals():
    s = curvlib.shapes.icosphere(3, radius=2.0)
    c = curvlib.corrected_curvature(s.V, s.F, normals=s.N)
    np.testing.assert_allclose(c.H, 0.5, rtol=1e-12)        # mu1 = 2 mu0 / R exactly
    np.testing.assert_allclose(c.K, 0.25, rtol=2e-3)
    np.testing.assert_allclose([c.kmin, c.kmax], 0.5, rtol=0.01)
    check_frames(c, s.N)


def test_total_gaussian_measure_converges_to_4_pi():
    # sum of mu2 = sum of the planar triangles' "areas" u0.(u1 x u2)/2 of the Gauss
    # image: it tends to 4 pi, second order (ratio ~4 per level)
    mod = sys.modules["curvlib.corrected_curvature"]     # the module (the name is the function)
    gaps = []
    for level in (2, 3, 4):
        s = curvlib.shapes.icosphere(level)
        gaps.append(4 * np.pi - mod._face_measures(s.V, s.F, s.N)[2].sum())
    assert gaps[0] / gaps[1] > 3.5 and gaps[1] / gaps[2] > 3.5 and 0 < gaps[2] < 0.03, gaps


def test_cylinder():
    check_cylinder(curvlib.corrected_curvature, atol=0.01, dir_tol=1e-10)


@pytest.mark.parametrize("name", ["torus", "paraboloid"])
def test_second_order_convergence(name):
    # measured 1.98 (torus), 1.84 (paraboloid)
    p, errors = measured_order(curvlib.corrected_curvature, name)
    assert p > 1.6, (p, errors)


def test_hk_option():
    s = curvlib.shapes.icosphere(3, radius=2.0)
    c = curvlib.corrected_curvature(s.V, s.F, hk="tensor")
    np.testing.assert_allclose(c.K, c.kmin * c.kmax)
    np.testing.assert_allclose(c.H, (c.kmin + c.kmax) / 2)
    with pytest.raises(curvlib.MeshError, match="unknown hk 'both'; choose one of measures, tensor"):
        curvlib.corrected_curvature(s.V, s.F, hk="both")
