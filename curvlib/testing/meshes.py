"""Awkward meshes: the small test meshes on which fast kernels are compared with their references.

Each function returns a fresh ``(V, F)`` pair, ``V`` a float64 ``(n, 3)``
array and ``F`` an int64 ``(m, 3)`` array, that passes :func:`curvlib.check_mesh`
and is consistently oriented (outward for the closed meshes, towards ``+z``
for the open patches). Each stresses one thing a blocked or vectorised kernel
can get wrong while the plain per-vertex reference gets it right: a boundary,
obtuse angles, a zero-area face, an unreferenced vertex, extreme scales,
negative curvature, non-convex vertex fans, a closed surface, and enough faces
that a small block size makes many blocks. :func:`awkward` collects them all.

The meshes are deterministic (fixed seeds) and cheap: all of them together
take a few milliseconds.

Examples
--------
>>> import curvlib
>>> from curvlib.testing.meshes import awkward
>>> meshes = awkward()
>>> sorted(meshes)  # doctest: +NORMALIZE_WHITESPACE
['closed', 'degenerate_face', 'huge', 'many_faces', 'nonconvex_fans', 'obtuse',
 'open_patch', 'saddle', 'tiny', 'unreferenced_vertex']
>>> all(curvlib.orientation_consistent(F) for V, F in meshes.values())
True
"""

import numpy as np

from ..shapes import grid_faces, icosphere, torus

__all__ = ["awkward", "open_patch", "obtuse", "degenerate_face", "unreferenced_vertex", "tiny", "huge",
           "saddle", "nonconvex_fans", "closed", "many_faces"]


def _grid(n, rng=None, jitter=0.0):
    """(n*n, 2) points of the unit square grid, interior points jittered by up to `jitter` spacings."""
    x, y = np.meshgrid(np.linspace(-1.0, 1.0, n), np.linspace(-1.0, 1.0, n), indexing="ij")
    P = np.stack([x.ravel(), y.ravel()], axis=1)
    if jitter:
        interior = (np.abs(P) < 1).all(axis=1)
        P[interior] += rng.uniform(-jitter, jitter, (int(interior.sum()), 2)) * (2.0 / (n - 1))
    return P


def _mesh(V, F):
    return np.ascontiguousarray(V, dtype=np.float64), np.ascontiguousarray(F, dtype=np.int64)


def open_patch():
    """A jittered grid on the paraboloid ``z = (x^2 + y^2) / 2``: an open patch with a boundary.

    Awkward because of its boundary: boundary vertices have incomplete fans
    (angle defect ``pi - sum`` instead of ``2 pi - sum``, one-sided
    neighbourhoods, rings cut short), and the jitter makes every interior fan
    irregular. Normals point towards ``+z``.

    Returns
    -------
    V : (81, 3) float64 ndarray
    F : (128, 3) int64 ndarray

    Examples
    --------
    >>> import curvlib
    >>> from curvlib.testing.meshes import open_patch
    >>> V, F = open_patch()
    >>> V.shape, F.shape, int(curvlib.boundary_vertices(F, len(V)).sum())
    ((81, 3), (128, 3), 32)
    """
    rng = np.random.default_rng(1)
    P = _grid(9, rng, 0.25)
    V = np.column_stack([P, 0.5 * (P ** 2).sum(axis=1)])
    return _mesh(V, grid_faces(9, 9, periodic_u=False, periodic_v=False))


def obtuse():
    """A sheared grid on the elliptic bowl ``z = (x^2 + 2 y^2) / 4`` in which every triangle is obtuse.

    Awkward because of its obtuse angles (about 137 degrees): cotangent
    weights go negative, Voronoi areas must switch to the mixed-area rule, and
    the circumcentre of every face lies outside it.

    Returns
    -------
    V : (64, 3) float64 ndarray
    F : (98, 3) int64 ndarray

    Examples
    --------
    >>> import numpy as np, curvlib
    >>> from curvlib.testing.meshes import obtuse
    >>> V, F = obtuse()
    >>> A = curvlib.internal_angles(V, F)
    >>> bool((A.max(axis=1) > np.pi / 2).all()), bool(A.max() > np.radians(130))
    (True, True)
    """
    i, j = np.meshgrid(np.arange(8.0), np.arange(8.0), indexing="ij")
    x = (i + 0.7 * j).ravel() / 8.0 - 0.7
    y = 0.6 * j.ravel() / 8.0 - 0.25
    V = np.column_stack([x, y, 0.25 * (x ** 2 + 2 * y ** 2)])
    return _mesh(V, grid_faces(8, 8, periodic_u=False, periodic_v=False))


