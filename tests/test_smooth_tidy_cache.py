"""The shipped table of ``sympy.simplify`` results that ``curvlib.smooth._simplify.tidy`` reads first."""

import json
from importlib import resources

import pytest
import sympy as sp

from curvlib.smooth import _simplify


def _no_simplify(*args, **kwargs):
    raise AssertionError("sympy.simplify was called on a table hit")


@pytest.fixture
def table():
    t = _simplify.load_table()
    assert t, "no _tidy_cache.json for this sympy version: run scripts/tidy_cache.py"
    return t


def test_the_table_ships_with_the_package_for_this_sympy():
    path = resources.files("curvlib.smooth") / "_tidy_cache.json"
    data = json.loads(path.read_text(encoding="utf-8"))
    assert data["sympy"] == sp.__version__ and len(data["entries"]) > 0


def test_entries_round_trip_through_srepr(table):
    # assumptions on Symbols (real=True, positive=True) must survive, or a hit would differ from simplify
    for key, value in table.items():
        assert sp.srepr(_simplify.from_srepr(key)) == key
        assert sp.srepr(_simplify.from_srepr(value)) == value


def test_a_hit_does_not_call_simplify(table, monkeypatch):
    monkeypatch.setattr(_simplify, "_table", table)
    monkeypatch.setattr(sp, "simplify", _no_simplify)
    key, value = next(iter(sorted(table.items(), key=lambda kv: len(kv[0]))))
    assert sp.srepr(_simplify._simplify(_simplify.from_srepr(key))) == value


def test_the_catalogue_pseudosphere_comes_from_the_table(monkeypatch):
    # a fresh surface object (the constructors are memoised) through the public path, simplify forbidden
    from curvlib.smooth.catalogue import pseudosphere

    monkeypatch.setattr(_simplify, "_table", _simplify.load_table())
    monkeypatch.setattr(sp, "simplify", _no_simplify)
    S = pseudosphere.__wrapped__()
    assert S.K == -1


def test_a_miss_computes_with_simplify(monkeypatch):
    calls = []

    def counting(expr, *args, **kwargs):
        calls.append(expr)
        return _real_simplify(expr, *args, **kwargs)

    _real_simplify = sp.simplify
    monkeypatch.setattr(_simplify, "_table", {})
    monkeypatch.setattr(sp, "simplify", counting)
    u = sp.Symbol("u", real=True)
    assert _simplify.tidy(sp.sin(u) ** 2 + sp.cos(u) ** 2 + u) == u + 1
    assert len(calls) == 1


def test_another_sympy_version_is_ignored(tmp_path):
    u = sp.Symbol("u", real=True)
    entry = {sp.srepr(sp.sin(u) ** 2 + sp.cos(u) ** 2): sp.srepr(sp.Integer(7))}
    f = tmp_path / "t.json"
    f.write_text(json.dumps({"sympy": "0.0", "entries": entry}), encoding="utf-8")
    assert _simplify.load_table(f) == {}
    assert _simplify.load_table(f, version="0.0") == entry
    assert _simplify.load_table(tmp_path / "missing.json") == {}


@pytest.mark.slow  # recomputes every entry with sympy.simplify: the whole cost the table saves (minutes)
def test_every_entry_equals_a_fresh_simplify(table):
    for key, value in table.items():
        assert sp.srepr(sp.simplify(_simplify.from_srepr(key))) == value, key
