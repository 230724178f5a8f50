"""The student edition gives no programming exercise away.

Every function defined in a code cell of a student-edition page (the sources
scripts/student_edition.py writes, without an HTML build), and every function
defined in a docstring example of curvlib.exercises (the API page shows them),
is handed to every exercise checker whose call it fits: ``fn(V, F)`` for the
angle defect, mean curvature and Taubin checkers, ``fn(V, F, N)`` and
``fn(V, F, dt)`` for the face form and flow-step checkers (unless, on an
icosahedron, it already fails to return the exercise's kind of result: an
array of the right shape, or the pair for Taubin). A helper for one face (``f(P, Nv)`` with the corners
and their normals, ``f(V, F, k)`` or ``f(V, F, N, k)`` for face k, returning a 2x2 form alone or first in
a tuple) is also handed, looped over the faces, to the face form checker. Each one must fail, and must still fail after the one or two small repairs that turn a
near miss into a solution (a sign, a factor 2, degrees to radians, 0 at the
boundary, 2 pi minus the result, reversed faces, the time step, positions
from a displacement). The controls run the same machinery on the full
edition's exercises page, whose reference solutions pass: the test can fail.
"""

import ast
import doctest
import importlib
import importlib.util
import inspect
import itertools
import pathlib
import pkgutil
import re
import signal

import numpy as np
import pytest

import curvlib
import curvlib.exercises as ex

ROOT = pathlib.Path(__file__).resolve().parents[1]
spec = importlib.util.spec_from_file_location("student_edition", ROOT / "scripts" / "student_edition.py")
student_edition = importlib.util.module_from_spec(spec)
spec.loader.exec_module(student_edition)

CODE_CELL = re.compile(r"^(`{3,})\{code-cell\}[^\n]*\n(.*?)^\1[ \t]*$", re.M | re.S)
# seconds per checker call: the reference solutions take well under 1 s on the checkers' meshes (a few
# hundred vertices); a function still running after TIMEOUT fails, as it would for a student waiting on it
TIMEOUT = 15


def _boundary(V, F):
    return curvlib.boundary_vertices(np.asarray(F), len(V))


def _each(out, op):
    """`op` applied to an array, or to each array of a returned pair."""
    if isinstance(out, (tuple, list)):
        return type(out)(op(np.asarray(o, dtype=float)) for o in out)
    return op(np.asarray(out, dtype=float))


def _negate(out):
    if isinstance(out, (tuple, list)) and len(out) == 2:   # a sign flip also swaps kmin and kmax
        return (-np.asarray(out[1], dtype=float), -np.asarray(out[0], dtype=float))
    return _each(out, np.negative)


# repairs: (name, wrap) with wrap(fn) -> fn'; "args" repairs change the input, the others the output
def _out(op):
    return lambda fn: (lambda *args: op(fn(*args), *args))


IDENTITY = ("as it is", lambda fn: fn)
COMMON = [
    ("sign flipped", _out(lambda out, *_: _negate(out))),
    ("times 2", _out(lambda out, *_: _each(out, lambda a: 2 * a))),
    ("divided by 2", _out(lambda out, *_: _each(out, lambda a: a / 2))),
]
VERTEX = [
    ("faces reversed", lambda fn: (lambda V, F, *rest: fn(V, np.ascontiguousarray(F[:, ::-1]), *rest))),
    ("0 at the boundary", _out(lambda out, V, F, *_: _each(out, lambda a: np.where(_boundary(V, F), 0.0, a)))),
]
REPAIRS = {
    "check_angle_defect": COMMON + VERTEX + [
        ("degrees to radians", _out(lambda out, *_: _each(out, np.radians))),
        ("2 pi minus it", _out(lambda out, *_: _each(out, lambda a: 2 * np.pi - a))),
    ],
    "check_mean_curvature": COMMON + VERTEX,
    "check_taubin_tensor": COMMON + VERTEX + [
        ("kmin and kmax swapped", _out(lambda out, *_: tuple(out)[::-1] if isinstance(out, (tuple, list)) else out)),
    ],
    "check_face_second_fundamental_form": COMMON + [
        ("frame (B, T)", _out(lambda out, *_: _each(out, lambda a: a[..., ::-1, ::-1]))),
    ],
    "check_implicit_flow_step": [
        ("2 dt", lambda fn: (lambda V, F, dt: fn(V, F, 2 * dt))),
        ("dt / 2", lambda fn: (lambda V, F, dt: fn(V, F, dt / 2))),
        ("-dt", lambda fn: (lambda V, F, dt: fn(V, F, -dt))),
        ("positions from the displacement", _out(lambda out, V, *_: V + np.asarray(out, dtype=float))),
    ],
}
ARITY = {"check_angle_defect": 2, "check_mean_curvature": 2, "check_taubin_tensor": 2,
         "check_face_second_fundamental_form": 3, "check_implicit_flow_step": 3}
