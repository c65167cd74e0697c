"""xarray Datasets of a group whose datasets have no dimension scales, built with h5py.

``xarray.open_dataset(..., engine="h5netcdf")`` refuses a dataset with an unnamed axis: every dataset of a
schema_version 1 run file, and a receptance file's. Here each dataset's dimensions come from the table below (the
dimension names of schema_version 2, docs/outputs.md), and each group gets the coordinates those dimensions have
there: time [s] (or position [m] in a static analysis), wheelset
1..nw, rail "left"/"right", sleeper 1..ns with x [m], point, dof (the vehicle coordinate names), rail_mode and
sleeper_mode 1..n, bound "start"/"end"; and a receptance file's frequency [Hz] and part "real"/"imaginary".
"""

import re

import h5py
import numpy as np

__all__ = ["DIMS", "group_dataset"]

# Dataset path (a regular expression over the full path) -> its dimension names, axis by axis. "series" stands for
# the first axis of a time series: "time" in a dynamic run, "position" in a static analysis.
DIMS = [
    (r"/case/(source|resolved)", ()),
    (r"/time", ("series",)),
    (r"/vehicle/position", ("series",)),
    (r"/vehicle/wheelset_offset", ("wheelset",)),
    (r"/vehicle/dof_names", ("dof",)),
    (r"/vehicle/(displacement|velocity)", ("series", "dof")),
    (r"/contact/force", ("series", "wheelset", "rail")),
    (r"/contact/static_force", ("wheelset", "rail")),
    (r"/rail/(displacement|bending_moment)_under_wheel", ("series", "wheelset", "rail")),
    (r"/rail/(seat_displacement|pad_force)", ("series", "sleeper", "rail")),
    (r"/sleeper/x", ("sleeper",)),
    (r"/sleeper/(displacement|acceleration)", ("series", "sleeper", "rail")),
    (r"/sleeper/ballast_force", ("series", "sleeper")),
    (r"/sleeper/bending_moment", ("series", "sleeper", "point")),
    (r"/track/stiffness", ("series", "rail")),
    (r"/probes/[^/]+/(displacement|velocity|acceleration)", ("series",)),
    (r"/modes/rail/frequency", ("rail_mode",)),
    (r"/modes/sleeper/frequency", ("sleeper_mode",)),
    (r"/summary/window", ("bound",)),
    (r"/receptance/frequency", ("frequency",)),             # trackdyn receptance -o
    (r"/receptance/point", ("frequency", "part")),
    (r"/summary/[^/]+", None),   # nw x 2 per wheel, else a scalar: by its rank
]
POINTS = ("left_seat", "centre", "right_seat")   # /sleeper/bending_moment's third axis (docs/outputs.md)
BOUNDS = ("start", "end")                        # /summary/window
PARTS = ("real", "imaginary")                    # /receptance/point


def _dims(path, shape):
    for pattern, dims in DIMS:
        if re.fullmatch(pattern, path):
            if dims is None:
                dims = ("wheelset", "rail") if len(shape) == 2 else ()
            if len(dims) != len(shape):
                raise ValueError(f"trackdyn: {path} has shape {shape}, expected the dimensions {dims}")
            return dims
    raise KeyError(f"trackdyn: {path}: not a dataset of schema_version 1 (docs/outputs.md)")


def _values(obj):
    if h5py.check_string_dtype(obj.dtype) is not None:
        values = obj.asstr()[()]
        return np.asarray(values, dtype=object) if isinstance(values, np.ndarray) else str(values)
    return obj[()]


def _attrs(obj):
    out = {}
    for key, value in obj.attrs.items():
        if isinstance(value, (bytes, np.bytes_)):
            value = value.decode("utf-8")
        out[key] = value
    return out


def group_dataset(file, group, static):
    """The xarray.Dataset of ``group`` (a path) of the open h5py.File ``file``; ``static``: a static analysis."""
    import xarray as xr

    series = "position" if static else "time"
    variables, sizes = {}, {}
    for name, obj in file[group].items():
        if not isinstance(obj, h5py.Dataset):
            continue
        path = f"{group.rstrip('/')}/{name}"
        dims = tuple(series if d == "series" else d for d in _dims(path, obj.shape))
        for d, n in zip(dims, obj.shape):
            if sizes.setdefault(d, n) != n:
                raise ValueError(f"trackdyn: {path}: dimension {d} has {n} entries here, {sizes[d]} elsewhere in "
                                 f"{group}")
        variables[name] = xr.Variable(dims, _values(obj), attrs=_attrs(obj))
    coords = {}
    for d, n in sizes.items():
        if d == "time":
            coords[d] = xr.Variable(d, file["/time"][()], attrs=_attrs(file["/time"]))
        elif d == "position":
            coords[d] = xr.Variable(d, file["/vehicle/position"][()], attrs=_attrs(file["/vehicle/position"]))
        elif d == "rail":
            coords[d] = ("rail", ["left", "right"][:n])
        elif d == "point":
            coords[d] = ("point", list(POINTS[:n]))
        elif d == "bound":
            coords[d] = ("bound", list(BOUNDS[:n]))
        elif d == "part":
            coords[d] = ("part", list(PARTS[:n]))
        elif d == "frequency":
            coords[d] = xr.Variable(d, file["/receptance/frequency"][()], attrs=_attrs(file["/receptance/frequency"]))
        elif d == "dof":
            coords[d] = ("dof", list(_values(file["/vehicle/dof_names"])))
        else:   # wheelset, sleeper, rail_mode, sleeper_mode: 1-based labels
            coords[d] = xr.Variable(d, np.arange(1, n + 1, dtype=np.int32), attrs={"units": "1"})
    if "sleeper" in sizes:
        coords["x"] = xr.Variable("sleeper", file["/sleeper/x"][()], attrs=_attrs(file["/sleeper/x"]))
    # a dataset that is a coordinate (/time, /sleeper/x, /vehicle/dof_names, a static /vehicle/position) is one
    stored = {"dof_names"} | ({"position"} if series == "position" else set())
    for name in [n for n in variables if n in coords or n in stored]:
        variables.pop(name)
    return xr.Dataset(variables, coords=coords)
