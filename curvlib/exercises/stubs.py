"""Stubs of the programming exercises of §5.9: final signatures and docstrings.

Copy a stub into your notebook, write its body and pass your function to the
matching checker, e.g. ``curvlib.exercises.check_angle_defect(angle_defect)``.
Every stub raises NotImplementedError. Conventions are curvlib's (the book's
conventions page): outward normals, ``II(a, b) = a . dn(b)``, a sphere of
radius R has ``H = kmin = kmax = 1/R``, ``H = (kmin + kmax) / 2``.
"""

__all__ = ["angle_defect", "mean_curvature", "taubin_curvature", "face_second_fundamental_form",
           "implicit_flow_step"]


def angle_defect(V, F):
    """Angle defect ``2 pi - sum(theta)`` at every vertex (equation (5.17)).

    theta runs over the corner angles of the triangles at the vertex, in
    radians. This is the *integrated* Gaussian curvature of the vertex's
    cell: do not divide by an area. Boundary vertices (on an edge that has
    only one triangle) get 0. Checked by
    :func:`curvlib.exercises.check_angle_defect`.

    Allowed curvlib helpers: none needed (``curvlib.boundary_vertices`` may
    be used). Switched off during the check: ``angle_defect``,
    ``angle_defect_intrinsic``, ``gaussian_curvature``, ``internal_angles``,
    ``internal_angles_intrinsic``, ``curvature``.

    Parameters
    ----------
    V : (n, 3) float array
        Vertex positions.
    F : (m, 3) int array
        Triangles.

    Returns
    -------
    defect : (n,) float array
    """
    raise NotImplementedError


def mean_curvature(V, F):
    """Pointwise mean curvature H at every vertex by the cotangent formula (§5.7.2).

    Compute the area gradient (5.22),
    ``g_i = 1/2 sum_j (cot a_ij + cot b_ij) (p_i - q_j)`` (one cotangent for
    a boundary edge), which is about ``2 H n A_i``; project it on the unit
    vertex normal ``n_i = curvlib.vertex_normals(V, F, "max")[i]`` and divide
    by ``2 A_i``, with ``A_i`` Meyer's *mixed* area of the vertex. Sign:
    curvlib's, a sphere with outward faces has ``H = +1/R``. Boundary
    vertices get the same formula (one-sided). Checked by
    :func:`curvlib.exercises.check_mean_curvature`.

    Allowed curvlib helpers: ``vertex_normals``, ``vertex_areas``,
    ``corner_areas``, ``face_areas``, ``internal_angles``. Switched off during
    the check: ``mean_curvature``, ``mean_curvature_normal``,
    ``cotan_laplacian``, ``cotan_laplacian_intrinsic``, ``curvature``.

    Parameters
    ----------
    V : (n, 3) float array
    F : (m, 3) int array
        Consistently oriented triangles.

    Returns
    -------
    H : (n,) float array
    """
    raise NotImplementedError


def taubin_curvature(V, F):
    """Principal curvatures ``(kmin, kmax)`` at every vertex by Taubin's tensor (§5.7.1).

    With the area-weighted unit vertex normal ``n = curvlib.vertex_normals(V, F)``
    and, for every neighbour u of v (joined by an edge),
    ``t_vu = normalize((I - n n^T)(u - v))`` and
    ``kappa_vu = -2 n.(u - v) / |u - v|^2`` (curvlib's sign: a sphere is
    positive), build ``M_v = sum_u w_vu kappa_vu t_vu t_vu^T`` with weights
    proportional to the total area of the one or two triangles at the edge
    vu, normalised to sum to 1 at v. Restrict M_v to the tangent plane (a
    2x2 matrix in any orthonormal tangent basis), take its eigenvalues
    ``l1 <= l2`` and invert ``l1 = 3/8 kmin + 1/8 kmax``,
    ``l2 = 1/8 kmin + 3/8 kmax`` (exercise 5.6). Checked by
    :func:`curvlib.exercises.check_taubin_tensor`.

    Allowed curvlib helpers: ``vertex_normals``, ``edges``, ``face_areas``.
    Switched off during the check: ``taubin_curvature``, ``curvature``.

    Parameters
    ----------
    V : (n, 3) float array
    F : (m, 3) int array
        Consistently oriented triangles.

    Returns
    -------
    kmin, kmax : (n,) float arrays
        ``kmin <= kmax`` at every vertex.
    """
    raise NotImplementedError


def face_second_fundamental_form(V, F, N):
    """Second fundamental form of every triangle from its vertex normals (Rusinkiewicz, §5.7.1).

    For triangle ``(v0, v1, v2)`` with unit vertex normals ``(n0, n1, n2)``
    (rows of N), edges ``e0 = v2 - v1``, ``e1 = v0 - v2``, ``e2 = v1 - v0``
    (edge i is opposite vertex i), the orthonormal frame ``T = e0 / |e0|``,
    ``B = nf x T`` (nf the unit face normal ``e2 x (-e1)`` normalised),
    find the symmetric ``II = [[e, f], [f, g]]`` that best satisfies, in the
    least-squares sense, the six equations
    ``II (e_i.T, e_i.B) = (dn_i.T, dn_i.B)`` with ``dn0 = n2 - n1``,
    ``dn1 = n0 - n2``, ``dn2 = n1 - n0``. Checked by
    :func:`curvlib.exercises.check_face_second_fundamental_form`.

    Allowed curvlib helpers: ``face_normals``. Switched off during the
    check: ``face_second_fundamental_forms``, ``rusinkiewicz_curvature``,
    ``curvature``.

    Parameters
    ----------
    V : (n, 3) float array
    F : (m, 3) int array
    N : (n, 3) float array
        Unit vertex normals.

    Returns
    -------
    II : (m, 2, 2) float array
        In the frame (T, B) of each face.
    """
    raise NotImplementedError


def implicit_flow_step(V, F, dt):
    """One backward-Euler step of mean curvature flow (§5.5.1).

    The flow moves every point by ``-2 H n`` (gradient descent on area). With
    the cotangent Laplacian L (negative semi-definite, ``-L V`` the area
    gradient) and the lumped mixed mass matrix M, both evaluated at the
    current positions V, solve ``(M - dt L) V_new = M V`` for the new
    positions (Desbrun et al. 1999). Checked by
    :func:`curvlib.exercises.check_implicit_flow_step`.

    Allowed curvlib helpers: ``cotan_laplacian`` and ``mass_matrix`` (or
    your own from the mean curvature exercise); scipy.sparse.linalg.

    Parameters
    ----------
    V : (n, 3) float array
    F : (m, 3) int array
    dt : float
        Time step.

    Returns
    -------
    V_new : (n, 3) float array
        The new positions (not the displacement).
    """
    raise NotImplementedError
