"""The notebooks `make notebooks` writes are plain Jupyter notebooks that run anywhere.

Every page converts to Markdown that JupyterLab and Colab render (no MyST
fence or role left, the book's macros defined), with a setup cell first and
the programming exercises as editable stubs followed by check cells; student
notebooks copied into an empty folder run top to bottom in a fresh kernel.
"""

import importlib.util
import json
import pathlib
import re
import subprocess
import sys

import pytest
import yaml

ROOT = pathlib.Path(__file__).resolve().parents[1]
sys.path.insert(0, str(ROOT / "book" / "_ext"))
import curvlib_notebook  # noqa: E402

from . import _notebooks  # noqa: E402

spec = importlib.util.spec_from_file_location("student_edition", ROOT / "scripts" / "student_edition.py")
student_edition = importlib.util.module_from_spec(spec)
spec.loader.exec_module(student_edition)

PAGES = sorted(p.stem for p in (ROOT / "book").glob("*.md"))
MYST_FENCE = re.compile(r"^\s*(`{3,}|:{3,})\{[\w:.-]+\}", re.M)
MYST_ROLE = re.compile(r"\{[\w:.-]+\}`")
CODE_BLOCK = re.compile(r"^(`{3,}|~{3,})[^\n]*\n.*?^\1\s*$", re.M | re.S)


def _macros():
    config = yaml.safe_load((ROOT / "_config.yml").read_text())
    return config["sphinx"]["config"]["mathjax3_config"]["tex"]["macros"]


@pytest.fixture(scope="module")
def book():
    return curvlib_notebook.Book(ROOT)


@pytest.fixture(scope="module")
def student_root(tmp_path_factory):
    src, removed = student_edition.student_sources(tmp_path_factory.mktemp("student") / "src")
    assert removed > 0
    return src


def _markdown(nb):
    """Markdown of the notebook's cells except the macros cell, with ordinary code blocks removed."""
    return [CODE_BLOCK.sub("", c.source) for c in nb.cells
            if c.cell_type == "markdown" and "curvlib-macros" not in c.metadata.get("tags", [])]


@pytest.mark.parametrize("page", PAGES)
def test_page_converts_to_plain_markdown(book, page):
    nb = curvlib_notebook.page_to_notebook(ROOT / "book" / f"{page}.md", book)
    macros_cell, setup = nb.cells[0], nb.cells[1]
    assert macros_cell.cell_type == "markdown" and macros_cell.metadata["jupyter"]["source_hidden"]
    for name in _macros():
        assert f"\\newcommand{{\\{name}}}" in macros_cell.source, name
    assert setup.cell_type == "code" and "curvlib-setup" in setup.metadata["tags"]
    assert next(c for c in nb.cells if c.cell_type == "code") is setup, "the setup cell must be the first code cell"
    for text in _markdown(nb):
        assert not MYST_FENCE.search(text), f"{page}: MyST directive left: {MYST_FENCE.search(text).group(0)!r}"
        role = MYST_ROLE.search(re.sub(r"`[^`]*`", "", text))
        assert not role, f"{page}: MyST role left: {role and role.group(0)!r}"
        for name in _macros():  # expanded inline too (a renderer that ignores \newcommand still shows them)
            bare = re.search(r"\\" + name + r"(?![A-Za-z])", re.sub(r"`[^`]*`", "", text))
            assert not bare, f"{page}: macro \\{name} left in {text[max(0, bare.start() - 40):bare.end() + 20]!r}"


def test_roles_and_directives_become_links_and_quotes(book):
    nb = curvlib_notebook.page_to_notebook(ROOT / "book" / "exercises.md", book)
    text = "\n".join(_markdown(nb))
    assert "(conventions.ipynb)" in text                                # {doc} -> link to the notebook beside it
    assert re.search(r"\(Taubin 1995\)", text)                          # {cite:p} -> author-year
    assert re.search(r"^### Exercise 5\.1 ", text, re.M)                 # exercise statement, headed
    headed = [c.source for c in nb.cells if c.cell_type == "markdown" and c.source.lstrip().startswith(
        ("### Exercise", '<a id="ex-'))]
    assert len(headed) >= 7 + 5                                         # 7 chapter + 5 programming exercises
    pages_with_admonitions = [p for p in PAGES if "{admonition}" in (ROOT / "book" / f"{p}.md").read_text()]
    assert pages_with_admonitions
    nb = curvlib_notebook.page_to_notebook(ROOT / "book" / f"{pages_with_admonitions[0]}.md", book)
    assert any(re.match(r"^(<a id=[^>]*>\n)?> \*\*", c.source) or "\n> **" in c.source for c in nb.cells
               if c.cell_type == "markdown"), "an admonition must become a quote with a bold title"


