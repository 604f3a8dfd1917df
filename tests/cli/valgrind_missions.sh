#!/usr/bin/env bash
# Every shipped mission through mslv-run under valgrind memcheck: no invalid access, no use of
# uninitialised memory, no definite leak (exit 99 on any error).
set -u
BIN="$1"; DATA="$2"; WORK="$3"
rm -rf "$WORK"; mkdir -p "$WORK"
status=0
for m in "$DATA"/missions/*.toml; do
  name=$(basename "$m" .toml)
  valgrind --quiet --error-exitcode=99 --leak-check=full --errors-for-leak-kinds=definite \
    "$BIN" "$m" -q -o "$WORK/$name.csv" --events "$WORK/$name.events.csv" --summary "$WORK/$name.json" \
    2> "$WORK/$name.valgrind.txt"
  rc=$?
  if [ $rc -ne 0 ]; then
    echo "FAIL: $name: exit $rc under valgrind"; cat "$WORK/$name.valgrind.txt"; status=1
  else
    echo "ok: $name valgrind-clean"
  fi
done
exit $status
