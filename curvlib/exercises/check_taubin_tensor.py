"""Checker of the Taubin curvature tensor exercise (§5.9, §5.7.1)."""

import numpy as np

import curvlib

from ._checking import CheckFailed, _as_array, _compare, _meshes, _run

__all__ = ["check_taubin_tensor"]

_FORBIDDEN = ("taubin_curvature", "curvature")


def _taubin_variant(V, F, *, project=True, weights="area", eig="tangent"):
    """Taubin's estimate with one known mistake (kmin, kmax); the defaults reproduce the oracle."""
    N = curvlib.vertex_normals(V, F)
    topo = curvlib.edges(F)
    E = topo.E
    if weights == "area":
        w = np.bincount(topo.face_edge.ravel(), np.repeat(curvlib.face_areas(V, F), 3), minlength=len(E))
    else:
        w = np.ones(len(E))
    v, u, w = np.r_[E[:, 0], E[:, 1]], np.r_[E[:, 1], E[:, 0]], np.r_[w, w]
    d = V[u] - V[v]
    n = N[v]
    kappa = -2 * np.einsum("ij,ij->i", d, n) / np.einsum("ij,ij->i", d, d)
    t = d - np.einsum("ij,ij->i", d, n)[:, None] * n if project else d
    t = t / np.linalg.norm(t, axis=1, keepdims=True)
    outer = (w * kappa)[:, None, None] * t[:, :, None] * t[:, None, :]
    M = np.zeros((len(V), 3, 3))
    np.add.at(M, v, outer)
    M /= np.bincount(v, w, minlength=len(V))[:, None, None]
    if eig == "tangent":
        T1 = np.cross(N, np.where(np.abs(N[:, [0]]) < 0.9, [[1.0, 0, 0]], [[0, 1.0, 0]]))
        T1 /= np.linalg.norm(T1, axis=1, keepdims=True)
        T = np.stack([T1, np.cross(N, T1)], axis=2)                   # (n, 3, 2)
        lam = np.linalg.eigvalsh(np.einsum("nia,nij,njb->nab", T, M, T))
    else:
        lam = np.linalg.eigvalsh(M)[:, 1:] if eig == "top" else np.linalg.eigvalsh(M)[:, :2]
    return 3 * lam[:, 0] - lam[:, 1], 3 * lam[:, 1] - lam[:, 0]


def check_taubin_tensor(fn):
    """Check a student's ``taubin_curvature(V, F) -> (kmin, kmax)`` against :func:`curvlib.taubin_curvature`.

    `fn` runs on a closed icosphere, a shaken torus (saddles: negative
    kmin) and a shaken spherical cap with boundary, with
    ``curvlib.taubin_curvature`` and ``curvlib.curvature`` switched off.
    Returns None if kmin and kmax agree to 1e-8 x max|k| at every vertex;
    otherwise an AssertionError names the mesh, vertex, expected and
    obtained ``(kmin, kmax)`` and the likely cause when known: the chapter's
    sign of kappa_vu (erratum 3 on the book's errata page), the
    eigenvalues of M returned without the inversion of exercise 5.6,
    swapped or unsorted values, two of the 3x3 eigenvalues picked by order
    (one is the normal's 0, erratum 10), the tangent projection of t_vu missing, uniform weights, a factor 2.

    Parameters
    ----------
    fn : callable
        ``fn(V, F) -> (kmin, kmax)``, see :func:`curvlib.exercises.stubs.taubin_curvature`.

    Raises
    ------
    AssertionError
        With the diagnosis.

    Examples
    --------
    >>> import curvlib, curvlib.exercises
    >>> try:
    ...     curvlib.exercises.check_taubin_tensor(lambda V, F: tuple(curvlib.taubin_curvature(V, F))[2:4])
    ... except AssertionError as err:
    ...     print(str(err).split(",")[0])
    check_taubin_tensor: your function calls curvlib.taubin_curvature
    """
    check = "check_taubin_tensor"
    for mesh in _meshes():
        V, F = mesh.V, mesh.F
        out = _run(check, fn, _FORBIDDEN + (_taubin_variant,), mesh)
        if not (isinstance(out, (tuple, list)) and len(out) == 2):
            raise CheckFailed(f"{check}: return the pair (kmin, kmax) of (n,) arrays; on the mesh "
                              f"'{mesh.name}' got {type(out).__name__}"
                              + (f" of length {len(out)}" if hasattr(out, "__len__") else ""))
        got = np.stack([_as_array(check, k, (len(V),), name, mesh) for k, name in zip(out, ("kmin", "kmax"))], 1)
        c = curvlib.taubin_curvature(V, F)
        expected = np.stack([c.kmin, c.kmax], axis=1)
        lam = np.stack([(3 * c.kmin + c.kmax) / 8, (c.kmin + 3 * c.kmax) / 8], axis=1)
        variants = [
            ("the chapter's sign kappa_vu = +2 n.(u - v)/|u - v|^2 (erratum 3 on the book's errata page); curvlib's is -2 n.(u - v)/|u - v|^2, "
             "so that a sphere is positive", lambda: -expected[:, ::-1]),
            ("the eigenvalues l1, l2 of M returned as they are: invert them, kmin = 3 l1 - l2, kmax = 3 l2 - l1 "
             "(exercise 5.6)", lambda: lam),
            ("kmin and kmax swapped: return (kmin, kmax) with kmin <= kmax", lambda: expected[:, ::-1]),
            ("the values are right but not sorted at every vertex: kmin <= kmax by value",
             lambda: np.where(np.isclose(np.sort(got, 1), expected, rtol=1e-6, atol=1e-9).all(1, keepdims=True),
                              got, np.nan)),
            ("two of the three eigenvalues of the 3x3 matrix picked by their order: one of them is the normal's 0, "
             "which ordering cannot identify; restrict M to the tangent plane first (erratum 10 on the book's errata page)",
             lambda: np.stack(_taubin_variant(V, F, eig="top"), 1)),
            ("two of the three eigenvalues of the 3x3 matrix picked by their order: one of them is the normal's 0, "
             "which ordering cannot identify; restrict M to the tangent plane first (erratum 10 on the book's errata page)",
             lambda: np.stack(_taubin_variant(V, F, eig="bottom"), 1)),
            ("t_vu is not projected on the tangent plane: t_vu = normalize((I - n n^T)(u - v))",
             lambda: np.stack(_taubin_variant(V, F, project=False), 1)),
            ("uniform weights: w_vu is proportional to the area of the triangles at the edge vu, normalised to sum 1",
             lambda: np.stack(_taubin_variant(V, F, weights="uniform"), 1)),
            ("a factor 2 missing in kappa_vu = -2 n.(u - v)/|u - v|^2", lambda: expected / 2),
            ("a factor 2 too many in kappa_vu = -2 n.(u - v)/|u - v|^2", lambda: expected * 2),
        ]
        _compare(check, got, expected, mesh, what="(kmin, kmax)", variants=variants,
                 boundary_hint="only boundary vertices are wrong: use the neighbours there are (one-sided)",
                 extra_hints=["check the weights (sum 1 at each vertex), that both directions of every edge are "
                              "used, and the area-weighted normal curvlib.vertex_normals(V, F)"])
