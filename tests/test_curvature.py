"""Tests of curvlib.curvature (the one API) and of what every method shares:
invariants (rigid motion, scale, orientation), awkward meshes, errors."""

import numpy as np
import pytest

import curvlib

from ._curvature_meshes import check_frames, rotation as _rotation, torus

TENSOR = ("taubin", "rusinkiewicz", "quadric", "normal_cycle", "corrected", "jet")


@pytest.fixture(scope="module")
def bumpy():
    """A closed, irregular surface: an icosphere with radial noise."""
    rng = np.random.default_rng(7)
    s = curvlib.shapes.icosphere(3)
    return s.V * (1 + 0.05 * rng.uniform(-1, 1, (len(s.V), 1))), s.F


def test_methods_complete():
    assert curvlib.METHODS == ("cotan", "dihedral", "taubin", "rusinkiewicz", "quadric", "normal_cycle", "corrected",
                               "jet")
    assert set(curvlib.Curvature._fields) == {"K", "H", "kmin", "kmax", "dmin", "dmax"}


@pytest.mark.parametrize("method", curvlib.METHODS)
def test_every_method_on_the_sphere(method):
    s = curvlib.shapes.icosphere(4, radius=2.0)
    c = curvlib.curvature(s.V, s.F, method)
    assert isinstance(c, curvlib.Curvature)
    assert all(len(x) == len(s.V) for x in c)
    tol = 0.3 if method == "taubin" else 0.03     # errata 12: Taubin's principal values are biased
    np.testing.assert_allclose(c.kmin, 0.5, rtol=tol)
    np.testing.assert_allclose(c.kmax, 0.5, rtol=tol)
    np.testing.assert_allclose(c.H, 0.5, rtol=0.03)
    if method in ("cotan", "dihedral"):
        assert np.isnan(c.dmin).all() and np.isnan(c.dmax).all()   # documented: no directions
    else:
        np.testing.assert_allclose(c.K, c.kmin * c.kmax)
        check_frames(c)


@pytest.mark.parametrize("method", curvlib.METHODS)
def test_rigid_motion(method, bumpy, rng=np.random.default_rng(3)):
    V, F = bumpy
    Q, t = _rotation(rng), rng.normal(size=3)
    a = curvlib.curvature(V, F, method)
    b = curvlib.curvature(V @ Q.T + t, F, method)
    for x, y in zip(a[:4], b[:4]):
        np.testing.assert_allclose(y, x, rtol=1e-9, atol=1e-9)
    if method not in ("cotan", "dihedral"):
        # directions rotate with the mesh (up to sign; not compared at near-umbilics)
        gap = np.abs(a.kmax - a.kmin) > 1e-3 * np.abs(a.H)
        cos = np.abs(np.einsum("ij,ij->i", a.dmax @ Q.T, b.dmax))
        np.testing.assert_allclose(cos[gap], 1, atol=1e-6)


@pytest.mark.parametrize("method", curvlib.METHODS)
def test_scale(method, bumpy):
    V, F = bumpy
    a = curvlib.curvature(V, F, method)
    b = curvlib.curvature(3.0 * V, F, method)
    np.testing.assert_allclose(b.kmin, a.kmin / 3, rtol=1e-9, atol=1e-12)
    np.testing.assert_allclose(b.kmax, a.kmax / 3, rtol=1e-9, atol=1e-12)
    np.testing.assert_allclose(b.K, a.K / 9, rtol=1e-9, atol=1e-12)


@pytest.mark.parametrize("method", curvlib.METHODS)
def test_orientation_flip_negates_and_swaps(method, bumpy):
    V, F = bumpy
    a = curvlib.curvature(V, F, method)
    b = curvlib.curvature(V, F[:, ::-1], method)
    np.testing.assert_allclose(b.kmin, -a.kmax, rtol=1e-9, atol=1e-12)
    np.testing.assert_allclose(b.kmax, -a.kmin, rtol=1e-9, atol=1e-12)
    np.testing.assert_allclose(b.H, -a.H, rtol=1e-9, atol=1e-12)
    np.testing.assert_allclose(b.K, a.K, rtol=1e-9, atol=1e-12)


