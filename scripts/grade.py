"""Grade a class: run every submitted student notebook and write a gradebook.

    python scripts/grade.py SUBMISSIONS [--out DIR] [--timeout SECONDS] [--jobs N] [--exercises a,b]
    make grade SUBMISSIONS=<folder> [GRADE_TIMEOUT=300] [GRADE_JOBS=1] [GRADE_OUT=_build/grades]

The layout follows nbgrader's and otter-grader's: SUBMISSIONS holds one folder
per student (any notebooks inside it, at any depth, are that student's
submission) or loose ``<student>.ipynb`` files. Each notebook runs top to
bottom in a fresh kernel (nbclient), in a scratch copy of its folder, with a
time limit for the whole notebook; a cell that raises does not stop the run.
A notebook that hangs, crashes its kernel or cannot be read gives a row with
that status instead of stopping the grading.

The grader does not trust the check cells' printed text. Each check cell of
a student notebook (made by book/_ext/curvlib_notebook.py: tagged
``curvlib-check``, with the exercise's name in its metadata, or recognised by
its ``curvlib.exercises.check_X(name)`` call) is replaced by the grader's own
call of the exercise's checker, which emits a machine-readable result (a
display output of type ``application/vnd.curvlib.grade+json`` carrying a
per-run token). An exercise whose check cell was deleted is checked at the
end of the notebook if the student's function is defined there.

Written into --out (default _build/grades):

* ``gradebook.csv``: one row per submission, one ``<exercise>`` column
  (pass/fail) and one ``<exercise> diagnosis`` column (the checker's message)
  per programming exercise, plus status, score, time and notes;
* ``summary.html``: a self-contained page (no script, no external file) with
  the pass counts per exercise, the commonest diagnoses and the gradebook;
* ``feedback/<student>.md``: per-exercise feedback to hand back;
* ``executed/<student>/...ipynb``: the notebooks as the grader ran them.

Student code runs with the grader's permissions (as with nbgrader): grade
untrusted submissions in a container or a throwaway account.
"""

import argparse
import collections
import concurrent.futures
import csv
import datetime
import html
import importlib
import math
import multiprocessing
import os
import pathlib
import re
import secrets
import shutil
import sys
import tempfile
import time

ROOT = pathlib.Path(__file__).resolve().parent.parent
MIME = "application/vnd.curvlib.grade+json"
CHECK_CALL = re.compile(r"(?:curvlib\.exercises\.)?(check_\w+)\(\s*(\w+)\s*\)")
BOILERPLATE = re.compile(r"^(import curvlib(\.exercises)?|from curvlib(\.exercises)? import [\w, ]+|try:|else:|finally:|pass"
                         r"|except\b.*:|print\(.*\)|(curvlib\.exercises\.)?check_\w+\(\s*\w+\s*\))$")
STATUS_ORDER = ("ok", "cell errors", "timeout", "kernel died", "unreadable", "error", "no notebook")

GRADE_FUNCTION = '''def __curvlib_grade__(name, check, token):
    """The grader's check of one exercise: the checker's verdict as a machine-readable output."""
    from IPython.display import display
    fn = globals().get(name)
    if fn is None:
        status, diagnosis = "missing", f"{name} is not defined when its check runs"
    elif not callable(fn):
        status, diagnosis = "missing", f"{name} is a {type(fn).__name__}, not a function"
    else:
        try:
            import curvlib.exercises
            getattr(curvlib.exercises, check)(fn)
        except AssertionError as err:
            status, diagnosis = "fail", str(err).strip() or f"{check} failed (no message)"
        except (Exception, SystemExit) as err:
            status, diagnosis = "fail", f"{check} stopped: {type(err).__name__}: {err}"
        else:
            status, diagnosis = "pass", f"{check}: passed"
    display({"%s": {"exercise": name, "checker": check, "status": status, "diagnosis": diagnosis,
                    "token": token}, "text/plain": diagnosis}, raw=True)
''' % MIME


# --------------------------------------------------------------------------- the exercises


def exercise_checkers():
    """{exercise: checker name} of every programming exercise, in the book's order (from the stubs)."""
    import curvlib.exercises.stubs as stubs

    out = {}
    for name in stubs.__all__:
        m = re.search(r"curvlib\.exercises\.(check_\w+)", getattr(stubs, name).__doc__ or "")
        if m:
            out[name] = m.group(1)
    return out


