"""Property-based fuzzing of read_mesh: mutated files end in a mesh or a MeshError, quickly.

Valid files of every format (OBJ, OFF, PLY ascii and binary of both byte
orders with face properties, STL binary and ASCII; VTK legacy ASCII and
binary, with triangle strips and as an unstructured grid, VTK XML ASCII and
binary, as PyVista writes them, and legacy version 4.2 files with the older
cell layout, as VTK's writers write them on request; GLB and glTF with
embedded buffers, as trimesh writes them) are mutated by hypothesis:
truncated, bytes flipped, bytes inserted, counts in headers replaced by wrong
or huge numbers, non-UTF-8 bytes spliced in. Every read must return a valid
mesh or raise :class:`curvlib.MeshError`, never another exception (a
MemoryError from a huge allocation included) or a crash, within a second, and
print nothing (VTK's messages become the MeshError).

VTK parses in compiled code, where a malformed file once crashed the process
(a segmentation fault in the legacy reader, see
:func:`test_files_that_crashed_vtk`). So .vtk and .vtp files are read in a
child process (:class:`_Worker`, one for the session, restarted after a
crash): a crash then fails the example, which hypothesis shrinks and reports,
instead of killing pytest.
"""

import json
import pathlib
import re
import select
import subprocess
import sys
import time
import warnings

import numpy as np
import pytest
from hypothesis import HealthCheck, given, settings
from hypothesis import strategies as st

import curvlib

#: Generous bound against hangs and runaway allocations; these files have at most 80 faces and every
#: read measured takes under 10 ms on the development machine.
LIMIT = 1.0
ROOT = pathlib.Path(__file__).resolve().parents[1]


def _valid_files():
    s = curvlib.shapes.icosphere(1)
    V, F = s.V, s.F
    files = {}
    import tempfile

    d = pathlib.Path(tempfile.mkdtemp())
    for name, ext, binary in (("obj", "obj", False), ("off", "off", False), ("ply_ascii", "ply", False),
                              ("ply_le", "ply", True), ("stl_bin", "stl", True), ("stl_ascii", "stl", False)):
        curvlib.write_mesh(d / f"{name}.{ext}", V, F, binary=binary)
        files[name] = (ext, (d / f"{name}.{ext}").read_bytes())
    # big endian with colours and a quality after the index list (PyMeshLab's layout)
    head = ("ply\nformat binary_big_endian 1.0\nelement vertex %d\nproperty float x\nproperty float y\nproperty float z\n"
            "property uchar red\nelement face %d\nproperty list uchar int vertex_indices\nproperty uchar red\n"
            "property float quality\nend_header\n" % (len(V), len(F))).encode()
    vrec = np.zeros(len(V), np.dtype([("p", ">f4", 3), ("r", "u1")]))
    vrec["p"] = V
    frec = np.zeros(len(F), np.dtype([("c", "u1"), ("i", ">i4", 3), ("r", "u1"), ("q", ">f4")]))
    frec["c"], frec["i"] = 3, F
    files["ply_be_props"] = ("ply", head + vrec.tobytes() + frec.tobytes())
    files["obj_slashes"] = ("obj", files["obj"][1].replace(b"\nf ", b"\n# c\xe9\nf ").replace(b" 1\n", b" 1/1/1 # x\n"))
    files.update(_library_files(V, F, d))
    for name, (ext, data) in files.items():   # warm up: VTK and trimesh are imported on the first read
        (d / f"warm_{name}.{ext}").write_bytes(data)
        curvlib.read_mesh(d / f"warm_{name}.{ext}")
        # and trimesh's glTF loader imports every text codec (about 1 s) the first time its JSON is not UTF-8
        (d / f"warm_{name}.{ext}").write_bytes(data[:30] + b"\xe9\xff" + data[30:])
        try:
            with warnings.catch_warnings():
                warnings.simplefilter("ignore", curvlib.MeshWarning)
                curvlib.read_mesh(d / f"warm_{name}.{ext}")
        except curvlib.MeshError:
            pass
    return files


