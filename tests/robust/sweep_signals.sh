#!/usr/bin/env bash
# Signals and a sweep (issue 9, finding 9 and "Soak"): a child interrupted by SIGINT is "partial" (it runs again on
# the next sweep), not failed, and the sweep exits 130; the sweep itself exits 130 / 143 on SIGINT / SIGTERM; a
# sweep killed by SIGKILL takes its child with it (PR_SET_PDEATHSIG: the child closes its file); a second sweep on
# the same folder leaves a case that the first is writing alone (its lock).
# usage: sweep_signals.sh TRACKDYN SOURCE_DIR
td=$1; src=$2
source "$(dirname "$0")/common.sh"
check="$src/.venv/bin/python $src/tests/sweep/sweep_check.py"  # the package as scripts/install_python.sh installed it
cp long.toml one.toml
printf '[sweep]\n"simulation.end" = ["30 m"]\n' >> one.toml
# The tiny case (base, first) and a long variant.
cp tiny.toml two.toml
printf '[sweep]\n[[sweep.variant]]\nname = "long"\nset = { "section.a.sleepers" = 60, "simulation.end" = "30 m", "simulation.speed" = "20 km/h" }\n' >> two.toml
long=base__end-30m.h5
child_of() { for _ in $(seq 1 200); do c=$(pgrep -P "$1" | head -1) && [ -n "$c" ] && { echo "$c"; return; }; sleep 0.05; done; fail "no child of $1"; }

# 1. SIGINT to the long case's child alone: that case is interrupted, the other one is complete, the sweep exits 130.
"$td" sweep two.toml -o a --jobs 1 > a.txt 2>&1 &
pid=$!
wait_for a/long.h5.part
sleep 0.3
kill -INT "$(child_of $pid)"
rc=0; wait "$pid" || rc=$?
cat a.txt
[ "$rc" -eq 130 ] || fail "a child interrupted by SIGINT: expected the sweep to exit 130, got $rc"
grep -q "long: partial: interrupted by SIGINT; a rerun of the sweep runs it again" a.txt ||
  fail "the interrupted case must be reported as interrupted"
$check rows a/summary.csv 2 complete=1 partial=1 failed=0
[ "$(attr a/long.h5.part status)" = partial ] || fail "the interrupted child's file must be closed, status partial"

# 2. SIGTERM and SIGINT to the sweep: forwarded, exit 143 and 130.
for sig in TERM INT; do
  want=$([ $sig = INT ] && echo 130 || echo 143)
  "$td" sweep one.toml -o s$sig --jobs 1 > s$sig.txt 2>&1 &
  pid=$!
  wait_for s$sig/$long.part
  sleep 0.3
  kill -$sig "$pid"
  rc=0; wait "$pid" || rc=$?
  [ "$rc" -eq "$want" ] || { cat s$sig.txt; fail "sweep on SIG$sig: expected exit $want, got $rc"; }
  grep -q "(stopped by a signal)" s$sig.txt || fail "SIG$sig: no 'stopped by a signal'"
  $check rows s$sig/summary.csv 1 partial=1
done

# 3. SIGKILL to the sweep: its child gets SIGTERM, closes its file and ends within seconds (the run alone takes far
#    longer).
"$td" sweep one.toml -o k --jobs 1 > k.txt 2>&1 &
pid=$!
wait_for k/$long.part
sleep 0.3
child=$(child_of $pid)
kill -KILL "$pid"; wait "$pid" 2> /dev/null || true
gone_within "$child" 10 || { kill -KILL "$child"; fail "the child outlived its sweep (killed by SIGKILL) by 10 s"; }
[ "$(attr k/$long.part status)" = partial ] || fail "the orphaned child did not close its file"
[ ! -e k/$long ] || fail "a killed sweep left a final file"

# 4. Two sweeps on one folder: the second leaves the case that the first is writing (not run, exit 2).
"$td" sweep one.toml -o l --jobs 1 > l1.txt 2>&1 &
pid=$!
wait_for l/$long.part
sleep 0.3
child=$(child_of $pid)
inode=$(stat -c %i l/$long.part)
rc=0; "$td" sweep one.toml -o l --jobs 1 > l2.txt 2>&1 || rc=$?
cat l2.txt
[ "$rc" -eq 2 ] || fail "second sweep on a locked case: expected exit 2, got $rc"
grep -q "base__end-30m: not run: another process holds l/$long.lock" l2.txt || fail "no lock message"
kill -0 "$child" || fail "the first sweep's child is gone"
[ "$(stat -c %i l/$long.part)" = "$inode" ] || fail "the second sweep replaced the first one's .part"
kill -TERM "$pid"
rc=0; wait "$pid" || rc=$?
[ "$rc" -eq 143 ] || fail "first sweep: expected 143, got $rc"
echo "robust_sweep_signals: ok"
