#!/usr/bin/env bash
# Configures the sanitizer build shared by scripts/sanitize.sh and scripts/fuzz.sh: ASan + UBSan,
# -O1 with line tables (quick to build, readable reports), clang with the fuzzers when clang is
# installed, gcc without them otherwise. The library is built shared (BUILD_SHARED_LIBS), so that
# the shared library, its exported symbols and the find_package consumer of it are tested too
# (the release build is static). Without precompiled headers: each file then compiles from its own
# includes, which checks that every header includes what it uses (the other builds force the
# precompiled ones in first; with clang they saved no measurable time here).
#   configure-san.sh BUILD_DIR
set -euo pipefail
ROOT="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
BUILD="$1"
compiler=(-DCMAKE_CXX_COMPILER=g++ -DCMAKE_C_COMPILER=gcc -DMSLV_BUILD_FUZZERS=OFF)
if command -v clang++ >/dev/null; then
  compiler=(-DCMAKE_CXX_COMPILER=clang++ -DCMAKE_C_COMPILER=clang -DMSLV_BUILD_FUZZERS=ON)
fi
cmake -S "$ROOT" -B "$BUILD" -G Ninja "${compiler[@]}" -DCMAKE_BUILD_TYPE=RelWithDebInfo \
  "-DCMAKE_CXX_FLAGS_RELWITHDEBINFO=-O1 -g1 -DNDEBUG" -DMSLV_SANITIZE=address,undefined \
  -DMSLV_BUILD_BENCH=OFF -DMSLV_BUILD_PYTHON=OFF -DMSLV_WARNINGS_AS_ERRORS=ON -DBUILD_SHARED_LIBS=ON \
  -DCMAKE_DISABLE_PRECOMPILE_HEADERS=ON >/dev/null
