"""Interpolated corrected curvature measures (Lachaud, Coeurjolly, Levallois-Barth, Roussillon 2020)."""

import numpy as np

from ._neighbourhoods import ball_face_sums, check_rings_or_radius, star_sums
from ._cm import dot
from ._normals import vertex_normals_cm
from ._rusink_core import corrected_measures
from ._tensor_frames import (Curvature, check_normals, check_rings, principal_from_tensor, result,
                             tangent_frames_cm)
from .check_mesh import check_mesh, MeshError
from ._validate import mesh_arg

__all__ = ["corrected_curvature"]

_HK = ("tensor", "measures")


def corrected_curvature(V, F=None, *, rings=None, radius=None, normals=None, hk="tensor"):
    """Curvatures from the interpolated corrected curvature measures (Lachaud et al. 2020).

    With the vertex normals u linearly interpolated on each face
    ``(x0, x1, x2)``, ``ū = (u0 + u1 + u2) / 3``, ``x0j = xj - x0`` and
    ``u0j = uj - u0``, the face's measures are

    - ``mu0 = ½ ū.(x01 x x02)`` (corrected area),
    - ``mu1 = ½ ū.((u2 - u1) x x0 + (u0 - u2) x x1 + (u1 - u0) x x2)``
      (corrected mean curvature, ``~ 2 H mu0``),
    - ``mu2 = ½ u0.(u1 x u2)`` (corrected Gaussian curvature, ``~ K mu0``),
    - ``muXY = ½ ((x01 x ū) ⊗ u02 - (x02 x ū) ⊗ u01)`` (the anisotropic
      measure, ``~ -II mu0``).

    At a vertex they are summed over a neighbourhood B (default: its
    incident faces), and kmin <= kmax with their directions are the
    eigenpairs of ``-sym(sum_B muXY) / sum_B mu0`` restricted to the
    vertex's tangent plane; ``K = kmin kmax``, ``H = (kmin + kmax) / 2``.

    Parameters
    ----------
    V : (n, 3) float array
        Vertex positions.
    F : (m, 3) int array
        Triangles, consistently oriented.
        Omit it to pass a mesh object (trimesh, PyVista) as `V`.
    rings : int, optional
        Neighbourhood size (default 1, the incident faces).
    radius : float, optional
        Instead of `rings`: a metric neighbourhood, in the mesh's length
        unit (see above).
    normals : (n, 3) float array, optional
        Vertex normals u (e.g. exact ones); default Max's weights.
    hk : {"tensor", "measures"}, optional
        Where H and K come from: the tensor's ``(kmin + kmax) / 2`` and
        ``kmin kmax`` (default), or the scalar measures mu1, mu2 (then H and
        K are not those of kmin, kmax; see above).

    Returns
    -------
    Curvature
        Named tuple ``(K, H, kmin, kmax, dmin, dmax)``, one row per vertex.
        At umbilics the directions are an arbitrary orthonormal tangent pair.

    Raises
    ------
    MeshError
        For a bad `rings`, `radius` (not a positive finite number), `hk` or
        `normals`, or for `rings` and `radius` given together.

    Notes
    -----
    The neighbourhood: with `rings`, the faces that touch the vertex's
    ``(rings - 1)``-ring; with ``radius=r``, the faces that touch a vertex
    within Euclidean distance r of it (and always its incident faces), the
    ball B(v, r) of the paper [1]_ up to the faces its rim cuts, which count
    whole (the same ball as :func:`normal_cycle_curvature`'s `radius`). A
    fixed r stands still as the mesh is refined, where rings shrink with the
    edges; a larger r averages more (noise, and real features). The ball is
    Euclidean: where two sheets of the surface come closer than r it takes
    faces of both, use `rings` there.

    The tangent-plane restriction is what CGAL 6 does in effect (it adds a
    large multiple of ``u u^T`` to push the normal eigenvalue away). The
    measures converge (to the smooth ones) when the normals do; with exact
    normals on a sphere mu1 gives ``H = 1/R`` to rounding.

    H and K: by default (``hk="tensor"``) those of the principal
    curvatures, the rule every curvlib estimator follows. The paper [1]_
    (and CGAL, which returns them as separate maps) also estimates H and K
    by the scalar measures, ``H = sum mu1 / (2 sum mu0)`` and
    ``K = sum mu2 / sum mu0``; these are not the trace and determinant of
    the anisotropic tensor on a given mesh (they agree only in the limit),
    so on a coarse or sharp mesh they differ from the tensor's (on
    pyvista's airplane by up to 3.9, where the measures' ``|H|`` reaches
    5.8). ``hk="measures"`` returns them in the K and H fields, beside the
    tensor's kmin, kmax: the one documented exception to
    ``H = (kmin + kmax) / 2``, for when the scalar measures themselves are
    wanted (on clean tori their H and K errors are about half the tensor's).

    Pointwise, curvlib's convention (sphere positive); flipping the faces
    (and the normals) negates H, kmin, kmax and swaps kmin with kmax.
    Boundary vertices get the one-sided sums (not NaN). Degenerate faces
    have zero measures. Unreferenced vertices and vertices whose summed
    mu0 is not positive get NaN. The per-face measures are computed on
    blocks of faces (:func:`curvlib._rusink_core.corrected_measures`, the
    anisotropic part symmetrised, six numbers per face) and summed by one
    ``bincount`` per measure, a sparse face-star product or the ball sums.

    References
    ----------
    .. [1] J.-O. Lachaud, D. Coeurjolly, C. Labart, P. Romon, B. Thibert,
       "Lightweight curvature estimation on point clouds with randomized
       corrected curvature measures", 2023; J.-O. Lachaud, P. Romon,
       B. Thibert, D. Coeurjolly, "Interpolated corrected curvature measures
       for polygonal surfaces", SGP 2020.

    Examples
    --------
    >>> import numpy as np, curvlib
    >>> s = curvlib.shapes.icosphere(3, radius=2.0)
    >>> c = curvlib.corrected_curvature(s.V, s.F, normals=s.N)
    >>> bool(np.allclose(c.kmin, 0.5, rtol=0.01) and np.allclose(c.K, 0.25, rtol=0.01))
    True
    >>> bool(np.array_equal(c.H, (c.kmin + c.kmax) / 2) and np.array_equal(c.K, c.kmin * c.kmax))
    True
    >>> m = curvlib.corrected_curvature(s.V, s.F, normals=s.N, hk="measures")
    >>> bool(np.allclose(m.H, 0.5, rtol=1e-12))        # the mu1 measure, exact normals: exact H
    True
    >>> c = curvlib.corrected_curvature(s.V, s.F, radius=0.5)   # a ball of radius 0.5 instead of rings
    >>> bool(np.allclose(c.H, 0.5, rtol=0.05))
    True
    """
    rings, radius = check_rings_or_radius(rings, radius, default_rings=1)
    if radius is None:
        rings = check_rings(rings)
    if hk not in _HK:
        raise MeshError(f"unknown hk {hk!r}; choose one of {', '.join(_HK)}")
    V, F = check_mesh(*mesh_arg(V, F))
    n = len(V)
    VT, FT = np.ascontiguousarray(V.T), np.ascontiguousarray(F.T)
    UT = vertex_normals_cm(VT, FT, n, "max") if normals is None else np.ascontiguousarray(check_normals(normals, n).T)
    X = corrected_measures(VT, FT, UT)
    if radius is not None:   # the faces touching each vertex's ball (as normal_cycle_curvature)
        S = ball_face_sums(V, F, radius, X.T)
    elif rings == 1:  # the incident faces: one bincount per measure
        f = FT.ravel()
        S = np.stack([np.bincount(f, weights=np.tile(x, 3), minlength=n) for x in X])
    else:
        S = star_sums(F, n, rings, X.T)
    m0, m1, m2 = S[0], S[1], S[2]
    M00, M01, M02, M11, M12, M22 = S[3:]
    valid = (m0 > 0) & (dot(UT, UT) > 0.25)
    s0 = np.where(valid, m0, 1.0)
    T1T, T2T = tangent_frames_cm(UT)

    def form(p, q):  # p^T M q for the symmetric M, per vertex
        return (M00 * p[0] * q[0] + M11 * p[1] * q[1] + M22 * p[2] * q[2] + M01 * (p[0] * q[1] + p[1] * q[0])
                + M02 * (p[0] * q[2] + p[2] * q[0]) + M12 * (p[1] * q[2] + p[2] * q[1]))

    a, b, c = -form(T1T, T1T) / s0, -form(T1T, T2T) / s0, -form(T2T, T2T) / s0
    T1, T2 = np.ascontiguousarray(T1T.T), np.ascontiguousarray(T2T.T)
    kmin, kmax, dmin, dmax = principal_from_tensor(a, b, c, T1, T2)
    out = result(kmin, kmax, dmin, dmax, valid)
    if hk == "tensor":
        return out
    H = np.where(valid, m1 / (2 * s0), np.nan)
    K = np.where(valid, m2 / s0, np.nan)
    return Curvature(K, H, out.kmin, out.kmax, out.dmin, out.dmax)

