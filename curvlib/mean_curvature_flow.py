"""Mean curvature flow of a triangle mesh: explicit, implicit (Desbrun) and conformalised (Kazhdan)."""

import sys
import warnings

import numpy as np
import scipy.sparse as sp
import scipy.sparse.linalg as spla

from ._warnings import MeshWarning
from ._corners import corners
from ._operators import laplacian, mass
from ._validate import check_vertices, count, mesh_arg, some
from .check_mesh import MeshError, check_mesh

__all__ = ["MeanCurvatureFlow", "mean_curvature_flow", "FLOW_SCHEMES", "FLOW_NORMALIZATIONS", "FLOW_ON_DEGENERATE"]

#: The time-stepping schemes of :func:`mean_curvature_flow`.
FLOW_SCHEMES = ("explicit", "implicit", "conformal")
#: The normalisations applied after each step (``None``: none).
FLOW_NORMALIZATIONS = (None, "area", "volume")
#: What a step does when it degenerates the mesh (see :class:`MeanCurvatureFlow`).
FLOW_ON_DEGENERATE = ("raise", "warn", "ignore")

#: A face whose area, relative to its initial area, falls below this fraction of
#: the whole mesh's area ratio ``A(t) / A(0)`` has collapsed (the step raises).
COLLAPSE = 1e-6


def _areas_normals(X, F):
    c = np.cross(X[F[:, 1]] - X[F[:, 0]], X[F[:, 2]] - X[F[:, 0]])
    return 0.5 * np.linalg.norm(c, axis=1), c


def _volume(X, F):
    """Signed enclosed volume (divergence theorem; positive for outward faces)."""
    return float(np.einsum("ij,ij->i", X[F[:, 0]], np.cross(X[F[:, 1]], X[F[:, 2]])).sum() / 6.0)


