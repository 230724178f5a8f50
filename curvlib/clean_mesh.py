"""Weld and clean a triangle mesh: curvlib.clean_mesh."""

from typing import NamedTuple

import numpy as np

from . import _tol
from ._validate import check_face_array, check_vertices
from ._welding import check_tolerance, weld
from .check_mesh import MeshError

__all__ = ["clean_mesh", "CleanMesh"]


class CleanMesh(NamedTuple):
    """Result of :func:`clean_mesh`."""

    #: (k, 3) float64 vertices.
    V: np.ndarray
    #: (p, 3) int64 faces, valid for :func:`check_mesh`.
    F: np.ndarray
    #: (n,) int64: for every input vertex its index in the new V, or -1 if it was dropped (unreferenced).
    vertex_map: np.ndarray
    #: (p,) int64: for every output face the index of the input face it is.
    kept_faces: np.ndarray


def clean_mesh(V, F, *, merge=True, tol=0.0, drop_repeated=True, drop_zero_area=True, drop_unreferenced=True):
    """Weld duplicate vertices and drop the faces and vertices that no estimator can use.

    The steps, in this order, each optional:

    1. `merge`: weld coincident vertices (:func:`merge_vertices` with `tol`);
    2. `drop_repeated`: drop faces that list a vertex twice (``[a, a, b]``,
       common after decimation, and created by step 1 where a face had two
       coincident corners);
    3. `drop_zero_area`: drop faces of zero area (three distinct but
       collinear corners), by the relative test every curvlib area formula
       uses (doubled area at most 1e-14 times the longest squared edge);
    4. `drop_unreferenced`: drop vertices no remaining face uses.

    Parameters
    ----------
    V : (n, 3) float array
    F : (m, 3) int array
        Repeated vertices are allowed here.
    merge, drop_repeated, drop_zero_area, drop_unreferenced : bool, optional
        Which steps to run (all by default).
    tol : float, optional
        Merge distance for step 1 (0: exact duplicates only).

    Returns
    -------
    CleanMesh
        Named tuple ``(V, F, vertex_map, kept_faces)``; ``vertex_map[i]`` is
        the new index of input vertex i (-1 if dropped), ``kept_faces[j]``
        the input face that output face j is. Faces keep their order and
        orientation; vertices keep their order.

    Raises
    ------
    MeshError
        For invalid V, F (as :func:`merge_vertices`) or if no face is left
        (the message says which step removed them).

    See Also
    --------
    merge_vertices, check_mesh, read_mesh

    Examples
    --------
    Two triangles stored separately, one face repeating a vertex, and an
    unused vertex:

    >>> import numpy as np, curvlib
    >>> V = np.array([[0., 0, 0], [1, 0, 0], [1, 1, 0], [0, 0, 0], [1, 1, 0], [0, 1, 0], [5, 5, 5]])
    >>> F = np.array([[0, 1, 2], [3, 4, 5], [1, 1, 2]])
    >>> c = curvlib.clean_mesh(V, F)
    >>> len(c.V), c.F.tolist(), c.vertex_map.tolist(), c.kept_faces.tolist()
    (4, [[0, 1, 2], [0, 2, 3]], [0, 1, 2, 0, 2, 3, -1], [0, 1])
    """
    V = check_vertices(V)
    F = check_face_array(F)
    n = len(V)
    if len(F) and F.max() >= n:
        f = int(np.flatnonzero((F >= n).any(axis=1))[0])
        raise MeshError(f"F references vertex {int(F[f].max())} (face {f}: {F[f].tolist()}), but V has only {n} vertices")
    vmap = np.arange(n)
    if merge:
        V, F, vmap = weld(V, F, check_tolerance(tol))   # merge_vertices of the checked arrays
    kept = np.arange(len(F))
    steps = []
    if drop_repeated and len(F):
        ok = (F[:, 0] != F[:, 1]) & (F[:, 1] != F[:, 2]) & (F[:, 2] != F[:, 0])
        F, kept = F[ok], kept[ok]
        steps.append(("repeat a vertex", int((~ok).sum())))
    if drop_zero_area and len(F):
        a, b = V[F[:, 1]] - V[F[:, 0]], V[F[:, 2]] - V[F[:, 0]]
        c = V[F[:, 2]] - V[F[:, 1]]
        l_sq = np.stack([(c * c).sum(1), (b * b).sum(1), (a * a).sum(1)], axis=1)
        ok = ~_tol.degenerate(np.linalg.norm(np.cross(a, b), axis=1), l_sq.max(axis=1))
        F, kept = F[ok], kept[ok]
        steps.append(("have zero area", int((~ok).sum())))
    if len(F) == 0:
        why = "; ".join(f"{k} faces {what}" for what, k in steps if k) or "F is empty"
        raise MeshError(f"clean_mesh: no face is left ({why})")
    if drop_unreferenced:
        used = np.zeros(len(V), bool)
        used[F.ravel()] = True
        if not used.all():
            new = np.cumsum(used) - 1
            new[~used] = -1
            V, F = V[used], new[F]
            vmap = new[vmap]
    return CleanMesh(V, F, vmap, kept)
