"""The strict build must be able to fail: each kind of defect breaks a tiny book.

A throw-away book with the project's own _config.yml and one page is built
once clean (it must pass) and once per defect: a failing cell, a cell that
emits a Python warning, and a broken cross-reference. Each defective build
must fail, so a green book build really means every page ran cleanly.
"""

import importlib.util
import pathlib
import shutil
import subprocess

import pytest

ROOT = pathlib.Path(__file__).resolve().parents[2]
pytestmark = pytest.mark.book
_spec = importlib.util.spec_from_file_location("_jb", ROOT / "scripts" / "_jb.py")
jb = importlib.util.module_from_spec(_spec)  # the command and environment of every book build
_spec.loader.exec_module(jb)

HEADER = """---
jupytext:
  text_representation:
    extension: .md
    format_name: myst
kernelspec:
  display_name: Python 3
  language: python
  name: python3
---

# A page

Some text.

```{code-cell} ipython3
x = 1 + 1
```
"""

DEFECTS = {
    "clean": "",
    "cell error": "\n```{code-cell} ipython3\nraise RuntimeError('boom')\n```\n",
    "python warning": "\n```{code-cell} ipython3\nimport warnings\nwarnings.warn('careful')\n```\n",
    "broken reference": "\nSee {doc}`no-such-page`.\n",
}


def _build(tmp_path, extra, env=None):
    book = tmp_path / "book"
    book.mkdir(parents=True)
    shutil.copy(ROOT / "_config.yml", tmp_path / "_config.yml")
    shutil.copytree(ROOT / "book" / "_ext", book / "_ext")
    shutil.copytree(ROOT / "book" / "_static", book / "_static")
    (book / "references.bib").write_text((ROOT / "book" / "references.bib").read_text())
    (tmp_path / "_vendor").mkdir()
    (tmp_path / "_build" / ".views").mkdir(parents=True)
    (tmp_path / "_toc.yml").write_text("format: jb-book\nroot: book/intro\n")
    (book / "intro.md").write_text(HEADER + extra)
    proc = subprocess.run(jb.jupyter_book_cmd("."), cwd=tmp_path, env=jb.book_env(env),
                          stdout=subprocess.PIPE, stderr=subprocess.STDOUT, text=True)
    return proc.returncode, proc.stdout


@pytest.mark.parametrize("defect", list(DEFECTS))
def test_strict_build_fails_on_each_defect(tmp_path, defect):
    code, log = _build(tmp_path, DEFECTS[defect])
    if defect == "clean":
        assert code == 0, log[-5000:]
    else:
        assert code != 0, f"a book with a {defect} built without error:\n{log[-3000:]}"
