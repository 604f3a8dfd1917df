#!/usr/bin/env bash
# Builds an optimised SUNDIALS (CVODE, CVODES and the serial N_Vector only; static, -O3, -fPIC)
# into a local prefix, for mslv to link instead of Debian's libsundials-dev, which is compiled
# without optimisation (docs/performance.md measures the difference). Nothing is installed
# system-wide; the default source build keeps using Debian's package.
#
#   scripts/build-sundials.sh [--source DIR] [--prefix DIR] [--enable-deb-src] [--jobs N]
#
# --source DIR      a SUNDIALS source tree (any 6.x or 7.x release: the folder holding its
#                   top-level CMakeLists.txt). Without it, the source of the Debian package (the
#                   installed libsundials-dev's version, else apt's candidate) is fetched with
#                   `apt-get source sundials`, which needs deb-src entries in the apt sources.
# --enable-deb-src  explicit consent to add them: writes /etc/apt/sources.list.d/mslv-deb-src.sources
#                   (a deb-src copy of the Debian entries already configured) and runs
#                   apt-get update. Without this flag the apt sources are never changed.
# --prefix DIR      where to install (default: build-sundials/prefix in the repository)
# --jobs N          parallel compile jobs (default 2)
#
# Then build mslv against it (the script prints these lines):
#   cmake -S . -B build-opt -G Ninja -DCMAKE_BUILD_TYPE=Release -DSUNDIALS_DIR=PREFIX/lib/cmake/sundials
#   pip install . --config-settings=cmake.define.SUNDIALS_DIR=PREFIX/lib/cmake/sundials
# bench/run.sh measures both engines side by side when the prefix exists.
set -euo pipefail
ROOT="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
WORK="$ROOT/build-sundials"
PREFIX="$WORK/prefix"
SOURCE=""
DEB_SRC=0
JOBS=2
while [ $# -gt 0 ]; do
  case "$1" in
    --source) SOURCE="$(cd "$2" && pwd)"; shift ;;
    --prefix) mkdir -p "$2"; PREFIX="$(cd "$2" && pwd)"; shift ;;
    --enable-deb-src) DEB_SRC=1 ;;
    --jobs) JOBS="$2"; shift ;;
    -h|--help) sed -n '2,22p' "$0" | sed 's/^# \{0,1\}//'; exit 0 ;;
    *) echo "build-sundials.sh: unknown option $1 (see --help)" >&2; exit 2 ;;
  esac
  shift
done
say() { echo "[sundials] $*" >&2; }
SUDO=""
if [ "$(id -u)" -ne 0 ]; then SUDO="sudo"; fi
mkdir -p "$WORK"

