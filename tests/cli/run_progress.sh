#!/usr/bin/env bash
# `trackdyn run` off a terminal (issue 20): one line on stderr saying where it writes, then a progress line with
# its ETA each time another tenth is done (at most 10, never a carriage return); --quiet prints neither.
# usage: run_progress.sh TRACKDYN SOURCE_DIR
td=$1; src=$2
source "$src/tests/robust/common.sh"
# 4 m at 20 km/h: 0.72 s simulated, 14 400 steps of 50 us, 3600 samples: several tenths of a second to run.
"$td" run long.toml --set "simulation.end=6 m" -o out.h5 > out.txt 2> err.txt || { cat err.txt; fail "run exited $?"; }
head -1 err.txt | grep -qx 'run: writing out.h5 (as out.h5.part until it is complete)' || { cat err.txt; fail "first line"; }
n=$(grep -cE '^ +[0-9]+\.[0-9] %  elapsed +[0-9.]+ s  ETA +[0-9.]+ s$' err.txt || true)
[ "$n" -ge 5 ] && [ "$n" -le 10 ] || { cat err.txt; fail "expected 5..10 progress lines, got $n"; }
! grep -q $'\r' err.txt || fail "carriage return in a log"
[ "$(wc -l < err.txt)" -eq $((n + 1)) ] || { cat err.txt; fail "unexpected lines on stderr"; }
grep -q '^Wrote out.h5 (complete' out.txt || fail "no Wrote line"
# Without -o: it says the file goes into the current folder.
"$td" run tiny.toml > /dev/null 2> err2.txt || fail "run without -o exited $?"
head -1 err2.txt | grep -qx "run: writing tiny.h5 (as tiny.h5.part until it is complete; no -o given: the case's name in the current folder)" ||
  { cat err2.txt; fail "no -o: first line"; }
[ -f tiny.h5 ] || fail "no tiny.h5"
# --quiet: nothing on stderr, the same result on stdout.
"$td" run long.toml --set "simulation.end=6 m" -o q.h5 --quiet > q.txt 2> qerr.txt || fail "--quiet exited $?"
[ ! -s qerr.txt ] || { cat qerr.txt; fail "--quiet: stderr not empty"; }
grep -q '^Wrote q.h5 (complete' q.txt || fail "--quiet: no Wrote line"
echo "run_progress: ok"
