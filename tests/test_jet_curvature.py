"""Tests of curvlib.jet_curvature (osculating-jet fit, Cazals & Pouget 2003).

Accuracy numbers quoted in the docstrings were measured with this code on the
development machine (interior RMS error of kmin and kmax together, relative to
the largest |k| of the surface; "interior" = more than 2 rings from the
boundary); the asserted bounds leave a margin of about 1.3x (errors) or 0.2
(orders) around them.
"""

import functools

import numpy as np
import pytest

import curvlib

from ._curvature_meshes import away_from_boundary, check_cylinder, check_frames, rotation as _rotation
from ._discrete_meshes import tetrahedron

RES = (16, 32, 64)


@functools.lru_cache(maxsize=None)
def _surface(name):
    import sympy
    from curvlib.smooth import catalogue

    if name == "ellipsoid":
        return catalogue.ellipsoid(1, sympy.Rational(3, 4), sympy.Rational(1, 2))
    if name == "torus":
        return catalogue.torus(2, 1)
    if name == "catenoid":
        return catalogue.catenoid(1)
    return getattr(catalogue, name)(1, 1) if name == "hyperbolic_paraboloid" else getattr(catalogue, name)()


@functools.lru_cache(maxsize=None)
def _mesh(name, res, jitter):
    """The benchmark's meshes (benchmarks/curvature_benchmark.py): catalogue surface, seed 1."""
    from curvlib.smooth import catalogue

    dom, per = catalogue.DOMAINS[name]
    dom = tuple((float(a), float(b)) for a, b in dom)
    return curvlib.shapes.sample(_surface(name), dom, res, periodic=per, seed=1, jitter=jitter)


def _rms(c, m):
    inner = away_from_boundary(m.F, len(m.V), rings=2)
    scale = np.max(np.maximum(np.abs(m.kmin), np.abs(m.kmax)))
    e = np.r_[(c.kmin - m.kmin)[inner], (c.kmax - m.kmax)[inner]] / scale
    assert np.isfinite(e).all()
    return float(np.sqrt(np.mean(e * e)))


def _study(name, jitter, estimate):
    """Errors at RES and the fitted order p of error ~ h^p (h the mean edge length)."""
    hs, es = [], []
    for r in RES:
        m = _mesh(name, r, jitter)
        hs.append(curvlib.edge_lengths(m.V, m.F).mean())
        es.append(_rms(estimate(m.V, m.F), m))
    return float(np.polyfit(np.log(hs), np.log(es), 1)[0]), es


def _jet(degree=3):
    return lambda V, F: curvlib.jet_curvature(V, F, degree=degree)


# --------------------------------------------------------------------------- degree 2 is the quadric fit

@pytest.mark.parametrize("interpolate", [True, False])
@pytest.mark.parametrize("rings", [1, 2, 3])
def test_degree_2_is_quadric_curvature(rings, interpolate):
    """The same fit (per-vertex instead of global scaling): equal to 1e-9 (measured ~1e-15) where the
    quadric fit has a value, NaN only where it has none; closed, open, noisy and jittered meshes; with
    and without the constant term (two kernels written apart)."""
    rng = np.random.default_rng(3)
    cap = curvlib.shapes.spherical_cap(2)
    meshes = [curvlib.shapes.icosphere(3, radius=2.0), curvlib.shapes.torus(1.0, 0.4, 32, 16), cap,
              _mesh("monkey_saddle", 16, 0.2)]
    meshes = [(m.V, m.F) for m in meshes] + [(cap.V + 0.01 * rng.standard_normal(cap.V.shape), cap.F)]
    compared = 0
    for V, F in meshes:
        q = curvlib.quadric_curvature(V, F, rings=rings, interpolate=interpolate)
        j = curvlib.jet_curvature(V, F, rings=rings, degree=2, interpolate=interpolate)
        ok = np.isfinite(q.kmin)
        assert not np.isnan(j.kmin[ok]).any()
        for a, b in zip(q[:4], j[:4]):
            np.testing.assert_allclose(b[ok], a[ok], rtol=1e-9, atol=1e-9)
        sep = ok & (q.kmax - q.kmin > 1e-6)
        for da, db in ((q.dmin, j.dmin), (q.dmax, j.dmax)):
            np.testing.assert_allclose(np.abs(np.einsum("ij,ij->i", da[sep], db[sep])), 1, atol=1e-9)
        compared += ok.sum()
    assert compared > 1400   # 1512 vertices in all


