"""Accuracy, convergence and speed of curvlib's curvature estimators against the peers.

Run by hand (not in CI), from the repository root::

    .venv/bin/pip install -r benchmarks/requirements.txt     # the peers (optional)
    .venv/bin/python benchmarks/curvature_benchmark.py        # full run, a few minutes (measured 2 min on 2 cores)
    .venv/bin/python benchmarks/curvature_benchmark.py --quick

It writes ``benchmarks/results.md`` (Markdown tables that a book page
includes) and ``benchmarks/results.json`` (every raw number), and prints
progress. Peers that are not installed are skipped and reported as such.

What is measured
----------------
* Accuracy: RMS and max error of K, H, kmin, kmax against the exact values
  of the smooth surface at the vertices, *relative to the largest |k| of the
  surface* (``s = max |kmin|, |kmax|`` over the mesh; K relative to s^2), on
  the sphere, an ellipsoid, a torus, two saddles (hyperbolic paraboloid,
  monkey saddle) and a catenoid, each clean, tangentially jittered
  (``jitter=0.2`` grid spacings) and normally noisy (``noise=0.05`` mean edge
  lengths), all from :func:`curvlib.shapes.sample`. Surfaces with boundary:
  "interior" are the vertices more than 2 rings from the boundary,
  "near-boundary" the others.
* Convergence order: least-squares slope of log(RMS error) against
  log(mean edge length) over the resolutions (interior vertices).
* Speed: wall time (min over repeats, the machine is shared) at about 100k
  and 1M faces (torus grids), every method and peer in the same run.

Peers, and how each is brought to curvlib's convention (outward normals,
sphere positive, ``H = (kmin + kmax) / 2``, ``kmin <= kmax`` by value). The
sign of every peer is *checked on a sphere in this script* (``sign_checks``
in the JSON, and the table in results.md), not assumed:

* libigl ``gaussian_curvature``: the integrated angle defect, divided by the
  mixed (``MASSMATRIX_TYPE_VORONOI``, Meyer et al.) area of ``massmatrix``;
  libigl does not zero boundary vertices (it gives 2 pi - sum there).
* libigl mean curvature, the tutorial's ``HN = -M^-1 L V``: a vector equal to
  ``2 H n`` (not ``H n``), so ``H = |HN| / 2`` with the sign of ``HN . n``
  (n from ``per_vertex_normals``).
* libigl ``principal_curvature`` (quadric fit, default 5-ring): returns
  (PD1, PD2, PV1, PV2) = (max direction, min direction, max value, min
  value); the values are re-sorted so that kmin <= kmax by value, with the
  sign found on the sphere. Also with ``radius=5, useKring=False``: the
  vertices within 5 mean edge lengths (libigl scales its radius by the
  mean edge length), reached through edges.
* trimesh ``discrete_gaussian_curvature_measure`` /
  ``discrete_mean_curvature_measure``: integrals of K and H over the ball of
  radius r (here ``r = 2 h``, h the mean edge length) around each point, so
  they are divided by the ball's area ``pi r^2`` (the area of a flat disc;
  the error of that O(r^2 K) is part of trimesh's error here). trimesh
  queries the ball point by point, so it is evaluated on a fixed random
  subset of at most 1000 vertices (errors over that subset).
* PyVista / VTK ``curvature("gaussian" / "mean" / "minimum" / "maximum")``:
  pointwise already (VTK divides the defect by a third of the adjacent
  area); min/max are ``H -/+ sqrt(H^2 - K)`` as in "cotan".
* PyMeshLab ``compute_scalar_by_discrete_curvature_per_vertex`` (Meyer et
  al.'s discrete operators, "Mean"/"Gaussian Curvature") and
  ``compute_curvature_principal_directions_per_vertex`` (methods "Quadric
  Fitting", VCG's default; its "Taubin approximation" gives 0 and "Normal Cycles" an unnormalised value on a sphere), "Min"/"Max
  Curvature", ``autoclean=False`` so the vertex order is kept); pointwise.
  Also with method "Scale Dependent Quadric Fitting" at its default
  ``scale`` of 10 % (of the bounding-box diagonal): an unweighted quadric
  fit to the vertices closer than that to each vertex, the peer that is
  best on noisy meshes.

Neighbourhoods of the same size. Where a peer fits over a metric ball,
curvlib's fits run with ``radius=`` set to the same length on the same mesh
(``radius=5h``, h the mean edge length, for libigl's ball; ``radius=10%
bbox`` for PyMeshLab's), and the report sets them side by side. On the
noisy meshes the quadric and jet fits over each ball also run with
``interpolate=False`` (least squares with a constant term, as
PyMeshLab's fit, so the fitted surface need not pass through the noisy
vertex).
"""

import argparse
import json
import os
import platform
import subprocess
import sys
import time
import warnings

import numpy as np
import scipy.sparse as sp

HERE = os.path.dirname(os.path.abspath(__file__))
sys.path.insert(0, os.path.dirname(HERE))

import curvlib  # noqa: E402
from curvlib.shapes import sample, torus  # noqa: E402
from curvlib.smooth import catalogue  # noqa: E402

QUANTITIES = ("K", "H", "kmin", "kmax")
TIE = 0.01   # "at least as accurate": within 1% (curvlib's 2-ring quadric and PyMeshLab's agree to 3 digits)


def log(*args):
    print(*args, flush=True)


# --------------------------------------------------------------------------- surfaces

def surfaces():
    D = catalogue.DOMAINS
    return {
        "sphere": (catalogue.sphere(1), *D["sphere"]),
        "ellipsoid": (catalogue.ellipsoid(1, sp_rat(3, 4), sp_rat(1, 2)), *D["ellipsoid"]),
        "torus": (catalogue.torus(2, 1), *D["torus"]),
        "hyperbolic_paraboloid": (catalogue.hyperbolic_paraboloid(1, 1), *D["hyperbolic_paraboloid"]),
        "monkey_saddle": (catalogue.monkey_saddle(), *D["monkey_saddle"]),
        "catenoid": (catalogue.catenoid(1), *D["catenoid"]),
    }


def sp_rat(p, q):
    import sympy
    return sympy.Rational(p, q)


VARIANTS = {"clean": {}, "jitter": {"jitter": 0.2}, "noise": {"noise": 0.05}}


def near_boundary(F, n, rings=2):
    """Vertices within `rings` rings of the boundary (boolean (n,))."""
    b = curvlib.boundary_vertices(F, n)
    if not b.any():
        return b
    i = np.concatenate([F[:, 0], F[:, 1], F[:, 2]])
    j = np.concatenate([F[:, 1], F[:, 2], F[:, 0]])
    A = sp.csr_matrix((np.ones(2 * len(i)), (np.concatenate([i, j]), np.concatenate([j, i]))), shape=(n, n))
    x = b.astype(float)
    for _ in range(rings):
        x = x + A @ x
    return x > 0


# --------------------------------------------------------------------------- estimators

def from_hk(K, H):
    d = np.sqrt(np.maximum(H * H - K, 0.0))
    return {"K": K, "H": H, "kmin": H - d, "kmax": H + d}


def from_k(k1, k2, sign=1.0):
    k1, k2 = sign * np.asarray(k1, float), sign * np.asarray(k2, float)
    kmin, kmax = np.minimum(k1, k2), np.maximum(k1, k2)
    return {"K": kmin * kmax, "H": 0.5 * (kmin + kmax), "kmin": kmin, "kmax": kmax}


