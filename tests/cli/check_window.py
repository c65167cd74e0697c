"""check_window.py RUN.h5: a run whose wheelsets 2-4 never entered the summary window (cli_window_run).

No +-inf anywhere in /summary; the missing wheels have in_window 0 and NaN extremes; wheelset 1 has values.
"""
import sys

import h5py
import numpy as np

with h5py.File(sys.argv[1], "r") as f:
    s = f["/summary"]
    for name, d in s.items():
        if d.dtype.kind not in "fiu":  # the coordinates rail and bound (docs/outputs.md) are names
            continue
        v = np.asarray(d[()], dtype=float)
        assert not np.isinf(v).any(), f"{name}: +-inf {v}"
    in_window = s["in_window"][()]
    missing = [w + 1 for w in range(in_window.shape[0]) if (in_window[w] == 0).all()]
    assert 4 in missing and 1 not in missing, missing
    for name in ("max_force", "min_force", "overload", "unload", "loss_of_contact"):
        v = s[name][()]
        assert np.isnan(v[[w - 1 for w in missing]]).all(), (name, v)
        assert np.isfinite(v[0]).all(), (name, v)
    assert "NaN" in str(s["in_window"].attrs["meaning"])
print("check_window: ok, missing wheelsets", missing)