# --------------------------------------------------------------------------- exactness

def _graph(f, jitter=0.2, seed=1):
    """A 9 x 9 grid graph z = f(x, y) over [-1, 1]^2, tangentially jittered (origin kept), upward normals."""
    rng = np.random.default_rng(seed)
    x, y = np.meshgrid(np.linspace(-1, 1, 9), np.linspace(-1, 1, 9), indexing="ij")
    x = x + jitter * 0.25 * rng.uniform(-1, 1, x.shape)
    y = y + jitter * 0.25 * rng.uniform(-1, 1, y.shape)
    x[4, 4] = y[4, 4] = 0.0
    V = np.c_[x.ravel(), y.ravel(), f(x, y).ravel()]
    N = np.zeros_like(V)
    N[:, 2] = 1.0
    return V, curvlib.shapes.grid_faces(9, 9, periodic_u=False, periodic_v=False), N


@pytest.mark.parametrize("order", [3, 4])
def test_exact_on_a_polynomial_graph_of_its_degree(order):
    """A jet of degree >= the graph's degree is exact at the origin (1e-12; measured 3e-14); one degree
    lower is not (measured errors 0.013 for the quadric on the cubic graph, 0.11 for the cubic jet on
    the quartic)."""
    def f(x, y):
        z = 0.3 * x * x + 0.1 * x * y - 0.2 * y * y + 0.5 * x ** 3 - 0.4 * x * x * y + 0.3 * y ** 3
        return z + (0.2 * x ** 4 - 0.3 * x * y ** 3 + 0.1 * y ** 4 if order == 4 else 0.0)

    V, F, N = _graph(f)
    truth = np.linalg.eigvalsh(-np.array([[0.6, 0.1], [0.1, -0.4]]))   # upward normal: II = -Hess
    o = 40
    for degree in range(order, 5):
        c = curvlib.jet_curvature(V, F, degree=degree, normals=N)
        np.testing.assert_allclose([c.kmin[o], c.kmax[o]], truth, atol=1e-12)
        _, U = np.linalg.eigh(-np.array([[0.6, 0.1], [0.1, -0.4]]))
        assert abs(abs(c.dmax[o, :2] @ U[:, 1]) - 1) < 1e-12 and abs(c.dmax[o, 2]) < 1e-15
    c = curvlib.jet_curvature(V, F, degree=order - 1, normals=N)
    assert np.abs([c.kmin[o] - truth[0], c.kmax[o] - truth[1]]).max() > 0.005


# --------------------------------------------------------------------------- accuracy and convergence

def test_sphere_convergence():
    """Icosphere of radius 2, max error: degree 3 second order (error ratios measured 4.20, 3.93), degree 4
    fourth order (16.9, 14.8; a symmetric neighbourhood has no cubic aliasing, the quartic terms are fitted)."""
    errors = {3: [], 4: []}
    for level in (2, 3, 4):
        s = curvlib.shapes.icosphere(level, radius=2.0)
        for d in errors:
            c = curvlib.jet_curvature(s.V, s.F, degree=d)
            errors[d].append(max(np.abs(c.kmin - 0.5).max(), np.abs(c.kmax - 0.5).max()))
            check_frames(c, curvlib.vertex_normals(s.V, s.F, "angle"))
    e3, e4 = errors[3], errors[4]
    assert e3[0] / e3[1] > 3.5 and e3[1] / e3[2] > 3.5, e3
    assert e4[0] / e4[1] > 12 and e4[1] / e4[2] > 12, e4
    assert e3[2] < 0.0030 * 1.3 and e4[2] < 2.05e-5 * 1.3, (e3, e4)


