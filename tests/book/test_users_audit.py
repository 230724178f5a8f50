"""What a student sees, on both editions, in an ordinary Chromium (the gaps the other browser tests left).

Issue 16 asks for tests that see what users see. tests/book/test_book.py opens
every page of the reader edition (math, images, views, animations, network);
test_as_users_see_it.py checks search, the download menu and the 3D views on
the reader edition; test_notebook_render.py and tests/test_notebooks.py check
the notebooks. What none of them did, and this file does:

* every page (including the general index, the Proof Index, the module index,
  the search page and the API page) of the reader edition, and every page of
  the student edition whose content or assets differ from the reader's: no
  console error of any kind, no failed or network request; dark mode when the
  system is dark, with readable text; no horizontal overflow at 390 x 844;
* search typed into the search box, as a user does, on both editions;
* the download menu of the student edition delivers the student notebook;
* wheel and touch over a 3D view of the student edition;
* a 3D view in a notebook run by a kernel, exported by nbconvert and opened
  offline, shows and turns (the render test only sees notebooks without outputs);
* (slow) every student notebook, copied into an empty folder, runs top to
  bottom in a fresh kernel.

The browser is the Debian Chromium with no --allow-file-access-from-files or
other relaxing flag, and every request that is not file:, data:, about: or
blob: is aborted.
"""

import pathlib
import re

import pytest

from .. import _notebooks
from ._browser import ARGS, blank, check_download, check_phone, check_view_respects_the_page, export

ROOT = pathlib.Path(__file__).resolve().parents[2]
pytestmark = pytest.mark.book
LOCAL = ("file:", "data:", "about:", "blob:")
MIN_CONTRAST = 3.0  # WCAG's floor for large text and UI parts; "unreadable" dark-on-dark text is far below it

# the WCAG contrast of every visible piece of text against the background it is drawn on (the composited
# background colours of its ancestors; text over a background image is skipped, it cannot be judged this way)
CONTRAST = """(minimum) => {
  const parse = c => { const m = c.match(/rgba?\\(([^)]+)\\)/); if (!m) return null;
    const p = m[1].split(/[\\s,\\/]+/).filter(Boolean).map(Number); return [p[0], p[1], p[2], p.length > 3 ? p[3] : 1]; };
  const over = (top, base) => [0, 1, 2].map(i => top[i] * top[3] + base[i] * (1 - top[3]));
  const lum = rgb => { const f = v => { v /= 255; return v <= 0.03928 ? v / 12.92 : Math.pow((v + 0.055) / 1.055, 2.4); };
    return 0.2126 * f(rgb[0]) + 0.7152 * f(rgb[1]) + 0.0722 * f(rgb[2]); };
  const memo = new Map();
  const background = el => {   // null: drawn over an image
    if (!el) return [255, 255, 255];
    if (memo.has(el)) return memo.get(el);
    const s = getComputedStyle(el), c = parse(s.backgroundColor);
    let out;
    if (s.backgroundImage !== 'none' && !s.backgroundImage.startsWith('linear-gradient')) out = null;
    else if (c && c[3] >= 1) out = c.slice(0, 3);
    else { const below = background(el.parentElement); out = below && c && c[3] > 0 ? over(c, below) : below; }
    memo.set(el, out); return out; };
  const skip = 'svg, mjx-container, mjx-assistive-mml, script, style, noscript, .visually-hidden, .sr-only, [hidden]';
  const bad = [], walker = document.createTreeWalker(document.body, NodeFilter.SHOW_TEXT), seen = new Set();
  for (let n = walker.nextNode(); n; n = walker.nextNode()) {
    const el = n.parentElement;
    if (!el || seen.has(el) || !/[\\p{L}\\p{N}]/u.test(n.textContent)) continue;   // words and numbers, not a lone "+"
    seen.add(el);
    if (el.closest(skip) || !el.getClientRects().length) continue;
    const s = getComputedStyle(el), r = el.getBoundingClientRect();
    if (s.visibility !== 'visible' || parseFloat(s.opacity) === 0 || r.width < 2 || r.height < 2) continue;
    const bg = background(el); if (!bg) continue;
    const fg = over(parse(s.color), bg);
    const [a, b] = [lum(fg), lum(bg)].sort((x, y) => y - x), ratio = (a + 0.05) / (b + 0.05);
    if (ratio < minimum) bad.push(`${el.tagName.toLowerCase()}.${el.className} "${n.textContent.trim().slice(0, 40)}" `
                                  + `${s.color} on rgb(${bg.map(Math.round)}) ${ratio.toFixed(2)}`);
  }
  return bad; }"""

