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

# --summary-only: the same summary (but its CPU time) on standard output, no trajectory
"$BIN" "$DATA/missions/mslv_default.toml" --dt 2 --summary-only --events "$WORK/e2.csv" > "$WORK/s2.json" 2> "$WORK/err2.txt"
rc=$?; [ $rc -eq 0 ] || fail "--summary-only exit $rc: $(cat "$WORK/err2.txt")"
diff <(grep -v cpu_time "$WORK/s.json") <(grep -v cpu_time "$WORK/s2.json") > /dev/null || fail "--summary-only summary differs"
cmp -s "$WORK/e.csv" "$WORK/e2.csv" || fail "--summary-only events differ"
"$BIN" "$DATA/missions/mslv_default.toml" --summary-only -o "$WORK/x.csv" 2> /dev/null
rc=$?; [ $rc -eq 2 ] || fail "--summary-only with -o exit $rc (want 2)"
# output.record_trajectory = false in the file: a summary-only run; with -o a clear error
sed -e 's/^dt_s = .*/dt_s = 2.0\nrecord_trajectory = false/' -e "s|\"\\.\\./aero/|\"$DATA/aero/|g" \
  "$DATA/missions/mslv_default.toml" > "$WORK/bare.toml"
grep -q '^record_trajectory = false' "$WORK/bare.toml" || fail "could not make the bare mission"
"$BIN" "$WORK/bare.toml" > "$WORK/s3.json" 2> "$WORK/bare_err.txt"; rc=$?
[ $rc -eq 0 ] || fail "record_trajectory = false exit $rc: $(cat "$WORK/bare_err.txt")"
diff <(grep -v cpu_time "$WORK/s.json" | grep -v '"mission"') <(grep -v cpu_time "$WORK/s3.json" | grep -v '"mission"') > /dev/null \
  || fail "record_trajectory = false: summary differs"
"$BIN" "$WORK/bare.toml" -o "$WORK/x.csv" 2> "$WORK/bare_err.txt"; rc=$?
[ $rc -eq 2 ] || fail "record_trajectory = false with -o exit $rc (want 2)"
grep -q 'output.record_trajectory' "$WORK/bare_err.txt" || fail "record_trajectory = false with -o message: $(cat "$WORK/bare_err.txt")"
[ -e "$WORK/x.csv" ] && fail "output written for record_trajectory = false with -o"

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
# outputs that alias each other or an input: refused before the run, nothing written or changed
M="$WORK/m/mission.toml"; mkdir -p "$WORK/m"; cp "$DATA/missions/mslv_default.toml" "$M"
sed -i "s|file = \"\.\./aero/|file = \"$DATA/aero/|" "$M"
sum_before=$(md5sum "$M" | cut -d' ' -f1)
"$BIN" "$M" -o "$WORK/same.csv" --events "$WORK/./same.csv" 2> "$WORK/alias_err.txt"; rc=$?
[ $rc -eq 2 ] || fail "-o X --events X exit $rc (want 2)"
grep -q -- '--events .*same.csv names the same file as -o/--output' "$WORK/alias_err.txt" || fail "alias message: $(cat "$WORK/alias_err.txt")"
[ -e "$WORK/same.csv" ] && fail "aliased output written"
"$BIN" "$M" -o "$WORK/s1.json" --summary "$WORK/m/../s1.json" 2> /dev/null; rc=$?; [ $rc -eq 2 ] || fail "-o X --summary X exit $rc"
"$BIN" "$M" -o "$M" 2> "$WORK/input_err.txt"; rc=$?
[ $rc -eq 2 ] || fail "-o MISSION exit $rc (want 2)"
grep -q 'names an input of the run' "$WORK/input_err.txt" || fail "input message: $(cat "$WORK/input_err.txt")"
[ "$(md5sum "$M" | cut -d' ' -f1)" = "$sum_before" ] || fail "the mission file was changed"
table=$(grep -o 'file = "[^"]*"' "$M" | head -1 | sed 's/file = "\(.*\)"/\1/')
[ -n "$table" ] || fail "the default mission names no table file"
cp "$table" "$WORK/table_copy.csv"
"$BIN" "$M" --events "$table" 2> /dev/null; rc=$?; [ $rc -eq 2 ] || fail "--events TABLE exit $rc (want 2)"
cmp -s "$table" "$WORK/table_copy.csv" || fail "the table file was changed"
# a later output that cannot be written: no earlier output appears; the message names the path given
"$BIN" "$M" -o "$WORK/first.csv" --summary "$WORK/nodir/s.json" 2> "$WORK/later_err.txt"; rc=$?
[ $rc -eq 2 ] || fail "unwritable --summary exit $rc (want 2)"
grep -q "cannot write $WORK/nodir/s.json" "$WORK/later_err.txt" || fail "later-output message: $(cat "$WORK/later_err.txt")"
[ -e "$WORK/first.csv" ] && fail "an earlier output was written although a later one failed"

