"""Checks that a trackdyn HDF5 file describes itself (docs/outputs.md "Dimensions and coordinates", "Units").

usage: self_describing.py run|static|summary|selected FILE   (selected: a run with [output]: generic checks only)

- Every group G opens with xarray.open_dataset(FILE, group=G, engine="h5netcdf") (h5netcdf refuses a dataset with
  an axis that has no dimension scale), and every dataset of G is in it with the dimensions its DIMENSION_LIST
  names; every dimension has its coordinate variable in G itself.
- The coordinates hold labels: wheelset, sleeper, case ... = 1..n, rail = "left", "right", point = the three
  bending-moment points, x = /sleeper/x, time increasing.
- The main datasets have the dimensions docs/outputs.md gives them.
- Every `units` attribute parses with udunits2 (udunits-bin) and with pint; the one exception, the Hertz constant's
  "N m-1.5", carries a `units_note`, and its pint form N m^-1.5 is a force over a length^1.5.
"""
import subprocess
import sys

import h5py
import numpy as np
import pint
import xarray as xr

kind, path = sys.argv[1], sys.argv[2]
problems = []


def problem(text):
    problems.append(text)


def groups(f):
    out = ["/"]
    f.visititems(lambda name, obj: out.append("/" + name) if isinstance(obj, h5py.Group) else None)
    return out


def text(v):
    return v.decode() if isinstance(v, bytes) else str(v)


with h5py.File(path, "r") as f:
    all_groups = groups(f)
    datasets = {}
    f.visititems(lambda name, obj: datasets.update({"/" + name: obj}) if isinstance(obj, h5py.Dataset) else None)
    units = {}
    for p, d in datasets.items():
        if "units" not in d.attrs:
            problem(f"{p}: no units attribute")
            continue
        units[p] = (text(d.attrs["units"]), text(d.attrs.get("units_note", "")))
    expected_dims = {}
    for p, d in datasets.items():
        if d.ndim == 0:
            expected_dims[p] = ()
            continue
        names = []
        for axis, dim in enumerate(d.dims):
            if len(dim) == 0:
                if d.attrs.get("CLASS") == b"DIMENSION_SCALE" and d.ndim == 1:
                    names.append(p.rsplit("/", 1)[1])  # a coordinate variable: its own dimension
                else:
                    problem(f"{p}: axis {axis} has no dimension scale")
                    names.append(None)
                continue
            scale = dim[0].name
            if scale.rsplit("/", 1)[0] != p.rsplit("/", 1)[0]:
                problem(f"{p}: axis {axis} uses {scale}, a coordinate of another group")
            names.append(scale.rsplit("/", 1)[1])
        expected_dims[p] = tuple(names)

opened = {}
for g in all_groups:
    try:
        ds = xr.open_dataset(path, group=g, engine="h5netcdf")
    except Exception as e:  # noqa: BLE001 - the message is the finding
        problem(f"group {g}: xarray.open_dataset failed: {type(e).__name__}: {e}")
        continue
    opened[g] = ds
    for p, dims in expected_dims.items():
        parent, name = p.rsplit("/", 1)
        if (parent or "/") != g:
            continue
        if name not in ds.variables:
            problem(f"{p}: not a variable of group {g} in xarray")
            continue
        if tuple(ds[name].dims) != dims:
            problem(f"{p}: xarray dims {ds[name].dims}, its dimension scales say {dims}")
        for dim in dims:
            if dim not in ds.coords:
                problem(f"{p}: dimension {dim} has no coordinate variable in {g}")

# The coordinates' values: labels 1..n, named rails and points.
LABELS = {"wheelset", "sleeper", "case", "section", "void", "rail_mode", "sleeper_mode", "bay"}
for g, ds in opened.items():
    for dim, size in ds.sizes.items():
        if dim not in ds.coords:
            problem(f"group {g}: dimension {dim} has no coordinate")
            continue
        v = ds[dim].values
        if dim in LABELS and not np.array_equal(v, np.arange(1, size + 1)):
            problem(f"group {g}: {dim} = {v[:5]}..., expected 1..{size}")
        if dim == "rail" and [text(x) for x in v] != ["left", "right"]:
            problem(f"group {g}: rail = {list(v)}")
        if dim == "point" and [text(x) for x in v] != ["left_seat", "centre", "right_seat"]:
            problem(f"group {g}: point = {list(v)}")
        if dim in ("time", "position") and size > 1 and not (np.diff(v.astype(float)) > 0).all():
            problem(f"group {g}: {dim} is not increasing")
    if "sleeper" in ds.sizes and g not in ("/summary",):
        if "x" not in ds.coords:
            problem(f"group {g}: dimension sleeper without its coordinate x")
        elif "/sleeper" in opened and not np.array_equal(ds["x"].values, opened["/sleeper"]["x"].values):
            problem(f"group {g}: x differs from /sleeper/x")