#: (surface, jitter) -> measured order p and finest error (res 64) of the cubic jet (degree 3).
JET3 = {
    ("ellipsoid", 0.0): (1.98, 1.89e-3), ("ellipsoid", 0.2): (1.97, 1.96e-3),
    ("torus", 0.0): (1.98, 6.11e-3), ("torus", 0.2): (2.00, 6.06e-3),
    ("hyperbolic_paraboloid", 0.0): (2.22, 7.68e-4), ("hyperbolic_paraboloid", 0.2): (2.21, 7.72e-4),
    ("monkey_saddle", 0.0): (1.96, 3.08e-3), ("monkey_saddle", 0.2): (1.95, 3.15e-3),
    ("catenoid", 0.0): (2.10, 6.10e-3), ("catenoid", 0.2): (2.10, 6.57e-3),
}


@pytest.mark.parametrize("name, jitter", [  # sympy truth of the ellipsoid and torus: ~40 s and ~15 s loaded
    pytest.param(*case, marks=pytest.mark.slow) if case[0] in ("ellipsoid", "torus") else case for case in sorted(JET3)])
def test_cubic_jet_is_second_order_clean_and_jittered(name, jitter):
    """Degree 3, rings 2, resolutions 16, 32, 64: order and finest error as measured (JET3), on clean
    and tangentially jittered (0.2 grid spacings) meshes alike."""
    p, es = _study(name, jitter, _jet(3))
    p0, e0 = JET3[(name, jitter)]
    assert p > p0 - 0.2, (p, es)
    assert es[-1] < 1.3 * e0, (p, es)


#: Quadric fit (= degree 2) on the jittered meshes: measured order and finest error.
QUADRIC_JITTER = {"ellipsoid": (1.42, 3.92e-3), "torus": (1.50, 1.44e-2), "hyperbolic_paraboloid": (1.12, 3.80e-3),
                  "monkey_saddle": (1.31, 7.41e-3), "catenoid": (1.48, 2.09e-2)}


@pytest.mark.parametrize("name", [pytest.param(n, marks=pytest.mark.slow) if n == "ellipsoid" else n  # ellipsoid: ~9 s
                                  for n in sorted(QUADRIC_JITTER)])
def test_cubic_jet_beats_the_quadric_on_jittered_meshes(name):
    """On jittered meshes the quadric fit's order drops towards 1 (cubic terms alias into the
    quadratic ones on asymmetric neighbourhoods: measured 1.12-1.50) while the cubic jet stays second
    order; at resolution 64 its error is 0.20-0.50 of the quadric's (asserted < 0.7)."""
    pq, eq = _study(name, 0.2, lambda V, F: curvlib.quadric_curvature(V, F))
    pj, ej = _study(name, 0.2, _jet(3))
    assert pq < QUADRIC_JITTER[name][0] + 0.2, (pq, eq)
    assert pj > pq + 0.3, (pj, pq)
    assert ej[-1] < 0.7 * eq[-1] and ej[-2] < eq[-2], (ej, eq)


@pytest.mark.parametrize("name, p0, e0", [("torus", 3.30, 8.08e-4), ("catenoid", 3.17, 4.98e-4),
                                          ("monkey_saddle", 3.11, 2.79e-4)])
def test_quartic_jet_on_jittered_meshes(name, p0, e0):
    """Degree 4, jittered meshes: third order or better (measured p0, finest error e0)."""
    p, es = _study(name, 0.2, _jet(4))
    assert p > p0 - 0.2 and es[-1] < 1.3 * e0, (p, es)


def test_cylinder():
    """kmin = 0, kmax = 1/2 at interior vertices (measured max error 0.0054 for degree 3), directions
    along and around the axis (measured 5e-7)."""
    for degree in (3, 4):
        check_cylinder(lambda V, F: curvlib.jet_curvature(V, F, degree=degree), atol=0.007, dir_tol=1e-6)


# --------------------------------------------------------------------------- invariants

@pytest.fixture(scope="module")
def irregular():
    """An open, irregular, jittered monkey saddle (boundary) and a closed noisy icosphere."""
    from curvlib.smooth import catalogue

    dom, per = catalogue.DOMAINS["monkey_saddle"]
    m = curvlib.shapes.sample(catalogue.monkey_saddle(), dom, 14, periodic=per, irregular=True, jitter=0.3, seed=7)
    rng = np.random.default_rng(7)
    s = curvlib.shapes.icosphere(3)
    return [(m.V, m.F), (s.V * (1 + 0.05 * rng.uniform(-1, 1, (len(s.V), 1))), s.F)]


