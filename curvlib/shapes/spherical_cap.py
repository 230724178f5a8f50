"""A spherical cap: a sphere mesh cut open around its north pole."""

import numpy as np

from ..check_mesh import MeshError
from ._exact_mesh import ExactMesh
from ._params import check_positive
from .icosphere import icosphere

__all__ = ["spherical_cap"]


def spherical_cap(level=4, radius=1.0, angle=np.pi / 3):
    """The faces of an icosphere within a polar angle of the north pole.

    A face is kept when its centroid is within polar angle `angle` of
    ``(0, 0, radius)``; vertices no kept face uses are dropped. The result is
    a disk (one boundary curve, Euler characteristic 1) whose boundary
    zig-zags along the circle of latitude ``pi/2 - angle``.

    Parameters
    ----------
    level : int, optional
        Subdivision level of the icosphere (0 to 9).
    radius : float, optional
        Sphere radius.
    angle : float, optional
        Polar angle of the cut, in radians, strictly between 0 and pi.

    Returns
    -------
    ExactMesh
        With the sphere's curvature (``K = 1/R^2``, ``H = 1/R``).

    Examples
    --------
    >>> import curvlib
    >>> cap = curvlib.shapes.spherical_cap(3)
    >>> curvlib.euler_characteristic(cap.V, cap.F), len(curvlib.boundary_loops(cap.F))
    (1, 1)
    """
    radius = check_positive(radius, "radius")
    if not 0 < float(angle) < np.pi:
        raise MeshError(f"angle must be strictly between 0 and pi; got {angle!r}")
    s = icosphere(level, radius)
    c = s.V[s.F].mean(axis=1)
    polar = np.arctan2(np.linalg.norm(c[:, :2], axis=1), c[:, 2])
    F = s.F[polar < angle]
    if len(F) == 0:
        raise MeshError(f"angle {angle!r} is too small for level {level}: no face is kept")
    used = np.unique(F)
    remap = np.full(len(s.V), -1, dtype=np.int64)
    remap[used] = np.arange(len(used))
    pick = lambda a: a[used]  # noqa: E731
    return ExactMesh(pick(s.V), remap[F], pick(s.K), pick(s.H), pick(s.kmin), pick(s.kmax),
                     pick(s.N), pick(s.dmin), pick(s.dmax),
                     name=f"spherical_cap(level={level}, radius={radius:g}, angle={float(angle):.4g})")
