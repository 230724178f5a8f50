"""The code has no unused imports, undefined names or similar slips: `ruff check` finds nothing.

The rule set is [tool.ruff] in pyproject.toml (pyflakes, syntax errors, statement slips,
whitespace, bugbear).
"""

import pathlib
import subprocess
import sys

ROOT = pathlib.Path(__file__).resolve().parents[1]
CHECKED = ["curvlib", "scripts", "benchmarks", "tests"]


def _ruff(*args, cwd=ROOT):
    return subprocess.run([sys.executable, "-m", "ruff", "check", "--no-cache", *args], cwd=cwd,
                          capture_output=True, text=True)


def test_ruff_finds_nothing_in_the_library_scripts_benchmarks_and_tests():
    assert sum(len(list((ROOT / d).rglob("*.py"))) for d in CHECKED) > 100  # the paths exist and hold code
    proc = _ruff(*CHECKED)
    assert proc.returncode == 0, proc.stdout + proc.stderr


def test_ruff_reports_a_slip_with_the_project_configuration(tmp_path):
    """The check above can fail: with pyproject.toml's rules, an unused import and a bugbear slip are found."""
    (tmp_path / "slip.py").write_text("import os\n\n\ndef f(x=[]):\n    return x\n")
    proc = _ruff("--config", str(ROOT / "pyproject.toml"), "--output-format", "concise", "slip.py", cwd=tmp_path)
    assert proc.returncode == 1
    assert "F401" in proc.stdout and "B006" in proc.stdout, proc.stdout
