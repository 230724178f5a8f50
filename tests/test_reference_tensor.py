"""The tensor kernels (curvlib._rusink_core and the public estimators on it) against the plain
references of curvlib.testing.reference.tensor, on the awkward meshes, for several block sizes.

Tolerance: 1e-12 relative to the largest value on the mesh. Measured: at most 7e-15 (the face
forms; the vertex tensors 3e-15, Taubin 3e-15, the corrected measures 1e-15), the rounding of
a closed-form 3x3 solve against an SVD pseudo-inverse and of blocked against whole-array sums;
1e-12 leaves room for other BLAS/LAPACK builds without hiding a wrong term (those are O(1)).
The kernels have no threaded path (one thread, numpy only), so the block size is the one split.
"""

import functools

import numpy as np
import pytest

import curvlib
from curvlib import _normals, _rusink_core
from curvlib._areas import corner_area_array
from curvlib._tensor_frames import tangent_frames
from curvlib.testing.meshes import awkward
from curvlib.testing.reference import tensor as ref

RTOL = 1e-12
MESHES = awkward()
BLOCKS = [7, 64, _rusink_core.BLOCK]


@pytest.fixture(params=BLOCKS, ids=lambda b: f"block{b}")
def block(request, monkeypatch):
    monkeypatch.setattr(_rusink_core, "BLOCK", request.param)
    monkeypatch.setattr(_normals, "BLOCK", request.param)
    return request.param


def meshes(block):
    """The awkward meshes to run at this block size: all but the 3648-face one at BLOCK = 7 (521
    blocks, a few seconds a test: that case is in the slow test below)."""
    return [name for name in MESHES if not (block < 64 and name == "many_faces")]


def _scale(*xs):
    return max(np.abs(x[np.isfinite(x)]).max(initial=0.0) for x in xs)


def assert_close(got, want, scale=None):
    got, want = np.asarray(got), np.asarray(want)
    assert np.array_equal(np.isnan(got), np.isnan(want))
    ok = ~np.isnan(want)
    scale = _scale(want) if scale is None else scale
    np.testing.assert_allclose(got[ok], want[ok], rtol=0, atol=RTOL * scale)


def assert_same_curvature(got, want, measures=False):
    """kmin, kmax (and H, K) to RTOL of the largest |k|; directions up to sign where kmin, kmax are apart."""
    s = _scale(want.kmin, want.kmax)
    for name in ("kmin", "kmax", "H"):
        assert_close(getattr(got, name), getattr(want, name), s)
    assert_close(got.K, want.K, _scale(want.K) if measures else s * s)
    apart = (want.kmax - want.kmin) > 1e-6 * s
    for name in ("dmin", "dmax"):
        align = np.abs(np.einsum("ij,ij->i", getattr(got, name)[apart], getattr(want, name)[apart]))
        assert (1.0 - align < 1e-12).all()


@functools.lru_cache(maxsize=None)
def _ref(kind, name, *args):
    V, F = MESHES[name]
    N = curvlib.vertex_normals(V, F, "max")
    if kind == "forms":
        return ref.face_second_fundamental_forms(V, F, N, typeset=args[0])
    if kind == "tensors":
        return ref.rusinkiewicz_tensors(V, F, N, args[0])
    if kind == "rusinkiewicz":
        return ref.rusinkiewicz_curvature(V, F, area=args[0])
    if kind == "taubin":
        return ref.taubin_curvature(V, F)
    return ref.corrected_curvature(V, F, rings=args[0], hk=args[1])


@pytest.mark.parametrize("typeset", [False, True])
def test_face_forms(block, typeset):
    for name in meshes(block):
        check_face_forms(name, typeset)


def check_face_forms(name, typeset):
    V, F = MESHES[name]
    II, T, B = _ref("forms", name, typeset)
    got = curvlib.face_second_fundamental_forms(V, F, _typeset=typeset)
    assert_close(got.II, II)
    ok = ~np.isnan(II[:, 0, 0])
    assert_close(got.T[ok], T[ok], 1.0)
    assert_close(got.B[ok], B[ok], 1.0)


@pytest.mark.parametrize("area", ["mixed", "barycentric", "circumcentric", "voronoi"])
def test_rusinkiewicz(block, area):
    for name in meshes(block):
        check_rusinkiewicz(name, area)


