"""Tests of the command line, ``python -m curvlib`` (curvlib/__main__.py)."""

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
