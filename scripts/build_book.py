"""Build the book strictly: every page executed, any warning fails.

Used by `make book` and by the test suite (tests/book), so both build the
same way. Clears the execution cache when the library changed
(scripts/cache_guard.py), runs `jupyter-book build . --all -W --keep-going`
and keeps the full log in _build/build.log.
"""

import os
import pathlib
import subprocess
import sys

root = pathlib.Path(__file__).resolve().parent.parent
bindir = pathlib.Path(sys.executable).parent
env = dict(os.environ)
env["PATH"] = f"{bindir}{os.pathsep}{env.get('PATH', '')}"
env.setdefault("VTK_DEFAULT_OPENGL_WINDOW", "vtkEGLRenderWindow")
env.setdefault("PYVISTA_OFF_SCREEN", "true")
env.setdefault("PYVISTA_JUPYTER_BACKEND", "static")
# notebooks draw matplotlib figures inline (an Agg backend would silently drop every plt.show())
env["MPLBACKEND"] = "module://matplotlib_inline.backend_inline"
env.setdefault("PYDEVD_DISABLE_FILE_VALIDATION", "1")

subprocess.run([sys.executable, str(root / "scripts" / "cache_guard.py")], check=True, cwd=root)
cmd = [str(bindir / "jupyter-book"), "build", ".", "--builder", "html", "-W", "--keep-going", "--all"]
log = root / "_build" / "build.log"
with open(log, "w") as out:
    proc = subprocess.Popen(cmd, cwd=root, env=env, stdout=subprocess.PIPE, stderr=subprocess.STDOUT, text=True)
    for line in proc.stdout:
        out.write(line)
        sys.stdout.write(line)
    code = proc.wait()
if code:
    sys.exit(f"book build failed (exit {code}); full log: {log}")
print(f"\nThe book is at: file://{root / '_build' / 'html' / 'index.html'}")