# what sticks out to the right of a narrow viewport, outside any element that scrolls sideways by itself
OVERFLOW = """() => {
  const width = document.documentElement.clientWidth, out = [], memo = new Map();
  const clipped = el => {   // inside an element that scrolls or clips sideways by itself
    if (!el || el === document.body) return false;
    if (memo.has(el)) return memo.get(el);
    const v = getComputedStyle(el).overflowX !== 'visible' || clipped(el.parentElement);
    memo.set(el, v); return v; };
  if (document.documentElement.scrollWidth > width + 1)
    for (const el of document.body.querySelectorAll('*')) {
      const r = el.getBoundingClientRect();
      if (r.right <= width + 1 || r.width === 0) continue;
      if (!clipped(el.parentElement)) out.push(`${el.tagName.toLowerCase()}.${String(el.className).slice(0, 40)} right=${Math.round(r.right)}`);
      if (out.length >= 4) break;
    }
  return {scroll: document.documentElement.scrollWidth, width, out}; }"""


def every_page(html):
    """Every page of a built book: book/*.html and the top-level pages (index.html only redirects)."""
    top = [p.stem for p in sorted(html.glob("*.html")) if p.name != "index.html"]
    return [f"book/{p.stem}" for p in sorted(html.glob("book/*.html"))] + top


def _watch(tab, problems):
    def route(r):
        if r.request.url.startswith(LOCAL):
            r.continue_()
        else:
            problems.append(f"network request: {r.request.url}")
            r.abort()
    tab.route("**/*", route)
    tab.on("pageerror", lambda exc: problems.append(f"uncaught: {exc}"))
    tab.on("console", lambda msg: problems.append(f"console.error: {msg.text} @ {msg.location.get('url', '')}")
           if msg.type == "error" else None)
    tab.on("requestfailed", lambda req: problems.append(f"failed: {req.url} ({req.failure})")
           if req.url.startswith(LOCAL) else None)


def _settle(tab):
    """Wait for what the page does after its load event: MathJax, the widget manager, lazily loaded views."""
    if tab.locator("script[src*='mathjax/tex-']").count():
        tab.wait_for_function("() => window.MathJax && MathJax.startup && MathJax.startup.promise", timeout=30000)
        tab.evaluate("() => MathJax.startup.promise")
    n_views = tab.locator("script[type='application/vnd.jupyter.widget-view+json']").count()
    if n_views:
        tab.wait_for_function(f"() => document.querySelectorAll('.jupyter-widgets').length >= {n_views}", timeout=30000)
    lazy = tab.locator("iframe[loading='lazy']")
    for i in range(lazy.count()):  # bring lazily loaded 3D views in, so that their errors count too
        lazy.nth(i).scroll_into_view_if_needed()
    if lazy.count():
        try:
            tab.wait_for_load_state("networkidle", timeout=10000)
        except Exception:  # a page that keeps loading is reported by the checks, not here
            pass


def check_pages(context, html, pages):
    """{page: [problems]} for every page: console errors, dark mode and its contrast, overflow at 390 x 844.

    `context` is a browser context whose system colour scheme is dark: the book follows the system
    (default_mode: auto), so every page must come up dark and readable."""
    found = {}
    for page in pages:
        problems = []
        tab = context.new_page()
        _watch(tab, problems)
        tab.goto((html / f"{page}.html").as_uri(), wait_until="load", timeout=60000)
        _settle(tab)
        try:
            tab.wait_for_function("() => document.documentElement.dataset.theme === 'dark'", timeout=20000)
            bad = tab.evaluate(CONTRAST, MIN_CONTRAST)
            if bad:
                problems.append(f"dark mode: {len(bad)} pieces of text below contrast {MIN_CONTRAST}: {bad[:3]}")
        except Exception:
            theme = tab.evaluate("() => document.documentElement.dataset.theme")
            problems.append(f"dark mode: the page stays {theme!r} on a system in dark mode")
        tab.set_viewport_size({"width": 390, "height": 844})
        tab.wait_for_timeout(300)
        wide = tab.evaluate(OVERFLOW)
        if wide["scroll"] > wide["width"] + 1:
            problems.append(f"390x844: the page is {wide['scroll']} px wide; sticking out: {wide['out']}")
        tab.close()
        if problems:
            found[page] = problems
    return found


