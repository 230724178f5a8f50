"""Polygons to triangles for read_mesh and as_mesh: repeated corners, orientation-keeping triangulation.

Polygons are given as concatenated vertex indices ``flat`` and sizes
``counts``. Work is vectorised per polygon size (all triangles at once, all
quads at once, ...); only non-convex polygons of five or more corners, rare
in practice, are ear-clipped one by one in a Python loop.
"""

import numpy as np

__all__ = ["fan_triangulate", "drop_repeated_corners", "triangulate_polygons"]


def fan_triangulate(flat, counts):
    """Triangles ``(p0, pj, pj+1)`` of polygons given as concatenated indices and sizes.

    Vectorised over all polygons. Returns ``(T, poly)``: (t, 3) int64
    triangles and, per triangle, the index of its polygon. Polygons with
    fewer than 3 corners must be rejected by the caller. The fan keeps the
    orientation only of convex polygons: :func:`triangulate_polygons` handles
    any polygon.
    """
    flat = np.asarray(flat, dtype=np.int64)
    counts = np.asarray(counts, dtype=np.int64)
    starts = np.cumsum(counts) - counts
    ntri = counts - 2
    poly = np.repeat(np.arange(len(counts)), ntri)
    first = np.cumsum(ntri) - ntri
    j = np.arange(ntri.sum()) - np.repeat(first, ntri) + 1
    s = starts[poly]
    return np.stack([flat[s], flat[s + j], flat[s + j + 1]], axis=1), poly


def drop_repeated_corners(flat, counts):
    """Remove repeated corners from polygons; drop the polygons that cannot be kept.

    A corner equal to the next one around the polygon (cyclically) is
    removed, so a quad ``[a, b, b, c]`` becomes the triangle ``[a, b, c]``.
    A polygon left with fewer than three corners, or that still lists a
    vertex twice (``[a, b, c, a, d, e]``, a figure eight), is dropped.

    Returns ``(flat, counts, kept, shortened)``: the remaining polygons, the
    indices (into the input polygons) of those kept, and a boolean mask over
    the kept ones telling which lost a repeated corner. When nothing
    repeats, the inputs are returned unchanged (the common case costs a few
    comparisons per corner).
    """
    flat = np.asarray(flat, dtype=np.int64)
    counts = np.asarray(counts, dtype=np.int64)
    m = len(counts)
    if m and (counts == 3).all() and len(flat) == 3 * m:  # all triangles: no corner to remove, only drops
        T = flat.reshape(-1, 3)
        rep = (T[:, 0] == T[:, 1]) | (T[:, 1] == T[:, 2]) | (T[:, 2] == T[:, 0])
        if not rep.any():
            return flat, counts, np.arange(m), np.zeros(m, bool)
        kept = np.flatnonzero(~rep)
        return T[kept].ravel(), counts[kept], kept, np.zeros(len(kept), bool)
    starts = np.cumsum(counts) - counts
    poly = np.repeat(np.arange(m), counts)
    nxt = np.arange(len(flat)) + 1
    last = starts + counts - 1
    nxt[last] = starts  # the corner after the last is the first
    same = flat == flat[nxt]
    removed = np.bincount(poly[same], minlength=m) if same.any() else np.zeros(m, np.int64)
    if same.any():
        flat = flat[~same]
        poly = poly[~same]
        counts = counts - removed
    # any vertex still listed twice in one polygon: sort (polygon, vertex) pairs, look at neighbours
    ok = counts >= 3
    if len(flat):
        if (counts == 3).all():
            T = flat.reshape(-1, 3)
            dup = (T[:, 0] == T[:, 1]) | (T[:, 1] == T[:, 2]) | (T[:, 2] == T[:, 0])
        else:
            order = np.lexsort((flat, poly))
            f, p = flat[order], poly[order]
            twin = (f[1:] == f[:-1]) & (p[1:] == p[:-1])
            dup = np.zeros(m, bool)
            dup[p[1:][twin]] = True
        ok &= ~dup
    if ok.all() and not removed.any():
        return flat, counts, np.arange(m), np.zeros(m, bool)
    keep_corner = ok[poly]
    kept = np.flatnonzero(ok)
    return flat[keep_corner], counts[kept], kept, removed[kept] > 0


