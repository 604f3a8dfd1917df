#!/usr/bin/env bash
# The C++ tests, the CLI tests, the hostile corpus and the find_package consumer, built with
# AddressSanitizer and UndefinedBehaviorSanitizer into build-san/ (toml++ compiled in from its
# headers so that the parser is instrumented too) and run through ctest; any sanitizer report
# fails. With clang (the test command installs it) the same build also holds the libFuzzer
# targets that scripts/fuzz.sh runs; without it, gcc builds everything but the fuzzers.
#   scripts/sanitize.sh            (the test command runs it)
set -euo pipefail
ROOT="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
BUILD="${MSLV_SAN_BUILD_DIR:-$ROOT/build-san}"
"$ROOT/scripts/configure-san.sh" "$BUILD"
cmake --build "$BUILD"
export ASAN_OPTIONS="detect_leaks=1:abort_on_error=1:strict_string_checks=1:detect_stack_use_after_return=1"
export UBSAN_OPTIONS="print_stacktrace=1:halt_on_error=1"
ctest --test-dir "$BUILD" --output-on-failure --parallel 2
