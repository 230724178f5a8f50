"""Page weight and load time of the built book, page by page, in headless Chromium (run by hand, not a test).

    .venv/bin/python benchmarks/page_load.py                       # _build/html and, if built, the student edition
    .venv/bin/python benchmarks/page_load.py /path/to/_build/html other/html --runs 3 --out benchmarks/page_load_results.md

Every page (the HTML files at the top of the book and in book/, except the
index.html redirect) is opened from file:// the way a student opens it: the
Debian Chromium driven by Playwright, no --allow-file-access-from-files or
other relaxing flag (the swiftshader flags only give WebGL without a GPU),
every request that is not file:, data:, about: or blob: aborted and counted.

What is measured, per page, best (minimum) of --runs runs, each in a fresh
browser context (no cache carried over):

* bytes: the sum of the sizes of every distinct resource the page requested
  while opening, the page itself, its scripts, styles, fonts, images and the
  3D views in iframes with what they load. For a file:// request, the size is
  os.path.getsize of the file, i.e. the uncompressed size (a web server that
  gzips would send less). A resource asked for twice counts once.
* bytes after scrolling: the same after scrolling the page to the bottom, which
  brings in the resources loaded only when in view (loading="lazy" 3D views).
* load (ms): the load event (performance.timing.loadEventEnd - navigationStart).
* interactive (ms): the time from navigation start until the page is what
  the user came for: the load event has fired, MathJax has typeset every
  formula, every embedded widget view is rendered by the widget manager,
  and every 3D view that has loaded reports itself ready (body[data-ready='1']).
  It is read from the page's and the frames' own clocks
  (performance.timeOrigin + performance.now(), polled every 25 ms), so the
  Python side's latency does not enter it.

The target of issue 16 is every page under 4 MB and under 4 s (interactive)
on the project's loaded 2-core machine. The results file lists the machine,
its load average, the command and the commit; a per-page breakdown of the
bytes by kind (widget manager, MathJax, 3D views, images, search index,
theme, the page's HTML) says what makes a page heavy.
"""

import argparse
import datetime
import json
import os
import pathlib
import platform
import shutil
import subprocess
import sys
import time
import urllib.parse
import urllib.request

ROOT = pathlib.Path(__file__).resolve().parents[1]
ARGS = ["--no-sandbox", "--disable-gpu", "--disable-quic", "--no-first-run", "--disable-background-networking",
        "--disable-component-update", "--disable-sync", "--use-gl=swiftshader", "--enable-unsafe-swiftshader"]
MB = 1_000_000
TARGET_BYTES, TARGET_MS = 4 * MB, 4000

READY_MAIN = """() => {
    if (document.readyState !== 'complete') return false;
    const math = document.querySelectorAll('main .math').length;
    const typeset = document.querySelectorAll('main .math mjx-container, main mjx-container').length;
    if (window.MathJax && typeset < math) return false;
    const views = document.querySelectorAll("script[type='application/vnd.jupyter.widget-view+json']").length;
    if (views && document.querySelectorAll('.jupyter-widgets').length < views) return false;
    return performance.timeOrigin + performance.now();
}"""
READY_VIEW = """() => document.body && document.body.dataset.ready === '1' && performance.timeOrigin + performance.now()"""


def kind(url, html_dir):
    """What a resource is, for the breakdown of a page's weight."""
    path = urllib.parse.unquote(urllib.parse.urlparse(url).path)
    rel = os.path.relpath(path, html_dir) if path.startswith(str(html_dir)) else path
    if "@jupyter-widgets" in rel or "require.min.js" in rel or "curvlib-require-config" in rel:
        return "widget manager"
    if "/mathjax/" in "/" + rel:
        return "mathjax"
    if rel.startswith("views/") or "vtk" in rel.lower():
        return "3d views"
    if rel.startswith("_images/") or rel.lower().endswith((".png", ".jpg", ".jpeg", ".svg", ".gif", ".webp")):
        return "images"
    if rel.endswith("searchindex.js"):
        return "search index"
    if rel.endswith(".html"):
        return "page html"
    if rel.lower().endswith((".woff", ".woff2", ".ttf", ".otf", ".eot")) or "fontawesome" in rel:
        return "fonts/icons"
    return "theme/other js+css"


