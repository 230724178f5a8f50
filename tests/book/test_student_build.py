"""The student edition, built for real: no solution's content survives in its HTML or notebooks.

For every solution block of the book's sources, its distinctive lines (code
and prose lines of some length) are searched for in the student HTML and in
the student notebooks; none may appear. The reader edition, by contrast,
must contain them (so the search can fail).
"""

import json
import pathlib
import re
import subprocess
import sys

import pytest

from ._solutions import solution_lines

ROOT = pathlib.Path(__file__).resolve().parents[2]
pytestmark = pytest.mark.book

@pytest.fixture(scope="module")
def student_build(built_book, student_book):
    # the student HTML comes from the session's one build (conftest.student_book); the notebooks from here
    proc = subprocess.run([sys.executable, str(ROOT / "scripts" / "student_edition.py"), "notebooks"], cwd=ROOT,
                          stdout=subprocess.PIPE, stderr=subprocess.STDOUT, text=True)
    assert proc.returncode == 0, proc.stdout[-5000:]
    return student_book, ROOT / "_build" / "notebooks"


def _text_of_html(path):
    import html as htmllib

    return htmllib.unescape(re.sub(r"<[^>]+>", "", path.read_text()))


def test_student_html_and_notebooks_have_no_solution_text(built_book, student_build):
    html_dir, nb_dir = student_build
    lines = solution_lines()
    assert sum(map(len, lines.values())) >= 20, "too few solution lines to make the search meaningful"
    for page, needles in lines.items():
        reader = _text_of_html(built_book / "book" / f"{page}.html")
        student = _text_of_html(html_dir / "book" / f"{page}.html")
        nb_student = json.dumps(json.loads((nb_dir / "student" / "book" / f"{page}.ipynb").read_text()))
        nb_teacher = json.dumps(json.loads((nb_dir / "instructor" / "book" / f"{page}.ipynb").read_text()))
        present = [l for l in needles if l in reader]
        assert present, f"{page}: no solution line found in the reader edition; the search is broken"
        leaked_html = [l for l in needles if l in student]
        leaked_nb = [l for l in needles if json.dumps(l)[1:-1] in nb_student]
        assert not leaked_html, f"{page}: solution text in the student HTML: {leaked_html[:3]}"
        assert not leaked_nb, f"{page}: solution text in the student notebook: {leaked_nb[:3]}"
        assert any(json.dumps(l)[1:-1] in nb_teacher for l in needles), f"{page}: instructor notebook lacks solutions"


def test_student_edition_has_no_instructors_page(built_book, student_build):
    """Not in the HTML, not in the search index, not among the notebooks (the reader edition has it)."""
    html_dir, nb_dir = student_build
    assert (built_book / "book" / "instructors.html").exists()
    assert '"book/instructors"' in (built_book / "searchindex.js").read_text()
    assert not (html_dir / "book" / "instructors.html").exists()
    assert '"book/instructors"' not in (html_dir / "searchindex.js").read_text()
    assert not (nb_dir / "student" / "book" / "instructors.ipynb").exists()
    assert not (html_dir / "_notebooks" / "book" / "instructors.ipynb").exists()
    assert (nb_dir / "instructor" / "book" / "instructors.ipynb").exists()
    for page in html_dir.glob("book/*.html"):
        assert "instructors.html" not in page.read_text(), f"{page.name} links to the instructors' page"
