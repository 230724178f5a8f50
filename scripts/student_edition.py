"""The student edition: the book with every solution removed, and notebooks to download.

    python scripts/student_edition.py book        # build _build/student/html
    python scripts/student_edition.py notebooks   # write _build/notebooks/{student,instructor}/book/*.ipynb

The student sources are a copy of the book in _build/student-src/ in which
every ``{solution}`` block and every gated ``{solution-start}`` ...
``{solution-end}`` region (text *and* code cells) is cut out, so the
solutions are absent from the HTML, from the page sources the download
button offers, and from the notebooks. The build also sets sphinx-exercise's
``hide_solutions: true`` as a second line of defence. The pages written for
instructors (INSTRUCTOR_PAGES) are left out of the student edition entirely:
its sources, table of contents, HTML, search index and notebooks; a link to
one from another page becomes plain text.

A page that would solve a programming exercise of the exercises page (for
instance by computing the angle defect from scratch) marks that part as
belonging to the full edition and may give the student edition something
else in its place (the library call), between MyST comment lines::

    % edition: full
    ...text and code cells of the full (instructors') edition...
    % edition: student
    % ...what the student edition shows instead, every line a MyST comment
    % (``% `` in front), so that the full edition neither shows nor runs it...
    % edition: end

The ``student`` part is optional (``% edition: full`` ... ``% edition: end``
leaves the part out), and a page may have a ``student`` part alone. The full
edition builds the page as written (the markers and the student part are
comments); the student edition drops the full part and un-comments the
student part (edition_text). A marker out of order, a region left open or a
student line that is not a comment is an error. Check the student version of
a page with ``scripts/build_page.py --student book/<page>.md``;
tests/test_student_giveaways.py hands every function the student edition
defines to every exercise checker and requires that each one fails.

The notebooks (book/_ext/curvlib_notebook.py) are plain Jupyter notebooks:
MyST turned into Markdown, the book's macros defined, a setup cell that
imports or installs curvlib (from ``CURVLIB_REPOSITORY_URL``), and every
programming exercise as an editable stub followed by a check cell.
"""

import json
import os
import pathlib
import re
import shutil
import subprocess
import sys

import yaml

ROOT = pathlib.Path(__file__).resolve().parent.parent
INSTRUCTOR_PAGES = ("instructors",)
DOC_ROLE = re.compile(r"\{doc\}`(?:([^`<]*?)\s*<)?([^`>]*?)>?`")
FENCE = re.compile(r"^(`{3,}|:{3,})\{(solution|solution-start|solution-end)\}")
EDITION = re.compile(r"^%\s*edition:\s*(\S+)\s*$")
CODE_FENCE = re.compile(r"^(`{3,})\{code-cell\}")


def edition_text(text):
    """The student edition's version of a MyST page: ``% edition: full`` parts out, ``student`` parts in.

    See the module docstring for the markers. Raises ValueError (with the
    line number) for a marker out of order, an unknown one, a region left
    open, a marker inside a code cell, or a line of a student part that is
    not a MyST comment (it would show in the full edition).
    """
    out, state, opened, cell = [], None, 0, None
    for number, line in enumerate(text.splitlines(keepends=True), 1):
        if cell is None and (m := CODE_FENCE.match(line)):
            cell = m.group(1)
        elif cell is not None and line.rstrip() == cell:
            cell = None
        m = EDITION.match(line)
        if m and cell is not None:
            raise ValueError(f"line {number}: '% edition: {m.group(1)}' inside a code cell (a region holds whole cells)")
        if m:
            kind = m.group(1)
            allowed = {None: ("full", "student"), "full": ("student", "end"), "student": ("end",)}[state]
            if kind not in allowed:
                raise ValueError(f"line {number}: '% edition: {kind}' where "
                                 + " or ".join(f"'% edition: {k}'" for k in allowed) + " was expected")
            opened = number if state is None else opened
            state = None if kind == "end" else kind
            continue
        if state is None:
            out.append(line)
        elif state == "student":
            if not line.startswith("%"):
                raise ValueError(f"line {number}: a line of a '% edition: student' part must be a MyST comment "
                                 f"(start with '% '), or the full edition shows it: {line.strip()[:60]!r}")
            out.append(line[2:] if line.startswith("% ") else line[1:].lstrip(" "))
    if state is not None:
        raise ValueError(f"the '% edition: ...' region opened on line {opened} has no '% edition: end'")
    return "".join(out)


