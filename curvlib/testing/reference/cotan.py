"""Reference implementations of the cotangent family: loops over faces and vertices, formula by formula.

What :mod:`curvlib._cotan_kh` (behind :func:`curvlib.angle_defect`,
:func:`curvlib.gaussian_curvature`, :func:`curvlib.mean_curvature`,
:func:`curvlib.vertex_areas` and ``curvature(method="cotan" / "dihedral")``)
computes in blocks, written one corner, one edge and one vertex at a time. A
face is degenerate when ``|(p1 - p0) x (p2 - p0)| <= DEGENERATE * (its largest
squared edge length)`` (:func:`curvlib._tol.degenerate`); it then has no area,
no cotangents and no normal.

Examples
--------
>>> import numpy as np, curvlib
>>> from curvlib.testing.reference import cotan
>>> s = curvlib.shapes.icosphere(1)
>>> bool(np.allclose(cotan.angle_defect(s.V, s.F), curvlib.angle_defect(s.V, s.F), atol=1e-12))
True
"""

import math

import numpy as np

from ..._tol import DEGENERATE, NORMAL_CANCEL

__all__ = ["corner_angle", "angle_defect", "corner_areas", "vertex_areas", "mean_curvature_cotan",
           "mean_curvature_dihedral", "pointwise", "cotan_kh"]

AREA_KINDS = ("mixed", "barycentric", "circumcentric", "voronoi")


def _face(V, f):
    """The corners of face `f`, its doubled area and whether it is degenerate."""
    p = [np.asarray(V[i], dtype=float) for i in f]
    cn = float(np.linalg.norm(np.cross(p[1] - p[0], p[2] - p[0])))
    l2 = max(float((p[(i + 2) % 3] - p[(i + 1) % 3]) @ (p[(i + 2) % 3] - p[(i + 1) % 3])) for i in range(3))
    return p, cn, cn <= DEGENERATE * l2


def corner_angle(p, q, r):
    """The interior angle at `p` of the triangle (p, q, r): ``atan2(|a x b|, a . b)``, a = q - p, b = r - p."""
    a, b = q - p, r - p
    return math.atan2(float(np.linalg.norm(np.cross(a, b))), float(a @ b))


def _edge_faces(F):
    """``{(u, v) with u < v: number of faces}``."""
    count = {}
    for f in F:
        for i in range(3):
            u, v = int(f[(i + 1) % 3]), int(f[(i + 2) % 3])
            key = (min(u, v), max(u, v))
            count[key] = count.get(key, 0) + 1
    return count


def angle_defect(V, F):
    """``2 pi - (sum of the angles at v)`` (5.17) at every vertex; 0 at boundary and unreferenced vertices.

    A boundary vertex is an end of an edge that only one face has.
    """
    n = len(V)
    total = [0.0] * n
    used = [False] * n
    for f in F:
        p = [np.asarray(V[i], dtype=float) for i in f]
        for i in range(3):
            total[f[i]] += corner_angle(p[i], p[(i + 1) % 3], p[(i + 2) % 3])
            used[f[i]] = True
    boundary = set()
    for (u, v), c in _edge_faces(F).items():
        if c == 1:
            boundary |= {u, v}
    return np.array([0.0 if (v in boundary or not used[v]) else 2 * math.pi - total[v] for v in range(n)])


def corner_areas(V, F, kind="mixed"):
    """(m, 3) share of each face's area given to each corner, for one of :data:`AREA_KINDS`.

    Corner i of a face, with the angles ``t_j`` at its corners and ``l_j`` the
    length of the edge opposite corner j:

    - barycentric: a third of the area;
    - circumcentric: ``(l_j^2 cot t_j + l_k^2 cot t_k) / 8`` (j, k the other corners), the part
      of the Voronoi cell of the corner inside the face (negative beside an obtuse angle);
    - mixed (Meyer et al. 2003): circumcentric unless the face is obtuse; then half the area
      to the obtuse corner and a quarter to each other;
    - voronoi (trimesh2): the Voronoi cell clipped to the face; in a face obtuse (or right) at
      corner i, the corners j, k get ``-l_k^2 A / (4 e_i . e_k)`` and ``-l_j^2 A / (4 e_i . e_j)``
      (``e`` the edges opposite the corners) and corner i the rest.

    Degenerate faces give 0 to every corner.
    """
    C = np.zeros((len(F), 3))
    for r, f in enumerate(F):
        p, cn, degenerate = _face(V, f)
        if degenerate:
            continue
        A = cn / 2
        e = [p[(i + 2) % 3] - p[(i + 1) % 3] for i in range(3)]   # the edge opposite corner i
        l2 = [float(x @ x) for x in e]
        cos = [float((p[(i + 1) % 3] - p[i]) @ (p[(i + 2) % 3] - p[i])) for i in range(3)]
        cot = [c / cn for c in cos]
        for i in range(3):
            j, k = (i + 1) % 3, (i + 2) % 3
            if kind == "barycentric":
                C[r, i] = A / 3
            elif kind in ("circumcentric", "mixed"):
                C[r, i] = (l2[j] * cot[j] + l2[k] * cot[k]) / 8
        if kind == "mixed" and min(cos) < 0:
            C[r] = [A / 2 if c < 0 else A / 4 for c in cos]
        if kind == "voronoi":
            w = [l2[i] * (l2[(i + 1) % 3] + l2[(i + 2) % 3] - l2[i]) for i in range(3)]
            for i in range(3):
                C[r, i] = A / 2 * (w[(i + 1) % 3] + w[(i + 2) % 3]) / sum(w)
            for i in range(3):
                if w[i] <= 0:
                    j, k = (i + 1) % 3, (i + 2) % 3
                    C[r, j] = -0.25 * l2[k] * A / float(e[i] @ e[k])
                    C[r, k] = -0.25 * l2[j] * A / float(e[i] @ e[j])
                    C[r, i] = A - C[r, j] - C[r, k]
    return C


