#!/usr/bin/env bash
# Test 5: `mpirun -n 2 trackdyn sweep` gives the same summary as the run without MPI (every column but wall_time,
# bitwise), both ranks run cases, and rank 0 alone writes the summary.
# usage: sweep_mpi.sh TRACKDYN SOURCE_DIR MPIEXEC
set -euo pipefail
td=$1; src=$2; mpiexec=$3
export TRACKDYN_SOURCE_DIR=$src
py=$src/.venv/bin/python  # the package (sweep_check.py reads through it) as scripts/install_python.sh installed it
work=$(mktemp -d); trap 'rm -rf "$work"' EXIT
cd "$work"
"$td" sweep "$src/tests/sweep/tiny.toml" -o plain --jobs 2 > plain.out 2>&1
# CI runs as root; the two ranks may share one core.
OMPI_ALLOW_RUN_AS_ROOT=1 OMPI_ALLOW_RUN_AS_ROOT_CONFIRM=1 \
  "$mpiexec" -n 2 --oversubscribe "$td" sweep "$src/tests/sweep/tiny.toml" -o mpi --jobs 1 > mpi.out 2>&1 \
  || { cat mpi.out; exit 1; }
cat mpi.out
grep -q "(2 ranks, 1 jobs each)" mpi.out
[ "$(grep -c "^rank 0: .*: complete, " mpi.out || true)" -eq 5 ] || { echo "rank 0 should run 5 cases"; exit 1; }
[ "$(grep -c "^rank 1: .*: complete, " mpi.out || true)" -eq 4 ] || { echo "rank 1 should run 4 cases"; exit 1; }
[ "$(grep -c "^Sweep: 9 cases" mpi.out || true)" -eq 1 ] || { echo "one summary line expected"; exit 1; }
$py "$src/tests/sweep/sweep_check.py" same plain/summary.h5 mpi/summary.h5
$py "$src/tests/sweep/sweep_check.py" same plain/summary.csv mpi/summary.csv
$py "$src/tests/sweep/sweep_check.py" rows mpi/summary.h5 9 complete=9
echo "sweep_mpi: ok"
