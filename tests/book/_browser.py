"""Browser checks shared by the book tests, each a function of an HTML folder (or of a notebook).

A student opens the book from file://: the search must work without console errors, the download menu
must deliver the page's notebook, and a 3D view must not trap the page (tests/book/test_as_users_see_it.py
and test_users_audit.py run these on both editions). The checks also run on a single page built with
scripts/build_page.py:
``python tests/book/_browser.py /tmp/h-build/_build/html book/gaussian-curvature``.
"""

import io
import json
import pathlib
import shutil
import sys

import numpy as np
import pytest

ROOT = pathlib.Path(__file__).resolve().parents[2]
# Chromium as a student runs it: no --allow-file-access-from-files or other relaxing flag (WebGL without a GPU)
ARGS = ["--no-sandbox", "--disable-gpu", "--disable-quic", "--no-first-run", "--disable-background-networking",
        "--disable-component-update", "--disable-sync", "--use-gl=swiftshader", "--enable-unsafe-swiftshader"]


def chromium_path():
    """The Chromium the tests drive (the Debian package), or None."""
    for name in ("chromium", "chromium-browser", "google-chrome"):
        path = shutil.which(name)
        if path:
            return path
    return None


def open_tab(context, url):
    """A new tab of ``context`` at ``url`` that aborts every request not file:, data:, about: or blob:;
    returns (tab, the list its uncaught exceptions and console errors are appended to)."""
    tab = context.new_page()
    errors = []
    tab.route("**/*", lambda route: route.continue_() if route.request.url.startswith(("file:", "data:", "about:", "blob:"))
              else route.abort())
    tab.on("pageerror", lambda exc: errors.append(f"uncaught: {exc}"))
    tab.on("console", lambda msg: errors.append(f"console.error: {msg.text}") if msg.type == "error" else None)
    tab.goto(url, wait_until="load")
    return tab, errors


def check_search(context, html):
    tab, errors = open_tab(context, (html / "search.html").as_uri() + "?q=curvature")
    tab.wait_for_selector("#search-results li", timeout=30000)
    tab.wait_for_timeout(1500)  # the summaries (if any) would be fetched now
    hits = tab.locator("#search-results li").count()
    assert hits > 0, "the search found nothing"
    assert not errors, f"search on file:// logs errors: {errors[:3]}"
    tab.close()


def check_download(context, html, page, tmp):
    tab, errors = open_tab(context, (html / f"{page}.html").as_uri())
    tab.locator(".dropdown-download-buttons button.dropdown-toggle").click()
    link = tab.locator("a.btn-download-ipynb-button")
    assert link.count() == 1, "no .ipynb entry in the download menu"
    with tab.expect_download(timeout=15000) as info:
        link.click()
    path = pathlib.Path(tmp) / info.value.suggested_filename
    info.value.save_as(path)
    nb = json.loads(path.read_text())
    assert path.suffix == ".ipynb" and nb["nbformat"] == 4 and len(nb["cells"]) > 2
    assert "curvlib-setup" in nb["cells"][1]["metadata"]["tags"]
    assert not errors, errors[:3]
    tab.close()
    return nb


def check_view_respects_the_page(context, html, page):
    tab, errors = open_tab(context, (html / f"{page}.html").as_uri())
    view = tab.locator("iframe.curvlib-3d").first
    view.scroll_into_view_if_needed()
    view.element_handle().content_frame().wait_for_selector("body[data-ready='1'] canvas", timeout=30000)
    tab.evaluate("() => window.scrollBy(0, -100)")
    tab.wait_for_timeout(300)
    box = view.bounding_box()
    cx, cy = box["x"] + box["width"] / 2, box["y"] + box["height"] / 2
    before_y = tab.evaluate("() => window.scrollY")
    tab.mouse.move(cx, cy)
    tab.mouse.wheel(0, 300)
    tab.wait_for_timeout(800)
    assert tab.evaluate("() => window.scrollY") > before_y + 50, "the wheel over a 3D view did not scroll the page"
    # Ctrl + wheel zooms the view and leaves the page where it is
    box = view.bounding_box()
    cx, cy = box["x"] + box["width"] / 2, box["y"] + box["height"] / 2
    tab.mouse.move(cx, cy)
    tab.wait_for_timeout(300)
    y0, pixels0 = tab.evaluate("() => window.scrollY"), view.screenshot()
    tab.keyboard.down("Control")
    tab.mouse.wheel(0, -200)
    tab.keyboard.up("Control")
    tab.wait_for_timeout(800)
    assert abs(tab.evaluate("() => window.scrollY") - y0) < 2, "Ctrl+wheel scrolled the page"
    assert view.screenshot() != pixels0, "Ctrl+wheel did not zoom the view"
    # after a click on the view, the plain wheel zooms it
    tab.mouse.click(cx, cy)
    tab.wait_for_timeout(300)
    y1, pixels1 = tab.evaluate("() => window.scrollY"), view.screenshot()
    tab.mouse.wheel(0, -200)
    tab.wait_for_timeout(800)
    assert abs(tab.evaluate("() => window.scrollY") - y1) < 2, "the wheel scrolled the page after a click on the view"
    assert view.screenshot() != pixels1, "the wheel did not zoom the view after a click on it"
    hint = view.element_handle().content_frame().locator(".hint").inner_text()
    assert "zoom" in hint.lower(), f"no hint about zooming on the view: {hint!r}"
    own = [e for e in errors if "uncaught" in e or "file://" in e]
    assert not own, own[:3]
    tab.close()


