"""as_mesh: (V, F) tuples with polygons, trimesh, pyvista, paths; errors."""

import sys

import numpy as np
import pytest

import curvlib
from curvlib import MeshError

SQUARE = np.array([[0.0, 0, 0], [1, 0, 0], [1, 1, 0], [0, 1, 0], [2, 0, 0]])


def test_triangles_pass_through_validated():
    V, F = curvlib.as_mesh((SQUARE.tolist(), [[0, 1, 2]]))
    assert V.dtype == np.float64 and F.dtype == np.int64 and F.tolist() == [[0, 1, 2]]


def test_quads_and_ragged_polygons_are_fan_triangulated():
    _, F = curvlib.as_mesh((SQUARE, np.array([[0, 1, 2, 3]])))
    assert F.tolist() == [[0, 1, 2], [0, 2, 3]]
    _, F = curvlib.as_mesh((SQUARE, [[0, 1, 2, 3], [1, 4, 2]]))
    assert F.tolist() == [[0, 1, 2], [0, 2, 3], [1, 4, 2]]


def test_trimesh_object():
    trimesh = pytest.importorskip("trimesh")
    s = curvlib.shapes.icosphere(1)
    m = trimesh.Trimesh(s.V, s.F, process=False)
    V, F = curvlib.as_mesh(m)
    np.testing.assert_array_equal(V, s.V)
    np.testing.assert_array_equal(F, s.F)


def test_pyvista_polydata_triangulated_and_not_imported_otherwise():
    pv = pytest.importorskip("pyvista")
    quad = pv.PolyData(SQUARE[:4], faces=np.array([4, 0, 1, 2, 3]))
    V, F = curvlib.as_mesh(quad)
    np.testing.assert_array_equal(V, SQUARE[:4])
    assert len(F) == 2 and np.allclose(curvlib.face_normals(V, F), [0, 0, 1])
    s = curvlib.shapes.icosphere(1)
    tri = pv.PolyData(s.V, faces=np.hstack([np.full((len(s.F), 1), 3), s.F]).ravel())
    V, F = curvlib.as_mesh(tri)
    np.testing.assert_array_equal(F, s.F)
    with pytest.raises(MeshError, match=r"pyvista.PolyData: the mesh has no polygon cells"):
        curvlib.as_mesh(pv.PolyData(SQUARE))


def test_import_curvlib_and_as_mesh_do_not_import_pyvista():
    import subprocess

    code = ("import sys, numpy as np, curvlib; curvlib.as_mesh((np.eye(3), [[0, 1, 2]])); "
            "print(any(m in sys.modules for m in ('pyvista', 'matplotlib', 'trimesh')))")
    out = subprocess.run([sys.executable, "-c", code], capture_output=True, text=True, check=True).stdout
    assert out.strip() == "False"


def test_path(tmp_path):
    s = curvlib.shapes.icosphere(1)
    curvlib.write_mesh(tmp_path / "s.off", s.V, s.F)
    V, F = curvlib.as_mesh(str(tmp_path / "s.off"))
    np.testing.assert_array_equal(F, s.F)


def test_errors():
    with pytest.raises(MeshError, match=r"cannot make a mesh from a builtins.int; pass \(V, F\), a trimesh.Trimesh"):
        curvlib.as_mesh(3)
    with pytest.raises(MeshError, match=r"\(V, F\): polygon 1 has 2 corners; a face needs at least 3"):
        curvlib.as_mesh((SQUARE, [[0, 1, 2, 3], [1, 4]]))
    with pytest.raises(MeshError, match=r"F references vertex 9"):
        curvlib.as_mesh((SQUARE, [[0, 1, 9]]))


