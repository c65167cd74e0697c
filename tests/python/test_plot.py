"""Plot helpers: a PNG is written, the axes carry units, and the plotted data are the converted values."""

import numpy as np

import trackdyn
import trackdyn.plot as tplot
from conftest import sweep_rows

PNG_SIGNATURE = b"\x89PNG\r\n\x1a\n"
# kN conversion and km/h conversion are single multiplications: one rounding, relative 1e-15.
CONVERSION_RTOL = 1e-15
# A readable 8 x 4.5 in figure at 120 dpi is tens of kB; an empty canvas compresses to a few kB at most.
MIN_PNG_BYTES = 5000


def _is_png(path):
    data = path.read_bytes()
    return data[:8] == PNG_SIGNATURE and len(data) > MIN_PNG_BYTES


def test_contact_force_plot(run_file, tmp_path):
    out = tmp_path / "force.png"
    with trackdyn.open(run_file) as r:
        fig = tplot.contact_force(r, wheelsets=(1, 2), rails=("left", "right"), path=out)
        _, f12 = r.contact_force(1, "right")
        nt = len(r.time)
        track = r.track
    assert _is_png(out)
    ax = fig.axes[0]
    assert ax.get_xlabel().endswith("[m]") and ax.get_ylabel().endswith("[kN]")
    lines = [line for line in ax.get_lines() if len(line.get_ydata()) == nt]
    assert [line.get_label() for line in lines] == ["wheelset 1, left rail", "wheelset 1, right rail",
                                                    "wheelset 2, left rail", "wheelset 2, right rail"]
    np.testing.assert_allclose(lines[1].get_ydata(), f12 / 1e3, rtol=CONVERSION_RTOL)
    # the track as the file has it: the slab's start (dashed) and the sleepers over the void (dotted)
    marks = sorted(line.get_xdata()[0] for line in ax.get_lines() if line.get_linestyle() in ("--", ":")
                   and len(line.get_xdata()) == 2 and line.get_xdata()[0] == line.get_xdata()[1])
    assert marks == sorted([track.x_of(10), track.x_of(11), track.section("slab").start])


def test_ratios_against_speed_grouped(sweep_h5, tmp_path):
    out = tmp_path / "ratios.png"
    table = trackdyn.read_summary_table(sweep_h5)
    fig = tplot.ratios_against_speed(table, group_by="usp", path=out)
    assert _is_png(out)
    overload_ax, unload_ax = fig.axes
    assert overload_ax.get_xlabel() == "Speed [km/h]"
    assert overload_ax.get_ylabel().endswith("[-]")
    rows = sweep_rows()
    lines = overload_ax.get_lines()
    assert len(lines) == 2                         # one per USP stiffness
    assert lines[0].get_label() == "usp = 50 kN/mm"   # 5e7 N/m shown in kN/mm
    first = [r for r in rows if r[1] == rows[0][1]]
    np.testing.assert_allclose(lines[0].get_xdata(), [r[0] * 3.6 for r in first], rtol=CONVERSION_RTOL)
    np.testing.assert_array_equal(lines[0].get_ydata(), [r[3].max() for r in first])
    np.testing.assert_array_equal(unload_ax.get_lines()[1].get_ydata(),
                                  [r[4].min() for r in rows if r[1] == rows[-1][1]])


def test_quantity_against_speed_from_csv_grouped_by_string(sweep_csv, tmp_path):
    out = tmp_path / "overload.png"
    table = trackdyn.read_summary_table(sweep_csv)
    fig = tplot.quantity_against_speed(table, "overload", group_by="variant", path=out)
    assert _is_png(out)
    labels = sorted(line.get_label() for line in fig.axes[0].get_lines())
    assert labels == ["variant = broken", "variant = stiff", "variant = usp"]
