"""Command line: ``python -m curvlib MESH [MESH ...] [--method NAME] [options] [-o OUT]``.

Reads triangle meshes (OBJ, PLY, OFF, STL and whatever :func:`curvlib.read_mesh`
reads), computes the curvature with :func:`curvlib.curvature` (every
estimator option: ``--rings`` or ``--radius``, ``--degree``, ``--no-interpolate``, ``--area``, ``--normals``),
prints a summary per mesh (counts, Euler characteristic, ranges of K, H,
kmin, kmax, the Gauss-Bonnet check, explained when non-manifold edges shift
it) and optionally writes the per-vertex values and principal directions and
per-face data (area, unit normal, the mean of K and H over the face's
corners) as ``.ply``, ``.vtp``, ``.npz`` or ``.csv``. With several meshes,
``-o`` names a directory and ``--format`` the file type. Errors (unreadable
or invalid files, bad options) are reported in one line on stderr, exit
status 2.

Progress goes to stderr, never to stdout (the summary there stays clean for
piping). ``--progress auto`` (the default) shows it on long runs only
(several meshes, a mesh of more than 100,000 faces or a file over 4 MB):
a bar (:mod:`rich.progress`) over the meshes and over the stages of each
(read, curvature, Gauss-Bonnet check, write) when stderr is a terminal,
timestamped lines otherwise (logs and CI stay readable). ``bar`` and
``lines`` show that form on every run, ``none`` no progress at all
(warnings and errors still go to stderr). rich is imported only when a bar
is shown; without it ``auto`` falls back to lines. While a bar is live and
stdout is the same terminal, the bar is hidden as each summary is printed.
"""

import argparse
import pathlib
import sys
import time

import numpy as np

_LARGE = 100_000   # faces; above this (or with several meshes), progress goes to stderr
_LARGE_BYTES = 4_000_000   # or a file this large (its read is long already: the bar shows it)
_PROGRESS = ("auto", "bar", "lines", "none")
_OUT_FORMATS = (".ply", ".vtp", ".npz", ".csv")


def _parser():
    from . import __version__
    from .curvature import METHODS
    from ._areas import AREA_KINDS
    from .vertex_normals import VERTEX_NORMAL_WEIGHTINGS

    p = argparse.ArgumentParser(prog="python -m curvlib", description="Per-vertex curvature of triangle meshes "
                                "(curvlib convention: outward normals, sphere of radius R has kmin = kmax = H = 1/R).")
    p.add_argument("mesh", nargs="+", help="input mesh(es) (.obj, .ply, .off, .stl, ...)")
    p.add_argument("--method", default="rusinkiewicz", choices=METHODS, help="estimator (default: rusinkiewicz)")
    p.add_argument("--rings", type=int, help="neighbourhood size in rings (quadric, normal_cycle, corrected, jet)")
    p.add_argument("--radius", type=float, help="instead of --rings: a ball of this radius, in the mesh's length unit "
                   "(quadric, normal_cycle, corrected, jet)")
    p.add_argument("--degree", type=int, help="jet degree, 2 to 4 (jet)")
    p.add_argument("--interpolate", action=argparse.BooleanOptionalAction, default=None,
                   help="the fit passes through the vertex (the default); --no-interpolate: least squares with a "
                        "constant term, more accurate on noisy meshes (quadric, jet)")
    p.add_argument("--area", choices=AREA_KINDS, help="dual cells (cotan, dihedral) or corner areas (rusinkiewicz)")
    p.add_argument("--normals", choices=VERTEX_NORMAL_WEIGHTINGS,
                   help="vertex normal weighting passed as normals= (rusinkiewicz, quadric, corrected, jet)")
    p.add_argument("-o", "--output", help="write the results: a .ply, .vtp, .npz or .csv file (with several meshes: "
                   "a directory, see --format)")
    p.add_argument("--format", choices=[s[1:] for s in _OUT_FORMATS], default="ply",
                   help="file type written into the -o directory with several meshes (default: ply)")
    p.add_argument("--progress", choices=_PROGRESS, default="auto",
                   help="progress on stderr: auto (default) on long runs only (several meshes, over 100,000 faces "
                   "or a 4 MB file), a bar over meshes and stages when stderr is a terminal, else timestamped "
                   "lines; bar or lines: that on every run; none: no progress. stdout gets the summary only")
    p.add_argument("--version", action="version", version=f"curvlib {__version__}")
    return p