def test_glued_values_fill_the_prose(book, tmp_path):
    """With the glue data of myst-nb's execution of a page, {glue:text} shows the value the book computed."""
    page = tmp_path / "book" / "glued.md"
    page.parent.mkdir()
    page.write_text("---\njupytext:\n  text_representation:\n    format_name: myst\n---\n# T\n\n"
                    "The radius is {glue:text}`radius:.2f` and {glue:text}`missing`.\n")
    glue = tmp_path / "_build" / "jupyter_execute" / "book" / "glued.glue.json"   # myst-nb's layout and format
    glue.parent.mkdir(parents=True)
    glue.write_text(json.dumps({"radius": {
        "output_type": "display_data", "data": {"text/plain": "0.44721"},
        "metadata": {"scrapbook": {"name": "radius", "mime_prefix": "application/papermill.record/"}}}}))
    executed = curvlib_notebook.executed_copy(page, [tmp_path / "nothing", tmp_path / "_build"])
    nb = curvlib_notebook.page_to_notebook(page, book, executed=executed)
    text = "\n".join(_markdown(nb))
    assert "The radius is 0.45 and `missing` (computed in the notebook)." in text


MYST_HEADER = ("---\njupytext:\n  text_representation:\n    extension: .md\n    format_name: myst\n"
               "kernelspec:\n  display_name: Python 3\n  language: python\n  name: python3\n---\n")


def test_glued_math_becomes_a_formula_or_a_note(book, tmp_path):
    """{glue:math} shows the formula the book computed (its text/latex), and without one a note, never an empty $$ $$."""
    page = tmp_path / "book" / "formula.md"
    page.parent.mkdir()
    page.write_text(MYST_HEADER + "# T\n\n```{glue:math} series\n```\n\nAfter.\n")
    glue = tmp_path / "_build" / "jupyter_execute" / "book" / "formula.glue.json"
    glue.parent.mkdir(parents=True)
    glue.write_text(json.dumps({"series": {
        "output_type": "display_data", "metadata": {"scrapbook": {"name": "series"}},
        "data": {"text/plain": "<IPython.core.display.Math object>", "text/latex": "$\\displaystyle C(r) = 2 \\pi r$"}}}))
    with_value = "\n".join(_markdown(curvlib_notebook.page_to_notebook(
        page, book, executed=curvlib_notebook.executed_copy(page, [tmp_path / "_build"]))))
    assert "$$\n\\displaystyle C(r) = 2 \\pi r\n$$" in with_value
    without = "\n".join(_markdown(curvlib_notebook.page_to_notebook(page, book)))
    assert "`series`" in without and not re.search(r"\$\$\s*\$\$", without), without


def test_glue_in_a_notebook_shows_plain_outputs(book, tmp_path):
    """myst_nb is installed here, as with `make lab`: its glue() would write a papermill record that
    JupyterLab shows as "No renderer could be found". The notebook's glue shows the value or nothing."""
    page = tmp_path / "book" / "glued.md"
    page.parent.mkdir()
    page.write_text(MYST_HEADER + "# T\n\n```{code-cell} ipython3\nfrom myst_nb import glue\n"
                    "glue('hidden', 0.25, display=False)\nglue('shown', 'seventeen')\n```\n")
    nb = curvlib_notebook.page_to_notebook(page, book)
    cell = nb.cells[-1]
    assert "from myst_nb import glue" not in cell.source and "glue('hidden', 0.25, display=False)" in cell.source
    path = tmp_path / "glued.ipynb"
    curvlib_notebook.write_notebook(nb, path)
    outputs = _notebooks.execute(path).cells[-1].outputs
    assert [sorted(o.get("data", {})) for o in outputs] == [["text/plain"]], outputs   # the shown one only
    assert outputs[0]["data"]["text/plain"] == "'seventeen'"


