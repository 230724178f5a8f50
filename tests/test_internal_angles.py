"""edge_lengths, internal_angles and internal_angles_intrinsic."""

import numpy as np
import pytest

import curvlib
from curvlib import MeshError

EPS = np.finfo(float).eps


def _random_triangles(rng, m=2000):
    V = rng.normal(size=(3 * m, 3))
    return V, np.arange(3 * m).reshape(m, 3)


# --- hand-computable triangles ------------------------------------------------------

def test_edge_lengths_are_opposite_the_corners():
    V = np.array([[0.0, 0, 0], [3, 0, 0], [0, 4, 0]])  # 3-4-5 triangle, right angle at vertex 0
    np.testing.assert_array_equal(curvlib.edge_lengths(V, [[0, 1, 2]]), [[5.0, 4.0, 3.0]])
    np.testing.assert_array_equal(curvlib.edge_lengths(V, [[0, 1, 2]], squared=True), [[25.0, 16.0, 9.0]])
    # rotating the corners of the face rotates the columns
    np.testing.assert_array_equal(curvlib.edge_lengths(V, [[1, 2, 0]]), [[4.0, 3.0, 5.0]])


def test_right_isosceles_and_equilateral_angles():
    V = np.array([[0.0, 0, 0], [1, 0, 0], [0, 1, 0]])
    # atan2 of exact small integers: correct to the last bit or one ulp
    np.testing.assert_allclose(curvlib.internal_angles(V, [[0, 1, 2]]), [[np.pi / 2, np.pi / 4, np.pi / 4]], rtol=2 * EPS)
    np.testing.assert_allclose(curvlib.internal_angles_intrinsic([[2.0, 1.0, 1.0]]), [[np.pi / 2, np.pi / 4, np.pi / 4]], rtol=2 * EPS)
    np.testing.assert_allclose(curvlib.internal_angles_intrinsic(np.ones((1, 3))), np.full((1, 3), np.pi / 3), rtol=2 * EPS)


def test_intrinsic_3_4_5():
    theta = curvlib.internal_angles_intrinsic([[25.0, 16.0, 9.0]])[0]
    np.testing.assert_allclose(theta, [np.pi / 2, np.arctan2(4, 3), np.arctan2(3, 4)], rtol=2 * EPS)


# --- agreement and invariants on random triangles ------------------------------------

def test_extrinsic_and_intrinsic_agree_on_random_triangles(rng):
    V, F = _random_triangles(rng)
    theta = curvlib.internal_angles(V, F)
    theta_i = curvlib.internal_angles_intrinsic(curvlib.edge_lengths(V, F, squared=True))
    # measured max difference 1.3e-14 rad over 2000 Gaussian triangles (smallest angle ~0.01):
    # the squared lengths carry a relative rounding of eps, amplified by ~1/sin(theta)
    np.testing.assert_allclose(theta_i, theta, rtol=0, atol=5e-14)
    # and both agree with the law of cosines where arccos is well conditioned (angles in [0.3, 2.8])
    a, b, c = curvlib.edge_lengths(V, F).T
    ref = np.arccos((b**2 + c**2 - a**2) / (2 * b * c))
    ok = (ref > 0.3) & (ref < 2.8)
    np.testing.assert_allclose(theta[ok, 0], ref[ok], rtol=0, atol=1e-14)


def test_angles_sum_to_pi_per_triangle(rng):
    V, F = _random_triangles(rng)
    # three atan2 results, each within an ulp or two: measured max |sum - pi| = 8.9e-16 = 2 ulp(pi)
    np.testing.assert_allclose(curvlib.internal_angles(V, F).sum(axis=1), np.pi, rtol=0, atol=8 * EPS)
    l_sq = curvlib.edge_lengths(V, F, squared=True)
    np.testing.assert_allclose(curvlib.internal_angles_intrinsic(l_sq).sum(axis=1), np.pi, rtol=0, atol=8 * EPS)


@pytest.mark.parametrize("delta", [1e-1, 1e-4, 1e-8, 1e-12])
def test_needle_triangles_sum_to_pi(delta):
    # apex angle delta between two unit legs; the base angles are pi/2 - delta/2.
    # (Regression: computing b2 + c2 - a2 as (b2 + c2) - a2 rounded the tiny side away and
    # gave base angles of exactly pi/2, a sum of pi + delta.)
    l_sq = [[4 * np.sin(delta / 2) ** 2, 1.0, 1.0]]
    theta = curvlib.internal_angles_intrinsic(l_sq)[0]
    np.testing.assert_allclose(theta, [delta, (np.pi - delta) / 2, (np.pi - delta) / 2], rtol=4 * EPS)
    # extrinsic: exactly representable positions (0, 0), (1, -h), (1, h), apex angle 2 atan(h)
    h = np.tan(delta / 2)
    V = np.array([[0.0, 0, 0], [1, -h, 0], [1, h, 0]])
    expected = [2 * np.arctan(h), np.pi / 2 - np.arctan(h), np.pi / 2 - np.arctan(h)]
    np.testing.assert_allclose(curvlib.internal_angles(V, [[0, 1, 2]])[0], expected, rtol=4 * EPS)


