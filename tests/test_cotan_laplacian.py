"""cotan_laplacian and cotan_laplacian_intrinsic: entries, identities, awkward meshes."""

import numpy as np
import pytest
import scipy.sparse as sp

import curvlib
from ._discrete_meshes import bumpy_sphere, flat_patch, random_rotation, rng_fixture, tetrahedron  # noqa: F401 (fixture)


def _area(V, F):
    return curvlib.face_areas(V, F).sum()


def test_one_triangle_by_hand():
    # 3-4-5 right triangle: cot(90) = 0, cot at (3,0,0) = 3/4, cot at (0,4,0) = 4/3
    V = np.array([[0.0, 0, 0], [3, 0, 0], [0, 4, 0]])
    L = curvlib.cotan_laplacian(V, [[0, 1, 2]]).toarray()
    # edge 0-1 is opposite vertex 2 (cot 4/3... angle at (0,4,0) is atan(3/4): cot = 4/3)
    expected = np.array([[0, 2 / 3, 3 / 8], [2 / 3, 0, 0], [3 / 8, 0, 0]])
    expected -= np.diag(expected.sum(axis=1))
    np.testing.assert_allclose(L, expected, rtol=1e-14, atol=1e-15)


def test_tetrahedron_equal_weights():
    V, F = tetrahedron()  # every angle 60 degrees, each edge in two faces: (cot 60 + cot 60) / 2 = 1/sqrt 3
    L = curvlib.cotan_laplacian(V, F).toarray()
    expected = (np.ones((4, 4)) - 4 * np.eye(4)) / np.sqrt(3)
    np.testing.assert_allclose(L, expected, rtol=1e-14)


def test_identities_on_an_irregular_closed_mesh(rng):
    V, F = bumpy_sphere(rng)
    L = curvlib.cotan_laplacian(V, F)
    assert sp.issparse(L) and L.format == "csr" and L.shape == (len(V), len(V))
    assert abs(L - L.T).max() == 0                     # exactly symmetric by construction
    # null space: measured |L 1| = 2e-16 relative to the largest diagonal entry
    assert np.abs(L @ np.ones(len(V))).max() <= 1e-13 * abs(L.diagonal()).max()
    # negative semi-definite: the largest eigenvalue is 0 (the constants), up to rounding
    lam = np.linalg.eigvalsh(L.toarray())
    assert lam.max() <= 1e-12 * abs(lam).max()
    assert np.sum(lam > -1e-12 * abs(lam).max()) == 1    # connected: one zero eigenvalue


def test_minus_LV_is_the_gradient_of_total_area(rng):
    V, F = bumpy_sphere(rng, level=1, amplitude=0.2)
    G = -(curvlib.cotan_laplacian(V, F) @ V)
    # central differences, step 1e-6: truncation O(h^2 |d^3 A|) ~ 1e-12, rounding eps |A| / h ~ 1e-9
    h = 1e-6
    FD = np.zeros_like(V)
    for i in range(len(V)):  # finite differences of a test oracle, not library code
        for k in range(3):
            Vp, Vm = V.copy(), V.copy()
            Vp[i, k] += h
            Vm[i, k] -= h
            FD[i, k] = (_area(Vp, F) - _area(Vm, F)) / (2 * h)
    # measured max difference 1.5e-9 against |G| ~ 1 (the rounding term dominates)
    np.testing.assert_allclose(G, FD, atol=1e-8)


def test_intrinsic_equals_extrinsic_and_is_isometry_invariant(rng):
    V, F = bumpy_sphere(rng)
    L = curvlib.cotan_laplacian(V, F)
    Li = curvlib.cotan_laplacian_intrinsic(curvlib.edge_lengths(V, F, squared=True), F, n=len(V))
    assert abs(L - Li).max() <= 1e-13 * abs(L).max()   # positions vs Heron cotangents: measured 3e-16
    Q = random_rotation(rng)
    L2 = curvlib.cotan_laplacian(V @ Q.T + 1.0, F)
    assert abs(L - L2).max() <= 1e-12 * abs(L).max()   # only edge lengths matter; measured 5e-16


