"""Torus of revolution sampled on a regular parameter grid."""

import numpy as np

from ..check_mesh import MeshError
from ._exact_mesh import ExactMesh
from ._params import check_positive

__all__ = ["torus", "grid_faces"]


def grid_faces(nu, nv, *, periodic_u=True, periodic_v=True):
    """Triangles of an ``nu x nv`` grid of vertices ``i * nv + j`` (i along u, j along v).

    Each grid quad ``(i, j), (i+1, j), (i+1, j+1), (i, j+1)`` is split along
    the diagonal ``(i, j)-(i+1, j+1)``; the triangles are counter-clockwise in
    the (u, v) plane, so their normals follow ``X_u x X_v``.

    Examples
    --------
    >>> from curvlib.shapes import grid_faces
    >>> grid_faces(2, 2, periodic_u=False, periodic_v=False).tolist()
    [[0, 2, 3], [0, 3, 1]]
    """
    iu = np.arange(nu if periodic_u else nu - 1)
    jv = np.arange(nv if periodic_v else nv - 1)
    i, j = np.meshgrid(iu, jv, indexing="ij")
    i, j = i.ravel(), j.ravel()
    i1, j1 = (i + 1) % nu, (j + 1) % nv
    a, b, c, d = i * nv + j, i1 * nv + j, i1 * nv + j1, i * nv + j1
    return np.concatenate([np.stack([a, b, c], 1), np.stack([a, c, d], 1)]).astype(np.int64)


def torus(R=1.0, r=0.4, n_major=64, n_minor=None):
    """Torus of revolution, ``((R + r cos v) cos u, (R + r cos v) sin u, r sin v)``.

    Sampled on a regular ``n_major x n_minor`` grid of (u, v), each grid cell
    split into two triangles along the same diagonal; outward normals.

    Parameters
    ----------
    R : float, optional
        Distance from the axis to the centre of the tube.
    r : float, optional
        Tube radius, ``0 < r < R``.
    n_major : int, optional
        Samples around the axis (u), at least 3.
    n_minor : int, optional
        Samples around the tube (v), at least 3; default
        ``max(8, round(2 * n_major * r / R))``, which resolves the tube about as
        finely as the inner equator.

    Returns
    -------
    ExactMesh
        Exact curvature of the torus (outward normal, sphere-positive):
        ``kmax = 1/r`` along the tube's circles (``dmax``),
        ``kmin = cos v / (R + r cos v)`` along the parallels (``dmin``),
        ``K = cos v / (r (R + r cos v))``.

    Examples
    --------
    >>> import numpy as np, curvlib
    >>> t = curvlib.shapes.torus(R=2.0, r=0.5, n_major=32, n_minor=16)
    >>> float(t.K.max()), float(t.K.min())     # outer and inner equator
    (0.8, -1.3333333333333333)
    """
    R, r = check_positive(R, "R"), check_positive(r, "r")
    if not r < R:
        raise MeshError(f"torus needs 0 < r < R (a ring torus); got R={R:g}, r={r:g}")
    if n_minor is None:
        n_minor = max(8, int(round(2 * n_major * r / R)))
    for name, k in (("n_major", n_major), ("n_minor", n_minor)):
        if not isinstance(k, (int, np.integer)) or isinstance(k, bool) or k < 3:
            raise MeshError(f"{name} must be an integer >= 3; got {k!r}")
    u = 2 * np.pi * np.arange(n_major) / n_major
    v = 2 * np.pi * np.arange(n_minor) / n_minor
    U, W = np.meshgrid(u, v, indexing="ij")
    U, W = U.ravel(), W.ravel()
    cu, su, cv, sv = np.cos(U), np.sin(U), np.cos(W), np.sin(W)
    rho = R + r * cv
    V = np.stack([rho * cu, rho * su, r * sv], axis=1)
    N = np.stack([cv * cu, cv * su, sv], axis=1)
    k_tube = np.full(len(V), 1.0 / r)
    k_par = cv / rho
    d_par = np.stack([-su, cu, np.zeros_like(su)], axis=1)
    d_tube = np.stack([-sv * cu, -sv * su, cv], axis=1)
    return ExactMesh(
        V, grid_faces(n_major, n_minor), k_tube * k_par, 0.5 * (k_tube + k_par), k_par, k_tube,
        N, d_par, d_tube, name=f"torus(R={R:g}, r={r:g}, {n_major}x{n_minor})",
    )