def _library_files(V, F, d):
    """VTK files written by PyVista, glTF by trimesh (both pinned), each with point data or transforms."""
    files = {}
    try:
        import pyvista as pv
    except ImportError:   # pragma: no cover - pinned in requirements.txt
        pv = None
    if pv is not None:
        mesh = pv.PolyData.from_regular_faces(V, F)
        mesh.point_data["h"] = V[:, 0]
        for name, m, ext, binary in (("vtk_bin", mesh, "vtk", True), ("vtk_ascii", mesh, "vtk", False),
                                     ("vtp_bin", mesh, "vtp", True), ("vtp_ascii", mesh, "vtp", False),
                                     ("vtk_strips", mesh.strip(), "vtk", False),
                                     ("vtk_grid", mesh.cast_to_unstructured_grid(), "vtk", True)):
            m.save(d / f"{name}.{ext}", binary=binary)
            files[name] = (ext, (d / f"{name}.{ext}").read_bytes())
        # legacy version 4.2: cells as (count, ids...) lists, the layout whose counts VTK trusts
        from vtkmodules.vtkIOLegacy import vtkPolyDataWriter, vtkUnstructuredGridWriter

        for name, m, writer, binary in (("vtk42_bin", mesh, vtkPolyDataWriter, True),
                                        ("vtk42_strips", mesh.strip(), vtkPolyDataWriter, True),
                                        ("vtk42_grid_ascii", mesh.cast_to_unstructured_grid(),
                                         vtkUnstructuredGridWriter, False)):
            w = writer()
            w.SetInputData(m)
            w.SetFileName(str(d / f"{name}.vtk"))
            w.SetFileVersion(42)
            w.SetFileTypeToBinary() if binary else w.SetFileTypeToASCII()
            w.Write()
            files[name] = ("vtk", (d / f"{name}.vtk").read_bytes())
            assert files[name][1].startswith(b"# vtk DataFile Version 4.2\n")
    try:
        import trimesh
    except ImportError:   # pragma: no cover - pinned in requirements.txt
        trimesh = None
    if trimesh is not None:
        tm = trimesh.Trimesh(V, F, process=False)
        files["glb"] = ("glb", tm.export(file_type="glb"))
        files["gltf_embedded"] = ("gltf", trimesh.exchange.gltf.export_gltf(tm, embed_buffers=True)["model.gltf"])
    return files


FILES = _valid_files()


@st.composite
def mutated(draw):
    name = draw(st.sampled_from(sorted(FILES)))
    ext, data = FILES[name]
    data = bytearray(data)
    for _ in range(draw(st.integers(1, 4))):
        kind = draw(st.sampled_from(["truncate", "flip", "insert", "number", "latin1", "delete"]))
        if not data:
            break
        pos = draw(st.integers(0, len(data) - 1))
        if kind == "truncate":
            data = data[:pos]
        elif kind == "flip":
            data[pos] ^= draw(st.integers(1, 255))
        elif kind == "insert":
            data[pos:pos] = draw(st.binary(min_size=1, max_size=8))
        elif kind == "delete":
            del data[pos:pos + draw(st.integers(1, 16))]
        elif kind == "latin1":
            data[pos:pos] = b"\xe9\xff"
        else:  # replace the digits at or after pos by a wrong or huge count
            digits = [i for i in range(pos, min(len(data), pos + 200)) if chr(data[i]).isdigit()]
            if digits:
                i = digits[0]
                j = i
                while j < len(data) and chr(data[j]).isdigit():
                    j += 1
                data[i:j] = str(draw(st.sampled_from([0, 1, 2, 7, 10**6, 2**31 - 1, 2**32 + 5, 10**30]))).encode()
            elif len(data) >= 84 and ext == "stl":   # binary STL: the facet count
                data[80:84] = np.uint32(draw(st.sampled_from([0, 1, 2**31, 2**32 - 1]))).tobytes()
    return name, ext, bytes(data)