def test_shell_examples_stay_markdown(book, tmp_path):
    """A plain Markdown page (not executed by the book) shows its ```bash fence as an example: in the notebook
    it stays a fenced block in Markdown, not a %%bash cell that "Run all" would run; Python stays runnable."""
    page = tmp_path / "book" / "plain.md"
    page.parent.mkdir()
    page.write_text("# T\n\n## Running it\n\n```bash\nmake book\n```\n\n```python\nx = 1\n```\n\n"
                    "```sh\nls\n```\n")
    nb = curvlib_notebook.page_to_notebook(page, book)
    code = [c.source for c in nb.cells[2:] if c.cell_type == "code"]
    assert code == ["x = 1"], code
    text = "\n".join(c.source for c in nb.cells if c.cell_type == "markdown")
    assert "## Running it\n\n```bash\nmake book\n```" in text and "```sh\nls\n```" in text, text
    intro = curvlib_notebook.page_to_notebook(ROOT / "book" / "intro.md", book)
    assert not [c.source for c in intro.cells if c.cell_type == "code" and c.source.startswith("%%")]


def test_exercise_stubs_become_editable_cells_with_check_cells(book):
    source = (ROOT / "book" / "exercises.md").read_text()
    stubbed = re.findall(r"^stub\(stubs\.(\w+)\)\s*$", source, re.M)
    assert len(stubbed) >= 5
    nb = curvlib_notebook.page_to_notebook(ROOT / "book" / "exercises.md", book)
    cells = nb.cells
    exercises = [i for i, c in enumerate(cells) if "curvlib-exercise" in c.metadata.get("tags", [])]
    assert [cells[i].metadata["curvlib"]["exercise"] for i in exercises] == stubbed
    for i in exercises:
        name = cells[i].metadata["curvlib"]["exercise"]
        assert re.search(rf"^def {name}\(", cells[i].source, re.M) and "raise NotImplementedError" in cells[i].source
        check = cells[i + 1]
        assert "curvlib-check" in check.metadata["tags"]
        assert f"curvlib.exercises.{check.metadata['curvlib']['checker']}({name})" in check.source
    assert not any(re.match(r"\s*stub\(stubs\.", c.source) for c in cells if c.cell_type == "code")


def _setup_source(url):
    return curvlib_notebook._setup_cell(url).source


def test_setup_cell_says_what_to_do_without_a_repository_address(tmp_path):
    """Where curvlib is missing (isolated interpreter, no site-packages), with no address: a clear error."""
    code = _setup_source(None)
    proc = subprocess.run([sys.executable, "-I", "-S", "-c", code], cwd=tmp_path, capture_output=True, text=True)
    assert proc.returncode != 0
    assert "ModuleNotFoundError" in proc.stderr and "CURVLIB_REPOSITORY_URL" in proc.stderr


def test_setup_cell_installs_from_the_repository_address():
    code = _setup_source("https://github.com/owner/curvlib/")
    assert "CURVLIB_PIP = 'curvlib[smooth,plot] @ git+https://github.com/owner/curvlib'" in code
    assert 'run_line_magic("pip"' in code


def test_student_notebooks_leave_out_the_instructors_page(student_root, tmp_path):
    written = student_edition.convert_pages(student_root, tmp_path / "nb")
    names = {p.stem for p in written}
    assert names and not names & set(student_edition.INSTRUCTOR_PAGES)
    assert names == set(PAGES) - set(student_edition.INSTRUCTOR_PAGES)


def test_student_exercises_notebook_runs_out_of_the_repository(student_root, tmp_path):
    """Stubs untouched: every check cell says "not implemented yet" and the run goes on to the end."""
    nb = _notebooks.execute(_notebooks.copy_out(student_root, tmp_path, "exercises"))
    checks = [c for c in nb.cells if "curvlib-check" in c.metadata.get("tags", [])]
    assert len(checks) >= 5
    for cell in checks:
        assert "not implemented yet" in _notebooks.outputs(cell), _notebooks.outputs(cell)[:300]
    assert "curvlib" in _notebooks.outputs(nb.cells[1]) and "is ready" in _notebooks.outputs(nb.cells[1])
    assert nb.cells[-1].cell_type != "code" or nb.cells[-1].execution_count is not None


SOLUTION = """import numpy as np

def angle_defect(V, F):
    P = V[F]
    a, b = np.roll(P, -1, axis=1) - P, np.roll(P, -2, axis=1) - P
    theta = np.arctan2(np.linalg.norm(np.cross(a, b), axis=2), np.einsum("fij,fij->fi", a, b))
    defect = 2 * np.pi - np.bincount(F.ravel(), theta.ravel(), minlength=len(V))
    E = np.sort(np.concatenate([F[:, [0, 1]], F[:, [1, 2]], F[:, [2, 0]]]), axis=1)
    edge, count = np.unique(E, axis=0, return_counts=True)
    defect[edge[count == 1].ravel()] = 0.0
    return defect
"""


