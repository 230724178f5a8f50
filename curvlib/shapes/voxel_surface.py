"""Closed surfaces of any genus: the boundary of a set of voxels, optionally smoothed."""

import numpy as np
import scipy.sparse as sp

from ..check_mesh import MeshError
from ._subdivide import subdivide

__all__ = ["voxel_surface", "holed_plate"]


def voxel_surface(mask, *, subdivisions=0, smoothing=0):
    """Boundary surface of a 3D voxel mask, as an outward-oriented triangle mesh.

    Every face between a filled and an empty voxel becomes two triangles;
    lattice points shared by faces are shared vertices. The surface is closed
    and, if no two filled voxels touch only along an edge or at a corner,
    a 2-manifold whose genus is that of the filled region.

    Parameters
    ----------
    mask : (a, b, c) array_like of bool
        Filled voxels; unit voxels with the corner of ``mask[0, 0, 0]`` at
        the origin.
    subdivisions : int, optional
        1-to-4 midpoint subdivisions applied before smoothing.
    smoothing : int, optional
        Rounds of Taubin's lambda/mu smoothing (shrink-free), which rounds the
        blocky shape into a smooth-looking one without changing its topology.

    Returns
    -------
    V : (n, 3) float ndarray
    F : (m, 3) int64 ndarray

    Examples
    --------
    >>> import numpy as np, curvlib
    >>> V, F = curvlib.shapes.voxel_surface(np.ones((1, 1, 1), bool))   # a cube
    >>> len(V), len(F), curvlib.euler_characteristic(V, F)
    (8, 12, 2)
    """
    mask = np.asarray(mask)
    if mask.ndim != 3 or mask.dtype != bool:
        raise MeshError(f"mask must be a 3D boolean array; got shape {mask.shape} and dtype {mask.dtype}")
    if not mask.any():
        raise MeshError("mask has no filled voxel")
    padded = np.pad(mask, 1)
    quads = []
    for axis in range(3):
        b, c = (axis + 1) % 3, (axis + 2) % 3
        eb, ec, ea = np.eye(3, dtype=np.int64)[[b, c, axis]]
        for sign in (1, -1):
            nb = np.roll(padded, -sign, axis=axis)
            cells = np.argwhere(padded & ~nb) - 1  # filled voxel with an empty neighbour
            base = cells + (ea if sign > 0 else 0)
            corners = [base, base + eb, base + eb + ec, base + ec]
            if sign < 0:
                corners = corners[::-1]
            quads.append(np.stack(corners, axis=1))
    Q = np.concatenate(quads)  # (q, 4, 3) integer lattice points
    pts, inv = np.unique(Q.reshape(-1, 3), axis=0, return_inverse=True)
    Qi = inv.reshape(-1, 4)
    F = np.concatenate([Qi[:, [0, 1, 2]], Qi[:, [0, 2, 3]]]).astype(np.int64)
    V = pts.astype(float)
    for _ in range(int(subdivisions)):
        V, F = subdivide(V, F)
    if smoothing:
        V = _taubin_smooth(V, F, int(smoothing))
    return V, F


def _taubin_smooth(V, F, rounds, lam=0.5, mu=-0.53):
    """Taubin's lambda/mu smoothing with uniform (umbrella) weights."""
    n = len(V)
    i = np.concatenate([F[:, 0], F[:, 1], F[:, 2]])
    j = np.concatenate([F[:, 1], F[:, 2], F[:, 0]])
    A = sp.coo_matrix((np.ones(len(i)), (i, j)), shape=(n, n)).tocsr()
    A = ((A + A.T) > 0).astype(float)
    W = sp.diags(1.0 / np.asarray(A.sum(axis=1)).ravel()) @ A
    for _ in range(rounds):
        V = V + lam * (W @ V - V)
        V = V + mu * (W @ V - V)
    return V


def holed_plate(genus=2, *, subdivisions=2, smoothing=30):
    """A smooth-looking closed surface of the given genus: a plate with `genus` holes.

    Built by :func:`voxel_surface` from a ``(2 genus + 1) x 3 x 1`` block of
    voxels with holes, then subdivided and smoothed. It has no exact
    curvature; it is for topology (Gauss--Bonnet, ``chi = 2 - 2 genus``).

    Parameters
    ----------
    genus : int, optional
        Number of holes, 0 to 20.
    subdivisions, smoothing : int, optional
        See :func:`voxel_surface`.

    Returns
    -------
    V : (n, 3) float ndarray
    F : (m, 3) int64 ndarray

    Examples
    --------
    >>> import curvlib
    >>> V, F = curvlib.shapes.holed_plate(2, subdivisions=0, smoothing=0)
    >>> curvlib.euler_characteristic(V, F)
    -2
    """
    if not isinstance(genus, (int, np.integer)) or isinstance(genus, bool) or not 0 <= genus <= 20:
        raise MeshError(f"genus must be an integer from 0 to 20; got {genus!r}")
    mask = np.ones((2 * genus + 1, 3, 1), dtype=bool)
    mask[1::2, 1, 0] = False
    if genus == 0:
        mask = np.ones((1, 1, 1), dtype=bool)
    return voxel_surface(mask, subdivisions=subdivisions, smoothing=smoothing)
