"""`make grade` (scripts/grade.py): a class's notebooks run, one gradebook row per submission.

The submissions are the real student notebook of book/exercises.md (converted by
book/_ext/curvlib_notebook.py from the student edition's sources), with the
book's own solutions pasted into the stubs for the correct one, and edits for
a wrong, a hanging and two broken submissions.
"""

import csv
import importlib.util
import pathlib
import re
import sys

import nbformat
import pytest

ROOT = pathlib.Path(__file__).resolve().parents[1]
sys.path.insert(0, str(ROOT / "book" / "_ext"))
import curvlib_notebook  # noqa: E402


def _load(name):
    spec = importlib.util.spec_from_file_location(name, ROOT / "scripts" / f"{name}.py")
    module = importlib.util.module_from_spec(spec)
    sys.modules[name] = module  # the grader's worker processes find its functions by module name
    spec.loader.exec_module(module)
    return module


grade = _load("grade")
student_edition = _load("student_edition")

# the notebook time limit of the slow test: the correct notebook's cells took about 25 s (30 s with the kernel's
# start) with a load average of 19 on 2 cores, where 20 s was too short; the hanging one costs all of it
TIMEOUT = 60


def _solutions():
    """{exercise: code} of the book's solutions."""
    teacher = curvlib_notebook.page_to_notebook(ROOT / "book" / "exercises.md", curvlib_notebook.Book(ROOT))
    return curvlib_notebook.reference_solutions(teacher)


def _stubs(nb):
    return {c.metadata["curvlib"]["exercise"]: c for c in nb.cells if "curvlib-exercise" in c.metadata.get("tags", [])}


@pytest.fixture(scope="module")
def student(tmp_path_factory):
    """The student notebook of book/exercises.md, as `make notebooks` writes it."""
    src, _ = student_edition.student_sources(tmp_path_factory.mktemp("student") / "src")
    return curvlib_notebook.page_to_notebook(src / "book" / "exercises.md", curvlib_notebook.Book(src))


def _copy(nb):
    return nbformat.reads(nbformat.writes(nb), as_version=4)


@pytest.fixture(scope="module")
def graded(tmp_path_factory, student):
    """Grade a folder of seven submissions once; returns (rows by student, output folder, log lines)."""
    tmp = tmp_path_factory.mktemp("grade")
    subs = tmp / "submissions"
    solutions = _solutions()

    def submit(path, edits, drop_check=None):
        nb = _copy(student)
        for name, code in edits.items():
            _stubs(nb)[name].source = code
        if drop_check:  # the student deleted this exercise's check cell
            nb.cells = [c for c in nb.cells if not ("curvlib-check" in c.metadata.get("tags", [])
                                                    and c.metadata["curvlib"]["exercise"] == drop_check)]
        path.parent.mkdir(parents=True, exist_ok=True)
        nbformat.write(nb, str(path))
        return path

    assert set(_stubs(student)) == set(grade.exercise_checkers()) and set(solutions) >= set(_stubs(student))
    submit(subs / "correct" / "exercises.ipynb", solutions, drop_check="implicit_flow_step")  # a folder per student
    right_H = solutions["mean_curvature"]
    submit(subs / "wrong.ipynb", {                                              # a loose notebook
        "angle_defect": solutions["angle_defect"] + "\n\n_right_defect = angle_defect\n\ndef angle_defect(V, F):\n"
                        "    return -_right_defect(V, F)\n",
        "mean_curvature": right_H + "\n\n_right = mean_curvature\n\ndef mean_curvature(V, F):\n"
                          "    return 2 * _right(V, F)\n"})
    submit(subs / "hanging" / "exercises.ipynb", {
        "angle_defect": solutions["angle_defect"],
        "mean_curvature": "def mean_curvature(V, F):\n    while True:\n        pass\n"})
    broken = submit(subs / "broken-json" / "exercises.ipynb", {})
    broken.write_text(broken.read_text()[:5000])                                 # cut short: invalid JSON
    submit(subs / "broken-import" / "exercises.ipynb", {
        "angle_defect": "import curvlib_no_such_module\n\ndef angle_defect(V, F):\n    return 0\n"})
    submit(subs / "crashing" / "exercises.ipynb", {"angle_defect": "import os\nos._exit(3)\n"})
    (subs / "empty").mkdir()
    lines = []
    rows = grade.grade(subs, tmp / "out", timeout=TIMEOUT, jobs=2, log=lines.append)
    return {r["student"]: r for r in rows}, tmp / "out", lines


def _csv(out):
    with open(out / "gradebook.csv", newline="", encoding="utf-8") as f:
        return list(csv.DictReader(f))