def _article_and_assets(path):
    text = path.read_text(errors="replace")
    article = re.search(r"<article.*?</article>", text, re.S)
    return (article.group(0) if article else text), sorted(re.findall(r'(?:src|href)="([^"]*_static/[^"]*)"', text))


def student_pages(reader, student):
    """The student edition's pages that could look or behave otherwise than the reader's: content or assets
    differ (all of them if the two editions' _static folders hold different files)."""
    pages = every_page(student)
    static = lambda html: sorted(str(p.relative_to(html)) for p in (html / "_static").rglob("*"))  # noqa: E731
    if static(reader) != static(student):
        return pages
    return [p for p in pages if not (reader / f"{p}.html").exists()
            or _article_and_assets(reader / f"{p}.html") != _article_and_assets(student / f"{p}.html")]


def check_typed_search(context, html, term="curvature"):
    """Type a term into the search box of a page, press Enter: results, with snippets or cleanly without."""
    problems = []
    tab = context.new_page()
    _watch(tab, problems)
    tab.goto((html / "book" / "intro.html").as_uri(), wait_until="load")
    tab.locator("button.search-button__button:visible").first.click()
    box = tab.locator("input[name='q']:visible").first
    box.fill(term)
    box.press("Enter")
    tab.wait_for_url(re.compile(r"search\.html\?q=" + term), timeout=15000)
    tab.wait_for_selector("#search-results li", timeout=30000)
    tab.wait_for_function("() => /found|matching/i.test((document.querySelector('#search-results') || {}).innerText || '')",
                          timeout=30000)
    tab.wait_for_timeout(1500)  # summaries, if the page fetches any, would arrive (or fail) now
    hits = tab.evaluate("""() => Array.from(document.querySelectorAll('#search-results li')).map(li => ({
        href: (li.querySelector('a') || {}).href || '', context: li.querySelector('.context') ?
        li.querySelector('.context').innerText.trim() : null}))""")
    tab.close()
    assert len(hits) >= 5, f"typing {term!r} found only {len(hits)} pages"
    assert not problems, f"search from file:// logs: {problems[:3]}"
    for hit in hits:
        target = pathlib.Path(hit["href"].split("#")[0].split("?")[0].removeprefix("file://"))
        assert target.is_file(), f"a search hit links to a missing page: {hit['href']}"
        assert hit["context"] is None or hit["context"], f"an empty snippet box under {hit['href']}"
    return hits


# ----------------------------------------------------------------------------- pytest


@pytest.fixture(scope="module")
def plain(tmp_path_factory, pw):
    from .conftest import chromium_path

    contexts = []

    def launch(**options):
        options.setdefault("viewport", {"width": 1200, "height": 900})
        context = pw.chromium.launch_persistent_context(str(tmp_path_factory.mktemp("audit-profile")),
                                                        executable_path=chromium_path(), headless=True, args=ARGS,
                                                        accept_downloads=True, **options)
        contexts.append(context)
        return context
    yield launch
    for context in contexts:
        try:
            context.close()
        except Exception:  # already closed by a check
            pass


@pytest.fixture(scope="module")
def editions(built_book, student_book):
    return {"reader": built_book, "student": student_book}


@pytest.mark.parametrize("edition", ["reader", "student"])
def test_every_page_clean_dark_and_narrow(editions, plain, edition):
    """No console error, readable text in dark mode, no sideways scrolling at 390 x 844: every page of the
    reader edition, and every page of the student edition whose content or assets differ from the reader's."""
    html = editions[edition]
    if edition == "reader":
        pages = every_page(html)
        assert {"book/api", "genindex", "prf-prf", "py-modindex", "search"} <= set(pages), pages
    else:
        pages = student_pages(editions["reader"], html)
        assert "book/exercises" in pages, pages   # its solutions are gone: it must differ
    found = check_pages(plain(color_scheme="dark"), html, pages)
    assert not found, f"{edition} edition, {len(found)} of {len(pages)} pages:\n" + "\n".join(
        f"{page}: {p}" for page, ps in found.items() for p in ps)


@pytest.mark.parametrize("edition", ["reader", "student"])
def test_typed_search(editions, plain, edition):
    hits = check_typed_search(plain(), editions[edition])
    if edition == "student":
        assert not any("instructors" in h["href"] for h in hits), "the student search finds the instructors' page"


