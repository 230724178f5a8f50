"""Tests of curvlib.normal_cycle_curvature (Cohen-Steiner & Morvan 2003)."""

import numpy as np
import pytest

import curvlib

from ._curvature_meshes import assert_same_curvature, awkward_meshes, check_cylinder, check_frames, measured_order


def test_sphere():
    s = curvlib.shapes.icosphere(4, radius=2.0)
    c = curvlib.normal_cycle_curvature(s.V, s.F)
    np.testing.assert_allclose([c.kmin, c.kmax], 0.5, rtol=0.03)
    check_frames(c, curvlib.vertex_normals(s.V, s.F))


def test_cylinder_directions_are_swapped_right():
    # the bending edges run along the axis, yet dmin must be the axis
    check_cylinder(curvlib.normal_cycle_curvature, atol=0.01, dir_tol=1e-10)


def test_trace_is_the_dihedral_mean_curvature():
    # tr(T) = sum beta l / |B| over the one-ring star = 2 H_dihedral * (A_mixed / (A_star / 3))
    s = curvlib.shapes.icosphere(3, radius=2.0)
    c = curvlib.normal_cycle_curvature(s.V, s.F, rings=1)
    Hd = curvlib.mean_curvature(s.V, s.F, method="dihedral", integrated=True)
    star = np.bincount(s.F.ravel(), weights=np.repeat(curvlib.face_areas(s.V, s.F), 3))
    # edges at the vertex count fully (4 Hd = sum l beta), rim edges by half: compare the totals
    assert abs((c.H * star).sum() / 3 - Hd.sum() * 2 / 2) / Hd.sum() < 0.05


@pytest.mark.parametrize("name", ["torus", "paraboloid"])
def test_convergence(name):
    # measured 1.76 (torus), 1.75 (paraboloid) on regular grids
    p, errors = measured_order(curvlib.normal_cycle_curvature, name)
    assert p > 1.5, (p, errors)


def test_rings():
    s = curvlib.shapes.icosphere(3)
    c1 = curvlib.normal_cycle_curvature(s.V, s.F, rings=1)
    c3 = curvlib.normal_cycle_curvature(s.V, s.F, rings=3)
    assert np.abs(c1.H - 1).max() < 0.1 and np.abs(c3.H - 1).max() < 0.1


# --- the half-edge, blocked implementation (curvlib._ncycle_core) against the edge formulas ---

def _reference_normal_cycle(V, F, rings, star=None):
    """The tensor summed over unique edges with dihedral_angles and the sparse face star (or the
    given (n, m) `star`)."""
    from curvlib._neighbourhoods import face_star
    from curvlib._tensor_frames import principal_from_tensor, result, tangent_frames

    n = len(V)
    topo = curvlib.edges(F)
    d = V[topo.E[:, 1]] - V[topo.E[:, 0]]
    l = np.linalg.norm(d, axis=1)
    s = curvlib.dihedral_angles(V, F) / np.where(l > 0, l, 1.0) / np.maximum(topo.count, 1)
    Te = s[:, None, None] * d[:, :, None] * d[:, None, :]
    Tf = Te[topo.face_edge].sum(axis=1)
    star = face_star(F, n, rings) if star is None else star
    Av = star @ curvlib.face_areas(V, F)
    M = (star @ Tf.reshape(-1, 9)).reshape(n, 3, 3)
    N = curvlib.vertex_normals(V, F, weighting="area")
    valid = (Av > 0) & (np.linalg.norm(N, axis=1) > 0.5)
    M /= np.where(valid, Av, 1.0)[:, None, None]
    T1, T2 = tangent_frames(N)
    a = np.einsum("ni,nij,nj->n", T1, M, T1)
    b = np.einsum("ni,nij,nj->n", T1, M, T2)
    c = np.einsum("ni,nij,nj->n", T2, M, T2)
    return result(*principal_from_tensor(c, -b, a, T1, T2), valid)


@pytest.mark.parametrize("rings", [1, 2, 3])
def test_half_edges_equal_the_edge_formulas(rings):
    for _name, V, F in awkward_meshes():
        c = curvlib.normal_cycle_curvature(V, F, rings=rings)
        assert_same_curvature(c, _reference_normal_cycle(V, F, rings))