class MeanCurvatureFlow:
    """A reusable mean curvature flow solver for one mesh connectivity.

    Mean curvature flow is gradient descent on area: with the cotangent
    Laplacian ``L`` (:func:`cotan_laplacian`, ``-L X`` is the area gradient)
    and the lumped mixed mass matrix ``M`` (:func:`mass_matrix`), the
    velocity ``M^-1 L X`` is the pointwise ``-2 H n`` (curvlib convention:
    outward normals, a sphere has ``H = 1/R``), so a sphere of radius ``R0``
    shrinks as ``R(t) = sqrt(R0^2 - 4 t)`` and vanishes at ``t = R0^2 / 4``.
    The schemes, for one step of length `dt` from positions ``X``:

    ``"explicit"``
        forward Euler, ``X' = X + dt M^-1 L X`` with L, M of the current
        mesh. Stable only for ``dt`` of the order of the squared edge length
        (larger steps amplify noise until the mesh degenerates).
    ``"implicit"``
        backward Euler in the symmetric form of Desbrun et al. [1]_,
        ``(M - dt L) X' = M X``, with L and M recomputed from the current
        mesh at every step (one sparse LU factorisation per step). Stable
        for any ``dt``, but near a neck pinch the triangles degenerate.
    ``"conformal"``
        conformalised mean curvature flow of Kazhdan, Solomon and
        Ben-Chen [2]_: ``(M - dt L0) X' = M X`` with ``L0`` the Laplacian of
        the *initial* mesh kept for the whole flow and only the mass matrix
        ``M`` of the current mesh updated. Their normalisation (recentre and
        rescale to the initial area after every step) is ``normalize="area"``
        and should be used for it; with ``normalize=None`` the unnormalised
        flow is run (on a sphere it is the implicit flow, since the cotangents
        of a scaled mesh do not change).

    What is reused: the connectivity, the face and edge lists and, for
    ``"conformal"``, the assembled ``L0`` (a step rewrites only the diagonal
    of ``M - dt L0`` and refactorises it). With ``freeze_operator=True``
    (``"implicit"`` or ``"conformal"``) the operator is frozen at the initial
    mesh, ``(M0 - dt L0) X' = M0 X`` (Desbrun et al.'s linear smoothing), and
    factorised once, so a step is two triangular solves; for ``"explicit"``,
    ``freeze_operator=True`` keeps ``M0^-1 L0``. (The old name of this
    option, ``fixed``, still works and emits a :class:`DeprecationWarning`.)

    Held vertices: the vertices in `fixed_vertices` (``"boundary"``: every
    vertex on a boundary edge) and every unreferenced vertex keep their
    positions. They are Dirichlet conditions of the solve, not a reset after
    it: with ``U`` the moving and ``C`` the held vertices, the implicit step
    solves ``(M - dt L)_UU X'_U = M_UU X_U + dt L_UC X_C``, and the explicit
    step moves only the rows of ``U``. Held vertices cannot be combined with
    a normalisation (it moves every vertex), except unreferenced ones, which
    the normalisation leaves alone.

    After every step the positions are checked: a non-finite coordinate, a
    face whose area has collapsed (its area ratio ``a_f(t) / a_f(0)`` below
    ``1e-6`` times the mesh's ratio ``A(t) / A(0)``, so a uniformly shrinking
    sphere is fine) or a face whose normal turned by more than 90 degrees in
    one step (it passed through zero area) degenerates the step. With
    ``on_degenerate="raise"`` (default) that raises a :class:`MeshError`
    naming the step and the faces, instead of returning NaNs; the error
    carries ``step`` (the failing step, counted from 1), ``faces`` (indices)
    and ``X`` (the last good positions). With ``"warn"`` or ``"ignore"`` the
    flow goes on, as a smoothing of a scan needs to: flipped and collapsed
    faces are kept, a vertex whose new position is not finite keeps its old
    one, and a vertex whose mass becomes zero (all its faces degenerate)
    is held for that step; ``"warn"`` emits one
    :class:`curvlib.MeshWarning` per :meth:`run` (or per :meth:`step`)
    summarising what happened, and every such step is recorded in
    ``degenerate_steps`` as ``(step, flipped, collapsed, non_finite)``
    counts. A failed linear solve, or a collapse of the whole mesh under a
    normalisation, always raises.

    Parameters
    ----------
    V : (n, 3) float array
        Initial vertex positions (their Laplacian is ``L0``).
    F : (m, 3) int array
        Triangles, consistently oriented. Every referenced vertex must
        belong to a face of positive area (``M`` must be invertible on the
        moving vertices), unless `on_degenerate` is ``"warn"`` or
        ``"ignore"``, when such vertices are held.
    scheme : {"explicit", "implicit", "conformal"}, optional
        See above; default ``"implicit"``.
    dt : float
        Time step (units: length squared), > 0.
    normalize : {None, "area", "volume"}, optional
        After each step, recentre at the area-weighted centroid and rescale
        to the initial total area (``"area"``) or enclosed volume
        (``"volume"``, closed meshes only). Default None: no normalisation,
        for every scheme (pass ``"area"`` for Kazhdan et al.'s cMCF).
    freeze_operator : bool, optional
        Freeze the operator at the initial mesh and factorise it once.
    fixed_vertices : None, "boundary", int array or (n,) bool array, optional
        Vertices held in place (indices, or a mask); default None (only
        unreferenced vertices are held).
    on_degenerate : {"raise", "warn", "ignore"}, optional
        What a degenerate step does (see above); default ``"raise"``.
    fixed : bool, optional
        Deprecated name of `freeze_operator`.

    Raises
    ------
    MeshError
        For a bad mesh, scheme, dt, normalisation, `fixed_vertices` or
        `on_degenerate`, a referenced vertex without area (with
        ``on_degenerate="raise"``), held vertices with a normalisation, or
        ``"volume"`` on a mesh with boundary or zero volume.

    See Also
    --------
    mean_curvature_flow : the one-off function.
    cotan_laplacian, mass_matrix, mean_curvature_normal

    References
    ----------
    .. [1] M. Desbrun, M. Meyer, P. Schröder and A. H. Barr, "Implicit fairing
       of irregular meshes using diffusion and curvature flow", SIGGRAPH 1999.
    .. [2] M. Kazhdan, J. Solomon and M. Ben-Chen, "Can mean-curvature flow be
       modified to be non-singular?", Computer Graphics Forum 31(5), 2012.

    Examples
    --------
    >>> import numpy as np, curvlib
    >>> s = curvlib.shapes.icosphere(3)
    >>> flow = curvlib.MeanCurvatureFlow(s.V, s.F, scheme="implicit", dt=1e-3)
    >>> X = flow.run(s.V, 100)                       # t = 0.1: R = sqrt(1 - 0.4)
    >>> R = np.linalg.norm(X, axis=1).mean()
    >>> bool(abs(R - np.sqrt(0.6)) < 2e-3)
    True
    """

    def __init__(self, V, F=None, *, scheme="implicit", dt, normalize=None, freeze_operator=False,
                 fixed_vertices=None, on_degenerate="raise", fixed=None):
        V, F = check_mesh(*mesh_arg(V, F))
        if fixed is not None:
            warnings.warn("MeanCurvatureFlow(fixed=...) is deprecated: it freezes the operator, so it is now "
                          "called freeze_operator=...; to hold vertices in place use fixed_vertices=...",
                          DeprecationWarning, stacklevel=2)
            freeze_operator = fixed
        if scheme not in FLOW_SCHEMES:
            raise MeshError(f"unknown scheme {scheme!r}; choose one of {', '.join(FLOW_SCHEMES)}")
        if normalize not in FLOW_NORMALIZATIONS:
            raise MeshError(f"unknown normalize {normalize!r}; choose None, 'area' or 'volume'")
        if on_degenerate not in FLOW_ON_DEGENERATE:
            raise MeshError(f"unknown on_degenerate {on_degenerate!r}; choose one of {', '.join(FLOW_ON_DEGENERATE)}")
        try:
            dt = float(dt)
        except (TypeError, ValueError):
            raise MeshError(f"dt must be a positive number; got {dt!r}") from None
        if not (np.isfinite(dt) and dt > 0):
            raise MeshError(f"dt must be a positive finite number; got {dt!r}")
        n = len(V)
        self.F, self.n, self.scheme, self.dt = F, n, scheme, dt
        self.normalize, self.freeze_operator = normalize, bool(freeze_operator)
        self.on_degenerate = on_degenerate
        self.degenerate_steps = []
        self._a0, _ = _areas_normals(V, F)
        self._A0 = float(self._a0.sum())
        if not self._A0 > 0:
            raise MeshError("the mesh has zero total area")
        referenced = np.zeros(n, bool)
        referenced[F.ravel()] = True
        self._referenced = referenced
        held = _fixed_mask(fixed_vertices, F, n)
        if normalize is not None and (held & referenced).any():
            raise MeshError(f"normalize={normalize!r} rescales and moves every vertex, so it cannot hold "
                            f"fixed_vertices in place; use normalize=None with fixed_vertices")
        c = corners(V, F)   # V, F checked above: the private forms take them as they are
        m = mass(V, F, "mixed", c).diagonal()
        no_area = referenced & (m <= 0)
        if no_area.any():
            if on_degenerate == "raise":
                raise MeshError(f"vertices {some(np.flatnonzero(no_area))} have no area (only in degenerate "
                                "faces): the mass matrix is singular (on_degenerate='warn' or 'ignore' holds them "
                                "in place instead)")
            if on_degenerate == "warn":
                _warn(f"mean curvature flow: {count(int(no_area.sum()), 'vertex', 'vertices')} "
                      f"({some(np.flatnonzero(no_area))}) lie only in degenerate faces and are held in place", 2)
        self.held = held | ~referenced | no_area
        if normalize == "volume":
            if _has_boundary(F):
                raise MeshError("normalize='volume' needs a closed mesh; this one has boundary edges")
            self._vol0 = _volume(V, F)
            if abs(self._vol0) <= 1e-12 * self._A0 ** 1.5:
                raise MeshError("normalize='volume': the mesh encloses zero volume")
        self._L0 = laplacian(c, F, n) if (scheme == "conformal" or self.freeze_operator) else None
        self._m0 = m
        self._frozen = None
        self.steps_taken = 0
        self._quiet = False
        if self.freeze_operator and scheme != "explicit":
            self._frozen = self._implicit_system(m, self._L0, ~self.held, 0)

    @property
    def fixed(self):
        """Deprecated alias of :attr:`freeze_operator`."""
        return self.freeze_operator

    def _factor(self, A, step):
        try:
            return spla.splu(sp.csc_matrix(A))
        except RuntimeError as err:
            raise MeshError(f"mean curvature flow step {step}: the linear solve failed ({err})") from None

    def _implicit_system(self, m, L, free, step):
        """(free indices, held indices, LU of (M - dt L)_UU, L_UC) for the Dirichlet solve."""
        U, C = np.flatnonzero(free), np.flatnonzero(~free)
        if len(C) == 0:
            return U, C, self._factor(sp.diags(m) - self.dt * L, step), None
        L = sp.csr_matrix(L)
        LU = L[U]
        A = sp.diags(m[U]) - self.dt * LU[:, U]
        return U, C, (self._factor(A, step) if len(U) else None), LU[:, C]

    def _solve(self, system, m, X):
        U, C, lu, LUC = system
        if len(C) == 0:
            return lu.solve(m[:, None] * X)
        Y = X.copy()
        if len(U):
            Y[U] = lu.solve(m[U, None] * X[U] + self.dt * (LUC @ X[C]))
        return Y

    def _velocity_system(self, X, step):
        """(m, L) of the current step (m the diagonal of M)."""
        if self.freeze_operator:
            return self._m0, self._L0
        X = check_vertices(X)   # the positions of this step (F was checked once, in __init__)
        c = corners(X, self.F)
        m = mass(X, self.F, "mixed", c).diagonal()
        L = self._L0 if self.scheme == "conformal" else laplacian(c, self.F, self.n)
        return m, L

    def step(self, X):
        """One step of length ``dt`` from positions X; returns the new (n, 3) positions.

        Steps are counted in ``steps_taken`` (reset by :meth:`run`); a
        :class:`MeshError` names the step that failed.
        """
        _k = self.steps_taken + 1
        X = np.asarray(X, dtype=np.float64)
        if X.shape != (self.n, 3):
            raise MeshError(f"X must have shape ({self.n}, 3); got {X.shape}")
        try:
            Y, lost = self._raw_step(X, _k)
        except MeshError:
            raise
        except (RuntimeError, ValueError, FloatingPointError) as err:
            raise self._error(_k, f"the linear solve failed ({err})", [], X) from None
        Y, record = self._check(X, Y, _k, lost)
        Y = self._normalise(Y, _k, X)
        if self.normalize is not None:
            Y, r2 = self._check(X, Y, _k, 0)
            if r2 is not None:
                record = r2 if record is None else (_k, max(record[1], r2[1]), max(record[2], r2[2]), record[3])
        if record is not None:
            self.degenerate_steps.append(record)
            if self.on_degenerate == "warn" and not self._quiet:
                _warn(_summary([record], self.scheme, self.dt), 2)
        self.steps_taken = _k
        return Y

    def _raw_step(self, X, k):
        """The unchecked new positions and how many vertices were held for lack of mass."""
        if self._frozen is not None:
            return self._solve(self._frozen, self._m0, X), 0
        with np.errstate(all="ignore"):
            m, L = self._velocity_system(X, k)
            free = ~self.held
            lost = 0
            if self.on_degenerate != "raise" and not self.freeze_operator:
                ok = m > 0
                lost = int((free & ~ok).sum())
                free = free & ok
            if self.scheme == "explicit":
                if free.all():
                    return X + self.dt * (L @ X) / m[:, None], lost
                Y = X.copy()
                U = np.flatnonzero(free)
                Y[U] += self.dt * (sp.csr_matrix(L)[U] @ X) / m[U, None]
                return Y, lost
            return self._solve(self._implicit_system(m, L, free, k), m, X), lost

    def _normalise(self, Y, k, X):
        if self.normalize is None or not np.isfinite(Y).all():
            return Y
        a, _ = _areas_normals(Y, self.F)
        A = float(a.sum())
        if not A > 0:
            raise self._error(k, "the total area collapsed to 0", np.arange(len(self.F)), X)
        m = mass(Y, self.F, "mixed").diagonal()   # Y: finite positions this step computed
        c = (m[:, None] * Y).sum(axis=0) / m.sum()
        if self.normalize == "area":
            s = np.sqrt(self._A0 / A)
        else:
            vol = _volume(Y - c, self.F)
            if not vol * self._vol0 > 0:
                raise self._error(k, "the enclosed volume collapsed or changed sign", np.arange(len(self.F)), X)
            s = np.cbrt(self._vol0 / vol)
        Z = (Y - c) * s
        if not self._referenced.all():   # unreferenced vertices stay where they are
            Z[~self._referenced] = Y[~self._referenced]
        return Z

    def _error(self, k, why, faces, X):
        faces = np.asarray(faces, dtype=np.int64)
        where = f" at faces {some(faces)}" if len(faces) else ""
        hint = " (on_degenerate='warn' or 'ignore' goes on past it)" if self.on_degenerate == "raise" else ""
        err = MeshError(f"mean curvature flow ({self.scheme}, dt={self.dt:g}) degenerated at step {k}: "
                        f"{why}{where}{hint}")
        err.step, err.faces, err.X = k, faces, X
        return err

    def _check(self, X, Y, k, lost):
        """Y with the degeneracy policy applied, and the record (or None) of what degenerated."""
        go_on = self.on_degenerate != "raise"
        bad = ~np.isfinite(Y).all(axis=1)
        nonfinite = int(bad.sum())
        if nonfinite:
            if not go_on:
                faces = np.flatnonzero(bad[self.F].any(axis=1))
                raise self._error(k, f"non-finite coordinates at vertices {some(np.flatnonzero(bad))}", faces, X)
            Y = Y.copy()
            Y[bad] = X[bad]
        a, c = _areas_normals(Y, self.F)
        ratio = a / np.where(self._a0 > 0, self._a0, 1.0)
        collapsed = (self._a0 > 0) & (ratio < COLLAPSE * a.sum() / self._A0)
        if collapsed.any() and not go_on:
            raise self._error(k, f"{int(collapsed.sum())} face areas collapsed to ~0", np.flatnonzero(collapsed), X)
        _, c_prev = _areas_normals(X, self.F)
        flipped = np.einsum("ij,ij->i", c, c_prev) < 0
        if flipped.any() and not go_on:
            raise self._error(k, f"{int(flipped.sum())} faces flipped over", np.flatnonzero(flipped), X)
        counts = (int(flipped.sum()), int(collapsed.sum()), nonfinite + lost)
        return Y, ((k,) + counts if any(counts) else None)

    def run(self, X, steps, *, return_steps=False, progress=None, _stacklevel=2):
        """Take `steps` steps from X; see :func:`mean_curvature_flow` for the options."""
        steps = _check_steps(steps)
        report = _progress(progress, steps)
        X = np.asarray(X, dtype=np.float64)
        if X.shape != (self.n, 3):
            raise MeshError(f"X must have shape ({self.n}, 3); got {X.shape}")
        history = [X] if return_steps else None
        self.steps_taken = 0
        self.degenerate_steps = []
        self._quiet = True
        try:
            for k in range(1, steps + 1):
                X = self.step(X)
                if history is not None:
                    history.append(X)
                if report is not None:
                    report(k, X)
        finally:
            self._quiet = False
        if report is not None and progress is True:
            sys.stderr.write("\n")
        if self.degenerate_steps and self.on_degenerate == "warn":
            _warn(_summary(self.degenerate_steps, self.scheme, self.dt, steps), _stacklevel)
        return np.stack(history) if return_steps else X


