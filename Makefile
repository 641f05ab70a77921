# rbtools: every target sets itself up (virtual environment + editable install).
PYTHON ?= python3
VENV   := .venv
PY     := $(VENV)/bin/python
STAMP  := $(VENV)/.installed
TEST_WORKERS ?= 2

.PHONY: help setup test test-fast derive reproduce reproduce-dynamics derive-check lint bench wheel wheel-smoke clean

help:
	@echo "make reproduce   reproduce the paper's results with the built-in rover (reports/)"
	@echo "make reproduce-dynamics   the same with the MuJoCo scenarios (slower)"
	@echo "make test        run the test suite (both cores)"
	@echo "make test-fast   the suite without the tests marked slow (the edit loop)"
	@echo "make derive      re-run the SymPy derivations and rewrite generated/"
	@echo "make derive-check  is generated/ up to date with derive/? (no SymPy)"
	@echo "make lint        ruff"
	@echo "make bench       benchmarks (benchmarks/README.md)"
	@echo "make wheel       build the wheel into dist/"
	@echo "make wheel-smoke build the wheel, install it outside the checkout and smoke-test it"

$(STAMP): pyproject.toml
	$(PYTHON) -m venv $(VENV)
	$(PY) -m pip install --quiet --upgrade pip
	$(PY) -m pip install --quiet -e ".[dev,dynamics]"
	touch $(STAMP)

setup: $(STAMP)

# the suite in parallel on the machine's cores (pytest-xdist); the expensive fixtures are
# built once per run and shared by the workers (tests/conftest.py, once_per_run)
test: $(STAMP)
	$(PY) -m pytest -q -n $(TEST_WORKERS)

test-fast: $(STAMP)
	$(PY) -m pytest -q -n $(TEST_WORKERS) -m "not slow"

derive: $(STAMP)
	$(PY) -m derive.export

reproduce: $(STAMP)
	$(PY) -m rbtools.report $(REPORT_ARGS)

reproduce-dynamics: $(STAMP)
	$(PY) -m rbtools.report --dynamics $(REPORT_ARGS)

derive-check: $(STAMP)
	$(VENV)/bin/rbtools derive-check

lint: $(STAMP)
	$(VENV)/bin/ruff check .
	$(VENV)/bin/ruff format --check .

bench: $(STAMP)
	$(PY) benchmarks/run.py

# build/ is removed first: setuptools would pack files left there by an earlier build
wheel: $(STAMP)
	rm -rf build
	$(PY) -m pip wheel --quiet --no-deps -w dist .
	@ls dist/rbtools-*.whl

wheel-smoke: $(STAMP)
	tests/wheel_smoke.sh

clean:
	rm -rf $(VENV) .pytest_cache .ruff_cache build dist *.egg-info