@pytest.mark.slow  # a kernel per notebook, and the hanging one runs for TIMEOUT s
def test_the_gradebook_has_a_row_per_submission_and_two_columns_per_exercise(graded):
    rows, out, lines = graded
    table = _csv(out)
    exercises = list(grade.exercise_checkers())
    assert len(exercises) == 5
    assert [r["student"] for r in table] == ["broken-import", "broken-json", "correct", "crashing", "empty", "hanging",
                                                 "wrong"]
    header = list(table[0])
    for name in exercises:
        assert header.index(f"{name} diagnosis") == header.index(name) + 1
    assert all(r[name] in ("pass", "fail") for r in table for name in exercises)
    assert all(r["of"] == "5" for r in table)
    # progress: a first line, then one line per notebook (six notebooks; the empty folder has none)
    per_notebook = [l for l in lines if re.match(r"^\[\d/6\] ", l)]
    assert len(per_notebook) == 6 and lines[0].startswith("grading 6 notebook(s) of 7 submission(s)")


@pytest.mark.slow  # a kernel per notebook, and the hanging one runs for TIMEOUT s
def test_a_correct_submission_passes_every_exercise(graded):
    """Also implicit_flow_step, whose check cell the student deleted: the grader checks it at the end."""
    row = graded[0]["correct"]
    assert row["status"] == "ok", row["notes"]
    assert row["passed"] == 5
    for name, check in grade.exercise_checkers().items():
        assert row[name] == "pass" and row[f"{name} diagnosis"] == f"{check}: passed"


@pytest.mark.slow  # a kernel per notebook, and the hanging one runs for TIMEOUT s
def test_a_wrong_submission_gets_the_checkers_diagnosis(graded):
    row = graded[0]["wrong"]
    assert row["status"] == "ok" and row["passed"] == 0
    assert row["angle_defect"] == "fail"
    assert row["angle_defect diagnosis"].startswith("check_angle_defect: wrong angle defect")
    assert "a sign flip" in row["angle_defect diagnosis"]
    assert row["mean_curvature"] == "fail" and "a factor 2" in row["mean_curvature diagnosis"]
    assert "not implemented yet" in row["taubin_curvature diagnosis"]                # untouched stub


@pytest.mark.slow  # a kernel per notebook, and the hanging one runs for TIMEOUT s
def test_a_hanging_submission_is_a_timeout_row_that_keeps_what_passed(graded):
    row = graded[0]["hanging"]
    assert row["status"] == "timeout" and f"time limit of {TIMEOUT} s" in row["notes"]
    assert "the grader's check of mean_curvature" in row["notes"]
    assert row["angle_defect"] == "pass"                                          # checked before the hang
    assert row["mean_curvature"] == "fail" and "still running at the time limit" in row["mean_curvature diagnosis"]
    assert row["implicit_flow_step"] == "fail" and row["implicit_flow_step diagnosis"].startswith("not checked: stopped")
    assert row["seconds"] < TIMEOUT + 60   # the kernel start and stop are not in the limit, but bounded


@pytest.mark.slow  # a kernel per notebook, and the hanging one runs for TIMEOUT s
def test_broken_submissions_are_rows_not_stops(graded):
    rows = graded[0]
    unreadable = rows["broken-json"]
    assert unreadable["status"] == "unreadable" and "could not be read" in unreadable["notes"]
    assert unreadable["passed"] == 0 and "could not be read" in unreadable["angle_defect diagnosis"]
    imp = rows["broken-import"]
    assert imp["status"] == "cell errors" and "ModuleNotFoundError" in imp["notes"]
    assert imp["angle_defect"] == "fail"
    assert "angle_defect is not defined" in imp["angle_defect diagnosis"]
    assert "curvlib_no_such_module" in imp["angle_defect diagnosis"]
    assert "not implemented yet" in imp["mean_curvature diagnosis"]                # the run went on
    assert rows["empty"]["status"] == "no notebook" and rows["empty"]["passed"] == 0
    crashed = rows["crashing"]                                                   # os._exit in a stub cell
    assert crashed["status"] == "kernel died" and crashed["passed"] == 0
    assert crashed["angle_defect diagnosis"].startswith("not checked: the kernel died in cell")


