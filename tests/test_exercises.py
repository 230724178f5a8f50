"""curvlib.exercises: each checker accepts a from-scratch solution, rejects shortcuts, names known mistakes."""

import subprocess
import sys

import numpy as np
import pytest
import scipy.sparse as sp
import scipy.sparse.linalg as spla

import curvlib
import curvlib.exercises as ex
from curvlib.angle_defect import angle_defect as imported_angle_defect


# --- from-scratch reference solutions, with switches for the classic mistakes ------------------

def _angles(V, F):
    P = V[F]
    a, b = np.roll(P, -1, axis=1) - P, np.roll(P, -2, axis=1) - P
    return np.arctan2(np.linalg.norm(np.cross(a, b), axis=2), np.einsum("fij,fij->fi", a, b))


def _boundary(F, n):
    E = np.sort(np.concatenate([F[:, [0, 1]], F[:, [1, 2]], F[:, [2, 0]]]), axis=1)
    uniq, count = np.unique(E, axis=0, return_counts=True)
    b = np.zeros(n, dtype=bool)
    b[uniq[count == 1].ravel()] = True
    return b


def my_angle_defect(V, F, *, degrees=False, sign=1, boundary_zero=True):
    θ = _angles(V, F)
    full = 360.0 if degrees else 2 * np.pi
    d = sign * (full - np.bincount(F.ravel(), (np.degrees(θ) if degrees else θ).ravel(), minlength=len(V)))
    if boundary_zero:
        d[_boundary(F, len(V))] = 0.0
    return d


def _area_gradient(V, F):
    P = V[F]
    a, b = np.roll(P, -1, axis=1) - P, np.roll(P, -2, axis=1) - P
    cot = np.einsum("fij,fij->fi", a, b) / np.linalg.norm(np.cross(a, b), axis=2)
    g = np.zeros_like(V)
    for c in range(3):                          # the angle at corner c weights the opposite edge (j, k)
        j, k = F[:, (c + 1) % 3], F[:, (c + 2) % 3]
        d = 0.5 * cot[:, c, None] * (V[j] - V[k])
        np.add.at(g, j, d)
        np.add.at(g, k, -d)
    return g


def my_mean_curvature(V, F, *, area="mixed", factor=0.5, sign=1):
    N = curvlib.vertex_normals(V, F, "max")
    return sign * factor * np.einsum("ij,ij->i", _area_gradient(V, F), N) / curvlib.vertex_areas(V, F, area)


def my_taubin(V, F, *, sign=-1, invert=True, order=True):
    N = curvlib.vertex_normals(V, F)
    kmin, kmax = np.zeros(len(V)), np.zeros(len(V))
    area = curvlib.face_areas(V, F)
    for v in range(len(V)):
        faces = np.flatnonzero((F == v).any(axis=1))
        w = {}
        for f in faces:
            for u in F[f]:
                if u != v:
                    w[u] = w.get(u, 0.0) + area[f]
        n = N[v]
        M = np.zeros((3, 3))
        for u, wu in w.items():
            d = V[u] - V[v]
            t = d - (d @ n) * n
            t /= np.linalg.norm(t)
            M += wu * (sign * 2 * (n @ d) / (d @ d)) * np.outer(t, t)
        M /= sum(w.values())
        e1 = np.cross(n, [1.0, 0, 0] if abs(n[0]) < 0.9 else [0, 1.0, 0])
        e1 /= np.linalg.norm(e1)
        T = np.stack([e1, np.cross(n, e1)], axis=1)
        l1, l2 = np.linalg.eigvalsh(T.T @ M @ T)
        kmin[v], kmax[v] = (3 * l1 - l2, 3 * l2 - l1) if invert else (l1, l2)
    return (kmin, kmax) if order else (kmax, kmin)


def my_face_form(V, F, N, *, typeset=False, sign=1, raw_frame=False, labels="opposite", four=False):
    out = np.zeros((len(F), 2, 2))
    for f, (i0, i1, i2) in enumerate(F):
        p, n = V[[i0, i1, i2]], N[[i0, i1, i2]]
        e = [p[2] - p[1], p[0] - p[2], p[1] - p[0]]
        dn = [n[2] - n[1], n[0] - n[2], n[1] - n[0]]
        if labels == "from":   # e_i paired with the normal difference of the edge leaving vertex i
            dn = [n[1] - n[0], n[2] - n[1], n[0] - n[2]]
        nf = np.cross(e[2], -e[1])
        nf /= np.linalg.norm(nf)
        T = e[0] / np.linalg.norm(e[0])
        B = np.cross(nf, T)
        if raw_frame:   # orthogonal, not orthonormal: T = e0 itself, B of unit length
            T = e[0]
        rows, rhs = [], []
        for ei, di, (a, b) in zip(e, dn, [(2, 1), (0, 2), (1, 0)]):
            rows += [[ei @ T, ei @ B, 0], [0, ei @ T, ei @ B]]
            rhs += [di @ T, (n[a] @ n[b]) if typeset else di @ B]
        if four:   # the four entries solved independently, no symmetry: [u v 0 0] . (e f f' g)
            R4 = []
            for ei in e:
                R4 += [[ei @ T, ei @ B, 0, 0], [0, 0, ei @ T, ei @ B]]
            y = np.linalg.lstsq(np.array(R4), np.array(rhs), rcond=None)[0]
            out[f] = sign * y.reshape(2, 2)
            continue
        x = np.linalg.lstsq(np.array(rows), np.array(rhs), rcond=None)[0]
        out[f] = sign * np.array([[x[0], x[1]], [x[1], x[2]]])
    return out


