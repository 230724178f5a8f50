"""Angle-defect K and cotangent H in one pass over the faces (private; ``curvature(method="cotan")``,
and ``"dihedral"`` with the edge formula's H from :mod:`curvlib._dihedral_h`).

The same quantities as :func:`curvlib.gaussian_curvature` and
:func:`curvlib.mean_curvature` (``method="cotan"``), computed together for
speed:

- each value that is the same at the three corners of a face (the doubled
  area ``|a x b|``, the face normal ``a x b``, the degeneracy test) is formed
  once per face instead of once per corner, and the three edge vectors of a
  face are shared by its corners;
- the dual-cell areas and the vertex counts are computed once for both;
- the faces are processed in blocks whose temporaries stay in the
  processor's cache, and a block whose corners reference a narrow range of
  vertex indices (the usual storage order of meshes) is summed into the
  vertices at once, so the per-corner values never exist for the whole mesh;
- on large meshes two threads share the work (numpy's array operations and
  scipy's sparse construction release the GIL).

Values agree with the composable functions to rounding
(``tests/test_curvature.py`` checks it on every test and corpus mesh,
degenerate ones and errors included, and for every way of splitting the work).
"""

from concurrent.futures import ThreadPoolExecutor

import numpy as np

from . import _tol
from ._dihedral_h import dihedral_hint
from ._halfedge import check_oriented, edge_counts
from .vertex_areas import _corner_areas_block, _referenced_with_area

_BLOCK = 1 << 15  # faces per block: the ~30 (block,) float64 temporaries fit in a 1-2 MB cache
_THREADED = 1 << 16  # from this many faces on, two threads share the work
_LOCAL = 4  # a block whose vertices span at most _LOCAL * (its corner count) indices is summed locally

# rows of the per-corner output Y[q, i, f] of _face_block
_THETA, _AREA, _ABSW, _W, _G = 0, 1, 2, 3, 6  # W: 3 rows (x, y, z), G: 3 rows
_Q = 9


def _face_block(VT, FT, s, e, area, Y):
    """Per-corner values of the faces s:e, written into ``Y[q, i, :e - s]``.

    Rows q: the corner angle, the `area` kind's corner area (as
    :func:`curvlib.corner_areas`), ``|W|``, the Max-weighted face normal W
    (three rows, 0 on degenerate faces) and the corner's term of ``-2 (L V)``
    (three rows; the area gradient). Corner i of face f is vertex ``F[f, i]``;
    the edge opposite corner i is ``E_i`` (``E_0 = p2 - p1``, ``E_1 = p0 - p2``,
    ``E_2 = p1 - p0``), so the edges at corner i are ``a_i = E_{i+2}`` (to
    i+1) and ``b_i = -E_{i+1}`` (to i+2).
    """
    b = e - s
    f0, f1, f2 = FT[0, s:e], FT[1, s:e], FT[2, s:e]
    E = np.empty((3, 3, b))  # E[i, k]: coordinate k of the edge opposite corner i
    for k in range(3):
        x = VT[k]
        p0, p1, p2 = x[f0], x[f1], x[f2]
        np.subtract(p2, p1, out=E[0, k])
        np.subtract(p0, p2, out=E[1, k])
        np.subtract(p1, p0, out=E[2, k])
    l2 = np.einsum("ikm,ikm->im", E, E)  # squared length of the edge opposite corner i
    # face normal a_0 x b_0 = (p1 - p0) x (p2 - p0) = E_1 x E_2 (as np.cross orders it)
    u, v = E[1], E[2]
    N = np.empty((3, b))
    np.subtract(u[1] * v[2], u[2] * v[1], out=N[0])
    np.subtract(u[2] * v[0], u[0] * v[2], out=N[1])
    np.subtract(u[0] * v[1], u[1] * v[0], out=N[2])
    dbl = np.sqrt(np.einsum("km,km->m", N, N))  # twice the area
    # a_i . b_i with b_i = 0 - E_{i+1}: equal to p_{i+2} - p_i, +0 (not -0) where they coincide,
    # so that a corner with a zero-length edge gets the angle atan2(0, +0) = 0 as in internal_angles
    dot = np.empty((3, b))
    nb = np.empty((3, b))
    for i in range(3):
        np.subtract(0.0, E[(i + 1) % 3], out=nb)
        dot[i] = np.einsum("km,km->m", E[(i + 2) % 3], nb)
    np.arctan2(dbl, dot, out=Y[_THETA, :, :b])
    Y[_AREA, :, :b] = _corner_areas_block(dot, dbl, l2[[2, 0, 1]], area)  # |a_i|^2 = |E_{i+2}|^2
    ok = dbl > _tol.DEGENERATE * np.max(l2, axis=0)
    cot = dot / np.where(ok, dbl, 1.0)
    cot *= ok
    # Max weight of corner i: 1 / (|a_i|^2 |b_i|^2) = 1 / (|E_{i+2}|^2 |E_{i+1}|^2)
    w = np.empty((3, b))
    for i in range(3):
        np.multiply(l2[(i + 2) % 3], l2[(i + 1) % 3], out=w[i])
    np.divide(ok, np.where(ok, w, 1.0), out=w)
    np.multiply(w, dbl, out=Y[_ABSW, :, :b])
    ce = E * cot[:, None, :]
    for k in range(3):
        np.multiply(w, N[k], out=Y[_W + k, :, :b])
        # -2 (L V) at corner i: cot_{i+1} E_{i+1} - cot_{i+2} E_{i+2}
        G = Y[_G + k]
        np.subtract(ce[1, k], ce[2, k], out=G[0, :b])
        np.subtract(ce[2, k], ce[0, k], out=G[1, :b])
        np.subtract(ce[0, k], ce[1, k], out=G[2, :b])


