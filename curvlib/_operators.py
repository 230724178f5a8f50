"""The cotangent Laplacian and the mass matrices of a checked mesh (private toolkit).

The unchecked kernels of :func:`curvlib.cotan_laplacian`,
:func:`curvlib.cotan_laplacian_intrinsic` and :func:`curvlib.mass_matrix`, and
the corner cotangents and area gradient (``-L @ V`` without assembling L) that
the mean-curvature functions share with them.
"""

import numpy as np
import scipy.sparse as sp

from . import _tol
from ._areas import dual_areas
from ._corners import corner_sum, corners
from ._face_measures import areas
from ._heron import heron_area
from .edges import edges

__all__ = ["area_gradient", "assemble", "corner_cotangents", "intrinsic_laplacian", "laplacian", "mass"]


def laplacian(c, F, n):
    """The cotan Laplacian L of a checked mesh from its corners `c` (:func:`curvlib._corners.corners`)."""
    cot, skip = corner_cotangents(c)
    return assemble(cot.T, skip, F, n)


def corner_cotangents(c):
    """(3, m) cotangent of every corner angle (corner-major), 0 on degenerate faces, and the degenerate mask."""
    cross = c.cross_norm[0]  # 2 * area
    skip = _tol.degenerate(cross, c.a2.max(axis=0))  # the largest of the three squared edge lengths
    cot = c.dot / np.where(skip, 1.0, cross)
    if skip.any():
        cot[:, skip] = 0.0
    return cot, skip


def intrinsic_laplacian(l_sq, F, n):
    """The cotan Laplacian from checked (m, 3) squared edge lengths, int64 `F` and `n` vertices."""
    area = heron_area(np.sqrt(l_sq))
    skip = _tol.degenerate(2.0 * area, l_sq.max(axis=1))
    a2, b2, c2 = l_sq[:, 0:1], l_sq[:, 1:2], l_sq[:, 2:3]
    adj = np.hstack([b2 + c2 - a2, c2 + a2 - b2, a2 + b2 - c2])  # 2 |u||v| cos, corner i
    cot = adj / np.where(skip, 1.0, 4.0 * area)[:, None]
    return assemble(cot, skip, F, n)


def assemble(cot, skip, F, n):
    """L from the (m, 3) corner cotangents; faces marked in `skip` contribute nothing."""
    cot = np.where(skip[:, None], 0.0, cot)
    topo = edges(F)  # face_edge[f, i]: the edge opposite corner i, whose weight is cot[f, i] / 2
    w = np.bincount(topo.face_edge.ravel(), weights=0.5 * cot.ravel(), minlength=len(topo.E))
    i, j = topo.E[:, 0], topo.E[:, 1]
    diag = -(np.bincount(i, weights=w, minlength=n) + np.bincount(j, weights=w, minlength=n))
    rows = np.concatenate([i, j, np.arange(n)])
    cols = np.concatenate([j, i, np.arange(n)])
    return sp.csr_matrix((np.concatenate([w, w, diag]), (rows, cols)), shape=(n, n))


def area_gradient(cot, c, F, n):
    """``-(L @ V)`` straight from the faces: sum over corners of ``cot/2 (V_i - V_j)``, no matrix.

    Vertex i of a face gets ``-(cot_{i+1} b_i + cot_{i+2} a_i) / 2`` (edges (i, i+2) and
    (i, i+1), opposite corners i+1 and i+2): differences of positions first, as in
    :func:`curvlib.mean_curvature_normal`.
    """
    d = c.b * cot[[1, 2, 0]]
    d += c.a * cot[[2, 0, 1]]
    out = np.empty((n, 3))
    for k in range(3):
        out[:, k] = -0.5 * corner_sum(c, d[k], n)
    return out


def mass(V, F, kind, c=None):
    """The mass matrix of a checked mesh and a known `kind` (`c`: its corners, if already computed)."""
    n = len(V)
    if kind != "full":
        return sp.csr_matrix(sp.diags(dual_areas(V, F, corners(V, F) if c is None else c, n, kind)))
    A = areas(V, F)
    rows = np.repeat(F, 3, axis=1).ravel()
    cols = np.tile(F, (1, 3)).ravel()
    eye = np.eye(3, dtype=bool).ravel()
    data = (A[:, None] * np.where(eye, 1.0 / 6.0, 1.0 / 12.0)[None, :]).ravel()
    return sp.csr_matrix((data, (rows, cols)), shape=(n, n))