def check_cells(nb, checkers):
    """[(cell index, exercise, pure)] of the notebook's check cells.

    A check cell is tagged ``curvlib-check`` with the exercise in its ``curvlib``
    metadata (as curvlib_notebook.py writes it), or, without the metadata, a
    cell that holds only a ``curvlib.exercises.check_X(name)`` call and the
    check cell's boilerplate. `pure` says it holds nothing else (the grader
    replaces it); a tagged check cell the student wrote more code into is kept,
    and the grader's check runs in a cell after it.
    """
    found = []
    for i, cell in enumerate(nb.cells):
        if cell.cell_type != "code" or "curvlib-exercise" in cell.metadata.get("tags", []):
            continue
        meta = cell.metadata.get("curvlib") if isinstance(cell.metadata.get("curvlib"), dict) else {}
        code = [l.strip() for l in cell.source.splitlines() if l.strip() and not l.strip().startswith("#")]
        pure = all(BOILERPLATE.match(l) for l in code)
        name = meta.get("exercise") if "curvlib-check" in cell.metadata.get("tags", []) else None
        if name not in checkers and pure:
            calls = {m.group(2) for m in CHECK_CALL.finditer(cell.source) if checkers.get(m.group(2)) == m.group(1)}
            name = calls.pop() if len(calls) == 1 else None
        if name in checkers:
            found.append((i, name, pure))
    return found


def _grading_source(name, check, token):
    return (f"# curvlib grader: {check}({name}), the grader's own check\n"
            + GRADE_FUNCTION + f"__curvlib_grade__({name!r}, {check!r}, {token!r})\ndel __curvlib_grade__\n")


def _verdict(cell, token):
    """The grader's result in a grading cell's outputs, or None."""
    found = None
    for out in cell.get("outputs", []):
        data = out.get("data", {}).get(MIME) if out.get("output_type") in ("display_data", "execute_result") else None
        if isinstance(data, dict) and data.get("token") == token:
            found = data
    return found


def _error(cell):
    """``"Name: value"`` of the error a code cell raised, or None."""
    for out in cell.get("outputs", []):
        if out.get("output_type") == "error":
            return f"{out.get('ename', 'Error')}: {out.get('evalue', '')}".strip()
    return None


def _where(nb, index):
    """``cell 12 ("def angle_defect(V, F):")``: a cell by its 1-based place and first line of code."""
    if index is None:
        return "kernel start"
    if index >= len(nb.cells):
        return f"cell {index + 1}"
    graded = nb.cells[index].metadata.get("curvlib", {})
    if isinstance(graded, dict) and graded.get("grader"):
        return f"cell {index + 1} (the grader's check of {graded['exercise']})"
    lines = [l.strip() for l in nb.cells[index].source.splitlines() if l.strip() and not l.strip().startswith("#")]
    return f"cell {index + 1}" + (f' ("{_one_line(lines[0], 50)}")' if lines else "")


def _one_line(text, limit=2000):
    text = re.sub(r"\s+", " ", str(text)).strip()
    return text if len(text) <= limit else text[:limit - 1] + "…"


# --------------------------------------------------------------------------- one notebook (worker)


