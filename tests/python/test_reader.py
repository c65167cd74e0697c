"""The run-file reader on a file the solver wrote (conftest.run_file: tests/python/small.toml), compared with the
file's datasets read by h5py; synthetic files only for an older layout, a partial run and an [output] selection."""

import subprocess
import sys
import warnings

import h5py
import numpy as np
import pytest

import trackdyn
from conftest import NT, START, force_formula, write_run

# small.toml: 100 km/h from x = 3.5 m, samples at 5 kHz, a bogie with wheelsets 2.5 m apart, 22 sleepers at 0.6 m.
SPEED = 100 / 3.6
OUTPUT_RATE = 5000.0
WHEELSET_SPACING = 2.5
NS = 22
# Quantities the reader derives (position - offset) get one rounding: a relative 1e-14 bound; the solver's
# positions and times are sums of steps, within 1e-9 m and 1e-12 s of the closed form.
DERIVED_RTOL = 1e-14
POSITION_ATOL = 1e-9
TIME_ATOL = 1e-12


def raw(path, name):
    with h5py.File(path, "r") as f:
        return f[name][()]


def test_get_returns_the_stored_values_and_units(run_file):
    with trackdyn.open(run_file) as r:
        force, units = r.get("contact/force")   # leading slash optional
        assert units == "N"
        np.testing.assert_array_equal(force, raw(run_file, "/contact/force"))
        names, _ = r.get("/vehicle/translation_dof")
        assert all(isinstance(n, str) for n in names) and any("wheelset1" in n for n in names)
        assert "/contact/force" in r and "/contact/force" in r.datasets()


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
        assert not r.is_static and r.status == "complete"
        t = r.time
        np.testing.assert_allclose(t, np.arange(len(t)) / OUTPUT_RATE, rtol=0, atol=TIME_ATOL)
        np.testing.assert_allclose(r.position, 3.5 + SPEED * t, rtol=0, atol=POSITION_ATOL)
        assert r.attrs["title"].startswith("pytest: a bogie")
        assert r.schema_version == r.attrs["schema_version"] >= 1


def test_contact_force_selects_by_label(run_file):
    force = raw(run_file, "/contact/force")
    with trackdyn.open(run_file) as r:
        assert r.wheelsets == [1, 2]
        x1, f = r.contact_force(wheelset=1, rail="left")   # 1 = the leading wheelset
        np.testing.assert_array_equal(f, force[:, 0, 0])
        np.testing.assert_array_equal(x1, r.position)
        x2, f = r.contact_force(wheelset=2, rail="right")
        np.testing.assert_array_equal(f, force[:, 1, 1])
        np.testing.assert_allclose(x2, r.position - WHEELSET_SPACING, rtol=DERIVED_RTOL)
        np.testing.assert_array_equal(r.contact_force(2, " Right ")[1], force[:, 1, 1])


def test_wheelset_zero_is_a_value_error_naming_the_base(run_file):
    with trackdyn.open(run_file) as r:
        with pytest.raises(ValueError, match=r"wheelset 0: wheelsets are numbered from 1 \(1 = the leading one\)"):
            r.contact_force(wheelset=0)
        with pytest.raises(ValueError, match="numbered from 1"):
            r.wheelset_position(0)
        with pytest.raises(IndexError, match=r"wheelset 3 out of range: this file has wheelsets 1\.\.2"):
            r.contact_force(wheelset=3)
        with pytest.raises(ValueError, match='rail .middle.: expected "left" or "right"'):
            r.contact_force(rail="middle")
        # rails are named, never numbered: 0 and 1 are array positions, and a clear error
        for position in (0, 1, 2):
            with pytest.raises(ValueError, match=f'rail {position}: rails are named "left" and "right"'):
                r.contact_force(rail=position)


def test_sleeper_forces(run_file):
    with trackdyn.open(run_file) as r:
        force, x = r.sleeper_forces()
        nt = len(r.time)
    assert force.shape == (nt, NS)
    np.testing.assert_array_equal(force, raw(run_file, "/sleeper/ballast_force"))
    np.testing.assert_allclose(np.diff(x), 0.6, rtol=1e-12)


