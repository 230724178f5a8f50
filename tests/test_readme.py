"""The README's promises: its Python example runs, and it gives the two set-up commands."""

import pathlib
import re

import numpy as np

import curvlib

README = pathlib.Path(__file__).resolve().parents[1] / "README.md"


def test_readme_gives_the_two_commands():
    text = README.read_text()
    assert "make book" in text and "make test" in text


def test_readme_example_runs_and_its_number_holds(capsys):
    blocks = re.findall(r"```python\n(.*?)```", README.read_text(), flags=re.S)
    assert blocks, "README has no python example"
    scope = {}
    exec(compile(blocks[0], "README.md", "exec"), scope)  # noqa: S102 - our own README
    printed = float(capsys.readouterr().out.split()[0])
    # the comment says "about 0.009": keep it true to one significant digit
    assert 0.0085 <= printed < 0.0095
    assert np.isfinite(scope["K"]).all()


def test_readme_lists_every_method():
    text = README.read_text()
    listed = re.search(r"`curvlib\.METHODS`: (.*?)\)", text, flags=re.S).group(1)
    assert re.findall(r"`(\w+)`", listed) == list(curvlib.METHODS)