def run_notebook(path, workdir, timeout, checkers, save=None):
    """Run one notebook in a fresh kernel in `workdir`; returns a JSON-able dict of results.

    ``{"status", "results": {exercise: {"status", "diagnosis"}}, "errors": [...], "seconds", "note"}``;
    status is "ok", "cell errors", "timeout", "kernel died", "unreadable" or "error".
    """
    import nbclient
    import nbclient.exceptions
    import nbformat

    start = time.monotonic()
    out = {"status": "ok", "results": {}, "errors": [], "note": ""}
    try:
        nb = nbformat.read(str(path), as_version=4)
    except Exception as err:  # invalid JSON, not a notebook, unreadable file
        out.update(status="unreadable", note=f"the notebook could not be read: {type(err).__name__}: {_one_line(err, 300)}",
                   seconds=0.0)
        return out
    token = secrets.token_hex(16)
    found = {i: (name, pure) for i, name, pure in check_cells(nb, checkers)}
    cells, checks = [], {}  # checks: place of a grading cell -> exercise
    for i, cell in enumerate(nb.cells):
        if i in found and not found[i][1]:
            cells.append(cell)
        if i in found:
            name = found[i][0]
            grading = nbformat.v4.new_code_cell(_grading_source(name, checkers[name], token))
            grading.metadata["curvlib"] = {"exercise": name, "checker": checkers[name], "grader": True}
            checks[len(cells)] = name
            cells.append(grading)
        else:
            cells.append(cell)
    nb.cells = cells
    env = {k: v for k, v in os.environ.items() if not k.startswith("CURVLIB_")}
    env["PATH"] = os.path.dirname(sys.executable) + os.pathsep + env.get("PATH", "")  # the kernel's `python`
    for key, value in (("VTK_DEFAULT_OPENGL_WINDOW", "vtkEGLRenderWindow"), ("PYVISTA_OFF_SCREEN", "true"),
                       ("PYVISTA_JUPYTER_BACKEND", "static"), ("MPLBACKEND", "Agg")):
        env.setdefault(key, value)
    nb.metadata["kernelspec"] = {"display_name": "Python 3", "language": "python", "name": "python3"}
    client = nbclient.NotebookClient(nb, kernel_name="python3", allow_errors=True, shutdown_kernel="immediate",
                                     startup_timeout=120, resources={"metadata": {"path": str(workdir)}})
    deadline = None
    client.timeout_func = lambda cell: max(1, math.ceil(deadline - time.monotonic()))
    last_error, current = None, None
    log = tempfile.TemporaryFile()  # the kernel's own output (its warnings; why it died)
    try:
        with client.setup_kernel(env=env, stdout=log, stderr=log):
            deadline = time.monotonic() + timeout
            for index, cell in enumerate(nb.cells):
                if cell.cell_type != "code":
                    continue
                current = index
                if time.monotonic() >= deadline:
                    raise nbclient.exceptions.CellTimeoutError(f"time limit reached before cell {index}")
                client.execute_cell(cell, index)
                if index in checks:
                    name = checks[index]
                    verdict = _verdict(cell, token)
                    if verdict is None:
                        why = _error(cell) or "no result"
                        verdict = {"status": "fail", "diagnosis": f"the check did not finish ({why})"}
                    elif verdict["status"] == "missing" and last_error:
                        verdict["diagnosis"] += f" (the last cell error before it: {last_error[0]} raised {last_error[1]})"
                    out["results"][name] = {"status": verdict["status"], "diagnosis": _one_line(verdict["diagnosis"])}
                else:
                    err = _error(cell)
                    if err:
                        last_error = (_where(nb, index), _one_line(err, 300))
                        out["errors"].append(f"{last_error[0]}: {last_error[1]}")
            # exercises whose check cell is gone: checked here if the student's function exists
            todo = [n for n in checkers if n not in out["results"]]
            if todo:
                code = GRADE_FUNCTION + "".join(
                    f"if callable(globals().get({n!r})) and getattr(globals()[{n!r}], '__module__', '') == '__main__':\n"
                    f"    __curvlib_grade__({n!r}, {checkers[n]!r}, {token!r})\n" for n in todo)
                cell = nbformat.v4.new_code_cell("# curvlib grader: exercises without a check cell\n" + code)
                cell.metadata["curvlib"] = {"exercise": "the exercises without a check cell", "grader": True}
                nb.cells.append(cell)
                current = len(nb.cells) - 1
                if time.monotonic() >= deadline:
                    raise nbclient.exceptions.CellTimeoutError("time limit reached before the final check")
                client.execute_cell(cell, current)
                for o in cell.outputs:
                    data = o.get("data", {}).get(MIME)
                    if isinstance(data, dict) and data.get("token") == token and data.get("exercise") in todo:
                        out["results"][data["exercise"]] = {"status": data["status"],
                                                            "diagnosis": _one_line(data["diagnosis"])}
    except nbclient.exceptions.CellTimeoutError:
        out.update(status="timeout", note=f"stopped at the time limit of {timeout:g} s, in {_where(nb, current)}")
        if current in checks:
            out["results"][checks[current]] = {
                "status": "fail", "diagnosis": f"the check was still running at the time limit of {timeout:g} s "
                                               "for the notebook (an endless loop, or far too slow?)"}
    except nbclient.exceptions.DeadKernelError:
        log.seek(0)
        said = [line for line in log.read().decode("utf-8", "replace").splitlines()
                if line.strip() and "Kernel is running over TCP" not in line]
        out.update(status="kernel died", note=f"the kernel died in {_where(nb, current)}"
                   + (f" ({_one_line(said[-1], 300)})" if said else ""))
        if current in checks:
            out["results"][checks[current]] = {"status": "fail", "diagnosis": "the kernel died during the check"}
    except Exception as err:
        out.update(status="error", note=f"grading stopped in {_where(nb, current)}: {type(err).__name__}: "
                                        f"{_one_line(err, 300)}")
    finally:
        log.close()
    if out["status"] == "ok" and out["errors"]:
        out["status"] = "cell errors"
    out["seconds"] = round(time.monotonic() - start, 1)
    if save is not None:
        pathlib.Path(save).parent.mkdir(parents=True, exist_ok=True)
        nbformat.write(nb, str(save))
    return out


