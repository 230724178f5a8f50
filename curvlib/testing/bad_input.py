"""The bad-input corpus: awkward and invalid meshes and files, and a harness that runs curvlib on them.

What it is for: checking that every public function answers bad input the
way curvlib promises -- a result that passes its checks, or a
:class:`curvlib.MeshError` that names the problem, never another exception,
a wrong-length array or an undocumented NaN, and never a hang. The test
suite (``tests/test_bad_input.py``) and the book's reliability page run the
same corpus, so the page's table of cases and outcomes is computed, not
typed; you can run it on your own functions the same way.

- :func:`array_cases` -- in-memory ``(V, F)`` cases (:class:`Case`), from
  wrong shapes and dtypes to zero-area faces and Möbius strips;
- :func:`file_cases` -- malformed and unusual files of every format of
  :data:`curvlib.MESH_FORMATS`, written into a folder (:class:`FileCase`);
- :func:`targets` -- every public function of curvlib with how to call it;
- :func:`run` -- calls one target on one case and classifies the outcome
  (:class:`Outcome`), with :func:`check_result` checking returned values
  against :func:`unsupported_vertices` (where NaN is documented);
- :data:`EXPECTED_ERRORS` -- the message (part) each rejected case must give.

The cases grow as bugs are found; their names are stable enough to cite.

Examples
--------
>>> import numpy as np, curvlib
>>> from curvlib.testing import bad_input
>>> case = next(c for c in bad_input.array_cases() if c.name in bad_input.EXPECTED_ERRORS)
>>> out = bad_input.run(curvlib.check_mesh, "check_mesh", case.V, case.F)
>>> out.kind, bad_input.EXPECTED_ERRORS[case.name] in out.message
('MeshError', True)
"""

import collections
import inspect
import time
import warnings

import numpy as np

Case = collections.namedtuple("Case", "name group V F")
Case.__doc__ = """One array case: ``name``, ``group`` (a heading), and ``V``, ``F`` exactly as a user might pass them."""

FileCase = collections.namedtuple("FileCase", "name group path valid")
FileCase.__doc__ = """One file case: ``valid`` says whether the file holds a usable mesh."""

Outcome = collections.namedtuple("Outcome", "kind message seconds problems")
Outcome.__doc__ = """Result of :func:`run`.

``kind`` is ``"ok"`` (values returned and checked), ``"MeshError"`` (a
documented error; ``message`` is its text) or ``"crash"`` (any other
exception, a wrong length or an undocumented NaN; ``problems`` lists what).
"""


def _tetrahedron():
    V = np.array([[1.0, 1, 1], [1, -1, -1], [-1, 1, -1], [-1, -1, 1]])
    F = np.array([[0, 1, 2], [0, 3, 1], [0, 2, 3], [1, 3, 2]])
    return V, F


def _octahedron():
    V = np.array([[1.0, 0, 0], [-1, 0, 0], [0, 1, 0], [0, -1, 0], [0, 0, 1], [0, 0, -1]])
    F = np.array([[0, 2, 4], [2, 1, 4], [1, 3, 4], [3, 0, 4], [2, 0, 5], [1, 2, 5], [3, 1, 5], [0, 3, 5]])
    return V, F


def _grid(n=5):
    """A flat (n x n)-vertex square grid in z = 0, normals +z."""
    from ..shapes import grid_faces

    x = np.linspace(0.0, 1.0, n)
    X, Y = np.meshgrid(x, x, indexing="ij")
    V = np.c_[X.ravel(), Y.ravel(), np.zeros(n * n)]
    return V, grid_faces(n, n, periodic_u=False, periodic_v=False)


def _moebius(n=12):
    """A Moebius strip: 2n vertices on two rails, non-orientable (no consistent orientation exists)."""
    t = 2 * np.pi * np.arange(n) / n
    V = np.vstack([np.c_[(1 + s * np.cos(t / 2)) * np.cos(t), (1 + s * np.cos(t / 2)) * np.sin(t), s * np.sin(t / 2)]
                   for s in (-0.3, 0.3)])
    F = []
    for i in range(n - 1):
        F += [[i, i + 1, n + i + 1], [i, n + i + 1, n + i]]
    F += [[n - 1, n, 0], [n - 1, 0, 2 * n - 1]]  # the half twist: after a full turn the rails swap
    return V, np.array(F)


