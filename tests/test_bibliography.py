"""The bibliography's labels are readable: [DMSB99] for Desbrun, Meyer, Schröder and Barr, not [DMSchroderB99].

sphinxcontrib-bibtex labels the references with pybtex's label style of the
configured bibliography style (``bibtex_default_style``, default ``alpha``).
That style takes the first letter of each author's last name; a last name
written with a TeX accent in braces (``Schr{\\"o}der``) counts as a braced
group and is copied whole. The names are therefore written in UTF-8.
"""

import pathlib
import re

import yaml
from pybtex.database import parse_file
from pybtex.plugin import find_plugin

ROOT = pathlib.Path(__file__).resolve().parent.parent
LABEL = re.compile(r"^[A-Za-z]{1,4}\+?\d{2}[a-z]?$")  # initials (or 3 letters of a single name), then the year


def _labels():
    config = yaml.safe_load((ROOT / "_config.yml").read_text())
    style_name = config["sphinx"]["config"].get("bibtex_default_style", "alpha")
    style = find_plugin("pybtex.style.formatting", style_name)()
    bib = parse_file(str(ROOT / "book" / "references.bib"), "bibtex")
    return dict(zip(bib.entries, style.format_labels(bib.entries.values())))


def test_labels_are_short_initials_and_year():
    labels = _labels()
    assert len(labels) >= 10
    unreadable = {key: label for key, label in labels.items() if not LABEL.match(label)}
    assert not unreadable, unreadable
    assert labels["desbrun1999implicit"] == "DMSB99" and labels["meyer2003discrete"] == "MDSB03"


def test_author_names_carry_no_braced_accents():
    text = (ROOT / "book" / "references.bib").read_text()
    authors = re.findall(r"^\s*author\s*=\s*\{(.*)\},?\s*$", text, flags=re.M)
    assert authors
    braced = [a for a in authors if "{" in a or "\\" in a]
    assert not braced, f"write accented names in UTF-8 (a braced accent spoils the label): {braced}"
