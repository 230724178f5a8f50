"""Issue 16, smaller fixes, checked on the built HTML.

* a reference to an exercise, definition or proposition names its number ("Exercise 5.6", not "Exercise");
* bibliography labels are short and readable ([DMSB99], not [DMSchroderB99]);
* definitions and propositions carry the chapter's numbers (Definition 5.1-5.4, Proposition 5.1-5.7);
* no sideways overflow at 390 px on the API page, the general index and the Proof Index;
* the Proof Index is readable in dark mode;
* every image has a text alternative (alt), not empty and not its file name.

The checks are functions of an HTML folder, so that they also run on the
pages of scripts/build_page.py:
``python tests/book/test_smaller_fixes.py /tmp/curvlib-page-xyz/_build/html``.
"""

import pathlib
import re
import sys
from html import unescape

import pytest

pytestmark = pytest.mark.book

ROOT = pathlib.Path(__file__).resolve().parents[2]
CHAPTER = ROOT.parent / "shared" / "chapter" / "chapter5-curvature.txt"
NUMBERED = ("Exercise", "Definition", "Proposition")
NARROW_PAGES = ["book/api.html", "genindex.html", "prf-prf.html"]
# Chromium as a student runs it (the flags of test_as_users_see_it.py: only WebGL without a GPU is added)
ARGS = ["--no-sandbox", "--disable-gpu", "--disable-quic", "--no-first-run", "--disable-background-networking",
        "--disable-component-update", "--disable-sync", "--use-gl=swiftshader", "--enable-unsafe-swiftshader"]


def _pages(html):
    return sorted(pathlib.Path(html).glob("book/*.html"))


def _text(fragment):
    return re.sub(r"\s+", " ", unescape(re.sub(r"<[^>]+>", "", fragment))).strip()


def check_references_name_numbers(html):
    bare = []
    for page in _pages(html):
        for m in re.finditer(r'<a class="reference internal"[^>]*>(.*?)</a>', page.read_text(), flags=re.S):
            if _text(m.group(1)) in NUMBERED:
                bare.append(f"{page.name}: {m.group(0)[:160]}")
    assert not bare, f"references that name no number: {bare[:5]}"
    exercises = (pathlib.Path(html) / "book" / "exercises.html").read_text()
    links = [_text(t) for t in re.findall(r'<a class="reference internal" href="#ex-5-6">(.*?)</a>', exercises, flags=re.S)]
    assert "Exercise 5.6" in links, links


LABEL = re.compile(r"^[A-Za-z]{1,4}\+?\d{2}[a-z]?$")  # alpha style: initials (or 3 letters of one name), year


def check_bibliography_labels(html):
    text = (pathlib.Path(html) / "book" / "references.html").read_text()
    labels = [_text(l) for l in re.findall(r'<span class="label">(.*?)</span>\s*</span>|<span class="label">(.*?)</span>',
                                            text, flags=re.S) for l in l if l]
    labels = [l.strip("[]") for l in labels]
    assert len(labels) >= 10, f"no bibliography found ({len(labels)} labels)"
    unreadable = [l for l in labels if not LABEL.match(l)]
    assert not unreadable, f"unreadable bibliography labels: {unreadable}"
    assert "DMSB99" in labels and "MDSB03" in labels, labels


def chapter_numbers(kind):
    """The numbers the chapter gives its definitions or propositions, e.g. {'5.1', ..., '5.4'}."""
    if not CHAPTER.exists():
        pytest.skip("the chapter is not beside the repository (../shared)")
    return set(re.findall(rf"^{kind} (5\.\d+)[. (]", CHAPTER.read_text(), flags=re.M))


def check_proofs_numbered_as_the_chapter(html):
    seen = {}
    for page in _pages(html):
        text = page.read_text()
        for m in re.finditer(r'<div class="proof (definition|proposition) admonition" id="([^"]+)">\s*'
                             r'<p class="admonition-title"[^>]*><span class="caption-number">([^<]*)</span>', text):
            kind, label, caption = m.group(1).title(), m.group(2), m.group(3).strip()
            if caption == kind:
                continue  # :nonumber: — a statement the chapter does not number
            number = caption[len(kind):].strip()
            assert caption.startswith(kind + " "), caption
            assert number in chapter_numbers(kind), f"{page.name}: '{caption}' is not a number of the chapter"
            assert label == f"{kind.lower()}-{number}", f"{page.name}: '{caption}' has the label {label}"
            assert (kind, number) not in seen, f"{caption} twice ({seen.get((kind, number))}, {page.name})"
            seen[(kind, number)] = page.name
        for m in re.finditer(r'<a class="reference internal" href="[^"]*#((definition|proposition)-(5\.\d+))"[^>]*>(.*?)</a>',
                             text, flags=re.S):
            shown = _text(m.group(4))
            if shown.split(" ")[0] in ("Definition", "Proposition"):
                assert shown == f"{m.group(2).title()} {m.group(3)}", f"{page.name}: a link to {m.group(1)} reads {shown!r}"
    assert {("Definition", n) for n in chapter_numbers("Definition")} <= set(seen), sorted(seen)
    assert len([k for k in seen if k[0] == "Proposition"]) >= 3, sorted(seen)


