"""Reference implementations of the topology kernels: vertex normals, half-edge twins, dihedral angles, the normal cycle.

Plain Python loops over faces, edges and vertices, each following its
definition line by line, so that the blocked kernels of :mod:`curvlib._normals`,
:mod:`curvlib._halfedge`, :mod:`curvlib._dihedral_h` and
:mod:`curvlib._ncycle_core` can be checked against them at rounding level.
Meant for meshes of a few thousand faces. The thresholds are the kernels'
(:mod:`curvlib._tol`), so that both skip the same degenerate faces and
cancelled normals.

Conventions: the half-edge of face f opposite corner i runs from ``F[f, i+1]``
to ``F[f, i+2]``; two faces are consistently oriented across an edge when they
traverse it in opposite directions.

Examples
--------
>>> import numpy as np, curvlib
>>> from curvlib.testing.reference import topology
>>> s = curvlib.shapes.icosphere(1)
>>> bool(np.abs(topology.vertex_normals(s.V, s.F, "max") - s.N).max() < 1e-14)
True
>>> theta = topology.dihedral_angles(s.V, s.F)
>>> bool((theta > 0).all())                     # every edge of a convex polyhedron is a ridge
True
"""

import math

import numpy as np

from ... import _tol
from ..._tensor_frames import Curvature, tangent_frames

def _sub(a, b):
    return (a[0] - b[0], a[1] - b[1], a[2] - b[2])


def _dot(a, b):
    return a[0] * b[0] + a[1] * b[1] + a[2] * b[2]


def _cross(a, b):
    return (a[1] * b[2] - a[2] * b[1], a[2] * b[0] - a[0] * b[2], a[0] * b[1] - a[1] * b[0])


def _norm(a):
    return math.sqrt(_dot(a, a))


def _points(V):
    """The vertices as tuples of Python floats (3-vector arithmetic below is plain Python: fast on
    single vectors, and each formula reads as written)."""
    return [tuple(p) for p in np.asarray(V, dtype=np.float64).tolist()]


__all__ = ["face_normal", "vertex_normals", "halfedge_twins", "unique_edges", "dihedral_angles",
           "halfedge_angles", "dihedral_mean_curvature", "normal_cycle_face_tensors",
           "normal_cycle_tensors", "normal_cycle_curvature"]


def face_normal(P, face):
    """``(c, ok)``: the cross product ``c = (p1 - p0) x (p2 - p0)`` of a face and whether it is non-degenerate.

    `P` is a sequence of 3-vectors. Degenerate means
    ``|c| <= DEGENERATE * max |edge|^2`` (:func:`curvlib._tol.degenerate`).
    """
    p0, p1, p2 = (P[k] for k in face)
    c = _cross(_sub(p1, p0), _sub(p2, p0))
    longest = max(_dot(_sub(p2, p1), _sub(p2, p1)), _dot(_sub(p0, p2), _sub(p0, p2)), _dot(_sub(p1, p0), _sub(p1, p0)))
    return c, not bool(_tol.degenerate(_norm(c), longest))


def vertex_normals(V, F, weighting="area"):
    """(n, 3) unit vertex normals ``N_i / |N_i|``, ``N_i = sum_f w_{f,i} n_f``, one corner at a time.

    Parameters
    ----------
    V : (n, 3) float array
    F : (m, 3) int array
    weighting : {"area", "angle", "max", "uniform"}
        The weight of face f's unit normal n_f at its corner at vertex i, with
        a, b the two edges of f leaving i: its doubled area ``|a x b|``; its
        interior angle at i; Max's ``|a x b| / (|a|^2 |b|^2)``; or 1.

    Returns
    -------
    N : (n, 3) float ndarray
        Zero rows where no face, only degenerate faces, or normals that
        cancel (``|N_i| <= NORMAL_CANCEL * sum |w n_f|``).
    """
    P, F = _points(V), np.asarray(F).tolist()
    n = len(P)
    N = [[0.0, 0.0, 0.0] for _ in range(n)]
    total = [0.0] * n
    for face in F:
        c, ok = face_normal(P, face)
        if not ok:
            continue
        area2 = _norm(c)
        unit = (c[0] / area2, c[1] / area2, c[2] / area2)
        for j in range(3):
            i, i1, i2 = face[j], face[(j + 1) % 3], face[(j + 2) % 3]
            a, b = _sub(P[i1], P[i]), _sub(P[i2], P[i])
            if weighting == "area":
                w = area2
            elif weighting == "angle":
                w = math.atan2(area2, _dot(a, b))
            elif weighting == "max":
                w = area2 / (_dot(a, a) * _dot(b, b))
            elif weighting == "uniform":
                w = 1.0
            else:
                raise ValueError(f"unknown weighting {weighting!r}")
            for k in range(3):
                N[i][k] += w * unit[k]
            total[i] += abs(w)
    out = np.zeros((n, 3))
    for i in range(n):
        norm = _norm(N[i])
        if norm > _tol.NORMAL_CANCEL * total[i]:
            out[i] = [x / norm for x in N[i]]
    return out


