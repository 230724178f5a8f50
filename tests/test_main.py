"""Tests of the command line, ``python -m curvlib`` (curvlib/__main__.py)."""

import pathlib
import subprocess
import sys

import numpy as np
import pytest

import curvlib
import curvlib.__main__ as cli


def _run(*args):
    return subprocess.run([sys.executable, "-m", "curvlib", *map(str, args)], capture_output=True, text=True, timeout=120)


@pytest.fixture
def sphere_file(tmp_path):
    s = curvlib.shapes.icosphere(2, radius=2.0)
    path = tmp_path / "sphere.ply"
    curvlib.write_mesh(path, s.V, s.F)
    return path


def test_summary_and_ply_output(sphere_file, tmp_path):
    out = tmp_path / "out.ply"
    r = _run(sphere_file, "--method", "rusinkiewicz", "-o", out)
    assert r.returncode == 0, r.stderr
    assert "162 vertices, 320 faces, Euler characteristic 2" in r.stdout
    assert "kmin      [0.5, 0.5]" in r.stdout and "K         [0.25, 0.25]" in r.stdout
    assert "2 pi chi = 12.5663706144" in r.stdout
    V, F, data = curvlib.read_mesh(out, point_data=True)
    assert {"K", "H", "kmin", "kmax", "dmin_x", "dmax_z"} <= set(data)
    np.testing.assert_allclose(data["H"], 0.5, rtol=1e-6)
    assert len(V) == 162 and len(F) == 320


def test_vtp_output_and_progress(sphere_file, tmp_path, monkeypatch, capsys):
    pytest.importorskip("pyvista")
    monkeypatch.setattr(cli, "_LARGE", 0)         # treat the small mesh as large: progress on stderr
    out = tmp_path / "out.vtp"
    assert cli.main([str(sphere_file), "--method", "corrected", "-o", str(out)]) == 0
    err = capsys.readouterr().err
    assert "computing corrected curvature" in err and "writing" in err
    import pyvista as pv

    mesh = pv.read(out)
    assert mesh.n_points == 162 and mesh.point_data["dmin"].shape == (162, 3)


def test_errors_exit_2_without_traceback(tmp_path, sphere_file, capsys):
    bad = tmp_path / "bad.obj"
    bad.write_text("v 0 0 0\nf 1 2 3\n")
    r = _run(bad)                                   # one real process: no traceback, status 2
    assert r.returncode == 2 and "Traceback" not in r.stderr
    assert r.stderr.startswith("python -m curvlib: error: ") and "vertex" in r.stderr
    for args in ([tmp_path / "missing.ply"], [sphere_file, "-o", tmp_path / "x.txt"]):
        assert cli.main([str(a) for a in args]) == 2
        assert capsys.readouterr().err.startswith("python -m curvlib: error: ")
    with pytest.raises(SystemExit) as exc:          # argparse: unknown method, status 2
        cli.main([str(sphere_file), "--method", "libigl"])
    assert exc.value.code == 2 and "invalid choice" in capsys.readouterr().err


def test_version():
    r = _run("--version")
    assert r.returncode == 0 and r.stdout.strip() == f"curvlib {curvlib.__version__}"


@pytest.mark.filterwarnings("ignore:Support for `\\[tool.setuptools\\]`")  # setuptools < 68 calls it beta
def test_version_is_defined_once():
    """pyproject.toml has no version of its own: setuptools reads curvlib.__version__."""
    import tomllib

    from setuptools.config.pyprojecttoml import read_configuration

    path = pathlib.Path(curvlib.__file__).resolve().parents[1] / "pyproject.toml"
    project = tomllib.loads(path.read_text())["project"]
    assert "version" not in project and "version" in project["dynamic"]
    assert read_configuration(path)["project"]["version"] == curvlib.__version__


def test_estimator_options_are_passed(sphere_file, capsys):
    V, F = curvlib.read_mesh(sphere_file)
    want = curvlib.curvature(V, F, "jet", rings=3, degree=2, normals=curvlib.vertex_normals(V, F, weighting="area"))
    assert cli.main([str(sphere_file), "--method", "jet", "--rings", "3", "--degree", "2", "--normals", "area"]) == 0
    out = capsys.readouterr().out
    assert f"kmin      [{want.kmin.min():.6g}, {want.kmin.max():.6g}]" in out
    want = curvlib.curvature(V, F, "cotan", area="barycentric")
    assert cli.main([str(sphere_file), "--method", "cotan", "--area", "barycentric"]) == 0
    assert f"H         [{want.H.min():.6g}, {want.H.max():.6g}]" in capsys.readouterr().out
    # an option the method does not take is an error naming it
    assert cli.main([str(sphere_file), "--method", "taubin", "--rings", "2"]) == 2
    assert "takes no options; got rings" in capsys.readouterr().err


