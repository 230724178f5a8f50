"""The integrated mean curvature normal: the gradient of total area (Proposition 5.7)."""

from .check_mesh import check_mesh
from ._validate import mesh_arg
from ._corners import corners
from ._operators import area_gradient, corner_cotangents

__all__ = ["mean_curvature_normal"]


def mean_curvature_normal(V, F=None):
    """Gradient of the total surface area with respect to every vertex, ``-(L @ V)``.

    Proposition 5.7 / equation (5.22): ``grad_p A = 1/2 sum_j (cot a_j + cot
    b_j) (p - q_j)``, with L the :func:`cotan_laplacian`. This is an
    *integrated* quantity (units of length): at an interior vertex it
    approximates ``2 H n A_p``, the mean curvature normal ``2 H n``
    integrated over the vertex's dual cell (conventions: sphere positive
    with outward normals, ``H = (kmin + kmax) / 2``, hence the 2; errata 4).
    Divide by ``2 * vertex_areas`` for the pointwise ``H n``. It does not
    depend on the orientation of the faces. On a convex surface it points
    outward (pushing a vertex out increases the area); mean curvature flow
    moves the vertices along ``-grad A``.

    At a boundary vertex it is the exact area gradient too, which has a
    tangential part (pulling the boundary inward) besides the one-sided
    normal part; :func:`mean_curvature` keeps only the normal component.
    Degenerate faces contribute 0, duplicate faces count twice, unreferenced
    vertices get 0 (as in :func:`cotan_laplacian`): moving a vertex no face
    uses does not change the area, so 0 is the exact gradient there, not a
    missing estimate (the pointwise :func:`mean_curvature` is NaN there).

    Parameters
    ----------
    V : (n, 3) float array
        Vertex positions.
    F : (m, 3) int array
        Triangles.
        Omit it to pass a mesh object (trimesh, PyVista) as `V`.

    Returns
    -------
    HN : (n, 3) float ndarray
        ``HN[i] = grad_{V[i]} sum(face_areas(V, F))``.

    See Also
    --------
    mean_curvature, cotan_laplacian

    References
    ----------
    .. [1] Chapter 5, §5.7.2, Proposition 5.7.

    Examples
    --------
    On a sphere of radius R the vector is ``2 (1/R) n`` times the vertex area:

    >>> import numpy as np, curvlib
    >>> s = curvlib.shapes.icosphere(3, radius=2.0)
    >>> HN = curvlib.mean_curvature_normal(s.V, s.F)
    >>> A = curvlib.vertex_areas(s.V, s.F)
    >>> H = np.einsum("ij,ij->i", HN, s.N) / (2 * A)
    >>> bool(np.allclose(H, 1 / 2.0, rtol=1e-12))        # exact: see mean_curvature
    True
    """
    V, F = check_mesh(*mesh_arg(V, F))
    # sum_j w_ij (V_i - V_j) equals -(L V)_i, but differences first avoid the
    # cancellation of |V| ~ R down to |L V| ~ h^2 / R (error eps R / h, not eps R^2 / h^2);
    # summed face by face, without assembling L
    c = corners(V, F)
    cot, _ = corner_cotangents(c)
    return area_gradient(cot, c, F, len(V))
