"""Plots of trackdyn results, drawn on matplotlib's Agg canvas (no display, no pyplot state) and saved as PNG.

Every function returns the matplotlib Figure (shown inline by Jupyter) and saves it when ``path`` is given.
"""

# The Agg canvas is attached to each Figure explicitly, so the global backend is left alone (switching it would
# break a notebook's inline display) and no display is needed.
import warnings

import numpy as np
from matplotlib.backends.backend_agg import FigureCanvasAgg
from matplotlib.figure import Figure

from .labels import RAILS, rail_position

__all__ = ["contact_force", "mark_track", "quantity_against_speed", "ratios_against_speed", "ratios_by_design",
           "unit_label"]


def unit_label(name, units):
    """'name [units]', with '-' for a dimensionless quantity."""
    return f"{name} [{units if units not in ('', '1') else '-'}]"


def _new_figure(ncols=1, size=(8.0, 4.5)):
    fig = Figure(figsize=size, layout="constrained")
    FigureCanvasAgg(fig)
    axes = [fig.add_subplot(1, ncols, i + 1) for i in range(ncols)]
    return fig, axes


def _finish(fig, path, dpi=120):
    if path is not None:
        fig.savefig(path, dpi=dpi, format="png")
    return fig


def mark_track(ax, track, voids=True, sections=True):
    """Marks a trackdyn.Track on an axis over x [m]: the section boundaries (dashed, named) and the sleepers over
    a void (dotted), as the file describes them."""
    if sections:
        for s in track.sections[1:]:
            ax.axvline(s.start, color="k", lw=0.8, ls="--")
            ax.annotate(f"{s.name} ->", (s.start, 1.0), xycoords=("data", "axes fraction"), xytext=(3, -10),
                        textcoords="offset points", fontsize="x-small")
    if voids:
        for n in track.void_sleepers:
            ax.axvline(track.x_of(n), color="0.6", lw=0.7, ls=":")


def contact_force(result, wheelsets=(1,), rails=("left", "right"), path=None, title=None, track=True):
    """Wheel-rail contact force [kN] against the wheelset's position [m].

    ``result``: a trackdyn.Result; ``wheelsets``: labels (1 = leading); ``rails``: "left" / "right". The static
    force is drawn dashed when the file has it; with ``track``, the section boundaries and the sleepers over a
    void are marked (mark_track).
    """
    from .result import STATIC_FORCE
    from .labels import wheelset_position

    fig, (ax,) = _new_figure()
    static = None
    if STATIC_FORCE in result:
        static = result.get(STATIC_FORCE)[0]
    for w in np.atleast_1d(wheelsets):
        for r in np.atleast_1d(rails):
            x, force = result.contact_force(int(w), r)
            rail = RAILS[rail_position(r)]
            (line,) = ax.plot(x, force / 1e3, lw=0.9, label=f"wheelset {int(w)}, {rail} rail")
            if static is not None:
                ax.axhline(static[wheelset_position(int(w), static.shape[0]), rail_position(rail)] / 1e3, ls="--",
                           lw=0.7, color=line.get_color())
    if track:
        mark_track(ax, result.track)
    ax.set_xlabel(unit_label("Position of the wheelset", "m"))
    ax.set_ylabel(unit_label("Contact force", "kN"))
    ax.grid(True, alpha=0.3)
    ax.legend(fontsize="small")
    ax.set_title(title if title is not None else result.path, fontsize="small")
    return _finish(fig, path)


def _speed_column(table, speed):
    if speed is not None:
        return speed
    for name in ("simulation.speed", "speed"):
        if name in table:
            return name
    raise KeyError(f"trackdyn: no speed column (simulation.speed or speed) among {list(table)}")


def _speed_values(table, speed, speed_unit):
    values = np.asarray(table[speed], dtype=float)
    units = table.units.get(speed, "")
    if speed_unit == "km/h" and units == "m/s":
        return values * 3.6, "km/h"
    return values, units


def _reduce(values, how):
    values = np.asarray(values, dtype=float)
    if values.ndim == 1:
        return values
    flat = values.reshape(values.shape[0], -1)
    # over the wheels that have a value: a wheelset outside the summary window is missing (NaN), not a result;
    # a case with none stays NaN (a gap in the line)
    with np.errstate(invalid="ignore"), warnings.catch_warnings():
        warnings.simplefilter("ignore", RuntimeWarning)  # all-NaN rows
        return np.nanmax(flat, axis=1) if how == "max" else np.nanmin(flat, axis=1)


# Track engineers quote stiffness in kN/mm and damping in kNs/m (docs/case-format.md): group labels use those.
_DISPLAY_UNITS = {"N/m": (1e-6, "kN/mm"), "Ns/m": (1e-3, "kNs/m"), "N": (1e-3, "kN"), "m": (1e3, "mm")}


def _group_label(table, group_by, value):
    units = table.units.get(group_by, "")
    if isinstance(value, (float, np.floating, int, np.integer)) and not isinstance(value, bool):
        scale, units = _DISPLAY_UNITS.get(units, (1.0, units))
        value = f"{value * scale:g}"
    return f"{group_by} = {value}" + (f" {units}" if units not in ("", "1") else "")


