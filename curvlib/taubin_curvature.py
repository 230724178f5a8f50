"""Taubin's (1995) curvature tensor estimate from normal curvatures along the edges."""

import numpy as np

from ._ncycle_core import face_normals_and_area_normals
from ._rusink_core import _blocks, _dot, _gather
from ._tensor_frames import _tangent_frames_cm, principal_from_tensor, result
from .check_mesh import check_mesh, _mesh_arg

__all__ = ["taubin_curvature"]


def taubin_curvature(V, F=None):
    """Principal curvatures and directions by Taubin's (1995) tensor, §5.7.1.

    For every vertex v with (area-weighted) unit normal n and every
    neighbour u: the unit tangent ``T = normalize((I - n n^T)(u - v))`` and
    the normal curvature of the circle through u tangent at v,
    ``kappa = -2 n.(u - v) / |u - v|^2`` (errata 3: the chapter's
    ``+2 n.(u - v)/...`` has Definition 5.2's sign; ours makes a sphere
    positive). With weights ``w_vu`` proportional to the area of the one or
    two faces at edge vu, normalised to sum 1 at v,
    ``M = sum_u w_vu kappa_vu T T^T``. M is restricted to the tangent plane
    (an orthonormal tangent basis, errata 10: the normal eigenvalue 0 of the
    3x3 matrix cannot be told apart by ordering), its eigenvalues
    ``l1 <= l2`` are inverted as ``kmin = 3 l1 - l2``, ``kmax = 3 l2 - l1``
    (errata 9), the directions are its eigenvectors.

    Pointwise values in curvlib's convention: a sphere of radius R gives
    ``kmin = kmax = 1/R`` up to discretisation; flipping the faces negates
    and swaps kmin and kmax. ``K = kmin kmax``, ``H = (kmin + kmax) / 2``.

    Known flaw, kept (errata 12): the estimate does not converge in
    general. ``sum w T T^T`` is isotropic only for a continuum of
    directions; on a regular grid of a graph surface the few edge
    directions make it biased at every resolution.

    Boundary vertices get a one-sided estimate (only the neighbours there
    are): biased, not NaN. Unreferenced vertices, and vertices all of whose
    faces are degenerate (no normal), get NaN. A degenerate face has zero
    area and so gives zero weight to its edges.

    Parameters
    ----------
    V : (n, 3) float array
        Vertex positions.
    F : (m, 3) int array
        Triangles, consistently oriented (the orientation sets the sign).
        Omit it to pass a mesh object (trimesh, PyVista) as `V`.

    Returns
    -------
    Curvature
        Named tuple ``(K, H, kmin, kmax, dmin, dmax)``, one row per vertex.
        At umbilics (e.g. everywhere on a sphere) dmin, dmax are an
        arbitrary orthonormal tangent pair.

    See Also
    --------
    curvature, rusinkiewicz_curvature

    References
    ----------
    .. [1] G. Taubin, "Estimating the tensor of curvature of a surface from
       a polyhedral approximation", ICCV 1995.

    Examples
    --------
    >>> import numpy as np, curvlib
    >>> s = curvlib.shapes.icosphere(4, radius=2.0)
    >>> c = curvlib.taubin_curvature(s.V, s.F)
    >>> bool(np.allclose(c.H, 0.5, rtol=0.01))                 # H is good
    True
    >>> bool(np.abs(c.kmin - 0.5).max() > 0.1)                # kmin, kmax are not
    True
    """
    V, F = check_mesh(*_mesh_arg(V, F))
    n, m = len(V), len(F)
    VT, FT = np.ascontiguousarray(V.T), np.ascontiguousarray(F.T)
    _, dbl, NT = face_normals_and_area_normals(VT, FT, n)  # twice the face areas; area-weighted normals
    T1T, T2T = _tangent_frames_cm(NT)
    # Every face adds, at each corner v and for both of its edges vu, the term of the pair (v, u)
    # weighted by its area: summed over the faces at edge vu, that is w_vu times the term, with
    # w_vu the area of the one or two faces at the edge. No edge table is needed.
    S = np.empty((4, 3, m))  # per corner: sum of weights, and the tensor entries a, b, c
    for blk in _blocks(m):
        p = [_gather(VT, FT[i, blk]) for i in range(3)]
        area = 0.5 * dbl[blk]
        for j in range(3):
            fv = FT[j, blk]
            nv, t1, t2 = _gather(NT, fv), _gather(T1T, fv), _gather(T2T, fv)
            acc = None
            for q in (p[(j + 1) % 3], p[(j + 2) % 3]):
                d = tuple(q[k] - p[j][k] for k in range(3))  # u - v
                d2, dn = _dot(d, d), _dot(d, nv)
                x, y = _dot(d, t1), _dot(d, t2)
                tt = x * x + y * y
                ok = (tt > 1e-24 * d2) & (d2 > 0)
                w = np.where(ok, area, 0.0)
                wk = w * (-2.0 * dn / np.where(ok, d2, 1.0)) / np.where(ok, tt, 1.0)
                terms = (w, wk * x * x, wk * x * y, wk * y * y)
                acc = terms if acc is None else tuple(a + t for a, t in zip(acc, terms))
            for r in range(4):
                S[r, j, blk] = acc[r]
    f = FT.ravel()
    total, a, b, c = (np.bincount(f, weights=S[r].ravel(), minlength=n) for r in range(4))
    valid = (total > 0) & (_dot(NT, NT) > 0.25)
    safe = np.where(valid, total, 1.0)
    a, b, c = a / safe, b / safe, c / safe
    # eigenvalues l of M -> 3 l1 - l2, 3 l2 - l1: the same as the tensor 4 M - tr(M) I
    tr = a + c
    T1, T2 = np.ascontiguousarray(T1T.T), np.ascontiguousarray(T2T.T)
    kmin, kmax, dmin, dmax = principal_from_tensor(4 * a - tr, 4 * b, 4 * c - tr, T1, T2)
    return result(kmin, kmax, dmin, dmax, valid)