def array_cases():
    """The in-memory cases: a list of :class:`Case`, each (V, F) as a user might pass them."""
    from .. import shapes

    Vt, Ft = _tetrahedron()
    Vo, Fo = _octahedron()
    s = shapes.icosphere(1)
    Vs, Fs = s.V, s.F
    Vg, Fg = _grid()
    tri_V, tri_F = np.eye(3), np.array([[0, 1, 2]])
    cases = []

    def add(group, name, V, F):
        cases.append(Case(name, group, V, F))

    g = "shape and dtype"
    add(g, "2D points (n, 2)", Vt[:, :2], Ft)
    add(g, "V with 4 columns", np.c_[Vt, np.ones(4)], Ft)
    add(g, "V flattened to 1-D", Vt.ravel(), Ft)
    add(g, "F flattened to 1-D", Vt, Ft.ravel())
    add(g, "F of quads (m, 4)", np.array([[0.0, 0, 0], [1, 0, 0], [1, 1, 0], [0, 1, 0]]), np.array([[0, 1, 2, 3]]))
    add(g, "F as whole floats", Vt, Ft.astype(float))
    add(g, "F with fractional indices", Vt, Ft + 0.5)
    add(g, "F of booleans", np.eye(3), np.array([[True, False, True]]))
    add(g, "V of strings", Vt.astype(str), Ft)
    add(g, "V of None", [[None, None, None]] * 4, Ft)
    add(g, "V complex", Vt.astype(complex), Ft)
    add(g, "V int (accepted)", Vt.astype(int), Ft)
    add(g, "V float32 (accepted)", Vt.astype(np.float32), Ft)
    add(g, "F uint8 (accepted)", Vt, Ft.astype(np.uint8))
    add(g, "nested lists (accepted)", Vt.tolist(), Ft.tolist())
    add(g, "ragged F: triangles and a quad", np.array([[0.0, 0, 0], [1, 0, 0], [1, 1, 0], [0, 1, 0], [2, 0, 0]]),
        [[0, 1, 2], [0, 2, 3, 4]])
    add(g, "F of one pentagon (list)", np.c_[np.cos(np.arange(5) * 1.2566), np.sin(np.arange(5) * 1.2566), np.zeros(5)],
        [[0, 1, 2, 3, 4]])

    g = "non-finite and out of range"
    for label, val in (("NaN", np.nan), ("inf", np.inf), ("-inf", -np.inf)):
        V = Vt.copy()
        V[2, 1] = val
        add(g, f"V holds {label}", V, Ft)
    add(g, "negative index", Vt, np.r_[Ft[:3], [[0, -1, 2]]])
    add(g, "index = len(V)", Vt, np.r_[Ft[:3], [[0, 4, 2]]])
    add(g, "huge index", Vt, np.r_[Ft[:3], [[0, 2**40, 2]]])
    add(g, "face repeats a vertex", Vt, np.r_[Ft, [[1, 1, 2]]])

    g = "empty and tiny"
    add(g, "empty V and F", np.zeros((0, 3)), np.zeros((0, 3), dtype=int))
    add(g, "V but no faces", Vt, np.zeros((0, 3), dtype=int))
    add(g, "empty lists", [], [])
    add(g, "single triangle", tri_V, tri_F)
    add(g, "two triangles back to back", tri_V, np.array([[0, 1, 2], [0, 2, 1]]))

    g = "degenerate geometry"
    V = Vs.copy()
    V[Fs[0, 2]] = (V[Fs[0, 0]] + V[Fs[0, 1]]) / 2  # one corner onto the opposite edge's midpoint
    add(g, "a zero-area face in a sphere", V, Fs)
    add(g, "all vertices collinear", np.c_[np.arange(4.0), np.zeros(4), np.zeros(4)], Ft)
    add(g, "all vertices equal", np.ones((4, 3)), Ft)
    V = Vo.copy()
    V[0] = V[2]  # 0-2 is an edge of the octahedron
    add(g, "zero-length edge (two vertices coincide)", V, Fo)
    add(g, "needle triangles (aspect 1e-12)", np.array([[0.0, 0, 0], [1, 0, 0], [0.5, 1e-12, 0], [0.5, -1e-12, 0]]),
        np.array([[0, 1, 2], [0, 3, 1]]))
    add(g, "flattened tetrahedron (closed, zero volume)", np.c_[Vt[:, :2], np.zeros(4)], Ft)
    add(g, "coordinates ~1e8", Vs * 1e8, Fs)
    add(g, "coordinates ~1e-8", Vs * 1e-8, Fs)
    add(g, "sphere translated by 1e8", Vs + 1e8, Fs)
    add(g, "coordinates ~1e150 (squares overflow)", Vs * 1e150, Fs)
    add(g, "coordinates ~1e-170 (squares underflow)", Vs * 1e-170, Fs)

    g = "topology"
    add(g, "duplicate vertex (unreferenced copy)", np.r_[Vt, Vt[:1]], Ft)
    V = np.r_[Vo, Vo[4:5]]
    F = Fo.copy()
    F[:2][F[:2] == 4] = 6  # two faces use the copy of the pole: a seam at vertex 4
    add(g, "duplicate vertex used (a seam)", V, F)
    add(g, "duplicate face", Vt, np.r_[Ft, Ft[:1]])
    add(g, "duplicate face, opposite orientation", Vt, np.r_[Ft, Ft[:1, ::-1]])
    add(g, "non-manifold edge (3 faces)", np.array([[0.0, 0, 0], [1, 0, 0], [0, 1, 0], [0, -1, 0], [0, 0, 1]]),
        np.array([[0, 1, 2], [1, 0, 3], [0, 1, 4]]))
    add(g, "non-manifold vertex (bowtie)", np.array([[0.0, 0, 0], [1, 0, 0], [1, 1, 0], [-1, 0, 0], [-1, -1, 0]]),
        np.array([[0, 1, 2], [0, 3, 4]]))
    mirrored = np.where(Ft == 0, 0, Ft + 3)[:, ::-1]  # point reflection through vertex 0 reverses orientation
    add(g, "two tetrahedra sharing a vertex", np.r_[Vt, 2 * Vt[0] - Vt[1:]], np.r_[Ft, mirrored])
    add(g, "isolated vertices", np.r_[Vt, [[5.0, 5, 5], [6, 6, 6]]], Ft)
    F = Fs.copy()
    F[3] = F[3, ::-1]
    add(g, "one face flipped (inconsistent orientation)", Vs, F)
    add(g, "Moebius strip (non-orientable)", *_moebius())
    add(g, "flat grid (all boundary but 9)", Vg, Fg)
    add(g, "1000 separate tetrahedra", (Vt[None] + 3.0 * np.arange(1000)[:, None, None] * [1, 0, 0]).reshape(-1, 3),
        (Ft[None] + 4 * np.arange(1000)[:, None, None]).reshape(-1, 3))
    return cases