def check_phone(browser_type_launch, html, page):
    """390x844 touch screen: the view is at most 60 % of the height, a vertical swipe on it scrolls the page."""
    context = browser_type_launch(viewport={"width": 390, "height": 844}, has_touch=True, is_mobile=True)
    tab, errors = open_tab(context, (html / f"{page}.html").as_uri())
    view = tab.locator("iframe.curvlib-3d").first
    view.scroll_into_view_if_needed()
    view.element_handle().content_frame().wait_for_selector("body[data-ready='1'] canvas", timeout=30000)
    box = view.bounding_box()
    assert box["height"] <= 0.6 * 844 + 1, f"the view is {box['height']} px high on an 844 px screen"
    assert tab.evaluate("() => document.documentElement.scrollWidth") <= 390 + 1, "horizontal overflow"
    y0 = tab.evaluate("() => window.scrollY")
    cdp = context.new_cdp_session(tab)  # a real one-finger swipe upwards over the view (touch events, not wheel)
    x, y = int(box["x"] + box["width"] / 2), int(box["y"] + box["height"] * 0.7)
    cdp.send("Input.dispatchTouchEvent", {"type": "touchStart", "touchPoints": [{"x": x, "y": y}]})
    for k in range(1, 11):
        cdp.send("Input.dispatchTouchEvent", {"type": "touchMove", "touchPoints": [{"x": x, "y": y - 25 * k}]})
        tab.wait_for_timeout(16)
    cdp.send("Input.dispatchTouchEvent", {"type": "touchEnd", "touchPoints": []})
    tab.wait_for_timeout(800)
    assert tab.evaluate("() => window.scrollY") > y0 + 100, "a vertical swipe over the view did not scroll the page"
    context.close()


def blank(png_bytes):
    """True if an image is (nearly) one flat colour."""
    from PIL import Image

    img = np.asarray(Image.open(io.BytesIO(png_bytes)).convert("L"), dtype=float)
    return img.size == 0 or img.std() < 2.0


MATHJAX3 = ("<script>window.MathJax = {tex: {inlineMath: [['$', '$'], ['\\\\(', '\\\\)']], "
            "displayMath: [['$$', '$$'], ['\\\\[', '\\\\]']], processEscapes: true, tags: 'ams'}};</script>")


def export(nb, path):
    """nbconvert's HTML (lab template) of ``nb`` at ``path``, typeset by the vendored MathJax 3 set up as
    JupyterLab sets it up; returns ``path``."""
    from nbconvert import HTMLExporter

    mathjax = (ROOT / "_vendor" / "mathjax" / "tex-svg-full.js")
    if not mathjax.exists():
        pytest.fail("run `make vendor` first (the vendored MathJax is missing)", pytrace=False)
    body, _ = HTMLExporter(template_name="lab", mathjax_url=mathjax.as_uri()).from_notebook_node(nb)
    # nbconvert configures MathJax 2; JupyterLab runs MathJax 3 with $-delimiters: configure it that way
    body = body.replace(f'<script src="{mathjax.as_uri()}">', MATHJAX3 + f'<script src="{mathjax.as_uri()}">', 1)
    path.write_text(body, encoding="utf-8")
    return path


if __name__ == "__main__":  # run the checks on an existing HTML folder (e.g. a single page from build_page.py)
    import tempfile

    from playwright.sync_api import sync_playwright

    html, page = pathlib.Path(sys.argv[1]), sys.argv[2]
    with sync_playwright() as p:
        def launch(**options):
            options.setdefault("viewport", {"width": 1200, "height": 900})
            return p.chromium.launch_persistent_context(tempfile.mkdtemp(), executable_path=chromium_path(),
                                                        headless=True, args=ARGS, accept_downloads=True, **options)
        ctx = launch()
        for name, run in [("search", lambda: check_search(ctx, html)),
                          ("download", lambda: check_download(ctx, html, page, tempfile.mkdtemp())),
                          ("view", lambda: check_view_respects_the_page(ctx, html, page)),
                          ("phone", lambda: check_phone(launch, html, page))]:
            try:
                run()
                print(name, "OK")
            except Exception as exc:  # report every check
                print(name, "FAILED", exc)
