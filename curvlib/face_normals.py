"""Unit normals of triangles."""

from ._corners import corners
from ._face_measures import normals
from ._validate import mesh_arg
from .check_mesh import check_mesh

__all__ = ["face_normals"]


def face_normals(V, F=None):
    """Unit normal of every triangle, ``normalize((v1 - v0) x (v2 - v0))``.

    The right-hand normal: counter-clockwise seen from outside points outward
    (curvlib's convention). Flipping a face (swapping two of its vertices)
    negates its normal.

    Degenerate faces (zero area up to the relative tolerance of
    :mod:`curvlib._tol`, including faces with a zero-length edge) have no
    normal: they get the zero vector ``(0, 0, 0)``, never NaN.

    Parameters
    ----------
    V : (n, 3) float array
        Vertex positions.
    F : (m, 3) int array
        Triangles.
        Omit it to pass a mesh object (trimesh, PyVista) as `V`.

    Returns
    -------
    N : (m, 3) float ndarray
        Unit normals (rows of norm 1), or zero rows for degenerate faces.

    See Also
    --------
    vertex_normals : normals at the vertices.

    Examples
    --------
    >>> import numpy as np, curvlib
    >>> V = np.array([[0., 0, 0], [2, 0, 0], [0, 3, 0], [1, 0, 0]])
    >>> curvlib.face_normals(V, [[0, 1, 2], [0, 2, 1], [0, 3, 1]])   # last one is flat
    array([[ 0.,  0.,  1.],
           [ 0.,  0., -1.],
           [ 0.,  0.,  0.]])
    """
    V, F = check_mesh(*mesh_arg(V, F))
    return normals(corners(V, F))