#: The child process that reads a file for :class:`_Worker`: one path per line on stdin, one JSON answer per
#: line on its original stdout (the outcome, the message, the seconds, and what the read printed on fd 1 and 2).
_WORKER = r"""
import json, os, sys, tempfile, time, warnings
import curvlib
answers = os.fdopen(os.dup(1), "w")
for line in sys.stdin:
    with tempfile.TemporaryFile() as printed:
        saved = os.dup(1), os.dup(2)
        os.dup2(printed.fileno(), 1)
        os.dup2(printed.fileno(), 2)
        t = time.perf_counter()
        try:
            with warnings.catch_warnings():
                warnings.simplefilter("ignore", curvlib.MeshWarning)
                V, F = curvlib.read_mesh(line.rstrip("\n"))
        except curvlib.MeshError as err:
            answer = {"outcome": "MeshError", "message": str(err)}
        except BaseException as err:
            answer = {"outcome": type(err).__name__, "message": str(err)}
        else:
            try:
                curvlib.check_mesh(V, F)
                answer = {"outcome": "mesh", "message": ""}
            except curvlib.MeshError as err:
                answer = {"outcome": "invalid mesh", "message": str(err)}
        answer["seconds"] = time.perf_counter() - t
        sys.stdout.flush()
        sys.stderr.flush()
        os.dup2(saved[0], 1)
        os.dup2(saved[1], 2)
        printed.seek(0)
        answer["printed"] = printed.read().decode("utf-8", "replace")
    answers.write(json.dumps(answer) + "\n")
    answers.flush()
"""


class _Worker:
    """read_mesh in a child process, so that a crash of compiled code fails a test instead of killing pytest.

    :meth:`read` returns the child's answer (a dict, see ``_WORKER``) or, if the child died or hung,
    ``{"outcome": "crash", "message": "exit code -11"}``; the next read starts a new child.
    """

    #: A read answers within LIMIT; waiting longer (30 s: a new child imports curvlib and VTK) means a hang.
    TIMEOUT = 30.0

    def __init__(self):
        self.proc = None

    def read(self, path):
        if self.proc is None or self.proc.poll() is not None:
            self.proc = subprocess.Popen([sys.executable, "-c", _WORKER], cwd=ROOT, stdin=subprocess.PIPE,
                                         stdout=subprocess.PIPE, stderr=subprocess.DEVNULL, text=True)
        self.proc.stdin.write(f"{path}\n")
        self.proc.stdin.flush()
        ready, _, _ = select.select([self.proc.stdout], [], [], self.TIMEOUT)
        line = self.proc.stdout.readline() if ready else ""
        if not line:
            if self.proc.poll() is None:
                self.proc.kill()
            code = self.proc.wait()
            self.close()
            return {"outcome": "crash", "message": f"exit code {code}" + ("" if ready else " (killed: no answer)")}
        return json.loads(line)

    def close(self):
        if self.proc is not None:
            self.proc.stdin.close()   # the child's loop ends
            self.proc.wait(timeout=30)
            self.proc.stdout.close()
            self.proc = None


@pytest.fixture(scope="module")
def worker():
    w = _Worker()
    yield w
    w.close()


def _read_in_child(worker, path, name):
    """The checks of the fuzz test on an answer of the worker: a mesh or a MeshError naming the file, quickly, quietly."""
    answer = worker.read(path)
    assert answer["outcome"] in ("mesh", "MeshError"), (name, answer)
    if answer["outcome"] == "MeshError":
        assert path.name in answer["message"], (name, answer["message"])
    assert answer["seconds"] < LIMIT, name
    assert answer["printed"] == "", (name, answer["printed"])


@settings(max_examples=400, deadline=None, suppress_health_check=[HealthCheck.too_slow, HealthCheck.function_scoped_fixture])
@given(mutated())
def test_mutated_files_give_a_mesh_or_a_mesh_error(tmp_path_factory, capfd, worker, case):
    name, ext, data = case
    path = tmp_path_factory.mktemp("fuzz") / f"m.{ext}"
    path.write_bytes(data)
    if ext in ("vtk", "vtp"):   # compiled code: read in the child process
        _read_in_child(worker, path, name)
        return
    t = time.perf_counter()
    try:
        with warnings.catch_warnings():
            warnings.simplefilter("ignore", curvlib.MeshWarning)   # dropped faces: a documented outcome
            V, F = curvlib.read_mesh(path)
    except curvlib.MeshError as err:
        assert path.name in str(err), (name, str(err))
    else:
        curvlib.check_mesh(V, F)
    assert time.perf_counter() - t < LIMIT, name
    out, err = capfd.readouterr()
    assert out == "" and err == "", (name, out, err)


@pytest.mark.parametrize("name", sorted(FILES))
def test_the_unmutated_files_read(tmp_path, name):
    ext, data = FILES[name]
    (tmp_path / f"m.{ext}").write_bytes(data)
    V, F = curvlib.read_mesh(tmp_path / f"m.{ext}")
    assert len(V) == 42 and len(F) == 80


