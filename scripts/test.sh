#!/usr/bin/env bash
# The whole test suite with all of its own set-up, on a machine that has only Python 3.11
# and pip. The README's test command and .ci/run both run this file.
set -euo pipefail
cd "$(dirname "$0")/.."

PY="${PYTHON:-python3}"
[ -x .venv/bin/python ] || "$PY" -m venv .venv
.venv/bin/python -m pip install -q --disable-pip-version-check --upgrade pip
.venv/bin/python -m pip install -q --disable-pip-version-check -e '.[test,ray,spot,ros]'
# The real llama.cpp server for the integration test (reuses a built wheel when cached).
if [ -f scripts/install_llama.sh ]; then
    bash scripts/install_llama.sh .venv
fi

echo "== ruff"
.venv/bin/ruff check src tests benchmarks
echo "== mypy (strict)"
.venv/bin/mypy
echo "== pytest (all tests, slow and integration included)"
.venv/bin/python -m pytest -q -p no:cacheprovider "$@"
