"""The cotangent family in one pass over the faces (private kernel).

Angle-defect K (5.17), cotangent H (Prop. 5.7, projected on the Max vertex
normal) or the dihedral H (:mod:`curvlib._dihedral_h`), and the dual-cell
areas that make them pointwise: the one kernel behind
:func:`curvlib.angle_defect`, :func:`curvlib.gaussian_curvature`,
:func:`curvlib.mean_curvature`, :func:`curvlib.vertex_areas` and
``curvature(method="cotan" / "dihedral")``. Each caller asks only for the
per-corner rows it needs (``ROWS``), so K alone costs no H.

How it is fast:

- each value that is the same at the three corners of a face (the doubled
  area ``cn = |e1 x e2|``, the face normal ``e1 x e2``, the degeneracy test)
  is formed once per face, and the three edges (the convention of
  :mod:`curvlib._cm`: ``e_i`` opposite corner i) are shared by its corners;
  the third angle of a non-degenerate face is ``pi - theta_0 - theta_1``
  (one ``arctan2`` fewer per face);
- the faces are processed in blocks whose temporaries stay in the
  processor's cache, and a block whose corners reference a narrow range of
  vertex indices (the usual storage order of meshes) is summed into the
  vertices at once, so the per-corner values never exist for the whole mesh;
- on large meshes two threads share the work (numpy's array operations and
  scipy's sparse construction release the GIL).

The values do not depend on the split into blocks and threads beyond
rounding (``tests/test_reference_cotan.py`` checks every split against the
per-vertex loops of :mod:`curvlib.testing.reference.cotan`).
"""

from concurrent.futures import ThreadPoolExecutor

import numpy as np

from . import _tol
from ._areas import corner_areas_block
from ._dihedral_h import dihedral_hint
from ._normals import corner_weights, face_block
from ._validate import MeshError, some
from ._halfedge import check_oriented, edge_counts

_BLOCK = 1 << 15  # faces per block: the ~30 (block,) float64 temporaries fit in a 1-2 MB cache
_THREADED = 1 << 16  # from this many faces on, two threads share the work
_LOCAL = 4  # a block whose vertices span at most _LOCAL * (its corner count) indices is summed locally

#: The per-corner row groups of :func:`face_block_rows` and how many rows each has: the corner
#: angle, the corner area, the Max-weighted normal (``|w c|`` and the three coordinates of
#: ``w c``) and the corner's term of ``-2 (L V)`` (three coordinates; the area gradient).
ROWS = {"theta": 1, "area": 1, "normal": 4, "grad": 3, "ring": 2}


def layout(groups):
    """``{group: first row}`` and the row count for the requested groups, in the order of :data:`ROWS`."""
    first, q = {}, 0
    for g, k in ROWS.items():
        if g in groups:
            first[g] = q
            q += k
    return first, q


