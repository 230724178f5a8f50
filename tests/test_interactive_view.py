"""3D views show wherever the cell runs: linked files in the book's build, embedded pages anywhere else."""

import html
import importlib.util
import json
import os
import pathlib
import re
import subprocess
import sys

ROOT = pathlib.Path(__file__).resolve().parents[1]

SCRIPT = """
import json, sys
import curvlib, curvlib.plotting
s = curvlib.shapes.icosphere(2)
view = curvlib.plotting.interactive_view(s.V, s.F, s.V[:, 2], name="outside", title="z", caption="a sphere")
print(json.dumps({"html": view._repr_html_(), "path": None if view.path is None else str(view.path)}))
"""


def _run(cwd, **env):
    base = {k: v for k, v in os.environ.items() if not k.startswith("CURVLIB_")}
    base.update(env, VTK_DEFAULT_OPENGL_WINDOW="vtkEGLRenderWindow", PYVISTA_OFF_SCREEN="true")
    proc = subprocess.run([sys.executable, "-c", SCRIPT], cwd=cwd, env=base, capture_output=True, text=True,
                          check=True)
    return json.loads(proc.stdout.strip().splitlines()[-1])


def test_view_outside_the_book_is_embedded(tmp_path):
    """A notebook copied out of the repository: the view must not point at a file that is not there."""
    out = _run(tmp_path)
    frame = re.search(r"<iframe[^>]*>", out["html"]).group(0)
    assert ' src="' not in frame and "srcdoc=" in frame
    page = html.unescape(re.search(r'srcdoc="([^"]*)"', frame).group(1))
    assert page.startswith("<!DOCTYPE html>") and 'id="curvlib-data"' in page
    assert "getContext(\"webgl\"" in page                      # the viewer script itself is inlined
    data = json.loads(re.search(r'<script id="curvlib-data" type="application/json">(.*?)</script>', page, re.S).group(1))
    assert len(data["faces"]) > 100 and len(data["positions"]) > 100
    assert out["path"] is None and list(tmp_path.iterdir()) == []   # nothing written beside the notebook


def test_view_inside_a_checkout_but_outside_the_build_is_embedded():
    """_build/notebooks/*/book/*.ipynb lie under the repository's _config.yml: still embedded."""
    folder = ROOT / "_build" / "notebooks-test-cwd"
    folder.mkdir(parents=True, exist_ok=True)
    try:
        assert "srcdoc=" in _run(folder)["html"]
    finally:
        folder.rmdir()


def test_view_in_the_book_build_is_a_linked_file(tmp_path):
    out = _run(tmp_path, CURVLIB_BOOK_BUILD="1", CURVLIB_VIEWS_DIR=str(tmp_path / "views"))
    assert 'src="../views/outside.html"' in out["html"] and "srcdoc" not in out["html"]
    assert pathlib.Path(out["path"]) == tmp_path / "views" / "outside.html"
    assert 'id="curvlib-data"' in (tmp_path / "views" / "outside.html").read_text()


def test_the_book_extension_marks_the_build(monkeypatch):
    """The kernels that execute the pages inherit CURVLIB_BOOK_BUILD from the Sphinx process."""
    monkeypatch.delenv("CURVLIB_BOOK_BUILD", raising=False)
    spec = importlib.util.spec_from_file_location("curvlib_book", ROOT / "book" / "_ext" / "curvlib_book.py")
    ext = importlib.util.module_from_spec(spec)
    spec.loader.exec_module(ext)

    class App:
        def connect(self, *args, **kwargs):
            pass

        def add_js_file(self, *args, **kwargs):
            pass

        def add_css_file(self, *args, **kwargs):
            pass

    ext.setup(App())
    assert os.environ.get("CURVLIB_BOOK_BUILD") == "1"
