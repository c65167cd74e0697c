"""A finished (or interrupted) ``trackdyn sweep`` folder: its summary table (summary.h5, else summary.csv) and its
per-case run files.

    sweep = trackdyn.open_sweep("out/transition_sweep")
    df = sweep.to_pandas()             # one row per case, e.g. df["max_force_w1_left [kN]"]
    with sweep.run(df.index[0]) as r:  # that case's run file
        ...
"""

import os

import numpy as np

from .labels import RAILS
from .table import read_summary_table

__all__ = ["ENGINEERING_UNITS", "Sweep", "open_sweep"]

# The units a track engineer quotes (docs/case-format.md): stored SI units -> (factor, shown units).
ENGINEERING_UNITS = {
    "N": (1e-3, "kN"),
    "N/m": (1e-6, "kN/mm"),
    "N m-1": (1e-6, "kN/mm"),
    "N s/m": (1e-3, "kN s/m"),
    "Ns/m": (1e-3, "kN s/m"),
    "N s m-1": (1e-3, "kN s/m"),
    "m/s": (3.6, "km/h"),
    "m s-1": (3.6, "km/h"),
}
# Summary columns that hold a sleeper label (1-based; docs/outputs.md): integers without units. Files of
# schema_version 1 wrote their units as "1 (1-based)", later ones "1" with a units_note, the CSV "[1]".
LABEL_COLUMNS = ("max_pad_force_sleeper", "max_ballast_force_sleeper")
# Displacements and gaps are shown in mm; other lengths (positions, windows) stay in m.
_MM_QUANTITIES = ("displacement", "gap")


def _dimensionless(units):
    """"1", "" and the older "1 (steps)" / "1 (1-based)" strings."""
    return units.strip() in ("", "1", "-") or units.strip().startswith("1 (")


def _shown(name, units, system):
    """(factor, units shown) of column ``name`` stored in ``units``."""
    if system == "SI":
        return 1.0, units
    if units == "m" and any(q in name for q in _MM_QUANTITIES):
        return 1e3, "mm"
    return ENGINEERING_UNITS.get(units, (1.0, units))


def _column_name(name, units):
    return name if units in ("", None) else f"{name} [{units}]"


class Sweep:
    """The sweep in folder ``path``: ``table`` (trackdyn.SummaryTable), ``names`` (the case names, in table order),
    ``run(name)`` (a case's run file) and ``to_pandas()``."""

    def __init__(self, path):
        self.path = os.fspath(path)
        if not os.path.isdir(self.path):
            raise FileNotFoundError(f"trackdyn: '{self.path}' is not a sweep folder")
        for summary in ("summary.h5", "summary.csv"):
            candidate = os.path.join(self.path, summary)
            if os.path.isfile(candidate):
                self.summary_path = candidate
                break
        else:
            raise FileNotFoundError(f"trackdyn: '{self.path}' has neither summary.h5 nor summary.csv")
        self.table = read_summary_table(self.summary_path)
        if "name" not in self.table:
            raise ValueError(f"trackdyn: '{self.summary_path}' has no 'name' column")

    def __repr__(self):
        return f"<trackdyn.Sweep '{self.path}': {self.table.n_rows} cases from {os.path.basename(self.summary_path)}>"

    @property
    def names(self):
        return [str(n) for n in self.table["name"]]

    def run(self, name):
        """The run file of case ``name`` (trackdyn.Result)."""
        from .result import Result

        if name not in self.names:
            raise KeyError(f"trackdyn: no case '{name}' in '{self.summary_path}'")
        return Result(os.path.join(self.path, f"{name}.h5"))

    def to_pandas(self, units="engineering"):
        """The summary as a pandas.DataFrame: one row per case, indexed by its name, with flat columns whose names
        carry their units: a per-wheel array becomes one column per wheelset label and rail,
        ``max_force_w1_left [kN]``; swept keys keep their key, ``simulation.speed [km/h]``.

        ``units="engineering"`` (default) shows kN, kN/mm, kN s/m, km/h and mm (displacements, gaps);
        ``units="SI"`` keeps the file's numbers. Dimensionless columns are marked ``[1]``; names and labels
        (``max_ballast_force_sleeper``) carry none. Missing values (a failed case, a wheel outside the summary
        window) are NaN.
        """
        import pandas as pd

        if units not in ("engineering", "SI"):
            raise ValueError(f"trackdyn: units={units!r}: expected 'engineering' or 'SI'")
        data = {}
        for name in self.table.columns:
            values = self.table[name]
            stored = self.table.units.get(name, "")
            if values.dtype == object:
                data[name] = values
                continue
            if name in LABEL_COLUMNS:   # a label: an integer, no units (NaN where a case failed)
                data[name] = values.astype(np.int64) if np.isfinite(values).all() else values
                continue
            factor, shown = _shown(name, stored, units)
            if _dimensionless(stored):
                shown = "1"
            values = np.asarray(values, dtype=float) * factor if factor != 1.0 else values
            if values.ndim == 1:
                data[_column_name(name, shown)] = values
            elif values.ndim == 3 and values.shape[2] == 2:
                for w in range(values.shape[1]):
                    for r, rail in enumerate(RAILS):
                        data[_column_name(f"{name}_w{w + 1}_{rail}", shown)] = values[:, w, r]
            else:
                flat = values.reshape(values.shape[0], -1)
                for k in range(flat.shape[1]):
                    data[_column_name(f"{name}_{k + 1}", shown)] = flat[:, k]
        frame = pd.DataFrame(data)
        return frame.set_index("name")


    def to_xarray(self):
        """summary.h5's /summary as an xarray.Dataset over the dimension ``case`` (coordinates ``case`` 1..n and
        ``name``; per-wheel columns case x wheelset x rail), opened with
        ``xarray.open_dataset(summary.h5, group="/summary", engine="h5netcdf")``, values in SI as stored. A
        summary.h5 without dimension scales (written before schema_version 2), or a sweep with only summary.csv, is
        a trackdyn.SchemaError."""
        import xarray as xr

        from .result import SchemaError

        path = os.path.join(self.path, "summary.h5")
        if not os.path.isfile(path):
            raise SchemaError(f"trackdyn: '{self.path}' has no summary.h5 (to_xarray reads it; to_pandas reads "
                              "summary.csv too)")
        try:
            ds = xr.open_dataset(path, group="/summary", engine="h5netcdf", decode_times=False,
                                 decode_timedelta=False)
        except ValueError as error:
            raise SchemaError(f"trackdyn: '{path}': /summary does not open with xarray (no dimension scales: "
                              f"written before schema_version 2?): {error}") from error
        return ds.assign_coords({n: ds[n].astype(str) for n in ds.coords if ds[n].dtype.kind == "S"})


def open_sweep(path):
    """Open the sweep folder ``path`` (what ``trackdyn sweep -o PATH`` wrote): a Sweep."""
    return Sweep(path)
