"""The library has no unused imports, undefined names or similar slips (pyflakes)."""

import pathlib

from pyflakes.api import checkPath
from pyflakes.reporter import Reporter

ROOT = pathlib.Path(__file__).resolve().parents[1]


class _Collect:
    def __init__(self):
        self.lines = []

    def write(self, text):
        self.lines.append(text)

    def flush(self):
        pass


def test_pyflakes_finds_nothing_in_the_library_and_scripts():
    out = _Collect()
    reporter = Reporter(out, out)
    files = sorted((ROOT / "curvlib").rglob("*.py")) + sorted((ROOT / "scripts").glob("*.py")) + \
        sorted((ROOT / "benchmarks").glob("*.py"))
    assert len(files) > 50
    count = sum(checkPath(str(f), reporter) for f in files)
    assert count == 0, "".join(out.lines)
