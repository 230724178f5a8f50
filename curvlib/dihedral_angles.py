"""Signed dihedral (bending) angles at the edges of a triangle mesh."""

import numpy as np

from ._halfedge import edge_dihedral_angles
from .check_mesh import check_mesh
from ._validate import mesh_arg
from .edges import edges

__all__ = ["dihedral_angles"]


def dihedral_angles(V, F=None):
    """Signed angle between the normals of the two faces at every edge.

    At an edge e with unit face normals n1, n2 on its two faces, traversed
    as the vector e by the first::

        theta_e = atan2((n1 x n2) . e, (n1 . n2) |e|),

    the angle by which the normal turns across e (pi minus the interior
    dihedral angle): 0 where the two faces are coplanar, positive where the
    surface is convex with respect to the normals (a ridge, seen from the
    side the normals point to; every edge of a convex polyhedron with
    outward normals), negative at a valley, in ``(-pi, pi]``. ``l_e theta_e / 2``
    is the integrated mean curvature of the edge (Steiner's formula), see
    ``mean_curvature(method="dihedral")``.

    Parameters
    ----------
    V : (n, 3) float array
        Vertex positions.
    F : (m, 3) int array
        Triangles.
        Omit it to pass a mesh object (trimesh, PyVista) as `V`.

    Returns
    -------
    theta : (k,) float ndarray
        One angle per unique edge, aligned with ``curvlib.edges(F).E``;
        radians. Flipping the orientation of all faces negates it.

    Notes
    -----
    Edges without a defined angle get 0 (never NaN): boundary edges (one
    face); non-manifold edges (three or more faces, including edges of
    duplicated faces); edges whose two faces are inconsistently oriented
    (see :func:`misoriented_edges`: the sign is undefined there); edges
    next to a degenerate face (no normal, see :func:`face_normals`).

    The angle is computed on half-edges (:mod:`curvlib._halfedge`): the two
    half-edges of an edge give the same number to the last bit, since the
    cross product and the edge vector both change sign.

    Examples
    --------
    Two unit squares' halves folded to a right angle along the x-axis:

    >>> import numpy as np, curvlib
    >>> V = np.array([[0., 0, 0], [1, 0, 0], [0, 1, 0], [0, 0, -1]])
    >>> F = [[0, 1, 2], [1, 0, 3]]
    >>> E = curvlib.edges(F).E
    >>> theta = curvlib.dihedral_angles(V, F)
    >>> E[theta != 0].tolist(), float(theta.max() / (np.pi / 2))
    ([[0, 1]], 1.0)
    """
    V, F = check_mesh(*mesh_arg(V, F))
    topo = edges(F)
    return edge_dihedral_angles(np.ascontiguousarray(V.T), np.ascontiguousarray(F.T), topo.face_edge, len(topo.E))
