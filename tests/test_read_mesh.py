"""read_mesh: every format round-trips; polygons, STL merging, and one test per error message."""

import numpy as np
import pytest

import curvlib
from curvlib import MeshError

from ._discrete_meshes import tetrahedron as _tetra


@pytest.fixture
def sphere():
    s = curvlib.shapes.icosphere(1, radius=1.3)
    return s.V, s.F


@pytest.mark.parametrize("ext,binary", [("ply", True), ("ply", False), ("obj", True), ("off", True)])
def test_exact_round_trip(tmp_path, sphere, ext, binary):
    V, F = sphere
    path = tmp_path / f"m.{ext}"
    curvlib.write_mesh(path, V, F, binary=binary)
    V2, F2 = curvlib.read_mesh(path)
    np.testing.assert_array_equal(V2, V)      # 17 significant digits or raw float64: bit-for-bit
    np.testing.assert_array_equal(F2, F)


@pytest.mark.parametrize("binary", [True, False])
def test_stl_round_trip_merges_duplicated_corners(tmp_path, sphere, binary):
    V, F = sphere
    V = V.astype(np.float32).astype(np.float64)   # STL stores float32
    path = tmp_path / "m.STL"                      # extensions are case-insensitive
    curvlib.write_mesh(path, V, F, binary=binary)
    V2, F2 = curvlib.read_mesh(path)
    assert len(V2) == len(V)                       # 3 corners per facet merged back to 42 vertices
    np.testing.assert_array_equal(V2[F2], V[F])   # same triangles, same corner order
    _, first = np.unique(F.ravel(), return_index=True)
    np.testing.assert_array_equal(V2, V[F.ravel()[np.sort(first)]])   # vertices in order of first appearance


def test_stl_negative_zero_merges_and_collapsed_facets_dropped(tmp_path):
    tri = np.array([[[0.0, 0, 0], [1, 0, 0], [0, 1, 0]], [[-0.0, 0, 0], [0, 1, 0], [0, 0, 1]], [[1, 0, 0], [1, 0, 0], [0, 0, 1]]])
    rec = np.zeros(3, dtype=np.dtype([("n", "<f4", 3), ("p", "<f4", (3, 3)), ("a", "<u2")]))
    rec["p"] = tri
    path = tmp_path / "t.stl"
    path.write_bytes(b"solid but actually binary".ljust(80) + np.uint32(3).tobytes() + rec.tobytes())
    with pytest.warns(curvlib.MeshWarning, match=r"t\.stl: dropped 1 facet with two corners at the same point \(the first: facet 2\)"):
        V, F = curvlib.read_mesh(path)
    assert len(V) == 4 and F.tolist() == [[0, 1, 2], [0, 2, 3]]


def test_obj_polygons_negative_indices_and_slashes(tmp_path):
    path = tmp_path / "q.obj"
    path.write_text("# a quad, then a triangle by relative indices\nmtllib x.mtl\nv 0 0 0\nv 1 0 0\nv 1 1 0\nv 0 1 0\n"
                    "vn 0 0 1\nvt 0 0\ng part\nf 1/1/1 2/1/1 3//1 4\nv 2 0 0\nf -1 -4 -3\nl 1 2\n")
    V, F = curvlib.read_mesh(path)
    assert len(V) == 5
    assert F.tolist() == [[0, 1, 2], [0, 2, 3], [4, 1, 2]]


def test_obj_pentagon_fan(tmp_path):
    path = tmp_path / "p.obj"
    path.write_text("v 0 0 0\nv 1 0 0\nv 2 1 0\nv 1 2 0\nv 0 1 0\nf 1 2 3 4 5\nf -5 -3 -2\n")
    V, F = curvlib.read_mesh(path)
    assert F.tolist() == [[0, 1, 2], [0, 2, 3], [0, 3, 4], [0, 2, 3]]


def test_off_with_comments_and_quads(tmp_path):
    path = tmp_path / "q.off"
    path.write_text("OFF # header\n# comment\n4 1 0\n0 0 0\n1 0 0\n1 1 0\n0 1 0\n4 0 1 2 3 255 0 0\n")
    V, F = curvlib.read_mesh(path)
    assert F.tolist() == [[0, 1, 2], [0, 2, 3]]


def test_ply_binary_mixed_polygons_and_point_data(tmp_path):
    V = np.array([[0.0, 0, 0], [1, 0, 0], [1, 1, 0], [0, 1, 0], [2, 0, 0]])
    H = np.arange(5.0)
    header = ("ply\nformat binary_little_endian 1.0\nelement vertex 5\nproperty float x\nproperty float y\n"
              "property float z\nproperty float H\nelement face 2\nproperty list uchar int vertex_indices\nend_header\n")
    verts = np.column_stack([V, H]).astype("<f4").tobytes()
    faces = (np.uint8(4).tobytes() + np.array([0, 1, 2, 3], "<i4").tobytes()
             + np.uint8(3).tobytes() + np.array([1, 4, 2], "<i4").tobytes())
    path = tmp_path / "mixed.ply"
    path.write_bytes(header.encode() + verts + faces)
    V2, F2, data = curvlib.read_mesh(path, point_data=True)
    np.testing.assert_array_equal(V2, V)
    assert F2.tolist() == [[0, 1, 2], [0, 2, 3], [1, 4, 2]]
    np.testing.assert_array_equal(data["H"], H)


def test_ply_point_data_round_trip(tmp_path, sphere):
    V, F = sphere
    H = curvlib.mean_curvature(V, F)
    for binary in (True, False):
        path = tmp_path / f"d{binary}.ply"
        curvlib.write_mesh(path, V, F, point_data={"H": H, "K": 2 * H}, binary=binary)
        _, _, data = curvlib.read_mesh(path, point_data=True)
        np.testing.assert_array_equal(data["H"], H)
        np.testing.assert_array_equal(data["K"], 2 * H)


