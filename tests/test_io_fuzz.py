"""Property-based fuzzing of read_mesh: mutated files end in a mesh or a MeshError, quickly.

Valid files of every format (OBJ, OFF, PLY ascii and binary of both byte
orders with face properties, STL binary and ASCII; VTK legacy ASCII and
binary, with triangle strips and as an unstructured grid, VTK XML ASCII and
binary, as PyVista writes them; GLB and glTF with embedded buffers, as
trimesh writes them) are mutated by hypothesis: truncated, bytes flipped,
bytes inserted, counts in headers replaced by wrong or huge numbers,
non-UTF-8 bytes spliced in. Every read must return a valid mesh or raise
:class:`curvlib.MeshError`, never another exception (a MemoryError from a
huge allocation included) or a crash, within a second, and print nothing
(VTK's messages become the MeshError).
"""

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


def _valid_files():
    s = curvlib.shapes.icosphere(1)
    V, F = s.V, s.F
    files = {}
    import pathlib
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


@settings(max_examples=400, deadline=None, suppress_health_check=[HealthCheck.too_slow, HealthCheck.function_scoped_fixture])
@given(mutated())
def test_mutated_files_give_a_mesh_or_a_mesh_error(tmp_path_factory, capfd, case):
    name, ext, data = case
    path = tmp_path_factory.mktemp("fuzz") / f"m.{ext}"
    path.write_bytes(data)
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
