#!/usr/bin/env bash
# Builds the libFuzzer targets (fuzz/) with clang, ASan and UBSan into build-san/ (the sanitizer
# build of scripts/sanitize.sh) and runs each
# for SECONDS (default 60) from the seed corpus: the repository's seeds (fuzz/corpus/) plus the
# shipped missions and tables. Prints executions and coverage per target; a crash, leak or
# sanitizer report fails the run and leaves the input in build-san/artifacts/.
#
#   scripts/fuzz.sh [SECONDS]            the short run the test command makes (SECONDS = 45 there)
#   scripts/fuzz.sh 3600                 a long run (an hour per target)
#   MSLV_FUZZ_JOBS=2 scripts/fuzz.sh 600 two fuzzing processes per target
# The working corpus grows in build-san/corpus/<target>/ and is kept between runs.
set -euo pipefail
ROOT="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
SECONDS_PER_TARGET="${1:-60}"
BUILD="${MSLV_SAN_BUILD_DIR:-$ROOT/build-san}"
JOBS="${MSLV_FUZZ_JOBS:-1}"
JOBS_ARGS=()
if [ "$JOBS" -gt 1 ]; then JOBS_ARGS=(-jobs="$JOBS" -workers="$JOBS"); fi
command -v clang++ >/dev/null || { echo "fuzz.sh: clang++ not found (apt-get install clang libclang-rt-14-dev libfuzzer-14-dev libomp-14-dev)" >&2; exit 2; }

"$ROOT/scripts/configure-san.sh" "$BUILD"   # the sanitizer build, with clang: fuzzers included
cmake --build "$BUILD" --target fuzz_mission_loader fuzz_csv_table fuzz_mission_values

mkdir -p "$BUILD/corpus" "$BUILD/artifacts"
seed() {  # seed <target>: the working corpus, filled from the seeds on the first run
  local dir="$BUILD/corpus/$1"
  mkdir -p "$dir"
  local seeds="$ROOT/fuzz/corpus/${1#fuzz_}"  # fuzz/corpus/mission_loader/ seeds fuzz_mission_loader
  if [ -d "$seeds" ]; then cp -n "$seeds"/* "$dir/"; fi
  case "$1" in
    fuzz_mission_loader)
      for m in "$ROOT"/data/missions/*.toml; do  # tables resolve against data/ in the target
        sed 's|"\.\./aero/|"aero/|g' "$m" > "$dir/shipped_$(basename "$m")"
      done ;;
    fuzz_csv_table)
      for t in "$ROOT"/data/aero/*.csv; do { printf '\000'; cat "$t"; } > "$dir/shipped_$(basename "$t")"; done ;;
    fuzz_mission_values)
      python3 - "$dir" <<'PY'
import struct, sys, os
d = sys.argv[1]
for k, recs in enumerate([[], [(3, 1e308)], [(10, float("nan")), (11, -1.0)], [(40, 1e-300), (2, 0.0)]]):
    with open(os.path.join(d, f"seed{k}"), "wb") as f:
        f.write(bytes([k % 3]))
        for which, value in recs:
            f.write(struct.pack("<Hd", which, value))
PY
      ;;
  esac
  echo "$dir"
}

export ASAN_OPTIONS="detect_leaks=1:abort_on_error=1:symbolize=1"
export UBSAN_OPTIONS="print_stacktrace=1:halt_on_error=1"
status=0
summary=()
for target in fuzz_mission_loader fuzz_csv_table fuzz_mission_values; do
  corpus="$(seed "$target")"
  extra=()
  [ "$target" = fuzz_mission_loader ] && extra+=(-dict="$ROOT/fuzz/mission.dict" -max_len=8192)
  [ "$target" = fuzz_csv_table ] && extra+=(-max_len=4096)
  log="$BUILD/artifacts/$target.log"
  rm -f "$BUILD"/artifacts/fuzz-*.log  # the per-worker logs of an earlier -jobs run
  echo "fuzz.sh: $target for ${SECONDS_PER_TARGET} s (log $log)" >&2
  set +e
  (cd "$BUILD/artifacts" && "$BUILD/fuzz/$target" ${extra[@]+"${extra[@]}"} -max_total_time="$SECONDS_PER_TARGET" \
     -timeout=25 -rss_limit_mb=4096 -print_final_stats=1 ${JOBS_ARGS[@]+"${JOBS_ARGS[@]}"} \
     -artifact_prefix="$BUILD/artifacts/$target-" "$corpus") > "$log" 2>&1
  rc=$?
  set -e
  logs=("$log")  # with -jobs, each worker has its own fuzz-N.log
  for f in "$BUILD"/artifacts/fuzz-*.log; do [ -e "$f" ] && logs+=("$f"); done
  execs=$(awk '/stat::number_of_executed_units/ {s += $2} END {print s + 0}' "${logs[@]}")
  cov=$(awk '{for (i = 1; i < NF; ++i) if ($i == "cov:") c = $(i + 1)} END {print c + 0}' "$log")
  ft=$(awk '{for (i = 1; i < NF; ++i) if ($i == "ft:") f = $(i + 1)} END {print f + 0}' "$log")
  units=$(ls "$corpus" | wc -l)
  line="$target: $execs executions, coverage $cov edges ($ft features), corpus $units inputs, exit $rc"
  summary+=("$line")
  if [ $rc -ne 0 ]; then
    status=1
    echo "fuzz.sh: $target FAILED; the end of its log:" >&2
    tail -40 "$log" >&2
  fi
done
printf 'fuzz.sh: %s\n' "${summary[@]}"
exit $status