def degenerate_face():
    """A grid on the cylinder ``z = y^2 / 2`` with one exactly zero-area face.

    An interior grid edge ``a-b`` (along x, where z does not vary) is split at
    its midpoint ``m``: the face above it becomes two faces through ``m``, and
    the flat triangle ``(a, b, m)`` fills the gap, so the mesh stays a
    consistently oriented manifold. The coordinates are exact binary
    fractions, so the cross product of that face is exactly zero.

    Awkward because of the zero-area face (last row of `F`): its normal, its
    angles' cotangents and any fit through it are undefined, and a kernel must
    skip it exactly as the reference does rather than produce NaN.

    Returns
    -------
    V : (82, 3) float64 ndarray
    F : (130, 3) int64 ndarray

    Examples
    --------
    >>> import numpy as np
    >>> from curvlib.testing.meshes import degenerate_face
    >>> V, F = degenerate_face()
    >>> p0, p1, p2 = V[F[-1]]
    >>> np.cross(p1 - p0, p2 - p0).tolist()
    [0.0, 0.0, 0.0]
    """
    n = 9
    x, y = np.meshgrid(np.arange(n) / 8.0, np.arange(n) / 8.0, indexing="ij")
    V = np.column_stack([x.ravel(), y.ravel(), 0.5 * y.ravel() ** 2])
    F = grid_faces(n, n, periodic_u=False, periodic_v=False)
    a, b, c = 4 * n + 4, 5 * n + 4, 5 * n + 5  # the face (a, b, c) of grid cell (4, 4): edge a-b along x
    k = int(np.flatnonzero((F == [a, b, c]).all(axis=1))[0])
    m = len(V)
    V = np.vstack([V, 0.5 * (V[a] + V[b])])
    F = np.vstack([np.delete(F, k, axis=0), [[a, m, c], [m, b, c], [a, b, m]]])
    return _mesh(V, F)


def unreferenced_vertex():
    """A curved grid whose vertex 20, in the middle of the numbering, belongs to no face.

    Awkward because per-vertex outputs must keep their length and give that
    vertex NaN (or 0 for sums): kernels that scatter by face index, renumber
    vertices, or take a mean over all vertices go wrong on it. It sits inside
    the bounding box of the others, so scale-relative tolerances are the same
    with or without it.

    Returns
    -------
    V : (50, 3) float64 ndarray
    F : (72, 3) int64 ndarray

    Examples
    --------
    >>> import numpy as np
    >>> from curvlib.testing.meshes import unreferenced_vertex
    >>> V, F = unreferenced_vertex()
    >>> np.setdiff1d(np.arange(len(V)), F).tolist()
    [20]
    """
    rng = np.random.default_rng(2)
    P = _grid(7, rng, 0.2)
    V = np.column_stack([P, 0.3 * P[:, 0] ** 2 + 0.2 * P[:, 1] ** 2 + 0.1 * P[:, 0] * P[:, 1]])
    F = grid_faces(7, 7, periodic_u=False, periodic_v=False)
    F = np.where(F >= 20, F + 1, F)
    V = np.insert(V, 20, [0.1, -0.2, 0.3], axis=0)
    return _mesh(V, F)


def tiny():
    """:func:`open_patch` scaled by ``1e-8``.

    Awkward because absolute tolerances fail: squared edge lengths are about
    ``1e-18``, areas squared about ``1e-36``, and curvatures about ``1e8``.
    Every test must be relative to the mesh's own scale.

    Returns
    -------
    V : (81, 3) float64 ndarray
    F : (128, 3) int64 ndarray

    Examples
    --------
    >>> import numpy as np
    >>> from curvlib.testing.meshes import tiny
    >>> V, F = tiny()
    >>> bool(np.ptp(V, axis=0).max() < 1e-7)
    True
    """
    V, F = open_patch()
    return 1e-8 * V, F


def huge():
    """:func:`closed` (a jittered sphere) scaled by ``1e8``.

    Awkward for the same reason as :func:`tiny`, the other way round: squared
    lengths are about ``1e16``, so ``1 + l^2`` or an absolute ``1e-12`` loses
    everything; curvatures are about ``1e-8``.

    Returns
    -------
    V : (162, 3) float64 ndarray
    F : (320, 3) int64 ndarray

    Examples
    --------
    >>> import numpy as np
    >>> from curvlib.testing.meshes import huge
    >>> V, F = huge()
    >>> bool(np.linalg.norm(V, axis=1).min() > 8e7)
    True
    """
    V, F = closed()
    return 1e8 * V, F


def saddle():
    """A jittered grid on the saddle ``z = (x^2 - y^2) / 2``: negative Gaussian curvature.

    Awkward because the principal curvatures have opposite signs (``kmin < 0 <
    kmax``) and H is near zero at the centre: sign and ordering mistakes
    (``kmin``/``kmax`` swapped, ``|H|`` instead of ``H``) that a sphere hides
    show up here.

    Returns
    -------
    V : (81, 3) float64 ndarray
    F : (128, 3) int64 ndarray

    Examples
    --------
    >>> import numpy as np, curvlib
    >>> from curvlib.testing.meshes import saddle
    >>> V, F = saddle()
    >>> interior = ~curvlib.boundary_vertices(F, len(V))
    >>> bool((curvlib.angle_defect(V, F)[interior] < 0).all())
    True
    """
    rng = np.random.default_rng(3)
    P = _grid(9, rng, 0.2)
    V = np.column_stack([P, 0.5 * (P[:, 0] ** 2 - P[:, 1] ** 2)])
    return _mesh(V, grid_faces(9, 9, periodic_u=False, periodic_v=False))


