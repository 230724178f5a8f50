"""Checker of the angle defect exercise (§5.9, (5.17))."""

import numpy as np

import curvlib

from ._checking import _as_array, _compare, _meshes, _run

__all__ = ["check_angle_defect"]

_FORBIDDEN = ("angle_defect", "angle_defect_intrinsic", "gaussian_curvature", "internal_angles",
              "internal_angles_intrinsic", "curvature")


def check_angle_defect(fn):
    """Check a student's ``angle_defect(V, F)`` against :func:`curvlib.angle_defect`.

    Runs `fn` on a closed icosphere, a shaken torus and a shaken spherical
    cap with boundary, with the curvlib functions that would do the work
    switched off (calling them fails the check). Returns None if every
    vertex agrees to 1e-8 x the largest defect; otherwise raises an
    AssertionError naming the mesh, the worst vertex, expected and obtained
    values and, when the error has a known shape, its likely cause (degrees,
    sign, boundary vertices treated as interior, the angle sum instead of
    the defect, an area division).

    Parameters
    ----------
    fn : callable
        ``fn(V, F) -> (n,) array``, see :func:`curvlib.exercises.stubs.angle_defect`.

    Raises
    ------
    AssertionError
        With the diagnosis.

    Examples
    --------
    >>> import numpy as np, curvlib, curvlib.exercises
    >>> def flat(V, F):                        # clearly wrong: a defect of 0 everywhere
    ...     return np.zeros(len(V))
    >>> try:
    ...     curvlib.exercises.check_angle_defect(flat)
    ... except AssertionError as err:
    ...     print("wrong angle defect" in str(err), "icosphere" in str(err))
    True True
    >>> def library(V, F):                     # the library's defect: switched off during the check
    ...     return curvlib.angle_defect(V, F)
    >>> try:
    ...     curvlib.exercises.check_angle_defect(library)
    ... except AssertionError as err:
    ...     print(str(err).split(",")[0])
    check_angle_defect: your function calls curvlib.angle_defect
    """
    check = "check_angle_defect"
    for mesh in _meshes():
        V, F, b = mesh.V, mesh.F, mesh.boundary
        got = _as_array(check, _run(check, fn, _FORBIDDEN, mesh), (len(V),), "angle_defect(V, F)", mesh)
        expected = curvlib.angle_defect(V, F)
        θsum = np.bincount(F.ravel(), curvlib.internal_angles(V, F).ravel(), minlength=len(V))
        A = curvlib.vertex_areas(V, F)
        variants = [
            ("degrees instead of radians (use 2*pi and angles from np.arccos/np.arctan2 as they are)",
             lambda: np.degrees(expected)),
            ("a sign flip: the defect is 2*pi - (sum of angles), positive at a convex vertex",
             lambda: -expected),
            ("boundary vertices treated as interior: a vertex on an edge with a single triangle gets 0 "
             "(its pi - sum(theta) is the boundary's geodesic curvature, not a defect)",
             lambda: np.where(b, 2 * np.pi - θsum, expected)),
            ("boundary vertices given the turning angle pi - sum(theta); this exercise gives them 0",
             lambda: np.where(b, np.pi - θsum, expected)),
            ("the sum of the angles instead of 2*pi minus it", lambda: np.where(b, 0.0, θsum)),
            ("the sum of the angles instead of 2*pi minus it", lambda: θsum),
            ("divided by the vertex area: the exercise asks for the integrated defect, not the pointwise K",
             lambda: expected / A),
        ]
        _compare(check, got, expected, mesh, what="angle defect", variants=variants,
                 boundary_hint="only boundary vertices are wrong: they should get exactly 0",
                 extra_hints=["check the corner angles (each triangle's three add up to pi) and that every "
                              "corner is added to its own vertex (np.bincount(F.ravel(), angles.ravel()))"])
