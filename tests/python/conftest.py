"""Fixtures: files the solver wrote (``run_file``, ``sweep_dir``: tests/python/small.toml and a 2 x 2 sweep of it with
a no-USP design, run once per session with the trackdyn binary that ctest names in TRACKDYN), and small synthetic
files written with h5py for what a real file cannot show (an older layout, a partial run, infinite extremes).

The synthetic values are closed-form functions of the indices, so those tests compare what the reader returns
against the formula, not against the reader.
"""

import os
import pathlib
import subprocess

import numpy as np
import h5py
import pytest

HERE = pathlib.Path(__file__).resolve().parent
SMALL_CASE = HERE / "small.toml"
# The sweep of small.toml read by the sweep tests: its grid and design (2 x 2 + 2 cases).
SWEEP_CASE = f"""include = ["{SMALL_CASE}"]
[sweep]
"simulation.speed" = ["80 km/h", "120 km/h"]
"section.slab.usp.stiffness" = ["50 kN/mm", "200 kN/mm"]
[[sweep.variant]]
name = "no-usp"
set = {{ "section.slab.usp" = "none" }}
"""


def _trackdyn():
    exe = os.environ.get("TRACKDYN")
    if not exe or not os.access(exe, os.X_OK):
        pytest.fail("TRACKDYN must name the built trackdyn binary (ctest sets it: tests/python/CMakeLists.txt)")
    return exe


def _run(*args):
    done = subprocess.run([_trackdyn(), *map(str, args)], capture_output=True, text=True)
    if done.returncode != 0:
        pytest.fail(f"trackdyn {' '.join(map(str, args))}: exit {done.returncode}\n{done.stderr}")
    return done


@pytest.fixture(scope="session")
def run_file(tmp_path_factory):
    """tests/python/small.toml run by the solver: a bogie (wheelsets 1, 2) over sleepers 1..22 in sections
    "ballast" (1..12) and "slab" (13..22), sleepers 10 and 11 over a 1 mm void."""
    path = tmp_path_factory.mktemp("run") / "small.h5"
    _run("run", SMALL_CASE, "-o", path)
    return path


@pytest.fixture(scope="session")
def selected_file(tmp_path_factory):
    """small.toml run with [output] omit = the group /rail and /sleeper/ballast_force (docs/outputs.md)."""
    path = tmp_path_factory.mktemp("selected") / "selected.h5"
    _run("run", SMALL_CASE, "-o", path, "--set", 'output.omit=["/rail", "/sleeper/ballast_force"]')
    return path


@pytest.fixture(scope="session")
def receptance_file(tmp_path_factory):
    """The receptance of small.toml over sleeper 6 (x = 0.3 m + 5 x 0.6 m) at 50, 100, ..., 300 Hz, as
    ``trackdyn receptance -o`` writes it."""
    path = tmp_path_factory.mktemp("receptance") / "receptance.h5"
    _run("receptance", SMALL_CASE, "--x", "3.3 m", "--f", "50:300:50", "-o", path)
    return path


@pytest.fixture(scope="session")
def sweep_dir(tmp_path_factory):
    work = tmp_path_factory.mktemp("sweep")
    case = work / "sweep.toml"
    case.write_text(SWEEP_CASE)
    _run("sweep", case, "-o", work / "out")
    return work / "out"


NT, NW, NS = 240, 4, 12
RATE = 1e4          # output rate [Hz]
SPEED = 50.0        # [m/s]
START = 8.0         # x of the leading wheelset at t = 0 [m]
OFFSETS = np.array([0.0, 2.5, 20.0, 22.5])   # wheelsets behind the leading one [m]
STATIC = 1.0e5      # static wheel force [N]


def force_formula(k, w, r):
    """Contact force [N] of sample k, wheelset w, rail r."""
    return STATIC * (1.0 + 0.1 * np.sin(0.05 * k + w) + 0.01 * r)


def ballast_formula(k, i):
    return 2.0e4 + 100.0 * k + i


def _series(f, name, data, units):
    # Chunked and compressed like the C++ writer's time series.
    d = f.create_dataset(name, data=data, chunks=(min(64, data.shape[0]),) + data.shape[1:],
                         maxshape=(None,) + data.shape[1:], compression="gzip", compression_opts=4, shuffle=True)
    d.attrs["units"] = units
    return d


