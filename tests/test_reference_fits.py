"""The blocked fitting kernel (curvlib._polyfit) and the neighbourhood patterns (curvlib._neighbourhoods)
against the per-vertex references of curvlib.testing.reference.fits, on the awkward meshes, for several
block sizes and both thread splits.

Tolerance of the fits: a least-squares solution is accurate to about cond * eps relative, cond the
condition number of the (Jacobi-scaled) normal matrix, whichever stable method solves it (the kernel: LDL^T
of the normal equations; the reference: an SVD of the design matrix). Each vertex's shape operator is checked
to ``1e-14 * cond * scale`` (scale = the largest entry of the reference operator plus 1 / mean edge
length): measured, the largest error is 4.5 eps cond scale (45 eps would be 1e-14), so the bound has a
margin of 10. For the typical well-posed fit (cond < 100) that is 1e-12 relative; near-singular fits,
which the kernel accepts up to cond = 1e10, are as accurate as their conditioning allows.
"""

import functools

import numpy as np
import pytest

import curvlib
from curvlib import _polyfit
from curvlib._neighbourhoods import fit_pattern, ring_pattern
from curvlib._tensor_frames import tangent_frames
from curvlib.testing.meshes import awkward
from curvlib.testing.reference import fits as ref

MESHES = awkward()
BIG = "many_faces"                       # the mesh that small blocks cut into many
NAMES = sorted(MESHES)

# (kernel, degree, interpolate): the quadric uses the global length h, the jet each vertex's RMS distance
FITS = [("quadric", 2, True), ("quadric", 2, False), ("jet", 2, True), ("jet", 3, True), ("jet", 3, False),
        ("jet", 4, True), ("jet", 4, False)]
FAST = {("quadric", 2, True), ("jet", 3, False)}   # both neighbourhoods, every mesh, in the default run


@functools.lru_cache(maxsize=None)
def _mesh(name):
    V, F = curvlib.check_mesh(*MESHES[name])
    N = curvlib.vertex_normals(V, F, "angle")
    L = float(np.linalg.norm(V[F] - np.roll(V[F], 1, axis=1), axis=2).mean())
    return V, F, N, L


def _radius(L, ball):
    return 2.5 * L if ball else None


@functools.lru_cache(maxsize=None)
def _reference(name, ball, degree, interpolate):
    V, F, N, L = _mesh(name)
    nb = ref.balls(V, F, _radius(L, ball)) if ball else ref.rings(F, len(V), 2)
    return ref.fit_all(V, nb, N, degree, interpolate)


def _kernel(name, ball, kind, degree, interpolate):
    V, F, N, L = _mesh(name)
    R, _ = fit_pattern(V, F, None if ball else 2, _radius(L, ball))
    counts = np.diff(R.indptr).astype(np.intp)
    need = _polyfit.layout(degree)["n"] + 1
    cand = np.flatnonzero((counts - 1 >= need) & (np.linalg.norm(N, axis=1) > 0.5))
    T1, T2 = tangent_frames(N)
    h = L if kind == "quadric" else None
    return _polyfit.fit_all(V, R.indptr[:-1].astype(np.intp), counts, R.indices.astype(np.intp), cand,
                            T1, T2, N, degree, interpolate, h)


def _assert_matches(name, ball, kind, degree, interpolate):
    S, valid = _kernel(name, ball, kind, degree, interpolate)
    Sr, vr, cond = _reference(name, ball, degree, interpolate)
    assert vr.any()
    np.testing.assert_array_equal(valid, vr)             # the same vertices fitted, the same accepted
    scale = np.abs(Sr[:, vr]).max(axis=0) + 1.0 / _mesh(name)[3]
    err = np.abs(S[:, vr] - Sr[:, vr]).max(axis=0)
    bound = 1e-14 * cond[vr] * scale
    assert (err <= bound).all(), f"worst {np.max(err / bound):.2f} of the bound"
    assert not S[:, ~valid].any()


def _fit_params():
    out = []
    for name in NAMES:
        for ball in (False, True):
            for fit in FITS:
                slow = name == BIG or fit not in FAST
                out.append(pytest.param(name, ball, *fit, marks=[pytest.mark.slow] if slow else [],
                                        id=f"{name}-{'ball' if ball else 'rings'}-{fit[0]}{fit[1]}-{'interp' if fit[2] else 'const'}"))
    return out


