"""Numerical tolerances used across curvlib, in one place.

Every threshold here is *relative* (scale-free): a mesh scaled by 1e-8 or 1e8
is treated exactly like the unscaled one.
"""

#: A face whose doubled area ``|a x b|`` is at most ``DEGENERATE * max(|a|^2, |b|^2)``
#: is treated as degenerate (zero area) by the area and cotangent formulas.
DEGENERATE = 1e-14
