"""The API reference page documents every public name, by topic."""

import importlib
import pathlib
import sys

import curvlib

ROOT = pathlib.Path(__file__).resolve().parents[1]
sys.path.insert(0, str(ROOT / "book" / "_ext"))
import curvlib_api  # noqa: E402


def test_every_public_name_is_in_a_topic_block():
    grouped = {name for _, names in curvlib_api.topic_blocks(pathlib.Path(curvlib.__file__)) for name in names}
    missing = sorted(set(curvlib.__all__) - grouped)
    assert not missing, f"exported but not under a '# topic' import block in curvlib/__init__.py: {missing}"


def test_generated_reference_has_an_entry_per_name():
    rst = "\n".join(curvlib_api.api_rst())
    for name in curvlib.__all__:
        obj = getattr(curvlib, name)
        if isinstance(obj, type(curvlib)):
            continue  # sub-packages get their own sections
        assert f"curvlib.{name}" in rst, f"curvlib.{name} is missing from the API page"
    for modname, _ in curvlib_api.SUBPACKAGES:
        try:
            mod = importlib.import_module(modname)
        except ImportError:
            continue
        for name in getattr(mod, "__all__", []):
            assert f"{modname}.{name}" in rst, f"{modname}.{name} is missing from the API page"


def test_topic_blocks_reads_comment_groups(tmp_path):
    init = tmp_path / "__init__.py"
    init.write_text("# first topic\nfrom .a import x, y\nfrom .b import (\n    z,\n)\n\n# second\nfrom . import sub\n")
    assert curvlib_api.topic_blocks(init) == [("first topic", ["x", "y", "z"]), ("second", ["sub"])]