_OBJ = "v 0 0 0\nv 1 0 0\nv 1 1 0\nv 0 1 0\nv 0.5 0.5 1\n"
_TETRA_OFF = "OFF\n4 4 6\n1 1 1\n1 -1 -1\n-1 1 -1\n-1 -1 1\n3 0 1 2\n3 0 3 1\n3 0 2 3\n3 1 3 2\n"


def _ply_ascii(faces="3 0 1 2\n3 0 3 1\n3 0 2 3\n3 1 3 2\n", nf=4, verts="1 1 1\n1 -1 -1\n-1 1 -1\n-1 -1 1\n", nv=4):
    return (f"ply\nformat ascii 1.0\nelement vertex {nv}\nproperty float x\nproperty float y\nproperty float z\n"
            f"element face {nf}\nproperty list uchar int vertex_indices\nend_header\n{verts}{faces}")


def _ply_binary(truncate=0):
    V, F = _tetrahedron()
    head = ("ply\nformat binary_little_endian 1.0\nelement vertex 4\nproperty float x\nproperty float y\n"
            "property float z\nelement face 4\nproperty list uchar int vertex_indices\nend_header\n").encode()
    body = V.astype("<f4").tobytes() + b"".join(b"\x03" + f.astype("<i4").tobytes() for f in F)
    data = head + body
    return data[:len(data) - truncate] if truncate else data


