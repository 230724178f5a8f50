"""One ``area=`` vocabulary (curvlib.AREA_KINDS) for every curvature function that takes it."""

import numpy as np
import pytest

import curvlib
from curvlib._areas import voronoi_corner_areas

AREA_METHODS = ("cotan", "dihedral", "rusinkiewicz")


def _obtuse_torus():
    """A torus with jitter: some obtuse triangles, so the four kinds differ."""
    m = curvlib.shapes.torus(n_major=24)
    rng = np.random.default_rng(4)
    h = curvlib.edge_lengths(m.V, m.F).mean()
    return m.V + 0.15 * h * rng.uniform(-1, 1, m.V.shape), m.F


def test_the_vocabulary():
    assert curvlib.AREA_KINDS == ("mixed", "barycentric", "circumcentric", "voronoi")
    assert set(curvlib.VERTEX_AREA_KINDS) < set(curvlib.AREA_KINDS)


@pytest.mark.parametrize("method", AREA_METHODS)
def test_every_kind_works_for_every_method(method):
    V, F = _obtuse_torus()
    s = curvlib.shapes.icosphere(3)
    seen = {}
    on_sphere = {kind: curvlib.curvature(s.V, s.F, method, area=kind).H for kind in curvlib.AREA_KINDS}
    # icosphere(3) has no obtuse triangle: there the mixed, the clipped and the plain Voronoi cells are
    # one cell (equal to rounding, measured 7e-16), and barycentric cells differ (H off by 0.14 for cotan)
    for kind in ("circumcentric", "voronoi"):
        np.testing.assert_allclose(on_sphere[kind], on_sphere["mixed"], rtol=1e-13)
    if method != "rusinkiewicz":   # its weights are normalised per vertex: the cells nearly cancel
        assert np.abs(on_sphere["barycentric"] - on_sphere["mixed"]).max() > 0.1
    for kind in curvlib.AREA_KINDS:
        if kind != "circumcentric":                   # negative cells on the jittered torus
            seen[kind] = curvlib.curvature(V, F, method, area=kind).H
    # the kinds are different cells on a mesh with obtuse triangles
    assert np.abs(seen["voronoi"] - seen["mixed"]).max() > 1e-6
    assert np.abs(seen["barycentric"] - seen["mixed"]).max() > 1e-6


def test_voronoi_cells_for_cotan_are_trimesh2s():
    V, F = _obtuse_torus()
    A = np.bincount(F.ravel(), weights=voronoi_corner_areas(V, F).ravel(), minlength=len(V))
    Hint = curvlib.mean_curvature(V, F, integrated=True)
    np.testing.assert_allclose(curvlib.mean_curvature(V, F, area="voronoi"), Hint / A, rtol=1e-13)
    Kint = curvlib.gaussian_curvature(V, F, integrated=True)
    np.testing.assert_allclose(curvlib.gaussian_curvature(V, F, area="voronoi"), Kint / A, rtol=1e-13, atol=1e-13)
    c = curvlib.curvature(V, F, "cotan", area="voronoi")
    np.testing.assert_allclose(c.H, Hint / A, rtol=1e-13)


@pytest.mark.parametrize("method", AREA_METHODS)
def test_aliases_and_errors(method):
    s = curvlib.shapes.icosphere(2)
    want = curvlib.curvature(s.V, s.F, method, area="mixed")
    for alias in ("meyer", "Mixed"):
        np.testing.assert_array_equal(curvlib.curvature(s.V, s.F, method, area=alias).H, want.H)
    with pytest.raises(curvlib.MeshError, match="unknown area 'cell'; choose one of mixed, barycentric, "
                                                "circumcentric, voronoi"):
        curvlib.curvature(s.V, s.F, method, area="cell")
    with pytest.raises(curvlib.MeshError, match="unknown area 3"):
        curvlib.curvature(s.V, s.F, method, area=3)


def test_zero_area_cell_message_does_not_advise_the_default():
    V = np.array([[0.0, 0, 0], [1, 0, 0], [0, 1, 0], [0.5, 0.5, 0]])
    F = [[0, 1, 2], [1, 3, 2]]                        # vertex 3 lies only in a zero-area face
    with pytest.raises(curvlib.MeshError, match=r"vertices 3 have a mixed dual cell .*clean_mesh") as info:
        curvlib.gaussian_curvature(V, F)
    assert "area='mixed'" not in str(info.value)
    W = np.array([[0.0, 0, 0], [4, 0, 0], [2, 1, 0]])
    with pytest.raises(curvlib.MeshError, match=r"circumcentric dual cell .*the default area='mixed'"):
        curvlib.gaussian_curvature(W, [[0, 1, 2]], area="circumcentric")
