# Quick start: `make run` (the paper's reproductions) and `make test` (test suite); both bootstrap .venv.
PYTHON ?= python3
VENV   := .venv
BIN    := $(VENV)/bin
STAMP  := $(VENV)/.installed

.PHONY: run test lint docs docs-check bench report-check clean

$(STAMP): pyproject.toml
	$(PYTHON) -m venv $(VENV)
	$(BIN)/python -m pip install -q --upgrade pip
	$(BIN)/python -m pip install -q -e ".[test,sweeps]"
	touch $(STAMP)

run: $(STAMP)
	$(BIN)/antiresonance reproduce jeffcott --out results/jeffcott
	$(BIN)/antiresonance reproduce bearings --out results/bearings
	$(BIN)/antiresonance reproduce turbine --out results/turbine
	$(BIN)/antiresonance reproduce mechanism --out results/mechanism

test: $(STAMP)
	$(BIN)/python -m pytest -q

lint: $(STAMP)  # ruff (lint and import order, pyproject.toml) and pyflakes over everything we ship
	$(BIN)/ruff check .
	$(BIN)/pyflakes src tests benchmarks examples docs

docs: run  # the numbers the docs quote, recomputed (docs/numbers.py; the reproductions come from `make run`)
	$(BIN)/python docs/numbers.py refresh

docs-check: $(STAMP)  # every generated block as its snapshot renders it
	$(BIN)/python docs/numbers.py check

bench: $(STAMP)
	$(BIN)/python benchmarks/jeffcott_runup.py
	$(BIN)/python benchmarks/bearing_coefficients.py
	$(BIN)/python benchmarks/floquet.py
	$(BIN)/python benchmarks/turbine_runup.py
	$(BIN)/python benchmarks/campbell.py

report-check: $(STAMP)  # the design-review report in headless Chromium (installs Debian's chromium if missing)
	command -v chromium >/dev/null || (apt-get update && apt-get install -y chromium)
	$(BIN)/python -m pytest -q tests/commands/test_report_browser.py

clean:
	rm -rf $(VENV) results .pytest_cache
