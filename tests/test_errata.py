"""The errata are numbered once, on book/errata.md, and every number used elsewhere resolves there.

Checked statically on the sources (no build needed):
- every "erratum N" / "errata N-M" in book/*.md and curvlib/**/*.py has 1 <= N <= 26;
- book/errata.md has exactly one entry (a label ``(errata-item-N)=`` and a heading "N. ...") per N;
- each entry links with {ref} to a label ``erratum-N`` (same N) defined exactly once in book/*.md;
- every Erratum box in the book carries such a label, and a box labelled for an item the errata
  page calls a note is a Note box, the others Erratum boxes;
- in the prose of book pages (outside code cells) every "erratum N" is the text of a {ref} link to
  item N (the errata page entry or its box), so a reader can follow it;
- the checkers' messages in curvlib.exercises say where erratum N is ("on the book's errata page").
"""

import ast
import pathlib
import re

import pytest

ROOT = pathlib.Path(__file__).resolve().parents[1]
BOOK = ROOT / "book"
N_ERRATA = 26

# "erratum 12", "errata 5-8", "errata 25 and 17", "Erratum\n 7" (across a line break)
MENTION = re.compile(r"\berrat(?:um|a)\s+(\d+)((?:\s*(?:-|–|,|and)\s*\d+)*)", re.IGNORECASE)
LABEL = re.compile(r"^\(([\w-]+)\)=\s*$", re.MULTILINE)
REF = re.compile(r"\{ref\}`([^`<]*?)\s*(?:<([^`>]+)>)?`")
BOX = re.compile(r"^(?::{3,}|`{3,})\{admonition\}\s*(\S+)", re.MULTILINE)
CODE_CELL = re.compile(r"^```\{code-cell\}.*?^```\s*$", re.MULTILINE | re.DOTALL)


def numbers(text):
    """All erratum numbers mentioned in text, ranges expanded."""
    found = []
    for m in MENTION.finditer(text):
        nums = [int(m.group(1))] + [int(x) for x in re.findall(r"\d+", m.group(2))]
        if re.search(r"[-–]", m.group(2) or ""):
            lo, hi = nums[0], nums[-1]
            nums = list(range(lo, hi + 1)) if lo <= hi else nums
        found += nums
    return found


def pages(book=BOOK):
    return {p.name: p.read_text() for p in sorted(book.glob("*.md"))}


def labels(texts):
    """label -> list of (page, line index) where it is defined."""
    out = {}
    for name, text in texts.items():
        for m in LABEL.finditer(text):
            out.setdefault(m.group(1), []).append((name, text.count("\n", 0, m.start())))
    return out


def errata_entries(text):
    """N -> the text of entry N of the errata page (from its label to the next label or heading ##)."""
    parts = re.split(r"^\((errata-item-\d+)\)=\s*$", text, flags=re.MULTILINE)
    entries = {}
    for label, body in zip(parts[1::2], parts[2::2]):
        body = re.split(r"^## ", body, flags=re.MULTILINE)[0]
        entries.setdefault(int(label.rsplit("-", 1)[1]), []).append(body)
    return entries


