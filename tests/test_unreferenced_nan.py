"""Unreferenced vertices (no face uses them) get one value from every public curvature function.

The rule (book/conventions.md, "Vertices no face uses"): a pointwise curvature is NaN there, from
every method, the composable functions included; an integrated quantity (the integral over the
vertex's dual cell, which is empty) and the vertex area are 0. Everywhere else the values are those
of the same mesh without the unreferenced vertices.
"""

import numpy as np
import pytest

import curvlib


def _padded(V, F):
    """`V, F` with unreferenced vertices inserted first, in the middle and last: one far away, one at
    the position of a referenced vertex, one right next to the surface (inside every ball of a
    radius neighbourhood), so that they would change the result if any method used them."""
    n = len(V)
    mid = n // 2
    extra = [np.array([9.0, -7, 5]), V[3].copy(), V[mid] * 1.001]
    W = np.vstack([extra[0], V[:mid], extra[1], V[mid:], extra[2]])
    new = np.r_[np.arange(1, mid + 1), np.arange(mid + 2, n + 2)]   # old index -> new index
    unref = np.ones(len(W), bool)
    unref[new] = False
    return W, new[F], unref


def _meshes():
    t = curvlib.shapes.torus(1.0, 0.4, 24)                      # closed: a finite estimate everywhere
    cap = curvlib.shapes.spherical_cap(3)                       # open: one-sided values at the boundary
    return {"torus": (t.V, t.F), "cap": (cap.V, cap.F)}


MESHES = _meshes()


def _edge(V, F):
    return float(np.linalg.norm(V[F] - V[np.roll(F, 1, axis=1)], axis=2).mean())


def _pointwise_calls():
    """Every public pointwise curvature function with each of its variants, as label -> call(V, F)."""
    calls = {}
    for area in curvlib.AREA_KINDS:
        calls[f"gaussian_curvature(area={area})"] = lambda V, F, a=area: curvlib.gaussian_curvature(V, F, area=a)
        for method in curvlib.MEAN_CURVATURE_METHODS:
            calls[f"mean_curvature({method}, area={area})"] = (
                lambda V, F, a=area, m=method: curvlib.mean_curvature(V, F, method=m, area=a))
        calls[f"principal_curvatures_from_hk(area={area})"] = lambda V, F, a=area: curvlib.principal_curvatures_from_hk(
            curvlib.mean_curvature(V, F, area=a), curvlib.gaussian_curvature(V, F, area=a))
        for method in ("cotan", "dihedral", "rusinkiewicz"):
            calls[f"curvature({method}, area={area})"] = lambda V, F, a=area, m=method: curvlib.curvature(V, F, m, area=a)
    for method in curvlib.METHODS:
        calls[f"curvature({method})"] = lambda V, F, m=method: curvlib.curvature(V, F, m)
    for method in ("quadric", "jet", "normal_cycle"):
        calls[f"curvature({method}, radius)"] = lambda V, F, m=method: curvlib.curvature(V, F, m, radius=2.5 * _edge(V, F))
    for name in ("taubin", "rusinkiewicz", "quadric", "normal_cycle", "corrected", "jet"):
        fn = getattr(curvlib, f"{name}_curvature")
        calls[f"{name}_curvature"] = lambda V, F, fn=fn: fn(V, F)
    for name in ("quadric", "normal_cycle", "jet"):
        fn = getattr(curvlib, f"{name}_curvature")
        calls[f"{name}_curvature(radius)"] = lambda V, F, fn=fn: fn(V, F, radius=2.5 * _edge(V, F))
    calls["corrected_curvature(hk=measures)"] = lambda V, F: curvlib.corrected_curvature(V, F, hk="measures")
    calls["jet_curvature(degree=4)"] = lambda V, F: curvlib.jet_curvature(V, F, degree=4)
    return calls


#: Integrated quantities and areas: 0 at an unreferenced vertex (an integral over an empty cell).
INTEGRATED = {
    "angle_defect": curvlib.angle_defect,
    "gaussian_curvature(integrated)": lambda V, F: curvlib.gaussian_curvature(V, F, integrated=True),
    "mean_curvature(cotan, integrated)": lambda V, F: curvlib.mean_curvature(V, F, integrated=True),
    "mean_curvature(dihedral, integrated)": lambda V, F: curvlib.mean_curvature(V, F, method="dihedral",
                                                                                integrated=True),
    "mean_curvature_normal": curvlib.mean_curvature_normal,
    "boundary_geodesic_curvature": curvlib.boundary_geodesic_curvature,
    **{f"vertex_areas({k})": (lambda V, F, k=k: curvlib.vertex_areas(V, F, k)) for k in curvlib.VERTEX_AREA_KINDS},
}