PAIRED = {"check_angle_defect"}   # two repairs at once (e.g. radians *and* 0 at the boundary)


class _Timeout(BaseException):
    pass


def _alarm(signum, frame):
    raise _Timeout


def _call(f, *args):
    """f(*args) with a time limit; _Timeout if it runs out."""
    old = signal.signal(signal.SIGALRM, _alarm)
    signal.setitimer(signal.ITIMER_REAL, TIMEOUT)
    try:
        return f(*args)
    finally:
        signal.setitimer(signal.ITIMER_REAL, 0)
        signal.signal(signal.SIGALRM, old)


def _code(cell):
    """The Python source of a code cell's body: options dropped, IPython magics commented out."""
    lines = cell.splitlines()
    if lines and lines[0].strip() == "---":
        end = next(i for i in range(1, len(lines)) if lines[i].strip() == "---")
        lines = lines[end + 1:]
    while lines and lines[0].startswith(":"):
        lines = lines[1:]
    return "\n".join("# " + line if line.lstrip().startswith(("%", "!")) else line for line in lines)


def code_cells(text):
    return [_code(m.group(2)) for m in CODE_CELL.finditer(text)]


def _define(node, ns):
    """Execute one def (or evaluate one lambda) in `ns`; its function, or None if it cannot be defined."""
    for attempt in range(3):
        try:
            if isinstance(node, ast.Lambda):
                return eval(compile(ast.fix_missing_locations(ast.Expression(node)), "<lambda>", "eval"), ns)
            exec(compile(ast.fix_missing_locations(ast.Module([node], [])), node.name, "exec"), ns)
            return ns[node.name]
        except Exception:
            if attempt == 0 and not isinstance(node, ast.Lambda):    # a decorator from elsewhere on the page
                node = ast.FunctionDef(**{**{f: getattr(node, f) for f in node._fields}, "decorator_list": []})
            else:                 # a default value that is page data: None instead
                args = node.args
                args.defaults = [ast.Constant(None) for _ in args.defaults]
                args.kw_defaults = [None if d is None else ast.Constant(None) for d in args.kw_defaults]
    return None


def functions(sources, where):
    """[(label, function)] for every def and lambda in `sources`, defined with their imports.

    The imports of all the code run first; then the top-level defs, all in one
    namespace (so that they can call each other); nested defs and lambdas get a
    copy of it. A function that needs page data it cannot see fails when
    called, as it would for a student who copied it alone.
    """
    trees = [ast.parse(src) for src in sources]
    ns = {"__name__": "giveaway_" + re.sub(r"\W", "_", where)}
    for tree in trees:
        for node in ast.walk(tree):
            if isinstance(node, (ast.Import, ast.ImportFrom)):
                try:
                    exec(compile(ast.Module([node], []), where, "exec"), ns)
                except Exception:   # an optional package: the functions that need it fail
                    pass
    top = [node for tree in trees for node in tree.body if isinstance(node, ast.FunctionDef)]
    seen = {id(node) for node in top}
    others = [node for tree in trees for node in ast.walk(tree)
              if isinstance(node, (ast.FunctionDef, ast.Lambda)) and id(node) not in seen]
    found = []
    for node in top:
        fn = _define(node, ns)
        if fn is not None:
            found.append((f"{where}: def {node.name}", fn))
    for node in others:
        fn = _define(node, dict(ns))
        if fn is not None:
            name = getattr(node, "name", f"lambda (line {node.lineno})")
            found.append((f"{where}: {name}", fn))
    return found


def _fits(fn, n):
    try:
        inspect.signature(fn).bind(*range(n))
        return True
    except (TypeError, ValueError):
        return False