def triangulate_polygons(V, flat, counts):
    """Triangulate polygons so that every triangle keeps its polygon's orientation.

    Parameters
    ----------
    V : (n, 3) float ndarray
        Vertex positions (indices in `flat` must be valid).
    flat, counts : int ndarrays
        Concatenated corners and polygon sizes (all at least 3, no vertex
        repeated within a polygon: see :func:`drop_repeated_corners`).

    Returns
    -------
    T : (t, 3) int64 ndarray
        Triangles, polygon by polygon in input order.
    poly : (t,) int64 ndarray
        The polygon each triangle comes from.

    Notes
    -----
    A polygon's orientation is its Newell normal (the area vector: the sum
    of ``p_i x p_(i+1)``). A corner is reflex when the turn
    ``(p_i - p_(i-1)) x (p_(i+1) - p_i)`` points against that normal.
    Convex polygons (no reflex corner) are fanned from their first corner,
    as before; a quad with one reflex corner is fanned from that corner
    (its only valid diagonal); other non-convex polygons are ear-clipped in
    the plane orthogonal to their normal, one polygon at a time (a loop over
    the rare non-convex pentagons and larger, not over faces). Every
    triangle then has a normal on the same side as the polygon's, and the
    triangle areas sum to the polygon's area when the polygon is planar and
    simple. A self-intersecting polygon, for which no such triangulation
    exists, falls back to the fan.
    """
    flat = np.asarray(flat, dtype=np.int64)
    counts = np.asarray(counts, dtype=np.int64)
    m = len(counts)
    if m == 0:
        return np.zeros((0, 3), np.int64), np.zeros(0, np.int64)
    if (counts == 3).all():
        return flat.reshape(-1, 3), np.arange(m)
    starts = np.cumsum(counts) - counts
    ntri = counts - 2
    first = np.cumsum(ntri) - ntri
    T = np.empty((int(ntri.sum()), 3), np.int64)
    poly = np.repeat(np.arange(m), ntri)
    for k in np.unique(counts).tolist():  # one vectorised pass per polygon size
        idx = np.flatnonzero(counts == k)
        R = flat[starts[idx, None] + np.arange(k)]                        # (g, k) corners
        if k == 3:
            T[first[idx]] = R
            continue
        shift = np.zeros(len(idx), np.int64)                             # fan apex, per polygon
        P = V[R]                                                          # (g, k, 3)
        Pn = np.roll(P, -1, axis=1)
        normal = np.cross(P, Pn).sum(axis=1)                              # Newell normal (g, 3)
        turn = np.einsum("gkc,gc->gk", np.cross(P - np.roll(P, 1, axis=1), Pn - P), normal)
        reflex = turn < 0
        nreflex = reflex.sum(axis=1)
        if k == 4:
            one = nreflex == 1
            shift[one] = np.argmax(reflex[one], axis=1)
            hard = np.flatnonzero(nreflex > 1)
        else:
            hard = np.flatnonzero(nreflex > 0)
        # rotate each polygon so that its apex comes first, then fan
        Rs = np.take_along_axis(R, (shift[:, None] + np.arange(k)) % k, axis=1)
        j = np.arange(1, k - 1)
        tris = np.stack([np.broadcast_to(Rs[:, :1], (len(idx), k - 2)), Rs[:, j], Rs[:, j + 1]], axis=2)
        for g in hard.tolist():  # rare: non-convex polygons (Python loop over those only)
            local = _ear_clip(P[g], normal[g])
            if local is not None:
                tris[g] = R[g][local]
        T[first[idx, None] + np.arange(k - 2)] = tris
    return T, poly


def _ear_clip(P, normal):
    """Ear clipping of one polygon (k, 3) with area vector `normal`; local (k - 2, 3) triangles or None."""
    k = len(P)
    nn = float(np.linalg.norm(normal))
    if nn == 0:
        return None
    n = normal / nn
    a = np.array([1.0, 0, 0]) if abs(n[0]) < 0.9 else np.array([0.0, 1, 0])
    u = np.cross(n, a)
    u /= np.linalg.norm(u)
    w = np.cross(n, u)
    Q = np.c_[P @ u, P @ w]  # counter-clockwise in (u, w) because (u, w, n) is right-handed
    scale = float(np.abs(Q - Q.mean(axis=0)).max()) or 1.0
    eps = 1e-12 * scale * scale

    def cross(o, p, q):
        return (p[0] - o[0]) * (q[1] - o[1]) - (p[1] - o[1]) * (q[0] - o[0])

    rest = list(range(k))
    out = []
    while len(rest) > 3:
        r = len(rest)
        for t in range(r):
            i0, i1, i2 = rest[t - 1], rest[t], rest[(t + 1) % r]
            a0, a1, a2 = Q[i0], Q[i1], Q[i2]
            if cross(a0, a1, a2) <= eps:
                continue  # reflex or flat corner: not an ear
            inside = False
            for j in rest:
                if j in (i0, i1, i2):
                    continue
                p = Q[j]
                if cross(a0, a1, p) >= -eps and cross(a1, a2, p) >= -eps and cross(a2, a0, p) >= -eps:
                    inside = True
                    break
            if not inside:
                out.append((i0, i1, i2))
                del rest[t]
                break
        else:
            return None  # no ear: self-intersecting or degenerate polygon
    out.append(tuple(rest))
    return np.array(out, np.int64)
