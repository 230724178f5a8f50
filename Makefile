# curvlib: two commands suffice on a fresh Debian machine.
#   make book   set everything up, build the book, print where it is
#   make test   set everything up, run every test (library, doctests, strict book build, browser)
SHELL := /bin/bash
PYTHON ?= python3
VENV := .venv
BIN := $(VENV)/bin

# headless rendering: VTK through EGL (Mesa llvmpipe), no X server; static pyvista output.
# These are for the pytest of `make test`/`make test-lib`; the book builds set their own (scripts/_jb.py).
export VTK_DEFAULT_OPENGL_WINDOW := vtkEGLRenderWindow
export PYVISTA_OFF_SCREEN := true
export PYVISTA_JUPYTER_BACKEND := static
export PYDEVD_DISABLE_FILE_VALIDATION := 1
export PIP_DISABLE_PIP_VERSION_CHECK := 1

.PHONY: book test setup setup-test vendor test-lib serve student notebooks lab grade clean freeze help

help:
	@echo "make book   build the book into _build/html (sets everything up first)"
	@echo "make test   run every test: library, doctests, strict book build, browser"
	@echo "make test-lib   the library tests and doctests, without those marked slow"
	@echo "make student    the student edition (no solutions) into _build/student"
	@echo "make notebooks  .ipynb of every page, student and instructor, into _build/notebooks"
	@echo "make lab    the student notebooks in JupyterLab (writes them first)"
	@echo "make grade SUBMISSIONS=<folder>   run the students' notebooks, write _build/grades/gradebook.csv"
	@echo "make serve  serve _build/html on http://127.0.0.1:8000"
	@echo "make clean  remove _build, _vendor (keeps .venv and node_modules)"

$(VENV)/.system-book: scripts/install-system-packages.sh
	bash scripts/install-system-packages.sh book
	mkdir -p $(VENV) && touch $@

$(VENV)/.system-test: scripts/install-system-packages.sh
	bash scripts/install-system-packages.sh test
	mkdir -p $(VENV) && touch $@ $(VENV)/.system-book

$(BIN)/python:
	$(PYTHON) -m venv $(VENV)

$(VENV)/.installed: requirements.txt pyproject.toml | $(BIN)/python
	$(BIN)/python -m pip install -q --upgrade "pip>=24"
	$(BIN)/python -m pip install -q -r requirements.txt
	$(BIN)/python -m pip install -q --no-deps --no-build-isolation -e .
	touch $@

node_modules/.installed: package.json package-lock.json
	npm ci --ignore-scripts --no-audit --no-fund --loglevel=error
	touch $@

_vendor/.stamp: node_modules/.installed scripts/vendor_assets.py
	$(BIN)/python scripts/vendor_assets.py

setup: $(VENV)/.system-book $(VENV)/.installed _vendor/.stamp
setup-test: $(VENV)/.system-test setup

vendor: _vendor/.stamp

book: setup
	$(BIN)/python scripts/build_book.py

student: setup
	$(BIN)/python scripts/student_edition.py book

notebooks: setup
	$(BIN)/python scripts/student_edition.py notebooks

# the student notebooks in JupyterLab (LAB_ARGS="--no-browser --port 8888" on a server)
lab: notebooks
	PATH="$(CURDIR)/$(BIN):$$PATH" $(BIN)/jupyter lab --notebook-dir=_build/notebooks/student/book \
	  $(if $(filter 0,$(shell id -u)),--allow-root) $(LAB_ARGS)

# grade a class: one folder per student (or loose .ipynb files) in SUBMISSIONS; each notebook runs in a
# fresh kernel with a time limit; writes gradebook.csv, summary.html, feedback/ and executed/ into GRADE_OUT
GRADE_OUT ?= _build/grades
GRADE_TIMEOUT ?= 300
GRADE_JOBS ?= 1
ifneq ($(filter grade,$(MAKECMDGOALS)),)
ifeq ($(strip $(SUBMISSIONS)),)
$(error usage: make grade SUBMISSIONS=<folder> [GRADE_TIMEOUT=seconds] [GRADE_JOBS=n] [GRADE_OUT=folder])
endif
endif
grade: setup
	PATH="$(CURDIR)/$(BIN):$$PATH" $(BIN)/python scripts/grade.py "$(SUBMISSIONS)" --out "$(GRADE_OUT)" \
	  --timeout $(GRADE_TIMEOUT) --jobs $(GRADE_JOBS)

# The library tests run on every core (pytest-xdist, at most TEST_JOBS workers; each test file stays on one
# worker, so a file's module fixtures and the sympy surfaces it derives are made once). The book tests share
# one strict build and one browser (session fixtures in tests/book/conftest.py): they run after, in one process.
# Both runs always happen; make fails if either did. --durations shows where the time goes.
TEST_JOBS ?= 4
XDIST := -n auto --maxprocesses $(TEST_JOBS) --dist loadfile
DURATIONS := --durations=25

test: setup-test
	status=0; \
	PATH="$(CURDIR)/$(BIN):$$PATH" $(BIN)/python -m pytest -m "not book" $(XDIST) $(DURATIONS) || status=$$?; \
	PATH="$(CURDIR)/$(BIN):$$PATH" $(BIN)/python -m pytest -m book $(DURATIONS) || status=$$?; \
	exit $$status

# the fast set: no book build, no browser, no test marked slow (make test runs those too)
test-lib: setup
	$(BIN)/python -m pytest -m "not book and not slow" $(XDIST) $(DURATIONS)

serve:
	$(BIN)/python -m http.server --directory _build/html --bind 127.0.0.1 8000

freeze: | $(BIN)/python
	$(BIN)/python -m pip install -q -r requirements.in
	{ head -n 2 requirements.txt; $(BIN)/python -m pip freeze --exclude-editable | grep -v '^curvlib'; } > requirements.txt.new
	mv requirements.txt.new requirements.txt

clean:
	rm -rf _build _vendor .pytest_cache
