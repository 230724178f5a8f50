"""The layering rule of issue #13: no curvlib file reaches into another file's private names.

A name with a leading underscore is private to the file that defines it. Code
that several files share lives in a *toolkit* module (a file whose name starts
with ``_``, e.g. ``curvlib/_validate.py``), which exports plain names. So an
import ``from .x import _name`` or an attribute access ``x._name`` on an
imported module is allowed only when ``x`` is a toolkit module's file, never
a public module (``curvlib/check_mesh.py``, ``curvlib/edges.py``, ...).

Excepted explicitly: dunder names (``__version__``, ``__all__``), the
``__future__`` module, and private names of the standard library and of
third-party packages (``typing._GenericAlias`` style), which are not curvlib's
layering. ``import x as _x`` aliases are allowed (they rename, they do not
reach in).
"""

import ast
import pathlib

import pytest

ROOT = pathlib.Path(__file__).resolve().parents[1]
PACKAGE = ROOT / "curvlib"
FILES = sorted(PACKAGE.rglob("*.py"))


def _private(name):
    return name.startswith("_") and not (name.startswith("__") and name.endswith("__"))


def _is_toolkit(module):
    """`module` is a dotted curvlib module name; a toolkit's last part starts with one underscore."""
    last = module.rsplit(".", 1)[-1]
    return _private(last)


def _module_name(path):
    parts = list(path.relative_to(ROOT).with_suffix("").parts)
    if parts[-1] == "__init__":
        parts = parts[:-1]
    return ".".join(parts)


def _resolve(path, node):
    """The absolute module name of an ``ImportFrom`` in file `path`, or None for non-curvlib modules."""
    if node.level == 0:
        return node.module if node.module and node.module.split(".")[0] == "curvlib" else None
    package = _module_name(path).split(".")
    if path.name != "__init__.py":
        package = package[:-1]
    base = package[: len(package) - (node.level - 1)]
    return ".".join(base + ([node.module] if node.module else []))


def _is_package(module):
    return (ROOT / module.replace(".", "/") / "__init__.py").exists()


def violations(path, source=None):
    """``(line, text)`` for every access of another curvlib file's private name in `path`."""
    tree = ast.parse(path.read_text() if source is None else source)
    found = []
    modules = {}   # local name -> curvlib module it is bound to (import curvlib.x as y, from . import x)
    for node in ast.walk(tree):
        if isinstance(node, ast.ImportFrom):
            if node.module == "__future__":
                continue
            mod = _resolve(path, node)
            if mod is None:
                continue
            for alias in node.names:
                if _is_package(mod) and _is_submodule(mod, alias.name):
                    # from . import x: binds the module curvlib.x (importing a module is fine; x._y is checked below)
                    modules[alias.asname or alias.name] = f"{mod}.{alias.name}"
                    continue
                if _private(alias.name) and not _is_toolkit(mod):
                    found.append((node.lineno, f"from {mod} import {alias.name}"))
        elif isinstance(node, ast.Import):
            for alias in node.names:
                if alias.name.split(".")[0] == "curvlib":
                    modules[alias.asname or alias.name.split(".")[0]] = alias.name if alias.asname else "curvlib"
    for node in ast.walk(tree):
        if isinstance(node, ast.Attribute) and _private(node.attr) and isinstance(node.value, ast.Name):
            mod = modules.get(node.value.id)
            if mod is not None and not _is_toolkit(mod) and not _is_private_module_attr(mod, node.attr):
                found.append((node.lineno, f"{node.value.id}.{node.attr} ({mod} is not a toolkit)"))
    return sorted(found)


def _is_submodule(package, name):
    folder = ROOT / package.replace(".", "/")
    return (folder / f"{name}.py").exists() or (folder / name / "__init__.py").exists()


def _is_private_module_attr(mod, attr):
    """``curvlib._x`` itself (a toolkit module reached as an attribute of its package) is allowed."""
    return _is_package(mod) and _is_submodule(mod, attr)


def test_the_package_is_found():
    assert len(FILES) > 50 and PACKAGE / "check_mesh.py" in FILES


def _found():
    return {str(p.relative_to(ROOT)): {text for _, text in v} for p in FILES if (v := violations(p))}


def test_no_file_imports_another_files_private_names():
    bad = _found()
    assert bad == {}, "\n".join(f"{path}: {text}" for path, texts in bad.items() for text in sorted(texts))


@pytest.mark.parametrize("source, expected", [
    ("from .check_mesh import check_mesh, _mesh_arg\n", ["from curvlib.check_mesh import _mesh_arg"]),
    ("from curvlib.edges import _edge_counts\n", ["from curvlib.edges import _edge_counts"]),
    ("from . import check_mesh\ncheck_mesh._count(1, 'face')\n", ["check_mesh._count (curvlib.check_mesh is not a toolkit)"]),
    ("import curvlib.edges as e\ne._stable_order\n", ["e._stable_order (curvlib.edges is not a toolkit)"]),
    ("from ._validate import mesh_arg, some\nfrom ._cm import cross\n", []),
    ("from ._tol import _private_helper\n", []),                   # a toolkit's own business
    ("from . import _tol\n_tol.DEGENERATE\n", []),
    ("from __future__ import annotations\nfrom . import __version__\n", []),
    ("from typing import _GenericAlias\nimport numpy as np\nnp._NoValue\n", []),   # not curvlib's layering
])
def test_the_rule_can_fail(source, expected):
    # the check sees what the rule forbids, and only that (a file in curvlib/ itself)
    found = [text for _, text in violations(PACKAGE / "example.py", source)]
    assert found == expected