# --------------------------------------------------------------------------- the class (driver)


def find_submissions(folder):
    """[(student, [(notebook path, name shown), ...], folder to copy or None)] in name order."""
    folder = pathlib.Path(folder)
    subs = []
    for entry in sorted(folder.iterdir(), key=lambda p: p.name.lower()):
        if entry.name.startswith((".", "_")):
            continue
        if entry.is_dir():
            nbs = sorted(p for p in entry.rglob("*.ipynb")
                         if not any(part.startswith(".") for part in p.relative_to(entry).parts))
            subs.append((entry.name, [(p, str(p.relative_to(entry))) for p in nbs], entry))
        elif entry.suffix == ".ipynb":
            subs.append((entry.stem, [(entry, entry.name)], None))
    return subs


def _grade_one(student, nb_path, shown, source_dir, timeout, checkers, out_dir):
    """Run one notebook in a scratch copy of its folder (the submission itself is left untouched)."""
    with tempfile.TemporaryDirectory(prefix="curvlib-grade-") as tmp:
        work = pathlib.Path(tmp) / "work"
        if source_dir is not None:
            shutil.copytree(source_dir, work, ignore=shutil.ignore_patterns(".ipynb_checkpoints"))
            target = work / nb_path.relative_to(source_dir)
        else:
            work.mkdir()
            target = work / nb_path.name
            shutil.copy(nb_path, target)
        save = out_dir / "executed" / _safe(student) / shown
        try:
            return run_notebook(target, target.parent, timeout, checkers, save)
        except Exception as err:  # the grader's own failure on this notebook: a row, not a stop
            return {"status": "error", "results": {}, "errors": [], "seconds": 0.0,
                    "note": f"the grader failed: {type(err).__name__}: {_one_line(err, 300)}"}


def _safe(name):
    return re.sub(r"[^\w.@+-]+", "_", name) or "_"


RANK = {"pass": 0, "fail": 1, "missing": 2}
NOT_CHECKED = "not checked: "


def combine(student, runs, exercises):
    """One gradebook row from the runs of a student's notebooks ([(shown name, result)])."""
    row = {"student": student, "notebooks": "; ".join(shown for shown, _ in runs)}
    if not runs:
        row.update(status="no notebook", notes="no .ipynb file in the submission")
    else:
        row["status"] = max((r["status"] for _, r in runs), key=STATUS_ORDER.index)
        notes = []
        for shown, r in runs:
            bits = ([r["note"]] if r.get("note") else []) + r.get("errors", [])[:3]
            if len(r.get("errors", [])) > 3:
                bits.append(f"{len(r['errors']) - 3} more cell errors")
            if bits:
                notes.append(f"{shown}: " + "; ".join(bits))
        row["notes"] = " | ".join(notes)
    passed = 0
    for name in exercises:
        got = [r["results"][name] for _, r in runs if name in r.get("results", {})]
        best = min(got, key=lambda v: RANK.get(v["status"], 1)) if got else None
        if best is None:
            stopped = [r for _, r in runs if r["status"] in ("timeout", "kernel died", "unreadable", "error")]
            why = stopped[0]["note"] if stopped else "no check of this exercise in the submission"
            best = {"status": "missing", "diagnosis": f"{NOT_CHECKED}{why}"}
        row[name] = "pass" if best["status"] == "pass" else "fail"
        row[f"{name} diagnosis"] = best["diagnosis"]
        passed += best["status"] == "pass"
    row["passed"] = passed
    row["seconds"] = round(sum(r.get("seconds", 0.0) for _, r in runs), 1)
    return row


def columns(exercises):
    return (["student", "status", "passed", "of"] + [c for n in exercises for c in (n, f"{n} diagnosis")]
            + ["seconds", "notebooks", "notes"])


def write_csv(rows, exercises, path):
    with open(path, "w", newline="", encoding="utf-8") as f:
        writer = csv.DictWriter(f, fieldnames=columns(exercises), extrasaction="ignore")
        writer.writeheader()
        for row in rows:
            writer.writerow(dict(row, of=len(exercises)))