def rel_url(url, html_dir):
    path = urllib.parse.unquote(urllib.parse.urlparse(url).path)
    return os.path.relpath(path, html_dir) if url.startswith("file:") and path.startswith(str(html_dir)) else url


def size_of(url, response_sizes):
    if url.startswith("file:"):
        path = urllib.request.url2pathname(urllib.parse.urlparse(url).path)
        return os.path.getsize(path) if os.path.isfile(path) else 0
    if url.startswith("data:"):
        return 0  # inside a file already counted
    return response_sizes.get(url, 0)


def pages_of(html_dir):
    html_dir = pathlib.Path(html_dir)
    top = [p for p in sorted(html_dir.glob("*.html")) if p.name != "index.html"]  # index.html only redirects
    return sorted(html_dir.glob("book/*.html")) + top


def measure_once(browser, html_dir, page_path, scroll=True):
    context = browser.new_context(viewport={"width": 1200, "height": 900})
    tab = context.new_page()
    requested, blocked, failed, sizes = [], [], [], {}

    def route(r):
        if r.request.url.startswith(("file:", "data:", "about:", "blob:")):
            r.continue_()
        else:
            blocked.append(r.request.url)
            r.abort()

    tab.route("**/*", route)
    tab.on("request", lambda req: requested.append(req.url))
    tab.on("requestfailed", lambda req: failed.append(req.url) if req.url not in blocked else None)
    tab.goto(page_path.as_uri(), wait_until="load", timeout=120000)
    origin = tab.evaluate("() => performance.timeOrigin")
    ready = [tab.wait_for_function(READY_MAIN, polling=25, timeout=120000).json_value()]
    for frame in tab.frames[1:]:
        if "/views/" in frame.url or frame.url.startswith("about:srcdoc"):
            try:
                ready.append(frame.wait_for_function(READY_VIEW, polling=25, timeout=60000).json_value())
            except Exception:  # a view that never becomes ready: note it, measure the rest
                failed.append(frame.url + " (never ready)")
    load_ms = tab.evaluate("() => performance.timing.loadEventEnd - performance.timing.navigationStart")
    interactive_ms = max(ready) - origin
    try:
        tab.wait_for_load_state("networkidle", timeout=15000)
    except Exception:
        pass
    at_open = set(u for u in requested if not u.startswith(("data:", "about:")))
    if scroll:  # the same files every run: only the first run scrolls
        tab.evaluate("""async () => { for (let y = 0; y < document.body.scrollHeight; y += innerHeight) {
                           window.scrollTo(0, y); await new Promise(r => setTimeout(r, 40)); } }""")
        try:
            tab.wait_for_load_state("networkidle", timeout=15000)
        except Exception:
            pass
    all_urls = set(u for u in requested if not u.startswith(("data:", "about:")))
    context.close()
    by_kind = {}
    for u in all_urls:
        by_kind[kind(u, html_dir)] = by_kind.get(kind(u, html_dir), 0) + size_of(u, sizes)
    return {"bytes": sum(size_of(u, sizes) for u in at_open), "bytes_scrolled": sum(size_of(u, sizes) for u in all_urls),
            "requests": len(all_urls), "load_ms": load_ms, "interactive_ms": interactive_ms,
            "blocked": sorted(set(blocked)), "failed": sorted(set(failed)), "by_kind": by_kind,
            "files": {rel_url(u, html_dir): size_of(u, sizes) for u in all_urls}}


def measure(browser, html_dir, page_path, runs):
    results = [measure_once(browser, html_dir, page_path, scroll=(k == 0)) for k in range(runs)]
    best = dict(results[0])
    for key in ("bytes", "load_ms", "interactive_ms"):
        best[key] = min(r[key] for r in results)
    best["interactive_all"] = [round(r["interactive_ms"]) for r in results]
    best["load_avg"] = os.getloadavg()[0]
    return best


