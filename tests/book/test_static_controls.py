"""Controls that respond without a kernel.

The static book has no Python behind it, so an ipywidgets slider there
moves while its figure stays put. Every control in the built book is a
scrubber over frames rendered at build time (matplotlib's ``to_jshtml``),
and these checks drive each one as a reader would: drag the slider, press
every button, pick every repetition mode, and look at the figure's pixels.
The live sliders stay in the pages' notebooks, and a page with no widget
loads no widget manager (RequireJS and @jupyter-widgets/html-manager,
several MB).

The checks are functions of an HTML folder, so that they also run on pages
built with scripts/build_page.py
(``python tests/book/test_static_controls.py /tmp/x/_build/html book/principal-curvatures``).
"""

import io
import json
import pathlib
import re
import sys
import urllib.parse

import numpy as np
import pytest

pytestmark = pytest.mark.book

ROOT = pathlib.Path(__file__).resolve().parents[2]
ARGS = ["--no-sandbox", "--disable-gpu", "--disable-quic", "--no-first-run", "--disable-background-networking",
        "--disable-component-update", "--disable-sync", "--use-gl=swiftshader", "--enable-unsafe-swiftshader"]
WIDGET_MANAGER = re.compile(r"html-manager|embed-amd|require(\.min)?\.js|curvlib-require-config", re.I)
LIVE_WIDGET = re.compile(r"^\s*import ipywidgets", re.M)
# Issue 16 wants every page under 4 MB loaded; the theme, its icon font and MathJax come to about 3.2 MB on
# every page (measured on book/intro, tests/book/test_page_weight.py), so the embedded frames of a page get at
# most 0.6 MB on top of that (measured: 0.15-0.32 MB on the three scrubber pages).
FRAMES_BUDGET = 600 * 1024
FRAME = re.compile(r'"data:image/[a-z+]+;base64,[^"]*"')


def pages():
    """Every page of the table of contents (known without building)."""
    import yaml

    toc = yaml.safe_load((ROOT / "_toc.yml").read_text())
    files = [toc["root"]]
    for part in toc.get("parts", []):
        files += [c["file"] for c in part.get("chapters", [])]
    return files


def has_live_widget(page):
    """True if a code cell of the page's source builds an ipywidget (kept for the notebook only)."""
    source = ROOT / f"{page}.md"
    if not source.exists():
        return False
    cells = re.findall(r"```\{code-cell\}[^\n]*\n(.*?)```", source.read_text(), flags=re.S)
    return any(LIVE_WIDGET.search(c) for c in cells)


def _pixels(element):
    from PIL import Image

    return np.asarray(Image.open(io.BytesIO(element.screenshot())).convert("RGB"), dtype=np.int16)


def _open(context, url):
    tab = context.new_page()
    loaded, errors = [], []

    def route(r):
        if r.request.url.startswith(("file:", "data:", "about:", "blob:")):
            loaded.append(r.request.url)
            r.continue_()
        else:
            r.abort()
    tab.route("**/*", route)
    tab.on("pageerror", lambda exc: errors.append(f"uncaught: {exc}"))
    tab.goto(url, wait_until="load")
    tab.wait_for_timeout(300)
    return tab, loaded, errors


def _bytes_loaded(urls):
    total = 0
    for url in set(urls):
        if url.startswith("file:"):
            path = pathlib.Path(urllib.parse.unquote(urllib.parse.urlparse(url).path))
            total += path.stat().st_size if path.is_file() else 0
    return total


