"""Shared machinery of the exercise checkers (private).

Test meshes, the shortcut guard (curvlib's own functions are switched off
while a student's function runs), running a student function with helpful
errors, and comparing its output with the oracle while naming the likely
mistake.
"""

import contextlib
import functools
import os
import traceback
import types

import numpy as np

import curvlib


class CheckFailed(AssertionError):
    """A checker's verdict: an AssertionError whose message is the whole diagnosis.

    In IPython and Jupyter (``_render_traceback_``) it shows as its message
    alone, without the checker's frames, whose source lines would show the
    oracle; when the student's own function raised, the frames of the
    student's code come first, then the diagnosis. Elsewhere it is an
    ordinary AssertionError.

    >>> err = CheckFailed("check_x: wrong")
    >>> err._render_traceback_()
    ['AssertionError: check_x: wrong']
    """

    def _render_traceback_(self):
        lines = []
        cause = self.__cause__
        if cause is not None and cause.__traceback__ is not None:
            here = os.path.dirname(os.path.abspath(__file__))
            frames = [f for f in traceback.extract_tb(cause.__traceback__)
                      if not os.path.abspath(f.filename).startswith(here + os.sep)]
            if frames:
                lines.append("Traceback of your function (most recent call last):")
                lines.extend(s.rstrip("\n") for s in traceback.format_list(frames))
                lines.extend(s.rstrip("\n") for s in traceback.format_exception_only(type(cause), cause))
                lines.append("")
        first, *rest = str(self).splitlines() or [""]
        return lines + [f"AssertionError: {first}"] + rest


class _Mesh(types.SimpleNamespace):
    """A named test mesh: ``name, V, F, boundary`` (bool mask of boundary vertices)."""


@functools.lru_cache(maxsize=None)
def _meshes():
    rng = np.random.default_rng(20240905)
    sphere = curvlib.shapes.icosphere(2, radius=1.5)
    torus = curvlib.shapes.torus(R=1.0, r=0.4, n_major=24)
    Vt = torus.V + 0.01 * rng.standard_normal(torus.V.shape)
    cap = curvlib.shapes.spherical_cap(level=3, radius=1.0, angle=1.0)
    h = curvlib.edge_lengths(cap.V, cap.F).mean()
    Vc = cap.V + 0.3 * h * rng.standard_normal(cap.V.shape)
    Vc /= np.linalg.norm(Vc, axis=1, keepdims=True)          # shaken within the sphere: obtuse triangles
    out = []
    for name, V, F in [("icosphere of radius 1.5 (closed)", sphere.V, sphere.F),
                       ("shaken torus (closed, with saddle vertices)", Vt, torus.F),
                       ("shaken spherical cap (with boundary and obtuse triangles)", Vc, cap.F)]:
        V, F = np.array(V, dtype=np.float64), np.array(F, dtype=np.int64)
        for a in (V, F):
            a.setflags(write=False)
        out.append(_Mesh(name=name, V=V, F=F, boundary=curvlib.boundary_vertices(F, len(V))))
    return tuple(out)


def _sentinel(*args, **kwargs):
    raise RuntimeError("this curvlib function is switched off while a curvlib.exercises checker runs")


def _resolve(item):
    """``(function, label)`` of a forbidden item: a name in curvlib or a (private) function object."""
    if isinstance(item, str):
        return getattr(curvlib, item), f"curvlib.{item}"
    return item, f"{item.__module__}.{item.__name__}"


class _Switch:
    """The curvlib functions switched off during one check: code object -> name."""

    def __init__(self, names):
        self.names = tuple(names)
        self.codes = {}
        self.saved = []

    def __enter__(self):
        for item in self.names:
            fn, name = _resolve(item)
            code = _sentinel.__code__.replace(co_name=fn.__name__)
            self.codes[code] = name
            self.saved.append((fn, fn.__code__, fn.__defaults__, fn.__kwdefaults__))
            fn.__defaults__, fn.__kwdefaults__ = None, None
            fn.__code__ = code
        return self

    def __exit__(self, *exc):
        for fn, code, defaults, kwdefaults in self.saved:
            fn.__code__, fn.__defaults__, fn.__kwdefaults__ = code, defaults, kwdefaults
        return False

    def hit(self, err):
        """The name of a switched-off function in the traceback of `err` (or its causes), or None."""
        seen = set()
        while err is not None and id(err) not in seen:
            seen.add(id(err))
            tb = err.__traceback__
            while tb is not None:
                name = self.codes.get(tb.tb_frame.f_code)
                if name:
                    return name
                tb = tb.tb_next
            err = err.__cause__ or err.__context__
        return None


def _all_names(code):
    names = set(code.co_names)
    for c in code.co_consts:
        if isinstance(c, types.CodeType):
            names |= _all_names(c)
    return names