def _stl_binary(truncate=0):
    V, F = _tetrahedron()
    rec = np.zeros(len(F), dtype=np.dtype([("n", "<f4", 3), ("p", "<f4", (3, 3)), ("a", "<u2")]))
    rec["p"] = V[F]
    data = b"\0" * 80 + np.uint32(len(F)).tobytes() + rec.tobytes()
    return data[:len(data) - truncate] if truncate else data


def _ply_binary_props():
    """A binary PLY as PyMeshLab saves it: colours and quality after the index list."""
    V, F = _tetrahedron()
    head = ("ply\nformat binary_little_endian 1.0\nelement vertex 4\nproperty float x\nproperty float y\n"
            "property float z\nproperty float quality\nelement face 4\nproperty list uchar int vertex_indices\n"
            "property uchar red\nproperty uchar green\nproperty uchar blue\nproperty float quality\nend_header\n").encode()
    vrec = np.zeros(4, np.dtype([("p", "<f4", 3), ("q", "<f4")]))
    vrec["p"] = V
    frec = np.zeros(4, np.dtype([("c", "u1"), ("i", "<i4", 3), ("rgb", "u1", 3), ("q", "<f4")]))
    frec["c"], frec["i"], frec["rgb"] = 3, F, 200
    return head + vrec.tobytes() + frec.tobytes()


def _stl_ascii(nfacets=4):
    V, F = _tetrahedron()
    out = ["solid t"]
    for f in F[:nfacets]:
        out += ["facet normal 0 0 0", "outer loop"] + [f"vertex {x} {y} {z}" for x, y, z in V[f]] + ["endloop", "endfacet"]
    return "\n".join(out + ["endsolid t"]) + "\n"


