"""Shared machinery of the curvature tensor estimators (private).

Tangent frames at the vertices, closed-form eigen-decomposition of stacks of
symmetric 2x2 tensors, lifting 2D directions back to 3D, and the common result type (the k-ring
neighbourhoods are in :mod:`curvlib._neighbourhoods`).
"""

from typing import NamedTuple

import numpy as np

from ._cm import cross, dot


class Curvature(NamedTuple):
    """Pointwise curvature at every vertex (curvlib convention, ``kmin <= kmax``).

    Returned by :func:`curvlib.curvature` and by every ``*_curvature``
    estimator. One row per input vertex; NaN only where the estimator
    documents it (e.g. unreferenced vertices, directions of the H/K methods).
    """

    K: np.ndarray
    """(n,) Gaussian curvature, 1/length^2."""
    H: np.ndarray
    """(n,) mean curvature ``(kmin + kmax) / 2``, 1/length."""
    kmin: np.ndarray
    """(n,) smaller principal curvature (by value)."""
    kmax: np.ndarray
    """(n,) larger principal curvature (by value)."""
    dmin: np.ndarray
    """(n, 3) unit direction of kmin, tangent, orthogonal to dmax."""
    dmax: np.ndarray
    """(n, 3) unit direction of kmax."""


def tangent_frames(N):
    """Right-handed orthonormal tangent frames ``(T1, T2)`` with ``T1 x T2 = N``.

    Rows of `N` that are zero (no normal) give zero frames.
    """
    T1, T2 = tangent_frames_cm(np.ascontiguousarray(np.asarray(N, dtype=np.float64).T))
    return np.ascontiguousarray(T1.T), np.ascontiguousarray(T2.T)


def tangent_frames_cm(NT):
    """:func:`tangent_frames` in the coordinate-major layout: (3, n) normals in, (3, n) frames out.

    ``T1`` is the coordinate axis least aligned with n (the first on ties, as
    ``np.argmin``) minus its normal component, normalised; ``T2 = n x T1``.
    Column arithmetic on contiguous (n,) arrays (no (n, 3) einsum / cross).
    """
    x, y, z = NT
    ax, ay, az = np.abs(x), np.abs(y), np.abs(z)
    p0 = (ax <= ay) & (ax <= az)
    p1 = ~p0 & (ay <= az)
    p2 = ~(p0 | p1)
    s = np.where(p0, x, np.where(p1, y, z))  # A . n with A the picked axis
    T1 = np.empty((3, len(x)))
    for k, (pk, nk) in enumerate(((p0, x), (p1, y), (p2, z))):
        np.subtract(pk, s * nk, out=T1[k])
    norm = np.sqrt(dot(T1, T1))
    ok = np.sqrt(dot(NT, NT)) > 0.5
    T1 /= np.where(ok, norm, 1.0)
    T1[:, ~ok] = 0.0
    return T1, np.array(cross(NT, T1))


def eig_sym2(a, b, c):
    """Eigen-decomposition of the symmetric tensors ``[[a, b], [b, c]]``, closed form.

    Returns ``(lmin, lmax, cmax, smax)``: the eigenvalues (ascending by
    value) and the unit eigenvector ``(cmax, smax)`` of ``lmax``; the
    eigenvector of ``lmin`` is ``(-smax, cmax)``. At a multiple eigenvalue
    (``b = 0, a = c``) the eigenvector is ``(1, 0)``.
    """
    # (cmax, smax) = (cos phi, sin phi), 2 phi = atan2(b, h), by the half-angle
    # formulas (no trigonometry): the larger of |cos|, |sin| from a square root,
    # the other from sin 2phi = 2 sin cos, so both are accurate to a few ulps.
    a, b, c = (np.asarray(x, dtype=np.float64) for x in (a, b, c))
    shape = np.broadcast_shapes(a.shape, b.shape, c.shape)
    if len(shape) != 1:  # any stack (or a single tensor): computed flat
        return tuple(x.reshape(shape) for x in eig_sym2(*(np.broadcast_to(x, shape).ravel() for x in (a, b, c))))
    a, b, c = np.broadcast_arrays(a, b, c)
    m = a + c
    m *= 0.5
    h = a - c
    h *= 0.5
    with np.errstate(over="ignore", under="ignore"):
        r = h * h
        r += b * b
    np.sqrt(r, out=r)
    fix = ~((r > 1e-150) & (r < 1e150))  # under/overflow of the squares (and 0, NaN): hypot
    if fix.any():
        r[fix] = np.hypot(h[fix], b[fix])
    pos = h >= 0
    zero = r == 0
    sr = np.where(zero, 1.0, r)
    big = np.abs(h)
    big /= sr
    big += 1.0
    big *= 0.5
    np.sqrt(big, out=big)                      # cos phi if h >= 0, |sin phi| otherwise
    t = sr * big
    t *= 2.0
    other = np.divide(b, t, out=t)             # sin phi if h >= 0, cos phi * sign(b)
    cs = np.where(pos, big, np.abs(other))
    sn = np.where(pos, other, np.copysign(big, b))
    cs[zero] = 1.0
    sn[zero] = 0.0
    return m - r, m + r, cs, sn


def principal_from_tensor(a, b, c, T1, T2):
    """kmin, kmax, dmin, dmax from the curvature tensor ``[[a, b], [b, c]]`` in the frame (T1, T2)."""
    kmin, kmax, cs, sn = eig_sym2(a, b, c)
    cs, sn = cs[:, None], sn[:, None]
    dmax = np.multiply(T1, cs, order="C")
    dmax += T2 * sn
    dmin = np.multiply(T2, cs, order="C")
    dmin -= T1 * sn
    return kmin, kmax, dmin, dmax


def result(kmin, kmax, dmin, dmax, valid=None):
    """A :class:`Curvature` with K, H from the principal values; NaN where not `valid`."""
    kmin, kmax = np.array(kmin, dtype=np.float64), np.array(kmax, dtype=np.float64)
    dmin, dmax = np.array(dmin, dtype=np.float64), np.array(dmax, dtype=np.float64)
    if valid is not None:
        bad = ~valid
        kmin[bad] = kmax[bad] = np.nan
        dmin[bad] = dmax[bad] = np.nan
    return Curvature(kmin * kmax, 0.5 * (kmin + kmax), kmin, kmax, dmin, dmax)


def check_rings(rings, name="rings"):
    """Validate a ring count (positive int)."""
    from .check_mesh import MeshError

    if isinstance(rings, bool) or not isinstance(rings, (int, np.integer)) or rings < 1:
        raise MeshError(f"{name} must be a positive integer; got {rings!r}")
    return int(rings)


def check_normals(N, n):
    """Validate user-supplied vertex normals, return them unit-length (zero rows stay zero)."""
    from .check_mesh import MeshError

    N = np.asarray(N, dtype=np.float64)
    if N.shape != (n, 3):
        raise MeshError(f"normals must have shape ({n}, 3), one per vertex; got {N.shape}")
    if not np.isfinite(N).all():
        raise MeshError("normals must be finite")
    norm = np.linalg.norm(N, axis=1)
    ok = norm > 0
    out = np.zeros_like(N)
    out[ok] = N[ok] / norm[ok, None]
    return out