@pytest.mark.parametrize("suffix", [".npz", ".csv", ".ply"])
def test_npz_csv_outputs_with_directions_and_face_data(sphere_file, tmp_path, suffix):
    out = tmp_path / f"out{suffix}"
    assert cli.main([str(sphere_file), "-o", str(out)]) == 0
    V, F = curvlib.read_mesh(sphere_file)
    c = curvlib.curvature(V, F)
    areas = curvlib.face_areas(V, F)
    if suffix == ".npz":
        d = np.load(out)
        np.testing.assert_array_equal(d["dmax"], c.dmax)
        np.testing.assert_array_equal(d["face_area"], areas)
        np.testing.assert_array_equal(d["F"], F)
    elif suffix == ".csv":
        d = np.genfromtxt(out, delimiter=",", names=True)
        np.testing.assert_array_equal(d["dmin_y"], c.dmin[:, 1])       # %.17g: exact round trip
        f = np.genfromtxt(tmp_path / "out_faces.csv", delimiter=",", names=True)
        np.testing.assert_array_equal(f["area"], areas)
        np.testing.assert_array_equal(f["H"], c.H[F].mean(axis=1))
    else:
        d = np.load(tmp_path / "out_faces.npz")
        np.testing.assert_allclose(d["normal"], curvlib.face_normals(V, F))


def test_many_meshes_in_one_call(sphere_file, tmp_path, capsys):
    t = curvlib.shapes.torus(n_major=16)
    torus_file = tmp_path / "torus.obj"
    curvlib.write_mesh(torus_file, t.V, t.F)
    outdir = tmp_path / "results"
    assert cli.main([str(sphere_file), str(torus_file), "-o", str(outdir), "--format", "npz"]) == 0
    cap = capsys.readouterr()
    assert "sphere.ply: 162 vertices" in cap.out and "torus.obj:" in cap.out
    assert "1/2 sphere.ply" in cap.err and "2/2 torus.obj" in cap.err          # progress per file
    assert sorted(p.name for p in outdir.iterdir()) == ["sphere.npz", "torus.npz"]
    assert len(np.load(outdir / "torus.npz")["K"]) == len(t.V)
    assert cli.main([str(sphere_file), str(torus_file), "-o", str(tmp_path / "x.ply")]) == 2
    assert "must be a directory" in capsys.readouterr().err


def test_non_manifold_gauss_bonnet_explained(tmp_path, capsys):
    s = curvlib.shapes.icosphere(1)
    e = curvlib.edges(s.F).E[0]
    V = np.vstack([s.V, [[2.0, 2, 2]]])
    F = np.vstack([s.F, [e[0], e[1], len(s.V)]])          # a fin: one edge with three faces
    path = tmp_path / "fin.off"
    curvlib.write_mesh(path, V, F)
    assert cli.main([str(path), "--method", "cotan"]) == 0
    out = capsys.readouterr().out
    assert "difference -3.14" in out
    assert "non-manifold  1 edge used by more than two faces, 2 vertices whose faces are not one fan" in out
    assert "shifts the sum by -(c - 2) pi, here -1 pi" in out
    gap = float(out.split("difference after that ")[1].split()[0])
    assert abs(gap) < 1e-9
    assert cli.main([str(tmp_path.parent / "missing.ply")]) == 2
    capsys.readouterr()
    s2 = tmp_path / "s.ply"
    curvlib.write_mesh(s2, s.V, s.F)
    assert cli.main([str(s2)]) == 0
    assert "non-manifold" not in capsys.readouterr().out


@pytest.mark.parametrize("method", ["quadric", "jet", "normal_cycle", "corrected"])
def test_radius_is_passed(sphere_file, capsys, method):
    V, F = curvlib.read_mesh(sphere_file)
    want = curvlib.curvature(V, F, method, radius=1.3)   # edges ~0.6: past the 1-ring
    assert not np.array_equal(want.kmin, curvlib.curvature(V, F, method).kmin)   # not the rings result
    assert cli.main([str(sphere_file), "--method", method, "--radius", "1.3"]) == 0
    assert f"kmin      [{want.kmin.min():.6g}, {want.kmin.max():.6g}]" in capsys.readouterr().out


def test_radius_errors_exit_2(sphere_file, capsys):
    for args, message in ((["--method", "quadric", "--radius", "0.9", "--rings", "2"], "give rings or radius, not both"),
                          (["--method", "jet", "--radius", "-1"], "radius must be a positive finite number"),
                          (["--method", "rusinkiewicz", "--radius", "0.9"], "does not take option(s) radius")):
        assert cli.main([str(sphere_file), *args]) == 2
        err = capsys.readouterr().err
        assert err.startswith("python -m curvlib: error: ") and message in err, (args, err)


# --- progress: --progress {auto,bar,lines,none}, to stderr only -------------------------------------

@pytest.fixture
def two_files(sphere_file, tmp_path):
    t = curvlib.shapes.torus(n_major=16)
    torus_file = tmp_path / "torus[1].obj"          # brackets: rich markup must not eat them
    curvlib.write_mesh(torus_file, t.V, t.F)
    return [str(sphere_file), str(torus_file)]


def _outputs_of(tmp_path, name, files, *options, capsys):
    outdir = tmp_path / name
    assert cli.main([*files, "-o", str(outdir), "--format", "npz", *options]) == 0
    cap = capsys.readouterr()
    return cap, {p.name: dict(np.load(p)) for p in sorted(outdir.iterdir())}


