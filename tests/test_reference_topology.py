"""The topology kernels against the plain loops of curvlib.testing.reference.topology.

Kernels: the vertex normals (curvlib._normals, every weighting), the half-edge
twins, edge counts and orientation test (curvlib._halfedge), the dihedral
angles and dihedral mean curvature (curvlib._halfedge.dihedral_block through
curvlib.dihedral_angles and curvlib._dihedral_h), and the normal-cycle
tensor (curvlib._ncycle_core), on the awkward meshes of curvlib.testing.meshes
plus a misoriented and a non-manifold one, for several block sizes (the
kernels have no threads). Block size 1 (a block per face) is slow.
"""

import functools

import numpy as np
import pytest

import curvlib
from curvlib import _dihedral_h, _halfedge, _ncycle_core, _normals
from curvlib.testing.meshes import awkward
from curvlib.testing.reference import topology as ref

BLOCKS = [pytest.param(1, marks=pytest.mark.slow), 7, 64, 1 << 14]

# Measured (every mesh, block sizes 1, 7, 64, 16384): the kernels agree with the loops to 6e-16
# relative to the largest value (unit normals, angles, dihedral H, normal-cycle face tensors,
# kmin/kmax/H); rounding only (one cross product per face instead of one per corner, sums
# reassociated). 1e-12 is the series' "equal to rounding", with room for other libm/BLAS roundings,
# and far below any wrong term (a missing half-edge or weight moves values by >= 1e-4).
TOL = 1e-12
# Principal directions are eigenvectors: their error grows as rounding / (kmax - kmin). Compared
# where the gap is at least 1e-3 of the curvature scale; measured 1e-14 there.
DIR_TOL = 1e-11


def _meshes():
    out = dict(awkward())
    V, F = out["closed"]
    G = F.copy()
    G[3] = G[3, [0, 2, 1]]                             # one flipped face: three misoriented edges
    out["misoriented"] = (V, G)
    V, F = out["open_patch"]
    topo = curvlib.edges(F)
    a, b = topo.E[np.flatnonzero(topo.count == 2)[0]]
    V2 = np.vstack([V, V[a] + [0.0, 0.0, 0.3]])
    out["non_manifold"] = (V2, np.vstack([F, [[a, b, len(V)]]]))  # a third face on an interior edge
    return out


MESHES = _meshes()
NAMES = sorted(MESHES)


@functools.cache
def _ref(what, name, *args):
    """The reference `what` on mesh `name`, computed once per test session (the loops are slow)."""
    V, F = MESHES[name]
    if what in ("halfedge_twins", "unique_edges"):   # connectivity only
        return getattr(ref, what)(F)
    return getattr(ref, what)(V, F, *args)


def _block(monkeypatch, block):
    for mod in (_normals, _ncycle_core, _dihedral_h, _halfedge):
        monkeypatch.setattr(mod, "BLOCK", block)


def _close(got, want, rel=TOL):
    """|got - want| <= rel * max |want| (scale-free), NaN at the same places."""
    got, want = np.asarray(got), np.asarray(want)
    assert got.shape == want.shape
    np.testing.assert_array_equal(np.isnan(got), np.isnan(want))
    ok = ~np.isnan(want)
    scale = max(float(np.abs(want[ok]).max(initial=0.0)), np.finfo(float).tiny)
    err = float(np.abs(got[ok] - want[ok]).max(initial=0.0))
    assert err <= rel * scale, (err, scale)


@pytest.mark.parametrize("block", BLOCKS)
@pytest.mark.parametrize("weighting", curvlib.VERTEX_NORMAL_WEIGHTINGS)
def test_vertex_normals(monkeypatch, block, weighting):
    _block(monkeypatch, block)
    for name in NAMES:
        V, F = MESHES[name]
        got, want = curvlib.vertex_normals(V, F, weighting), _ref("vertex_normals", name, weighting)
        _close(got, want)
        # zero exactly where the reference has no normal
        np.testing.assert_array_equal((got == 0).all(axis=1), (want == 0).all(axis=1), err_msg=name)


def test_vertex_normals_cancel_to_zero():
    """A face and its reversed copy cancel: the kernel and the loop both give the zero vector there."""
    V, F = MESHES["open_patch"]
    lone = np.flatnonzero(np.bincount(F.ravel(), minlength=len(V)) == 1)[0]   # a grid corner: one face
    f = np.flatnonzero((F == lone).any(axis=1))[0]
    G = np.vstack([F, F[f, [0, 2, 1]]])
    for weighting in curvlib.VERTEX_NORMAL_WEIGHTINGS:
        got, want = curvlib.vertex_normals(V, G, weighting), ref.vertex_normals(V, G, weighting)
        assert (got[lone] == 0).all() and (want[lone] == 0).all()
        np.testing.assert_array_equal((got == 0).all(axis=1), (want == 0).all(axis=1))
        _close(got, want)


