"""Midpoint subdivision of a triangle mesh (private toolkit of :mod:`curvlib.shapes`)."""

import numpy as np

__all__ = ["subdivide"]


def subdivide(V, F):
    """Split every triangle into four at its edge midpoints (vectorised)."""
    half = np.stack([F, np.roll(F, -1, axis=1)], axis=2).reshape(-1, 2)  # edge i -> i+1
    key = np.sort(half, axis=1)
    uniq, inv = np.unique(key[:, 0] * len(V) + key[:, 1], return_inverse=True)
    a, b = uniq // len(V), uniq % len(V)
    mid = len(V) + inv.reshape(F.shape)  # mid[f, i] = midpoint of edge (i, i+1)
    V = np.vstack([V, 0.5 * (V[a] + V[b])])
    m01, m12, m20 = mid[:, 0], mid[:, 1], mid[:, 2]
    F = np.concatenate([
        np.stack([F[:, 0], m01, m20], 1), np.stack([F[:, 1], m12, m01], 1),
        np.stack([F[:, 2], m20, m12], 1), np.stack([m01, m12, m20], 1),
    ])
    return V, F
