"""Checks of the generators' numeric parameters (private toolkit of :mod:`curvlib.shapes`)."""

import numpy as np

from .._validate import MeshError

__all__ = ["check_positive"]


def check_positive(x, name):
    """`x` as a float, or a MeshError naming `name` unless it is a finite number > 0."""
    try:
        x = float(x)
    except (TypeError, ValueError):
        raise MeshError(f"{name} must be a positive number; got {x!r}") from None
    if not np.isfinite(x) or x <= 0:
        raise MeshError(f"{name} must be a positive number; got {x!r}")
    return x
