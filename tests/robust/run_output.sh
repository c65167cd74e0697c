#!/usr/bin/env bash
# A single `trackdyn run` never leaves an incomplete file at its final path (issue 9, finding 5): it writes
# OUT.part and renames it once closed; `-o X.part` is written as given; SIGINT and SIGTERM close the file (status
# partial, left as OUT.part: only a complete run takes the final path) and exit 130 and 143 (finding 9); SIGKILL leaves only OUT.part, and an earlier OUT untouched.
# usage: run_output.sh TRACKDYN SOURCE_DIR
td=$1; src=$2
source "$(dirname "$0")/common.sh"

# Complete: the final file, no .part.
"$td" run tiny.toml -o out.h5 > run.txt || fail "run exited $?"
grep -q "^Wrote out.h5 (complete" run.txt || { cat run.txt; fail "no 'Wrote out.h5 (complete'"; }
[ -f out.h5 ] && [ ! -e out.h5.part ] || fail "expected out.h5 and no out.h5.part"
[ "$(attr out.h5 status)" = complete ] || fail "out.h5 is not complete"

# -o X.part: written as given, no X.part.part, no X.
"$td" run tiny.toml -o given.part > /dev/null || fail "run -o given.part exited $?"
[ -f given.part ] && [ ! -e given.part.part ] && [ ! -e given ] || fail "-o given.part: wrong files: $(ls)"
[ "$(attr given.part status)" = complete ] || fail "given.part is not complete"

# SIGKILL during a long run: out.h5 keeps the earlier complete run; only out.h5.part is new.
hash_before=$(attr out.h5 case_hash)
"$td" run long.toml -o out.h5 > killed.txt 2>&1 &
pid=$!
wait_for out.h5.part
sleep 0.5
kill -KILL "$pid"; wait "$pid" 2> /dev/null || true
[ "$(attr out.h5 status)" = complete ] && [ "$(attr out.h5 case_hash)" = "$hash_before" ] ||
  fail "after kill -9 out.h5 is not the earlier complete file"
[ "$(attr out.h5.part status)" != complete ] || fail "the killed run's .part says complete"
"$td" run long.toml -o fresh.h5 > /dev/null 2>&1 &
pid=$!
wait_for fresh.h5.part
sleep 0.5
kill -KILL "$pid"; wait "$pid" 2> /dev/null || true
[ ! -e fresh.h5 ] || fail "kill -9 left a file at the final path fresh.h5"

# SIGINT and SIGTERM: exit 128 + signal; the file is closed and marked partial, and stays OUT.part.
for sig in INT TERM; do
  want=$([ $sig = INT ] && echo 130 || echo 143)
  "$td" run long.toml -o sig$sig.h5 > sig$sig.txt 2>&1 &
  pid=$!
  wait_for sig$sig.h5.part
  sleep 0.5
  kill -$sig "$pid"
  rc=0; wait "$pid" || rc=$?
  [ "$rc" -eq "$want" ] || { cat sig$sig.txt; fail "SIG$sig: expected exit $want, got $rc"; }
  grep -q "^Wrote sig$sig.h5.part (partial" sig$sig.txt || { cat sig$sig.txt; fail "SIG$sig: no 'Wrote ....part (partial'"; }
  [ ! -e sig$sig.h5 ] && [ "$(attr sig$sig.h5.part status)" = partial ] || fail "SIG$sig: expected a closed partial .part and no final file"
done
echo "robust_run_output: ok"
