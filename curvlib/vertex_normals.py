"""Unit normals at the vertices of a triangle mesh, four weightings."""

import numpy as np

from ._normals import vertex_normals_cm
from .check_mesh import MeshError, check_mesh, _mesh_arg

__all__ = ["vertex_normals", "VERTEX_NORMAL_WEIGHTINGS"]

#: The weightings :func:`vertex_normals` knows.
VERTEX_NORMAL_WEIGHTINGS = ("area", "angle", "max", "uniform")


def vertex_normals(V, F=None, weighting="area"):
    """Unit normal at every vertex: a weighted average of the incident face normals.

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
    At a boundary vertex the average is over the faces there are (one-sided).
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
    V, F = check_mesh(*_mesh_arg(V, F))
    NT = vertex_normals_cm(np.ascontiguousarray(V.T), np.ascontiguousarray(F.T), len(V), weighting)
    return np.ascontiguousarray(NT.T)



def _vertex_normals(cs, F, n, weighting):
    """Transition shim, deleted once face_second_fundamental_forms calls ``_normals.vertex_normals_cm``.

    (n, 3) :func:`vertex_normals` from the corners of :mod:`curvlib._corners`
    (``a_i`` = edge i -> i+1, so ``e_{i+2} = a_i``), through the one kernel's
    block function.
    """
    from ._normals import corner_weights, normalise
    from . import _tol

    e = tuple(cs.a[:, (i + 1) % 3] for i in range(3))
    l2 = [cs.a2[(i + 1) % 3] for i in range(3)]
    c = tuple(cs.cross[k, 0] for k in range(3))
    cn = cs.cross_norm[0]
    ok = ~_tol.degenerate(cn, cs.a2.max(axis=0))
    w = corner_weights(e, l2, cn, ok, weighting)
    N = np.stack([np.bincount(cs.f, weights=(w * c[k]).ravel(), minlength=n) for k in range(3)])
    return np.ascontiguousarray(normalise(N, np.bincount(cs.f, weights=(w * cn).ravel(), minlength=n)).T)