def _textured_obj(path, s):
    """An OBJ with one texture coordinate per face corner: VTK splits every point per face on reading."""
    lines = [f"v {x!r} {y!r} {z!r}" for x, y, z in s.V.tolist()]
    lines += [f"vt {u:.3f} {v:.3f}" for u, v in np.random.default_rng(0).random((3 * len(s.F), 2))]
    lines += [f"f {a + 1}/{3 * k + 1} {b + 1}/{3 * k + 2} {c + 1}/{3 * k + 3}" for k, (a, b, c) in enumerate(s.F.tolist())]
    path.write_text("\n".join(lines) + "\n")


def test_pyvista_points_split_at_texture_seams_are_welded(tmp_path):
    pv = pytest.importorskip("pyvista")
    s = curvlib.shapes.icosphere(2, radius=2.0)
    _textured_obj(tmp_path / "t.obj", s)
    mesh = pv.read(tmp_path / "t.obj")
    assert mesh.n_points == 3 * len(s.F)            # what a user gets from pyvista: a triangle soup
    V, F = curvlib.as_mesh(mesh)
    assert len(V) == len(s.V) and len(F) == len(s.F)
    c = curvlib.curvature(V, F, method="cotan")
    np.testing.assert_allclose(c.H, 0.5, rtol=0.05)   # icosphere(2): cotan H within 5 % of 1/R (measured 2 %)
    V2, F2 = curvlib.as_mesh(mesh, merge=False)
    assert len(V2) == 3 * len(s.F)


def test_trimesh_split_vertices_welded_and_repeats_dropped():
    trimesh = pytest.importorskip("trimesh")
    s = curvlib.shapes.icosphere(1)
    soup = trimesh.Trimesh(s.V[s.F].reshape(-1, 3), np.arange(3 * len(s.F)).reshape(-1, 3), process=False)
    V, F = curvlib.as_mesh(soup)
    assert len(V) == len(s.V)
    np.testing.assert_array_equal(V[F], s.V[s.F])
    bad = trimesh.Trimesh(s.V, np.r_[s.F, [[1, 1, 2]]], process=False)
    with pytest.warns(curvlib.MeshWarning, match=r"Trimesh: dropped 1 face that lists a vertex twice \(the first: face 80\)"):
        V, F = curvlib.as_mesh(bad)
    np.testing.assert_array_equal(F, s.F)


def test_arrays_are_not_welded_unless_asked():
    V = np.array([[0.0, 0, 0], [1, 0, 0], [0, 1, 0], [0, 0, 0], [0, 1, 0], [-1, 0, 0]])
    F = [[0, 1, 2], [3, 4, 5]]
    assert len(curvlib.as_mesh((V, F))[0]) == 6
    V2, F2 = curvlib.as_mesh((V, F), merge=True)
    assert len(V2) == 4 and F2.tolist() == [[0, 1, 2], [0, 2, 3]]
    with pytest.raises(MeshError, match=r"repeats a vertex, e\.g\. face 1"):
        curvlib.as_mesh((V, [[0, 1, 2], [1, 1, 2]]))


def test_pyvista_mixed_polygons_keep_orientation():
    pv = pytest.importorskip("pyvista")
    V = np.array([[1, 0, 0], [0.2, 0.2, 0], [0, 1, 0], [0, 0, 0.0], [1, 1, 0]])
    mesh = pv.PolyData(V, faces=np.array([4, 0, 1, 2, 3, 3, 0, 4, 2]))
    V2, F = curvlib.as_mesh(mesh)
    assert len(F) == 3 and (curvlib.face_normals(V2, F)[:, 2] > 0).all()


def test_polygon_index_errors_name_the_polygon():
    with pytest.raises(MeshError, match=r"\(V, F\): F references vertex 7 \(polygon 1\), but V has only 5 vertices"):
        curvlib.as_mesh((SQUARE, [[0, 1, 2, 3], [1, 4, 2, 7]]))
    with pytest.raises(MeshError, match=r"\(V, F\): F has negative vertex indices \(polygon 0\)"):
        curvlib.as_mesh((SQUARE, np.array([[0, -1, 2, 3]])))