def test_track_from_the_file(run_file):
    with trackdyn.open(run_file) as r:
        track = r.track
        x = raw(run_file, "/sleeper/x")
    assert [(s.label, s.name, s.first, s.last) for s in track.sections] == [(1, "ballast", 1, 12),
                                                                             (2, "slab", 13, 22)]
    assert list(track.sleepers) == list(range(1, NS + 1))
    assert track.void_sleepers == [10, 11]
    assert track.voids[0].gap_from == track.voids[0].gap_to == 0.001
    assert track.x_of(10) == x[9]
    # a section ends half a spacing past its last sleeper, where the next one starts
    assert track.sections[0].end == track.sections[1].start == pytest.approx((x[11] + x[12]) / 2, abs=1e-12)
    assert track.section_of(13).name == "slab" and track.section("slab").label == 2
    with pytest.raises(ValueError, match="sleepers are numbered from 1"):
        track.x_of(0)


def test_track_datasets_agree_with_the_resolved_case(run_file):
    # two sources in one file: /track's datasets (what Result.track reads) and the resolved case's TOML
    with trackdyn.open(run_file) as r:
        x = r.get("/track/x")[0]
        from_datasets = r.track
        from_case = trackdyn.Track.from_resolved_case(r, x)
    assert from_datasets.sections == from_case.sections
    assert from_datasets.voids == from_case.voids
    np.testing.assert_array_equal(from_datasets.x, raw(run_file, "/sleeper/x"))


def test_summary(run_file):
    with trackdyn.open(run_file) as r:
        s, units = r.summary, r.summary_units
    np.testing.assert_array_equal(s["overload"], raw(run_file, "/summary/overload"))
    assert s["overload"].shape == (2, 2) and isinstance(s["max_rail_displacement"], float)
    assert units["max_force"] == "N"


def test_plot_is_an_attribute_of_the_package():
    # a fresh interpreter: other tests import trackdyn.plot, which would set the attribute anyway
    code = "import trackdyn, sys; sys.exit(0 if callable(trackdyn.plot.contact_force) else 1)"
    assert subprocess.run([sys.executable, "-c", code]).returncode == 0


def test_to_xarray_opens_every_group(run_file):
    # with dimension scales (schema_version 2): xarray.open_dataset; without (1): built with h5py (trackdyn.h5dims)
    with trackdyn.open(run_file) as r:
        groups = r.to_xarray()
        contact = r.to_xarray("contact")
        assert set(groups) == set(r.groups()) and len(groups) >= 7
        nt = len(r.time)
    assert contact["force"].dims == ("time", "wheelset", "rail")
    assert list(contact["wheelset"].values) == [1, 2]
    assert [str(v) for v in contact["rail"].values] == ["left", "right"]
    assert contact["force"].attrs["units"] == "N" and contact.sizes["time"] == nt
    force = raw(run_file, "/contact/force")
    np.testing.assert_array_equal(contact["force"].sel(wheelset=1, rail="left").values, force[:, 0, 0])
    np.testing.assert_array_equal(contact["force"].sel(wheelset=2, rail="right").values, force[:, 1, 1])
    np.testing.assert_array_equal(contact["time"].values, raw(run_file, "/time"))
    sleeper = groups["/sleeper"]
    assert list(sleeper["sleeper"].values) == list(range(1, NS + 1))
    np.testing.assert_array_equal(sleeper["x"].values, raw(run_file, "/sleeper/x"))
    np.testing.assert_array_equal(sleeper["ballast_force"].sel(sleeper=10).values,
                                  raw(run_file, "/sleeper/ballast_force")[:, 9])
    assert sleeper["bending_moment"].dims == ("time", "sleeper", "point")
    assert groups["/rail"]["pad_force"].dims == ("time", "sleeper", "rail")
    assert groups["/summary"]["overload"].dims == ("wheelset", "rail")


