"""curvlib.shapes: counts, closedness, orientation, exact curvature data, topology."""

import numpy as np
import pytest
from scipy.spatial import ConvexHull

import curvlib
from curvlib import MeshError, shapes

EPS = np.finfo(float).eps


def _signed_volume(V, F):
    """Divergence theorem: positive for a closed mesh whose faces point outward."""
    P = V[F]
    return np.einsum("ij,ij->i", P[:, 0], np.cross(P[:, 1], P[:, 2])).sum() / 6


def _assert_closed_and_consistently_oriented(F):
    # every undirected edge is used exactly once in each direction
    half = np.concatenate([F[:, [0, 1]], F[:, [1, 2]], F[:, [2, 0]]])
    uniq, count = np.unique(half, axis=0, return_counts=True)
    assert (count == 1).all(), "a directed edge is used twice: inconsistent orientation or non-manifold"
    reverse = {tuple(e) for e in uniq[:, ::-1].tolist()}
    assert reverse == {tuple(e) for e in uniq.tolist()}, "a directed edge has no opposite: the mesh is not closed"


def _order(h, err):
    return np.polyfit(np.log(h), np.log(err), 1)[0]


# --- icosphere ------------------------------------------------------------------------

@pytest.mark.parametrize("level", range(6))
def test_icosphere_counts_and_radius(level):
    s = shapes.icosphere(level, radius=2.0)
    assert len(s.V) == 10 * 4**level + 2 and len(s.F) == 20 * 4**level
    # normalised then scaled by a power of two: measured |r/R - 1| <= 2.2e-16
    np.testing.assert_allclose(np.linalg.norm(s.V, axis=1), 2.0, rtol=4 * EPS)
    valence = np.bincount(s.F.ravel())
    assert (valence == 5).sum() == 12 and ((valence == 5) | (valence == 6)).all()
    _assert_closed_and_consistently_oriented(s.F)


def test_icosphere_is_outward_with_the_right_volume():
    deficit, h = [], []
    for level in range(6):
        s = shapes.icosphere(level, radius=2.0)
        vol = _signed_volume(s.V, s.F)
        assert vol > 0
        # the icosphere is convex, so its signed volume must equal the hull's volume:
        # measured relative difference <= 4.2e-15
        np.testing.assert_allclose(vol, ConvexHull(s.V).volume, rtol=1e-13)
        # every face normal points away from the centre
        P = s.V[s.F]
        assert (np.einsum("ij,ij->i", np.cross(P[:, 1] - P[:, 0], P[:, 2] - P[:, 0]), P.mean(axis=1)) > 0).all()
        deficit.append(1 - vol / (4 / 3 * np.pi * 2.0**3))
        h.append(curvlib.edge_lengths(s.V, s.F).mean())
    # the inscribed polyhedron misses O(h^2) of the volume: measured 0.39, 0.13, 0.034,
    # 0.0086, 0.0022, 0.00054 (levels 0..5; order 2.0 over levels 2..5)
    assert 0 < deficit[-1] < 1e-3
    assert _order(h[2:], deficit[2:]) >= 1.9


def test_icosphere_exact_curvature():
    s = shapes.icosphere(2, radius=4.0)
    np.testing.assert_array_equal(s.K, 1 / 16)
    np.testing.assert_array_equal(s.H, 0.25)
    np.testing.assert_array_equal(s.kmin, s.kmax)
    np.testing.assert_allclose(s.N, s.V / 4.0, rtol=4 * EPS, atol=4 * EPS)  # outward unit normal
    assert np.isnan(s.dmin).all() and np.isnan(s.dmax).all()  # umbilic everywhere


# --- torus --------------------------------------------------------------------------

@pytest.fixture(scope="module")
def torus():
    return shapes.torus(R=2.0, r=0.5, n_major=40, n_minor=20)


