"""Areas of the dual cells around vertices: mixed, barycentric, circumcentric."""

import numpy as np

from . import _tol
from ._areas import corner_areas_block
from ._corners import corner_sum, corners
from ._cotan_kh import vertex_area_sums
from .check_mesh import MeshError, check_mesh
from ._validate import mesh_arg

__all__ = ["vertex_areas", "corner_areas", "VERTEX_AREA_KINDS"]

#: The kinds of dual cell :func:`vertex_areas` knows.
VERTEX_AREA_KINDS = ("mixed", "barycentric", "circumcentric")


def corner_areas(V, F=None, kind="mixed"):
    """Share of each triangle's area given to each of its corners.

    Parameters
    ----------
    V : (n, 3) float array
        Vertex positions.
    F : (m, 3) int array
        Triangles.
        Omit it to pass a mesh object (trimesh, PyVista) as `V`.
    kind : {"mixed", "barycentric", "circumcentric"}, optional
        ``"barycentric"``: a third of the area to each corner.
        ``"circumcentric"``: the part of the Voronoi cell of the corner inside
        the triangle, ``(|e_ij|^2 cot k + |e_ik|^2 cot j) / 8``; negative at the
        acute corners of an obtuse triangle, whose circumcentre lies outside it.
        ``"mixed"`` (default; Meyer, Desbrun, Schröder & Barr 2003): the
        circumcentric share for non-obtuse triangles; for an obtuse triangle,
        half its area to the obtuse corner and a quarter to each other corner.

    Returns
    -------
    C : (m, 3) float ndarray
        ``C[f, i]`` belongs to vertex ``F[f, i]``. Each row sums to the face
        area (up to rounding). Degenerate faces (zero area, see
        :mod:`curvlib._tol`) give 0 to every corner, for every kind.

    Examples
    --------
    >>> import numpy as np, curvlib
    >>> V = np.array([[0., 0, 0], [4, 0, 0], [2, 1, 0]])   # obtuse at vertex 2
    >>> curvlib.corner_areas(V, [[0, 1, 2]], "mixed")
    array([[0.5, 0.5, 1. ]])
    >>> curvlib.corner_areas(V, [[0, 1, 2]], "circumcentric").round(4)
    array([[-0.25, -0.25,  2.5 ]])
    """
    if kind not in VERTEX_AREA_KINDS:
        raise MeshError(f"unknown vertex area kind {kind!r}; choose one of {', '.join(VERTEX_AREA_KINDS)}")
    V, F = check_mesh(*mesh_arg(V, F))
    return _corner_areas(corners(V, F), kind).T.copy()


def _corner_areas(c, kind):
    """(3, m) corner areas (corner-major) from precomputed :class:`curvlib._corners.Corners` (kind checked).

    Processed in blocks of faces, so that the temporaries stay in cache.
    """
    m = c.dot.shape[1]
    C = np.empty((3, m))
    for s in range(0, m, _BLOCK):
        e = min(m, s + _BLOCK)
        cn = c.cross_norm[0, s:e]
        l2 = c.a2[[1, 2, 0], s:e]   # |e_i|^2, the edge opposite corner i (a_i = e_{i+2})
        ok = ~_tol.degenerate(cn, np.max(l2, axis=0))
        C[:, s:e] = corner_areas_block(c.dot[:, s:e], cn, l2, ok, kind)
    return C


_BLOCK = 1 << 15


def vertex_areas(V, F=None, kind="mixed"):
    """Area of the dual cell of every vertex.

    The pointwise curvatures of curvlib are integrated curvatures divided by
    these areas (see the conventions page of the book).

    Parameters
    ----------
    V : (n, 3) float array
        Vertex positions.
    F : (m, 3) int array
        Triangles.
        Omit it to pass a mesh object (trimesh, PyVista) as `V`.
    kind : {"mixed", "barycentric", "circumcentric"}, optional
        The dual cell; see :func:`corner_areas`. ``"mixed"`` (default) is
        always positive on non-degenerate meshes and sums to the total area.
        ``"circumcentric"`` (the Voronoi cell of (5.17)) can be negative near
        obtuse triangles.

    Returns
    -------
    A : (n,) float ndarray
        One entry per input vertex; 0 at vertices no face references. The
        entries sum to the total area of the mesh, for every kind.

    Examples
    --------
    >>> import numpy as np, curvlib
    >>> V = np.array([[0., 0, 0], [1, 0, 0], [0, 1, 0], [5, 5, 5]])  # vertex 3 unused
    >>> curvlib.vertex_areas(V, [[0, 1, 2]], kind="barycentric").round(4)
    array([0.1667, 0.1667, 0.1667, 0.    ])
    >>> float(curvlib.vertex_areas(V, [[0, 1, 2]]).sum())
    0.5
    """
    if kind not in VERTEX_AREA_KINDS:
        raise MeshError(f"unknown vertex area kind {kind!r}; choose one of {', '.join(VERTEX_AREA_KINDS)}")
    V, F = check_mesh(*mesh_arg(V, F))
    return vertex_area_sums(V, F, kind)


def _vertex_areas(c, F, n, kind):
    """:func:`vertex_areas` of a checked mesh from precomputed corners (kind checked)."""
    return corner_sum(c, _corner_areas(c, kind), n)