@pytest.mark.parametrize("name, ball, kind, degree, interpolate", _fit_params())
def test_fit_kernel_equals_the_reference(name, ball, kind, degree, interpolate):
    _assert_matches(name, ball, kind, degree, interpolate)


@pytest.mark.parametrize("name", [n if n != BIG else pytest.param(n, marks=pytest.mark.slow) for n in NAMES])
def test_patterns_are_the_reference_neighbourhoods(name):
    """k-rings (1 to 3) and balls as sparse patterns hold exactly the reference's sets of vertices."""
    V, F, N, L = _mesh(name)
    n = len(V)
    for k in (1, 2, 3):
        R = ring_pattern(F, n, k)
        want = ref.rings(F, n, k)
        assert all(set(R[i].indices.tolist()) == want[i] for i in range(n))
    B, _ = fit_pattern(V, F, None, 2.5 * L)
    want = ref.balls(V, F, 2.5 * L)
    assert all(set(B[i].indices.tolist()) == want[i] for i in range(n))


BLOCKS = [pytest.param(1 << 15, 16, 1 << 13, id="default"), pytest.param(200, 3, 7, id="small"),
          pytest.param(1, 1, 1, id="one", marks=pytest.mark.slow)]


@pytest.mark.parametrize("pairs, min_block, fit_block", BLOCKS)
@pytest.mark.parametrize("threaded", [False, True])
@pytest.mark.parametrize("kind, degree, interpolate", sorted(FAST))
@pytest.mark.parametrize("name", ["saddle", pytest.param(BIG, marks=pytest.mark.slow)])
def test_blocks_and_threads(monkeypatch, name, pairs, min_block, fit_block, threaded, kind, degree, interpolate):
    """Every block size (mixed neighbourhood sizes padded in one block, one vertex per block) and
    both thread splits give the reference's values (the small blocks cut even the 81-vertex saddle
    into a dozen blocks of moments and solves)."""
    monkeypatch.setattr(_polyfit, "_BLOCK_PAIRS", pairs)
    monkeypatch.setattr(_polyfit, "_MIN_BLOCK", min_block)
    monkeypatch.setattr(_polyfit, "_FIT_BLOCK", fit_block)
    monkeypatch.setattr(_polyfit, "_THREADED", 16 if threaded else 1 << 40)
    monkeypatch.setattr(_polyfit, "_THREADED_H", 16 if threaded else 1 << 40)
    _assert_matches(name, False, kind, degree, interpolate)


@pytest.mark.parametrize("name", ["obtuse", "open_patch", "unreferenced_vertex"])
@pytest.mark.parametrize("ball", [False, True])
@pytest.mark.parametrize("interpolate", [True, False])
def test_quadric_curvature_equals_the_reference(name, ball, interpolate):
    """The public function (neighbourhoods grown where too small, NaN where none fits, principal values)
    against the reference, with the same normals; Weyl: the eigenvalues move no more than the operator."""
    V, F, N, L = _mesh(name)
    c = curvlib.quadric_curvature(V, F, normals=N, radius=_radius(L, ball), interpolate=interpolate)
    kmin, kmax, cond = ref.quadric_curvature(V, F, N, radius=_radius(L, ball), interpolate=interpolate)
    np.testing.assert_array_equal(np.isnan(c.kmin), np.isnan(kmin))
    ok = ~np.isnan(kmin)
    assert ok.sum() > len(V) // 2
    bound = 1e-14 * cond[ok] * (np.maximum(np.abs(kmin[ok]), np.abs(kmax[ok])) + 1.0 / L)
    assert (np.abs(c.kmin[ok] - kmin[ok]) <= bound).all() and (np.abs(c.kmax[ok] - kmax[ok]) <= bound).all()


def test_shape_operator_of_a_known_graph():
    """The reference's shape operator: z = x^2 / 2 + y^2 (no tilt) has kmin, kmax = -2, -1 (+dn)."""
    S = ref.shape_operator(0.5, 0.0, 1.0, 0.0, 0.0)
    np.testing.assert_allclose(S, [-1.0, 0.0, -2.0], atol=1e-15)
    np.testing.assert_allclose(_polyfit.shape_operator(np.array([[0.5], [0.0], [1.0], [0.0], [0.0]]), 1.0),
                               [[-1.0], [0.0], [-2.0]], atol=1e-15)
