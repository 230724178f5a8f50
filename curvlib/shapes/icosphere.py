"""Subdivided icosahedron projected onto a sphere."""

import numpy as np

from ._exact_mesh import ExactMesh
from ._params import check_positive
from ._subdivide import subdivide

__all__ = ["icosphere"]


def _icosahedron():
    t = (1.0 + 5.0 ** 0.5) / 2.0
    V = np.array(
        [[-1, t, 0], [1, t, 0], [-1, -t, 0], [1, -t, 0], [0, -1, t], [0, 1, t],
         [0, -1, -t], [0, 1, -t], [t, 0, -1], [t, 0, 1], [-t, 0, -1], [-t, 0, 1]],
        dtype=float,
    )
    F = np.array(
        [[0, 11, 5], [0, 5, 1], [0, 1, 7], [0, 7, 10], [0, 10, 11], [1, 5, 9], [5, 11, 4],
         [11, 10, 2], [10, 7, 6], [7, 1, 8], [3, 9, 4], [3, 4, 2], [3, 2, 6], [3, 6, 8],
         [3, 8, 9], [4, 9, 5], [2, 4, 11], [6, 2, 10], [8, 6, 7], [9, 8, 1]],
        dtype=np.int64,
    )
    return V / np.linalg.norm(V, axis=1, keepdims=True), F


def icosphere(level=3, radius=1.0):
    """Sphere mesh made by subdividing an icosahedron `level` times.

    Vertices lie exactly on the sphere (up to rounding); triangles are
    oriented outward and nearly equilateral. ``10 * 4**level + 2``
    vertices; 12 of them have valence 5, the rest valence 6.

    Parameters
    ----------
    level : int, optional
        Number of 1-to-4 subdivisions, 0 to 9.
    radius : float, optional
        Sphere radius (positive).

    Returns
    -------
    ExactMesh
        With ``K = 1/R^2``, ``H = kmin = kmax = 1/R`` and outward normals; the
        principal directions are NaN (every point of a sphere is umbilic).

    Examples
    --------
    >>> import curvlib
    >>> s = curvlib.shapes.icosphere(2, radius=3.0)
    >>> len(s.V), len(s.F), float(s.H[0]), float(s.K[0])
    (162, 320, 0.3333333333333333, 0.1111111111111111)
    """
    level, radius = _check_level(level), check_positive(radius, "radius")
    V, F = _icosahedron()
    for _ in range(level):
        V, F = subdivide(V, F)
        V /= np.linalg.norm(V, axis=1, keepdims=True)
    n = len(V)
    N = V.copy()
    one = np.ones(n)
    nan3 = np.full((n, 3), np.nan)
    return ExactMesh(radius * V, F, one / radius**2, one / radius, one / radius, one / radius,
                     N, nan3, nan3.copy(), name=f"icosphere(level={level}, radius={radius:g})")


def _check_level(level):
    from ..check_mesh import MeshError

    if not isinstance(level, (int, np.integer)) or isinstance(level, bool) or not 0 <= level <= 9:
        raise MeshError(f"level must be an integer from 0 to 9; got {level!r}")
    return int(level)
