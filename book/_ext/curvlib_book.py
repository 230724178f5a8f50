"""Sphinx tweaks for the curvlib book.

* ipywidgets' HTML manager calls the MathJax 2 API; a small shim
  (book/_static/curvlib-mathjax2-shim.js) maps it onto MathJax 3. myst-nb
  adds the manager (RequireJS, @jupyter-widgets/html-manager: several MB)
  only to a page whose notebook saved widget state, and the shim goes with
  it. The pages build no widget in the book (a slider without a kernel
  redraws nothing; their live sliders run only in the notebooks, and the
  book has scrubbers over frames rendered at build time), so no page loads
  either.
* Matplotlib's ``to_jshtml`` animations link a Font Awesome stylesheet from a
  CDN that they do not need (their buttons are inline SVG); the link is
  removed from every page so that nothing asks for the network.
* Page weight (issue 16: every page under 4 MB): the theme's SVG+JS Font
  Awesome (``fontawesome.js``, 1.5 MB on every page) is removed after the
  build; the icons come from the Font Awesome CSS and webfont that the
  theme's stylesheet already carries (tests/book/test_page_weight.py); so
  is the search index on every page but the search page (its only user
  there, the theme's search-as-you-type, is off).

* Launch buttons (Binder, Colab) need the public address of the
  repository, which the sources cannot know: they appear when the build is
  given one, ``CURVLIB_REPOSITORY_URL=https://github.com/OWNER/REPO make book``
  (branch ``CURVLIB_REPOSITORY_BRANCH``, default ``main``). The pages are
  MyST markdown, which Colab cannot open, so both buttons point at the
  page's ``.ipynb``: Binder's at the copy that ``binder/postBuild`` writes
  beside each page when the Binder image is built, Colab's at the branch
  ``CURVLIB_NOTEBOOKS_BRANCH`` (default ``notebooks``) where a maintainer
  publishes the output of ``make notebooks`` (``_build/notebooks/instructor``
  or ``student``, whose layout mirrors the repository's).

* Thebe (live code through a remote kernel) is not used: the book must work
  offline, and sphinx-thebe adds a configuration script twice per page (a
  JavaScript error) that points at a CDN. Its scripts are dropped from every
  page.

* 3D views: the build sets ``CURVLIB_BOOK_BUILD=1``, which the kernels that
  execute the pages inherit, so that ``curvlib.plotting.interactive_view``
  writes its views as files beside the HTML (``html_extra_path``) instead of
  embedding them as it does in any other notebook.

* Notebook download: every page's download menu gets an ``.ipynb`` entry,
  the page converted by book/_ext/curvlib_notebook.py (plain Markdown, the
  macros defined, a setup cell, exercise stubs and check cells) and written
  to ``_notebooks/<page>.ipynb`` in the HTML output. The student edition is
  built from stripped sources, so its menu offers the student notebook. The
  link points at that file; since a page on file:// may not download a
  file beside it, the notebook also travels inside the page and
  book/_static/curvlib-download.js hands it over as a same-origin blob.
"""


import json
import os
import pathlib
import re
import sys

from docutils import nodes


def _drop_thebe(app, pagename, templatename, context, doctree):
    scripts = context.get("script_files")
    if not scripts:
        return
    keep = []
    for js in scripts:
        name = str(js) if not hasattr(js, "filename") else (js.filename or "")
        body = getattr(js, "attributes", {}).get("body", "") if hasattr(js, "attributes") else ""
        if "thebe" in name or "THEBE_JS_URL" in body:
            continue
        keep.append(js)
    context["script_files"] = keep


CDN_LINK = re.compile(r"<link[^>]+href=[\"']https?://[^\"']*font-awesome[^>]*>", re.I)


def _strip_cdn_links(app, doctree, docname):
    for node in doctree.findall(nodes.raw):
        if "html" in node.get("format", "") and "font-awesome" in node.astext():
            text = CDN_LINK.sub("", node.astext())
            node.children = [nodes.Text(text)]
            node.rawsource = text


def _widget_shim_only_with_widgets(app, pagename, templatename, context, doctree):
    """Keep the MathJax 2 shim only on a page that loads the widget manager (it serves nothing else)."""
    scripts = context.get("script_files")
    if not scripts:
        return
    name = lambda js: str(js) if not hasattr(js, "filename") else (js.filename or "")
    if any("html-manager" in name(js) for js in scripts):
        return
    context["script_files"] = [js for js in scripts if "curvlib-mathjax2-shim" not in name(js)]


FONTAWESOME_JS = re.compile(r'[ \t]*<script defer src="[^"]*_static/scripts/fontawesome\.js(\?[^"]*)?"></script>\n?')
SEARCHINDEX_JS = re.compile(r'[ \t]*<script src="(\.\./)*searchindex\.js"></script>\n?')


