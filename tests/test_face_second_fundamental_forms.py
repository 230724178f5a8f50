"""Tests of curvlib.face_second_fundamental_forms."""

import numpy as np

import curvlib


def test_sphere_faces_exact():
    s = curvlib.shapes.icosphere(2, radius=2.0)
    r = curvlib.face_second_fundamental_forms(s.V, s.F)
    np.testing.assert_allclose(r.II, np.broadcast_to(0.5 * np.eye(2), r.II.shape), atol=1e-12)
    np.testing.assert_allclose(np.einsum("ij,ij->i", r.T, r.B), 0, atol=1e-12)
    np.testing.assert_allclose(np.linalg.norm(r.B, axis=1), 1)


def test_degenerate_face_is_nan():
    V = np.array([[0.0, 0, 0], [1, 0, 0], [0, 1, 0], [2, 0, 0]])
    F = np.array([[0, 1, 2], [0, 3, 1]])      # face 1 has zero area
    II = curvlib.face_second_fundamental_forms(V, F).II
    assert np.isfinite(II[0]).all() and np.isnan(II[1]).all()


def test_least_squares_in_blocks(monkeypatch):
    # the blocked normal equations equal np.linalg.lstsq of the 6 x 3 system, for any block size
    from curvlib import _rusink_core

    rng = np.random.default_rng(2)
    t = curvlib.shapes.torus(n_major=20, n_minor=9)
    V = t.V + rng.normal(size=t.V.shape) * 0.01
    N = curvlib.vertex_normals(V, t.F, weighting="max")
    r = curvlib.face_second_fundamental_forms(V, t.F)
    P, Q = V[t.F], N[t.F]
    for f in range(0, len(t.F), 17):
        e = [P[f, 2] - P[f, 1], P[f, 0] - P[f, 2], P[f, 1] - P[f, 0]]
        dn = [Q[f, 2] - Q[f, 1], Q[f, 0] - Q[f, 2], Q[f, 1] - Q[f, 0]]
        A = np.concatenate([[[x @ r.T[f], x @ r.B[f], 0], [0, x @ r.T[f], x @ r.B[f]]] for x in e])
        y = np.concatenate([[d @ r.T[f], d @ r.B[f]] for d in dn])
        efg = np.linalg.lstsq(A, y, rcond=None)[0]
        np.testing.assert_allclose(r.II[f].ravel(), efg[[0, 1, 1, 2]], rtol=1e-9, atol=1e-9)
    monkeypatch.setattr(_rusink_core, "BLOCK", 13)
    r13 = curvlib.face_second_fundamental_forms(V, t.F)
    for x, y in zip(r13, r):
        np.testing.assert_array_equal(x, y)
