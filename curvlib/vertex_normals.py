"""Unit normals at the vertices of a triangle mesh, four weightings."""

import numpy as np

from ._normals import vertex_normals_cm
from .check_mesh import MeshError, check_mesh
from ._validate import mesh_arg

__all__ = ["vertex_normals", "VERTEX_NORMAL_WEIGHTINGS"]

#: The weightings :func:`vertex_normals` knows.
VERTEX_NORMAL_WEIGHTINGS = ("area", "angle", "max", "uniform")


def vertex_normals(V, F=None, weighting="area"):
    """Unit normal at every vertex: a weighted average of the incident face normals.

    The normal at vertex i is ``N_i / |N_i|`` with ``N_i = sum_f w_{f,i} n_f``,
    summed over the faces f at i, with unit face normals ``n_f`` and the
    corner weights ``w_{f,i}`` of `weighting`.

    Parameters
    ----------
    V : (n, 3) float array
        Vertex positions.
    F : (m, 3) int array
        Triangles; their right-hand normals (:func:`face_normals`) set the side.
        Omit it to pass a mesh object (trimesh, PyVista) as `V`.
    weighting : {"area", "angle", "max", "uniform"}, optional
        Weight of the unit normal of face f at its corner at vertex i:

        - ``"area"`` (default): the area of f (the sum of the unnormalised
          normals ``(v1 - v0) x (v2 - v0)``).
        - ``"angle"``: the interior angle of f at i (Thürmer & Wüthrich 1998).
        - ``"max"`` (Max 1999): the face normal ``a x b`` built from the two
          edge vectors a, b of f at i, divided by ``|a|^2 |b|^2``, i.e. weight
          ``sin(theta) / (|a| |b|)``. Exact (to rounding) at a vertex whose
          neighbours lie on a sphere through it, e.g. every vertex of
          :func:`curvlib.shapes.icosphere`; trimesh2 uses it for
          Rusinkiewicz's estimator.
        - ``"uniform"``: 1.

    Returns
    -------
    N : (n, 3) float ndarray
        Unit normals. The zero vector (never NaN) where no normal is defined:
        at vertices referenced by no face, at vertices all of whose faces are
        degenerate (degenerate faces are skipped by every weighting), and
        where the weighted normals cancel (e.g. a face and its reversed
        duplicate), up to a relative 1e-14 of the summed weights.

    Raises
    ------
    MeshError
        If `weighting` is not one of the four.

    Notes
    -----
    The kernel is :mod:`curvlib._normals` (one cross product per face, in
    blocks of faces), which the curvature estimators share. At a boundary vertex the average is over the faces there are (one-sided).
    On an inconsistently oriented mesh (see :func:`orientation_consistent`)
    the face normals disagree and their average means nothing; orient the
    faces first with :func:`oriented_faces`.

    References
    ----------
    .. [1] N. Max, "Weights for computing vertex normals from facet normals",
       Journal of Graphics Tools 4(2), 1999.

    Examples
    --------
    >>> import numpy as np, curvlib
    >>> s = curvlib.shapes.icosphere(2)
    >>> N = curvlib.vertex_normals(s.V, s.F, weighting="max")
    >>> bool(np.abs(N - s.N).max() < 1e-14)       # exact on a sphere
    True
    >>> bool(np.abs(curvlib.vertex_normals(s.V, s.F) - s.N).max() < 1e-14)
    False
    """
    if weighting not in VERTEX_NORMAL_WEIGHTINGS:
        raise MeshError(f"unknown vertex normal weighting {weighting!r}; choose one of {', '.join(VERTEX_NORMAL_WEIGHTINGS)}")
    V, F = check_mesh(*mesh_arg(V, F))
    NT = vertex_normals_cm(np.ascontiguousarray(V.T), np.ascontiguousarray(F.T), len(V), weighting)
    return np.ascontiguousarray(NT.T)