@pytest.mark.parametrize("method", TENSOR)
def test_torus_directions(method):
    m = torus(24)
    c = curvlib.curvature(m.V, m.F, method)
    cos = np.abs(np.einsum("ij,ij->i", c.dmax, m.dmax))
    assert cos.min() > (0.9 if method == "taubin" else 0.999)


@pytest.mark.parametrize("method", TENSOR)
def test_awkward_mesh(method):
    # a 5 x 5 patch of z = 0.1 (x^2 + y^2) (boundary), plus an unreferenced vertex
    # and a degenerate zero-area face glued to an interior edge's end points
    x, y = np.meshgrid(np.linspace(-1, 1, 7), np.linspace(-1, 1, 7), indexing="ij")
    V = np.c_[x.ravel(), y.ravel(), 0.1 * (x * x + y * y).ravel()]
    F = curvlib.shapes.grid_faces(7, 7, periodic_u=False, periodic_v=False)
    mid = 0.5 * (V[24] + V[25])                     # on the segment 24-25: a zero-area face
    V = np.vstack([V, mid, [9.0, 9, 9]])             # 49: the collinear point, 50: unreferenced
    F = np.vstack([F, [24, 49, 25]])
    c = curvlib.curvature(V, F, method)
    assert all(len(x) == len(V) for x in c)
    # documented NaN: the unreferenced vertex; vertex 49 has only a degenerate face
    assert np.isnan(c.kmin[50]) and np.isnan(c.dmin[50]).all()
    finite = np.isfinite(c.kmin)
    assert finite[:49].all(), np.flatnonzero(~finite[:49])      # boundary: one-sided values, not NaN
    assert np.isfinite(c.dmin[:49]).all() and np.isfinite(c.K[:49]).all()
    assert not np.isinf(np.concatenate([c.K, c.H, c.kmin, c.kmax])).any()
    # centre vertex: z = 0.1 r^2 has |kmin| = |kmax| = 0.2 at the origin; with upward
    # normals (side = +1) the normal points to the centre of curvature: H = -0.2
    side = np.sign(curvlib.face_normals(V, F)[:, 2].sum())
    tol = 0.1 if method == "taubin" else 0.02
    assert abs(c.H[24] + side * 0.2) < tol, c.H[24]


def test_hk_methods_on_the_awkward_mesh():
    x, y = np.meshgrid(np.linspace(-1, 1, 5), np.linspace(-1, 1, 5), indexing="ij")
    V = np.c_[x.ravel(), y.ravel(), 0.1 * (x * x + y * y).ravel()]
    V = np.vstack([V, [9.0, 9, 9]])
    F = curvlib.shapes.grid_faces(5, 5, periodic_u=False, periodic_v=False)
    for method in ("cotan", "dihedral"):
        c = curvlib.curvature(V, F, method)
        assert all(np.isnan(x[25]) for x in c[:4])    # unreferenced: NaN, as every method
        assert np.isfinite(c.kmin[:25]).all() and np.isnan(c.dmin).all()


def _jittered_torus():
    m = torus(16)
    rng = np.random.default_rng(11)
    h = curvlib.edge_lengths(m.V, m.F).mean()
    return m.V + 0.2 * h * rng.uniform(-1, 1, m.V.shape), m.F