FUSED = "curvlib K + H (curvature(method='cotan'), one call)"
K_ALONE, H_ALONE = "curvlib gaussian_curvature alone", "curvlib mean_curvature alone"
PV_K, PV_H = "PyVista curvature('gaussian') alone", "PyVista curvature('mean') alone"


def curvlib_method(method, **options):
    def run(V, F, ctx):
        c = curvlib.curvature(V, F, method=method, **options)
        return {q: getattr(c, q) for q in QUANTITIES}
    return run


def curvlib_kh(V, F, ctx):
    """The cheap pair, as a user calls it: angle-defect K and cotan H, mixed areas."""
    return from_hk(curvlib.gaussian_curvature(V, F), curvlib.mean_curvature(V, F))


class Peers:
    """The peers that import here, with their versions, and their sign found on a sphere."""

    def __init__(self):
        self.available, self.missing, self.versions, self.sign = {}, {}, {}, {}
        self.how = {}
        try:
            import igl
            self.igl = igl
            self.versions["libigl"] = _version("libigl")
            self.available["libigl mixed K, -M^-1 L V"] = self.igl_kh
            self.how["libigl mixed K, -M^-1 L V"] = ("K = gaussian_curvature / massmatrix(VORONOI); "
                                                    "H = sign(HN . n) |HN| / 2, HN = -M^-1 L V (= 2 H n)")
            self.available["libigl principal_curvature"] = self.igl_principal
            self.how["libigl principal_curvature"] = "(PV1, PV2) = (max, min) re-sorted by value, times the sphere sign"
            self.available[IGL_BALL_NAME] = self.igl_principal_ball
            self.how[IGL_BALL_NAME] = ("principal_curvature(radius=5, useKring=False): ball of 5 mean edge lengths; "
                                       "(PV1, PV2) re-sorted by value, times the sphere sign")
        except Exception as err:  # pragma: no cover - depends on the machine
            self.missing["libigl"] = repr(err)
        try:
            import trimesh
            self.trimesh = trimesh
            self.versions["trimesh"] = trimesh.__version__
            self.available["trimesh ball measures"] = self.trimesh_ball
            self.how["trimesh ball measures"] = ("K, H = discrete_*_curvature_measure(r = 2h) / (pi r^2), "
                                                 "times the sphere sign; 1000 random vertices")
        except Exception as err:  # pragma: no cover
            self.missing["trimesh"] = repr(err)
        try:
            import pyvista
            self.pv = pyvista
            self.versions["pyvista"] = pyvista.__version__
            self.versions["vtk"] = _version("vtk")
            self.available["PyVista/VTK curvature"] = self.pyvista_all
            self.how["PyVista/VTK curvature"] = ("curvature('gaussian'/'mean'/'minimum'/'maximum'), pointwise, "
                                                 "times the sphere sign")
        except Exception as err:  # pragma: no cover
            self.missing["pyvista"] = repr(err)
        try:
            import pymeshlab
            self.pml = pymeshlab
            self.versions["pymeshlab"] = _version("pymeshlab")
            self.available["PyMeshLab discrete (Meyer)"] = self.pml_discrete
            self.how["PyMeshLab discrete (Meyer)"] = ("compute_scalar_by_discrete_curvature_per_vertex "
                                                      "Gaussian/Mean, pointwise, times the sphere sign")
            for m in ("Quadric Fitting", "Scale Dependent Quadric Fitting"):
                key = f"PyMeshLab {m}"
                self.available[key] = (lambda V, F, ctx, m=m: self.pml_principal(V, F, ctx, m))
                scale = f", scale={PML_SCALE:g}% of the bbox diagonal (its default)" if m.startswith("Scale") else ""
                self.how[key] = (f"compute_curvature_principal_directions_per_vertex('{m}'{scale}), "
                                 "Min/Max Curvature re-sorted by value (its 'Min' is the larger), times the sphere sign")
        except Exception as err:  # pragma: no cover
            self.missing["pymeshlab"] = repr(err)

    # --- the peers, raw (before the sign found on the sphere)
    def igl_kh(self, V, F, ctx, split=False):
        igl = self.igl
        t0 = time.perf_counter()
        M = igl.massmatrix(V, F, igl.MASSMATRIX_TYPE_VORONOI).diagonal()
        K = igl.gaussian_curvature(V, F) / M
        t1 = time.perf_counter()
        L = igl.cotmatrix(V, F)
        HN = -(L @ V) / M[:, None]
        N = igl.per_vertex_normals(V, F)
        H = 0.5 * np.linalg.norm(HN, axis=1) * np.sign(np.einsum("ij,ij->i", HN, N))
        t2 = time.perf_counter()
        out = from_hk(K, H)
        if split:
            out["_HN"] = HN
            out["_times"] = (t1 - t0, t2 - t1)
        return out

    def igl_principal(self, V, F, ctx):
        _, _, pv1, pv2, _ = self.igl.principal_curvature(V, F)
        return from_k(pv1, pv2, self.sign.get("libigl principal_curvature", 1.0))

    def igl_principal_ball(self, V, F, ctx):
        _, _, pv1, pv2, _ = self.igl.principal_curvature(V, F, radius=int(IGL_BALL), useKring=False)
        return from_k(pv1, pv2, self.sign.get(IGL_BALL_NAME, 1.0))

    def trimesh_ball(self, V, F, ctx):
        tm = self.trimesh.Trimesh(V, F, process=False)
        h = ctx["h"]
        r = 2.0 * h
        idx = ctx["subset"]
        with warnings.catch_warnings():
            warnings.simplefilter("ignore")
            Kb = self.trimesh.curvature.discrete_gaussian_curvature_measure(tm, V[idx], r)
            Hb = self.trimesh.curvature.discrete_mean_curvature_measure(tm, V[idx], r)
        s = self.sign.get("trimesh ball measures", 1.0)
        K = np.full(len(V), np.nan)
        H = np.full(len(V), np.nan)
        K[idx] = Kb / (np.pi * r * r)
        H[idx] = s * Hb / (np.pi * r * r)
        return from_hk(K, H)

    def _polydata(self, V, F):
        return self.pv.PolyData.from_regular_faces(V, F)

    def pyvista_kh(self, V, F, ctx=None):
        m = self._polydata(V, F)
        s = self.sign.get("PyVista/VTK curvature", 1.0)
        return m.curvature("gaussian"), s * m.curvature("mean")

    def pyvista_all(self, V, F, ctx):
        m = self._polydata(V, F)
        s = self.sign.get("PyVista/VTK curvature", 1.0)
        K, H = m.curvature("gaussian"), s * m.curvature("mean")
        k1, k2 = s * m.curvature("minimum"), s * m.curvature("maximum")
        kmin, kmax = np.minimum(k1, k2), np.maximum(k1, k2)
        return {"K": K, "H": H, "kmin": kmin, "kmax": kmax}

    def _meshset(self, V, F):
        ms = self.pml.MeshSet()
        ms.add_mesh(self.pml.Mesh(V, F))
        return ms

    def pml_discrete(self, V, F, ctx):
        ms = self._meshset(V, F)
        s = self.sign.get("PyMeshLab discrete (Meyer)", 1.0)
        ms.compute_scalar_by_discrete_curvature_per_vertex(curvaturetype="Gaussian Curvature")
        K = ms.current_mesh().vertex_scalar_array().copy()
        ms.compute_scalar_by_discrete_curvature_per_vertex(curvaturetype="Mean Curvature")
        H = s * ms.current_mesh().vertex_scalar_array().copy()
        return from_hk(K, H)

    def pml_principal(self, V, F, ctx, method):
        ms = self._meshset(V, F)
        out = []
        extra = {"scale": self.pml.PercentageValue(PML_SCALE)} if method.startswith("Scale") else {}
        for q in ("Min Curvature", "Max Curvature"):
            with _quiet_stdout():   # the scale-dependent fit prints its mean neighbourhood size from C++
                ms.compute_curvature_principal_directions_per_vertex(method=method, curvcolormethod=q,
                                                                     autoclean=False, **extra)
            out.append(ms.current_mesh().vertex_scalar_array().copy())
        assert len(out[0]) == len(V), "pymeshlab changed the vertex count"
        return from_k(out[0], out[1], self.sign.get(f"PyMeshLab {method}", 1.0))

    def check_signs(self):
        """Run every peer on a sphere of radius 2 (outward normals): the sign that makes H = +1/2."""
        s = curvlib.shapes.icosphere(4, radius=2.0)
        ctx = context(s.V, s.F)
        rows = {}
        for name, fn in list(self.available.items()):
            try:
                r = fn(s.V, s.F, ctx)
            except Exception as err:  # pragma: no cover
                log(f"  {name}: failed on the sphere ({err!r}); skipped")
                self.missing[name] = repr(err)
                del self.available[name]
                continue
            H = np.nanmedian(r["H"])
            K = np.nanmedian(r["K"])
            sign = 1.0 if H > 0 else -1.0
            self.sign[name] = sign * self.sign.get(name, 1.0)
            rows[name] = {"raw_median_H": float(H), "raw_median_K": float(K), "sign_applied": self.sign[name],
                          "expected_H": 0.5, "expected_K": 0.25}
            log(f"  {name}: sphere R=2 raw median H {H:+.4f}, K {K:.4f} -> sign {self.sign[name]:+.0f}")
        return rows


