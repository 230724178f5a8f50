"""Tests of curvlib.rusinkiewicz_curvature (Rusinkiewicz 2004, §5.7.1; errata 5-8)."""

import numpy as np
import pytest

import curvlib
from curvlib._areas import corner_area_array

from ._curvature_meshes import awkward_meshes, check_cylinder, check_frames, measured_order


def test_sphere_exact_with_max_normals():
    # Max's normals are exact on a mesh inscribed in a sphere, and then so are
    # the normal differences, for every face: the estimate is exact to rounding
    s = curvlib.shapes.icosphere(3, radius=2.0)
    c = curvlib.rusinkiewicz_curvature(s.V, s.F)
    np.testing.assert_allclose(c.kmin, 0.5, rtol=1e-12)
    np.testing.assert_allclose(c.kmax, 0.5, rtol=1e-12)
    np.testing.assert_allclose(c.K, 0.25, rtol=1e-12)
    check_frames(c, curvlib.vertex_normals(s.V, s.F, "max"))


def test_typeset_equations_give_the_wrong_face_forms():
    # errata 5: with the typeset second components the faces of a sphere of radius 2 see no
    # turning of the normal along B: eigenvalues about (0, 0.5) instead of (0.5, 0.5) (the
    # vertex averages, about (0.175, 0.325), are in test_reference_tensor)
    s = curvlib.shapes.icosphere(4, radius=2.0)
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
    C = corner_area_array(V, np.array([[0, 1, 2]]), "voronoi")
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
    with pytest.raises(curvlib.MeshError, match="unknown area 'cell'; choose one of mixed, barycentric, circumcentric, voronoi"):
        curvlib.rusinkiewicz_curvature(s.V, s.F, area="cell")
    with pytest.raises(curvlib.MeshError, match=r"normals must have shape \(42, 3\)"):
        curvlib.rusinkiewicz_curvature(s.V, s.F, normals=s.N[:3])


# --- the blocked implementation (curvlib._rusink_core) against the plain formulas -------------

@pytest.mark.parametrize("block", [pytest.param(1, marks=pytest.mark.slow), 7, 64])  # BLOCK = 1: ~14 s loaded
def test_block_size_does_not_matter(monkeypatch, block):
    from curvlib import _rusink_core

    meshes = list(awkward_meshes())
    before = [curvlib.rusinkiewicz_curvature(V, F) for _, V, F in meshes]
    nc_before = [curvlib.normal_cycle_curvature(V, F) for _, V, F in meshes]
    monkeypatch.setattr(_rusink_core, "BLOCK", block)
    for (_, V, F), b, nb in zip(meshes, before, nc_before):
        for x, y in zip(curvlib.rusinkiewicz_curvature(V, F), b):
            np.testing.assert_array_equal(x, y)
        for x, y in zip(curvlib.normal_cycle_curvature(V, F), nb):
            np.testing.assert_array_equal(x, y)


def test_eig_sym2_closed_form():
    from curvlib._tensor_frames import eig_sym2

    rng = np.random.default_rng(5)
    a, b, c = rng.normal(size=(3, 2000)) * 10.0 ** rng.uniform(-6, 6, (3, 2000))
    b[:100] = 0.0
    a[50:150] = c[50:150]
    b[200:210], a[200:210] = 1e200, 3e199      # the squares overflow: hypot
    b[210:220], a[210:220] = 1e-200, c[210:220]
    lmin, lmax, cs, sn = eig_sym2(a, b, c)
    M = np.stack([np.stack([a, b], -1), np.stack([b, c], -1)], -2)
    w = np.linalg.eigvalsh(M)
    scale = np.abs(a) + np.abs(b) + np.abs(c)
    assert np.all(np.abs(lmin - w[:, 0]) <= 1e-15 * scale) and np.all(np.abs(lmax - w[:, 1]) <= 1e-15 * scale)
    np.testing.assert_allclose(cs * cs + sn * sn, 1, atol=1e-15)
    # (cs, sn) is the eigenvector of lmax: M v = lmax v
    r = np.stack([a * cs + b * sn - lmax * cs, b * cs + c * sn - lmax * sn], -1)
    assert np.all(np.abs(r).max(axis=1) <= 1e-14 * scale)
    umb = (b == 0) & (a == c)
    assert umb.sum() >= 50 and np.all(cs[umb] == 1) and np.all(sn[umb] == 0)


def test_tangent_frames_columns():
    from curvlib._tensor_frames import tangent_frames

    rng = np.random.default_rng(6)
    N = rng.normal(size=(500, 3))
    N /= np.linalg.norm(N, axis=1)[:, None]
    N[:3] = 0.0
    N[3:6] = np.eye(3)
    N[6] = [0.5, 0.5, np.sqrt(0.5)]               # a tie: the first least-aligned axis
    N[7] = [-0.5, np.sqrt(0.5), 0.5]
    T1, T2 = tangent_frames(N)
    assert (T1[:3] == 0).all() and (T2[:3] == 0).all()
    # T1: the coordinate axis least aligned with n (np.argmin of |n|) minus its normal part
    A = np.eye(3)[np.argmin(np.abs(N), axis=1)]
    T = A - np.einsum("ij,ij->i", A, N)[:, None] * N
    np.testing.assert_allclose(T1[3:], T[3:] / np.linalg.norm(T[3:], axis=1)[:, None], atol=1e-15)
    np.testing.assert_allclose(np.cross(T1[3:], T2[3:]), N[3:], atol=1e-15)
