"""Turn common mesh objects into validated (V, F) arrays."""

import os

import numpy as np

from ._polygons import fan_triangulate
from .check_mesh import MeshError, check_mesh

__all__ = ["as_mesh"]


def as_mesh(obj):
    """``(V, F)`` arrays from a tuple, a trimesh/pyvista mesh, or a file path.

    Accepted:

    - a ``(V, F)`` pair: `F` may hold triangles, an (m, k) array of
      k-gons, or a list of polygons of any sizes; polygons are
      fan-triangulated (``[a, b, c, d] -> [a, b, c], [a, c, d]``), keeping
      their orientation;
    - an object with ``.vertices`` and ``.faces`` (``trimesh.Trimesh`` and
      similar);
    - a ``pyvista.PolyData`` (recognised by its type, so pyvista is never
      imported here): its polygon cells are triangulated; vertices and lines
      are ignored;
    - a path (str or os.PathLike): read with :func:`read_mesh`.

    Parameters
    ----------
    obj : tuple, mesh object or path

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

    Examples
    --------
    >>> import numpy as np, curvlib
    >>> V = np.array([[0., 0, 0], [1, 0, 0], [1, 1, 0], [0, 1, 0]])
    >>> V2, F = curvlib.as_mesh((V, [[0, 1, 2, 3]]))      # a quad
    >>> F.tolist()
    [[0, 1, 2], [0, 2, 3]]
    """
    if isinstance(obj, (str, os.PathLike)):
        from .read_mesh import read_mesh

        return read_mesh(obj)
    cls = type(obj)
    if cls.__module__.split(".")[0] == "pyvista" and any(c.__name__ == "PolyData" for c in cls.__mro__):
        return _from_pyvista(obj)
    if hasattr(obj, "vertices") and hasattr(obj, "faces"):
        return _from_polygons(np.asarray(obj.vertices), obj.faces, type(obj).__name__)
    if isinstance(obj, (tuple, list)) and len(obj) == 2:
        return _from_polygons(obj[0], obj[1], "(V, F)")
    raise MeshError(f"cannot make a mesh from a {cls.__module__}.{cls.__qualname__}; "
                    "pass (V, F), a trimesh.Trimesh, a pyvista.PolyData or a file path")


def _from_polygons(V, F, what):
    try:
        arr = np.asarray(F)
    except ValueError:
        arr = None  # ragged: polygons of different sizes
    if arr is not None and arr.dtype != object and arr.ndim == 2 and arr.shape[1] > 3 and np.issubdtype(arr.dtype, np.integer):
        counts = np.full(len(arr), arr.shape[1])
        F, _ = fan_triangulate(arr.ravel(), counts)
    elif arr is None or arr.dtype == object:
        polys = [np.asarray(p).ravel() for p in F]
        counts = np.array([len(p) for p in polys], dtype=np.int64)
        small = np.flatnonzero(counts < 3)
        if small.size:
            raise MeshError(f"{what}: polygon {int(small[0])} has {int(counts[small[0]])} corners; a face needs at least 3")
        flat = np.concatenate(polys) if polys else np.zeros(0)
        if not np.issubdtype(flat.dtype, np.integer):
            raise MeshError(f"{what}: polygons must hold integer vertex indices; got dtype {flat.dtype}")
        F, _ = fan_triangulate(flat, counts)
    return check_mesh(V, F)


def _from_pyvista(mesh):
    if mesh.n_points == 0:
        raise MeshError("pyvista.PolyData: the mesh has no points")
    if not mesh.is_all_triangles:
        mesh = mesh.triangulate()
    cells = np.asarray(mesh.faces)
    if cells.size == 0:
        raise MeshError("pyvista.PolyData: the mesh has no polygon cells (only points or lines?)")
    F = cells.reshape(-1, 4)[:, 1:]
    return check_mesh(np.asarray(mesh.points, dtype=np.float64), F)
