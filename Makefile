# The two commands of the README: `make book` and `make test`.
PYTHON ?= python3
VENV   := .venv
BIN    := $(VENV)/bin
STAMP  := $(VENV)/.installed

NOTEBOOKS := $(wildcard notebooks/*.ipynb)
# The book is built into $(OUT)/_build (OUT=. by default; the tests build elsewhere).
OUT        ?= .
BUILD      := $(OUT)/_build
# A marker that lives while a build runs: if a build was killed, the next one starts afresh.
UNFINISHED := $(BUILD)/.unfinished

# This project's package first, whatever the environment has installed: a copied project
# (its .venv included) builds from its own code and data.
export PYTHONPATH := $(CURDIR)$(if $(PYTHONPATH),:$(PYTHONPATH))
# matplotlib's font cache beside the environment whose fonts it lists: a cache shared with
# another environment (~/.cache/matplotlib) can name fonts that are gone, and every figure then
# writes "findfont" warnings to stderr, which fail the notebook checks.
export MPLCONFIGDIR := $(abspath $(VENV))/mplconfig
# Python's compiled files (and pytest's, of the tests with their asserts rewritten) in the
# environment, not beside the sources: written even where PYTHONDONTWRITEBYTECODE is set, since
# compiling every module again in every test worker and kernel costs a fast-tier run about 10 s.
export PYTHONPYCACHEPREFIX := $(abspath $(VENV))/pycache
unexport PYTHONDONTWRITEBYTECODE

.PHONY: book pdf test check lint bench notebooks lab mutation clean

# The pinned environment, rebuilt when the pins change.
$(STAMP): requirements.txt pyproject.toml
	@$(PYTHON) -c 'import sys; sys.exit(sys.version_info[:2] != (3, 11) and "Python 3.11 is required, found " + sys.version.split()[0])'
	test -x $(BIN)/python || $(PYTHON) -m venv $(VENV)
	$(BIN)/python -m pip install --quiet --upgrade pip
	$(BIN)/python -m pip install --quiet -r requirements.txt
	touch $@

# Strict: any warning fails the build, and every warning of a build is reported.
BOOK_FLAGS := -W -n --keep-going
# `jupyter-book`, without the 1.8 s that an optional dependency of jsonschema takes to import
# (book/_ext/jupyter_book_cli.py says why nothing checked changes).
JUPYTER_BOOK := $(BIN)/python book/_ext/jupyter_book_cli.py

# One build at a time in a folder: a build holds $(BUILD)/.lock (flock) from start to end, and a
# second one waits for it. A marker found by the build that holds the lock was left by a build that
# was killed. The lock taken must still be the file of that name: `make clean` (or `rm -rf _build`)
# removes it, and a build that waited on the removed file would run beside one that took the new
# file; it takes the lock again, on the folder's file.
LOCKED = while :; do \
	mkdir -p $(BUILD) || { echo "make: cannot create the build folder $(BUILD)" >&2; exit 1; }; \
	exec 9>>$(BUILD)/.lock || { echo "make: cannot write the lock file $(BUILD)/.lock" >&2; exit 1; }; \
	if ! flock -n 9; then echo "make: another build is running in $(BUILD): waiting for it to finish"; flock 9; fi; \
	[ /dev/fd/9 -ef $(BUILD)/.lock ] && break; done;

# A bad setting or bench file stops the build before it starts, with its message alone
# (book/_ext/precheck.py), not under the tracebacks of a notebook that failed on it.
book: $(STAMP)  ## Build the HTML book in _build/html (executes the notebooks whose inputs changed).
	@$(BIN)/python book/_ext/precheck.py || exit 1; \
	$(LOCKED) \
	if [ -e $(UNFINISHED) ]; then echo "the last build did not finish: building from scratch"; \
	    rm -rf $(BUILD)/html $(BUILD)/.doctrees $(BUILD)/jupyter_execute; fi; \
	touch $(UNFINISHED) || { echo "make: cannot write in the build folder $(BUILD)" >&2; exit 1; }; \
	echo "jupyter-book build . --path-output $(OUT) $(BOOK_FLAGS)"; \
	$(JUPYTER_BOOK) build . --path-output $(OUT) $(BOOK_FLAGS) && rm -f $(UNFINISHED)

# The whole book as one PDF: the same build environment and executed notebooks as the HTML
# (nothing is executed again) on a single page, printed by Debian's chromium (book/_ext/pdf_book.py),
# and the paper-length version, the same page printed with the paper's style.
pdf: book  ## The book as a PDF, _build/pdf/book.pdf, and its paper-length version, paper.pdf; both linked from the HTML book.
	@$(LOCKED) \
	touch $(UNFINISHED) && \
	$(JUPYTER_BOOK) build . --path-output $(OUT) --builder singlehtml $(BOOK_FLAGS) && \
	rm -f $(UNFINISHED) && \
	$(BIN)/python book/_ext/pdf_print.py $(BUILD)/singlehtml/book.html $(BUILD)/pdf/book.pdf \
	    --paper $(BUILD)/pdf/paper.pdf && \
	cp $(BUILD)/pdf/book.pdf $(BUILD)/pdf/paper.pdf $(BUILD)/html/

# nbval first, on every core (--dist loadscope keeps a notebook's cells on one worker, in order);
# tests/nbval_record.py keeps each notebook's execution in _build/nbval, and the strict builds show
# it instead of executing the notebook again (book/_ext/book_build.py). Then the rest of the tests,
# which read the builds; those that time something run alone at the end. A failure of nbval stops
# nothing: every stage runs, and make test fails if one did.
PYTEST := $(BIN)/python -m pytest -p no:cacheprovider
test: $(STAMP) lint  ## The whole suite: lint, nbval, strict book and PDF builds, pytest (browser included).
	@status=0; \
	$(PYTEST) -n auto --dist loadscope -p tests.nbval_record --nbval --nbval-current-env notebooks || status=1; \
	$(MAKE) --no-print-directory pdf || exit 1; \
	$(PYTEST) -n auto --dist loadscope -m "not timing" tests suspension || status=1; \
	$(PYTEST) -m timing || status=1; \
	exit $$status

# The fast tier, for a quick run while working: no build, no PDF, no browser (the tests that read
# a build skip without one). make test runs all of it and the rest. One pytest run for nbval and the
# tests, the notebooks first: no worker waits at the end of one stage for the other's last file.
check: $(STAMP) lint  ## Lint, nbval, unit tests and doctests: the tests that need no build (about 80 s).
	@$(PYTEST) -n auto --dist loadscope --nbval --nbval-current-env \
	    -m "not slow and not browser and not timing" notebooks tests suspension

# .pre-commit-config.yaml runs the same commands (tests/test_publishing.py holds them together).
# actionlint checks the workflows and, through shellcheck (both pinned in requirements.txt, so no
# tool found on PATH changes the result), the shell of their run: steps; shellcheck also reads the
# CI scripts and Binder's postBuild. No workflow step is Python: pyflakes is off. The files are
# named, so no git repository is needed; the book's archive has no workflows and no postBuild.
WORKFLOWS  := $(wildcard .github/workflows/*.yml)
CI_SCRIPTS := $(wildcard .ci/run .ci/pages postBuild)
lint: $(STAMP)  ## ruff lint and format check; numpydoc validation of the docstrings; actionlint and shellcheck of CI.
	$(BIN)/ruff check .
	$(BIN)/ruff format --check .
	$(BIN)/python -m numpydoc lint suspension/*.py suspension/chapters/*.py
	$(if $(WORKFLOWS),$(BIN)/actionlint -shellcheck $(BIN)/shellcheck -pyflakes= $(WORKFLOWS))
	$(BIN)/shellcheck $(CI_SCRIPTS)

# Not part of `make test`: every mutant, about 36 minutes on two cores (MUTATION_ARGS="--every 6": a sample).
MUTATION_ARGS ?=
mutation: $(STAMP)  ## Mutation testing of suspension/ against the fast tier; prints the kill rate and every survivor.
	nice $(BIN)/python tests/mutation.py --jobs 2 $(MUTATION_ARGS)

bench: $(STAMP)  ## Time free_response, the loaders on 10^6 rows, the quarter-car a_w, and make book (clean, unchanged, data switched).
	$(BIN)/python benchmarks/bench_free_response.py
	$(BIN)/python benchmarks/bench_loaders.py
	$(BIN)/python benchmarks/bench_quarter_car.py
	$(BIN)/python benchmarks/bench_build.py

notebooks: $(STAMP)  ## Re-execute every notebook in place (as many at a time as there are cores), after a change meant to change outputs.
	$(BIN)/python book/_ext/execute.py $(NOTEBOOKS)

# JupyterLab on the notebooks, its kernels this environment's Python: PYTHONPATH (above) puts this
# project's package first, and the package reads the data beside it (suspension.inputs.ROOT).
# JUPYTER_PATH puts this environment's kernel first, before any "python3" kernel of the user's.
# LAB_FLAGS passes options (the tests: --no-browser, a loopback port, a token).
LAB_FLAGS ?=
lab: $(STAMP)  ## Open JupyterLab on the notebooks, in this environment (the package and data found).
	JUPYTER_PATH=$(abspath $(VENV))/share/jupyter$(if $(JUPYTER_PATH),:$(JUPYTER_PATH)) \
	    $(BIN)/jupyter lab --notebook-dir=$(CURDIR)/notebooks $(LAB_FLAGS)

# It waits for a build that holds the lock, rather than deleting the folder under it.
clean:
	@$(LOCKED) rm -rf $(BUILD)
