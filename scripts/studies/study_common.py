"""Shared helpers of the study drivers (scripts/studies/*.py): find the solver, run a list of cases (two at a
time, skipping runs whose output is complete and was made with the same case and overrides), read summaries.

The solver is $TRACKDYN, else build/app/trackdyn under the repository root. Nothing is built here.
"""

import concurrent.futures
import json
import os
import subprocess
import sys
import time
from pathlib import Path

import trackdyn  # the package (python/), as scripts/install_python.sh installs it into .venv
from trackdyn.labels import rail_position, wheelset_position

ROOT = Path(__file__).resolve().parents[2]

MAX_JOBS = 2  # the limit: at most two runs at a time on the shared 2-core machine


def solver():
    """Path of the trackdyn binary: $TRACKDYN, else build/app/trackdyn."""
    path = Path(os.environ.get("TRACKDYN", ROOT / "build" / "app" / "trackdyn"))
    if not path.is_file() or not os.access(path, os.X_OK):
        sys.exit(f"study: no trackdyn binary at '{path}' (build it, or set TRACKDYN)")
    return path


_VERSIONS = {}


def _version(binary):
    """`trackdyn --version` of the binary (cached): 'trackdyn 0.1.0 (commit)'."""
    key = str(binary)
    if key not in _VERSIONS:
        _VERSIONS[key] = subprocess.run([key, "--version"], capture_output=True, text=True).stdout.strip()
    return _VERSIONS[key]


def _without_comments(text):
    """TOML text without comments and blank lines (the study cases have no '#' inside strings)."""
    lines = (line.split("#", 1)[0].rstrip() for line in text.splitlines())
    return "\n".join(line for line in lines if line)


class Run:
    """One simulation: a case file, its --set overrides and the HDF5 file it writes."""

    def __init__(self, name, case, sets, out_dir):
        self.name = name
        self.case = Path(case)
        self.sets = list(sets)
        self.output = Path(out_dir) / f"{name}.h5"
        self.stamp = self.output.with_suffix(".json")
        self.error = None  # the solver's last message when the run failed

    def _key(self, binary):
        """What a run depends on: the overrides, every case file of its folder (the case and the vehicle and
        track files it includes), comments and blank lines dropped so that editing a comment reuses the runs, and
        the solver's version line (it names the commit, so a rebuilt solver reruns everything)."""
        files = {p.name: _without_comments(p.read_text()) for p in sorted(self.case.parent.glob("*.toml"))}
        return {"case": self.case.name, "files": files, "sets": self.sets, "trackdyn": _version(binary)}

    def is_done(self, binary):
        """True when the output exists, is complete and was made from the same case text, overrides and solver."""
        if not self.output.exists() or not self.stamp.exists():
            return False
        try:
            if json.loads(self.stamp.read_text()) != self._key(binary):
                return False
            with trackdyn.open(self.output) as r:
                return r.status == "complete"
        except (OSError, ValueError):
            return False

    def command(self, binary):
        cmd = [str(binary), "run", str(self.case), "-o", str(self.output)]
        for s in self.sets:
            cmd += ["--set", s]
        return cmd

    def execute(self, binary):
        if self.is_done(binary):
            return self.name, "reused", 0.0
        self.output.parent.mkdir(parents=True, exist_ok=True)
        started = time.monotonic()
        proc = subprocess.run(self.command(binary), capture_output=True, text=True)
        elapsed = time.monotonic() - started
        if proc.returncode != 0:
            self.error = proc.stderr.strip().splitlines()[-1] if proc.stderr.strip() else f"exit {proc.returncode}"
            return self.name, f"FAILED (exit {proc.returncode}): {self.error}", elapsed
        self.stamp.write_text(json.dumps(self._key(binary)))
        return self.name, "ran", elapsed


def run_all(runs, jobs=MAX_JOBS):
    """Runs every Run not already done, `jobs` at a time; prints one line per run. A failed run is reported
    and left out (its .error set); the others go on. Returns the names of the failed runs."""
    binary = solver()
    total = 0.0
    with concurrent.futures.ThreadPoolExecutor(max_workers=jobs) as pool:
        futures = [pool.submit(r.execute, binary) for r in runs]
        for i, f in enumerate(concurrent.futures.as_completed(futures), 1):
            name, what, elapsed = f.result()
            total += elapsed
            print(f"[{i}/{len(runs)}] {name}: {what}" + (f" in {elapsed:.1f} s" if what == "ran" else ""),
                  flush=True)
    print(f"solver time (summed over runs): {total:.0f} s")
    failed = [r.name for r in runs if r.error is not None]
    if failed:
        print(f"failed runs ({len(failed)}): {', '.join(failed)}")
    return set(failed)


def first_axle(path, rail="left"):
    """(position [m], force [N], static force [N], summary dict) of wheelset 1 (the leading one) on `rail`."""
    with trackdyn.open(path) as r:
        x, f = r.contact_force(wheelset=1, rail=rail)
        s = r.summary
    j = rail_position(rail)
    static = float(s["static_force"][0][j]) if "static_force" in s else float("nan")
    return x, f, static, s


def summary_value(summary, name, wheelset=1, rail="left"):
    """A per-wheelset-and-rail summary entry (nw x 2) for one wheel: wheelset label (1 = leading), rail name."""
    v = summary[name]
    return float(v[wheelset_position(wheelset, len(v))][rail_position(rail)])
