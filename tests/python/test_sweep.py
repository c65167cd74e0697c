"""A sweep the solver wrote (conftest.sweep_dir: small.toml over 2 speeds x 2 USP stiffnesses, and a no-USP design):
open_sweep, to_pandas, the CSV read as the HDF5 table, and plot_sweep.py on either."""

import pathlib
import shutil
import subprocess
import sys

import h5py
import numpy as np
import pandas as pd
import pytest

import trackdyn

SCRIPTS = pathlib.Path(__file__).resolve().parents[2] / "scripts"
# kN and km/h are one multiplication each: one rounding.
CONVERSION_RTOL = 1e-15


def summary(sweep_dir, name):
    with h5py.File(sweep_dir / "summary.h5", "r") as f:
        return f["/summary/" + name][()]


def test_to_pandas_one_row_per_case_with_units_in_the_names(sweep_dir):
    sweep = trackdyn.open_sweep(sweep_dir)
    df = sweep.to_pandas()
    names = [n.decode() for n in summary(sweep_dir, "name")]
    assert list(df.index) == names and len(df) == 6
    max_force = summary(sweep_dir, "max_force")
    for w in (1, 2):
        for r, rail in enumerate(("left", "right")):
            np.testing.assert_allclose(df[f"max_force_w{w}_{rail} [kN]"], max_force[:, w - 1, r] / 1e3,
                                       rtol=CONVERSION_RTOL)
    np.testing.assert_allclose(df["simulation.speed [km/h]"], [80, 80, 120, 120, 80, 120], rtol=1e-14)
    stiffness = df["section.slab.usp.stiffness [kN/mm]"]
    assert list(stiffness[:4]) == [50, 200, 50, 200] and stiffness[4:].isna().all()   # no-usp: no value
    assert df["overload_w1_left [1]"].equals(pd.Series(summary(sweep_dir, "overload")[:, 0, 0], index=df.index,
                                                       name="overload_w1_left [1]"))
    assert list(df["status"]) == ["complete"] * 6 and list(df["design"][-2:]) == ["no-usp"] * 2
    assert df["max_ballast_force_sleeper"].dtype == np.int64
    si = sweep.to_pandas(units="SI")
    np.testing.assert_array_equal(si["max_force_w2_right [N]"], max_force[:, 1, 1])
    with sweep.run(names[0]) as r:
        np.testing.assert_array_equal(r.summary["max_force"], max_force[0])


def test_csv_fallback_gives_the_same_frame(sweep_dir, tmp_path):
    csv_only = tmp_path / "csv_only"
    csv_only.mkdir()
    shutil.copy(sweep_dir / "summary.csv", csv_only / "summary.csv")
    from_csv = trackdyn.open_sweep(csv_only)
    assert from_csv.summary_path.endswith("summary.csv")
    # CSV numbers are written with shortest round-trip digits: the frames are equal exactly
    pd.testing.assert_frame_equal(from_csv.to_pandas(), trackdyn.open_sweep(sweep_dir).to_pandas())
    # and the table has the per-wheel columns gathered, as in the HDF5 table
    h5 = trackdyn.read_summary_table(sweep_dir / "summary.h5")
    csv = from_csv.table
    assert csv.columns == h5.columns
    np.testing.assert_array_equal(csv["overload"], h5["overload"])


@pytest.mark.parametrize("summary_file", ["summary.h5", "summary.csv"])
def test_plot_sweep_script_reads_either_summary(sweep_dir, tmp_path, summary_file):
    # plot_sweep.py on summary.csv was a KeyError 'overload' (issue 20): the CSV flattens it to overload.w1.r0...
    out = tmp_path / "sweep.png"
    done = subprocess.run([sys.executable, str(SCRIPTS / "plot_sweep.py"), str(sweep_dir / summary_file), str(out)],
                          capture_output=True, text=True)
    assert done.returncode == 0, done.stderr
    assert out.read_bytes()[:8] == b"\x89PNG\r\n\x1a\n"
    overload = np.nanmax(summary(sweep_dir, "overload").reshape(6, -1), axis=1)
    lines = done.stdout.splitlines()
    assert lines[0].split() == ["case", "overload", "unload", "status"] and len(lines) == 8
    assert [float(line.split()[1]) for line in lines[1:7]] == [float(f"{v:.3f}") for v in overload]


def test_open_sweep_errors(tmp_path):
    with pytest.raises(FileNotFoundError, match="not a sweep folder"):
        trackdyn.open_sweep(tmp_path / "none")
    with pytest.raises(FileNotFoundError, match="neither summary.h5 nor summary.csv"):
        trackdyn.open_sweep(tmp_path)


def test_sweep_to_xarray(sweep_dir, tmp_path):
    ds = trackdyn.open_sweep(sweep_dir).to_xarray()
    assert list(ds["case"].values) == [1, 2, 3, 4, 5, 6]
    assert list(ds["name"].values) == [n.decode() for n in summary(sweep_dir, "name")]
    assert ds["max_force"].dims == ("case", "wheelset", "rail") and ds["max_force"].attrs["units"] == "N"
    np.testing.assert_array_equal(ds["max_force"].sel(wheelset=2, rail="right").values,
                                  summary(sweep_dir, "max_force")[:, 1, 1])
    csv_only = tmp_path / "csv_only"
    csv_only.mkdir()
    shutil.copy(sweep_dir / "summary.csv", csv_only / "summary.csv")
    with pytest.raises(trackdyn.SchemaError, match="has no summary.h5"):
        trackdyn.open_sweep(csv_only).to_xarray()
