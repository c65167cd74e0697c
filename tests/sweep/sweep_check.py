"""Checks of `trackdyn sweep` output used by the shell tests of tests/sweep (run with the repository's .venv python,
scripts/install_python.sh).

Every check reads the files with h5py / csv directly or through the package's read_summary_table (the reader
notebooks use), and exits non-zero with a message on the first mismatch.

  sweep_check.py singles SWEEP_DIR SINGLE_DIR N   row i of SWEEP_DIR/summary.{h5,csv} == SINGLE_DIR/i.h5 /summary
  sweep_check.py same SUMMARY_A SUMMARY_B         two summary.h5 equal in every column but wall_time
  sweep_check.py rows SUMMARY N STATUS=COUNT...   N rows, unique names, the given status counts
  sweep_check.py mtimes DIR OUT                   write name -> mtime_ns of every DIR/*.h5 case file as JSON
  sweep_check.py unchanged BEFORE DIR NAME...     the listed files (or all in BEFORE when none) kept their mtime
  sweep_check.py column SUMMARY KEY VALUE...      column KEY holds exactly these values (as a set, SI floats)
"""

import json
import math
import os
import sys

import h5py
import numpy as np

from trackdyn.table import read_summary_table

# Per-case datasets of a run file's /summary and their summary-table columns; the comparison is bitwise (the
# sweep's child is `trackdyn run`, and CSV numbers are written with shortest round-trip digits).
PER_WHEEL = ["static_force", "max_force", "min_force", "overload", "unload", "loss_of_contact", "in_window"]
SCALARS = ["max_rail_displacement", "max_pad_force", "max_pad_force_sleeper", "max_ballast_force",
           "max_ballast_force_sleeper"]


def fail(msg):
    print("sweep_check: FAIL: " + msg)
    sys.exit(1)


def bitwise_equal(a, b):
    a = np.asarray(a, dtype=float)
    b = np.asarray(b, dtype=float)
    return a.shape == b.shape and a.tobytes() == b.tobytes()


def check_singles(sweep_dir, single_dir, n):
    h5 = read_summary_table(os.path.join(sweep_dir, "summary.h5"))
    csv = read_summary_table(os.path.join(sweep_dir, "summary.csv"))
    if h5.n_rows != n or csv.n_rows != n:
        fail(f"expected {n} rows, got {h5.n_rows} (h5) and {csv.n_rows} (csv)")
    compared = 0
    for i in range(n):
        with h5py.File(os.path.join(single_dir, f"{i}.h5"), "r") as f:
            if f.attrs["status"] != "complete":
                fail(f"single run {i} is not complete")
            for name in PER_WHEEL:
                ref = f["/summary/" + name][()]
                if not bitwise_equal(h5[name][i], ref):
                    fail(f"row {i} {name}: sweep h5 {h5[name][i]} != single run {ref}")
                nw = ref.shape[0]
                for w in range(nw):
                    for r, rail in enumerate(("left", "right")):  # CSV: wheelset label w + 1, rail by name
                        cell = csv[f"{name}.w{w + 1}.{rail}"][i]
                        if not bitwise_equal(cell, ref[w, r]):
                            fail(f"row {i} {name}.w{w + 1}.{rail}: csv {cell!r} != single run {ref[w, r]!r}")
                compared += ref.size
            for name in SCALARS:
                ref = f["/summary/" + name][()]
                if not bitwise_equal(h5[name][i], ref) or not bitwise_equal(csv[name][i], ref):
                    fail(f"row {i} {name}: sweep {h5[name][i]!r} / {csv[name][i]!r} != single run {ref!r}")
                compared += 1
        if h5["status"][i] != "complete" or csv["status"][i] != "complete":
            fail(f"row {i} status {h5['status'][i]}")
    print(f"sweep_check: {n} rows x {compared // n} values bitwise equal to the single runs (h5 and csv)")


