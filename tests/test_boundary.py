"""edges, boundary_edge_count / boundary_vertices, boundary_loops, boundary_geodesic_curvature."""

import numpy as np
import pytest

import curvlib
from curvlib import MeshError, shapes

EPS = np.finfo(float).eps
BOWTIE_V = np.array([[0.0, 0, 0], [1, 0, 0], [1, 1, 0], [-1, 0, 0], [-1, -1, 0]])
BOWTIE_F = np.array([[0, 1, 2], [0, 3, 4]])  # two triangles sharing only vertex 0


def _directed_edges(F):
    return {(int(a), int(b)) for f in F for a, b in zip(f, np.roll(f, -1))}


def _walk_loops(F):
    """Reference: follow each face's boundary edges tail to head, one step at a time."""
    count = {}
    for a, b in _directed_edges(F):
        count[frozenset((a, b))] = count.get(frozenset((a, b)), 0) + 1
    nxt = {a: b for a, b in _directed_edges(F) if count[frozenset((a, b))] == 1}
    loops, seen = [], set()
    for start in sorted(nxt):
        if start in seen:
            continue
        loop, v = [], start
        while v not in seen:
            seen.add(v)
            loop.append(v)
            v = nxt[v]
        loops.append(loop)
    return loops


def _signed_area_xy(P):
    x, y = P[:, 0], P[:, 1]
    return 0.5 * np.sum(x * np.roll(y, -1) - np.roll(x, -1) * y)


# --- edges --------------------------------------------------------------------------

def test_edges_of_two_triangles():
    topo = curvlib.edges([[0, 1, 2], [0, 2, 3]])
    assert topo.E.tolist() == [[0, 1], [0, 2], [0, 3], [1, 2], [2, 3]]
    assert topo.count.tolist() == [1, 2, 1, 1, 1]
    assert topo.face_edge.tolist() == [[3, 1, 0], [4, 2, 1]]  # edge opposite each corner


def test_edges_of_a_closed_mesh():
    t = shapes.torus(n_major=12)
    topo = curvlib.edges(t.F)
    assert (topo.count == 2).all() and 2 * len(topo.E) == 3 * len(t.F)
    assert (topo.E[:, 0] < topo.E[:, 1]).all()
    for i in range(3):  # face_edge[f, i] joins corners i+1 and i+2
        ends = np.sort(np.c_[t.F[:, (i + 1) % 3], t.F[:, (i + 2) % 3]], axis=1)
        np.testing.assert_array_equal(topo.E[topo.face_edge[:, i]], ends)


def test_edges_shape_error():
    with pytest.raises(MeshError, match=r"F must be an \(m, 3\) integer array; got shape \(1, 4\) and dtype int64"):
        curvlib.edges(np.array([[0, 1, 2, 3]], dtype=np.int64))


# --- boundary vertices ----------------------------------------------------------------

def test_boundary_edge_count(flat_fan, tetrahedron):
    _, F = flat_fan
    assert curvlib.boundary_edge_count(F, 7).tolist() == [0, 2, 2, 2, 2, 2, 2]
    assert curvlib.boundary_vertices(F, 7).tolist() == [False] + [True] * 6
    assert curvlib.boundary_edge_count(tetrahedron[1], 4).tolist() == [0, 0, 0, 0]
    assert curvlib.boundary_edge_count(BOWTIE_F, 5).tolist() == [4, 2, 2, 2, 2]  # the pinch has 4
    assert curvlib.boundary_edge_count(BOWTIE_F, 7).tolist()[5:] == [0, 0]  # n pads unreferenced vertices


# --- boundary loops -------------------------------------------------------------------

def test_disk_has_one_counter_clockwise_loop(flat_fan):
    V, F = flat_fan
    loops = curvlib.boundary_loops(F)
    assert [loop.tolist() for loop in loops] == [[1, 2, 3, 4, 5, 6]]
    assert _signed_area_xy(V[loops[0]]) > 0  # normals +z: the surface lies to the left


def test_annulus_has_two_loops_oriented_by_the_faces(annulus):
    V, F = annulus
    loops = curvlib.boundary_loops(F)
    assert len(loops) == 2
    inner, outer = loops  # sorted by smallest index: the inner circle is vertices 0..23
    assert sorted(inner.tolist()) == list(range(24)) and sorted(outer.tolist()) == list(range(48, 72))
    assert inner[0] == 0 and outer[0] == 48
    # surface to the left: the outer circle runs counter-clockwise, the inner one clockwise
    assert _signed_area_xy(V[outer]) > 0 > _signed_area_xy(V[inner])
    # each consecutive pair is a directed edge of a face
    directed = _directed_edges(F)
    for loop in loops:
        assert all((int(a), int(b)) in directed for a, b in zip(loop, np.roll(loop, -1)))


def test_flipping_the_faces_reverses_the_loops(annulus):
    _, F = annulus
    for loop, flipped in zip(curvlib.boundary_loops(F), curvlib.boundary_loops(F[:, ::-1])):
        assert flipped[0] == loop[0]
        np.testing.assert_array_equal(flipped[1:], loop[1:][::-1])


