"""Checker of the implicit mean curvature flow step exercise (§5.9, §5.5.1)."""

import numpy as np
import scipy.sparse as sp
import scipy.sparse.linalg as spla

import curvlib

from ._checking import _as_array, _compare, _meshes, _run

__all__ = ["check_implicit_flow_step"]

# the library's own flow would do the whole exercise (its class too: every step goes through _raw_step)
_FORBIDDEN = ("mean_curvature_flow", curvlib.MeanCurvatureFlow._raw_step)


def _step(V, F, dt, *, sign=1.0, mass="mixed", rhs="M"):
    """``(M - sign dt L) X = rhs`` with one known mistake; the defaults reproduce the oracle."""
    L = curvlib.cotan_laplacian(V, F)
    M = sp.identity(len(V), format="csr") if mass == "identity" else curvlib.mass_matrix(V, F, mass)
    b = M @ V if rhs == "M" else V
    return spla.spsolve(sp.csc_matrix(M - sign * dt * L), b)


def check_implicit_flow_step(fn):
    """Check a student's ``implicit_flow_step(V, F, dt)``: one backward-Euler step of mean curvature flow.

    The oracle solves ``(M - dt L) X = M V`` with ``L = curvlib.cotan_laplacian(V, F)``
    and ``M = curvlib.mass_matrix(V, F)`` (lumped, mixed areas). `fn` runs
    on a closed icosphere, a shaken torus and a shaken spherical cap, with
    a time step that moves the vertices by a few per cent of the size of
    the mesh, and with curvlib's own flow
    (:func:`curvlib.mean_curvature_flow`, :class:`curvlib.MeanCurvatureFlow`)
    switched off. Returns None if every new position agrees to 1e-6 x the
    largest displacement; otherwise an AssertionError names the mesh,
    vertex, expected and obtained positions and the likely cause when
    known: an explicit step, the sign of L (the flow grows the surface), a
    factor 2 in dt, barycentric, full or no mass matrix, ``V`` instead of
    ``M V`` on the right, the displacement returned instead of the positions.

    Parameters
    ----------
    fn : callable
        ``fn(V, F, dt) -> (n, 3) array``, see :func:`curvlib.exercises.stubs.implicit_flow_step`.

    Raises
    ------
    AssertionError
        With the diagnosis.

    Examples
    --------
    >>> import curvlib, curvlib.exercises
    >>> def library(V, F, dt):                 # the library's step: switched off during the check
    ...     return curvlib.mean_curvature_flow(V, F, dt=dt, steps=1)
    >>> try:
    ...     curvlib.exercises.check_implicit_flow_step(library)
    ... except AssertionError as err:
    ...     print(str(err).split(",")[0])
    check_implicit_flow_step: your function calls curvlib.mean_curvature_flow
    >>> def standing_still(V, F, dt):          # clearly wrong: nothing moves
    ...     return V.copy()
    >>> try:
    ...     curvlib.exercises.check_implicit_flow_step(standing_still)
    ... except AssertionError as err:
    ...     print("wrong new position" in str(err), "icosphere" in str(err))
    True True
    """
    check = "check_implicit_flow_step"
    for mesh in _meshes():
        V, F = mesh.V, mesh.F
        dt = 0.01 * float(np.ptp(V, axis=0).max()) ** 2
        got = _as_array(check, _run(check, fn, _FORBIDDEN + (_step,), mesh, dt), V.shape, "implicit_flow_step(V, F, dt)", mesh)
        expected = _step(V, F, dt)
        A = curvlib.vertex_areas(V, F)
        L = curvlib.cotan_laplacian(V, F)
        variants = [
            ("an explicit (forward Euler) step V + dt M^-1 L V: solve (M - dt L) V_new = M V instead",
             lambda: V + dt * (L @ V) / A[:, None]),
            ("the sign of L: curvlib's L is negative semi-definite, so (M - dt L) is positive definite and the "
             "surface shrinks; (M + dt L) makes it grow", lambda: _step(V, F, dt, sign=-1.0)),
            ("a factor 2 in the time step (2 dt)", lambda: _step(V, F, 2 * dt)),
            ("a factor 1/2 in the time step (dt / 2)", lambda: _step(V, F, dt / 2)),
            ("barycentric vertex areas in M instead of the mixed ones (curvlib.mass_matrix(V, F) is mixed)",
             lambda: _step(V, F, dt, mass="barycentric")),
            ("the full (Galerkin) mass matrix: this exercise uses the lumped mixed one, curvlib.mass_matrix(V, F)",
             lambda: _step(V, F, dt, mass="full")),
            ("no mass matrix: (I - dt L) V_new = V is not the mean curvature flow (L is integrated, M^-1 L pointwise)",
             lambda: _step(V, F, dt, mass="identity", rhs="V")),
            ("the right-hand side must be M V, not V", lambda: _step(V, F, dt, rhs="V")),
            ("the displacement returned: return the new positions V_new", lambda: expected - V),
        ]
        # positions are compared relative to the displacement, not to the size of the mesh
        disp = np.abs(expected - V).max()
        scale = np.abs(expected).max()
        _compare(check, got, expected, mesh, what="new position", tol=1e-6 * disp / scale, variants=variants,
                 extra_hints=["L and M must be evaluated at the current positions V"])
