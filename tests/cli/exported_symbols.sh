#!/usr/bin/env bash
# The shared libmslv exports its C API and its C++ API (namespace mslv) and nothing of the
# libraries inside it (toml++, a static SUNDIALS) or of anything else (cmake/mslv.map).
set -u
LIB="$1"
fail() { echo "FAIL: $*"; exit 1; }
syms="$(nm -DC --defined-only "$LIB")" || fail "nm $LIB"
for s in mslv_create_from_file mslv_advance_to mslv_navigation_state mslv_restore_state 'mslv::Simulation::advance_to' \
         'mslv::load_mission' 'mslv::library_version' 'typeinfo for mslv::ConfigError'; do
  grep -qF -- "$s" <<< "$syms" || fail "$LIB does not export $s"
done
if grep -E ' (toml::|SUN|N_V|CVode|cvode)' <<< "$syms" | head -3 | grep -q .; then
  fail "$LIB exports private symbols: $(grep -E ' (toml::|SUN|N_V|CVode|cvode)' <<< "$syms" | head -3)"
fi
# Every defined dynamic symbol belongs to the API: mslv's namespace (also as a template argument)
# or the C API.
other="$(grep -vE 'mslv::|mslv_' <<< "$syms" | grep -vE ' [A-Za-z] (_init|_fini)$' | head -5)"
[ -z "$other" ] || fail "$LIB exports symbols outside the API: $other"
echo "exported symbols: $(wc -l <<< "$syms") defined, all of the API"
