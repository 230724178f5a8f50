"""Per-face second fundamental form from the change of the vertex normals (Rusinkiewicz 2004)."""

from typing import NamedTuple

import numpy as np

from . import _rusink_core
from ._cm import blocks
from ._rusink_core import face_forms_block
from ._tensor_frames import check_normals
from .check_mesh import check_mesh, _mesh_arg
from ._normals import vertex_normals_cm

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
    """(e, f, g), T, B, nf and the mask of non-degenerate faces, all faces at once.

    Computed in blocks of faces by :func:`curvlib._rusink_core.face_forms_block`
    (coordinate-major 1D gathers, column arithmetic; the typeset variant of
    errata 5 is explained there).
    """
    VT, NT, FT = np.ascontiguousarray(V.T), np.ascontiguousarray(N.T), np.ascontiguousarray(F.T)
    m = len(F)
    ef, ff, gf = np.empty(m), np.empty(m), np.empty(m)
    ok = np.empty(m, dtype=bool)
    T, B, nf = np.empty((m, 3)), np.empty((m, 3)), np.empty((m, 3))
    for s in blocks(m, _rusink_core.BLOCK):
        r = face_forms_block(VT, NT, FT, s, typeset)
        ef[s], ff[s], gf[s], ok[s] = r["ef"], r["ff"], r["gf"], r["ok"]
        for k in range(3):
            T[s, k], B[s, k], nf[s, k] = r["T"][k], r["B"][k], r["nf"][k]
    return ef, ff, gf, T, B, nf, ok


def face_second_fundamental_forms(V, F=None, *, normals=None, _typeset=False):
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
        Omit it to pass a mesh object (trimesh, PyVista) as `V`.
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
    V, F = check_mesh(*_mesh_arg(V, F))
    if normals is None:
        N = vertex_normals_cm(np.ascontiguousarray(V.T), np.ascontiguousarray(F.T), len(V), "max").T
    else:
        N = check_normals(normals, len(V))
    e, f, g, T, B, _, ok = _solve_face_forms(V, F, N, typeset=_typeset)
    II = np.stack([np.stack([e, f], axis=1), np.stack([f, g], axis=1)], axis=1)
    II[~ok] = np.nan
    return FaceSecondFundamentalForms(II, T, B)