# What docs/outputs.md says of the main datasets.
if kind in ("run", "static"):
    rec = "time" if kind == "run" else "position"
    want = {
        "/contact/force": (rec, "wheelset", "rail"),
        "/contact/static_force": ("wheelset", "rail"),
        "/contact/hertz_constant": ("wheelset",),
        "/rail/pad_force": (rec, "sleeper", "rail"),
        "/rail/seat_displacement": (rec, "sleeper", "rail"),
        "/rail/displacement_under_wheel": (rec, "wheelset", "rail"),
        "/sleeper/displacement": (rec, "sleeper", "rail"),
        "/sleeper/bending_moment": (rec, "sleeper", "point"),
        "/sleeper/ballast_force": (rec, "sleeper"),
        "/vehicle/displacement": (rec, "translation_dof"),
        "/vehicle/rotation": (rec, "rotation_dof"),
        "/vehicle/velocity": (rec, "translation_dof"),
        "/vehicle/angular_velocity": (rec, "rotation_dof"),
        "/summary/max_force": ("wheelset", "rail"),
        "/summary/window": ("bound",),
        "/track/pad_stiffness": ("sleeper",),
        "/track/usp_stiffness": ("sleeper",),
        "/track/gap": ("sleeper",),
        "/track/spacing": ("section",),
        "/track/void_gap_from": ("void",),
        "/modes/rail/frequency": ("rail_mode",),
    }
    if kind == "run":
        want["/time"] = ("time",)
        want["/vehicle/position"] = ("time",)
        want["/probes/mid/displacement"] = ("time",)
    else:
        want["/track/stiffness"] = ("position", "rail")
    for p, dims in want.items():
        if p not in expected_dims:
            problem(f"{p}: missing")
        elif expected_dims[p] != dims:
            problem(f"{p}: dims {expected_dims[p]}, expected {dims}")
    tr = opened.get("/track")
    if tr is not None:
        if [text(x) for x in tr["section_name"].values] != ["embankment", "bridge"]:
            problem(f"/track/section_name = {tr['section_name'].values}")
        void = tr["sleeper_void"].values
        if list(np.flatnonzero(void) + 1) != [10, 11, 12]:
            problem(f"/track/sleeper_void marks sleepers {list(np.flatnonzero(void) + 1)}, expected 10..12")
        if not np.allclose(tr["gap"].values[9:12], 0.5e-3) or tr["gap"].values[:9].any():
            problem(f"/track/gap = {tr['gap'].values}")
        usp = tr["usp_stiffness"].values
        if not (np.isnan(usp[:12]).all() and np.allclose(usp[12:], 100e6)):
            problem(f"/track/usp_stiffness = {usp}")
        if not np.isclose(tr["start"].values[1], opened["/sleeper"]["x"].values[12]):
            problem("/track/start of section 2 is not the x of sleeper 13")
    veh = opened.get("/vehicle")
    if veh is not None:
        names = [text(x) for x in veh["translation_dof"].values] + [text(x) for x in veh["rotation_dof"].values]
        if not all(n.endswith((".pitch", ".roll")) for n in [text(x) for x in veh["rotation_dof"].values]):
            problem(f"/vehicle/rotation_dof = {veh['rotation_dof'].values}")
        if len(names) != len(set(names)):
            problem(f"vehicle coordinates named twice: {names}")
elif kind == "receptance":
    r = opened.get("/receptance")
    if r is None or tuple(r["point"].dims) != ("frequency", "part"):
        problem(f"/receptance/point: dims {None if r is None else r['point'].dims}, expected (frequency, part)")
    elif [text(x) for x in r["part"].values] != ["real", "imaginary"] or r["frequency"].attrs.get("units") != "Hz":
        problem(f"/receptance: part = {list(r['part'].values)}, frequency units {r['frequency'].attrs.get('units')}")
    elif not (np.diff(r["frequency"].values) > 0).all():
        problem("/receptance/frequency is not increasing")
elif kind == "summary":
    want = {"/summary/max_force": ("case", "wheelset", "rail"), "/summary/max_pad_force": ("case",),
            "/summary/status": ("case",), "/summary/simulation.speed": ("case",)}
    for p, dims in want.items():
        if expected_dims.get(p) != dims:
            problem(f"{p}: dims {expected_dims.get(p)}, expected {dims}")
    s = opened.get("/summary")
    if s is not None and ("name" not in s.coords or s.sizes.get("case", 0) < 1):
        problem("/summary: no case names (coordinate name on dimension case)")

# Units: UDUNITS-2 and pint.
registry = pint.UnitRegistry()
checked = set()
for p, (u, note) in sorted(units.items()):
    if u == "":  # names and labels (strings): no quantity
        continue
    if u == "N m-1.5":  # C_H: UDUNITS cannot write m^1.5 (docs/outputs.md "Units")
        if "1.5" not in note:
            problem(f"{p}: units {u!r} without a units_note on the power 1.5")
        q = registry.parse_units("N m^-1.5")
        if q.dimensionality != (registry.newton / registry.meter ** 1.5).dimensionality:
            problem(f"{p}: pint reads N m^-1.5 as {q}")
        continue
    if u in checked:
        continue
    checked.add(u)
    r = subprocess.run(["udunits2", "-H", u, "-W", ""], stdin=subprocess.DEVNULL, capture_output=True, text=True)
    if r.returncode != 0 or "recognize" in r.stderr:
        problem(f"{p}: udunits2 cannot read units {u!r}: {r.stderr.strip()}")
    try:
        registry.parse_expression(u) if u == "1" else registry.parse_units(u)
    except Exception as e:  # noqa: BLE001
        problem(f"{p}: pint cannot read units {u!r}: {e}")
if not checked:
    problem("no units checked")

if problems:
    print(f"{path}: {len(problems)} problems")
    for t in problems:
        print("  " + t)
    sys.exit(1)
print(f"self_describing {kind}: {len(opened)} groups, {len(expected_dims)} datasets, {len(checked)} distinct units "
      f"({', '.join(sorted(checked))}): ok")