@pytest.mark.parametrize("degree", [2, 3, 4])
def test_rigid_motion_scale_and_flip(irregular, degree):
    """Rigid motions change nothing, scaling by s divides k by s (also s = 1e-6, 1e6: the fit is
    scale-free), reversing the faces negates and swaps kmin and kmax; directions follow."""
    rng = np.random.default_rng(degree)
    for V, F in irregular:
        a = curvlib.jet_curvature(V, F, degree=degree)
        assert np.isfinite(a.kmin).all()
        check_frames(a)
        Q, t = _rotation(rng), rng.normal(size=3)
        b = curvlib.jet_curvature(V @ Q.T + t, F, degree=degree)
        for x, y in zip(a[:4], b[:4]):
            np.testing.assert_allclose(y, x, rtol=1e-8, atol=1e-8)
        gap = np.abs(a.kmax - a.kmin) > 1e-3 * np.abs(a.H).max()
        np.testing.assert_allclose(np.abs(np.einsum("ij,ij->i", a.dmax @ Q.T, b.dmax))[gap], 1, atol=1e-6)
        for s in (3.0, 1e-6, 1e6):
            b = curvlib.jet_curvature(s * V, F, degree=degree)
            np.testing.assert_allclose(b.kmin * s, a.kmin, rtol=1e-8, atol=1e-8)
            np.testing.assert_allclose(b.kmax * s, a.kmax, rtol=1e-8, atol=1e-8)
            np.testing.assert_allclose(b.K * s * s, a.K, rtol=1e-8, atol=1e-8)
        b = curvlib.jet_curvature(V, F[:, ::-1], degree=degree)
        np.testing.assert_allclose(b.kmin, -a.kmax, rtol=1e-9, atol=1e-9)
        np.testing.assert_allclose(b.kmax, -a.kmin, rtol=1e-9, atol=1e-9)
        np.testing.assert_allclose(b.H, -a.H, rtol=1e-9, atol=1e-9)
        np.testing.assert_allclose(b.K, a.K, rtol=1e-9, atol=1e-9)
        np.testing.assert_allclose(np.abs(np.einsum("ij,ij->i", a.dmax, b.dmin))[gap], 1, atol=1e-6)


def test_sphere_sign_and_curvature_api():
    """Sphere positive with outward faces, K = kmin kmax, H the mean; curvature(method="jet") is jet_curvature."""
    s = curvlib.shapes.icosphere(3, radius=2.0)
    c = curvlib.curvature(s.V, s.F, method="jet", rings=3, degree=4)
    d = curvlib.jet_curvature(s.V, s.F, rings=3, degree=4)
    for x, y in zip(c, d):
        np.testing.assert_array_equal(x, y)
    assert (c.kmin > 0.49).all() and (c.kmax < 0.51).all() and (c.kmin <= c.kmax).all()
    np.testing.assert_array_equal(c.K, c.kmin * c.kmax)
    np.testing.assert_array_equal(c.H, 0.5 * (c.kmin + c.kmax))
    assert curvlib.METHODS[-1] == "jet"


# --------------------------------------------------------------------------- NaN only where documented

