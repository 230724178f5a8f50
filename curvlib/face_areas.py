"""Triangle areas."""

from ._face_measures import areas
from ._validate import mesh_arg
from .check_mesh import check_mesh

__all__ = ["face_areas"]


def face_areas(V, F=None):
    """Area of every triangle, ``|(v1 - v0) x (v2 - v0)| / 2``.

    Parameters
    ----------
    V : (n, 3) float array
        Vertex positions.
    F : (m, 3) int array
        Triangles.
        Omit it to pass a mesh object (trimesh, PyVista) as `V`.

    Returns
    -------
    A : (m,) float ndarray
        Non-negative areas (0 for degenerate faces). Units: length squared.

    Examples
    --------
    >>> import numpy as np, curvlib
    >>> V = np.array([[0., 0, 0], [2, 0, 0], [0, 3, 0]])
    >>> curvlib.face_areas(V, [[0, 1, 2]])
    array([3.])
    """
    V, F = check_mesh(*mesh_arg(V, F))
    return areas(V, F)