def halfedge_twins(F):
    """(3, m) twin faces: for half-edge (i, f), the face whose half-edge runs the other way along the same edge.

    Only where the edge has exactly two half-edges, in opposite directions;
    -1 elsewhere (boundary, non-manifold and misoriented edges).
    """
    F = np.asarray(F).tolist()
    m = len(F)
    by_edge = {}
    for f in range(m):
        for i in range(3):
            tail, head = F[f][(i + 1) % 3], F[f][(i + 2) % 3]
            by_edge.setdefault((min(tail, head), max(tail, head)), []).append((f, i, tail))
    twin = np.full((3, m), -1, dtype=np.int64)
    for hs in by_edge.values():
        if len(hs) == 2 and hs[0][2] != hs[1][2]:
            (f, i, _), (g, j, _) = hs
            twin[i, f], twin[j, g] = g, f
    return twin


def unique_edges(F):
    """``(E, count, forward)``: the sorted unique edges ``E[:, 0] < E[:, 1]``, how many faces use
    each, and how many of those traverse it from ``E[:, 0]`` to ``E[:, 1]``."""
    count, forward = {}, {}
    for face in np.asarray(F).tolist():
        for i in range(3):
            tail, head = face[(i + 1) % 3], face[(i + 2) % 3]
            key = (min(tail, head), max(tail, head))
            count[key] = count.get(key, 0) + 1
            forward[key] = forward.get(key, 0) + (tail < head)
    keys = sorted(count)
    return (np.array(keys, dtype=np.int64).reshape(-1, 2), np.array([count[k] for k in keys], dtype=np.int64),
            np.array([forward[k] for k in keys], dtype=np.int64))


def _unit_normals(P, F):
    out = []
    for face in F:
        c, ok = face_normal(P, face)
        out.append(tuple(x / _norm(c) for x in c) if ok else None)
    return out


def _angle(n1, n2, d):
    """The signed angle ``atan2((n1 x n2) . d, (n1 . n2) |d|)`` by which the normal turns across d."""
    return math.atan2(_dot(_cross(n1, n2), d), _dot(n1, n2) * _norm(d))


def halfedge_angles(V, F):
    """(3, m) signed dihedral angle of every half-edge (0 without a twin or next to a degenerate face)."""
    twin = halfedge_twins(F).tolist()
    P, F = _points(V), np.asarray(F).tolist()
    nf = _unit_normals(P, F)
    theta = np.zeros((3, len(F)))
    for f in range(len(F)):
        for i in range(3):
            g = twin[i][f]
            if g >= 0 and nf[f] is not None and nf[g] is not None:
                d = _sub(P[F[f][(i + 2) % 3]], P[F[f][(i + 1) % 3]])
                theta[i, f] = _angle(nf[f], nf[g], d)
    return theta


def dihedral_angles(V, F):
    """(k,) signed dihedral angle of every unique edge (in the order of :func:`unique_edges`).

    ``theta_e`` is the angle by which the face normal turns across e, seen
    along e as its first face traverses it; 0 where e has no two
    consistently oriented, non-degenerate faces.
    """
    E, _, _ = unique_edges(F)
    P, F = _points(V), np.asarray(F).tolist()
    faces = {}
    for f in range(len(F)):
        for i in range(3):
            tail, head = F[f][(i + 1) % 3], F[f][(i + 2) % 3]
            faces.setdefault((min(tail, head), max(tail, head)), []).append((f, tail, head))
    nf = _unit_normals(P, F)
    theta = np.zeros(len(E))
    for k, (a, b) in enumerate(E.tolist()):
        hs = faces[(a, b)]
        if len(hs) != 2 or hs[0][1] == hs[1][1]:
            continue
        (f1, t1, h1), (f2, _, _) = hs
        if nf[f1] is None or nf[f2] is None:
            continue
        theta[k] = _angle(nf[f1], nf[f2], _sub(P[h1], P[t1]))
    return theta


def dihedral_mean_curvature(V, F):
    """(n,) integrated dihedral mean curvature ``sum over the edges e at v of l_e theta_e / 4``."""
    E, _, _ = unique_edges(F)
    theta = dihedral_angles(V, F).tolist()
    P = _points(V)
    H = [0.0] * len(P)
    for (a, b), t in zip(E.tolist(), theta):
        w = _norm(_sub(P[b], P[a])) * t / 4.0
        H[a] += w
        H[b] += w
    return np.array(H)


