"""Read and write times of curvlib's mesh I/O against trimesh, PyVista and libigl, at about 900k faces.

Run by hand (not in CI), from the repository root::

    .venv/bin/python benchmarks/io_benchmark.py            # about 5 minutes on 2 shared cores
    .venv/bin/python benchmarks/io_benchmark.py --quick    # a 60k-face mesh, seconds

It writes ``benchmarks/io_results.md`` (with the machine, the command and
the date) and prints the table. The mesh is a torus grid
(:func:`curvlib.shapes.torus`, 462,080 vertices and 924,160 triangles),
written once by curvlib in each format it writes (OBJ and OFF as text with
exact float64 digits, PLY binary little endian, STL binary), by PyVista as
binary legacy VTK (``.vtk``) and binary XML VTK (``.vtp``, zlib-compressed,
PyVista's default), and by trimesh as GLB. Every reader is timed on the
same files in the same run, the best of `--repeat` runs (the machine is
shared, so the minimum is the most stable statistic).

What each reader does, so that the comparison is fair:

* curvlib: :func:`curvlib.read_mesh` with its defaults: parse, weld exactly
  coincident vertices (STL's three corners per facet into one vertex),
  drop faces that repeat a vertex, validate (:func:`curvlib.check_mesh`).
* trimesh: ``trimesh.load(path)`` with its defaults (``process=True``:
  merges duplicate vertices, removes degenerate faces).
* PyVista: ``pyvista.read(path)`` (VTK's readers; STL corners are merged by
  VTK's STL reader, OBJ/OFF/PLY vertices are not; GLB through
  ``vtkGLTFReader``, a MultiBlock).
* libigl: ``igl.read_triangle_mesh(path)`` (STL corners are not merged: three vertices per facet).

libigl does not weld STL, so a second STL row compares like with like:
curvlib with ``merge=False`` and trimesh with ``process=False`` (neither
welds; libigl and PyVista as in the first row, PyVista still merging).
VTK never welds either, so ``.vtk`` and ``.vtp`` also get a row with
curvlib's ``merge=False``.

A peer that is not installed is reported as missing. Writes are timed for
curvlib (:func:`curvlib.write_mesh`) and trimesh (``Trimesh.export``).
"""

import argparse
import datetime
import pathlib
import platform
import sys
import tempfile
import time

import numpy as np

ROOT = pathlib.Path(__file__).resolve().parents[1]
sys.path.insert(0, str(ROOT))

import curvlib  # noqa: E402

FORMATS = ("obj", "off", "ply", "stl")
#: Formats curvlib reads but does not write: (extension, who writes the file).
READ_ONLY = (("vtk", "pyvista"), ("vtp", "pyvista"), ("glb", "trimesh"))


def _best(fn, repeat):
    out, best = None, float("inf")
    for _ in range(repeat):
        t = time.perf_counter()
        out = fn()
        best = min(best, time.perf_counter() - t)
    return best, out


def _readers():
    readers = {"curvlib": lambda p: curvlib.read_mesh(p)}
    try:
        import trimesh

        readers["trimesh"] = lambda p: trimesh.load(str(p), force="mesh")
    except ImportError:
        pass
    try:
        import pyvista

        readers["pyvista"] = lambda p: pyvista.read(str(p))
    except ImportError:
        pass
    try:
        import igl

        readers["libigl"] = lambda p: igl.read_triangle_mesh(str(p))
    except ImportError:
        pass
    return readers


def _counts(name, out):
    """(vertices, faces) of what a reader returned, to show that every reader read the same mesh."""
    if name in ("curvlib", "libigl"):
        return len(out[0]), len(out[1])
    if name == "trimesh":
        return len(out.vertices), len(out.faces)
    if hasattr(out, "combine"):   # a MultiBlock (PyVista's GLB)
        out = out.combine()
    return out.n_points, out.n_cells


def _no_merge_readers(readers):
    """The STL readers of the like-with-like row: curvlib and trimesh without welding."""
    out = dict(readers)
    out["curvlib"] = lambda p: curvlib.read_mesh(p, merge=False)
    if "trimesh" in readers:
        import trimesh

        out["trimesh"] = lambda p: trimesh.load(str(p), force="mesh", process=False)
    return out


def _write_read_only(folder, V, F, ext, writer):
    """Write the mesh in a format curvlib only reads, with the library named (None if it is missing)."""
    path = folder / f"torus.{ext}"
    try:
        if writer == "pyvista":
            import pyvista

            pyvista.PolyData.from_regular_faces(V, F).save(path)
        else:
            import trimesh

            trimesh.Trimesh(V, F, process=False).export(path)
    except ImportError:
        return None
    return path


def _warm_up(folder, readers):
    """Read a small mesh in every format once with every reader, untimed: imports (VTK, trimesh) are not timed."""
    s = curvlib.shapes.icosphere(1)
    paths = []
    for ext in FORMATS:
        curvlib.write_mesh(folder / f"warm.{ext}", s.V, s.F)
        paths.append(folder / f"warm.{ext}")
    for ext, writer in READ_ONLY:
        path = _write_read_only(folder, s.V, s.F, ext, writer)
        paths += [path] if path is not None else []
    for path in paths:
        for read in readers.values():
            try:
                read(path)
            except Exception:  # noqa: BLE001, S112 - a peer that cannot read a format fails again, timed, below
                continue


