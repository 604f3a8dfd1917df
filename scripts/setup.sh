#!/usr/bin/env bash
# Installs what the build needs (Debian 12 / Ubuntu packages) when it is missing, then
# configures and builds into build/. Called by scripts/run-default.sh and scripts/test.sh.
#
#   setup.sh [--packages-only] [--test-tools] [--venv DIR [--extras EXTRAS]]
#            [--lean-sundials [--enable-deb-src | --sundials-source DIR]]
#
# --packages-only  install the Debian packages, skip the C++ build in build/
# --test-tools     also install what the tests need beyond the build: valgrind, and clang with
#                  its sanitizer and libFuzzer runtimes (and OpenMP, which SUNDIALS' CMake package
#                  asks for) for scripts/fuzz.sh
# --venv DIR       also make DIR a Python venv with the mslv package pip-installed into it
#                  (created if missing; reinstalled only when the sources changed). pip builds
#                  in build-py/<name of DIR>, kept between runs.
# --extras E       pip extras to install with it, e.g. "test,pandas"
# --lean-sundials  do not install libsundials-dev (which pulls in OpenMPI, PETSc, HDF5 and about
#                  250 packages): build CVODE/CVODES alone from source into build-sundials/prefix
#                  (scripts/build-sundials.sh: static, -O3, about 20 s) and build mslv and the
#                  Python package against it. The source is Debian's package, which needs deb-src
#                  entries in the apt sources: --enable-deb-src consents to adding them; or
#                  --sundials-source DIR names a SUNDIALS source tree. MSLV_LEAN_SUNDIALS=1 and
#                  MSLV_ENABLE_DEB_SRC=1 in the environment are the same as the two flags (for
#                  scripts/run-default.sh).
set -euo pipefail
ROOT="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
BUILD_DIR="${MSLV_BUILD_DIR:-$ROOT/build}"

BUILD_CPP=1
TEST_TOOLS=0
VENV=""
EXTRAS=""
LEAN="${MSLV_LEAN_SUNDIALS:-0}"
SUNDIALS_ARGS=()
if [ "${MSLV_ENABLE_DEB_SRC:-0}" = 1 ]; then SUNDIALS_ARGS+=(--enable-deb-src); fi
while [ $# -gt 0 ]; do
  case "$1" in
    --packages-only) BUILD_CPP=0 ;;
    --lean-sundials) LEAN=1 ;;
    --enable-deb-src) SUNDIALS_ARGS+=(--enable-deb-src) ;;
    --sundials-source) SUNDIALS_ARGS+=(--source "$2"); shift ;;
    --test-tools) TEST_TOOLS=1 ;;
    --venv) VENV="$2"; shift ;;
    --extras) EXTRAS="$2"; shift ;;
    *) echo "setup.sh: unknown option $1" >&2; exit 2 ;;
  esac
  shift
done

PACKAGES=(g++ cmake ninja-build libeigen3-dev libtomlplusplus-dev catch2 libcli11-dev
          python3 python3-venv python3-dev)
if [ "$LEAN" = 1 ]; then PACKAGES+=(gcc); else PACKAGES+=(libsundials-dev); fi
if [ "$TEST_TOOLS" = 1 ]; then PACKAGES+=(valgrind clang libclang-rt-14-dev libfuzzer-14-dev libomp-14-dev); fi
missing=()
for p in "${PACKAGES[@]}"; do
  dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "install ok installed" || missing+=("$p")
done
if [ ${#missing[@]} -gt 0 ]; then
  echo "mslv setup: installing ${missing[*]}" >&2
  SUDO=""
  if [ "$(id -u)" -ne 0 ]; then SUDO="sudo"; fi
  $SUDO apt-get update -qq
  DEBIAN_FRONTEND=noninteractive $SUDO apt-get install -y -qq --no-install-recommends "${missing[@]}" >/dev/null
fi

SUNDIALS_CMAKE=()
SUNDIALS_PIP=()
if [ "$LEAN" = 1 ]; then
  prefix="$ROOT/build-sundials/prefix"
  if [ ! -f "$prefix/lib/cmake/sundials/SUNDIALSConfig.cmake" ]; then
    "$ROOT/scripts/build-sundials.sh" --prefix "$prefix" "${SUNDIALS_ARGS[@]}" >/dev/null
  fi
  SUNDIALS_CMAKE=(-DSUNDIALS_DIR="$prefix/lib/cmake/sundials")
  SUNDIALS_PIP=(--config-settings=cmake.define.SUNDIALS_DIR="$prefix/lib/cmake/sundials")
fi

if [ "$BUILD_CPP" = 1 ]; then
  cmake -S "$ROOT" -B "$BUILD_DIR" -G Ninja -DCMAKE_BUILD_TYPE=Release -DMSLV_WARNINGS_AS_ERRORS=ON \
    "${SUNDIALS_CMAKE[@]}" >/dev/null
  cmake --build "$BUILD_DIR"
fi

if [ -n "$VENV" ]; then
  PY="${MSLV_PYTHON:-python3}"
  if [ ! -x "$VENV/bin/python" ]; then
    echo "mslv setup: creating the Python venv $VENV" >&2
    "$PY" -m venv "$VENV"
  fi
  # Reinstall only when what the package is built from changed (or the extras did).
  stamp="$( (cd "$ROOT" && { echo "extras=$EXTRAS lean=$LEAN"; find CMakeLists.txt pyproject.toml cmake bindings python src include data \
             -type f ! -name '*.pyc' ! -path '*/__pycache__/*' -print0 | sort -z | xargs -0 sha1sum; }) | sha1sum | cut -d' ' -f1)"
  if [ "$(cat "$VENV/.mslv-stamp" 2>/dev/null || true)" != "$stamp" ]; then
    spec="$ROOT"
    if [ -n "$EXTRAS" ]; then spec="$ROOT[$EXTRAS]"; fi
    echo "mslv setup: pip install $spec into $VENV" >&2
    "$VENV/bin/python" -m pip install -q --disable-pip-version-check \
      --config-settings=build-dir="$ROOT/build-py/$(basename "$VENV")" "${SUNDIALS_PIP[@]}" "$spec"
    echo "$stamp" > "$VENV/.mslv-stamp"
  fi
fi
