"""The container for a mesh that carries the exact curvature of the surface it samples."""

from dataclasses import dataclass, field

import numpy as np


@dataclass(frozen=True, eq=False)
class ExactMesh:
    """A triangle mesh sampled from a smooth surface, with that surface's exact curvature.

    All per-vertex arrays have one row per vertex and follow the curvlib
    convention (outward normals, ``H = (kmin + kmax) / 2``, sphere positive).
    Principal directions are NaN where the surface is umbilic
    (``kmin == kmax``), where they are undefined.

    Attributes
    ----------
    V : (n, 3) float ndarray
        Vertex positions (on the surface).
    F : (m, 3) int64 ndarray
        Triangles, oriented so that their normals point like `N`.
    K, H, kmin, kmax : (n,) float ndarray
        Gaussian, mean and principal curvatures of the surface at each vertex.
    N : (n, 3) float ndarray
        Unit normal of the surface at each vertex.
    dmin, dmax : (n, 3) float ndarray
        Unit principal directions (NaN at umbilics).
    name : str
        What was sampled, e.g. ``"torus(R=1, r=0.4)"``.
    """

    V: np.ndarray
    F: np.ndarray
    K: np.ndarray
    H: np.ndarray
    kmin: np.ndarray
    kmax: np.ndarray
    N: np.ndarray
    dmin: np.ndarray
    dmax: np.ndarray
    name: str = field(default="")

    def __repr__(self):
        return f"ExactMesh({self.name}, {len(self.V)} vertices, {len(self.F)} faces)"
