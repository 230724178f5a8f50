"""Turn common mesh objects into validated (V, F) arrays."""

import os

from ._mesh_objects import mesh_arrays
from .check_mesh import check_mesh

__all__ = ["as_mesh"]


def as_mesh(obj, *, merge=None):
    """``(V, F)`` arrays from a tuple, a trimesh/pyvista mesh, or a file path.

    Accepted:

    - a ``(V, F)`` pair: `F` may hold triangles, an (m, k) array of
      k-gons, or a list of polygons of any sizes;
    - an object with ``.vertices`` and ``.faces`` (``trimesh.Trimesh`` and
      similar);
    - a ``pyvista.PolyData`` (recognised by its type, so pyvista is never
      imported here): its polygon cells are used; vertices and lines are
      ignored;
    - a path (str or os.PathLike): read with :func:`read_mesh`.

    Polygons are triangulated keeping their orientation, as by
    :func:`read_mesh`: convex ones as a fan from the first corner
    (``[a, b, c, d] -> [a, b, c], [a, c, d]``), non-convex ones so that
    every triangle's normal agrees with the polygon's.

    Meshes from other libraries and files are cleaned as :func:`read_mesh`
    cleans files: exactly coincident points are welded (PyVista splits
    points at texture seams, so ``pyvista.read("textured.obj")`` has three
    points per triangle, on which every curvature would be that of a
    boundary) and faces that list a vertex twice are dropped with a
    :class:`MeshWarning`. A ``(V, F)`` pair is your arrays: it is not
    welded unless ``merge=True``, and a face repeating a vertex is rejected
    by :func:`check_mesh` with its index (:func:`clean_mesh` drops such
    faces).

    Parameters
    ----------
    obj : tuple, mesh object or path
    merge : bool, optional
        Weld exactly coincident vertices. Default: True for mesh objects and
        paths, False for a ``(V, F)`` pair.

    Returns
    -------
    V : (n, 3) float64 ndarray
    F : (m, 3) int64 ndarray
        Validated by :func:`check_mesh`.

    Raises
    ------
    MeshError
        If `obj` is none of the above, a polygon has fewer than 3 corners,
        or :func:`check_mesh` rejects the result.

    Warns
    -----
    MeshWarning
        When faces of a mesh object that repeat a vertex are dropped.

    Examples
    --------
    >>> import numpy as np, curvlib
    >>> V = np.array([[0., 0, 0], [1, 0, 0], [1, 1, 0], [0, 1, 0]])
    >>> V2, F = curvlib.as_mesh((V, [[0, 1, 2, 3]]))      # a quad
    >>> F.tolist()
    [[0, 1, 2], [0, 2, 3]]
    >>> V = np.array([[1., 0, 0], [.2, .2, 0], [0, 1, 0], [0, 0, 0]])  # a non-convex quad
    >>> _, F = curvlib.as_mesh((V, [[0, 1, 2, 3]]))
    >>> F.tolist()      # split at the reflex corner: both triangles keep the +z normal
    [[1, 2, 3], [1, 3, 0]]
    """
    if isinstance(obj, (str, os.PathLike)):
        from .read_mesh import read_mesh

        return read_mesh(obj, merge=True if merge is None else merge)   # checked there
    return check_mesh(*mesh_arrays(obj, merge))
