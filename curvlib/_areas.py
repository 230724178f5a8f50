"""The one ``area=`` vocabulary of the curvature functions, and the dual cells and corner areas it names (private toolkit).

:func:`corner_areas_block` is the one implementation of the mixed, barycentric
and circumcentric corner areas, on a block of faces in the edge convention of
:mod:`curvlib._cm` (``e_i`` opposite corner i); every kernel that needs them
(:mod:`curvlib._cotan_kh`, :mod:`curvlib._rusink_core`, :func:`curvlib.corner_areas`)
calls it.
"""

import numpy as np

from . import _tol
from .check_mesh import MeshError

#: The values ``area=`` takes in every curvlib curvature function that has the option
#: (:func:`curvature` with "cotan", "dihedral" and "rusinkiewicz", :func:`mean_curvature`,
#: :func:`gaussian_curvature`, :func:`rusinkiewicz_curvature`).
AREA_KINDS = ("mixed", "barycentric", "circumcentric", "voronoi")

#: Other names people use for them.
_ALIASES = {"meyer": "mixed", "mixed_voronoi": "mixed", "mixed-voronoi": "mixed", "clipped_voronoi": "voronoi",
            "trimesh2": "voronoi", "circumcentric_voronoi": "circumcentric", "pure_voronoi": "circumcentric"}


def check_area(area):
    """The canonical name of an ``area=`` value (aliases mapped), or a MeshError listing the choices."""
    if isinstance(area, str):
        key = area.lower()
        key = _ALIASES.get(key, key)
        if key in AREA_KINDS:
            return key
    raise MeshError(f"unknown area {area!r}; choose one of {', '.join(AREA_KINDS)} (mixed: Meyer et al.'s "
                    "mixed Voronoi cell, the default; barycentric: a third of each triangle; circumcentric: the "
                    "Voronoi cell, negative beside obtuse angles; voronoi: the Voronoi region clipped to each "
                    "triangle, as trimesh2)")


def corner_areas_block(d, cn, l2, ok, kind, cot=None):
    """The three (b,) corner areas of a block of faces, ``[C_0, C_1, C_2]``, for a canonical `kind` but voronoi.

    `d[i]` is corner i's cosine numerator ``-(e_{i+1} . e_{i+2})`` (unused for
    barycentric), `cn` the doubled areas ``|e1 x e2|``, `l2[i]` the squared
    length ``|e_i|^2`` of the edge opposite corner i, `ok` the non-degenerate
    faces (:func:`curvlib._tol.degenerate`); degenerate faces give 0 to every
    corner. `cot` (optional): the cotangents ``d[i] / cn`` if the caller has
    them (any value on degenerate faces). Circumcentric: ``C_i = (|e_{i+1}|^2 cot_{i+1} + |e_{i+2}|^2 cot_{i+2}) / 8``
    (the part of the Voronoi cell of corner i inside the face); mixed (Meyer et
    al. 2003): that, except in an obtuse face, which gives half its area to the
    obtuse corner and a quarter to each other corner.
    """
    area = 0.5 * cn
    if kind == "barycentric":
        C = area / 3.0
        C = np.where(ok, C, 0.0)
        return [C, C.copy(), C.copy()]
    if cot is None:
        scn = np.where(ok, cn, 1.0)
        cot = [x / scn for x in d]
    C = []
    for i in range(3):
        j, k = (i + 2) % 3, (i + 1) % 3
        c = l2[j] * cot[j]
        c += l2[k] * cot[k]
        c /= 8.0
        C.append(c)
    if kind == "mixed":
        obtuse = [x < 0 for x in d]
        any_obtuse = obtuse[0] | obtuse[1] | obtuse[2]
        if any_obtuse.any():
            half, quarter = area / 2.0, area / 4.0
            C = [np.where(any_obtuse, np.where(obtuse[i], half, quarter), C[i]) for i in range(3)]
    return [np.where(ok, c, 0.0) for c in C]


def voronoi_corner_areas(V, F):
    """(m, 3) trimesh2's corner areas of a checked mesh: each triangle's Voronoi regions clipped to it (0 on degenerate faces)."""
    P = V[F]
    e = np.stack([P[:, 2] - P[:, 1], P[:, 0] - P[:, 2], P[:, 1] - P[:, 0]], axis=1)
    cr = np.linalg.norm(np.cross(e[:, 0], e[:, 1]), axis=1)
    area = 0.5 * cr
    l2 = np.einsum("fij,fij->fi", e, e)
    ew = l2 * (np.roll(l2, -1, axis=1) + np.roll(l2, -2, axis=1) - l2)
    C = np.empty_like(l2)
    s = 0.5 * area / np.where(ew.sum(1) != 0, ew.sum(1), 1.0)
    for j in range(3):
        C[:, j] = s * (ew[:, (j + 1) % 3] + ew[:, (j + 2) % 3])
    for i in range(3):  # obtuse (or right) at corner i: the two others get l^2 tan / 8 of their edge
        j, k = (i + 1) % 3, (i + 2) % 3
        ob = ew[:, i] <= 0
        dj = np.einsum("ij,ij->i", e[:, i], e[:, k])  # for corner j: edges e_i and e_k
        dk = np.einsum("ij,ij->i", e[:, i], e[:, j])
        cj = -0.25 * l2[:, k] * area / np.where(dj != 0, dj, 1.0)
        ck = -0.25 * l2[:, j] * area / np.where(dk != 0, dk, 1.0)
        C[ob, j], C[ob, k] = cj[ob], ck[ob]
        C[ob, i] = area[ob] - cj[ob] - ck[ob]
    C[_tol.degenerate(cr, l2.max(axis=1))] = 0.0
    return C


def corner_area_array(V, F, kind):
    """(m, 3) corner areas of a checked mesh for a canonical `kind`."""
    if kind == "voronoi":
        return voronoi_corner_areas(V, F)
    from .vertex_areas import corner_areas

    return corner_areas(V, F, kind)


def dual_areas(V, F, c, n, kind):
    """(n,) vertex areas of a checked mesh for a canonical `kind` (`c`, the mesh's corners, is not needed)."""
    from ._cotan_kh import vertex_area_sums

    return vertex_area_sums(V, F, kind)
