"""Principal curvatures from a least-squares height-function (quadric) fit over k-rings."""

import numpy as np
import scipy.sparse as sp

from ._tensor_frames import check_normals, adjacency, check_rings, principal_from_tensor, result, ring_matrix, tangent_frames
from .check_mesh import MeshError, check_mesh
from .vertex_normals import vertex_normals

__all__ = ["quadric_curvature"]

_MIN_POINTS = 6     # neighbours needed (5 unknowns, one spare)
_MAX_EXTRA = 3      # extra rings tried for vertices with too few neighbours
_CHUNK = 2_000_000  # neighbourhood entries processed at a time (memory ~ 20 x 8 bytes each)


def _normal_equations(V, R, T1, T2, N, h):
    """Per-row sums of phi phi^T (15 entries) and phi z (5) over the CSR neighbourhoods R."""
    n = R.shape[0]
    indptr, indices = R.indptr, R.indices
    out = np.zeros((n, 20))
    lengths = np.diff(indptr)
    # coordinate-major copies: 1D gathers and np.repeat (rows are sorted) instead of (k, 3) fancy indexing
    Vc = [np.ascontiguousarray(V[:, k]) for k in range(3)]
    frames = [[np.ascontiguousarray(X[:, k]) for k in range(3)] for X in (T1, T2, N)]
    start = 0
    while start < n:
        stop = int(np.searchsorted(indptr, indptr[start] + _CHUNK, side="right"))
        stop = min(max(stop - 1, start + 1), n)
        lo, hi = indptr[start], indptr[stop]
        if hi > lo:
            cols = indices[lo:hi]
            cnt = lengths[start:stop]
            d = [(Vc[k][cols] - np.repeat(Vc[k][start:stop], cnt)) / h for k in range(3)]
            x, y, z = (sum(d[k] * np.repeat(X[k][start:stop], cnt) for k in range(3)) for X in frames)
            phi = (x * x, x * y, y * y, x, y)
            prod = np.empty((20, hi - lo))
            for k, (i, j) in enumerate(zip(*np.triu_indices(5))):
                np.multiply(phi[i], phi[j], out=prod[k])
            for k in range(5):
                np.multiply(phi[k], z, out=prod[15 + k])
            nonempty = lengths[start:stop] > 0
            starts = indptr[start:stop][nonempty] - lo
            out[start:stop][nonempty] = np.add.reduceat(prod, starts, axis=1).T
        start = stop
    return out


