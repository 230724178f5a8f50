"""The boundary curves of a mesh, as ordered vertex loops."""

import numpy as np

from ._validate import some
from .check_mesh import MeshError
from .edges import edges

__all__ = ["boundary_loops"]


def boundary_loops(F):
    """Ordered boundary loops of a triangle mesh.

    A boundary edge is an edge used by exactly one face. Each loop follows the
    orientation of its faces (the surface lies to the left when walking
    along it, seen from the side the normals point to), starting at its
    smallest vertex index. Loops are sorted by that index.

    Parameters
    ----------
    F : (m, 3) int array
        Triangles.

    Returns
    -------
    loops : list of (k,) int64 ndarray
        One array of vertex indices per boundary curve; empty for a closed mesh.

    Raises
    ------
    MeshError
        If a vertex lies on more than one boundary curve (a pinch) or the
        boundary edges do not chain head to tail (inconsistent orientation);
        the message names the vertices.

    Examples
    --------
    >>> import curvlib
    >>> F = [[0, 1, 2], [0, 2, 3], [0, 3, 4], [0, 4, 1]]  # a fan: one loop
    >>> [loop.tolist() for loop in curvlib.boundary_loops(F)]
    [[1, 2, 3, 4]]
    >>> curvlib.boundary_loops(curvlib.shapes.icosphere(1).F)
    []
    """
    topo = edges(F)
    F = np.asarray(F, dtype=np.int64)
    on_boundary = topo.count[topo.face_edge] == 1  # (m, 3), per corner's opposite edge
    if not on_boundary.any():
        return []
    # directed boundary edge opposite corner i runs from corner i+1 to i+2
    tail = np.roll(F, -1, axis=1)[on_boundary]
    head = np.roll(F, -2, axis=1)[on_boundary]
    n = int(F.max()) + 1
    out_deg = np.bincount(tail, minlength=n)
    in_deg = np.bincount(head, minlength=n)
    bad = np.flatnonzero((out_deg > 1) | (in_deg > 1) | (out_deg != in_deg))
    if len(bad):
        raise MeshError(
            f"boundary edges do not form simple loops at vertices {some(bad)}: "
            "several boundary curves meet there, or the faces are inconsistently oriented"
        )
    nxt = np.full(n, -1, dtype=np.int64)
    nxt[tail] = head
    nodes = np.sort(tail)
    # label each loop by its smallest vertex: pointer doubling, O(k log k)
    label = np.arange(n)
    jump = nxt.copy()
    hops = 1
    k = len(nodes)
    while hops < k:
        label[nodes] = np.minimum(label[nodes], label[jump[nodes]])
        jump[nodes] = jump[jump[nodes]]
        hops *= 2
    root = label[nodes]
    # distance from the root along the loop: list ranking with the loop cut before its root
    succ = nxt.copy()
    cut = nodes[nxt[nodes] == label[nodes]]  # predecessors of the roots
    succ[cut] = cut
    rank = np.where(succ == np.arange(n), 0, 1)
    hops = 1
    while hops < k:
        rank[nodes] = rank[nodes] + rank[succ[nodes]]
        succ[nodes] = succ[succ[nodes]]
        hops *= 2
    length = np.bincount(root, minlength=n)
    position = length[root] - 1 - rank[nodes]
    order = np.lexsort((position, root))
    ordered = nodes[order]
    starts = np.flatnonzero(np.r_[True, root[order][1:] != root[order][:-1]])
    return [a.astype(np.int64) for a in np.split(ordered, starts[1:])]
