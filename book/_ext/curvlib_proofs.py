"""Number the book's definitions and propositions as the chapter does.

sphinx-proof numbers each kind of directive with one counter over the whole
book (Definition 1, 2, ...), while the chapter says Definition 5.1-5.4 and
Proposition 5.1-5.7, and the prose cites those numbers. A numbered
``prf:`` directive of this book therefore carries its chapter number in its
label, ``definition-5.3``, ``proposition-5.2``, and this extension gives it
that number: in its box, in every ``{prf:ref}`` to it and in the LaTeX
output, since all of them read Sphinx's ``env.toc_fignumbers``. A statement
that is not numbered in the chapter is written ``:nonumber:``; a numbered
one whose label names no chapter number is a warning (a strict build fails),
so the book cannot print "Proposition 4" next to a chapter that has no such
thing.
"""

import re

from sphinx.util import logging

logger = logging.getLogger(__name__)

CHAPTER_LABEL = re.compile(r"^(?P<kind>[a-z]+)-(?P<chapter>\d+)\.(?P<number>\d+)$")


def chapter_number(label, kind):
    """The chapter's number ``(5, 3)`` named by a label such as ``definition-5.3``, or None.

    >>> chapter_number("definition-5.3", "definition")
    (5, 3)
    >>> chapter_number("proposition-5.3", "definition") is None   # the label names another kind
    True
    >>> chapter_number("prop-first-variation", "proposition") is None
    True
    """
    match = CHAPTER_LABEL.match(label)
    if match is None or match["kind"] != kind:
        return None
    return int(match["chapter"]), int(match["number"])


def _renumber(app, env):
    proofs = getattr(env, "proof_list", {})
    seen = {}
    for docname, kinds in env.toc_fignumbers.items():
        for kind, numbers in kinds.items():
            for node_id in list(numbers):
                entry = proofs.get(node_id)
                if entry is None or entry["docname"] != docname or entry["nonumber"]:
                    continue  # a figure, table, code block or equation: not ours
                number = chapter_number(entry["label"], entry["realtype"])
                if number is None:
                    logger.warning(f"{entry['realtype']} '{entry['label']}' is numbered but its label names no "
                                   f"chapter number: label it {entry['realtype']}-5.N after the chapter's "
                                   f"{entry['realtype'].title()} 5.N, or write :nonumber:",
                                   location=docname)
                    continue
                other = seen.setdefault((entry["realtype"], number), entry["label"])
                if other != entry["label"]:
                    logger.warning(f"{entry['label']} and {other} both get the number "
                                   f"{'.'.join(map(str, number))}", location=docname)
                numbers[node_id] = number
    return []


def setup(app):
    # after the toctree collector has assigned sphinx's own numbers (same event, default priority 500)
    app.connect("env-get-updated", _renumber, priority=900)
    return {"parallel_read_safe": True, "parallel_write_safe": True}
