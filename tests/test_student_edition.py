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
