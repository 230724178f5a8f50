"""Sphinx tweaks for the curvlib book.

* ipywidgets' HTML manager calls the MathJax 2 API; a small shim
  (book/_static/curvlib-mathjax2-shim.js) maps it onto MathJax 3.
* Matplotlib's ``to_jshtml`` animations link a Font Awesome stylesheet from a
  CDN that they do not need (their buttons are inline SVG); the link is
  removed from every page so that nothing asks for the network.

* Thebe (live code through a remote kernel) is not used: the book must work
  offline, and sphinx-thebe adds a configuration script twice per page (a
  JavaScript error) that points at a CDN. Its scripts are dropped from every
  page.
"""


import re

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


def _add_shim(app):
    app.add_js_file("curvlib-mathjax2-shim.js", priority=501)


def setup(app):
    app.connect("builder-inited", _add_shim)
    app.connect("doctree-resolved", _strip_cdn_links)
    app.connect("html-page-context", _drop_thebe, priority=900)
    return {"parallel_read_safe": True, "parallel_write_safe": True}