IGL_BALL_NAME = "libigl principal_curvature ball 5h"


class _quiet_stdout:
    """Redirect the process's file descriptor 1 (C++ printf) to /dev/null for a block."""

    def __enter__(self):
        sys.stdout.flush()
        self.saved = os.dup(1)
        self.null = os.open(os.devnull, os.O_WRONLY)
        os.dup2(self.null, 1)

    def __exit__(self, *exc):
        try:   # flush C's stdout buffer while it still points to /dev/null
            import ctypes
            ctypes.CDLL(None).fflush(None)
        except Exception:  # pragma: no cover - no libc to flush
            pass
        os.dup2(self.saved, 1)
        os.close(self.saved)
        os.close(self.null)
        return False


def _version(dist):
    try:
        from importlib.metadata import version
        return version(dist)
    except Exception:
        return "?"


IGL_BALL = 5.0     # libigl principal_curvature(radius=5, useKring=False): a ball of 5 mean edge lengths
PML_SCALE = 10.0   # PyMeshLab's default scale of "Scale Dependent Quadric Fitting": % of the bounding-box diagonal


def context(V, F):
    e = V[F] - V[np.roll(F, -1, axis=1)]
    rng = np.random.default_rng(0)
    n = len(V)
    subset = np.sort(rng.choice(n, size=min(n, 1000), replace=False))
    h = float(np.linalg.norm(e, axis=-1).mean())   # libigl's getAverageEdge: the mean over the faces' sides
    diag = float(np.linalg.norm(V.max(axis=0) - V.min(axis=0)))
    return {"h": h, "subset": subset, "r_igl": IGL_BALL * h, "r_pml": PML_SCALE / 100 * diag}


RADII = {"5h": "r_igl", "10% bbox": "r_pml"}

# contenders measured on some variants only: a ball of a tenth of the bounding box averages noise away, and on
# clean and jittered meshes only adds its O(r^2) bias (both PyMeshLab's fit and curvlib's over the same ball)
# (interpolate=False: the fits with a constant term, which do not pass through the noisy vertex, on the noisy meshes)
APPROX = [f"curvlib {m} radius={which} interpolate=False" for which in ("5h", "10% bbox") for m in ("quadric", "jet")]
ONLY_ON = {name: ("noise",) for name in ["PyMeshLab Scale Dependent Quadric Fitting", "curvlib quadric radius=10% bbox",
                                          "curvlib jet radius=10% bbox", "curvlib jet degree=4 radius=10% bbox"] + APPROX}


def curvlib_radius(method, which, **options):
    """curvlib's fit over the same metric ball as a peer: radius = ctx[RADII[which]] on each mesh."""
    def run(V, F, ctx):
        c = curvlib.curvature(V, F, method=method, radius=ctx[RADII[which]], **options)
        return {q: getattr(c, q) for q in QUANTITIES}
    return run


# --------------------------------------------------------------------------- accuracy

def errors(est, mesh, interior, near):
    scale = float(np.max(np.maximum(np.abs(mesh.kmin), np.abs(mesh.kmax))))
    out = {}
    for q in QUANTITIES:
        s = scale * scale if q == "K" else scale
        e = (np.asarray(est[q], float) - getattr(mesh, q)) / s
        for part, mask in (("interior", interior), ("boundary", near)):
            x = e[mask]
            finite = np.isfinite(x)
            if not mask.any() or not finite.any():
                out[f"{q}_{part}"] = None
                continue
            out[f"{q}_{part}"] = {"rms": float(np.sqrt(np.mean(x[finite] ** 2))), "max": float(np.abs(x[finite]).max()),
                                  "nan": int((~finite).sum())}
    # principal curvatures together
    for part, mask in (("interior", interior), ("boundary", near)):
        ek = np.concatenate([(np.asarray(est[q], float) - getattr(mesh, q))[mask] / scale for q in ("kmin", "kmax")])
        ek = ek[np.isfinite(ek)]
        out[f"k_{part}"] = None if len(ek) == 0 else {"rms": float(np.sqrt(np.mean(ek ** 2))),
                                                        "max": float(np.abs(ek).max())}
    return out


def slope(hs, es):
    hs, es = np.asarray(hs, float), np.asarray(es, float)
    ok = np.isfinite(es) & (es > 0)
    if ok.sum() < 2:
        return None
    return float(np.polyfit(np.log(hs[ok]), np.log(es[ok]), 1)[0])


