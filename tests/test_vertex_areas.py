"""face_areas, corner_areas and vertex_areas (mixed, barycentric, circumcentric)."""

import numpy as np
import pytest

import curvlib
from curvlib import VERTEX_AREA_KINDS, MeshError, shapes

EPS = np.finfo(float).eps
OBTUSE = np.array([[0.0, 0, 0], [4, 0, 0], [2, 1, 0]])  # area 2, obtuse at vertex 2 (cos = -3/5)


def _random_triangles(rng, m=1000):
    V = rng.normal(size=(3 * m, 3))
    return V, np.arange(3 * m).reshape(m, 3)


def _obtuse(theta):
    return (theta > np.pi / 2).any(axis=1)


# --- face areas ---------------------------------------------------------------------

def test_face_area_of_a_right_triangle():
    V = np.array([[0.0, 0, 0], [3, 0, 0], [0, 4, 0]])
    assert curvlib.face_areas(V, [[0, 1, 2]]).tolist() == [6.0]
    assert curvlib.face_areas(V, [[0, 2, 1]]).tolist() == [6.0]  # orientation does not matter


def test_face_areas_agree_with_heron_and_scale_as_s_squared(rng):
    V, F = _random_triangles(rng)
    A = curvlib.face_areas(V, F)
    a, b, c = curvlib.edge_lengths(V, F).T
    s = (a + b + c) / 2
    heron = np.sqrt(s * (s - a) * (s - b) * (s - c))
    # naive Heron loses relative accuracy on thin triangles; measured max 6e-14 on these
    np.testing.assert_allclose(A, heron, rtol=1e-12)
    Q, _ = np.linalg.qr(rng.normal(size=(3, 3)))
    # rotation + translation + scale 3: area x 9, to rounding (measured 2.2e-15 relative)
    np.testing.assert_allclose(curvlib.face_areas(3 * V @ Q.T + 5, F), 9 * A, rtol=1e-13)


# --- corner areas: hand example -----------------------------------------------------

def test_obtuse_triangle_by_hand():
    # cot at the acute corners = 2, at the obtuse corner = -3/4; squared edges 16, 5, 5.
    # circumcentric corner 0: (|e01|^2 cot(th2) + |e02|^2 cot(th1)) / 8 = (16 (-3/4) + 5 * 2) / 8 = -1/4
    # corner 2: (5 * 2 + 5 * 2) / 8 = 5/2; the three sum to the area 2.
    F = [[0, 1, 2]]
    np.testing.assert_allclose(curvlib.corner_areas(OBTUSE, F, "circumcentric"), [[-0.25, -0.25, 2.5]], rtol=4 * EPS)
    # mixed (Meyer et al.): area/2 at the obtuse corner, area/4 at the others
    np.testing.assert_allclose(curvlib.corner_areas(OBTUSE, F, "mixed"), [[0.5, 0.5, 1.0]], rtol=4 * EPS)
    np.testing.assert_allclose(curvlib.corner_areas(OBTUSE, F, "barycentric"), [[2 / 3] * 3], rtol=4 * EPS)


@pytest.mark.parametrize("apex_deg", [91, 100, 119, 121, 150, 179])
def test_obtuse_isosceles_circumcentric_and_mixed(apex_deg):
    # apex 2a, unit legs, t = tan a: the circumcentric share of a base corner is
    # (4 sin^2 a cot 2a + tan a) / 8 = t (3 - t^2) / (8 (1 + t^2)): negative exactly when the
    # apex exceeds 120 degrees (the circumcentre is then far outside the triangle)
    a = np.radians(apex_deg) / 2
    V = np.array([[-np.sin(a), 0, 0], [np.sin(a), 0, 0], [0, np.cos(a), 0]])
    C = curvlib.corner_areas(V, [[0, 1, 2]], "circumcentric")[0]
    t = np.tan(a)
    np.testing.assert_allclose(C[:2], t * (3 - t**2) / (8 * (1 + t**2)), rtol=1e-13, atol=1e-16)
    assert (C[0] < 0) == (apex_deg > 120) and C[2] > 0
    A = curvlib.face_areas(V, [[0, 1, 2]])[0]
    M = curvlib.corner_areas(V, [[0, 1, 2]], "mixed")[0]
    np.testing.assert_allclose(M, [A / 4, A / 4, A / 2], rtol=4 * EPS)  # positive, the 1/4 and 1/2 rule


# --- corner areas: invariants on random triangles -----------------------------------

@pytest.mark.parametrize("kind", VERTEX_AREA_KINDS)
def test_corner_areas_sum_to_face_area(rng, kind):
    V, F = _random_triangles(rng)
    C = curvlib.corner_areas(V, F, kind)
    A = curvlib.face_areas(V, F)
    # the circumcentric cotangents blow up like 1/A on thin triangles; measured max
    # |row sum - A| / max|C| = 8.7e-16 (4 eps), so bound by 16 eps of the largest corner share;
    # relative to A itself the worst (circumcentric, thin triangle) is 1.5e-13
    np.testing.assert_allclose(C.sum(axis=1), A, rtol=0, atol=16 * EPS * np.abs(C).max())
    np.testing.assert_allclose(C.sum(axis=1), A, rtol=1e-12)