def _warn(message, stacklevel):
    """Emit a :class:`curvlib.MeshWarning`."""
    warnings.warn(message, MeshWarning, stacklevel=stacklevel + 1)


def _summary(records, scheme, dt, steps=None):
    r = np.array(records)
    of = f" of {steps}" if steps is not None else ""
    what = [f"{name} {int(r[:, i].max())}" for i, name in ((1, "flipped faces"), (2, "collapsed faces"),
                                                          (3, "held vertices (non-finite or no area)"))
            if r[:, i].any()]
    return (f"mean curvature flow ({scheme}, dt={dt:g}): {count(len(r), 'step')}{of} degenerated, first at step "
            f"{int(r[0, 0])} (at most {', '.join(what)} per step); smaller dt or freeze_operator=True may avoid it")


def _fixed_mask(fixed_vertices, F, n):
    """The (n,) bool mask of the vertices `fixed_vertices` holds."""
    if fixed_vertices is None:
        return np.zeros(n, bool)
    if isinstance(fixed_vertices, str):
        if fixed_vertices != "boundary":
            raise MeshError(f"fixed_vertices must be None, 'boundary' or vertex indices; got {fixed_vertices!r}")
        from .boundary_vertices import boundary_vertices

        return boundary_vertices(F, n)
    try:
        idx = np.asarray(fixed_vertices)
    except ValueError:
        raise MeshError("fixed_vertices must be a 1-D array of vertex indices or an (n,) bool mask") from None
    if idx.dtype == bool:
        if idx.shape != (n,):
            raise MeshError(f"fixed_vertices as a mask must have shape ({n},); got {idx.shape}")
        return idx.copy()
    if idx.size == 0:
        return np.zeros(n, bool)
    if idx.ndim != 1 or not np.issubdtype(idx.dtype, np.integer):
        raise MeshError(f"fixed_vertices must be a 1-D array of integer vertex indices; got shape {idx.shape} "
                        f"and dtype {idx.dtype}")
    out = (idx < 0) | (idx >= n) if np.issubdtype(idx.dtype, np.signedinteger) else idx >= n
    if out.any():
        raise MeshError(f"fixed_vertices holds {idx[out][0]}, not a vertex index (valid 0..{n - 1})")
    mask = np.zeros(n, bool)
    mask[idx.astype(np.int64)] = True
    return mask


