"""Edge lengths per face corner."""

from ._face_measures import opposite_lengths
from ._validate import mesh_arg
from .check_mesh import check_mesh

__all__ = ["edge_lengths"]


def edge_lengths(V, F=None, *, squared=False):
    """Length of the edge opposite each corner of each triangle.

    Parameters
    ----------
    V : (n, 3) float array
        Vertex positions.
    F : (m, 3) int array
        Triangles.
        Omit it to pass a mesh object (trimesh, PyVista) as `V`.
    squared : bool, optional
        Return squared lengths (the input of curvlib's intrinsic functions,
        such as :func:`curvlib.angle_defect_intrinsic`).

    Returns
    -------
    l : (m, 3) float ndarray
        ``l[f, i]`` is the length (or squared length) of the edge of face `f`
        opposite its corner `i`, i.e. of ``V[F[f, i+1]] - V[F[f, i+2]]``.

    Examples
    --------
    >>> import numpy as np, curvlib
    >>> V = np.array([[0., 0, 0], [3, 0, 0], [0, 4, 0]])
    >>> curvlib.edge_lengths(V, [[0, 1, 2]])
    array([[5., 4., 3.]])
    """
    V, F = check_mesh(*mesh_arg(V, F))
    return opposite_lengths(V, F, squared)