def accuracy(contenders, resolutions, names=None):
    res = {}
    for sname, (S, domain, periodic) in surfaces().items():
        if names and sname not in names:
            continue
        dom = tuple((float(a), float(b)) for a, b in domain)
        for vname, opts in VARIANTS.items():
            key = f"{sname}/{vname}"
            entry = {"resolutions": [], "h": [], "faces": [], "methods": {}}
            for r in resolutions:
                mesh = sample(S, dom, r, periodic=periodic, seed=1, **opts)
                V, F = mesh.V, mesh.F
                near = near_boundary(F, len(V))
                interior = ~near
                ctx = context(V, F)
                entry["resolutions"].append(r)
                entry["h"].append(ctx["h"])
                entry["faces"].append(len(F))
                for cname, fn in contenders.items():
                    if vname not in ONLY_ON.get(cname, (vname,)):
                        continue
                    try:
                        est = fn(V, F, ctx)
                        e = errors(est, mesh, interior, near)
                    except Exception as err:
                        e = {"error": repr(err)}
                    entry["methods"].setdefault(cname, []).append(e)
            for cname, rows in entry["methods"].items():
                order = {}
                for q in ("K", "H", "k"):
                    es = [(row.get(f"{q}_interior") or {}).get("rms", np.nan) if "error" not in row else np.nan
                          for row in rows]
                    order[q] = slope(entry["h"], es)
                entry.setdefault("order", {})[cname] = order
            res[key] = entry
            log(f"  {key}: {len(entry['methods'])} contenders x {len(resolutions)} resolutions done")
    return res


# --------------------------------------------------------------------------- timing

def best_time(fn, repeats):
    best = np.inf
    out = None
    for _ in range(repeats):
        t0 = time.perf_counter()
        out = fn()
        best = min(best, time.perf_counter() - t0)
    return best, out


def timing(peers, sizes, repeats):
    """Wall times at about 100k and 1M faces (torus grids)."""
    out = {}
    for label, (nu, nv) in sizes.items():
        t = torus(R=1.0, r=0.4, n_major=nu, n_minor=nv)
        V, F = t.V, t.F
        row = {"faces": int(len(F)), "vertices": int(len(V)), "times": {}, "errors": {}}
        log(f"  timing on {t.name}: {len(F)} faces")
        reps = repeats if len(F) < 500_000 else max(2, repeats - 1)
        scale = 1.0 / 0.4

        def rec(name, fn, r=reps, est=None):
            try:
                dt, val = best_time(fn, r)
            except Exception as err:  # pragma: no cover
                row["times"][name] = None
                row["errors"][name] = repr(err)
                log(f"    {name:40s} failed: {err!r}")
                return None
            row["times"][name] = dt
            log(f"    {name:40s} {dt:8.3f} s")
            return val

        # the K + H race, interleaved (curvlib, PyVista, curvlib, ...) so that both see the same load
        def fused():
            c = curvlib.curvature(V, F, method="cotan")
            return c.K, c.H

        race = {FUSED: fused,
                "curvlib K + H (gaussian_curvature + mean_curvature)":
                lambda: (curvlib.gaussian_curvature(V, F), curvlib.mean_curvature(V, F)),
                K_ALONE: lambda: curvlib.gaussian_curvature(V, F),
                H_ALONE: lambda: curvlib.mean_curvature(V, F)}
        if "PyVista/VTK curvature" in peers.available:
            race["PyVista curvature() gaussian + mean"] = lambda: peers.pyvista_kh(V, F)
            # the composable functions against the one PyVista call each (the same mesh object, as a user has it)
            poly = peers._polydata(V, F)
            race[PV_K] = lambda: poly.curvature("gaussian")
            race[PV_H] = lambda: poly.curvature("mean")
        best = {k: np.inf for k in race}
        vals = {}
        for _ in range(max(reps, 5)):
            for k, fn in race.items():
                t0 = time.perf_counter()
                vals[k] = fn()
                best[k] = min(best[k], time.perf_counter() - t0)
        for k, dt in best.items():
            row["times"][k] = dt
            log(f"    {k:40s} {dt:8.3f} s (interleaved, min of {max(reps, 5)})")
        kh = vals[FUSED]
        row["errors"]["curvlib K + H"] = _kh_err(kh, t, scale)
        composable = vals["curvlib K + H (gaussian_curvature + mean_curvature)"]
        if "PyVista curvature() gaussian + mean" in vals:
            row["errors"]["PyVista K + H"] = _kh_err(vals["PyVista curvature() gaussian + mean"], t, scale)
        for m in curvlib.METHODS:
            c = rec(f"curvlib curvature(method='{m}')", lambda m=m: curvlib.curvature(V, F, method=m))
            if c is not None:
                row["errors"][f"curvlib {m}"] = _k_err(c.kmin, c.kmax, t, scale)
        if "PyVista/VTK curvature" in peers.available:
            rec("PyVista curvature() all four", lambda: peers.pyvista_all(V, F, None))
        if "libigl mixed K, -M^-1 L V" in peers.available:
            ig = rec("libigl K (mixed) + H (-M^-1 L V)", lambda: peers.igl_kh(V, F, None, split=True))
            if ig is not None and kh is not None:
                row["igl_match"] = _igl_match(ig, kh, V, F)
                row["igl_match_composable"] = _igl_match(ig, composable, V, F)
                log(f"    curvlib vs libigl mixed-area: {row['igl_match']}")
        if "libigl principal_curvature" in peers.available:
            r1 = 1 if len(F) > 500_000 else reps
            p = rec("libigl principal_curvature (5-ring)", lambda: peers.igl_principal(V, F, None), r=r1)
            if p is not None:
                row["errors"]["libigl principal_curvature"] = _k_err(p["kmin"], p["kmax"], t, scale)
        if "PyMeshLab discrete (Meyer)" in peers.available:
            rec("PyMeshLab discrete K + H", lambda: peers.pml_discrete(V, F, None), r=1)
            if len(F) < 500_000:
                rec("PyMeshLab Quadric Fitting (min + max)",
                    lambda: peers.pml_principal(V, F, None, "Quadric Fitting"), r=1)
        if "trimesh ball measures" in peers.available:
            ctx = context(V, F)
            dt = rec("trimesh ball measures, 1000 vertices", lambda: peers.trimesh_ball(V, F, ctx), r=1)
            if dt is not None and row["times"].get("trimesh ball measures, 1000 vertices"):
                row["times"]["trimesh ball measures, all vertices (extrapolated)"] = \
                    row["times"]["trimesh ball measures, 1000 vertices"] * len(V) / 1000
        if len(F) > 500_000:
            row["stages"] = _stages(V, F)
            log(f"    K + H stages: {row['stages']}")
        out[label] = row
    return out


def _stages(V, F, repeats=5):
    """Where the time of curvlib's K + H (``curvature(method="cotan")``, the fused pass) goes (private helpers)."""
    from curvlib import _cotan_kh
    from curvlib._halfedge import edge_counts as _edge_counts
    n = len(V)
    Vc, Fc = curvlib.check_mesh(V, F)
    VT, FT = np.ascontiguousarray(Vc.T), np.ascontiguousarray(Fc.T)
    rows = {"theta", "area", "normal", "grad"}   # what curvature(method="cotan") sums
    first, S = _cotan_kh.vertex_sums(VT, FT, n, rows, "mixed")
    counts = _edge_counts(Fc)
    K, H = _cotan_kh.finish(Fc, FT, "mixed", first, S, counts)
    st = {
        "check_mesh": lambda: curvlib.check_mesh(V, F),
        "edge topology (boundary, orientation)": lambda: _edge_counts(Fc),
        "face geometry and vertex sums, one thread": lambda: _cotan_kh.vertex_sums(VT, FT, n, rows, "mixed"),
        "final per-vertex arithmetic": lambda: _cotan_kh.finish(Fc, FT, "mixed", first, S, counts),
        "all of the above but check_mesh, two threads (cotan_kh)": lambda: _cotan_kh.cotan_kh(Vc, Fc),
        "principal curvatures from H, K": lambda: curvlib.principal_curvatures_from_hk(H, K),
    }
    return {k: round(best_time(f, repeats)[0], 4) for k, f in st.items()}


