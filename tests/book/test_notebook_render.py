"""The notebooks as JupyterLab shows them: nbconvert's HTML export, opened offline in Chromium.

Every page is converted as `make notebooks` converts it (book/_ext/curvlib_notebook.py),
exported to HTML with nbconvert's lab template, and typeset with the vendored
MathJax 3 configured as JupyterLab does (``$`` and ``$$`` delimiters, no book
macros). The rendered Markdown must hold no raw MyST fence or role and no
formula that MathJax reports as an error or draws in red (an undefined macro
such as ``\\II``). No book build is needed: only the sources and _vendor/.

Needs Chromium; marked ``book`` like the other browser checks.
"""

import pathlib
import re
import sys

import pytest

from ._browser import export
from .conftest import chromium_path

ROOT = pathlib.Path(__file__).resolve().parents[2]
sys.path.insert(0, str(ROOT / "book" / "_ext"))
import curvlib_notebook  # noqa: E402

pytestmark = pytest.mark.book
PAGES = sorted(p.stem for p in (ROOT / "book").glob("*.md"))
ARGS = ["--no-sandbox", "--disable-gpu", "--disable-quic", "--no-first-run", "--disable-background-networking",
        "--disable-component-update", "--disable-sync"]


@pytest.fixture(scope="module")
def tab(tmp_path_factory, pw):
    context = pw.chromium.launch_persistent_context(str(tmp_path_factory.mktemp("profile")), headless=True,
                                                    executable_path=chromium_path(), args=ARGS)
    page = context.new_page()
    page.route("**/*", lambda route: route.continue_() if route.request.url.startswith(("file:", "data:", "about:"))
               else route.abort())
    yield page
    context.close()


@pytest.mark.parametrize("page", PAGES)
def test_notebook_markdown_renders_like_jupyterlab(tab, tmp_path, page):
    nb = curvlib_notebook.page_to_notebook(ROOT / "book" / f"{page}.md", curvlib_notebook.Book(ROOT))
    html = export(nb, tmp_path / f"{page}.html")
    tab.goto(html.as_uri(), wait_until="load")
    tab.wait_for_function("() => window.MathJax && MathJax.startup && MathJax.startup.promise", timeout=30000)
    tab.evaluate("() => MathJax.startup.promise")
    errors = tab.locator("[data-mml-node='merror'], mjx-merror").count()
    red = tab.evaluate("""() => Array.from(document.querySelectorAll('mjx-container [fill="red"], mjx-container [color="red"]'))
                                  .map(e => e.textContent || e.getAttribute('data-c') || '?').length""")
    assert errors == 0, f"{page}: MathJax reports {errors} formula errors"
    assert red == 0, f"{page}: {red} formula parts drawn in red (an undefined macro?)"
    text = tab.evaluate("""() => { const r = document.body.cloneNode(true);
        r.querySelectorAll('pre, code, .jp-CodeCell, script, style, mjx-container').forEach(e => e.remove());
        return r.innerText; }""")
    fence = re.search(r"(`{3,}|:{3,})\{[\w:.-]+\}", text)
    role = re.search(r"\{[\w:.-]+\}`", text)
    assert not fence, f"{page}: raw MyST fence in the rendered notebook: {text[fence.start():fence.end() + 40]!r}"
    assert not role, f"{page}: raw MyST role in the rendered notebook: {text[role.start():role.end() + 40]!r}"
    assert tab.locator("mjx-container").count() > 0 or "$" not in "".join(
        c.source for c in nb.cells if c.cell_type == "markdown"), f"{page}: no formula was typeset"
