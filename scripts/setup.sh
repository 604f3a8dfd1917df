#!/usr/bin/env bash
# Installs what the build needs (Debian 12 / Ubuntu packages) when it is missing, then
# configures and builds into build/. Sourced by scripts/run-default.sh and scripts/test.sh.
set -euo pipefail
ROOT="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
BUILD_DIR="${MSLV_BUILD_DIR:-$ROOT/build}"

PACKAGES=(g++ cmake ninja-build libeigen3-dev libsundials-dev libtomlplusplus-dev catch2 libcli11-dev)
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

cmake -S "$ROOT" -B "$BUILD_DIR" -G Ninja -DCMAKE_BUILD_TYPE=Release -DMSLV_WARNINGS_AS_ERRORS=ON >/dev/null
cmake --build "$BUILD_DIR"