def _kh_err(kh, t, scale):
    K, H = kh
    return {"K_rms": float(np.sqrt(np.mean(((K - t.K) / scale**2) ** 2))),
            "H_rms": float(np.sqrt(np.mean(((H - t.H) / scale) ** 2)))}


def _k_err(kmin, kmax, t, scale):
    e = np.concatenate([(kmin - t.kmin) / scale, (kmax - t.kmax) / scale])
    e = e[np.isfinite(e)]
    return {"k_rms": float(np.sqrt(np.mean(e ** 2))), "k_max": float(np.abs(e).max())}


def _igl_match(ig, kh, V, F):
    K, H = kh
    A = curvlib.vertex_areas(V, F)
    HN = curvlib.mean_curvature_normal(V, F) / A[:, None]
    N = curvlib.vertex_normals(V, F, "max")
    H_proj = 0.5 * np.einsum("ij,ij->i", ig["_HN"], N)    # libigl's HN on curvlib's normal
    rel = lambda a, b: float(np.max(np.abs(a - b)) / np.max(np.abs(b)))  # noqa: E731
    return {"K_rel": rel(K, ig["K"]), "HN_vector_rel": rel(HN, ig["_HN"]), "H_on_max_normal_rel": rel(H, H_proj),
            "H_vs_signed_norm_rel": rel(H, ig["H"])}


# --------------------------------------------------------------------------- report

def fmt(x, digits=2):
    if x is None or (isinstance(x, float) and not np.isfinite(x)):
        return "—"
    if x == 0:
        return "0"
    return f"{x:.{digits}e}" if (abs(x) < 1e-2 or abs(x) >= 1e3) else f"{x:.{digits + 1}g}"


def best_of(acc, key, names, q="k"):
    """The contender with the smallest interior RMS error of q at the finest resolution."""
    best, val = None, np.inf
    for c in names:
        rows = acc[key]["methods"].get(c)
        if not rows or "error" in rows[-1] or not rows[-1].get(f"{q}_interior"):
            continue
        v = rows[-1][f"{q}_interior"]["rms"]
        if v < val:
            best, val = c, v
    return best, val


