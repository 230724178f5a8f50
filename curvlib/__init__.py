"""curvlib: curvature of surfaces, smooth and discrete.

The executable companion to Chapter 5 (curvature of surfaces). Every
function that returns a curvature follows one convention (see the book's
conventions page): outward normals, shape operator ``dn``, so a sphere of
radius R has ``H = kmin = kmax = 1/R`` and ``K = 1/R^2``;
``H = (kmin + kmax) / 2``; ``kmin <= kmax`` by value.

``import curvlib`` needs only numpy and scipy; the symbolic part
(``curvlib.smooth``, sympy) and plotting (``curvlib.plotting``, pyvista) are
imported on demand.
"""

# validation
from .check_mesh import MeshError, check_mesh
from ._warnings import MeshWarning

# mesh elements: lengths, angles, areas, topology
from .edge_lengths import edge_lengths
from .internal_angles import internal_angles, internal_angles_intrinsic
from .face_areas import face_areas
from .vertex_areas import VERTEX_AREA_KINDS, corner_areas, vertex_areas
from .edges import EdgeTopology, edges
from .boundary_vertices import boundary_edge_count, boundary_vertices
from .boundary_loops import boundary_loops
from .euler_characteristic import euler_characteristic
from .manifold import Manifold, manifold

# Gaussian curvature (§5.7.2)
from .angle_defect import angle_defect, angle_defect_intrinsic
from .boundary_geodesic_curvature import boundary_geodesic_curvature
from .gaussian_curvature import gaussian_curvature

# meshes with exact curvature
from . import shapes

# discrete core (§5.5.1, §5.7.2)
from .face_normals import face_normals
from .vertex_normals import VERTEX_NORMAL_WEIGHTINGS, vertex_normals
from .cotan_laplacian import cotan_laplacian, cotan_laplacian_intrinsic
from .mass_matrix import MASS_MATRIX_KINDS, mass_matrix
from .mean_curvature_normal import mean_curvature_normal
from .dihedral_angles import dihedral_angles
from .mean_curvature import MEAN_CURVATURE_METHODS, mean_curvature
from .orientation_consistent import MisorientedEdges, misoriented_edges, orientation_consistent
from .oriented_faces import oriented_faces
from .principal_curvatures_from_hk import PrincipalCurvatures, principal_curvatures_from_hk

# mesh input and output
from .read_mesh import MESH_FORMATS, ReadInfo, read_mesh
from .write_mesh import write_mesh
from .as_mesh import as_mesh
from .merge_vertices import MergedVertices, merge_vertices
from .clean_mesh import CleanMesh, clean_mesh

# curvature tensor estimators (§5.7.1) and the one API
from .face_second_fundamental_forms import FaceSecondFundamentalForms, face_second_fundamental_forms
from .taubin_curvature import taubin_curvature
from .rusinkiewicz_curvature import rusinkiewicz_curvature
from .quadric_curvature import quadric_curvature
from .normal_cycle_curvature import normal_cycle_curvature
from .corrected_curvature import corrected_curvature
from .jet_curvature import jet_curvature
from .curvature import AREA_KINDS, METHODS, Curvature, curvature

# point clouds: normals and curvature without a mesh
from .point_cloud_curvature import PointCloudCurvature, point_cloud_curvature

# mean curvature flow (§5.5.1)
from .mean_curvature_flow import FLOW_NORMALIZATIONS, FLOW_SCHEMES, MeanCurvatureFlow, mean_curvature_flow

# geodesic distance (§5.8 comparison formulas)
from .heat_geodesic_distance import heat_geodesic_distance

__version__ = "0.1.0"  # the one definition: pyproject.toml reads it (dynamic version)

__all__ = [
    "MeshError", "MeshWarning", "check_mesh",
    "edge_lengths", "internal_angles", "internal_angles_intrinsic", "face_areas",
    "VERTEX_AREA_KINDS", "corner_areas", "vertex_areas", "EdgeTopology", "edges",
    "boundary_edge_count", "boundary_vertices", "boundary_loops", "euler_characteristic", "Manifold", "manifold",
    "angle_defect", "angle_defect_intrinsic", "boundary_geodesic_curvature", "gaussian_curvature",
    "shapes",
    "face_normals", "VERTEX_NORMAL_WEIGHTINGS", "vertex_normals", "cotan_laplacian", "cotan_laplacian_intrinsic",
    "MASS_MATRIX_KINDS", "mass_matrix", "mean_curvature_normal", "dihedral_angles", "MEAN_CURVATURE_METHODS", "mean_curvature",
    "MisorientedEdges", "misoriented_edges", "orientation_consistent", "oriented_faces",
    "PrincipalCurvatures", "principal_curvatures_from_hk", "MESH_FORMATS", "read_mesh", "write_mesh", "as_mesh",
    "ReadInfo", "MergedVertices", "merge_vertices", "CleanMesh", "clean_mesh",
    "FaceSecondFundamentalForms", "face_second_fundamental_forms", "taubin_curvature", "rusinkiewicz_curvature",
    "quadric_curvature", "normal_cycle_curvature", "corrected_curvature", "jet_curvature", "AREA_KINDS", "METHODS", "Curvature", "curvature",
    "PointCloudCurvature", "point_cloud_curvature",
    "FLOW_SCHEMES", "FLOW_NORMALIZATIONS", "MeanCurvatureFlow", "mean_curvature_flow",
    "heat_geodesic_distance",
]


def __getattr__(name):
    """Import :mod:`curvlib.smooth` (sympy) on first use of ``curvlib.smooth``."""
    if name == "smooth":
        import importlib

        return importlib.import_module(".smooth", __name__)
    raise AttributeError(f"module {__name__!r} has no attribute {name!r}")
