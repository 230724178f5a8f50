"""Validation of mesh input, shared by every public function (private toolkit).

:func:`curvlib.check_mesh` is ``check_vertices`` then ``check_faces``; the
connectivity-only functions call ``check_face_array``, the readers and the
repair functions (which accept what check_mesh rejects) ``check_vertices``
alone. ``mesh_arg`` resolves the ``f(mesh)`` form of every curvature
function, ``some`` and ``count`` format indices and counts for messages.
:class:`MeshError` is defined here so that these checks can raise it without
an import circle; its public home is :mod:`curvlib.check_mesh`.
"""

import numpy as np

from . import _tol

__all__ = ["MeshError", "MAX_INDEX", "check_face_array", "check_faces", "check_unsigned", "check_vertices", "count",
           "mesh_arg", "some"]


class MeshError(ValueError):
    """Raised when a mesh cannot be used; the message names what is wrong.

    A subclass of :class:`ValueError`, so ``except ValueError`` also catches it.

    Examples
    --------
    >>> import curvlib
    >>> try:
    ...     curvlib.check_mesh([[0, 0, 0]], [[0, 1, 2]])
    ... except curvlib.MeshError as err:
    ...     print(err)
    F references vertex 2 (face 0: [0, 1, 2]), but V has only 1 vertex (valid indices 0..0)
    """


MeshError.__module__ = "curvlib.check_mesh"   # where users import it from (tracebacks, pickles, docs)


def some(indices, limit=5):
    """Format a list of indices for an error message: '3, 7, 9 (and 12 more)'."""
    indices = [int(i) for i in np.asarray(indices).ravel()]
    head = ", ".join(str(i) for i in indices[:limit])
    more = len(indices) - limit
    return head + (f" (and {more} more)" if more > 0 else "")


def count(n, singular, plural=None):
    """'1 face', '3 faces', '1 vertex', '2 vertices'."""
    return f"{n} {singular if n == 1 else (plural or singular + 's')}"


def mesh_arg(V, F):
    """``(V, F)`` as given, or, with F omitted (None), the arrays of the mesh object V (as :func:`as_mesh`:
    a trimesh or PyVista mesh, a ``(V, F)`` pair, a path), so that every curvature function takes both.

    The arrays are for the caller's one ``check_mesh(*mesh_arg(V, F))``: they are not checked here."""
    if F is None:
        from ._mesh_objects import mesh_arrays

        return mesh_arrays(V)   # for the caller's check_mesh
    if not isinstance(V, (np.ndarray, list, tuple)) and (hasattr(V, "faces") or hasattr(V, "vertices")):
        raise MeshError(f"V is a {type(V).__module__}.{type(V).__name__} mesh object and F is {F!r}: with a mesh "
                        "object omit F and give the other options by keyword (e.g. kind='barycentric', weighting='max'), "
                        "not as a second positional argument")
    return V, F


def check_vertices(V):
    try:
        arr = np.asarray(V)
    except ValueError as err:  # ragged nested lists
        raise MeshError(f"V must be an (n, 3) array of coordinates; it is ragged ({err})") from None
    if arr.dtype == object or not (np.issubdtype(arr.dtype, np.integer) or np.issubdtype(arr.dtype, np.floating)):
        raise MeshError(f"V must hold real numbers; got dtype {arr.dtype}")
    if arr.size == 0 and (arr.ndim == 1 or (arr.ndim == 2 and arr.shape[1] == 3)):
        raise MeshError("V is empty: the mesh has no vertices")
    if arr.ndim != 2 or arr.shape[1] != 3:
        hint = " (2D points? append a zero z-column: np.c_[V, np.zeros(len(V))])" if arr.ndim == 2 and arr.shape[1] == 2 else ""
        raise MeshError(f"V must have shape (n, 3); got shape {arr.shape}{hint}")
    arr = np.ascontiguousarray(arr, dtype=np.float64)
    # per-coordinate extremes by 1-D reductions (an axis-0 reduction of an (n, 3) array is several
    # times slower); NaN propagates through min and max, so finite extremes mean finite coordinates
    lo = np.array([arr[:, k].min() for k in range(3)])
    hi = np.array([arr[:, k].max() for k in range(3)])
    if not (np.isfinite(lo).all() and np.isfinite(hi).all()):
        idx = np.flatnonzero(~np.isfinite(arr).all(axis=1))
        raise MeshError(f"V has non-finite (NaN or inf) coordinates at {count(len(idx), 'vertex', 'vertices')}: {some(idx)}")
    big, span = float(max(np.abs(lo).max(), np.abs(hi).max())), float((hi - lo).max())
    if big > _tol.COORDINATE_LIMIT or 0 < span < 1 / _tol.COORDINATE_LIMIT:
        what = f"coordinates up to {big:.3g}" if big > _tol.COORDINATE_LIMIT else f"a mesh spanning only {span:.3g}"
        raise MeshError(f"V has {what}: outside the range curvlib can compute with in float64 (a mesh must fit in "
                        f"+-{_tol.COORDINATE_LIMIT:.0e} and span more than {1 / _tol.COORDINATE_LIMIT:.0e}); rescale it "
                        f"(V * s scales K by 1/s^2 and H by 1/s)")
    return arr


