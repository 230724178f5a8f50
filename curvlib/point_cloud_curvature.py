"""Normals and principal curvatures of an unorganised point cloud, by the jet or quadric fit."""

import numbers
from typing import NamedTuple

import numpy as np
import scipy.sparse as sp

from ._neighbourhoods import ball_pattern, check_radius, knn_pattern
from ._polyfit import DEGREES, fit_all, layout
from ._tensor_frames import check_normals, principal_from_tensor, result, tangent_frames
from .check_mesh import MeshError

__all__ = ["point_cloud_curvature", "PointCloudCurvature"]

POINT_CLOUD_METHODS = ("jet", "quadric")


class PointCloudCurvature(NamedTuple):
    """Pointwise curvature of a point cloud (curvlib convention, ``kmin <= kmax``), one row per point."""

    K: np.ndarray
    """(n,) Gaussian curvature ``kmin kmax``, 1/length^2."""
    H: np.ndarray
    """(n,) mean curvature ``(kmin + kmax) / 2``, 1/length."""
    kmin: np.ndarray
    """(n,) smaller principal curvature (by value)."""
    kmax: np.ndarray
    """(n,) larger principal curvature (by value)."""
    dmin: np.ndarray
    """(n, 3) unit direction of kmin."""
    dmax: np.ndarray
    """(n, 3) unit direction of kmax."""
    normals: np.ndarray
    """(n, 3) the unit normals the fits used (estimated and oriented, or as given)."""


def _check_points(P):
    try:
        P = np.asarray(P, dtype=np.float64)
    except (TypeError, ValueError):
        raise MeshError("P must be an (n, 3) array of numbers") from None
    if P.ndim != 2 or P.shape[1] != 3:
        raise MeshError(f"P must have shape (n, 3); got {P.shape}")
    if not np.isfinite(P).all():
        raise MeshError("P must be finite (no NaN or inf coordinates)")
    return np.ascontiguousarray(P)


def _check_k(k, n):
    if isinstance(k, bool) or not isinstance(k, numbers.Integral) or k < 1:
        raise MeshError(f"k must be a positive integer (neighbours per point); got {k!r}")
    if k >= n:
        raise MeshError(f"k must be smaller than the number of points ({n}); got {k}")
    return int(k)


def _pca_normals(P, R):
    """Unit normals: the eigenvector of the smallest eigenvalue of each row's covariance (unoriented)."""
    n = len(P)
    counts = np.diff(R.indptr)
    rows = np.repeat(np.arange(n), counts)
    cols = R.indices
    c = np.maximum(counts, 1)
    mean = np.stack([np.bincount(rows, weights=P[cols, a], minlength=n) / c for a in range(3)], axis=1)
    d = P[cols] - mean[rows]
    C = np.empty((n, 3, 3))
    for a in range(3):
        for b in range(a, 3):
            C[:, a, b] = C[:, b, a] = np.bincount(rows, weights=d[:, a] * d[:, b], minlength=n)
    _, vec = np.linalg.eigh(C)
    return np.ascontiguousarray(vec[:, :, 0]), float(np.sqrt(np.einsum("ij,ij->", d, d) / max(len(d), 1)))


def _orient(P, N, R):
    """Flip the unoriented normals `N` consistently over the neighbourhood graph `R` (Hoppe et al. 1992).

    The graph's minimum spanning tree under the weights ``1 - |n_i . n_j|``
    is walked from a virtual root joined to the point of largest x of every
    connected part, whose normal is made to point towards +x (outward, on a
    closed surface); every other point takes the sign that agrees with its
    parent in the tree. The signs to the root are accumulated by pointer
    jumping (log of the tree's depth array passes, no loop over points).
    """
    from scipy.sparse.csgraph import breadth_first_order, connected_components, minimum_spanning_tree

    n = len(P)
    G = R.tocoo()
    off = G.row != G.col
    i, j = G.row[off], G.col[off]
    w = 1.0 - np.abs(np.einsum("ij,ij->i", N[i], N[j])) + 1e-6   # > 0: a zero weight would be no edge
    ncomp, labels = connected_components(R, directed=False)
    order = np.argsort(-P[:, 0], kind="stable")
    _, first = np.unique(labels[order], return_index=True)
    roots = order[first]                                    # each part's point of largest x
    Ga = sp.coo_matrix((np.concatenate([w, np.ones(ncomp)]),
                        (np.concatenate([i, np.full(ncomp, n)]), np.concatenate([j, roots]))), shape=(n + 1, n + 1))
    T = minimum_spanning_tree(Ga.tocsr())
    _, pred = breadth_first_order(T, n, directed=False, return_predecessors=True)
    Na = np.vstack([N, [1.0, 0.0, 0.0]])                    # the virtual root's "normal": +x
    anc = pred.copy()
    anc[n] = n
    flip = np.einsum("ij,ij->i", Na, Na[anc]) < 0
    flip[n] = False
    while (anc != n).any():                                 # pointer jumping: flip = parity of flips to the root
        flip = flip ^ flip[anc]
        anc = anc[anc]
    return np.where(flip[:n, None], -N, N)


