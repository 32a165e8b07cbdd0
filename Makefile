# The two set-up commands of the README: `make reproduce` and `make test`.
PYTHON ?= python3
VENV := .venv
BIN := $(VENV)/bin
STAMP := $(VENV)/.installed

.PHONY: install sleef fmus test test-all fuzz reproduce lint clean

$(BIN)/python:
	$(PYTHON) -m venv $(VENV)
	$(BIN)/python -m pip install --quiet --upgrade "pip>=23"

# CoFmuPy (a foreign master of tests/test_foreign_masters.py) 1.0.0 pins fmpy==0.3.20 and networkx==3.2.1
# while we need fmpy 0.3.32, so it cannot be in the dev extra: it is installed without its dependency list,
# with the modules its import needs beside our own dependencies (its web UI, Kafka and ML dependencies are left out).
COFMUPY := cofmupy confluent-kafka plotly narwhals dotmap

# Pinned install: every version comes from constraints.txt (the lock file of this repo). The dev extra holds
# the test tools and the repro extra (DVC), which tests/test_pipeline.py needs; `pip install .[repro]` is the
# pipeline without the test tools.
# setuptools tells every editable install of a flat layout to mind same-named folders in the working
# directory ("Editable installation."): that one notice is silenced, any other warning still prints.
$(STAMP): $(BIN)/python pyproject.toml constraints.txt setup.py
	PYTHONWARNINGS="ignore:Editable installation" $(BIN)/python -m pip install --quiet -c constraints.txt -e ".[dev]"
	$(BIN)/python -m pip install --quiet --no-deps -c constraints.txt $(COFMUPY)
	touch $(STAMP)

install: sleef $(STAMP)

# SLEEF, the vector math library of sim.math=sleef (docs/ensemble.md, "SIMD agreement"): Debian's libsleef-dev and
# pkg-config, which gives its flags, installed when pkg-config does not know it (the package lists refreshed only
# then, when the install fails on empty ones; as root, else through sudo). Quiet when it is there.
SUDO := $(if $(filter 0,$(shell id -u)),,sudo)
APT := DEBIAN_FRONTEND=noninteractive apt-get install -y -qq --no-install-recommends pkg-config libsleef-dev
sleef:
	@pkg-config --exists sleef 2>/dev/null || { command -v apt-get >/dev/null || \
	  { echo "make: sim.math=sleef needs SLEEF 3.5 (libsleef-dev) and pkg-config; install them, then rerun" >&2; exit 1; }; \
	  echo "make: installing SLEEF (apt-get install libsleef-dev)"; \
	  $(SUDO) sh -c '$(APT) >/dev/null 2>&1 || { apt-get update -qq && $(APT) >/dev/null; }'; }

# FMI 2.0 FMUs of plant, controller and wall in fmus/, FMI 3.0 ones in fmus/fmi3/ (rebuilt when their input hash changes)
fmus: install
	$(BIN)/vafts-build-fmus

# The fast tier on both cores (pytest-xdist): in-process tests and one command-line smoke test per exit code
# (tests marked slow are left out; tests/conftest.py fails a test that starts a process without the mark).
# `make test-all`: every test, one at a time (the real-time tests hold their margins beside one busy core), CI.
test: install fmus
	$(BIN)/python -m pytest -q -n 2 -m "not slow" --durations=15

test-all: install fmus
	$(BIN)/python -m pytest -q --durations=25

# The FMU fuzz harness (fuzz/) under AddressSanitizer and UBSan, FUZZ_SECONDS per FMU (make test runs a short one)
FUZZ_SECONDS ?= 60
fuzz: install fmus
	$(BIN)/python fuzz/run.py --seconds $(FUZZ_SECONDS)

lint: install
	$(BIN)/ruff check vafts_cosim hydra_plugins tests benchmarks pipelines fuzz
	$(BIN)/ruff format --check vafts_cosim hydra_plugins tests benchmarks pipelines fuzz

# The paper reproduction, pipelines/dvc.yaml: runs, analysis, reports/. DVC reruns only the stages whose
# inputs changed (offline: no remote, no pull).
reproduce: install fmus
	PATH="$(CURDIR)/$(BIN):$$PATH" $(BIN)/dvc repro pipelines/dvc.yaml
	@echo; echo "reports/REPORT.md, the paper's claims beside ours:"
	@awk '/^## Claims/{on=1; next} /^## /{on=0} on && /^\|/' reports/REPORT.md

clean:
	rm -rf build outputs multirun