def _time_row(ext, path, readers, repeat):
    times = {}
    for name, read in readers.items():
        try:
            t, out = _best(lambda: read(path), repeat)
            times[name] = (t, _counts(name, out))
        except Exception as err:  # noqa: BLE001 - a peer failing on a format is a result
            times[name] = (float("nan"), f"{type(err).__name__}")
        print(f"{ext:4} {name:8} {times[name][0]:7.2f} s  {times[name][1]}", flush=True)
    return times


def main(argv=None):
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--quick", action="store_true", help="a 60k-face mesh instead of 924k faces")
    ap.add_argument("--repeat", type=int, default=2, help="runs per measurement (best is kept)")
    ap.add_argument("--out", default=str(ROOT / "benchmarks" / "io_results.md"))
    args = ap.parse_args(argv)
    mesh = curvlib.shapes.torus(n_major=200 if args.quick else 760)
    V, F = mesh.V, mesh.F
    folder = pathlib.Path(tempfile.mkdtemp(prefix="curvlib-io-"))
    readers = _readers()
    rows, writes = [], []
    _warm_up(folder, readers)
    for ext in FORMATS:
        path = folder / f"torus.{ext}"
        tw, _ = _best(lambda: curvlib.write_mesh(path, V, F), 1)
        size = path.stat().st_size
        if "trimesh" in readers:
            import trimesh

            tm = trimesh.Trimesh(V, F, process=False)
            ttw, _ = _best(lambda: tm.export(str(folder / f"trimesh.{ext}")), 1)
        else:
            ttw = float("nan")
        writes.append((ext, tw, ttw))
        rows.append((ext, size, _time_row(ext, path, readers, args.repeat)))
        if ext == "stl":
            rows.append(("stl, no welding", size, _time_row(ext, path, _no_merge_readers(readers), args.repeat)))
    for ext, writer in READ_ONLY:
        path = _write_read_only(folder, V, F, ext, writer)
        if path is not None:
            rows.append((f"{ext} ({writer})", path.stat().st_size, _time_row(ext, path, readers, args.repeat)))
            if ext in ("vtk", "vtp"):   # VTK does not weld: curvlib without welding too
                rows.append((f"{ext}, no welding", path.stat().st_size,
                             _time_row(ext, path, {"curvlib": lambda p: curvlib.read_mesh(p, merge=False),
                                                   **{n: r for n, r in readers.items() if n != "curvlib"}}, args.repeat)))
    names = list(readers)
    lines = [
        "# Mesh I/O benchmark",
        "",
        f"Generated by `{' '.join(['.venv/bin/python', 'benchmarks/io_benchmark.py'] + (argv if argv is not None else sys.argv[1:]))}`"
        f" on {datetime.date.today().isoformat()}; machine: {platform.machine()}, {platform.processor() or 'unknown CPU'}, "
        f"Python {platform.python_version()}, numpy {np.__version__}; {_cpu()}.",
        "The machine is shared (load average "
        f"{_load()} during the run): compare the columns of one run, not the absolute seconds.",
        "",
        f"Mesh: torus grid, {len(V):,} vertices, {len(F):,} triangles. Best of {args.repeat} runs, seconds.",
        "",
        "## Read",
        "",
        "| format | file size | " + " | ".join(names) + " | " + " | ".join(f"curvlib / {n}" for n in names[1:]) + " |",
        "|---|---|" + "---|" * (2 * len(names) - 1),
    ]
    for ext, size, times in rows:
        cells = [f"{times[n][0]:.2f}" for n in names]
        ratio = [f"{times['curvlib'][0] / times[n][0]:.2f}" if np.isfinite(times[n][0]) else "failed" for n in names[1:]]
        lines.append(f"| {ext} | {size / 1e6:.0f} MB | " + " | ".join(cells) + " | " + " | ".join(ratio) + " |")
    lines += ["", "A ratio below 1 means curvlib is faster. \"failed\" is a reader that cannot read the format "
              "(its exception is listed below). In the row \"stl, no welding\" curvlib (`merge=False`) and trimesh "
              "(`process=False`) keep the three corners of every facet, as libigl does; PyVista still merges. "
              "In the rows \"vtk/vtp, no welding\" curvlib reads with `merge=False`, as VTK does (it never welds).",
              "", "What each reader returned (vertices, faces):", ""]
    for ext, _, times in rows:
        lines.append(f"- {ext}: " + "; ".join(f"{n} {times[n][1]}" for n in names))
    lines += ["", "## Write", "", "| format | curvlib | trimesh |", "|---|---|---|"]
    lines += [f"| {ext} | {a:.2f} | {b:.2f} |" for ext, a, b in writes]
    text = "\n".join(lines) + "\n"
    pathlib.Path(args.out).write_text(text)
    print(text)


def _cpu():
    try:
        import os

        return f"{os.cpu_count()} cores"
    except Exception:  # noqa: BLE001
        return "unknown cores"


def _load():
    try:
        import os

        return ", ".join(f"{x:.1f}" for x in os.getloadavg())
    except OSError:
        return "unknown"


if __name__ == "__main__":
    main()