def _drop_fontawesome_js(app, exception):
    """Remove two scripts the theme's layout template writes into every page, unused there.

    * The theme's Font Awesome script (1.5 MB, SVG+JS): pydata-sphinx-theme's stylesheet already
      carries Font Awesome's CSS and its webfonts (_static/vendor/fontawesome/webfonts/, a font
      fetched only when an icon uses it), so the icons show without the script, which only swaps
      each ``<i>`` for an inline SVG.
    * The search index (0.17 MB) on every page but the search page: the theme loads it for its
      search-as-you-type dialog, which is off here (``search_as_you_type`` is False, the theme's
      default), so the dialog sends the query to search.html, which loads the index itself.

    The tags are written by the theme's layout template, out of reach of ``html-page-context``.
    """
    if exception is not None or app.builder.format != "html":
        return
    as_you_type = str((app.config.html_theme_options or {}).get("search_as_you_type", False)).lower() == "true"
    out = pathlib.Path(app.outdir)
    for page in out.rglob("*.html"):
        if page.relative_to(out).parts[0].startswith("_") or page.relative_to(out).parts[0] == "views":
            continue
        text = page.read_text(encoding="utf-8")
        new = FONTAWESOME_JS.sub("", text)
        if not as_you_type and page.relative_to(out).as_posix() != "search.html":
            new = SEARCHINDEX_JS.sub("", new)
        if new != text:
            page.write_text(new, encoding="utf-8")


def _launch_config(app, config):
    """Turn the launch buttons on when the build is told where the repository is public."""
    url = os.environ.get("CURVLIB_REPOSITORY_URL", "").strip().rstrip("/")
    if not url:
        return
    options = dict(config.html_theme_options)
    options.update(
        repository_url=url,
        repository_branch=os.environ.get("CURVLIB_REPOSITORY_BRANCH", "main"),
        path_to_docs="",
        use_repository_button=True,
        launch_buttons={"binderhub_url": "https://mybinder.org", "colab_url": "https://colab.research.google.com",
                        "notebook_interface": "jupyterlab"},
    )
    config.html_theme_options = options


def _launch_to_ipynb(app, pagename, templatename, context, doctree):
    """Point the theme's launch links at the page's notebook instead of its MyST source."""
    page = f"{pagename}.md"
    branch = app.config.html_theme_options.get("repository_branch", "main")
    notebooks = os.environ.get("CURVLIB_NOTEBOOKS_BRANCH", "notebooks")
    for group in context.get("header_buttons", []):
        if group.get("label") != "launch-buttons":
            continue
        for button in group.get("buttons", []):
            url = button.get("url", "")
            if not url.endswith(page):
                continue
            url = url[: -len(page)] + f"{pagename}.ipynb"
            if button.get("text") == "Colab":
                url = url.replace(f"/blob/{branch}/", f"/blob/{notebooks}/", 1)
            button["url"] = url


def _add_shim(app):
    app.add_js_file("curvlib-mathjax2-shim.js", priority=501)
    app.add_js_file("curvlib-download.js")


def _notebook_book(app):
    book = getattr(app, "_curvlib_notebook_book", None)
    if book is None:
        sys.path.insert(0, str(pathlib.Path(__file__).resolve().parent))
        import curvlib_notebook

        book = app._curvlib_notebook_book = (curvlib_notebook, curvlib_notebook.Book(app.srcdir))
    return book


def _notebook_download(app, pagename, templatename, context, doctree):
    """Write the page's notebook into the HTML output and offer it first in the download menu."""
    if doctree is None or app.builder.format != "html":
        return
    source = pathlib.Path(app.env.doc2path(pagename))
    if source.suffix != ".md" or not source.exists():
        return
    module, book = _notebook_book(app)
    executed = module.executed_copy(source, [pathlib.Path(app.outdir).parent])
    nb = module.page_to_notebook(source, book, repository_url=module.repository_url(), executed=executed)
    target = pathlib.Path(app.outdir) / "_notebooks" / f"{pagename}.ipynb"
    module.write_notebook(nb, target)
    # a page on file:// may not download a file beside it (another origin for the browser): the notebook
    # also travels inside the page, and curvlib-download.js offers it as a same-origin blob
    inline = json.dumps(nb, ensure_ascii=False).replace("</", "<\\/")
    context["body"] = context.get("body", "") + (
        f'<script type="application/json" id="curvlib-notebook" data-name="{pathlib.PurePosixPath(pagename).name}.ipynb">'
        f"{inline}</script>")
    url = context["pathto"](f"_notebooks/{pagename}.ipynb", 1)
    for group in context.get("header_buttons", []):
        if group.get("label") != "download-buttons":
            continue
        group["buttons"].insert(0, {"type": "link", "url": url, "text": ".ipynb", "icon": "fas fa-code",
                                    "tooltip": "Download this page as a Jupyter notebook",
                                    "label": "download-ipynb-button"})


def setup(app):
    os.environ["CURVLIB_BOOK_BUILD"] = "1"  # inherited by the kernels that execute the pages
    app.connect("html-page-context", _notebook_download, priority=600)
    app.connect("config-inited", _launch_config)
    app.connect("builder-inited", _add_shim)
    app.connect("html-page-context", _launch_to_ipynb, priority=600)
    app.connect("doctree-resolved", _strip_cdn_links)
    app.connect("html-page-context", _drop_thebe, priority=900)
    app.connect("html-page-context", _widget_shim_only_with_widgets, priority=900)
    app.connect("build-finished", _drop_fontawesome_js)
    return {"parallel_read_safe": True, "parallel_write_safe": True}