def quadric_curvature(V, F, *, rings=2, normals=None):
    """Principal curvatures and directions from a quadric height-function fit.

    At every vertex p with unit normal n and an orthonormal tangent frame
    (t1, t2), the neighbours q of the `rings`-ring (default 2: the 1-ring
    has only ~6 points for 5 unknowns) are written in local coordinates
    ``(x, y, z) = ((q - p).t1, (q - p).t2, (q - p).n)`` and
    ``z = a x^2 + b x y + c y^2 + d x + e y`` is fitted by least squares
    (batched normal equations). The fitted graph's exact shape operator at
    the origin, ``I^-1 II`` with ``I = [[1 + d^2, d e], [d e, 1 + e^2]]`` and
    (curvlib's sign, +dn) ``II = -[[2a, b], [b, 2c]] / sqrt(1 + d^2 + e^2)``,
    is diagonalised in an orthonormal basis of the graph's tangent plane
    (not libigl's approximate symmetrisation); that basis is the vertex
    frame rotated minimally onto the fitted normal, so the returned
    directions are exactly tangent to n. The linear terms let the fit
    correct an inaccurate vertex normal.

    Pointwise, curvlib's convention (sphere positive), ``kmin <= kmax``;
    ``K = kmin kmax``, ``H = (kmin + kmax) / 2``. Flipping the faces flips
    n and so negates and swaps kmin and kmax.

    Neighbourhoods with fewer than 6 points (besides p) are grown ring by
    ring, up to 3 rings more; vertices that still have fewer (tiny
    components, unreferenced vertices) or whose fit is singular (e.g. all
    neighbours on a line) get NaN. Boundary vertices are fitted to the
    one-sided neighbourhood they have (less accurate, not NaN). Degenerate
    faces do no harm (only the vertex positions enter the fit).

    Parameters
    ----------
    V : (n, 3) float array
        Vertex positions.
    F : (m, 3) int array
        Triangles, consistently oriented.
    rings : int, optional
        Size of the neighbourhood in rings of edges (default 2; libigl uses 5).
    normals : (n, 3) float array, optional
        Vertex normals for the local frames; default angle-weighted
        (:func:`vertex_normals`).

    Returns
    -------
    Curvature
        Named tuple ``(K, H, kmin, kmax, dmin, dmax)``, one row per vertex.
        At umbilics the directions are an arbitrary orthonormal tangent pair.

    Raises
    ------
    MeshError
        For a `rings` that is not a positive integer, or malformed `normals`.

    References
    ----------
    .. [1] D. Panozzo, E. Puppo, L. Rocca, "Efficient multi-scale curvature
       and crease estimation", 2010 (libigl ``principal_curvature``).

    Examples
    --------
    >>> import numpy as np, curvlib
    >>> s = curvlib.shapes.icosphere(4, radius=2.0)
    >>> c = curvlib.quadric_curvature(s.V, s.F)
    >>> bool(np.allclose(c.kmin, 0.5, rtol=0.01) and np.allclose(c.kmax, 0.5, rtol=0.01))
    True
    """
    rings = check_rings(rings)
    V, F = check_mesh(V, F)
    n = len(V)
    N = vertex_normals(V, F, weighting="angle") if normals is None else check_normals(normals, n)
    T1, T2 = tangent_frames(N)
    P = V[F]
    h = float(np.linalg.norm(P - np.roll(P, 1, axis=1), axis=2).mean()) or 1.0   # mean edge length (per face side)
    R = ring_matrix(F, n, rings)
    count = np.diff(R.indptr) - 1
    few = np.flatnonzero(count < _MIN_POINTS)
    if len(few):  # grow the neighbourhoods of the few, ring by ring
        A = adjacency(F, n)
        A = A + sp.identity(n, dtype=np.int8, format="csr")
        sub = R[few]
        for _ in range(_MAX_EXTRA):
            sub = (sub @ A).tocsr()
            sub.data[:] = 1
        R = R.tolil()
        R[few] = sub
        R = R.tocsr()
        R.data[:] = 1
        R.sort_indices()
        count = np.diff(R.indptr) - 1
    S = _normal_equations(V, R, T1, T2, N, h)
    iu, ju = np.triu_indices(5)
    M = np.zeros((n, 5, 5))
    M[:, iu, ju] = S[:, :15]
    M[:, ju, iu] = S[:, :15]
    r = S[:, 15:]
    valid = (count >= _MIN_POINTS) & (np.linalg.norm(N, axis=1) > 0.5)
    # scale-free conditioning test on the Jacobi-preconditioned matrix
    dg = np.sqrt(np.where(valid[:, None], np.einsum("nii->ni", M), 1.0))
    dg = np.where(dg > 0, dg, 1.0)
    Mn = M / dg[:, :, None] / dg[:, None, :]
    Mn[~valid] = np.eye(5)
    lam = np.linalg.eigvalsh(Mn)
    valid &= lam[:, 0] > 1e-10 * lam[:, -1]
    Mn[~valid] = np.eye(5)
    coef = np.linalg.solve(Mn, (r / dg)[:, :, None])[:, :, 0] / dg
    a, b, c, d, e = coef.T
    W = np.sqrt(1.0 + d * d + e * e)
    mx, my, mz = -d / W, -e / W, 1.0 / W
    # parameter coordinates of the minimally rotated frame (tangent to the graph)
    j11 = 1.0 - mx * mx / (1.0 + mz)
    j12 = -mx * my / (1.0 + mz)
    j22 = 1.0 - my * my / (1.0 + mz)
    # II = -Hess / W in parameter coordinates, then J^T II J (orthonormal basis)
    h11, h12, h22 = -2.0 * a / W, -b / W, -2.0 * c / W
    s11 = j11 * (h11 * j11 + h12 * j12) + j12 * (h12 * j11 + h22 * j12)
    s12 = j11 * (h11 * j12 + h12 * j22) + j12 * (h12 * j12 + h22 * j22)
    s22 = j12 * (h11 * j12 + h12 * j22) + j22 * (h12 * j12 + h22 * j22)
    kmin, kmax, dmin, dmax = principal_from_tensor(s11 / h, s12 / h, s22 / h, T1, T2)
    return result(kmin, kmax, dmin, dmax, valid)
