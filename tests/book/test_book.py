"""The book as a test suite: a strict build, then every page checked in a real browser.

The build (scripts/build_book.py) executes every page and fails on a cell
error, on anything a cell prints to stderr (Python warnings, VTK messages),
on any Sphinx warning and on a broken cross-reference. The browser checks
open each built page from file:// with all network requests blocked, and
fail if math is left as raw TeX, an image or a 3D view is missing or blank,
a page asks for anything from the network, or our own JavaScript reports an
error. Screenshots land in _build/screenshots/.
"""

import pathlib
import re

import pytest

from ._browser import blank
from .conftest import SHOTS

pytestmark = pytest.mark.book

RAW_TEX = re.compile(r"\$\$|\\\(|\\\[|\\begin\{|\\frac|\\kappa|\\theta")


def pages():
    """Every page of the table of contents (known without building)."""
    import yaml

    root = pathlib.Path(__file__).resolve().parents[2]
    toc = yaml.safe_load((root / "_toc.yml").read_text())
    files = [toc["root"]]
    for part in toc.get("parts", []):
        files += [c["file"] for c in part.get("chapters", [])]
    return files


def test_build_is_strict_and_complete(built_book):
    for page in pages():
        assert (built_book / f"{page}.html").exists(), f"{page}.html was not built"
    log = (built_book.parent / "build.log").read_text()
    assert "WARNING" not in re.sub(r"\[IPKernelApp\] WARNING[^\n]*", "", log)


def test_no_page_references_a_cdn(built_book):
    for page in pages():
        text = (built_book / f"{page}.html").read_text()
        srcs = re.findall(r'<(?:script|link|img|iframe)[^>]+(?:src|href)="(https?://[^"]+)"', text)
        assert not srcs, f"{page}.html loads {srcs[:3]} from the network"


def _figure_cells(page):
    """Number of code cells of a page that display a figure (plt.show() or a plotter's .show())."""
    root = pathlib.Path(__file__).resolve().parents[2]
    text = (root / f"{page}.md").read_text()
    cells = re.findall(r"```\{code-cell\}[^\n]*\n(.*?)```", text, flags=re.S)
    shown = [c for c in cells if "remove-cell" not in c.split("\n", 1)[0]]   # a live widget's cell is not in the book
    return sum(1 for c in shown if re.search(r"^[^#\n]*\.show\(", c, flags=re.M))


def test_every_figure_cell_shows_a_figure(built_book):
    """A cell that calls .show() must leave an image in the page (an Agg backend would drop it)."""
    for page in pages():
        if not (pathlib.Path(__file__).resolve().parents[2] / f"{page}.md").exists():
            continue
        html = (built_book / f"{page}.html").read_text()
        images = html.count("<img")
        assert images >= _figure_cells(page), f"{page}: {_figure_cells(page)} figure cells but {images} images"


@pytest.mark.parametrize("page", pages())
def test_page_renders_offline(built_book, browser, page):
    SHOTS.mkdir(parents=True, exist_ok=True)
    tab = browser.new_page()
    blocked, errors = [], []
    tab.route("**/*", lambda route: route.continue_() if route.request.url.startswith(("file:", "data:", "about:", "blob:"))
              else (blocked.append(route.request.url), route.abort()))
    tab.on("pageerror", lambda exc: errors.append(f"uncaught: {exc} {getattr(exc, 'stack', '')}"))
    tab.on("console", lambda msg: errors.append(f"console.error: {msg.text} @ {msg.location.get('url', '')}")
           if msg.type == "error" else None)
    url = (built_book / f"{page}.html").as_uri()
    tab.goto(url, wait_until="load")
    if tab.locator("script[src*='mathjax/tex-']").count():
        tab.wait_for_function("() => window.MathJax && MathJax.startup && MathJax.startup.promise", timeout=30000)
        tab.evaluate("() => MathJax.startup.promise")

    # math: every math element typeset, and no raw TeX left in the prose
    assert tab.locator("mjx-merror").count() == 0, f"{page}: MathJax reports an error in a formula"
    n_math = tab.locator("main .math").count()
    n_done = tab.locator("main .math mjx-container, main mjx-container").count()
    assert n_done >= n_math, f"{page}: {n_math - n_done} of {n_math} math elements not typeset"
    prose = tab.evaluate("""() => {
        const root = document.querySelector('main').cloneNode(true);
        root.querySelectorAll('pre, code, mjx-container, script, style, .highlight, mjx-assistive-mml').forEach(e => e.remove());
        return root.innerText; }""")
    leftover = RAW_TEX.findall(prose)
    assert not leftover, f"{page}: raw TeX left in the page: {leftover[:5]}"

    # images: loaded and not blank
    for i in range(tab.locator("main img").count()):
        img = tab.locator("main img").nth(i)
        img.scroll_into_view_if_needed()
        ok = img.evaluate("e => e.complete && e.naturalWidth > 0")
        assert ok, f"{page}: image {i} ({img.get_attribute('src')}) did not load"
        assert not blank(img.screenshot()), f"{page}: image {i} is blank"

    # widgets: none in the static book (without a kernel an ipywidget moves but redraws nothing; the live ones
    # stay in the notebooks, and tests/book/test_static_controls.py drives the scrubbers that replace them)
    n_views = tab.locator("script[type='application/vnd.jupyter.widget-view+json']").count()
    assert n_views == 0, f"{page}: {n_views} ipywidgets embedded in the static page"

    # animations (matplotlib to_jshtml): stepping a frame changes the picture, without a kernel
    for i in range(tab.locator("div.animation").count()):
        anim = tab.locator("div.animation").nth(i)
        anim.scroll_into_view_if_needed()
        before = anim.locator("img").get_attribute("src")
        anim.locator("button[title='Next frame']").click()
        tab.wait_for_timeout(200)
        assert anim.locator("img").get_attribute("src") != before, f"{page}: animation {i} does not step"

    # 3D views: rendered, not blank, and they respond to a mouse drag
    for i in range(tab.locator("iframe.curvlib-3d").count()):
        frame_el = tab.locator("iframe.curvlib-3d").nth(i)
        frame_el.scroll_into_view_if_needed()
        frame = frame_el.element_handle().content_frame()
        frame.wait_for_selector("body[data-ready='1'] canvas", timeout=30000)
        tab.wait_for_timeout(500)
        before = frame_el.screenshot()
        assert not blank(before), f"{page}: 3D view {i} is blank"
        box = frame_el.bounding_box()
        cx, cy = box["x"] + box["width"] / 2, box["y"] + box["height"] / 2
        tab.mouse.move(cx, cy)
        tab.mouse.down()
        tab.mouse.move(cx + 120, cy + 40, steps=8)
        tab.mouse.up()
        tab.wait_for_timeout(800)
        after = frame_el.screenshot()
        assert after != before, f"{page}: 3D view {i} did not rotate when dragged"
        (SHOTS / f"{page.replace('/', '_')}-view{i}.png").write_bytes(after)

    tab.screenshot(path=str(SHOTS / f"{page.replace('/', '_')}.png"), full_page=True)
    assert not blocked, f"{page}: requested {len(blocked)} network resources, e.g. {blocked[:3]}"
    own = [e for e in errors if "file://" in e or "uncaught" in e]
    assert not own, f"{page}: JavaScript errors: {own[:5]}"
    tab.close()
