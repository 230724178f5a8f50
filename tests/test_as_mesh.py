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