def _ply_be(header_counts=None, nan_vertex=False):
    ext, data = FILES["ply_be_props"]
    if header_counts is not None:
        data = data.replace(b"element face 80", b"element face %d" % header_counts)
    if nan_vertex:
        body = data.index(b"end_header\n") + len(b"end_header\n")
        data = data[:body] + b"\x7f\x80\x00\x01" + data[body + 4:]   # a signalling NaN as x of vertex 0
    return data


@pytest.mark.parametrize("case, message", [
    ("huge face count, binary", r"truncated in the face element: 10+ records need at least"),
    ("signalling NaN in a float32 coordinate", r"non-finite"),
    ("huge index, ascii", r"line \d+: cannot read the face indices"),
])
def test_mutations_found_by_fuzzing(tmp_path, case, message):
    """Each of these once raised another exception (ValueError, RuntimeWarning, IndexError)."""
    if case.startswith("huge face count"):
        data = _ply_be(header_counts=10**30)
    elif case.startswith("signalling"):
        data = _ply_be(nan_vertex=True)
    else:
        data = FILES["ply_ascii"][1].replace(b"\n3 12 18 14\n", b"\n3 12 18 " + str(10**30).encode() + b"\n", 1)
        assert str(10**30).encode() in data
    (tmp_path / "m.ply").write_bytes(data)
    with pytest.raises(curvlib.MeshError, match=message):
        curvlib.read_mesh(tmp_path / "m.ply")


def _legacy(cells, *, binary=True, n=2, key=b"POLYGONS", sep=b" ", types=None, mode=None):
    """A small version 4.2 .vtk file: 4 points, ``key n len(cells)`` (numbers separated by `sep`), the
    cell list, and for an unstructured grid (``types`` given) ``CELL_TYPES``."""
    P = np.array([[0, 0, 0], [1, 0, 0], [0, 1, 0], [1, 1, 0]], ">f4")
    kind = b"POLYDATA" if types is None else b"UNSTRUCTURED_GRID"
    mode = mode or (b"BINARY" if binary else b"ASCII")
    head = b"# vtk DataFile Version 4.2\nx\n%s\nDATASET %s\nPOINTS 4 float\n" % (mode, kind)
    block = (lambda a: np.array(a, ">i4").tobytes()) if binary else (lambda a: b" ".join(b"%d" % x for x in a))
    cells = b"%s%s%d%s%d\n" % (key, sep, n, sep, len(cells)) + block(cells) + b"\n"
    tail = b"" if types is None else b"CELL_TYPES %d\n" % len(types) + block(types) + b"\n"
    return head + (P.tobytes() if binary else b" ".join(b"%g" % x for x in P.ravel())) + b"\n" + cells + tail


def _version5(version):
    """The same two triangles as a binary version-5 file (offsets and connectivity), with the given version text."""
    P = np.array([[0, 0, 0], [1, 0, 0], [0, 1, 0], [1, 1, 0]], ">f4")
    return (b"# vtk DataFile Version " + version.encode("latin-1") + b"\nx\nBINARY\nDATASET POLYDATA\nPOINTS 4 float\n"
            + P.tobytes() + b"\nPOLYGONS 3 6\nOFFSETS vtktypeint64\n" + np.array([0, 3, 6], ">i8").tobytes()
            + b"\nCONNECTIVITY vtktypeint64\n" + np.array([0, 1, 2, 1, 3, 2], ">i8").tobytes() + b"\n")


