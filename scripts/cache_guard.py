"""Keep the notebook execution cache only while it is safe to reuse.

Jupyter Book's cache (jupyter-cache) is keyed on the code cells of a page and
knows nothing about the library those cells import. This script hashes
everything a page's output can depend on besides its own cells (curvlib's
sources, the pinned environment, the book configuration) and deletes the
cache when that hash changes, or when the generated 3D views that cached
outputs refer to are missing. A page is therefore re-executed whenever the
library changes, and reused otherwise.
"""

import hashlib
import pathlib
import shutil

root = pathlib.Path(__file__).resolve().parent.parent
cache = root / "_build" / ".jupyter_cache"
views = root / "_build" / ".views"
stamp = root / "_build" / ".cache-key"

h = hashlib.sha256()
files = sorted((root / "curvlib").rglob("*.py")) + sorted((root / "curvlib").rglob("*.js")) + [
    root / "requirements.txt", root / "_config.yml", root / "package-lock.json", root / "scripts" / "build_book.py"]
for path in files:
    if path.exists():
        h.update(str(path.relative_to(root)).encode())
        h.update(path.read_bytes())
key = h.hexdigest()

old = stamp.read_text().strip() if stamp.exists() else None
if old != key or not views.is_dir():
    if cache.exists():
        print("library or configuration changed: clearing the notebook execution cache")
    shutil.rmtree(cache, ignore_errors=True)
    shutil.rmtree(views, ignore_errors=True)
views.mkdir(parents=True, exist_ok=True)
(views / "views").mkdir(exist_ok=True)
stamp.parent.mkdir(exist_ok=True)
stamp.write_text(key + "\n")
