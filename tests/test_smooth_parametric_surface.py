"""ParametricSurface: sign convention, invariants, non-orthogonal charts (erratum 22), normal curvature,
differentials (Definition 5.1, Proposition 5.1), the numeric bridge, errors; and that ``import curvlib``
does not import sympy."""

import subprocess
import sys

import numpy as np
import pytest
import sympy as sp

import curvlib
from curvlib import MeshError
from curvlib.smooth import (ParametricSurface, catalogue, differential, differential_along_curve,
                            gauss_map_differential, graph, surface_of_revolution)

u, v = sp.symbols("u v", real=True)
s, t = sp.symbols("s t", real=True)


def _torus_points(rng, n=30):
    return rng.uniform(0, 2 * np.pi, n), rng.uniform(0, 2 * np.pi, n)


x, y = sp.symbols("x y", real=True)


@pytest.fixture(scope="module")
def saddle():
    """The graph z = x^2 y - y^3/3 + x y: a non-orthogonal chart (F = f_x f_y != 0)."""
    return graph(x ** 2 * y - y ** 3 / 3 + x * y, x, y)


def _monge_K(f):
    p, q = sp.diff(f, x), sp.diff(f, y)
    return (sp.diff(f, x, 2) * sp.diff(f, y, 2) - sp.diff(f, x, y) ** 2) / (1 + p ** 2 + q ** 2) ** 2


def test_import_curvlib_does_not_import_sympy():
    code = "import curvlib, sys; assert 'sympy' not in sys.modules, 'sympy imported'; curvlib.shapes.torus()"
    subprocess.run([sys.executable, "-c", code], check=True)
    code2 = "import curvlib, sys; curvlib.smooth.catalogue.sphere(); assert 'sympy' in sys.modules"
    subprocess.run([sys.executable, "-c", code2], check=True)


def test_sign_convention_sphere_is_positive_and_II_is_minus_Xij_dot_n():
    S = catalogue.sphere(3)
    assert (S.K, S.H, S.kmin, S.kmax) == (sp.Rational(1, 9),) + (sp.Rational(1, 3),) * 3
    # II_ij = X_i . n_j (curvlib, no minus sign) = -(X_ij . n)
    n_u, n_v = S.n.diff(S.u), S.n.diff(S.v)
    by_dn = sp.Matrix([[S.Xu.dot(n_u), S.Xu.dot(n_v)], [S.Xv.dot(n_u), S.Xv.dot(n_v)]])
    assert (by_dn - S.II).applyfunc(sp.simplify) == sp.zeros(2, 2)
    assert sp.simplify(S.II[0, 0] + S.Xuu.dot(S.n)) == 0
    assert S.II[0, 0].subs(S.u, sp.pi / 2) > 0


@pytest.mark.slow  # sympy sampling, ~11 s loaded
def test_shape_operator_is_gauss_map_differential(saddle, rng):
    S = saddle
    assert S.I[0, 1] != 0
    dn = gauss_map_differential(S)
    X, Y = rng.uniform(-1, 1, 30), rng.uniform(-1, 1, 30)
    np.testing.assert_allclose(S.numeric(dn)(X, Y), S.numeric("S")(X, Y), atol=1e-12)


def test_non_orthogonal_chart_needs_I_inverse(saddle, rng):
    """Erratum 22: K = det II and H = tr II / 2 are wrong when I != identity; det(I^-1 II) is right."""
    S = saddle
    X, Y = rng.uniform(-1, 1, 30), rng.uniform(-1, 1, 30)
    K_true = sp.lambdify((x, y), _monge_K(S.X[2]))(X, Y)
    np.testing.assert_allclose(S.numeric("K")(X, Y), K_true, rtol=1e-11, atol=1e-13)
    np.testing.assert_allclose(S.numeric((S.I.inv() * S.II).det())(X, Y), K_true, rtol=1e-10, atol=1e-13)
    II, I = S.numeric("II")(X, Y), S.numeric("I")(X, Y)
    lam = np.linalg.eigvals(np.linalg.solve(I, II)).real
    np.testing.assert_allclose(np.sort(lam, axis=1), np.c_[S.numeric("kmin")(X, Y), S.numeric("kmax")(X, Y)],
                               rtol=1e-10, atol=1e-13)
    assert np.abs(np.linalg.det(II) - K_true).max() > 0.1
    H_wrong = np.trace(II, axis1=-2, axis2=-1) / 2
    assert np.abs(H_wrong - S.numeric("H")(X, Y)).max() > 0.1


