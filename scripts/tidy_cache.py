"""Regenerate curvlib/smooth/_tidy_cache.json, the shipped table of ``sympy.simplify`` results.

``curvlib.smooth._simplify.tidy`` looks its input up in that table before calling
``sympy.simplify`` (the table is valid only for the sympy version that wrote it). This script
computes every entry afresh through the normal code path, with recording on
(``CURVLIB_TIDY_RECORD``, which also makes ``tidy`` ignore the old table):

1. the catalogue surfaces with their default parameters (the associate family at a symbolic t):
   I, II, K, H, kmin, kmax;
2. the sympy-using tests of the fast set and the doctests of ``curvlib`` (``pytest -m "not book
   and not slow"``), so that ``make test-lib`` finds what it asks for (``--catalogue-only`` skips it).

Run it after a sympy upgrade or after changing what the catalogue simplifies::

    .venv/bin/python scripts/tidy_cache.py

A stale entry is harmless (it is never asked for); ``tests/test_smooth_tidy_cache.py`` checks,
in a slow test, that every entry equals a fresh ``sympy.simplify``.
"""

import argparse
import json
import os
import subprocess
import sys
import tempfile
from pathlib import Path

ROOT = Path(__file__).resolve().parents[1]
TARGET = ROOT / "curvlib" / "smooth" / "_tidy_cache.json"

# the test files that build catalogue or other sympy surfaces (the rest of the suite never calls tidy)
TESTS = [
    "tests/test_smooth_catalogue.py", "tests/test_smooth_gauss_bonnet.py", "tests/test_smooth_geodesic_circle.py",
    "tests/test_smooth_geodesic_disk.py", "tests/test_smooth_metric.py", "tests/test_smooth_parametric_surface.py",
    "tests/test_jet_curvature.py", "tests/test_point_cloud_curvature.py", "tests/test_properties.py",
    "tests/test_sample.py", "tests/test_curvature.py", "tests/test_corrected_curvature.py",
    "tests/test_normal_cycle_curvature.py", "tests/test_quadric_curvature.py", "tests/test_rusinkiewicz_curvature.py",
    "tests/test_taubin_curvature.py", "curvlib",
]

CATALOGUE = """
import sympy as sp
from curvlib.smooth import catalogue
args = {"catenoid_helicoid": (sp.Symbol("t", real=True),)}
for name in catalogue.__all__:
    if name != "DOMAINS":
        S = getattr(catalogue, name)(*args.get(name, ()))
        for q in ("I", "II", "K", "H", "kmin", "kmax"):
            getattr(S, q)
"""


def main(argv=None):
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--catalogue-only", action="store_true", help="record the catalogue, not the tests")
    ap.add_argument("-n", default="2", help="pytest-xdist workers for the test run (default 2)")
    args = ap.parse_args(argv)
    with tempfile.TemporaryDirectory() as rec:
        env = dict(os.environ, CURVLIB_TIDY_RECORD=rec)
        subprocess.run([sys.executable, "-c", CATALOGUE], env=env, cwd=ROOT, check=True)
        if not args.catalogue_only:
            cmd = [sys.executable, "-m", "pytest", "-q", "-p", "no:randomly", "-m", "not book and not slow",
                   "-n", args.n, "--dist", "loadfile", *TESTS]
            res = subprocess.run(cmd, env=env, cwd=ROOT)
            if res.returncode != 0:
                sys.exit(f"tidy_cache: the test run failed (exit {res.returncode}); table not written")
        entries, version = {}, None
        for f in sorted(Path(rec).glob("*.json")):
            data = json.loads(f.read_text(encoding="utf-8"))
            version = version or data["sympy"]
            if data["sympy"] != version:
                sys.exit("tidy_cache: the recording processes ran different sympy versions")
            entries.update(data["entries"])
    TARGET.write_text(json.dumps({"sympy": version, "entries": entries}, indent=0, sort_keys=True) + "\n",
                      encoding="utf-8")
    print(f"tidy_cache: {len(entries)} entries for sympy {version} -> {TARGET.relative_to(ROOT)}")


if __name__ == "__main__":
    main()
