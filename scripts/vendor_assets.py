"""Copy the browser assets the book needs from node_modules/ into _vendor/.

_vendor/ is a Sphinx static path (see _config.yml), so these files end up in
_build/html/_static/ and every page loads them locally: the built book needs
no network to show its math (MathJax 3, SVG output: no web fonts) or its
widgets (RequireJS and the ipywidgets HTML manager).

All of MathJax's es5/ tree is copied: the pages load the smaller tex-svg.js
component (_config.yml, mathjax_path), whose autoload extension fetches a TeX
extension a formula needs (\\boldsymbol: input/tex/extensions/boldsymbol.js)
from the same folder, by a <script> tag, which file:// allows;
tests/book/test_notebook_render.py uses tex-svg-full.js. Font Awesome is
not vendored here: the theme ships its webfonts (book/_ext/curvlib_book.py).
"""

import pathlib
import shutil
import sys

root = pathlib.Path(__file__).resolve().parent.parent
nm, out = root / "node_modules", root / "_vendor"
copies = {
    nm / "mathjax" / "es5": out / "mathjax",
    nm / "requirejs" / "require.js": out / "require.min.js",
    nm / "@jupyter-widgets" / "html-manager" / "dist": out / "@jupyter-widgets" / "html-manager" / "dist",
}
missing = [str(src) for src in copies if not src.exists()]
if missing:
    sys.exit("missing npm assets (run `npm ci`): " + ", ".join(missing))
shutil.rmtree(out, ignore_errors=True)
out.mkdir()
for src, dst in copies.items():
    if src.is_dir():
        shutil.copytree(src, dst, ignore=shutil.ignore_patterns("*.map", "*.txt", "*.md"))
    else:
        shutil.copy2(src, dst)
(out / ".stamp").write_text("vendored\n")
print(f"vendored {len(copies)} assets into {out.relative_to(root)}/")
