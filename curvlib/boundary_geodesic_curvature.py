"""Discrete geodesic curvature (turning angle) of the boundary."""

import numpy as np

from .boundary_vertices import boundary_edge_count
from ._angles import corner_angles
from ._corners import corners
from ._validate import mesh_arg
from .check_mesh import check_mesh

__all__ = ["boundary_geodesic_curvature"]


def boundary_geodesic_curvature(V, F=None):
    """Turning angle ``pi - sum(theta)`` of the boundary at each boundary vertex.

    The discrete geodesic curvature of the boundary curve, integrated over the
    vertex (an angle, in radians): 0 where the boundary runs straight within a
    flat one-ring, positive where it turns towards the surface. It is the
    boundary term of the Gauss--Bonnet theorem with boundary (5.16), so that
    on every edge-manifold mesh, exactly up to rounding::

        angle_defect(V, F).sum() + boundary_geodesic_curvature(V, F).sum()
            == 2 * pi * euler_characteristic(V, F)

    Interior and unreferenced vertices get 0. A vertex where ``k`` boundary
    curves meet (``2k`` boundary edges, a pinch) gets ``2 pi - k pi -
    sum(theta)``, which keeps the identity above.

    Parameters
    ----------
    V : (n, 3) float array
        Vertex positions.
    F : (m, 3) int array
        Triangles.
        Omit it to pass a mesh object (trimesh, PyVista) as `V`.

    Returns
    -------
    kg : (n,) float ndarray
        One entry per input vertex.

    See Also
    --------
    angle_defect, euler_characteristic, boundary_loops

    Examples
    --------
    A flat unit square made of two triangles: the boundary turns by pi/2 at
    each corner, 2 pi in total, and chi = 1.

    >>> import numpy as np, curvlib
    >>> V = np.array([[0., 0, 0], [1, 0, 0], [1, 1, 0], [0, 1, 0]])
    >>> F = [[0, 1, 2], [0, 2, 3]]
    >>> (curvlib.boundary_geodesic_curvature(V, F) / (np.pi / 2)).round(12)
    array([1., 1., 1., 1.])
    """
    V, F = check_mesh(*mesh_arg(V, F))
    n = len(V)
    theta = np.bincount(F.ravel(), weights=corner_angles(corners(V, F)).T.ravel(), minlength=n)
    b = boundary_edge_count(F, n)
    kg = 2.0 * np.pi - 0.5 * np.pi * b - theta
    kg[b == 0] = 0.0
    return kg
