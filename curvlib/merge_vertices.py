"""Weld coincident vertices: curvlib.merge_vertices."""

from typing import NamedTuple

import numpy as np

from ._validate import check_face_array, check_vertices
from ._welding import check_tolerance, weld
from .check_mesh import MeshError

__all__ = ["merge_vertices", "MergedVertices"]


class MergedVertices(NamedTuple):
    """Result of :func:`merge_vertices`."""

    #: (k, 3) float64: one vertex per group of coincident input vertices, in order of first occurrence.
    V: np.ndarray
    #: (m, 3) int64: the faces, renumbered (a face may now repeat a vertex: see :func:`clean_mesh`).
    F: np.ndarray
    #: (n,) int64: for every input vertex, its index in the new V (so ``V_new[vertex_map] ~ V_old``).
    vertex_map: np.ndarray


def merge_vertices(V, F, tol=0.0):
    """Weld coincident vertices into one and renumber the faces.

    With ``tol=0`` (default) vertices are merged when their coordinates are
    bitwise equal (``-0.0`` equals ``0.0``): the duplicates that mesh tools
    create when they split a surface at texture seams, normal creases or
    per-face storage (STL). With ``tol > 0``, vertices closer than `tol`
    (Euclidean distance ``<= tol``) are merged, and so, transitively, are
    chains of such vertices; each group keeps the coordinates of its first
    vertex (no averaging).

    Parameters
    ----------
    V : (n, 3) float array
    F : (m, 3) int array
        Faces; repeated vertices are allowed here (this is a cleaning tool).
    tol : float, optional
        Distance below which vertices are merged; 0 (default) merges
        exact duplicates only.

    Returns
    -------
    MergedVertices
        Named tuple ``(V, F, vertex_map)``: the k distinct vertices in
        order of first occurrence, the renumbered faces, and for each input
        vertex its new index. Without duplicates, V and F come back equal
        to the input and ``vertex_map`` is ``arange(n)``. Faces are not
        removed: a face whose corners were merged now repeats a vertex;
        :func:`clean_mesh` also drops those.

    Raises
    ------
    MeshError
        For invalid V (:func:`check_mesh`'s rules), F that is not an (m, 3)
        integer array of indices into V, or a negative or non-finite `tol`.

    See Also
    --------
    clean_mesh, read_mesh

    Notes
    -----
    Exact merging costs one 64-bit hash per vertex and one sort (about
    0.1 s for a million vertices); merging within a tolerance uses a
    k-d tree (:class:`scipy.spatial.cKDTree`).

    Examples
    --------
    A square stored as two separate triangles (six corners, four points):

    >>> import numpy as np, curvlib
    >>> V = np.array([[0., 0, 0], [1, 0, 0], [1, 1, 0], [0, 0, 0], [1, 1, 0], [0, 1, 0]])
    >>> F = np.array([[0, 1, 2], [3, 4, 5]])
    >>> W, G, vmap = curvlib.merge_vertices(V, F)
    >>> len(W), G.tolist(), vmap.tolist()
    (4, [[0, 1, 2], [0, 2, 3]], [0, 1, 2, 0, 2, 3])
    """
    V = check_vertices(V)
    F = check_face_array(F)
    if len(F) and F.max() >= len(V):
        f = int(np.flatnonzero((F >= len(V)).any(axis=1))[0])
        raise MeshError(f"F references vertex {int(F[f].max())} (face {f}: {F[f].tolist()}), but V has only {len(V)} vertices")
    return MergedVertices(*weld(V, F, check_tolerance(tol)))
