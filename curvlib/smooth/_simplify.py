"""Simplification helpers shared by :mod:`curvlib.smooth` (private).

``sympy.simplify`` dominates the cost of the catalogue surfaces (tens of
seconds for a pseudosphere's K, H and principal curvatures). :func:`tidy`
therefore looks its input up first in a table of earlier ``sympy.simplify``
results shipped with the package (``_tidy_cache.json``, written by
``scripts/tidy_cache.py``): keyed by ``sympy.srepr`` of the input and valid
only for the sympy version that made it. A hit is evaluated back from its
``srepr``, so it is the very expression ``sympy.simplify`` returns; a miss,
or another sympy version, computes as before.
"""

import json
import os
from pathlib import Path

import sympy as sp

__all__ = ["tidy", "sqrt_of", "drop_abs"]


def drop_abs(expr, positive=()):
    """Replace ``Abs(h)`` by ``h`` for every `h` in `positive` (and ``Abs(-h)`` too).

    Examples
    --------
    >>> import sympy as sp
    >>> from curvlib.smooth._simplify import drop_abs
    >>> u = sp.Symbol("u", real=True)
    >>> drop_abs(sp.sqrt(sp.sin(u) ** 2) / 2, [sp.sin(u)])
    sin(u)/2
    """
    expr = sp.sympify(expr)
    if not positive or not expr.has(sp.Abs):
        return expr
    reps = {}
    for h in positive:
        h = sp.sympify(h)
        reps[sp.Abs(h)] = h
        reps[sp.Abs(-h)] = h
        reps[sp.Abs(sp.expand(h))] = h
    return expr.xreplace(reps)


def sqrt_of(expr, positive=()):
    """Square root of a non-negative expression, pulling out squared factors.

    ``sqrt(q**2 * p)`` becomes ``Abs(q) * sqrt(p)``; the absolute value is
    dropped for factors listed in `positive` and for those sympy knows to be
    positive. Correct wherever `expr` is non-negative.

    Examples
    --------
    >>> import sympy as sp
    >>> from curvlib.smooth._simplify import sqrt_of
    >>> R = sp.Symbol("R", positive=True); u = sp.Symbol("u", real=True)
    >>> sqrt_of(R**4 * sp.sin(u)**2, [sp.sin(u)])
    R**2*sin(u)
    """
    expr = sp.factor(sp.cancel(sp.sympify(expr)))
    if expr == 0:
        return sp.Integer(0)
    num, den = sp.fraction(expr)
    out = sp.Integer(1)
    for part, sign in ((num, 1), (den, -1)):
        outside, inside = sp.Integer(1), sp.Integer(1)
        for f in sp.Mul.make_args(part):
            base, e = f.as_base_exp()
            if e.is_Integer and e >= 2:
                outside *= sp.Abs(base) ** (e // 2)
                if e % 2:
                    inside *= base
            else:
                inside *= f
        out *= (outside * sp.sqrt(inside)) ** sign
    return drop_abs(out, positive)


MAX_OPS = 120
"""Expressions with more operations than this are not given to ``sympy.simplify`` (too slow)."""


def tidy(expr, positive=(), max_ops=None):
    """Simplify `expr` (``sympy.simplify``), then drop ``Abs`` of the known-positive factors.

    ``sympy.simplify`` takes seconds to minutes on large expressions, so
    expressions with more than `max_ops` (default :data:`MAX_OPS`)
    operations only get ``factor_terms``: still correct, just not pretty.
    A simplification that brings in functions the input did not have (such
    as ``sin(3t/2)/sin(t/2)`` for ``1 + 2 cos t``, which is 0/0 at
    ``t = 0``) is rejected the same way.

    Examples
    --------
    >>> import sympy as sp
    >>> from curvlib.smooth._simplify import tidy
    >>> u = sp.Symbol("u", real=True)
    >>> tidy(sp.sin(u)**2 + sp.cos(u)**2)
    1
    """
    expr = drop_abs(sp.sympify(expr), positive)
    if expr.is_number or expr.is_Symbol:
        return expr
    if sp.count_ops(expr) > (MAX_OPS if max_ops is None else max_ops):
        return drop_abs(sp.factor_terms(expr), positive)
    out = _simplify(expr)
    if out.atoms(sp.Function) - expr.atoms(sp.Function):
        # e.g. sin(3t/2)/sin(t/2) for 1 + 2 cos(t): new functions may bring removable
        # singularities (0/0 at t = 0) into numeric evaluation; keep the safe form
        out = sp.factor_terms(expr)
    return drop_abs(out, positive)


# --- the shipped table of sympy.simplify results -----------------------------

CACHE_FILE = Path(__file__).with_name("_tidy_cache.json")
"""``{"sympy": version, "entries": {srepr(input): srepr(sympy.simplify(input))}}``."""

RECORD_ENV = "CURVLIB_TIDY_RECORD"
"""If this environment variable names a directory, :func:`tidy` ignores the table, computes every
``sympy.simplify`` and writes them at exit to ``<directory>/<pid>.json`` (the layout of
:data:`CACHE_FILE`); ``scripts/tidy_cache.py`` merges those files into the table."""

_table = None      # srepr -> srepr, loaded on first use ({} for another sympy version)
_recorded = {}     # srepr -> srepr computed in this process (written at exit when recording)
_namespace = None  # the names srepr output uses


def _sympy_namespace():
    global _namespace
    if _namespace is None:
        ns = {}
        exec("from sympy import *", ns)  # noqa: S102 - srepr's output is written for this namespace
        _namespace = ns
    return _namespace


def from_srepr(text):
    """The sympy expression whose ``sympy.srepr`` is `text`.

    Examples
    --------
    >>> import sympy as sp
    >>> from curvlib.smooth._simplify import from_srepr
    >>> R = sp.Symbol("R", positive=True)
    >>> from_srepr(sp.srepr(R**2 / 3)) == R**2 / 3
    True
    """
    return eval(text, _sympy_namespace())  # noqa: S307 - only the package's own table is read


def load_table(path=CACHE_FILE, version=None):
    """The table in `path` as ``{srepr: srepr}``; empty if missing or made by another sympy version.

    Examples
    --------
    >>> from curvlib.smooth._simplify import load_table
    >>> load_table(version="0.0") == {}
    True
    """
    try:
        data = json.loads(Path(path).read_text(encoding="utf-8"))
    except (OSError, ValueError):
        return {}
    if data.get("sympy") != (sp.__version__ if version is None else version):
        return {}
    return dict(data.get("entries", {}))


def _simplify(expr):
    """``sympy.simplify(expr)``, from the shipped table when it has `expr`."""
    global _table
    if _table is None:
        if os.environ.get(RECORD_ENV):
            import atexit

            _table = {}  # recording: every result is computed afresh
            atexit.register(_write_record, os.environ[RECORD_ENV])
        else:
            _table = load_table()
    key = sp.srepr(expr)
    hit = _table.get(key)
    if hit is not None:
        return from_srepr(hit)
    out = sp.simplify(expr)
    if os.environ.get(RECORD_ENV):
        _recorded[key] = sp.srepr(out)
    return out


def _write_record(directory):
    path = Path(directory) / f"{os.getpid()}.json"
    path.write_text(json.dumps({"sympy": sp.__version__, "entries": _recorded}), encoding="utf-8")