def test_nan_only_where_documented():
    # a tetrahedron and an octahedron: 3 and 5 neighbours at any ring, too few for 9 unknowns
    V, F = tetrahedron()
    c = curvlib.jet_curvature(V, F)
    assert all(np.isnan(x).all() for x in c)
    # an icosahedron: 11 neighbours, but the antipode sits at u = v = 0 (a zero row) and the other
    # 10 lie on two 5-fold circles: the cubic design matrix has rank 7 < 9, singular; the jet is
    # lowered to the quadric, which is fine on the same points (the whole mesh)
    s = curvlib.shapes.icosphere(0)
    N = curvlib.vertex_normals(s.V, s.F, "angle")
    T1, T2 = curvlib._tensor_frames.tangent_frames(N)
    u, v = (s.V[1:] - s.V[0]) @ T1[0], (s.V[1:] - s.V[0]) @ T2[0]
    assert np.linalg.matrix_rank(np.c_[u, v, u * u, u * v, v * v, u ** 3, u * u * v, u * v * v, v ** 3]) == 7
    q = curvlib.quadric_curvature(s.V, s.F, rings=3)                         # the whole mesh too
    for degree in (3, 4):                                                   # degree 4: 14 unknowns, 11 points
        c = curvlib.jet_curvature(s.V, s.F, degree=degree)
        np.testing.assert_allclose(c.kmin, q.kmin, rtol=1e-9)
        np.testing.assert_allclose(c.kmax, q.kmax, rtol=1e-9)
    assert np.isfinite(curvlib.jet_curvature(s.V, s.F, degree=2, rings=1).kmin).all()
    s = curvlib.shapes.icosphere(1)     # 1-rings of 5 and 6: grown, finite for every degree
    for degree in (3, 4):
        assert np.isfinite(curvlib.jet_curvature(s.V, s.F, rings=1, degree=degree).kmin).all()
    # an unreferenced vertex and a vertex given a zero normal: NaN there, values elsewhere
    t = curvlib.shapes.torus(1.0, 0.4, 24, 12)
    V = np.vstack([t.V, [9.0, 9, 9]])
    N = np.vstack([curvlib.vertex_normals(t.V, t.F, "angle"), [0.0, 0, 1]])
    N[5] = 0.0
    c = curvlib.jet_curvature(V, t.F, normals=N)
    bad = np.zeros(len(V), bool)
    bad[[5, len(t.V)]] = True
    for x in c:
        x = x.reshape(len(V), -1)
        assert np.isnan(x[bad]).all() and np.isfinite(x[~bad]).all()


@pytest.mark.parametrize("degree", [3, 4])
def test_singular_fits_near_a_grid_boundary_get_a_second_attempt(degree):
    """Near the boundary of a regular grid a 2-ring lies on degree + 1 parallel lines: the jet is
    singular there (the product of the lines vanishes on every point) and the vertex is refitted
    with 3 rings more, so every vertex of the flat grid gets the exact answer 0."""
    x, y = np.meshgrid(np.linspace(0, 1, 7), np.linspace(0, 1, 7), indexing="ij")
    V = np.c_[x.ravel(), y.ravel(), np.zeros(49)]
    F = curvlib.shapes.grid_faces(7, 7, periodic_u=False, periodic_v=False)
    from curvlib import _polyfit
    from curvlib._neighbourhoods import grow, one_ring

    # the first attempt alone: rejected as singular at some vertices near the boundary
    n = len(V)
    N = np.tile([0.0, 0, 1], (n, 1))
    T1, T2 = curvlib._tensor_frames.tangent_frames(N)
    R = grow(one_ring(F, n), one_ring(F, n), 1)
    counts = np.diff(R.indptr)
    cand = np.flatnonzero(counts - 1 >= _polyfit.layout(degree)["n"] + 1)
    _, valid = _polyfit.fit_all(V, R.indptr[:-1].astype(np.intp), counts.astype(np.intp),
                                R.indices.astype(np.intp), cand, T1, T2, N, degree)
    assert (~valid[cand]).sum() >= 4
    c = curvlib.jet_curvature(V, F, degree=degree)
    assert np.isfinite(c.kmin).all()
    np.testing.assert_allclose(np.r_[c.kmin, c.kmax], 0.0, atol=1e-12)


# --------------------------------------------------------------------------- errors

def test_errors():
    s = curvlib.shapes.icosphere(1)
    for bad in (0, 1.5, True):
        with pytest.raises(curvlib.MeshError, match="rings must be a positive integer"):
            curvlib.jet_curvature(s.V, s.F, rings=bad)
    for bad in (1, 5, 2.0, True, "3", None):
        with pytest.raises(curvlib.MeshError, match="degree must be one of 2, 3, 4"):
            curvlib.jet_curvature(s.V, s.F, degree=bad)
    with pytest.raises(curvlib.MeshError, match="normals must have shape"):
        curvlib.jet_curvature(s.V, s.F, normals=np.ones((3, 3)))
    N = np.ones_like(s.V)
    N[0, 0] = np.nan
    with pytest.raises(curvlib.MeshError, match="normals must be finite"):
        curvlib.jet_curvature(s.V, s.F, normals=N)
    with pytest.raises(curvlib.MeshError, match="method 'jet' does not take option.s. area; its options are "
                                                "rings, degree, normals"):
        curvlib.curvature(s.V, s.F, "jet", area="mixed")
    assert np.isfinite(curvlib.jet_curvature(s.V, s.F, degree=np.int64(4)).kmin).all()
    for bad in (0, 1, "no", None, np.array([False])):
        with pytest.raises(curvlib.MeshError, match="interpolate must be True .* or False"):
            curvlib.jet_curvature(s.V, s.F, interpolate=bad)
    with pytest.raises(curvlib.MeshError, match="interpolate must be True"):
        curvlib.curvature(s.V, s.F, "jet", interpolate="false")
    assert np.isfinite(curvlib.jet_curvature(s.V, s.F, interpolate=np.False_).kmin).all()


