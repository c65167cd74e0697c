#!/usr/bin/env bash
# One numbering on the command line (issue 20, docs/model.md §2 "Numbering"): the old 0-based wheelset of
# [[wheel_defect]] is an input error (exit 1) naming file, line, key and why; rails are names in keys, the run
# table, the receptance and the resolved case, and their old numbers 0 / 1 are input errors that say which name.
# usage: labels.sh TRACKDYN SOURCE_DIR
td=$1; src=$2
source "$src/tests/robust/common.sh"
flat='shape = "flat"\nlength = "50 mm"\ndepth = "0.3 mm"\n'
# wheelset = 0: exit status 1 exactly, the message in full.
printf "include = [\"tiny.toml\"]\n[[wheel_defect]]\nwheelset = 0\n$flat" > zero.toml
set +e; "$td" check zero.toml > out.txt 2> err.txt; status=$?; set -e
[ "$status" -eq 1 ] || { cat err.txt; fail "wheelset = 0: exit $status, expected 1"; }
expected='trackdyn: input error:
zero.toml:3:12: wheel_defect[1].wheelset: wheelsets are numbered from 1 (the leading wheelset is 1), got 0'
[ "$(cat err.txt)" = "$expected" ] || { cat err.txt; fail "wheelset = 0: message"; }
# The same from --set (no line: the value came from the override).
printf "include = [\"tiny.toml\"]\n[[wheel_defect]]\nwheelset = 1\n$flat" > one.toml
set +e; "$td" check one.toml --set 'wheel_defect.*.wheelset=0' > /dev/null 2> err.txt; status=$?; set -e
[ "$status" -eq 1 ] || fail "--set wheelset=0: exit $status"
grep -qx 'wheel_defect\[1\].wheelset: wheelsets are numbered from 1 (the leading wheelset is 1), got 0 (set by an override)' err.txt ||
  { cat err.txt; fail "--set wheelset=0: message"; }
# A probe on rail 0 (the old number of the left rail): exit 1, the rails by name.
set +e; "$td" check tiny.toml --set 'probe=[{ name = "p", rail = 0, sleeper = 3 }]' > /dev/null 2> err.txt; status=$?; set -e
[ "$status" -eq 1 ] || fail "rail = 0: exit $status"
grep -qF 'probe[1].rail: expected "left" or "right", got 0 (rails are named, not numbered: write "left" for 0, "right" for 1)' err.txt ||
  { cat err.txt; fail "rail = 0: message"; }
# The resolved case names the rail and keeps the wheelset label.
"$td" resolve one.toml --set 'probe=[{ name = "p", rail = "right", sleeper = 3 }]' > resolved.toml
grep -qx "rail = 'right'" resolved.toml || { cat resolved.toml; fail "resolved probe rail"; }
grep -qx "wheelset = 1" resolved.toml || fail "resolved wheelset label"
grep -qx "rails = 'both'" resolved.toml || fail "resolved irregularity rails"
# run's table: the wheelset label and the rail name on each line.
"$td" run one.toml -o one.h5 --quiet > run.txt
grep -qx 'wheelset   rail  static \[kN\]  max \[kN\]  min \[kN\]  overload  unload  no contact \[ms\]' run.txt ||
  { cat run.txt; fail "run table header"; }
grep -qE '^       1   left +[0-9.]+ ' run.txt && grep -qE '^       1  right +[0-9.]+ ' run.txt ||
  { cat run.txt; fail "run table rows"; }
# receptance --rail by name; the old numbers and a bad rail are input errors.
"$td" receptance tiny.toml --x "3 m" --f 50:60:10 --rail left | grep -q '(left rail alone)' || fail "--rail left"
"$td" receptance tiny.toml --x "3 m" --f 50:60:10 --rail right -o rec.h5 | grep -q '(right rail alone)' ||
  fail "--rail right"
/usr/bin/python3 -c 'import h5py, sys; a = h5py.File(sys.argv[1])["/receptance"].attrs["rail"]; sys.exit(a != "right")' rec.h5 ||
  fail "/receptance rail attribute"
set +e; "$td" receptance tiny.toml --x "3 m" --f 50:60:10 --rail 1 > /dev/null 2> err.txt; status=$?; set -e
[ "$status" -eq 1 ] || fail "--rail 1: exit $status"
grep -qF -- '--rail: expected left, right or both, got "1" (rails are named, not numbered: write left for 0, right for 1)' err.txt ||
  { cat err.txt; fail "--rail 1: message"; }
set +e; "$td" receptance tiny.toml --x "3 m" --f 50:60:10 --rail middle > /dev/null 2> err.txt; status=$?; set -e
[ "$status" -eq 1 ] || fail "--rail middle: exit $status"
grep -qxF -- '--rail: expected left, right or both, got "middle"' err.txt ||
  { cat err.txt; fail "--rail middle: message"; }
# check's contact laws and modes' tables count from 1.
"$td" check tiny.toml | grep -q '^Vehicle: .* wheelsets; contact wheelset 1: Hertz' || fail "check: contact of wheelset 1"
"$td" modes tiny.toml | awk '$1 == "mode" { getline; print $1; exit }' | grep -qx 1 || fail "modes: first mode 1"
# The sweep's CSV: a column per wheelset label and rail name (max_force.w1.left), none by position.
{ cat tiny.toml; printf '[sweep]\n"simulation.speed" = ["100 km/h"]\n'; } > one_sweep.toml
"$td" sweep one_sweep.toml -o sw --quiet > /dev/null
head -1 sw/summary.csv | tr ',' '\n' > columns.txt
grep -qx 'max_force.w1.left \[N\]' columns.txt && grep -qx 'max_force.w1.right \[N\]' columns.txt ||
  { cat columns.txt; fail "summary.csv: wheelset and rail columns"; }
! grep -qE '\.w0\.|\.r[01] ' columns.txt || { cat columns.txt; fail "summary.csv: a column by position"; }
# summary.h5 says which position holds which wheelset and rail.
/usr/bin/python3 -c 'import h5py, sys; a = h5py.File(sys.argv[1])["/summary/max_force"].attrs["axes"]
sys.exit("position i holds wheelset i + 1; wheelset 1 is the leading one" not in a or "0 = leading" in a)' sw/summary.h5 ||
  fail "summary.h5 axes attribute"
echo "labels: ok"
