"""Mesh any parametric surface over a (u, v) rectangle, with its exact curvature."""

import numpy as np

from ..check_mesh import MeshError
from ._exact_mesh import ExactMesh

__all__ = ["sample"]

_POLE_OFFSET = 1e-4   # relative parameter offset of the ring used for limits at collapsed sides


def _check_resolution(resolution):
    if isinstance(resolution, (int, np.integer)) and not isinstance(resolution, bool):
        resolution = (resolution, resolution)
    try:
        nu, nv = resolution
    except (TypeError, ValueError):
        raise MeshError(f"resolution must be an int or a pair (nu, nv); got {resolution!r}") from None
    for name, k in (("nu", nu), ("nv", nv)):
        if not isinstance(k, (int, np.integer)) or isinstance(k, bool) or k < 3:
            raise MeshError(f"resolution {name} must be an integer >= 3; got {k!r}")
    return int(nu), int(nv)


def _grid_quads(nu, nv, pu, pv):
    """Corners a, b, c, d (counter-clockwise in (u, v)) of every grid cell."""
    i, j = np.meshgrid(np.arange(nu if pu else nu - 1), np.arange(nv if pv else nv - 1), indexing="ij")
    i, j = i.ravel(), j.ravel()
    i1, j1 = (i + 1) % nu, (j + 1) % nv
    return i * nv + j, i1 * nv + j, i1 * nv + j1, i * nv + j1


def _truth(S, U, W):
    """Exact K, H, kmin, kmax, N and principal directions at parameter points (vectorised)."""
    with np.errstate(all="ignore"):   # 0/0 at collapsed sides: those rows are replaced
        return _truth_raw(S, U, W)


def _truth_raw(S, U, W):
    K, H = S.numeric("K")(U, W), S.numeric("H")(U, W)
    kmin, kmax = S.numeric("kmin")(U, W), S.numeric("kmax")(U, W)
    N = S.numeric("n")(U, W)
    Xu, Xv = S.numeric("Xu")(U, W), S.numeric("Xv")(U, W)
    II = S.numeric("II")(U, W)
    # orthonormal frame e1 = Xu/|Xu|, e2 = n x e1, as parameter vectors c1, c2 (columns of C)
    E, F, G = (Xu * Xu).sum(-1), (Xu * Xv).sum(-1), (Xv * Xv).sum(-1)
    sE, Wa = np.sqrt(E), np.sqrt(np.maximum(E * G - F * F, 0.0))
    C = np.zeros(U.shape + (2, 2))
    C[..., 0, 0] = 1 / sE
    C[..., 0, 1] = -F / (sE * Wa)
    C[..., 1, 1] = sE / Wa
    ell = np.swapaxes(C, -1, -2) @ II @ C
    ell = 0.5 * (ell + np.swapaxes(ell, -1, -2))
    bad = ~np.isfinite(ell).all(axis=(-1, -2))
    ell[bad] = 0.0
    _, w = np.linalg.eigh(ell)                     # ascending: kmin, kmax
    J = np.stack([Xu, Xv], axis=-1)                # (..., 3, 2)
    d = J @ C @ w                                  # (..., 3, 2) columns dmin, dmax
    d /= np.linalg.norm(d, axis=-2, keepdims=True)
    dmin, dmax = d[..., 0], d[..., 1]
    scale = np.maximum(np.abs(kmin), np.abs(kmax))
    umb = (np.abs(kmax - kmin) <= 1e-9 * np.maximum(scale, 1e-300)) | bad
    dmin[umb], dmax[umb] = np.nan, np.nan
    return K, H, kmin, kmax, N, dmin, dmax


def _pole_truth(S, ring):
    """Values at a collapsed side, as limits: ring means at offsets d and 2d, Richardson-extrapolated.

    `ring(k)` gives the parameters ``(u, v)`` of a ring at offset ``k * d``
    from the side. Ring means of the scalars are ``f0 + O(d^2)``; combining
    the two rings as ``(4 f(d) - f(2d)) / 3`` removes the ``d^2`` term.
    """
    K, H, kmin, kmax, N, dmin, dmax = _truth(S, *ring(1))
    K2, H2, kmin2, kmax2 = (x.mean() for x in _truth(S, *ring(2))[:4])
    K0, H0, kmin0, kmax0 = ((4 * x.mean() - y) / 3 for x, y in zip((K, H, kmin, kmax), (K2, H2, kmin2, kmax2)))
    n = N.mean(axis=0)
    n /= np.linalg.norm(n)
    nan3 = np.full(3, np.nan)
    if np.isnan(dmin).any() or abs(kmax0 - kmin0) <= 1e-7 * max(abs(kmin0), abs(kmax0), 1e-300):
        return K0, H0, kmin0, kmax0, n, nan3, nan3     # umbilic: no principal directions
    T = (kmin[:, None, None] * dmin[:, :, None] * dmin[:, None, :]
         + kmax[:, None, None] * dmax[:, :, None] * dmax[:, None, :]).mean(axis=0)
    P = np.eye(3) - np.outer(n, n)
    big = 10 * (abs(kmin0) + abs(kmax0)) + 1
    _, vec = np.linalg.eigh(P @ T @ P + big * np.outer(n, n))
    return K0, H0, kmin0, kmax0, n, vec[:, 0], vec[:, 1]


