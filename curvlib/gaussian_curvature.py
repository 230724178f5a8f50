"""Discrete Gaussian curvature from the angle defect."""

from ._areas import check_area
from ._cotan_kh import cotan_kh
from .check_mesh import check_mesh
from ._validate import mesh_arg

__all__ = ["gaussian_curvature"]


def gaussian_curvature(V, F=None, *, integrated=False, area="mixed"):
    """Gaussian curvature K at every vertex from the angle defect (5.17).

    Integrated (``integrated=True``): the angle defect ``2 pi - sum(theta)``,
    dimensionless, the integral of K over the vertex's dual cell. Pointwise
    (default): the defect divided by the vertex area, in 1/length^2. The sign
    does not depend on the orientation: positive at convex vertices,
    negative at saddles; a sphere of radius R gives about 1/R^2.

    Boundary vertices get 0 (their turning angle is
    :func:`boundary_geodesic_curvature`). Unreferenced vertices (no face
    uses them) get NaN pointwise, as from every curvature method of
    :func:`curvature`: there is no surface there to estimate K on; their
    integrated value is 0, the integral over an empty cell (their vertex
    area is 0), so sums such as Gauss--Bonnet need no special case.

    Parameters
    ----------
    V : (n, 3) float array
        Vertex positions.
    F : (m, 3) int array
        Triangles.
        Omit it to pass a mesh object (trimesh, PyVista) as `V`.
    integrated : bool, optional
        Return the integrated value (angle defect) instead of the pointwise one.
    area : {"mixed", "barycentric", "circumcentric", "voronoi"}, optional
        Dual cell for the pointwise value (:data:`AREA_KINDS`, as every
        curvature function; see :func:`mean_curvature`).

    Returns
    -------
    K : (n,) float ndarray
        One entry per input vertex; pointwise, NaN exactly at the
        unreferenced vertices.

    Raises
    ------
    MeshError
        For a pointwise value at a referenced vertex whose dual cell has zero
        or negative area (all its faces degenerate, or a circumcentric cell on
        an obtuse mesh); the integrated value is always defined.

    See Also
    --------
    angle_defect, vertex_areas

    Examples
    --------
    >>> import numpy as np, curvlib
    >>> s = curvlib.shapes.icosphere(4, radius=2.0)
    >>> K = curvlib.gaussian_curvature(s.V, s.F)
    >>> bool(np.allclose(K, s.K, rtol=0.02))       # exact value 1/R^2 = 0.25
    True
    >>> total = curvlib.gaussian_curvature(s.V, s.F, integrated=True).sum()
    >>> bool(abs(total - 4 * np.pi) < 1e-10)        # Gauss-Bonnet
    True
    >>> V = np.vstack([s.V, [[5.0, 5, 5]]])          # one vertex no face uses
    >>> K = curvlib.gaussian_curvature(V, s.F)
    >>> bool(np.isnan(K[-1])), bool(np.isfinite(K[:-1]).all())
    (True, True)
    """
    V, F = check_mesh(*mesh_arg(V, F))
    if not integrated:
        area = check_area(area)
    return cotan_kh(V, F, area, h=None, integrated=integrated)[0]