#: Files on which VTK 9's legacy reader crashed the process (segmentation fault) before read_mesh checked
#: what it trusts (found by running the fuzz strategy in child processes; the first five were mutations of
#: PyVista's files). Before version 5, a cell list is (count, ids...) and VTK copies `count` ids without
#: looking at where the list ends; a version line it cannot parse sends a version-5 file down that path.
VTK_CRASHES = {
    "version 5.\\xe9\\xff1 (non-UTF-8 bytes in the version)": (_version5("5.\xe9\xff1"), "first line is not"),
    "version 4294967301.1 (an overflowing version)": (_version5("4294967301.1"), "first line is not"),
    "version 5. (no minor version)": (_version5("5."), "first line is not"),
    "version 2.1 on a version-5 file": (_version5("2.1"), r"POLYGONS 3 6: the point counts of the cells do not add up"),
    "cell count past the end of the list, binary": (_legacy([3, 0, 1, 2, 70000, 1, 3, 2]), "do not add up to 2 cells"),
    "cell count past the end of the list, ascii": (_legacy([3, 0, 1, 2, 70000, 1, 3, 2], binary=False),
                                                   "do not add up to 2 cells"),
    "huge first cell count, binary": (_legacy([2**31 - 1, 0, 1, 2, 3, 1, 3, 2]), "do not add up to 2 cells"),
    "a keyword with bytes appended (VTK matches its start)": (_legacy([3, 0, 1, 2, 70000, 1, 3, 2], key=b"POLYGONS\xce\x9b"),
                                                              "do not add up to 2 cells"),
    "the mode word with bytes appended (VTK reads BINARY)": (_legacy([3, 0, 1, 2, 70000, 1, 3, 2], mode=b"BINARY\xc7\x88"),
                                                             "do not add up to 2 cells"),
    "counts on the next lines, ascii": (_legacy([3, 0, 1, 2, 70000, 1, 3, 2], binary=False, sep=b"\n"),
                                        "do not add up to 2 cells"),
    # VTK reads a polyhedron's point ids as its face stream (faces, then each face's count and ids): 3, 3, 3
    "a polyhedron cell type (42) without its faces": (_legacy([3, 0, 1, 2, 3, 3, 3, 3], key=b"CELLS", types=[5, 42]),
                                                      "cell 1 has VTK cell type 42, not a surface cell"),
}


@pytest.mark.parametrize("case", sorted(VTK_CRASHES))
def test_files_that_crashed_vtk(tmp_path, worker, case):
    """Each of these killed the Python process inside VTK; now a MeshError (read in a child process)."""
    data, message = VTK_CRASHES[case]
    path = tmp_path / "m.vtk"
    path.write_bytes(data)
    answer = worker.read(path)
    assert answer["outcome"] == "MeshError", (case, answer)
    assert re.search(message, answer["message"]) and path.name in answer["message"], (case, answer["message"])


@pytest.mark.parametrize("binary", [True, False])
def test_legacy_cell_lists_that_fit_still_read(tmp_path, binary):
    """The check is exact: the same small files with counts that fit read as two triangles, and a mixed
    list (a triangle and a quad, walked cell by cell) as three, in this process."""
    (tmp_path / "m.vtk").write_bytes(_legacy([3, 0, 1, 2, 3, 1, 3, 2], binary=binary))
    V, F = curvlib.read_mesh(tmp_path / "m.vtk")
    assert F.tolist() == [[0, 1, 2], [1, 3, 2]]
    (tmp_path / "m.vtk").write_bytes(_legacy([3, 0, 1, 2, 4, 0, 1, 3, 2], binary=binary))
    V, F = curvlib.read_mesh(tmp_path / "m.vtk")
    assert len(F) == 3
    (tmp_path / "m.vtk").write_bytes(_legacy([3, 0, 1, 2, 3, 1, 3, 2], binary=binary, key=b"CELLS", types=[5, 5]))
    assert curvlib.read_mesh(tmp_path / "m.vtk")[1].tolist() == [[0, 1, 2], [1, 3, 2]]
    (tmp_path / "m.vtk").write_bytes(_version5("5.1"))
    assert curvlib.read_mesh(tmp_path / "m.vtk")[1].tolist() == [[0, 1, 2], [1, 3, 2]]


def test_the_worker_reports_a_crash_instead_of_dying_with_it(tmp_path):
    """The child-process guard can fail a test: a read that kills its process comes back as a crash."""
    w = _Worker()
    w.proc = subprocess.Popen([sys.executable, "-c", "import os, sys; sys.stdin.readline(); os.abort()"],
                              stdin=subprocess.PIPE, stdout=subprocess.PIPE, text=True)
    answer = w.read(tmp_path / "m.vtk")
    assert answer["outcome"] == "crash" and answer["message"].startswith("exit code -"), answer
    (tmp_path / "m.obj").write_text("v 0 0 0\nv 1 0 0\nv 0 1 0\nf 1 2 3\n")
    assert w.read(tmp_path / "m.obj")["outcome"] == "mesh"   # and the next read starts a new child
    w.close()
