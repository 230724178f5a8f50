"""The book is written in our own words: no run of 12 words is shared with the chapter."""

import pathlib
import re

import pytest

ROOT = pathlib.Path(__file__).resolve().parents[1]
CHAPTER = ROOT.parent / "shared" / "chapter" / "chapter5-curvature.txt"
N = 12


def words(text):
    return re.findall(r"[a-z]+", text.lower())


@pytest.mark.skipif(not CHAPTER.exists(), reason="the chapter is not beside the repository (../shared)")
def test_no_page_copies_a_run_of_the_chapter():
    ch = words(CHAPTER.read_text(errors="replace"))
    shingles = {" ".join(ch[i:i + N]) for i in range(len(ch) - N)}
    copied = {}
    for page in sorted((ROOT / "book").rglob("*.md")):
        w = words(page.read_text())
        runs = [" ".join(w[i:i + N]) for i in range(len(w) - N) if " ".join(w[i:i + N]) in shingles]
        if runs:
            copied[page.name] = runs[:3]
    assert not copied, f"pages sharing {N}-word runs with the chapter (rewrite them): {copied}"
