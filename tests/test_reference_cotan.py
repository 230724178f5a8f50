"""The cotangent kernel (curvlib._cotan_kh, behind angle_defect, gaussian_curvature, mean_curvature,
vertex_areas and curvature("cotan"/"dihedral")) against the per-vertex loops of
curvlib.testing.reference.cotan, on the awkward meshes, for several block sizes, both ways of summing
a block (local and stored) and both thread splits."""

import functools

import numpy as np
import pytest

import curvlib
from curvlib import _cotan_kh
from curvlib.testing.meshes import awkward
from curvlib.testing.reference import cotan as ref

MESHES = awkward()
KINDS = ("mixed", "barycentric", "circumcentric", "voronoi")

# Tolerances, measured on these meshes over every split below (worst case in brackets), with room
# for other summation orders (platforms, numpy versions):
# - defects, absolutely in radians, 1e-14 [1.8e-15, 2 ulps of 2 pi]: sums of ~6 angles; the kernel
#   forms one cross product per face and the third angle as pi minus the other two, the reference
#   one cross product per corner;
# - areas and integrated H relative to the mesh's largest |value|, 1e-13 [1.1e-15, the saddle's
#   cotangent H]: another order of the same products and sums.
DEFECT_ATOL = 1e-14
REL = 1e-13

SPLITS = [pytest.param(None, id="default"), pytest.param((8, 0, 4), id="block8-local"),
          pytest.param((8, 0, 0), id="block8-stored"), pytest.param((50, 10**9, 4), id="block50-threads")]
# the 3648-face torus takes ~10 s in the reference loops: with the slow tests (the small meshes already
# make 10-40 blocks of 8 faces)
NAMES = [pytest.param(name, marks=[pytest.mark.slow] if len(MESHES[name][1]) > 1000 else []) for name in sorted(MESHES)]


@functools.lru_cache(maxsize=None)
def reference(name):
    V, F = MESHES[name]
    out = {"defect": ref.angle_defect(V, F), "cotan": ref.mean_curvature_cotan(V, F),
           "dihedral": ref.mean_curvature_dihedral(V, F)}
    for kind in KINDS:
        out[kind] = ref.vertex_areas(V, F, kind)
    return out


def _split(monkeypatch, split):
    if split is not None:
        block, threaded, local = split
        monkeypatch.setattr(_cotan_kh, "_BLOCK", block)
        monkeypatch.setattr(_cotan_kh, "_THREADED", threaded)
        monkeypatch.setattr(_cotan_kh, "_LOCAL", local)


def _close(got, want, name, what):
    scale = max(np.abs(want).max(), 1e-300)
    np.testing.assert_allclose(got, want, rtol=0, atol=REL * scale, err_msg=f"{name}: {what}")


def _check(name):
    V, F = MESHES[name]
    r = reference(name)
    np.testing.assert_allclose(curvlib.angle_defect(V, F), r["defect"], rtol=0, atol=DEFECT_ATOL, err_msg=name)
    np.testing.assert_allclose(curvlib.gaussian_curvature(V, F, integrated=True), r["defect"], rtol=0,
                               atol=DEFECT_ATOL, err_msg=name)
    for method in ("cotan", "dihedral"):
        _close(curvlib.mean_curvature(V, F, method=method, integrated=True), r[method], name, method)
    for kind in KINDS:
        if kind != "voronoi":
            _close(curvlib.vertex_areas(V, F, kind), r[kind], name, kind)
        A = r[kind]
        try:
            Kref = ref.pointwise(r["defect"], A, F)
        except ValueError:   # a referenced vertex without area: the kernel raises too
            with pytest.raises(curvlib.MeshError, match="dual cell of area <= 0"):
                curvlib.gaussian_curvature(V, F, area=kind)
            with pytest.raises(curvlib.MeshError, match="dual cell of area <= 0"):
                curvlib.curvature(V, F, "cotan", area=kind)
            continue
        unref = np.isnan(Kref)
        for got in (curvlib.gaussian_curvature(V, F, area=kind),) + tuple(
                curvlib.curvature(V, F, h, area=kind).K for h in ("cotan", "dihedral")):
            assert np.array_equal(np.isnan(got), unref), (name, kind)
            # the defect's tolerance, divided by the cell (whose own rounding is relative)
            np.testing.assert_allclose(got[~unref] * A[~unref], Kref[~unref] * A[~unref], rtol=REL,
                                       atol=DEFECT_ATOL, err_msg=f"{name}: K {kind}")
        for h in ("cotan", "dihedral"):
            Href = ref.pointwise(r[h], A, F)
            for got in (curvlib.curvature(V, F, h, area=kind).H, curvlib.mean_curvature(V, F, method=h, area=kind)):
                assert np.array_equal(np.isnan(got), unref), (name, kind)
                _close(got[~unref] * A[~unref], Href[~unref] * A[~unref], name, f"H {h} {kind}")


@pytest.mark.parametrize("split", SPLITS)
@pytest.mark.parametrize("name", NAMES)
def test_kernel_equals_the_reference(monkeypatch, name, split):
    _split(monkeypatch, split)
    _check(name)


@pytest.mark.slow
@pytest.mark.parametrize("name", sorted(MESHES))
def test_block_size_one(monkeypatch, name):
    """One face per block, every block its own thread split: the extreme of the splits above."""
    _split(monkeypatch, (1, 0, 4))
    _check(name)


def test_boundary_of_non_manifold_and_misoriented_vertices():
    """K alone finds the boundary by the one-ring test of _cotan_kh.boundary; where its first (index)
    hash cancels (a vertex of a Moebius strip: neighbours 1 + 23 = 12 + 12) or several fans meet
    (two cones sharing their apex, one of them open), the result is still the edge count's."""
    from tests._bad_corpus import array_cases

    meshes = [(c.name, c.V, c.F) for c in array_cases() if len(c.F) <= 2000]   # the loops are slow
    rng = np.random.default_rng(0)
    s = curvlib.shapes.spherical_cap(2)
    n = len(s.V)
    bowtie = np.vstack([s.F, s.F[rng.permutation(len(s.F))[: len(s.F) // 2]] + n])   # a closed and a holed copy
    V2 = np.vstack([s.V, s.V + [3.0, 0, 0]])
    bowtie[bowtie == n] = 0   # the second copy's first vertex is the first's: two fans at vertex 0
    meshes.append(("two fans", V2, bowtie))
    checked = 0
    for name, V, F in meshes:
        try:
            V, F = curvlib.check_mesh(V, F)
        except curvlib.MeshError:
            continue
        np.testing.assert_allclose(curvlib.angle_defect(V, F), ref.angle_defect(V, F), rtol=0,
                                   atol=DEFECT_ATOL, err_msg=name)
        checked += 1
    assert checked >= 10