def problems(book=BOOK, code=ROOT / "curvlib"):
    """Every violation of the rules in the module docstring, as readable strings."""
    texts = pages(book)
    errs = []
    # 1. numbers in range, in the book and in the library
    sources = dict(texts)
    sources.update({str(p.relative_to(code.parent)): p.read_text() for p in sorted(code.rglob("*.py"))})
    for name, text in sources.items():
        bad = [n for n in numbers(text) if not 1 <= n <= N_ERRATA]
        if bad:
            errs.append(f"{name}: erratum numbers out of 1..{N_ERRATA}: {bad}")
    if "errata.md" not in texts:
        return errs + ["book/errata.md is missing"]
    defined = labels(texts)
    # 2. one entry per number, each linking to its box
    entries = errata_entries(texts["errata.md"])
    for n in range(1, N_ERRATA + 1):
        if len(entries.get(n, [])) != 1:
            errs.append(f"errata.md: {len(entries.get(n, []))} entries for erratum {n} (want 1)")
            continue
        body = entries[n][0]
        if not re.match(rf"\s*###\s+{n}\.\s", body):
            errs.append(f"errata.md: entry {n} does not start with the heading '### {n}. ...'")
        targets = [m.group(2) or m.group(1) for m in REF.finditer(body)]
        if f"erratum-{n}" not in targets:
            errs.append(f"errata.md: entry {n} has no {{ref}} link to erratum-{n} (links: {targets})")
        for t in targets:
            if len(defined.get(t, [])) != 1:
                errs.append(f"errata.md: entry {n} links to '{t}', defined {len(defined.get(t, []))} times")
    extra = sorted(set(entries) - set(range(1, N_ERRATA + 1)))
    if extra:
        errs.append(f"errata.md: entries for numbers out of range: {extra}")
    notes = {n for n, b in entries.items() if re.match(r"\s*###[^\n]*\(a note", b[0])}
    # 3. every Erratum box labelled; box kind matches the errata page
    for name, text in texts.items():
        lines = text.splitlines()
        for m in BOX.finditer(text):
            i = text.count("\n", 0, m.start())
            above = []
            j = i - 1
            while j >= 0 and LABEL.match(lines[j]):
                above.append(LABEL.match(lines[j]).group(1))
                j -= 1
            items = [int(a.rsplit("-", 1)[1]) for a in above if re.fullmatch(r"erratum-\d+", a)]
            kind = m.group(1).lower()
            if kind == "erratum" and not items:
                errs.append(f"{name}:{i + 1}: an Erratum box without an (erratum-N)= label directly above it")
            for n in items:
                want = "note" if n in notes else "erratum"
                if kind != want:
                    errs.append(f"{name}:{i + 1}: erratum {n} is {'a note' if want == 'note' else 'an erratum'}"
                                f" on the errata page but its box is titled '{m.group(1)}'")
    for label, where in defined.items():
        if re.fullmatch(r"(erratum|errata-item)-\d+", label):
            n = int(label.rsplit("-", 1)[1])
            if not 1 <= n <= N_ERRATA:
                errs.append(f"{where[0][0]}: label {label} out of 1..{N_ERRATA}")
            if len(where) > 1:
                errs.append(f"label {label} defined {len(where)} times: {where}")
    # 4. prose mentions are links to the right item
    for name, text in texts.items():
        prose = CODE_CELL.sub("", text)
        for m in REF.finditer(prose):
            shown, target = m.group(1), m.group(2) or m.group(1)
            said = numbers(shown)
            if said:
                ok = len(said) == 1 and target in (f"erratum-{said[0]}", f"errata-item-{said[0]}")
                if not ok:
                    errs.append(f"{name}: link '{m.group(0)}' does not point at erratum {said}")
        unlinked = numbers(REF.sub("", prose))
        if unlinked:
            errs.append(f"{name}: 'erratum N' in prose without a {{ref}} link: {unlinked}")
    # 5. the checkers' messages say where to look
    for p in sorted((code / "exercises").glob("*.py")):
        tree = ast.parse(p.read_text())
        docs = {id(n.body[0].value) for n in ast.walk(tree)
                if isinstance(n, (ast.Module, ast.FunctionDef, ast.ClassDef)) and n.body
                and isinstance(n.body[0], ast.Expr) and isinstance(n.body[0].value, ast.Constant)}
        for node in ast.walk(tree):
            if isinstance(node, ast.Constant) and isinstance(node.value, str) and id(node) not in docs:
                for m in MENTION.finditer(node.value):
                    if not node.value[m.end():].startswith(" on the book's errata page"):
                        errs.append(f"{p.name}:{node.lineno}: message says '{m.group(0)}' without "
                                    "\"on the book's errata page\"")
    return errs


def test_errata_numbers_resolve():
    errs = problems()
    assert not errs, "\n".join(errs)


def test_numbers_expand_ranges():
    assert numbers("errata 5-8 and erratum 12; Erratum\n 7") == [5, 6, 7, 8, 12, 7]
    assert numbers("errata 25 and 17") == [25, 17]
    assert numbers("the erratum above, errata.md") == []


def _copy_book(tmp_path):
    book = tmp_path / "book"
    book.mkdir()
    for name, text in pages().items():
        (book / name).write_text(text)
    code = tmp_path / "curvlib" / "exercises"
    code.mkdir(parents=True)
    for p in (ROOT / "curvlib" / "exercises").glob("*.py"):
        (code / p.name).write_text(p.read_text())
    return book, code.parent


def _edit(path, old, new):
    text = path.read_text()
    assert old in text, f"{old!r} not in {path.name}"
    path.write_text(text.replace(old, new, 1))


@pytest.mark.parametrize("break_it, expect", [
    (lambda b, c: _edit(b / "second-fundamental-form.md", "(erratum-1)=\n", ""),
     "without an (erratum-N)= label"),                                        # a box loses its label
    (lambda b, c: _edit(b / "errata.md", "(errata-item-26)=", "(errata-item-27)="),
     "entries for erratum 26"),                                               # an entry missing
    (lambda b, c: _edit(b / "comparison.md", "{ref}`erratum 12 <errata-item-12>`", "erratum 12"),
     "without a {ref} link"),                                                 # a bare number in prose
    (lambda b, c: _edit(b / "comparison.md", "{ref}`erratum 12 <errata-item-12>`",
                        "{ref}`erratum 12 <errata-item-13>`"), "does not point at"),
    (lambda b, c: _edit(b / "real-meshes.md", "turning angles", "turning angles (erratum 31)"),
     "out of 1..26"),
    (lambda b, c: _edit(c / "exercises" / "check_mean_curvature.py", "(erratum 4 on the book's errata page)",
                        "(erratum 4)"), "without \"on the book's errata page\""),
    (lambda b, c: _edit(b / "errata.md", "(errata-item-9)=\n### 9. Taubin's eigenvalues (a note",
                        "(errata-item-9)=\n### 9. Taubin's eigenvalues (an erratum"), "titled 'Note"),
])
def test_the_check_can_fail(tmp_path, break_it, expect):
    book, code = _copy_book(tmp_path)
    assert not problems(book, code)
    break_it(book, code)
    errs = problems(book, code)
    assert any(expect in e for e in errs), errs
