"""Which faces are degenerate (zero area), by the one relative test of :mod:`curvlib._tol`."""

import numpy as np

from . import _tol


def degenerate_faces(cross_norm, l_sq):
    """Boolean (m,) mask: ``|a x b| <= DEGENERATE * max(l_sq)`` per face.

    `cross_norm` is twice the face area, `l_sq` the (m, 3) squared edge
    lengths. Scale-free, so a mesh scaled by 1e-8 or 1e8 gives the same mask.
    A face with a zero-length edge is always degenerate.
    """
    return cross_norm <= _tol.DEGENERATE * np.max(l_sq, axis=1)
