"""Soak test of `trackdyn sweep` (issue 9 "Soak"); run through scripts/soak.sh, with the repository's .venv python
(which has the package).

It runs a reference sweep of a tiny case (6 cases, each a fraction of a second) without interruption, then rounds of
the same sweep into fresh folders: during each launch, signals (SIGINT, SIGTERM or SIGKILL, to one of the children
or to the sweep, which ends the launch) come at random moments (exponential gaps, a third of the reference sweep's
time on average), and the next launch resumes, until a launch completes untouched (exit 0). After each launch it
checks that
  - the exit status is the one the signal calls for (README "Exit status"; 0 when the signal came too late to
    matter; 2 when a case was left to a still-living child of a killed sweep, which holds its lock);
  - every NAME.h5 in the folder is complete (a final path never holds an incomplete file);
and after each round that
  - summary.h5 and summary.csv list every case as complete, and equal the reference in every column but wall_time;
  - every case file equals the reference's on every dataset and attribute, except provenance (the sweep's wall
    time attribute; run files hold no timestamps or host names);
  - no .part or .tmp file is left and no child process outlives the round.
It stops once --kills signals have been delivered and the round in progress is complete, and prints a tally.

usage: soak.py [--trackdyn PATH] [--kills N] [--jobs J] [--seed S] [--keep DIR]
"""

import argparse
import os
import random
import shutil
import signal
import subprocess
import sys
import tempfile
import time

import h5py
import numpy as np

from trackdyn.table import read_summary_table

ROOT = os.path.dirname(os.path.dirname(os.path.abspath(__file__)))

# Provenance: differs between two runs of one case by design. The sweep adds its child's wall time; run files carry
# no clock time or host (checked: the comparison below fails on any other difference).
PROVENANCE_ATTRIBUTES = {"sweep_wall_time"}
PROVENANCE_COLUMNS = {"wall_time"}
SIGNALS = [signal.SIGINT, signal.SIGTERM, signal.SIGKILL]


def fail(msg):
    print("soak: FAIL: " + msg, flush=True)
    sys.exit(1)


def children(pid):
    """Process ids whose parent is pid."""
    try:
        with open(f"/proc/{pid}/task/{pid}/children") as f:
            return [int(x) for x in f.read().split()]
    except OSError:
        pass
    out = []
    for d in os.listdir("/proc"):
        if d.isdigit():
            try:
                with open(f"/proc/{d}/stat") as f:
                    if int(f.read().rsplit(")", 1)[1].split()[1]) == pid:
                        out.append(int(d))
            except (OSError, IndexError, ValueError):
                pass
    return out


def alive(pid):
    try:
        with open(f"/proc/{pid}/stat") as f:
            return f.read().rsplit(")", 1)[1].split()[0] != "Z"
    except OSError:
        return False


def case_of(pid):
    """The case NAME a child `trackdyn run ... -o DIR/NAME.h5.part` writes, or '?'."""
    try:
        with open(f"/proc/{pid}/cmdline", "rb") as f:
            args = f.read().split(b"\0")
        return os.path.basename(args[args.index(b"-o") + 1].decode()).removesuffix(".h5.part")
    except (OSError, ValueError, IndexError):
        return "?"


def equal_values(a, b):
    if isinstance(a, np.ndarray) or isinstance(b, np.ndarray):
        a, b = np.asarray(a), np.asarray(b)
        if a.dtype.kind in "fiu" and b.dtype.kind in "fiu":
            return a.shape == b.shape and a.dtype == b.dtype and a.tobytes() == b.tobytes()
        return a.shape == b.shape and a.tolist() == b.tolist()
    if isinstance(a, float) and isinstance(b, float):
        return np.float64(a).tobytes() == np.float64(b).tobytes()
    return a == b


def compare_files(ref, got):
    """Every group, dataset and attribute of ref equals got's (bitwise for numbers), provenance aside."""
    with h5py.File(ref, "r") as fa, h5py.File(got, "r") as fb:
        names_a, names_b = [], []
        fa.visit(names_a.append)
        fb.visit(names_b.append)
        if sorted(names_a) != sorted(names_b):
            fail(f"{got}: objects differ from {ref}: {sorted(set(names_a) ^ set(names_b))}")
        n_values = 0
        for name in ["/"] + names_a:
            oa, ob = fa[name], fb[name]
            ka = set(oa.attrs) - PROVENANCE_ATTRIBUTES
            kb = set(ob.attrs) - PROVENANCE_ATTRIBUTES
            if ka != kb:
                fail(f"{got}:{name}: attributes differ: {sorted(ka ^ kb)}")
            for k in ka:
                if not equal_values(oa.attrs[k], ob.attrs[k]):
                    fail(f"{got}:{name}@{k} differs: {oa.attrs[k]!r} vs {ob.attrs[k]!r}")
            if isinstance(oa, h5py.Dataset):
                if oa.shape != ob.shape or oa.dtype != ob.dtype:
                    fail(f"{got}:{name}: shape/type {ob.shape} {ob.dtype}, reference {oa.shape} {oa.dtype}")
                if not equal_values(oa[()], ob[()]):
                    fail(f"{got}:{name}: values differ")
                n_values += oa.size
        return len(names_a), n_values


