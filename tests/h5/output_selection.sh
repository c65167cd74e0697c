#!/usr/bin/env bash
# [output] (docs/outputs.md "Output selection"): a run with omit and rate holds exactly the full run's values for
# what it keeps (every n-th sample of a slower group, the same summary), lists what it left out in the root
# attribute `omitted`, and still opens group by group in xarray. A bad [output] is an input error with file, line,
# key and the valid names.
# usage: output_selection.sh TRACKDYN SOURCE_DIR
set -euo pipefail
td=$1; src=$2
py=/usr/bin/python3
work=$(mktemp -d); trap 'rm -rf "$work"' EXIT
cd "$work"
"$td" run "$src/tests/h5/described.toml" -o full.h5 > full.txt 2>&1 || { cat full.txt; exit 1; }
"$td" run "$src/tests/h5/selected.toml" -o part.h5 > part.txt 2>&1 || { cat part.txt; exit 1; }
$py "$src/tests/h5/self_describing.py" selected part.h5
$py - full.h5 part.h5 <<'PY'
import sys
import h5py
import numpy as np
full, part = h5py.File(sys.argv[1], "r"), h5py.File(sys.argv[2], "r")
def datasets(f):
    out = {}
    f.visititems(lambda n, o: out.update({"/" + n: o}) if isinstance(o, h5py.Dataset) else None)
    return out
a, b = datasets(full), datasets(part)
omitted = sorted(x.decode() if isinstance(x, bytes) else x for x in part.attrs["omitted"])
coordinates = {"sleeper", "x", "time", "point", "rail"}
want = sorted([p for p in a if p.startswith("/sleeper/") and p.rsplit("/", 1)[1] not in coordinates]
              + ["/rail/seat_displacement", "/probes/mid/velocity"])
assert omitted == want, (omitted, want)
assert "/sleeper" not in part, list(part["/sleeper"])
assert "omitted" not in full.attrs
every = {"/rail": 5, "/probes": 2}
for p, d in b.items():
    assert p in a, p
    group = next((g for g in every if p.startswith(g + "/")), None)
    ref = a[p][()]
    if group is not None and d.shape != () and d.maxshape[0] is None:
        ref = ref[:: every[group]]
    v = d[()]
    if p.startswith("/case/"):  # the case text: the selected case has its [output]
        continue
    v, ref = np.asarray(v), np.asarray(ref)
    assert v.shape == ref.shape, (p, v.shape, ref.shape)
    if v.dtype.kind == "f":
        assert np.array_equal(v, ref, equal_nan=True), p
    else:
        assert (v == ref).all(), p
# the summary comes from every step, not from the stored series
for p in a:
    if p.startswith("/summary/"):
        x, y = np.asarray(a[p][()]), np.asarray(b[p][()])
        assert np.array_equal(x, y, equal_nan=x.dtype.kind == "f"), p
nt = a["/time"].shape[0]
assert b["/rail/time"].shape[0] == (nt + 4) // 5 and b["/probes/mid/time"].shape[0] == (nt + 1) // 2
print(f"output_selection: {len(b)} datasets kept ({len(a)} in the full run), {len(omitted)} omitted: ok")
PY
# bad input: an unknown name, a rate that does not divide output_rate, /summary
cat > bad.toml <<TOML
include = ["$src/tests/h5/described.toml"]
[output]
omit = ["/rail/pad_forces", "/summary"]
rate = { "/rail" = "3 kHz", "/time" = "1 kHz" }
TOML
set +e
"$td" check bad.toml > bad.out 2>&1; code=$?
set -e
cat bad.out
[ "$code" = 1 ] || { echo "expected exit 1, got $code"; exit 1; }
grep -q 'bad.toml:3:.*output.omit: unknown dataset or group "/rail/pad_forces"; expected one of /case, .*/rail/pad_force,' bad.out
grep -q 'bad.toml:3:.*output.omit: /summary cannot be omitted' bad.out
grep -q 'bad.toml:4:.*output.rate."/rail": expected a rate that divides simulation.output_rate (5000 Hz)' bad.out
grep -q 'bad.toml:4:.*output.rate."/time": unknown group of time series "/time"' bad.out
echo "output_selection: bad inputs reported: ok"