def test_closed_mesh_has_no_loops(tetrahedron):
    assert curvlib.boundary_loops(tetrahedron[1]) == []
    assert curvlib.boundary_loops(shapes.holed_plate(1, subdivisions=0, smoothing=0)[1]) == []


@pytest.mark.parametrize("mesh", ["cap", "big annulus"])
def test_loops_match_a_step_by_step_walk(mesh):
    if mesh == "cap":
        F = shapes.spherical_cap(4).F
    else:  # 500 vertices per loop: exercises the pointer doubling over many rounds
        F = shapes.grid_faces(4, 500, periodic_u=False, periodic_v=True)
    got = [loop.tolist() for loop in curvlib.boundary_loops(F)]
    assert got == _walk_loops(F)


def test_pinched_boundary_error():
    with pytest.raises(MeshError, match=r"boundary edges do not form simple loops at vertices 0: several boundary curves meet there"):
        curvlib.boundary_loops(BOWTIE_F)


def test_inconsistent_orientation_error():
    F = [[0, 1, 2], [0, 3, 2]]  # a square whose second triangle is flipped
    with pytest.raises(MeshError, match=r"at vertices 0, 2: .*or the faces are inconsistently oriented"):
        curvlib.boundary_loops(F)


# --- boundary geodesic curvature ------------------------------------------------------

def test_flat_square_turns_pi_over_2_at_each_corner():
    V = np.array([[0.0, 0, 0], [1, 0, 0], [1, 1, 0], [0, 1, 0]])
    kg = curvlib.boundary_geodesic_curvature(V, [[0, 1, 2], [0, 2, 3]])
    np.testing.assert_allclose(kg, np.pi / 2, rtol=4 * EPS)  # angles 90 or 45 + 45 of exact integers


def test_flat_fan_boundary(flat_fan):
    V, F = flat_fan
    kg = curvlib.boundary_geodesic_curvature(V, F)
    assert kg[0] == 0.0  # interior vertex
    np.testing.assert_allclose(kg[1:], np.pi / 3, rtol=8 * EPS)


@pytest.mark.parametrize("n", [3, 5, 17])
def test_flat_convex_polygons_turn_by_2_pi(n, rng):
    # a random convex polygon, fanned from its centroid: kg at each rim vertex is the exterior angle
    phi = np.sort(rng.uniform(0, 2 * np.pi, n))
    P = np.c_[np.cos(phi) * rng.uniform(1, 1.01, n), np.sin(phi) * rng.uniform(1, 1.01, n), np.zeros(n)]
    V = np.vstack([P.mean(axis=0), P])
    F = np.array([[0, i, i % n + 1] for i in range(1, n + 1)])
    kg = curvlib.boundary_geodesic_curvature(V, F)
    e_in, e_out = P - np.roll(P, 1, axis=0), np.roll(P, -1, axis=0) - P
    exterior = np.arctan2(np.cross(e_in, e_out)[:, 2], np.einsum("ij,ij->i", e_in, e_out))
    # two different angle computations, measured agreement 5.6e-16; sum within 2.7e-15 of 2 pi
    np.testing.assert_allclose(kg[1:], exterior, rtol=0, atol=1e-13)
    assert abs(kg.sum() - 2 * np.pi) <= 1e-13


def test_annulus_loops_turn_by_plus_and_minus_2_pi(annulus):
    V, F = annulus
    kg = curvlib.boundary_geodesic_curvature(V, F)
    inner, outer = curvlib.boundary_loops(F)
    # measured sums within 2.7e-15 of +-2 pi (24 vertices each)
    assert abs(kg[outer].sum() - 2 * np.pi) <= 1e-13
    assert abs(kg[inner].sum() + 2 * np.pi) <= 1e-13
    np.testing.assert_array_equal(kg[24:48], 0.0)  # the middle circle is interior


def test_cap_boundary_term_completes_gauss_bonnet():
    cap = shapes.spherical_cap(4, radius=2.0)
    kg = curvlib.boundary_geodesic_curvature(cap.V, cap.F)
    d = curvlib.angle_defect(cap.V, cap.F)
    b = curvlib.boundary_vertices(cap.F, len(cap.V))
    assert (kg[~b] == 0).all() and (d[b] == 0).all()
    assert abs(d.sum() + kg.sum() - 2 * np.pi) <= 1e-12  # chi = 1; measured 1.5e-13 (1280 angles)
    # the boundary term is the only one that sees the cut: both are positive for angle < pi/2
    assert kg.sum() > 0 and d.sum() > 0


def test_pinch_vertex_keeps_gauss_bonnet():
    kg = curvlib.boundary_geodesic_curvature(BOWTIE_V, BOWTIE_F)
    theta = curvlib.internal_angles(BOWTIE_V, BOWTIE_F)
    # two boundary curves meet at vertex 0: 2 pi - 2 pi - (sum of its angles)
    np.testing.assert_allclose(kg[0], -(theta[0, 0] + theta[1, 0]), rtol=4 * EPS)
    assert curvlib.euler_characteristic(BOWTIE_V, BOWTIE_F) == 1
    assert abs(kg.sum() - 2 * np.pi) <= 8 * EPS
