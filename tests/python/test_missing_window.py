"""A wheelset that never enters the summary window has missing extremes: NaN, never +-inf (issue 9, finding 3).

Files from trackdyn with /summary/in_window hold NaN there; older files held -inf (max) and +inf (min): the
readers present both as NaN and say which wheelsets are missing.
"""

import warnings

import h5py
import numpy as np
import pytest

import trackdyn
from trackdyn.plot import _reduce

NW = 4
STATIC = 6.0e4


def write_summary(path, old_style):
    """Wheelsets 1-2 entered the window, 3-4 did not."""
    max_force = np.full((NW, 2), 7.0e4)
    min_force = np.full((NW, 2), 5.0e4)
    missing_max, missing_min = (-np.inf, np.inf) if old_style else (np.nan, np.nan)
    max_force[2:] = missing_max
    min_force[2:] = missing_min
    with h5py.File(path, "w") as f:
        f.attrs["status"] = "complete"
        for name, value, units in (("static_force", np.full((NW, 2), STATIC), "N"), ("max_force", max_force, "N"),
                                   ("min_force", min_force, "N"), ("overload", max_force / STATIC, "1"),
                                   ("unload", min_force / STATIC, "1")):
            f.create_dataset("/summary/" + name, data=value).attrs["units"] = units
        if not old_style:
            in_window = np.zeros((NW, 2))
            in_window[:2] = 2600.0
            f.create_dataset("/summary/in_window", data=in_window).attrs["units"] = "1 (steps)"
    return path


@pytest.mark.parametrize("old_style", [False, True])
def test_run_file_missing_extremes_are_nan_with_a_warning(tmp_path, old_style):
    path = write_summary(tmp_path / "run.h5", old_style)
    with trackdyn.open(path) as r:
        with pytest.warns(UserWarning, match=r"wheelset\(s\) 3, 4 never entered the summary window"):
            s = r.summary
        assert r.wheelsets_outside_window == [3, 4]
    for name in ("max_force", "min_force", "overload", "unload"):
        assert not np.isinf(s[name]).any(), name
        assert np.isnan(s[name][2:]).all(), name
        assert np.isfinite(s[name][:2]).all(), name
    np.testing.assert_array_equal(s["overload"][:2], 7.0e4 / STATIC)


def test_complete_window_gives_no_warning(tmp_path):
    path = tmp_path / "run.h5"
    with h5py.File(path, "w") as f:
        f.create_dataset("/summary/max_force", data=np.full((2, 2), 7.0e4))
        f.create_dataset("/summary/in_window", data=np.full((2, 2), 10.0))
    with trackdyn.open(path) as r, warnings.catch_warnings():
        warnings.simplefilter("error")
        assert r.summary["max_force"].shape == (2, 2)
        assert r.wheelsets_outside_window == []


def test_sweep_tables_read_infinite_extremes_as_nan(tmp_path):
    csv = tmp_path / "summary.csv"
    csv.write_text("name,overload.w1.r0 [1],overload.w2.r0 [1],unload.w2.r0 [1],speed [m/s]\n"
                   "a,1.2,-inf,inf,inf\nb,1.1,,,20\n")
    t = trackdyn.read_summary_table(csv)
    assert t["overload.w1.r0"][0] == 1.2
    assert np.isnan(t["overload.w2.r0"]).all() and np.isnan(t["unload.w2.r0"]).all()
    assert np.isinf(t["speed"][0])  # not an extreme: left as written
    h5 = tmp_path / "summary.h5"
    with h5py.File(h5, "w") as f:
        f.create_dataset("/summary/overload", data=np.array([[[1.2, 1.1], [-np.inf, -np.inf]]]))
    t = trackdyn.read_summary_table(h5)
    assert not np.isinf(t["overload"]).any() and np.isnan(t["overload"][0, 1]).all()


def test_plot_reduction_skips_missing_wheels():
    values = np.array([[[1.2, 1.1], [np.nan, np.nan]], [[np.nan, np.nan], [np.nan, np.nan]]])
    over = _reduce(values, "max")
    assert over[0] == 1.2 and np.isnan(over[1])
