"""Unit vertex normals, the one kernel (private toolkit).

The unit normal at vertex i is the normalised weighted sum of the normals of
the faces around it,

    n_i = N_i / |N_i|,    N_i = sum_{f ∋ i} w_{f,i} c_f,

where ``c_f = e1 x e2 = (p1 - p0) x (p2 - p0)`` is the face's cross product
(twice its area times its unit normal; edges in the convention of
:mod:`curvlib._cm`) and ``w_{f,i}`` the weight of corner i of f:

- ``"area"``: 1 (each face counts with its area),
- ``"uniform"``: ``1 / |c_f|`` (unit face normals),
- ``"angle"``: ``theta_i / |c_f|``, theta_i the interior angle at corner i
  (Thürmer & Wüthrich 1998),
- ``"max"``: ``1 / (|e_{i+1}|^2 |e_{i+2}|^2)`` (Max 1999: the two edges at
  corner i are ``e_{i+2}`` and ``-e_{i+1}``).

Degenerate faces (:func:`curvlib._tol.degenerate`) get weight 0. A vertex
whose ``|N_i|`` is at most ``NORMAL_CANCEL`` times ``sum |w c_f|`` (no face,
only degenerate faces, or normals that cancel) gets the zero vector.

Two entry points: :func:`corner_weights`, the per-corner weights of one block
of faces, for fused kernels that run their own face-block loop, and
:func:`vertex_normals_cm`, the whole-mesh (3, n) normals. The unit face
normals ``c / |c|`` (:func:`unit_face_normals`) live here too.
"""

import numpy as np

from . import _tol
from ._cm import blocks, cross, dot, edges

#: The weightings the kernel knows (as :data:`curvlib.VERTEX_NORMAL_WEIGHTINGS`).
WEIGHTINGS = ("area", "angle", "max", "uniform")

BLOCK = 1 << 14
"""Faces per block of :func:`vertex_normals_cm`."""


def face_block(VT, FT, s):
    """The per-face quantities of the faces ``FT[:, s]`` that every weighting starts from.

    Returns ``(e, l2, c, cn, ok)``: the edges ``e = (e0, e1, e2)``
    (:func:`curvlib._cm.edges`), their squared lengths ``l2`` (a list of
    three (b,) arrays), the cross product ``c = e1 x e2`` (a coordinate
    triple), its norm ``cn`` (twice the area) and the mask ``ok`` of
    non-degenerate faces.
    """
    e = edges(VT, FT, s)
    l2 = [dot(x, x) for x in e]
    c = cross(e[1], e[2])
    cn = np.sqrt(dot(c, c))
    ok = ~_tol.degenerate(cn, np.maximum(np.maximum(l2[0], l2[1]), l2[2]))
    return e, l2, c, cn, ok


def corner_weights(e, l2, cn, ok, weighting, cos=None, unit=False):
    """(3, b) weights ``w[i]`` of the corners of one block of faces.

    Corner i of a face adds ``w[i] * c`` to the normal sum of its vertex and
    ``w[i] * cn`` to the sum of the weights' norms, where ``c = e1 x e2`` and
    ``cn = |c|`` (see the module notes). `e` are the block's edges (``e[i][k]``:
    coordinate k of the edge opposite corner i), `l2` their squared lengths
    (``l2[i]``), `cn` twice the areas, `ok` the non-degenerate mask, all of
    length b. `cos` (only for ``"angle"``; computed from `e` when omitted) are
    the corners' dot products ``-(e_{i+1} . e_{i+2})``. Weights are 0 on
    degenerate faces. ``unit=True`` (only for ``"angle"``) returns the angles
    theta_i themselves, the weights of the *unit* face normal ``c / cn``.
    """
    b = len(cn)
    w = np.empty((3, b))
    if weighting == "area":
        w[:] = ok
    elif weighting == "max":
        for i in range(3):
            np.multiply(l2[(i + 2) % 3], l2[(i + 1) % 3], out=w[i])
        np.divide(ok, np.where(ok, w, 1.0), out=w)
    else:
        inv = ok / np.where(ok, cn, 1.0)
        if weighting == "uniform":
            w[:] = inv
        elif weighting == "angle":
            for i in range(3):
                if cos is None:
                    d = dot(e[(i + 1) % 3], e[(i + 2) % 3])
                    np.negative(d, out=d)
                else:
                    d = cos[i]
                np.arctan2(cn, d, out=w[i])
            if unit:
                w *= ok
                return w
            w *= inv
        else:
            raise ValueError(f"unknown vertex normal weighting {weighting!r}; choose one of {', '.join(WEIGHTINGS)}")
    return w


