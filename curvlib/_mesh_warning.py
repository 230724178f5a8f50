"""The cheap triangle-soup test behind curvature()'s and the command line's MeshWarning.

A triangle soup stores every face with its own corners (vertices split at
texture seams, per-face export): its faces share no edge, so every
estimator sees only boundary and returns meaningless values.

Examples
--------
>>> import warnings, numpy as np, curvlib
>>> s = curvlib.shapes.icosphere(1)
>>> soup = s.V[s.F].reshape(-1, 3), np.arange(3 * len(s.F)).reshape(-1, 3)
>>> with warnings.catch_warnings(record=True) as w:
...     warnings.simplefilter("always")
...     _ = curvlib.curvature(*soup, method="cotan")
>>> w[0].category.__name__, "merge_vertices" in str(w[0].message)
('MeshWarning', True)
"""

import warnings

import numpy as np

from ._warnings import MeshWarning

__all__ = ["MeshWarning", "warn_if_soup", "soup_fraction"]


def soup_fraction(V, F):
    """(fraction of edges on the boundary, fraction of those edges' vertices with an exactly coincident twin).

    Only called when :func:`warn_if_soup`'s constant-time precheck fires.
    """
    from .edges import edges
    from ._welding import exact_groups

    et = edges(F)
    if len(et.count) == 0:
        return 0.0, 0.0
    bnd = et.count == 1
    frac = float(bnd.mean())
    ends = np.unique(et.E[bnd].ravel())
    if len(ends) == 0:
        return frac, 0.0
    rep, _ = exact_groups(np.asarray(V, dtype=np.float64))
    twins = np.bincount(rep, minlength=len(V))[rep] > 1
    return frac, float(twins[ends].mean())


def warn_if_soup(V, F, stacklevel=3):
    """Warn (:class:`MeshWarning`) if most edges are boundary edges between coincident vertices.

    Constant time unless the mesh has more vertices than faces (a closed or
    ordinary open triangle mesh has about half as many vertices as faces; a
    soup three times as many): only then are the edges counted. Never
    raises: invalid input is left to the validation that follows.
    """
    try:
        n, m = len(V), len(F)
        if m == 0 or n <= m:
            return
        V = np.asarray(V, dtype=np.float64)
        F = np.asarray(F)
        if V.ndim != 2 or V.shape[1] != 3 or F.ndim != 2 or F.shape[1] != 3 or not np.issubdtype(F.dtype, np.integer):
            return
        if F.min() < 0 or F.max() >= n or not np.isfinite(V).all():
            return
        frac, twins = soup_fraction(V, F)
    except Exception:  # noqa: BLE001 - a diagnostic must not turn into an error
        return
    if frac > 0.5 and twins > 0.5:
        warnings.warn(f"{100 * frac:.0f}% of the edges are boundary edges and {100 * twins:.0f}% of their vertices have "
                      "an exactly coincident twin: a triangle soup (vertices split per face, e.g. at texture seams), "
                      "on which curvature sees only boundary; weld it first with curvlib.merge_vertices(V, F) "
                      "or curvlib.clean_mesh(V, F)", MeshWarning, stacklevel=stacklevel)