@pytest.mark.parametrize("method", curvlib.METHODS)
@pytest.mark.parametrize("mesh", ["torus", "jittered torus"])
def test_one_result_one_rule(method, mesh):
    V, F = (torus(16).V, torus(16).F) if mesh == "torus" else _jittered_torus()
    c = curvlib.curvature(V, F, method)
    # H is the mean of the principal values for every method (to rounding: one addition and a halving)
    np.testing.assert_allclose(c.H, (c.kmin + c.kmax) / 2, rtol=1e-14, atol=1e-14 * np.abs(c.H).max())
    if method in ("cotan", "dihedral"):
        # documented: K is the angle defect; kmin kmax = K except where H^2 < K clamps the root
        ok = c.H ** 2 >= c.K
        assert ok.mean() > 0.2                      # the torus has saddles and convex parts: both occur
        np.testing.assert_allclose((c.kmin * c.kmax)[ok], c.K[ok], rtol=1e-9, atol=1e-9 * np.abs(c.K).max())
        np.testing.assert_allclose((c.kmin * c.kmax)[~ok], c.H[~ok] ** 2, rtol=1e-14)
    else:
        np.testing.assert_allclose(c.K, c.kmin * c.kmax, rtol=1e-14, atol=1e-14 * np.abs(c.K).max())


@pytest.mark.parametrize("method", curvlib.METHODS)
def test_unreferenced_vertices_are_nan_for_every_method(method):
    m = torus(8)
    V = np.vstack([m.V[:5], [[7.0, 7, 7]], m.V[5:]])      # vertex 5 unreferenced
    F = np.where(m.F >= 5, m.F + 1, m.F)
    c = curvlib.curvature(V, F, method)
    assert all(np.isnan(x[5]).all() for x in c)
    keep = np.arange(len(V)) != 5
    ref = curvlib.curvature(m.V, m.F, method)
    for x, y in zip(c, ref):
        np.testing.assert_allclose(x[keep], y, rtol=1e-12, atol=1e-12)


def test_errors():
    s = curvlib.shapes.icosphere(1)
    with pytest.raises(curvlib.MeshError, match="unknown curvature method 'libigl'; choose one of cotan, dihedral, "
                                                "taubin, rusinkiewicz, quadric, normal_cycle, corrected"):
        curvlib.curvature(s.V, s.F, "libigl")
    with pytest.raises(curvlib.MeshError, match="method 'quadric' does not take option.s. sigma; its options are rings, normals"):
        curvlib.curvature(s.V, s.F, "quadric", sigma=2)
    with pytest.raises(curvlib.MeshError, match="method 'taubin' takes no options; got rings"):
        curvlib.curvature(s.V, s.F, "taubin", rings=2)
    with pytest.raises(curvlib.MeshError, match="V must have shape"):
        curvlib.curvature(s.V[:, :2], s.F)


def _composable_kh(V, F, area, method="cotan"):
    """``curvature(method=...)``'s K and H by the two composable public functions, or the error they raise."""
    try:
        return curvlib.gaussian_curvature(V, F, area=area), curvlib.mean_curvature(V, F, area=area, method=method)
    except curvlib.MeshError as err:
        return err


