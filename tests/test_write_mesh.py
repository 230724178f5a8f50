"""write_mesh: formats, point data, and its error messages (round trips are in test_read_mesh)."""

import numpy as np
import pytest

import curvlib
from curvlib import MeshError


@pytest.fixture
def tri():
    return np.array([[0.0, 0, 0], [1, 0, 0], [0, 1, 0]]), np.array([[0, 1, 2]])


def test_obj_and_off_text_is_what_other_tools_expect(tmp_path, tri):
    V, F = tri
    curvlib.write_mesh(tmp_path / "t.obj", V, F)
    assert (tmp_path / "t.obj").read_text().splitlines()[-1] == "f 1 2 3"     # 1-based
    curvlib.write_mesh(tmp_path / "t.off", V, F)
    assert (tmp_path / "t.off").read_text().splitlines()[:2] == ["OFF", "3 1 0"]


def test_binary_stl_normal_and_size(tmp_path, tri):
    V, F = tri
    curvlib.write_mesh(tmp_path / "t.stl", V, F)
    raw = (tmp_path / "t.stl").read_bytes()
    assert len(raw) == 84 + 50
    np.testing.assert_array_equal(np.frombuffer(raw, "<f4", 3, 84), [0, 0, 1])


def test_errors(tmp_path, tri):
    V, F = tri
    with pytest.raises(MeshError, match=r"t\.vtk: unknown mesh format '\.vtk'; write_mesh knows"):
        curvlib.write_mesh(tmp_path / "t.vtk", V, F)
    with pytest.raises(MeshError, match=r"t\.obj: only PLY files can store point_data \(H\); use a \.ply path"):
        curvlib.write_mesh(tmp_path / "t.obj", V, F, point_data={"H": np.zeros(3)})
    with pytest.raises(MeshError, match=r"point_data\['H'\] must have shape \(3,\), one value per vertex; got \(2,\)"):
        curvlib.write_mesh(tmp_path / "t.ply", V, F, point_data={"H": np.zeros(2)})
    with pytest.raises(MeshError, match=r"point_data name 'mean curvature' is not usable as a PLY property"):
        curvlib.write_mesh(tmp_path / "t.ply", V, F, point_data={"mean curvature": np.zeros(3)})
    with pytest.raises(MeshError, match=r"F references vertex 5"):
        curvlib.write_mesh(tmp_path / "t.ply", V, [[0, 1, 5]])
