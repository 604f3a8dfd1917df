#!/usr/bin/env bash
# Every benchmark in one command (docs/performance.md): builds what is missing, runs the C++,
# Python and scipy measurements, prints the table and writes bench/results.json.
#
#   bench/run.sh            # the full set, a few minutes
#   bench/run.sh --quick    # fewer repetitions and ladder points (a smoke run, about 2 minutes)
#
# Environment: MSLV_BUILD_DIR (default build/), MSLV_BENCH_PYTHON=0 to skip the Python package,
# MSLV_BENCH_JOBS (default 1: the machine is small and shared) for the compiles,
# MSLV_SUNDIALS_PREFIX (default build-sundials/prefix): an optimised SUNDIALS from
# scripts/build-sundials.sh; when present the engine is also built against it (in BUILD-opt) and
# measured side by side.
set -euo pipefail
ROOT="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
BUILD="${MSLV_BUILD_DIR:-$ROOT/build}"
VENV="$BUILD/bench-venv"
JOBS="${MSLV_BENCH_JOBS:-1}"
say() { echo "[bench] $*" >&2; }

# 1. The C++ targets: bench_mslv (in-process benchmarks) and mslv-run (the process). Configure
#    the build folder first if it has never been configured (scripts/setup.sh's settings).
if [ ! -f "$BUILD/CMakeCache.txt" ]; then
  say "configuring $BUILD"
  cmake -S "$ROOT" -B "$BUILD" -G Ninja -DCMAKE_BUILD_TYPE=Release >/dev/null
fi
say "building bench_mslv and mslv-run (-j$JOBS)"
cmake --build "$BUILD" --target bench_mslv mslv-run -j"$JOBS" >/dev/null

# 1b. The same engine on the optimised SUNDIALS (scripts/build-sundials.sh), side by side, when
#     that has been built (MSLV_SUNDIALS_PREFIX, default build-sundials/prefix).
OPT_ARGS=()
PREFIX="${MSLV_SUNDIALS_PREFIX:-$ROOT/build-sundials/prefix}"
if [ -f "$PREFIX/lib/cmake/sundials/SUNDIALSConfig.cmake" ]; then
  OPT="$BUILD-opt"
  if [ ! -f "$OPT/CMakeCache.txt" ]; then
    say "configuring $OPT against $PREFIX"
    cmake -S "$ROOT" -B "$OPT" -G Ninja -DCMAKE_BUILD_TYPE=Release -DSUNDIALS_DIR="$PREFIX/lib/cmake/sundials" >/dev/null
  fi
  say "building bench_mslv and mslv-run in $OPT (optimised SUNDIALS)"
  cmake --build "$OPT" --target bench_mslv mslv-run -j"$JOBS" >/dev/null
  OPT_ARGS=(--opt-build "$OPT")
else
  say "no optimised SUNDIALS at $PREFIX (scripts/build-sundials.sh builds one): Debian's only"
fi

# 2. The venv: numpy and scipy for the baseline; the mslv package, rebuilt from this tree so that
#    Python and C++ measure the same engine (incremental: build/bench-py keeps the objects).
if [ ! -x "$VENV/bin/python" ]; then
  say "creating $VENV"
  python3 -m venv "$VENV"
fi
if ! "$VENV/bin/python" -c "import numpy, scipy" 2>/dev/null; then
  say "installing numpy and scipy into $VENV"
  "$VENV/bin/pip" install -q --disable-pip-version-check numpy scipy
fi
if [ "${MSLV_BENCH_PYTHON:-1}" != "0" ]; then
  if ! "$VENV/bin/python" -c "import scikit_build_core, pybind11" 2>/dev/null; then
    "$VENV/bin/pip" install -q --disable-pip-version-check "scikit-build-core>=0.10" "pybind11>=2.12"
  fi
  say "building the mslv Python package into $VENV (incremental)"
  if ! CMAKE_BUILD_PARALLEL_LEVEL="$JOBS" "$VENV/bin/pip" install -q --disable-pip-version-check --no-deps \
       --no-build-isolation --config-settings=build-dir="$BUILD/bench-py" "$ROOT" >"$BUILD/bench-pip.log" 2>&1; then
    say "the Python package did not build (see $BUILD/bench-pip.log); its row will say so"
    "$VENV/bin/pip" uninstall -q -y mslv >/dev/null 2>&1 || true
  fi
else
  "$VENV/bin/pip" uninstall -q -y mslv >/dev/null 2>&1 || true
fi

# 3. Everything else.
exec "$VENV/bin/python" "$ROOT/bench/run_all.py" --build "$BUILD" "${OPT_ARGS[@]}" --out "$ROOT/bench/results.json" "$@"
