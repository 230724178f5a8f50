"""MyST pages to notebooks that plain JupyterLab and Colab render.

``jupytext`` alone keeps MyST verbatim: ```` ```{exercise} ```` fences show as
code blocks, ``{doc}`` roles stay literal and the book's MathJax macros
(defined only in ``_config.yml``) render red. :func:`page_to_notebook`
turns one page into a notebook of ordinary Markdown and code:

* a hidden first Markdown cell defines the book's macros (``\\newcommand``),
  and the macros are also expanded inside every formula;
* a first code cell imports curvlib or installs it with ``%pip`` from the
  repository address the build was given (``CURVLIB_REPOSITORY_URL``), with a
  clear message when there is none;
* directives become Markdown: exercises (and solutions) as headed cells,
  admonitions and proof-style statements as quotes with a bold title, math
  blocks as ``$$``, includes inlined; unknown ones keep their body only;
* roles become links (``{doc}``, ``{ref}``, ``{prf:ref}``: to the
  neighbouring notebook) or plain text (``{cite:p}`` as author-year,
  ``{glue:text}`` as the value the book computed, when an executed copy of
  the page is available);
* a programming exercise's ``stub(stubs.NAME)`` cell becomes the stub's
  code, editable, followed by a cell that runs its checker and prints the
  diagnosis (so a run-all goes on past an unfinished exercise).

Used by ``scripts/student_edition.py notebooks`` and, for the download
button of every page, by ``curvlib_book.py`` at build time.
"""

import inspect
import json
import os
import pathlib
import re

import nbformat

DIRECTIVE = re.compile(r"^(?P<indent>[ \t]*)(?P<fence>`{3,}|:{3,})\{(?P<name>[A-Za-z0-9_:.-]+)\}[ \t]*(?P<arg>.*?)\s*$")
PLAIN_FENCE = re.compile(r"^[ \t]*(`{3,}|~{3,})")
ROLE = re.compile(r"\{(?P<name>[A-Za-z0-9_:.-]+)\}`(?P<body>[^`]*)`")
TARGET = re.compile(r"^\((?P<label>[A-Za-z0-9_.:-]+)\)=\s*$")
SPLIT = "\x00split\x00"
ADMONITIONS = {"note", "warning", "tip", "important", "caution", "attention", "danger", "error", "hint",
               "seealso", "admonition", "dropdown", "margin", "sidebar", "epigraph", "topic", "card", "tab-item"}
STUB_CELL = re.compile(r"^\s*stub\(\s*stubs\.(?P<name>\w+)\s*\)\s*$")
NAMED = re.compile(r"^(?P<text>.*?)\s*<(?P<target>[^<>]+)>\s*$", re.S)
GLUE_SHIM = '''# glue(): the book's myst_nb.glue puts a value into the page's text; here it shows the value
# (display=True) or nothing. (myst_nb's own glue writes a record JupyterLab cannot show.)
import sys, types
def glue(name, variable, display=True):
    if display:
        from IPython.display import display as show
        show(variable)
try:
    import myst_nb
except ImportError:
    myst_nb = sys.modules["myst_nb"] = types.ModuleType("myst_nb")
myst_nb.glue = glue'''
GLUE_IMPORT = re.compile(r"^(?P<indent>[ \t]*)from myst_nb import glue[ \t]*$", re.M)
PYTHON = {"python", "python3", "ipython", "ipython3", "py"}
CELL_MAGIC = re.compile(r"\A%%(?P<lang>[\w+-]+)[ \t]*\n?")


# --------------------------------------------------------------------------- the whole book


class Book:
    """What the conversion needs to know about the whole book: titles, labels, references, macros."""

    def __init__(self, root):
        import yaml

        self.root = pathlib.Path(root)
        config = yaml.safe_load((self.root / "_config.yml").read_text())
        tex = config.get("sphinx", {}).get("config", {}).get("mathjax3_config", {}).get("tex", {})
        self.macros = {}
        for name, value in (tex.get("macros") or {}).items():
            body, nargs = (value[0], int(value[1])) if isinstance(value, list) else (value, 0)
            self.macros[name] = (body, nargs)
        self.titles, self.labels = {}, {}
        for page in sorted((self.root / "book").glob("*.md")):
            self._index(page)
        self.cites = _bibliography(self.root / "book" / "references.bib")

    def _index(self, page):
        doc = page.stem
        lines = page.read_text().splitlines()
        for i, line in enumerate(lines):
            m = re.match(r"^#\s+(.*)$", line)
            if m and doc not in self.titles:
                self.titles[doc] = m.group(1).strip()
            t = TARGET.match(line)
            if t:
                heading = next((l for l in lines[i + 1:] if l.strip()), "")
                self.labels[t.group("label")] = (doc, re.sub(r"^#+\s*", "", heading).strip())
            d = DIRECTIVE.match(line)
            if d:
                for opt in lines[i + 1:i + 8]:
                    o = re.match(r"^\s*:(label|name):\s*(\S+)", opt)
                    if o:
                        self.labels[o.group(2)] = (doc, _directive_title(d.group("name"), d.group("arg")))
                        break
                    if not re.match(r"^\s*:", opt):
                        break


