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


#: (V, F) functions that keep F required: they work on the arrays as given (check_mesh validates them,
#: merge_vertices and clean_mesh return index maps into them, which as_mesh's welding would shift) or
#: take a further positional argument (heat_geodesic_distance's sources).
ARRAYS_ONLY = {"check_mesh", "merge_vertices", "clean_mesh", "heat_geodesic_distance"}


def _same(x, y, msg):
    import scipy.sparse as sp

    if sp.issparse(x):
        assert (x != y).nnz == 0, msg
    elif isinstance(x, tuple):
        for a, b in zip(x, y):
            _same(a, b, msg)
    else:
        np.testing.assert_array_equal(x, y, err_msg=msg)


def test_every_public_mesh_function_takes_mesh_objects():
    """Every public function whose first two parameters are V, F (other than ARRAYS_ONLY) lets F be
    omitted for a trimesh or PyVista mesh, with the arrays' result."""
    import inspect

    s = curvlib.shapes.torus(n_major=16)
    objects = _objects(s.V, s.F)
    checked = set()
    for name in curvlib.__all__:
        fn = getattr(curvlib, name)
        if not callable(fn) or isinstance(fn, type) or name in ARRAYS_ONLY:
            continue
        params = inspect.signature(fn).parameters
        if list(params)[:2] != ["V", "F"]:
            continue
        assert params["F"].default is None, name
        want = fn(s.V, s.F) if "flow" not in name else None
        if want is None:
            continue          # the flow has its own test above
        for label, obj in objects.items():
            _same(fn(obj), want, f"{name} {label}")
        checked.add(name)
    assert {"angle_defect", "vertex_areas", "cotan_laplacian", "face_second_fundamental_forms",
            "euler_characteristic", "curvature"} <= checked, checked


def test_an_option_in_the_place_of_f_is_a_mesh_error_saying_so():
    s = curvlib.shapes.icosphere(1)
    for obj in list(_objects(s.V, s.F).values())[:2]:     # trimesh, pyvista
        with pytest.raises(curvlib.MeshError, match="mesh object and F is 'max': with a mesh object omit F"):
            curvlib.vertex_normals(obj, "max")
        np.testing.assert_array_equal(curvlib.vertex_normals(obj, weighting="max"),
                                      curvlib.vertex_normals(s.V, s.F, weighting="max"))
