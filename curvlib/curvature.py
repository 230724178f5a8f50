"""One entry point for every per-vertex curvature estimator of curvlib."""

import numpy as np

from ._tensor_frames import Curvature
from .check_mesh import MeshError, check_mesh
from ._cotan_kh import cotan_kh
from ._areas import AREA_KINDS, check_area

__all__ = ["curvature", "Curvature", "METHODS", "AREA_KINDS"]

#: Every method :func:`curvature` knows, cheapest first.
METHODS = ("cotan", "dihedral", "taubin", "rusinkiewicz", "quadric", "normal_cycle", "corrected", "jet")


def _from_hk(V, F, method, area="mixed"):
    from .principal_curvatures_from_hk import principal_curvatures_from_hk

    # gaussian_curvature and mean_curvature in one pass over the faces (V, F checked by curvature())
    K, H = cotan_kh(V, F, check_area(area), h=method)
    k = principal_curvatures_from_hk(H, K)   # K and H are NaN at unreferenced vertices, so kmin and kmax too
    nan = np.full((len(V), 3), np.nan)
    return Curvature(K, H, k.kmin, k.kmax, nan, nan.copy())


def _dispatch():
    from .corrected_curvature import corrected_curvature
    from .jet_curvature import jet_curvature
    from .normal_cycle_curvature import normal_cycle_curvature
    from .quadric_curvature import quadric_curvature
    from .rusinkiewicz_curvature import rusinkiewicz_curvature
    from .taubin_curvature import taubin_curvature

    return {
        "cotan": (lambda V, F, **o: _from_hk(V, F, "cotan", **o), ("area",)),
        "dihedral": (lambda V, F, **o: _from_hk(V, F, "dihedral", **o), ("area",)),
        "taubin": (taubin_curvature, ()),
        "rusinkiewicz": (rusinkiewicz_curvature, ("normals", "area")),
        "quadric": (quadric_curvature, ("rings", "normals", "radius", "interpolate")),
        "normal_cycle": (normal_cycle_curvature, ("rings", "radius")),
        "corrected": (corrected_curvature, ("rings", "normals", "hk", "radius")),
        "jet": (jet_curvature, ("rings", "degree", "normals", "radius", "interpolate")),
    }