@pytest.mark.parametrize("interpolate", [True, False])
def test_blocking_and_threads_do_not_change_the_values(monkeypatch, interpolate):
    """Tiny blocks (mixed neighbourhood sizes padded in one block), tiny solve blocks and the
    two-thread path give the same values as one thread with the default blocks (with the constant
    term too: the padding must not count as points)."""
    from curvlib import _polyfit

    rng = np.random.default_rng(2)
    m = _mesh("catenoid", 24, 0.2)
    V, F = m.V, m.F[rng.permutation(len(m.F))]
    want = curvlib.jet_curvature(V, F, degree=3, interpolate=interpolate)
    monkeypatch.setattr(_polyfit, "_THREADED", 64)
    monkeypatch.setattr(_polyfit, "_BLOCK_PAIRS", 200)
    monkeypatch.setattr(_polyfit, "_MIN_BLOCK", 3)
    monkeypatch.setattr(_polyfit, "_FIT_BLOCK", 7)
    got = curvlib.jet_curvature(V, F, degree=3, interpolate=interpolate)
    for a, b in zip(want, got):
        np.testing.assert_allclose(b, a, rtol=1e-12, atol=1e-12)


@pytest.mark.parametrize("degree", [2, 3, 4])
def test_conditioning_test_is_the_eigenvalue_test(degree):
    """The LDL^T-bound test decides exactly like lam_min > 1e-10 lam_max of the unit-diagonal normal
    matrix, on fits from well-posed to exactly singular (points ever closer to a line), and the
    eigenvalue fallback for the undecided ones is exercised; the solution is the least-squares one."""
    from curvlib import _polyfit

    lay = _polyfit.layout(degree)
    rng = np.random.default_rng(degree)
    S, Mn, coefs = [], [], []
    exps = lay["exps"]
    for delta in np.r_[np.logspace(-14, 0, 500), 0.0]:
        x = rng.uniform(-1, 1, 30)
        y = delta * rng.uniform(-1, 1, 30) + 0.3 * x
        z = rng.uniform(-1, 1, 30)
        Phi = np.stack([x ** i * y ** j for i, j in exps], axis=1)
        M = Phi.T @ Phi
        s = np.empty(lay["nmom"] + lay["n"])
        s[lay["M"]] = M
        s[lay["nmom"]:] = Phi.T @ z
        S.append(s)
        dg = np.sqrt(np.diag(M))
        Mn.append(M / np.outer(dg, dg))
        coefs.append(np.linalg.lstsq(Phi, z, rcond=None)[0])
    S = np.array(S).T
    lam = np.linalg.eigvalsh(np.array(Mn))
    expected = lam[:, 0] > 1e-10 * lam[:, -1]
    coef, ok = _polyfit.solve(S, lay)
    assert expected.any() and not expected.all()
    assert np.array_equal(ok, expected)
    # some were decided by the eigenvalue fallback: trace(Mn^-1) in the band the bounds leave open
    n = lay["n"]
    pos = lam[:, 0] > 0
    tr = (1.0 / lam[pos]).sum(axis=1)
    assert ((tr >= 0.5 / (n * 1e-10)) & (tr <= 2 * n / 1e-10)).sum() >= 3
    well = expected & (lam[:, 0] > 1e-6)
    want = np.array(coefs)[well][:, [2, 3, 4, 0, 1]].T
    np.testing.assert_allclose(coef[:, well], want, rtol=1e-6, atol=1e-6)