def vertex_areas(V, F, kind="mixed"):
    """(n,) dual-cell areas: the sum of the corner areas (:func:`corner_areas`) at every vertex."""
    A = np.zeros(len(V))
    C = corner_areas(V, F, kind)
    for r, f in enumerate(F):
        for i in range(3):
            A[f[i]] += C[r, i]
    return A


def mean_curvature_cotan(V, F):
    """(n,) integrated cotangent mean curvature: ``(grad A)_v . n_v / 2`` (Prop. 5.7, errata 4).

    ``grad A`` at v is ``sum over its faces (v, j, k) of (cot t_k (p_v - p_j) + cot t_j (p_v - p_k)) / 2``;
    ``n_v`` is Max's unit normal, ``sum (a x b) / (|a|^2 |b|^2)`` over the corners of v (a, b the edges
    from v), normalised; 0 where it cancels (``|N| <= NORMAL_CANCEL * sum |w (a x b)|``).
    """
    n = len(V)
    grad = np.zeros((n, 3))
    N = np.zeros((n, 3))
    total = np.zeros(n)
    for f in F:
        p, cn, degenerate = _face(V, f)
        if degenerate:
            continue
        cot = [corner_cos / cn for corner_cos in
               (float((p[(i + 1) % 3] - p[i]) @ (p[(i + 2) % 3] - p[i])) for i in range(3))]
        c = np.cross(p[1] - p[0], p[2] - p[0])
        for i in range(3):
            j, k = (i + 1) % 3, (i + 2) % 3
            grad[f[i]] += (cot[k] * (p[i] - p[j]) + cot[j] * (p[i] - p[k])) / 2
            a, b = p[j] - p[i], p[k] - p[i]
            w = 1.0 / (float(a @ a) * float(b @ b))
            N[f[i]] += w * c
            total[f[i]] += w * cn
    H = np.zeros(n)
    for v in range(n):
        norm = float(np.linalg.norm(N[v]))
        if norm > NORMAL_CANCEL * total[v]:
            H[v] = float(grad[v] @ N[v]) / norm / 2
    return H


def mean_curvature_dihedral(V, F):
    """(n,) integrated dihedral mean curvature: ``sum over the edges e at v of l_e theta_e / 4``.

    ``theta_e`` is the signed angle between the unit normals of the two faces
    of an edge that two consistently oriented, non-degenerate faces share
    (positive where the surface bends away from its normals, as on a sphere
    with outward normals); other edges contribute 0.
    """
    n = len(V)
    half = {}   # directed half-edge (u, v) -> faces
    for r, f in enumerate(F):
        for i in range(3):
            half.setdefault((int(f[i]), int(f[(i + 1) % 3])), []).append(r)
    count = _edge_faces(F)

    def normal(r):
        p, cn, degenerate = _face(V, F[r])
        return None if degenerate else np.cross(p[1] - p[0], p[2] - p[0]) / cn

    H = np.zeros(n)
    for (u, v), faces in half.items():
        if u > v or count[(u, v)] != 2 or len(faces) != 1 or len(half.get((v, u), [])) != 1:
            continue
        n1, n2 = normal(faces[0]), normal(half[(v, u)][0])
        if n1 is None or n2 is None:
            continue
        d = np.asarray(V[v], dtype=float) - np.asarray(V[u], dtype=float)
        length = float(np.linalg.norm(d))
        theta = math.atan2(float(np.cross(n1, n2) @ d) / length, float(n1 @ n2))
        H[u] += length * theta / 4
        H[v] += length * theta / 4
    return H


def pointwise(integrated, A, F):
    """``integrated / A`` at the referenced vertices, NaN at the others; ValueError where a referenced ``A <= 0``."""
    out = np.full(len(A), np.nan)
    for v in sorted({int(i) for f in F for i in f}):
        if not A[v] > 0:
            raise ValueError(f"vertex {v} has a dual cell of area {A[v]}")
        out[v] = integrated[v] / A[v]
    return out


def cotan_kh(V, F, area="mixed", h="cotan"):
    """``(K, H)``: pointwise angle-defect K and cotangent (or ``h="dihedral"``) H, divided by the `area` cells."""
    A = vertex_areas(V, F, area)
    Hint = mean_curvature_cotan(V, F) if h == "cotan" else mean_curvature_dihedral(V, F)
    return pointwise(angle_defect(V, F), A, F), pointwise(Hint, A, F)
