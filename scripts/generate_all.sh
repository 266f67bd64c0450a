#!/usr/bin/env bash
# Regenerate the four modules printed from the sympy derivation (after any edit in
# heundisk/equations/): about three minutes. Run from the repository root.
set -euo pipefail
PY=${PYTHON:-.venv/bin/python}
"$PY" scripts/generate_numeric.py
"$PY" scripts/generate_numeric_forces.py
"$PY" scripts/generate_riemann.py
"$PY" -c "from heundisk.equations.steady import write_closed_forms; print(write_closed_forms())"