def test_student_download_menu_delivers_the_student_notebook(editions, plain, tmp_path):
    from ._solutions import solution_lines

    needles = solution_lines()["exercises"]
    context = plain()
    (tmp_path / "s").mkdir()
    (tmp_path / "r").mkdir()
    student = check_download(context, editions["student"], "book/exercises", tmp_path / "s")
    reader = check_download(context, editions["reader"], "book/exercises", tmp_path / "r")
    as_text = lambda nb: "\n".join("".join(c["source"]) for c in nb["cells"])  # noqa: E731
    assert any(line in as_text(reader) for line in needles), "no solution in the reader's notebook: the check is blind"
    leaked = [line for line in needles if line in as_text(student)]
    assert not leaked, f"the student edition's download holds solutions: {leaked[:3]}"
    stubs = [c for c in student["cells"] if "curvlib-exercise" in c["metadata"].get("tags", [])]
    assert len(stubs) >= 5 and all("NotImplementedError" in "".join(c["source"]) for c in stubs)


def test_student_3d_view_lets_the_page_scroll(editions, plain):
    context = plain()
    check_view_respects_the_page(context, editions["student"], "book/gaussian-curvature")
    check_phone(plain, editions["student"], "book/gaussian-curvature")


# ----------------------------------------------------------------------------- notebooks outside the book


def check_exported_views(context, html_path):
    """Open nbconvert's HTML of an executed notebook offline: every 3D view draws, and turns when dragged."""
    problems = []
    tab = context.new_page()
    _watch(tab, problems)
    tab.goto(html_path.as_uri(), wait_until="load")
    views = tab.locator("iframe.curvlib-3d")
    assert views.count() > 0, "no 3D view in the exported notebook"
    for i in range(views.count()):
        view = views.nth(i)
        view.scroll_into_view_if_needed()
        view.element_handle().content_frame().wait_for_selector("body[data-ready='1'] canvas", timeout=30000)
        tab.wait_for_timeout(300)
        before = view.screenshot()
        assert not blank(before), f"3D view {i} of the exported notebook is blank"
        box = view.bounding_box()
        cx, cy = box["x"] + box["width"] / 2, box["y"] + box["height"] / 2
        tab.mouse.move(cx, cy)
        tab.mouse.down()
        tab.mouse.move(cx + 120, cy + 40, steps=8)
        tab.mouse.up()
        tab.wait_for_timeout(600)
        assert view.screenshot() != before, f"3D view {i} of the exported notebook does not turn when dragged"
    # nbconvert's lab template itself asks a CDN for require.js (JupyterLab does not): not the notebook's doing
    own = [p for p in problems if "cdnjs.cloudflare.com/ajax/libs/require.js" not in p]
    assert not own, own[:3]
    tab.close()


def test_a_3d_view_shows_in_the_exported_notebook(plain, tmp_path):
    """A cell that calls interactive_view(), run by a kernel in an empty folder, exported by nbconvert (lab)."""
    import nbformat


    folder = tmp_path / "empty"
    folder.mkdir()
    path = folder / "view.ipynb"
    nbformat.write(nbformat.v4.new_notebook(cells=[nbformat.v4.new_code_cell(
        "import curvlib, curvlib.plotting\ns = curvlib.shapes.icosphere(2)\n"
        "curvlib.plotting.interactive_view(s.V, s.F, s.V[:, 2], name='audit', title='z', caption='a sphere')")],
        metadata={"kernelspec": {"name": "python3", "display_name": "Python 3", "language": "python"}}), path)
    nb = _notebooks.execute(path)
    assert [p.name for p in folder.iterdir()] == ["view.ipynb"], "the view wrote files beside the notebook"
    check_exported_views(plain(), export(nb, tmp_path / "view.html"))


@pytest.fixture(scope="module")
def student_root(tmp_path_factory):
    import importlib.util

    spec = importlib.util.spec_from_file_location("student_edition", ROOT / "scripts" / "student_edition.py")
    student_edition = importlib.util.module_from_spec(spec)
    spec.loader.exec_module(student_edition)
    src, _ = student_edition.student_sources(tmp_path_factory.mktemp("student") / "src")
    return src


STUDENT_PAGES = sorted(p.stem for p in (ROOT / "book").glob("*.md") if p.stem != "instructors")


