"""Tests of curvlib.quadric_curvature (height-function fit)."""

import numpy as np
import pytest

import curvlib

from ._curvature_meshes import check_cylinder, check_frames, measured_order
from ._discrete_meshes import tetrahedron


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
    V, F = tetrahedron()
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
    for bad in (0, 1, "no", None, np.array([False])):
        with pytest.raises(curvlib.MeshError, match="interpolate must be True .* or False"):
            curvlib.quadric_curvature(s.V, s.F, interpolate=bad)
    with pytest.raises(curvlib.MeshError, match="interpolate must be True"):
        curvlib.curvature(s.V, s.F, "quadric", interpolate=0)
    with pytest.raises(curvlib.MeshError, match="does not take option.s. interpolate"):
        curvlib.curvature(s.V, s.F, "rusinkiewicz", interpolate=False)


def _reference_quadric(V, F, rings, N, constant=False):
    """Straightforward per-vertex quadric fit (loops; small meshes only): the specification.

    With `constant`, the design has a column of ones (z = ... + f) and the vertex itself is a data point.
    """
    n = len(V)
    nbrs = [set() for _ in range(n)]
    for f in F:
        for a in f:
            nbrs[a].update(int(b) for b in f)
    def ring(i, k):
        R = {i} if nbrs[i] else set()
        for _ in range(k):
            R = R.union(*[nbrs[j] for j in R]) if R else R
        return R
    T1, T2 = curvlib._tensor_frames.tangent_frames(N)
    P = V[F]
    h = np.linalg.norm(P - np.roll(P, 1, axis=1), axis=2).mean()
    out = np.full((n, 2), np.nan)
    dirs = np.full((n, 2, 3), np.nan)
    for i in range(n):
        R = ring(i, rings)
        if len(R) - 1 < 6:
            R = ring(i, rings + 3)
        if len(R) - 1 < 6 or np.linalg.norm(N[i]) < 0.5:
            continue
        q = (V[sorted(R)] - V[i]) / h
        x, y, z = q @ T1[i], q @ T2[i], q @ N[i]
        Phi = np.c_[x * x, x * y, y * y, x, y] if not constant else np.c_[x * x, x * y, y * y, x, y, np.ones_like(x)]
        M = Phi.T @ Phi
        dg = np.sqrt(np.diag(M))
        dg[dg == 0] = 1.0
        lam = np.linalg.eigvalsh(M / np.outer(dg, dg))
        if not lam[0] > 1e-10 * lam[-1]:
            continue
        a, b, c, d, e = np.linalg.lstsq(Phi, z, rcond=None)[0][:5]
        # shape operator I^-1 II of the graph, in the (t1, t2) parameter basis, as a 3D tangent map
        W = np.sqrt(1 + d * d + e * e)
        I = np.array([[1 + d * d, d * e], [d * e, 1 + e * e]])
        II = -np.array([[2 * a, b], [b, 2 * c]]) / W
        S = np.linalg.solve(I, II) / h
        # eigenvectors in parameter space -> 3D tangent vectors of the graph (1, 0, d), (0, 1, e)
        w, U = np.linalg.eig(S)
        k = np.argsort(w.real)
        # the graph's principal directions (local coordinates), rotated minimally from the graph's
        # normal m onto the vertex normal (0, 0, 1), then to world coordinates
        m = np.array([-d, -e, 1.0]) / W
        wv = np.cross(m, [0.0, 0.0, 1.0])
        wx = np.array([[0, -wv[2], wv[1]], [wv[2], 0, -wv[0]], [-wv[1], wv[0], 0]])
        Rot = np.eye(3) + wx + wx @ wx / (1 + m[2])
        for j, col in enumerate(k):
            v = Rot @ np.array([U[0, col].real, U[1, col].real, d * U[0, col].real + e * U[1, col].real])
            v = np.c_[T1[i], T2[i], N[i]] @ v
            dirs[i, j] = v / np.linalg.norm(v)
        out[i] = w.real[k]
    return out, dirs