def _bibliography(path):
    """{key: (surnames, year)} from a BibTeX file (enough for author-year text)."""
    out = {}
    if not path.exists():
        return out
    text = path.read_text()
    for m in re.finditer(r"@\w+\{([^,\s]+),(.*?)\n\}", text, re.S):
        key, body = m.group(1), m.group(2)
        author = re.search(r"author\s*=\s*\{(.*?)\},?\s*\n", body, re.S)
        year = re.search(r"year\s*=\s*\{?(\d{4})", body)
        names = []
        for person in re.split(r"\s+and\s+", author.group(1)) if author else []:
            person = _untex(person.strip())
            names.append(person.split(",")[0].strip() if "," in person else person.split()[-1])
        if len(names) > 2:
            who = f"{names[0]} et al."
        else:
            who = " and ".join(names) or key
        out[key] = (who, year.group(1) if year else "n.d.")
    return out


def _untex(s):
    accents = {'\\"o': "ö", '\\"u': "ü", '\\"a': "ä", "\\'e": "é", "\\`e": "è", "\\'a": "á", "\\~n": "ñ",
               "\\c{c}": "ç", "\\'o": "ó", "\\'i": "í"}
    s = re.sub(r"\{\\([\"'`~])\{?(\w)\}?\}", lambda m: accents.get(f"\\{m.group(1)}{m.group(2)}", m.group(2)), s)
    for k, v in accents.items():
        s = s.replace(k, v)
    return s.replace("{", "").replace("}", "")


def _directive_title(name, arg):
    kind = name.split(":")[-1].replace("-start", "")
    word = {"exercise": "Exercise", "solution": "Solution", "definition": "Definition",
            "proposition": "Proposition", "theorem": "Theorem", "lemma": "Lemma", "corollary": "Corollary",
            "proof": "Proof", "figure": "Figure", "math": "Equation"}.get(kind, kind.capitalize())
    arg = arg.strip()
    if not arg:
        return word
    if kind == "exercise" and arg.lower().startswith("programming:"):
        return "Programming exercise: " + arg.split(":", 1)[1].strip()
    if kind == "exercise" and re.match(r"^\d", arg):
        return f"{word} {arg}"
    if kind in ("exercise", "admonition"):
        return arg if kind == "admonition" else f"{word}: {arg}"
    return f"{word} ({arg})"


# --------------------------------------------------------------------------- one page


def reference_solutions(nb):
    """{exercise: code} of an instructor notebook's solutions: the code cells between an exercise's check
    cell and the next heading or exercise (what pasting the solutions into the student stubs uses)."""
    solutions, current = {}, None
    for cell in nb.cells:
        tags = cell.metadata.get("tags", [])
        if "curvlib-exercise" in tags:
            current = None
        elif "curvlib-check" in tags:
            current = cell.metadata["curvlib"]["exercise"]
            solutions[current] = []
        elif cell.cell_type == "markdown" and cell.source.lstrip().startswith(("### ", "## ", '<a id="ex-')):
            current = None
        elif cell.cell_type == "code" and current:
            solutions[current].append(cell.source)
    return {name: "\n\n".join(code) for name, code in solutions.items()}


