"""Checker of Rusinkiewicz's per-face second fundamental form exercise (§5.9, §5.7.1)."""

import numpy as np

import curvlib

from ._checking import CheckFailed, _as_array, _compare, _meshes, _run

__all__ = ["check_face_second_fundamental_form"]

_FORBIDDEN = ("face_second_fundamental_forms", "rusinkiewicz_curvature", "curvature")


def _least_squares_form(e, dn, T, B):
    """Symmetric 2x2 II per face from ``II (e.T, e.B) = (dn.T, dn.B)`` over the 3 edges (least squares)."""
    u, v = np.einsum("fij,fj->fi", e, T), np.einsum("fij,fj->fi", e, B)
    rt, rb = np.einsum("fij,fj->fi", dn, T), np.einsum("fij,fj->fi", dn, B)
    zero = np.zeros_like(u)
    A = np.concatenate([np.stack([u, v, zero], 2), np.stack([zero, u, v], 2)], axis=1)   # (m, 6, 3)
    r = np.concatenate([rt, rb], axis=1)
    x = np.linalg.solve(np.einsum("fki,fkj->fij", A, A), np.einsum("fki,fk->fi", A, r)[..., None])[..., 0]
    return np.stack([x[:, [0, 1]], x[:, [1, 2]]], axis=1)


def _form_variant(V, F, N, *, labels="opposite", frame="unit"):
    """The per-face II with one known mistake; the defaults reproduce the oracle."""
    P, Nf = V[F], N[F]
    if labels == "opposite":
        e = np.stack([P[:, 2] - P[:, 1], P[:, 0] - P[:, 2], P[:, 1] - P[:, 0]], axis=1)
    else:                                           # e_i from vertex i to i+1, paired with n_{i+2} - n_{i+1}
        e = np.stack([P[:, 1] - P[:, 0], P[:, 2] - P[:, 1], P[:, 0] - P[:, 2]], axis=1)
    dn = np.stack([Nf[:, 2] - Nf[:, 1], Nf[:, 0] - Nf[:, 2], Nf[:, 1] - Nf[:, 0]], axis=1)
    nf = np.cross(P[:, 1] - P[:, 0], P[:, 2] - P[:, 0])
    nf /= np.linalg.norm(nf, axis=1, keepdims=True)
    e0 = P[:, 2] - P[:, 1]
    T = e0 / np.linalg.norm(e0, axis=1, keepdims=True)
    B = np.cross(nf, T)
    if frame != "unit":   # T = e0 not normalised, B of unit length: orthogonal, not orthonormal
        T = e0            # (scaling both by |e0| alike would cancel in the least squares)
    return _least_squares_form(e, dn, T, B)


def check_face_second_fundamental_form(fn):
    """Check a student's ``face_second_fundamental_form(V, F, N)`` against :func:`curvlib.face_second_fundamental_forms`.

    `fn` gets the Max vertex normals (``curvlib.vertex_normals(V, F, "max")``)
    and runs on a closed icosphere, a shaken torus and a shaken spherical
    cap, with curvlib's per-face forms and Rusinkiewicz estimator switched
    off. Returns None if every face's II agrees to 1e-8 x max|II|;
    otherwise an AssertionError names the mesh, face, expected and obtained
    matrices and the likely cause when known: the sign, the chapter's
    typeset second components (erratum 5 on the book's errata page),
    edges not labelled by their opposite vertex (erratum 6), a frame that
    is not orthonormal (erratum 7) or is left-handed or in the order
    (B, T), a non-symmetric II (solve for three unknowns, erratum 8), a
    factor 2.

    Parameters
    ----------
    fn : callable
        ``fn(V, F, N) -> (m, 2, 2) array``, see
        :func:`curvlib.exercises.stubs.face_second_fundamental_form`.

    Raises
    ------
    AssertionError
        With the diagnosis.

    Examples
    --------
    >>> import curvlib, curvlib.exercises
    >>> def shortcut(V, F, N):
    ...     return curvlib.face_second_fundamental_forms(V, F, normals=N).II
    >>> try:
    ...     curvlib.exercises.check_face_second_fundamental_form(shortcut)
    ... except AssertionError as err:
    ...     print(str(err).split(",")[0])
    check_face_second_fundamental_form: your function calls curvlib.face_second_fundamental_forms
    """
    check = "check_face_second_fundamental_form"
    for mesh in _meshes():
        V, F = mesh.V, mesh.F
        N = curvlib.vertex_normals(V, F, "max")
        got = _as_array(check, _run(check, fn, _FORBIDDEN + (_form_variant,), mesh, N.copy()), (len(F), 2, 2),
                        "face_second_fundamental_form(V, F, N)", mesh)
        expected = curvlib.face_second_fundamental_forms(V, F, normals=N).II
        asym = np.abs(got[:, 0, 1] - got[:, 1, 0]).max()
        if asym > 1e-8 * np.abs(expected).max():
            raise CheckFailed(f"{check}: II is not symmetric on the mesh '{mesh.name}' (largest "
                              f"|II[0,1] - II[1,0]| = {asym:.3g}).\nLikely cause: the four entries solved "
                              "independently; II is symmetric, so solve the six equations for the three "
                              "unknowns (e, f, g) by least squares (erratum 8 on the book's errata page)")
        flip_f = np.array([[1.0, -1.0], [-1.0, 1.0]])
        variants = [
            ("a sign flip: with curvlib's II = v . dn(w) and outward faces a sphere has II = +I/R; the second "
             "components are (n_a - n_b) . B with dn0 = n2 - n1, dn1 = n0 - n2, dn2 = n1 - n0", lambda: -expected),
            ("the chapter's typeset second components (n2 . n1) . v; they are (n2 - n1) . v (erratum 5 on the book's errata page)",
             lambda: curvlib.face_second_fundamental_forms(V, F, normals=N, _typeset=True).II),
            ("edges not labelled by their opposite vertex: e0 = v2 - v1 goes with n2 - n1, e1 = v0 - v2 with "
             "n0 - n2, e2 = v1 - v0 with n1 - n0 (erratum 6 on the book's errata page)", lambda: _form_variant(V, F, N, labels="from")),
            ("the frame is orthogonal but not orthonormal: normalise T = e0 / |e0| (erratum 7 on the book's errata page)",
             lambda: _form_variant(V, F, N, frame="raw")),
            ("the frame in the order (B, T): the first axis is T = e0 / |e0|", lambda: expected[:, ::-1, ::-1]),
            ("a left-handed frame (the off-diagonal f has the wrong sign): B = nf x T, with nf = (v1 - v0) x "
             "(v2 - v0) normalised", lambda: expected * flip_f),
            ("a factor 2 too many", lambda: 2 * expected),
            ("a factor 1/2", lambda: expected / 2),
        ]
        _compare(check, got, expected, mesh, what="II", where="face", variants=variants,
                 extra_hints=["check the least-squares system: unknowns (e, f, g), rows [u v 0] and [0 u v] "
                              "for each edge with u = e_i . T, v = e_i . B"])