@pytest.mark.parametrize("interpolate", [True, False])
@pytest.mark.parametrize("rings", [1, 2, 3])
def test_agrees_with_a_per_vertex_reference(rings, interpolate):
    # an irregular, noisy, open mesh with a few tiny neighbourhoods (grid corners at rings=1)
    rng = np.random.default_rng(3)
    m = curvlib.shapes.spherical_cap(2)
    V = m.V + 0.01 * rng.standard_normal(m.V.shape)
    F = m.F
    N = curvlib.vertex_normals(V, F, "angle")
    c = curvlib.quadric_curvature(V, F, rings=rings, interpolate=interpolate)
    ref, dirs = _reference_quadric(V, F, rings, N, constant=not interpolate)
    assert np.array_equal(np.isnan(c.kmin), np.isnan(ref[:, 0]))
    ok = ~np.isnan(ref[:, 0])
    np.testing.assert_allclose(c.kmin[ok], ref[ok, 0], rtol=1e-9, atol=1e-9)
    np.testing.assert_allclose(c.kmax[ok], ref[ok, 1], rtol=1e-9, atol=1e-9)
    sep = ok & (ref[:, 1] - ref[:, 0] > 1e-6)
    for got, j in ((c.dmin, 0), (c.dmax, 1)):
        assert np.abs(np.abs(np.einsum("ij,ij->i", got[sep], dirs[sep, j])) - 1).max() < 1e-9


def test_conditioning_test_is_the_eigenvalue_test():
    # the LDL^T-bound test decides exactly like lam_min > 1e-10 lam_max of the
    # unit-diagonal normal matrix, on fits from well-posed to exactly singular
    from curvlib import _polyfit

    lay = _polyfit.layout(2)
    rng = np.random.default_rng(0)
    S, Mn, Mr, dgs = [], [], [], []
    for delta in np.r_[np.logspace(-12, 0, 400), 0.0]:
        x = rng.uniform(-1, 1, 12)
        y = delta * rng.uniform(-1, 1, 12) + 0.3 * x   # nearly on a line
        z = rng.uniform(-1, 1, 12)
        x2, xy, y2 = x * x, x * y, y * y
        Phi = np.c_[x2, xy, y2, x, y]
        M = Phi.T @ Phi
        P = np.c_[x, y, x2, xy, y2]                      # the kernel's order of the unknowns
        s = np.empty(lay["nmom"] + lay["n"])
        s[lay["M"]] = P.T @ P
        s[lay["nmom"]:] = P.T @ z
        S.append(s)
        dg = np.sqrt(np.diag(M))
        Mn.append(M / np.outer(dg, dg))
        Mr.append(Phi.T @ z / dg)
        dgs.append(dg)
    S = np.array(S).T
    lam = np.linalg.eigvalsh(np.array(Mn))
    expected = lam[:, 0] > 1e-10 * lam[:, -1]
    coef, ok = _polyfit.solve(S, lay)      # (a, b, c, d, e): the order of Phi
    assert expected.any() and not expected.all()
    assert np.array_equal(ok, expected)
    # the eigenvalue fallback was exercised: trace(Mn^-1) in the band the LDL^T bounds leave open
    pos = lam[:, 0] > 0
    tr = (1.0 / lam[pos]).sum(axis=1)
    band = (tr >= 0.5 / (5 * 1e-10)) & (tr <= 2 * 5 / 1e-10)
    assert band.sum() >= 3 and (band & expected[pos]).any()
    # the accepted fits solve their (scaled) normal equations, backward stably
    for i in np.flatnonzero(ok):
        M, r = np.array(Mn[i]), Mr[i]
        assert np.linalg.norm(M @ (coef[:, i] * dgs[i]) - r) <= 1e-12 * np.linalg.norm(M, 2) * np.linalg.norm(coef[:, i] * dgs[i])


def test_fit_normals_and_length_on_awkward_input():
    # the fits take vertex_normals(..., "angle") and h = the mean side length of the faces; an unreferenced
    # vertex (k + 2 is only in a degenerate face), a degenerate (collinear) face and a face with its reversed
    # duplicate (cancelling normals at its vertices) give zero normals there
    from curvlib._normals import vertex_normals_cm
    from curvlib._polyfit import mean_side_length

    s = curvlib.shapes.spherical_cap(3)
    rng = np.random.default_rng(5)
    V = np.r_[s.V + 0.01 * rng.standard_normal(s.V.shape), [[3.0, 3, 3], [3, 3, 4], [3, 3, 5]]]
    k = len(s.V)
    F = np.r_[s.F, [[k, k + 1, k + 2]], [[0, 1, k]], [[1, 0, k]]]
    V[k + 2] = 2 * V[k + 1] - V[k]
    N = vertex_normals_cm(np.ascontiguousarray(V.T), np.ascontiguousarray(F.T), len(V), "angle").T
    np.testing.assert_array_equal(N, curvlib.vertex_normals(V, F, "angle"))
    assert not N[k + 2].any() and not N[k].any()
    P = V[F]
    assert mean_side_length(V, F) == pytest.approx(np.linalg.norm(P - np.roll(P, 1, axis=1), axis=2).mean(), rel=1e-14)


