#!/usr/bin/env bash
# `trackdyn sweep --set` and `--list` (issue 20): a --set applies to every case and is part of each case's resolved
# case and case_hash (a rerun with it reuses the files, one without it recomputes them); a --set of a key the grid
# varies, of a table above one, or of a key a variant sets is an input error (exit 1) before anything is written;
# --list names every case with its overrides and whether the folder holds it, and writes nothing.
# usage: sweep_set.sh TRACKDYN SOURCE_DIR
td=$1; src=$2
source "$src/tests/robust/common.sh"
# One speed x three pad stiffnesses, and a variant (so that the rule covers variant keys too): 6 cases.
sed 's/^"simulation.speed" = .*/"simulation.speed" = ["140 km\/h"]/' "$src/tests/sweep/tiny.toml" > sweep.toml
grep -q '^"simulation.speed" = \["140 km/h"\]$' sweep.toml || fail "sweep.toml"
printf '\n[[sweep.variant]]\nname = "r65"\nset = { "rail.profile" = "R65" }\n' >> sweep.toml

# --list before anything ran: 6 cases, each "to run", nothing written.
"$td" sweep sweep.toml -o sw --set "simulation.end=4.5 m" --list > list1.txt || fail "--list exited $?"
grep -q '^Sweep of sweep.toml: 6 cases into sw/$' list1.txt || { cat list1.txt; fail "--list header"; }
grep -q "^every case: --set 'simulation.end=4.5 m'$" list1.txt || { cat list1.txt; fail "--list: the --set line"; }
grep -q '^\[1/6\] base__speed-140kmh__a.pad.stiffness-80kNmm: to run; simulation.speed="140 km/h", section.a.pad.stiffness="80 kN/mm"$' list1.txt ||
  { cat list1.txt; fail "--list: case 1"; }
grep -q '^\[6/6\] r65__speed-140kmh__a.pad.stiffness-200kNmm: to run; simulation.speed="140 km/h", section.a.pad.stiffness="200 kN/mm", rail.profile="R65"$' list1.txt ||
  { cat list1.txt; fail "--list: case 6"; }
[ "$(grep -c ': to run; ' list1.txt)" -eq 6 ] || fail "--list: expected 6 cases to run"
[ ! -e sw ] || fail "--list created the folder"

# The conflict rule: exit 1, the key named, nothing written.
conflict() {
  set +e; "$td" sweep sweep.toml -o sw --set "$1" > c.txt 2>&1; code=$?; set -e
  [ "$code" -eq 1 ] || { cat c.txt; fail "--set $1: exit $code, expected 1"; }
  grep -q "$2" c.txt || { cat c.txt; fail "--set $1: no '$2'"; }
  [ ! -e sw ] || fail "--set $1: the folder was created"
}
conflict "simulation.speed=50 km/h" "^--set simulation.speed=50 km/h: conflicts with the sweep's grid key simulation.speed"
conflict "section.*.pad.stiffness=90 kN/mm" "conflicts with the sweep's grid key section.a.pad.stiffness"
conflict "section.a.pad={ stiffness = \"90 kN/mm\" }" "conflicts with the sweep's grid key section.a.pad.stiffness"
conflict 'rail.profile="54E1"' "^--set rail.profile=\"54E1\": conflicts with rail.profile set by the variant 'r65'"
set +e; "$td" sweep sweep.toml -o sw --set "simulation.speed=50 km/h" --list > c.txt 2>&1; code=$?; set -e
[ "$code" -eq 1 ] || fail "--list with a conflicting --set: exit $code, expected 1"

# The sweep with --set: every case file's resolved case has the override.
"$td" sweep sweep.toml -o sw --jobs 2 --set "simulation.end=4.5 m" > run1.txt || { cat run1.txt; fail "sweep exited $?"; }
grep -q "; every case with --set 'simulation.end=4.5 m'$" run1.txt || { cat run1.txt; fail "sweep header"; }
grep -q '^Sweep: 6 cases: 6 complete, 0 failed' run1.txt || { cat run1.txt; fail "not 6 complete"; }
for f in sw/base__*.h5 sw/r65__*.h5; do
  $py -c 'import h5py,sys; r=h5py.File(sys.argv[1])["/case/resolved"][()].decode(); sys.exit(0 if "end = '"'"'4.5 m'"'"'" in r else 1)' "$f" ||
    fail "$f: /case/resolved has no end = '4.5 m'"
done
# The hash of a case file is that of a single run with the same overrides: the --set is part of it.
"$td" run tiny.toml --quiet -o single.h5 --set "simulation.end=4.5 m" --set 'simulation.speed="140 km/h"' \
  --set 'section.a.pad.stiffness="80 kN/mm"' > /dev/null || fail "single run"
[ "$(attr single.h5 case_hash)" = "$(attr sw/base__speed-140kmh__a.pad.stiffness-80kNmm.h5 case_hash)" ] ||
  fail "case_hash of the sweep case differs from the single run with the same overrides"

# --list now: every case is in the folder; a rerun with the same --set reuses all 6.
"$td" sweep sweep.toml -o sw --set "simulation.end=4.5 m" --list > list2.txt || fail "--list 2 exited $?"
[ "$(grep -c ': complete (reused); ' list2.txt)" -eq 6 ] || { cat list2.txt; fail "--list 2: expected 6 reused"; }
"$td" sweep sweep.toml -o sw --set "simulation.end=4.5 m" > run2.txt || fail "rerun exited $?"
[ "$(grep -c ': reused (complete, same case_hash)$' run2.txt)" -eq 6 ] || { cat run2.txt; fail "rerun: not 6 reused"; }
# Without the --set every case is another case: none reused.
"$td" sweep sweep.toml -o sw --list > list3.txt || fail "--list 3 exited $?"
[ "$(grep -c ': to run; ' list3.txt)" -eq 6 ] || { cat list3.txt; fail "--list 3: expected 6 to run"; }

# --quiet: only the summary line (and failures) on stdout, nothing on stderr.
"$td" sweep sweep.toml -o sw --set "simulation.end=4.5 m" --quiet > q.txt 2> qerr.txt || fail "--quiet exited $?"
[ "$(wc -l < q.txt)" -eq 1 ] && grep -q '^Sweep: 6 cases: 6 complete' q.txt || { cat q.txt; fail "--quiet stdout"; }
[ ! -s qerr.txt ] || { cat qerr.txt; fail "--quiet: stderr not empty"; }
echo "sweep_set: ok"
