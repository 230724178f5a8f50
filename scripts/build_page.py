"""Build one or more book pages strictly, in a private temporary book.

    .venv/bin/python scripts/build_page.py book/some-page.md [book/other.md ...] [--out DIR]

Uses the project's _config.yml, extensions, static files and vendored
assets and the whole table of contents (so cross-references resolve), but
executes only the pages named (the others are rendered without running
them); a page that passes here passes in the full book build. Several
people can use it at once: nothing is written to the shared _build/. The
HTML is left in DIR (default: a new temporary folder), printed at the end.
Exit status non-zero on any cell error, stderr output or Sphinx warning.
"""

import argparse
import os
import pathlib
import shutil
import subprocess
import sys
import tempfile

root = pathlib.Path(__file__).resolve().parent.parent
ap = argparse.ArgumentParser()
ap.add_argument("pages", nargs="+")
ap.add_argument("--out")
ap.add_argument("--student", action="store_true", help="strip solutions and hide them, as `make student` does")
args = ap.parse_args()

work = pathlib.Path(args.out or tempfile.mkdtemp(prefix="curvlib-page-"))
if work.exists():
    shutil.rmtree(work)
(work / "_build" / ".views" / "views").mkdir(parents=True)
import yaml  # noqa: E402

from _jb import book_env, jupyter_book_cmd  # noqa: E402  (scripts/_jb.py: the command and environment of every book build)

config = yaml.safe_load((root / "_config.yml").read_text())
shutil.copytree(root / "book" / "_ext", work / "book" / "_ext")
shutil.copytree(root / "book" / "_static", work / "book" / "_static")
shutil.copy(root / "book" / "references.bib", work / "book")
for extra in ("data",):
    if (root / "book" / extra).exists():
        shutil.copytree(root / "book" / extra, work / "book" / extra)
if (root / "benchmarks" / "results.md").exists():   # included by book/comparison.md
    (work / "benchmarks").mkdir()
    shutil.copy(root / "benchmarks" / "results.md", work / "benchmarks")
if not (root / "_vendor").exists():
    sys.exit("run `make vendor` first")
os.symlink(root / "_vendor", work / "_vendor")
names = [(root / p).resolve().relative_to(root).with_suffix("").as_posix() for p in args.pages]
for src in (root / "book").glob("*.md"):
    shutil.copy(src, work / "book" / src.name)
for page in args.pages:
    shutil.copy(root / page, work / page)
if args.student:
    sys.path.insert(0, str(root / "scripts"))
    from student_edition import INSTRUCTOR_PAGES, strip_solutions, student_toc, unlink_instructor_pages

    for name in INSTRUCTOR_PAGES:  # as in `make student`: the instructors' pages are not in the edition
        if f"book/{name}" not in names:
            (work / "book" / f"{name}.md").unlink(missing_ok=True)
    for page in (work / "book").glob("*.md"):
        page.write_text(unlink_instructor_pages(strip_solutions(page.read_text())[0]))
    config["sphinx"]["config"]["hide_solutions"] = True
toc = yaml.safe_load((root / "_toc.yml").read_text())
if args.student:
    toc = student_toc(toc)
listed = {toc["root"]} | {c["file"] for part in toc.get("parts", []) for c in part.get("chapters", [])}
new = [n for n in names if n not in listed]
if new:
    toc.setdefault("parts", []).append({"caption": "Pages being written", "chapters": [{"file": n} for n in new]})
(work / "_toc.yml").write_text(yaml.safe_dump(toc, sort_keys=False))
others = sorted(f"{n}.md" for n in listed | set(new) if n not in names)
config.setdefault("execute", {})["exclude_patterns"] = others
# pages that are not executed have no glue data: do not warn about them here
config["sphinx"]["config"].setdefault("suppress_warnings", []).append("mystnb.glue")
(work / "_config.yml").write_text(yaml.safe_dump(config, sort_keys=False, allow_unicode=True))
proc = subprocess.run(jupyter_book_cmd("."), cwd=work, env=book_env(),
                      stdout=subprocess.PIPE, stderr=subprocess.STDOUT, text=True)
log = work / "build.log"
log.write_text(proc.stdout)
warnings = [l for l in proc.stdout.splitlines() if ("WARNING" in l or "ERROR" in l) and "IPKernelApp" not in l]
for w in warnings:
    print(w)
if proc.returncode:
    print(proc.stdout[-6000:])
    sys.exit(f"FAILED (exit {proc.returncode}); log: {log}")
print(f"OK: {work / '_build' / 'html' / (names[0] + '.html')}")