def report(data, path):
    acc, tim, peers = data["accuracy"], data["timing"], data["peers"]
    ours = [c for c in data["contenders"] if c.startswith("curvlib")]
    theirs = [c for c in data["contenders"] if not c.startswith("curvlib")]
    L = []
    w = L.append
    w("# Curvature benchmark: curvlib against its peers\n")
    w(f"Generated by `benchmarks/curvature_benchmark.py` on {data['date']} (commit {commit_stamp(data)}, "
      f"{data['machine']}). Errors are relative to the largest |k| of each surface "
      "(K relative to its square); RMS over the vertices at the finest resolution "
      f"({acc[next(iter(acc))]['faces'][-1]} faces for the torus-like grids); "
      "\"order\" is the fitted slope of log RMS error against log mean edge length over the "
      f"resolutions {data['resolutions']} (grid points per side). Interior = more than 2 rings from the boundary.\n")
    w("## Peers and how they were normalised\n")
    w("| peer | version | normalisation to curvlib's convention | raw H on a sphere R=2 (expect +0.5) | sign applied |")
    w("| --- | --- | --- | --- | --- |")
    for name in theirs:
        sc = peers["sign_checks"].get(name, {})
        pkg = name.split()[0].lower().replace("pyvista/vtk", "pyvista")
        ver = peers["versions"].get({"pyvista": "pyvista"}.get(pkg, pkg), "")
        w(f"| {name} | {ver} | {peers['how'].get(name, '')} | {fmt(sc.get('raw_median_H'), 3)} | "
          f"{'+1' if sc.get('sign_applied', 1) > 0 else '-1'} |")
    for name, why in peers["missing"].items():
        w(f"| {name} | not installed | skipped: {why} | | |")
    w("")
    w("## Summary: principal curvatures, interior RMS error at the finest resolution (order)\n")
    few = [c for c in data["contenders"] if c in ONLY_ON]
    if few:
        w(f"Measured on the {', '.join(sorted({v for c in few for v in ONLY_ON[c]}))} meshes only (\"—\" elsewhere): "
          f"{', '.join(few)}; a ball of a tenth of the bounding box averages noise away and on clean or jittered "
          "meshes only adds the bias of its size, and the fits with a constant term (`interpolate=False`) are the "
          "option for noisy meshes (on clean ones they converge at the default's order, "
          "`tests/test_quadric_curvature.py`).\n")
    keys = list(acc)
    surf = sorted({k.split("/")[0] for k in keys}, key=lambda s: keys.index(f"{s}/clean"))
    for vname in VARIANTS:
        w(f"### {vname}\n")
        w("| method | " + " | ".join(surf) + " |")
        w("| --- |" + " --- |" * len(surf))
        for c in data["contenders"]:
            cells = []
            for s in surf:
                rows = acc[f"{s}/{vname}"]["methods"].get(c, [])
                last = rows[-1] if rows else {}
                v = (last.get("k_interior") or {}).get("rms") if "error" not in last else None
                o = acc[f"{s}/{vname}"]["order"].get(c, {}).get("k")
                cells.append(f"{fmt(v)} ({fmt(o, 1)})" if v is not None else "—")
            w(f"| {c} | " + " | ".join(cells) + " |")
        w("")
    w("## Best curvlib method against the best peer (interior RMS of kmin, kmax; H; K)\n")
    w("\"yes\" also for a tie within 1%.\n")
    w("| surface / variant | best curvlib (k) | best peer (k) | k: curvlib <= peer | best curvlib H | best peer H "
      "| best curvlib K | best peer K |")
    w("| --- | --- | --- | --- | --- | --- | --- | --- |")
    verdict = True
    for key in keys:
        cells = [key]
        for q in ("k", "H", "K"):
            bo, vo = best_of(acc, key, ours, q)
            bt, vt = best_of(acc, key, theirs, q)
            if q == "k":
                ok = vo <= vt * (1 + TIE)
                verdict &= ok
                cells += [f"{bo} {fmt(vo)}", f"{bt} {fmt(vt)}", "yes" if ok else "**no**"]
            else:
                cells += [f"{bo} {fmt(vo)}", f"{bt} {fmt(vt)}"]
        w("| " + " | ".join(cells) + " |")
    data["verdicts"]["best_curvlib_at_least_best_peer_k"] = bool(verdict)
    for vname in VARIANTS:
        cells = [k for k in keys if k.endswith(f"/{vname}")]
        data["verdicts"][f"best_curvlib_at_least_best_peer_k ({vname})"] = bool(all(
            best_of(acc, k, ours)[1] <= best_of(acc, k, theirs)[1] * (1 + TIE) for k in cells))
    w("")
    same_neighbourhood(data, acc, keys, w)
    w("## Convergence on jittered meshes (fitted order of the interior RMS error)\n")
    w("| method | " + " | ".join(f"{s} k / H" for s in surf) + " |")
    w("| --- |" + " --- |" * len(surf))
    keeps = {}
    for c in data["contenders"]:
        cells = []
        for s in surf:
            o = acc[f"{s}/jitter"]["order"].get(c, {})
            cells.append(f"{fmt(o.get('k'), 1)} / {fmt(o.get('H'), 1)}")
            keeps.setdefault(c, []).append(o.get("k") or -np.inf)
        w(f"| {c} | " + " | ".join(cells) + " |")
    conv = [c for c in ours if min(keeps.get(c, [-np.inf])) >= 1.0]
    data["verdicts"]["curvlib_methods_order_ge_1_on_jitter"] = conv
    w(f"\ncurvlib methods with order >= 1 in k on every jittered surface: {', '.join(conv) or 'none'}.\n")
    w("## Wall time (seconds, min over repeats; torus grids)\n")
    labels = list(tim)
    names = []
    for lab in labels:
        for n in tim[lab]["times"]:
            if n not in names:
                names.append(n)
    w("| what | " + " | ".join(f"{lab} ({tim[lab]['faces']} faces)" for lab in labels) + " |")
    w("| --- |" + " --- |" * len(labels))
    for n in names:
        w(f"| {n} | " + " | ".join(fmt(tim[lab]["times"].get(n), 2) for lab in labels) + " |")
    w("")
    for lab in labels:
        if "igl_match" in tim[lab]:
            m = tim[lab]["igl_match"]
            w(f"curvlib (`curvature(method='cotan')`) against libigl's mixed-area results at {lab}: "
              f"K {fmt(m['K_rel'])}, mean curvature normal "
              f"vector HN {fmt(m['HN_vector_rel'])}, H = HN.n/2 on the same (Max) normal {fmt(m['H_on_max_normal_rel'])} "
              f"(relative max differences); libigl's signed |HN|/2 differs by {fmt(m['H_vs_signed_norm_rel'])} because "
              "|HN| includes the tangential part of the discrete HN that curvlib's projection on the normal drops.\n")
            mc = tim[lab].get("igl_match_composable")
            if mc:
                w(f"The composable `gaussian_curvature` and `mean_curvature` against libigl at {lab}: "
                  f"K {fmt(mc['K_rel'])}, H on the Max normal {fmt(mc['H_on_max_normal_rel'])}.\n")
    w("Accuracy at the timing sizes (torus, relative to 1/r):\n")
    w("| what | " + " | ".join(labels) + " |")
    w("| --- |" + " --- |" * len(labels))
    en = []
    for lab in labels:
        for n in tim[lab]["errors"]:
            if n not in en:
                en.append(n)
    for n in en:
        w(f"| {n} | " + " | ".join(", ".join(f"{k} {fmt(v)}" for k, v in (tim[lab]["errors"].get(n) or {}).items())
                                    if isinstance(tim[lab]["errors"].get(n), dict) else str(tim[lab]["errors"].get(n, "—"))
                                    for lab in labels) + " |")
    w("")
    for lab in labels:
        if "stages" in tim[lab]:
            w(f"Where the time of curvlib's K + H (`curvature(method='cotan')`, one fused pass) goes at {lab} "
              "(seconds, min of 5; the two-thread line overlaps the edge topology with the two halves of the face "
              "geometry):\n")
            w("| stage | s |")
            w("| --- | --- |")
            for k, v in tim[lab]["stages"].items():
                w(f"| {k} | {fmt(v)} |")
            w("")
    w("## Targets\n")
    for k, v in data["verdicts"].items():
        w(f"- `{k}`: {v}")
    w("")
    big = tim.get("1M", {}).get("times", {})
    fused, two = big.get(FUSED), big.get("curvlib K + H (gaussian_curvature + mean_curvature)")
    slower = f" (here {two / fused:.1f} times as long as the fused call)" if fused and two else ""
    w("Notes on the targets. Timings come from a 2-core machine shared with other jobs: every number is the "
      "minimum over repeats, and the K + H race is interleaved so that curvlib and PyVista see the same load; "
      "ratios within one run are meaningful, absolute values are not. curvlib's K + H (`curvature(method="
      "'cotan')`) is one fused numpy pass over the faces in cache-sized blocks, summed into the vertices block "
      "by block, with the edge topology (boundary, orientation) built at the same time in a second thread; the "
      "stage table shows its parts on one thread. VTK's filter is single-threaded compiled code, one pass per "
      "quantity. The composable `gaussian_curvature` and `mean_curvature` call the same kernel for the rows "
      f"they need (K without the normals and gradient, H without the angles); the two calls together{slower} "
      "repeat the checks and the shared geometry that the one fused call computes once. On clean regular grids (the saddles "
      "and the catenoid) VTK's pointwise values, K over a third of the adjacent area and H as the average over a "
      "vertex's edges of 3 l theta / (A_f + A_g), beat curvlib's mixed-area cotan and dihedral values by a "
      "constant factor (all second order); curvlib's barycentric-area variants reproduce VTK's K exactly. The "
      "osculating jets converge faster than every one-ring formula: the quartic jet (`jet degree=4`) has the "
      "smallest kmin/kmax error on every clean and jittered surface here but the sphere (where Rusinkiewicz's "
      "fit and the corrected measures are exact to rounding), and the cubic jet, like the quadric, keeps "
      "converging on jittered meshes. With noise (the fits over a ball with `interpolate=False` are not "
      "pinned to the noisy vertex): "
      f"{_noise_winners(acc, keys, ours)}.\n")
    kept = carried_over(data)
    if kept:
        w("## Measured in earlier runs\n")
        w("This file was written by a run at the commit above that skipped some parts (`--merge`, "
          "`--only`, `--no-timing`); these were kept from the earlier runs that measured them:\n")
        w("| commit | date | parts |")
        w("| --- | --- | --- |")
        for (sha, date), parts in kept.items():
            w(f"| `{sha}` | {date} | {'; '.join(parts)} |")
        w("")
    # the long per-surface tables come last, so that a page can include everything above them
    w("## Details per surface and variant (finest resolution; near-bnd = within 2 rings of the boundary)\n")
    for key in keys:
        e = acc[key]
        w(f"### {key} ({e['faces'][-1]} faces)\n")
        w("| method | H rms | H max | K rms | K max | k rms | k max | near-bnd k rms | order H | order K | order k |")
        w("| --- |" + " --- |" * 10)
        for c in data["contenders"]:
            rows = e["methods"].get(c, [])
            if not rows:
                w(f"| {c} | not run on this variant |" + " |" * 9)
                continue
            last = rows[-1]
            if "error" in last:
                w(f"| {c} | failed: {last['error'][:60]} |" + " |" * 9)
                continue
            g = lambda q, s: (last.get(q) or {}).get(s)  # noqa: E731
            o = e["order"].get(c, {})
            w(f"| {c} | {fmt(g('H_interior', 'rms'))} | {fmt(g('H_interior', 'max'))} | {fmt(g('K_interior', 'rms'))} | "
              f"{fmt(g('K_interior', 'max'))} | {fmt(g('k_interior', 'rms'))} | {fmt(g('k_interior', 'max'))} | "
              f"{fmt(g('k_boundary', 'rms'))} | {fmt(o.get('H'), 1)} | {fmt(o.get('K'), 1)} | {fmt(o.get('k'), 1)} |")
        w("")
    with open(path, "w") as fh:
        fh.write("\n".join(L))