@pytest.mark.parametrize("method", ["cotan", "dihedral"])
@pytest.mark.parametrize("area", ["mixed", "barycentric", "circumcentric"])
def test_fused_cotan_path_equals_the_composable_functions(area, method):
    """curvature(method="cotan") computes K and H in one fused pass (curvlib._cotan_kh); it must
    give what gaussian_curvature and mean_curvature give, on regular, irregular, open, degenerate
    and invalid meshes (the bad-input corpus), errors included.

    Tolerances: H to 1e-12 relative (measured 7e-16); K is a small difference 2 pi - sum(theta)
    divided by a small area, so the two angle computations (per-face and per-corner cross
    products) differ by a few ulps of 2 pi in the defect: compared as the integrated defect,
    absolutely, to 1e-12 rad (measured 1e-15 on these meshes)."""
    from ._bad_corpus import array_cases

    rng = np.random.default_rng(3)
    t = curvlib.shapes.torus(n_major=24)
    meshes = [("torus", t.V, t.F)]
    s = curvlib.shapes.icosphere(3)
    meshes.append(("jittered sphere", s.V + 0.02 * rng.normal(size=s.V.shape), s.F))
    cap = curvlib.shapes.spherical_cap(3)
    meshes.append(("cap", cap.V, cap.F))
    meshes += [(c.name, c.V, c.F) for c in array_cases()]
    compared = raised = 0
    for name, V, F in meshes:
        want = _composable_kh(V, F, area, method)
        try:
            got = curvlib.curvature(V, F, method, area=area)
        except curvlib.MeshError as err:
            assert isinstance(want, curvlib.MeshError), (name, err)
            assert str(err) == str(want), name
            raised += 1
            continue
        assert not isinstance(want, curvlib.MeshError), (name, want)
        K, H = want
        Vc, Fc = curvlib.check_mesh(V, F)
        A = curvlib.vertex_areas(Vc, Fc, kind=area)
        unref = np.bincount(Fc.ravel(), minlength=len(Vc)) == 0
        # NaN at unreferenced vertices, from the composable functions and curvature() alike
        assert np.isnan(got.H[unref]).all() and np.isnan(got.K[unref]).all(), name
        assert np.isnan(H[unref]).all() and np.isnan(K[unref]).all(), name
        assert np.isfinite(H[~unref]).all() and np.isfinite(K[~unref]).all(), name
        K, H, A = np.where(unref, 0.0, K), np.where(unref, 0.0, H), np.where(unref, 0.0, A)
        got = got._replace(K=np.where(unref, 0.0, got.K), H=np.where(unref, 0.0, got.H))
        np.testing.assert_allclose(got.H, H, rtol=0, atol=1e-12 * max(np.abs(H).max(), 1e-300), err_msg=name)
        np.testing.assert_allclose(got.K * A, K * A, rtol=0, atol=1e-12, err_msg=name)
        assert np.array_equal(got.K == 0, K == 0), name
        compared += 1
    assert compared >= 20 and raised >= 5, (compared, raised)


@pytest.mark.parametrize("method", ["cotan", "dihedral"])
@pytest.mark.parametrize("block, threaded, local", [(64, 0, 4), (64, 0, 0), (50, 10**9, 4)])
def test_fused_cotan_path_blocking_and_threads(monkeypatch, block, threaded, local, method):
    """The fused K, H pass splits the faces into blocks, sums a block locally when its vertices
    span a narrow index range and stores it otherwise, and uses two threads on large meshes:
    every split gives the composable functions' values (tiny blocks, forced threads, forced
    storage, faces in random order so that both kinds of block occur)."""
    from curvlib import _cotan_kh

    monkeypatch.setattr(_cotan_kh, "_BLOCK", block)
    monkeypatch.setattr(_cotan_kh, "_THREADED", threaded)
    monkeypatch.setattr(_cotan_kh, "_LOCAL", local)
    rng = np.random.default_rng(5)
    t = curvlib.shapes.torus(n_major=20)
    cap = curvlib.shapes.spherical_cap(3)
    for V, F in [(t.V, t.F), (t.V, t.F[rng.permutation(len(t.F))]), (cap.V, cap.F)]:
        K, H = _composable_kh(V, F, "mixed", method)
        c = curvlib.curvature(V, F, method)
        A = curvlib.vertex_areas(V, F)
        np.testing.assert_allclose(c.H, H, rtol=0, atol=1e-12 * np.abs(H).max())
        np.testing.assert_allclose(c.K * A, K * A, rtol=0, atol=1e-12)


def test_mesh_objects_are_accepted():
    s = curvlib.shapes.icosphere(2)
    want = curvlib.curvature(s.V, s.F, "quadric", rings=3)
    trimesh = pytest.importorskip("trimesh")
    pv = pytest.importorskip("pyvista")
    poly = pv.PolyData(s.V, np.c_[np.full(len(s.F), 3), s.F].ravel())
    for obj in (trimesh.Trimesh(s.V, s.F, process=False), poly, (s.V, s.F)):
        for got in (curvlib.curvature(obj, method="quadric", rings=3), curvlib.curvature(obj, "quadric", rings=3)):
            for x, y in zip(got, want):
                np.testing.assert_array_equal(x, y)
    np.testing.assert_array_equal(curvlib.curvature(poly).H, curvlib.curvature(s.V, s.F).H)
