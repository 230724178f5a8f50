"""Validate once when functions compose: a public call runs check_mesh once.

Public functions validate their input; when one public function builds on
others it hands the checked arrays to their unchecked kernels in the toolkit
modules (e.g. ``_operators.mass``, ``_operators.laplacian``,
``_face_measures.normals``), so the mesh is checked once per call however
many steps the computation has.
"""

import inspect
import sys
from unittest import mock

import numpy as np
import pytest

import curvlib

# check_mesh is imported by name into every module, so it cannot be patched where it is used; the
# vertex check it calls first (curvlib._validate.check_vertices) is looked up in curvlib/check_mesh.py's
# globals at each call, so
# counting that function counts the check_mesh calls. (``curvlib.check_mesh`` is the function,
# which shadows the module: take the module from sys.modules.)
_CHECK_MODULE = sys.modules["curvlib.check_mesh"]


def _check_mesh_calls(fn, *args, **kwargs):
    with mock.patch.object(_CHECK_MODULE, "check_vertices", wraps=_CHECK_MODULE.check_vertices) as spy:
        fn(*args, **kwargs)
    return spy.call_count


@pytest.fixture(scope="module")
def sphere():
    s = curvlib.shapes.icosphere(2)
    return s.V, s.F


@pytest.fixture(scope="module")
def cap():
    s = curvlib.shapes.spherical_cap(3)      # a mesh with boundary
    return s.V, s.F


def test_the_counter_sees_check_mesh(sphere):
    V, F = sphere
    assert _check_mesh_calls(curvlib.check_mesh, V, F) == 1
    assert _check_mesh_calls(lambda: [curvlib.check_mesh(V, F) for _ in range(3)]) == 3


def test_heat_geodesic_distance_checks_once(sphere, cap):
    # it builds on edge_lengths, cotan_laplacian and mass_matrix (vertex_areas): five checks before
    for V, F in (sphere, cap):
        assert _check_mesh_calls(curvlib.heat_geodesic_distance, V, F, 0) == 1
        assert _check_mesh_calls(curvlib.heat_geodesic_distance, V, F, [0, 1], t=0.01) == 1


@pytest.mark.parametrize("kind", curvlib.MASS_MATRIX_KINDS)
def test_mass_matrix_checks_once(sphere, kind):
    assert _check_mesh_calls(curvlib.mass_matrix, *sphere, kind) == 1


@pytest.mark.parametrize("method", curvlib.METHODS)
def test_curvature_checks_once(sphere, method):
    assert _check_mesh_calls(curvlib.curvature, *sphere, method) == 1


def test_composed_functions_check_once(cap):
    V, F = cap
    for fn in (curvlib.boundary_geodesic_curvature, curvlib.dihedral_angles,
               curvlib.face_second_fundamental_forms, curvlib.gaussian_curvature, curvlib.mean_curvature):
        assert _check_mesh_calls(fn, V, F) == 1, fn.__name__


def test_flow_setup_checks_once(sphere):
    # the operators of the initial mesh come from the checked arrays; each step of the flow checks
    # the new positions it computes (not counted here: a frozen operator takes no step-wise checks)
    V, F = sphere
    for scheme in ("implicit", "conformal", "explicit"):
        assert _check_mesh_calls(curvlib.MeanCurvatureFlow, V, F, dt=1e-4, scheme=scheme, freeze_operator=True) == 1


def test_mean_curvature_flow_checks_once(sphere, cap):
    # the function resolves the mesh and hands it to MeanCurvatureFlow, which checks it (was twice)
    for V, F in (sphere, cap):
        assert _check_mesh_calls(curvlib.mean_curvature_flow, V, F, dt=1e-4, steps=2) == 1
        assert _check_mesh_calls(curvlib.mean_curvature_flow, (V, F), dt=1e-4, steps=2, normalize="area") == 1


