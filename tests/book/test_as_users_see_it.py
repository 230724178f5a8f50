"""The built book in an ordinary Chromium: no --allow-file-access-from-files, no other relaxing flag.

A student opens the book from file://. Then the search must work without
console errors (Sphinx's snippets would fetch() page sources, which the
browser refuses), the download menu must deliver the page's notebook, and
a 3D view must not trap the page: the wheel scrolls the page unless Ctrl is
held or the view was clicked, a vertical one-finger swipe scrolls the page,
and on a phone the view takes at most 60 % of the screen's height.

The checks are functions of an HTML folder, so that they also run on a
single page built with scripts/build_page.py
(``python tests/book/_browser.py /tmp/h-build/_build/html book/gaussian-curvature``); they live in
tests/book/_browser.py, shared with test_users_audit.py.
"""

import pytest

from ._browser import ARGS, check_download, check_phone, check_search, check_view_respects_the_page

pytestmark = pytest.mark.book

VIEW_PAGES = ["book/gaussian-curvature", "book/mean-curvature"]


# ----------------------------------------------------------------------------- pytest


@pytest.fixture(scope="module")
def plain(tmp_path_factory, pw):
    from .conftest import chromium_path

    def launch(**options):
        profile = tmp_path_factory.mktemp("plain-profile")
        options.setdefault("viewport", {"width": 1200, "height": 900})
        return pw.chromium.launch_persistent_context(str(profile), executable_path=chromium_path(),
                                                     headless=True, args=ARGS, accept_downloads=True, **options)
    return launch


@pytest.fixture(scope="module")
def plain_context(plain):
    context = plain()
    yield context
    context.close()


def test_search_from_file_without_errors(built_book, plain_context):
    check_search(plain_context, built_book)


@pytest.mark.parametrize("page", ["book/intro", "book/exercises"])
def test_download_menu_delivers_the_notebook(built_book, plain_context, tmp_path, page):
    nb = check_download(plain_context, built_book, page, tmp_path)
    if page == "book/exercises":
        assert any("curvlib-check" in c["metadata"].get("tags", []) for c in nb["cells"])


@pytest.mark.parametrize("page", VIEW_PAGES)
def test_3d_view_lets_the_page_scroll(built_book, plain_context, page):
    check_view_respects_the_page(plain_context, built_book, page)


@pytest.mark.parametrize("page", VIEW_PAGES)
def test_3d_view_on_a_phone(built_book, plain, page):
    check_phone(plain, built_book, page)