def strip_solutions(text):
    """Remove solution blocks from a MyST document; returns (text, number removed).

    The page is first turned into its student version (edition_text), so that
    everything the student edition leaves out goes in one step (this is what
    ``scripts/build_page.py --student`` calls); the count is of solution blocks.
    """
    lines, out, i, removed = edition_text(text).splitlines(keepends=True), [], 0, 0
    while i < len(lines):
        m = FENCE.match(lines[i])
        if not m:
            out.append(lines[i])
            i += 1
            continue
        fence, kind = m.group(1), m.group(2)
        if kind == "solution-end":  # stray end marker
            i = _skip_block(lines, i, fence)
            continue
        removed += 1
        if kind == "solution":
            i = _skip_block(lines, i, fence)
            continue
        # gated: skip everything up to and including the solution-end block
        j = i + 1
        while j < len(lines) and not re.match(r"^(`{3,}|:{3,})\{solution-end\}", lines[j]):
            j += 1
        if j == len(lines):
            raise ValueError("a {solution-start} block has no matching {solution-end}")
        i = _skip_block(lines, j, FENCE.match(lines[j]).group(1))
    return "".join(out), removed


def _skip_block(lines, start, fence):
    """Index after the fenced block that opens at `start`."""
    j = start + 1
    while j < len(lines) and lines[j].rstrip() != fence:
        j += 1
    return j + 1


def student_toc(toc):
    """The table of contents without the instructors' pages (a part left empty is dropped)."""
    toc = json.loads(json.dumps(toc))
    drop = {f"book/{name}" for name in INSTRUCTOR_PAGES}
    parts = []
    for part in toc.get("parts", []):
        chapters = [c for c in part.get("chapters", []) if c.get("file") not in drop]
        if chapters:
            parts.append(dict(part, chapters=chapters))
    toc["parts"] = parts
    return toc


def unlink_instructor_pages(text):
    """``{doc}`` links to an instructors' page become plain text (the page is not in the edition)."""
    def plain(m):
        target = m.group(2).strip().split("/")[-1].removesuffix(".md")
        if target not in INSTRUCTOR_PAGES:
            return m.group(0)
        return (m.group(1) or "").strip() or "the instructors' page"
    return DOC_ROLE.sub(plain, text)


def student_page(text):
    """A page of the student edition from its source: (text, solution blocks removed)."""
    text, n = strip_solutions(text)
    return unlink_instructor_pages(text), n


def student_sources(src=None):
    """Write the student edition's sources (default: _build/student-src); returns (folder, solutions removed)."""
    src = pathlib.Path(src) if src is not None else ROOT / "_build" / "student-src"
    shutil.rmtree(src, ignore_errors=True)
    (src / "_build" / ".views" / "views").mkdir(parents=True)
    shutil.copytree(ROOT / "book", src / "book", ignore=shutil.ignore_patterns("*.ipynb", ".ipynb_checkpoints"))
    total = 0
    for name in INSTRUCTOR_PAGES:
        (src / "book" / f"{name}.md").unlink(missing_ok=True)
    for page in (src / "book").rglob("*.md"):
        text, n = student_page(page.read_text())
        page.write_text(text)
        total += n
    config = yaml.safe_load((ROOT / "_config.yml").read_text())
    config["title"] = config["title"] + " (student edition)"
    config["sphinx"]["config"]["hide_solutions"] = True
    (src / "_config.yml").write_text(yaml.safe_dump(config, sort_keys=False, allow_unicode=True))
    toc = student_toc(yaml.safe_load((ROOT / "_toc.yml").read_text()))
    (src / "_toc.yml").write_text(yaml.safe_dump(toc, sort_keys=False, allow_unicode=True))
    if (ROOT / "benchmarks" / "results.md").exists():   # included by book/comparison.md
        (src / "benchmarks").mkdir()
        shutil.copy(ROOT / "benchmarks" / "results.md", src / "benchmarks")
    if not (src / "_vendor").exists():
        os.symlink(ROOT / "_vendor", src / "_vendor")
    return src, total