# the peers that fit over a neighbourhood of a given size, and curvlib's fits over the same one
SAME_NEIGHBOURHOOD = {
    "libigl principal_curvature": ("5-ring", ["curvlib quadric rings=5"]),
    IGL_BALL_NAME: ("ball of 5 mean edge lengths", ["curvlib quadric radius=5h", "curvlib jet radius=5h",
                                                    "curvlib quadric radius=5h interpolate=False",
                                                    "curvlib jet radius=5h interpolate=False"]),
    "PyMeshLab Scale Dependent Quadric Fitting": (
        "ball of 10% of the bbox diagonal",
        ["curvlib quadric radius=10% bbox", "curvlib jet radius=10% bbox", "curvlib jet degree=4 radius=10% bbox",
         "curvlib quadric radius=10% bbox interpolate=False", "curvlib jet radius=10% bbox interpolate=False"]),
}


def same_neighbourhood(data, acc, keys, w):
    """Each neighbourhood-fitting peer against curvlib's fits over the same neighbourhood, on the noisy meshes."""
    pairs = {p: v for p, v in SAME_NEIGHBOURHOOD.items() if p in data["contenders"]}
    if not pairs:
        return
    noisy = [k for k in keys if k.endswith("/noise")]
    w("## Noisy meshes: each fitting peer against curvlib over the same neighbourhood\n")
    w("Interior RMS error of kmin, kmax at the finest resolution; the curvlib column is the best of the curvlib fits "
      "listed for that neighbourhood (same radius, computed on the same mesh). \"yes\" also for a tie within 1%.\n")
    w("| peer (neighbourhood) | curvlib fits over it | " + " | ".join(k.split("/")[0] for k in noisy) + " |")
    w("| --- | --- |" + " --- |" * len(noisy))
    verdict = True
    for peer, (hood, mine) in pairs.items():
        mine = [c for c in mine if c in data["contenders"]]
        cells = []
        for k in noisy:
            _, vt = best_of(acc, k, [peer])
            bo, vo = best_of(acc, k, mine)
            ok = vo <= vt * (1 + TIE)
            verdict &= bool(ok)
            cells.append(f"{fmt(vt)} / {fmt(vo)} ({bo.replace('curvlib ', '') if bo else '—'}) "
                         f"{'yes' if ok else '**no**'}")
        w(f"| {peer} ({hood}) | {', '.join(c.replace('curvlib ', '') for c in mine)} | " + " | ".join(cells) + " |")
    w("\nEach cell: peer / best curvlib fit over the same neighbourhood (which one), curvlib <= peer.\n")
    data["verdicts"]["noise: curvlib at least the peer over the same neighbourhood"] = bool(verdict)


def _noise_winners(acc, keys, ours):
    """'surface: best curvlib method' over the noisy cells, computed (the notes' last sentence)."""
    out = []
    for k in keys:
        if k.endswith("/noise"):
            b, _ = best_of(acc, k, ours)
            out.append(f"{k.split('/')[0]} `{(b or '—').replace('curvlib ', '')}`")
    return "the most accurate curvlib fit is " + ", ".join(out)


def targets(data):
    v = data["verdicts"]
    tim = data["timing"]
    big = tim.get("1M")
    if big:
        t = big["times"]
        ours = t.get(FUSED)
        pv = t.get("PyVista curvature() gaussian + mean")
        v["1M: curvlib K+H s (curvature(method='cotan')) / PyVista K+H s"] = \
            f"{fmt(ours)} / {fmt(pv)} -> {'met' if ours and pv and ours <= pv else 'NOT met'}"
        two = t.get("curvlib K + H (gaussian_curvature + mean_curvature)")
        v["1M: curvlib gaussian_curvature + mean_curvature (two separate calls) s"] = fmt(two)
        for mine, theirs, what in ((K_ALONE, PV_K, "gaussian_curvature"), (H_ALONE, PV_H, "mean_curvature")):
            a, b = t.get(mine), t.get(theirs)
            v[f"1M: curvlib {what} s / PyVista curvature('{what.split('_')[0]}') s"] = \
                f"{fmt(a)} / {fmt(b)} -> {'met' if a and b and a <= b else 'NOT met'}"
        m = big.get("igl_match", {})
        v["1M: matches libigl mixed-area K and HN to 1e-10"] = bool(m and m["K_rel"] <= 1e-10 and m["HN_vector_rel"] <= 1e-10)
        slow = {mth: t.get(f"curvlib curvature(method='{mth}')") for mth in curvlib.METHODS[2:]}
        v["1M: tensor methods s (target <= 1.5)"] = {k: round(x, 2) if x else x for k, x in slow.items()}
        v["1M: every tensor method <= 1.5 s"] = all(x is not None and x <= 1.5 for x in slow.values())
        q, ig = t.get("curvlib curvature(method='quadric')"), t.get("libigl principal_curvature (5-ring)")
        eq, ei = big["errors"].get("curvlib quadric", {}), big["errors"].get("libigl principal_curvature", {})
        if q and ig:
            v["1M: quadric s vs libigl principal_curvature s (k rms each)"] = \
                f"{fmt(q)} vs {fmt(ig)} ({fmt(eq.get('k_rms'))} vs {fmt(ei.get('k_rms'))})"
            v["1M: quadric faster at equal or better accuracy"] = bool(q < ig and eq.get("k_rms", 1) <= ei.get("k_rms", 0) * 1.0001)