def _range(x):
    x = x[np.isfinite(x)]
    return "no finite values" if len(x) == 0 else f"[{x.min():.6g}, {x.max():.6g}]"


def _options(args, V, F):
    """The estimator options given on the command line (curvature() rejects those a method does not take)."""
    o = {k: getattr(args, k) for k in ("rings", "radius", "degree", "interpolate", "area") if getattr(args, k) is not None}
    if args.normals is not None:
        from .vertex_normals import vertex_normals

        o["normals"] = vertex_normals(V, F, weighting=args.normals)
    return o


def _face_data(V, F, c):
    """Per-face output columns of the mesh read_mesh checked (the kernels of face_areas and face_normals)."""
    from ._corners import corners
    from ._face_measures import areas, normals

    N = normals(corners(V, F))
    with np.errstate(invalid="ignore"):
        return {"area": areas(V, F), "normal": N, "K": c.K[F].mean(axis=1), "H": c.H[F].mean(axis=1)}


def _flat(data):
    """Per-column arrays: (n, 3) arrays become name_x, name_y, name_z."""
    out = {}
    for name, x in data.items():
        if x.ndim == 2:
            for k, axis in enumerate("xyz"):
                out[f"{name}_{axis}"] = x[:, k]
        else:
            out[name] = x
    return out


def _write(path, V, F, c):
    suffix = path.suffix.lower()
    faces = _face_data(V, F, c)
    if suffix == ".ply":
        from .write_mesh import write_mesh

        write_mesh(path, V, F, point_data=_flat(c._asdict()))
        # write_mesh stores per-vertex data only: the face data go beside it
        np.savez(path.with_name(path.stem + "_faces.npz"), **faces)
    elif suffix == ".vtp":
        from .plotting import to_pyvista

        mesh = to_pyvista(V, F, **c._asdict())
        for name, x in faces.items():
            mesh.cell_data[f"face_{name}"] = x
        mesh.save(str(path))
    elif suffix == ".npz":
        np.savez(path, V=V, F=F, **c._asdict(), **{f"face_{k}": x for k, x in faces.items()})
    elif suffix == ".csv":
        _write_csv(path, {"x": V[:, 0], "y": V[:, 1], "z": V[:, 2], **_flat(c._asdict())})
        _write_csv(path.with_name(path.stem + "_faces.csv"),
                   {"v0": F[:, 0], "v1": F[:, 1], "v2": F[:, 2], **_flat(faces)})
    else:
        raise ValueError(f"output {str(path)!r}: unknown extension {suffix or '(none)'!r}; use "
                         f"{', '.join(_OUT_FORMATS)}")


def _write_csv(path, columns):
    names = list(columns)
    table = np.column_stack([np.asarray(columns[k], dtype=np.float64) for k in names])
    np.savetxt(path, table, delimiter=",", header=",".join(names), comments="", fmt="%.17g")


def main(argv=None):
    """Run the command line; returns the exit status (0, or 2 on an error)."""
    args = _parser().parse_args(argv)
    from .check_mesh import MeshError

    import warnings

    try:
        with warnings.catch_warnings():   # MeshWarnings (dropped faces, a triangle soup) as one line on stderr
            warnings.showwarning = lambda msg, cat, *a, **k: print(
                f"python -m curvlib: {'warning' if cat.__name__ == 'MeshWarning' else cat.__name__}: {msg}", file=sys.stderr)
            return _run(args)
    except (MeshError, OSError, ValueError) as err:
        print(f"python -m curvlib: error: {err}", file=sys.stderr)
        return 2


