"""Fixtures for the book tests: a strict build, and a headless Chromium."""

import os
import pathlib
import subprocess
import sys

import pytest

from ._browser import ARGS, chromium_path  # the book tests import chromium_path from here too

ROOT = pathlib.Path(__file__).resolve().parents[2]
HTML = ROOT / "_build" / "html"
SHOTS = ROOT / "_build" / "screenshots"


@pytest.fixture(scope="session")
def built_book():
    """Build the whole book strictly once per test session (scripts/build_book.py).

    Set CURVLIB_REUSE_BOOK=1 to test an existing _build/html without rebuilding
    (handy while working on the browser checks; never set in CI); CURVLIB_REUSE_BUILD_DIR=<a _build folder>
    tests that folder's html/ (and student/_build/html/) instead.
    """
    if os.environ.get("CURVLIB_REUSE_BOOK") == "1" and (_reused() / "html" / "index.html").exists():
        return _reused() / "html"
    if _BUILD["failure"] is not None:  # pytest retries a failed session fixture for every test: build once
        pytest.fail(_BUILD["failure"], pytrace=False)
    proc = subprocess.run([sys.executable, str(ROOT / "scripts" / "build_book.py")], cwd=ROOT,
                          stdout=subprocess.PIPE, stderr=subprocess.STDOUT, text=True)
    if proc.returncode:
        problems = [l for l in proc.stdout.splitlines()
                    if ("WARNING" in l or "ERROR" in l or "Error" in l) and "IPKernelApp" not in l]
        _BUILD["failure"] = ("strict book build failed; the warnings and errors:\n" + "\n".join(problems[:50])
                             + "\n\nend of the log (full log in _build/build.log):\n" + proc.stdout[-8000:])
        pytest.fail(_BUILD["failure"], pytrace=False)
    return HTML


_BUILD = {"failure": None}


def _reused():
    """The _build folder CURVLIB_REUSE_BOOK=1 tests: the checkout's, or the one CURVLIB_REUSE_BUILD_DIR names
    (a copy of another checkout's _build, to test its book without building here)."""
    return pathlib.Path(os.environ.get("CURVLIB_REUSE_BUILD_DIR") or ROOT / "_build")


@pytest.fixture(scope="session")
def student_book(built_book):
    """The student edition's HTML (scripts/student_edition.py book), built once per session after the reader
    edition; CURVLIB_REUSE_BOOK=1 takes an existing one."""
    html = (_reused() if os.environ.get("CURVLIB_REUSE_BOOK") == "1" else ROOT / "_build") / "student" / "_build" / "html"
    if os.environ.get("CURVLIB_REUSE_BOOK") == "1" and (html / "index.html").exists():
        return html
    if _BUILD.get("student") is None:
        proc = subprocess.run([sys.executable, str(ROOT / "scripts" / "student_edition.py"), "book"], cwd=ROOT,
                              stdout=subprocess.PIPE, stderr=subprocess.STDOUT, text=True)
        _BUILD["student"] = "" if proc.returncode == 0 else "student edition build failed:\n" + proc.stdout[-5000:]
    if _BUILD["student"]:
        pytest.fail(_BUILD["student"], pytrace=False)
    return ROOT / "_build" / "student" / "_build" / "html"


@pytest.fixture(scope="session")
def pw():
    """The one Playwright driver of the session (a second sync driver cannot start while one runs)."""
    from playwright.sync_api import sync_playwright

    with sync_playwright() as p:
        yield p


@pytest.fixture(scope="session")
def browser(tmp_path_factory, pw):
    """Headless Debian Chromium driven by Playwright (never a downloaded browser), as a student runs it: no
    --allow-file-access-from-files or other relaxed security (the swiftshader flags only give WebGL without a GPU)."""
    exe = chromium_path()
    if exe is None:
        pytest.fail("Chromium is not installed: run `make test`, which installs it", pytrace=False)
    profile = tmp_path_factory.mktemp("chromium-profile")
    context = pw.chromium.launch_persistent_context(str(profile), executable_path=exe, headless=True,
                                                    args=ARGS, viewport={"width": 1200, "height": 900})
    yield context
    context.close()