def _static_shortcut(fn, forbidden):
    """A forbidden curvlib function that `fn` refers to by its globals or closure, or None."""
    code = getattr(fn, "__code__", None)
    if code is None:
        return None
    names = _all_names(code)
    scope = dict(getattr(fn, "__globals__", {}))
    for var, cell in zip(code.co_freevars, getattr(fn, "__closure__", None) or ()):
        with contextlib.suppress(ValueError):
            scope[var] = cell.cell_contents
    originals = dict(_resolve(item) for item in forbidden)
    by_id = {id(fn): label for fn, label in originals.items()}
    for name in names:
        obj = scope.get(name)
        if id(obj) in by_id:
            return by_id[id(obj)]
        if isinstance(obj, types.ModuleType) and obj.__name__.split(".")[0] == "curvlib":
            for fn, label in originals.items():
                if fn.__name__ in names:
                    return label
    return None


def _shortcut_message(check, name):
    return (f"{check}: your function calls {name}, which does this exercise's work (the checker compares "
            f"against curvlib, so calling it proves nothing). Implement it from scratch; the stub's docstring "
            f"lists the curvlib helpers you may use.")


def _run(check, fn, forbidden, mesh, *args):
    """Call ``fn(mesh.V.copy(), mesh.F.copy(), *args)`` with `forbidden` switched off; helpful errors."""
    name = _static_shortcut(fn, forbidden)
    if name:
        raise CheckFailed(_shortcut_message(check, name))
    with _Switch(forbidden) as switch:
        try:
            out = fn(mesh.V.copy(), mesh.F.copy(), *args)
        except NotImplementedError:
            raise CheckFailed(f"{check}: not implemented yet (the stub raises NotImplementedError); "
                              "write the body of the function and check again") from None
        except Exception as err:
            name = switch.hit(err)
            if name:
                raise CheckFailed(_shortcut_message(check, name)) from None
            raise CheckFailed(f"{check}: your function raised {type(err).__name__}: {err} "
                              f"on the mesh '{mesh.name}' ({len(mesh.V)} vertices, {len(mesh.F)} faces)") from err
    if out is None:
        raise CheckFailed(f"{check}: your function returned None on the mesh '{mesh.name}': it must return "
                          "its result (is the `return` statement missing, or does it only print?)")
    return out


def _as_array(check, got, shape, what, mesh):
    try:
        got = np.asarray(got, dtype=np.float64)
    except (TypeError, ValueError) as err:
        raise CheckFailed(f"{check}: {what} must be a float array of shape {shape}; "
                             f"on the mesh '{mesh.name}' got {type(got).__name__} ({err})") from None
    if got.shape != shape:
        hint = ""
        if got.size == np.prod(shape) and got.ndim == len(shape) and sorted(got.shape) == sorted(shape):
            hint = " (transposed?)"
        raise CheckFailed(f"{check}: {what} must have shape {shape}; on the mesh '{mesh.name}' got "
                             f"{got.shape}{hint}")
    return got


def _plural(where):
    return "vertices" if where == "vertex" else where + "s"


def _close(a, b, tol, scale):
    with np.errstate(invalid="ignore"):
        return bool(np.all(np.abs(a - b) <= tol * scale))


def _compare(check, got, expected, mesh, *, what, where="vertex", tol=1e-8, variants=(), boundary_hint=None,
             extra_hints=()):
    """Raise an AssertionError naming the worst entry and the likely cause unless `got` matches `expected`.

    `variants` is a sequence of ``(hint, make)`` where ``make()`` returns what
    a known mistake produces; the first that matches `got` is reported.
    """
    scale = max(float(np.nanmax(np.abs(expected))), 1e-300)
    bad_nan = ~np.isfinite(got)
    err = np.where(bad_nan, np.inf, np.abs(got - expected))
    rows = err.reshape(len(err), -1).max(axis=1)
    bad = rows > tol * scale
    if not bad.any():
        return
    i = int(np.argmax(rows))
    e_i, g_i = expected[i], got[i]
    fmt = (lambda x: np.array2string(np.asarray(x), precision=6)) if np.ndim(e_i) else (lambda x: f"{float(x):.8g}")
    lines = [f"{check}: wrong {what} on the mesh '{mesh.name}' at {where} {i}: expected {fmt(e_i)}, got {fmt(g_i)} "
             f"({int(bad.sum())} of {len(bad)} {_plural(where)} differ by more than {tol:g} x max|expected| = {tol * scale:.3g})."]
    hints = []
    if bad_nan.any():
        hints.append(f"{int(bad_nan.reshape(len(err), -1).any(axis=1).sum())} {_plural(where)} are NaN or infinite"
                     + (" -- at boundary vertices, which should get a finite value"
                        if where == "vertex" and bad_nan.reshape(len(err), -1).any(axis=1)[~mesh.boundary].sum() == 0
                        else ""))
    for hint, make in variants:
        with np.errstate(all="ignore"):
            wrong = np.asarray(make(), dtype=np.float64)
        if wrong.shape == got.shape and _close(got, wrong, max(tol, 1e-6), scale):
            hints.append(hint)
            break
    if not hints and boundary_hint and where == "vertex" and mesh.boundary.any() and not bad[~mesh.boundary].any():
        hints.append(boundary_hint)
    if not hints:
        hints.extend(extra_hints)
    if hints:
        lines.append("Likely cause: " + "; ".join(hints))
    raise CheckFailed("\n".join(lines))
