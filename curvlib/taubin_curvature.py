"""Taubin's (1995) curvature tensor estimate from normal curvatures along the edges."""

import numpy as np

from ._normals import vertex_normals_cm
from ._cm import dot
from ._rusink_core import taubin_sums
from ._tensor_frames import principal_from_tensor, result, tangent_frames_cm
from .check_mesh import check_mesh
from ._validate import mesh_arg

__all__ = ["taubin_curvature"]


def taubin_curvature(V, F=None):
    """Principal curvatures and directions by Taubin's (1995) tensor, §5.7.1.

    At every vertex v with unit normal n (area-weighted) and every
    neighbour u, with ``t_vu = (I - n n^T)(u - v) / |(I - n n^T)(u - v)|``,

    ``kappa_vu = -2 n.(u - v) / |u - v|^2``  (the normal curvature of the
    circle through u tangent at v), and

    ``M_v = sum_u w_vu kappa_vu t_vu t_vu^T``

    with ``w_vu`` proportional to the area of the one or two faces at the
    edge vu, normalised to ``sum_u w_vu = 1``. In the tangent plane M_v has
    eigenvalues ``l1 <= l2``; ``kmin = 3 l1 - l2``, ``kmax = 3 l2 - l1``, the
    directions are its eigenvectors, ``K = kmin kmax``,
    ``H = (kmin + kmax) / 2``.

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

    Notes
    -----
    Three of the chapter's formulas are corrected (errata 3, 9, 10): the
    sign of kappa (the chapter's ``+2 n.(u - v)/...`` has Definition 5.2's
    sign; ours makes a sphere positive), the inversion ``3 l1 - l2``, and
    the restriction of M to an orthonormal tangent basis (the normal
    eigenvalue 0 of the 3x3 matrix cannot be told apart by ordering).
    Pointwise, in curvlib's convention: a sphere of radius R gives
    ``kmin = kmax = 1/R`` up to discretisation; flipping the faces negates
    and swaps kmin and kmax.

    Known flaw, kept (errata 12): the estimate does not converge in
    general. ``sum w t t^T`` is isotropic only for a continuum of
    directions; on a regular grid of a graph surface the few edge
    directions make it biased at every resolution.

    Boundary vertices get a one-sided estimate (only the neighbours there
    are): biased, not NaN. Unreferenced vertices, and vertices all of whose
    faces are degenerate (no normal), get NaN. A degenerate face has zero
    area and so gives zero weight to its edges. The sums run on blocks of
    faces (:func:`curvlib._rusink_core.taubin_sums`): every face adds, at
    each corner, the terms of its two edges weighted by its area, so no edge
    table is built.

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
    V, F = check_mesh(*mesh_arg(V, F))
    n = len(V)
    VT, FT = np.ascontiguousarray(V.T), np.ascontiguousarray(F.T)
    NT, _, dbl = vertex_normals_cm(VT, FT, n, "area", faces=True)  # area-weighted normals; twice the face areas
    T1T, T2T = tangent_frames_cm(NT)
    total, a, b, c = taubin_sums(VT, FT, NT, T1T, T2T, dbl)
    valid = (total > 0) & (dot(NT, NT) > 0.25)
    safe = np.where(valid, total, 1.0)
    a, b, c = a / safe, b / safe, c / safe          # M = sum_u w_vu kappa_vu T T^T in the frame (T1, T2)
    # eigenvalues l of M -> 3 l1 - l2, 3 l2 - l1: the same as the tensor 4 M - tr(M) I
    tr = a + c
    T1, T2 = np.ascontiguousarray(T1T.T), np.ascontiguousarray(T2T.T)
    kmin, kmax, dmin, dmax = principal_from_tensor(4 * a - tr, 4 * b, 4 * c - tr, T1, T2)
    return result(kmin, kmax, dmin, dmax, valid)
