"""The one ``area=`` vocabulary of the curvature functions, and the dual cells and corner areas it names."""

import numpy as np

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


def corner_area_array(V, F, kind):
    """(m, 3) corner areas of a checked mesh for a canonical `kind`."""
    if kind == "voronoi":
        from .rusinkiewicz_curvature import _voronoi_corner_areas

        return _voronoi_corner_areas(V, F)
    from .vertex_areas import corner_areas

    return corner_areas(V, F, kind)


def dual_areas(V, F, c, n, kind):
    """(n,) vertex areas for a canonical `kind` (`c`: the mesh's precomputed corners)."""
    if kind == "voronoi":
        C = corner_area_array(V, F, kind)
        return np.bincount(F.ravel(), weights=C.ravel(), minlength=n)
    from .vertex_areas import _vertex_areas

    return _vertex_areas(c, F, n, kind)
