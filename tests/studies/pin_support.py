"""Shared by the study regression scripts (azizi, gorai, supertrack _regression.py): run one case through the
`trackdyn` binary and compare numbers with their pins.

Pins are regression values, not physics tolerances: fixed-step rk4 without threads and a converged Newton solve
reproduce a run to ~1e-12 on one build; PIN_REL = 1e-6 relative leaves room for another compiler's floating-point
contraction (FMA) amplified over ~1e4 damped steps, and is far below the smallest change of the studies'
conclusions (VALIDATION.md quotes forces to ~1e-4 and deflections to ~3e-3). Measured 2026-12-17: the default
-march=native build (AVX2, FMA) and a portable one (-DTRACKDYN_NATIVE=OFF: x86-64 SSE2, no FMA) differ by at most
9.0e-12 relative on the pinned numbers of these runs (gorai's max_rail_displacement), so 1e-6 holds on another CPU
with five orders of magnitude to spare.
"""
import subprocess

import h5py
import numpy as np

PIN_REL = 1e-6


def run(binary, case, out, sets=()):
    """Runs `trackdyn run CASE -o OUT --set ...`; returns the open result file and its root status."""
    cmd = [str(binary), "run", str(case), "-o", str(out)]
    for s in sets:
        cmd += ["--set", s]
    subprocess.run(cmd, check=True, stdout=subprocess.DEVNULL)
    f = h5py.File(out, "r")
    status = f.attrs["status"]
    return f, (status.decode() if isinstance(status, bytes) else str(status))


def first_wheel_summary(f):
    """The pinned summary of a run: first wheelset, left rail, and the track's largest ballast force; and the
    1-based sleeper of that force."""
    s = {k: np.asarray(f["/summary/" + k][()]) for k in
         ("static_force", "max_force", "min_force", "max_rail_displacement", "max_ballast_force",
          "max_ballast_force_sleeper")}
    got = {
        "static_force": float(s["static_force"][0, 0]),
        "max_force": float(s["max_force"][0, 0]),
        "min_force": float(s["min_force"][0, 0]),
        "max_rail_displacement": float(s["max_rail_displacement"]),
        "max_ballast_force": float(s["max_ballast_force"]),
    }
    return got, int(s["max_ballast_force_sleeper"])


def pin_errors(got, pins, rel=PIN_REL):
    """One message per pinned value that moved by more than rel (relative)."""
    return [f"{k}: got {got[k]!r}, pinned {v!r}" for k, v in pins.items() if not abs(got[k] - v) <= rel * abs(v)]


def report(name, errors, *shown):
    """Prints the verdict and returns the exit status."""
    for e in errors:
        print("FAIL:", e)
    print(f"{name} regression:", "FAILED" if errors else "passed", *shown)
    return 1 if errors else 0