def page_to_notebook(path, book, *, repository_url=None, executed=None):
    """The notebook of one MyST page (see the module docstring); returns an nbformat notebook.

    `executed` is an optional executed notebook of the same page (see
    :func:`executed_copy`) whose glued values replace ``{glue:text}`` roles.
    """
    import jupytext

    path = pathlib.Path(path)
    source = jupytext.read(path)
    glued = _glued_values(executed) if executed is not None else {}
    converter = _Converter(book, path, glued)
    cells = [_macros_cell(book), _setup_cell(repository_url)]
    text_format = source.metadata.get("jupytext", {}).get("text_representation", {}).get("format_name")
    main_language = source.metadata.get("jupytext", {}).get("main_language", "python")
    for cell in source.cells:
        if cell.cell_type == "code" and text_format != "myst":
            # a page the book does not execute (plain Markdown): jupytext made its fences code cells, but
            # they are examples. Python ones stay runnable; others (```bash: `make book`) stay fenced Markdown
            fence = _example_fence(cell.source, main_language)
            if fence and cells[-1].cell_type == "markdown" and "curvlib-macros" not in cells[-1].metadata.get("tags", []):
                cells[-1].source += "\n\n" + fence   # with the text it follows, as on the page
                continue
            if fence:
                cells.append(nbformat.v4.new_markdown_cell(fence))
                continue
        if cell.cell_type == "markdown":
            text = converter.markdown(cell.source)
            for part in text.split(SPLIT):
                part = part.strip("\n")
                if part.strip():
                    cells.append(nbformat.v4.new_markdown_cell(part))
        elif cell.cell_type == "code":
            m = STUB_CELL.match(cell.source)
            if m:
                cells += _exercise_cells(m.group("name"))
                continue
            new = nbformat.v4.new_code_cell(GLUE_IMPORT.sub(
                r"\g<indent># glue(): defined by the setup cell at the top (shows the value, or nothing)", cell.source))
            tags = cell.metadata.get("tags")
            if tags:
                new.metadata["tags"] = list(tags)
            cells.append(new)
        else:
            cells.append(cell)
    nb = nbformat.v4.new_notebook(cells=cells)
    nb.metadata["kernelspec"] = {"display_name": "Python 3", "language": "python", "name": "python3"}
    nb.metadata["language_info"] = {"name": "python"}
    for i, cell in enumerate(nb.cells):  # stable ids (nbformat 4.5)
        cell["id"] = f"{path.stem[:40]}-{i}"
    return nb


def _example_fence(code, main_language):
    """The Markdown code block of a non-Python example jupytext read as a code cell, or None for Python."""
    import jupytext.languages

    languages = getattr(jupytext.languages, "_JUPYTER_LANGUAGES_LOWER_AND_UPPER", {"bash", "sh", "R", "html"})
    magic = CELL_MAGIC.match(code)
    if magic and magic.group("lang") in languages:  # jupytext's mark of a fence in another language
        lang, body = magic.group("lang"), code[magic.end():]
    else:  # no mark (or %%time and the like): the page's main language
        lang, body = main_language, code
    if lang.lower() in PYTHON:
        return None
    ticks = "`" * max(3, 1 + max((len(t) for t in re.findall(r"`+", body)), default=0))
    return f"{ticks}{lang}\n{body.rstrip()}\n{ticks}"


def _macros_cell(book):
    defs = "".join(
        f"\\newcommand{{\\{name}}}[{nargs}]{{{body}}}" if nargs else f"\\newcommand{{\\{name}}}{{{body}}}"
        for name, (body, nargs) in book.macros.items())
    cell = nbformat.v4.new_markdown_cell(f"${defs}$" if defs else "")
    cell.metadata["jupyter"] = {"source_hidden": True}
    cell.metadata["tags"] = ["curvlib-macros", "remove-cell"]
    return cell


def _setup_cell(repository_url):
    url = (repository_url or "").strip().rstrip("/")
    spec = f"curvlib[smooth,plot] @ git+{url}" if url else ""
    code = f'''# Setup: this notebook uses curvlib. Where it is installed (the book's environment, Binder, a
# checkout after `pip install -e .`) nothing happens; elsewhere (Colab, a bare Jupyter) it is
# installed from the project's repository.
import importlib.util
CURVLIB_PIP = {spec!r}
if importlib.util.find_spec("curvlib") is None:
    if not CURVLIB_PIP:
        raise ModuleNotFoundError(
            "curvlib is not installed here, and these notebooks were built without a repository address "
            "(CURVLIB_REPOSITORY_URL) to install it from. Install curvlib (in a checkout: pip install -e .) "
            "or set CURVLIB_PIP above to a pip requirement for it, then run this cell again.")
    get_ipython().run_line_magic("pip", f"install --quiet {{CURVLIB_PIP!r}}")
    importlib.invalidate_caches()
{GLUE_SHIM}
import curvlib
print("curvlib", getattr(curvlib, "__version__", ""), "is ready")'''
    cell = nbformat.v4.new_code_cell(code)
    cell.metadata["tags"] = ["curvlib-setup"]
    return cell