def write_feedback(row, exercises, folder):
    lines = [f"# Feedback for {row['student']}", "", f"Passed {row['passed']} of {len(exercises)} programming exercises.", ""]
    if row["status"] not in ("ok",):
        lines += [f"Status of the run: {row['status']}. {row.get('notes', '')}".rstrip(), ""]
    for name in exercises:
        lines += [f"## {name}: {row[name]}", "", row[f"{name} diagnosis"], ""]
    (folder / f"{_safe(row['student'])}.md").write_text("\n".join(lines), encoding="utf-8")


CSS = """body{font:15px/1.45 system-ui,sans-serif;margin:2em auto;max-width:72em;padding:0 1em;color:#1a1a1a;background:#fff}
table{border-collapse:collapse;margin:1em 0}th,td{border:1px solid #ccc;padding:.3em .55em;text-align:left;vertical-align:top}
th{background:#f2f2f2}td.pass{background:#dff3e0}td.fail{background:#fbe3e1}td.num{text-align:right}
.wrap{overflow-x:auto}details{max-width:40em}summary{cursor:pointer}small{color:#555}ul{margin:0;padding-left:1.2em}"""


def write_html(rows, exercises, path, settings):
    e = html.escape
    n = len(rows)
    out = ["<!DOCTYPE html>", '<html lang="en"><head><meta charset="utf-8">',
           '<meta name="viewport" content="width=device-width, initial-scale=1">',
           "<title>curvlib gradebook summary</title>", f"<style>{CSS}</style></head><body>",
           "<h1>Gradebook summary</h1>",
           f"<p>{n} submission{'s' if n != 1 else ''} from <code>{e(settings['submissions'])}</code>, graded "
           f"{e(settings['when'])}, time limit {settings['timeout']:g} s per notebook. "
           f"The full table is <code>gradebook.csv</code> beside this page.</p>"]
    statuses = collections.Counter(r["status"] for r in rows)
    out.append("<p>Runs: " + ", ".join(f"{e(s)}: {statuses[s]}" for s in STATUS_ORDER if statuses[s]) + "</p>")
    out += ["<h2>Per exercise</h2>", "<table><thead><tr><th>exercise</th><th>passed</th><th>failed</th>"
            "<th>not checked</th><th>commonest diagnoses of the failures</th></tr></thead><tbody>"]
    for name in exercises:
        ok = sum(r[name] == "pass" for r in rows)
        unchecked = sum(r[f"{name} diagnosis"].startswith(NOT_CHECKED) for r in rows)
        common = collections.Counter(_first_sentence(r[f"{name} diagnosis"]) for r in rows
                                     if r[name] != "pass" and not r[f"{name} diagnosis"].startswith(NOT_CHECKED))
        items = "".join(f"<li>{k} × {e(d)}</li>" for d, k in common.most_common(3))
        out.append(f"<tr><td><code>{e(name)}</code></td><td class=num>{ok} / {n}</td>"
                   f"<td class=num>{n - ok - unchecked}</td><td class=num>{unchecked}</td>"
                   f"<td>{'<ul>' + items + '</ul>' if items else '—'}</td></tr>")
    out += ["</tbody></table>", "<h2>Per submission</h2>", '<div class="wrap"><table><thead><tr><th>student</th>'
            "<th>status</th><th>passed</th>" + "".join(f"<th><code>{e(x)}</code></th>" for x in exercises)
            + "</tr></thead><tbody>"]
    for r in rows:
        cells = "".join(
            f'<td class="{r[x]}"><details><summary>{r[x]}</summary><small>{e(r[x + " diagnosis"])}</small></details></td>'
            for x in exercises)
        status = e(r["status"]) + (f"<br><small>{e(r['notes'])}</small>" if r.get("notes") else "")
        out.append(f"<tr><td>{e(r['student'])}</td><td>{status}</td><td class=num>{r['passed']} / {len(exercises)}</td>"
                   f"{cells}</tr>")
    out += ["</tbody></table></div>", "</body></html>"]
    path.write_text("\n".join(out), encoding="utf-8")


def _first_sentence(text):
    """A diagnosis without its mesh/vertex details, so that the same mistake groups together."""
    cause = re.search(r"Likely cause: (.*)$", text)
    if cause:
        return _one_line(cause.group(1), 160)
    text = re.sub(r" on the mesh '[^']*'.*$", "", text)
    return _one_line(text, 160)


