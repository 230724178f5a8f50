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