def _exercise_cells(name):
    import curvlib.exercises.stubs as stubs

    fn = getattr(stubs, name)
    checker = re.search(r"curvlib\.exercises\.(check_\w+)", fn.__doc__ or "")
    code = ("# Your answer: write the body of this function (keep its name and signature),\n"
            "# then run the next cell to check it.\nimport numpy as np\nimport curvlib\n\n\n"
            + inspect.getsource(fn).rstrip() + "\n")
    stub = nbformat.v4.new_code_cell(code)
    stub.metadata["tags"] = ["curvlib-exercise"]
    stub.metadata["curvlib"] = {"exercise": name, "checker": checker.group(1) if checker else None}
    cells = [stub]
    if checker:
        check = checker.group(1)
        body = (f"# Check your {name}: prints the checker's diagnosis, or that it passes.\n"
                "import curvlib.exercises\ntry:\n"
                f"    curvlib.exercises.{check}({name})\n"
                "except AssertionError as err:\n    print(err)\nelse:\n"
                f"    print('{check}: passed')")
        cell = nbformat.v4.new_code_cell(body)
        cell.metadata["tags"] = ["curvlib-check"]
        cell.metadata["curvlib"] = {"exercise": name, "checker": check}
        cells.append(cell)
    return cells


def _glued_values(nb):
    """{key: {mimetype: text}} of the glued outputs of an executed notebook (myst-nb's "scrapbook" metadata)."""
    values = {}
    for cell in nb.get("cells", []):
        for out in cell.get("outputs", []):
            key = out.get("metadata", {}).get("scrapbook", {}).get("name")
            data = {mime.removeprefix("application/papermill.record/"): "".join(v) if isinstance(v, list) else v
                    for mime, v in out.get("data", {}).items() if isinstance(v, (str, list))}
            if key and data:
                values[key] = data
    return values


