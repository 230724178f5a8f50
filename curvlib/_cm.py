"""Coordinate-major arithmetic and the one per-face edge convention (private toolkit).

Every kernel of curvlib that works on blocks of faces keeps a 3-vector as a
tuple (or leading axis) of three contiguous coordinate arrays, ``x[0], x[1],
x[2]``, each of length b (the faces of a block), instead of a (b, 3) array:
no strided access, no ``np.cross``/``np.roll`` temporaries, and every
temporary a (b,) array that stays in cache. This module holds the few
operations all of them share; nothing else in curvlib defines a cross or a
dot product of coordinate tuples.

**The one edge convention.** In a face ``(p0, p1, p2)`` the edge ``e_i`` is
the edge *opposite* corner i, oriented along the face's boundary::

    e0 = p2 - p1,   e1 = p0 - p2,   e2 = p1 - p0        (e0 + e1 + e2 = 0)

so the two edges leaving corner i are ``p_{i+1} - p_i = e_{i+2}`` and
``p_{i+2} - p_i = -e_{i+1}``; the corner's cosine numerator is
``-(e_{i+1} . e_{i+2})`` and ``e_{i+1} x e_{i+2}`` is twice the area times
the unit normal (the same vector at every corner, up to rounding). This is
the convention of Rusinkiewicz (2004) and of the chapter's (5.21).
"""

import numpy as np


def blocks(m, size):
    """Slices ``[s, s + size)`` covering ``range(m)``."""
    for s in range(0, m, size):
        yield slice(s, min(s + size, m))


def cross(a, b):
    """``a x b`` of coordinate triples (in ``np.cross``'s order), as a tuple of three arrays."""
    out = []
    for i, j in ((1, 2), (2, 0), (0, 1)):
        c = a[i] * b[j]
        c -= a[j] * b[i]
        out.append(c)
    return tuple(out)


def dot(a, b, out=None):
    """``a . b`` of coordinate tuples (of any length), summed left to right in place."""
    out = np.multiply(a[0], b[0], out=out)
    for x, y in zip(a[1:], b[1:]):
        out += x * y
    return out


def axpy(sign, x, y, z):
    """``z + sign * (x * y)`` (sign +-1), in place in a fresh array."""
    t = x * y
    if sign < 0:
        return np.subtract(z, t, out=t)
    return np.add(z, t, out=t)


def gather(XT, idx):
    """The three coordinate rows of the (3, n) array XT at the vertices idx."""
    return (XT[0][idx], XT[1][idx], XT[2][idx])


def edges(VT, FT, s):
    """The edges ``(e0, e1, e2)`` of the faces ``FT[:, s]``, each a coordinate triple (see the module notes)."""
    p0, p1, p2 = (gather(VT, FT[i, s]) for i in range(3))
    e0 = tuple(p2[k] - p1[k] for k in range(3))
    e1 = tuple(p0[k] - p2[k] for k in range(3))
    e2 = tuple(p1[k] - p0[k] for k in range(3))
    return e0, e1, e2
