"""Build the book strictly: every page executed, any warning fails.

Used by `make book` and by the test suite (tests/book), so both build the
same way. Clears the execution cache when the library changed
(scripts/cache_guard.py), runs `jupyter-book build . --all -W --keep-going`
and keeps the full log in _build/build.log.
"""

import pathlib
import subprocess
import sys

from _jb import book_env, jupyter_book_cmd  # scripts/_jb.py: the command and environment of every book build

root = pathlib.Path(__file__).resolve().parent.parent
env = book_env()

subprocess.run([sys.executable, str(root / "scripts" / "cache_guard.py")], check=True, cwd=root)
cmd = jupyter_book_cmd(".")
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
