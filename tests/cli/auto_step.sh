#!/usr/bin/env bash
# time_step = "auto" (docs/case-format.md "Step"): `run` takes the step `check` prints and stores it in the run file
# (root attributes time_step, time_step_source).  usage: auto_step.sh TRACKDYN SOURCE_DIR
set -euo pipefail
td=$1
case=$2/cases/transition.toml
dir=$(mktemp -d)
trap 'rm -rf "$dir"' EXIT
fail() { echo "auto_step: $*" >&2; exit 1; }
sets=(--set simulation.time_step=auto --set 'simulation.end=27 m')
"$td" check "$case" "${sets[@]}" > "$dir/check.txt" || fail "check exited $?"
checked=$(sed -n 's/^Step: \([0-9.]*\) us, auto = .*/\1/p' "$dir/check.txt")
[ -n "$checked" ] || { cat "$dir/check.txt"; fail "no 'Step: ... us, auto' line"; }
"$td" run "$case" "${sets[@]}" --quiet -o "$dir/out.h5" > "$dir/run.txt" || fail "run exited $?"
ran=$(sed -n 's/.*complete, [0-9]* steps of \([0-9.]*\) us.*/\1/p' "$dir/run.txt")
stored=$(/usr/bin/python3 -c 'import h5py, sys; f = h5py.File(sys.argv[1], "r"); print("%g" % (f.attrs["time_step"] * 1e6)); print(f.attrs["time_step_source"])' "$dir/out.h5")
[ "$ran" = "$checked" ] || fail "run took $ran us, check printed $checked us"
[ "$(head -1 <<< "$stored")" = "$checked" ] || fail "the file says $(head -1 <<< "$stored") us, check printed $checked us"
grep -q '^\(stability\|accuracy\): ' <<< "$(tail -1 <<< "$stored")" || fail "time_step_source: $(tail -1 <<< "$stored")"
echo "auto_step: ok ($checked us, $(tail -1 <<< "$stored"))"