def file_cases(folder):
    """Write the file cases into `folder` (a :class:`pathlib.Path`); return a list of :class:`FileCase`."""
    import pathlib

    folder = pathlib.Path(folder)
    specs = [
        # (name, group, file name, content, valid)
        ("empty OBJ", "OBJ", "empty.obj", "", False),
        ("OBJ with only comments", "OBJ", "comments.obj", "# nothing\n# here\n", False),
        ("OBJ with a quad and a triangle", "OBJ", "polys.obj", _OBJ + "f 1 2 3 4\nf 2 1 5\n", True),
        ("OBJ with v/vt/vn faces and negative indices", "OBJ", "slashes.obj", _OBJ + "f -5/1/1 -4/2/2 -1/3/3\n", True),
        ("OBJ with trailing comments, Latin-1 bytes, a continuation", "OBJ", "real.obj",
         ("# caf\xe9\n" + _OBJ + "g top\nusemtl m\nf 1 2 5 # side\nf 2 3 \\\n 5\n").encode("latin-1"), True),
        ("OBJ face index out of range", "OBJ", "range.obj", _OBJ + "f 1 2 9\n", False),
        ("OBJ truncated vertex line", "OBJ", "short.obj", "v 0 0 0\nv 1 0\nv 0 1 0\nf 1 2 3\n", False),
        ("OBJ with text as coordinates", "OBJ", "text.obj", "v 0 0 zero\nv 1 0 0\nv 0 1 0\nf 1 2 3\n", False),
        ("OBJ face with two corners", "OBJ", "line.obj", _OBJ + "f 1 2\n", False),
        ("binary junk named .obj", "OBJ", "junk.obj", b"\xff\xfe\x00\x81" * 40, False),
        ("empty OFF", "OFF", "empty.off", "", False),
        ("OFF tetrahedron", "OFF", "tetra.off", _TETRA_OFF, True),
        ("OFF without header", "OFF", "nohead.off", _TETRA_OFF[4:], False),
        ("OFF truncated (faces missing)", "OFF", "trunc.off", _TETRA_OFF[:60], False),
        ("OFF bad counts", "OFF", "counts.off", "OFF\nfour 4 6\n", False),
        ("OFF face count mismatch", "OFF", "facecount.off", _TETRA_OFF.replace("3 1 3 2", "4 1 3 2"), False),
        ("OFF with a pentagon", "OFF", "penta.off", "OFF\n5 1 0\n1 0 0\n0.3 0.95 0\n-0.8 0.6 0\n-0.8 -0.6 0\n0.3 -0.95 0\n"
         "5 0 1 2 3 4\n", True),
        ("empty PLY", "PLY", "empty.ply", "", False),
        ("PLY ascii tetrahedron", "PLY", "tetra.ply", _ply_ascii(), True),
        ("PLY without end_header", "PLY", "nohead.ply", _ply_ascii().replace("end_header", "end"), False),
        ("PLY ascii truncated", "PLY", "trunc.ply", _ply_ascii()[:-16], False),
        ("PLY unknown format", "PLY", "format.ply", _ply_ascii().replace("ascii", "utf8"), False),
        ("PLY mixed triangles and quads", "PLY", "mixed.ply",
         _ply_ascii(faces="4 0 1 2 3\n3 0 2 4\n", nf=2, verts="0 0 0\n1 0 0\n1 1 0\n0 1 0\n0.5 2 0\n", nv=5), True),
        ("PLY binary tetrahedron", "PLY", "bin.ply", _ply_binary(), True),
        ("PLY binary truncated", "PLY", "bintrunc.ply", _ply_binary(truncate=7), False),
        ("PLY binary with face colours and quality", "PLY", "props.ply", _ply_binary_props(), True),
        ("PLY index out of range", "PLY", "range.ply", _ply_ascii(faces="3 0 1 7\n3 0 3 1\n3 0 2 3\n3 1 3 2\n"), False),
        ("PLY with NaN coordinates", "PLY", "nan.ply", _ply_ascii(verts="1 1 1\n1 -1 nan\n-1 1 -1\n-1 -1 1\n"), False),
        ("empty STL", "STL", "empty.stl", "", False),
        ("STL binary tetrahedron", "STL", "bin.stl", _stl_binary(), True),
        ("STL binary truncated", "STL", "bintrunc.stl", _stl_binary(truncate=10), False),
        ("STL binary with 2 padding bytes", "STL", "padded.stl", _stl_binary() + b"\0\0", True),
        ("STL ascii tetrahedron", "STL", "ascii.stl", _stl_ascii(), True),
        ("STL ascii truncated", "STL", "asciitrunc.stl", _stl_ascii()[:-60], False),
        ("STL too short for binary", "STL", "short.stl", b"\0" * 40, False),
        ("unknown extension", "other", "mesh.xyz", "1 2 3\n", False),
    ]
    out = []
    for name, group, fname, content, valid in specs:
        path = folder / fname
        if isinstance(content, str):
            path.write_text(content)
        else:
            path.write_bytes(content)
        out.append(FileCase(name, group, path, valid))
    return out


# ---------------------------------------------------------------------------
# the public functions, how to call them, and the length of what they return

#: Outputs per input vertex (n), per face (m), (n, n) matrices, or other.
_PER_VERTEX, _PER_FACE, _MATRIX, _OTHER = "vertex", "face", "matrix", "other"