def check_same(a, b):
    ta = read_summary_table(a)
    tb = read_summary_table(b)
    if ta.columns != tb.columns:
        fail(f"columns differ: {ta.columns} vs {tb.columns}")
    for name in ta.columns:
        if name == "wall_time":
            continue
        x, y = ta[name], tb[name]
        if x.dtype == object or y.dtype == object:
            if list(x) != list(y):
                fail(f"column {name} differs: {list(x)} vs {list(y)}")
        elif not bitwise_equal(x, y):
            fail(f"column {name} differs: {x} vs {y}")
        if ta.units[name] != tb.units[name]:
            fail(f"units of {name} differ")
    print(f"sweep_check: {a} and {b}: {ta.n_rows} rows, {len(ta.columns)} columns equal")


def check_rows(path, n, expects):
    t = read_summary_table(path)
    if t.n_rows != n:
        fail(f"{path}: {t.n_rows} rows, expected {n}")
    names = list(t["name"])
    if len(set(names)) != n:
        fail(f"{path}: names not unique: {names}")
    status = list(t["status"])
    for e in expects:
        key, op, count = (e.partition(">=")[0], ">=", e.partition(">=")[2]) if ">=" in e else (
            e.partition("=")[0], "=", e.partition("=")[2])
        got = status.count(key.replace("_", " "))
        if (op == "=" and got != int(count)) or (op == ">=" and got < int(count)):
            fail(f"{path}: {got} rows with status '{key}', expected {op} {count}: {status}")
    # a complete case has its static forces (its extremes may be missing: no wheelset in the summary window)
    static = [c for c in t.columns if c == "static_force" or c.startswith("static_force.")]
    for i, s in enumerate(status):
        finite = all(np.isfinite(np.asarray(t[c][i], dtype=float)).all() for c in static)
        if finite != (s == "complete"):
            fail(f"{path}: row {i} status {s} but static_force {[t[c][i] for c in static]}")
    print(f"sweep_check: {path}: {n} unique rows, status {dict((s, status.count(s)) for s in set(status))}")


def case_files(d):
    return sorted(f for f in os.listdir(d) if f.endswith(".h5") and f != "summary.h5")


def write_mtimes(d, out):
    with open(out, "w") as f:
        json.dump({name: os.stat(os.path.join(d, name)).st_mtime_ns for name in case_files(d)}, f)


def check_unchanged(before_path, d, names):
    with open(before_path) as f:
        before = json.load(f)
    names = names or list(before)
    if not names:
        fail("no files to compare")
    for name in names:
        now = os.stat(os.path.join(d, name)).st_mtime_ns
        if now != before[name]:
            fail(f"{name} was rewritten (mtime {before[name]} -> {now})")
    print(f"sweep_check: {len(names)} case files untouched")


# The grid values are converted by the project's unit parser (e.g. km/h as 1000/3600 m/s) and here by plain
# arithmetic (x / 3.6): the two roundings may differ by an ulp or two.
COLUMN_REL = 1e-15


def check_column(path, key, values):
    t = read_summary_table(path)
    got = sorted(set(float(v) for v in t[key]))
    want = sorted(set(float(v) for v in values))
    if len(got) != len(want) or any(not math.isclose(g, w, rel_tol=COLUMN_REL) for g, w in zip(got, want)):
        fail(f"{path}: column {key} holds {got}, expected {want}")
    print(f"sweep_check: column {key} = {got}")


def main(argv):
    cmd = argv[1]
    if cmd == "singles":
        check_singles(argv[2], argv[3], int(argv[4]))
    elif cmd == "same":
        check_same(argv[2], argv[3])
    elif cmd == "rows":
        check_rows(argv[2], int(argv[3]), argv[4:])
    elif cmd == "mtimes":
        write_mtimes(argv[2], argv[3])
    elif cmd == "unchanged":
        check_unchanged(argv[2], argv[3], argv[4:])
    elif cmd == "column":
        check_column(argv[2], argv[3], argv[4:])
    else:
        fail("unknown command " + cmd)


if __name__ == "__main__":
    main(sys.argv)
