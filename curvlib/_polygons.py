"""Fan triangulation of polygon lists (shared by read_mesh and as_mesh)."""

import numpy as np


def fan_triangulate(flat, counts):
    """Triangles ``(p0, pj, pj+1)`` of polygons given as concatenated indices and sizes.

    Vectorised over all polygons. Returns ``(T, poly)``: (t, 3) int64
    triangles and, per triangle, the index of its polygon. Polygons with
    fewer than 3 corners must be rejected by the caller.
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
