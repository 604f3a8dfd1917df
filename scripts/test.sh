#!/usr/bin/env bash
# All tests: build (installing missing packages), then every test through ctest.
set -euo pipefail
ROOT="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
"$ROOT/scripts/setup.sh"
ctest --test-dir "${MSLV_BUILD_DIR:-$ROOT/build}" --output-on-failure
