# rbtools: every target sets itself up (virtual environment + editable install).
PYTHON ?= python3
VENV   := .venv
PY     := $(VENV)/bin/python
STAMP  := $(VENV)/.installed

.PHONY: help setup test derive reproduce lint bench clean

help:
	@echo "make reproduce   reproduce the paper's results with the built-in rover (reports/)"
	@echo "make test        run the test suite"
	@echo "make derive      re-run the SymPy derivations and rewrite generated/"
	@echo "make lint        ruff"
	@echo "make bench       benchmarks (benchmarks/README.md)"

$(STAMP): pyproject.toml
	$(PYTHON) -m venv $(VENV)
	$(PY) -m pip install --quiet --upgrade pip
	$(PY) -m pip install --quiet -e ".[dev,dynamics]"
	touch $(STAMP)

setup: $(STAMP)

test: $(STAMP)
	$(PY) -m pytest -q

derive: $(STAMP)
	$(PY) -m derive.export

reproduce: $(STAMP)
	$(PY) -m rbtools.report $(REPORT_ARGS)

lint: $(STAMP)
	$(VENV)/bin/ruff check .

bench: $(STAMP)
	$(PY) benchmarks/run.py

clean:
	rm -rf $(VENV) .pytest_cache .ruff_cache build *.egg-info