def _plot_against_speed(ax, table, quantity, speed, group_by, reduce, speed_unit):
    x, x_units = _speed_values(table, _speed_column(table, speed), speed_unit)
    how = reduce if reduce is not None else ("min" if "unload" in quantity or quantity.startswith("min") else "max")
    y = _reduce(table[quantity], how)
    if group_by is None:
        groups = [(None, np.ones(len(x), dtype=bool))]
    else:
        keys = np.asarray(table[group_by])
        groups = [(value, keys == value) for value in dict.fromkeys(keys.tolist())]
    for value, mask in groups:
        order = np.argsort(x[mask], kind="stable")
        label = None if value is None else _group_label(table, group_by, value)
        ax.plot(x[mask][order], y[mask][order], marker="o", ms=4, lw=1.0, label=label)
    ax.set_xlabel(unit_label("Speed", x_units))
    ax.set_ylabel(unit_label(quantity + ("" if np.ndim(table[quantity]) == 1 else f" ({how})"),
                             table.units.get(quantity, "")))
    ax.grid(True, alpha=0.3)
    if group_by is not None:
        ax.legend(fontsize="small")


def quantity_against_speed(table, quantity, speed=None, group_by=None, reduce=None, speed_unit="km/h",
                           path=None):
    """One summary column against speed, a line per value of ``group_by``.

    ``table``: a SummaryTable. A per-case array column (e.g. n x nw x 2) is reduced per case with ``reduce``
    ("max" or "min"; default "min" for unload and min-* columns, else "max"). ``speed``: the speed column
    (default: simulation.speed or speed); speeds in m/s are shown in km/h.
    """
    fig, (ax,) = _new_figure()
    _plot_against_speed(ax, table, quantity, speed, group_by, reduce, speed_unit)
    return _finish(fig, path)


def ratios_against_speed(table, speed=None, group_by=None, overload="overload", unload="unload",
                         speed_unit="km/h", path=None):
    """Overload (max/static, the largest over wheels) and unload (min/static, the smallest) ratios against
    speed, side by side, a line per value of ``group_by``."""
    fig, (left, right) = _new_figure(ncols=2, size=(11.0, 4.5))
    _plot_against_speed(left, table, overload, speed, group_by, "max", speed_unit)
    _plot_against_speed(right, table, unload, speed, group_by, "min", speed_unit)
    return _finish(fig, path)


def _grid_columns(table, speed):
    """The sweep parameters other than speed: the columns between ``design`` and ``static_force``
    (``trackdyn sweep`` writes name, design, the grid keys, then the metrics)."""
    cols = table.columns
    if "design" not in cols or "static_force" not in cols:
        return []
    return [c for c in cols[cols.index("design") + 1:cols.index("static_force")] if c != speed]


def ratios_by_design(table, speed=None, speed_unit="km/h", path=None, title=None):
    """Overload (max/static, largest over all wheels) and unload (min/static, smallest) against speed, one line
    per design and value of every other sweep parameter. Cases that did not complete (NaN) are left out; a
    line identical to an earlier one of the same design (a variant that removes the parameter, e.g. no USP
    under a USP-stiffness grid) is drawn once."""
    sp = _speed_column(table, speed)
    x, x_units = _speed_values(table, sp, speed_unit)
    over = _reduce(table["overload"], "max")
    under = _reduce(table["unload"], "min")
    others = _grid_columns(table, sp)
    designs = np.asarray(table["design"]) if "design" in table else np.array(["case"] * len(x), dtype=object)
    def cell(c, i):  # NaN (a parameter the design does not have) groups as None
        v = table[c][i]
        return None if isinstance(v, (float, np.floating)) and np.isnan(v) else v

    keys = [tuple([designs[i]] + [cell(c, i) for c in others]) for i in range(len(x))]
    fig, (left, right) = _new_figure(ncols=2, size=(12.0, 4.8))
    drawn = []
    for key in dict.fromkeys(keys):
        mask = np.array([k == key for k in keys]) & np.isfinite(over) & np.isfinite(under)
        if not mask.any():
            continue
        order = np.argsort(x[mask], kind="stable")
        line = (key[0], tuple(x[mask][order]), tuple(over[mask][order]), tuple(under[mask][order]))
        if line in drawn:
            continue
        drawn.append(line)
        label = ", ".join([str(key[0])] + [_group_label(table, c, v) for c, v in zip(others, key[1:])
                                            if v is not None and v != "n/a"])
        left.plot(x[mask][order], over[mask][order], marker="o", ms=4, lw=1.0, label=label)
        right.plot(x[mask][order], under[mask][order], marker="o", ms=4, lw=1.0, label=label)
    for ax, name in ((left, "overload = max / static"), (right, "unload = min / static")):
        ax.set_xlabel(unit_label("Speed", x_units))
        ax.set_ylabel(name + " [-]")
        ax.grid(True, alpha=0.3)
    left.legend(fontsize="x-small")
    if title:
        fig.suptitle(title, fontsize="small")
    return _finish(fig, path)
