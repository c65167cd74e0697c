#!/usr/bin/python3
"""Regression pin of study 4 (Gorai, Saha et al.; VALIDATION.md "Study 4"): one reduced run of
cases/studies/gorai/lhb.toml, the LHB coach at 160 km/h with 4 mm voids under sleepers 151..160, the leading
wheelset from 84 m to 100 m only (over the poorly supported sleepers onto bridge 2), its summary compared with
the values measured on 2026-12-13 when VALIDATION.md's section was written. Physics checked independently of the
digits: under the track's own weight the bad sleeper 156 hangs (ground force exactly 0) while the good sleeper
140 carries its share; each static wheel load is a quarter of the coach's weight (65.0 t x 9.81 / 8 per wheel).

    gorai_regression.py TRACKDYN SOURCE_DIR [--print]   (--print: show the measured values, for a new pin)
"""
import sys
import tempfile
from pathlib import Path

import numpy as np

from pin_support import first_wheel_summary, pin_errors, report, run

SETS = ['void.*.gap="4 mm"', 'simulation.start="84 m"', 'simulation.end="100 m"']
PINS = {
    "static_force": 79706.24999999953,
    "max_force": 108704.49496071831,
    "min_force": 65586.51809704624,
    "max_rail_displacement": 0.009949927683096266,
    "max_ballast_force": 184851.98040837183,
}
PIN_SLEEPER = 161  # 1-based sleeper of the largest ballast force
GOOD, BAD = 140, 156


def main():
    binary, src = sys.argv[1], Path(sys.argv[2])
    with tempfile.TemporaryDirectory() as tmp:
        f, status = run(binary, src / "cases/studies/gorai/lhb.toml", Path(tmp) / "gorai.h5", SETS)
        with f:
            got, sleeper = first_wheel_summary(f)
            ballast = f["/sleeper/ballast_force"][()]
    if "--print" in sys.argv:
        print(repr(got), sleeper)
        return 0
    errors = [] if status == "complete" else [f"status {status}"]
    errors += pin_errors(got, PINS)
    if sleeper != PIN_SLEEPER:
        errors.append(f"max_ballast_force_sleeper: got {sleeper}, pinned {PIN_SLEEPER}")
    # physics: at t = 0 (the static state; the leading wheelset at 84 m, 6.3 m before the bad zone) the bad
    # sleeper hangs and the good one does not
    if ballast[0, BAD - 1] != 0.0:
        errors.append(f"bad sleeper {BAD} touches the ground at t = 0: {ballast[0, BAD - 1]} N")
    if not ballast[0, GOOD - 1] > 0.0:
        errors.append(f"good sleeper {GOOD} carries no load at t = 0: {ballast[0, GOOD - 1]} N")
    weight_share = 65000.0 * 9.81 / 8
    if not abs(got["static_force"] - weight_share) <= 1e-8 * weight_share:
        errors.append(f"static wheel load {got['static_force']} N, expected {weight_share} N")
    return report("gorai", errors, got, sleeper)


if __name__ == "__main__":
    sys.exit(main())