def chromium():
    for name in ("chromium", "chromium-browser", "google-chrome"):
        if shutil.which(name):
            return shutil.which(name)
    sys.exit("Chromium is not installed (scripts/install-system-packages.sh test installs it)")


def machine():
    cpu = "unknown CPU"
    try:
        for line in open("/proc/cpuinfo"):
            if line.startswith("model name"):
                cpu = line.split(":", 1)[1].strip()
                break
    except OSError:
        pass
    version = subprocess.run([chromium(), "--version"], capture_output=True, text=True).stdout.strip()
    return f"{platform.machine()}, {cpu}, {os.cpu_count()} cores, {platform.system()} {platform.release()}; {version}"


def commit_of(html_dir):
    """The commit the book was built from: that of the checkout the html folder lies in."""
    for parent in pathlib.Path(html_dir).resolve().parents:
        if (parent / ".git").exists():
            out = subprocess.run(["git", "-C", str(parent), "log", "-1", "--format=%H %s"], capture_output=True,
                                 text=True).stdout.strip()
            dirty = subprocess.run(["git", "-C", str(parent), "status", "--porcelain", "--untracked-files=no"],
                                   capture_output=True, text=True).stdout.strip()
            return f"{out}" + (" (working tree had uncommitted changes)" if dirty else ""), str(parent)
    return "unknown (not inside a git checkout)", None


def fmt_mb(n):
    return f"{n / MB:.2f} MB"


def report(editions, runs, command, loads, out):
    lines = ["# Page weight and load time", "",
             f"Generated by `{command}` on {datetime.datetime.now(datetime.timezone.utc):%Y-%m-%d %H:%M} UTC.", "",
             f"Machine: {machine()}.",
             f"The machine is shared: load average {loads[0]} before the run, {loads[1]} after it; the "
             "column *load avg* is the 1-minute load average when the page was done (2 cores: above 2, the "
             "page waited for a core, and its times are longer than on an idle machine).", ""]
    for label, html_dir, commit, rows in editions:
        lines += [f"## {label}: `{html_dir}`", "", f"Built from commit {commit[0]}"
                  + (f" (checkout `{commit[1]}`)." if commit[1] else "."), ""]
        heavy = [r for r in rows if r["bytes"] >= TARGET_BYTES or r["interactive_ms"] >= TARGET_MS]
        lines += [f"{len(rows) - len(heavy)} of {len(rows)} pages meet the target (< 4 MB loaded and interactive "
                  f"in < 4 s); minimum of {runs} runs, each in a fresh browser context.", "",
                  "| page | bytes at open | bytes after scrolling | requests | load (ms) | interactive (ms) | "
                  "interactive, each run (ms) | load avg | < 4 MB | < 4 s |", "|---|---|---|---|---|---|---|---|---|---|"]
        for r in rows:
            lines.append(f"| {r['page']} | {fmt_mb(r['bytes'])} | {fmt_mb(r['bytes_scrolled'])} | {r['requests']} | "
                         f"{r['load_ms']:.0f} | {r['interactive_ms']:.0f} | "
                         f"{', '.join(map(str, r['interactive_all']))} | {r['load_avg']:.1f} | "
                         f"{'yes' if r['bytes'] < TARGET_BYTES else '**no**'} | "
                         f"{'yes' if r['interactive_ms'] < TARGET_MS else '**no**'} |")
        kinds = sorted({k for r in rows for k in r["by_kind"]})
        lines += ["", "What the bytes are (after scrolling through, MB):", "",
                  "| page | " + " | ".join(kinds) + " |", "|---|" + "---|" * len(kinds)]
        for r in rows:
            lines.append(f"| {r['page']} | " + " | ".join(f"{r['by_kind'].get(k, 0) / MB:.2f}" for k in kinds) + " |")
        files = {}
        for r in rows:
            for f, n in r["files"].items():
                files.setdefault(f, [n, 0])[1] += 1
        lines += ["", "The largest files loaded, and by how many of these pages:", "", "| file | size | pages |",
                  "|---|---|---|"]
        for f, (n, count) in sorted(files.items(), key=lambda kv: -kv[1][0])[:12]:
            lines.append(f"| `{f}` | {fmt_mb(n)} | {count} |")
        common = {f for f, (n, count) in files.items() if count >= len(rows) / 2}
        base = sum(files[f][0] for f in common)
        lines += ["", f"{len(common)} files, {fmt_mb(base)} in all, are loaded by at least half of these pages; "
                  "the largest of them:", ""]
        lines += [f"- `{f}` {fmt_mb(files[f][0])} ({files[f][1]} pages)" for f in
                  sorted(common, key=lambda f: -files[f][0])[:6]]
        over = [r for r in rows if r["bytes_scrolled"] >= TARGET_BYTES]
        if over:
            lines += ["", "What each page over 4 MB carries beyond those (its largest other files):", ""]
            for r in over:
                own = sorted(((n, f) for f, n in r["files"].items() if f not in common), reverse=True)[:3]
                lines.append(f"- {r['page']} ({fmt_mb(r['bytes_scrolled'])}): "
                             + (", ".join(f"`{f}` {fmt_mb(n)}" for n, f in own) or "nothing beyond the shared files"))
        problems = [(r["page"], r["blocked"], r["failed"]) for r in rows if r["blocked"] or r["failed"]]
        if problems:
            lines += ["", "Requests that were blocked (network) or failed:", ""]
            lines += [f"- {p}: blocked {b[:3]}, failed {f[:3]}" for p, b, f in problems]
        lines.append("")
    out.write_text("\n".join(lines) + "\n")