def _fixed(f, name, data, units):
    d = f.create_dataset(name, data=data)
    d.attrs["units"] = units
    return d


def write_run(path, status="complete", static_analysis=False, with_offsets=True):
    k = np.arange(NT)
    force = force_formula(k[:, None, None], np.arange(NW)[None, :, None], np.arange(2)[None, None, :])
    ballast = ballast_formula(k[:, None], np.arange(NS)[None, :])
    with h5py.File(path, "w") as f:
        f.attrs["schema_version"] = np.int64(1)
        f.attrs["trackdyn_version"] = "0.1.0"
        f.attrs["status"] = status
        f.attrs["case"] = 'title = "test"\n'
        if static_analysis:
            _fixed(f, "/vehicle/position", START + 0.15 * k, "m")
        else:
            _series(f, "/time", k / RATE, "s")
            _series(f, "/vehicle/position", START + SPEED * k / RATE, "m")
        if with_offsets:
            _fixed(f, "/vehicle/wheelset_offset", OFFSETS, "m")
        names = f.create_dataset("/vehicle/dof_names", data=["carbody.bounce", "carbody.pitch"],
                                 dtype=h5py.string_dtype())
        names.attrs["units"] = "-"
        _series(f, "/contact/force", force, "N")
        _fixed(f, "/contact/static_force", np.full((NW, 2), STATIC), "N")
        _fixed(f, "/sleeper/x", 0.3 + 0.6 * np.arange(NS), "m")
        _series(f, "/sleeper/ballast_force", ballast, "N")
        maxima = force.max(axis=0)
        _fixed(f, "/summary/max_contact_force", maxima, "N")
        _fixed(f, "/summary/overload", maxima / STATIC, "1")
        _fixed(f, "/summary/max_rail_displacement", np.float64(1.25e-3), "m")
        _fixed(f, "/summary/window", np.array([11.0, 40.0]), "m")
        _fixed(f, "/summary/max_ballast_force_sleeper", np.int64(7), "1")
    return path


@pytest.fixture
def synthetic_run(tmp_path):
    return write_run(tmp_path / "run.h5")


# A sweep: speed x USP stiffness, 3 x 2 cases.
SWEEP_SPEEDS = np.array([100.0, 200.0, 300.0]) / 3.6            # [m/s]
SWEEP_USP = np.array([50e6, 100e6])                             # [N/m]


def sweep_rows():
    """(speed, usp, variant, overload[nw x 2], unload[nw x 2]) per case, in file order (usp outer)."""
    rows = []
    for u in SWEEP_USP:
        for v in SWEEP_SPEEDS:
            overload = 1.0 + v / 100.0 + u / 1e9 + 0.01 * np.arange(4).reshape(2, 2)
            unload = 1.0 - v / 200.0 - u / 2e9 - 0.01 * np.arange(4).reshape(2, 2)
            rows.append((v, u, "usp" if u < 80e6 else "stiff", overload, unload))
    return rows


@pytest.fixture
def sweep_h5(tmp_path):
    path = tmp_path / "summary.h5"
    rows = sweep_rows()
    with h5py.File(path, "w") as f:
        g = f.create_group("/summary")
        g.attrs["columns"] = ["simulation.speed", "usp", "variant", "overload", "unload"]
        for name, col, units in (("simulation.speed", 0, "m/s"), ("usp", 1, "N/m")):
            d = g.create_dataset(name, data=np.array([r[col] for r in rows]))
            d.attrs["units"] = units
        g.create_dataset("variant", data=[r[2] for r in rows], dtype=h5py.string_dtype()).attrs["units"] = ""
        for name, col in (("overload", 3), ("unload", 4)):
            g.create_dataset(name, data=np.array([r[col] for r in rows])).attrs["units"] = "1"
        g.create_dataset("cases", data=np.int64(len(rows)))  # a scalar: not a column
    return path


@pytest.fixture
def sweep_csv(tmp_path):
    path = tmp_path / "summary.csv"
    lines = ["# trackdyn sweep summary", "case,simulation.speed [m/s],usp [N/m],variant,overload [1],unload [1]"]
    for i, (v, u, name, overload, unload) in enumerate(sweep_rows()):
        lines.append(f"case{i},{v!r},{u!r},{name},{overload.max()!r},{unload.min()!r}")
    lines.append("case6,,5e7,broken,,")   # an empty cell reads as NaN
    path.write_text("\n".join(lines) + "\n")
    return path
