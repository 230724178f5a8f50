"""Symbolic differential geometry of parametric surfaces (sympy).

``import curvlib`` does not import this package (sympy is slow to import);
use ``import curvlib.smooth`` or ``from curvlib import smooth``.

Contents, by topic:

- surfaces: :class:`ParametricSurface`, :func:`graph`, :func:`surface_of_revolution`,
  and the :mod:`~curvlib.smooth.catalogue` of classical surfaces;
- differentials (§5.2): :func:`differential`, :func:`differential_along_curve`,
  :func:`gauss_map_differential`;
- geodesic circles (5.9), (5.10): about any point of any surface (or metric),
  :func:`geodesic_circle_at` (series from the metric) and
  :func:`shoot_geodesic_circle` (measured by shooting geodesics with scipy);
  the constant-curvature closed forms :func:`geodesic_circle`; the
  rotationally symmetric model :func:`geodesic_circle_series` with
  :func:`jacobi_series`, and :func:`geodesic_circle_of_revolution`;
  the limits :func:`curvature_from_circumference`, :func:`curvature_from_area`;
- Gauss–Bonnet (5.11), (5.16): :func:`total_gaussian_curvature`,
  :func:`total_geodesic_curvature`, and the derivation on any surface of
  revolution :func:`gauss_bonnet_of_revolution`;
- intrinsic geometry from a metric alone (Theorema Egregium, §5.5):
  :func:`gaussian_curvature_from_metric` (Brioschi), :func:`christoffel_symbols`,
  :func:`laplace_beltrami`, :func:`geodesic_curvature_from_metric`, :func:`metric_of`,
  :class:`MetricError`.

All curvatures follow curvlib's convention: ``II(a, b) = a . dn(b)`` (no
minus sign), outward normals on closed surfaces, sphere positive,
``H = (kmin + kmax) / 2``, ``kmin <= kmax``.
"""

from .parametric_surface import ParametricSurface, graph, surface_of_revolution
from . import catalogue
from .differential import differential, differential_along_curve, gauss_map_differential
from .geodesic_circle import (
    GeodesicCircle, curvature_from_area, curvature_from_circumference, geodesic_circle, geodesic_circle_of_revolution,
    geodesic_circle_series, jacobi_series,
)
from .gauss_bonnet import (
    GaussBonnetOfRevolution, Integral, gauss_bonnet_of_revolution, total_gaussian_curvature, total_geodesic_curvature,
)
from .geodesic_disk import ShotGeodesicCircle, geodesic_circle_at, shoot_geodesic_circle
from .metric import (
    MetricError, christoffel_symbols, gaussian_curvature_from_metric, geodesic_curvature_from_metric, laplace_beltrami,
    metric_of,
)

__all__ = [
    "ParametricSurface", "graph", "surface_of_revolution", "catalogue",
    "differential", "differential_along_curve", "gauss_map_differential",
    "geodesic_circle", "geodesic_circle_series", "jacobi_series", "geodesic_circle_of_revolution",
    "curvature_from_circumference", "curvature_from_area", "GeodesicCircle",
    "geodesic_circle_at", "shoot_geodesic_circle", "ShotGeodesicCircle",
    "total_gaussian_curvature", "total_geodesic_curvature", "Integral",
    "gauss_bonnet_of_revolution", "GaussBonnetOfRevolution",
    "gaussian_curvature_from_metric", "christoffel_symbols", "laplace_beltrami", "geodesic_curvature_from_metric",
    "metric_of", "MetricError",
]