@pytest.fixture(scope="module")
def student_runs(request, student_root, tmp_path_factory):
    """Every selected student notebook, each copied into an empty folder of its own and executed in a fresh
    kernel, two kernels at a time (the machine has two cores): {page: (path, executed notebook or exception)}."""
    from concurrent.futures import ThreadPoolExecutor


    def run(page):
        path = _notebooks.copy_out(student_root, tmp_path_factory.mktemp(page), page)
        try:
            return page, (path, _notebooks.execute(path))
        except Exception as exc:  # noqa: BLE001 - reported by the test of that page
            return page, (path, exc)

    selected = [item.callspec.params["page"] for item in request.session.items
                if getattr(item, "originalname", "") == "test_every_student_notebook_runs_copied_out"]
    with ThreadPoolExecutor(max_workers=2) as pool:
        return dict(pool.map(run, selected))


@pytest.mark.slow  # every page again in a kernel, as long as executing the book: 12.5 min in all at load ~8
@pytest.mark.parametrize("page", STUDENT_PAGES)
def test_every_student_notebook_runs_copied_out(student_runs, plain, tmp_path, page):
    """Copied into an empty folder, run top to bottom in a fresh kernel: no error, nothing on stderr, the
    check cells say "not implemented yet", every 3D view is embedded and shows in nbconvert's HTML."""

    path, nb = student_runs[page]
    if isinstance(nb, BaseException):
        raise nb          # nbclient raised on the first cell error
    stderr = [o.get("text", "") for c in nb.cells for o in c.get("outputs", []) if o.get("name") == "stderr"]
    assert not stderr, f"{page}: the notebook writes to stderr: {stderr[:2]}"
    for cell in nb.cells:
        if "curvlib-check" in cell.metadata.get("tags", []):
            assert "not implemented yet" in _notebooks.outputs(cell), _notebooks.outputs(cell)[:300]
    views = [c for c in nb.cells if "curvlib-3d" in _notebooks.outputs(c)]
    for cell in views:
        assert "srcdoc=" in _notebooks.outputs(cell) and 'src="../views/' not in _notebooks.outputs(cell), f"{page}: a view links a file"
    assert not (path.parent / "views").exists(), f"{page}: the notebook wrote a views/ folder beside itself"
    if views:
        # glued values JupyterLab cannot show are test_glued_values_show_in_jupyterlab's business: left out here
        for cell in nb.cells:
            cell["outputs"] = [o for o in cell.get("outputs", []) if not _papermill_only(o)]
        check_exported_views(plain(), export(nb, tmp_path / f"{page}.html"))


# the output types JupyterLab renders out of the box; an output with none of them shows as
# "No renderer could be found for output. It has the following MIME types: ..."
LAB_MIMETYPES = {"text/plain", "text/html", "text/markdown", "text/latex", "image/png", "image/jpeg", "image/gif",
                 "image/svg+xml", "image/bmp", "application/json", "application/javascript", "application/pdf",
                 "application/vnd.jupyter.widget-view+json", "application/vnd.jupyter.stderr",
                 "application/vnd.jupyter.stdout"}


def _papermill_only(output):
    return output.get("output_type") in ("display_data", "execute_result") and not set(output.get("data", {})) & LAB_MIMETYPES


def test_glued_values_show_in_jupyterlab(tmp_path):
    """A notebook's setup cell, then a glue() call as the pages make it: every output is one JupyterLab can show."""
    import sys

    import nbformat


    sys.path.insert(0, str(ROOT / "book" / "_ext"))
    import curvlib_notebook

    folder = tmp_path / "empty"
    folder.mkdir()
    path = folder / "glue.ipynb"
    nbformat.write(nbformat.v4.new_notebook(cells=[curvlib_notebook._setup_cell(None), nbformat.v4.new_code_cell(
        'from myst_nb import glue\nglue("gap", "17.7", display=False)\nprint("done")')],
        metadata={"kernelspec": {"name": "python3", "display_name": "Python 3", "language": "python"}}), path)
    nb = _notebooks.execute(path)
    assert "done" in "".join(o.get("text", "") for o in nb.cells[1].outputs), "the glue cell did not run"
    unshown = [sorted(o["data"]) for c in nb.cells for o in c.get("outputs", []) if _papermill_only(o)]
    assert not unshown, f"outputs JupyterLab shows as 'No renderer could be found': {unshown}"
