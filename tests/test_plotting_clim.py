"""Default colour limits of curvlib.plotting: robust percentiles, not +-max|value|."""

import numpy as np
import pytest

pv = pytest.importorskip("pyvista")

import curvlib  # noqa: E402
from curvlib.plotting import _default_clim, curvature_figure  # noqa: E402


def _spiky(rng, n):
    v = rng.normal(0, 1.0, n)
    v[:3] = [90.0, -60.0, 75.0]                  # three spikes, as at a real mesh's sharp corners
    return v


def test_robust_limits_ignore_spikes():
    rng = np.random.default_rng(0)
    v = _spiky(rng, 2000)
    lo, hi = _default_clim(v, True, True)
    assert lo == -hi and hi == pytest.approx(np.percentile(np.abs(v), 98))
    assert 1.5 < hi < 3.5                        # the bulk (|N(0, 1)| has its 98th percentile at 2.33)
    assert _default_clim(v, True, False) == (-90.0, 90.0)    # the old behaviour on request
    lo, hi = _default_clim(v + 10, False, True)
    assert (lo, hi) == pytest.approx(tuple(np.percentile(v + 10, [2, 98])))
    # degenerate inputs still give a usable range
    assert _default_clim(np.zeros(5), True, True) == (-1.0, 1.0)
    assert _default_clim(np.full(5, np.nan), True, True) == (-1.0, 1.0)
    assert _default_clim(np.full(5, 2.0), False, True) == (1.0, 3.0)
    lo, hi = _default_clim(np.array([np.nan, 1.0, 2.0, 3.0]), False, False)
    assert (lo, hi) == (1.0, 3.0)


def test_figure_uses_the_robust_limits():
    s = curvlib.shapes.icosphere(3)
    v = _spiky(np.random.default_rng(1), len(s.V))
    p = curvature_figure(s.V, s.F, v, name="H")
    try:
        lo, hi = p.mapper.scalar_range
    finally:
        p.close()
    assert hi == pytest.approx(np.percentile(np.abs(v), 98)) and lo == -hi
