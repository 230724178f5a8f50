"""Neighbourhoods by metric radius and by nearest neighbours, as sparse patterns (private).

The fitting estimators (:func:`curvlib.quadric_curvature`,
:func:`curvlib.jet_curvature`) and :func:`curvlib.point_cloud_curvature`
take their neighbourhoods as an ``(n, n)`` CSR 0/1 pattern whose row i
lists i itself and its neighbours (the k-ring pattern of
:mod:`curvlib._quadric_fit` is one). This module builds the two others:

* :func:`ball_pattern`: the points within Euclidean distance ``radius``
  (``<=``) of each point, from one ``scipy.spatial.cKDTree.query_pairs``
  call (all pairs at once, as an array: no per-point lists), mirrored and
  with the diagonal added. This is the ball of trimesh's ``*_measure``
  functions and of PyMeshLab's scale-dependent fits. It is Euclidean, not
  geodesic: where two sheets of a surface come closer than ``radius`` (a
  thin plate, a narrow gap) the ball holds points of both, and k-rings are
  the better choice there.
* :func:`knn_pattern`: each point and its ``k`` nearest other points
  (``cKDTree.query``).

The integrating estimators (:func:`curvlib.normal_cycle_curvature`,
:func:`curvlib.corrected_curvature`) sum per-face measures instead: their
``radius=`` neighbourhood is the set of faces that touch a vertex's ball,
summed by :func:`ball_face_sums` (one implementation for both).
"""

import numbers

import numpy as np
import scipy.sparse as sp

from .check_mesh import MeshError


def check_radius(radius, name="radius"):
    """A validated metric radius: a finite real number > 0 (else a MeshError naming it)."""
    if isinstance(radius, bool) or not isinstance(radius, numbers.Real):
        raise MeshError(f"{name} must be a positive finite number (a length in the mesh's unit); got {radius!r}")
    r = float(radius)
    if not (np.isfinite(r) and r > 0):
        raise MeshError(f"{name} must be a positive finite number (a length in the mesh's unit); got {radius!r}")
    return r


def check_rings_or_radius(rings, radius, default_rings=2):
    """``(rings, radius)`` validated: exactly one of them is not None (`rings` defaults to `default_rings`).

    Raises MeshError if both are given. `rings` is validated by the caller's
    ring check when `radius` is None.
    """
    if radius is None:
        return (default_rings if rings is None else rings), None
    if rings is not None:
        raise MeshError(f"give rings or radius, not both; got rings={rings!r} and radius={radius!r}")
    return None, check_radius(radius)


def _pattern(rows, cols, n):
    """The (n, n) CSR int32 0/1 pattern with ones at (rows, cols) (no duplicates expected)."""
    data = np.ones(len(rows), dtype=np.int32)
    return sp.csr_matrix((data, (rows, cols)), shape=(n, n))


def ball_pattern(P, radius, keep=None):
    """(n, n) CSR int32 pattern: row i holds i and every point within distance `radius` of it.

    Parameters
    ----------
    P : (n, 3) float array
        Points (vertex positions).
    radius : float
        The ball's radius (validated by the caller).
    keep : (n,) bool array, optional
        Only these points take part (as centres and as neighbours); the
        rows of the others are empty (unreferenced mesh vertices).

    Examples
    --------
    >>> import numpy as np
    >>> B = ball_pattern(np.array([[0.0, 0, 0], [1, 0, 0], [3, 0, 0]]), 1.0)
    >>> B.toarray()
    array([[1, 1, 0],
           [1, 1, 0],
           [0, 0, 1]], dtype=int32)
    """
    from scipy.spatial import cKDTree

    n = len(P)
    ids = np.arange(n) if keep is None else np.flatnonzero(keep)
    if not len(ids):
        return _pattern(np.zeros(0, np.intp), np.zeros(0, np.intp), n)
    pairs = cKDTree(P[ids]).query_pairs(radius, output_type="ndarray")   # i < j, each pair once
    i, j = ids[pairs[:, 0]], ids[pairs[:, 1]]
    return _pattern(np.concatenate([ids, i, j]), np.concatenate([ids, j, i]), n)


def ball_face_sums(V, F, radius, X):
    """(k, n): the sums of the (m, k) face values X over the faces touching each vertex's ball.

    The ball of vertex i: the referenced vertices within `radius` of it, and i
    itself (:func:`ball_pattern`); face f counts once for i if any of its
    vertices is in that ball (the faces its rim cuts count whole). Unreferenced
    vertices get 0. The integrating estimators (:func:`curvlib.normal_cycle_curvature`,
    :func:`curvlib.corrected_curvature`) sum their per-face measures with it.

    Examples
    --------
    >>> import numpy as np
    >>> V = np.array([[0.0, 0, 0], [1, 0, 0], [0, 1, 0], [3, 0, 0], [3, 1, 0]])
    >>> F = np.array([[0, 1, 2], [1, 3, 4]])
    >>> ball_face_sums(V, F, 0.5, np.array([[1.0], [10.0]]))        # a ball smaller than every edge
    array([[ 1., 11., 1., 10., 10.]])
    >>> ball_face_sums(V, F, 1.5, np.array([[1.0], [10.0]]))[0, 2]  # vertex 1 is near 2: face 1 joins
    np.float64(11.0)
    """
    n, m = len(V), len(F)
    referenced = np.bincount(F.ravel(), minlength=n) > 0
    B = ball_pattern(V, radius, referenced)
    it = B.indices.dtype
    FV = sp.csr_matrix((np.ones(3 * m, dtype=np.int32), F.ravel().astype(it), np.arange(0, 3 * m + 1, 3, dtype=it)),
                       shape=(m, n))
    ST = FV @ B                                   # (m, n): face f, the vertices whose ball it touches
    ST = sp.csr_matrix((np.ones(ST.nnz), ST.indices, ST.indptr), shape=ST.shape)
    return np.ascontiguousarray((ST.T @ X).T)


def knn_pattern(P, k, tree=None):
    """(n, n) CSR int32 pattern: row i holds i and its `k` nearest other points (``k < n``).

    Ties at the k-th distance are broken by the tree. i itself is always in
    its row (a duplicate point that took its slot gives up the last one).

    Examples
    --------
    >>> import numpy as np
    >>> knn_pattern(np.array([[0.0, 0, 0], [1, 0, 0], [3, 0, 0]]), 1).toarray()
    array([[1, 1, 0],
           [1, 1, 0],
           [0, 1, 1]], dtype=int32)
    """
    from scipy.spatial import cKDTree

    n = len(P)
    if tree is None:
        tree = cKDTree(P)
    _, idx = tree.query(P, k + 1)
    idx = idx.reshape(n, k + 1)
    # make sure i itself is in its row (it is, unless a duplicate point took its slot)
    has_self = (idx == np.arange(n)[:, None]).any(axis=1)
    idx[~has_self, -1] = np.flatnonzero(~has_self)
    indptr = np.arange(0, n * (k + 1) + 1, k + 1)
    M = sp.csr_matrix((np.ones(n * (k + 1), dtype=np.int32), idx.ravel(), indptr), shape=(n, n))
    M.sum_duplicates()
    M.data[:] = 1
    return M