def test_student_notebook_with_a_solution_passes_its_check(student_root, tmp_path):
    """The check cell reports a pass once the stub's body is written."""
    path = _notebooks.copy_out(student_root, tmp_path, "exercises")
    import nbformat

    nb = nbformat.read(path, as_version=4)
    for cell in nb.cells:
        if cell.metadata.get("curvlib", {}).get("exercise") == "angle_defect" and \
                "curvlib-exercise" in cell.metadata.get("tags", []):
            cell.source = SOLUTION
    nbformat.write(nb, path)
    nb = _notebooks.execute(path)
    check = next(c for c in nb.cells if c.metadata.get("curvlib", {}).get("checker") == "check_angle_defect"
                 and "curvlib-check" in c.metadata.get("tags", []))
    assert "check_angle_defect: passed" in _notebooks.outputs(check), _notebooks.outputs(check)[:500]


@pytest.mark.slow  # about 70 s on a loaded 2-core machine (PyVista rendering)
def test_student_notebook_with_a_3d_view_embeds_it(student_root, tmp_path):
    path = _notebooks.copy_out(student_root, tmp_path, "gaussian-curvature")
    nb = _notebooks.execute(path)
    html = "".join(c for c in (_notebooks.outputs(cell) for cell in nb.cells) if "curvlib-3d" in c)
    assert html, "no 3D view in the outputs"
    assert "srcdoc=" in html and 'src="../views/' not in html
    assert sorted(p.name for p in path.parent.iterdir()) == [path.name]   # nothing written beside it


def test_every_page_offers_its_notebook_for_download(tmp_path):
    """book/_ext/curvlib_book.py writes the page's notebook into the HTML output, lists it first in the
    download menu and carries it inside the page (a page on file:// may not download a file beside it)."""
    spec = importlib.util.spec_from_file_location("curvlib_book", ROOT / "book" / "_ext" / "curvlib_book.py")
    ext = importlib.util.module_from_spec(spec)
    spec.loader.exec_module(ext)

    class Env:
        def doc2path(self, docname):
            return str(ROOT / f"{docname}.md")

    class App:
        srcdir, outdir, env = str(ROOT), str(tmp_path / "html"), Env()
        builder = type("Builder", (), {"format": "html"})()

    menu = {"type": "group", "label": "download-buttons",
            "buttons": [{"type": "link", "url": "../_sources/book/exercises.md", "label": "download-source-button"}]}
    context = {"header_buttons": [menu], "body": "<p>page</p>",
               "pathto": lambda target, resource=0: "../" + target}
    ext._notebook_download(App(), "book/exercises", "page.html", context, doctree=object())
    first = menu["buttons"][0]
    assert first["label"] == "download-ipynb-button" and first["url"] == "../_notebooks/book/exercises.ipynb"
    written = json.loads((tmp_path / "html" / "_notebooks" / "book" / "exercises.ipynb").read_text())
    assert "curvlib-setup" in written["cells"][1]["metadata"]["tags"]
    inline = re.search(r'<script type="application/json" id="curvlib-notebook" data-name="exercises.ipynb">(.*?)</script>',
                       context["body"], re.S)
    import nbformat

    carried = nbformat.reads(inline.group(1), as_version=4)
    nbformat.validate(carried)
    assert carried == nbformat.reads(json.dumps(written), as_version=4)


@pytest.mark.slow  # a kernel runs every exercise, ~16 s loaded (the one-solution notebook test stays fast)
def test_student_notebook_with_the_reference_solutions_passes_every_check(book, student_root, tmp_path):
    """Paste the book's solutions (the instructor notebook's solution cells) into the student stubs: all pass."""
    import nbformat

    teacher = curvlib_notebook.page_to_notebook(ROOT / "book" / "exercises.md", book)
    solutions = curvlib_notebook.reference_solutions(teacher)
    path = _notebooks.copy_out(student_root, tmp_path, "exercises")
    nb = nbformat.read(path, as_version=4)
    stubs = [c for c in nb.cells if "curvlib-exercise" in c.metadata.get("tags", [])]
    assert len(stubs) >= 5 and all(solutions.get(c.metadata["curvlib"]["exercise"]) for c in stubs), sorted(solutions)
    for cell in stubs:
        cell.source = solutions[cell.metadata["curvlib"]["exercise"]]
    nbformat.write(nb, path)
    nb = _notebooks.execute(path)
    checks = [c for c in nb.cells if "curvlib-check" in c.metadata.get("tags", [])]
    for cell in checks:
        assert f"{cell.metadata['curvlib']['checker']}: passed" in _notebooks.outputs(cell), _notebooks.outputs(cell)[:500]
