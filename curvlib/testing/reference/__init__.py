"""Reference implementations: one readable function per kernel, loops over vertices and faces allowed.

They are slow on purpose: each follows the formula of the chapter or the paper
line by line, so that the fast, blocked kernels of curvlib can be checked
against them. Grouped by family: ``cotan`` (angle defect, cotangent and dihedral
H, vertex areas), ``tensor`` (Taubin, Rusinkiewicz, face forms, corrected),
``fits`` (quadric, jet), ``topology`` (vertex normals, half-edges, normal cycle).
"""

from . import cotan, fits, tensor, topology

__all__ = ["cotan", "fits", "tensor", "topology"]
