# The two commands of the README: `make book` and `make test`.
PYTHON ?= python3
VENV   := .venv
BIN    := $(VENV)/bin
STAMP  := $(VENV)/.installed

NOTEBOOKS := $(wildcard notebooks/*.ipynb)

.PHONY: book test lint bench notebooks clean

# The pinned environment, rebuilt when the pins change.
$(STAMP): requirements.txt pyproject.toml
	@$(PYTHON) -c 'import sys; sys.exit(sys.version_info[:2] != (3, 11) and "Python 3.11 is required, found " + sys.version.split()[0])'
	test -x $(BIN)/python || $(PYTHON) -m venv $(VENV)
	$(BIN)/python -m pip install --quiet --upgrade pip
	$(BIN)/python -m pip install --quiet -r requirements.txt
	touch $@

book: $(STAMP)  ## Build the HTML book in _build/html (executes every notebook).
	$(BIN)/jupyter-book build . -W -n --keep-going

test: $(STAMP) lint book  ## The whole suite: lint, strict book build, pytest (browser included), nbval.
	$(BIN)/python -m pytest
	$(BIN)/python -m pytest --nbval --nbval-current-env -p no:cacheprovider notebooks

lint: $(STAMP)  ## ruff lint and format check.
	$(BIN)/ruff check .
	$(BIN)/ruff format --check .

bench: $(STAMP)  ## Time free_response against the floor, solve_ivp and python-control.
	$(BIN)/python benchmarks/bench_free_response.py

notebooks: $(STAMP)  ## Re-execute every notebook in place, after a change meant to change outputs.
	$(BIN)/jupyter nbconvert --to notebook --execute --inplace --ExecutePreprocessor.record_timing=False $(NOTEBOOKS)

clean:
	rm -rf _build