def check_every_image_has_alt(html):
    missing = []
    for page in _pages(html):
        for m in re.finditer(r"<img\b[^>]*>", page.read_text()):
            tag = m.group(0)
            alt = re.search(r'\balt="([^"]*)"', tag)
            text = unescape(alt.group(1)).strip() if alt else ""
            # Sphinx writes the file's path as alt when a cell gave none
            if not text or re.search(r"\.(png|jpe?g|gif|svg|webp)$", text) or text.startswith(("../_images", "_images")):
                missing.append(f"{page.name}: {tag[:120]}")
    assert not missing, f"{len(missing)} images without a text alternative: {missing[:8]}"


def _overflow(context, html, page):
    tab = context.new_page()
    tab.route("**/*", lambda route: route.continue_() if route.request.url.startswith(("file:", "data:", "about:", "blob:"))
              else route.abort())
    tab.goto((pathlib.Path(html) / page).as_uri(), wait_until="load")
    tab.wait_for_timeout(300)
    width = tab.evaluate("() => document.documentElement.scrollWidth")
    tab.close()
    return width


def check_no_sideways_overflow(launch, html):
    context = launch(viewport={"width": 390, "height": 844}, has_touch=True, is_mobile=True)
    widths = {page: _overflow(context, html, page) for page in NARROW_PAGES}
    context.close()
    assert all(w <= 391 for w in widths.values()), f"page widths at a 390 px viewport: {widths}"


def _luminance(rgb):
    def channel(c):
        c /= 255
        return c / 12.92 if c <= 0.03928 else ((c + 0.055) / 1.055) ** 2.4
    r, g, b = (channel(float(c)) for c in rgb)
    return 0.2126 * r + 0.7152 * g + 0.0722 * b


def _contrast(a, b):
    la, lb = sorted((_luminance(a), _luminance(b)), reverse=True)
    return (la + 0.05) / (lb + 0.05)


def check_proof_index_in_dark_mode(launch, html):
    context = launch(color_scheme="dark")
    tab = context.new_page()
    tab.goto((pathlib.Path(html) / "prf-prf.html").as_uri(), wait_until="load")
    tab.wait_for_function("() => document.documentElement.dataset.theme === 'dark'", timeout=10000)
    pairs = tab.evaluate("""() => [...document.querySelectorAll('table.indextable tr.cap strong, table.indextable td a')]
        .map(e => { let bg = 'rgba(0, 0, 0, 0)';
                    for (let a = e; a && /rgba\\(0, 0, 0, 0\\)|transparent/.test(bg); a = a.parentElement) bg = getComputedStyle(a).backgroundColor;
                    return [getComputedStyle(e).color, bg, e.textContent.trim()]; })""")
    context.close()
    assert pairs, "the Proof Index lists nothing"
    rgb = lambda s: [int(x) for x in re.findall(r"\d+", s)[:3]]  # noqa: E731
    poor = [(text, color, bg, round(_contrast(rgb(color), rgb(bg)), 2)) for color, bg, text in pairs
            if _contrast(rgb(color), rgb(bg)) < 4.5]                       # WCAG AA for normal text
    assert not poor, f"unreadable in dark mode (text, colour, background, contrast): {poor[:4]}"


# ----------------------------------------------------------------------------- pytest

@pytest.fixture(scope="module")
def launch(tmp_path_factory, pw):
    from .conftest import chromium_path

    def launch(**options):
        options.setdefault("viewport", {"width": 1200, "height": 900})
        return pw.chromium.launch_persistent_context(str(tmp_path_factory.mktemp("profile")), headless=True,
                                                     executable_path=chromium_path(), args=ARGS, **options)
    return launch


def test_references_name_numbers(built_book):
    check_references_name_numbers(built_book)


def test_bibliography_labels(built_book):
    check_bibliography_labels(built_book)


def test_proofs_numbered_as_the_chapter(built_book):
    check_proofs_numbered_as_the_chapter(built_book)


def test_every_image_has_alt(built_book):
    check_every_image_has_alt(built_book)


def test_no_sideways_overflow(built_book, launch):
    check_no_sideways_overflow(launch, built_book)


def test_proof_index_in_dark_mode(built_book, launch):
    check_proof_index_in_dark_mode(launch, built_book)


if __name__ == "__main__":  # on an existing HTML folder, e.g. one from scripts/build_page.py
    import tempfile

    from playwright.sync_api import sync_playwright

    sys.path.insert(0, str(pathlib.Path(__file__).resolve().parent))
    from conftest import chromium_path

    html = pathlib.Path(sys.argv[1])
    failed = 0
    with sync_playwright() as p:
        def launcher(**options):
            options.setdefault("viewport", {"width": 1200, "height": 900})
            return p.chromium.launch_persistent_context(tempfile.mkdtemp(), executable_path=chromium_path(),
                                                        headless=True, args=ARGS, **options)
        for name, run in [("references", lambda: check_references_name_numbers(html)),
                          ("bibliography", lambda: check_bibliography_labels(html)),
                          ("proofs", lambda: check_proofs_numbered_as_the_chapter(html)),
                          ("alt", lambda: check_every_image_has_alt(html)),
                          ("overflow", lambda: check_no_sideways_overflow(launcher, html)),
                          ("dark", lambda: check_proof_index_in_dark_mode(launcher, html))]:
            try:
                run()
                print(name, "OK")
            except Exception as exc:  # report every check
                failed += 1
                print(name, "FAILED", exc)
    sys.exit(1 if failed else 0)