def test_progress_bar_forced_shows_meshes_and_stages_and_changes_nothing(two_files, tmp_path, capsys):
    pytest.importorskip("rich")
    bar, bar_files = _outputs_of(tmp_path, "bar", two_files, "--progress", "bar", capsys=capsys)
    none, none_files = _outputs_of(tmp_path, "none", two_files, "--progress", "none", capsys=capsys)
    # the bar: rich's live display (control codes, as on a terminal) over the meshes and each one's stages
    assert "\x1b[" in bar.err and "meshes" in bar.err and "2/2" in bar.err
    for stage in ("read", "rusinkiewicz curvature", "Gauss-Bonnet check", "write"):
        assert f"sphere.ply: {stage}" in bar.err and f"torus[1].obj: {stage}" in bar.err, stage
    assert "1/2 sphere.ply" not in bar.err           # not the plain lines
    # none: no progress at all; stdout (the summary) and the results are the same either way
    assert none.err == ""
    assert bar.out.replace(f"{tmp_path / 'bar'}", "OUT") == none.out.replace(f"{tmp_path / 'none'}", "OUT")
    assert "\x1b" not in bar.out and "torus[1].obj: " in bar.out and "wrote" in bar.out
    assert bar_files.keys() == none_files.keys() == {"sphere.npz", "torus[1].npz"}
    for name in bar_files:
        for key, x in bar_files[name].items():
            assert np.array_equal(x, none_files[name][key], equal_nan=True), (name, key)


def test_progress_none_even_on_long_runs_and_lines_even_on_short_ones(two_files, sphere_file, monkeypatch, capsys):
    monkeypatch.setattr(cli, "_LARGE", 0)            # every mesh is "long": auto would show progress
    assert cli.main([*two_files, "--progress", "none"]) == 0
    cap = capsys.readouterr()
    assert cap.err == "" and "sphere.ply: 162 vertices" in cap.out
    monkeypatch.setattr(cli, "_LARGE", 10 ** 9)      # a short run: auto shows nothing, lines still do
    assert cli.main([str(sphere_file)]) == 0
    assert capsys.readouterr().err == ""
    assert cli.main([str(sphere_file), "--progress", "lines"]) == 0
    err = capsys.readouterr().err.splitlines()
    assert [line.split("] ", 1)[1] for line in err] == [
        f"reading {sphere_file}", "read 162 vertices, 320 faces; computing rusinkiewicz curvature",
        "curvature done; Gauss-Bonnet check"]
    assert all(line.startswith("[") and " s] " in line for line in err)


def test_progress_auto_is_a_bar_on_a_terminal_and_lines_elsewhere(two_files, monkeypatch, capsys):
    pytest.importorskip("rich")
    assert cli.main(two_files) == 0                  # capsys: stderr is not a terminal, plain lines
    err = capsys.readouterr().err
    assert "1/2 sphere.ply: read 162 vertices" in err and "\x1b" not in err
    monkeypatch.setattr(cli, "_isatty", lambda stream: True)
    assert cli.main(two_files) == 0                  # "a terminal": the bar
    err = capsys.readouterr().err
    assert "\x1b[" in err and "torus[1].obj: Gauss-Bonnet check" in err and "1/2 sphere.ply" not in err
    monkeypatch.setitem(sys.modules, "rich.console", None)     # rich missing: auto falls back to lines
    assert cli.main(two_files) == 0
    err = capsys.readouterr().err
    assert "2/2 torus[1].obj: read" in err and "\x1b" not in err
    assert cli.main([*two_files, "--progress", "bar"]) == 2     # ... and an asked-for bar is an error
    assert "python -m curvlib: error: --progress bar needs the rich package" in capsys.readouterr().err


def test_progress_bar_in_a_real_process_keeps_stdout_clean_and_help_light(sphere_file):
    pytest.importorskip("rich")
    bar, plain = _run(sphere_file, "--progress", "bar"), _run(sphere_file)
    assert bar.returncode == plain.returncode == 0, bar.stderr
    assert bar.stdout == plain.stdout and "\x1b" not in bar.stdout       # pipe-able: the summary only
    assert "\x1b[" in bar.stderr and "sphere.ply: Gauss-Bonnet check" in bar.stderr and plain.stderr == ""
    assert "--progress {auto,bar,lines,none}" in cli._parser().format_help()
    # rich is imported only when a bar is shown: not by `import curvlib`, --help, or a run with lines
    code = ("import sys, curvlib, curvlib.__main__ as m\n"
            "try:\n    m.main(['--help'])\nexcept SystemExit:\n    pass\n"
            f"m.main([{str(sphere_file)!r}, '--progress', 'lines'])\n"
            "assert not [k for k in sys.modules if k.split('.')[0] == 'rich'], 'rich imported'\n")
    r = subprocess.run([sys.executable, "-c", code], capture_output=True, text=True, timeout=120)
    assert r.returncode == 0, r.stderr
