"""The ``curvlib-api`` directive: an API reference that grows with the library.

``curvlib/__init__.py`` imports its public names in blocks, each under a
comment naming the topic. The directive reads those blocks and emits one
section per topic with an autodoc entry (numpydoc-rendered) for every name,
then one section per sub-package (``curvlib.shapes``, ``curvlib.smooth``,
``curvlib.plotting``, ...) from their ``__all__``. A function added to the
library and exported in ``__init__.py`` therefore appears here without
editing the page; tests/test_api_page.py checks that nothing is missing.
"""

import importlib
import inspect
import pathlib
import re

from docutils import nodes
from docutils.statemachine import StringList
from sphinx.util.docutils import SphinxDirective
from sphinx.util.nodes import nested_parse_with_titles

SUBPACKAGES = [
    ("curvlib.shapes", "Meshes with exact curvature (curvlib.shapes)"),
    ("curvlib.smooth", "Smooth surfaces, symbolically (curvlib.smooth)"),
    ("curvlib.smooth.catalogue", "The catalogue of surfaces (curvlib.smooth.catalogue)"),
    ("curvlib.plotting", "Figures and 3D views (curvlib.plotting)"),
    ("curvlib.exercises", "Exercise checkers (curvlib.exercises)"),
]


def topic_blocks(init_path):
    """[(topic, [names])] from the commented import blocks of an __init__.py."""
    blocks, topic = [], None
    text = pathlib.Path(init_path).read_text()
    for stmt in re.split(r"\n(?=\S)", text):
        line = stmt.strip()
        if line.startswith("#"):
            topic = line.lstrip("# ").strip()
            rest = line.split("\n", 1)
            if len(rest) == 1:
                continue
            line = rest[1]
        m = re.match(r"from \.[\w.]* import \(?([\w\s,]+)\)?", line, flags=re.S)
        if m and topic:
            names = [n.strip() for n in m.group(1).replace("\n", " ").split(",") if n.strip()]
            if not blocks or blocks[-1][0] != topic:
                blocks.append((topic, []))
            blocks[-1][1].extend(names)
    return blocks


def _entry(modname, name, obj):
    """MyST markup documenting one object (the page is a MyST document)."""
    full = f"{modname}.{name}"
    if inspect.ismodule(obj):
        if obj.__name__ in dict(SUBPACKAGES):
            return [f"See [{obj.__name__}](#api-{obj.__name__.replace('.', '-')}) below.", ""]
        return ["```{eval-rst}", f".. automodule:: {obj.__name__}", "   :members:", "```", ""]
    # autodoc emits reStructuredText, so each entry is an eval-rst block
    if inspect.isclass(obj):
        return ["```{eval-rst}", f".. autoclass:: {full}", "   :members:", "```", ""]
    if callable(obj):
        return ["```{eval-rst}", f".. autofunction:: {full}", "```", ""]
    return ["```{eval-rst}", f".. autodata:: {full}", "   :annotation:", "```", ""]


def api_rst():
    import curvlib

    lines = []
    for topic, names in topic_blocks(pathlib.Path(curvlib.__file__)):
        title = topic[0].upper() + topic[1:]
        lines += [f"## {title}", ""]
        for name in names:
            if name in curvlib.__all__:
                lines += _entry("curvlib", name, getattr(curvlib, name))
    for modname, title in SUBPACKAGES:
        try:
            mod = importlib.import_module(modname)
        except ImportError:
            continue
        lines += [f"(api-{modname.replace('.', '-')})=", f"## {title}", ""]
        lines += ["```{eval-rst}", f".. automodule:: {modname}", "   :no-members:", "```", ""]
        names = getattr(mod, "__all__", None) or [n for n, o in vars(mod).items()
                                                     if not n.startswith("_") and inspect.isfunction(o)
                                                     and o.__module__ == modname]
        for name in names:
            lines += _entry(modname, name, getattr(mod, name))
    return lines


class CurvlibAPI(SphinxDirective):
    has_content = False

    def run(self):
        node = nodes.section()
        node.document = self.state.document
        nested_parse_with_titles(self.state, StringList(api_rst(), source="curvlib-api"), node)
        return node.children


def setup(app):
    app.add_directive("curvlib-api", CurvlibAPI)
    return {"parallel_read_safe": True, "parallel_write_safe": True}