def face_block_rows(VT, FT, s, first, area, Y, Cvor=None, hashes=None):
    """Per-corner values of the faces ``FT[:, s]``, written into ``Y[q, i, :b]`` (rows as :func:`layout`).

    Corner i of face f is vertex ``FT[i, f]``. `area` is the corner-area kind
    (``"voronoi"``: taken from the (m, 3) array `Cvor`).
    """
    b = s.stop - s.start
    if "ring" in first:
        q = first["ring"]
        h1 = [FT[i, s] for i in range(3)]
        h2 = [hashes[x] for x in h1]
        for r, g in enumerate((h1, h2)):
            for i in range(3):   # corner i: the half-edge out to corner i+1 minus the one in from i+2
                np.subtract(g[(i + 1) % 3], g[(i + 2) % 3], out=Y[q + r, i, :b])
        if len(first) == 1:
            return
    e, l2, c, cn, ok = face_block(VT, FT, s)
    d = [None] * 3  # cosine numerators -(e_{i+1} . e_{i+2}), +0 (not -0) at a zero-length edge
    if "theta" in first or "grad" in first or ("area" in first and area not in ("barycentric", "voronoi")):
        for i in range(3):
            x = e[(i + 1) % 3]
            y = e[(i + 2) % 3]
            t = x[0] * y[0]
            t += x[1] * y[1]
            t += x[2] * y[2]
            d[i] = np.subtract(0.0, t, out=t)
    if "theta" in first:
        th = Y[first["theta"]]
        np.arctan2(cn, d[0], out=th[0, :b])
        np.arctan2(cn, d[1], out=th[1, :b])
        # the angles of a non-degenerate face sum to pi (to rounding); a degenerate face's need not
        np.subtract(np.pi, th[0, :b], out=th[2, :b])
        th[2, :b] -= th[1, :b]
        if not ok.all():
            bad = ~ok
            th[2, :b][bad] = np.arctan2(cn[bad], d[2][bad])
    cot = None   # the cotangents d / cn, shared by the areas and the gradient (arbitrary on degenerate faces)
    if "grad" in first or ("area" in first and area in ("mixed", "circumcentric")):
        scn = np.where(ok, cn, 1.0)
        cot = [x / scn for x in d]
    if "area" in first:
        A = Y[first["area"]]
        if area == "voronoi":
            A[:, :b] = Cvor[s].T
        else:
            for i, x in enumerate(corner_areas_block(d, cn, l2, ok, area, cot)):
                A[i, :b] = x
    if "normal" in first:
        q = first["normal"]
        w = corner_weights(e, l2, cn, ok, "max")
        np.multiply(w, cn, out=Y[q, :, :b])
        for k in range(3):
            np.multiply(w, c[k], out=Y[q + 1 + k, :, :b])
    if "grad" in first:
        q = first["grad"]
        cot = [np.where(ok, x, 0.0) for x in cot]
        for k in range(3):
            ce = [e[i][k] * cot[i] for i in range(3)]
            # -2 (L V) at corner i: cot_{i+1} e_{i+1} - cot_{i+2} e_{i+2}
            G = Y[q + k]
            np.subtract(ce[1], ce[2], out=G[0, :b])
            np.subtract(ce[2], ce[0], out=G[1, :b])
            np.subtract(ce[0], ce[1], out=G[2, :b])


def vertex_sums(VT, FT, n, groups, area="mixed", start=0, stop=None, Cvor=None, hashes=None):
    """``(first, S)``: the (Q, n) per-vertex sums of the rows `groups` over the faces start:stop.

    A block whose corners reference a narrow range of vertex indices is
    summed at once into that range, from a block-sized buffer that is
    reused; the corners of other blocks (e.g. of a mesh with shuffled faces)
    are stored and summed at the end. The result does not depend on the
    split beyond rounding.
    """
    first, Q = layout(groups)
    m = FT.shape[1] if stop is None else stop
    S = np.zeros((Q, n))
    buf = np.empty((Q, 3, max(0, min(m - start, _BLOCK))))
    stored = None
    for s0 in range(start, m, _BLOCK):
        s = slice(s0, min(m, s0 + _BLOCK))
        f = FT[:, s]
        lo, hi = int(f.min()), int(f.max())
        if hi - lo < _LOCAL * f.size:
            face_block_rows(VT, FT, s, first, area, buf, Cvor, hashes)
            idx = (f - lo).ravel()
            for q in range(Q):
                S[q, lo:hi + 1] += np.bincount(idx, weights=buf[q, :, :f.shape[1]].ravel(), minlength=hi - lo + 1)
        else:
            if stored is None:
                stored = np.zeros((Q, 3, m - start))
            face_block_rows(VT, FT, s, first, area, stored[:, :, s0 - start:], Cvor, hashes)
    if stored is not None:
        f = FT[:, start:m].ravel()
        for q in range(Q):
            S[q] += np.bincount(f, weights=stored[q].ravel(), minlength=n)
    return first, S


