"""mean_curvature: cotan and dihedral methods, exactness, convergence, invariants, awkward meshes."""

import numpy as np
import pytest

import curvlib
from ._discrete_meshes import bumpy_sphere, flat_patch, random_rotation, rng_fixture, tetrahedron  # noqa: F401 (fixture)

METHODS = curvlib.MEAN_CURVATURE_METHODS
EPS = np.finfo(float).eps


def test_tetrahedron_by_hand():
    V, F = tetrahedron()
    # cotan: -(L V)_i = 4 V_i / sqrt 3 and n_i = V_i / sqrt 3, so (-(L V)_i . n_i) / 2 = 2
    np.testing.assert_allclose(curvlib.mean_curvature(V, F, integrated=True), 2.0, rtol=1e-14)
    # dihedral: three edges of length 2 sqrt 2 with theta = pi - arccos(1/3), a quarter each
    expected = 3 * 2 * np.sqrt(2) * (np.pi - np.arccos(1 / 3)) / 4
    np.testing.assert_allclose(curvlib.mean_curvature(V, F, method="dihedral", integrated=True), expected, rtol=1e-14)
    # pointwise: divided by the mixed area (equilateral faces: a third of each), total area 4 * 2 sqrt 3
    np.testing.assert_allclose(curvlib.mean_curvature(V, F), 2.0 / (2 * np.sqrt(3)), rtol=1e-14)


@pytest.mark.parametrize("method", METHODS)
def test_flat_patch_is_zero_inside_and_on_the_boundary(rng, method):
    V, F = flat_patch(rng)
    np.testing.assert_allclose(curvlib.mean_curvature(V, F, method=method), 0, atol=1e-12)


@pytest.mark.parametrize("level", range(5))
def test_cotan_exact_on_icosphere_with_mixed_areas(level):
    R = 3.0
    s = curvlib.shapes.icosphere(level, R)
    H = curvlib.mean_curvature(s.V, s.F)
    # exact in exact arithmetic (non-obtuse, inscribed, Max normals exact). In floating point the input
    # vertices are on the sphere only to eps R, and (p - q) . n = |p - q|^2 / 2R ~ h^2 / R, so the
    # relative error is ~ eps (R / h)^2: measured 1.1 .. 1.8 times that at levels 1-4 (8e-14 at level 4)
    h = curvlib.edge_lengths(s.V, s.F).min()
    assert np.abs(H * R - 1).max() <= 8 * EPS * (R / h) ** 2


def test_dihedral_on_icosphere_converges_quadratically():
    errors = []
    for level in (2, 3, 4):
        s = curvlib.shapes.icosphere(level)
        errors.append(np.abs(curvlib.mean_curvature(s.V, s.F, method="dihedral") - 1).max())
    # measured 1.35e-2, 3.7e-3, 9.4e-4: ratio ~ 3.7-3.9 per halving of h (O(h^2))
    assert errors[-1] < 1.5e-3
    assert all(a / b > 3.4 for a, b in zip(errors, errors[1:]))


@pytest.mark.parametrize("method", METHODS)
def test_torus_converges_and_total_is_2_pi_squared_R(method):
    errors, totals = [], []
    for n in (16, 32, 64):
        t = curvlib.shapes.torus(1.0, 0.4, n)
        errors.append(np.abs(curvlib.mean_curvature(t.V, t.F, method=method) - t.H).max())
        totals.append(curvlib.mean_curvature(t.V, t.F, method=method, integrated=True).sum())
    # measured max errors (cotan) 2.6e-2, 6.9e-3, 1.7e-3; (dihedral) 5.4e-2, 1.3e-2, 3.3e-3: O(h^2)
    assert all(a / b > 3.5 for a, b in zip(errors, errors[1:]))
    assert errors[-1] < 4e-3
    # int H dA = 2 pi^2 R; measured relative error 1.6e-3 (cotan) and 4e-4 (dihedral) at n = 64
    np.testing.assert_allclose(totals[-1], 2 * np.pi**2, rtol=3e-3)


