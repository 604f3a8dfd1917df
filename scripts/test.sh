#!/usr/bin/env bash
# All tests: build (installing missing packages), every C++ test through ctest (C++ tests, CLI
# tests, the hostile corpus, valgrind on the shipped missions, the find_package consumer), the
# same under ASan + UBSan (scripts/sanitize.sh), a short run of each fuzzer (scripts/fuzz.sh;
# MSLV_FUZZ_SECONDS per target, default 8), then the Python tests: the wheel is built
# (scripts/build-wheel.sh), a fresh venv (in a temporary folder) gets it pip-installed with its
# test extras, and pytest runs tests/python and tests/bench (the scipy baseline's agreement)
# against it, on two workers (MSLV_PYTEST_JOBS), then the tests marked serial alone;
# tests/python/test_docs.py runs every code block of README.md and docs/.
set -euo pipefail
ROOT="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
BUILD_DIR="${MSLV_BUILD_DIR:-$ROOT/build}"
"$ROOT/scripts/setup.sh" --test-tools
ctest --test-dir "$BUILD_DIR" --output-on-failure --parallel 2
# The C++ and CLI tests and the hostile corpus again under ASan + UBSan; the fuzzers briefly.
"$ROOT/scripts/sanitize.sh"
"$ROOT/scripts/fuzz.sh" "${MSLV_FUZZ_SECONDS:-8}"

WORK="$(mktemp -d "${TMPDIR:-/tmp}/mslv-pytest.XXXXXX")"
trap 'rm -rf "$WORK"' EXIT
# The Python tests run against the wheel users install: built and repaired by build-wheel.sh,
# then pip-installed into a fresh venv with the test extras (tests/python/test_wheel.py checks
# that it carries its libraries).
WHEEL="$("$ROOT/scripts/build-wheel.sh" --out "$WORK/dist")"
"${MSLV_PYTHON:-python3}" -m venv "$WORK/venv"
"$WORK/venv/bin/python" -m pip install -q --disable-pip-version-check "$WHEEL[test,pandas,campaign,dask]"
cd "$ROOT"
# On two cores (pytest-xdist; MSLV_PYTEST_JOBS), then the tests marked serial alone: they time
# kills by the wall clock.
export MSLV_WHEEL="$WHEEL" MSLV_BUILD_DIR="$BUILD_DIR" MSLV_CPP_RUN="$BUILD_DIR/mslv-run"
"$WORK/venv/bin/python" -m pytest -p no:cacheprovider -q -rs -n "${MSLV_PYTEST_JOBS:-2}" -m "not serial" tests/python tests/bench
# (exit 5: nothing selected, e.g. when the module that holds them is skipped for a missing extra)
"$WORK/venv/bin/python" -m pytest -p no:cacheprovider -q -rs -m serial tests/python tests/bench || [ $? -eq 5 ]
