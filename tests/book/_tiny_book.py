"""A throw-away book: the project's own _config.yml, extensions and static files, and one page, built strictly.

Used by tests/book/test_strictness.py (each kind of defect must fail the build) and
tests/book/test_launch_buttons.py (the launch buttons of a built page).
"""

import importlib.util
import pathlib
import shutil
import subprocess

ROOT = pathlib.Path(__file__).resolve().parents[2]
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

def build(tmp_path, extra, env=None):
    """Build a one-page book in ``tmp_path`` whose page is HEADER + ``extra``; return (exit code, log)."""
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
