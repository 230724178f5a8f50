"""Corner angles of triangles, from positions or from edge lengths alone."""

import numpy as np

from ._angles import corner_angles
from ._corners import corners
from ._heron import heron_area
from .check_mesh import MeshError, check_mesh
from ._validate import mesh_arg

__all__ = ["internal_angles", "internal_angles_intrinsic"]


def internal_angles(V, F=None):
    """Interior angle at every corner of every triangle, in radians.

    Computed as ``atan2(|a x b|, a . b)`` from the two edge vectors at the
    corner, which stays accurate near 0 and pi (``arccos`` of a dot product
    does not). The three angles of a triangle sum to pi up to rounding. A
    zero-length edge gives angle 0 at its end points (finite, no NaN).

    Parameters
    ----------
    V : (n, 3) float array
        Vertex positions.
    F : (m, 3) int array
        Triangles.
        Omit it to pass a mesh object (trimesh, PyVista) as `V`.

    Returns
    -------
    theta : (m, 3) float ndarray
        ``theta[f, i]`` is the angle of face `f` at vertex ``F[f, i]``.

    See Also
    --------
    internal_angles_intrinsic : the same angles from squared edge lengths.

    Examples
    --------
    >>> import numpy as np, curvlib
    >>> V = np.array([[0., 0, 0], [1, 0, 0], [0, 1, 0]])
    >>> np.degrees(curvlib.internal_angles(V, [[0, 1, 2]])).round(6)
    array([[90., 45., 45.]])
    """
    V, F = check_mesh(*mesh_arg(V, F))
    return corner_angles(corners(V, F)).T.copy()


def internal_angles_intrinsic(l_sq):
    """Interior angles of triangles given only their squared edge lengths.

    The intrinsic core of :func:`internal_angles`: no positions are needed, so
    anything built on it (angle defect, cotangent weights) depends only on the
    metric, which is the Theorema Egregium in code. The angle opposite the side
    of squared length ``a2`` is ``atan2(4 A, b2 + c2 - a2)`` with the area
    ``A`` from Kahan's stable form of Heron's formula.

    Parameters
    ----------
    l_sq : (m, 3) float array
        ``l_sq[f, i]`` is the squared length of the edge of face `f` opposite
        its corner `i` (as returned by ``edge_lengths(V, F, squared=True)``).

    Returns
    -------
    theta : (m, 3) float ndarray
        Corner angles in radians.

    Raises
    ------
    MeshError
        If `l_sq` has the wrong shape, holds negative or non-finite values, or
        violates the triangle inequality (names the faces).

    Examples
    --------
    >>> import numpy as np, curvlib
    >>> theta = curvlib.internal_angles_intrinsic([[25., 16., 9.]])  # a 3-4-5 triangle
    >>> np.degrees(theta).round(4)
    array([[90.    , 53.1301, 36.8699]])
    """
    l_sq = np.asarray(l_sq, dtype=np.float64)
    if l_sq.ndim != 2 or l_sq.shape[1] != 3:
        raise MeshError(f"l_sq must have shape (m, 3); got shape {l_sq.shape}")
    if not np.isfinite(l_sq).all() or (l_sq < 0).any():
        bad = np.flatnonzero(~np.isfinite(l_sq).all(axis=1) | (l_sq < 0).any(axis=1))
        raise MeshError(f"l_sq must hold finite non-negative squared lengths; faces {bad[:5].tolist()} do not")
    area4 = 4.0 * heron_area(np.sqrt(l_sq))
    # corner i: adj = x + y - z with z = l_sq[:, i] (opposite side), x, y the other two.
    # Subtract z from the larger of x, y first: when that difference cancels it is
    # exact (Sterbenz), so a needle's near-right angles keep their O(eps) accuracy
    # ((x + y) - z would round the small side away and break the sum pi).
    x, y = np.roll(l_sq, -1, axis=1), np.roll(l_sq, -2, axis=1)
    adj = (np.maximum(x, y) - l_sq) + np.minimum(x, y)
    return np.arctan2(area4[:, None], adj)
