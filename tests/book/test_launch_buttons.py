"""Launch buttons: off without a public repository address, Binder and Colab links to the page's notebook with one.

The address is not known to the sources, so it comes from the environment
(``CURVLIB_REPOSITORY_URL``, see book/_ext/curvlib_book.py). The pages are
MyST markdown, which Colab cannot open: both links must name the page's
``.ipynb``, which ``binder/postBuild`` (on Binder) and ``make notebooks``
(published as the ``notebooks`` branch, for Colab) write at ``book/<page>.ipynb``.
"""

import os
import pathlib
import re
import shlex
import shutil
import subprocess
import sys

import pytest

from ._tiny_book import build

ROOT = pathlib.Path(__file__).resolve().parents[2]
pytestmark = pytest.mark.book


def _links(html):
    return set(re.findall(r'href="(https://(?:mybinder\.org|colab\.research\.google\.com)[^"]*)"', html))


def test_launch_buttons(tmp_path):
    env = dict(os.environ, CURVLIB_REPOSITORY_URL="https://github.com/owner/curvlib")
    env.pop("CURVLIB_NOTEBOOKS_BRANCH", None)
    env.pop("CURVLIB_REPOSITORY_BRANCH", None)
    code, log = build(tmp_path / "with", "", env)
    assert code == 0, log[-3000:]
    links = _links((tmp_path / "with" / "_build" / "html" / "book" / "intro.html").read_text())
    assert links == {
        "https://mybinder.org/v2/gh/owner/curvlib/main?urlpath=lab/tree/book/intro.ipynb",
        "https://colab.research.google.com/github/owner/curvlib/blob/notebooks/book/intro.ipynb",
    }, links
    env = {k: v for k, v in os.environ.items() if not k.startswith("CURVLIB_")}
    code, log = build(tmp_path / "without", "", env)
    assert code == 0, log[-3000:]
    html = (tmp_path / "without" / "_build" / "html" / "book" / "intro.html").read_text()
    assert not _links(html) and "launch-buttons" not in html


def test_binder_postbuild_writes_a_notebook_beside_every_page(tmp_path):
    """Run binder/postBuild (all but its pip step) on a copy of the repository: real notebooks, as `make notebooks` writes."""
    import nbformat

    steps = (ROOT / "binder" / "postBuild").read_text().splitlines()
    assert not any(line.startswith("jupytext") for line in steps), "plain jupytext leaves MyST in the notebooks"
    assert shlex.split("pip install --no-deps -e .") == shlex.split(next(l for l in steps if l.startswith("pip ")))
    assert "-r ../requirements.txt" in (ROOT / "binder" / "requirements.txt").read_text()
    for name in ("book", "scripts"):
        shutil.copytree(ROOT / name, tmp_path / name, ignore=shutil.ignore_patterns("*.ipynb", "__pycache__"))
    for name in ("_config.yml", "_toc.yml"):
        shutil.copy(ROOT / name, tmp_path / name)
    script = "\n".join(line for line in steps if not line.startswith("pip "))
    bindir = pathlib.Path(sys.executable).parent
    env = dict(os.environ, PATH=f"{bindir}{os.pathsep}{os.environ.get('PATH', '')}")
    proc = subprocess.run(["bash", "-c", script], cwd=tmp_path, env=env, capture_output=True, text=True)
    assert proc.returncode == 0, proc.stderr[-3000:]
    pages = sorted(p.stem for p in (ROOT / "book").glob("*.md"))
    made = sorted(p.stem for p in (tmp_path / "book").glob("*.ipynb"))
    assert made == pages and len(pages) >= 15
    assert sorted(p.stem for p in (tmp_path / "student" / "book").glob("*.ipynb"))      # the student edition too
    for page in pages:
        nb = nbformat.read(str(tmp_path / "book" / f"{page}.ipynb"), as_version=4)
        markdown = "\n".join(c.source for c in nb.cells if c.cell_type == "markdown")
        assert not re.search(r"^(```|:::)\{", markdown, flags=re.M), f"{page}: a MyST directive left in the notebook"
        assert not re.search(r"\{(doc|ref|cite:p|prf:ref)\}`", markdown), f"{page}: a MyST role left in the notebook"
        assert "curvlib-macros" in nb.cells[0].metadata.get("tags", []), f"{page}: the book's macros are not defined"
    exercises = nbformat.read(str(tmp_path / "book" / "exercises.ipynb"), as_version=4)
    assert any("curvlib-check" in c.metadata.get("tags", []) for c in exercises.cells), "no check cell"