def _passes(check, fn):
    """Whether `check` accepts `fn` (returns normally); its AssertionError, or any error or time-out, is a failure."""
    try:
        _call(check, fn)
        return True
    except (Exception, _Timeout):
        return False


@pytest.fixture(scope="module")
def sample():
    """The icosahedron (12 vertices): the probe of what a function returns."""
    m = curvlib.shapes.icosphere(0)
    return m.V.copy(), m.F.copy()


def _shaped(fn, name, sample):
    """Whether fn, on the small closed mesh, returns what the exercise returns, without an error."""
    V, F = sample
    third = {"check_face_second_fundamental_form": curvlib.vertex_normals(V, F, "max"),
             "check_implicit_flow_step": 1e-3}.get(name)
    try:
        out = _call(fn, V, F, *(() if third is None else (third,)))
        if name == "check_taubin_tensor":
            return isinstance(out, (tuple, list)) and len(out) == 2 and all(np.shape(o) == (len(V),) for o in out)
        shape = {"check_face_second_fundamental_form": (len(F), 2, 2), "check_implicit_flow_step": V.shape}
        return np.shape(out) == shape.get(name, (len(V),))
    except (Exception, _Timeout):
        return False


def giveaways(found, sample, checkers=ARITY):
    """[(label, checker, repair)] for every function that passes a checker as it is or after repairs."""
    hits = []
    for (label, fn), (name, arity) in itertools.product(found, checkers.items()):
        if not _fits(fn, arity):
            continue
        # a function that cannot return the exercise's kind of result on the icosahedron fails the
        # checker's first test (the shape of the result on its first, closed mesh): no need to run it,
        # which matters for page functions that grow slow on big input (a linear program per call)
        if not _shaped(fn, name, sample):
            continue
        check = getattr(ex, name)
        if _passes(check, fn):
            hits.append((label, name, IDENTITY[0]))
            continue
        repairs = REPAIRS[name]
        tries = [(r,) for r in repairs]
        if name in PAIRED:
            tries += list(itertools.combinations(repairs, 2))
        for combo in tries:
            g = fn
            for _, wrap in combo:
                g = wrap(g)
            if _passes(check, g):
                hits.append((label, name, " + ".join(r for r, _ in combo)))
                break
    return hits


# a helper for one face (the exercise's work for one triangle) gives the exercise away once looped over
# the faces: the ways such a helper is called, by the arity it must take, and the call for face k
PER_FACE = {
    "corners and their normals": (2, lambda f, V, F, N, k: f(V[F[k]], N[F[k]])),
    "mesh and face index": (3, lambda f, V, F, N, k: f(V, F, k)),
    "mesh, normals and face index": (4, lambda f, V, F, N, k: f(V, F, N, k)),
}


def _face_matrix(out):
    """The 2x2 form a per-face helper returns, alone or first in a tuple; ValueError otherwise."""
    if isinstance(out, (tuple, list)) and len(out) > 0:
        out = out[0]
    out = np.asarray(out, dtype=float)
    if out.shape != (2, 2):
        raise ValueError(f"a per-face helper returned shape {out.shape}, not (2, 2)")
    return out


def _looped(fn, call):
    def face_second_fundamental_form(V, F, N):
        return np.stack([_face_matrix(call(fn, V, F, N, k)) for k in range(len(F))])
    return face_second_fundamental_form


def looped_over_faces(found):
    """[(label, fn(V, F, N))]: every function that fits a per-face call, in a loop over the faces."""
    return [(f"{label} looped over the faces ({style})", _looped(fn, call))
            for label, fn in found for style, (arity, call) in PER_FACE.items() if _fits(fn, arity)]


def all_giveaways(found, sample):
    """giveaways() of the functions as they are, and of the per-face ones in a loop over the faces."""
    face = "check_face_second_fundamental_form"
    return giveaways(found, sample) + giveaways(looped_over_faces(found), sample, {face: ARITY[face]})


def student_pages():
    return sorted(p for p in (ROOT / "book").glob("*.md") if p.stem not in student_edition.INSTRUCTOR_PAGES)


def _page_functions(page, student=True):
    text = page.read_text()
    if student:
        text, _ = student_edition.student_page(text)
    return functions(code_cells(text), page.name)


