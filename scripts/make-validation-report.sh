#!/usr/bin/env bash
# Regenerates docs/validation.md and its plots (docs/validation/*.png, convergence.csv) from runs
# of mslv-run: formulations, convergence with rtol, VEGA events, Curtis table, US76.
#
# Uses the existing build (build/ or $MSLV_BUILD_DIR): builds it first only when mslv-run is
# missing (scripts/setup.sh) or older than the sources (cmake --build -j1). Creates, or reuses,
# a Python venv with numpy and matplotlib (from PyPI) in build/validation-venv.
#
#   ./scripts/make-validation-report.sh [--repeats N]    (N runs per case for the CPU time, default 5)
set -euo pipefail
ROOT="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
BUILD_DIR="${MSLV_BUILD_DIR:-$ROOT/build}"
EXE="$BUILD_DIR/mslv-run"
VENV="$BUILD_DIR/validation-venv"

if [ ! -x "$EXE" ]; then
  echo "make-validation-report: $EXE missing, building" >&2
  "$ROOT/scripts/setup.sh"
elif [ -n "$(find "$ROOT/src" "$ROOT/include" "$ROOT/CMakeLists.txt" -newer "$EXE" -print -quit)" ]; then
  echo "make-validation-report: $EXE is older than the sources, rebuilding" >&2
  cmake --build "$BUILD_DIR" -j1
fi

if ! "$VENV/bin/python" -c "import numpy, matplotlib" 2>/dev/null; then
  echo "make-validation-report: creating $VENV (numpy, matplotlib)" >&2
  if ! python3 -m venv "$VENV" 2>/dev/null; then
    # Debian's python3 lacks ensurepip until python3-venv is installed.
    SUDO=""
    if [ "$(id -u)" -ne 0 ]; then SUDO="sudo"; fi
    $SUDO apt-get update -qq
    DEBIAN_FRONTEND=noninteractive $SUDO apt-get install -y -qq --no-install-recommends python3-venv >/dev/null
    python3 -m venv --clear "$VENV"
  fi
  "$VENV/bin/pip" install -q --disable-pip-version-check numpy matplotlib
fi

# Matplotlib's cache and the run folders stay inside the build tree.
export MPLCONFIGDIR="$BUILD_DIR/validation-venv/mplconfig"
"$VENV/bin/python" "$ROOT/scripts/validation_report.py" --root "$ROOT" --exe "$EXE" "$@"