POINTWISE = _pointwise_calls()

#: Public names with "curvature" in them that take no mesh or are not per-vertex curvatures.
NOT_PER_VERTEX = {"point_cloud_curvature", "PointCloudCurvature", "Curvature", "PrincipalCurvatures",
                  "MEAN_CURVATURE_METHODS", "mean_curvature_flow", "MeanCurvatureFlow", "face_second_fundamental_forms",
                  "FaceSecondFundamentalForms"}


def test_every_public_curvature_function_is_covered():
    """A new public curvature function fails here until it is added to one of the two lists above."""
    public = {name for name in curvlib.__all__ if "curvature" in name.lower()} - NOT_PER_VERTEX
    covered = {label.split("(")[0] for label in [*POINTWISE, *INTEGRATED]}
    assert public <= covered, public - covered


def _fields(result):
    if isinstance(result, tuple):
        return dict(result._asdict())
    return {"value": result}


# the padded mesh lists the compact mesh's vertices in the same relative order, so every sum and fit
# runs in the same order: the values away from the unreferenced vertices are bitwise equal (measured
# on both meshes, every call, directions included), and the tests demand that


@pytest.mark.parametrize("mesh", list(MESHES))
@pytest.mark.parametrize("label", list(POINTWISE))
def test_pointwise_is_nan_exactly_at_unreferenced_vertices(label, mesh):
    V, F = MESHES[mesh]
    W, G, unref = _padded(V, F)
    got = _fields(POINTWISE[label](W, G))
    want = _fields(POINTWISE[label](V, F))
    no_directions = label.startswith(("curvature(cotan", "curvature(dihedral"))
    for name, x in got.items():
        x = np.asarray(x)
        assert x.shape[0] == len(W), (label, name)
        if name in ("dmin", "dmax") and no_directions:
            assert np.isnan(x).all(), (label, name)      # documented: these methods give no directions
            continue
        assert np.isnan(x[unref]).all(), (label, name, x[unref])
        assert np.isfinite(x[~unref]).all(), (label, name)
        np.testing.assert_array_equal(x[~unref], want[name], err_msg=f"{label} {name}")


@pytest.mark.parametrize("mesh", list(MESHES))
@pytest.mark.parametrize("label", list(INTEGRATED))
def test_integrated_and_areas_are_zero_at_unreferenced_vertices(label, mesh):
    V, F = MESHES[mesh]
    W, G, unref = _padded(V, F)
    x, y = INTEGRATED[label](W, G), INTEGRATED[label](V, F)
    assert (x[unref] == 0).all(), (label, x[unref])
    np.testing.assert_array_equal(x[~unref], y, err_msg=label)


def test_gauss_bonnet_and_medians_need_no_special_case():
    """The two things a user does with the result: sum the integrated values (Gauss-Bonnet, exact)
    and take statistics of the pointwise ones (the issue's median moved from 4.03 to 2.08 when the
    composable functions gave 0 and the tensor methods NaN)."""
    V, F = MESHES["cap"]
    W, G, unref = _padded(V, F)
    chi = curvlib.euler_characteristic(W, G)
    total = curvlib.angle_defect(W, G).sum() + curvlib.boundary_geodesic_curvature(W, G).sum()
    assert abs(total - 2 * np.pi * chi) < 1e-12
    compact = curvlib.gaussian_curvature(V, F)
    for K in (curvlib.gaussian_curvature(W, G), curvlib.curvature(W, G, "cotan").K):
        assert np.nanmedian(K) == pytest.approx(np.median(compact), rel=1e-12)


def test_a_mesh_without_unreferenced_vertices_has_no_nan():
    V, F = MESHES["torus"]
    for fn in (curvlib.gaussian_curvature, curvlib.mean_curvature, lambda V, F: curvlib.curvature(V, F, "cotan").kmin):
        assert np.isfinite(fn(V, F)).all()


def test_principal_curvatures_from_hk_passes_nan_only_where_both_are():
    k = curvlib.principal_curvatures_from_hk([0.5, np.nan, 1.0], [0.25, np.nan, 1.0])
    assert np.isnan(k.kmin[1]) and np.isnan(k.kmax[1]) and np.isfinite(k.kmin[[0, 2]]).all()
    for H, K in (([1.0, np.nan], [1.0, 2.0]), ([1.0, 2.0], [np.nan, 1.0]), ([np.inf], [np.inf])):
        with pytest.raises(curvlib.MeshError, match="H and K must be finite"):
            curvlib.principal_curvatures_from_hk(H, K)
