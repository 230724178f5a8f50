"""Per-corner geometry of a validated mesh, computed once and shared (private).

The public functions (angles, areas, normals, cotangents) all start from the
two edge vectors at every corner; computing them, their cross and dot
products once, in a coordinate-major layout (every coordinate of every
corner a contiguous array of length m: no ``np.roll`` / ``np.cross``
temporaries, no strided access), is most of the work of the cheap
estimators. The arithmetic is that of :mod:`curvlib._cm` (its edges, cross
and dot products); the two edges at corner i are ``a_i = e_{i+2}`` and
``b_i = -e_{i+1}`` in its convention (``e_i`` opposite corner i), so
``a2[i] = |e_{i+2}|^2``.
"""

from typing import NamedTuple

import numpy as np

from ._cm import cross, dot, edges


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


def corners(V, F):
    """:class:`Corners` of a checked mesh (float64 V, int64 F).

    From the edges of :func:`curvlib._cm.edges` (``e_i`` opposite corner i):
    ``a_i = e_{i+2}`` and ``b_i = 0 - e_{i+1}`` (equal to ``p_{i+2} - p_i``
    bit for bit, +0 where two coordinates coincide).
    """
    m = len(F)
    VT = np.ascontiguousarray(V.T)
    FT = np.ascontiguousarray(F.T)
    e = edges(VT, FT, slice(0, m))
    a = np.empty((3, 3, m))
    b = np.empty((3, 3, m))
    for i in range(3):
        for k in range(3):
            a[k, i] = e[(i + 2) % 3][k]
            np.subtract(0.0, e[(i + 1) % 3][k], out=b[k, i])
    c = np.array(cross(a, b))
    return Corners(a, b, c, np.sqrt(dot(c, c)), dot(a, b), dot(a, a), FT.ravel())


def corner_sum(c, w, n):
    """Sum the (3, m) per-corner values `w` at the vertices: an (n,) array."""
    return np.bincount(c.f, weights=w.ravel(), minlength=n)