class _Converter:
    def __init__(self, book, path, glued):
        self.book, self.path, self.glued = book, path, glued

    # ---- blocks
    def markdown(self, text):
        out = self._blocks(text.splitlines())
        return "\n".join(out)

    def _blocks(self, lines):
        out, i = [], 0
        while i < len(lines):
            line = lines[i]
            plain = PLAIN_FENCE.match(line)
            d = DIRECTIVE.match(line)
            if plain and not d:  # an ordinary code block: copied as it is
                fence = plain.group(1)
                j = i + 1
                while j < len(lines) and not lines[j].strip().startswith(fence):
                    j += 1
                out += lines[i:j + 1]
                i = j + 1
                continue
            if d:
                fence = d.group("fence")
                j, depth = i + 1, 0
                while j < len(lines):
                    s = lines[j].strip()
                    if s == fence and depth == 0:
                        break
                    inner = DIRECTIVE.match(lines[j])
                    if inner and inner.group("fence") == fence:
                        depth += 1
                    elif s == fence:
                        depth -= 1
                    j += 1
                body, options = self._options(lines[i + 1:j])
                out += self._directive(d.group("name"), d.group("arg"), options, body)
                i = j + 1
                continue
            t = TARGET.match(line)
            if t:
                out.append(f'<a id="{t.group("label")}"></a>')
                i += 1
                continue
            if re.match(r"^%(?!%)", line):  # a MyST comment
                i += 1
                continue
            out.append(self._inline(re.sub(r"^(\$\$.*)\$\$\s*\([A-Za-z0-9_.:-]+\)\s*$", r"\1$$", line)))
            i += 1
        return out

    @staticmethod
    def _options(lines):
        options, k = {}, 0
        if lines and lines[0].strip() == "---":  # YAML block of options
            end = next((n for n in range(1, len(lines)) if lines[n].strip() == "---"), None)
            if end is not None:
                for l in lines[1:end]:
                    if ":" in l:
                        key, _, value = l.partition(":")
                        options[key.strip()] = value.strip()
                return lines[end + 1:], options
        while k < len(lines) and re.match(r"^\s*:[\w-]+:", lines[k]):
            key, _, value = lines[k].strip()[1:].partition(":")
            options[key] = value.strip()
            k += 1
        return lines[k:], options

    def _directive(self, name, arg, options, body):
        if name.split(":")[0] == "glue":  # before the kind: {glue:math} is no {math}, {glue:figure} no {figure}
            return self._glue_block(name, arg.strip())
        kind = name.split(":")[-1]
        label = options.get("label") or options.get("name")
        anchor = [f'<a id="{label}"></a>'] if label else []
        inner = self._blocks(body)
        if kind in ("exercise", "exercise-start"):
            title = self._inline(_directive_title("exercise", arg))
            return [SPLIT] + anchor + [f"### {title}", ""] + inner + ([SPLIT] if kind == "exercise" else [])
        if kind == "exercise-end":
            return [SPLIT]
        if kind in ("solution", "solution-start"):
            return [SPLIT, "#### Solution", ""] + inner + ([SPLIT] if kind == "solution" else [])
        if kind == "solution-end":
            return [SPLIT]
        if kind in ("math",):
            return anchor + ["$$"] + [self._math(l) for l in body] + ["$$"]
        if kind in ("code-block", "code", "sourcecode"):
            return ["```" + arg] + body + ["```"]
        if kind in ("figure", "image"):
            caption = " ".join(l.strip() for l in inner if l.strip())
            return anchor + [f"![{options.get('alt', caption) or 'figure'}]({arg})"] + ([f"*{caption}*"] if caption else [])
        if kind == "include":
            return self._include(arg, options)
        if kind in ("toctree", "tableofcontents", "curvlib-api"):
            what = {"curvlib-api": "The reference of every curvlib function is on the book's API page."}
            return [f"*{what.get(kind, 'The contents of the book are listed in its table of contents.')}*"]
        if kind == "bibliography":
            keys = sorted(self.book.cites)
            return [f"- {self.book.cites[k][0]} ({self.book.cites[k][1]})" for k in keys]
        if kind == "raw":
            return body if arg.strip() == "html" else []
        if kind in ("definition", "proposition", "theorem", "lemma", "corollary", "proof", "remark", "example",
                    "algorithm", "conjecture", "axiom", "criterion", "observation", "property", "assumption"):
            title = self._inline(_directive_title(kind, arg))
            lead = "*Proof.*" if kind == "proof" else f"**{title}.**"
            return anchor + _quote([lead, ""] + inner + (["", "∎"] if kind == "proof" else []))
        # admonitions and anything else: a quote with a bold title
        if kind == "admonition" or kind in ADMONITIONS:
            title = self._inline(arg.strip()) if (arg.strip() and kind in ("admonition", "dropdown", "card",
                                                                              "tab-item", "topic", "sidebar"))\
                else kind.capitalize()
        else:
            title = self._inline(arg.strip()) if arg.strip() else ""
        return anchor + _quote(([f"**{title}**", ""] if title else []) + inner)

    def _glue_block(self, name, key):
        """{glue}, {glue:math}, {glue:figure}: the value the book computed, or a plain note where it is missing."""
        data = self.glued.get(key, {})
        latex = data.get("text/latex", "").strip()
        if name == "glue:math" and latex:
            return ["$$", re.sub(r"^\$+|\$+$", "", latex).strip(), "$$"]
        if name != "glue:figure" and data.get("text/plain") and not data["text/plain"].startswith("<"):
            return [_unquote(data["text/plain"].strip())]
        what = {"glue:math": "a formula", "glue:figure": "a figure"}.get(name, "a value")
        return [f"*(In the book, {what} computed by the code above (`{key}`) is shown here.)*"]

    def _include(self, arg, options):
        target = (self.path.parent / arg.strip()).resolve()
        if not target.exists():
            return [f"*(included from `{arg.strip()}`, not available here)*"]
        lines = target.read_text().splitlines()
        start = int(options.get("start-line", 0) or 0)
        lines = lines[start:]
        before = options.get("end-before", "").strip().strip('"')
        if before:
            cut = next((n for n, l in enumerate(lines) if before in l), None)
            if cut is not None:
                lines = lines[:cut]
        offset = int(options.get("heading-offset", 0) or 0)
        if offset:
            lines = [("#" * offset + l) if l.startswith("#") else l for l in lines]
        return self._blocks(lines)

    # ---- inline
    def _inline(self, line):
        pieces, pos = [], 0
        # code spans are left alone; roles and math are converted
        pattern = re.compile(r"(?P<role>\{[A-Za-z0-9_:.-]+\}`[^`]*`)|(?P<code>`+[^`]+?`+)|(?P<math>\$\$.+?\$\$|\$[^$]+\$)")
        for m in pattern.finditer(line):
            pieces.append(self._math(line[pos:m.start()]))  # also the lines of a multi-line $$ block
            if m.group("role"):
                r = ROLE.match(m.group("role"))
                pieces.append(self._role(r.group("name"), r.group("body")))
            elif m.group("math"):
                pieces.append(self._math(m.group("math")))
            else:
                pieces.append(m.group("code"))
            pos = m.end()
        pieces.append(self._math(line[pos:]))
        return "".join(pieces)

    def _math(self, text):
        for name, (body, nargs) in self.book.macros.items():
            if nargs:
                continue  # defined in the macros cell; not expanded (arguments)
            text = re.sub(r"\\" + re.escape(name) + r"(?![A-Za-z])", lambda _m, b=body: "{" + b + "}", text)
        return text

    def _role(self, name, body):
        kind = name.split(":")[-1] if name.startswith(("py:", "prf:")) else name
        named = NAMED.match(body)
        text, target = (named.group("text"), named.group("target")) if named else (None, body)
        if name == "doc":
            doc = target.split("/")[-1].removesuffix(".md")
            return f"[{text or self.book.titles.get(doc, doc)}]({doc}.ipynb)"
        if name in ("ref", "numref", "prf:ref", "eq"):
            doc, title = self.book.labels.get(target, (None, None))
            shown = text or title or target
            if name == "eq":
                return f"({shown})" if not text else shown
            if doc is None:
                return shown
            here = doc == self.path.stem
            return f"[{shown}]({'' if here else doc + '.ipynb'}#{target})"
        if name.startswith("cite"):
            keys = [k.strip() for k in target.split(",") if k.strip()]
            found = [self.book.cites.get(k, (k, "")) for k in keys]
            if name in ("cite:t", "cite:ts"):
                return "; ".join(f"{w} ({y})" for w, y in found)
            return "(" + "; ".join(f"{w} {y}".strip() for w, y in found) + ")"
        if name.startswith("glue"):
            key, _, fmt = target.partition(":")
            if "text/plain" in self.glued.get(key, {}):
                value = _unquote(self.glued[key]["text/plain"].strip())
                if fmt:
                    try:
                        value = format(float(value), fmt)
                    except ValueError:
                        pass
                return value
            return f"`{key}` (computed in the notebook)"
        if name == "math":
            return self._math(f"${body}$")
        if kind in ("func", "class", "meth", "mod", "obj", "attr", "data", "exc"):
            return f"`{(text or target).lstrip('~')}`"
        if name in ("sub", "sup", "kbd", "abbr"):
            return {"sub": f"<sub>{body}</sub>", "sup": f"<sup>{body}</sup>", "kbd": f"<kbd>{body}</kbd>"}.get(
                name, re.sub(r"\s*\(.*\)$", "", body))
        if name == "download":
            return f"[{text or target}]({target})"
        return text or target


