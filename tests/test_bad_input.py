"""Every public function on every case of the bad-input corpus: a documented answer or a MeshError.

The promise: whatever mesh a user brings, curvlib returns finite values (NaN
only where the docstring documents it, one row per input vertex for
per-vertex outputs) or raises :class:`curvlib.MeshError` whose message names
the problem, in reasonable time. The cases are built by
:mod:`curvlib.testing.bad_input` (shared with the book's reliability page).
"""

import subprocess
import sys

import numpy as np
import pytest

import curvlib

from ._bad_corpus import EXPECTED_ERRORS, array_cases, file_cases, run, targets

CASES = array_cases()
TARGETS = targets()
#: Generous bound against hangs, not a timing test: the slowest call measured
#: (dihedral H on 1000 separate tetrahedra) takes about 7 ms on the development machine.
LIMIT = 5.0
#: Words an error message uses to name what is wrong.
NAMING = ("V ", "F ", "face", "vertex", "vertices", "orient", "method", "normal", "area", "manifold", "edge")


def test_corpus_is_large_enough(tmp_path):
    assert len(CASES) + len(file_cases(tmp_path)) >= 40
    assert len({c.name for c in CASES}) == len(CASES)


def test_every_public_mesh_function_is_a_target():
    names = {label for label, *_ in TARGETS}
    for method in curvlib.METHODS:
        assert f"curvature({method})" in names
    for name in ("check_mesh", "angle_defect", "boundary_geodesic_curvature", "cotan_laplacian", "mean_curvature",
                 "edges", "boundary_loops", "boundary_vertices", "oriented_faces", "taubin_curvature"):
        assert name in names


@pytest.mark.parametrize("case", CASES, ids=[c.name for c in CASES])
def test_documented_answer_or_mesh_error(case):
    failures = []
    for label, _, kind, call in TARGETS:
        out = run(call, kind, case.V, case.F, limit=LIMIT)
        assert out.seconds < LIMIT, (label, out.seconds)
        if out.kind == "crash":
            failures.append(f"{label}: {out.message}")
        elif out.kind == "MeshError":
            assert out.message and any(w in out.message for w in NAMING), (label, out.message)
    assert not failures, "\n".join(failures)


@pytest.mark.parametrize("name", sorted(EXPECTED_ERRORS))
def test_rejected_cases_name_the_problem(name):
    case = next(c for c in CASES if c.name == name)
    for label, _, kind, call in TARGETS:
        if label == "check_mesh" or label.startswith("curvature("):
            out = run(call, kind, case.V, case.F)
            assert out.kind == "MeshError", (label, out)
            assert EXPECTED_ERRORS[name] in out.message, (label, out.message)


@pytest.mark.parametrize("name", [c.name for c in CASES if c.name not in EXPECTED_ERRORS])
def test_accepted_cases_pass_check_mesh(name):
    case = next(c for c in CASES if c.name == name)
    V, F = curvlib.check_mesh(case.V, case.F)
    assert V.shape == (np.shape(case.V)[0], 3) and F.shape == (np.shape(case.F)[0], 3)


def test_per_vertex_outputs_keep_isolated_vertices():
    case = next(c for c in CASES if c.name == "isolated vertices")
    n = len(case.V)
    for method in curvlib.METHODS:
        c = curvlib.curvature(case.V, case.F, method=method)
        assert all(len(x) == n for x in c)
        if method not in ("quadric", "jet"):  # a 4-vertex tetrahedron is too small for their fits (documented NaN)
            assert np.isfinite(c.H[:4]).all()
        assert np.isnan(c.H[4:]).all()  # documented: NaN at unreferenced vertices, every method


def test_face_functions_check_f_alone():
    with pytest.raises(curvlib.MeshError, match="ragged"):
        curvlib.edges([[0, 1, 2], [0, 2, 3, 4]])
    with pytest.raises(curvlib.MeshError, match="negative"):
        curvlib.boundary_loops([[0, -1, 2]])
    with pytest.raises(curvlib.MeshError, match="largest supported index"):
        curvlib.orientation_consistent([[0, 1, 2**40]])
    with pytest.raises(curvlib.MeshError, match="n = 3"):
        curvlib.boundary_edge_count([[0, 1, 3]], 3)
    assert curvlib.edges(np.zeros((0, 3), dtype=int)).E.shape == (0, 2)


def _files(tmp_path):
    return file_cases(tmp_path)


def test_read_mesh_on_every_file_case(tmp_path):
    for fc in _files(tmp_path):
        out = run(lambda V, F, p=fc.path: curvlib.read_mesh(p), "read_mesh", np.zeros((1, 3)), [[0, 0, 0]], limit=LIMIT)
        if fc.valid:
            V, F = curvlib.read_mesh(fc.path)
            assert len(F) and np.isfinite(V).all(), fc.name
        else:
            assert out.kind == "MeshError", (fc.name, out)
            assert fc.path.name in out.message, (fc.name, out.message)  # names the file


def test_every_method_on_every_valid_file(tmp_path):
    for fc in _files(tmp_path):
        if not fc.valid:
            continue
        V, F = curvlib.read_mesh(fc.path)
        for label, _, kind, call in TARGETS:
            out = run(call, kind, V, F, limit=LIMIT)
            assert out.kind in ("ok", "MeshError"), (fc.name, label, out.message)


@pytest.mark.parametrize("name, method", [("OBJ with a quad and a triangle", "rusinkiewicz"),
                                          ("PLY binary truncated", "cotan"), ("STL ascii truncated", "taubin"),
                                          ("empty OFF", "quadric"), ("OFF tetrahedron", "corrected")])
def test_command_line_on_file_cases(tmp_path, name, method):
    fc = next(f for f in _files(tmp_path) if f.name == name)
    out = tmp_path / "out.ply"
    p = subprocess.run([sys.executable, "-m", "curvlib", str(fc.path), "--method", method, "-o", str(out)],
                       capture_output=True, text=True, timeout=60)
    if fc.valid:
        assert p.returncode == 0, p.stderr
        V, F, data = curvlib.read_mesh(out, point_data=True)
        assert {"K", "H", "kmin", "kmax"} <= set(data) and len(data["H"]) == len(V)
    else:
        assert p.returncode == 2
        assert "Traceback" not in p.stderr and fc.path.name in p.stderr