def sample(S, domain, resolution, *, irregular=False, jitter=0.0, noise=0.0, seed=None,
           periodic=(False, False)):
    """Triangulate a parametric surface over a (u, v) rectangle, with its exact curvature.

    The rectangle is sampled on an ``nu x nv`` grid. A periodic direction is
    glued (no duplicate seam vertices: the grid leaves out the end point).
    A side of the rectangle that the surface maps to a single point (the
    poles of a sphere or an ellipsoid in polar coordinates, the apex of a
    cone) is collapsed into one vertex; so a sphere sampled over
    ``(0, pi) x (0, 2 pi)`` with ``periodic=(False, True)`` is closed, of
    Euler characteristic 2. Triangles are counter-clockwise in (u, v), so
    their normals follow ``X_u x X_v`` (outward for the catalogue's closed
    surfaces).

    The per-vertex truth (``K, H, kmin, kmax, N, dmin, dmax``, curvlib
    convention) comes from the symbolic surface through its lambdify bridge
    (:meth:`curvlib.smooth.ParametricSurface.numeric`). At a collapsed side
    the formulas are 0/0; there the values are limits, from the means over
    two small rings around the collapsed point (offsets ``1e-4`` and
    ``2e-4`` of the domain width), Richardson-extrapolated: accurate to
    about 1e-10 relative. Principal directions are NaN
    at umbilics.

    Parameters
    ----------
    S : curvlib.smooth.ParametricSurface
        With numbers for all its constants (no free symbols but u, v).
    domain : ((u0, u1), (v0, v1))
        Parameter rectangle; ``u1 - u0`` is one period if u is periodic.
    resolution : int or (int, int)
        Grid points ``(nu, nv)`` (before gluing and collapsing), each >= 3.
    irregular : bool, optional
        Split each grid cell along a random diagonal instead of always
        ``(i, j)-(i+1, j+1)``.
    jitter : float, optional
        Move every vertex inside the surface by a uniform random offset of
        up to ``jitter`` grid spacings in u and in v, ``0 <= jitter < 0.5``
        (boundary vertices move only along the boundary, collapsed sides not
        at all). The truth is evaluated at the moved parameters.
    noise : float, optional
        Then move vertices off the surface along the normal by
        ``noise * mean_edge_length * N(0, 1)``; the truth stays that of the
        clean surface point.
    seed : int or numpy Generator, optional
        For reproducible `irregular`, `jitter` and `noise`.
    periodic : (bool, bool), optional
        Whether u and v are periodic over the domain.

    Returns
    -------
    ExactMesh
        Vertices, faces and the exact per-vertex truth; the name records
        the surface and the sampling.

    Raises
    ------
    MeshError
        For a bad domain, resolution, jitter or noise, or a surface with
        free symbols.

    Examples
    --------
    >>> import numpy as np, curvlib
    >>> from curvlib.smooth import catalogue
    >>> m = curvlib.shapes.sample(catalogue.sphere(2), ((0, np.pi), (0, 2 * np.pi)), (16, 24),
    ...                           periodic=(False, True))
    >>> len(m.V), curvlib.euler_characteristic(m.V, m.F), len(curvlib.boundary_loops(m.F))
    (338, 2, 0)
    >>> bool(np.allclose(m.K, 0.25)), bool(np.allclose(m.H, 0.5))
    (True, True)
    """
    nu, nv = _check_resolution(resolution)
    try:
        (u0, u1), (v0, v1) = domain
        u0, u1, v0, v1 = (float(x) for x in (u0, u1, v0, v1))
    except (TypeError, ValueError):
        raise MeshError(f"domain must be ((u0, u1), (v0, v1)) with numeric ends; got {domain!r}") from None
    if not (np.isfinite([u0, u1, v0, v1]).all() and u1 > u0 and v1 > v0):
        raise MeshError(f"domain must have u0 < u1 and v0 < v1; got {domain!r}")
    pu, pv = (bool(p) for p in periodic)
    if not 0 <= jitter < 0.5:
        raise MeshError(f"jitter must be in [0, 0.5) grid spacings; got {jitter!r}")
    if not (np.isfinite(noise) and noise >= 0):
        raise MeshError(f"noise must be a non-negative number; got {noise!r}")
    rng = np.random.default_rng(seed)

    du = (u1 - u0) / (nu if pu else nu - 1)
    dv = (v1 - v0) / (nv if pv else nv - 1)
    I, J = np.meshgrid(np.arange(nu), np.arange(nv), indexing="ij")
    U, W = u0 + du * I, v0 + dv * J
    X = S.numeric("X")

    # sides mapped to a single point (non-periodic directions only)
    P = X(U, W)
    ext = float(np.ptp(P.reshape(-1, 3), axis=0).max()) or 1.0
    tol = 1e-9 * ext
    sides = []  # (mask of grid points on the side, ring parameters)
    eps_u, eps_v = _POLE_OFFSET * (u1 - u0), _POLE_OFFSET * (v1 - v0)
    ring_v = v0 + (v1 - v0) * (np.arange(64) + 0.5) / 64
    ring_u = u0 + (u1 - u0) * (np.arange(64) + 0.5) / 64
    if not pu:
        for i, uu, sgn in ((0, u0, 1), (nu - 1, u1, -1)):
            if np.ptp(P[i], axis=0).max() <= tol:
                sides.append((I == i, lambda k, uu=uu, sgn=sgn: (np.full(64, uu + sgn * k * eps_u), ring_v)))
    if not pv:
        for j, vv, sgn in ((0, v0, 1), (nv - 1, v1, -1)):
            if np.ptp(P[:, j], axis=0).max() <= tol:
                sides.append((J == j, lambda k, vv=vv, sgn=sgn: (ring_u, np.full(64, vv + sgn * k * eps_v))))

    # jitter in parameter space
    if jitter > 0:
        ju = rng.uniform(-jitter, jitter, U.shape) * du
        jv = rng.uniform(-jitter, jitter, W.shape) * dv
        if not pu:
            ju[[0, -1], :] = 0.0
        if not pv:
            jv[:, [0, -1]] = 0.0
        collapsed = np.zeros(U.shape, bool)
        for mask, _ in sides:
            collapsed |= mask
        ju[collapsed], jv[collapsed] = 0.0, 0.0
        U, W = U + ju, W + jv

    # vertex ids: collapsed sides share one id each
    ids = np.arange(nu * nv).reshape(nu, nv)
    for k, (mask, _) in enumerate(sides):
        ids[mask] = nu * nv + k
    a, b, c, d = (ids.ravel()[q] for q in _grid_quads(nu, nv, pu, pv))
    if irregular:
        flip = rng.random(len(a)) < 0.5
    else:
        flip = np.zeros(len(a), bool)
    T1 = np.where(flip[:, None], np.stack([a, b, d], 1), np.stack([a, b, c], 1))
    T2 = np.where(flip[:, None], np.stack([b, c, d], 1), np.stack([a, c, d], 1))
    F = np.concatenate([T1, T2])
    ok = (F[:, 0] != F[:, 1]) & (F[:, 1] != F[:, 2]) & (F[:, 0] != F[:, 2])
    F = F[ok]

    # evaluate the truth at the grid vertices, then at the collapsed ones
    Uf, Wf = U.ravel(), W.ravel()
    Vall = np.empty((nu * nv + len(sides), 3))
    Vall[: nu * nv] = X(Uf, Wf)
    K, H, kmin, kmax, N, dmin, dmax = _truth(S, Uf, Wf)
    extra = [_pole_truth(S, ring) for _, ring in sides]
    for k, (mask, _) in enumerate(sides):
        Vall[nu * nv + k] = P[mask][0]
    if extra:
        cols = list(zip(*extra))
        K, H, kmin, kmax = (np.concatenate([x, np.array(e)]) for x, e in zip((K, H, kmin, kmax), cols[:4]))
        N, dmin, dmax = (np.concatenate([x, np.array(e)]) for x, e in zip((N, dmin, dmax), cols[4:]))

    used = np.zeros(len(Vall), bool)
    used[F.ravel()] = True
    new = np.cumsum(used) - 1
    F = new[F].astype(np.int64)
    V = Vall[used]
    K, H, kmin, kmax, N, dmin, dmax = (x[used] for x in (K, H, kmin, kmax, N, dmin, dmax))
    if not np.isfinite(np.c_[V, K, H, kmin, kmax, N]).all():
        raise MeshError(f"the surface {S.name} is singular (non-finite position or curvature) at "
                        f"{int((~np.isfinite(np.c_[V, K, H, kmin, kmax, N]).all(1)).sum())} sampled points; "
                        "shrink the domain")
    if noise > 0:
        e = V[F] - V[np.roll(F, -1, axis=1)]
        h = float(np.linalg.norm(e, axis=-1).mean())
        V = V + (noise * h * rng.standard_normal(len(V)))[:, None] * N
    name = f"{S.name} sampled {nu}x{nv}" + (" irregular" if irregular else "") + \
        (f" jitter={jitter:g}" if jitter else "") + (f" noise={noise:g}" if noise else "")
    return ExactMesh(V, F, K, H, kmin, kmax, N, dmin, dmax, name=name)