def build():
    # the execution cache is shared with the reader edition (it is keyed on code cells, so a page
    # whose code is unchanged by stripping reuses its outputs); guard it the same way
    subprocess.run([sys.executable, str(ROOT / "scripts" / "cache_guard.py")], check=True, cwd=ROOT)
    src, total = student_sources()
    views = ROOT / "_build" / ".views" / "views"
    if views.is_dir():  # cached pages do not re-create their 3D views
        shutil.copytree(views, src / "_build" / ".views" / "views", dirs_exist_ok=True)
    sys.path.insert(0, str(ROOT / "scripts"))  # also when the tests load this file as a module
    from _jb import book_env, jupyter_book_cmd  # the command and environment of every book build

    cmd = jupyter_book_cmd(src, "--path-output", ROOT / "_build" / "student", all_pages=False)
    code = subprocess.call(cmd, env=book_env(), cwd=ROOT)
    if code:
        sys.exit(f"student edition build failed (exit {code})")
    print(f"removed {total} solution blocks")
    print(f"The student edition is at: file://{ROOT / '_build' / 'student' / '_build' / 'html' / 'index.html'}")


def convert_pages(book_root, out, executed_dirs=(), repository_url=None):
    """Write ``out/book/<page>.ipynb`` for every page of the book at `book_root`; returns the paths."""
    sys.path.insert(0, str(ROOT / "book" / "_ext"))
    import curvlib_notebook

    book = curvlib_notebook.Book(book_root)
    written = []
    (out / "book").mkdir(parents=True, exist_ok=True)
    for stale in (out / "book").glob("*.ipynb"):
        stale.unlink()
    for page in sorted((pathlib.Path(book_root) / "book").glob("*.md")):
        nb = curvlib_notebook.page_to_notebook(page, book, repository_url=repository_url,
                                               executed=curvlib_notebook.executed_copy(page, executed_dirs))
        path = out / "book" / (page.stem + ".ipynb")
        curvlib_notebook.write_notebook(nb, path)
        written.append(path)
    return written


def notebooks():
    src, _ = student_sources()
    url = os.environ.get("CURVLIB_REPOSITORY_URL", "").strip().rstrip("/") or None
    if url is None:
        print("note: CURVLIB_REPOSITORY_URL is not set; the notebooks' setup cell cannot install curvlib "
              "where it is missing (it says so)")
    # the executed copies of the pages (myst-nb's jupyter_execute/) give the glued values of the prose
    executed = {"instructor": [ROOT / "_build"], "student": [ROOT / "_build" / "student" / "_build", ROOT / "_build"]}
    # the layout mirrors the repository's (book/<page>.ipynb), so that the folder can be
    # published as the branch the Colab launch buttons point at (book/_ext/curvlib_book.py)
    for edition, root in (("instructor", ROOT), ("student", src)):
        out = ROOT / "_build" / "notebooks" / edition
        convert_pages(root, out, executed[edition], url)
        print(f"{edition} notebooks: {out / 'book'}")


if __name__ == "__main__":
    what = sys.argv[1] if len(sys.argv) > 1 else "book"
    {"book": build, "notebooks": notebooks}[what]()
