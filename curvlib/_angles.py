"""Corner angles of a checked mesh (private toolkit): the kernel of :func:`curvlib.internal_angles`."""

import numpy as np

__all__ = ["corner_angles"]


def corner_angles(c):
    """(3, m) corner angles (corner-major) from the mesh's :class:`curvlib._corners.Corners`: ``atan2(|a x b|, a . b)``."""
    return np.arctan2(c.cross_norm, c.dot)
