"""Geodesic distance on a triangle mesh by the heat method (Crane, Weischedel and Wardetzky 2013)."""

import numpy as np
import scipy.sparse.linalg as spla

from ._corners import corners
from .check_mesh import MeshError, check_mesh
from ._face_measures import opposite_lengths
from ._operators import laplacian, mass

__all__ = ["heat_geodesic_distance"]


def heat_geodesic_distance(V, F, sources, *, t=None):
    """Approximate geodesic distance from a set of source vertices, by the heat method.

    Three linear steps on the cotan Laplacian ``L`` (:func:`cotan_laplacian`,
    negative semi-definite) and the lumped mixed mass matrix ``M``
    (:func:`mass_matrix`):

    1. heat flow for a short time ``t``: solve ``(M - t L) u = delta``, with
       ``delta`` the indicator of the sources;
    2. per face, the unit vector field ``X = -grad u / |grad u|`` (the
       direction in which distance grows);
    3. the Poisson equation ``L phi = div X`` (integrated divergence per
       vertex), and ``phi`` shifted so that its mean over the sources is 0.

    The result is a piecewise-linear distance (units of length, like V),
    exact for no mesh but converging under refinement; the default time
    ``t = h^2`` (h the mean edge length) is the paper's. Dijkstra on the edge
    graph overestimates distances (paths zig-zag along edges) and does not
    converge under refinement of a regular grid; the heat method does. The
    mesh must be connected (the Poisson solve fixes one constant). With a
    boundary, the Neumann condition of ``L`` is used in both solves (the
    paper's simplest choice; distances near the boundary are slightly less
    accurate).

    Parameters
    ----------
    V : (n, 3) float array
        Vertex positions.
    F : (m, 3) int array
        Triangles, consistently oriented.
    sources : int or sequence of int
        Source vertex indices.
    t : float, optional
        Heat-flow time (units of length squared); default mean edge length
        squared.

    Returns
    -------
    phi : (n,) float ndarray
        Distance from the sources (0 at the sources on average, >= 0 up to
        discretisation error).

    Raises
    ------
    MeshError
        For a bad mesh, an empty or out-of-range source list, or ``t <= 0``.

    References
    ----------
    .. [1] K. Crane, C. Weischedel, M. Wardetzky, "Geodesics in Heat: A New
       Approach to Computing Distance Based on Heat Flow", ACM Transactions
       on Graphics 32(5), 2013.

    Examples
    --------
    >>> import numpy as np, curvlib
    >>> s = curvlib.shapes.icosphere(4)                 # unit sphere
    >>> phi = curvlib.heat_geodesic_distance(s.V, s.F, 0)
    >>> exact = np.arccos(np.clip(s.V @ s.V[0], -1, 1))
    >>> bool(np.abs(phi - exact).max() < 0.03)          # measured max error 0.016
    True
    """
    V, F = check_mesh(V, F)   # once: the steps below take the checked arrays
    src = np.atleast_1d(np.asarray(sources))
    if src.size == 0 or src.dtype.kind not in "iu" or src.min() < 0 or src.max() >= len(V):
        raise MeshError(f"sources must be vertex indices in [0, {len(V)}); got {sources!r}")
    if t is None:
        t = float(opposite_lengths(V, F).mean()) ** 2
    if not (np.isfinite(t) and t > 0):
        raise MeshError(f"t must be a positive time (length squared); got {t!r}")

    c = corners(V, F)   # shared by L and M
    L = laplacian(c, F, len(V))
    M = mass(V, F, "mixed", c)
    delta = np.zeros(len(V))
    delta[src] = 1.0
    u = spla.spsolve((M - t * L).tocsc(), delta)

    # per-face gradient of the piecewise-linear u: (1 / 2A) sum_i u_i (N x e_i), e_i opposite corner i
    P = V[F]
    e = np.roll(P, -2, axis=1) - np.roll(P, -1, axis=1)          # e_i = P_{i+2} - P_{i+1}
    c = np.cross(P[:, 1] - P[:, 0], P[:, 2] - P[:, 0])
    dbl = np.linalg.norm(c, axis=1)
    ok = dbl > 0
    N = np.zeros_like(c)
    N[ok] = c[ok] / dbl[ok, None]
    grad = np.einsum("fi,fij->fj", u[F], np.cross(N[:, None, :], e))
    norm = np.linalg.norm(grad, axis=1)
    X = np.zeros_like(grad)
    good = ok & (norm > 0)
    X[good] = -grad[good] / norm[good, None]

    # integrated divergence at vertex i (the paper's (4)): 1/2 sum over its faces of
    # cot(angle opposite e1) (e1 . X) + cot(angle opposite e2) (e2 . X), e1, e2 the edges leaving i
    div = np.zeros(len(V))
    for i in range(3):
        j, k = (i + 1) % 3, (i + 2) % 3
        e1, e2 = P[:, j] - P[:, i], P[:, k] - P[:, i]
        cot_k = _cot(P[:, i] - P[:, k], P[:, j] - P[:, k])          # angle at k, opposite e1
        cot_j = _cot(P[:, i] - P[:, j], P[:, k] - P[:, j])          # angle at j, opposite e2
        contrib = 0.5 * (cot_k * np.einsum("fj,fj->f", e1, X) + cot_j * np.einsum("fj,fj->f", e2, X))
        div += np.bincount(F[:, i], np.where(ok, contrib, 0.0), minlength=len(V))

    # L is singular (constants): pin one source vertex, then shift
    n = len(V)
    keep = np.ones(n, bool)
    keep[src[0]] = False
    idx = np.flatnonzero(keep)
    Lk = L[idx][:, idx].tocsc()
    phi = np.zeros(n)
    phi[idx] = spla.spsolve(Lk, div[idx])
    phi -= phi[src].mean()
    if not np.isfinite(phi).all():
        raise MeshError("the Poisson solve failed: is the mesh connected?")
    return phi


def _cot(a, b):
    """Cotangent of the angle between the rows of a and b (0 for degenerate pairs)."""
    cr = np.linalg.norm(np.cross(a, b), axis=1)
    dot = np.einsum("fj,fj->f", a, b)
    out = np.zeros_like(dot)
    np.divide(dot, cr, out=out, where=cr > 0)
    return out