def check_animation(tab, anim, label):
    """Drive every control of one to_jshtml scrubber; each must change (or hold) the figure as it says."""
    anim.scroll_into_view_if_needed()
    img = anim.locator("img")
    slider = anim.locator("input.anim-slider")
    n = int(slider.get_attribute("max")) + 1
    assert n >= 2, f"{label}: a scrubber with {n} frame"
    button = lambda title: anim.locator(f"button[title='{title}']").click()
    js = f"anim{slider.get_attribute('id').removeprefix('_anim_slider')}"    # the page's Animation object
    frame = lambda: int(slider.input_value())
    interval = lambda: tab.evaluate(f"() => {js}.interval")
    until = lambda condition: tab.wait_for_function(f"() => {condition}", timeout=20 * interval() + 5000)

    first = _pixels(img)
    assert frame() == 0
    # the slider: dragging it to three quarters shows that frame, not the first one
    box = slider.bounding_box()
    slider.click(position={"x": box["width"] * 0.75, "y": box["height"] / 2})
    assert frame() > 0, f"{label}: dragging the slider did not move it"
    dragged = _pixels(img)
    assert (dragged != first).any(), f"{label}: the slider moves but the figure does not change"
    # the step and jump buttons
    button("First frame")
    assert frame() == 0 and (_pixels(img) == first).all(), f"{label}: 'First frame' does not show frame 0"
    button("Next frame")
    second = _pixels(img)
    assert frame() == 1 and (second != first).any(), f"{label}: 'Next frame' does not change the figure"
    button("Previous frame")
    assert frame() == 0 and (_pixels(img) == first).all(), f"{label}: 'Previous frame' does not go back"
    button("Last frame")
    last = _pixels(img)
    assert frame() == n - 1 and (last != first).any(), f"{label}: 'Last frame' does not change the figure"
    # playing, backwards and forwards, and pausing
    button("Play backwards")
    until(f"{js}.current_frame < {n - 2}")
    button("Pause")
    held, k = _pixels(img), frame()
    assert (held != last).any(), f"{label}: 'Play backwards' does not play"
    tab.wait_for_timeout(int(3 * interval()) + 100)
    assert frame() == k and (_pixels(img) == held).all(), f"{label}: 'Pause' does not stop the animation"
    button("First frame")
    button("Play")
    until(f"{js}.current_frame > 1")
    button("Pause")
    assert (_pixels(img) != first).any(), f"{label}: 'Play' does not play"
    # speed: the buttons change the time between frames
    before = interval()
    button("Increase speed")
    assert interval() < before, f"{label}: 'Increase speed' does not shorten the frame interval"
    button("Decrease speed")
    button("Decrease speed")
    assert interval() > before, f"{label}: 'Decrease speed' does not lengthen the frame interval"
    button("Increase speed")
    # repetition modes: what playing does when it runs off the last frame
    anim.locator("input[type='radio'][value='once']").check()
    button("Last frame")
    button("Play")
    until(f"{js}.direction == 0")
    assert frame() == n - 1 and (_pixels(img) == last).all(), f"{label}: 'Once' does not stop on the last frame"
    # (the first frame other than the last one is caught in the page, on the next animation frame: a click
    # on Pause from here could come several frames late)
    leaves = (f"(() => {{ const a = {js}; if (a.current_frame == {n - 1}) return null; const seen = "
              "[a.current_frame, a.direction]; a.pause_animation(); return seen; })()")
    anim.locator("input[type='radio'][value='loop']").check()
    button("Last frame")
    button("Play")
    k, direction = until(leaves).json_value()
    assert k == 0 and direction == 1, f"{label}: 'Loop' does not start again from the first frame (at {k} of {n})"
    anim.locator("input[type='radio'][value='reflect']").check()
    button("Last frame")
    button("Play")
    k, direction = until(leaves).json_value()
    assert k == n - 2 and direction == -1, f"{label}: 'Reflect' does not turn round at the last frame ({k}, {direction})"


