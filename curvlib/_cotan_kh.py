"""Angle-defect K and cotangent H in one pass over the faces (private; ``curvature(method="cotan")``).

The same quantities as :func:`curvlib.gaussian_curvature` and
:func:`curvlib.mean_curvature` (``method="cotan"``), computed together for
speed: each value that is the same at the three corners of a face (the
doubled area ``|a x b|``, the face normal ``a x b``, the degeneracy test) is
formed once per face instead of once per corner, the three edge vectors of a
face are shared by its corners, the dual-cell areas and the vertex counts are
computed once for both quantities, and the faces are processed in blocks
whose temporaries stay in the processor's cache. Values agree with the
composable functions to rounding (``tests/test_curvature.py`` checks it on
every test mesh, degenerate ones included).
"""

import numpy as np

from . import _tol
from .check_mesh import MeshError, _some
from .orientation_consistent import misoriented_edges
from .vertex_areas import _corner_areas_block

_BLOCK = 1 << 15  # faces per block: the ~30 (block,) float64 temporaries fit in a 1-2 MB cache


def _face_block(VT, FT, s, e, area, theta, C, W, G):
    """Per-corner angle, dual-cell area, Max-normal weights and area gradient of faces s:e.

    Writes ``theta[:, s:e]`` (corner angles), ``C[:, s:e]`` (the `area`
    kind's corner areas, as :func:`curvlib.corner_areas`), ``W[k, :, s:e]`` (Max
    weighted face normal at each corner, 0 on degenerate faces) and
    ``G[k, :, s:e]`` (the corner's term of ``-(L V)``, i.e. of the area
    gradient). Corner i of face f is vertex ``F[f, i]``; the edge opposite
    corner i is ``E_i`` (``E_0 = p2 - p1``, ``E_1 = p0 - p2``, ``E_2 = p1 - p0``),
    so the edges at corner i are ``a_i = E_{i+2}`` (to i+1) and ``b_i = -E_{i+1}`` (to i+2).
    """
    f0, f1, f2 = FT[0, s:e], FT[1, s:e], FT[2, s:e]
    E = np.empty((3, 3, e - s))  # E[i, k]: coordinate k of the edge opposite corner i
    for k in range(3):
        x = VT[k]
        p0, p1, p2 = x[f0], x[f1], x[f2]
        np.subtract(p2, p1, out=E[0, k])
        np.subtract(p0, p2, out=E[1, k])
        np.subtract(p1, p0, out=E[2, k])
    l2 = np.einsum("ikm,ikm->im", E, E)  # squared length of the edge opposite corner i
    # face normal a_0 x b_0 = (p1 - p0) x (p2 - p0) = E_1 x E_2 (as np.cross orders it)
    a, b = E[1], E[2]
    N = np.empty((3, e - s))
    np.subtract(a[1] * b[2], a[2] * b[1], out=N[0])
    np.subtract(a[2] * b[0], a[0] * b[2], out=N[1])
    np.subtract(a[0] * b[1], a[1] * b[0], out=N[2])
    dbl = np.sqrt(np.einsum("km,km->m", N, N))  # twice the area
    # a_i . b_i with b_i = 0 - E_{i+1}: equal to p_{i+2} - p_i, +0 (not -0) where they coincide,
    # so that a corner with a zero-length edge gets the angle atan2(0, +0) = 0 as in internal_angles
    dot = np.empty((3, e - s))
    nb = np.empty((3, e - s))
    for i in range(3):
        np.subtract(0.0, E[(i + 1) % 3], out=nb)
        dot[i] = np.einsum("km,km->m", E[(i + 2) % 3], nb)
    np.arctan2(dbl, dot, out=theta[:, s:e])
    C[:, s:e] = _corner_areas_block(dot, dbl, l2[[2, 0, 1]], area)  # |a_i|^2 = |E_{i+2}|^2
    degenerate = dbl <= _tol.DEGENERATE * np.max(l2, axis=0)
    ok = ~degenerate
    cot = dot / np.where(ok, dbl, 1.0)
    cot *= ok
    # Max weight of corner i: 1 / (|a_i|^2 |b_i|^2) = 1 / (|E_{i+2}|^2 |E_{i+1}|^2)
    w = np.empty((3, e - s))
    for i in range(3):
        np.multiply(l2[(i + 2) % 3], l2[(i + 1) % 3], out=w[i])
    np.divide(ok, np.where(ok, w, 1.0), out=w)
    ce = E * cot[:, None, :]
    for k in range(3):
        W[k, :, s:e] = w * N[k]
        # -(L V) at corner i: (cot_{i+1} E_{i+1} - cot_{i+2} E_{i+2}) / 2
        np.subtract(ce[1, k], ce[2, k], out=G[k, 0, s:e])
        np.subtract(ce[2, k], ce[0, k], out=G[k, 1, s:e])
        np.subtract(ce[0, k], ce[1, k], out=G[k, 2, s:e])
    return w * dbl  # |W| at each corner, for the normals' cancellation test