def _outputs(args):
    """The output path of every input mesh (None: no output)."""
    paths = [pathlib.Path(m) for m in args.mesh]
    if args.output is None:
        return [None] * len(paths)
    out = pathlib.Path(args.output)
    if len(paths) == 1 and out.suffix:
        if out.suffix.lower() not in _OUT_FORMATS:
            raise ValueError(f"output {args.output!r}: unknown extension; use {', '.join(_OUT_FORMATS)}")
        return [out]
    if out.suffix and not out.is_dir():
        raise ValueError(f"output {args.output!r}: with {len(paths)} meshes, -o must be a directory "
                         f"(the files are named after the inputs, --format {args.format})")
    out.mkdir(parents=True, exist_ok=True)
    names = [p.stem + "." + args.format for p in paths]
    if len(set(names)) < len(names):
        raise ValueError("two input meshes have the same name: their outputs would overwrite each other")
    return [out / name for name in names]


class _Progress:
    """Progress of a run on stderr: nothing, timestamped lines or a rich bar (see the module docstring).

    ``file`` starts a mesh, ``stage`` reports the start of one of its stages
    (read, curvature, Gauss-Bonnet check, write), ``done`` ends it, ``echo``
    prints summary text to stdout (hiding a live bar while it does, so the
    two never mix on one terminal) and ``close`` removes the bar.
    """

    def __init__(self, mode, names, t0):
        self.mode, self.names, self.t0 = mode, names, t0
        if mode == "auto":
            self.kind = "bar" if _isatty(sys.stderr) else "lines"
        else:
            self.kind = mode
        self.shown = mode in ("bar", "lines")      # auto: from the first long mesh on
        self.bar, self.stages = None, None

    def file(self, i, path, large):
        self.i, self.name = i, path.name
        if self.mode == "auto" and large:
            self.shown = True
        if self.shown and self.kind == "bar" and self.bar is None:
            self._start_bar()         # falls back to lines in auto mode without rich
        if self.bar is not None and self.bar_file != i:     # a new mesh: its stages from 0, its own clock
            from rich.markup import escape

            self.bar.reset(self.stage_task, total=None, description=escape(self.name))
            self.bar_file = i

    def stage(self, k, total, label, detail=None):
        """Stage `k` (0-based) of `total` starts: `label` on the bar, `detail` (default `label`) as a line."""
        if not self.shown:
            return
        self.stages = total
        if self.kind == "lines":
            where = f" {self.i + 1}/{len(self.names)} {self.name}:" if len(self.names) > 1 else ""
            print(f"[{time.perf_counter() - self.t0:7.2f} s]{where} {detail or label}", file=sys.stderr, flush=True)
        elif self.bar is not None:
            from rich.markup import escape

            self.bar.update(self.stage_task, total=total, completed=k,
                            description=f"{escape(self.name)}: {escape(label)}")
            self.bar.refresh()        # show each stage as it starts (stages are few)

    def done(self):
        if self.bar is not None:
            self.bar.update(self.stage_task, completed=self.stages)
            if self.files_task is not None:
                self.bar.advance(self.files_task)

    def echo(self, text):
        pause = self.bar is not None and _isatty(sys.stdout)
        if pause:                     # the bar and the summary share a terminal: hide it meanwhile
            self.bar.stop()
        print(text, flush=pause)
        if pause:
            self.bar.start()

    def close(self):
        if self.bar is not None:
            self.bar.stop()
            self.bar = None

    def _start_bar(self):
        try:
            from rich.console import Console
            from rich.progress import BarColumn, MofNCompleteColumn, Progress, TextColumn, TimeElapsedColumn
        except ImportError:
            if self.mode == "bar":
                raise ValueError("--progress bar needs the rich package (pip install rich); "
                                 "use --progress lines") from None
            self.kind = "lines"       # auto without rich: the plain lines
            return
        # a terminal: stderr is one (auto), or the bar was asked for (bar: control codes even into a file)
        console = Console(file=sys.stderr, force_terminal=True)
        self.bar = Progress(TextColumn("{task.description}"), BarColumn(), MofNCompleteColumn(), TimeElapsedColumn(),
                            console=console, transient=True, redirect_stdout=False, refresh_per_second=4)
        self.files_task = None
        if len(self.names) > 1:
            self.files_task = self.bar.add_task("meshes", total=len(self.names), completed=self.i)
        self.stage_task = self.bar.add_task("", total=None)
        self.bar_file = None
        self.bar.start()