def nonconvex_fans():
    """A star-shaped disk: vertex 0's fan has a non-convex link, as do its ring's fans.

    Vertex 0 is surrounded by a ring of 12 vertices alternately at radius 1
    and 0.4 (a star polygon), and that ring by a circle of 12 vertices at
    radius 1.8; the surface is the bump ``z = 0.3 (1 - r^2 / 4)``. The one-ring
    of vertex 0, and of every inner ring vertex, is a non-convex polygon seen
    from above; every triangle is still positively oriented.

    Awkward because kernels that assume convex fans (projected-angle sums,
    neighbour sorting by angle, fits conditioned on well-spread neighbours)
    break on it, and the long thin triangles between the rings are far from
    equilateral.

    Returns
    -------
    V : (25, 3) float64 ndarray
    F : (36, 3) int64 ndarray

    Examples
    --------
    >>> import numpy as np
    >>> from curvlib.testing.meshes import nonconvex_fans
    >>> V, F = nonconvex_fans()
    >>> ring = V[1:13, :2]                       # the link of vertex 0, in order
    >>> d = np.roll(ring, -1, axis=0) - ring     # its edges; turn = z of (edge i) x (edge i+1)
    >>> turn = d[:, 0] * np.roll(d[:, 1], -1) - d[:, 1] * np.roll(d[:, 0], -1)
    >>> bool((turn < 0).any() and (turn > 0).any())   # it turns both ways: not convex
    True
    """
    k = 12
    t = 2 * np.pi * np.arange(k) / k
    r = np.where(np.arange(k) % 2 == 0, 1.0, 0.4)
    inner = np.column_stack([r * np.cos(t), r * np.sin(t)])
    outer = 1.8 * np.column_stack([np.cos(t), np.sin(t)])
    P = np.vstack([[0.0, 0.0], inner, outer])
    V = np.column_stack([P, 0.3 * (1 - (P ** 2).sum(axis=1) / 4)])
    i = np.arange(k)
    a, a1 = 1 + i, 1 + (i + 1) % k
    b, b1 = 1 + k + i, 1 + k + (i + 1) % k
    F = np.concatenate([np.stack([np.zeros(k, int), a, a1], 1), np.stack([a, b, b1], 1), np.stack([a, b1, a1], 1)])
    return _mesh(V, F)


def closed():
    """An icosphere (level 2) with radial and tangential jitter: a closed, irregular surface.

    Awkward because it has no boundary (every code path for interior
    vertices, with valence 5 and 6 and irregular angles) and because outward
    orientation matters: on it, ``H > 0`` everywhere is the convention's
    check.

    Returns
    -------
    V : (162, 3) float64 ndarray
    F : (320, 3) int64 ndarray

    Examples
    --------
    >>> import curvlib
    >>> from curvlib.testing.meshes import closed
    >>> V, F = closed()
    >>> curvlib.euler_characteristic(V, F), len(curvlib.boundary_loops(F))
    (2, 0)
    """
    rng = np.random.default_rng(4)
    s = icosphere(2)
    V = s.V * (1 + 0.08 * rng.uniform(-1, 1, (len(s.V), 1))) + 0.02 * rng.uniform(-1, 1, s.V.shape)
    return _mesh(V, s.F)


def many_faces():
    """A jittered torus with 3648 faces: enough that small block sizes make many blocks.

    Awkward because of its size, for blocked kernels: with a block of 64
    faces there are 57 blocks, the last one partial, and per-vertex sums
    gather contributions from several blocks. The torus also mixes positive
    (outside) and negative (inside) Gaussian curvature, on a closed surface
    of genus 1.

    Returns
    -------
    V : (1824, 3) float64 ndarray
    F : (3648, 3) int64 ndarray

    Examples
    --------
    >>> import curvlib
    >>> from curvlib.testing.meshes import many_faces
    >>> V, F = many_faces()
    >>> len(F), curvlib.euler_characteristic(V, F)
    (3648, 0)
    """
    rng = np.random.default_rng(5)
    t = torus(1.0, 0.4, 48)
    V = t.V + 0.004 * rng.uniform(-1, 1, t.V.shape)
    return _mesh(V, t.F)


def awkward():
    """All the awkward meshes, by name: ``{name: (V, F)}``, fresh arrays on every call.

    Returns
    -------
    dict of str to (ndarray, ndarray)
        :func:`open_patch`, :func:`obtuse`, :func:`degenerate_face`,
        :func:`unreferenced_vertex`, :func:`tiny`, :func:`huge`,
        :func:`saddle`, :func:`nonconvex_fans`, :func:`closed` and
        :func:`many_faces`, each under its function's name.

    Examples
    --------
    >>> import curvlib
    >>> from curvlib.testing.meshes import awkward
    >>> for name, (V, F) in awkward().items():
    ...     V, F = curvlib.check_mesh(V, F)         # every one is a valid mesh
    >>> len(awkward())
    10
    """
    return {f.__name__: f() for f in (open_patch, obtuse, degenerate_face, unreferenced_vertex, tiny, huge,
                                       saddle, nonconvex_fans, closed, many_faces)}