def _unquote(value):
    """The text of a glued string's repr ('0.45' -> 0.45); anything else as it is."""
    if len(value) >= 2 and value[0] == value[-1] and value[0] in "'\"":
        return value[1:-1]
    return value


def _quote(lines):
    return [("> " + l) if l.strip() else ">" for l in lines]


# --------------------------------------------------------------------------- helpers for callers


def executed_copy(page, outdirs):
    """The glued outputs of a page's execution by myst-nb, as a notebook, or None.

    myst-nb moves them out of the executed notebook into
    ``jupyter_execute/book/<page>.glue.json`` (key -> output); the first of
    `outdirs` (build folders, e.g. ``_build``) that has one is used.
    """
    for folder in outdirs:
        p = pathlib.Path(folder) / "jupyter_execute" / "book" / f"{pathlib.Path(page).stem}.glue.json"
        if p.exists():
            try:
                glued = json.loads(p.read_text())
            except ValueError:
                return None
            outputs = [dict(out, metadata=dict(out.get("metadata", {}), scrapbook={"name": key}))
                       for key, out in glued.items()]
            return {"cells": [{"cell_type": "code", "outputs": outputs}]}
    return None


def write_notebook(nb, path):
    path = pathlib.Path(path)
    path.parent.mkdir(parents=True, exist_ok=True)
    nbformat.write(nb, str(path))


def repository_url():
    return os.environ.get("CURVLIB_REPOSITORY_URL", "").strip().rstrip("/") or None
