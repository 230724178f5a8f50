"""Page weight: what every page of the book loads before it shows anything of its own.

Issue 16 asks for every page under 4 MB loaded. Every page references the same shared files: the
theme's scripts and stylesheets, MathJax, Sphinx's search scripts. They once came to 4.8 MB on every
page (MathJax's ``tex-svg-full.js`` 2.3 MB, the theme's SVG+JS Font Awesome ``fontawesome.js``
1.5 MB), more than the target before a page had a word of its own. Now the book uses MathJax's
``tex-svg.js`` (an extension a formula needs is loaded on demand from the vendored files) and the
theme's Font Awesome CSS and webfont instead of the script (book/_ext/curvlib_book.py).

* ``test_shared_assets_budget``: on every page, the scripts and stylesheets the HTML references
  (read from the HTML, no browser) total less than ``SHARED_BUDGET``.
* ``test_icons_and_math_without_the_script``: in Chromium (file://, no relaxing flag, network
  blocked) a page with the book's macros typesets every formula without an error, the theme's
  icons (download menu, full screen, colour mode) are drawn in the loaded Font Awesome webfont at
  a non-zero size, and the files the page really loads from ``_static/`` (fonts and MathJax's
  on-demand extensions included) stay within the budget.

The checks are functions of an HTML folder, so that they also run on pages built with
scripts/build_page.py (``python tests/book/test_page_weight.py /tmp/x/_build/html book/intro``).
"""

import html.parser
import pathlib
import sys
import urllib.parse

import pytest

pytestmark = pytest.mark.book

ROOT = pathlib.Path(__file__).resolve().parents[2]
ARGS = ["--no-sandbox", "--disable-gpu", "--disable-quic", "--no-first-run", "--disable-background-networking",
        "--disable-component-update", "--disable-sync", "--use-gl=swiftshader", "--enable-unsafe-swiftshader"]
MB = 1_000_000
# The scripts and stylesheets a page references come to 2.82 MB (book/intro: tex-svg.js 2.11 MB, the theme's
# CSS 0.40 MB, its scripts, Sphinx's; no fontawesome.js, no search index but on search.html), and in
# Chromium the page loads 2.99 MB of shared files (with the Font Awesome webfont). 3.1 MB leaves a little
# room for a small new stylesheet, and about 0.9 MB for the page's own HTML, figures and views under the
# issue's 4 MB; the old set (4.8 MB) fails by far.
SHARED_BUDGET = 3.1 * MB
# The three header icons of book/intro (light mode, 1200x900) cover 112-392 pixels that differ clearly from
# their button's background; a button whose icon has no glyph (content '') has no visible <i> at all, and one
# whose glyph falls back to another font (a box, 56-119 pixels, measured) fails the Font Awesome font checks.
MIN_INK = 30
# the theme's header buttons: (what the reader sees, a CSS selector of its icon)
ICONS = [("download menu", ".dropdown-download-buttons > button i"),
         ("full screen", ".btn-fullscreen-button i"),
         ("colour mode", ".theme-switch-button .theme-switch")]


def pages():
    """Every page of the table of contents (known without building)."""
    import yaml

    toc = yaml.safe_load((ROOT / "_toc.yml").read_text())
    files = [toc["root"]]
    for part in toc.get("parts", []):
        files += [c["file"] for c in part.get("chapters", [])]
    return files


class _Assets(html.parser.HTMLParser):
    """The local scripts and stylesheets a page references (script src, link rel=stylesheet/preload)."""

    def __init__(self):
        super().__init__()
        self.urls = []

    def handle_starttag(self, tag, attrs):
        a = dict(attrs)
        if tag == "script" and a.get("src"):
            self.urls.append(a["src"])
        elif tag == "link" and a.get("href") and set((a.get("rel") or "").split()) & {"stylesheet", "preload"}:
            self.urls.append(a["href"])


def shared_assets(html_dir, page):
    """{path relative to html_dir: size} of the files under _static/ (and the search index) that the page's
    HTML references; a reference to a missing local file is an AssertionError."""
    source = html_dir / f"{page}.html"
    parser = _Assets()
    parser.feed(source.read_text(encoding="utf-8"))
    sizes = {}
    for url in parser.urls:
        parts = urllib.parse.urlparse(url)
        if parts.scheme or parts.netloc:
            continue  # not a file of the book (another check forbids network addresses)
        path = (source.parent / urllib.parse.unquote(parts.path)).resolve()
        rel = path.relative_to(html_dir.resolve()).as_posix()
        if not (rel.startswith("_static/") or rel == "searchindex.js"):
            continue  # the page's own files, not shared
        assert path.is_file(), f"{page}: references {url}, which is not in the build"
        sizes[rel] = path.stat().st_size
    return sizes


def check_shared(html_dir, page):
    sizes = shared_assets(html_dir, page)
    total = sum(sizes.values())
    largest = ", ".join(f"{p} {s / MB:.2f} MB" for p, s in sorted(sizes.items(), key=lambda x: -x[1])[:4])
    assert total < SHARED_BUDGET, (f"{page}: its shared scripts and stylesheets come to {total / MB:.2f} MB "
                                   f"(budget {SHARED_BUDGET / MB:.1f} MB); the largest: {largest}")
    return total


def _ink(button):
    """How many pixels of the button differ clearly from its background (its corner pixel), and its box."""
    import io

    import numpy as np
    from PIL import Image

    button.scroll_into_view_if_needed()
    rgb = np.asarray(Image.open(io.BytesIO(button.screenshot())).convert("RGB"), dtype=np.int16)
    return int((np.abs(rgb - rgb[0, 0]).max(axis=2) > 64).sum()), button.bounding_box()


