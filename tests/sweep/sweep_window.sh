#!/usr/bin/env bash
# A summary window that no wheelset enters (issue 9, finding 3): every case completes, and the sweep's summary.h5
# and summary.csv hold the extremes as missing (NaN, empty CSV cells) with in_window = 0, never +-inf.
# usage: sweep_window.sh TRACKDYN SOURCE_DIR
set -euo pipefail
td=$1; src=$2
export TRACKDYN_SOURCE_DIR=$src
py=$src/.venv/bin/python  # the package (sweep_check.py reads through it) as scripts/install_python.sh installed it
work=$(mktemp -d); trap 'rm -rf "$work"' EXIT
cd "$work"
cat > window.toml <<TOML
include = ["$src/tests/sweep/tiny.toml"]
[summary]
window = ["10 m", "12 m"]   # the run is 2..5 m
TOML
"$td" sweep window.toml -o out --jobs 2 > out.txt 2>&1 || { cat out.txt; exit 1; }
$py "$src/tests/sweep/sweep_check.py" rows out/summary.h5 9 complete=9
$py - out/summary.h5 out/summary.csv <<'PY'
import sys
import h5py
import numpy as np
with h5py.File(sys.argv[1], "r") as f:
    s = f["/summary"]
    for name in ("max_force", "min_force", "overload", "unload", "loss_of_contact", "max_pad_force"):
        v = s[name][()]
        assert np.isnan(v).all(), (name, v)
    assert (s["in_window"][()] == 0).all()
    for name, d in s.items():
        if d.dtype.kind == "f":
            assert not np.isinf(d[()]).any(), name
text = open(sys.argv[2]).read()
assert "inf" not in text, text
header, first = text.splitlines()[:2]
cells = dict(zip(header.split(","), first.split(",")))
assert cells["max_force.w1.left [N]"] == "" and cells["in_window.w1.left [1]"] == "0", cells
print("sweep_window: ok")
PY
