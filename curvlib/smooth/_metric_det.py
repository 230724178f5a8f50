"""The determinant ``EG - F^2`` of a metric, checked (private toolkit of :mod:`curvlib.smooth`)."""

import sympy as sp

__all__ = ["det_W"]


def det_W(E, F, G):
    """``EG - F^2``, with a :class:`~curvlib.smooth.MetricError` if it vanishes identically."""
    from .metric import MetricError   # metric imports this module: the error class is looked up at call time

    W = sp.cancel(E * G - F ** 2)
    if W == 0 or (not W.is_rational_function(*(W.free_symbols or [sp.Dummy()])) and sp.simplify(W) == 0):
        raise MetricError(f"degenerate metric: EG - F^2 = 0 identically (E = {E}, F = {F}, G = {G})")
    return W
