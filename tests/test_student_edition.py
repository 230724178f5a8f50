"""The student edition removes every solution, text and code, and nothing else."""

import importlib.util
import pathlib
import re

import pytest

ROOT = pathlib.Path(__file__).resolve().parents[1]
spec = importlib.util.spec_from_file_location("student_edition", ROOT / "scripts" / "student_edition.py")
student_edition = importlib.util.module_from_spec(spec)
spec.loader.exec_module(student_edition)

PAGE = """# Exercises

```{exercise}
:label: ex-one
Compute it.
```

```{solution-start} ex-one
:class: dropdown
```

The answer is SECRET-TEXT.

```{code-cell} ipython3
secret_code = 42
```

```{solution-end}
```

```{exercise}
:label: ex-two
Again.
```

````{solution} ex-two
:class: dropdown
Also SECRET-TWO, with a fence inside:
```python
x = 1
```
````

Closing text stays.
"""


def test_strip_removes_gated_and_plain_solutions():
    text, n = student_edition.strip_solutions(PAGE)
    assert n == 2
    for secret in ("SECRET-TEXT", "secret_code", "SECRET-TWO", "solution-start", "solution-end", "{solution}"):
        assert secret not in text
    for kept in ("Compute it.", "Again.", "Closing text stays.", ":label: ex-one"):
        assert kept in text


def test_unterminated_gated_solution_is_an_error():
    with pytest.raises(ValueError, match="solution-end"):
        student_edition.strip_solutions("```{solution-start} ex\n```\ntext\n")


def test_book_sources_strip_cleanly():
    directive = re.compile(r"^(`{3,}|:{3,})\{solution", re.M)
    stripped = 0
    for page in (ROOT / "book").glob("*.md"):
        text, n = student_edition.strip_solutions(page.read_text())
        stripped += n
        assert not directive.search(text), page.name
    assert stripped >= 7  # at least the seven exercises of §5.9 have solutions


def test_student_toc_leaves_out_the_instructors_pages():
    import yaml

    toc = yaml.safe_load((ROOT / "_toc.yml").read_text())
    files = [c["file"] for part in toc["parts"] for c in part["chapters"]]
    assert "book/instructors" in files  # the reader edition has it: the test can fail
    student = student_edition.student_toc(toc)
    kept = [c["file"] for part in student["parts"] for c in part["chapters"]]
    assert kept == [f for f in files if f != "book/instructors"]
    assert student["root"] == toc["root"]


def test_links_to_the_instructors_page_become_plain_text():
    text = "See {doc}`the notes for teachers <instructors>` and {doc}`instructors`; {doc}`exercises` stays."
    out = student_edition.unlink_instructor_pages(text)
    assert out == "See the notes for teachers and the instructors' page; {doc}`exercises` stays."


def test_student_sources_have_no_instructors_page(tmp_path):
    import yaml

    src, removed = student_edition.student_sources(tmp_path / "src")
    assert removed >= 7
    assert (ROOT / "book" / "instructors.md").exists() and not (src / "book" / "instructors.md").exists()
    toc = yaml.safe_load((src / "_toc.yml").read_text())
    assert "book/instructors" not in [c["file"] for part in toc["parts"] for c in part["chapters"]]
    for page in (src / "book").glob("*.md"):  # nothing links to the missing page (a strict build would fail)
        assert not re.search(r"\{doc\}`[^`]*instructors", page.read_text()), page.name


EDITIONS = """Shared text.

% edition: full
From scratch:

```{code-cell} ipython3
FROM-SCRATCH = 1
```
% edition: student
% From the library:
%
% ```{code-cell} ipython3
% LIBRARY-CALL = 2
% ```
% edition: end

% edition: full
Only in the full edition: FULL-ONLY.
% edition: end

% edition: student
% Only in the student edition.
% edition: end

More shared text.
"""


def test_edition_regions_swap_in_the_student_edition():
    text, n = student_edition.strip_solutions(EDITIONS)
    assert n == 0
    for gone in ("FROM-SCRATCH", "FULL-ONLY", "From scratch", "% edition", "% From the library"):
        assert gone not in text
    assert "From the library:\n\n```{code-cell} ipython3\nLIBRARY-CALL = 2\n```\n" in text
    for kept in ("Shared text.", "Only in the student edition.", "More shared text."):
        assert kept in text


def test_the_full_edition_sees_the_student_parts_as_comments_only():
    # what MyST shows or runs in the full edition: every line that is not a MyST comment
    shown = "".join(line for line in EDITIONS.splitlines(keepends=True) if not line.startswith("%"))
    assert "FROM-SCRATCH" in shown and "FULL-ONLY" in shown
    assert "LIBRARY-CALL" not in shown and "Only in the student edition" not in shown


@pytest.mark.parametrize("bad, match", [
    ("% edition: full\ntext\n", "has no '% edition: end'"),
    ("% edition: student\n% text\n", "has no '% edition: end'"),
    ("% edition: end\n", "line 1"),
    ("% edition: full\n% edition: full\n% edition: end\n", "line 2"),
    ("% edition: teacher\n% edition: end\n", "line 1"),
    ("% edition: student\nnot a comment\n% edition: end\n", "must be a MyST comment"),
    ("```{code-cell} ipython3\n% edition: full\n```\n% edition: end\n", "inside a code cell"),
])
def test_a_malformed_edition_region_is_an_error(bad, match):
    with pytest.raises(ValueError, match=match):
        student_edition.edition_text(bad)


def test_the_book_pages_student_versions_are_well_formed():
    marked = 0
    for page in (ROOT / "book").glob("*.md"):
        text = page.read_text()
        marked += text.count("% edition: full")
        out = student_edition.edition_text(text)          # raises on a malformed region
        assert "% edition:" not in out, page.name
    assert marked >= 5   # the pages that would solve a programming exercise have their full-edition parts