def test_rigid_motion_and_scale_do_not_change_angles(rng):
    V, F = _random_triangles(rng, 200)
    Q, _ = np.linalg.qr(rng.normal(size=(3, 3)))
    W = 7.5 * V @ Q.T + [3.0, -2.0, 1.0]
    # rotation, scaling and translation round each coordinate: measured max change 3e-15
    np.testing.assert_allclose(curvlib.internal_angles(W, F), curvlib.internal_angles(V, F), rtol=0, atol=1e-13)


# --- accuracy near 0 and pi ---------------------------------------------------------

@pytest.mark.parametrize("delta", [1e-3, 1e-6, 1e-9, 1e-12, 1e-15])
def test_extrinsic_accuracy_near_0_and_pi(delta):
    # arccos(a.b / |a||b|) would return 0 for delta < 1e-8 (cos delta rounds to 1);
    # atan2(|a x b|, a.b) keeps full relative accuracy at small angles.
    V = np.array([[0.0, 0, 0], [1, 0, 0], [np.cos(delta), np.sin(delta), 0]])
    theta = curvlib.internal_angles(V, [[0, 1, 2]])[0]
    assert abs(theta[0] / delta - 1) <= 4 * EPS
    # an angle of pi - delta: absolute accuracy of an ulp of pi, and the two small angles
    # delta/2 at the other corners keep relative accuracy
    V = np.array([[0.0, 0, 0], [1, 0, 0], [-np.cos(delta), np.sin(delta), 0]])
    theta = curvlib.internal_angles(V, [[0, 1, 2]])[0]
    assert abs(theta[0] - (np.pi - delta)) <= 2 * EPS
    np.testing.assert_allclose(theta[1:], delta / 2, rtol=4 * EPS)


@pytest.mark.parametrize("k", [4, 10, 20, 30, 40, 50])
def test_intrinsic_accuracy_near_pi(k):
    # sides 1, 1 and sqrt(4 - e), e = 2^-k exact: the apex angle is pi - delta with
    # delta = 2 asin(sqrt(e)/2). Angles from lengths near a flat triangle are ill-conditioned:
    # rounding the sides (sqrt of l_sq) to eps moves the angles by ~eps/delta, so that is the
    # bound (measured: at most 0.5 eps/delta + 1 ulp over k = 4..50).
    e = 2.0**-k
    delta = 2 * np.arcsin(np.sqrt(e) / 2)
    theta = curvlib.internal_angles_intrinsic([[4 - e, 1.0, 1.0]])[0]
    np.testing.assert_allclose(theta, [np.pi - delta, delta / 2, delta / 2], rtol=0, atol=2 * EPS / delta + 4 * EPS)
    assert abs(theta.sum() - np.pi) <= 8 * EPS


def test_flat_and_zero_length_triangles_are_finite():
    # collinear points: angles (pi, 0, 0), no error from the triangle-inequality check
    theta = curvlib.internal_angles_intrinsic([[4.0, 1.0, 1.0]])[0]
    np.testing.assert_array_equal(theta, [np.pi, 0.0, 0.0])
    V = np.array([[0.0, 0, 0], [0.1, 0, 0], [0.3, 0, 0]])
    l_sq = curvlib.edge_lengths(V, [[0, 1, 2]], squared=True)  # rounded: may be a hair "impossible"
    np.testing.assert_allclose(curvlib.internal_angles_intrinsic(l_sq)[0], [0, np.pi, 0], atol=1e-7)  # pi at the middle point
    # a zero-length edge: angle 0 at its ends, documented as finite (no NaN)
    V = np.array([[0.0, 0, 0], [0, 0, 0], [1, 0, 0]])
    assert np.isfinite(curvlib.internal_angles(V, [[0, 1, 2]])).all()


# --- errors -------------------------------------------------------------------------

def test_triangle_inequality_violation_names_the_faces():
    l_sq = [[1.0, 1.0, 1.0], [1.0, 1.0, 9.0], [1.0, 1.0, 1.0], [16.0, 1.0, 1.0]]  # sides 1, 1, 3 and 4, 1, 1
    with pytest.raises(MeshError, match=r"violate the triangle inequality in 2 face\(s\): \[1, 3\]"):
        curvlib.internal_angles_intrinsic(l_sq)


def test_intrinsic_shape_error():
    with pytest.raises(MeshError, match=r"l_sq must have shape \(m, 3\); got shape \(1, 2\)"):
        curvlib.internal_angles_intrinsic([[1.0, 1.0]])


@pytest.mark.parametrize("bad", [-1.0, np.nan, np.inf])
def test_intrinsic_negative_or_non_finite_error(bad):
    with pytest.raises(MeshError, match=r"finite non-negative squared lengths; faces \[1\] do not"):
        curvlib.internal_angles_intrinsic([[1.0, 1.0, 1.0], [bad, 1.0, 1.0]])