@pytest.mark.parametrize("name", NAMES)
def test_twins_counts_and_orientation(name):
    V, F = MESHES[name]
    twin, lo, hi = _halfedge.twins(np.ascontiguousarray(F.T), len(V))
    np.testing.assert_array_equal(twin, _ref("halfedge_twins", name))
    E, count, forward = _ref("unique_edges", name)
    np.testing.assert_array_equal(np.c_[lo, hi], E)
    counts = _halfedge.edge_counts(F)
    for got, want in zip(counts, (E, count, forward)):
        np.testing.assert_array_equal(got, want)
    bad = _halfedge.misoriented(counts)
    assert bad.any() == (name == "misoriented")
    np.testing.assert_array_equal(bad, (count == 2) & (forward != 1))
    assert curvlib.orientation_consistent(F) == (name != "misoriented")
    # the manifold edges' face pairs: same direction exactly on the misoriented ones
    edge, f1, _, f2, _, same = _halfedge.edge_face_pairs(F, curvlib.edges(F))
    np.testing.assert_array_equal(edge, np.flatnonzero(count == 2))
    assert (f1 < f2).all()
    np.testing.assert_array_equal(same, bad[edge])


def test_check_oriented_raises_on_the_misoriented_mesh():
    V, F = MESHES["misoriented"]
    with pytest.raises(curvlib.MeshError, match="not consistently oriented"):
        _halfedge.check_oriented(F, _halfedge.edge_counts(F))
    _halfedge.check_oriented(MESHES["closed"][1], _halfedge.edge_counts(MESHES["closed"][1]))


@pytest.mark.parametrize("block", BLOCKS)
def test_dihedral_angles_and_dihedral_h(monkeypatch, block):
    _block(monkeypatch, block)
    for name in NAMES:
        V, F = MESHES[name]
        _close(curvlib.dihedral_angles(V, F), _ref("dihedral_angles", name))
        # the half-edge angles of the blocked kernel, through the integrated dihedral H
        VT, FT = np.ascontiguousarray(V.T), np.ascontiguousarray(F.T)
        _close(_dihedral_h.dihedral_hint(VT, FT, len(V)), _ref("dihedral_mean_curvature", name))
        nf, _ = _normals.unit_face_normals(VT, FT)
        fok = (nf != 0).any(axis=0)
        twin = _halfedge.twins(FT, len(V))[0]
        _, _, angles = _halfedge.dihedral_block(VT, FT, nf, fok, twin, slice(0, len(F)))
        _close(np.array(angles), _ref("halfedge_angles", name))


@pytest.mark.parametrize("block", BLOCKS)
def test_normal_cycle_face_tensors(monkeypatch, block):
    _block(monkeypatch, block)
    for name in NAMES:
        V, F = MESHES[name]
        n = len(V)
        VT, FT = np.ascontiguousarray(V.T), np.ascontiguousarray(F.T)
        twin = _halfedge.twins(FT, n)[0]
        NT, nfT, cn = _normals.vertex_normals_cm(VT, FT, n, "area", faces=True)
        got = _ncycle_core.face_tensors(VT, FT, nfT, cn, twin)
        want = _ref("normal_cycle_face_tensors", name)
        _close(got[:, :6], want[:, :6])
        _close(got[:, 6], want[:, 6])


@pytest.mark.parametrize("rings", [1, 2])
def test_normal_cycle_curvature(rings):
    for name in NAMES:
        V, F = MESHES[name]
        got, want = curvlib.normal_cycle_curvature(V, F, rings=rings), _ref("normal_cycle_curvature", name, rings)
        scale = np.nanmax(np.abs(want.kmax - want.kmin), initial=0.0) + np.nanmax(np.abs(want.H), initial=0.0)
        for k in ("kmin", "kmax", "H", "K"):
            g, w = getattr(got, k), getattr(want, k)
            np.testing.assert_array_equal(np.isnan(g), np.isnan(w))
            ok = ~np.isnan(w)
            s = scale ** 2 if k == "K" else scale
            assert np.abs(g[ok] - w[ok]).max(initial=0.0) <= TOL * max(s, 1e-300), (name, k)
        # directions (up to sign) where the principal curvatures are well apart
        apart = np.abs(want.kmax - want.kmin) > 1e-3 * scale
        for k in ("dmin", "dmax"):
            g, w = getattr(got, k)[apart], getattr(want, k)[apart]
            err = np.minimum(np.abs(g - w).max(axis=1), np.abs(g + w).max(axis=1))   # up to sign
            assert (err <= DIR_TOL).all(), (name, k)
