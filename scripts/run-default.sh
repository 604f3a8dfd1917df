#!/usr/bin/env bash
# Main job: build if needed, then simulate the default mission into out/ (or the folder given):
# trajectory.csv, events.csv, summary.json.
set -euo pipefail
ROOT="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
OUT="${1:-$ROOT/out}"
"$ROOT/scripts/setup.sh"
mkdir -p "$OUT"
"${MSLV_BUILD_DIR:-$ROOT/build}/mslv-run" "$ROOT/data/missions/mslv_default.toml" \
  -o "$OUT/trajectory.csv" --events "$OUT/events.csv" --summary "$OUT/summary.json"
echo "wrote $OUT/trajectory.csv, $OUT/events.csv, $OUT/summary.json"