def normal_cycle_face_tensors(V, F):
    """(m, 7): the share ``sum_e beta_e l_e ê ê^T / c_e`` of face f in the tensors of its edges
    (c_e the number of faces of e; xx, xy, xz, yy, yz, zz) and the area of f."""
    E, count, _ = unique_edges(F)
    theta, count = dihedral_angles(V, F).tolist(), count.tolist()
    P, F = _points(V), np.asarray(F).tolist()
    index = {(a, b): k for k, (a, b) in enumerate(E.tolist())}
    pairs = ((0, 0), (0, 1), (0, 2), (1, 1), (1, 2), (2, 2))   # xx, xy, xz, yy, yz, zz
    Tf = np.zeros((len(F), 7))
    for f, face in enumerate(F):
        T = [0.0] * 6
        for i in range(3):
            a, b = face[(i + 1) % 3], face[(i + 2) % 3]
            k = index[(min(a, b), max(a, b))]
            d = _sub(P[b], P[a])
            length = _norm(d)
            if length > 0:
                u = tuple(x / length for x in d)     # ê
                for q, (r, c) in enumerate(pairs):
                    T[q] += theta[k] * length * u[r] * u[c] / count[k]
        Tf[f, :6] = T
        Tf[f, 6] = 0.5 * _norm(face_normal(P, face)[0])
    return Tf


def _neighbourhood(F, n, rings):
    """For every vertex, the faces touching its (rings - 1)-ring (breadth-first over the edges)."""
    nbr = [set() for _ in range(n)]
    vf = [[] for _ in range(n)]
    for f, face in enumerate(np.asarray(F).tolist()):
        for a in face:
            vf[a].append(f)
            nbr[a].update(x for x in face if x != a)
    out = []
    for v in range(n):
        ring, frontier = {v}, {v}
        for _ in range(rings - 1):
            frontier = {w for u in frontier for w in nbr[u]} - ring
            ring |= frontier
        out.append(sorted({f for u in ring for f in vf[u]}))
    return out


def normal_cycle_tensors(V, F, rings=2):
    """``(T, area)``: (n, 3, 3) ``T(B) = 1/|B| sum_e beta_e |e ∩ B| ê ê^T`` over the faces B touching
    the (rings - 1)-ring of each vertex (an edge counts by the share of its faces in B), and (n,) |B|."""
    V, F = np.asarray(V, dtype=np.float64), np.asarray(F)
    Tf = normal_cycle_face_tensors(V, F)
    n = len(V)
    S = np.zeros((n, 7))
    for v, faces in enumerate(_neighbourhood(F, n, rings)):
        S[v] = Tf[faces].sum(axis=0)              # the face shares over B, and |B|
    area = S[:, 6]
    xx, xy, xz, yy, yz, zz = (S[:, q] / np.where(area > 0, area, 1.0) for q in range(6))
    T = np.stack([np.stack([xx, xy, xz], -1), np.stack([xy, yy, yz], -1), np.stack([xz, yz, zz], -1)], -2)
    return T, area


def normal_cycle_curvature(V, F, rings=2):
    """:class:`curvlib.Curvature` from ``tr(T) I - T`` on the tangent plane of the area-weighted normal.

    NaN where the neighbourhood has no area or the vertex no normal; the
    directions are those of :func:`numpy.linalg.eigh` (up to sign).
    """
    V, F = np.asarray(V, dtype=np.float64), np.asarray(F)
    T, area = normal_cycle_tensors(V, F, rings)
    N = vertex_normals(V, F, "area")
    T1, T2 = tangent_frames(N)
    valid = (area > 0) & (np.linalg.norm(N, axis=1) > 0.5)
    P = np.stack([T1, T2], axis=1)                     # (n, 2, 3): the rows of each tangent frame
    M = P @ T @ P.transpose(0, 2, 1)                   # T restricted to the tangent plane
    C = np.trace(M, axis1=1, axis2=2)[:, None, None] * np.eye(2) - M   # tr(T) I - T
    w, U = np.linalg.eigh(np.where(valid[:, None, None], C, np.eye(2)))
    kmin, kmax = np.where(valid, w[:, 0], np.nan), np.where(valid, w[:, 1], np.nan)
    dmin = np.where(valid[:, None], np.einsum("na,nak->nk", U[:, :, 0], P), np.nan)
    dmax = np.where(valid[:, None], np.einsum("na,nak->nk", U[:, :, 1], P), np.nan)
    return Curvature(kmin * kmax, (kmin + kmax) / 2, kmin, kmax, dmin, dmax)