def main(argv=None):
    parser = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    parser.add_argument("html", nargs="*", help="built book folders (default: _build/html and the student edition)")
    parser.add_argument("--runs", type=int, default=3, help="runs per page, the minimum is reported (default 3)")
    parser.add_argument("--out", default=str(ROOT / "benchmarks" / "page_load_results.md"))
    parser.add_argument("--pages", nargs="*", help="only these pages (e.g. book/intro)")
    parser.add_argument("--json", help="also write every measurement to this JSON file")
    args = parser.parse_args(argv)
    dirs = [pathlib.Path(d) for d in args.html]
    if not dirs:
        dirs = [ROOT / "_build" / "html"]
        for student in (ROOT / "_build" / "student" / "_build" / "html", ROOT / "_build" / "student" / "html"):
            if (student / "book").is_dir():
                dirs.append(student)
                break
    for d in dirs:
        if not (d / "book").is_dir():
            sys.exit(f"{d} is not a built book (no book/ folder); run `make book` first")
    from playwright.sync_api import sync_playwright

    loads = [", ".join(f"{x:.1f}" for x in os.getloadavg())]
    editions = []
    with sync_playwright() as p:
        browser = p.chromium.launch(executable_path=chromium(), headless=True, args=ARGS)
        for d in dirs:
            d = d.resolve()
            label = "student edition" if "student" in str(d) else "reader edition"
            rows = []
            for page in pages_of(d):
                name = page.relative_to(d).with_suffix("").as_posix()
                if args.pages and name not in args.pages:
                    continue
                t = time.perf_counter()
                row = measure(browser, d, page, args.runs)
                row["page"] = name
                rows.append(row)
                print(f"{label:16} {name:40} {fmt_mb(row['bytes']):>9} {row['interactive_ms']:7.0f} ms "
                      f"(load {row['load_ms']:.0f} ms; {time.perf_counter() - t:.0f} s for {args.runs} runs)", flush=True)
            editions.append((label, d, commit_of(d), rows))
        browser.close()
    loads.append(", ".join(f"{x:.1f}" for x in os.getloadavg()))
    command = "python benchmarks/page_load.py " + " ".join(argv if argv is not None else sys.argv[1:])
    out = pathlib.Path(args.out)
    report(editions, args.runs, command.strip(), loads, out)
    if args.json:
        pathlib.Path(args.json).write_text(json.dumps({"command": command.strip(), "runs": args.runs, "loads": loads,
            "editions": [[label, str(d), commit, rows] for label, d, commit, rows in editions]}, indent=1))
    print(f"wrote {out}")


if __name__ == "__main__":
    main()
