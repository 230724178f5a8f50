"""The lines only the book's solutions contain: what the student edition must not show and the reader's must.

Shared by tests/book/test_student_build.py and tests/book/test_users_audit.py.
"""

import importlib.util
import pathlib
import re

ROOT = pathlib.Path(__file__).resolve().parents[2]
spec = importlib.util.spec_from_file_location("student_edition", ROOT / "scripts" / "student_edition.py")
student_edition = importlib.util.module_from_spec(spec)
spec.loader.exec_module(student_edition)


def solution_lines():
    """{page: [distinctive lines that only a solution contains]}."""
    found = {}
    for page in sorted((ROOT / "book").glob("*.md")):
        text = page.read_text()
        stripped, n = student_edition.strip_solutions(text)
        if not n:
            continue
        kept = set(stripped.splitlines())
        lines = [l.strip() for l in text.splitlines() if l not in kept]
        lines = [l for l in lines if len(l) >= 30 and not l.startswith(("```", ":::", ":class:", ":label:", "#"))
                 and not re.search(r"[$\\&<>]", l) and l not in stripped]  # only what solutions alone contain
        found[page.stem] = lines
    return found
