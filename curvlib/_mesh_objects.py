"""Mesh objects and polygon lists to triangle arrays (private toolkit).

The conversion behind :func:`curvlib.as_mesh` and the ``f(mesh)`` form of
every curvature function: ``mesh_arrays(obj)`` triangulates, welds and cleans
as as_mesh documents and returns ``(V, F)`` for the caller's one
:func:`curvlib.check_mesh` (a path is read, and checked, by
:func:`curvlib.read_mesh`).
"""

import os
import warnings

import numpy as np

from ._polygons import drop_repeated_corners, triangulate_polygons
from ._validate import MeshError, check_vertices
from ._warnings import MeshWarning

__all__ = ["mesh_arrays"]


def mesh_arrays(obj, merge=None):
    """``(V, F)`` triangles of a ``(V, F)`` pair, a mesh object or a path, as :func:`curvlib.as_mesh` (unchecked)."""
    if isinstance(obj, (str, os.PathLike)):
        from .read_mesh import read_mesh

        return read_mesh(obj, merge=True if merge is None else merge)
    cls = type(obj)
    if cls.__module__.split(".")[0] == "pyvista" and any(c.__name__ == "PolyData" for c in cls.__mro__):
        return _from_pyvista(obj, True if merge is None else merge)
    if hasattr(obj, "vertices") and hasattr(obj, "faces"):
        return _from_polygons(np.asarray(obj.vertices), obj.faces, type(obj).__name__,
                              clean=True, merge=True if merge is None else merge)
    if isinstance(obj, (tuple, list)) and len(obj) == 2:
        return _from_polygons(obj[0], obj[1], "(V, F)", clean=False, merge=bool(merge))
    raise MeshError(f"cannot make a mesh from a {cls.__module__}.{cls.__qualname__}; "
                    "pass (V, F), a trimesh.Trimesh, a pyvista.PolyData or a file path")


def _from_polygons(V, F, what, clean, merge):
    """Polygons (an (m, k) array or a list of index sequences) to triangles (for check_mesh)."""
    try:
        arr = np.asarray(F)
    except ValueError:
        arr = None  # ragged: polygons of different sizes
    if arr is not None and arr.dtype != object and arr.ndim == 2 and arr.shape[1] > 3 and np.issubdtype(arr.dtype, np.integer):
        flat, counts = arr.ravel(), np.full(len(arr), arr.shape[1])
    elif arr is None or arr.dtype == object or (arr.ndim == 2 and arr.shape[1] > 3):
        polys = [np.asarray(p).ravel() for p in F]
        counts = np.array([len(p) for p in polys], dtype=np.int64)
        small = np.flatnonzero(counts < 3)
        if small.size:
            raise MeshError(f"{what}: polygon {int(small[0])} has {int(counts[small[0]])} corners; a face needs at least 3")
        flat = np.concatenate(polys) if polys else np.zeros(0)
        if not np.issubdtype(flat.dtype, np.integer):
            raise MeshError(f"{what}: polygons must hold integer vertex indices; got dtype {flat.dtype}")
    else:
        return _clean_triangles(V, F, what, clean, merge) if (clean or merge) else (V, F)
    V = check_vertices(V)
    flat = np.asarray(flat, dtype=np.int64)
    bad = np.flatnonzero((flat < 0) | (flat >= len(V)))
    if bad.size:
        k = int(np.searchsorted(np.cumsum(counts), bad[0], side="right"))
        i = int(flat[bad[0]])
        raise MeshError(f"{what}: F has negative vertex indices (polygon {k})" if i < 0 else
                        f"{what}: F references vertex {i} (polygon {k}), but V has only {len(V)} vertices "
                        f"(valid indices 0..{len(V) - 1})")
    return _finish(V, flat, counts, what, clean, merge)


def _clean_triangles(V, F, what, clean, merge):
    arr = np.asarray(F)
    if arr.ndim != 2 or arr.shape[1] != 3 or not np.issubdtype(arr.dtype, np.integer) or arr.size == 0:
        return V, F   # check_mesh's message
    V = check_vertices(V)
    if arr.min() < 0 or arr.max() >= len(V):
        return V, arr
    return _finish(V, arr.ravel().astype(np.int64), np.full(len(arr), 3), what, clean, merge)


def _finish(V, flat, counts, what, clean, merge):
    """Weld (`merge`), drop faces repeating a vertex with a warning (`clean`), triangulate."""
    if merge:
        from ._welding import exact_groups, renumber

        vmap, keep = renumber(exact_groups(V)[0])
        if len(keep) < len(V):
            V, flat = V[keep], vmap[flat]
    if clean:
        flat, counts2, kept, shortened = drop_repeated_corners(flat, counts)
        dropped = len(counts) - len(kept)
        if dropped:
            lost = np.ones(len(counts), bool)
            lost[kept] = False
            faces = "faces that list" if dropped > 1 else "face that lists"
            warnings.warn(f"{what}: dropped {dropped} {faces} a vertex twice "
                          f"(the first: face {int(np.flatnonzero(lost)[0])})", MeshWarning, stacklevel=5)
        counts = counts2
    T, _ = triangulate_polygons(V, flat, counts)
    return V, T


def _from_pyvista(mesh, merge):
    if mesh.n_points == 0:
        raise MeshError("pyvista.PolyData: the mesh has no points")
    faces = np.asarray(mesh.faces)
    if faces.size == 0:
        raise MeshError("pyvista.PolyData: the mesh has no polygon cells (only points or lines?)")
    if mesh.is_all_triangles:
        flat, counts = faces.reshape(-1, 4)[:, 1:].ravel(), np.full(len(faces) // 4, 3)
    else:  # mixed polygons: VTK's connectivity and offsets arrays (pyvista imports vtk already)
        from vtkmodules.util.numpy_support import vtk_to_numpy

        polys = mesh.GetPolys()
        flat = vtk_to_numpy(polys.GetConnectivityArray())
        counts = np.diff(vtk_to_numpy(polys.GetOffsetsArray()))
    return _finish(check_vertices(np.asarray(mesh.points, dtype=np.float64)), np.asarray(flat, np.int64),
                   np.asarray(counts, np.int64), "pyvista.PolyData", True, merge)
