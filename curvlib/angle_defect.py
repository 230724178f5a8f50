"""The angle defect: integrated Gaussian curvature of (5.17)."""

import numpy as np

from ._cotan_kh import cotan_kh
from .boundary_vertices import boundary_vertices
from .check_mesh import MeshError, check_mesh
from ._validate import mesh_arg
from .internal_angles import internal_angles_intrinsic

__all__ = ["angle_defect", "angle_defect_intrinsic"]


def _defect(theta, F, n, boundary=None):
    total = np.bincount(F.ravel(), weights=theta.ravel(), minlength=n)
    defect = 2.0 * np.pi - total
    referenced = np.bincount(F.ravel(), minlength=n) > 0
    defect[(boundary_vertices(F, n) if boundary is None else boundary) | ~referenced] = 0.0
    return defect


def angle_defect(V, F=None):
    """Angle defect ``2 pi - sum(theta)`` at every vertex (integrated Gaussian curvature).

    This is the structure-preserving discrete Gaussian curvature of §5.7.2,
    equation (5.17): the integral of K over the vertex's dual cell. It is
    dimensionless (an angle, in radians) and intrinsic: it depends only on
    edge lengths (see :func:`angle_defect_intrinsic`). Positive at convex
    (cone-like) vertices, negative at saddles, independent of orientation.

    Boundary vertices get 0: their one-ring does not close, and their turning
    angle ``pi - sum(theta)`` is returned by
    :func:`boundary_geodesic_curvature` instead. With that split, discrete
    Gauss--Bonnet holds exactly (to rounding) on every edge-manifold mesh::

        angle_defect(V, F).sum() + boundary_geodesic_curvature(V, F).sum()
            == 2 * pi * euler_characteristic(V, F)

    Vertices referenced by no face get 0: the defect is an integral over
    the vertex's dual cell, which is empty there (vertex area 0), so the
    sum above needs no special case. The pointwise
    :func:`gaussian_curvature` (defect / area) is NaN there instead, as
    every pointwise curvature of curvlib at an unreferenced vertex.

    Parameters
    ----------
    V : (n, 3) float array
        Vertex positions.
    F : (m, 3) int array
        Triangles.
        Omit it to pass a mesh object (trimesh, PyVista) as `V`.

    Returns
    -------
    defect : (n,) float ndarray
        One entry per input vertex, in radians.

    See Also
    --------
    gaussian_curvature : pointwise K = defect / vertex area.
    angle_defect_intrinsic : the same from squared edge lengths.

    References
    ----------
    .. [1] Chapter 5, §5.7.2, equation (5.17).

    Examples
    --------
    The corner of a cube has three right angles, so its defect is pi/2:

    >>> import numpy as np, curvlib
    >>> V = np.array([[0., 0, 0], [1, 0, 0], [0, 1, 0], [0, 0, 1]])
    >>> F = [[0, 2, 1], [0, 3, 2], [0, 1, 3], [1, 2, 3]]   # a tetrahedron on a cube corner
    >>> float(curvlib.angle_defect(V, F)[0] / (np.pi / 2))
    1.0
    >>> float(curvlib.angle_defect(V, F).sum() / (4 * np.pi))   # Gauss-Bonnet, chi = 2
    1.0
    """
    V, F = check_mesh(*mesh_arg(V, F))
    return cotan_kh(V, F, h=None, integrated=True)[0]


def angle_defect_intrinsic(l_sq, F, n=None):
    """Angle defect from squared edge lengths only (no positions).

    The intrinsic core of :func:`angle_defect`: an isometric deformation (one
    that keeps every edge length) keeps every angle defect, which is the
    discrete Theorema Egregium.

    Parameters
    ----------
    l_sq : (m, 3) float array
        Squared length of the edge opposite each corner, as returned by
        ``edge_lengths(V, F, squared=True)``.
    F : (m, 3) int array
        Triangles.
    n : int, optional
        Number of vertices; default ``F.max() + 1``.

    Returns
    -------
    defect : (n,) float ndarray
        As in :func:`angle_defect`.

    Examples
    --------
    Six equilateral triangles around a vertex lie flat: defect 0.

    >>> import numpy as np, curvlib
    >>> F = np.array([[0, i, i % 6 + 1] for i in range(1, 7)])
    >>> l_sq = np.ones((6, 3))
    >>> bool(abs(curvlib.angle_defect_intrinsic(l_sq, F)[0]) < 1e-12)
    True
    """
    F = np.asarray(F)
    if F.ndim != 2 or F.shape[1] != 3 or not np.issubdtype(F.dtype, np.integer):
        raise MeshError(f"F must be an (m, 3) integer array; got shape {F.shape} and dtype {F.dtype}")
    F = F.astype(np.int64)
    l_sq = np.asarray(l_sq, dtype=np.float64)
    if l_sq.shape != F.shape:
        raise MeshError(f"l_sq must have the shape of F, {F.shape}; got {l_sq.shape}")
    n = int(F.max()) + 1 if n is None else int(n)
    if F.min() < 0 or F.max() >= n:
        raise MeshError(f"F has vertex indices outside 0..{n - 1}")
    return _defect(internal_angles_intrinsic(l_sq), F, n)
