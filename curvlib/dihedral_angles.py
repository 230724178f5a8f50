"""Signed dihedral (bending) angles at the edges of a triangle mesh."""

import numpy as np

from .check_mesh import check_mesh, _mesh_arg
from ._halfedge import edge_face_pairs
from .edges import edges
from ._corners import corners
from .face_normals import _face_normals

__all__ = ["dihedral_angles"]


def dihedral_angles(V, F=None):
    """Signed angle between the normals of the two faces at every edge.

    ``theta_e`` is the angle by which the normal turns across edge e
    (pi minus the interior dihedral angle): 0 where the two faces are
    coplanar, positive where the surface is convex with respect to the
    normals (a ridge, seen from the side the normals point to; every edge
    of a convex polyhedron with outward normals), negative at a valley,
    in ``(-pi, pi]``. ``l_e * theta_e / 2`` is the integrated mean curvature
    of the edge (Steiner's formula), see ``mean_curvature(method="dihedral")``.

    Edges without a defined angle get 0 (never NaN), documented here:
    boundary edges (one face); non-manifold edges (three or more faces,
    including edges of duplicated faces); edges whose two faces are
    inconsistently oriented (see :func:`misoriented_edges`: the sign is
    undefined there); edges next to a degenerate face (no normal, see
    :func:`face_normals`).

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
    V, F = check_mesh(*_mesh_arg(V, F))
    return _dihedral_angles(V, F, edges(F), _face_normals(corners(V, F)))


def _dihedral_angles(V, F, topo, N):
    """:func:`dihedral_angles` of a checked mesh from its :func:`edges` and face normals."""
    edge, f1, i1, f2, _, same = edge_face_pairs(F, topo)
    tail, head = F[f1, (i1 + 1) % 3], F[f1, (i1 + 2) % 3]
    d = V[head] - V[tail]  # the edge as face f1 traverses it
    n1, n2 = N[f1], N[f2]
    y = np.einsum("ij,ij->i", np.cross(n1, n2), d)
    x = np.einsum("ij,ij->i", n1, n2) * np.linalg.norm(d, axis=1)
    theta = np.zeros(len(topo.E))
    theta[edge] = np.where(same, 0.0, np.arctan2(y, x))
    return theta
