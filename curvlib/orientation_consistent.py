"""Detect faces whose orientation disagrees with a neighbour's across an edge."""

from typing import NamedTuple

import numpy as np

from ._validate import check_face_array
from ._halfedge import edge_face_pairs
from .edges import edges

__all__ = ["orientation_consistent", "misoriented_edges", "MisorientedEdges"]


class MisorientedEdges(NamedTuple):
    """Result of :func:`misoriented_edges`."""

    edge: np.ndarray
    """(k,) int64: indices into ``edges(F).E`` of the misoriented edges."""
    E: np.ndarray
    """(k, 2) int64: their end vertices, ``E[:, 0] < E[:, 1]``."""
    faces: np.ndarray
    """(k, 2) int64: the two faces that traverse each edge in the same direction."""


def misoriented_edges(F):
    """Manifold edges whose two faces traverse them in the same direction.

    In a consistently oriented mesh, two faces sharing an edge traverse it in
    opposite directions (so their right-hand normals point to the same
    side). This lists the edges where that fails. Boundary edges cannot be
    misoriented; non-manifold edges (used by three or more faces, including
    duplicated faces) are not checked, since no orientation can make all
    their faces agree pairwise.

    Parameters
    ----------
    F : (m, 3) int array
        Triangles.

    Returns
    -------
    MisorientedEdges
        Named tuple ``(edge, E, faces)``, empty arrays if the orientation is
        consistent; see :class:`MisorientedEdges`.

    See Also
    --------
    orientation_consistent : the yes/no answer.
    oriented_faces : repair.

    Examples
    --------
    >>> import curvlib
    >>> bad = curvlib.misoriented_edges([[0, 1, 2], [0, 2, 3], [0, 1, 3]])
    >>> bad.E.tolist(), bad.faces.tolist()
    ([[0, 1], [0, 3]], [[0, 2], [1, 2]])
    """
    F = check_face_array(F)
    topo = edges(F)
    edge, f1, _, f2, _, same = edge_face_pairs(F, topo)
    e = edge[same]
    return MisorientedEdges(e, topo.E[e], np.stack([f1[same], f2[same]], axis=1))


def orientation_consistent(F):
    """Whether every manifold edge is traversed in opposite directions by its two faces.

    Parameters
    ----------
    F : (m, 3) int array
        Triangles.

    Returns
    -------
    bool
        True if :func:`misoriented_edges` finds nothing. A non-orientable
        mesh (a Möbius strip) is never consistent.

    Examples
    --------
    >>> import curvlib
    >>> curvlib.orientation_consistent([[0, 1, 2], [0, 2, 3]])
    True
    >>> curvlib.orientation_consistent([[0, 1, 2], [0, 3, 2]])
    False
    """
    return len(misoriented_edges(F).edge) == 0