# ---- one test per error message ---------------------------------------------------------------

def _err(path, pattern):
    with pytest.raises(MeshError, match=pattern):
        curvlib.read_mesh(path)


def test_error_unknown_extension(tmp_path):
    _err(tmp_path / "m.xyz", r"m\.xyz: unknown mesh format '\.xyz'; read_mesh knows \.obj, \.ply, \.off, \.stl, "
                             r"\.vtk, \.vtp, \.gltf, \.glb$")


def test_error_missing_file_is_file_not_found(tmp_path):
    with pytest.raises(FileNotFoundError):
        curvlib.read_mesh(tmp_path / "nope.obj")


@pytest.mark.parametrize("ext", ["obj", "ply", "off", "stl"])
def test_error_empty_file(tmp_path, ext):
    (tmp_path / f"e.{ext}").write_text("  \n")
    _err(tmp_path / f"e.{ext}", rf"e\.{ext}: the file is empty")


def test_error_no_faces(tmp_path):
    (tmp_path / "v.obj").write_text("v 0 0 0\nv 1 0 0\n")
    _err(tmp_path / "v.obj", r"v\.obj: the file has no faces")


def test_error_obj_bad_coordinates_names_line(tmp_path):
    (tmp_path / "b.obj").write_text("v 0 0 0\nv 1 zero 0\nv 0 1 0\nf 1 2 3\n")
    _err(tmp_path / "b.obj", r"b\.obj, line 2: cannot read the vertex coordinates '1 zero 0'")


def test_error_obj_too_few_coordinates(tmp_path):
    (tmp_path / "b.obj").write_text("v 0 0 0\nv 1 0\nv 0 1 0\nf 1 2 3\n")
    _err(tmp_path / "b.obj", r"b\.obj, line 2: a vertex needs 3 coordinates; got 1 0")


def test_error_obj_bad_face_and_zero_index(tmp_path):
    (tmp_path / "b.obj").write_text("v 0 0 0\nv 1 0 0\nv 0 1 0\nf 1 2 x\n")
    _err(tmp_path / "b.obj", r"b\.obj, line 4: cannot read the face indices '1 2 x'")
    (tmp_path / "z.obj").write_text("v 0 0 0\nv 1 0 0\nv 0 1 0\nf 0 1 2\n")
    _err(tmp_path / "z.obj", r"z\.obj, line 4: OBJ indices start at 1; got 0")


def test_error_face_with_two_vertices(tmp_path):
    (tmp_path / "b.obj").write_text("v 0 0 0\nv 1 0 0\nv 0 1 0\nf 1 2 3\nf 1 2\n")
    _err(tmp_path / "b.obj", r"b\.obj, line 5: a face needs at least 3 vertices; got 2")


def test_error_index_out_of_range(tmp_path):
    (tmp_path / "b.obj").write_text("v 0 0 0\nv 1 0 0\nv 0 1 0\nf 1 2 3\nf 1 2 9\n")
    _err(tmp_path / "b.obj", r"b\.obj, line 5: face refers to a vertex that does not exist \(the file has 3 vertices\)")


def test_only_faces_repeating_a_vertex_is_no_faces_left(tmp_path):
    (tmp_path / "b.obj").write_text("v 0 0 0\nv 1 0 0\nv 0 1 0\nf 1 2 2\n")
    with pytest.warns(curvlib.MeshWarning, match=r"b\.obj: dropped 1 face that lists a vertex twice \(the first: face 0, line 4\)"):
        _err(tmp_path / "b.obj", r"b\.obj: the file has no faces left after dropping 1 that repeat a vertex")


def test_error_off_header_and_truncation(tmp_path):
    (tmp_path / "h.off").write_text("PLY\n3 1 0\n")
    _err(tmp_path / "h.off", r"h\.off, line 1: an OFF file must start with 'OFF'")
    (tmp_path / "t.off").write_text("OFF\n3 1 0\n0 0 0\n1 0 0\n")
    _err(tmp_path / "t.off", r"t\.off: truncated: the header announces 3 vertices and 1 faces, but only 2 data lines follow")
    (tmp_path / "c.off").write_text("OFF\nthree 1 0\n")
    _err(tmp_path / "c.off", r"c\.off, line 2: expected the counts 'vertices faces edges'; got 'three 1 0'")
    (tmp_path / "f.off").write_text("OFF\n3 1 0\n0 0 0\n1 0 0\n0 1 0\n4 0 1 2\n")
    _err(tmp_path / "f.off", r"f\.off, line 6: the face announces 4 vertices but lists 3")


