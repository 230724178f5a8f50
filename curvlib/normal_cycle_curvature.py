"""The normal-cycle curvature tensor of Cohen-Steiner & Morvan (2003)."""

from ._ncycle_core import normal_cycle
from ._neighbourhoods import check_rings_or_radius
from ._tensor_frames import check_rings, result
from .check_mesh import check_mesh
from ._validate import mesh_arg

__all__ = ["normal_cycle_curvature"]


def normal_cycle_curvature(V, F=None, *, rings=None, radius=None):
    """Principal curvatures and directions from the normal-cycle tensor (Cohen-Steiner & Morvan 2003).

    Over a neighbourhood B of a vertex the normal cycle gives the tensor::

        T(B) = 1/|B| sum_e beta(e) |e ∩ B| ê ê^T,

    summed over the edges e, with ``beta(e)`` the signed dihedral angle at e
    (:func:`dihedral_angles`, positive where convex with respect to the
    normals), ``|e ∩ B|`` the length of e inside B and ê its unit direction.
    T approximates ``kmax dmin dmin^T + kmin dmax dmax^T`` (the directions
    swapped), so on the tangent plane of the vertex normal ``tr(T) I - T`` is
    the curvature tensor; its eigenpairs are kmin <= kmax, dmin, dmax. Its
    trace ``sum beta l / |B|`` is ``2 H``.

    B is the union of the faces touching the ``(rings - 1)``-ring of the
    vertex (``rings=1``: the faces at it; default 2), or with ``radius=r``
    the faces touching a vertex within distance r (see Notes).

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
        unit (as :func:`quadric_curvature`'s `radius`).

    Returns
    -------
    Curvature
        Named tuple ``(K, H, kmin, kmax, dmin, dmax)``, one row per vertex,
        ``K = kmin kmax``, ``H = (kmin + kmax) / 2``. At umbilics the
        directions are an arbitrary orthonormal tangent pair.

    Raises
    ------
    MeshError
        If `rings` is not a positive integer, `radius` is not a positive
        finite number, or both are given.

    Notes
    -----
    *Neighbourhoods.* Each edge is shared equally by its faces, so edges
    inside B count fully and edges on its rim by half, and ``|B|`` is the
    area of B's faces: a polygonal stand-in for the paper's ball. The
    radius neighbourhood is the paper's ball B(v, r) up to the faces its
    rim cuts (counted whole), and always includes the faces at v. Either
    way the estimate averages the curvature over B, so a larger B smooths
    more; a fixed r stays put as the mesh is refined, where rings shrink
    with the edges. The ball is Euclidean: where two sheets come closer
    than r it takes faces of both; use `rings` there.

    *Conventions.* A sphere of radius R gives ``kmin = kmax = 1/R``, a
    cylinder 0 along its axis and 1/R around it (a cylinder's edges along
    the axis bend, those around it do not, hence the swap above); flipping
    the faces negates and swaps kmin and kmax. The tangent plane is that of
    the area-weighted vertex normal (:func:`vertex_normals`). Boundary
    edges (and non-manifold, misoriented or degenerate-face edges, see
    :func:`dihedral_angles`) carry no bending, so boundary vertices get a
    biased, one-sided estimate (not NaN). Unreferenced vertices, and
    vertices whose neighbourhood has zero area, get NaN.

    *Implementation* (:mod:`curvlib._ncycle_core`): no unique-edge table;
    every face adds, for each of its half-edges, half of the edge's tensor,
    from the normal of the face across (:mod:`curvlib._halfedge`), in
    blocks of faces; the face shares are then summed over the
    neighbourhoods by sparse products.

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
    V, F = check_mesh(*mesh_arg(V, F))
    return result(*normal_cycle(V, F, rings, radius))
