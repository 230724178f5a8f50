"""Triangle areas from side lengths by Kahan's stable Heron formula (private toolkit)."""

import numpy as np

from ._validate import MeshError

__all__ = ["heron_area"]


def heron_area(l):
    """Triangle areas from side lengths, Kahan's cancellation-free Heron formula.

    Raises MeshError for sides that violate the triangle inequality beyond
    rounding; a flat (collinear) triangle gets area 0.
    """
    s = -np.sort(-l, axis=1)  # descending: a >= b >= c
    a, b, c = s[:, 0], s[:, 1], s[:, 2]
    q = (a + (b + c)) * (c - (a - b)) * (c + (a - b)) * (a + (b - c))
    tol = 8 * np.finfo(float).eps * np.maximum(a, np.finfo(float).tiny) ** 4
    if (q < -tol).any():
        bad = np.flatnonzero(q < -tol)
        raise MeshError(f"squared edge lengths violate the triangle inequality in {len(bad)} face(s): {bad[:5].tolist()}")
    return 0.25 * np.sqrt(np.maximum(q, 0.0))