def check_finals(d):
    """Every final case file (NAME.h5) opens and says complete."""
    for f in os.listdir(d):
        if f.endswith(".h5") and f != "summary.h5":
            try:
                with h5py.File(os.path.join(d, f), "r") as h:
                    status = h.attrs["status"]
            except Exception as e:  # noqa: BLE001 - any failure to read is the finding
                fail(f"{d}/{f}: a final file that cannot be read: {e}")
            if status != "complete":
                fail(f"{d}/{f}: a final file with status {status}")


def check_round(ref, d, names):
    for s in ("summary.h5", "summary.csv"):
        tr, tg = read_summary_table(os.path.join(ref, s)), read_summary_table(os.path.join(d, s))
        status = list(tg["status"])
        if tg.n_rows != len(names) or status.count("complete") != len(names):
            fail(f"{d}/{s}: not complete: {status}")
        if tr.columns != tg.columns:
            fail(f"{d}/{s}: columns differ")
        for c in tr.columns:
            if c not in PROVENANCE_COLUMNS and not equal_values(np.asarray(tr[c]), np.asarray(tg[c])):
                fail(f"{d}/{s}: column {c} differs")
    objects = values = 0
    for n in names:
        o, v = compare_files(os.path.join(ref, n + ".h5"), os.path.join(d, n + ".h5"))
        objects += o
        values += v
    left = [f for f in os.listdir(d) if f.endswith((".part", ".tmp"))]
    if left:
        fail(f"{d}: files left: {left}")
    return objects, values


