"""Rusinkiewicz's (2004) curvature estimate: per-face second fundamental forms averaged at the vertices."""

import numpy as np

from ._cm import dot
from ._normals import vertex_normals_cm
from ._rusink_core import rusinkiewicz_tensors
from ._tensor_frames import check_normals, principal_from_tensor, result, tangent_frames_cm
from ._areas import check_area, corner_area_array
from .check_mesh import check_mesh
from ._validate import mesh_arg

__all__ = ["rusinkiewicz_curvature"]


def rusinkiewicz_curvature(V, F=None, *, normals=None, area="mixed"):
    """Principal curvatures and directions by Rusinkiewicz's (2004) estimator, §5.7.1.

    1. At every vertex p a unit normal n_p (default Max's weights) and an
       orthonormal tangent frame (t1, t2).
    2. On every face f the second fundamental form II_f in the face frame
       (u, v), by least squares from the normal differences along its edges
       (:func:`face_second_fundamental_forms`).
    3. At every vertex, the average over its faces

       ``II_p = sum_f (A_{f,p} / A_p) II_f(R t1, R t2)``

       where R is the smallest rotation taking n_p to n_f (about
       ``n_p x n_f``), ``A_{f,p}`` the corner area of p in f and
       ``A_p = sum_f A_{f,p}``.
    4. kmin <= kmax and their directions are the eigenvalues and
       eigenvectors of the 2x2 II_p; ``K = kmin kmax``,
       ``H = (kmin + kmax) / 2``.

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

    Notes
    -----
    Pointwise, in curvlib's convention (``+dn``: a sphere is positive, no
    sign change needed); ``kmin <= kmax`` by value (trimesh2 orders by
    absolute value). Exact to rounding on any mesh inscribed in a sphere
    with the default normals (Max's weights are exact there, as in
    trimesh2). Flipping the faces negates and swaps kmin and kmax. The face
    forms use the corrected equations (errata 5-8).

    Boundary vertices get the average over the faces they have (one-sided,
    not NaN). Degenerate (zero-area) faces, and slivers too thin for a
    well-conditioned per-face fit, are skipped. Unreferenced vertices,
    vertices all of whose faces are skipped, and vertices whose normal is
    undefined (the face normals around them cancel) get NaN.

    Steps 2 and 3 run fused on blocks of faces in
    :func:`curvlib._rusink_core.rusinkiewicz_tensors` (the rotation is
    trimesh2's ``rot_coord_sys``); the 2x2 eigen-decomposition is closed
    form.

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
    """
    area = check_area(area)
    V, F = check_mesh(*mesh_arg(V, F))
    n = len(V)
    VT, FT = np.ascontiguousarray(V.T), np.ascontiguousarray(F.T)
    NT = vertex_normals_cm(VT, FT, n, "max") if normals is None else np.ascontiguousarray(check_normals(normals, n).T)
    T1T, T2T = tangent_frames_cm(NT)
    if area in ("voronoi", "circumcentric"):   # a precomputed (m, 3) corner-area array
        ka, kb, kc, A = rusinkiewicz_tensors(VT, FT, NT, T1T, T2T, "voronoi", corner_area_array(V, F, area))
    else:
        ka, kb, kc, A = rusinkiewicz_tensors(VT, FT, NT, T1T, T2T, area)
    valid = (A > 0) & (np.sqrt(dot(NT, NT)) > 0.5)
    sA = np.where(valid, A, 1.0)
    kmin, kmax, dmin, dmax = principal_from_tensor(ka / sA, kb / sA, kc / sA, T1T.T, T2T.T)
    return result(kmin, kmax, dmin, dmax, valid)
