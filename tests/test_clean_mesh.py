"""clean_mesh: each step optional, index maps, errors."""

import numpy as np
import pytest

import curvlib
from curvlib import MeshError


def _dirty():
    s = curvlib.shapes.icosphere(1)
    V = np.r_[s.V, s.V[:5], [[9.0, 9, 9]]]                        # 5 duplicates (unused) and a stray vertex
    F = s.F.copy()
    F[0, 0] = len(s.V)                                             # face 0 uses the copy of its corner
    mid = len(V)
    V = np.r_[V, [(s.V[F[1, 0]] + s.V[F[1, 1]]) / 2]]               # a collinear point on an edge
    F = np.r_[F, [[F[2, 0], F[2, 0], F[2, 1]]], [[F[1, 0], F[1, 1], mid]]]   # a repeat and a zero-area face
    return s, V, F


def test_every_step():
    s, V, F = _dirty()
    c = curvlib.clean_mesh(V, F)
    np.testing.assert_array_equal(c.F, s.F)
    np.testing.assert_array_equal(c.V, s.V)
    assert c.kept_faces.tolist() == list(range(len(s.F)))
    assert c.vertex_map[len(s.V)] == s.F[0, 0] and c.vertex_map[len(s.V) + 5] == -1
    curvlib.check_mesh(c.V, c.F)


def test_steps_are_optional():
    s, V, F = _dirty()
    c = curvlib.clean_mesh(V, F, drop_zero_area=False)
    assert len(c.F) == len(s.F) + 1 and c.kept_faces[-1] == len(F) - 1
    c = curvlib.clean_mesh(V, F, merge=False, drop_unreferenced=False)
    assert len(c.V) == len(V) and c.F[0, 0] == len(s.V)
    c = curvlib.clean_mesh(V, F, drop_repeated=False, drop_zero_area=False, drop_unreferenced=False, merge=False)
    np.testing.assert_array_equal(c.F, F)


def test_nothing_left_says_why():
    with pytest.raises(MeshError, match=r"clean_mesh: no face is left \(1 faces repeat a vertex\)"):
        curvlib.clean_mesh(np.eye(3), [[0, 0, 1]])
    with pytest.raises(MeshError, match=r"clean_mesh: no face is left \(1 faces have zero area\)"):
        curvlib.clean_mesh(np.c_[np.arange(3.0), np.zeros(3), np.zeros(3)], [[0, 1, 2]])
