#!/usr/bin/python3
"""Regression pin of study 3 (Azizi, Shahravi & Zakeri; VALIDATION.md "Study 3"): one reduced run of
cases/studies/azizi/unsupported.toml, one unsupported sleeper (40) at 110 km/h, its summary compared with the
values measured on 2026-12-13 when VALIDATION.md's section was written. Besides the pins, the physics the study
rests on is checked independently of the digits: the unsupported sleeper never touches the ballast (its ground
force is exactly 0), its neighbours take the largest ballast force, and each static wheel load is an eighth
of the weight.

    azizi_regression.py TRACKDYN SOURCE_DIR [--print]   (--print: show the measured values, for a new pin)
"""
import sys
import tempfile
from pathlib import Path

import numpy as np

from pin_support import first_wheel_summary, pin_errors, report, run

SETS = ['simulation.speed="110 km/h"', 'void.*.sleepers="40..40"']
PINS = {
    "static_force": 104231.25,
    "max_force": 122226.00894085993,
    "min_force": 84263.27208732408,
    "max_rail_displacement": 0.002904036242739431,
    "max_ballast_force": 133697.89439322162,
}
PIN_SLEEPER = 41  # 1-based sleeper of the largest ballast force


def main():
    binary, src = sys.argv[1], Path(sys.argv[2])
    with tempfile.TemporaryDirectory() as tmp:
        f, status = run(binary, src / "cases/studies/azizi/unsupported.toml", Path(tmp) / "azizi.h5", SETS)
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
    # physics: the unsupported sleeper hangs (50 mm void), its ground force is exactly zero at every sample
    if float(np.max(np.abs(ballast[:, 39]))) != 0.0:
        errors.append(f"sleeper 40 touches the ballast: {np.max(ballast[:, 39])} N")
    # statics: each of the 8 wheels carries an eighth of the locomotive's weight (a level, uniform track and a
    # symmetric vehicle): 85 000 kg x 9.81 m/s^2 / 8, to the static solver's residual (1e-10 of the weight)
    weight_share = 85000.0 * 9.81 / 8
    if not abs(got["static_force"] - weight_share) <= 1e-8 * weight_share:
        errors.append(f"static wheel load {got['static_force']} N, expected {weight_share} N")
    if sleeper not in (39, 41):
        errors.append(f"the largest ballast force is on sleeper {sleeper}, not next to the hanging one")
    return report("azizi", errors, got, sleeper)


if __name__ == "__main__":
    sys.exit(main())