def test_error_truncated_binary_ply(tmp_path, sphere):
    V, F = sphere
    path = tmp_path / "m.ply"
    curvlib.write_mesh(path, V, F)
    raw = path.read_bytes()
    path.write_bytes(raw[:len(raw) // 3])
    _err(path, r"m\.ply: truncated in the vertex element: 42 records of 24 bytes need 1008 bytes")
    path.write_bytes(raw[:-5])
    _err(path, r"m\.ply: truncated in the face element at face 79 of 80")


def test_error_ply_header(tmp_path):
    (tmp_path / "a.ply").write_text("ply\nformat ascii 1.0\nelement vertex 3\nproperty float x\nend_header\n")
    _err(tmp_path / "a.ply", r"a\.ply: a PLY mesh needs 'vertex' and 'face' elements; the header has \['vertex'\]")
    (tmp_path / "b.ply").write_text("ply\nformat binary_pdp 1.0\nend_header\n")
    _err(tmp_path / "b.ply", r"b\.ply: unsupported PLY format 'binary_pdp'")
    (tmp_path / "c.ply").write_text("ply\nformat ascii 1.0\nelement vertex 3\nproperty float\nend_header\n")
    _err(tmp_path / "c.ply", r"c\.ply, line 4: malformed PLY property 'property float'")
    (tmp_path / "d.ply").write_text("ply\nformat ascii 1.0\nelement vertex 1\nproperty float x\n")
    _err(tmp_path / "d.ply", r"d\.ply: not a PLY file \(no end_header line\)")
    (tmp_path / "e.ply").write_text("ply\nformat ascii 1.0\nelement vertex 3\nproperty float x\nelement face 1\n"
                                    "property list uchar int vertex_indices\nend_header\n0\n1\n2\n3 0 1 2\n")
    _err(tmp_path / "e.ply", r"e\.ply: the PLY vertex element has no y, z properties")


def test_error_truncated_ascii_ply(tmp_path, sphere):
    V, F = sphere
    path = tmp_path / "a.ply"
    curvlib.write_mesh(path, V, F, binary=False)
    path.write_text("\n".join(path.read_text().splitlines()[:-3]) + "\n")
    _err(path, r"a\.ply: truncated: the header announces 80 face lines, only 77 follow")


def test_error_stl(tmp_path, sphere):
    V, F = sphere
    path = tmp_path / "m.stl"
    curvlib.write_mesh(path, V, F)
    path.write_bytes(path.read_bytes()[:-10])
    _err(path, r"m\.stl: binary STL of the wrong size: the header announces 80 facets \(4084 bytes\) but the file has 4074 bytes")
    curvlib.write_mesh(path, V, F, binary=False)
    path.write_text("\n".join(path.read_text().splitlines()[:-4]) + "\n")
    _err(path, r"m\.stl: ASCII STL with 80 facets but 239 vertex lines")
    (tmp_path / "s.stl").write_bytes(b"short")
    _err(tmp_path / "s.stl", r"s\.stl: neither an ASCII STL")


# ---- PLY with other properties (issue 14, item 1) ----------------------------------------------

def _meshlab_ply(V, F, fmt, normals=True, colours=True, quality=True, flags=True, texcoord=False):
    """A PLY with the property order of PyMeshLab's default save, built by hand with struct.

    vertex: x y z [nx ny nz] [red green blue alpha] [quality];
    face: vertex_indices [red green blue alpha] [quality] [flags] [texcoord list].
    """
    import struct

    vp = [("float", n) for n in "xyz"] + ([("float", n) for n in ("nx", "ny", "nz")] if normals else [])
    vp += [("uchar", n) for n in ("red", "green", "blue", "alpha")] if colours else []
    vp += [("float", "quality")] if quality else []
    fp = [("uchar", n) for n in ("red", "green", "blue", "alpha")] if colours else []
    fp += [("float", "quality")] if quality else []
    fp += [("int", "flags")] if flags else []
    head = ["ply", f"format {fmt} 1.0", "comment hand-made like MeshLab", f"element vertex {len(V)}"]
    head += [f"property {t} {n}" for t, n in vp]
    head += [f"element face {len(F)}", "property list uchar int vertex_indices"]
    head += [f"property {t} {n}" for t, n in fp]
    head += ["property list uchar float texcoord"] if texcoord else []
    head += ["end_header"]
    code = {"float": "f", "uchar": "B", "int": "i"}
    vals_v = lambda i: list(V[i]) + ([0.0, 0.0, 1.0] if normals else []) + ([10, 20, 30, 255] if colours else []) + ([0.5] if quality else [])
    vals_f = lambda f: ([1, 2, 3, 255] if colours else []) + ([0.25] if quality else []) + ([7] if flags else [])
    if fmt == "ascii":
        body = "".join(" ".join(str(x) for x in vals_v(i)) + "\n" for i in range(len(V)))
        body += "".join(" ".join(["3"] + [str(i) for i in F[f]] + [str(x) for x in vals_f(f)]
                                 + (["6"] + ["0.5"] * 6 if texcoord else [])) + "\n" for f in range(len(F)))
        return ("\n".join(head) + "\n" + body).encode()
    bo = "<" if fmt == "binary_little_endian" else ">"
    out = ("\n".join(head) + "\n").encode()
    for i in range(len(V)):
        out += struct.pack(bo + "".join(code[t] for t, _ in vp), *vals_v(i))
    for f in range(len(F)):
        out += struct.pack(bo + "B3i", 3, *F[f]) + struct.pack(bo + "".join(code[t] for t, _ in fp), *vals_f(f))
        if texcoord:
            out += struct.pack(bo + "B6f", 6, *[0.5] * 6)
    return out


@pytest.mark.parametrize("fmt", ["binary_little_endian", "binary_big_endian", "ascii"])
@pytest.mark.parametrize("opts", [{}, {"texcoord": True}, {"normals": False, "quality": False},
                                  {"colours": False, "flags": False, "texcoord": True}])
def test_ply_face_and_vertex_properties_after_the_index_list(tmp_path, fmt, opts):
    V, F = _tetra()
    path = tmp_path / "m.ply"
    path.write_bytes(_meshlab_ply(V, F, fmt, **opts))
    V2, F2, data = curvlib.read_mesh(path, point_data=True)
    np.testing.assert_array_equal(V2, V)
    np.testing.assert_array_equal(F2, F)
    if opts.get("quality", True):
        np.testing.assert_array_equal(data["quality"], 0.5)


def test_ply_mixed_polygons_with_face_properties_walk(tmp_path):
    """Variable-length face records (a quad and a triangle) with a colour after the list: the record walk."""
    import struct

    V = np.array([[0.0, 0, 0], [1, 0, 0], [1, 1, 0], [0, 1, 0], [2, 0, 0]])
    for bo, fmt in (("<", "binary_little_endian"), (">", "binary_big_endian")):
        head = (f"ply\nformat {fmt} 1.0\nelement vertex 5\nproperty double x\nproperty double y\nproperty double z\n"
                "element face 2\nproperty uchar red\nproperty list uchar uint vertex_indices\nproperty float quality\n"
                "end_header\n").encode()
        body = V.astype(bo + "f8").tobytes()
        body += struct.pack(bo + "BB4If", 9, 4, 0, 1, 2, 3, 1.0) + struct.pack(bo + "BB3If", 9, 3, 1, 4, 2, 2.0)
        (tmp_path / "m.ply").write_bytes(head + body)
        V2, F2 = curvlib.read_mesh(tmp_path / "m.ply")
        assert F2.tolist() == [[0, 1, 2], [0, 2, 3], [1, 4, 2]]
        (tmp_path / "m.ply").write_bytes(head + body[:-3])
        _err(tmp_path / "m.ply", r"m\.ply: truncated in the face element at face 1 of 2")


def test_ply_written_by_trimesh_with_face_colours(tmp_path):
    trimesh = pytest.importorskip("trimesh")
    s = curvlib.shapes.icosphere(2)
    m = trimesh.Trimesh(s.V, s.F, process=False)
    m.visual.face_colors = np.tile([200, 10, 10, 255], (len(s.F), 1))
    for encoding in ("binary", "ascii"):
        path = tmp_path / f"{encoding}.ply"
        path.write_bytes(trimesh.exchange.ply.export_ply(m, encoding=encoding))
        assert b"property uchar red" in path.read_bytes()[:1000]
        V, F = curvlib.read_mesh(path)
        np.testing.assert_array_equal(F, s.F)
        np.testing.assert_allclose(V, s.V, atol=1e-7)   # trimesh writes float32: 6e-8 relative rounding


def test_ply_truncated_face_properties_do_not_blame_list_properties(tmp_path):
    V, F = _tetra()
    raw = _meshlab_ply(V, F, "binary_little_endian")
    (tmp_path / "t.ply").write_bytes(raw[:-4])
    with pytest.raises(MeshError, match=r"t\.ply: truncated in the face element") as err:
        curvlib.read_mesh(tmp_path / "t.ply")
    assert "list propert" not in str(err.value)


def test_ply_header_without_index_list(tmp_path):
    (tmp_path / "n.ply").write_text("ply\nformat ascii 1.0\nelement vertex 3\nproperty float x\nproperty float y\n"
                                    "property float z\nelement face 1\nproperty int flags\nend_header\n0 0 0\n1 0 0\n0 1 0\n7\n")
    _err(tmp_path / "n.ply", r"n\.ply: the PLY face element has no vertex index list")


# ---- OBJ as real tools write it (issue 14, item 3) ---------------------------------------------

def test_obj_trailing_comments_latin1_continuation_groups(tmp_path):
    text = ("# caf\xe9 \xb5m (Latin-1 bytes in a comment)\nmtllib caf\xe9.mtl\no thing\ng part\nusemtl red\ns 1\n"
            "v 0 0 0 # origin\nv 1 0 0\nv 1 1 0\nv 0 1 \\\n 0\nvt 0 0\nvt 1 0\nvt 1 1\nvn 0 0 1\n"
            "f 1/1/1 2/2/1 3/3/1 # first\ns off\nf 1//1 3//1 \\\n  4//1\nf -4/-3 -3/-2 -2/-1\nl 1 2\n")
    path = tmp_path / "real.obj"
    path.write_bytes(text.encode("latin-1"))
    with pytest.raises(UnicodeDecodeError):
        path.read_bytes().decode("utf-8")   # the file is not UTF-8
    V, F = curvlib.read_mesh(path)
    np.testing.assert_array_equal(V, [[0, 0, 0], [1, 0, 0], [1, 1, 0], [0, 1, 0]])
    assert F.tolist() == [[0, 1, 2], [0, 2, 3], [0, 1, 2]]


def test_obj_vertex_colours_and_w_ignored(tmp_path):
    path = tmp_path / "c.obj"
    path.write_text("v 0 0 0 1 0 0\nv 1 0 0 0 1 0\nv 0 1 0 0.5 0.5 0.5\nv 0 0 1 1.0\nf 1 2 3\nf 1 3 4\n")
    V, F = curvlib.read_mesh(path)
    np.testing.assert_array_equal(V, [[0, 0, 0], [1, 0, 0], [0, 1, 0], [0, 0, 1]])


def test_obj_errors_still_name_the_line(tmp_path):
    (tmp_path / "b.obj").write_text("# c\nv 0 0 0 # ok\nv 1 0 0\nv 0 1 0\nf 1 2 3 # fine\nf 1 2 x # bad\n")
    _err(tmp_path / "b.obj", r"b\.obj, line 6: cannot read the face indices '1 2 x'")
    (tmp_path / "n.obj").write_text("v 0 0 0\nv 1 0 0\nf 1 2 -3\n")
    _err(tmp_path / "n.obj", r"n\.obj, line 3: face refers to a vertex that does not exist \(the file has 2 vertices\)")


# ---- STL quirks (issue 14, item 4) --------------------------------------------------------------

def _stl_bytes(header=b"binary", count=None, pad=b""):
    V, F = _tetra()
    rec = np.zeros(len(F), dtype=np.dtype([("n", "<f4", 3), ("p", "<f4", (3, 3)), ("a", "<u2")]))
    rec["p"] = V[F]
    n = len(F) if count is None else count
    return header.ljust(80, b" ") + np.uint32(n).tobytes() + rec.tobytes() + pad


def test_stl_padding_and_zero_facet_count(tmp_path):
    V, F = _tetra()
    for name, raw in (("pad1", _stl_bytes(pad=b"\0")), ("pad2", _stl_bytes(pad=b"\0\0")),
                      ("zero", _stl_bytes(count=0)), ("solidzero", _stl_bytes(header=b"solid x", count=0, pad=b"\0\0"))):
        (tmp_path / f"{name}.stl").write_bytes(raw)
        V2, F2 = curvlib.read_mesh(tmp_path / f"{name}.stl")
        np.testing.assert_array_equal(V2[F2], V[F])


def test_stl_binary_named_solid_with_wrong_size_says_so(tmp_path):
    (tmp_path / "s.stl").write_bytes(_stl_bytes(header=b"solid exported", pad=b"\x81\x82\x83\xff"))
    with pytest.raises(MeshError, match=r"s\.stl: binary STL of the wrong size \(its header starts with 'solid', but it is "
                                        r"not ASCII text\): the header announces 4 facets \(284 bytes\) but the file has 288"):
        curvlib.read_mesh(tmp_path / "s.stl")
    (tmp_path / "e.stl").write_bytes(b"\0" * 84)
    _err(tmp_path / "e.stl", r"e\.stl: binary STL with 0 facets: the file has no faces")


# ---- faces that repeat a vertex: one rule in every reader (issue 14, item 5) -------------------

_REPEAT_FILES = {
    "obj": "v 1 1 1\nv 1 -1 -1\nv -1 1 -1\nv -1 -1 1\nf 1 2 3\nf 1 4 2\nf 2 2 3\nf 1 3 4\nf 2 4 3\nf 4 4 4\n",
    "off": "OFF\n4 6 0\n1 1 1\n1 -1 -1\n-1 1 -1\n-1 -1 1\n3 0 1 2\n3 0 3 1\n3 1 1 2\n3 0 2 3\n3 1 3 2\n3 3 3 3\n",
    "ply": ("ply\nformat ascii 1.0\nelement vertex 4\nproperty float x\nproperty float y\nproperty float z\n"
            "element face 6\nproperty list uchar int vertex_indices\nend_header\n1 1 1\n1 -1 -1\n-1 1 -1\n-1 -1 1\n"
            "3 0 1 2\n3 0 3 1\n3 1 1 2\n3 0 2 3\n3 1 3 2\n3 3 3 3\n"),
}


@pytest.mark.parametrize("ext", sorted(_REPEAT_FILES))
def test_every_reader_drops_faces_repeating_a_vertex_with_a_warning(tmp_path, ext):
    path = tmp_path / f"r.{ext}"
    path.write_text(_REPEAT_FILES[ext])
    with pytest.warns(curvlib.MeshWarning, match=r"r\.%s: dropped 2 faces that list a vertex twice \(the first: face 2, "
                                                 r"line \d+\)" % ext):
        V, F, info = curvlib.read_mesh(path, return_info=True)
    np.testing.assert_array_equal(F, _tetra()[1])
    assert info.dropped_faces == 2 and info.file_faces == 6


def test_binary_ply_and_stl_follow_the_same_rule(tmp_path):
    V, F = _tetra()
    Fr = np.r_[F[:2], [[1, 1, 2]], F[2:]]
    curvlib.write_mesh(tmp_path / "ok.ply", V, F)
    raw = (tmp_path / "ok.ply").read_bytes().replace(b"element face 4", b"element face 5")
    rec = np.zeros(1, np.dtype([("c", "u1"), ("i", "<i4", (3,))]))
    rec["c"], rec["i"] = 3, [[1, 1, 2]]
    split = len(raw) - 13 * 2
    (tmp_path / "r.ply").write_bytes(raw[:split] + rec.tobytes() + raw[split:])
    with pytest.warns(curvlib.MeshWarning, match=r"r\.ply: dropped 1 face that lists a vertex twice \(the first: face 2\)"):
        _, F2 = curvlib.read_mesh(tmp_path / "r.ply")
    np.testing.assert_array_equal(F2, F)
    P = V[Fr].astype(np.float32)
    rec = np.zeros(5, dtype=np.dtype([("n", "<f4", 3), ("p", "<f4", (3, 3)), ("a", "<u2")]))
    rec["p"] = P
    (tmp_path / "r.stl").write_bytes(b" " * 80 + np.uint32(5).tobytes() + rec.tobytes())
    with pytest.warns(curvlib.MeshWarning, match=r"r\.stl: dropped 1 facet with two corners at the same point \(the first: facet 2\)"):
        _, F3 = curvlib.read_mesh(tmp_path / "r.stl")
    assert len(F3) == 4


def test_polygon_with_a_doubled_corner_loses_the_corner_not_the_face(tmp_path):
    path = tmp_path / "q.obj"
    path.write_text("v 0 0 0\nv 1 0 0\nv 1 1 0\nv 0 1 0\nf 1 2 2 3\nf 1 3 4 1\n")
    with pytest.warns(curvlib.MeshWarning, match=r"removed a repeated corner from 2 polygon\(s\) \(the first: face 0, line 5\)"):
        _, F = curvlib.read_mesh(path)
    assert F.tolist() == [[0, 1, 2], [0, 2, 3]]


def test_welding_makes_repeats_and_merge_false_keeps_them_apart(tmp_path):
    path = tmp_path / "w.obj"
    path.write_text("v 0 0 0\nv 1 0 0\nv 0 1 0\nv 0 0 0\nf 1 2 3\nf 1 3 4\n")   # vertices 1 and 4 coincide
    with pytest.warns(curvlib.MeshWarning, match=r"1 of them only after welding exactly coincident vertices"):
        V, F = curvlib.read_mesh(path)
    assert len(V) == 3 and F.tolist() == [[0, 1, 2]]
    V, F, info = curvlib.read_mesh(path, merge=False, return_info=True)
    assert len(V) == 4 and F.tolist() == [[0, 1, 2], [0, 2, 3]] and info.merged_vertices == 0


def test_check_mesh_still_rejects_arrays_with_the_face_index():
    V, F = _tetra()
    with pytest.raises(MeshError, match=r"1 face repeats a vertex, e\.g\. face 4: \[1, 1, 2\]"):
        curvlib.check_mesh(V, np.r_[F, [[1, 1, 2]]])


# ---- polygons keep their orientation (issue 14, item 6) ----------------------------------------

def _polygon_checks(V, poly, F):
    P = V[poly]
    normal = np.cross(P, np.roll(P, -1, axis=0)).sum(axis=0) / 2          # area vector of the polygon
    n = np.cross(V[F[:, 1]] - V[F[:, 0]], V[F[:, 2]] - V[F[:, 0]]) / 2
    assert (n @ normal > 0).all(), "a triangle is flipped"
    np.testing.assert_allclose(n.sum(axis=0), normal, atol=1e-12)       # planar: areas add up exactly
    assert curvlib.orientation_consistent(F)


def _star(k, inner=0.4):
    t = 2 * np.pi * np.arange(2 * k) / (2 * k)
    r = np.where(np.arange(2 * k) % 2, inner, 1.0)
    return np.c_[r * np.cos(t), r * np.sin(t), np.zeros(2 * k)]


@pytest.mark.parametrize("name", ["reported quad", "arrow quad", "L hexagon", "star 5", "comb", "tilted star"])
def test_non_convex_polygons_keep_orientation(tmp_path, name):
    if name == "reported quad":
        V = np.array([[1, 0, 0], [0.2, 0.2, 0], [0, 1, 0], [0, 0, 0.0]])
    elif name == "arrow quad":
        V = np.array([[0, 0, 0], [2, 1, 0], [0, 2, 0], [0.5, 1, 0.0]])
    elif name == "L hexagon":
        V = np.array([[0, 0, 0], [2, 0, 0], [2, 1, 0], [1, 1, 0], [1, 2, 0], [0, 2, 0.0]])
    elif name == "star 5":
        V = _star(5)
    elif name == "comb":
        V = np.array([[0, 0, 0], [5, 0, 0], [5, 3, 0], [4, 3, 0], [4, 1, 0], [3, 1, 0], [3, 3, 0], [2, 3, 0], [2, 1, 0],
                      [1, 1, 0], [1, 3, 0], [0, 3, 0.0]])
    else:
        R = np.linalg.qr(np.random.default_rng(3).normal(size=(3, 3)))[0]
        V = _star(7) @ R.T + [3.0, -1, 2]
    poly = np.arange(len(V))
    path = tmp_path / "p.obj"
    path.write_text("".join(f"v {x!r} {y!r} {z!r}\n" for x, y, z in V.tolist()) + "f " + " ".join(str(i + 1) for i in poly) + "\n")
    _, F = curvlib.read_mesh(path)
    assert len(F) == len(V) - 2
    _polygon_checks(V, poly, F)
    for rolled in range(len(V)):   # every starting corner
        _, F = curvlib.as_mesh((V, [np.roll(poly, rolled)]))
        _polygon_checks(V, poly, F)


def test_command_line_reports_dropped_faces_in_one_line(tmp_path):
    import subprocess
    import sys

    path = tmp_path / "r.obj"
    path.write_text(_REPEAT_FILES["obj"])
    r = subprocess.run([sys.executable, "-m", "curvlib", str(path), "--method", "cotan"], capture_output=True, text=True,
                       timeout=120)
    assert r.returncode == 0, r.stderr
    assert "python -m curvlib: warning: " in r.stderr and "dropped 2 faces that list a vertex twice" in r.stderr
    assert "Traceback" not in r.stderr and "4 vertices, 4 faces" in r.stdout


def test_polygon_of_300_corners(tmp_path):
    """More than 255 tokens on one line (the token counter sums bytes, long lines are recounted)."""
    t = 2 * np.pi * np.arange(300) / 300
    V = np.c_[np.cos(t), np.sin(t), np.zeros(300)]
    path = tmp_path / "disk.obj"
    path.write_text("".join(f"v {x!r} {y!r} 0\n" for x, y in V[:, :2].tolist()) + "f " + " ".join(map(str, range(1, 301))) + "\n")
    _, F = curvlib.read_mesh(path)
    assert len(F) == 298 and (F[:, 0] == 0).all()     # convex: the fan from the first corner
    _polygon_checks(V, np.arange(300), F)


def test_ply_vertex_element_with_a_list_property(tmp_path):
    """A per-vertex list (e.g. texture coordinates per wedge) is read past; scalar vertex properties stay point data."""
    import struct

    V, F = _tetra()
    for fmt, bo in (("binary_little_endian", "<"), ("binary_big_endian", ">")):
        head = (f"ply\nformat {fmt} 1.0\nelement vertex 4\nproperty float x\nproperty list uchar float uv\n"
                "property float y\nproperty float z\nproperty float q\nelement face 4\n"
                "property list uchar int vertex_indices\nend_header\n").encode()
        body = b"".join(struct.pack(bo + "fB" + "f" * k + "fff", V[i, 0], k, *[0.5] * k, V[i, 1], V[i, 2], float(i))
                        for i, k in zip(range(4), (2, 0, 4, 2)))
        body += b"".join(struct.pack(bo + "B3i", 3, *f) for f in F)
        (tmp_path / "m.ply").write_bytes(head + body)
        V2, F2, data = curvlib.read_mesh(tmp_path / "m.ply", point_data=True)
        np.testing.assert_array_equal(V2, V)
        np.testing.assert_array_equal(F2, F)
        assert data["q"].tolist() == [0, 1, 2, 3] and "uv" not in data


# ---- STL like libigl: merge=False keeps the three corners of every facet; float32 welding -------

def test_stl_merge_false_keeps_every_corner_as_libigl_does(tmp_path, sphere):
    V, F = sphere
    path = tmp_path / "m.stl"
    curvlib.write_mesh(path, V, F)
    V2, F2, info = curvlib.read_mesh(path, merge=False, return_info=True)
    assert len(V2) == 3 * len(F) and info.merged_vertices == 0 and info.file_vertices == 3 * len(F)
    np.testing.assert_array_equal(F2, np.arange(3 * len(F)).reshape(-1, 3))
    np.testing.assert_array_equal(V2[F2], V[F].astype(np.float32))   # float32 corners, converted exactly


def test_stl_float32_weld_survives_hash_collisions(tmp_path, sphere, monkeypatch):
    import importlib

    welding = importlib.import_module("curvlib._welding")   # merge_vertices' kernel, which read_mesh uses
    V, F = sphere
    path = tmp_path / "m.stl"
    curvlib.write_mesh(path, V, F)
    expected = curvlib.read_mesh(path)
    monkeypatch.setattr(welding, "MIX", (np.uint64(0), np.uint64(0), np.uint64(0)))   # every corner hashes to 0
    V2, F2 = curvlib.read_mesh(path)
    np.testing.assert_array_equal(V2, expected[0])
    np.testing.assert_array_equal(F2, expected[1])


# ---- VTK (.vtk, .vtp) and glTF/GLB files as PyVista and trimesh write them ---------------------

pv = pytest.importorskip("pyvista")


def _oriented(F):
    """Triangles as a set of rotations-normalised tuples (orientation kept, starting corner forgotten)."""
    F = np.asarray(F)
    r = np.argmin(F, axis=1)
    G = np.stack([F[np.arange(len(F)), (r + k) % 3] for k in range(3)], axis=1)
    return sorted(map(tuple, G.tolist()))


@pytest.mark.parametrize("ext", ["vtk", "vtp"])
@pytest.mark.parametrize("binary", [True, False])
def test_pyvista_sphere_files(tmp_path, ext, binary):
    s = pv.Sphere()
    path = tmp_path / f"s.{ext}"
    s.save(path, binary=binary)
    V, F = curvlib.read_mesh(path)
    np.testing.assert_array_equal(V, pv.read(path).points.astype(np.float64))   # what VTK reads, exactly
    np.testing.assert_array_equal(F, s.regular_faces)                # same triangles, same corner order
    assert curvlib.mean_curvature(V, F).min() > 0                    # outward: a sphere has H > 0


@pytest.mark.parametrize("ext", ["vtk", "vtp"])
def test_triangle_strips_keep_the_orientation(tmp_path, ext):
    s = pv.Sphere()
    strips = s.strip()
    assert strips.n_strips > 0 and strips.GetNumberOfPolys() == 0
    strips.save(tmp_path / f"t.{ext}")
    V, F = curvlib.read_mesh(tmp_path / f"t.{ext}")
    np.testing.assert_array_equal(V, s.points.astype(np.float64))
    assert _oriented(F) == _oriented(s.regular_faces)   # every triangle back, each with its own orientation


def test_vtk_polygons_point_data_and_merge(tmp_path):
    plane = pv.Plane(i_resolution=3, j_resolution=2)               # quads, normal +z
    plane.point_data["h"] = np.arange(plane.n_points, dtype=float)
    plane.point_data["vec"] = np.ones((plane.n_points, 3))         # 3 components: not point data for curvlib
    plane.save(tmp_path / "p.vtp")
    V, F, data = curvlib.read_mesh(tmp_path / "p.vtp", point_data=True)
    assert len(F) == 2 * 6 and (curvlib.face_normals(V, F)[:, 2] > 0.99).all()
    assert sorted(data) == ["h"] and (data["h"] == np.arange(plane.n_points)).all()
    soup = pv.PolyData(plane.points[plane.regular_faces].reshape(-1, 3),
                       np.hstack([np.full((6, 1), 4), np.arange(24).reshape(6, 4)]))   # every quad its own corners
    soup.save(tmp_path / "soup.vtk")
    V2, F2, info = curvlib.read_mesh(tmp_path / "soup.vtk", return_info=True)
    assert len(V2) == plane.n_points and info.merged_vertices == 24 - 12
    assert len(curvlib.read_mesh(tmp_path / "soup.vtk", merge=False)[0]) == 24


def test_vtk_unstructured_grid_surface_cells(tmp_path):
    pts = np.array([[0.0, 0, 0], [1, 0, 0], [1, 1, 0], [0, 1, 0], [2, 0, 0], [2, 1, 0], [3, 0, 0], [3, 1, 0]])
    cells = [4, 0, 1, 2, 3,     # quad
             4, 1, 4, 2, 5,     # pixel: corners 0, 1, 3, 2 around (1, 4, 5, 2)
             3, 4, 6, 7,        # triangle
             2, 0, 4]           # a line: not a face
    types = [pv.CellType.QUAD, pv.CellType.PIXEL, pv.CellType.TRIANGLE, pv.CellType.LINE]
    pv.UnstructuredGrid(cells, types, pts).save(tmp_path / "u.vtk", binary=False)
    V, F = curvlib.read_mesh(tmp_path / "u.vtk")
    assert len(F) == 5 and (curvlib.face_normals(V, F)[:, 2] > 0.99).all()   # the pixel read in cyclic order too
    tet = pv.UnstructuredGrid([4, 0, 1, 2, 3], [pv.CellType.TETRA], np.r_[np.zeros((1, 3)), np.eye(3)])
    tet.save(tmp_path / "tet.vtk")
    _err(tmp_path / "tet.vtk", r"tet\.vtk: cell 0 has VTK cell type 10, not a surface cell")


def _check_silent(capfd):
    out, err = capfd.readouterr()
    assert err == "" and out == "", (out, err)   # VTK's messages become the MeshError, not text on stderr


@pytest.mark.parametrize("name", ["s.vtk", "a.vtk", "s.vtp", "a.vtp"])
def test_truncated_vtk_files_are_mesh_errors_without_output(tmp_path, capfd, name):
    s = pv.Sphere()
    path = tmp_path / name
    s.save(path, binary=name.startswith("s"))
    raw = path.read_bytes()
    path.write_bytes(raw[: len(raw) // 2])      # VTK's legacy reader returns part of the data, with a message
    capfd.readouterr()
    with pytest.raises(MeshError, match=rf"{name.replace('.', r'[.]')}: VTK cannot read the file: \S"):
        curvlib.read_mesh(path)
    _check_silent(capfd)


def test_vtk_counts_too_large_for_the_file_and_other_datasets(tmp_path, capfd):
    s = pv.Sphere()
    s.save(tmp_path / "s.vtk", binary=False)
    raw = (tmp_path / "s.vtk").read_bytes()
    (tmp_path / "h.vtk").write_bytes(raw.replace(b"POINTS 842 float", b"POINTS 100000000000 float"))
    _err(tmp_path / "h.vtk", r"h\.vtk: 'POINTS 100000000000 float' announces 100000000000 values, more than a file")
    s.save(tmp_path / "s.vtp")
    raw = (tmp_path / "s.vtp").read_bytes()
    (tmp_path / "h.vtp").write_bytes(raw.replace(b'NumberOfPoints="842"', b'NumberOfPoints="4000000000000"'))
    _err(tmp_path / "h.vtp", r"h\.vtp: 'NumberOfPoints=\"4000000000000\"' announces 4000000000000 values")
    pv.ImageData(dimensions=(3, 3, 3)).save(tmp_path / "i.vtk")
    _err(tmp_path / "i.vtk", r"i\.vtk: the file holds a (StructuredPoints|ImageData) dataset; read_mesh reads POLYDATA")
    (tmp_path / "t.vtk").write_text("not vtk\n")
    _err(tmp_path / "t.vtk", r"t\.vtk: not a legacy VTK file")
    pv.PolyData(np.eye(3)).save(tmp_path / "pts.vtp")             # points only: no faces
    _err(tmp_path / "pts.vtp", r"pts\.vtp: the file has no faces")
    _check_silent(capfd)


trimesh = pytest.importorskip("trimesh")


def test_gltf_and_glb_written_by_trimesh(tmp_path, sphere):
    V, F = sphere
    tm = trimesh.Trimesh(V, F, process=False)
    tm.export(tmp_path / "s.glb")
    files = trimesh.exchange.gltf.export_gltf(tm)                   # a .gltf and its .bin buffers
    for name, blob in files.items():
        (tmp_path / name).write_bytes(blob)
    for path in (tmp_path / "s.glb", tmp_path / "model.gltf"):
        V2, F2 = curvlib.read_mesh(path)
        np.testing.assert_array_equal(V2, V.astype(np.float32))     # glTF stores float32
        np.testing.assert_array_equal(F2, F)
    split = trimesh.Trimesh(V[F].reshape(-1, 3), np.arange(3 * len(F)).reshape(-1, 3), process=False)
    split.export(tmp_path / "split.glb")
    V3, F3, info = curvlib.read_mesh(tmp_path / "split.glb", return_info=True)
    assert len(V3) == len(V) and info.merged_vertices == 3 * len(F) - len(V)   # welded as the other formats


def test_gltf_placed_by_node_transforms_and_malformed(tmp_path, sphere):
    V, F = sphere
    scene = trimesh.Scene()
    shift = np.eye(4)
    shift[:3, 3] = [5, 0, 0]
    scene.add_geometry(trimesh.Trimesh(V, F, process=False), transform=shift)
    scene.add_geometry(trimesh.Trimesh(V, F, process=False))
    mirror = np.diag([-1.0, 1, 1, 1])
    mirror[:3, 3] = [0, 5, 0]
    scene.add_geometry(trimesh.Trimesh(V, F, process=False), transform=mirror)
    scene.export(tmp_path / "two.glb")
    V2, F2 = curvlib.read_mesh(tmp_path / "two.glb")
    assert len(V2) == 3 * len(V) and len(F2) == 3 * len(F)
    assert np.isclose(V2[:, 0].max(), 5 + V[:, 0].max()) and np.isclose(V2[:, 1].max(), 5 + V[:, 1].max())
    assert curvlib.mean_curvature(V2, F2).min() > 0   # outward on all three, the mirrored one's winding reversed
    raw = (tmp_path / "two.glb").read_bytes()
    (tmp_path / "cut.glb").write_bytes(raw[: len(raw) // 2])
    _err(tmp_path / "cut.glb", r"cut\.glb: cannot read the glTF file \(\w+")
    (tmp_path / "j.gltf").write_text('{"asset": {"version": "2.0"}, "meshes": [{"primitives": [{"attributes": {"POSITION": 7}}]}]')
    _err(tmp_path / "j.gltf", r"j\.gltf: cannot read the glTF file")


def test_new_formats_do_not_load_vtk_or_trimesh_on_import():
    import subprocess
    import sys

    code = ("import sys, curvlib; print(sorted(m for m in ('vtkmodules', 'pyvista', 'trimesh') if m in sys.modules))")
    out = subprocess.run([sys.executable, "-c", code], capture_output=True, text=True, check=True).stdout
    assert out.strip() == "[]"
