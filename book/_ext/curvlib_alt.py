"""Text alternatives for the pictures of HTML outputs (matplotlib ``to_jshtml`` animations).

A code cell's picture gets its alt text from the cell's metadata,
``mystnb: image: alt: ...``; myst-nb applies it to image outputs (PNG) only.
An animation is an HTML output whose frames are shown in an ``<img>`` with no
alt attribute; this extension gives every such ``<img>`` of a cell the
cell's ``mystnb.image.alt``, so one metadata key describes a cell's picture
whichever way it is displayed. tests/book/test_smaller_fixes.py requires an
alt on every image of the built pages.
"""

import html
import re

from docutils import nodes

IMG_WITHOUT_ALT = re.compile(r"<img\b(?![^>]*\balt=)", re.I)


def cell_alt(metadata):
    """The alt text a cell's metadata gives its picture, or None.

    >>> cell_alt({"mystnb": {"image": {"alt": "A torus"}}})
    'A torus'
    >>> cell_alt({"tags": ["hide-input"]}) is None
    True
    """
    image = ((metadata or {}).get("mystnb") or {}).get("image") or {}
    alt = image.get("alt")
    return str(alt).strip() or None if alt is not None else None


def add_alt(text, alt):
    """`text` (HTML) with ``alt="..."`` on every ``<img>`` that has none.

    >>> add_alt('<img id="f" src="x"> <img alt="kept" src="y">', 'a "frame"')
    '<img alt="a &quot;frame&quot;" id="f" src="x"> <img alt="kept" src="y">'
    """
    return IMG_WITHOUT_ALT.sub(lambda m: f'<img alt="{html.escape(alt, quote=True)}"', text)


def _fill_alt(app, doctree, docname):
    for cell in doctree.findall(nodes.container):
        if cell.get("nb_element") != "cell_code":
            continue
        alt = cell_alt(cell.get("cell_metadata"))
        if alt is None:
            continue
        for raw in cell.findall(nodes.raw):
            if "html" not in raw.get("format", "") or "<img" not in raw.astext():
                continue
            text = add_alt(raw.astext(), alt)
            raw.children = [nodes.Text(text)]
            raw.rawsource = text


def setup(app):
    app.connect("doctree-resolved", _fill_alt)
    return {"parallel_read_safe": True, "parallel_write_safe": True}
