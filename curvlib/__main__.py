"""Command line: ``python -m curvlib MESH --method NAME [-o OUT.ply|OUT.vtp]``.

Reads a triangle mesh (OBJ, PLY, OFF, STL), computes the curvature with
:func:`curvlib.curvature`, prints a summary (counts, Euler characteristic,
ranges of K, H, kmin, kmax, the Gauss-Bonnet check) and optionally writes the
mesh with the per-vertex arrays attached. Errors (unreadable or invalid
files, bad options) are reported in one line on stderr, exit status 2.
"""

import argparse
import pathlib
import sys
import time

import numpy as np

_LARGE = 100_000   # faces; above this, progress goes to stderr


def _parser():
    from .curvature import METHODS

    p = argparse.ArgumentParser(prog="python -m curvlib", description="Per-vertex curvature of a triangle mesh "
                                "(curvlib convention: outward normals, sphere of radius R has kmin = kmax = H = 1/R).")
    p.add_argument("mesh", help="input mesh (.obj, .ply, .off, .stl)")
    p.add_argument("--method", default="rusinkiewicz", choices=METHODS, help="estimator (default: rusinkiewicz)")
    p.add_argument("-o", "--output", help="write the mesh with K, H, kmin, kmax, dmin, dmax attached (.ply or .vtp)")
    return p


def _range(x):
    x = x[np.isfinite(x)]
    return "no finite values" if len(x) == 0 else f"[{x.min():.6g}, {x.max():.6g}]"


def _write(path, V, F, c):
    suffix = path.suffix.lower()
    if suffix == ".ply":
        from .write_mesh import write_mesh

        data = {"K": c.K, "H": c.H, "kmin": c.kmin, "kmax": c.kmax}
        for name in ("dmin", "dmax"):
            for k, axis in enumerate("xyz"):
                data[f"{name}_{axis}"] = getattr(c, name)[:, k]
        write_mesh(path, V, F, point_data=data)
    elif suffix == ".vtp":
        from .plotting import to_pyvista

        to_pyvista(V, F, **c._asdict()).save(str(path))
    else:
        raise ValueError(f"output {str(path)!r}: unknown extension {suffix or '(none)'!r}; use .ply or .vtp")


def main(argv=None):
    """Run the command line; returns the exit status (0, or 2 on an error)."""
    args = _parser().parse_args(argv)
    from .check_mesh import MeshError

    try:
        return _run(args)
    except (MeshError, OSError, ValueError) as err:
        print(f"python -m curvlib: error: {err}", file=sys.stderr)
        return 2


def _run(args):
    from . import angle_defect, boundary_geodesic_curvature, curvature, euler_characteristic

    try:
        from .read_mesh import read_mesh
    except ImportError:  # pragma: no cover - read_mesh is part of the library
        raise ValueError("curvlib.read_mesh is not available in this installation") from None
    path = pathlib.Path(args.mesh)
    if args.output is not None and pathlib.Path(args.output).suffix.lower() not in (".ply", ".vtp"):
        raise ValueError(f"output {args.output!r}: unknown extension; use .ply or .vtp")
    t0 = time.perf_counter()
    V, F = read_mesh(path)
    large = len(F) > _LARGE

    def progress(msg):
        if large:
            print(f"[{time.perf_counter() - t0:7.2f} s] {msg}", file=sys.stderr, flush=True)

    progress(f"read {len(V)} vertices, {len(F)} faces; computing {args.method} curvature")
    c = curvature(V, F, args.method)
    progress("curvature done; Gauss-Bonnet check")
    chi = euler_characteristic(V, F)
    total = float(angle_defect(V, F).sum() + boundary_geodesic_curvature(V, F).sum())
    print(f"mesh      {path.name}: {len(V)} vertices, {len(F)} faces, Euler characteristic {chi}")
    print(f"method    {args.method}")
    for name in ("K", "H", "kmin", "kmax"):
        print(f"{name:<9} {_range(getattr(c, name))}")
    nan = int((~np.isfinite(c.kmin)).sum())
    if nan:
        print(f"undefined {nan} vertices (NaN: unreferenced or without an estimate)")
    print(f"Gauss-Bonnet  sum(angle defect) + sum(boundary turning) = {total:.12g}; "
          f"2 pi chi = {2 * np.pi * chi:.12g}; difference {total - 2 * np.pi * chi:.3g}")
    if args.output is not None:
        progress(f"writing {args.output}")
        _write(pathlib.Path(args.output), V, F, c)
        print(f"wrote     {args.output}")
    return 0


if __name__ == "__main__":
    sys.exit(main())