def test_torus_is_closed_and_outward(torus):
    _assert_closed_and_consistently_oriented(torus.F)
    assert len(torus.V) == 40 * 20 and len(torus.F) == 2 * 40 * 20
    # face normals point away from the tube's centre circle
    P = torus.V[torus.F]
    c = P.mean(axis=1)
    axis_pt = 2.0 * np.c_[c[:, :2], np.zeros(len(c))] / np.linalg.norm(c[:, :2], axis=1, keepdims=True)
    n = np.cross(P[:, 1] - P[:, 0], P[:, 2] - P[:, 0])
    assert (np.einsum("ij,ij->i", n, c - axis_pt) > 0).all()


def test_torus_volume_converges_to_2_pi2_R_r2():
    deficit, h = [], []
    for n in (16, 32, 64, 128):
        t = shapes.torus(R=1.0, r=0.4, n_major=n)
        deficit.append(1 - _signed_volume(t.V, t.F) / (2 * np.pi**2 * 1.0 * 0.4**2))
        h.append(curvlib.edge_lengths(t.V, t.F).mean())
    # positive (outward) and inscribed: measured deficits 0.063, 0.016, 0.0041, 0.0010, order 2.0
    assert all(d > 0 for d in deficit) and deficit[-1] < 2e-3
    assert _order(h, deficit) >= 1.9


def test_torus_exact_curvature_from_positions(torus):
    R, r = 2.0, 0.5
    x, y, z = torus.V.T
    v = np.arctan2(z, np.hypot(x, y) - R)  # the tube angle, recovered independently
    # formula evaluated from recovered angles: measured max difference 9.4e-16
    np.testing.assert_allclose(torus.K, np.cos(v) / (r * (R + r * np.cos(v))), rtol=0, atol=1e-13)
    np.testing.assert_allclose(torus.kmax, 1 / r, rtol=4 * EPS)
    np.testing.assert_allclose(torus.kmin, np.cos(v) / (R + r * np.cos(v)), rtol=0, atol=1e-13)
    assert (torus.kmin <= torus.kmax).all()
    np.testing.assert_allclose(torus.K, torus.kmin * torus.kmax, rtol=1e-14, atol=1e-15)
    np.testing.assert_allclose(torus.H, (torus.kmin + torus.kmax) / 2, rtol=1e-14)


def test_torus_normals_and_directions(torus):
    R = 2.0
    x, y, _ = torus.V.T
    centre = R * np.c_[x, y, np.zeros_like(x)] / np.hypot(x, y)[:, None]
    # N is the unit vector from the tube's centre circle (measured 1e-15)
    np.testing.assert_allclose(torus.N, (torus.V - centre) / 0.5, rtol=0, atol=1e-14)
    dot = lambda a, b: np.einsum("ij,ij->i", a, b)  # noqa: E731
    for d in (torus.dmin, torus.dmax, torus.N):
        np.testing.assert_allclose(np.linalg.norm(d, axis=1), 1.0, rtol=4 * EPS)
    # orthonormal tangent frame: measured |dot| <= 1.1e-16
    np.testing.assert_allclose(dot(torus.dmin, torus.dmax), 0, atol=1e-15)
    np.testing.assert_allclose(dot(torus.dmin, torus.N), 0, atol=1e-15)
    np.testing.assert_allclose(dot(torus.dmax, torus.N), 0, atol=1e-15)
    # dmin runs along the parallels (horizontal, perpendicular to the radius)
    np.testing.assert_allclose(np.abs(dot(torus.dmin, np.c_[-y, x, np.zeros_like(x)] / np.hypot(x, y)[:, None])), 1.0, rtol=1e-14)


def test_torus_default_minor_resolution():
    t = shapes.torus(R=1.0, r=0.4, n_major=64)
    assert len(t.V) == 64 * 51  # round(2 * 64 * 0.4 / 1) = 51


# --- spherical cap ------------------------------------------------------------------