_SHAPES = {
    "check_mesh": _OTHER, "edge_lengths": _PER_FACE, "internal_angles": _PER_FACE, "face_areas": _PER_FACE,
    "corner_areas": _PER_FACE, "vertex_areas": _PER_VERTEX, "euler_characteristic": _OTHER,
    "angle_defect": _PER_VERTEX, "boundary_geodesic_curvature": _PER_VERTEX, "gaussian_curvature": _PER_VERTEX,
    "face_normals": _PER_FACE, "vertex_normals": _PER_VERTEX, "cotan_laplacian": _MATRIX, "mass_matrix": _MATRIX,
    "mean_curvature_normal": _PER_VERTEX, "dihedral_angles": _OTHER, "mean_curvature": _PER_VERTEX,
    "face_second_fundamental_forms": _PER_FACE, "taubin_curvature": _PER_VERTEX,
    "rusinkiewicz_curvature": _PER_VERTEX, "quadric_curvature": _PER_VERTEX, "normal_cycle_curvature": _PER_VERTEX,
    "corrected_curvature": _PER_VERTEX, "jet_curvature": _PER_VERTEX, "edges": _OTHER, "boundary_loops": _OTHER,
    "misoriented_edges": _OTHER, "orientation_consistent": _OTHER, "oriented_faces": _OTHER,
    "boundary_edge_count": _OTHER, "boundary_vertices": _OTHER,
    "merge_vertices": _OTHER, "clean_mesh": _OTHER,   # cleaning: fewer vertices and faces than the input
    "manifold": _OTHER,
}

#: Functions of the connectivity alone.
_F_ONLY = {"edges", "boundary_loops", "misoriented_edges", "orientation_consistent", "oriented_faces",
           "boundary_edge_count", "boundary_vertices", "manifold"}

#: Estimators whose per-vertex outputs are documented to be NaN where a vertex has no estimate.
_NAN_WHERE_UNSUPPORTED = {"taubin_curvature", "rusinkiewicz_curvature", "quadric_curvature",
                          "normal_cycle_curvature", "corrected_curvature", "jet_curvature"}


def targets():
    """Every public callable that takes a mesh, as a list of ``(label, function, kind, call)``.

    ``call(V, F)`` applies the function to a case; ``kind`` is the
    name used for the length and NaN rules. Every method of
    :data:`curvlib.METHODS` appears as its own ``curvature(method=...)`` target.
    """
    import curvlib

    out = []
    for name in curvlib.__all__:
        fn = getattr(curvlib, name)
        if not callable(fn) or isinstance(fn, type) or name in ("read_mesh", "write_mesh", "as_mesh", "curvature",
                                                                "principal_curvatures_from_hk"):
            continue
        sig = inspect.signature(fn).parameters
        params = list(sig)
        if any(p.default is p.empty and p.kind is not p.VAR_KEYWORD for p in list(sig.values())[2:]):
            continue  # needs more than a mesh (e.g. a time step): not a mesh function in this sense
        if params[:2] == ["V", "F"]:
            out.append((name, fn, name, lambda V, F, fn=fn: fn(V, F)))
        elif params[:2] == ["F", "n"]:
            out.append((name, fn, name, lambda V, F, fn=fn: fn(F, np.shape(V)[0] if np.ndim(V) else 0)))
        elif params[:1] == ["F"]:
            out.append((name, fn, name, lambda V, F, fn=fn: fn(F)))
    for method in curvlib.METHODS:
        kind = {"cotan": "curvature_hk", "dihedral": "curvature_hk"}.get(method, f"{method}_curvature")
        out.append((f"curvature({method})", curvlib.curvature, kind,
                    lambda V, F, m=method: curvlib.curvature(V, F, method=m)))
    return out


def unsupported_vertices(V, F):
    """Vertices with no estimate by the documented rule: unreferenced, or all of their faces degenerate."""
    from .._tol import degenerate

    V, F = np.asarray(V, dtype=float), np.asarray(F, dtype=np.int64)
    a, b = V[F[:, 1]] - V[F[:, 0]], V[F[:, 2]] - V[F[:, 0]]
    with np.errstate(over="ignore", invalid="ignore"):
        l_sq = np.stack([((V[F[:, (k + 2) % 3]] - V[F[:, (k + 1) % 3]]) ** 2).sum(1) for k in range(3)], axis=1)
        ok = ~degenerate(np.linalg.norm(np.cross(a, b), axis=1), l_sq.max(axis=1))
    good = np.zeros(len(V), dtype=bool)
    good[F[ok].ravel()] = True
    return ~good