def _isatty(stream):
    try:
        return stream.isatty()
    except (AttributeError, ValueError):     # no isatty, or closed
        return False


def _run(args):
    from .read_mesh import read_mesh

    outputs = _outputs(args)
    many = len(args.mesh) > 1
    report = _Progress(args.progress, args.mesh, time.perf_counter())
    try:
        for i, (mesh, out) in enumerate(zip(args.mesh, outputs)):
            path = pathlib.Path(mesh)
            try:
                size = path.stat().st_size
            except OSError:
                size = 0              # read_mesh names the problem
            report.file(i, path, many or size > _LARGE_BYTES)
            stages = 3 if out is None else 4
            report.stage(0, stages, "read", f"reading {path}")
            V, F = read_mesh(path)
            report.file(i, path, many or size > _LARGE_BYTES or len(F) > _LARGE)
            _one(args, path, V, F, out, report, stages, blank=many and i > 0)
            report.done()
    finally:
        report.close()
    return 0


def _one(args, path, V, F, out, report, stages, blank=False):
    from . import angle_defect, boundary_geodesic_curvature, curvature, euler_characteristic
    from .manifold import manifold

    report.stage(1, stages, f"{args.method} curvature",
                 f"read {len(V)} vertices, {len(F)} faces; computing {args.method} curvature")
    c = curvature(V, F, args.method, **_options(args, V, F))
    report.stage(2, stages, "Gauss-Bonnet check", "curvature done; Gauss-Bonnet check")
    chi = euler_characteristic(V, F)
    total = float(angle_defect(V, F).sum() + boundary_geodesic_curvature(V, F).sum())
    lines = [""] if blank else []
    say = lines.append
    say(f"mesh      {path.name}: {len(V)} vertices, {len(F)} faces, Euler characteristic {chi}")
    say(f"method    {args.method}")
    for name in ("K", "H", "kmin", "kmax"):
        say(f"{name:<9} {_range(getattr(c, name))}")
    nan = int((~np.isfinite(c.kmin)).sum())
    if nan:
        say(f"undefined {nan} vertices (NaN: unreferenced or without an estimate)")
    gap = total - 2 * np.pi * chi
    say(f"Gauss-Bonnet  sum(angle defect) + sum(boundary turning) = {total:.12g}; "
        f"2 pi chi = {2 * np.pi * chi:.12g}; difference {gap:.3g}")
    m = manifold(F, len(V))
    if not m.is_manifold:
        excess = int((m.edge_faces - 2).sum())
        from ._validate import count

        say(f"non-manifold  {count(len(m.edges), 'edge')} used by more than two faces, "
            f"{count(len(m.vertices), 'vertex', 'vertices')} whose faces are not one fan (curvlib.manifold lists them)")
        if excess:
            say(f"              the identity holds on manifold meshes only: each edge with c faces shifts the "
                f"sum by -(c - 2) pi, here -{excess} pi = {-np.pi * excess:.6g}; difference after that "
                f"{gap + np.pi * excess:.3g}")
    report.echo("\n".join(lines))
    if out is not None:
        report.stage(3, stages, "write", f"writing {out}")
        _write(out, V, F, c)
        report.echo(f"wrote     {out}")


if __name__ == "__main__":
    sys.exit(main())