def my_flow_step(V, F, dt, *, explicit=False, mass="mixed", sign=1):
    L, M = curvlib.cotan_laplacian(V, F), curvlib.mass_matrix(V, F, mass)
    if explicit:
        return V + dt * (L @ V) / M.diagonal()[:, None]
    return spla.spsolve(sp.csc_matrix(M - sign * dt * L), M @ V)


# --- correct solutions pass quietly ---------------------------------------------------------

@pytest.mark.parametrize("check, fn", [
    (ex.check_angle_defect, my_angle_defect),
    (ex.check_mean_curvature, my_mean_curvature),
    (ex.check_taubin_tensor, my_taubin),
    (ex.check_face_second_fundamental_form, my_face_form),
    (ex.check_implicit_flow_step, my_flow_step),
])
def test_a_correct_solution_passes(check, fn):
    assert check(fn) is None


# --- the stubs are not solutions -----------------------------------------------------------------

@pytest.mark.parametrize("check, stub", [
    (ex.check_angle_defect, ex.stubs.angle_defect),
    (ex.check_mean_curvature, ex.stubs.mean_curvature),
    (ex.check_taubin_tensor, ex.stubs.taubin_curvature),
    (ex.check_face_second_fundamental_form, ex.stubs.face_second_fundamental_form),
    (ex.check_implicit_flow_step, ex.stubs.implicit_flow_step),
])
def test_a_stub_is_reported_as_not_implemented(check, stub):
    with pytest.raises(AssertionError, match="not implemented yet"):
        check(stub)


# --- shortcuts through curvlib are detected ------------------------------------------------------

def _via_helper(V, F):
    return curvlib.gaussian_curvature(V, F) * curvlib.vertex_areas(V, F)


def _hidden(V, F):
    return _via_helper(V, F)                    # not visible in this function's names: caught at run time


@pytest.mark.parametrize("check, fn, name", [
    (ex.check_angle_defect, lambda V, F: curvlib.angle_defect(V, F), "curvlib.angle_defect"),
    (ex.check_angle_defect, lambda V, F: imported_angle_defect(V, F), "curvlib.angle_defect"),
    (ex.check_angle_defect, _hidden, "curvlib.gaussian_curvature"),
    (ex.check_angle_defect, lambda V, F: 2 * np.pi - np.bincount(F.ravel(), curvlib.internal_angles(V, F).ravel()),
     "curvlib.internal_angles"),
    (ex.check_mean_curvature, lambda V, F: curvlib.mean_curvature(V, F), "curvlib.mean_curvature"),
    (ex.check_mean_curvature, lambda V, F: curvlib.curvature(V, F, method="cotan").H, "curvlib.curvature"),
    (ex.check_taubin_tensor, lambda V, F: tuple(curvlib.taubin_curvature(V, F))[2:4], "curvlib.taubin_curvature"),
    (ex.check_face_second_fundamental_form, lambda V, F, N: curvlib.face_second_fundamental_forms(V, F, normals=N).II,
     "curvlib.face_second_fundamental_forms"),
])
def test_a_shortcut_through_curvlib_is_rejected(check, fn, name):
    with pytest.raises(AssertionError, match=f"calls {name}"):
        check(fn)


def test_calling_the_checker_private_oracle_is_rejected():
    from curvlib.exercises.check_implicit_flow_step import _step

    with pytest.raises(AssertionError, match="calls curvlib.exercises.check_implicit_flow_step._step"):
        ex.check_implicit_flow_step(lambda V, F, dt: _step(V, F, dt))


def test_a_swallowed_shortcut_still_fails():
    def sneaky(V, F):
        try:
            return curvlib.angle_defect(V, F)
        except RuntimeError:
            return np.zeros(len(V))

    with pytest.raises(AssertionError, match="calls curvlib.angle_defect"):
        ex.check_angle_defect(sneaky)