def cotan_kh(V, F, area="mixed", h="cotan", k=True, integrated=False):
    """``(K, H)`` of a checked, non-empty mesh: angle-defect K and cotan / dihedral H.

    `h` is ``"cotan"``, ``"dihedral"`` or None (no H); `k` False for no K
    (the missing one is returned as None). Pointwise (default) both are
    divided by the `area` kind's dual cells (:data:`curvlib.AREA_KINDS`,
    checked by the caller) and are NaN at unreferenced vertices; a referenced
    vertex with a cell of area <= 0 raises the MeshError. H also raises for
    inconsistently oriented faces. On large meshes the work is shared by two
    threads: the edge topology (boundary and orientation; a sparse counting
    sort in scipy's compiled code; for K alone the one-ring test of
    :func:`boundary`) and the two halves of the face geometry, all in code
    that releases the GIL.
    """
    n, m = len(V), len(F)
    VT = np.ascontiguousarray(V.T)
    FT = np.ascontiguousarray(F.T)
    groups = set()
    if k:
        groups.add("theta")
    if h == "cotan":
        groups |= {"normal", "grad"}
    if not integrated:
        groups.add("area")
    hashes = None
    if h is None:   # K alone: the boundary from the one-ring test, no edge table
        groups.add("ring")
        hashes = ring_hashes(n)
    Cvor = None
    if not integrated and area == "voronoi":
        from ._areas import corner_area_array

        Cvor = corner_area_array(V, F, "voronoi")
    topology = (lambda: None) if h is None else (lambda: edge_counts(F))
    if m >= _THREADED:
        # independent tasks on two threads: the edge topology, the dihedral H, and the face
        # geometry of each half of the faces
        half = (m // 2 // _BLOCK) * _BLOCK
        with ThreadPoolExecutor(max_workers=2) as pool:
            counts = pool.submit(topology)
            first_half = pool.submit(vertex_sums, VT, FT, n, groups, area, 0, half, Cvor, hashes)
            Hint = pool.submit(dihedral_hint, VT, FT, n) if h == "dihedral" else None
            first, S = vertex_sums(VT, FT, n, groups, area, half, m, Cvor, hashes)
            S += first_half.result()[1]
            return finish(F, FT, area, first, S, counts.result(), k, h, integrated,
                          None if Hint is None else Hint.result())
    Hint = dihedral_hint(VT, FT, n) if h == "dihedral" else None
    first, S = vertex_sums(VT, FT, n, groups, area, Cvor=Cvor, hashes=hashes)
    return finish(F, FT, area, first, S, topology(), k, h, integrated, Hint)


def ring_hashes(n):
    """The second hash of the one-ring test at every vertex: splitmix64 of the index, its top 40 bits.

    A non-linear mix (Steele, Lea & Flood 2014), so that the sums of structured
    index patterns (e.g. ``1 + 23 = 12 + 12`` around a vertex of a Möbius strip)
    do not cancel as they do for the index itself.
    """
    z = np.arange(n, dtype=np.uint64) + np.uint64(0x9E3779B97F4A7C15)
    z ^= z >> np.uint64(30)
    z *= np.uint64(0xBF58476D1CE4E5B9)
    z ^= z >> np.uint64(27)
    z *= np.uint64(0x94D049BB133111EB)
    z ^= z >> np.uint64(31)
    return (z >> np.uint64(24)).view(np.int64)


def boundary(F, FT, corners_at, ring=None, counts=None):
    """(n,) mask of the vertices on an edge of one face (count 1), from ``edge_counts`` or the one-ring test.

    `corners_at`: the number of corners at each vertex. The one-ring test
    (`ring`: the vertex sums of the "ring" rows): at every corner of v the
    hash of the next vertex minus that of the previous one is summed. Where,
    for every neighbour w, as many half-edges run v -> w as w -> v (so every
    edge at v has an even count: v is on no boundary), both sums are exactly
    0 (integers below 2^53 in float64). A non-zero sum marks a candidate,
    whose edges are then counted exactly on its faces alone. The first hash
    (the index) finds every vertex with one unmatched pair of half-edges
    (every vertex of an ordinary boundary) with certainty; a vertex with more
    (several boundary fans, misoriented edges) could only be missed if its
    second, pseudo-random 40-bit hash (:func:`ring_hashes`) cancelled too. More than 2^12 corners
    at one vertex (where the sums could round) fall back to the exact edge table.
    """
    n = len(corners_at)
    if counts is None:
        if corners_at.max() > 1 << 12:
            counts = edge_counts(F)
        else:
            cand = (ring[0] != 0) | (ring[1] != 0)
            if not cand.any():
                return cand
            faces = cand[FT[0]] | cand[FT[1]] | cand[FT[2]]
            Eu, count, _ = edge_counts(np.ascontiguousarray(F[faces]))
            return (np.bincount(Eu[count == 1].ravel(), minlength=n) > 0)[:n] & cand
    Eu, count, _ = counts
    return np.bincount(Eu[count == 1].ravel(), minlength=n) > 0


def referenced_with_area(F, A, kind, what="curvature", referenced=None):
    """The referenced vertices (an (n,) mask) of a mesh whose dual cells `A` are all positive there,
    or the MeshError that names the vertices without (`what` names the pointwise quantity)."""
    if referenced is None:
        referenced = np.bincount(np.asarray(F).ravel(), minlength=len(A)) > 0
    zero = referenced & ~(A > 0)
    if zero.any():
        raise MeshError(
            f"vertices {some(np.flatnonzero(zero))} have a {kind} dual cell of area <= 0, "
            f"so their pointwise {what} is undefined ("
            + ("all their faces are degenerate: drop those faces, e.g. with curvlib.clean_mesh, or use "
               "integrated=True)" if kind == "mixed" else "use integrated=True, or the default area='mixed')")
        )
    return referenced


def finish(F, FT, area, first, S, counts, k=True, h="cotan", integrated=False, Hint=None):
    """``(K, H)`` from the vertex sums `S` (rows `first`) and the ``edge_counts`` of the mesh, or the MeshError.

    `Hint`: the integrated H to use instead of the cotangent one (the dihedral formula).
    """
    n = S.shape[1]
    if h is not None:
        check_oriented(F, counts)
    corners_at = np.bincount(FT.ravel(), minlength=n)
    referenced = corners_at > 0
    K = H = None
    if h == "cotan":
        # mean curvature: -(L V) = G / 2 projected on the unit Max normal, halved
        q = first["normal"]
        NM = S[q + 1:q + 4]
        norm = np.sqrt(np.einsum("kn,kn->n", NM, NM))
        good = norm > _tol.NORMAL_CANCEL * S[q]
        g = first["grad"]
        Hint = 0.25 * np.einsum("kn,kn->n", S[g:g + 3], NM) / np.where(good, norm, 1.0)
        Hint *= good
    if k:
        # Gaussian curvature: angle defect, 0 at boundary and unreferenced vertices
        defect = 2.0 * np.pi - S[first["theta"]]
        ring = S[first["ring"]:first["ring"] + 2] if "ring" in first else None
        defect[boundary(F, FT, corners_at, ring, counts) | ~referenced] = 0.0
    if integrated:
        return (defect if k else None), Hint
    A = S[first["area"]]
    referenced_with_area(FT, A, area, "curvature" if k else "mean curvature", referenced)
    if k:
        K = np.full(n, np.nan)   # NaN at unreferenced vertices
        K[referenced] = defect[referenced] / A[referenced]
    if h is not None:
        H = np.full(n, np.nan)
        H[referenced] = Hint[referenced] / A[referenced]
    return K, H


def vertex_area_sums(V, F, kind):
    """(n,) vertex areas of a checked mesh for a canonical `kind` (the one blocked loop)."""
    VT = np.ascontiguousarray(V.T)
    FT = np.ascontiguousarray(F.T)
    Cvor = None
    if kind == "voronoi":
        from ._areas import corner_area_array

        Cvor = corner_area_array(V, F, "voronoi")
    m = len(F)
    if m >= _THREADED:
        half = (m // 2 // _BLOCK) * _BLOCK
        with ThreadPoolExecutor(max_workers=1) as pool:
            other = pool.submit(vertex_sums, VT, FT, len(V), {"area"}, kind, 0, half, Cvor)
            _, S = vertex_sums(VT, FT, len(V), {"area"}, kind, half, m, Cvor)
            S += other.result()[1]
            return S[0]
    return vertex_sums(VT, FT, len(V), {"area"}, kind, Cvor=Cvor)[1][0]
