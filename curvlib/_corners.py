"""Per-corner geometry of a validated mesh, computed once and shared (private).

The public functions (angles, areas, normals, cotangents) all start from the
two edge vectors at every corner; computing them, their cross and dot
products once, in a coordinate-major layout (every coordinate of every
corner a contiguous array of length m: no ``np.roll`` / ``np.cross``
temporaries, no strided access), is most of the work of the cheap
estimators. Products are formed in the order of ``np.cross``, so the values
equal those of the formulas the functions used before up to the last bit of
the dot products' summation order.
"""

from typing import NamedTuple

import numpy as np


class Corners(NamedTuple):
    a: np.ndarray
    """(3, 3, m): ``a[k, i, f]`` = coordinate k of ``P[f, i+1] - P[f, i]``."""
    b: np.ndarray
    """(3, 3, m): ``b[k, i, f]`` = coordinate k of ``P[f, i+2] - P[f, i]``."""
    cross: np.ndarray
    """(3, 3, m): ``a x b`` per corner (twice the area times the unit normal)."""
    cross_norm: np.ndarray
    """(3, m): ``|a x b|`` per corner."""
    dot: np.ndarray
    """(3, m): ``a . b`` per corner."""
    a2: np.ndarray
    """(3, m): ``|a|^2``, the squared length of edge (i, i+1)."""
    f: np.ndarray
    """(3 m,): vertex of every corner, corner-major (``F.T.ravel()``), for ``np.bincount``."""


def cross3(a, b):
    """Cross product over the first axis (coordinates first), in ``np.cross``'s order."""
    out = np.empty(np.broadcast_shapes(a.shape, b.shape))
    np.subtract(a[1] * b[2], a[2] * b[1], out=out[0])
    np.subtract(a[2] * b[0], a[0] * b[2], out=out[1])
    np.subtract(a[0] * b[1], a[1] * b[0], out=out[2])
    return out


def dot3(a, b):
    """Dot product over the first axis (coordinates first)."""
    out = a[0] * b[0]
    out += a[1] * b[1]
    out += a[2] * b[2]
    return out


def corners(V, F):
    """:class:`Corners` of a checked mesh (float64 V, int64 F)."""
    m = len(F)
    VT = np.ascontiguousarray(V.T)
    FT = np.ascontiguousarray(F.T)
    a = np.empty((3, 3, m))
    for k in range(3):
        p0, p1, p2 = VT[k][FT[0]], VT[k][FT[1]], VT[k][FT[2]]
        np.subtract(p1, p0, out=a[k, 0])
        np.subtract(p2, p1, out=a[k, 1])
        np.subtract(p0, p2, out=a[k, 2])
    b = np.empty((3, 3, m))
    for k in range(3):
        p0, p1, p2 = VT[k][FT[0]], VT[k][FT[1]], VT[k][FT[2]]
        np.subtract(p2, p0, out=b[k, 0])   # differences, not -a: keeps the sign of zeros
        np.subtract(p0, p1, out=b[k, 1])
        np.subtract(p1, p2, out=b[k, 2])
    c = cross3(a, b)
    return Corners(a, b, c, np.sqrt(dot3(c, c)), dot3(a, b), dot3(a, a), FT.ravel())


def corner_sum(c, w, n):
    """Sum the (3, m) per-corner values `w` at the vertices: an (n,) array."""
    return np.bincount(c.f, weights=w.ravel(), minlength=n)
