#!/usr/bin/env bash
# Test 1: a 3 x 3 sweep gives per-case summary numbers bitwise equal to 9 single `trackdyn run --set ...` runs.
# usage: sweep_identical.sh TRACKDYN SOURCE_DIR
set -euo pipefail
td=$1; src=$2
export TRACKDYN_SOURCE_DIR=$src
py=$src/.venv/bin/python  # the package (sweep_check.py reads through it) as scripts/install_python.sh installed it
work=$(mktemp -d); trap 'rm -rf "$work"' EXIT
cd "$work"
"$td" sweep "$src/tests/sweep/tiny.toml" -o sweep --jobs 2 > sweep.out
cat sweep.out
# The sweep order is the file order of [sweep], the first key slowest; the single runs use the same order.
mkdir -p single
i=0
for speed in "60 km/h" "100 km/h" "140 km/h"; do
  for pad in "80 kN/mm" "120 kN/mm" "200 kN/mm"; do
    "$td" run "$src/tests/sweep/tiny.toml" -o "single/$i.h5" --set "simulation.speed=\"$speed\"" \
      --set "section.a.pad.stiffness=\"$pad\"" > "single/$i.log" 2>&1
    i=$((i + 1))
  done
done
$py "$src/tests/sweep/sweep_check.py" singles sweep single 9
$py "$src/tests/sweep/sweep_check.py" rows sweep/summary.csv 9 complete=9
# Grid values in SI, computed here independently: km/h / 3.6 and kN/mm * 1e6.
$py "$src/tests/sweep/sweep_check.py" column sweep/summary.h5 simulation.speed \
  "$($py -c 'print(60/3.6)')" "$($py -c 'print(100/3.6)')" "$($py -c 'print(140/3.6)')"
$py "$src/tests/sweep/sweep_check.py" column sweep/summary.h5 section.a.pad.stiffness 8e7 1.2e8 2e8
# The file naming rule (core/sweep.hpp): design, then short key and cleaned value per grid key.
test -f sweep/base__speed-60kmh__a.pad.stiffness-80kNmm.h5
test -f sweep/base__speed-140kmh__a.pad.stiffness-200kNmm.log
echo "sweep_identical: ok"