def _run_all(tasks, timeout, checkers, out_dir, jobs):
    """Yield ``(student, shown, result)`` as each notebook finishes; `jobs` > 1 runs worker processes."""
    if jobs <= 1:
        for student, path, shown, src in tasks:
            yield student, shown, _grade_one(student, path, shown, src, timeout, checkers, out_dir)
        return
    importlib.import_module("nbclient")  # imported once, before the worker processes fork

    context = multiprocessing.get_context("fork")
    with concurrent.futures.ProcessPoolExecutor(max_workers=jobs, mp_context=context) as pool:
        futures = {pool.submit(_grade_one, student, path, shown, src, timeout, checkers, out_dir): (student, shown)
                   for student, path, shown, src in tasks}
        for future in concurrent.futures.as_completed(futures):
            student, shown = futures[future]
            try:
                r = future.result()
            except Exception as err:  # a worker process died
                r = {"status": "error", "results": {}, "errors": [], "seconds": 0.0,
                     "note": f"the grader's worker failed: {type(err).__name__}: {_one_line(err, 300)}"}
            yield student, shown, r


def _print(message):
    print(message, flush=True)


def grade(submissions, out_dir, timeout=300.0, jobs=1, exercises=None, log=_print):
    """Grade every submission in `submissions`; writes the files into `out_dir`; returns the rows."""
    submissions, out_dir = pathlib.Path(submissions), pathlib.Path(out_dir)
    if not submissions.is_dir():
        raise SystemExit(f"grade: {submissions} is not a folder of submissions")
    checkers = exercise_checkers()
    if exercises:
        unknown = [x for x in exercises if x not in checkers]
        if unknown:
            raise SystemExit(f"grade: unknown exercise(s) {', '.join(unknown)}; known: {', '.join(checkers)}")
        checkers = {x: checkers[x] for x in exercises}
    names = list(checkers)
    subs = find_submissions(submissions)
    out_dir.mkdir(parents=True, exist_ok=True)
    for sub in ("executed", "feedback"):
        shutil.rmtree(out_dir / sub, ignore_errors=True)
    (out_dir / "feedback").mkdir()
    tasks = [(student, path, shown, src) for student, nbs, src in subs for path, shown in nbs]
    log(f"grading {len(tasks)} notebook(s) of {len(subs)} submission(s) in {submissions}, "
        f"time limit {timeout:g} s per notebook, {jobs} at a time")
    results = collections.defaultdict(list)
    for done, (student, shown, r) in enumerate(_run_all(tasks, timeout, checkers, out_dir, jobs), 1):
        results[student].append((shown, r))
        ok = sum(v["status"] == "pass" for v in r["results"].values())
        extra = f" ({r['note']})" if r.get("note") else (f" ({len(r['errors'])} cell error(s))" if r["errors"] else "")
        log(f"[{done}/{len(tasks)}] {student}/{shown}: {r['status']}, {ok}/{len(names)} passed, "
            f"{r.get('seconds', 0):.1f} s{extra}")
    rows = []
    for student, nbs, _ in subs:
        runs = sorted(results.get(student, []), key=lambda t: [s for _, s in nbs].index(t[0]))
        rows.append(combine(student, runs, names))
    write_csv(rows, names, out_dir / "gradebook.csv")
    settings = {"submissions": str(submissions), "timeout": timeout,
                "when": datetime.datetime.now(datetime.timezone.utc).strftime("%Y-%m-%d %H:%M UTC")}
    write_html(rows, names, out_dir / "summary.html", settings)
    for row in rows:
        write_feedback(row, names, out_dir / "feedback")
    log(f"gradebook: {out_dir / 'gradebook.csv'}")
    log(f"summary:   file://{(out_dir / 'summary.html').resolve()}")
    return rows


def main(argv=None):
    p = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    p.add_argument("submissions", nargs="?", help="folder of submissions: one folder per student, or .ipynb files")
    p.add_argument("--out", default=str(ROOT / "_build" / "grades"), help="where to write the gradebook")
    p.add_argument("--timeout", type=float, default=300.0, help="time limit per notebook, seconds (default 300)")
    p.add_argument("--jobs", type=int, default=1, help="notebooks run at the same time (default 1)")
    p.add_argument("--exercises", default="", help="comma-separated exercises to grade (default: all)")
    args = p.parse_args(argv)
    if not args.submissions:
        p.error("give the folder of submissions (make grade SUBMISSIONS=<folder>)")
    grade(args.submissions, args.out, timeout=args.timeout, jobs=args.jobs,
          exercises=[x.strip() for x in args.exercises.split(",") if x.strip()] or None)


if __name__ == "__main__":
    main()
