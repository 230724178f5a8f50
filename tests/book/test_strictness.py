"""The strict build must be able to fail: each kind of defect breaks a tiny book.

A throw-away book with the project's own _config.yml and one page is built
once clean (it must pass) and once per defect: a failing cell, a cell that
emits a Python warning, and a broken cross-reference. Each defective build
must fail, so a green book build really means every page ran cleanly.
"""

import pytest

from ._tiny_book import build

pytestmark = pytest.mark.book

DEFECTS = {
    "clean": "",
    "cell error": "\n```{code-cell} ipython3\nraise RuntimeError('boom')\n```\n",
    "python warning": "\n```{code-cell} ipython3\nimport warnings\nwarnings.warn('careful')\n```\n",
    "broken reference": "\nSee {doc}`no-such-page`.\n",
}


@pytest.mark.parametrize("defect", list(DEFECTS))
def test_strict_build_fails_on_each_defect(tmp_path, defect):
    code, log = build(tmp_path, DEFECTS[defect])
    if defect == "clean":
        assert code == 0, log[-5000:]
    else:
        assert code != 0, f"a book with a {defect} built without error:\n{log[-3000:]}"