def curvature(V, F=None, method="rusinkiewicz", **options):
    """Pointwise curvature at every vertex: ``K, H, kmin, kmax, dmin, dmax``.

    curvlib's convention throughout: outward (right-hand) face normals,
    shape operator ``dn``, so a sphere of radius R gives
    ``kmin = kmax = H = 1/R`` and ``K = 1/R^2``; ``kmin <= kmax`` by value;
    ``H = (kmin + kmax) / 2``; flipping the faces negates H, kmin, kmax and
    swaps kmin with kmax (K does not change). Directions are unit, tangent
    to the method's vertex normal and orthogonal; at umbilics (e.g. a
    sphere) they are an arbitrary orthonormal tangent pair.

    ======================  =======================================  ===============================
    method                  what                                     options (default)
    ======================  =======================================  ===============================
    ``"cotan"``             H cotan (Prop. 5.7), K angle defect,     ``area`` ("mixed")
                            kmin, kmax = H -/+ sqrt(H^2 - K)
    ``"dihedral"``          as "cotan" with the edge (dihedral) H    ``area`` ("mixed")
    ``"taubin"``            Taubin 1995 (§5.7.1)                     none
    ``"rusinkiewicz"``      Rusinkiewicz 2004 (§5.7.1), default      ``normals`` (Max), ``area``
                                                                     ("mixed")
    ``"quadric"``           height-function fit over k-rings         ``rings`` (2), ``normals``
                            (or a ball: ``radius``)                  (angle-weighted), ``radius``,
                                                                     ``interpolate`` (True)
    ``"normal_cycle"``      Cohen-Steiner & Morvan 2003 tensor       ``rings`` (2), ``radius``
                            over k-rings (or a ball: ``radius``)
    ``"corrected"``         corrected curvature measures (2020)      ``rings`` (1), ``normals``
                            over ring stars (or a ball: ``radius``)  (Max), ``hk`` ("tensor"
                                                                     or "measures"), ``radius``
    ``"jet"``               osculating-jet fit (Cazals & Pouget      ``rings`` (2), ``degree`` (3),
                            2003) over k-rings; degree 2 is          ``normals`` (angle-weighted),
                            "quadric"                                ``radius``, ``interpolate``
                                                                     (True)
    ======================  =======================================  ===============================

    Parameters
    ----------
    V : (n, 3) float array, or a mesh object
        Vertex positions; or, with `F` omitted, anything :func:`as_mesh`
        takes (a ``trimesh.Trimesh``, a ``pyvista.PolyData``, a ``(V, F)``
        pair, a file path).
    F : (m, 3) int array, optional
        Triangles, consistently oriented (omitted when `V` is a mesh
        object; ``curvature(mesh, "cotan")`` also works).
    method : str, optional
        One of :data:`METHODS`; default ``"rusinkiewicz"``.
    **options
        Passed to the estimator; see the table.

    Returns
    -------
    Curvature
        Named tuple ``(K, H, kmin, kmax, dmin, dmax)``: four (n,) and two
        (n, 3) float arrays, one row per input vertex.

    Raises
    ------
    MeshError
        For an unknown method or option (the message lists the valid ones),
        invalid meshes (:func:`check_mesh`) and what the estimator raises.

    See Also
    --------
    taubin_curvature, rusinkiewicz_curvature, quadric_curvature,
    normal_cycle_curvature, corrected_curvature, jet_curvature, mean_curvature,
    gaussian_curvature, principal_curvatures_from_hk

    Notes
    -----
    One result, one rule: every method returns ``H = (kmin + kmax) / 2``
    and, for the tensor methods (all but "cotan" and "dihedral"),
    ``K = kmin kmax``, both from the tensor's principal values ("corrected"
    too, by default; its option ``hk="measures"`` instead puts the scalar
    measures ``mu1 / (2 mu0)`` and ``mu2 / mu0`` in H and K, the documented
    exception). "cotan" and "dihedral" keep the angle-defect K (it sums to
    ``2 pi chi`` exactly) and derive ``kmin, kmax = H -/+ sqrt(H^2 - K)``,
    so ``K = kmin kmax`` wherever ``H^2 >= K``; where the two estimates give
    ``H^2 < K`` (near umbilics, e.g. on a sphere) the root is clamped to 0,
    ``kmin = kmax = H`` and ``kmin kmax = H^2 < K``.

    ``radius`` (a length in the mesh's unit) replaces ``rings`` for the
    methods that fit or integrate over a neighbourhood ("quadric", "jet",
    "normal_cycle", "corrected"): a Euclidean ball, as trimesh's ball measures and
    PyMeshLab's scale-dependent fits use; give one of the two. "taubin" and
    "rusinkiewicz" take neither: they are one-ring formulas by construction
    (Taubin weights each edge by the areas of its two faces, Rusinkiewicz
    each face by the vertex's corner area), and a wider version of either
    is a different estimator. "quadric" and "jet" also take
    ``interpolate`` (default True: the fit passes through the vertex;
    False: least squares with a constant term, more accurate on noisy
    meshes).

    ``area`` takes the same values wherever it is an option
    (:data:`AREA_KINDS`: "mixed", "barycentric", "circumcentric",
    "voronoi"; aliases such as "meyer" are mapped): the dual cell that
    divides the integrated K and H ("cotan", "dihedral"), or the corner
    areas that weight the face tensors ("rusinkiewicz"). See each estimator's
    docstring for boundary behaviour; in short, boundary vertices get a
    one-sided estimate (0 for K with "cotan" / "dihedral", as
    :func:`gaussian_curvature`).

    NaN appears only where documented: the directions of "cotan" and
    "dihedral" (these methods give none: all NaN), and for the tensor methods
    every output at vertices without an estimate (unreferenced vertices,
    vertices all of whose faces are degenerate, vertices whose vertex
    normal is undefined because the normals of their faces cancel, e.g. two
    faces back to back or a pinch between oppositely oriented parts;
    "rusinkiewicz" also where all faces are slivers too thin for its
    per-face fit; "quadric" also where the fit is singular or has too few
    points, e.g. in components of fewer than 8 vertices, and "jet" where
    even the quadric it falls back to is). Every method gives NaN in K, H,
    kmin and kmax at unreferenced vertices (vertices no face uses: there is
    no surface there to estimate). "cotan" and "dihedral" raise where a
    vertex's dual cell has zero area (all its faces degenerate) or where the
    faces are inconsistently oriented.

    Examples
    --------
    >>> import numpy as np, curvlib
    >>> s = curvlib.shapes.icosphere(3, radius=2.0)
    >>> c = curvlib.curvature(s.V, s.F)
    >>> bool(np.allclose(c.kmin, 0.5) and np.allclose(c.K, 0.25))
    True
    >>> c = curvlib.curvature(s.V, s.F, method="quadric", rings=3)
    >>> bool(np.allclose(c.H, 0.5, rtol=0.05))
    True
    >>> import trimesh                                  # a trimesh (or pyvista) object directly
    >>> c = curvlib.curvature(trimesh.Trimesh(s.V, s.F, process=False), "cotan")
    >>> bool(np.allclose(c.H, 0.5, rtol=1e-3))
    True
    >>> curvlib.curvature(s.V, s.F, method="taubin", rings=2)
    Traceback (most recent call last):
    ...
    curvlib.check_mesh.MeshError: method 'taubin' takes no options; got rings
    """
    if F is None or isinstance(F, str):
        from ._mesh_objects import mesh_arrays

        if isinstance(F, str):    # curvature(mesh, "cotan")
            method = F
        V, F = mesh_arrays(V)   # checked below, or by the method's function
    table = _dispatch()
    if method not in table:
        raise MeshError(f"unknown curvature method {method!r}; choose one of {', '.join(METHODS)}")
    fn, allowed = table[method]
    unknown = sorted(set(options) - set(allowed))
    if unknown:
        if allowed:
            raise MeshError(f"method {method!r} does not take option(s) {', '.join(unknown)}; "
                            f"its options are {', '.join(allowed)}")
        raise MeshError(f"method {method!r} takes no options; got {', '.join(unknown)}")
    from ._mesh_warning import warn_if_soup

    warn_if_soup(V, F)   # a MeshWarning for a triangle soup; constant time unless len(V) > len(F)
    if method in ("cotan", "dihedral"):
        V, F = check_mesh(V, F)
    # the tensor estimators validate the mesh (and their options) themselves: checking it here too
    # would cost a second pass (about 37 ms at a million faces)
    return fn(V, F, **options)