def _docstring_functions():
    found = []
    names = ["curvlib.exercises"] + [f"curvlib.exercises.{m.name}" for m in pkgutil.iter_modules(ex.__path__)]
    for modname in names:
        module = importlib.import_module(modname)
        for test in doctest.DocTestFinder().find(module, modname):
            if test.examples:
                found += functions(["".join(e.source for e in test.examples)], test.name)
    return found


# --- controls: the machinery finds a solution where there is one --------------------------------

def test_the_full_editions_reference_solutions_pass(sample):
    found = _page_functions(ROOT / "book" / "exercises.md", student=False)
    hits = giveaways(found, sample)
    assert {name for _, name, repair in hits if repair == IDENTITY[0]} == set(ARITY)   # all five solved
    # a near miss is found too: the slip "forgetting the boundary" passes once the boundary is zeroed
    assert ("exercises.md: def defect_everywhere", "check_angle_defect", "0 at the boundary") in hits


def test_the_student_exercises_page_has_its_stubs_and_no_solution():
    found = dict(_page_functions(ROOT / "book" / "exercises.md"))
    assert "exercises.md: def failure" in found    # the page's own helpers are there, so the scan sees its code
    solved = dict(_page_functions(ROOT / "book" / "exercises.md", student=False))
    assert "exercises.md: def angle_defect" in solved and "exercises.md: def angle_defect" not in found


def test_a_flow_step_from_scratch_is_caught(sample):
    src = ("import curvlib, scipy.sparse.linalg as spla\n"
           "def step(V, F, dt):\n"
           "    L, M = curvlib.cotan_laplacian(V, F), curvlib.mass_matrix(V, F)\n"
           "    return spla.spsolve((M - dt * L).tocsc(), M @ V)\n")
    assert giveaways(functions([src], "control"), sample) == [("control: def step", "check_implicit_flow_step",
                                                                "as it is")]


def test_a_face_form_for_one_triangle_is_caught_in_a_loop(sample):
    src = ("import numpy as np\n"
           "def one_face(P, Nv):\n"
           "    nf = np.cross(P[1] - P[0], P[2] - P[0]); nf /= np.linalg.norm(nf)\n"
           "    T = (P[2] - P[1]) / np.linalg.norm(P[2] - P[1]); B = np.cross(nf, T)\n"
           "    e = np.array([P[2] - P[1], P[0] - P[2], P[1] - P[0]])\n"
           "    dn = np.array([Nv[2] - Nv[1], Nv[0] - Nv[2], Nv[1] - Nv[0]])\n"
           "    A = np.r_[np.c_[e @ T, e @ B, 0 * e[:, 0]], np.c_[0 * e[:, 0], e @ T, e @ B]]\n"
           "    (a, b, c), *_ = np.linalg.lstsq(A, np.r_[dn @ T, dn @ B], rcond=None)\n"
           "    return np.array([[a, b], [b, c]]), A\n"
           "def by_index(V, F, N, k):\n"
           "    return one_face(V[F[k]], N[F[k]])[0]\n")
    found = functions([src], "control")
    assert giveaways(found, sample) == []                  # as they are, neither fits a checker's call
    assert sorted(all_giveaways(found, sample)) == [
        ("control: def by_index looped over the faces (mesh, normals and face index)",
         "check_face_second_fundamental_form", "as it is"),
        ("control: def one_face looped over the faces (corners and their normals)",
         "check_face_second_fundamental_form", "as it is")]


# --- the student edition -----------------------------------------------------------------------

@pytest.mark.parametrize("page", student_pages(), ids=lambda p: p.stem)
def test_no_student_page_solves_an_exercise(page, sample):
    hits = all_giveaways(_page_functions(page), sample)
    assert not hits, "functions on the student page that pass a checker:\n" + "\n".join(
        f"  {label} passes {name} ({repair})" for label, name, repair in hits)


def test_no_docstring_example_of_the_exercises_solves_one(sample):
    found = _docstring_functions()
    assert len(found) >= 4   # the checkers' examples define or pass functions: the scan sees them
    hits = all_giveaways(found, sample)
    assert not hits, "functions in curvlib.exercises docstrings that pass a checker:\n" + "\n".join(
        f"  {label} passes {name} ({repair})" for label, name, repair in hits)