def cotan_kh(V, F, counts, area="mixed"):
    """``(K, H)``: pointwise angle-defect K and cotan H of a checked, non-empty mesh.

    `counts` is ``curvlib.edges._edge_counts(F)``; `area` one of
    ``VERTEX_AREA_KINDS`` (checked by the caller). Raises the same
    :class:`MeshError` as the composable functions (inconsistent
    orientation; a referenced vertex with a dual cell of area <= 0).
    """
    Eu, count, forward = counts
    if ((count == 2) & (forward != 1)).any():
        bad = misoriented_edges(F)
        raise MeshError(
            f"the faces are not consistently oriented: {len(bad.edge)} edge(s) are traversed in the same "
            f"direction by both their faces, e.g. edge {bad.E[0].tolist()} of faces {bad.faces[0].tolist()} "
            f"(faces {_some(np.unique(bad.faces))}); mean curvature has no sign there. "
            "Fix with F = curvlib.oriented_faces(F, V)"
        )
    n, m = len(V), len(F)
    VT = np.ascontiguousarray(V.T)
    FT = np.ascontiguousarray(F.T)
    theta = np.empty((3, m))
    W = np.empty((3, 3, m))
    G = np.empty((3, 3, m))
    absW = np.empty((3, m))
    C = np.empty((3, m))
    for s in range(0, m, _BLOCK):
        e = min(m, s + _BLOCK)
        absW[:, s:e] = _face_block(VT, FT, s, e, area, theta, C, W, G)
    f = FT.ravel()

    def vsum(x):
        return np.bincount(f, weights=x.ravel(), minlength=n)

    A = vsum(C)
    referenced = np.bincount(f, minlength=n) > 0
    zero = referenced & ~(A > 0)
    if zero.any():
        raise MeshError(
            f"vertices {_some(np.flatnonzero(zero))} have a {area} dual cell of area <= 0, "
            "so their pointwise curvature is undefined (use integrated=True, or area='mixed')"
        )
    # mean curvature: -(L V) projected on the unit Max normal, halved
    NM = np.stack([vsum(W[k]) for k in range(3)])
    norm = np.sqrt(np.einsum("kn,kn->n", NM, NM))
    good = norm > 1e-14 * vsum(absW)
    HN = np.stack([vsum(G[k]) for k in range(3)])
    Hint = 0.25 * np.einsum("kn,kn->n", HN, NM) / np.where(good, norm, 1.0)
    Hint *= good
    # Gaussian curvature: angle defect, 0 at boundary and unreferenced vertices
    defect = 2.0 * np.pi - vsum(theta)
    boundary = np.bincount(Eu[count == 1].ravel(), minlength=n) > 0
    defect[boundary | ~referenced] = 0.0
    K, H = np.zeros(n), np.zeros(n)
    K[referenced] = defect[referenced] / A[referenced]
    H[referenced] = Hint[referenced] / A[referenced]
    return K, H
