"""Edge lengths per face corner."""

import numpy as np

from .check_mesh import check_mesh, _mesh_arg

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
    V, F = check_mesh(*_mesh_arg(V, F))
    return _edge_lengths(V, F, squared)


def _edge_lengths(V, F, squared=False):
    """:func:`edge_lengths` of a checked mesh."""
    P = V[F]
    d = np.roll(P, -2, axis=1) - np.roll(P, -1, axis=1)
    l_sq = np.einsum("fij,fij->fi", d, d)
    return l_sq if squared else np.sqrt(l_sq)