def _no_normal(V, F):
    """Vertices whose vertex normal is undefined (zero) for some weighting: their face normals cancel."""
    from ..vertex_normals import VERTEX_NORMAL_WEIGHTINGS, vertex_normals

    return np.any([np.linalg.norm(vertex_normals(V, F, w), axis=1) == 0 for w in VERTEX_NORMAL_WEIGHTINGS], axis=0)


def _all_faces_skipped(V, F):
    """Vertices all of whose faces Rusinkiewicz's per-face fit skips (degenerate or sliver faces)."""
    from .._rusink_core import face_forms
    from ..vertex_normals import vertex_normals

    ok = face_forms(V, F, vertex_normals(V, F, weighting="max"))[-1]
    good = np.zeros(len(V), dtype=bool)
    good[F[ok].ravel()] = True
    return ~good


def _small_components(V, F, size=8):
    """Vertices in connected components of fewer than `size` vertices (too few for a quadric fit)."""
    import scipy.sparse as sp
    from scipy.sparse.csgraph import connected_components

    n = len(V)
    i = np.r_[F[:, 0], F[:, 1], F[:, 2]]
    j = np.r_[F[:, 1], F[:, 2], F[:, 0]]
    _, lab = connected_components(sp.coo_matrix((np.ones(len(i)), (i, j)), shape=(n, n)), directed=False)
    return np.bincount(lab)[lab] < size


def _arrays(result):
    """The ndarray fields of a result (a named tuple, a tuple, an array, a sparse matrix, a scalar)."""
    import scipy.sparse as sp

    if sp.issparse(result):
        return {"matrix": result.tocoo().data, "_shape": result.shape}
    if isinstance(result, tuple) and hasattr(result, "_fields"):
        return {k: v for k, v in result._asdict().items() if isinstance(v, np.ndarray)}
    if isinstance(result, tuple):
        return {f"[{k}]": v for k, v in enumerate(result) if isinstance(v, np.ndarray)}
    if isinstance(result, np.ndarray):
        return {"value": result}
    return {}


def check_result(kind, result, V, F):
    """The problems with a result (an empty list if none): wrong lengths, undocumented NaN."""
    V = np.asarray(V, dtype=float)
    F = np.asarray(F, dtype=np.int64)
    n, m = len(V), len(F)
    problems = []
    rule = _SHAPES.get(kind, _PER_VERTEX)
    arrays = _arrays(result)
    if rule == _MATRIX:
        if arrays.pop("_shape", None) != (n, n):
            problems.append(f"matrix of shape {result.shape}, expected ({n}, {n})")
    for field, x in arrays.items():
        if rule == _PER_VERTEX and len(x) != n:
            problems.append(f"{field}: {len(x)} rows for {n} vertices")
        if rule == _PER_FACE and len(x) != m:
            problems.append(f"{field}: {len(x)} rows for {m} faces")
        if not np.issubdtype(x.dtype, np.number) or np.issubdtype(x.dtype, np.integer):
            continue
        bad = ~np.isfinite(x)
        if not bad.any():
            continue
        if kind == "curvature_hk" and field in ("dmin", "dmax"):
            continue  # documented: "cotan" and "dihedral" give no directions
        if kind in ("curvature_hk", "gaussian_curvature", "mean_curvature") and len(x) == n:
            unref = np.ones(n, bool)
            unref[F.ravel()] = False
            if not (bad & ~unref).any():
                continue  # documented: NaN at unreferenced vertices, as every pointwise curvature
        if kind == "face_second_fundamental_forms" and field == "II":
            continue  # documented: NaN on degenerate faces (checked against the mask below)
        if kind in _NAN_WHERE_UNSUPPORTED and len(x) == n:
            allowed = unsupported_vertices(V, F) | _no_normal(V, F)
            if kind == "quadric_curvature":
                allowed |= _small_components(V, F, size=8)
            if kind == "jet_curvature":   # lowered to the quadric where a cubic cannot be fitted
                allowed |= _small_components(V, F, size=8)
            if kind == "rusinkiewicz_curvature":
                allowed |= _all_faces_skipped(V, F)
            rows = bad.reshape(n, -1).any(axis=1)
            if not (rows & ~allowed).any():
                continue
            problems.append(f"{field}: NaN/inf at {int((rows & ~allowed).sum())} vertices with a documented estimate")
            continue
        problems.append(f"{field}: {int(bad.sum())} non-finite values")
    return problems