# SIGINT / SIGTERM while outputs are being written: temporaries removed, exit 130 / 143, a message
for sig in INT TERM; do
  rm -f "$WORK/stuck"; mkfifo "$WORK/stuck"   # --events: a FIFO nobody reads, so the write blocks there
  "$BIN" "$M" -o "$WORK/sig.csv" --events "$WORK/stuck" -q 2> "$WORK/sig_err.txt" &
  pid=$!
  for _ in $(seq 300); do ls -a "$WORK" | grep -q '^\.sig\.csv\.part-' && break; sleep 0.1; done
  ls -a "$WORK" | grep -q '^\.sig\.csv\.part-' || fail "SIG$sig: no temporary seen"
  kill -s $sig $pid; wait $pid; rc=$?
  want=$([ $sig = INT ] && echo 130 || echo 143)
  [ $rc -eq $want ] || fail "SIG$sig exit $rc (want $want)"
  grep -q 'no output file was left half-written' "$WORK/sig_err.txt" || fail "SIG$sig message: $(cat "$WORK/sig_err.txt")"
  ls -a "$WORK" | grep -q '\.part-' && fail "SIG$sig left a temporary"
  [ -e "$WORK/sig.csv" ] && fail "SIG$sig left an output"
done
# --summary /dev/stdout redirected to a file: the file gets the summary, /dev/stdout stays a link
"$BIN" "$M" -q -o /dev/null --summary /dev/stdout > "$WORK/via_stdout.json" || fail "--summary /dev/stdout exit $?"
grep -q '"status": "orbit"' "$WORK/via_stdout.json" || fail "--summary /dev/stdout: no summary in the redirected file"
[ -L /dev/stdout ] || [ ! -e /dev/stdout ] || fail "/dev/stdout is no longer a link"
ls -a /dev | grep -q '\.part-' && fail "a temporary was left in /dev"

# --stream - --frame-hz 10: one CSV line per frame on standard output, the trajectory only to -o;
# the frames are the trajectory's states (its 1 s grid rows are every tenth frame)
"$BIN" "$M" --stream - --frame-hz 10 -o "$WORK/framed.csv" -q > "$WORK/frames.csv" 2> "$WORK/frames_err.txt"; rc=$?
[ $rc -eq 0 ] || fail "--stream - exit $rc: $(cat "$WORK/frames_err.txt")"
head -1 "$WORK/frames.csv" | grep -q '^t_s,phase,stage,lat_deg,lon_deg,alt_m,v_north_m_s,' || fail "--stream header"
awk -F, 'NR>1 && NR<5 {printf "%s ", $1}' "$WORK/frames.csv" | grep -q '^0 0.10000000000000001 0.20000000000000001 ' \
  || fail "--stream frame times: $(awk -F, 'NR>1 && NR<5 {printf "%s ", $1}' "$WORK/frames.csv")"
python3 - "$WORK/frames.csv" "$WORK/framed.csv" <<'PY' || fail "--stream frames do not match the trajectory"
import csv, sys
frames = list(csv.DictReader(open(sys.argv[1])))
rows = {float(r["t_s"]): r for r in csv.DictReader(open(sys.argv[2])) if r["event"] == "0"}
assert len(frames) > 5000, len(frames)
checked = 0
for f in frames:
    r = rows.get(float(f["t_s"]))  # frames at exactly a grid time (k * 0.1 s may round off it)
    if r is None:
        continue
    assert abs(float(f["alt_m"]) - float(r["alt_m"])) < 1e-6 * max(1.0, abs(float(r["alt_m"]))), (f["t_s"], f["alt_m"], r["alt_m"])
    assert abs(float(f["speed_m_s"]) - float(r["speed_m_s"])) < 1e-6 * max(1.0, float(r["speed_m_s"]))
    assert abs(float(f["pitch_deg"]) - float(r["pitch_deg"])) < 1e-6
    checked += 1
assert checked > 50, checked
PY
# Flown in frames, the flight is bit for bit the plain run's
"$BIN" "$M" -o "$WORK/plain.csv" -q || fail "plain run exit $?"
cmp -s "$WORK/plain.csv" "$WORK/framed.csv" || fail "--stream --frame-hz 10 changed the trajectory"
"$BIN" "$M" --stream - -o /dev/stdout 2> /dev/null > /dev/null; rc=$?
[ $rc -eq 2 ] || fail "--stream - -o /dev/stdout exit $rc (want 2)"
# --realtime 2000 --frame-hz 20 (573 s of flight in about 0.29 s of wall time): the pacing report
start=$(date +%s.%N)
"$BIN" "$M" --realtime 2000 --frame-hz 20 -o /dev/null 2> "$WORK/rt_err.txt"; rc=$?
end=$(date +%s.%N)
[ $rc -eq 0 ] || fail "--realtime exit $rc: $(cat "$WORK/rt_err.txt")"
grep -q 'paced at 2000 x real time: 114[0-9][0-9] frames at 20 Hz' "$WORK/rt_err.txt" || fail "--realtime report: $(cat "$WORK/rt_err.txt")"
python3 -c "import sys; sys.exit(0 if $end - $start >= 0.28 else 1)" || fail "--realtime 2000 finished early: $start .. $end"
"$BIN" "$M" --realtime 0 2> "$WORK/rt0_err.txt"; rc=$?
[ $rc -eq 2 ] || fail "--realtime 0 exit $rc (want 2)"
"$BIN" "$M" --stream udp:99999 -o /dev/null 2> "$WORK/udp_err.txt"; rc=$?
[ $rc -eq 2 ] || fail "--stream udp:99999 exit $rc (want 2)"
grep -q -- '--stream: .udp:99999.: give - (standard output) or udp:PORT' "$WORK/udp_err.txt" || fail "--stream message: $(cat "$WORK/udp_err.txt")"
"$BIN" "$M" --stream - --summary-only 2> "$WORK/so_err.txt" > /dev/null; rc=$?
[ $rc -eq 2 ] || fail "--stream - --summary-only exit $rc (want 2)"

echo "cli tests passed"