def test_mixed_rule_on_random_triangles(rng):
    V, F = _random_triangles(rng)
    theta = curvlib.internal_angles(V, F)
    A = curvlib.face_areas(V, F)
    M = curvlib.corner_areas(V, F, "mixed")
    C = curvlib.corner_areas(V, F, "circumcentric")
    obt = _obtuse(theta)
    assert 0.3 < obt.mean() < 0.9  # both cases are well represented
    assert (M > 0).all()  # always positive
    expected = np.where(theta[obt] > np.pi / 2, A[obt, None] / 2, A[obt, None] / 4)
    np.testing.assert_allclose(M[obt], expected, rtol=4 * EPS)
    # non-obtuse triangles: mixed == circumcentric (the same formula), and both are positive
    np.testing.assert_array_equal(M[~obt], C[~obt])
    assert (C[~obt] > 0).all()
    assert (C[obt] < 0).any()  # while obtuse ones can have negative circumcentric shares


def test_circumcentric_share_is_the_voronoi_region_inside_an_acute_triangle(rng):
    # independent construction: the quadrilateral (corner, midpoint, circumcentre, midpoint)
    V, F = _random_triangles(rng, 300)
    theta = curvlib.internal_angles(V, F)
    acute = ~_obtuse(theta)
    P = V[F][acute]
    C = curvlib.corner_areas(V, F, "circumcentric")[acute]
    a, b = P[:, 1] - P[:, 0], P[:, 2] - P[:, 0]
    n = np.cross(a, b)
    # circumcentre of a triangle relative to P0
    o = (np.cross(n, a) * (b * b).sum(1, keepdims=True) + np.cross(b, n) * (a * a).sum(1, keepdims=True)) \
        / (2 * (n * n).sum(1, keepdims=True))
    O = P[:, 0] + o
    for i in range(3):
        p, q, r = P[:, i], P[:, (i + 1) % 3], P[:, (i + 2) % 3]
        m1, m2 = (p + q) / 2, (p + r) / 2
        quad = 0.5 * np.linalg.norm(np.cross(m1 - p, O - p), axis=1) + 0.5 * np.linalg.norm(np.cross(O - p, m2 - p), axis=1)
        # two different formulas for the same area: measured relative difference 1.1e-15 (5 eps)
        np.testing.assert_allclose(C[:, i], quad, rtol=1e-13)


def test_degenerate_face_gets_zero_for_every_kind():
    V = np.array([[0.0, 0, 0], [1, 0, 0], [2, 0, 0], [0, 1, 0]])
    F = [[0, 1, 2], [0, 1, 3]]
    for kind in VERTEX_AREA_KINDS:
        C = curvlib.corner_areas(V, F, kind)
        assert np.isfinite(C).all()
        assert C[0].tolist() == [0.0, 0.0, 0.0]


@pytest.mark.parametrize("f", [curvlib.corner_areas, curvlib.vertex_areas])
def test_unknown_kind_error(f):
    with pytest.raises(MeshError, match=r"unknown vertex area kind 'voronoi'; choose one of mixed, barycentric, circumcentric"):
        f(OBTUSE, [[0, 1, 2]], "voronoi")


# --- vertex areas -------------------------------------------------------------------

@pytest.mark.parametrize("kind", VERTEX_AREA_KINDS)
def test_vertex_areas_sum_to_total_area(rng, kind):
    s = shapes.icosphere(3)
    V = s.V + 0.02 * rng.normal(size=s.V.shape)  # noise makes some triangles obtuse
    assert _obtuse(curvlib.internal_angles(V, s.F)).any()
    A = curvlib.vertex_areas(V, s.F, kind)
    # 642 summands of size ~0.02, summed in a different order: measured relative difference 2.2e-16
    np.testing.assert_allclose(A.sum(), curvlib.face_areas(V, s.F).sum(), rtol=1e-14)


def test_mixed_vertex_areas_are_positive_and_circumcentric_can_be_negative(rng):
    V, F = shapes.holed_plate(2, subdivisions=1, smoothing=0)  # blocky: many right triangles
    V = V + 0.05 * rng.normal(size=V.shape)
    assert (curvlib.vertex_areas(V, F, "mixed") > 0).all()
    # a lone obtuse triangle (apex > 120 degrees): its acute vertices have negative circumcentric cells
    np.testing.assert_allclose(curvlib.vertex_areas(OBTUSE, [[0, 1, 2]], "circumcentric"), [-0.25, -0.25, 2.5], rtol=4 * EPS)


def test_unreferenced_vertex_gets_zero():
    V = np.vstack([OBTUSE, [[5.0, 5, 5]]])
    for kind in VERTEX_AREA_KINDS:
        A = curvlib.vertex_areas(V, [[0, 1, 2]], kind)
        assert A.shape == (4,) and A[3] == 0.0
        np.testing.assert_allclose(A.sum(), 2.0, rtol=4 * EPS)


def test_sphere_vertex_areas_are_all_about_4_pi_R2_over_n():
    s = shapes.icosphere(3, radius=2.0)
    for kind in VERTEX_AREA_KINDS:
        A = curvlib.vertex_areas(s.V, s.F, kind)
        # icosphere cells vary in size (valence-5 vs valence-6 regions): measured 0.77..1.16 of the mean
        mean = 4 * np.pi * 4 / len(s.V)
        assert (A > 0.7 * mean).all() and (A < 1.25 * mean).all()


def test_vertex_areas_scale_as_s_squared(rng):
    s = shapes.torus(n_major=24)
    Q, _ = np.linalg.qr(rng.normal(size=(3, 3)))
    for kind in VERTEX_AREA_KINDS:
        A = curvlib.vertex_areas(s.V, s.F, kind)
        # rounding only: measured 2.9e-14 relative
        np.testing.assert_allclose(curvlib.vertex_areas(0.1 * s.V @ Q.T - 2, s.F, kind), 0.01 * A, rtol=1e-12, atol=1e-15)
