"""check_mesh and MeshError: valid input passes through, each error message names its problem."""

import re

import numpy as np
import pytest

import curvlib
from curvlib import MeshError, check_mesh

TRI_V = [[0.0, 0, 0], [1, 0, 0], [0, 1, 0]]
TRI_F = [[0, 1, 2]]


def test_mesh_error_is_a_value_error():
    assert issubclass(MeshError, ValueError)
    with pytest.raises(ValueError):  # callers that only know ValueError still catch it
        check_mesh(TRI_V, [[0, 1, 5]])


def test_mesh_error_lives_in_curvlib_check_mesh():
    # defined in the _validate toolkit (the checks raise it), shown and pickled as curvlib.check_mesh.MeshError,
    # where users import it from (doctests print that name in tracebacks)
    import pickle
    import sys
    import traceback

    assert MeshError is sys.modules["curvlib.check_mesh"].MeshError and MeshError.__module__ == "curvlib.check_mesh"
    with pytest.raises(MeshError) as info:
        check_mesh(TRI_V, [[0, 1, 5]])
    assert traceback.format_exception_only(info.value)[-1].startswith("curvlib.check_mesh.MeshError: F references vertex 5")
    again = pickle.loads(pickle.dumps(info.value))
    assert type(again) is MeshError and str(again) == str(info.value)


def test_valid_input_is_coerced_to_contiguous_float64_and_int64():
    V_int = [[0, 0, 0], [1, 0, 0], [0, 1, 0]]  # integer coordinates are fine
    F_i32 = np.array([[0, 1, 2]], dtype=np.int32)
    V, F = check_mesh(V_int, F_i32)
    assert V.dtype == np.float64 and F.dtype == np.int64
    assert V.flags.c_contiguous and F.flags.c_contiguous
    np.testing.assert_array_equal(V, np.asarray(V_int, dtype=float))
    np.testing.assert_array_equal(F, F_i32)
    # a Fortran-ordered / strided view also comes back C-contiguous
    V2, F2 = check_mesh(np.asfortranarray(np.eye(3)), np.array([[2, 1, 0, 9]])[:, :3])
    assert V2.flags.c_contiguous and F2.flags.c_contiguous


def test_what_is_not_an_error():
    # unreferenced vertices, duplicate faces and zero-area faces are documented as allowed
    V = [[0.0, 0, 0], [1, 0, 0], [2, 0, 0], [0, 1, 0], [7, 7, 7]]
    F = [[0, 1, 3], [0, 1, 3], [0, 1, 2]]
    V, F = check_mesh(V, F)
    assert V.shape == (5, 3) and F.shape == (3, 3)