def check_icons_and_math(context, html_dir, page, need_math=True):
    """Open the page offline; return the bytes it loaded from the shared files. AssertionError on a problem
    (with ``need_math``, also when the page has no formula, which would leave MathJax unchecked)."""
    tab = context.new_page()
    loaded, blocked, errors = set(), [], []

    def route(r):
        url = r.request.url
        if url.startswith(("file:", "data:", "about:", "blob:")):
            loaded.add(url.split("?")[0])
            r.continue_()
        else:
            blocked.append(url)
            r.abort()
    tab.route("**/*", route)
    tab.on("pageerror", lambda exc: errors.append(f"uncaught: {exc}"))
    tab.on("console", lambda msg: errors.append(f"console.error: {msg.text}") if msg.type == "error" else None)
    try:
        tab.goto((html_dir / f"{page}.html").as_uri(), wait_until="load")
        if tab.locator("script[src*='mathjax/tex-']").count():
            tab.wait_for_function("() => window.MathJax && MathJax.startup && MathJax.startup.promise", timeout=30000)
            tab.evaluate("() => MathJax.startup.promise")
        tab.evaluate("() => document.fonts.ready.then(() => true)")

        n_math = tab.locator("main .math").count()
        n_done = tab.locator("main .math mjx-container, main mjx-container").count()
        assert n_math > 0 or not need_math, f"{page}: no math on the page to check"
        assert n_done >= n_math, f"{page}: {n_math - n_done} of {n_math} formulas not typeset"
        bad = tab.locator("mjx-merror, [data-mml-node='merror']").count()
        assert bad == 0, f"{page}: MathJax reports {bad} formula errors"
        # an undefined macro (noundefined) is drawn in red instead of an merror
        red = tab.evaluate("""() => [...document.querySelectorAll('mjx-container [fill="red"], mjx-container [color="red"]')]
                              .map(e => e.closest('mjx-container').getAttribute('aria-label') || '').slice(0, 3)""")
        assert not red, f"{page}: undefined macros drawn in red in {red}"

        assert not tab.locator("script[src*='fontawesome.js']").count(), f"{page}: still loads fontawesome.js"
        fonts = tab.evaluate("() => [...document.fonts].filter(f => f.status === 'loaded').map(f => f.family)")
        assert any("Font Awesome 6 Free" in f for f in fonts), f"{page}: the Font Awesome webfont is not loaded ({fonts})"
        for what, selector in ICONS:
            icon = tab.locator(selector)
            shown = [i for i in range(icon.count()) if icon.nth(i).is_visible()]
            assert shown, f"{page}: the {what} icon is not visible"
            glyph = icon.nth(shown[0]).evaluate("""e => { const s = getComputedStyle(e, '::before');
                                                 return [s.content, s.fontFamily]; }""")
            assert glyph[0] not in ("", "none", "normal") and "Font Awesome" in glyph[1], \
                f"{page}: the {what} icon draws no Font Awesome glyph ({glyph})"
            # the glyph overflows its <i> (fa-lg sets line-height .05em), so look at the button's pixels
            ink, box = _ink(icon.nth(shown[0]).locator("xpath=ancestor::button[1]"))
            assert ink >= MIN_INK, f"{page}: the {what} button ({box}) shows {ink} icon pixels"
        assert not blocked, f"{page}: asked the network for {blocked[:3]}"
        assert not errors, f"{page}: {errors[:3]}"
    finally:
        tab.close()
    total = 0
    for url in loaded:
        if not url.startswith("file:"):
            continue
        path = pathlib.Path(urllib.parse.unquote(urllib.parse.urlparse(url).path))
        rel = path.resolve().relative_to(html_dir.resolve()).as_posix() if path.is_file() else ""
        if rel.startswith("_static/") or rel == "searchindex.js":
            total += path.stat().st_size
    assert total < SHARED_BUDGET, f"{page}: loads {total / MB:.2f} MB of shared files (budget {SHARED_BUDGET / MB:.1f} MB)"
    return total


@pytest.mark.parametrize("page", pages())
def test_shared_assets_budget(built_book, page):
    check_shared(built_book, page)
    # the theme's search-as-you-type is off: only search.html needs the index (book/_ext/curvlib_book.py)
    assert "searchindex.js" not in shared_assets(built_book, page), f"{page} loads the search index"


def test_the_search_page_keeps_its_index(built_book):
    assert "searchindex.js" in (built_book / "search.html").read_text(encoding="utf-8")


@pytest.mark.parametrize("page", ["book/second-fundamental-form", "book/intro"])
def test_icons_and_math_without_the_script(built_book, browser, page):
    check_icons_and_math(browser, built_book, page)


if __name__ == "__main__":  # run the checks on an existing HTML folder (e.g. pages built with build_page.py)
    import tempfile

    from playwright.sync_api import sync_playwright

    sys.path.insert(0, str(pathlib.Path(__file__).resolve().parent))
    from conftest import chromium_path

    html_dir = pathlib.Path(sys.argv[1])
    with sync_playwright() as p:
        ctx = p.chromium.launch_persistent_context(tempfile.mkdtemp(), executable_path=chromium_path(),
                                                   headless=True, args=ARGS, viewport={"width": 1200, "height": 900})
        for page in sys.argv[2:]:
            try:
                shared = check_shared(html_dir, page)
                loaded = check_icons_and_math(ctx, html_dir, page, need_math=False)
                print(page, f"OK: references {shared / MB:.2f} MB of shared files, loads {loaded / MB:.2f} MB of them")
            except AssertionError as exc:
                print(page, "FAILED", exc)
        ctx.close()
