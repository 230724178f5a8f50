"""Principal curvatures from a least-squares fit of an osculating jet (Cazals & Pouget) over k-rings."""

import numpy as np

from ._neighbourhoods import fit_pattern, grow, rings_or_radius
from ._polyfit import DEGREES, fit_all, layout
from ._normals import vertex_normals_cm
from .quadric_curvature import check_interpolate
from ._tensor_frames import check_normals, principal_from_tensor, result, tangent_frames
from .check_mesh import check_mesh, MeshError
from ._validate import mesh_arg

__all__ = ["jet_curvature"]

_MAX_EXTRA = 3      # extra rings grown for vertices with too few neighbours (as quadric_curvature)


def _check_degree(degree):
    if isinstance(degree, bool) or not isinstance(degree, (int, np.integer)) or int(degree) not in DEGREES:
        raise MeshError(f"degree must be one of {', '.join(map(str, DEGREES))} (the jet's order); got {degree!r}")
    return int(degree)


def jet_curvature(V, F=None, *, rings=None, degree=3, normals=None, radius=None, interpolate=True):
    r"""Principal curvatures and directions from a fitted osculating jet (degree 2, 3 or 4).

    At a vertex p with unit normal n and tangent frame (t1, t2), each
    neighbour q is written as ``(u, v, z) = ((q - p).t1, (q - p).t2, (q - p).n)``
    and the degree-d jet of the height function is fitted by least squares
    (Cazals & Pouget [1]_):

    .. math::  z \approx J_d(u, v) = \sum_{1 \le i + j \le d} c_{ij} u^i v^j

    (their :math:`J_{B,d}` with :math:`B_{ij} = i!\,j!\,c_{ij}`; without the
    constant term the jet passes through p). The shape operator of the
    fitted graph at the origin is :math:`I^{-1} II` with

    .. math::  I = \begin{pmatrix} 1 + c_{10}^2 & c_{10} c_{01} \\ c_{10} c_{01} & 1 + c_{01}^2 \end{pmatrix},
               \quad II = \frac{-1}{\sqrt{1 + c_{10}^2 + c_{01}^2}}
               \begin{pmatrix} 2 c_{20} & c_{11} \\ c_{11} & 2 c_{02} \end{pmatrix},

    whose eigenvalues are kmin <= kmax (curvlib's sign: a sphere with
    outward faces is positive; ``K = kmin kmax``, ``H = (kmin + kmax) / 2``).
    ``degree=2`` is :func:`quadric_curvature`'s fit; degree 3 (the default)
    and 4 also fit the cubic (and quartic) terms, which would otherwise bias
    the quadratic ones wherever the neighbourhood is not symmetric about p.

    Parameters
    ----------
    V : (n, 3) float array
        Vertex positions.
    F : (m, 3) int array
        Triangles, consistently oriented.
        Omit it to pass a mesh object (trimesh, PyVista) as `V`.
    rings : int, optional
        Size of the neighbourhood in rings of edges (default 2).
    degree : {2, 3, 4}, optional
        Degree of the fitted jet (default 3).
    normals : (n, 3) float array, optional
        Vertex normals for the local frames; default angle-weighted
        (:func:`vertex_normals`).
    radius : float, optional
        Instead of `rings`: a metric neighbourhood, in the mesh's length
        unit. Vertex p is fitted to every (referenced) vertex within
        Euclidean distance `radius` of p (``scipy.spatial.cKDTree``, the
        ball of trimesh's curvature measures), whether or not a path of
        edges joins them: where two sheets come closer than `radius` the
        ball holds both, use `rings` there. A ball with too few points
        gets the same fallback as a ring neighbourhood (grown by 3 rings
        of edges, then the second attempt and the lower degrees).
    interpolate : bool, optional
        True (default): the jet passes through p (no constant term).
        False: least squares with a constant term (an approximating fit,
        Cazals and Pouget's), which averages the noise at p itself with
        its neighbours'; the neighbours needed are the same (p is then a
        data point too).

    Returns
    -------
    Curvature
        Named tuple ``(K, H, kmin, kmax, dmin, dmax)``, one row per vertex.
        At umbilics the directions are an arbitrary orthonormal tangent pair.

    Raises
    ------
    MeshError
        For a `rings` that is not a positive integer, a `radius` that is
        not a positive finite number, both `rings` and `radius`, a `degree`
        not in {2, 3, 4}, an `interpolate` that is not a bool, malformed
        `normals`, or an invalid mesh (:func:`check_mesh`).

    Notes
    -----
    The fit runs in :mod:`curvlib._polyfit`: u, v and z are divided by the
    vertex's RMS neighbour distance before the normal equations are formed
    (scale-free systems of order one; the coefficients are unscaled
    afterwards), and the systems are Jacobi-scaled and solved by LDL^T in
    blocks of vertices (two threads on large meshes). The directions are
    lifted to 3D in an orthonormal basis of the fitted tangent plane, the
    vertex frame rotated minimally onto the fitted normal, so they are
    exactly tangent to it; the linear terms let the fit correct an
    inaccurate vertex normal. With ``interpolate=False`` the jet has a
    constant term f too (as CGAL's ``Jet_fitting_3``): the curvatures are
    those of the fitted graph at ``p + f n`` (f does not enter the formula).

    Accuracy: on tangentially jittered meshes the quadric fit's interior
    error converges at order 1.1-1.5 only, the cubic jet's at order 2, the
    quartic's at order 3 to 4 in about 1.5 times the time (measured in
    ``tests/test_jet_curvature.py``). On noisy meshes ``interpolate=False``
    over a ball (``radius=``) is the more accurate choice (the vertex's own
    noise no longer pins the fit); on clean meshes both converge at the
    same order.

    Neighbourhoods and NaN: the fit has ``k = 5, 9, 14`` unknowns for
    degree 2, 3, 4 and a vertex needs ``k + 1`` neighbours (one spare).
    Neighbourhoods with fewer are grown by 3 rings. A fit is singular when
    the normal matrix, scaled to a unit diagonal, has
    ``lam_min <= 1e-10 lam_max`` (decided as in :func:`quadric_curvature`);
    a cubic or quartic jet is singular more often than a quadric (near the
    boundary of a regular grid a 2-ring lies on ``degree + 1`` parallel
    lines). Vertices short of points or with a singular fit get a second
    attempt with 3 rings more than their first; where that still supports
    no jet of the requested degree (a component of fewer than ``k + 2``
    vertices, an icosahedron's rank-7 cubic design, a strip two vertices
    wide at degree 4), the next lower degree is fitted to the same points,
    down to the quadric. The second attempt is the one difference from
    :func:`quadric_curvature` at ``degree=2`` (a value where the quadric
    fit is singular). NaN is left where even the quadric cannot be fitted
    (components of fewer than 7 vertices, all points on a line), at
    unreferenced vertices and where the vertex normal is undefined (or
    given as zero). Boundary vertices are fitted to their one-sided
    neighbourhood (less accurate, not NaN).

    See Also
    --------
    quadric_curvature, curvature

    References
    ----------
    .. [1] F. Cazals, M. Pouget, "Estimating differential quantities using
       polynomial fitting of osculating jets", SGP 2003 (CGAL ``Jet_fitting_3``).

    Examples
    --------
    >>> import numpy as np, curvlib
    >>> s = curvlib.shapes.icosphere(4, radius=2.0)
    >>> c = curvlib.jet_curvature(s.V, s.F)
    >>> bool(np.allclose(c.kmin, 0.5, rtol=0.01) and np.allclose(c.kmax, 0.5, rtol=0.01))
    True
    >>> q = curvlib.quadric_curvature(s.V, s.F)
    >>> bool(np.allclose(curvlib.jet_curvature(s.V, s.F, degree=2).kmax, q.kmax, rtol=1e-9))
    True
    >>> c = curvlib.jet_curvature(s.V, s.F, radius=0.3)     # a ball of radius 0.3 instead of rings
    >>> bool(np.allclose(c.H, 0.5, rtol=0.01))
    True
    >>> c = curvlib.jet_curvature(s.V, s.F, radius=0.3, interpolate=False)   # with a constant term
    >>> bool(np.allclose(c.H, 0.5, rtol=0.01))
    True
    """
    rings, radius = rings_or_radius(rings, radius)
    degree = _check_degree(degree)
    interpolate = check_interpolate(interpolate)
    V, F = check_mesh(*mesh_arg(V, F))
    n = len(V)
    if normals is not None:
        N = check_normals(normals, n)
    else:
        N = vertex_normals_cm(np.ascontiguousarray(V.T), np.ascontiguousarray(F.T), n, "angle").T
    T1, T2 = tangent_frames(N)
    need = layout(degree)["n"] + 1      # neighbours needed: the unknowns and one spare
    R, step = fit_pattern(V, F, rings, radius)
    counts = np.diff(R.indptr)
    few = np.flatnonzero(counts - 1 < need)     # counts include the vertex itself
    grown = np.zeros(n, dtype=bool)
    grown[few] = True
    parts = [(np.arange(n), R)]
    if len(few):  # grow the neighbourhoods of the few by _MAX_EXTRA rings
        parts.append((few, grow(R[few], step, _MAX_EXTRA)))
    starts, counts, indices = _layout(parts, n)
    has_normal = np.linalg.norm(N, axis=1) > 0.5
    candidates = np.flatnonzero((counts - 1 >= need) & has_normal)
    (s11, s12, s22), valid = fit_all(V, starts, counts, indices, candidates, T1, T2, N, degree, interpolate)
    # a second chance for the rest (too few points still, or a singular fit, e.g. near a
    # boundary of a regular grid, where a 2-ring lies on degree + 1 parallel lines): _MAX_EXTRA
    # rings more than the first attempt had
    retry = np.flatnonzero(~valid & has_normal & (counts > 1))
    if len(retry):
        again = grow(R[retry], step, _MAX_EXTRA)
        more = np.flatnonzero(grown[retry])
        parts = [(retry, again)]
        if len(more):
            parts.append((retry[more], grow(again[more], step, _MAX_EXTRA)))
        starts, counts, indices = _layout(parts, n)
        cand = retry[counts[retry] - 1 >= need]
        (r11, r12, r22), rvalid = fit_all(V, starts, counts, indices, cand, T1, T2, N, degree, interpolate)
        won = cand[rvalid[cand]]
        s11[won], s12[won], s22[won] = r11[won], r12[won], r22[won]
        valid[won] = True
        # where even the grown neighbourhood supports no jet of this degree (too few points, or a
        # singular design such as an icosahedron's at degree 3), the next lower degree that fits is
        # used on the same points, down to the quadric
        d = degree
        while d > 2:
            d -= 1
            rest = retry[~valid[retry]]
            cand = rest[counts[rest] - 1 >= layout(d)["n"] + 1]
            if not len(cand):
                continue
            (r11, r12, r22), rvalid = fit_all(V, starts, counts, indices, cand, T1, T2, N, d, interpolate)
            won = cand[rvalid[cand]]
            s11[won], s12[won], s22[won] = r11[won], r12[won], r22[won]
            valid[won] = True
    kmin, kmax, dmin, dmax = principal_from_tensor(s11, s12, s22, T1, T2)
    return result(kmin, kmax, dmin, dmax, valid)


def _layout(parts, n):
    """``(starts, counts, indices)`` of the neighbourhoods: row ``rows[i]`` is row i of the CSR pattern (later parts win)."""
    starts = np.zeros(n, dtype=np.intp)
    counts = np.zeros(n, dtype=np.intp)
    chunks, offset = [], 0
    for rows, P in parts:
        starts[rows] = offset + P.indptr[:-1]
        counts[rows] = np.diff(P.indptr)
        chunks.append(P.indices.astype(np.intp))
        offset += len(P.indices)
    return starts, counts, np.concatenate(chunks)
