"""The normal-cycle curvature tensor of Cohen-Steiner & Morvan (2003)."""

import numpy as np

from ._halfedge import twins
from ._ncycle_core import face_normals_and_area_normals, face_tensors
from ._neighbourhoods import ball_face_sums, check_rings_or_radius, star_sums
from ._rusink_core import _dot
from ._tensor_frames import _tangent_frames_cm, check_rings, principal_from_tensor, result
from .check_mesh import check_mesh, _mesh_arg

__all__ = ["normal_cycle_curvature"]


def normal_cycle_curvature(V, F=None, *, rings=None, radius=None):
    """Principal curvatures and directions from the normal-cycle tensor (Cohen-Steiner & Morvan 2003).

    Every edge e carries the tensor ``beta_e l_e ê ê^T``: its signed dihedral
    angle (:func:`dihedral_angles`, positive where convex with respect to
    the normals), its length and its unit direction. Over a neighbourhood B
    of a vertex, ``T = (1 / |B|) sum_e beta_e |e ∩ B| ê ê^T`` approximates
    ``kmax dmin dmin^T + kmin dmax dmax^T`` (directions *swapped*: a
    cylinder's edges along the axis bend, those around it do not, so the
    eigenvector of the larger eigenvalue is the direction of minimum
    curvature). Restricted to the vertex's tangent plane (area-weighted
    normal, orthonormal frame), ``tr(T) I - T`` is the curvature tensor
    with the directions in place; its eigen-decomposition gives kmin <= kmax,
    dmin, dmax. Its trace ``sum beta l / |B|`` is ``2 H``, the dihedral mean
    curvature.

    The neighbourhood B is the union of the faces that touch the
    ``(rings - 1)``-ring of the vertex (``rings=1``: the faces incident to
    it; default 2). Each edge is shared equally by its faces, so edges
    inside B count fully and edges on its rim by half, and ``|B|`` is the
    area of those faces: B is a polygonal stand-in for the paper's ball.
    With ``radius=r`` instead, B is the union of the faces that touch a
    vertex within Euclidean distance r of the vertex (and always the faces
    incident to it): the paper's ball B(v, r) up to the faces its rim
    cuts, which are counted whole. As with the rings, the estimate is the
    average of the curvature over B, so a larger r smooths more (noise,
    and real features); a fixed r stands still as the mesh is refined,
    where rings shrink with the edges. The ball is Euclidean: where two
    sheets of the surface come closer than r it takes faces of both, use
    `rings` there.

    Pointwise, curvlib's convention: a sphere gives ``kmin = kmax = 1/R``, a
    cylinder ``0`` along its axis and ``1/R`` around it; flipping the faces
    negates and swaps kmin and kmax. ``K = kmin kmax``,
    ``H = (kmin + kmax) / 2``. Boundary edges (and non-manifold,
    misoriented or degenerate-face edges, see :func:`dihedral_angles`)
    carry no bending, so boundary vertices get a biased, one-sided estimate
    (not NaN). Unreferenced vertices, and vertices whose neighbourhood has
    zero area, get NaN.

    Parameters
    ----------
    V : (n, 3) float array
        Vertex positions.
    F : (m, 3) int array
        Triangles, consistently oriented.
        Omit it to pass a mesh object (trimesh, PyVista) as `V`.
    rings : int, optional
        Size of the neighbourhood (default 2).
    radius : float, optional
        Instead of `rings`: a metric neighbourhood, in the mesh's length
        unit (see above; as :func:`quadric_curvature`'s `radius`).

    Returns
    -------
    Curvature
        Named tuple ``(K, H, kmin, kmax, dmin, dmax)``, one row per vertex.
        At umbilics the directions are an arbitrary orthonormal tangent pair.

    Raises
    ------
    MeshError
        If `rings` is not a positive integer, `radius` is not a positive
        finite number, or both are given.

    References
    ----------
    .. [1] D. Cohen-Steiner, J.-M. Morvan, "Restricted Delaunay
       triangulations and normal cycle", SoCG 2003.

    Examples
    --------
    >>> import numpy as np, curvlib
    >>> s = curvlib.shapes.icosphere(4, radius=2.0)
    >>> c = curvlib.normal_cycle_curvature(s.V, s.F)
    >>> bool(np.allclose(c.kmin, 0.5, rtol=0.05) and np.allclose(c.kmax, 0.5, rtol=0.05))
    True
    >>> c = curvlib.normal_cycle_curvature(s.V, s.F, radius=0.3)   # a ball of radius 0.3 instead of rings
    >>> bool(np.allclose(c.H, 0.5, rtol=0.05))
    True
    """
    rings, radius = check_rings_or_radius(rings, radius)
    if radius is None:
        rings = check_rings(rings)
    V, F = check_mesh(*_mesh_arg(V, F))
    n = len(V)
    # blocked per-face kernels on half-edges, see _ncycle_core
    VT, FT = np.ascontiguousarray(V.T), np.ascontiguousarray(F.T)
    twin, lo, hi = twins(FT, n)
    nfT, cn0, NT = face_normals_and_area_normals(VT, FT, n)
    Tf = face_tensors(VT, FT, nfT, cn0, twin)     # (m, 7): each face's tensor share (6) and area
    if radius is None:
        S = star_sums(F, n, rings, Tf, edges=(lo, hi))    # (7, n): their sums over the neighbourhoods
    else:
        S = ball_face_sums(V, F, radius, Tf)
    Av = S[6]
    valid = (Av > 0) & (np.sqrt(_dot(NT, NT)) > 0.5)
    Tv = S[:6] / np.where(valid, Av, 1.0)
    T1, T2 = _tangent_frames_cm(NT)
    xx, xy, xz, yy, yz, zz = Tv
    rows = ((xx, xy, xz), (xy, yy, yz), (xz, yz, zz))
    MT1 = [r[0] * T1[0] + r[1] * T1[1] + r[2] * T1[2] for r in rows]
    MT2 = [r[0] * T2[0] + r[1] * T2[1] + r[2] * T2[2] for r in rows]
    a = _dot(T1, MT1)
    b = _dot(T2, MT1)
    c = _dot(T2, MT2)
    kmin, kmax, dmin, dmax = principal_from_tensor(c, -b, a, T1.T, T2.T)   # tr(T) I - T
    return result(kmin, kmax, dmin, dmax, valid)