#: Largest vertex index a face list may hold when no V says how many vertices there are.
MAX_INDEX = 2**31 - 1


def check_face_array(F, n=None):
    """Validate `F` alone (functions of the connectivity only) and return it as int64.

    As in :func:`check_mesh`: ragged lists, non-integer dtypes, shapes other
    than (m, 3) and negative indices raise :class:`MeshError`. With `n`
    (the number of vertices) indices must be below it; without, below
    ``2**31`` (a larger index cannot belong to a mesh that fits in memory).
    An empty F is allowed when `n` is None.
    """
    if n is not None:
        return check_faces(F, n)
    try:
        arr = np.asarray(F)
    except ValueError as err:
        raise MeshError(f"F must be an (m, 3) array of vertex indices; it is ragged, e.g. mixed triangles and quads ({err})") from None
    if arr.size == 0 and arr.ndim <= 2:
        return np.zeros((0, 3), dtype=np.int64)
    if arr.ndim != 2 or arr.shape[1] != 3 or arr.dtype == bool or not np.issubdtype(arr.dtype, np.integer):
        raise MeshError(f"F must be an (m, 3) integer array; got shape {arr.shape} and dtype {arr.dtype}")
    check_unsigned(arr, MAX_INDEX, "beyond the largest supported index 2**31 - 1")
    arr = np.ascontiguousarray(arr, dtype=np.int64)
    if arr.min() < 0:
        f = int(np.flatnonzero((arr < 0).any(axis=1))[0])
        raise MeshError(f"F has negative vertex indices, e.g. face {f}: {arr[f].tolist()}")
    if arr.max() > MAX_INDEX:
        f = int(np.flatnonzero((arr > MAX_INDEX).any(axis=1))[0])
        raise MeshError(f"F references vertex {int(arr[f].max())} (face {f}: {arr[f].tolist()}), "
                        f"beyond the largest supported index 2**31 - 1")
    return arr


def check_unsigned(arr, limit, why):
    """Unsigned indices above `limit` are too large (checked before the cast to int64 wraps them negative)."""
    if np.issubdtype(arr.dtype, np.unsignedinteger) and arr.size and int(arr.max()) > limit:
        high = (arr > limit).any(axis=1)
        f = int(np.flatnonzero(high)[0])
        raise MeshError(f"F references vertex {int(arr[f].max())} (face {f}: {[int(i) for i in arr[f]]}), {why}")


def check_faces(F, n):
    try:
        arr = np.asarray(F)
    except ValueError as err:
        raise MeshError(f"F must be an (m, 3) array of vertex indices; it is ragged, e.g. mixed triangles and quads ({err})") from None
    if arr.dtype == bool or not np.issubdtype(arr.dtype, np.integer):
        if arr.size == 0 and (arr.ndim == 1 or (arr.ndim == 2 and arr.shape[1] == 3)):
            raise MeshError("F is empty: the mesh has no faces")
        raise MeshError(f"F must hold integer vertex indices; got dtype {arr.dtype} (use F.astype(np.int64) if the values are whole numbers)")
    if arr.ndim != 2 or arr.shape[1] != 3:
        hint = " (quads or polygons? triangulate them first, e.g. with curvlib.as_mesh)" if arr.ndim == 2 and arr.shape[1] > 3 else ""
        raise MeshError(f"F must have shape (m, 3) (triangles); got shape {arr.shape}{hint}")
    if arr.shape[0] == 0:
        raise MeshError("F is empty: the mesh has no faces")
    check_unsigned(arr, n - 1, f"but V has only {count(n, 'vertex', 'vertices')} (valid indices 0..{n - 1})")
    arr = np.ascontiguousarray(arr, dtype=np.int64)
    # fast path: two reductions instead of per-face masks (built only for the message)
    lo, hi = int(arr.min()), int(arr.max())
    neg = (arr < 0).any(axis=1) if lo < 0 else np.zeros(0, bool)
    if neg.any():
        f = int(np.flatnonzero(neg)[0])
        raise MeshError(f"F has negative vertex indices in {count(int(neg.sum()), 'face')}, e.g. face {f}: {arr[f].tolist()} (faces {some(np.flatnonzero(neg))})")
    high = (arr >= n).any(axis=1) if hi >= n else np.zeros(0, bool)
    if high.any():
        f = int(np.flatnonzero(high)[0])
        worst = int(arr[f].max())
        raise MeshError(f"F references vertex {worst} (face {f}: {arr[f].tolist()}), but V has only {count(n, 'vertex', 'vertices')} (valid indices 0..{n - 1})")
    rep = (arr[:, 0] == arr[:, 1]) | (arr[:, 1] == arr[:, 2]) | (arr[:, 2] == arr[:, 0])
    if rep.any():
        f = int(np.flatnonzero(rep)[0])
        k = int(rep.sum())
        raise MeshError(f"{count(k, 'face')} {'repeats' if k == 1 else 'repeat'} a vertex, e.g. face {f}: {arr[f].tolist()} (faces {some(np.flatnonzero(rep))}); "
                        "drop such faces with curvlib.clean_mesh(V, F), as read_mesh does with a MeshWarning")
    return arr
