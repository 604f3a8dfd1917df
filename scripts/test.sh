#!/usr/bin/env bash
# All tests: build (installing missing packages), every C++ test through ctest, then the
# Python tests: a fresh venv (in a temporary folder) gets the package pip-installed with its test
# extras, and pytest runs tests/python and tests/bench (the scipy baseline's agreement) against it.
set -euo pipefail
ROOT="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
BUILD_DIR="${MSLV_BUILD_DIR:-$ROOT/build}"
"$ROOT/scripts/setup.sh" --test-tools
ctest --test-dir "$BUILD_DIR" --output-on-failure

WORK="$(mktemp -d "${TMPDIR:-/tmp}/mslv-pytest.XXXXXX")"
trap 'rm -rf "$WORK"' EXIT
"$ROOT/scripts/setup.sh" --packages-only --venv "$WORK/venv" --extras "test,pandas"
cd "$ROOT"
MSLV_BUILD_DIR="$BUILD_DIR" MSLV_CPP_RUN="$BUILD_DIR/mslv-run" "$WORK/venv/bin/python" -m pytest -p no:cacheprovider -q -rs tests/python tests/bench
