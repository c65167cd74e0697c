"""The run-file reader against files written with h5py in the layout of docs/outputs.md (conftest.py)."""

import warnings

import numpy as np
import pytest

import trackdyn
from conftest import NS, NT, NW, OFFSETS, RATE, SPEED, START, STATIC, ballast_formula, force_formula, write_run

# The reader only copies stored doubles: exact equality is expected; the formulas are recomputed here in the same
# operation order, so any difference is a reader error. Quantities derived in the reader (position - offset)
# get one rounding: a relative 1e-14 bound.
DERIVED_RTOL = 1e-14


def test_get_returns_values_and_units(run_file):
    with trackdyn.open(run_file) as r:
        t, units = r.get("/time")
        assert units == "s"
        np.testing.assert_array_equal(t, np.arange(NT) / RATE)
        force, units = r.get("contact/force")   # leading slash optional
        assert units == "N"
        assert force.shape == (NT, NW, 2)
        names, units = r.get("/vehicle/dof_names")
        assert list(names) == ["carbody.bounce", "carbody.pitch"]
        assert "/contact/force" in r
        assert "/contact/force" in r.datasets()


def test_missing_dataset_is_a_clear_key_error(run_file):
    with trackdyn.open(run_file) as r:
        with pytest.raises(KeyError, match="/contact/forces"):
            r.get("/contact/forces")
        with pytest.raises(KeyError, match="group"):
            r.get("/contact")
        with pytest.raises(KeyError, match="did you mean /contact/force"):
            r.get("/force")


def test_time_position_and_attributes(run_file):
    with trackdyn.open(run_file) as r:
        assert not r.is_static
        np.testing.assert_array_equal(r.time, np.arange(NT) / RATE)
        np.testing.assert_array_equal(r.position, START + SPEED * np.arange(NT) / RATE)
        assert r.status == "complete"
        attrs = r.attrs
        assert attrs["schema_version"] == 1
        assert attrs["trackdyn_version"] == "0.1.0"
        assert attrs["case"].startswith("title")


def test_contact_force_selects_wheelset_and_rail(run_file):
    k = np.arange(NT)
    with trackdyn.open(run_file) as r:
        for w in range(NW):
            for rail in (0, 1):
                x, f = r.contact_force(wheelset=w, rail=rail)
                np.testing.assert_array_equal(f, force_formula(k, w, rail))
                np.testing.assert_allclose(x, START + SPEED * k / RATE - OFFSETS[w], rtol=DERIVED_RTOL)
        with pytest.raises(IndexError, match="wheelset 4"):
            r.contact_force(wheelset=NW)
        with pytest.raises(IndexError, match="rail 2"):
            r.contact_force(rail=2)


def test_contact_force_without_offsets_warns(tmp_path):
    path = write_run(tmp_path / "no_offsets.h5", with_offsets=False)
    with trackdyn.open(path) as r:
        with warnings.catch_warnings():
            warnings.simplefilter("error")
            r.contact_force(0, 0)   # the leading wheelset needs no offset
        with pytest.warns(UserWarning, match="wheelset_offset"):
            x, _ = r.contact_force(2, 0)
        np.testing.assert_array_equal(x, r.position)


def test_sleeper_forces(run_file):
    with trackdyn.open(run_file) as r:
        force, x = r.sleeper_forces()
    assert force.shape == (NT, NS)
    np.testing.assert_array_equal(force, ballast_formula(np.arange(NT)[:, None], np.arange(NS)[None, :]))
    np.testing.assert_array_equal(x, 0.3 + 0.6 * np.arange(NS))


def test_summary(run_file):
    k = np.arange(NT)
    expected_max = force_formula(k[:, None, None], np.arange(NW)[None, :, None], np.arange(2)[None, None, :]).max(0)
    with trackdyn.open(run_file) as r:
        s = r.summary
        units = r.summary_units
    np.testing.assert_array_equal(s["max_contact_force"], expected_max)
    np.testing.assert_array_equal(s["overload"], expected_max / STATIC)
    assert s["max_rail_displacement"] == 1.25e-3 and isinstance(s["max_rail_displacement"], float)
    assert s["max_ballast_force_sleeper"] == 7 and isinstance(s["max_ballast_force_sleeper"], int)
    assert units["max_contact_force"] == "N" and units["overload"] == "1"


def test_static_analysis_and_partial_status(tmp_path):
    path = write_run(tmp_path / "static.h5", status="partial", static_analysis=True)
    with trackdyn.open(path) as r:
        assert r.is_static
        assert r.status == "partial"
        with pytest.raises(KeyError, match="static analysis"):
            _ = r.time
        np.testing.assert_array_equal(r.position, START + 0.15 * np.arange(NT))
        assert "static" in repr(r)


def test_unreadable_file(tmp_path):
    with pytest.raises(OSError, match="cannot open"):
        trackdyn.open(tmp_path / "nothing.h5")
