"""Principal curvatures from mean and Gaussian curvature (the cheap estimate)."""

from typing import NamedTuple

import numpy as np

from .check_mesh import MeshError

__all__ = ["principal_curvatures_from_hk", "PrincipalCurvatures"]


class PrincipalCurvatures(NamedTuple):
    """Result of :func:`principal_curvatures_from_hk`, ``kmin <= kmax``."""

    kmin: np.ndarray
    kmax: np.ndarray


def principal_curvatures_from_hk(H, K):
    """``kmin, kmax = H -/+ sqrt(max(H^2 - K, 0))``: the roots of ``k^2 - 2 H k + K``.

    On a smooth surface ``H = (kmin + kmax) / 2`` and ``K = kmin kmax``, so
    this inverts them exactly. On a mesh, H and K come from *different*
    discretisations (e.g. cotan H, angle-defect K) whose errors need not be
    compatible: where the estimates give ``H^2 < K`` (impossible on a smooth
    surface; common near umbilics, e.g. everywhere on a sphere) the square
    root is clamped to 0 and ``kmin = kmax = H``. It is the estimate VTK /
    PyVista use; it gives no principal *directions*, and its error near
    umbilics is of order ``sqrt(error of H^2 - K)`` rather than of the error
    of H and K. Prefer a tensor estimator when the principal curvatures
    matter.

    An entry that is NaN in both H and K (what :func:`mean_curvature`
    and :func:`gaussian_curvature` give at unreferenced vertices) gives
    NaN in both outputs.

    Both inputs must be pointwise (or both integrated over the same cells)
    and follow curvlib's convention (sphere positive); ``kmin <= kmax`` by
    value. Flipping the orientation negates H, which negates and swaps
    ``kmin`` and ``kmax``.

    Parameters
    ----------
    H : (n,) float array_like
        Mean curvature.
    K : (n,) float array_like
        Gaussian curvature, same shape.

    Returns
    -------
    PrincipalCurvatures
        Named tuple ``(kmin, kmax)`` of float arrays of the shape of H.

    Raises
    ------
    MeshError
        If the shapes differ, or an entry is not finite (other than NaN in
        both H and K).

    Examples
    --------
    >>> import numpy as np, curvlib
    >>> k = curvlib.principal_curvatures_from_hk([0.5, 1.0], [-0.75, 1.1])
    >>> k.kmin.tolist(), k.kmax.tolist()          # a saddle; a clamped near-umbilic
    ([-0.5, 1.0], [1.5, 1.0])
    >>> curvlib.principal_curvatures_from_hk([0.5, np.nan], [0.25, np.nan]).kmin.tolist()
    [0.5, nan]
    """
    H = np.asarray(H, dtype=np.float64)
    K = np.asarray(K, dtype=np.float64)
    if H.shape != K.shape:
        raise MeshError(f"H and K must have the same shape; got {H.shape} and {K.shape}")
    if not (np.isfinite(H).all() and np.isfinite(K).all()):
        # NaN in both H and K (an unreferenced vertex: gaussian_curvature and mean_curvature give
        # NaN there) passes through as NaN; any other non-finite entry is an error
        bad = np.flatnonzero(~((np.isfinite(H) & np.isfinite(K)) | (np.isnan(H) & np.isnan(K))).ravel())
        if len(bad):
            raise MeshError(f"H and K must be finite; entries {bad[:5].tolist()} are not "
                            "(NaN is accepted only where both are NaN, as at unreferenced vertices)")
    d = np.sqrt(np.maximum(H * H - K, 0.0))
    return PrincipalCurvatures(H - d, H + d)
