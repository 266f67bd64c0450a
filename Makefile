# Two commands on a fresh machine (CPython 3.11 + pip + make):
#   make demo   -- set up .venv and print a b(theta) table of the default disk
#   make test   -- set up .venv and run the default test suite
# The venv is rebuilt whenever pyproject.toml or constraints.txt change (the stamp is keyed on
# their content, not on timestamps, so a fresh clone and an edited checkout behave the same).

PYTHON ?= $(shell command -v python3.11 || command -v python3)
VENV   := .venv
BIN    := $(VENV)/bin
KEY    := $(shell cat pyproject.toml constraints.txt | sha256sum | cut -c1-16)
STAMP  := $(VENV)/.installed-$(KEY)

.PHONY: setup demo test test-portable test-slow test-all lint bench bench-peer figures paper-check docs clean

setup: $(STAMP)

$(STAMP): pyproject.toml constraints.txt
	rm -rf $(VENV)
	$(PYTHON) -m venv $(VENV)
	$(BIN)/python -m pip install --quiet --disable-pip-version-check -c constraints.txt -e '.[test]'
	touch $(STAMP)

demo: $(STAMP)
	$(BIN)/heundisk table --disk euler-toy --theta 0.1:1.5:8,pi/2 --method all --dps 16

# pytest exits 5 when it collects no test: that is a failure here, not a pass.
define run_pytest
	@$(BIN)/python -m pytest $(1); rc=$$?; \
	if [ $$rc -eq 5 ]; then echo "pytest collected no tests: failing" >&2; exit 1; fi; exit $$rc
endef

# -n auto: one pytest-xdist worker per CPU (worksteal keeps both busy to the end); plain
# `python -m pytest` runs the same tests in one process.
XDIST := -n auto --dist worksteal

test: $(STAMP)
	$(call run_pytest,-q $(XDIST))

# The float-sensitive tests (marker float_sensitive) again under another CPU dispatch: numpy
# without its AVX2 and AVX-512 kernels (the X86_V3 and X86_V4 groups of numpy 2.4: baseline
# SSE code) and OpenBLAS (numpy's and scipy's, both DYNAMIC_ARCH) on its generic Prescott
# (SSE3) kernels. Their tolerances come from error models, not from this machine: they pass.
PORTABLE_ENV := NPY_DISABLE_CPU_FEATURES="X86_V3 X86_V4" OPENBLAS_CORETYPE=Prescott

test-portable: $(STAMP)
	@env $(PORTABLE_ENV) $(BIN)/python scripts/cpu_dispatch.py
	@env $(PORTABLE_ENV) $(BIN)/python -m pytest -q $(XDIST) -m "float_sensitive and not slow"; rc=$$?; \
	if [ $$rc -eq 5 ]; then echo "pytest collected no tests: failing" >&2; exit 1; fi; exit $$rc

test-slow: $(STAMP)
	$(call run_pytest,-q $(XDIST) -m slow)

test-all: $(STAMP)
	$(call run_pytest,-q $(XDIST) -m "")

lint: $(STAMP)  # ruff, mypy and import-linter (the layers of docs/developing.md)
	$(BIN)/ruff check .
	$(BIN)/ruff format --check .
	$(BIN)/mypy
	$(BIN)/lint-imports

bench: $(STAMP)
	$(BIN)/python benchmarks/bench_issue13.py --readme
	$(BIN)/python benchmarks/bench_frobenius.py
	$(BIN)/python benchmarks/bench_motion.py
	$(BIN)/python benchmarks/bench_heun_peer.py --optional

# heundisk's Hl against Motygin's Octave HeunL in one run: HEUN_PEER_DIR=checkout make bench-peer
# (benchmarks/install_peer.sh installs Octave; the GPL peer is never shipped or imported)
bench-peer: $(STAMP)
	$(BIN)/python benchmarks/bench_heun_peer.py

figures: $(STAMP)
	$(BIN)/python scripts/make_figures.py

paper-check: $(STAMP)
	$(BIN)/python scripts/write_paper_check.py

# the Sphinx site in docs/_build/html (Sphinx, numpydoc and myst-parser come with the `test`
# extra, which setup installs; `pip install 'heundisk[docs]'` elsewhere); -W: warnings fail
docs: $(STAMP)
	$(BIN)/python -m sphinx -E -W --keep-going -q -b html docs docs/_build/html

clean:
	rm -rf $(VENV) build dist *.egg-info docs/_build