def main():
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("--trackdyn", default=os.path.join(ROOT, "build", "app", "trackdyn"))
    ap.add_argument("--kills", type=int, default=50)
    ap.add_argument("--jobs", type=int, default=2)
    ap.add_argument("--seed", type=int, default=None)
    ap.add_argument("--keep", default=None, help="work in this folder and keep it")
    a = ap.parse_args()
    seed = a.seed if a.seed is not None else random.SystemRandom().randrange(1 << 30)
    rng = random.Random(seed)
    td = os.path.abspath(a.trackdyn)
    if not os.access(td, os.X_OK):
        fail(f"no trackdyn program at {td} (build first, or pass --trackdyn)")
    work = a.keep or tempfile.mkdtemp(prefix="trackdyn_soak_")
    os.makedirs(work, exist_ok=True)
    os.chdir(work)
    # tests/sweep/tiny.toml with 3 x 2 cases (each a fraction of a second).
    with open(os.path.join(ROOT, "tests", "sweep", "tiny.toml")) as f:
        text = f.read()
    grid = '"section.a.pad.stiffness" = ["80 kN/mm", "120 kN/mm", "200 kN/mm"]'
    if grid not in text:
        fail("tests/sweep/tiny.toml changed: update the soak's grid")
    with open("case.toml", "w") as f:
        f.write(text.replace(grid, '"section.a.pad.stiffness" = ["80 kN/mm", "200 kN/mm"]'))
    os.environ["TRACKDYN_SOURCE_DIR"] = ROOT
    print(f"soak: {td}, seed {seed}, {a.kills} kills, --jobs {a.jobs}, in {work}", flush=True)

    t0 = time.monotonic()
    sweep = lambda d: [td, "sweep", "case.toml", "-o", d, "--jobs", str(a.jobs)]  # noqa: E731
    with open("ref.log", "w") as log:
        rc = subprocess.run(sweep("ref"), stdout=log, stderr=subprocess.STDOUT).returncode
    t_ref = time.monotonic() - t0
    if rc != 0:
        fail(f"the reference sweep exited {rc}; see {work}/ref.log")
    names = [n for n in read_summary_table("ref/summary.h5")["name"]]
    print(f"soak: reference sweep: {len(names)} cases in {t_ref:.2f} s", flush=True)

    kills = launches = rounds = lock_waits = 0
    tally = {}
    seen = set()  # every child pid, to check none outlives its round
    mean_gap = t_ref / 3  # mean time between two signals within a launch [s]
    while kills < a.kills or rounds == 0:
        rounds += 1
        d = f"round{rounds}"
        round_kills = 0
        orphans = []  # children of a sweep killed by SIGKILL (they get SIGTERM from the kernel and may still run)
        while True:
            launches += 1
            orphans = [p for p in orphans if alive(p)]
            with open(f"{d}.log", "a") as log:
                log.write(f"--- launch {launches}\n")
                log.flush()
                p = subprocess.Popen(sweep(d), stdout=log, stderr=subprocess.STDOUT)
            t_start = time.monotonic()
            next_kill = t_start + rng.expovariate(1 / mean_gap) if kills < a.kills else None
            sent = []  # (target, signal) delivered in this launch
            while p.poll() is None:
                for c in children(p.pid):
                    seen.add(c)
                now = time.monotonic()
                if next_kill is not None and now >= next_kill:
                    # A child twice as often as the sweep: a killed child leaves the sweep running for more signals.
                    target = rng.choice(["sweep", "child", "child"])
                    sig = rng.choice(SIGNALS)
                    kids = [c for c in children(p.pid) if alive(c)]
                    if target == "child" and kids:
                        victim = rng.choice(kids)
                        what = f"child {victim} ({case_of(victim)})"
                    else:
                        victim, what, target = p.pid, f"sweep {p.pid}", "sweep"
                        if sig == signal.SIGKILL:
                            orphans += kids
                    try:
                        os.kill(victim, sig)
                    except ProcessLookupError:
                        next_kill = now + rng.expovariate(1 / mean_gap)
                        continue
                    kills += 1
                    round_kills += 1
                    sent.append((target, sig))
                    tally[(target, sig.name)] = tally.get((target, sig.name), 0) + 1
                    print(f"soak: kill {kills:3d}: {sig.name:7s} to {what} at {now - t_start:.3f} s of launch "
                          f"{launches}", flush=True)
                    stop = target == "sweep" or kills >= a.kills
                    next_kill = None if stop else now + rng.expovariate(1 / mean_gap)
                time.sleep(0.002)
            rc = p.returncode
            with open(f"{d}.log") as f:
                held = "another process holds" in f.read().rsplit("--- launch", 1)[-1]
            lock_waits += held
            # README "Exit status": the sweep's own signal first; else 2 when a case failed (a child killed by
            # SIGKILL) or was left to a killed sweep's child (its lock); else 130/143 for interrupted children.
            # A signal to the sweep that comes after it has read its stop flag (while it writes the summary) leaves
            # the status that the children's signals give.
            want = {0}
            parent = [s for t, s in sent if t == "sweep"]
            child = [s for t, s in sent if t == "child"]
            if signal.SIGKILL in child or held:
                want.add(2)
            want |= {128 + s for s in child if s != signal.SIGKILL}
            if parent:
                want |= {-signal.SIGKILL} if parent[0] == signal.SIGKILL else {128 + parent[0], -parent[0]}
            print(f"soak: launch {launches} ({d}): exit {rc}" + (" (a case was held by a killed sweep's child)"
                                                                   if held else ""), flush=True)
            if rc not in want:
                fail(f"launch {launches}: after {[(t, s.name) for t, s in sent]}: exit {rc}, expected one of "
                     f"{sorted(want)}; see {work}/{d}.log")
            check_finals(d)
            if not sent and rc == 0:
                break
            if not sent and held:
                time.sleep(0.05)
        deadline = time.monotonic() + 15
        while any(alive(c) for c in seen) and time.monotonic() < deadline:
            time.sleep(0.05)
        stray = [c for c in seen if alive(c)]
        if stray:
            fail(f"child processes outlived round {rounds}: {stray}")
        seen.clear()
        objects, values = check_round("ref", d, names)
        print(f"soak: round {rounds}: complete after {round_kills} kills; {len(names)} case files equal the "
              f"reference ({objects} objects, {values} values), summary complete", flush=True)

    elapsed = time.monotonic() - t0
    print(f"soak: ok: {kills} kills ({', '.join(f'{n} {s} to {t}' for (t, s), n in sorted(tally.items()))}), "
          f"{launches} launches ({launches - rounds} resumes after a kill or a held lock, {lock_waits} saw a case "
          f"locked by a killed sweep's child), {rounds} rounds, {elapsed:.1f} s", flush=True)
    if not a.keep:
        os.chdir("/")
        shutil.rmtree(work)


if __name__ == "__main__":
    main()