@pytest.mark.parametrize("method", METHODS)
def test_rigid_motion_scale_and_orientation_flip(rng, method):
    V, F = bumpy_sphere(rng)
    H = curvlib.mean_curvature(V, F, method=method)
    Hi = curvlib.mean_curvature(V, F, method=method, integrated=True)
    Q = random_rotation(rng)
    np.testing.assert_allclose(curvlib.mean_curvature(V @ Q.T + 2.0, F, method=method), H, rtol=1e-11, atol=1e-12)
    for s in (1e-8, 1e8):  # pointwise H ~ 1/s, integrated H ~ s; relative tolerances only (measured 1e-14)
        np.testing.assert_allclose(curvlib.mean_curvature(s * V, F, method=method) * s, H, rtol=1e-11, atol=1e-12)
        np.testing.assert_allclose(curvlib.mean_curvature(s * V, F, method=method, integrated=True) / s, Hi, rtol=1e-11, atol=1e-12)
    np.testing.assert_allclose(curvlib.mean_curvature(V, F[:, ::-1], method=method), -H, rtol=1e-14, atol=1e-15)


@pytest.mark.parametrize("area", curvlib.VERTEX_AREA_KINDS)
def test_pointwise_is_integrated_over_vertex_area(rng, area):
    V, F = bumpy_sphere(rng, amplitude=0.02)  # mild noise: circumcentric cells stay positive
    Hi = curvlib.mean_curvature(V, F, integrated=True)
    np.testing.assert_allclose(curvlib.mean_curvature(V, F, area=area), Hi / curvlib.vertex_areas(V, F, area), rtol=1e-15)


def test_unreferenced_vertices_get_nan_and_keep_their_slot():
    s = curvlib.shapes.icosphere(1)
    V = np.vstack([s.V, [[7.0, 7, 7]]])
    for method in METHODS:
        H = curvlib.mean_curvature(V, s.F, method=method)
        assert H.shape == (len(V),) and np.isnan(H[-1])
        assert curvlib.mean_curvature(V, s.F, method=method, integrated=True)[-1] == 0   # empty cell
        np.testing.assert_array_equal(H[:-1], curvlib.mean_curvature(s.V, s.F, method=method))


def test_degenerate_face_contributes_nothing():
    s = curvlib.shapes.icosphere(1)
    a, b = s.F[0, 0], s.F[0, 1]
    V = np.vstack([s.V, 0.5 * (s.V[a] + s.V[b])])   # a vertex on the middle of an edge ...
    F = np.vstack([s.F, [[a, b, len(s.V)]]])          # ... making a zero-area face (non-manifold edge a-b)
    for method in METHODS:
        Hi = curvlib.mean_curvature(V, F, method=method, integrated=True)
        assert np.isfinite(Hi).all() and Hi[-1] == 0
    np.testing.assert_allclose(curvlib.mean_curvature(V, F, integrated=True)[:-1],
                               curvlib.mean_curvature(s.V, s.F, integrated=True), rtol=1e-13)
    # pointwise: the new vertex has no area, so its H is undefined: error naming it
    with pytest.raises(curvlib.MeshError, match=rf"vertices {len(s.V)} have a mixed dual cell of area <= 0"):
        curvlib.mean_curvature(V, F)


def test_inconsistent_orientation_raises_naming_edges():
    s = curvlib.shapes.icosphere(1)
    F = s.F.copy()
    F[4] = F[4, ::-1]
    with pytest.raises(curvlib.MeshError, match=r"not consistently oriented: 3 edge\(s\) .* of faces \[\d+, \d+\] .*oriented_faces"):
        curvlib.mean_curvature(s.V, F)


def test_unknown_method_is_named():
    with pytest.raises(curvlib.MeshError, match=r"unknown mean curvature method 'taubin'; choose one of cotan, dihedral"):
        curvlib.mean_curvature(*tetrahedron(), method="taubin")


def test_circumcentric_negative_cell_raises():
    # a flat strip of very obtuse triangles: the circumcentric cells of the acute corners are negative
    V = np.array([[0.0, 0, 0], [4, 0, 0], [2, 0.3, 0], [2, -0.3, 0]])
    F = [[0, 1, 2], [1, 0, 3]]
    with pytest.raises(curvlib.MeshError, match=r"vertices 0, 1 have a circumcentric dual cell of area <= 0"):
        curvlib.mean_curvature(V, F, area="circumcentric")


