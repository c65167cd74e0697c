"""`trackdyn check` prints a static track stiffness per section that agrees with a hand estimate, and a positive
run-time estimate.

Hand estimate: an infinite Euler-Bernoulli rail on a Winkler bed under a point load, K = 2 k / beta with
beta = (k / (4 EI))^(1/4), the bed modulus k = (support stiffness per rail seat) / (sleeper spacing), the support
of a seat being the pad in series with the ballast of that seat and, where there is one, half the USP. The rail
is 60E1 with the solver's default E (EN 13674-1: I_y = 3038.3 cm^4; E = 210 GPa).

The printed value is for the load over a sleeper of the discrete, finite track, with the modal rail and its static
correction; the continuous bed idealises that, so the band [0.85, 1.0] x K is what the estimate supports (the
bundled case gives 0.91 and 0.93). A printed 0, a wrong unit or a stiffness off by a factor fails.

Usage: check_stiffness.py TRACKDYN CASE
"""
import re
import subprocess
import sys

EI = 210e9 * 3038.3e-8  # [N m^2]


def series(*k):
    return 1.0 / sum(1.0 / x for x in k)


def main():
    binary, case = sys.argv[1:3]
    out = subprocess.run([binary, "check", case], check=True, capture_output=True, text=True).stdout
    line = re.compile(r"^  (\w+): \d+ sleepers at ([0-9.]+) m; pad ([0-9.]+) kN/mm.*?"
                      r"\(([0-9.]+) kN/mm per rail seat\);(?: USP ([0-9.]+) kN/mm per sleeper;)? "
                      r"static track stiffness ([0-9.e+-]+) kN/mm", re.M)
    found = line.findall(out)
    errors = []
    if len(found) != 2:
        errors.append(f"expected 2 sections with a static track stiffness, found {len(found)}:\n{out}")
    for name, spacing, pad, ballast_seat, usp, printed in found:
        seat = [float(pad) * 1e6, float(ballast_seat) * 1e6]
        if usp:
            seat.append(0.5 * float(usp) * 1e6)
        k = series(*seat) / float(spacing)
        beta = (k / (4 * EI)) ** 0.25
        estimate = 2 * k / beta / 1e6  # [kN/mm]
        ratio = float(printed) / estimate
        print(f"{name}: printed {printed} kN/mm, Winkler estimate {estimate:.4g} kN/mm, ratio {ratio:.4f}")
        if not 0.85 <= ratio <= 1.0:
            errors.append(f"{name}: static track stiffness {printed} kN/mm is outside [0.85, 1.0] x {estimate:.4g}")
    rt = re.search(r"^Run time: one right-hand side ([0-9.e+-]+) us here; rk4 ~ (\d+) steps", out, re.M)
    if not rt or not (float(rt.group(1)) > 0 and int(rt.group(2)) > 0):
        errors.append("no positive run-time estimate ('Run time: one right-hand side T us here; rk4 ~ N steps')")
    for e in errors:
        print("FAIL:", e)
    return 1 if errors else 0


if __name__ == "__main__":
    sys.exit(main())