def point_cloud_curvature(P, k=None, radius=None, method="jet", *, degree=3, normals=None):
    """Normals and principal curvatures of an unorganised point cloud.

    Each point p gets a neighbourhood: its `k` nearest points, or the points
    within Euclidean distance `radius`. Unless `normals` are given, the
    normal at p is the direction of least variance of the neighbourhood
    (principal component analysis), oriented consistently by propagation
    along a minimum spanning tree of the neighbourhood graph (Hoppe et al.
    [1]_). The curvatures are then those of :func:`jet_curvature`
    (``method="jet"``, a jet of degree `degree`, Cazals & Pouget [2]_) or
    :func:`quadric_curvature` (``method="quadric"``) fitted to the
    neighbourhood in the normal's tangent frame: the same fits, the mesh's
    rings replaced by the point neighbourhoods.

    Parameters
    ----------
    P : (n, 3) float array
        The points.
    k : int, optional
        Neighbours per point (the point itself not counted); default
        ``2 (u + 1)``: 20 for the cubic jet, 12 for the quadric.
    radius : float, optional
        Instead of `k`: the neighbourhood's radius, in the points' unit.
    method : {"jet", "quadric"}, optional
        The fit (default "jet").
    degree : {2, 3, 4}, optional
        The jet's degree (default 3; ignored by "quadric").
    normals : (n, 3) float array, optional
        Known normals (they set the frames and the sign); default estimated
        and oriented as above.

    Returns
    -------
    PointCloudCurvature
        Named tuple ``(K, H, kmin, kmax, dmin, dmax, normals)``, one row
        per point; ``K = kmin kmax``, ``H = (kmin + kmax) / 2``.

    Raises
    ------
    MeshError
        For points that are not a finite (n, 3) array, a `k` that is not a
        positive integer below n, a `radius` that is not a positive finite
        number, both `k` and `radius`, an unknown `method` or `degree`, or
        malformed `normals`.

    Notes
    -----
    Orientation: the tree's weights are ``1 - |n_p . n_q|``; it is rooted in
    every connected part at its point of largest x, whose normal is made to
    point towards +x. On a closed surface that is the outward normal
    (curvlib's convention: a sphere has ``H = 1/R > 0``); on an open patch
    the global sign is that choice and may need flipping (or pass
    `normals`). The fit's linear terms correct a slightly wrong normal, as
    on meshes.

    A neighbourhood with fewer points than the fit needs (``u + 1`` besides
    p, u = 5, 9, 14 unknowns for degree 2, 3, 4) is replaced by the
    ``2 (u + 1)`` nearest points (the default `k`), as a mesh's ring
    neighbourhood is grown; where the jet's fit is singular, the next lower
    degree is fitted to the same points, down to the quadric. NaN (in every
    curvature output) is left where even the quadric cannot be fitted.

    The fit is as good as the neighbourhood is balanced about p. Random or
    jittered samples are (second order for the jet, measured in
    ``tests/test_point_cloud_curvature.py``); a lopsided neighbourhood, all
    on one side of p, is not: on a regular grid with 40 % of its points
    removed at random, the 20 nearest points of a few points give errors of
    the order of the curvature itself (measured: 1.9 where kmax = 2.5 on
    a torus; 0.2 with k = 30).

    See Also
    --------
    jet_curvature, quadric_curvature

    References
    ----------
    .. [1] H. Hoppe, T. DeRose, T. Duchamp, J. McDonald, W. Stuetzle,
       "Surface reconstruction from unorganized points", SIGGRAPH 1992.
    .. [2] F. Cazals, M. Pouget, "Estimating differential quantities using
       polynomial fitting of osculating jets", SGP 2003.

    Examples
    --------
    >>> import numpy as np, curvlib
    >>> rng = np.random.default_rng(0)
    >>> P = rng.normal(size=(4000, 3))
    >>> P *= 2.0 / np.linalg.norm(P, axis=1, keepdims=True)      # random points on a sphere of radius 2
    >>> c = curvlib.point_cloud_curvature(P)
    >>> bool(np.allclose(c.H, 0.5, rtol=0.02) and np.allclose(c.K, 0.25, rtol=0.04))
    True
    >>> bool((np.einsum("ij,ij->i", c.normals, P) > 0).all())     # oriented outwards
    True
    >>> c = curvlib.point_cloud_curvature(P, radius=0.3, method="quadric")
    >>> bool(np.allclose(c.H, 0.5, rtol=0.01))
    True
    """
    P = _check_points(P)
    n = len(P)
    if method not in POINT_CLOUD_METHODS:
        raise MeshError(f"unknown point-cloud method {method!r}; choose one of {', '.join(POINT_CLOUD_METHODS)}")
    if method == "jet":
        if isinstance(degree, bool) or not isinstance(degree, numbers.Integral) or int(degree) not in DEGREES:
            raise MeshError(f"degree must be one of {', '.join(map(str, DEGREES))} (the jet's order); got {degree!r}")
        degree = int(degree)
    else:
        degree = 2
    need = layout(degree)["n"] + 1              # neighbours needed: the unknowns and one spare
    if k is not None and radius is not None:
        raise MeshError(f"give k or radius, not both; got k={k!r} and radius={radius!r}")
    if normals is not None:
        normals = check_normals(normals, n)
    if n < need + 1:
        raise MeshError(f"a {method} fit of degree {degree} needs at least {need + 1} points; got {n}")
    from scipy.spatial import cKDTree

    tree = cKDTree(P)
    k_default = min(2 * need, n - 1)
    if radius is not None:
        R = ball_pattern(P, check_radius(radius))
    else:
        R = knn_pattern(P, k_default if k is None else _check_k(k, n), tree)
    few = np.flatnonzero(np.diff(R.indptr) - 1 < need)
    if len(few):   # too few points: the default k nearest instead
        Kn = knn_pattern(P, k_default, tree)
        keep = np.ones(n, dtype=bool)
        keep[few] = False
        R = (sp.diags(keep.astype(np.int32), dtype=np.int32) @ R
             + sp.diags((~keep).astype(np.int32), dtype=np.int32) @ Kn).tocsr()
        R.eliminate_zeros()
    N, h = _pca_normals(P, R)
    if normals is None:
        N = _orient(P, N, R)
    else:
        N = normals
    T1, T2 = tangent_frames(N)
    starts = R.indptr[:-1].astype(np.intp)
    counts = np.diff(R.indptr).astype(np.intp)
    indices = R.indices.astype(np.intp)
    candidates = np.flatnonzero((counts - 1 >= need) & (np.linalg.norm(N, axis=1) > 0.5))
    if method == "quadric":
        (s11, s12, s22), valid = fit_all(P, starts, counts, indices, candidates, T1, T2, N, 2, h=h or 1.0)
    else:
        (s11, s12, s22), valid = fit_all(P, starts, counts, indices, candidates, T1, T2, N, degree)
        d = degree
        while d > 2 and not valid[candidates].all():   # singular designs: the next lower degree, same points
            d -= 1
            rest = candidates[~valid[candidates]]
            (r11, r12, r22), rvalid = fit_all(P, starts, counts, indices, rest, T1, T2, N, d)
            won = rest[rvalid[rest]]
            s11[won], s12[won], s22[won] = r11[won], r12[won], r22[won]
            valid[won] = True
    kmin, kmax, dmin, dmax = principal_from_tensor(s11, s12, s22, T1, T2)
    return PointCloudCurvature(*result(kmin, kmax, dmin, dmax, valid), N)