def check_page(context, html, page):
    """Every static control of one built page responds; no dead widget, and no widget manager without one."""
    tab, loaded, errors = _open(context, (html / f"{page}.html").as_uri())
    views = tab.locator("script[type='application/vnd.jupyter.widget-view+json']").count()
    assert views == 0, (f"{page}: {views} ipywidgets embedded in the static page; without a kernel they move "
                        "but redraw nothing (render frames at build time, keep the widget for the notebook)")
    state = tab.locator("script[type='application/vnd.jupyter.widget-state+json']").count()
    manager = [u for u in loaded if WIDGET_MANAGER.search(u)]
    assert not state and not manager, f"{page}: loads the widget manager with no widget to show: {manager[:3]}"
    shim = [u for u in loaded if "curvlib-mathjax2-shim" in u]
    assert not shim, f"{page}: loads the widget manager's MathJax 2 shim with no widget to show"
    anims = tab.locator("div.animation")
    controls = anims.count()
    for i in range(controls):
        check_animation(tab, anims.nth(i), f"{page}: scrubber {i}")
    if has_live_widget(page):
        assert controls > 0, f"{page}: its live slider is left out of the book, but no static scrubber stands in"
        notebook = html / "_notebooks" / f"{page}.ipynb"
        if notebook.exists():  # the page's notebook keeps the live widget
            cells = json.loads(notebook.read_text())["cells"]
            assert any(LIVE_WIDGET.search("".join(c["source"])) for c in cells if c["cell_type"] == "code"), \
                f"{page}: its notebook lost the live widget"
    scripts = re.findall(r'<div class="animation"[^>]*>.*?</script>', (html / f"{page}.html").read_text(), flags=re.S)
    frames = sum(len(f) for s in scripts for f in FRAME.findall(s))
    assert len(scripts) == controls and (frames > 0) == (controls > 0)
    assert frames < FRAMES_BUDGET, f"{page}: its scrubbers embed {frames / 2**20:.2f} MB of frames (budget 1 MB)"
    weight = _bytes_loaded(loaded)
    assert not errors, f"{page}: JavaScript errors: {errors[:3]}"
    tab.close()
    return controls, frames, weight


# ----------------------------------------------------------------------------- pytest


@pytest.fixture(scope="module")
def plain_context(tmp_path_factory, pw):
    from .conftest import chromium_path

    context = pw.chromium.launch_persistent_context(str(tmp_path_factory.mktemp("controls-profile")),
                                                    executable_path=chromium_path(), headless=True, args=ARGS,
                                                    viewport={"width": 1200, "height": 900})
    yield context
    context.close()


@pytest.mark.parametrize("page", pages())
def test_static_controls_respond(built_book, plain_context, page):
    check_page(plain_context, built_book, page)


def test_pages_that_had_a_slider_have_a_scrubber():
    """The sources: the pages whose sliders were dead in the static book (issue 16) still offer one."""
    widget_pages = [p for p in pages() if has_live_widget(p)]
    for page in ["book/thinking-about-curvature", "book/principal-curvatures", "book/gaussian-and-mean-curvature"]:
        assert page in widget_pages, f"{page}: its live slider is gone from the notebook too"
    for page in widget_pages:
        text = (ROOT / f"{page}.md").read_text()
        cells = re.findall(r"```\{code-cell\}[^\n]*\n(.*?)```", text, flags=re.S)
        for cell in cells:
            if LIVE_WIDGET.search(cell):
                assert "remove-cell" in cell.split("\n", 1)[0] and 'os.environ.get("CURVLIB_BOOK_BUILD") != "1"' in cell, \
                    f"{page}: a widget cell runs (and shows) in the book build"
        assert "to_jshtml(" in text, f"{page}: no static scrubber"


if __name__ == "__main__":  # run the checks on an existing HTML folder (e.g. pages built with build_page.py)
    import tempfile

    from playwright.sync_api import sync_playwright

    sys.path.insert(0, str(pathlib.Path(__file__).resolve().parent))
    from conftest import chromium_path

    html = pathlib.Path(sys.argv[1])
    with sync_playwright() as p:
        ctx = p.chromium.launch_persistent_context(tempfile.mkdtemp(), executable_path=chromium_path(),
                                                   headless=True, args=ARGS, viewport={"width": 1200, "height": 900})
        for page in sys.argv[2:]:
            try:
                controls, frames, weight = check_page(ctx, html, page)
                print(page, f"OK: {controls} scrubbers, {frames / 2**20:.2f} MB of frames, {weight / 2**20:.2f} MB loaded")
            except AssertionError as exc:
                print(page, "FAILED", exc)
        ctx.close()
