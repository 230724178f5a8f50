"""Fixtures for the book tests: a strict build, and a headless Chromium."""

import os
import pathlib
import shutil
import subprocess
import sys

import pytest

ROOT = pathlib.Path(__file__).resolve().parents[2]
HTML = ROOT / "_build" / "html"
SHOTS = ROOT / "_build" / "screenshots"


@pytest.fixture(scope="session")
def built_book():
    """Build the whole book strictly once per test session (scripts/build_book.py).

    Set CURVLIB_REUSE_BOOK=1 to test an existing _build/html without rebuilding
    (handy while working on the browser checks; never set in CI).
    """
    if os.environ.get("CURVLIB_REUSE_BOOK") == "1" and (HTML / "index.html").exists():
        return HTML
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


def chromium_path():
    for name in ("chromium", "chromium-browser", "google-chrome"):
        path = shutil.which(name)
        if path:
            return path
    return None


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
    args = ["--no-sandbox", "--disable-gpu", "--disable-quic", "--no-first-run",
            "--disable-background-networking", "--disable-component-update", "--disable-sync",
            "--use-gl=swiftshader", "--enable-unsafe-swiftshader"]
    context = pw.chromium.launch_persistent_context(str(profile), executable_path=exe, headless=True,
                                                    args=args, viewport={"width": 1200, "height": 900})
    yield context
    context.close()
