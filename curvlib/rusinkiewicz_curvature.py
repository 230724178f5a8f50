"""Rusinkiewicz's (2004) curvature estimate: per-face second fundamental forms averaged at the vertices."""

import numpy as np

from ._degenerate import degenerate_faces
from ._cm import dot
from ._normals import vertex_normals_cm
from ._rusink_core import rusinkiewicz_tensors
from ._tensor_frames import check_normals, principal_from_tensor, result, tangent_frames_cm
from ._areas import check_area, corner_area_array
from .check_mesh import check_mesh, _mesh_arg

__all__ = ["rusinkiewicz_curvature"]



def _voronoi_corner_areas(V, F):
    """trimesh2's corner areas: the triangle's Voronoi regions clipped to it (0 on degenerate faces)."""
    P = V[F]
    e = np.stack([P[:, 2] - P[:, 1], P[:, 0] - P[:, 2], P[:, 1] - P[:, 0]], axis=1)
    cr = np.linalg.norm(np.cross(e[:, 0], e[:, 1]), axis=1)
    area = 0.5 * cr
    l2 = np.einsum("fij,fij->fi", e, e)
    ew = l2 * (np.roll(l2, -1, axis=1) + np.roll(l2, -2, axis=1) - l2)
    C = np.empty_like(l2)
    s = 0.5 * area / np.where(ew.sum(1) != 0, ew.sum(1), 1.0)
    for j in range(3):
        C[:, j] = s * (ew[:, (j + 1) % 3] + ew[:, (j + 2) % 3])
    for i in range(3):  # obtuse (or right) at corner i: the two others get l^2 tan / 8 of their edge
        j, k = (i + 1) % 3, (i + 2) % 3
        ob = ew[:, i] <= 0
        dj = np.einsum("ij,ij->i", e[:, i], e[:, k])  # for corner j: edges e_i and e_k
        dk = np.einsum("ij,ij->i", e[:, i], e[:, j])
        cj = -0.25 * l2[:, k] * area / np.where(dj != 0, dj, 1.0)
        ck = -0.25 * l2[:, j] * area / np.where(dk != 0, dk, 1.0)
        C[ob, j], C[ob, k] = cj[ob], ck[ob]
        C[ob, i] = area[ob] - cj[ob] - ck[ob]
    C[degenerate_faces(cr, l2)] = 0.0
    return C


def rusinkiewicz_curvature(V, F=None, *, normals=None, area="mixed", _typeset=False):
    """Principal curvatures and directions by Rusinkiewicz's (2004) estimator, §5.7.1.

    1. Vertex normals n_i (default Max's weights, exact on a sphere, as
       trimesh2) and an arbitrary orthonormal tangent frame at each vertex.
    2. Per face, the second fundamental form from the normal differences
       along its edges, least squares (:func:`face_second_fundamental_forms`,
       with the corrected equations of errata 5-8).
    3. Each face tensor is moved to its three vertices: the vertex frame is
       rotated about ``n_i x n_f`` into the face plane, the tensor expressed
       in the rotated frame and accumulated with the weight
       ``corner_area / vertex_area``.
    4. The 2x2 vertex tensor is diagonalised in closed form.

    Pointwise, curvlib's convention (``+dn``: sphere positive, no sign
    change needed), ``kmin <= kmax`` by value (trimesh2 orders by absolute
    value). Exact to rounding on any mesh inscribed in a sphere with the
    default normals. Flipping the faces negates and swaps kmin and kmax.
    ``K = kmin kmax``, ``H = (kmin + kmax) / 2``.

    Boundary vertices get the average over the faces they have
    (one-sided, not NaN). Degenerate (zero-area) faces, and slivers too thin
    for a well-conditioned per-face fit, are skipped. Unreferenced vertices,
    vertices all of whose faces are skipped, and vertices whose normal is
    undefined (the face normals around them cancel) get NaN.

    Parameters
    ----------
    V : (n, 3) float array
        Vertex positions.
    F : (m, 3) int array
        Triangles, consistently oriented.
        Omit it to pass a mesh object (trimesh, PyVista) as `V`.
    normals : (n, 3) float array, optional
        Vertex normals to use instead of Max's (e.g. exact ones).
    area : {"mixed", "barycentric", "circumcentric", "voronoi"}, optional
        Corner areas for the weights (:data:`AREA_KINDS`, the vocabulary of
        every curvature function): ``"mixed"`` (default, Meyer et al.,
        :func:`corner_areas`), ``"barycentric"``, ``"circumcentric"``
        (negative beside obtuse angles), ``"voronoi"`` (trimesh2's Voronoi
        regions clipped to the triangle, which differ from Meyer's on
        obtuse triangles).
    _typeset : bool, optional
        Private, for the errata page: use the typeset (wrong) equations of
        the chapter (errata 5).

    Returns
    -------
    Curvature
        Named tuple ``(K, H, kmin, kmax, dmin, dmax)``, one row per vertex.
        At umbilics the directions are an arbitrary orthonormal tangent pair.

    Raises
    ------
    MeshError
        For an unknown `area` or malformed `normals`.

    See Also
    --------
    face_second_fundamental_forms, curvature, taubin_curvature

    References
    ----------
    .. [1] S. Rusinkiewicz, "Estimating curvatures and their derivatives on
       triangle meshes", 3DPVT 2004.

    Examples
    --------
    >>> import numpy as np, curvlib
    >>> s = curvlib.shapes.icosphere(4, radius=2.0)
    >>> c = curvlib.rusinkiewicz_curvature(s.V, s.F)
    >>> bool(np.allclose(c.kmin, 0.5) and np.allclose(c.kmax, 0.5))
    True
    >>> t = curvlib.rusinkiewicz_curvature(s.V, s.F, _typeset=True)   # errata 5
    >>> print(np.round([t.kmin.mean(), t.kmax.mean()], 3))
    [0.175 0.325]
    """
    area = check_area(area)
    V, F = check_mesh(*_mesh_arg(V, F))
    n = len(V)
    # blocked per-face kernels on the transposed (coordinate-major) arrays, see _rusink_core
    VT, FT = np.ascontiguousarray(V.T), np.ascontiguousarray(F.T)
    NT = vertex_normals_cm(VT, FT, n, "max") if normals is None else np.ascontiguousarray(check_normals(normals, n).T)
    T1T, T2T = tangent_frames_cm(NT)
    if area in ("voronoi", "circumcentric"):   # a precomputed (m, 3) corner-area array
        Cvor = corner_area_array(V, F, area)
        ka, kb, kc, A = rusinkiewicz_tensors(VT, FT, NT, T1T, T2T, "voronoi", Cvor, typeset=_typeset)
    else:
        ka, kb, kc, A = rusinkiewicz_tensors(VT, FT, NT, T1T, T2T, area, None, typeset=_typeset)
    valid = (A > 0) & (np.sqrt(dot(NT, NT)) > 0.5)
    sA = np.where(valid, A, 1.0)
    kmin, kmax, dmin, dmax = principal_from_tensor(ka / sA, kb / sA, kc / sA, T1T.T, T2T.T)
    return result(kmin, kmax, dmin, dmax, valid)