def test_rings_at_a_vertex_of_valence_255():
    """Ring neighbourhoods are sparse products that count paths: at a vertex of valence 255 a count
    reaches 256, which an 8-bit product wraps to 0 and drops. The centre of a 255-triangle fan must
    keep itself and every rim vertex in its rings, in ring_pattern and in the normal cycle's ring sums."""
    from curvlib._neighbourhoods import face_star, ring_pattern, star_sums

    k = 255
    t = np.linspace(0, 2 * np.pi, k, endpoint=False)
    V = np.r_[[[0.0, 0.0, 0.3]], np.c_[np.cos(t), np.sin(t), np.zeros(k)]]
    F = np.array([[0, 1 + i, 1 + (i + 1) % k] for i in range(k)])
    for rings in (2, 3):
        R = ring_pattern(F, len(V), rings)
        assert R[0].nnz == k + 1 and R[0, 0] == 1
    Fc = curvlib.check_mesh(V, F)[1]
    E = curvlib.edges(Fc).E
    for rings in (2, 3):
        got = star_sums(Fc, len(V), rings, np.ones((len(F), 1)), edges=(E[:, 0], E[:, 1]))[0]
        want = np.asarray(face_star(Fc, len(V), rings).sum(axis=1)).ravel()
        assert got[0] == len(F) and np.array_equal(got, want)


# --- a metric radius instead of rings (radius=) ---------------------------------------------------

def _mean_edge(V, F):
    return float(np.linalg.norm(V[F] - V[np.roll(F, 1, axis=1)], axis=2).mean())


def test_radius_ball_is_the_brute_force_ball():
    """B for radius r: the faces with a vertex within r of the vertex, and its own faces (brute force,
    dense distances), on meshes with boundaries, noise, misoriented and degenerate faces, a fin and an
    unreferenced vertex (which is nobody's neighbour and gets NaN)."""
    for _name, V, F in awkward_meshes():
        V, F = curvlib.check_mesh(V, F)
        n = len(V)
        r = 2.5 * _mean_edge(V, F)
        referenced = np.bincount(F.ravel(), minlength=n) > 0
        near = (np.linalg.norm(V[:, None] - V[None], axis=2) <= r) & referenced[None] & referenced[:, None]
        near |= np.eye(n, dtype=bool)
        star = near[:, F].any(axis=2).astype(float)          # (n, m): a vertex of face f is near i
        c = curvlib.normal_cycle_curvature(V, F, radius=r)
        assert_same_curvature(c, _reference_normal_cycle(V, F, None, star=star))
        assert all(np.isnan(x[~referenced]).all() for x in c)


def test_radius_smooths_noise_better_than_two_rings():
    # an icosphere (level 4, R = 1) with normal noise of 0.1 mean edge lengths: the 2-ring's RMS H error
    # is 0.21-0.22, a ball of 4 mean edges' 0.073-0.076 (three seeds); demand half the 2-ring's
    rng = np.random.default_rng(5)
    s = curvlib.shapes.icosphere(4, radius=1.0)
    h = _mean_edge(s.V, s.F)
    V = s.V + (0.1 * h * rng.standard_normal(len(s.V)))[:, None] * s.N
    ring = np.sqrt(np.mean((curvlib.normal_cycle_curvature(V, s.F).H - 1) ** 2))
    ball = np.sqrt(np.mean((curvlib.normal_cycle_curvature(V, s.F, radius=4 * h).H - 1) ** 2))
    assert ball < 0.5 * ring, (ball, ring)


def test_radius_below_every_edge_is_the_one_ring_and_options_are_checked():
    s = curvlib.shapes.torus(1.0, 0.4, 32)
    a = curvlib.normal_cycle_curvature(s.V, s.F, radius=0.01 * _mean_edge(s.V, s.F))
    assert_same_curvature(a, curvlib.normal_cycle_curvature(s.V, s.F, rings=1))
    b = curvlib.curvature(s.V, s.F, "normal_cycle", radius=0.2)
    for x, y in zip(b, curvlib.normal_cycle_curvature(s.V, s.F, radius=0.2)):
        assert np.array_equal(x, y, equal_nan=True)
    with pytest.raises(curvlib.MeshError, match="give rings or radius, not both"):
        curvlib.normal_cycle_curvature(s.V, s.F, rings=2, radius=0.2)
    for bad in (0, -1.0, np.nan, True):
        with pytest.raises(curvlib.MeshError, match="radius must be a positive finite number"):
            curvlib.normal_cycle_curvature(s.V, s.F, radius=bad)
    for x, y in zip(curvlib.normal_cycle_curvature(s.V, s.F), curvlib.normal_cycle_curvature(s.V, s.F, rings=2)):
        assert np.array_equal(x, y, equal_nan=True)      # the default is still exactly 2 rings