def main():
    ap = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    ap.add_argument("--quick", action="store_true", help="small resolutions, 100k timing only")
    ap.add_argument("--no-timing", action="store_true")
    ap.add_argument("--no-accuracy", action="store_true")
    ap.add_argument("--repeats", type=int, default=3)
    ap.add_argument("--out", default=HERE)
    ap.add_argument("--report-only", action="store_true", help="re-render results.md from results.json")
    ap.add_argument("--merge", action="store_true",
                    help="keep the parts of an existing results.json that this run skips (--no-timing / --no-accuracy, "
                         "and with --only the accuracy rows of the other contenders)")
    ap.add_argument("--only", default=None,
                    help="semicolon-separated contender names (exact; some hold commas) whose accuracy rows are "
                         "measured; with --merge the other rows are kept from results.json (same resolutions)")
    args = ap.parse_args()
    if args.report_only:
        with open(os.path.join(args.out, "results.json")) as fh:
            data = json.load(fh)
        report(data, os.path.join(args.out, "results.md"))
        log(f"wrote {os.path.join(args.out, 'results.md')}")
        return
    resolutions = [12, 24, 48] if args.quick else [16, 32, 64, 128]
    sizes = {"100k": (500, 100)} if args.quick else {"100k": (500, 100), "1M": (1118, 448)}
    log("checking the peers' signs on a sphere")
    peers = Peers()
    for name, why in peers.missing.items():
        log(f"  {name}: not available ({why}); skipped")
    sign_checks = peers.check_signs()
    contenders = {f"curvlib {m}": curvlib_method(m) for m in curvlib.METHODS}
    # the same neighbourhood as libigl's default (5-ring), for noisy meshes
    contenders["curvlib quadric rings=5"] = curvlib_method("quadric", rings=5)
    contenders["curvlib normal_cycle rings=4"] = curvlib_method("normal_cycle", rings=4)
    contenders["curvlib jet degree=4"] = curvlib_method("jet", degree=4)
    # the same metric balls as libigl's (5 mean edge lengths) and PyMeshLab's (10% of the bbox diagonal) fits
    for which in RADII:
        contenders[f"curvlib quadric radius={which}"] = curvlib_radius("quadric", which)
        contenders[f"curvlib jet radius={which}"] = curvlib_radius("jet", which)
    contenders["curvlib jet degree=4 radius=10% bbox"] = curvlib_radius("jet", "10% bbox", degree=4)
    # the same balls, fitted with a constant term (the surface need not pass through the noisy vertex): noise only
    for which in RADII:
        for m in ("quadric", "jet"):
            contenders[f"curvlib {m} radius={which} interpolate=False"] = curvlib_radius(m, which, interpolate=False)
    # the chapter's H and K divided by a third of the adjacent area (VTK's dual cell)
    contenders["curvlib cotan area=barycentric"] = curvlib_method("cotan", area="barycentric")
    contenders["curvlib dihedral area=barycentric"] = curvlib_method("dihedral", area="barycentric")
    contenders.update(peers.available)
    head = _git("rev-parse", "--short", "HEAD")
    data = {
        "date": time.strftime("%Y-%m-%d %H:%M"),
        "dates": {"timing": time.strftime("%Y-%m-%d %H:%M"), "rows": {c: time.strftime("%Y-%m-%d %H:%M") for c in contenders}},
        "commits": {"run": head, "accuracy": head, "timing": head, "rows": {c: head for c in contenders}},
        "machine": f"{platform.machine()}, {os.cpu_count()} cores, Python {platform.python_version()}, "
                   f"numpy {np.__version__}, scipy {__import__('scipy').__version__}",
        "resolutions": resolutions,
        "contenders": list(contenders),
        "peers": {"versions": peers.versions, "missing": peers.missing, "how": peers.how, "sign_checks": sign_checks},
        "verdicts": {},
        "accuracy": {},
        "timing": {},
    }
    only = None
    if args.only:
        only = [c.strip() for c in args.only.split(";") if c.strip()]
        unknown = [c for c in only if c not in contenders]
        if unknown:
            ap.error(f"--only: unknown contenders {unknown}; known: {list(contenders)}")
    old = {}
    if args.merge and os.path.exists(os.path.join(args.out, "results.json")):
        with open(os.path.join(args.out, "results.json")) as fh:
            old = json.load(fh)
        data["accuracy"], data["timing"] = old.get("accuracy", {}), old.get("timing", {})
        data["verdicts"] = {k: v for k, v in old.get("verdicts", {}).items() if not k.startswith("1M")}
        prev = _commits(old)
        # one commit per part and per accuracy row, replaced (not appended to) by what this run measures
        prev_dates = old.get("dates", {})
        if args.no_accuracy or only:
            data["commits"]["accuracy"] = prev["accuracy"]
            data["commits"]["rows"] = {c: prev["rows"].get(c, prev["accuracy"]) for c in old.get("contenders", [])}
            data["dates"]["rows"] = {c: prev_dates.get("rows", {}).get(c, old.get("date", "?"))
                                     for c in old.get("contenders", [])}
        if args.no_timing:
            data["commits"]["timing"] = prev["timing"]
            data["dates"]["timing"] = prev_dates.get("timing", old.get("date", "?"))
        if only or args.no_accuracy:
            # the contenders of this run that the old results hold or that this run measures, in this run's order
            kept = set(old.get("contenders", [])) | set(only or [])
            data["contenders"] = [c for c in contenders if c in kept] + \
                [c for c in old.get("contenders", []) if c not in contenders]
    elif only:
        ap.error("--only needs --merge (the other rows come from results.json)")
    if not args.no_accuracy:
        log("accuracy and convergence")
        if only:
            if old.get("resolutions") != resolutions:
                ap.error(f"--only: results.json has resolutions {old.get('resolutions')}, this run {resolutions}")
            new = accuracy({c: contenders[c] for c in only}, resolutions)
            for key, entry in new.items():
                mine = data["accuracy"].setdefault(key, entry)
                if mine is not entry:
                    assert mine["faces"] == entry["faces"], f"{key}: other meshes than results.json's"
                    mine["methods"].update(entry["methods"])
                    mine.setdefault("order", {}).update(entry.get("order", {}))   # (none where ONLY_ON skips all)
            for c in only:
                data["commits"]["rows"][c] = head
                data["dates"]["rows"][c] = data["date"]
            rows = {data["commits"]["rows"].get(c) for c in data["contenders"]}
            if len(rows) == 1:   # every row has now been measured at one commit: that is the accuracy's
                data["commits"]["accuracy"] = rows.pop()
        else:
            data["accuracy"] = accuracy(contenders, resolutions)
            data["commits"]["accuracy"] = head
            data["commits"]["rows"] = {c: head for c in contenders}
            data["dates"]["rows"] = {c: data["date"] for c in contenders}
    if not args.no_timing:
        log("timing")
        data["timing"] = timing(peers, sizes, args.repeats)
        data["commits"]["timing"] = head
        data["dates"]["timing"] = data["date"]
    if data["timing"]:
        targets(data)
    if data["accuracy"]:
        report(data, os.path.join(args.out, "results.md"))
    with open(os.path.join(args.out, "results.json"), "w") as fh:
        json.dump(data, fh, indent=1, default=float)
    log(f"wrote {os.path.join(args.out, 'results.md')} and results.json")
    for k, v in data["verdicts"].items():
        log(f"  {k}: {v}")


def _commits(data):
    """``{"accuracy", "timing", "rows"}`` commits of a results.json, also of the older single ``commit`` string
    (``"A (accuracy), ... B (timing)"``: its first and its last commit)."""
    if "commits" in data:
        return data["commits"]
    words = str(data.get("commit", "?")).replace(",", " ").split()
    sha = [w for w in words if not w.startswith("(")] or ["?"]
    return {"accuracy": sha[0], "timing": sha[-1], "rows": {c: sha[0] for c in data.get("contenders", [])}}


def commit_stamp(data):
    """The report's commit: the one this run measured at (parts kept from earlier runs: :func:`carried_over`)."""
    c = _commits(data)
    stamp = f"`{c.get('run', c['timing'])}`"
    if carried_over(data):
        stamp += "; some parts kept from earlier runs, see \"Measured in earlier runs\" at the end"
    return stamp


def carried_over(data):
    """``{(commit, date): [part, ...]}`` of the parts of a merged results.json not measured by the run that wrote it."""
    c = _commits(data)
    run = c.get("run", c["timing"])
    dates = data.get("dates", {})
    out = {}
    if c["timing"] != run and data.get("timing"):
        out.setdefault((c["timing"], dates.get("timing", "?")), []).append("the timing tables")
    for name in data.get("contenders", []):
        sha = c["rows"].get(name, c["accuracy"])
        if sha != run:
            out.setdefault((sha, dates.get("rows", {}).get(name, "?")), []).append(f"accuracy of {name}")
    return out


def _git(*args):
    try:
        return subprocess.run(["git", *args], cwd=HERE, capture_output=True, text=True).stdout.strip()
    except Exception:
        return "?"


if __name__ == "__main__":
    main()
