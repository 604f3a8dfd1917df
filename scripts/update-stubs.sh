#!/usr/bin/env bash
# Regenerates python/mslv/_core.pyi (type stubs of the compiled module) with pybind11-stubgen
# from a fresh build of the package. Run it after changing bindings/; the Python tests check
# that the committed stubs match the bindings (tests/python/test_stubs.py).
set -euo pipefail
ROOT="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
VENV="${MSLV_STUBS_VENV:-$ROOT/build/stubs-venv}"
"$ROOT/scripts/setup.sh" --packages-only --venv "$VENV" --extras "test"
"$VENV/bin/python" -m pip install -q --disable-pip-version-check "pybind11-stubgen>=2.5"
OUT="$(mktemp -d)"
trap 'rm -rf "$OUT"' EXIT
"$VENV/bin/pybind11-stubgen" mslv._core -o "$OUT" >/dev/null
cp "$OUT/mslv/_core.pyi" "$ROOT/python/mslv/_core.pyi"
echo "wrote python/mslv/_core.pyi"
