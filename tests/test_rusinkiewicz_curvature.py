"""Tests of curvlib.rusinkiewicz_curvature (Rusinkiewicz 2004, §5.7.1; errata 5-8)."""

import numpy as np
import pytest

import curvlib
from curvlib.rusinkiewicz_curvature import _voronoi_corner_areas

from ._curvature_meshes import check_cylinder, check_frames, measured_order


def test_sphere_exact_with_max_normals():
    # Max's normals are exact on a mesh inscribed in a sphere, and then so are
    # the normal differences, for every face: the estimate is exact to rounding
    s = curvlib.shapes.icosphere(3, radius=2.0)
    c = curvlib.rusinkiewicz_curvature(s.V, s.F)
    np.testing.assert_allclose(c.kmin, 0.5, rtol=1e-12)
    np.testing.assert_allclose(c.kmax, 0.5, rtol=1e-12)
    np.testing.assert_allclose(c.K, 0.25, rtol=1e-12)
    check_frames(c, curvlib.vertex_normals(s.V, s.F, "max"))


def test_typeset_equations_give_the_wrong_sphere():
    # errata 5: with the typeset second components the sphere of radius 2
    # gives about (0.175, 0.325) instead of (0.5, 0.5)
    s = curvlib.shapes.icosphere(4, radius=2.0)
    c = curvlib.rusinkiewicz_curvature(s.V, s.F, _typeset=True)
    assert abs(c.kmin.mean() - 0.175) < 0.005 and abs(c.kmax.mean() - 0.325) < 0.005
    II = curvlib.face_second_fundamental_forms(s.V, s.F, _typeset=True).II
    assert np.abs(np.linalg.eigvalsh(II).mean(axis=0) - [0.0, 0.5]).max() < 0.01


def test_cylinder():
    check_cylinder(curvlib.rusinkiewicz_curvature, atol=1e-10, dir_tol=1e-10)


@pytest.mark.parametrize("name", ["torus", "paraboloid"])
def test_second_order_convergence(name):
    # measured: torus 1.99, paraboloid 1.85 (errors 1.1e-1 .. 1.4e-2); the margin
    # 0.25 absorbs the pre-asymptotic range of the coarsest mesh
    p, errors = measured_order(curvlib.rusinkiewicz_curvature, name)
    assert p > 1.6, (p, errors)
    assert errors[-1] < 0.02


@pytest.mark.parametrize("area", ["mixed", "voronoi", "barycentric"])
def test_corner_area_options(area):
    s = curvlib.shapes.icosphere(2, radius=3.0)
    c = curvlib.rusinkiewicz_curvature(s.V, s.F, area=area)
    np.testing.assert_allclose(c.H, 1 / 3, rtol=1e-12)


def test_voronoi_corner_areas_sum_to_area_and_differ_from_meyer_on_obtuse():
    V = np.array([[0.0, 0, 0], [4, 0, 0], [2, 1, 0]])   # obtuse at vertex 2
    C = _voronoi_corner_areas(V, np.array([[0, 1, 2]]))
    np.testing.assert_allclose(C.sum(), 2.0)
    # acute corners: l^2 tan(theta) / 8 of the adjacent edge (5 * 0.5 / 8)
    np.testing.assert_allclose(C[0], [0.3125, 0.3125, 1.375])
    assert not np.allclose(C, curvlib.corner_areas(V, [[0, 1, 2]]))


def test_exact_normals_option():
    m = curvlib.shapes.torus(1.0, 0.4, n_major=48, n_minor=24)
    c = curvlib.rusinkiewicz_curvature(m.V, m.F, normals=m.N)
    assert np.abs(c.kmax - m.kmax).max() < 0.05
    check_frames(c, m.N)


def test_errors():
    s = curvlib.shapes.icosphere(1)
    with pytest.raises(curvlib.MeshError, match="unknown corner area 'cell'; choose one of mixed, voronoi, barycentric"):
        curvlib.rusinkiewicz_curvature(s.V, s.F, area="cell")
    with pytest.raises(curvlib.MeshError, match=r"normals must have shape \(42, 3\)"):
        curvlib.rusinkiewicz_curvature(s.V, s.F, normals=s.N[:3])
