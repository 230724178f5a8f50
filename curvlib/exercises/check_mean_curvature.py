"""Checker of the cotangent mean curvature exercise (§5.9, (5.22))."""

import numpy as np

import curvlib

from ._checking import _as_array, _compare, _meshes, _run

__all__ = ["check_mean_curvature"]

_FORBIDDEN = ("mean_curvature", "mean_curvature_normal", "cotan_laplacian", "cotan_laplacian_intrinsic",
              "curvature")


def check_mean_curvature(fn):
    """Check a student's ``mean_curvature(V, F)`` against :func:`curvlib.mean_curvature`.

    The oracle is curvlib's cotangent formula, pointwise, mixed areas, Max
    vertex normals. `fn` runs on a closed icosphere, a shaken torus (saddle
    vertices, H changes sign) and a shaken spherical cap (boundary, obtuse
    triangles, where the mixed, barycentric and circumcentric areas
    differ), with the curvlib functions that would do the work switched
    off. Returns None if every vertex agrees to 1e-8 x max|H|; otherwise an
    AssertionError names the mesh, vertex, expected and obtained values and
    the likely cause when known (sign flip, factor 2 or 1/2, barycentric or
    circumcentric areas, integrated instead of pointwise, ``|H|`` without sign,
    another vertex normal, boundary vertices).

    Parameters
    ----------
    fn : callable
        ``fn(V, F) -> (n,) array``, see :func:`curvlib.exercises.stubs.mean_curvature`.

    Raises
    ------
    AssertionError
        With the diagnosis.

    Examples
    --------
    >>> import numpy as np, curvlib, curvlib.exercises
    >>> def flipped(V, F):                     # reversed faces: every H changes sign
    ...     return curvlib.mean_curvature(V, F[:, ::-1])
    >>> try:
    ...     curvlib.exercises.check_mean_curvature(flipped)
    ... except AssertionError as err:
    ...     print("calls curvlib.mean_curvature" in str(err))
    True
    """
    check = "check_mean_curvature"
    for mesh in _meshes():
        V, F = mesh.V, mesh.F
        got = _as_array(check, _run(check, fn, _FORBIDDEN, mesh), (len(V),), "mean_curvature(V, F)", mesh)
        expected = curvlib.mean_curvature(V, F)
        Hint = curvlib.mean_curvature(V, F, integrated=True)
        A = curvlib.vertex_areas(V, F)
        g = curvlib.mean_curvature_normal(V, F)
        variants = [
            ("a sign flip: with outward faces a sphere has H = +1/R (curvlib's II = v . dn(w)); the area gradient "
             "points outward on a convex surface", lambda: -expected),
            ("a factor 2: the area gradient is 2 H n A, so divide its normal part by 2 A (erratum 4 on the book's errata page)",
             lambda: 2 * expected),
            ("a factor 1/2: the area gradient is 2 H n A (with H = (kmin + kmax)/2), so divide by 2 A, not 4 A",
             lambda: expected / 2),
            ("barycentric vertex areas (a third of each triangle) instead of Meyer's mixed areas",
             lambda: Hint / curvlib.vertex_areas(V, F, "barycentric")),
            ("circumcentric (Voronoi) areas instead of mixed ones: on obtuse triangles the mixed area "
             "gives half to the obtuse corner and a quarter to the others",
             lambda: Hint / curvlib.vertex_areas(V, F, "circumcentric")),
            ("the integrated value: divide by the mixed vertex area for the pointwise H", lambda: Hint),
            ("the sign is lost (|H|): project the area gradient on the normal instead of taking its length",
             lambda: np.abs(expected)),
            ("a different vertex normal: project on curvlib.vertex_normals(V, F, 'max')",
             lambda: 0.5 * np.einsum("ij,ij->i", g, curvlib.vertex_normals(V, F, "area")) / A),
        ]
        _compare(check, got, expected, mesh, what="mean curvature H", variants=variants,
                 boundary_hint="only boundary vertices are wrong: use the same formula there, with the one "
                               "cotangent a boundary edge has (do not skip or zero the boundary)",
                 extra_hints=["check the cotangent weights: edge ij gets the cotangents of the angles "
                              "opposite it, (cot a + cot b)/2, and p_i - q_j points from the neighbour to p_i"])
