"""mass_matrix: lumped kinds equal vertex_areas, the full P1 matrix integrates products exactly."""

import numpy as np
import pytest

import curvlib
from ._discrete_meshes import bumpy_sphere, rng_fixture, tetrahedron  # noqa: F401 (fixture)


@pytest.mark.parametrize("kind", curvlib.VERTEX_AREA_KINDS)
def test_lumped_kinds_are_the_vertex_areas(rng, kind):
    V, F = bumpy_sphere(rng)
    M = curvlib.mass_matrix(V, F, kind)
    assert M.format == "csr" and M.nnz <= len(V)
    np.testing.assert_array_equal(M.diagonal(), curvlib.vertex_areas(V, F, kind))


def test_full_one_triangle_by_hand():
    V = np.array([[0.0, 0, 0], [2, 0, 0], [0, 3, 0]])  # area 3
    M = curvlib.mass_matrix(V, [[0, 1, 2]], "full").toarray()
    np.testing.assert_allclose(M, 3 * (np.ones((3, 3)) + np.eye(3)) / 12, rtol=1e-15)


def test_full_integrates_linear_functions_exactly(rng):
    V, F = bumpy_sphere(rng)
    M = curvlib.mass_matrix(V, F, "full")
    assert abs(M - M.T).max() == 0
    total = curvlib.face_areas(V, F).sum()
    one = np.ones(len(V))
    np.testing.assert_allclose(one @ M @ one, total, rtol=1e-13)
    # int x^2 dA over the piecewise-linear surface with x interpolated linearly: per face A/6 (sum x_i^2 + sum_{i<j} x_i x_j)
    x = V[:, 0]
    P = x[F]
    exact = (curvlib.face_areas(V, F) / 6 * ((P**2).sum(1) + P[:, 0] * P[:, 1] + P[:, 1] * P[:, 2] + P[:, 2] * P[:, 0])).sum()
    np.testing.assert_allclose(x @ M @ x, exact, rtol=1e-13)
    # positive definite on a closed mesh (measured smallest eigenvalue ~ 2e-4 here)
    assert np.linalg.eigvalsh(M.toarray()).min() > 0


def test_unknown_kind_is_named():
    with pytest.raises(curvlib.MeshError, match=r"unknown mass matrix kind 'voronoi'; choose one of mixed, barycentric, circumcentric, full"):
        curvlib.mass_matrix(*tetrahedron(), kind="voronoi")


def test_degenerate_and_unreferenced_give_zero_rows():
    V = np.array([[0.0, 0, 0], [1, 0, 0], [2, 0, 0], [5, 5, 5]])
    for kind in curvlib.MASS_MATRIX_KINDS:
        M = curvlib.mass_matrix(V, [[0, 1, 2]], kind)
        assert M.shape == (4, 4) and np.isfinite(M.data).all() and abs(M).sum() == 0
