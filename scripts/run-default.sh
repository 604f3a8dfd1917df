#!/usr/bin/env bash
# Main job: simulate the default mission into out/ (or the folder given): trajectory.csv,
# events.csv, summary.json (written by the C++ writers, the same bytes as mslv-run) and the
# plots in plots/ (PNG). Installs the Debian packages it misses and the mslv Python package
# into .venv/ (git-ignored; with pandas, for Result.to_pandas()), then runs `mslv run`.
set -euo pipefail
ROOT="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
OUT="${1:-$ROOT/out}"
VENV="${MSLV_VENV:-$ROOT/.venv}"
"$ROOT/scripts/setup.sh" --packages-only --venv "$VENV" --extras pandas  # pandas: Result.to_pandas()
mkdir -p "$OUT"
"$VENV/bin/mslv" run "$ROOT/data/missions/mslv_default.toml" -o "$OUT"
echo "wrote $OUT/trajectory.csv, $OUT/events.csv, $OUT/summary.json and $OUT/plots/*.png"