def _has_boundary(F):
    e = np.sort(np.concatenate([F[:, [0, 1]], F[:, [1, 2]], F[:, [2, 0]]]), axis=1)
    _, counts = np.unique(e, axis=0, return_counts=True)
    return bool((counts == 1).any())


def _check_steps(steps):
    if isinstance(steps, (bool, np.bool_)) or not isinstance(steps, (int, np.integer)) or steps < 0:
        raise MeshError(f"steps must be a non-negative integer; got {steps!r}")
    return int(steps)


def _progress(progress, steps):
    """A per-step callback ``(k, X)``, or None."""
    if progress is None or progress is False:
        return None
    if callable(progress):
        return lambda k, X: progress(k, steps, X)
    if progress is True:
        every = max(1, steps // 100)

        def line(k, X):
            if k % every == 0 or k == steps:
                sys.stderr.write(f"\rmean curvature flow: step {k}/{steps} ({100 * k // steps}%)")
                sys.stderr.flush()
        return line
    raise MeshError(f"progress must be None, True/False or a callable (step, steps, X); got {progress!r}")


def mean_curvature_flow(V, F=None, *, dt, steps, scheme="implicit", normalize=None, return_steps=False,
                        progress=None, freeze_operator=False, fixed_vertices=None, on_degenerate="raise",
                        fixed=None):
    """Run mean curvature flow (gradient descent on area) on a triangle mesh.

    The velocity is ``M^-1 L X = -2 H n`` pointwise (curvlib convention:
    outward normals, ``H = 1/R`` on a sphere; ``L`` the cotangent Laplacian,
    ``M`` the mixed lumped mass matrix), so the total area decreases and a
    sphere of radius ``R0`` shrinks as ``R(t) = sqrt(R0^2 - 4 t)``. See
    :class:`MeanCurvatureFlow` for the three schemes (``"explicit"``,
    ``"implicit"`` of Desbrun et al., ``"conformal"`` of Kazhdan et al.),
    the normalisations, what ``freeze_operator`` reuses, the held vertices
    and the degeneracy checks. For smoothing a noisy scan, hold its boundary
    (``fixed_vertices="boundary"``) and let the flow go on past the odd
    flipped face (``on_degenerate="warn"``).

    Parameters
    ----------
    V : (n, 3) float array
        Vertex positions.
    F : (m, 3) int array
        Triangles. Omit it to pass a mesh object (trimesh, PyVista) as `V`.
    dt : float
        Time step (length squared), > 0.
    steps : int
        Number of steps (>= 0); the final time is ``steps * dt``.
    scheme : {"explicit", "implicit", "conformal"}, optional
        Default ``"implicit"``.
    normalize : {None, "area", "volume"}, optional
        Default None (no normalisation, every scheme). Kazhdan et al.'s
        conformalised flow uses ``"area"``.
    return_steps : bool, optional
        Also keep every intermediate step.
    progress : None, bool or callable, optional
        ``True`` writes a progress line to stderr (about 100 updates);
        a callable is called as ``progress(k, steps, X)`` after step k.
    freeze_operator : bool, optional
        Freeze L and M at the initial mesh (one factorisation).
    fixed_vertices : None, "boundary", int array or (n,) bool array, optional
        Vertices held in place (Dirichlet conditions of the solve); the
        unreferenced vertices are always held.
    on_degenerate : {"raise", "warn", "ignore"}, optional
        ``"raise"`` (default) stops at the first degenerate step;
        ``"warn"`` goes on and emits one :class:`curvlib.MeshWarning`;
        ``"ignore"`` goes on silently.
    fixed : bool, optional
        Deprecated name of `freeze_operator` (emits a DeprecationWarning).

    Returns
    -------
    X : (n, 3) float array, or (steps + 1, n, 3) if `return_steps`
        Final positions, or all of them starting with V.

    Raises
    ------
    MeshError
        For bad input, and when a step degenerates the mesh (non-finite
        coordinates, collapsed or flipped faces; with ``on_degenerate=
        "raise"``) or a solve fails: the message names the step and the
        faces; the error's ``X`` is the last good state.

    Examples
    --------
    >>> import numpy as np, curvlib
    >>> s = curvlib.shapes.icosphere(3)
    >>> Xs = curvlib.mean_curvature_flow(s.V, s.F, dt=0.01, steps=10, return_steps=True)
    >>> Xs.shape
    (11, 642, 3)
    >>> A = [curvlib.face_areas(X, s.F).sum() for X in Xs]
    >>> bool(np.all(np.diff(A) < 0))                 # area decreases at every step
    True
    >>> P = curvlib.shapes.spherical_cap(3)          # an open cap: hold its rim
    >>> X = curvlib.mean_curvature_flow(P.V, P.F, dt=1e-3, steps=5, fixed_vertices="boundary")
    >>> rim = curvlib.boundary_vertices(P.F, len(P.V))
    >>> bool(np.array_equal(X[rim], P.V[rim]) and not np.allclose(X[~rim], P.V[~rim]))
    True
    """
    if fixed is not None:
        warnings.warn("mean_curvature_flow(fixed=...) is deprecated: it freezes the operator, so it is now "
                      "called freeze_operator=...; to hold vertices in place use fixed_vertices=...",
                      DeprecationWarning, stacklevel=2)
        freeze_operator = fixed
    V, F = mesh_arg(V, F)   # checked once, by MeanCurvatureFlow
    flow = MeanCurvatureFlow(V, F, scheme=scheme, dt=dt, normalize=normalize, freeze_operator=freeze_operator,
                             fixed_vertices=fixed_vertices, on_degenerate=on_degenerate)
    X = flow.run(V, steps, return_steps=return_steps, progress=progress, _stacklevel=3)
    return X