def unit_face_normals(VT, FT):
    """(3, m) unit face normals ``c / |c|`` (0 on degenerate faces) and the (m,) doubled areas ``|c|``."""
    m = FT.shape[1]
    nfT = np.empty((3, m))
    cn0 = np.empty(m)
    for s in blocks(m, BLOCK):
        _, _, c, cn, ok = face_block(VT, FT, s)
        _unit_block(c, cn, ok, nfT, cn0, s)
    return nfT, cn0


def _unit_block(c, cn, ok, nfT, cn0, s):
    cn0[s] = cn
    scn = np.where(ok, cn, 1.0)
    for k in range(3):
        nfT[k, s] = np.where(ok, c[k], 0.0) / scn


def normalise(N, total):
    """Scale the (3, n) sums N to unit length in place; 0 where ``|N| <= NORMAL_CANCEL * total``."""
    norm = np.sqrt(dot(N, N))
    good = norm > _tol.NORMAL_CANCEL * total
    N *= np.where(good, 1.0 / np.where(good, norm, 1.0), 0.0)
    return N


def vertex_normals_cm(VT, FT, n, weighting="area", faces=False):
    """(3, n) unit vertex normals of a checked mesh, coordinate-major.

    `VT` (3, n) float64 and `FT` (3, m) int are the transposed, contiguous
    vertices and faces; `weighting` one of :data:`WEIGHTINGS`. Zero columns
    where no normal is defined (see the module notes). With ``faces=True``
    returns ``(N, nfT, cn)``: also the (3, m) unit face normals (0 on
    degenerate faces) and the (m,) doubled areas ``|e1 x e2|``, from the
    same pass.
    """
    m = FT.shape[1]
    if faces:
        nfT = np.empty((3, m))
        cn0 = np.empty(m)
    per_face = weighting == "area"  # the same weight at the three corners: one row per face
    W = np.empty((4, m) if per_face else (4, 3, m))  # x, y, z, |.| of the weighted normals
    for s in blocks(m, BLOCK):
        e, l2, c, cn, ok = face_block(VT, FT, s)
        if faces:
            _unit_block(c, cn, ok, nfT, cn0, s)
        if weighting == "angle":   # theta_i times the unit face normal; the weights' norms are the angles
            theta = corner_weights(e, l2, cn, ok, "angle", unit=True)
            scn = np.where(ok, cn, 1.0)
            for k in range(3):
                np.multiply(theta, c[k] / scn, out=W[k, :, s])
            W[3, :, s] = theta
            continue
        w = corner_weights(e, l2, cn, ok, weighting)
        if per_face:
            for k in range(3):
                np.multiply(w[0], c[k], out=W[k, s])
            np.multiply(w[0], cn, out=W[3, s])
        else:
            for k in range(3):
                np.multiply(w, c[k], out=W[k, :, s])
            np.multiply(w, cn, out=W[3, :, s])
    N = np.zeros((3, n))
    total = np.zeros(n)
    if per_face:
        for i in range(3):
            for k in range(3):
                N[k] += np.bincount(FT[i], weights=W[k], minlength=n)
            total += np.bincount(FT[i], weights=W[3], minlength=n)
    else:
        f = FT.ravel()
        for k in range(3):
            N[k] = np.bincount(f, weights=W[k].ravel(), minlength=n)
        total = np.bincount(f, weights=W[3].ravel(), minlength=n)
    normalise(N, total)
    return (N, nfT, cn0) if faces else N