@pytest.mark.slow  # sympy, ~8 s loaded
def test_K_invariant_under_reparametrisation_and_rigid_motion(saddle, rng):
    G = saddle
    # rotation with rational entries (Cayley transform of a skew matrix) plus a translation
    A = sp.Matrix([[0, -1, 2], [1, 0, -3], [-2, 3, 0]]) / 5
    Q = (sp.eye(3) - A).inv() * (sp.eye(3) + A)
    assert (Q.T * Q - sp.eye(3)).applyfunc(sp.simplify) == sp.zeros(3, 3) and Q.det() == 1
    moved = ParametricSurface(tuple(Q * G.X + sp.Matrix([1, -2, 5])), G.params)
    # reparametrise x = s + t^2, y = t (Jacobian 1 > 0: orientation kept)
    rep = ParametricSurface(tuple(G.X.subs({x: s + t ** 2, y: t}, simultaneous=True)), (s, t))
    S_, T_ = rng.uniform(-1, 1, 25), rng.uniform(-1, 1, 25)
    X, Y = S_ + T_ ** 2, T_
    for q in ("K", "H", "kmin", "kmax"):
        np.testing.assert_allclose(moved.numeric(q)(X, Y), G.numeric(q)(X, Y), rtol=1e-10, atol=1e-13, err_msg=q)
        np.testing.assert_allclose(rep.numeric(q)(S_, T_), G.numeric(q)(X, Y), rtol=1e-10, atol=1e-13, err_msg=q)


def test_swapping_parameters_flips_the_normal_and_H(rng):
    T = catalogue.torus(2, 1)
    swapped = ParametricSurface(tuple(T.X), (T.v, T.u), positive=T.positive)
    U, W = _torus_points(rng)
    np.testing.assert_allclose(swapped.numeric("n")(W, U), -T.numeric("n")(U, W), atol=1e-14)
    np.testing.assert_allclose(swapped.numeric("K")(W, U), T.numeric("K")(U, W), rtol=1e-12)
    np.testing.assert_allclose(swapped.numeric("H")(W, U), -T.numeric("H")(U, W), rtol=1e-12)
    np.testing.assert_allclose(swapped.numeric("kmin")(W, U), -T.numeric("kmax")(U, W), rtol=1e-12)
    np.testing.assert_allclose(swapped.numeric("kmax")(W, U), -T.numeric("kmin")(U, W), rtol=1e-12, atol=1e-14)


def test_principal_directions(rng):
    T = catalogue.torus(2, 1)
    assert T.dmax_uv.T * sp.Matrix([1, 0]) == sp.Matrix([[0]])            # the tube circles
    U, W = _torus_points(rng)
    dmin, dmax, n = T.numeric("dmin")(U, W), T.numeric("dmax")(U, W), T.numeric("n")(U, W)
    np.testing.assert_allclose(np.abs(dmin[:, 2]), 0, atol=1e-14)            # parallels are horizontal
    np.testing.assert_allclose(np.einsum("ij,ij->i", dmin, dmax), 0, atol=1e-14)
    np.testing.assert_allclose(np.einsum("ij,ij->i", dmin, n), 0, atol=1e-14)
    # a non-diagonal shape operator: the hyperbolic paraboloid z = x^2 - y^2 rotated by 45 degrees is z = 2xy
    x, y = sp.symbols("x y", real=True)
    G = graph(2 * x * y, x, y)
    X, Y = rng.uniform(-1, 1, 20), rng.uniform(-1, 1, 20)
    for d, k in (("dmin", "kmin"), ("dmax", "kmax")):
        a = G.numeric(d + "_uv")(X, Y)
        II, I = G.numeric("II")(X, Y), G.numeric("I")(X, Y)
        ratio = np.einsum("ni,nij,nj->n", a, II, a) / np.einsum("ni,nij,nj->n", a, I, a)
        np.testing.assert_allclose(ratio, G.numeric(k)(X, Y), rtol=1e-10, err_msg=d)


def test_normal_curvature_forms_agree_and_average_to_H(saddle):
    G = saddle
    th = sp.Symbol("theta", real=True)
    p = {x: sp.Rational(7, 10), y: sp.Rational(-3, 10)}
    kappa = sp.lambdify(th, G.normal_curvature(th).subs(p))
    ths = np.linspace(0, 2 * np.pi, 64, endpoint=False)
    ks = kappa(ths)
    H, kmin, kmax = (float(q.subs(p)) for q in (G.H, G.kmin, G.kmax))
    assert abs(ks.mean() - H) < 1e-12                     # (5.8), trapezoid rule is exact here
    assert kmin - 1e-12 <= ks.min() <= kmin + 1e-2 and kmax - 1e-2 <= ks.max() <= kmax + 1e-12
    c1, c2 = (c.subs(p) for c in G.tangent_frame())
    w = c1 * sp.cos(1) + c2 * sp.sin(1)
    w3 = (G.Xu * w[0] + G.Xv * w[1]).subs(p)
    vals = [float(kappa(1.0)), float(G.normal_curvature(tuple(w)).subs(p)),
            float(G.normal_curvature(tuple(w3)).subs(p))]
    np.testing.assert_allclose(vals, vals[0], rtol=1e-12)