def test_too_small_for_a_cubic_means_a_quadric_not_nan():
    """Parts of 7 to 10 vertices cannot carry a cubic jet (9 unknowns need 10 neighbours): the jet
    is lowered to the quadric there, so its values equal quadric_curvature's (1e-9), and NaN stays only
    where the quadric has none (here: nowhere). A 7-vertex hexagonal cap beside a large torus."""
    t = curvlib.shapes.torus(1.0, 0.4, 24, 12)
    a = np.linspace(0, 2 * np.pi, 6, endpoint=False)
    cap_V = np.r_[[[5.0, 0, 0.3]], np.c_[5 + np.cos(a), np.sin(a), np.zeros(6)]]
    cap_F = np.array([[0, 1 + i, 1 + (i + 1) % 6] for i in range(6)]) + len(t.V)
    V, F = np.vstack([t.V, cap_V]), np.vstack([t.F, cap_F])
    small = np.arange(len(t.V), len(V))
    q = curvlib.quadric_curvature(V, F)
    for degree in (3, 4):
        c = curvlib.jet_curvature(V, F, degree=degree)
        assert np.isfinite(c.kmin).all() and np.isfinite(q.kmin[small]).all()
        np.testing.assert_allclose(c.kmin[small], q.kmin[small], rtol=1e-9, atol=1e-12)
        np.testing.assert_allclose(c.kmax[small], q.kmax[small], rtol=1e-9, atol=1e-12)


# --------------------------------------------------------------------------- interpolate=False (constant term)

def test_constant_term_sphere_convergence():
    """interpolate=False on icospheres of radius 2 (levels 2-4, max error): the default's orders, degree 3
    second order (error ratios measured 4.23, 3.77; the default's 4.20, 3.93), degree 4 fourth order
    (16.1, 14.0; the default's 16.9, 14.8)."""
    ratios = {3: [], 4: []}
    for d in ratios:
        e = []
        for level in (2, 3, 4):
            s = curvlib.shapes.icosphere(level, radius=2.0)
            c = curvlib.jet_curvature(s.V, s.F, degree=d, interpolate=False)
            e.append(max(np.abs(c.kmin - 0.5).max(), np.abs(c.kmax - 0.5).max()))
            check_frames(c, curvlib.vertex_normals(s.V, s.F, "angle"))
        ratios[d] = [e[0] / e[1], e[1] / e[2]]
    assert min(ratios[3]) > 3.5 and min(ratios[4]) > 12, ratios


@pytest.mark.parametrize("name", ["hyperbolic_paraboloid", "monkey_saddle"])
def test_constant_term_order_on_clean_meshes(name):
    """Degree 3, rings 2, resolutions 16-64 of the clean benchmark meshes: the order with a constant term
    is at least the default's (measured 2.21 vs 2.22 on the hyperbolic paraboloid, 2.04 vs 1.96 on the
    monkey saddle; 0.1 of slack for the first)."""
    p0, _ = _study(name, 0.0, _jet(3))
    p, es = _study(name, 0.0, lambda V, F: curvlib.jet_curvature(V, F, interpolate=False))
    assert p > p0 - 0.1 and p > 1.9, (p, p0, es)


def test_constant_term_on_the_command_line(tmp_path):
    """--no-interpolate reaches jet_curvature; --interpolate is the default's result."""
    from curvlib import __main__ as cli

    s = curvlib.shapes.icosphere(3, radius=2.0)
    path = tmp_path / "sphere.ply"
    curvlib.write_mesh(path, s.V + 0.003 * np.random.default_rng(0).standard_normal(s.V.shape), s.F)
    V, F = curvlib.read_mesh(path)
    for flag, interpolate in (("--no-interpolate", False), ("--interpolate", True)):
        out = tmp_path / f"out{flag}.npz"
        assert cli.main([str(path), "--method", "jet", "--radius", "0.5", flag, "-o", str(out)]) == 0
        want = curvlib.jet_curvature(V, F, radius=0.5, interpolate=interpolate)
        np.testing.assert_allclose(np.load(out)["kmax"], want.kmax, rtol=1e-12)
    other = curvlib.jet_curvature(V, F, radius=0.5)
    assert np.abs(np.load(tmp_path / "out--no-interpolate.npz")["kmax"] - other.kmax).max() > 1e-6