@pytest.mark.parametrize("normalize", [None, "area", "volume"])
def test_a_flow_step_checks_its_positions_once(sphere, normalize):
    # a step takes positions X (a public call): it checks them once and builds M and L on shared
    # corners with the kernels (was mass_matrix + cotan_laplacian: two check_mesh per step, three
    # with normalize)
    V, F = sphere
    flow = curvlib.MeanCurvatureFlow(V, F, dt=1e-4, normalize=normalize)
    module = sys.modules["curvlib.mean_curvature_flow"]
    with mock.patch.object(module, "check_vertices", wraps=module.check_vertices) as spy:
        counted = _check_mesh_calls(flow.step, V)
    assert (counted, spy.call_count) == (0, 1)


def _pair_and_object(V, F):
    class Duck:   # anything with .vertices and .faces is a mesh object (trimesh style)
        vertices, faces = V, F

    return (V, F), Duck()


def test_mesh_objects_are_checked_once(sphere):
    # f(mesh): the mesh object becomes arrays (as as_mesh does) and the function's check_mesh is the
    # only one (as_mesh's own check ran before it: twice per call)
    V, F = sphere
    names = [name for name in _mesh_functions() if inspect.signature(getattr(curvlib, name)).parameters["F"].default is None]
    assert "gaussian_curvature" in names and "curvature" in names
    counts = {(name, type(mesh).__name__): _check_mesh_calls(getattr(curvlib, name), mesh)
              for name in names for mesh in _pair_and_object(V, F)}
    assert {key: c for key, c in counts.items() if c != 1} == {}
    for mesh in _pair_and_object(V, F):
        assert _check_mesh_calls(curvlib.as_mesh, mesh) == 1


def test_clean_mesh_welds_without_validating_again(monkeypatch):
    # clean_mesh checks V and F with its own rules once; the welding is merge_vertices' kernel, not
    # merge_vertices (which would check V, F and tol again)
    V = np.array([[0., 0, 0], [1, 0, 0], [1, 1, 0], [0, 0, 0], [1, 1, 0], [0, 1, 0]])
    F = np.array([[0, 1, 2], [3, 4, 5]])
    clean, merge = sys.modules["curvlib.clean_mesh"], sys.modules["curvlib.merge_vertices"]
    with mock.patch.object(clean, "check_vertices", wraps=clean.check_vertices) as own, \
            mock.patch.object(merge, "check_vertices", wraps=merge.check_vertices) as merges:
        out = curvlib.clean_mesh(V, F)
    assert (own.call_count, merges.call_count) == (1, 0)
    assert len(out.V) == 4 and out.F.tolist() == [[0, 1, 2], [0, 2, 3]]


# public functions that take (V, F) but validate V with their own rules instead of check_mesh
# (they repair meshes that check_mesh would reject)
_OWN_VALIDATION = {"merge_vertices", "clean_mesh"}


def _mesh_functions():
    for name in curvlib.__all__:
        fn = getattr(curvlib, name)
        if not inspect.isfunction(fn) or name in _OWN_VALIDATION:
            continue
        params = list(inspect.signature(fn).parameters.values())
        required = [p.name for p in params[2:] if p.default is p.empty and p.kind is not p.VAR_KEYWORD]
        if [p.name for p in params[:2]] == ["V", "F"] and not required:
            yield name


def test_every_public_mesh_function_checks_once(sphere):
    names = list(_mesh_functions())
    assert "vertex_areas" in names and "curvature" in names   # the sweep finds the functions
    V, F = sphere
    counts = {name: _check_mesh_calls(getattr(curvlib, name), V, F) for name in names}
    assert {name: c for name, c in counts.items() if c != 1} == {}


def test_results_do_not_depend_on_the_input_types(sphere):
    # the private forms take what check_mesh returns; lists and int32 give the same numbers
    V, F = sphere
    ref = curvlib.heat_geodesic_distance(V, F, 0)
    np.testing.assert_array_equal(curvlib.heat_geodesic_distance(V.tolist(), F.astype(np.int32), 0), ref)
