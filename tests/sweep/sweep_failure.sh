#!/usr/bin/env bash
# Test 4: a design that fails at run time (a 1 ms rk4 step, rejected by run's stability check) is reported with
# the end of its log, the other cases complete, the summary is written and the sweep exits 2.
# usage: sweep_failure.sh TRACKDYN SOURCE_DIR
set -euo pipefail
td=$1; src=$2
export TRACKDYN_SOURCE_DIR=$src
py=$src/.venv/bin/python  # the package (sweep_check.py reads through it) as scripts/install_python.sh installed it
work=$(mktemp -d); trap 'rm -rf "$work"' EXIT
cd "$work"
rc=0
"$td" sweep "$src/tests/sweep/tiny_fail.toml" -o out --jobs 2 > out.txt 2>&1 || rc=$?
cat out.txt
[ "$rc" -eq 2 ] || { echo "expected exit status 2, got $rc"; exit 1; }
grep -q "coarse-step__speed-60kmh: failed: exit status 1" out.txt
grep -q "rk4 step too large" out.txt   # the last lines of the failed case's log are quoted
$py "$src/tests/sweep/sweep_check.py" rows out/summary.csv 4 complete=2 failed=2
$py "$src/tests/sweep/sweep_check.py" rows out/summary.h5 4 complete=2 failed=2
test -f out/base__speed-60kmh.h5
test -f out/base__speed-140kmh.h5
test ! -e out/coarse-step__speed-60kmh.h5
# A rerun reuses the two complete cases and tries the failed ones again.
rc=0
"$td" sweep "$src/tests/sweep/tiny_fail.toml" -o out --jobs 2 > again.txt 2>&1 || rc=$?
[ "$rc" -eq 2 ] || { echo "expected exit status 2 again, got $rc"; exit 1; }
[ "$(grep -c "reused" again.txt || true)" -eq 2 ] || { cat again.txt; echo "expected 2 reused cases"; exit 1; }
[ "$(grep -c ": failed: " again.txt || true)" -eq 2 ] || { cat again.txt; echo "expected 2 failed cases"; exit 1; }
echo "sweep_failure: ok"
