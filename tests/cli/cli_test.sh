#!/usr/bin/env bash
# mslv-run end to end: outputs, exit codes, nothing half-written on failure.
set -u
BIN="$1"; DATA="$2"; WORK="$3"
rm -rf "$WORK"; mkdir -p "$WORK"
fail() { echo "FAIL: $*"; exit 1; }

"$BIN" --help > "$WORK/help.txt" || fail "--help exit $?"
grep -q -- "--events" "$WORK/help.txt" || fail "--help does not list --events"

"$BIN" "$DATA/missions/mslv_default.toml" -o "$WORK/t.csv" --events "$WORK/e.csv" --summary "$WORK/s.json" --dt 2 2> "$WORK/err.txt"
rc=$?; [ $rc -eq 0 ] || fail "good mission exit $rc: $(cat "$WORK/err.txt")"
head -1 "$WORK/t.csv" | grep -q '^t_s,phase,stage,event,alt_m,' || fail "trajectory header"
head -1 "$WORK/e.csv" | grep -q '^index,name,trigger,t_s' || fail "events header"
grep -q '"status": "orbit"' "$WORK/s.json" || fail "summary status"
grep -q 'orbit reached' "$WORK/err.txt" || fail "summary line on stderr"
# --dt 2: the grid rows (event column 0) are 2 s apart
awk -F, 'NR>1 && $4==0 {print $1}' "$WORK/t.csv" | head -3 | tr '\n' ' ' | grep -q '^0 2 4 ' || fail "--dt grid"
ls -a "$WORK" | grep -q '\.part-' && fail "temporary file left behind"

# bad input: exit 2, message names file, line and key, no output written
cat > "$WORK/bad.toml" <<'TOML'
[vehicle]
payload_mass_kg = 10
[[vehicle.stage]]
inert_mass_kg = 100
propellant_mass_kg = 500
isp_vac_s = -3
thrust_vac_N = 1e4
diameter_m = 1
[[flight.phase]]
thrust = true
TOML
"$BIN" "$WORK/bad.toml" -o "$WORK/bad.csv" 2> "$WORK/bad_err.txt"
rc=$?; [ $rc -eq 2 ] || fail "bad mission exit $rc (want 2)"
grep -q 'bad.toml:6: vehicle.stage\[1\].isp_vac_s' "$WORK/bad_err.txt" || fail "bad mission message: $(cat "$WORK/bad_err.txt")"
[ -e "$WORK/bad.csv" ] && fail "output written for a bad mission"

"$BIN" "$DATA/missions/mslv_default.toml" --dt 1e-5 -o "$WORK/tiny.csv" 2> "$WORK/tiny_err.txt"; rc=$?
[ $rc -eq 2 ] || fail "--dt 1e-5 exit $rc (want 2)"
grep -q 'mslv_default.toml: output.dt_s: invalid value 1e-05' "$WORK/tiny_err.txt" || fail "--dt message: $(cat "$WORK/tiny_err.txt")"
[ -e "$WORK/tiny.csv" ] && fail "output written for a refused --dt"
"$BIN" "$WORK/missing.toml" 2> /dev/null; rc=$?; [ $rc -eq 2 ] || fail "missing file exit $rc (want 2)"
"$BIN" "$DATA/missions/mslv_default.toml" --dt -1 2> /dev/null; rc=$?; [ $rc -eq 2 ] || fail "--dt -1 exit $rc (want 2)"
"$BIN" "$DATA/missions/mslv_default.toml" -o "$WORK/no/such/dir/t.csv" 2> "$WORK/io_err.txt"; rc=$?
[ $rc -ne 0 ] || fail "unwritable output accepted"
# a pipe (like /dev/null or /dev/stdout) is written in place, never renamed over
mkfifo "$WORK/pipe"
cat "$WORK/pipe" > "$WORK/from_pipe.csv" &
reader=$!
"$BIN" "$DATA/missions/curtis_n7.toml" -o "$WORK/pipe" -q || fail "writing to a FIFO exit $?"
wait $reader
[ -p "$WORK/pipe" ] || fail "the FIFO was replaced by a file"
head -1 "$WORK/from_pipe.csv" | grep -q '^t_s,' || fail "nothing arrived through the FIFO"
echo "cli tests passed"
