"""Principal curvatures from a least-squares height-function (quadric) fit over k-rings."""

import numpy as np

from ._neighbourhoods import fit_pattern, grow, rings_or_radius
from ._polyfit import fit_all, mean_side_length
from ._normals import vertex_normals_cm
from ._tensor_frames import check_normals, principal_from_tensor, result, tangent_frames
from .check_mesh import check_mesh, MeshError
from ._validate import mesh_arg

__all__ = ["quadric_curvature"]

_MIN_POINTS = 6     # neighbours needed (5 unknowns, one spare)
_MAX_EXTRA = 3      # extra rings grown for vertices with too few neighbours


def check_interpolate(interpolate):
    """A validated `interpolate` flag (True or False, numpy bools too; else a MeshError naming it)."""
    if not isinstance(interpolate, (bool, np.bool_)):
        raise MeshError("interpolate must be True (the fit passes through the vertex) or False (least squares "
                        f"with a constant term); got {interpolate!r}")
    return bool(interpolate)


def quadric_curvature(V, F=None, *, rings=None, normals=None, radius=None, interpolate=True):
    r"""Principal curvatures and directions from a quadric height-function fit.

    At a vertex p with unit normal n and tangent frame (t1, t2), each
    neighbour q of the `rings`-ring (default 2: the 1-ring has only about 6
    points for 5 unknowns) is written as
    ``(x, y, z) = ((q - p).t1, (q - p).t2, (q - p).n)`` and the quadric

    .. math::  z \approx a x^2 + b x y + c y^2 + d x + e y

    is fitted by least squares (Panozzo et al. [1]_, libigl's
    ``principal_curvature``). The curvatures are the eigenvalues
    kmin <= kmax of the fitted graph's exact shape operator at the origin,
    :math:`I^{-1} II` with

    .. math::  I = \begin{pmatrix} 1 + d^2 & d e \\ d e & 1 + e^2 \end{pmatrix},
               \quad II = \frac{-1}{\sqrt{1 + d^2 + e^2}}
               \begin{pmatrix} 2 a & b \\ b & 2 c \end{pmatrix}

    (curvlib's sign, a sphere with outward faces positive; not libigl's
    approximate symmetrisation); ``K = kmin kmax``, ``H = (kmin + kmax) / 2``.
    Flipping the faces flips n and so negates and swaps kmin and kmax.

    Parameters
    ----------
    V : (n, 3) float array
        Vertex positions.
    F : (m, 3) int array
        Triangles, consistently oriented.
        Omit it to pass a mesh object (trimesh, PyVista) as `V`.
    rings : int, optional
        Size of the neighbourhood in rings of edges (default 2; libigl uses 5).
    normals : (n, 3) float array, optional
        Vertex normals for the local frames; default angle-weighted
        (:func:`vertex_normals`).
    radius : float, optional
        Instead of `rings`: a metric neighbourhood, in the mesh's length
        unit. Vertex p is fitted to every (referenced) vertex within
        Euclidean distance `radius` of p (``scipy.spatial.cKDTree``, the
        ball of trimesh's curvature measures and of PyMeshLab's
        scale-dependent quadric fit), whether or not a path of edges joins
        them: where two sheets come closer than `radius` the ball holds
        both, use `rings` there. A ball with fewer than 6 points besides p
        is grown by 3 rings of edges, as a ring neighbourhood is.
    interpolate : bool, optional
        True (default): the quadric passes through p (no constant term).
        False: least squares with a constant term, so noise at p itself
        is averaged with its neighbours' (an approximating fit, as Cazals
        and Pouget's jets and PyMeshLab's quadric fitting are); the number
        of neighbours needed is the same (p is then a data point too).

    Returns
    -------
    Curvature
        Named tuple ``(K, H, kmin, kmax, dmin, dmax)``, one row per vertex.
        At umbilics the directions are an arbitrary orthonormal tangent pair.

    Raises
    ------
    MeshError
        For a `rings` that is not a positive integer, a `radius` that is
        not a positive finite number, both `rings` and `radius`, an
        `interpolate` that is not a bool, or malformed `normals`.

    Notes
    -----
    The fit runs in :mod:`curvlib._polyfit` (the degree-2 case of
    :func:`jet_curvature`'s core, with the local coordinates divided by the
    mesh's mean edge length): normal equations formed and solved at once
    for blocks of vertices with neighbourhoods of similar size. The
    directions are lifted to 3D in an orthonormal basis of the graph's
    tangent plane, the vertex frame rotated minimally onto the fitted
    normal, so they are exactly tangent to it; the linear terms let the fit
    correct an inaccurate vertex normal. With ``interpolate=False`` the
    quadric has a constant term f as well (6 unknowns, p one of the data
    points): it approximates the points instead of passing through p, and
    the curvatures are those of the fitted graph at ``p + f n`` (f does not
    enter the formula).

    Neighbourhoods with fewer than 6 points besides p are grown by 3 rings;
    vertices that still have fewer (tiny components, unreferenced vertices)
    or whose fit is singular (all neighbours on a line, say) get NaN.
    Singular means that the normal matrix, scaled to a unit diagonal, has
    ``lam_min <= 1e-10 lam_max`` (scale-free), decided from its LDL^T
    factorisation (pivots bound lam_min from above, ``1 / trace(M^-1)`` from
    below, ``1 <= lam_max <= 5``); only the rare vertices these bounds leave
    undecided get an eigenvalue computation. Boundary vertices are fitted
    to their one-sided neighbourhood (less accurate, not NaN). Degenerate
    faces do no harm (only the vertex positions enter the fit).

    On noisy meshes the vertex's own displacement biases a fit through
    it; ``interpolate=False`` over a ball (``radius=``) is the more
    accurate choice there (``tests/test_quadric_curvature.py`` measures it
    on a noisy sphere). On clean meshes both converge at the same order.

    References
    ----------
    .. [1] D. Panozzo, E. Puppo, L. Rocca, "Efficient multi-scale curvature
       and crease estimation", 2010 (libigl ``principal_curvature``).

    Examples
    --------
    >>> import numpy as np, curvlib
    >>> s = curvlib.shapes.icosphere(4, radius=2.0)
    >>> c = curvlib.quadric_curvature(s.V, s.F)
    >>> bool(np.allclose(c.kmin, 0.5, rtol=0.01) and np.allclose(c.kmax, 0.5, rtol=0.01))
    True
    >>> c = curvlib.quadric_curvature(s.V, s.F, radius=0.3)   # a ball of radius 0.3 instead of rings
    >>> bool(np.allclose(c.H, 0.5, rtol=0.01))
    True
    >>> c = curvlib.quadric_curvature(s.V, s.F, radius=0.3, interpolate=False)   # with a constant term
    >>> bool(np.allclose(c.H, 0.5, rtol=0.01))
    True
    """
    rings, radius = rings_or_radius(rings, radius)
    interpolate = check_interpolate(interpolate)
    V, F = check_mesh(*mesh_arg(V, F))
    n = len(V)
    h = mean_side_length(V, F) or 1.0   # the fit's length scale
    if normals is not None:
        N = check_normals(normals, n)
    else:
        N = vertex_normals_cm(np.ascontiguousarray(V.T), np.ascontiguousarray(F.T), n, "angle").T
    T1, T2 = tangent_frames(N)
    R, step = fit_pattern(V, F, rings, radius)
    indices = R.indices.astype(np.intp)
    starts = R.indptr[:-1].astype(np.intp)
    counts = np.diff(R.indptr).astype(np.intp)   # neighbourhood sizes, the vertex itself included
    few = np.flatnonzero(counts - 1 < _MIN_POINTS)
    if len(few):  # grow the neighbourhoods of the few by _MAX_EXTRA rings
        sub = grow(R[few], step, _MAX_EXTRA)
        starts[few] = len(indices) + sub.indptr[:-1]
        counts[few] = np.diff(sub.indptr)
        indices = np.concatenate([indices, sub.indices.astype(np.intp)])
    candidates = np.flatnonzero((counts - 1 >= _MIN_POINTS) & (np.linalg.norm(N, axis=1) > 0.5))
    (s11, s12, s22), valid = fit_all(V, starts, counts, indices, candidates, T1, T2, N, 2, interpolate, h)
    kmin, kmax, dmin, dmax = principal_from_tensor(s11, s12, s22, T1, T2)
    return result(kmin, kmax, dmin, dmax, valid)
