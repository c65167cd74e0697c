#!/usr/bin/env bash
# Tests 2 and 3: a sweep stopped by SIGTERM midway and rerun completes, reuses the finished cases (their files keep
# their mtime and the log says "reused") and its summary has every row once; then a changed sweep value recomputes
# only its cases, and a changed case value recomputes every case.
# usage: sweep_resume.sh TRACKDYN SOURCE_DIR
set -euo pipefail
td=$1; src=$2
export TRACKDYN_SOURCE_DIR=$src
py=$src/.venv/bin/python  # the package (sweep_check.py reads through it) as scripts/install_python.sh installed it
check="$py $src/tests/sweep/sweep_check.py"
work=$(mktemp -d); trap 'rm -rf "$work"' EXIT
cd "$work"
cp "$src/tests/sweep/tiny.toml" case.toml

# --- 2: SIGTERM after the first finished case (one job, so most cases are still to come).
"$td" sweep case.toml -o out --jobs 1 > first.out 2>&1 &
pid=$!
for _ in $(seq 1 1200); do
  compgen -G "out/base__*.h5" > /dev/null && break
  sleep 0.05
done
compgen -G "out/base__*.h5" > /dev/null || { cat first.out; echo "no case finished within 60 s"; exit 1; }
kill -TERM "$pid"
rc=0; wait "$pid" || rc=$?
cat first.out
[ "$rc" -eq 143 ] || { echo "a sweep stopped by SIGTERM must exit 143, got $rc"; exit 1; }
grep -q "stopped by a signal" first.out
# The summary of what is complete: 9 rows, at least one complete, at least one never started, nothing failed.
$check rows out/summary.csv 9 "complete>=1" "not_run>=1" failed=0
$check rows out/summary.h5 9 "complete>=1" "not_run>=1" failed=0
$check mtimes out before.json
done_before=$($py -c 'import json; print(len(json.load(open("before.json"))))')

sleep 0.02  # a rewritten file would get a later mtime
"$td" sweep case.toml -o out --jobs 2 > second.out 2>&1
cat second.out
reused=$(grep -c "reused" second.out || true)
[ "$reused" -eq "$done_before" ] || { echo "expected $done_before reused cases, got $reused"; exit 1; }
$check unchanged before.json out
$check rows out/summary.csv 9 complete=9
$check rows out/summary.h5 9 complete=9
ls out/*.part 2> /dev/null && { echo "stale .part files left"; exit 1; }

# --- 3a: one sweep value changed (140 -> 150 km/h): its 3 cases run, the other 6 are reused.
$check mtimes out before.json
sed -i 's/"140 km\/h"/"150 km\/h"/' case.toml
"$td" sweep case.toml -o out --jobs 2 > third.out 2>&1
cat third.out
[ "$(grep -c "reused" third.out || true)" -eq 6 ] || { echo "expected 6 reused cases"; exit 1; }
[ "$(grep -c ": complete, " third.out || true)" -eq 3 ] || { echo "expected 3 computed cases"; exit 1; }
$check unchanged before.json out base__speed-60kmh__a.pad.stiffness-80kNmm.h5 \
  base__speed-100kmh__a.pad.stiffness-200kNmm.h5
$check rows out/summary.csv 9 complete=9
$check column out/summary.csv simulation.speed "$($py -c 'print(60/3.6)')" "$($py -c 'print(100/3.6)')" \
  "$($py -c 'print(150/3.6)')"

# --- 3b: a value outside [sweep] changed (ballast stiffness): every case is recomputed.
sed -i 's/stiffness = "180 kN\/mm"/stiffness = "200 kN\/mm"/' case.toml
grep -q '"200 kN/mm", damping = "60 kNs/m"' case.toml
"$td" sweep case.toml -o out --jobs 2 > fourth.out 2>&1
cat fourth.out
[ "$(grep -c "reused" fourth.out || true)" -eq 0 ] || { echo "a changed case must not be reused"; exit 1; }
[ "$(grep -c ": complete, " fourth.out || true)" -eq 9 ] || { echo "expected 9 computed cases"; exit 1; }
$check rows out/summary.h5 9 complete=9
echo "sweep_resume: ok"