def test_scale_invariance():
    s = curvlib.shapes.icosphere(2)
    L = curvlib.cotan_laplacian(s.V, s.F)
    for scale in (1e-8, 1e8):   # cotangents have no unit
        assert abs(curvlib.cotan_laplacian(scale * s.V, s.F) - L).max() <= 1e-12 * abs(L).max()


def test_flat_patch_reproduces_linear_functions(rng):
    V, F = flat_patch(rng)
    L = curvlib.cotan_laplacian(V, F)
    interior = ~curvlib.boundary_vertices(F, len(V))
    # the cotan Laplacian is exact for linear functions at interior vertices: L x = 0 there
    np.testing.assert_allclose((L @ V)[interior], 0, atol=1e-14)


def test_degenerate_faces_are_skipped():
    V = np.array([[0.0, 0, 0], [1, 0, 0], [0, 1, 0], [2, 0, 0], [0, 1, 0]])
    good = [[0, 1, 2]]
    bad = [[0, 1, 3], [0, 2, 4]]       # collinear; zero-length edge 2-4
    for s in (1.0, 1e-8, 1e8):
        L = curvlib.cotan_laplacian(s * V, good + bad)
        assert np.isfinite(L.data).all()
        expected = curvlib.cotan_laplacian(s * V, good)
        assert abs(L - expected).max() <= 1e-12 * abs(expected).max()


def test_unreferenced_vertices_give_zero_rows():
    V = np.array([[0.0, 0, 0], [1, 0, 0], [0, 1, 0], [9, 9, 9]])
    L = curvlib.cotan_laplacian(V, [[0, 1, 2]])
    assert L.shape == (4, 4) and abs(L[3]).sum() == 0 and abs(L[:, 3]).sum() == 0


def test_duplicate_faces_count_twice_like_the_area():
    V = np.array([[0.0, 0, 0], [1, 0, 0], [0, 1, 0]])
    L1 = curvlib.cotan_laplacian(V, [[0, 1, 2]])
    L2 = curvlib.cotan_laplacian(V, [[0, 1, 2], [0, 1, 2]])
    assert abs(L2 - 2 * L1).max() == 0


def test_non_manifold_edge_sums_all_faces():
    # three triangles on edge 0-1 (a "book" with three pages): the area gradient is still -L V
    V = np.array([[0.0, 0, 0], [1, 0, 0], [0.5, 1, 0], [0.5, -0.5, 0.8], [0.5, -0.5, -0.9]])
    F = np.array([[0, 1, 2], [1, 0, 3], [1, 0, 4]])
    L = curvlib.cotan_laplacian(V, F).toarray()
    cot = lambda a, b: a @ b / np.linalg.norm(np.cross(a, b))  # noqa: E731
    expected = sum(cot(V[0] - V[k], V[1] - V[k]) for k in (2, 3, 4)) / 2
    np.testing.assert_allclose(L[0, 1], expected, rtol=1e-14)


def test_intrinsic_errors_name_the_problem():
    F = [[0, 1, 2]]
    with pytest.raises(curvlib.MeshError, match=r"l_sq must have the shape of F, \(1, 3\); got \(1, 2\)"):
        curvlib.cotan_laplacian_intrinsic([[1.0, 1.0]], F)
    with pytest.raises(curvlib.MeshError, match=r"finite non-negative squared lengths; faces 1 do not"):
        curvlib.cotan_laplacian_intrinsic([[1.0, 1, 1], [1, -1, 1]], [[0, 1, 2], [0, 2, 3]])
    with pytest.raises(curvlib.MeshError, match=r"triangle inequality in 1 face\(s\): \[0\]"):
        curvlib.cotan_laplacian_intrinsic([[100.0, 1, 1]], F)
    with pytest.raises(curvlib.MeshError, match=r"F has vertex indices outside 0..1"):
        curvlib.cotan_laplacian_intrinsic([[1.0, 1, 1]], F, n=2)
    with pytest.raises(curvlib.MeshError, match=r"F must be an \(m, 3\) integer array"):
        curvlib.cotan_laplacian_intrinsic([[1.0, 1, 1]], [[0.0, 1, 2]])
