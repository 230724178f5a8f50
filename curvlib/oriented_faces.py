"""Orient the faces of a mesh consistently, and closed components outward."""

import numpy as np
import scipy.sparse as sp
from scipy.sparse import csgraph

from .check_mesh import check_mesh
from ._validate import check_face_array
from ._halfedge import edge_face_pairs
from .edges import edges

__all__ = ["oriented_faces"]


def oriented_faces(F, V=None):
    """The faces `F`, some reversed, so that every connected component is consistently oriented.

    Two faces are adjacent if they share a manifold edge (one used by
    exactly two faces); a consistent orientation traverses every such edge
    in opposite directions. In each component of that adjacency its
    lowest-numbered face keeps its orientation and the rest follow it. If
    `V` is given, every *closed* component (no boundary or non-manifold
    edge) is then turned outward: its signed volume
    ``sum v0 . (v1 x v2) / 6`` is made positive.

    Parameters
    ----------
    F : (m, 3) int array
        Triangles.
    V : (n, 3) float array, optional
        Vertex positions, to orient closed components outward.

    Returns
    -------
    F : (m, 3) int64 ndarray
        A new array; reversed faces have their last two corners swapped
        (``[a, b, c] -> [a, c, b]``), the others are unchanged.

    See Also
    --------
    misoriented_edges, orientation_consistent

    Notes
    -----
    Not repairable, and left as documented: a non-orientable component
    (Möbius strip, Klein bottle) is oriented along the spanning tree, and
    the seam that remains is reported by :func:`misoriented_edges`; faces
    meeting only at non-manifold edges or at vertices are separate
    components, oriented independently; open components keep the side of
    their first face (there is no outside).

    The flips are found without a Python loop over faces: a breadth-first
    spanning forest of the adjacency, then the parity of flips along it by
    pointer jumping.

    Examples
    --------
    >>> import numpy as np, curvlib
    >>> s = curvlib.shapes.icosphere(1)
    >>> F = s.F.copy(); F[::3] = F[::3][:, [0, 2, 1]]    # flip every third face
    >>> curvlib.orientation_consistent(F)
    False
    >>> G = curvlib.oriented_faces(F, s.V)
    >>> bool((G == s.F).all())                           # consistent and outward
    True
    """
    if V is not None:
        V, F = check_mesh(V, F)
    else:
        F = check_face_array(F)
    m = len(F)
    topo = edges(F)
    _, f1, _, f2, _, same = edge_face_pairs(F, topo)
    # face adjacency; data = 1 (consistent) or 2 (one of the two must flip)
    A = sp.coo_matrix((same + 1.0, (f1, f2)), shape=(m, m)).tocsr()
    A.sum_duplicates()
    A.data = np.minimum(A.data, 2.0)  # two faces sharing two edges: keep a valid code
    A = (A + A.T).tocsr()
    A.data = np.where(A.data > 2.0, 2.0, A.data)
    ncomp, label = csgraph.connected_components(A, directed=False)
    _, root = np.unique(label, return_index=True)
    # one BFS from a super-root m joined to every component's root face
    S = sp.bmat([[A, sp.coo_matrix((np.ones(ncomp), (root, np.zeros(ncomp, int))), shape=(m, 1))],
                 [None, sp.coo_matrix((1, 1))]], format="csr")
    _, pred = csgraph.breadth_first_order(S, m, directed=False, return_predecessors=True)
    P = pred.copy()
    P[m] = m
    P[root] = m
    X = np.zeros(m + 1, dtype=np.int8)
    child = np.flatnonzero(P[:m] != m)
    if child.size:
        X[child] = (np.asarray(A[P[child], child]).ravel() == 2.0).astype(np.int8)
    while (P[:m] != m).any():  # pointer jumping: O(log depth) vectorised passes
        X = X ^ X[P]
        P = P[P]
    flip = X[:m].astype(bool)
    if V is not None:
        G = np.where(flip[:, None], F[:, [0, 2, 1]], F)
        open_face = (topo.count[topo.face_edge] != 2).any(axis=1)
        is_open = np.bincount(label, weights=open_face, minlength=ncomp) > 0
        P3 = (V - V.mean(axis=0))[G]
        vol = np.bincount(label, weights=np.einsum("fi,fi->f", P3[:, 0], np.cross(P3[:, 1], P3[:, 2])), minlength=ncomp)
        flip ^= (~is_open & (vol < 0))[label]
    return np.where(flip[:, None], F[:, [0, 2, 1]], F)
