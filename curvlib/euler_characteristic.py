"""Euler characteristic of a triangle mesh."""

import numpy as np

from ._validate import mesh_arg
from .check_mesh import check_mesh
from .edges import edges

__all__ = ["euler_characteristic"]


def euler_characteristic(V, F=None):
    """Euler characteristic ``chi = V - E + F`` of the surface the faces define.

    ``V`` counts the vertices referenced by at least one face (unreferenced
    vertices are not part of the surface), ``E`` the distinct undirected
    edges, ``F`` the faces. For a compact orientable surface of genus ``g``
    with ``b`` boundary curves, ``chi = 2 - 2g - b``.

    Parameters
    ----------
    V : (n, 3) float array
        Vertex positions (only their number matters).
    F : (m, 3) int array
        Triangles.
        Omit it to pass a mesh object (trimesh, PyVista) as `V`.

    Returns
    -------
    chi : int

    Examples
    --------
    >>> import curvlib
    >>> s = curvlib.shapes.icosphere(2)
    >>> curvlib.euler_characteristic(s.V, s.F)
    2
    >>> t = curvlib.shapes.torus()
    >>> curvlib.euler_characteristic(t.V, t.F)
    0
    """
    V, F = check_mesh(*mesh_arg(V, F))
    nv = int(np.count_nonzero(np.bincount(F.ravel(), minlength=len(V))))
    return nv - len(edges(F).E) + len(F)