def test_spherical_cap_is_a_disk_near_the_pole():
    cap = shapes.spherical_cap(4, radius=2.0, angle=np.pi / 3)
    assert curvlib.euler_characteristic(cap.V, cap.F) == 1
    assert len(curvlib.boundary_loops(cap.F)) == 1
    np.testing.assert_allclose(np.linalg.norm(cap.V, axis=1), 2.0, rtol=4 * EPS)
    polar = np.arctan2(np.hypot(cap.V[:, 0], cap.V[:, 1]), cap.V[:, 2])
    h = curvlib.edge_lengths(cap.V, cap.F).max() / 2.0  # an edge, in radians
    assert polar.max() < np.pi / 3 + h  # kept faces have centroids inside the cut
    np.testing.assert_array_equal(cap.K, 0.25)
    assert (np.bincount(cap.F.ravel(), minlength=len(cap.V)) > 0).all()  # no unused vertices


# --- voxel surfaces -------------------------------------------------------------------

@pytest.mark.parametrize("genus", range(4))
def test_holed_plate_topology(genus):
    V, F = shapes.holed_plate(genus)
    _assert_closed_and_consistently_oriented(F)
    assert curvlib.euler_characteristic(V, F) == 2 - 2 * genus
    assert _signed_volume(V, F) > 0  # outward, also after smoothing


@pytest.mark.parametrize("subdivisions", [0, 1])
def test_voxel_surface_volume_is_the_voxel_count(subdivisions):
    # a 3 x 4 x 2 block with a tunnel through it (genus 1) and a corner voxel removed;
    # no two voxels touch only along an edge, so the surface is a 2-manifold
    mask = np.ones((3, 4, 2), bool)
    mask[1, 2, :] = False
    mask[0, 0, 0] = False
    V, F = shapes.voxel_surface(mask, subdivisions=subdivisions)
    _assert_closed_and_consistently_oriented(F)
    assert curvlib.euler_characteristic(V, F) == 0
    # integer lattice points (and their midpoints) on planar faces: the divergence theorem
    # gives the voxel count up to rounding (measured exact)
    np.testing.assert_allclose(_signed_volume(V, F), mask.sum(), rtol=1e-14)


def test_holed_plate_unsmoothed_volume():
    V, F = shapes.holed_plate(3, subdivisions=0, smoothing=0)
    assert _signed_volume(V, F) == 7 * 3 - 3  # a 7 x 3 block with 3 voxels removed


# --- errors -------------------------------------------------------------------------

ERRORS = {
    "level": (lambda: shapes.icosphere(10), r"level must be an integer from 0 to 9; got 10"),
    "level type": (lambda: shapes.icosphere(2.0), r"level must be an integer from 0 to 9; got 2\.0"),
    "radius": (lambda: shapes.icosphere(1, radius=-1.0), r"radius must be a positive number; got -1\.0"),
    "radius type": (lambda: shapes.icosphere(1, radius="big"), r"radius must be a positive number; got 'big'"),
    "ring torus": (lambda: shapes.torus(R=1.0, r=1.0), r"torus needs 0 < r < R \(a ring torus\); got R=1, r=1"),
    "n_major": (lambda: shapes.torus(n_major=2), r"n_major must be an integer >= 3; got 2"),
    "cap angle": (lambda: shapes.spherical_cap(2, angle=4.0), r"angle must be strictly between 0 and pi; got 4\.0"),
    "cap too small": (lambda: shapes.spherical_cap(0, angle=0.01), r"angle 0\.01 is too small for level 0: no face is kept"),
    "mask": (lambda: shapes.voxel_surface(np.ones((2, 2))), r"mask must be a 3D boolean array; got shape \(2, 2\) and dtype float64"),
    "empty mask": (lambda: shapes.voxel_surface(np.zeros((2, 2, 2), bool)), r"mask has no filled voxel"),
    "genus": (lambda: shapes.holed_plate(-1), r"genus must be an integer from 0 to 20; got -1"),
}


@pytest.mark.parametrize("make, match", ERRORS.values(), ids=ERRORS.keys())
def test_error_messages(make, match):
    with pytest.raises(MeshError, match=match):
        make()
