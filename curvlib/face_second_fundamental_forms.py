"""Per-face second fundamental form from the change of the vertex normals (Rusinkiewicz 2004)."""

from typing import NamedTuple

import numpy as np

from ._corners import cross3, dot3
from ._degenerate import degenerate_faces
from ._tensor_frames import check_normals
from .check_mesh import check_mesh
from .vertex_normals import vertex_normals

__all__ = ["face_second_fundamental_forms", "FaceSecondFundamentalForms"]


class FaceSecondFundamentalForms(NamedTuple):
    """Result of :func:`face_second_fundamental_forms`."""

    II: np.ndarray
    """(m, 2, 2) symmetric ``[[e, f], [f, g]]`` in the face frame (T, B); NaN on degenerate faces."""
    T: np.ndarray
    """(m, 3) unit ``e0 / |e0|`` (``e0 = v2 - v1``)."""
    B: np.ndarray
    """(m, 3) unit ``nf x T``, nf the face's unit normal."""


def _solve_face_forms(V, F, N, typeset=False):
    """(e, f, g), T, B, nf and the mask of non-degenerate faces, all faces at once."""
    # coordinate-major (k, edge, face) arrays: 1D gathers, no (m, 3, 3) einsums
    VT, NT, FT = np.ascontiguousarray(V.T), np.ascontiguousarray(N.T), np.ascontiguousarray(F.T)
    Pc = [[VT[k][FT[i]] for i in range(3)] for k in range(3)]
    Nc = [[NT[k][FT[i]] for i in range(3)] for k in range(3)]
    # e_i opposite vertex i (errata 6): e0 = v2 - v1, e1 = v0 - v2, e2 = v1 - v0
    e = np.array([[p[2] - p[1], p[0] - p[2], p[1] - p[0]] for p in Pc])
    if typeset:
        # the chapter's equations as typeset (errata 5): second components "(n_a . n_b) . v",
        # computed as the scalar n_a . n_b (about 1; the ". v" cannot apply to a scalar).
        # Any reading that loses the difference n_a - n_b behaves the same: least squares
        # then sees no turning of the normal along B, and a sphere of radius 2 gives
        # about (0.175, 0.325) instead of (0.5, 0.5) after the vertex averaging.
        dn_dot = np.stack([sum(Nc[k][a] * Nc[k][b] for k in range(3)) for a, b in ((2, 1), (0, 2), (1, 0))], axis=1)
    dn = np.array([[q[2] - q[1], q[0] - q[2], q[1] - q[0]] for q in Nc])
    cr = cross3(e[:, 0], e[:, 1])
    cn = np.sqrt(dot3(cr, cr))
    l_sq = dot3(e, e).T
    ok = ~degenerate_faces(cn, l_sq)
    nf = cr / np.where(ok, cn, 1.0)
    T = e[:, 0] / np.sqrt(np.where(l_sq[:, 0] > 0, l_sq[:, 0], 1.0))
    B = cross3(nf, T)
    u = dot3(e, T[:, None]).T
    v = dot3(e, B[:, None]).T
    rt = dot3(dn, T[:, None]).T
    rb = dn_dot if typeset else dot3(dn, B[:, None]).T
    T, B, nf = (np.ascontiguousarray(x.T) for x in (T, B, nf))
    # normal equations of  [u v 0; 0 u v] (e f g) = (rt, rb)  over the three edges
    uu, uv, vv = (u * u).sum(1), (u * v).sum(1), (v * v).sum(1)
    a11, a12, a13 = uu, uv, np.zeros_like(uu)
    a22, a23, a33 = uu + vv, uv, vv
    r1 = (u * rt).sum(1)
    r2 = (v * rt + u * rb).sum(1)
    r3 = (v * rb).sum(1)
    # symmetric 3x3 solve by the adjugate (Cramer)
    c11 = a22 * a33 - a23 * a23
    c12 = a13 * a23 - a12 * a33
    c13 = a12 * a23 - a13 * a22
    c22 = a11 * a33 - a13 * a13
    c23 = a12 * a13 - a11 * a23
    c33 = a11 * a22 - a12 * a12
    det = a11 * c11 + a12 * c12 + a13 * c13
    ok &= np.abs(det) > 1e-14 * np.maximum(uu + vv, 1e-300) ** 3
    sdet = np.where(ok, det, 1.0)
    ef = (c11 * r1 + c12 * r2 + c13 * r3) / sdet
    ff = (c12 * r1 + c22 * r2 + c23 * r3) / sdet
    gf = (c13 * r1 + c23 * r2 + c33 * r3) / sdet
    return ef, ff, gf, T, B, nf, ok


def face_second_fundamental_forms(V, F, *, normals=None, _typeset=False):
    """Second fundamental form of every triangle, from its vertex normals (Rusinkiewicz 2004).

    In the orthonormal face frame ``T = e0/|e0|``, ``B = nf x T`` (nf the
    face's unit normal, errata 7: orthonormal, not just orthogonal), with
    edges ``e0 = v2 - v1, e1 = v0 - v2, e2 = v1 - v0`` (errata 6), the
    symmetric ``II = [[e, f], [f, g]]`` is the least-squares solution
    (errata 8: 6 equations, 3 unknowns) of

    ``II (e_j.T, e_j.B)^T = (dn_j.T, dn_j.B)^T``, with ``dn_0 = n2 - n1``,
    ``dn_1 = n0 - n2``, ``dn_2 = n1 - n0`` (errata 5: the chapter typesets the
    second components as ``(n2 . n1) . v``).

    Sign: curvlib's ``II(a, b) = a . dn(b)`` with the faces' right-hand
    normals (a sphere of radius R with outward faces has ``II = I / R``).

    Parameters
    ----------
    V : (n, 3) float array
        Vertex positions.
    F : (m, 3) int array
        Triangles.
    normals : (n, 3) float array, optional
        Vertex normals; default Max's weights (``vertex_normals(V, F, "max")``,
        exact on a sphere, as trimesh2).
    _typeset : bool, optional
        Private, for the book's errata page: use the typeset (wrong) second
        components ``n_a . n_b`` (a scalar) instead of ``(n_a - n_b) . B``.

    Returns
    -------
    FaceSecondFundamentalForms
        Named tuple ``(II, T, B)``; II is NaN on degenerate (zero-area) faces.

    References
    ----------
    .. [1] S. Rusinkiewicz, "Estimating curvatures and their derivatives on
       triangle meshes", 3DPVT 2004.

    Examples
    --------
    >>> import numpy as np, curvlib
    >>> s = curvlib.shapes.icosphere(3, radius=2.0)
    >>> II = curvlib.face_second_fundamental_forms(s.V, s.F).II
    >>> bool(np.allclose(II, 0.5 * np.eye(2), atol=0.01))
    True
    """
    V, F = check_mesh(V, F)
    N = vertex_normals(V, F, weighting="max") if normals is None else check_normals(normals, len(V))
    e, f, g, T, B, _, ok = _solve_face_forms(V, F, N, typeset=_typeset)
    II = np.stack([np.stack([e, f], axis=1), np.stack([f, g], axis=1)], axis=1)
    II[~ok] = np.nan
    return FaceSecondFundamentalForms(II, T, B)
