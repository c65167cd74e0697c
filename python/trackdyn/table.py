"""Reading a sweep summary table (``trackdyn sweep``: one row per case), from HDF5 or CSV.

HDF5: the columns are the datasets of one group (``/summary`` when the file has that group, else the root, or the
``group`` argument), each with its first axis = case; a per-case array (e.g. nw x 2 overloads) is an n x nw x 2
dataset. A ``columns`` attribute of the group, when present, gives the column order; else the names sort. A
compound dataset is read as one column per field (units from its ``units`` attribute, a list in field order).
Every dataset's ``units`` attribute gives the column's units.

CSV: one header line of column names, each optionally followed by its unit in brackets (``speed [m/s]``); lines
starting with ``#`` are comments. A column whose every cell is a number (or empty = NaN) is float; others are str.
The per-wheel columns ``NAME.wW.RAIL`` (wheelset label W = 1..nw, RAIL ``r0``/``r1`` or ``left``/``right``) are
also gathered into one n x nw x 2 column ``NAME``, as in the HDF5 table, which takes their place in ``columns``.

Missing values are NaN: a failed case's cells, and the extremes (max_force, overload, ...) of a wheelset that never
entered the summary window (its ``in_window`` count is 0; older files wrote +-inf there, read as NaN).
"""

import csv
import os
import re

import h5py
import numpy as np

from .result import missing_as_nan

__all__ = ["SummaryTable", "read_summary_table"]

_HEADER = re.compile(r"^\s*(?P<name>.*?)\s*(?:\[(?P<units>[^\]]*)\])?\s*$")
# A per-wheel CSV column: NAME.wW.RAIL with the wheelset's label W (1 = leading) and the rail.
_PER_WHEEL = re.compile(r"^(?P<name>.+)\.w(?P<wheelset>[1-9][0-9]*)\.(?P<rail>r0|r1|left|right)$")
_RAIL_POSITION = {"r0": 0, "left": 0, "r1": 1, "right": 1}


class SummaryTable(dict):
    """A dict column name -> numpy array (first axis = case), with ``units`` (name -> str) and ``columns``
    (names in file order)."""

    def __init__(self, columns, units):
        super().__init__(columns)
        self.columns = list(columns)
        self.units = dict(units)
        lengths = {len(v) for v in columns.values()}
        if len(lengths) > 1:
            raise ValueError(f"trackdyn: summary columns of different lengths {sorted(lengths)}")
        self.n_rows = lengths.pop() if lengths else 0

    def label(self, name):
        """'name [units]' for axis labels; '-' for dimensionless."""
        units = self.units.get(name, "")
        return f"{name} [{units if units not in ('', '1') else '-'}]"

    def __repr__(self):
        cols = ", ".join(self.columns)
        return f"<trackdyn.SummaryTable {self.n_rows} rows: {cols}>"


def _decode(values):
    if values.dtype.kind in "SO":
        return np.array([v.decode("utf-8") if isinstance(v, bytes) else str(v) for v in values.ravel()],
                        dtype=object).reshape(values.shape)
    return values


def _units_attr(obj):
    units = obj.attrs.get("units", "")
    if isinstance(units, (bytes, np.bytes_)):
        units = units.decode("utf-8")
    return units


def _read_h5(path, group):
    with h5py.File(path, "r") as f:
        if group is None:
            group = "/summary" if isinstance(f.get("/summary"), h5py.Group) else "/"
        g = f.get(group)
        if not isinstance(g, h5py.Group):
            raise KeyError(f"trackdyn: no group '{group}' in '{path}'")
        columns, units = {}, {}
        order = g.attrs.get("columns")
        names = [n.decode() if isinstance(n, bytes) else str(n) for n in order] if order is not None else sorted(g)
        for name in names:
            obj = g.get(name)
            if not isinstance(obj, h5py.Dataset):
                continue
            if obj.dtype.names:  # a compound table
                field_units = obj.attrs.get("units")
                data = obj[()]
                for i, field in enumerate(obj.dtype.names):
                    columns[field] = _decode(np.asarray(data[field]))
                    if field_units is not None and i < len(field_units):
                        u = field_units[i]
                        units[field] = u.decode() if isinstance(u, bytes) else str(u)
                    else:
                        units[field] = ""
                continue
            if obj.shape == ():
                continue  # a scalar describes the sweep, it is not a column
            if h5py.check_string_dtype(obj.dtype) is not None:
                columns[name] = np.asarray(obj.asstr()[()], dtype=object)
            else:
                columns[name] = missing_as_nan(name, np.asarray(obj[()]))
            units[name] = _units_attr(obj)
    return SummaryTable(columns, units)


def _number(cell):
    cell = cell.strip()
    if cell == "":
        return np.nan
    return float(cell)


def _read_csv(path):
    with open(path, newline="", encoding="utf-8") as f:
        rows = [row for row in csv.reader(line for line in f if not line.lstrip().startswith("#")) if row]
    if not rows:
        raise ValueError(f"trackdyn: '{path}' has no header line")
    header, body = rows[0], rows[1:]
    names, units = [], {}
    for cell in header:
        match = _HEADER.match(cell)
        name = match.group("name")
        names.append(name)
        units[name] = (match.group("units") or "").strip()
    for i, row in enumerate(body, start=2):
        if len(row) != len(names):
            raise ValueError(f"trackdyn: '{path}': row {i} has {len(row)} cells, the header {len(names)}")
    columns = {}
    for j, name in enumerate(names):
        cells = [row[j] for row in body]
        try:
            # per-wheel CSV columns are NAME.wW.rR: an extreme's +-inf (older files) is missing, NaN
            columns[name] = missing_as_nan(name.split(".")[0], np.array([_number(c) for c in cells], dtype=float))
        except ValueError:
            columns[name] = np.array([c.strip() for c in cells], dtype=object)
    return _gather_per_wheel(columns, units, names)


def _gather_per_wheel(columns, units, names):
    """The table with each set of NAME.wW.RAIL columns also as one n x nw x 2 column NAME (NaN where a wheel's
    column is absent), which takes the place of the first of them in the column order."""
    groups = {}
    for name in names:
        match = _PER_WHEEL.match(name)
        if match and columns[name].dtype.kind == "f":
            groups.setdefault(match.group("name"), []).append(
                (int(match.group("wheelset")) - 1, _RAIL_POSITION[match.group("rail")], name))
    order = []
    for name in names:
        match = _PER_WHEEL.match(name)
        base = match.group("name") if match else None
        if base in groups and base not in columns:
            nw = max(w for w, _, _ in groups[base]) + 1
            gathered = np.full((len(columns[name]), nw, 2), np.nan)
            for w, r, flat in groups[base]:
                gathered[:, w, r] = columns[flat]
            columns[base] = gathered
            units[base] = units[name]
            order.append(base)
        elif base not in groups:
            order.append(name)
    table = SummaryTable(columns, units)
    table.columns = order
    return table


def read_summary_table(path, group=None):
    """The sweep summary at ``path`` (.h5/.hdf5 or .csv) as a SummaryTable."""
    path = os.fspath(path)
    extension = os.path.splitext(path)[1].lower()
    if extension == ".csv":
        return _read_csv(path)
    if extension in (".h5", ".hdf5", ".hdf"):
        return _read_h5(path, group)
    raise ValueError(f"trackdyn: '{path}': expected a .h5 or .csv summary table")