def test_meusnier_curvature_vector_along_a_great_circle():
    S = catalogue.sphere(2)
    c = S.X.subs({S.u: s / 2, S.v: 0})      # unit speed meridian
    k = c.diff(s, 2)
    n = S.n.subs({S.u: s / 2, S.v: 0})
    assert sp.simplify(k.dot(n) + S.normal_curvature((1, 0))) == 0   # k . n = -II(T, T)


def test_differential_does_not_depend_on_the_curve():
    """Proposition 5.1: (5.1) depends only on the velocity, and equals the Jacobian times it."""
    T = catalogue.torus(2, 1)
    phi = T.n                                          # the Gauss map, into S^2
    p, w = (sp.Rational(1, 3), sp.Rational(2, 5)), (sp.Integer(2), sp.Integer(-1))
    line = (p[0] + w[0] * t, p[1] + w[1] * t)
    bent = (p[0] + sp.sin(w[0] * t) + 3 * t ** 2, p[1] + w[1] * t * sp.exp(t))
    other = (p[0] + w[0] * t, p[1] + t)               # different velocity
    a = differential_along_curve(phi, T, line, t)
    b = differential_along_curve(phi, T, bent, t)
    c = differential_along_curve(phi, T, other, t)
    assert (a - b).applyfunc(sp.simplify) == sp.zeros(3, 1)
    assert (a - c).applyfunc(sp.simplify) != sp.zeros(3, 1)
    J = differential(phi, T).subs({T.u: p[0], T.v: p[1]})
    assert (J * sp.Matrix(w) - a).applyfunc(sp.simplify) == sp.zeros(3, 1)
    # dn maps into the tangent plane (Proposition 5.2)
    n_p = T.n.subs({T.u: p[0], T.v: p[1]})
    assert sp.simplify(n_p.dot(a)) == 0


def test_differential_between_parameter_spaces():
    S = catalogue.sphere(1)
    J = differential((2 * S.u, S.v + S.u ** 2), S)
    assert J == sp.Matrix([[2, 0], [2 * S.u, 1]])


def test_surface_of_revolution_matches_catalogue_torus(rng):
    w = sp.Symbol("w", real=True)
    rev = surface_of_revolution(2 + sp.cos(w), sp.sin(w), w)
    T = catalogue.torus(2, 1)
    U, W = _torus_points(rng)
    for q in ("X", "n", "K", "H", "kmin", "kmax"):
        np.testing.assert_allclose(rev.numeric(q)(U, W), T.numeric(q)(U, W), rtol=1e-12, atol=1e-14, err_msg=q)


def _calls(f, n):
    """How many Python and C function calls evaluating f at n points makes (sys.setprofile)."""
    u = np.linspace(0.1, 6.0, n)
    count = [0]

    def profile(frame, event, arg):
        if event in ("call", "c_call"):
            count[0] += 1

    sys.setprofile(profile)
    try:
        f(u, u[::-1])
    finally:
        sys.setprofile(None)
    return count[0]


def test_numeric_bridge_broadcasts_and_is_vectorised():
    S = catalogue.sphere(2)
    assert S.numeric("K")(np.zeros((4, 5)), 0.0).shape == (4, 5)       # constant, broadcast
    assert S.numeric("X")(np.zeros(7), np.zeros((2, 1))).shape == (2, 7, 3)
    assert S.numeric("I")(np.ones(3), np.ones(3)).shape == (3, 2, 2)
    assert S.evaluate("H", 1.0, 2.0).shape == ()
    T = catalogue.torus(2, 1)
    f = T.numeric("K")
    U = np.random.default_rng(0).uniform(0, 6, 10 ** 6)
    K = f(U, U[::-1])
    # vectorised: the number of numpy operations does not grow with the number of points (a Python loop
    # over points would make one call per point); its speed is a benchmark matter, not asserted here
    assert _calls(f, 5) == _calls(f, 5000) > 0
    np.testing.assert_allclose(K[:3], np.cos(U[::-1][:3]) / (2 + np.cos(U[::-1][:3])))


def test_errors_name_the_problem():
    R = sp.Symbol("R", positive=True)
    with pytest.raises(MeshError, match="free symbols R"):
        catalogue.sphere(R).numeric("K")
    with pytest.raises(MeshError, match="unknown quantity 'Q'"):
        catalogue.sphere(1).numeric("Q")
    with pytest.raises(MeshError, match="3 components"):
        ParametricSurface((u, v), (u, v))
    with pytest.raises(MeshError, match="two distinct sympy Symbols"):
        ParametricSurface((u, v, u * v), (u, u))
    with pytest.raises(MeshError, match="2 \\(parameter\\) or 3"):
        catalogue.sphere(1).normal_curvature((1, 2, 3, 4))
    assert issubclass(MeshError, ValueError)


def test_lazy_attribute():
    assert curvlib.smooth.catalogue.sphere is catalogue.sphere
    with pytest.raises(AttributeError, match="no attribute 'nonexistent'"):
        curvlib.nonexistent  # noqa: B018
