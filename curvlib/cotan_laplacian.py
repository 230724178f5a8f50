"""The cotangent Laplacian of Proposition 5.7, from positions or from edge lengths."""

import numpy as np

from ._corners import corners
from ._operators import intrinsic_laplacian, laplacian
from ._validate import mesh_arg, some
from .check_mesh import MeshError, check_mesh

__all__ = ["cotan_laplacian", "cotan_laplacian_intrinsic"]


def cotan_laplacian(V, F=None):
    """Cotangent Laplacian ``L`` (sparse, symmetric, negative semi-definite).

    For every edge ij, ``L[i, j] = (cot a_ij + cot b_ij) / 2`` with a_ij, b_ij
    the angles opposite the edge in its (one or two) triangles, and
    ``L[i, i] = -sum_j L[i, j]``, so ``L @ 1 = 0``. Then ``-(L @ V)[i]`` is
    the gradient of the total area with respect to vertex i (Proposition 5.7,
    equation (5.22)): the *integrated* mean curvature normal ``2 H n A_i``
    (:func:`mean_curvature_normal`). ``L`` is the stiffness matrix of the
    Dirichlet energy, ``-u @ L @ u / 2 = 1/2 int |grad u|^2`` for piecewise
    linear u; it has no unit (cotangents) and depends only on the edge
    lengths (see :func:`cotan_laplacian_intrinsic`). Here the cotangents are
    computed from positions, ``(a . b) / |a x b|``, which stays accurate for
    nearly flat triangles, where lengths rounded to eps determine the area
    only to about ``sqrt(eps) l^2`` (the intrinsic version gives the same L
    to rounding on well-shaped meshes).

    Awkward input, in the same spirit as the area functional it differentiates:
    degenerate faces (zero area, see :mod:`curvlib._tol`; any face with a
    zero-length edge) are skipped, i.e. contribute 0; duplicate faces count
    as often as they appear; non-manifold edges sum the cotangents of all
    their faces; unreferenced vertices get an all-zero row and column. At
    boundary edges only one cotangent exists (the natural, Neumann
    boundary condition). Entries can be negative on non-Delaunay meshes.

    Parameters
    ----------
    V : (n, 3) float array
        Vertex positions.
    F : (m, 3) int array
        Triangles (the orientation does not matter).
        Omit it to pass a mesh object (trimesh, PyVista) as `V`.

    Returns
    -------
    L : (n, n) scipy.sparse.csr_matrix
        Exactly symmetric.

    See Also
    --------
    cotan_laplacian_intrinsic : the same from squared edge lengths.
    mass_matrix : the matching diagonal of vertex areas (``M^-1 L`` is the
        pointwise Laplace--Beltrami operator).

    References
    ----------
    .. [1] Chapter 5, §5.7.2, Proposition 5.7.
    .. [2] U. Pinkall and K. Polthier, "Computing discrete minimal surfaces
       and their conjugates", Experimental Mathematics 2(1), 1993.

    Examples
    --------
    >>> import numpy as np, curvlib
    >>> V = np.array([[0., 0, 0], [1, 0, 0], [0, 1, 0]])
    >>> L = curvlib.cotan_laplacian(V, [[0, 1, 2]])
    >>> L.toarray().round(12)         # cot 90° = 0, cot 45° = 1
    array([[-1. ,  0.5,  0.5],
           [ 0.5, -0.5,  0. ],
           [ 0.5,  0. , -0.5]])
    >>> s = curvlib.shapes.icosphere(2)
    >>> L = curvlib.cotan_laplacian(s.V, s.F)
    >>> bool(abs(L @ np.ones(len(s.V))).max() < 1e-12), bool(abs(L - L.T).max() == 0)
    (True, True)
    """
    V, F = check_mesh(*mesh_arg(V, F))
    return laplacian(corners(V, F), F, len(V))


def cotan_laplacian_intrinsic(l_sq, F, n=None):
    """Cotangent Laplacian from squared edge lengths only (no positions).

    The intrinsic core of :func:`cotan_laplacian`: the cotangent of the angle
    opposite the side of squared length ``a2`` is ``(b2 + c2 - a2) / (4 A)``
    with the area ``A`` from Kahan's stable Heron formula, so ``L`` is a
    function of the metric alone (an isometric bending keeps it).
    Degenerate triangles (``2 A <= DEGENERATE * max(l_sq)``, see
    :mod:`curvlib._tol`) are skipped. Lengths determine the area of a nearly
    flat triangle only to about ``sqrt(eps) l^2``: a triangle whose vertices
    are collinear up to rounding may come out with a tiny positive area and
    huge cotangents here; :func:`cotan_laplacian` detects it from the
    positions.

    Parameters
    ----------
    l_sq : (m, 3) float array
        ``l_sq[f, i]``: squared length of the edge of face f opposite corner
        i, as from ``edge_lengths(V, F, squared=True)``.
    F : (m, 3) int array
        Triangles.
    n : int, optional
        Number of vertices (size of L); default ``F.max() + 1``.

    Returns
    -------
    L : (n, n) scipy.sparse.csr_matrix

    Raises
    ------
    MeshError
        If the shapes disagree, `l_sq` holds negative or non-finite values,
        violates the triangle inequality (names the faces), or `F` indexes
        outside ``0..n-1``.

    Examples
    --------
    Two equilateral triangles sharing an edge (a rhombus):

    >>> import numpy as np, curvlib
    >>> L = curvlib.cotan_laplacian_intrinsic(np.ones((2, 3)), [[0, 1, 2], [0, 2, 3]])
    >>> print(float(L[0, 2] * np.sqrt(3)))    # (cot 60° + cot 60°) / 2 = 1/sqrt(3)
    1.0
    """
    F = np.asarray(F)
    if F.ndim != 2 or F.shape[1] != 3 or not np.issubdtype(F.dtype, np.integer):
        raise MeshError(f"F must be an (m, 3) integer array; got shape {F.shape} and dtype {F.dtype}")
    F = F.astype(np.int64)
    if len(F) == 0:
        raise MeshError("F is empty: the mesh has no faces")
    l_sq = np.asarray(l_sq, dtype=np.float64)
    if l_sq.shape != F.shape:
        raise MeshError(f"l_sq must have the shape of F, {F.shape}; got {l_sq.shape}")
    bad = ~np.isfinite(l_sq).all(axis=1) | (l_sq < 0).any(axis=1)
    if bad.any():
        raise MeshError(f"l_sq must hold finite non-negative squared lengths; faces {some(np.flatnonzero(bad))} do not")
    n = int(F.max()) + 1 if n is None else int(n)
    if F.min() < 0 or F.max() >= n:
        raise MeshError(f"F has vertex indices outside 0..{n - 1}")
    return intrinsic_laplacian(l_sq, F, n)
