"""How the book is built: the jupyter-book command and its environment, in one place.

Shared by scripts/build_book.py (`make book`), scripts/build_page.py,
scripts/student_edition.py (`make student`) and tests/book/test_strictness.py,
so that every build of the book, whole, one page, student edition or a
throw-away test book, runs the same command in the same environment.
(The Makefile exports the same rendering variables for the pytest that
`make test` runs; the builds no longer depend on them.)
"""

import os
import pathlib
import sys

BINDIR = pathlib.Path(sys.executable).parent  # the venv's bin/: jupyter-book, and the kernel's python

# headless rendering: VTK through EGL (Mesa llvmpipe), no X server; static PyVista output.
# A caller's own setting wins.
RENDERING = {
    "VTK_DEFAULT_OPENGL_WINDOW": "vtkEGLRenderWindow",
    "PYVISTA_OFF_SCREEN": "true",
    "PYVISTA_JUPYTER_BACKEND": "static",
    "PYDEVD_DISABLE_FILE_VALIDATION": "1",
}
# notebooks draw matplotlib figures inline whatever the caller has set (an Agg backend
# would silently drop every plt.show())
MPLBACKEND = "module://matplotlib_inline.backend_inline"


def book_env(base=None):
    """The environment of a book build: `base` (default os.environ) with the venv's bin/ first on PATH,
    the headless rendering variables (unless set) and the inline matplotlib backend."""
    env = dict(os.environ if base is None else base)
    env["PATH"] = f"{BINDIR}{os.pathsep}{env.get('PATH', '')}"
    for key, value in RENDERING.items():
        env.setdefault(key, value)
    env["MPLBACKEND"] = MPLBACKEND
    return env


def jupyter_book_cmd(source=".", *extra, all_pages=True):
    """``jupyter-book build <source>`` strictly: HTML, every warning an error, all of them reported.

    `all_pages` rewrites every page (``--all``); `extra` arguments are appended.
    """
    cmd = [str(BINDIR / "jupyter-book"), "build", str(source), "--builder", "html", "-W", "--keep-going"]
    return cmd + (["--all"] if all_pages else []) + [str(a) for a in extra]