def check_rusinkiewicz(name, area):
    V, F = MESHES[name]
    N = curvlib.vertex_normals(V, F, "max")
    VT, FT, NT = (np.ascontiguousarray(x.T) for x in (V, F, N))
    T1, T2 = (np.ascontiguousarray(x.T) for x in tangent_frames(N))
    if area in ("circumcentric", "voronoi"):
        got = _rusink_core.rusinkiewicz_tensors(VT, FT, NT, T1, T2, "voronoi", corner_area_array(V, F, area))
    else:
        got = _rusink_core.rusinkiewicz_tensors(VT, FT, NT, T1, T2, area)
    want = _ref("tensors", name, area)
    s = _scale(*want[:3])
    for x, y in zip(got[:3], want[:3]):
        assert_close(x, y, s)
    assert_close(got[3], want[3])
    assert_same_curvature(curvlib.rusinkiewicz_curvature(V, F, area=area), _ref("rusinkiewicz", name, area))


def test_taubin(block):
    for name in meshes(block):
        V, F = MESHES[name]
        assert_same_curvature(curvlib.taubin_curvature(V, F), _ref("taubin", name))


@pytest.mark.parametrize("rings", [1, 2])
@pytest.mark.parametrize("hk", ["tensor", "measures"])
def test_corrected(block, rings, hk):
    for name in meshes(block):
        V, F = MESHES[name]
        got = curvlib.corrected_curvature(V, F, rings=rings, hk=hk)
        assert_same_curvature(got, _ref("corrected", name, rings, hk), measures=hk == "measures")


def test_corrected_measures_per_face():
    # the kernel's (9, m) measures against the reference's, face by face (before any sum)
    for V, F in MESHES.values():
        U = curvlib.vertex_normals(V, F, "max")
        X = _rusink_core.corrected_measures(*(np.ascontiguousarray(x.T) for x in (V, F, U)))
        mu0, mu1, mu2, muXY = ref.corrected_measures(V, F, U)
        sym = (muXY + muXY.transpose(0, 2, 1)) / 2
        for row, want in zip(X, [mu0, mu1, mu2] + [sym[:, i, j] for i, j in ((0, 0), (0, 1), (0, 2), (1, 1), (1, 2), (2, 2))]):
            assert_close(row, want, _scale(mu0, mu1, mu2, muXY))


def test_typeset_equations_on_a_sphere():
    # errata 5: the misprinted face forms, averaged at the vertices like the right ones, give a
    # sphere of radius 2 about (0.175, 0.325) instead of (0.5, 0.5) (measured 0.1748, 0.3252)
    s = curvlib.shapes.icosphere(4, radius=2.0)
    forms = curvlib.face_second_fundamental_forms(s.V, s.F, _typeset=True)
    typo = ref.rusinkiewicz_curvature(s.V, s.F, forms=forms)
    assert abs(typo.kmin.mean() - 0.175) < 0.005 and abs(typo.kmax.mean() - 0.325) < 0.005
    right = ref.rusinkiewicz_curvature(s.V, s.F, forms=curvlib.face_second_fundamental_forms(s.V, s.F))
    np.testing.assert_allclose([right.kmin, right.kmax], 0.5, rtol=1e-12)


@pytest.mark.slow
@pytest.mark.parametrize("size", [1, 7])
def test_small_blocks_on_many_faces(monkeypatch, size):
    # BLOCK = 1 (every face its own block) on four small meshes, BLOCK = 7 on the 3648-face torus:
    # Python loops over hundreds or thousands of blocks (slow)
    monkeypatch.setattr(_rusink_core, "BLOCK", size)
    monkeypatch.setattr(_normals, "BLOCK", size)
    names = ["open_patch", "degenerate_face", "unreferenced_vertex", "nonconvex_fans"] if size == 1 else ["many_faces"]
    for name in names:
        V, F = MESHES[name]
        check_face_forms(name, False)
        check_rusinkiewicz(name, "mixed")
        assert_same_curvature(curvlib.taubin_curvature(V, F), _ref("taubin", name))
        assert_same_curvature(curvlib.corrected_curvature(V, F, rings=2), _ref("corrected", name, 2, "tensor"))
