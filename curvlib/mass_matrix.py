"""Mass matrices: lumped (vertex areas) or the full piecewise-linear Galerkin one."""

from ._operators import mass
from ._validate import mesh_arg
from .check_mesh import MeshError, check_mesh
from .vertex_areas import VERTEX_AREA_KINDS

__all__ = ["mass_matrix", "MASS_MATRIX_KINDS"]

#: The kinds :func:`mass_matrix` knows: the lumped vertex areas and ``"full"``.
MASS_MATRIX_KINDS = VERTEX_AREA_KINDS + ("full",)


def mass_matrix(V, F=None, kind="mixed"):
    """Mass matrix M of a triangle mesh (units: length squared).

    Lumped kinds (``"mixed"``, the default, ``"barycentric"``,
    ``"circumcentric"``) give the diagonal matrix of :func:`vertex_areas`;
    ``M^-1 L`` with :func:`cotan_laplacian` is then the pointwise
    Laplace--Beltrami operator, and ``-(M^-1 L V)`` is the mean curvature
    normal ``2 H n`` (not ``H n``). ``"full"`` is the Galerkin mass matrix of
    piecewise-linear hat functions, ``M[i, j] = int phi_i phi_j``: area/6 on
    the diagonal and area/12 off it, per face.

    Every kind sums (all entries) to the total area. Degenerate faces
    contribute 0; unreferenced vertices get a zero row (so M is singular
    there: drop them or use ``integrated=True`` quantities).

    Parameters
    ----------
    V : (n, 3) float array
        Vertex positions.
    F : (m, 3) int array
        Triangles.
        Omit it to pass a mesh object (trimesh, PyVista) as `V`.
    kind : {"mixed", "barycentric", "circumcentric", "full"}, optional
        See above and :func:`corner_areas`.

    Returns
    -------
    M : (n, n) scipy.sparse.csr_matrix
        Symmetric; diagonal except for ``kind="full"``.

    Examples
    --------
    >>> import numpy as np, curvlib
    >>> V = np.array([[0., 0, 0], [1, 0, 0], [0, 1, 0]])
    >>> curvlib.mass_matrix(V, [[0, 1, 2]], "barycentric").diagonal().round(4)
    array([0.1667, 0.1667, 0.1667])
    >>> M = curvlib.mass_matrix(V, [[0, 1, 2]], "full")
    >>> float(M.sum()), float(M[0, 0] * 12)       # area 1/2; area/6 = 1/12
    (0.5, 1.0)
    """
    if kind not in MASS_MATRIX_KINDS:
        raise MeshError(f"unknown mass matrix kind {kind!r}; choose one of {', '.join(MASS_MATRIX_KINDS)}")
    V, F = check_mesh(*mesh_arg(V, F))
    return mass(V, F, kind)

