"""Discrete mean curvature at the vertices: cotangent (area gradient) or dihedral (edge) formula."""

from ._areas import check_area
from ._cotan_kh import cotan_kh
from .check_mesh import check_mesh, MeshError
from ._validate import mesh_arg

__all__ = ["mean_curvature", "MEAN_CURVATURE_METHODS"]

#: The methods :func:`mean_curvature` knows.
MEAN_CURVATURE_METHODS = ("cotan", "dihedral")


def mean_curvature(V, F=None, *, method="cotan", integrated=False, area="mixed"):
    """Mean curvature H at every vertex, ``H = (kmin + kmax) / 2``.

    Sign convention: positive where the surface is convex with respect to
    the faces' right-hand normals, so a sphere with outward normals has
    ``H = 1/R``; reversing every face negates H. Scaling the mesh by s
    scales the pointwise H by 1/s and the integrated H by s.

    ``method="cotan"`` (default, §5.7.2, Proposition 5.7): the area gradient
    projected on the Max vertex normal n_i, ``H_i = (grad_i A) . n_i / (2 A_i)``
    with ``grad_i A = -(L V)_i`` (:func:`mean_curvature_normal`) and A_i the
    vertex area (errata 4: the 1/2 is not optional). ``method="dihedral"``
    (the edge formula): ``H_i = sum_{e at i} l_e theta_e / (4 A_i)``, theta_e the
    dihedral angle of edge e (:func:`dihedral_angles`). Integrated: without
    the division by A_i.

    Parameters
    ----------
    V : (n, 3) float array
        Vertex positions.
    F : (m, 3) int array
        Triangles, consistently oriented (the orientation sets the sign).
        Omit it to pass a mesh object (trimesh, PyVista) as `V`.
    method : {"cotan", "dihedral"}, optional
        See above.
    integrated : bool, optional
        Return the integral of H over each vertex's dual cell (units of
        length) instead of the pointwise value (1/length).
    area : {"mixed", "barycentric", "circumcentric", "voronoi"}, optional
        The dual cell for the pointwise value (:data:`AREA_KINDS`, the
        vocabulary of every curvature function; the first three as
        :func:`vertex_areas`, ``"voronoi"`` the Voronoi regions clipped to
        the triangles, as trimesh2).

    Returns
    -------
    H : (n,) float ndarray
        One value per input vertex; pointwise, NaN exactly at the
        unreferenced vertices.

    Raises
    ------
    MeshError
        If the faces are not consistently oriented (names the edges; repair
        with :func:`oriented_faces`: H has no sign otherwise); for a
        pointwise value at a referenced vertex whose dual cell has zero or
        negative area (all its faces degenerate, or a circumcentric cell);
        for an unknown `method`.

    See Also
    --------
    mean_curvature_normal, dihedral_angles, gaussian_curvature,
    principal_curvatures_from_hk

    Notes
    -----
    "cotan": ``-(L V)_i`` approximates ``2 H n A_i``; n_i is
    :func:`vertex_normals` with Max's weights. With mixed areas it is exact
    (to rounding) at every vertex of a mesh inscribed in a sphere whose
    triangles are not obtuse: there the mixed area is the Voronoi area
    ``sum_j w_j |p - q_j|^2 / 4`` and ``(p - q_j) . n = |p - q_j|^2 / (2R)``.

    "dihedral" (the Steiner / normal-cycle formula the chapter alludes to):
    every edge carries the integrated mean curvature ``l_e theta_e / 2``,
    shared equally by its two end points. Converges on regular meshes only
    to about a few per cent on a sphere (it sees the bending of the edges,
    not the vertex's position).

    Boundary vertices get one-sided values: "cotan" projects the true area
    gradient (whose tangential part pulls the boundary inward) on the
    normal, so a flat patch gives 0 up to rounding at the boundary too;
    "dihedral" has no contribution from boundary edges. Neither is the H of
    a surface continued past the boundary. Unreferenced vertices (no face
    uses them) get NaN pointwise, as from every curvature method of
    :func:`curvature` (there is no surface there), and 0 integrated (the
    integral over an empty cell: their vertex area is 0).

    Both methods, and the areas, come from one blocked pass over the faces
    (:mod:`curvlib._cotan_kh`, shared with :func:`curvature`), which computes
    only what H needs.

    References
    ----------
    .. [1] Chapter 5, §5.5.1 and §5.7.2.
    .. [2] M. Meyer, M. Desbrun, P. Schröder, A. Barr, "Discrete
       differential-geometry operators for triangulated 2-manifolds", 2003.

    Examples
    --------
    >>> import numpy as np, curvlib
    >>> s = curvlib.shapes.icosphere(3, radius=2.0)
    >>> H = curvlib.mean_curvature(s.V, s.F)
    >>> bool(np.allclose(H, 0.5, rtol=1e-12))              # exact on the sphere
    True
    >>> total = curvlib.mean_curvature(s.V, s.F, method="dihedral", integrated=True).sum()
    >>> round(float(total / (4 * np.pi * 2.0)), 3)         # int H dA = 4 pi R
    0.998
    >>> H = curvlib.mean_curvature(np.vstack([s.V, [[5.0, 5, 5]]]), s.F)   # a vertex no face uses
    >>> bool(np.isnan(H[-1])), bool(np.allclose(H[:-1], 0.5))
    (True, True)
    """
    if method not in MEAN_CURVATURE_METHODS:
        raise MeshError(f"unknown mean curvature method {method!r}; choose one of {', '.join(MEAN_CURVATURE_METHODS)}")
    V, F = check_mesh(*mesh_arg(V, F))
    if not integrated:
        area = check_area(area)
    return cotan_kh(V, F, area, h=method, k=False, integrated=integrated)[1]