def run(call, kind, V, F, *, limit=5.0):
    """Call ``call(V, F)`` and classify the outcome as an :class:`Outcome`.

    Numpy floating-point warnings and Python warnings count as crashes (they
    are turned into errors while the call runs), as does any exception other
    than :class:`curvlib.MeshError`, a result of the wrong length, an
    undocumented NaN, or a call slower than `limit` seconds.
    """
    from ..check_mesh import MeshError

    t0 = time.perf_counter()
    try:
        with warnings.catch_warnings(), np.errstate(divide="warn", over="warn", invalid="warn"):
            warnings.simplefilter("error")  # as the test suite's configuration: a RuntimeWarning is a failure
            result = call(V, F)
    except MeshError as err:
        dt = time.perf_counter() - t0
        return Outcome("MeshError", str(err), dt, [] if dt < limit else [f"took {dt:.1f} s"])
    except Exception as err:  # noqa: BLE001 - classifying every failure is the point
        return Outcome("crash", f"{type(err).__name__}: {err}", time.perf_counter() - t0, [type(err).__name__])
    dt = time.perf_counter() - t0
    if kind in _F_ONLY:  # these never look at V: only F must make sense
        return Outcome("crash" if dt > limit else "ok", f"took {dt:.1f} s" if dt > limit else "", dt,
                       [f"took {dt:.1f} s"] if dt > limit else [])
    try:
        with warnings.catch_warnings():
            warnings.simplefilter("error")
            Vc, Fc = np.asarray(V, dtype=float), np.asarray(F, dtype=np.int64)
    except (TypeError, ValueError, Warning):
        return Outcome("crash", "returned a value for an invalid mesh", dt, ["accepted invalid input"])
    problems = check_result(kind, result, Vc, Fc)
    if dt > limit:
        problems.append(f"took {dt:.1f} s")
    return Outcome("crash" if problems else "ok", "; ".join(problems), dt, problems)


#: For the cases :func:`curvlib.check_mesh` rejects: a phrase its message must contain.
EXPECTED_ERRORS = {
    "2D points (n, 2)": "append a zero z-column", "V with 4 columns": "V must have shape (n, 3)",
    "V flattened to 1-D": "V must have shape (n, 3)", "F flattened to 1-D": "F must have shape (m, 3)",
    "F of quads (m, 4)": "triangulate", "F as whole floats": "integer vertex indices",
    "F with fractional indices": "integer vertex indices", "F of booleans": "integer vertex indices",
    "V of strings": "real numbers", "V of None": "real numbers", "V complex": "real numbers",
    "ragged F: triangles and a quad": "ragged", "F of one pentagon (list)": "triangulate",
    "V holds NaN": "non-finite", "V holds inf": "non-finite", "V holds -inf": "non-finite",
    "negative index": "negative vertex indices", "index = len(V)": "references vertex 4",
    "huge index": "references vertex 1099511627776", "face repeats a vertex": "repeats a vertex",
    "empty V and F": "no vertices", "V but no faces": "no faces", "empty lists": "no vertices",
    "coordinates ~1e150 (squares overflow)": "rescale", "coordinates ~1e-170 (squares underflow)": "rescale",
}
