#!/usr/bin/env bash
# Issue 20 item 4: a run file (dynamic and static), a receptance file written by the solver here and a summary.h5 of
# a 2-case sweep open group by group in xarray (h5netcdf), with named dimensions, label coordinates and units that
# UDUNITS-2 and pint read (tests/h5/self_describing.py).
# usage: self_describing.sh TRACKDYN SOURCE_DIR
set -euo pipefail
td=$1; src=$2
py=/usr/bin/python3
work=$(mktemp -d); trap 'rm -rf "$work"' EXIT
cd "$work"
case=$src/tests/h5/described.toml
"$td" run "$case" -o run.h5 > run.txt 2>&1 || { cat run.txt; exit 1; }
$py "$src/tests/h5/self_describing.py" run run.h5
"$td" run "$case" --set 'simulation.analysis=static' -o static.h5 \
  > static.txt 2>&1 || { cat static.txt; exit 1; }
$py "$src/tests/h5/self_describing.py" static static.h5
"$td" receptance "$case" --x "5 m" --f 20:500:20 -o receptance.h5 > receptance.txt 2>&1 || { cat receptance.txt; exit 1; }
$py "$src/tests/h5/self_describing.py" receptance receptance.h5
"$td" sweep "$case" -o sweep --jobs 2 > sweep.txt 2>&1 || { cat sweep.txt; exit 1; }
$py "$src/tests/h5/self_describing.py" summary sweep/summary.h5
$py "$src/tests/h5/self_describing.py" run "sweep/$(ls sweep | grep -m1 '\.h5$' | grep -v summary)"
