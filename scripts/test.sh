#!/usr/bin/env bash
# The whole test suite with all of its own set-up, on a machine that has only Python 3.11
# and pip. The README's test command and .ci/run both run this file.
set -euo pipefail
cd "$(dirname "$0")/.."

PY="${PYTHON:-python3}"
[ -x .venv/bin/python ] || "$PY" -m venv .venv
.venv/bin/python -m pip install -q --disable-pip-version-check --upgrade pip
.venv/bin/python -m pip install -q --disable-pip-version-check -e '.[test,ray,pictures,spot,ros,ocr]'
# The real llama.cpp server for the integration test (reuses a built wheel when cached).
if [ -f scripts/install_llama.sh ]; then
    bash scripts/install_llama.sh .venv
fi

# The real-browser test of `signnav report` needs Chromium: Debian's package, installed
# here when this runs as root with apt (elsewhere that test skips and says why).
if ! command -v chromium >/dev/null 2>&1 && [ "$(id -u)" = 0 ] && \
        command -v apt-get >/dev/null 2>&1; then
    echo "== installing chromium (for the report's browser test)"
    (apt-get update -qq && DEBIAN_FRONTEND=noninteractive apt-get install -y -qq chromium) \
        >/dev/null 2>&1 || echo "warning: could not install chromium; its test will skip"
fi

# The tesseract OCR engine's tests need Debian's tesseract-ocr (elsewhere they skip).
if ! command -v tesseract >/dev/null 2>&1 && [ "$(id -u)" = 0 ] && \
        command -v apt-get >/dev/null 2>&1; then
    echo "== installing tesseract-ocr (for the tesseract engine's tests)"
    (apt-get update -qq && DEBIAN_FRONTEND=noninteractive apt-get install -y -qq \
        tesseract-ocr) >/dev/null 2>&1 || echo "warning: could not install tesseract-ocr"
fi

echo "== ruff"
.venv/bin/ruff check src tests benchmarks
echo "== mypy (strict)"
.venv/bin/mypy
echo "== pytest (all tests, slow and integration included)"
# What tests leave for people to look at (the report's screenshot in a real browser) goes
# to runs/ci/, which CI keeps as its artefacts.
export SIGNNAV_ARTEFACTS="${SIGNNAV_ARTEFACTS:-$PWD/runs/ci}"
.venv/bin/python -m pytest -q -p no:cacheprovider "$@"