def test_the_check_cells_printed_text_is_not_trusted(student):
    """A check cell edited to print "passed" does not pass: the grader runs its own check in its place."""
    nb = _copy(student)
    checkers = grade.exercise_checkers()
    place, check = next((i, c) for i, c in enumerate(nb.cells) if "curvlib-check" in c.metadata.get("tags", [])
                        and c.metadata["curvlib"]["exercise"] == "angle_defect")
    stub = next(i for i, c in enumerate(nb.cells) if "curvlib-exercise" in c.metadata.get("tags", []))
    nb.cells[stub].source += "\ncurvlib.exercises.check_angle_defect(angle_defect)\n"   # a stub that checks itself
    check.source = "print('check_angle_defect: passed')"
    found = {i: (name, pure) for i, name, pure in grade.check_cells(nb, checkers)}
    assert found[place] == ("angle_defect", True) and stub not in found          # replaced by the grader's check
    check.source = "def helper():\n    return 1\n\ncurvlib.exercises.check_angle_defect(angle_defect)"
    assert grade.check_cells(nb, checkers)[0] == (place, "angle_defect", False)   # kept, checked after it
    del check.metadata["tags"]                     # without the metadata: recognised by its checker call alone
    check.metadata.pop("curvlib")
    check.source = "import curvlib.exercises\ncurvlib.exercises.check_angle_defect(angle_defect)"
    assert grade.check_cells(nb, checkers)[0] == (place, "angle_defect", True)
    check.source = "angle_defect = lambda V, F: 0\ncurvlib.exercises.check_angle_defect(angle_defect)"
    assert place not in [i for i, _, _ in grade.check_cells(nb, checkers)]     # student code: not replaced
    check.source = "print('fine')"
    assert "angle_defect" not in [n for _, n, _ in grade.check_cells(nb, checkers)]


@pytest.mark.slow  # a kernel per notebook, and the hanging one runs for TIMEOUT s
def test_the_summary_page_is_self_contained_and_says_who_passed(graded):
    rows, out, _ = graded
    page = (out / "summary.html").read_text()
    assert "<script" not in page and not re.search(r"""(src|href)=["']?(https?:)?//""", page)
    assert "<h2>Per exercise</h2>" in page and "7 submissions" in page
    per_exercise = page.split("<h2>Per submission</h2>")[0]
    for name in grade.exercise_checkers():
        passed = sum(r[name] == "pass" for r in rows.values())
        unchecked = sum(r[f"{name} diagnosis"].startswith("not checked") for r in rows.values())
        assert re.search(rf"<code>{name}</code></td><td class=num>{passed} / 7</td><td class=num>"
                         rf"{7 - passed - unchecked}</td><td class=num>{unchecked}</td>", per_exercise), name
    assert rows["hanging"]["angle_defect"] == "pass" and rows["correct"]["angle_defect"] == "pass"
    assert "timeout: 1" in page and "unreadable: 1" in page and "kernel died: 1" in page
    assert "a factor 2" in per_exercise                                         # a common diagnosis is shown
    feedback = (out / "feedback" / "wrong.md").read_text()
    assert "## mean_curvature: fail" in feedback and "a factor 2" in feedback
    executed = nbformat.read(str(out / "executed" / "correct" / "exercises.ipynb"), as_version=4)
    assert any(grade.MIME in o.get("data", {}) for c in executed.cells if c.cell_type == "code" for o in c.outputs)


def test_unreadable_and_empty_submissions_without_a_kernel(tmp_path):
    """The fast path: rows for what cannot run, the CSV's columns follow --exercises, the summary is written."""
    subs = tmp_path / "subs"
    (subs / "carol").mkdir(parents=True)
    (subs / "dave").mkdir()
    (subs / "dave" / "notes.txt").write_text("no notebook here")
    (subs / "bob.ipynb").write_text('{"cells": [')
    (subs / "README.md").write_text("not a submission")
    lines = []
    rows = grade.grade(subs, tmp_path / "out", timeout=5, exercises=["mean_curvature", "angle_defect"],
                       log=lines.append)
    assert [(r["student"], r["status"]) for r in rows] == [("bob", "unreadable"), ("carol", "no notebook"),
                                                            ("dave", "no notebook")]
    table = _csv(tmp_path / "out")
    assert list(table[0])[:8] == ["student", "status", "passed", "of", "mean_curvature", "mean_curvature diagnosis",
                                  "angle_defect", "angle_defect diagnosis"]
    assert all(r["mean_curvature"] == "fail" and r["passed"] == "0" and r["of"] == "2" for r in table)
    assert "NotJSONError" in table[0]["angle_defect diagnosis"]
    assert len([l for l in lines if l.startswith("[1/1] bob/bob.ipynb: unreadable")]) == 1
    page = (tmp_path / "out" / "summary.html").read_text()
    assert "unreadable: 1" in page and "no notebook: 2" in page and "<td class=num>0 / 3</td><td class=num>0</td><td class=num>3</td>" in page
    with pytest.raises(SystemExit, match="unknown exercise"):
        grade.grade(subs, tmp_path / "out", exercises=["angle_defects"])