def test_high_valence_vertex():
    # a disk around a vertex of valence 255: 8-bit path counts of the ring products would
    # wrap to 0 there and drop neighbours; the fit must use every neighbour
    k = 255
    a = np.linspace(0, 2 * np.pi, k, endpoint=False)
    V = np.r_[[[0, 0, 0.0]], np.c_[np.cos(a), np.sin(a), 0.1 * np.cos(2 * a)],
              np.c_[2 * np.cos(a + 0.01), 2 * np.sin(a + 0.01), 0.4 * np.cos(2 * a)]]
    i = np.arange(k)
    F = np.r_[np.c_[np.zeros(k, int), 1 + i, 1 + (i + 1) % k], np.c_[1 + i, 1 + k + i, 1 + (i + 1) % k],
              np.c_[1 + (i + 1) % k, 1 + k + i, 1 + k + (i + 1) % k]]
    c = curvlib.quadric_curvature(V, F, rings=1)
    ref, _ = _reference_quadric(V, F, 1, curvlib.vertex_normals(V, F, "angle"))
    np.testing.assert_allclose(c.kmin, ref[:, 0], rtol=1e-9, atol=1e-9)
    np.testing.assert_allclose(c.kmax, ref[:, 1], rtol=1e-9, atol=1e-9)


# --------------------------------------------------------------------------- interpolate=False (constant term)

def test_constant_term_on_a_quadric_graph_with_a_lifted_vertex():
    """z = 0.3 x^2 - 0.2 y^2 is in both fitted families: both exact at the origin. With the origin's
    vertex lifted by 0.05 off the graph, the fit through it is pulled (max error of kmin, kmax there
    measured 0.55), the fit with a constant term much less (0.12: the vertex is one of its 25 points);
    asserted < 0.3 of it."""
    x, y = np.meshgrid(np.linspace(-1, 1, 9), np.linspace(-1, 1, 9), indexing="ij")
    V = np.c_[x.ravel(), y.ravel(), (0.3 * x * x - 0.2 * y * y).ravel()]
    F = curvlib.shapes.grid_faces(9, 9, periodic_u=False, periodic_v=False)
    N = np.zeros_like(V)
    N[:, 2] = 1.0
    o = 40   # the origin
    c = curvlib.quadric_curvature(V, F, normals=N, interpolate=False)
    np.testing.assert_allclose([c.kmin[o], c.kmax[o]], [-0.6, 0.4], atol=1e-12)
    np.testing.assert_allclose(np.abs(c.dmax[o]), [0, 1, 0], atol=1e-12)
    V[o, 2] += 0.05
    err = []
    for interpolate in (True, False):
        c = curvlib.quadric_curvature(V, F, normals=N, interpolate=interpolate)
        err.append(max(abs(c.kmin[o] + 0.6), abs(c.kmax[o] - 0.4)))
    assert err[1] < 0.3 * err[0], err


@pytest.mark.parametrize("name", ["torus", "paraboloid"])
def test_constant_term_second_order_convergence(name):
    """On clean meshes the fit with a constant term keeps the default's order (measured 2.16 vs 2.10 on the
    torus, 1.97 vs 1.96 on the paraboloid; 0.1 of slack)."""
    p0, _ = measured_order(curvlib.quadric_curvature, name)
    p, errors = measured_order(lambda V, F: curvlib.quadric_curvature(V, F, interpolate=False), name)
    assert p > p0 - 0.1 and p > 1.7, (p, p0, errors)


def test_constant_term_sphere_convergence():
    """Icospheres of radius 2, levels 2-4, max error: error ratios 4.19, 3.80 with the constant term
    (the default's 4.20, 3.92), asserted > 3.3 as the default's test."""
    errors = []
    for level in (2, 3, 4):
        s = curvlib.shapes.icosphere(level, radius=2.0)
        c = curvlib.quadric_curvature(s.V, s.F, interpolate=False)
        errors.append(max(np.abs(c.kmin - 0.5).max(), np.abs(c.kmax - 0.5).max()))
        check_frames(c, curvlib.vertex_normals(s.V, s.F, "angle"))
    assert errors[0] / errors[1] > 3.3 and errors[1] / errors[2] > 3.3, errors

