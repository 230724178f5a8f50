"""Running notebooks in the tests: a fresh kernel per notebook, the text of a cell's outputs, a page copied out.

Shared by tests/test_notebooks.py and tests/book/test_users_audit.py (a test module does not import another).
"""

import asyncio
import os
import pathlib
import sys
from concurrent.futures import ThreadPoolExecutor

ROOT = pathlib.Path(__file__).resolve().parents[1]
if str(ROOT / "book" / "_ext") not in sys.path:
    sys.path.insert(0, str(ROOT / "book" / "_ext"))
import curvlib_notebook  # noqa: E402


def execute(nb_path):
    """Run the notebook at ``nb_path`` top to bottom in a fresh python3 kernel; return the executed notebook."""
    import nbclient
    import nbformat

    nb = nbformat.read(nb_path, as_version=4)
    env = {k: v for k, v in os.environ.items() if not k.startswith("CURVLIB_")}
    client = nbclient.NotebookClient(nb, timeout=300, kernel_name="python3",
                                     resources={"metadata": {"path": str(nb_path.parent)}})
    # env: the kernel's environment (no book-build marker, no views folder), given to the kernel rather than
    # set here. The run gets a thread and an event loop of its own, closed afterwards: it works beside a
    # running loop (Playwright's, in the same session) and several notebooks can run side by side.

    def run():
        loop = asyncio.new_event_loop()
        try:
            loop.run_until_complete(client.async_execute(env=env))
        finally:
            loop.run_until_complete(loop.shutdown_asyncgens())
            loop.close()

    with ThreadPoolExecutor(max_workers=1) as pool:
        pool.submit(run).result()
    return nb


def outputs(cell):
    """The text a cell shows: its streams and its HTML outputs, joined."""
    return "".join("".join(o.get("text", "")) + "".join(o.get("data", {}).get("text/html", "")) for o in cell.get("outputs", []))


def copy_out(student_root, tmp_path, page):
    """The student notebook of ``page`` (from the student sources at ``student_root``), written alone into
    ``tmp_path/empty``; returns its path."""
    folder = tmp_path / "empty"
    folder.mkdir(exist_ok=True)
    nb = curvlib_notebook.page_to_notebook(student_root / "book" / f"{page}.md", curvlib_notebook.Book(student_root))
    path = folder / f"{page}.ipynb"
    curvlib_notebook.write_notebook(nb, path)
    return path
