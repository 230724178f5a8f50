"""The vertex normals and mean edge length of :func:`curvlib.quadric_curvature` (private; the fit is :mod:`curvlib._polyfit`)."""

import numpy as np

from . import _tol
from ._cm import cross, dot, edges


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
    e = edges(VT, FT, slice(None))   # e_i opposite corner i (curvlib._cm)
    l2 = np.array([dot(e[2], e[2]), dot(e[0], e[0]), dot(e[1], e[1])])   # |p1-p0|^2, |p2-p1|^2, |p0-p2|^2
    h = float(np.sqrt(l2).mean())
    if not normals:
        return None, h
    c = np.array(cross(e[1], e[2]))   # (p1 - p0) x (p2 - p0)
    cn = np.sqrt(dot(c, c))
    ok = ~_tol.degenerate(cn, np.max(l2, axis=0))
    cos = np.empty((3, len(F)))       # the corners' cosine numerators -(e_{i+1} . e_{i+2})
    for i in range(3):
        cos[i] = -dot(e[(i + 2) % 3], e[(i + 1) % 3])
    theta = np.arctan2(cn, cos)       # interior angles (3, m)
    theta *= ok                       # degenerate faces are skipped
    unit = c / np.where(ok, cn, 1.0)
    f = FT.ravel()
    N = np.empty((3, n))
    for k in range(3):
        N[k] = np.bincount(f, weights=(theta * unit[k]).ravel(), minlength=n)
    total = np.bincount(f, weights=theta.ravel(), minlength=n)   # the weights' norms (|unit| = 1)
    norm = np.sqrt(dot(N, N))
    good = norm > _tol.NORMAL_CANCEL * total
    N *= np.where(good, 1.0 / np.where(good, norm, 1.0), 0.0)
    out = np.ascontiguousarray(N.T)
    return out, h
