"""The normal-cycle curvature tensor of Cohen-Steiner & Morvan (2003)."""

import numpy as np

from ._tensor_frames import check_rings, face_star, principal_from_tensor, result, tangent_frames
from .check_mesh import check_mesh
from .dihedral_angles import _dihedral_angles
from .face_normals import _face_normals
from .edges import edges
from ._corners import corners
from .vertex_normals import _vertex_normals

__all__ = ["normal_cycle_curvature"]


def normal_cycle_curvature(V, F, *, rings=2):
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
    rings : int, optional
        Size of the neighbourhood (default 2).

    Returns
    -------
    Curvature
        Named tuple ``(K, H, kmin, kmax, dmin, dmax)``, one row per vertex.
        At umbilics the directions are an arbitrary orthonormal tangent pair.

    Raises
    ------
    MeshError
        If `rings` is not a positive integer.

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
    """
    rings = check_rings(rings)
    V, F = check_mesh(V, F)
    n = len(V)
    topo = edges(F)
    E = topo.E
    d = V[E[:, 1]] - V[E[:, 0]]
    l = np.linalg.norm(d, axis=1)
    # beta l ê ê^T = beta d d^T / l
    c = corners(V, F)  # shared by the dihedral angles, the face areas and the normals
    s = _dihedral_angles(V, F, topo, _face_normals(c)) / np.where(l > 0, l, 1.0)
    Te = s[:, None] * np.stack([d[:, 0] * d[:, 0], d[:, 0] * d[:, 1], d[:, 0] * d[:, 2],
                                d[:, 1] * d[:, 1], d[:, 1] * d[:, 2], d[:, 2] * d[:, 2]], axis=1)
    Te /= np.maximum(topo.count, 1)[:, None]
    Tf = Te[topo.face_edge].sum(axis=1)          # (m, 6): each face's share of its edges
    star = face_star(F, n, rings)
    Tv = star @ Tf
    Av = star @ (0.5 * c.cross_norm[0])
    N = _vertex_normals(c, F, n, "area")
    valid = (Av > 0) & (np.linalg.norm(N, axis=1) > 0.5)
    Tv = Tv / np.where(valid, Av, 1.0)[:, None]
    T1, T2 = tangent_frames(N)
    i0, i1 = [0, 0, 0, 1, 1, 2], [0, 1, 2, 1, 2, 2]
    M = np.empty((n, 3, 3))
    M[:, i0, i1] = Tv
    M[:, i1, i0] = Tv
    a = np.einsum("ni,nij,nj->n", T1, M, T1)
    b = np.einsum("ni,nij,nj->n", T1, M, T2)
    c = np.einsum("ni,nij,nj->n", T2, M, T2)
    kmin, kmax, dmin, dmax = principal_from_tensor(c, -b, a, T1, T2)   # tr(T) I - T
    return result(kmin, kmax, dmin, dmax, valid)
