"""Areas of the dual cells around vertices: mixed, barycentric, circumcentric."""

import numpy as np

from . import _tol
from ._corners import corner_sum, corners
from .check_mesh import MeshError, _some, check_mesh, _mesh_arg

__all__ = ["vertex_areas", "corner_areas", "VERTEX_AREA_KINDS"]

#: The kinds of dual cell :func:`vertex_areas` knows.
VERTEX_AREA_KINDS = ("mixed", "barycentric", "circumcentric")

_NEXT1, _NEXT2 = [1, 2, 0], [2, 0, 1]  # column i -> i+1, i+2 (np.roll(x, -1), np.roll(x, -2))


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
    V, F = check_mesh(*_mesh_arg(V, F))
    return _corner_areas(corners(V, F), kind).T.copy()


def _corner_areas(c, kind):
    """(3, m) corner areas (corner-major) from precomputed :class:`curvlib._corners.Corners` (kind checked).

    Processed in blocks of faces, so that the temporaries stay in cache.
    """
    m = c.dot.shape[1]
    C = np.empty((3, m))
    for s in range(0, m, _BLOCK):
        e = min(m, s + _BLOCK)
        C[:, s:e] = _corner_areas_block(c.dot[:, s:e], c.cross_norm[0, s:e], c.a2[:, s:e], kind)
    return C


_BLOCK = 1 << 15


def _corner_areas_block(dot, cross2, l_sq, kind):
    """Corner areas of some faces: ``dot[i]`` = a_i . b_i, ``cross2`` = |a x b|, ``l_sq[i]`` = |a_i|^2 (each (3, k) or (k,))."""
    area = 0.5 * cross2
    scale = np.max(l_sq, axis=0)
    degenerate = cross2 <= _tol.DEGENERATE * scale
    if kind == "barycentric":
        C = np.repeat(area[None, :] / 3.0, 3, axis=0)
    else:
        safe = np.where(degenerate, 1.0, cross2)
        cot = dot / safe  # cot of the angle at each corner
        # corner i: edge (i, i+1) has the opposite angle at i+2, edge (i, i+2) at i+1
        C = (l_sq * cot[_NEXT2] + l_sq[_NEXT2] * cot[_NEXT1]) / 8.0
        if kind == "mixed":
            obtuse = dot < 0
            any_obtuse = obtuse.any(axis=0)
            if any_obtuse.any():
                fallback = np.where(obtuse, area / 2.0, area / 4.0)
                C = np.where(any_obtuse, fallback, C)
    if degenerate.any():
        C[:, degenerate] = 0.0
    return C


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
    V, F = check_mesh(*_mesh_arg(V, F))
    return _vertex_areas(corners(V, F), F, len(V), kind)


def _referenced_with_area(F, A, kind, what="curvature"):
    """The referenced vertices (an (n,) mask) of a mesh whose dual cells `A` are all positive there,
    or the MeshError that names the vertices without (`what` names the pointwise quantity)."""
    referenced = np.bincount(np.asarray(F).ravel(), minlength=len(A)) > 0
    zero = referenced & ~(A > 0)
    if zero.any():
        raise MeshError(
            f"vertices {_some(np.flatnonzero(zero))} have a {kind} dual cell of area <= 0, "
            f"so their pointwise {what} is undefined ("
            + ("all their faces are degenerate: drop those faces, e.g. with curvlib.clean_mesh, or use "
               "integrated=True)" if kind == "mixed" else "use integrated=True, or the default area='mixed')")
        )
    return referenced


def _vertex_areas(c, F, n, kind):
    """:func:`vertex_areas` of a checked mesh from precomputed corners (kind checked)."""
    return corner_sum(c, _corner_areas(c, kind), n)