def test_a_receptance_file_is_a_receptance(receptance_file):
    # trackdyn.open on a receptance file said "static", then .position was a bare KeyError (new-user trial)
    with h5py.File(receptance_file, "r") as f:
        frequency, point = f["/receptance/frequency"][()], f["/receptance/point"][()]
    with trackdyn.open(receptance_file) as r:
        assert r.kind == "receptance" and not r.is_static and "receptance" in repr(r)
        f, h = r.receptance()
        with pytest.raises(KeyError, match="receptance file: no vehicle"):
            _ = r.position
        with pytest.raises(KeyError, match="receptance file: no /time"):
            _ = r.time
    np.testing.assert_array_equal(f, frequency)
    np.testing.assert_array_equal(f, [50, 100, 150, 200, 250, 300])
    np.testing.assert_array_equal(h.real, point[:, 0])
    np.testing.assert_array_equal(h.imag, point[:, 1])
    # well below the track's first resonance (about 100 Hz here) it is nearly a spring: the receptance at 50 Hz is
    # positive (z down) and lags by a few degrees (damping), far less than the 90 degrees of a damper
    assert h[0].real > 0 and abs(np.angle(h[0], deg=True)) < 30


def test_a_run_file_has_no_receptance(run_file):
    with trackdyn.open(run_file) as r:
        assert r.kind == "dynamic"
        with pytest.raises(KeyError, match="dynamic run file, not a receptance"):
            r.receptance()


def test_to_xarray_of_a_receptance(receptance_file):
    with trackdyn.open(receptance_file) as r:
        f, h = r.receptance()
        ds = r.to_xarray("receptance")
    np.testing.assert_array_equal(ds["frequency"].values, f)
    point = ds["point"]
    np.testing.assert_array_equal(point.sel(part="real").values + 1j * point.sel(part="imaginary").values, h)


# ---- synthetic files: what a file of today's solver cannot show

def test_to_xarray_of_a_static_analysis_has_position(tmp_path):
    path = write_run(tmp_path / "static.h5", static_analysis=True)   # schema_version 1, no /time
    with trackdyn.open(path) as r:
        contact = r.to_xarray("contact")
        vehicle = r.to_xarray("vehicle")
    assert contact["force"].dims == ("position", "wheelset", "rail")
    np.testing.assert_array_equal(contact["position"].values, START + 0.15 * np.arange(NT))
    k, w, rail = 17, 3, 1
    assert contact["force"].sel(wheelset=w + 1, rail="right")[k] == force_formula(k, w, rail)
    assert "position" not in vehicle.data_vars and vehicle["wheelset_offset"].dims == ("wheelset",)


def test_an_omitted_dataset_of_a_real_file_names_the_key(selected_file):
    with trackdyn.open(selected_file) as r:
        assert "/sleeper/ballast_force" in r.omitted and "/rail/pad_force" in r.omitted
        with pytest.raises(trackdyn.OmittedError, match=r"'/sleeper/ballast_force' was left out .* output\.omit"):
            r.sleeper_forces()
        with pytest.raises(trackdyn.OmittedError, match=r"group '/rail' was left out .* output\.omit"):
            r.to_xarray("rail")
        assert "/rail" not in r.to_xarray()    # every group the file has, none that it has not
        np.testing.assert_array_equal(r.contact_force(1, "left")[1], raw(selected_file, "/contact/force")[:, 0, 0])


def test_an_omitted_dataset_names_the_output_selection(tmp_path):
    path = write_run(tmp_path / "selected.h5")
    with h5py.File(path, "r+") as f:
        del f["/sleeper/ballast_force"]
        f.attrs["omitted"] = ["/sleeper/ballast_force", "/rail/pad_force"]
    with trackdyn.open(path) as r:
        assert r.omitted == ["/sleeper/ballast_force", "/rail/pad_force"]
        with pytest.raises(trackdyn.OmittedError,
                           match=r"'/sleeper/ballast_force' was left out .* by the case key output\.omit"):
            r.sleeper_forces()
        with pytest.raises(KeyError, match="not in the file"):   # absent, but not by selection
            r.get("/sleeper/nothing")


def test_contact_force_without_offsets_warns(tmp_path):
    path = write_run(tmp_path / "no_offsets.h5", with_offsets=False)
    with trackdyn.open(path) as r:
        with warnings.catch_warnings():
            warnings.simplefilter("error")
            r.contact_force(1, "left")   # the leading wheelset needs no offset
        with pytest.warns(UserWarning, match="wheelset_offset"):
            x, _ = r.contact_force(3, "left")
        np.testing.assert_array_equal(x, r.position)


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