def _vertex_sums(VT, FT, n, area, start=0, stop=None):
    """(Q, n) per-vertex sums of the rows of :func:`_face_block` over the faces start:stop.

    A block whose corners reference a narrow range of vertex indices is
    summed at once into that range, from a block-sized buffer that is
    reused; the corners of other blocks (e.g. of a mesh with shuffled faces)
    are stored and summed at the end. The result does not depend on the
    split beyond rounding.
    """
    m = FT.shape[1] if stop is None else stop
    S = np.zeros((_Q, n))
    buf = np.empty((_Q, 3, max(0, min(m - start, _BLOCK))))
    stored = None
    for s in range(start, m, _BLOCK):
        e = min(m, s + _BLOCK)
        f = FT[:, s:e]
        lo, hi = int(f.min()), int(f.max())
        if hi - lo < _LOCAL * f.size:
            _face_block(VT, FT, s, e, area, buf)
            idx = (f - lo).ravel()
            for q in range(_Q):
                S[q, lo:hi + 1] += np.bincount(idx, weights=buf[q, :, :e - s].ravel(), minlength=hi - lo + 1)
        else:
            if stored is None:
                stored = np.zeros((_Q, 3, m - start))
            _face_block(VT, FT, s, e, area, stored[:, :, s - start:])
    if stored is not None:
        f = FT[:, start:m].ravel()
        for q in range(_Q):
            S[q] += np.bincount(f, weights=stored[q].ravel(), minlength=n)
    return S


def cotan_kh(V, F, area="mixed", h="cotan"):
    """``(K, H)``: pointwise angle-defect K and cotan (or, with ``h="dihedral"``, dihedral) H of a checked, non-empty mesh.

    `area` is one of ``VERTEX_AREA_KINDS`` (checked by the caller). Raises
    the same :class:`MeshError` as the composable functions (inconsistent
    orientation; a referenced vertex with a dual cell of area <= 0). On
    large meshes the work is shared by two threads: the edge topology
    (boundary and orientation; a sparse counting sort in scipy's compiled
    code) and the two halves of the face geometry, all in code that releases
    the GIL.
    """
    n, m = len(V), len(F)
    VT = np.ascontiguousarray(V.T)
    FT = np.ascontiguousarray(F.T)
    if m >= _THREADED:
        # three independent tasks on two threads: the edge topology, and the face geometry of
        # each half of the faces
        half = (m // 2 // _BLOCK) * _BLOCK
        with ThreadPoolExecutor(max_workers=2) as pool:
            counts = pool.submit(edge_counts, F)
            first = pool.submit(_vertex_sums, VT, FT, n, area, 0, half)
            Hint = pool.submit(dihedral_hint, VT, FT, n) if h == "dihedral" else None
            S = _vertex_sums(VT, FT, n, area, half, m)
            S += first.result()
            return _finish(F, FT, area, S, counts.result(), None if Hint is None else Hint.result())
    Hint = dihedral_hint(VT, FT, n) if h == "dihedral" else None
    return _finish(F, FT, area, _vertex_sums(VT, FT, n, area), edge_counts(F), Hint)


def _finish(F, FT, area, S, counts, Hint=None):
    """K and H from the vertex sums `S` and the ``edge_counts`` of the mesh, or the MeshError.

    `Hint`: the integrated H to use instead of the cotangent one (the dihedral formula).
    """
    n = S.shape[1]
    check_oriented(F, counts)
    Eu, count, _ = counts
    A = S[_AREA]
    referenced = _referenced_with_area(FT, A, area)
    if Hint is None:
        # mean curvature: -(L V) = G / 2 projected on the unit Max normal, halved
        NM = S[_W:_W + 3]
        norm = np.sqrt(np.einsum("kn,kn->n", NM, NM))
        good = norm > 1e-14 * S[_ABSW]
        Hint = 0.25 * np.einsum("kn,kn->n", S[_G:_G + 3], NM) / np.where(good, norm, 1.0)
        Hint *= good
    # Gaussian curvature: angle defect, 0 at boundary and unreferenced vertices
    defect = 2.0 * np.pi - S[_THETA]
    boundary = np.bincount(Eu[count == 1].ravel(), minlength=n) > 0
    defect[boundary | ~referenced] = 0.0
    K, H = np.full(n, np.nan), np.full(n, np.nan)   # NaN at unreferenced vertices, as the composable functions
    K[referenced] = defect[referenced] / A[referenced]
    H[referenced] = Hint[referenced] / A[referenced]
    return K, H
