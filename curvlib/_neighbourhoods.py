"""Vertex neighbourhoods as sparse patterns: k-rings, face stars, metric balls, nearest neighbours (private toolkit).

The fitting estimators (:func:`curvlib.quadric_curvature`,
:func:`curvlib.jet_curvature`) and :func:`curvlib.point_cloud_curvature`
take their neighbourhoods as an ``(n, n)`` CSR 0/1 pattern whose row i
lists i itself and its neighbours. This module is the one home of every
such pattern:

* :func:`one_ring` (from the faces, the pattern of ``VF VF^T``) or
  :func:`one_ring_from_edges` (from the unique edges, when a caller has
  them), :func:`grow` (a pattern grown by whole rings: sparse products whose
  data are reset to 1, so path counts never overflow) and
  :func:`ring_pattern` (the k-ring of every vertex);
* :func:`face_star` and :func:`star_sums`: the faces with a vertex in the
  ``(rings - 1)``-ring of each vertex, and sums of per-face values over
  them (the integrating estimators' neighbourhoods);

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


def index_dtype(F, n):
    """int32 when every vertex and corner index fits (scipy's own index type: no conversions)."""
    return np.int32 if max(n, 3 * len(F)) < 2**31 - 1 else np.int64


def face_vertex(F, n, dtype=np.int8):
    """The (m, n) CSR face-vertex incidence (ones): CSR as the face array stands, no sort."""
    m = len(F)
    it = index_dtype(F, n)
    return sp.csr_matrix((np.ones(3 * m, dtype=dtype), np.asarray(F).ravel().astype(it),
                          np.arange(0, 3 * m + 1, 3, dtype=it)), shape=(m, n))


def one_ring(F, n):
    """(n, n) CSR int32 pattern of ``VF VF^T``: i ~ j iff a face holds both (i ~ i iff i is referenced).

    For a triangle mesh this is the vertex adjacency plus the identity on the
    referenced vertices. Indices are not sorted (nothing here needs it; the
    fits sum their moments in this order).

    Examples
    --------
    >>> import numpy as np
    >>> one_ring(np.array([[0, 1, 2], [1, 3, 2]]), 5).toarray().tolist()
    [[1, 1, 1, 0, 0], [1, 1, 1, 1, 0], [1, 1, 1, 1, 0], [0, 1, 1, 1, 0], [0, 0, 0, 0, 0]]
    """
    m = len(F)
    VFt = sp.csr_matrix((np.ones(3 * m, dtype=np.int32), F.ravel(), np.arange(0, 3 * m + 1, 3)), shape=(m, n))
    S = (VFt.T.tocsr() @ VFt).tocsr()
    S.data[:] = 1
    return S


def one_ring_from_edges(lo, hi, n, dtype=np.int32):
    """(n, n) canonical CSR of ones: the adjacency of the unique edges ``lo < hi`` plus the diagonal.

    The edges sorted by ``(lo, hi)`` (as :func:`curvlib._halfedge.twins`
    returns them); the pattern is assembled row by row (lower neighbours,
    the vertex, upper neighbours) without a COO conversion, about twice as
    fast as :func:`one_ring` for a caller that has the edges already. The
    diagonal is set for every vertex, referenced or not.
    """
    it = lo.dtype
    k = len(lo)
    U = sp.csr_matrix((np.ones(k, dtype=np.int8), hi, np.concatenate([[0], np.cumsum(np.bincount(lo, minlength=n))]).astype(it)),
                      shape=(n, n))
    L = U.T.tocsr()  # lower part, rows sorted (a counting sort)
    du, dl = np.diff(U.indptr), np.diff(L.indptr)
    indptr = np.zeros(n + 1, dtype=it)
    np.cumsum(du + dl + 1, out=indptr[1:])
    start = indptr[:-1]
    indices = np.empty(2 * k + n, dtype=it)
    indices[start + dl] = np.arange(n, dtype=it)
    offl = np.repeat(start - L.indptr[:-1], dl)
    indices[np.arange(k, dtype=it) + offl] = L.indices
    offu = np.repeat(start + dl + 1 - U.indptr[:-1], du)
    indices[np.arange(k, dtype=it) + offu] = hi
    return sp.csr_matrix((np.ones(2 * k + n, dtype=dtype), indices, indptr), shape=(n, n))


def grow(R, step, times):
    """`R` grown by `times` rings: ``R step^times`` as a pattern.

    The data are reset to 1 after every product: the products count paths,
    which would wrap in a small integer type (and, at a count of exactly
    256 in int8, vanish, as scipy drops zero sums). `step` is a one-ring
    pattern (:func:`one_ring`), int32.
    """
    for _ in range(times):
        R = (R @ step).tocsr()
        R.data[:] = 1
    return R


def ring_pattern(F, n, rings, step=None):
    """(n, n) CSR pattern: row i holds the `rings`-ring of i, i itself included (if referenced).

    Examples
    --------
    >>> import numpy as np
    >>> F = np.array([[0, 1, 2], [1, 3, 2], [3, 4, 2]])
    >>> ring_pattern(F, 5, 1)[0].indices.size, ring_pattern(F, 5, 2)[0].indices.size
    (3, 5)
    """
    step = one_ring(F, n) if step is None else step
    return grow(step, step, rings - 1)


def _star_transposed(F, n, rings, edges=None):
    """(m, n) pattern (float ones): face f, the vertices whose ``(rings - 1)``-ring f touches (rings > 1)."""
    R = one_ring_from_edges(*edges, n) if edges is not None else one_ring(F, n)
    R = grow(R, R, rings - 2)
    ST = face_vertex(F, n) @ R
    return sp.csr_matrix((np.ones(ST.nnz), ST.indices, ST.indptr), shape=ST.shape)


def face_star(F, n, rings):
    """(n, m) CSR 0/1 pattern (sorted indices): entry (i, f) = 1 iff face f has a vertex in the ``(rings - 1)``-ring of i.

    ``rings=1`` is the one-ring star (the faces incident to i). For sums of
    face values over the stars use :func:`star_sums` (no transposition).

    Examples
    --------
    >>> import numpy as np
    >>> F = np.array([[0, 1, 2], [1, 3, 2], [3, 4, 2]])
    >>> face_star(F, 5, 1).toarray().tolist()
    [[1, 0, 0], [1, 1, 0], [1, 1, 1], [0, 1, 1], [0, 0, 1]]
    >>> face_star(F, 5, 2)[0].toarray().tolist()
    [[1, 1, 1]]
    """
    if rings == 1:
        VF = face_vertex(F, n).T.tocsr()   # the transpose: a counting sort (rows sorted)
        VF.sum_duplicates()
        VF.data[:] = 1
        return VF
    S = _star_transposed(F, n, rings).T.tocsr().astype(np.int8)
    S.sort_indices()
    return S


def star_sums(F, n, rings, X, edges=None):
    """``face_star(F, n, rings) @ X`` for (m, k) face values X, as a (k, n) array.

    Every vertex's sum runs over its faces in ascending face order (the same
    numbers, to the last bit, whatever the pattern's index order). ``edges
    = (lo, hi)``, the sorted unique edges, if the caller has them: the
    one-ring is then assembled from them (faster).

    Examples
    --------
    >>> import numpy as np
    >>> F = np.array([[0, 1, 2], [1, 3, 2], [3, 4, 2]])
    >>> star_sums(F, 5, 1, np.array([[1.0], [10.0], [100.0]]))
    array([[  1.,  11., 111., 110., 100.]])
    """
    if rings == 1:
        S = face_vertex(F, n).T.tocsr() @ X
    else:
        S = _star_transposed(F, n, rings, edges).T @ X
    return np.ascontiguousarray(S.T)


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
    ring check when `radius` is None (:func:`rings_or_radius` does both).
    """
    if radius is None:
        return (default_rings if rings is None else rings), None
    if rings is not None:
        raise MeshError(f"give rings or radius, not both; got rings={rings!r} and radius={radius!r}")
    return None, check_radius(radius)


def rings_or_radius(rings, radius, default_rings=2):
    """``(rings, radius)`` both validated: a positive int and None, or None and a positive finite radius.

    Examples
    --------
    >>> rings_or_radius(None, None), rings_or_radius(3, None), rings_or_radius(None, 0.5)
    ((2, None), (3, None), (None, 0.5))
    """
    from ._tensor_frames import check_rings

    rings, radius = check_rings_or_radius(rings, radius, default_rings)
    return (check_rings(rings) if radius is None else None), radius


def fit_pattern(V, F, rings, radius):
    """``(R, step)``: the fits' neighbourhoods (the `rings`-ring, or the ball of `radius` about each
    referenced vertex) and the one-ring pattern `step` that grows them (:func:`grow`)."""
    step = one_ring(F, len(V))
    if radius is None:
        return grow(step, step, rings - 1), step
    return ball_pattern(V, radius, np.diff(step.indptr) > 0), step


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