if [ -z "$SOURCE" ]; then
  # The version of the installed libsundials-dev (its headers match), else the one apt would
  # install (the lean path, scripts/setup.sh --lean-sundials, never installs it).
  version="$(dpkg-query -W -f='${Version}' libsundials-dev 2>/dev/null || true)"
  if [ -z "$version" ]; then
    version="$(apt-cache policy libsundials-dev 2>/dev/null | awk '/Candidate:/ { print $2 }')"
    [ "$version" != "(none)" ] || version=""
  fi
  [ -n "$version" ] || { echo "build-sundials.sh: apt knows no libsundials-dev (run apt-get update), or pass --source DIR" >&2; exit 2; }
  SOURCE="$(find "$WORK/debian" -mindepth 2 -maxdepth 2 -name CMakeLists.txt -printf '%h\n' 2>/dev/null | head -n1 || true)"
  if [ -z "$SOURCE" ] || [ "$(cat "$WORK/debian/.version" 2>/dev/null)" != "$version" ]; then
    # deb-src entries in the apt sources (enabled ones, in the files apt reads).
    has_deb_src() {
      grep -qsE '^[[:space:]]*deb-src[[:space:]]' /etc/apt/sources.list /etc/apt/sources.list.d/*.list ||
        grep -qsE '^[[:space:]]*Types:.*deb-src' /etc/apt/sources.list.d/*.sources
    }
    if ! has_deb_src; then
      if [ "$DEB_SRC" != 1 ]; then
        cat >&2 <<EOF
build-sundials.sh: apt has no deb-src entries, so 'apt-get source sundials' cannot fetch Debian's
source. Either rerun with --enable-deb-src (adds /etc/apt/sources.list.d/mslv-deb-src.sources, a
deb-src copy of your Debian entries, and runs apt-get update), or pass --source DIR with a
SUNDIALS source tree.
EOF
        exit 2
      fi
      say "adding deb-src entries (--enable-deb-src): /etc/apt/sources.list.d/mslv-deb-src.sources"
      tmp="$(mktemp)"
      # deb822 files: each enabled stanza whose Types include deb, as a deb-src stanza.
      for f in /etc/apt/sources.list.d/*.sources; do
        [ -f "$f" ] && [ "$(basename "$f")" != mslv-deb-src.sources ] || continue
        awk 'function flush() { if (deb && !off) { print "Types: deb-src"; printf "%s", body; print "" } body = ""; deb = 0; off = 0 }
             /^[[:space:]]*$/ { flush(); next }
             /^#/ { next }
             /^Types:/ { if ($0 ~ /(^|[[:space:]])deb([[:space:]]|$)/) deb = 1; next }
             /^Enabled:[[:space:]]*no/ { off = 1 }
             { body = body $0 "\n" }
             END { flush() }' "$f" >>"$tmp"
      done
      # one-line files: "deb [options] URI suite components... # comment"
      for f in /etc/apt/sources.list /etc/apt/sources.list.d/*.list; do
        [ -f "$f" ] || continue
        sed -e 's/#.*//' "$f" | awk '$1 == "deb" {
            i = 2; signed = ""
            if ($2 ~ /^\[/) {
              while (i <= NF) {
                if ($i ~ /^\[?signed-by=/) { s = $i; sub(/^\[?signed-by=/, "", s); sub(/\]$/, "", s); signed = s }
                if ($i ~ /\]$/) { i++; break }
                i++
              }
            }
            printf "Types: deb-src\nURIs: %s\nSuites: %s\nComponents:", $i, $(i + 1)
            for (k = i + 2; k <= NF; k++) printf " %s", $k
            printf "\n"; if (signed != "") printf "Signed-By: %s\n", signed; printf "\n" }' >>"$tmp"
      done
      [ -s "$tmp" ] || { echo "build-sundials.sh: found no Debian entries to copy; pass --source DIR" >&2; rm -f "$tmp"; exit 2; }
      $SUDO install -m 0644 "$tmp" /etc/apt/sources.list.d/mslv-deb-src.sources
      rm -f "$tmp"
      if ! $SUDO apt-get update -qq; then
        $SUDO rm -f /etc/apt/sources.list.d/mslv-deb-src.sources
        echo "build-sundials.sh: apt-get update failed with the deb-src entries (removed again); pass --source DIR" >&2
        exit 1
      fi
    fi
    command -v dpkg-source >/dev/null ||
      DEBIAN_FRONTEND=noninteractive $SUDO apt-get install -y -qq --no-install-recommends dpkg-dev >/dev/null
    rm -rf "$WORK/debian"
    mkdir -p "$WORK/debian"
    say "fetching the source of sundials $version (apt-get source)"
    (cd "$WORK/debian" && apt-get source -qq "sundials=$version" >/dev/null)
    echo "$version" >"$WORK/debian/.version"
    SOURCE="$(find "$WORK/debian" -mindepth 2 -maxdepth 2 -name CMakeLists.txt -printf '%h\n' | head -n1)"
  fi
fi
[ -f "$SOURCE/CMakeLists.txt" ] || { echo "build-sundials.sh: $SOURCE has no CMakeLists.txt: not a SUNDIALS source tree" >&2; exit 2; }

say "building CVODE and CVODES from $SOURCE into $PREFIX"
start=$SECONDS
rm -rf "$WORK/obj"
cmake -S "$SOURCE" -B "$WORK/obj" -G Ninja -DCMAKE_BUILD_TYPE=Release \
  -DCMAKE_C_FLAGS_RELEASE="-O3 -DNDEBUG" -DCMAKE_POSITION_INDEPENDENT_CODE=ON \
  -DCMAKE_INSTALL_PREFIX="$PREFIX" -DCMAKE_INSTALL_LIBDIR=lib \
  -DBUILD_SHARED_LIBS=OFF -DBUILD_STATIC_LIBS=ON \
  -DBUILD_CVODE=ON -DBUILD_CVODES=ON -DBUILD_ARKODE=OFF -DBUILD_IDA=OFF -DBUILD_IDAS=OFF -DBUILD_KINSOL=OFF \
  -DBUILD_FORTRAN_MODULE_INTERFACE=OFF -DENABLE_MPI=OFF -DENABLE_OPENMP=OFF -DENABLE_PTHREAD=OFF \
  -DEXAMPLES_ENABLE_C=OFF -DEXAMPLES_ENABLE_CXX=OFF -DEXAMPLES_INSTALL=OFF -DBUILD_BENCHMARKS=OFF \
  -DSUNDIALS_BUILD_WITH_MONITORING=OFF -DSUNDIALS_BUILD_WITH_PROFILING=OFF >"$WORK/configure.log" 2>&1 \
  || { echo "build-sundials.sh: configure failed, see $WORK/configure.log" >&2; exit 1; }
cmake --build "$WORK/obj" -j"$JOBS" >"$WORK/build.log" 2>&1 \
  || { echo "build-sundials.sh: build failed, see $WORK/build.log" >&2; exit 1; }
cmake --install "$WORK/obj" >/dev/null
rm -rf "$WORK/obj"
say "done in $((SECONDS - start)) s: $PREFIX"
echo "SUNDIALS_DIR=$PREFIX/lib/cmake/sundials"
echo "  cmake -S $ROOT -B $ROOT/build-opt -G Ninja -DCMAKE_BUILD_TYPE=Release -DSUNDIALS_DIR=$PREFIX/lib/cmake/sundials"
echo "  pip install $ROOT --config-settings=cmake.define.SUNDIALS_DIR=$PREFIX/lib/cmake/sundials"