def test_curvlib_is_restored_after_a_check():
    with pytest.raises(AssertionError):
        ex.check_angle_defect(lambda V, F: curvlib.angle_defect(V, F))
    V = np.array([[0.0, 0, 0], [1, 0, 0], [0, 1, 0], [0, 0, 1]])
    F = [[0, 2, 1], [0, 3, 2], [0, 1, 3], [1, 2, 3]]
    assert np.isclose(curvlib.angle_defect(V, F)[0], np.pi / 2)
    assert np.isclose(curvlib.mean_curvature(*(lambda s: (s.V, s.F))(curvlib.shapes.icosphere(2, 2.0)))[0], 0.5)


# --- known mistakes get the right diagnosis ------------------------------------------------------

def _flip(V, F):
    return my_mean_curvature(V, F, sign=-1)


@pytest.mark.parametrize("check, fn, hint", [
    (ex.check_angle_defect, lambda V, F: my_angle_defect(V, F, degrees=True), "degrees instead of radians"),
    (ex.check_angle_defect, lambda V, F: my_angle_defect(V, F, sign=-1), "a sign flip"),
    (ex.check_angle_defect, lambda V, F: my_angle_defect(V, F, boundary_zero=False),
     "boundary vertices treated as interior"),
    (ex.check_mean_curvature, _flip, "a sign flip"),
    (ex.check_mean_curvature, lambda V, F: my_mean_curvature(V, F, factor=1.0), "a factor 2"),
    (ex.check_mean_curvature, lambda V, F: my_mean_curvature(V, F, factor=0.25), "a factor 1/2"),
    (ex.check_mean_curvature, lambda V, F: my_mean_curvature(V, F, area="barycentric"), "barycentric vertex areas"),
    (ex.check_taubin_tensor, lambda V, F: my_taubin(V, F, sign=1), "erratum 3"),
    (ex.check_taubin_tensor, lambda V, F: my_taubin(V, F, invert=False), "invert them"),
    (ex.check_taubin_tensor, lambda V, F: my_taubin(V, F, order=False), "swapped"),
    (ex.check_face_second_fundamental_form, lambda V, F, N: my_face_form(V, F, N, sign=-1), "a sign flip"),
    (ex.check_face_second_fundamental_form, lambda V, F, N: my_face_form(V, F, N, typeset=True), "erratum 5"),
    (ex.check_face_second_fundamental_form, lambda V, F, N: my_face_form(V, F, N, labels="from"), "erratum 6"),
    (ex.check_face_second_fundamental_form, lambda V, F, N: my_face_form(V, F, N, raw_frame=True), "erratum 7"),
    (ex.check_implicit_flow_step, lambda V, F, dt: my_flow_step(V, F, dt, explicit=True), "explicit"),
    (ex.check_implicit_flow_step, lambda V, F, dt: my_flow_step(V, F, dt, sign=-1), "the sign of L"),
    (ex.check_implicit_flow_step, lambda V, F, dt: my_flow_step(V, F, 2 * dt), "a factor 2 in the time step"),
    (ex.check_implicit_flow_step, lambda V, F, dt: my_flow_step(V, F, dt, mass="barycentric"), "barycentric"),
])
def test_a_known_mistake_is_diagnosed(check, fn, hint):
    with pytest.raises(AssertionError, match="Likely cause") as info:
        check(fn)
    assert hint in str(info.value)
    assert "expected" in str(info.value) and "got" in str(info.value) and "mesh" in str(info.value)


def test_the_message_names_mesh_vertex_and_values():
    with pytest.raises(AssertionError) as info:
        ex.check_angle_defect(lambda V, F: my_angle_defect(V, F, degrees=True))
    msg = str(info.value)
    assert msg.startswith("check_angle_defect: wrong angle defect on the mesh 'icosphere of radius 1.5 (closed)' at vertex")


def test_wrong_shape_and_errors_are_reported():
    with pytest.raises(AssertionError, match=r"must have shape \(162,\)"):
        ex.check_angle_defect(lambda V, F: my_angle_defect(V, F)[:-1])
    with pytest.raises(AssertionError, match="raised ZeroDivisionError"):
        ex.check_angle_defect(lambda V, F: 1 / 0)
    with pytest.raises(AssertionError, match="not symmetric"):
        ex.check_face_second_fundamental_form(lambda V, F, N: my_face_form(V, F, N) + [[0, 1e-3], [0, 0]])


def test_import_curvlib_does_not_import_the_exercises():
    code = "import sys, curvlib; assert 'curvlib.exercises' not in sys.modules"
    subprocess.run([sys.executable, "-c", code], check=True)


def test_an_unsymmetric_face_form_is_diagnosed():
    """Solving the four entries of II independently gives a non-symmetric tensor: erratum 8."""
    with pytest.raises(AssertionError, match="erratum 8"):
        ex.check_face_second_fundamental_form(lambda V, F, N: my_face_form(V, F, N, four=True))