# One case per error message; ``match`` checks that the message names the problem
# (the shape, dtype, vertex or face at fault), not just that something failed.
ERRORS = {
    "V ragged": (
        [[0, 0, 0], [1, 0], [0, 1, 0]], TRI_F,
        r"V must be an \(n, 3\) array of coordinates; it is ragged"),
    "V dtype": (
        np.array(TRI_V).astype(str), TRI_F,
        r"V must hold real numbers; got dtype <U"),
    "V complex": (
        np.array(TRI_V) + 1j, TRI_F,
        r"V must hold real numbers; got dtype complex128"),
    "V shape": (
        np.zeros((3, 4)), TRI_F,
        r"V must have shape \(n, 3\); got shape \(3, 4\)$"),  # $: no 2D hint for 4 columns
    "V flat": (
        np.zeros(9), TRI_F,
        r"V must have shape \(n, 3\); got shape \(9,\)$"),
    "V 2D points": (
        np.zeros((3, 2)), TRI_F,
        r"got shape \(3, 2\) \(2D points\? append a zero z-column"),
    "V empty list": (
        [], TRI_F,
        r"V is empty: the mesh has no vertices"),
    "V empty array": (
        np.zeros((0, 3)), TRI_F,
        r"V is empty: the mesh has no vertices"),
    "V non-finite": (
        [[np.nan, 0, 0], [1, 0, 0], [0, np.inf, 0]], TRI_F,
        r"V has non-finite \(NaN or inf\) coordinates at 2 vertices: 0, 2$"),
    "F ragged": (
        TRI_V, [[0, 1, 2], [0, 1, 2, 3]],
        r"F must be an \(m, 3\) array of vertex indices; it is ragged, e.g. mixed triangles and quads"),
    "F float": (
        TRI_V, [[0.0, 1.0, 2.0]],
        r"F must hold integer vertex indices; got dtype float64 \(use F.astype\(np.int64\)"),
    "F bool": (
        TRI_V, np.ones((1, 3), dtype=bool),
        r"F must hold integer vertex indices; got dtype bool"),
    "F shape": (
        TRI_V, [0, 1, 2],
        r"F must have shape \(m, 3\) \(triangles\); got shape \(3,\)$"),
    "F quads": (
        TRI_V, [[0, 1, 2, 0]],
        r"got shape \(1, 4\) \(quads or polygons\? triangulate them first"),
    "F empty list": (
        TRI_V, [],
        r"F is empty: the mesh has no faces"),
    "F empty int array": (
        TRI_V, np.zeros((0, 3), dtype=np.int64),
        r"F is empty: the mesh has no faces"),
    "F empty float array": (  # np.empty((0, 3)) defaults to float: still "empty", not "dtype"
        TRI_V, np.zeros((0, 3)),
        r"F is empty: the mesh has no faces"),
    "F negative": (
        TRI_V, [[0, 1, 2], [0, 1, -1]],
        r"F has negative vertex indices in 1 face, e.g. face 1: \[0, 1, -1\] \(faces 1\)"),
    "F out of range": (
        TRI_V, [[0, 1, 2], [0, 3, 1]],
        r"F references vertex 3 \(face 1: \[0, 3, 1\]\), but V has only 3 vertices \(valid indices 0\.\.2\)"),
    "F out of range, one vertex": (
        [[0.0, 0, 0]], TRI_F,
        r"F references vertex 2 \(face 0: \[0, 1, 2\]\), but V has only 1 vertex \(valid indices 0\.\.0\)"),
    "F repeats a vertex": (
        TRI_V, [[0, 1, 2], [1, 1, 2]],
        r"^1 face repeats a vertex, e.g. face 1: \[1, 1, 2\] \(faces 1\)"),
    "F repeat, plural": (
        TRI_V, [[0, 0, 2], [0, 1, 2], [2, 1, 2]],
        r"^2 faces repeat a vertex, e.g. face 0: \[0, 0, 2\] \(faces 0, 2\)"),
}


@pytest.mark.parametrize("V, F, match", ERRORS.values(), ids=ERRORS.keys())
def test_error_message_names_the_problem(V, F, match):
    with pytest.raises(MeshError, match=match):
        check_mesh(V, F)


def test_long_lists_of_bad_faces_are_abbreviated():
    F = np.array([[0, 1, 2]] + [[0, 1, -1]] * 7)  # faces 1..7 are bad
    with pytest.raises(MeshError, match=re.escape("in 7 faces, e.g. face 1: [0, 1, -1] (faces 1, 2, 3, 4, 5 (and 2 more))")):
        check_mesh(TRI_V, F)


def test_vertex_errors_come_before_face_errors():
    # both V and F are bad: the message is about V, which is checked first
    with pytest.raises(MeshError, match="^V has non-finite"):
        check_mesh([[np.nan, 0, 0]], [[0, 1, 2]])


def test_every_public_mesh_function_validates(tetrahedron):
    V, F = tetrahedron
    bad_F = F.copy()
    bad_F[0, 0] = 99
    for f in (curvlib.edge_lengths, curvlib.internal_angles, curvlib.face_areas, curvlib.corner_areas,
              curvlib.vertex_areas, curvlib.euler_characteristic, curvlib.angle_defect,
              curvlib.boundary_geodesic_curvature, curvlib.gaussian_curvature):
        with pytest.raises(MeshError, match="F references vertex 99"):
            f(V, bad_F)


def test_huge_unsigned_index_is_not_called_negative():
    _c = curvlib
    V = np.eye(3)
    for big in (2**63 + 5, 2**64 - 1):
        F = np.array([[0, 1, big]], dtype=np.uint64)
        with pytest.raises(_c.MeshError, match=rf"F references vertex {big} \(face 0: \[0, 1, {big}\]\), but V has only 3"):
            _c.check_mesh(V, F)
        with pytest.raises(_c.MeshError, match=rf"references vertex {big} .*beyond the largest supported index"):
            _c.edges(F)
    np.testing.assert_array_equal(_c.check_mesh(V, np.array([[0, 1, 2]], dtype=np.uint64))[1], [[0, 1, 2]])
