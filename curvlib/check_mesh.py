"""Validation of triangle-mesh input shared by every curvlib function."""

from ._validate import MeshError, check_faces, check_vertices

__all__ = ["MeshError", "check_mesh"]


def check_mesh(V, F):
    """Validate a triangle mesh and return it as ``float64`` / ``int64`` arrays.

    Every public curvlib function that takes a mesh calls this first, so bad
    input fails here, once, with a message that names the problem instead of
    producing NaNs or a crash deep inside a formula.

    Parameters
    ----------
    V : (n, 3) array_like of real numbers
        Vertex positions.
    F : (m, 3) array_like of integers
        Triangles as rows of vertex indices into `V`. The orientation
        (counter-clockwise seen from outside) defines the normal.

    Returns
    -------
    V : (n, 3) float64 ndarray
        C-contiguous copy (or view) of the vertex positions.
    F : (m, 3) int64 ndarray
        C-contiguous copy (or view) of the faces.

    Raises
    ------
    MeshError
        If `V` or `F` has the wrong shape or dtype, is empty, if `V` holds NaN
        or infinite coordinates or coordinates beyond ``1e50`` in absolute
        value, or spans less than ``1e-50`` without collapsing to a point
        (float64 products of lengths would overflow or underflow), if `F` holds an index that is negative or
        not smaller than ``len(V)``, or if a face repeats a vertex (arrays
        are never altered silently: :func:`clean_mesh` drops such faces, and
        :func:`read_mesh` drops them from files with a MeshWarning).

    Notes
    -----
    Unreferenced vertices, zero-area faces, duplicate faces, non-manifold
    configurations and inconsistent orientation are *not* errors here: each
    function documents what it does with them.

    Examples
    --------
    >>> import curvlib
    >>> V, F = curvlib.check_mesh([[0, 0, 0], [1, 0, 0], [0, 1, 0]], [[0, 1, 2]])
    >>> V.dtype, F.dtype, V.shape, F.shape
    (dtype('float64'), dtype('int64'), (3, 3), (1, 3))
    """
    V = check_vertices(V)
    F = check_faces(F, len(V))
    return V, F
