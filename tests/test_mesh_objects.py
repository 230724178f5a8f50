"""Every public curvature function takes a trimesh or PyVista mesh where it takes (V, F)."""

import numpy as np
import pytest

import curvlib

FUNCTIONS = ["mean_curvature", "gaussian_curvature", "taubin_curvature", "rusinkiewicz_curvature",
             "quadric_curvature", "normal_cycle_curvature", "corrected_curvature", "jet_curvature", "curvature"]


def _objects(V, F):
    trimesh = pytest.importorskip("trimesh")
    pv = pytest.importorskip("pyvista")
    return {"trimesh": trimesh.Trimesh(V, F, process=False),
            "pyvista": pv.PolyData(V, np.c_[np.full(len(F), 3), F].ravel()),
            "pair": (V, F)}


@pytest.mark.parametrize("name", FUNCTIONS)
def test_mesh_objects_give_the_arrays_result(name):
    s = curvlib.shapes.torus(n_major=16)
    fn = getattr(curvlib, name)
    want = fn(s.V, s.F)
    for label, obj in _objects(s.V, s.F).items():
        got = fn(obj)
        for x, y in zip(np.atleast_1d(got) if isinstance(got, np.ndarray) else got,
                        np.atleast_1d(want) if isinstance(want, np.ndarray) else want):
            np.testing.assert_array_equal(x, y, err_msg=f"{name} {label}")


def test_flow_takes_mesh_objects():
    s = curvlib.shapes.icosphere(2)
    want = curvlib.mean_curvature_flow(s.V, s.F, dt=1e-3, steps=2)
    for obj in _objects(s.V, s.F).values():
        np.testing.assert_array_equal(curvlib.mean_curvature_flow(obj, dt=1e-3, steps=2), want)
        np.testing.assert_array_equal(curvlib.MeanCurvatureFlow(obj, dt=1e-3).run(s.V, 2), want)


def test_a_bare_array_without_faces_is_a_mesh_error():
    with pytest.raises(curvlib.MeshError):
        curvlib.taubin_curvature(np.eye(3))
