#!/usr/bin/env bash
# Builds a binary wheel of the mslv package that carries what it links: toml++ compiled in from
# its headers, SUNDIALS' CVODES copied in by auditwheel (or linked statically with --sundials), so
# that `pip install` of the wheel works on a machine without the Debian development packages (or
# SUNDIALS at all) and takes seconds.
#
#   scripts/build-wheel.sh [--out DIR] [--sundials PREFIX] [--python PY]
#
# --out DIR         where the wheel goes (default: dist/ in the repository)
# --sundials PREFIX link the SUNDIALS installed under PREFIX instead of Debian's, e.g. the static
#                   -O3 build of scripts/build-sundials.sh (build-sundials/prefix): faster runs,
#                   and nothing of SUNDIALS left to bundle
# --python PY       the Python the wheel is for (default: python3); one wheel per Python version
#
# Steps: the Debian packages the build needs (scripts/setup.sh --packages-only); a tool venv in
# build/wheel-tools with auditwheel and patchelf from PyPI; `pip wheel` of this tree (build folder
# build-py/wheel, kept between runs); `auditwheel repair`, which copies the libraries into
# mslv.libs/, points the extension and the mslv-run executable at them and gives the wheel the
# manylinux tag its glibc symbols allow; then a check that nothing in the repaired wheel still
# needs a library outside the manylinux set. Prints the wheel's path on stdout.
set -euo pipefail
ROOT="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
OUT="$ROOT/dist"
SUNDIALS=""
PY="python3"
while [ $# -gt 0 ]; do
  case "$1" in
    --out) mkdir -p "$2"; OUT="$(cd "$2" && pwd)"; shift ;;
    --sundials) SUNDIALS="$(cd "$2" && pwd)"; shift ;;
    --python) PY="$2"; shift ;;
    -h|--help) sed -n '2,19p' "$0" | sed 's/^# \{0,1\}//'; exit 0 ;;
    *) echo "build-wheel.sh: unknown option $1 (see --help)" >&2; exit 2 ;;
  esac
  shift
done
say() { echo "[wheel] $*" >&2; }

"$ROOT/scripts/setup.sh" --packages-only
TOOLS="$ROOT/build/wheel-tools"
if [ ! -x "$TOOLS/bin/auditwheel" ]; then
  say "creating $TOOLS (auditwheel, patchelf)"
  "$PY" -m venv "$TOOLS"
  "$TOOLS/bin/python" -m pip install -q --disable-pip-version-check auditwheel patchelf
fi

RAW="$(mktemp -d "${TMPDIR:-/tmp}/mslv-wheel.XXXXXX")"
trap 'rm -rf "$RAW"' EXIT
# toml++ from its headers: only SUNDIALS is left to bundle (nothing with a static --sundials).
config=(--config-settings=build-dir="$ROOT/build-py/wheel-$(basename "$PY")"
        --config-settings=cmake.define.MSLV_TOML_HEADER_ONLY=ON)
if [ -n "$SUNDIALS" ]; then
  [ -d "$SUNDIALS/lib/cmake/sundials" ] || { echo "build-wheel.sh: no $SUNDIALS/lib/cmake/sundials (scripts/build-sundials.sh --prefix $SUNDIALS)" >&2; exit 2; }
  config+=(--config-settings=cmake.define.SUNDIALS_DIR="$SUNDIALS/lib/cmake/sundials")
fi
say "pip wheel (the C++ build takes a few minutes the first time)"
"$TOOLS/bin/python" -m pip wheel -q --disable-pip-version-check --no-deps "${config[@]}" -w "$RAW" "$ROOT" >&2
raw_wheel="$(ls "$RAW"/mslv-*.whl)"

say "auditwheel repair $(basename "$raw_wheel")"
mkdir -p "$RAW/repaired"
PATH="$TOOLS/bin:$PATH" "$TOOLS/bin/auditwheel" repair -w "$RAW/repaired" "$raw_wheel" >&2
wheel="$(ls "$RAW"/repaired/mslv-*.whl)"

# Nothing may still need a library from outside the wheel and the manylinux set: auditwheel show
# lists what the repaired wheel needs from the system.
"$TOOLS/bin/auditwheel" show "$wheel" > "$RAW/show.txt"
if grep -q "libsundials\|libtomlplusplus" "$RAW/show.txt"; then
  cat "$RAW/show.txt" >&2
  echo "build-wheel.sh: the repaired wheel still needs system SUNDIALS or toml++" >&2
  exit 1
fi
mkdir -p "$OUT"
rm -f "$OUT/$(basename "$wheel")"
mv "$wheel" "$OUT/"
say "$(grep -m1 'is consistent with' "$RAW/show.txt" || true)"
echo "$OUT/$(basename "$wheel")"