@pytest.mark.parametrize("method", METHODS)
def test_boundary_vertices_are_one_sided(method):
    s = curvlib.shapes.icosphere(3)
    F = s.F[s.V[s.F].mean(axis=1)[:, 2] > 0.3]               # an open cap of the unit sphere
    H = curvlib.mean_curvature(s.V, F, method=method)
    boundary = curvlib.boundary_vertices(F, len(s.V))
    inner = (np.bincount(F.ravel(), minlength=len(s.V)) > 0) & ~boundary
    # interior vertices keep their complete one-rings: the same values as on the whole sphere
    np.testing.assert_allclose(H[inner], curvlib.mean_curvature(s.V, s.F, method=method)[inner], rtol=1e-12)
    # boundary vertices: finite, one-sided, below the true H = 1 (part of the bending is missing):
    # measured 0.20 .. 0.81 (cotan: normal part of the area gradient) and 0.51 .. 0.77 (dihedral)
    assert np.isfinite(H[boundary]).all()
    assert (H[boundary] > 0.15).all() and (H[boundary] < 0.9).all()


def test_non_manifold_vertex_two_tetrahedra_touching():
    # two tetrahedra sharing only vertex 0 (a "bowtie" vertex): every edge is manifold
    T = np.array([[0.0, 0, 0], [1, 0, 0], [0, 1, 0], [0, 0, 1]])
    Ft = np.array([[0, 2, 1], [0, 1, 3], [0, 3, 2], [1, 2, 3]])
    V = np.vstack([T, -T[1:]])
    F = np.vstack([Ft, np.where(Ft == 0, 0, Ft + 3)[:, ::-1]])   # the point reflection reverses orientation
    one = curvlib.mean_curvature(T, Ft, method="dihedral", integrated=True)[0]
    Hd = curvlib.mean_curvature(V, F, method="dihedral", integrated=True)
    # dihedral: the edge sums simply add up at the shared vertex
    np.testing.assert_allclose(Hd[0], 2 * one, rtol=1e-14)
    # cotan: the two area gradients and the two Max normals point in opposite directions and cancel;
    # the vertex normal is then the zero vector (documented) and H is 0, finite, not NaN
    Hc = curvlib.mean_curvature(V, F, integrated=True)
    assert np.isfinite(Hc).all() and abs(Hc[0]) < 1e-15
    np.testing.assert_allclose(Hc[1:4], curvlib.mean_curvature(T, Ft, integrated=True)[1:], rtol=1e-14)


def test_dihedral_h_equals_the_edge_sum_on_every_corpus_mesh():
    """mean_curvature(method="dihedral") sums l theta / 8 per half-edge (curvlib._dihedral_h); it must
    equal the definition, sum over the unique edges at v of l_e theta_e / 4 with dihedral_angles, on
    regular, irregular, open and awkward meshes (1e-12 relative to the largest value, measured 1e-15)."""
    from ._bad_corpus import array_cases

    rng = np.random.default_rng(2)
    s = curvlib.shapes.icosphere(3)
    t = curvlib.shapes.torus(n_major=20)
    meshes = [(s.V + 0.02 * rng.normal(size=s.V.shape), s.F), (t.V, t.F[rng.permutation(len(t.F))])]
    cap = curvlib.shapes.spherical_cap(3)
    meshes.append((cap.V, cap.F))
    meshes += [(c.V, c.F) for c in array_cases()]
    compared = 0
    for V, F in meshes:
        try:
            V, F = curvlib.check_mesh(V, F)
            got = curvlib.mean_curvature(V, F, method="dihedral", integrated=True)
        except curvlib.MeshError:
            continue
        E = curvlib.edges(F).E
        w = 0.25 * np.linalg.norm(V[E[:, 1]] - V[E[:, 0]], axis=1) * curvlib.dihedral_angles(V, F)
        want = np.bincount(E[:, 0], weights=w, minlength=len(V)) + np.bincount(E[:, 1], weights=w, minlength=len(V))
        np.testing.assert_allclose(got, want, rtol=0, atol=1e-12 * max(np.abs(want).max(), 1e-300))
        compared += 1
    assert compared >= 20
