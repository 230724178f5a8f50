"""Per-face second fundamental form from the change of the vertex normals (Rusinkiewicz 2004)."""

from typing import NamedTuple

import numpy as np

from ._normals import vertex_normals_cm
from ._rusink_core import face_forms, misprinted_face_forms
from ._tensor_frames import check_normals
from .check_mesh import check_mesh
from ._validate import mesh_arg

__all__ = ["face_second_fundamental_forms", "FaceSecondFundamentalForms"]


class FaceSecondFundamentalForms(NamedTuple):
    """Result of :func:`face_second_fundamental_forms`."""

    II: np.ndarray
    """(m, 2, 2) symmetric ``[[e, f], [f, g]]`` in the face frame (T, B); NaN on degenerate faces."""
    T: np.ndarray
    """(m, 3) unit ``e0 / |e0|`` (``e0 = v2 - v1``)."""
    B: np.ndarray
    """(m, 3) unit ``nf x T``, nf the face's unit normal."""


def face_second_fundamental_forms(V, F=None, *, normals=None, _typeset=False):
    r"""Second fundamental form of every triangle, from its vertex normals (Rusinkiewicz 2004), §5.7.1.

    In the orthonormal face frame ``u = e0 / |e0|``, ``v = n_f x u`` (n_f the
    face's unit normal), with the edges ``e0 = x2 - x1``, ``e1 = x0 - x2``,
    ``e2 = x1 - x0`` (e_i opposite vertex i), II is the symmetric
    ``[[e, f], [f, g]]`` that solves in the least-squares sense the six
    equations

    .. math::

        \mathrm{II} \begin{pmatrix} e_i \cdot u \\ e_i \cdot v \end{pmatrix}
        = \begin{pmatrix} \Delta n_i \cdot u \\ \Delta n_i \cdot v \end{pmatrix},
        \qquad \Delta n_0 = n_2 - n_1,\ \Delta n_1 = n_0 - n_2,\ \Delta n_2 = n_1 - n_0,

    for the three unknowns e, f, g: the change of the normal along each edge
    is II applied to the edge.

    Parameters
    ----------
    V : (n, 3) float array
        Vertex positions.
    F : (m, 3) int array
        Triangles.
        Omit it to pass a mesh object (trimesh, PyVista) as `V`.
    normals : (n, 3) float array, optional
        Vertex normals n_i; default Max's weights (``vertex_normals(V, F, "max")``,
        exact on a sphere, as trimesh2).
    _typeset : bool, optional
        Private, for the book's exercise checker: the chapter's equations as
        typeset (errata 5), second components ``n_a . n_b`` (a scalar)
        instead of ``(n_a - n_b) . v``.

    Returns
    -------
    FaceSecondFundamentalForms
        Named tuple ``(II, T, B)`` (T, B the frame u, v); II is NaN on
        degenerate (zero-area) faces and on slivers too thin for a
        well-conditioned fit.

    Notes
    -----
    The chapter's equations carry four misprints that this function
    corrects (errata 5-8): the second components are ``(n_a - n_b) . v``,
    not ``(n_a . n_b) . v``; the edges are labelled by the opposite vertex;
    the frame is orthonormal, not just orthogonal; and the six equations in
    three unknowns are solved by least squares. Sign: curvlib's
    ``II(a, b) = a . dn(b)`` with the faces' right-hand normals (a sphere of
    radius R with outward faces has ``II = I / R``). The 3x3 normal
    equations are solved in closed form on blocks of faces by
    :func:`curvlib._rusink_core.face_forms_block`, the kernel that
    :func:`rusinkiewicz_curvature` shares.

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
    V, F = check_mesh(*mesh_arg(V, F))
    if normals is None:
        N = vertex_normals_cm(np.ascontiguousarray(V.T), np.ascontiguousarray(F.T), len(V), "max").T
    else:
        N = check_normals(normals, len(V))
    e, f, g, T, B, _, ok = (misprinted_face_forms if _typeset else face_forms)(V, F, N)
    II = np.stack([np.stack([e, f], axis=1), np.stack([f, g], axis=1)], axis=1)
    II[~ok] = np.nan
    return FaceSecondFundamentalForms(II, T, B)
