"""Meshes of surfaces, most of which carry the exact curvature of the surface they sample.

Functions returning :class:`ExactMesh` give per-vertex ``K, H, kmin, kmax``,
normals and principal directions of the smooth surface, for testing
estimators; :func:`voxel_surface` and :func:`holed_plate` give closed
surfaces of any genus, without exact curvature.
"""

from ._exact_mesh import ExactMesh
from .icosphere import icosphere
from .spherical_cap import spherical_cap
from .torus import grid_faces, torus
from .sample import sample
from .voxel_surface import holed_plate, voxel_surface

__all__ = ["ExactMesh", "icosphere", "torus", "spherical_cap", "grid_faces", "voxel_surface", "holed_plate", "sample"]
