"""The vertex normals and mean edge length of :func:`curvlib.quadric_curvature` (private; the fit is :mod:`curvlib._polyfit`)."""

import numpy as np

from . import _tol


def dot3(a, b):
    """Dot product over the first axis (coordinates first), as :func:`curvlib._corners.dot3`."""
    out = a[0] * b[0]
    out += a[1] * b[1]
    out += a[2] * b[2]
    return out


def angle_normals(V, F, normals=True):
    """Angle-weighted unit vertex normals and the mean edge length h of a checked mesh.

    Equal (to rounding) to ``vertex_normals(V, F, "angle")`` and to the mean
    over the faces of their three side lengths, from one face cross product
    per face instead of one per corner (the weights and the degenerate-face
    and cancellation tests are those of :func:`curvlib.vertex_normals`;
    ``tests/test_quadric_curvature.py`` checks the agreement). With
    ``normals=False`` only h is computed (``(None, h)``).
    """
    n = len(V)
    VT = np.ascontiguousarray(V.T)
    FT = np.ascontiguousarray(F.T)
    e = np.empty((3, 3, len(F)))   # e[k, i] = coordinate k of P[i+1] - P[i]
    for k in range(3):
        p0, p1, p2 = VT[k][FT[0]], VT[k][FT[1]], VT[k][FT[2]]
        np.subtract(p1, p0, out=e[k, 0])
        np.subtract(p2, p1, out=e[k, 1])
        np.subtract(p0, p2, out=e[k, 2])
    l2 = dot3(e, e)                 # (3, m) squared side lengths
    h = float(np.sqrt(l2).mean())
    if not normals:
        return None, h
    # corner i: a = e_i, b = -e_{i-1}; the face normal a x b at corner 0, as curvlib._corners orders it
    a, b = e[:, 0], -e[:, 2]
    c = np.empty((3, len(F)))
    np.subtract(a[1] * b[2], a[2] * b[1], out=c[0])
    np.subtract(a[2] * b[0], a[0] * b[2], out=c[1])
    np.subtract(a[0] * b[1], a[1] * b[0], out=c[2])
    cn = np.sqrt(dot3(c, c))
    ok = ~(cn <= _tol.DEGENERATE * np.max(l2, axis=0))   # curvlib._degenerate.degenerate_faces
    cos = np.empty((3, len(F)))       # a . b = -e_i . e_{i-1} at the three corners
    for i in range(3):
        cos[i] = -dot3(e[:, i], e[:, i - 1])
    theta = np.arctan2(cn, cos)       # interior angles (3, m)
    theta *= ok                       # degenerate faces are skipped
    unit = c / np.where(ok, cn, 1.0)
    f = FT.ravel()
    N = np.empty((3, n))
    for k in range(3):
        N[k] = np.bincount(f, weights=(theta * unit[k]).ravel(), minlength=n)
    total = np.bincount(f, weights=theta.ravel(), minlength=n)   # the weights' norms (|unit| = 1)
    norm = np.sqrt(dot3(N, N))
    good = norm > 1e-14 * total
    N *= np.where(good, 1.0 / np.where(good, norm, 1.0), 0.0)
    out = np.ascontiguousarray(N.T)
    return out, h
