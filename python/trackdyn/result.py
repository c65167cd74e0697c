"""Reading one trackdyn run file (docs/outputs.md).

Selectors take labels (trackdyn.labels): wheelset 1 is the leading one, rails are "left" and "right". Every dataset
carries a ``units`` attribute; ``get`` returns it with the values, ``to_xarray`` gives each group as an
xarray.Dataset with its dimensions and coordinates.
"""

import warnings

import h5py
import numpy as np

from .labels import rail_position, wheelset_position

__all__ = ["OmittedError", "Result", "SchemaError", "open_result"]

# ---- The dataset paths and attributes read below: the only lines that depend on the file's layout
# (docs/outputs.md). Each is named once here. ----
TIME = "/time"                              # nt, s; absent in a static analysis
POSITION = "/vehicle/position"              # nt, m: x of the leading wheelset
WHEELSET_OFFSET = "/vehicle/wheelset_offset"  # nw, m: distance of each wheelset behind the leading one
CONTACT_FORCE = "/contact/force"            # nt x nw x 2 (rail), N
STATIC_FORCE = "/contact/static_force"      # nw x 2, N
SLEEPER_X = "/sleeper/x"                    # ns, m
BALLAST_FORCE = "/sleeper/ballast_force"    # nt x ns, N
RESOLVED_CASE = "/case/resolved"            # the resolved case, TOML in SI (trackdyn.track)
RECEPTANCE = "/receptance"                  # trackdyn receptance: frequency (Hz) and point (n x 2 real, imag; m/N)
OMITTED = "omitted"                         # root attribute: the dataset paths the case's [output] omit left out
OMIT_KEY = "output.omit"                    # the case key that leaves datasets out
# h5netcdf's refusal of a dataset with an unnamed axis (then trackdyn.h5dims names them).
NO_DIMENSION_SCALE = "has no dimension scale"


class SchemaError(ValueError):
    """The file's schema_version does not have what was asked for (e.g. dimension scales for to_xarray)."""


class OmittedError(KeyError):
    """The dataset was left out of the file by the case's [output] selection (root attribute ``omitted``)."""


def _text(value):
    """An HDF5 string (str, bytes or numpy bytes/str scalar) as str; other values unchanged."""
    if isinstance(value, (bytes, np.bytes_)):
        return value.decode("utf-8")
    if isinstance(value, np.str_):
        return str(value)
    if isinstance(value, np.ndarray) and value.dtype.kind in "SO":
        return np.array([_text(v) for v in value.ravel()], dtype=object).reshape(value.shape)
    return value


def _attribute_value(value):
    value = _text(value)
    if isinstance(value, np.ndarray) and value.shape == ():
        return value[()]
    if isinstance(value, np.generic):
        return value.item()
    return value


# Summary extremes (per wheel) that a wheelset outside the summary window cannot have. Files written before
# /summary/in_window held -inf / +inf there; both mean "missing" and are read as NaN.
EXTREMES = ("max_force", "min_force", "overload", "unload", "max_force_filtered", "min_force_filtered",
            "loss_of_contact")


def missing_as_nan(name, value):
    """value with +-inf replaced by NaN when ``name`` is a summary extreme (a missing value, never a result)."""
    if name in EXTREMES and isinstance(value, np.ndarray) and value.dtype.kind == "f" and np.isinf(value).any():
        value = np.where(np.isinf(value), np.nan, value)
    return value


def missing_wheelsets(items):
    """1-based wheelsets whose extremes are missing: /summary/in_window == 0, else (older files) NaN max_force."""
    in_window = items.get("in_window", (None, ""))[0]
    if isinstance(in_window, np.ndarray) and in_window.ndim == 2:
        return [w + 1 for w in range(in_window.shape[0]) if np.all(in_window[w] == 0)]
    max_force = items.get("max_force", (None, ""))[0]
    if isinstance(max_force, np.ndarray) and max_force.ndim == 2:
        return [w + 1 for w in range(max_force.shape[0]) if np.all(np.isnan(max_force[w]))]
    return []


def _read(dataset):
    """A dataset's values: numbers as a numpy array (a 0-d one for a scalar), strings as an array of str."""
    if h5py.check_string_dtype(dataset.dtype) is not None:
        values = dataset.asstr()[()]
        if isinstance(values, np.ndarray):
            return values.astype(object)
        return np.array(values, dtype=object)
    return np.asarray(dataset[()])


def _units(dataset):
    units = dataset.attrs.get("units")
    return "" if units is None else str(_text(units))


class Result:
    """One run file, open for reading. Use as a context manager, or call close().

    ``get(name)`` reads any dataset; the properties and methods below are shortcuts for the common ones.
    Arrays are read when asked for, so large files open instantly.
    """

    def __init__(self, path):
        self.path = str(path)
        try:
            self._file = h5py.File(self.path, "r")
        except OSError as error:
            raise OSError(f"trackdyn: cannot open '{self.path}': {error}") from error

    # ------------------------------------------------------------------------------------------------ plumbing
    def close(self):
        self._file.close()

    def __enter__(self):
        return self

    def __exit__(self, *exc):
        self.close()

    def __repr__(self):
        return f"<trackdyn.Result '{self.path}' {self.kind}, status={self.status!r}>"

    def _normalise(self, name):
        return name if name.startswith("/") else "/" + name

    def __contains__(self, name):
        return self._normalise(name) in self._file

    def datasets(self):
        """Every dataset path in the file, sorted."""
        names = []
        self._file.visititems(lambda name, obj: names.append("/" + name) if isinstance(obj, h5py.Dataset) else None)
        return sorted(names)

    # -------------------------------------------------------------------------------------------------- access
    def get(self, name):
        """(values, units) of the dataset ``name`` ("/contact/force" or "contact/force")."""
        path = self._normalise(name)
        obj = self._file.get(path)
        if obj is None and path in self.omitted:
            raise OmittedError(f"trackdyn: '{path}' was left out of '{self.path}' by the case key {OMIT_KEY} "
                               f"([output] omit; the root attribute '{OMITTED}' lists it): rerun the case without "
                               "it in omit to have it")
        if not isinstance(obj, h5py.Dataset):
            near = [d for d in self.datasets() if d.rsplit("/", 1)[-1] == path.rsplit("/", 1)[-1]]
            hint = f"; did you mean {', '.join(near)}?" if near else ""
            what = "a group, not a dataset" if obj is not None else "not in the file"
            raise KeyError(f"trackdyn: '{path}' is {what} ('{self.path}'){hint}")
        return _read(obj), _units(obj)

    @property
    def attrs(self):
        """The root attributes as a dict of plain Python values (str, float, int, arrays)."""
        return {key: _attribute_value(value) for key, value in self._file.attrs.items()}

    @property
    def omitted(self):
        """The dataset paths the case's [output] selection left out of this file (root attribute ``omitted``)."""
        value = self.attrs.get(OMITTED)
        if value is None:
            return []
        if isinstance(value, str):
            return [value]
        return [str(v) for v in np.atleast_1d(value)]

    @property
    def schema_version(self):
        """The root attribute ``schema_version`` (0 when the file has none)."""
        return int(self.attrs.get("schema_version", 0))

    @property
    def status(self):
        """"complete", "partial" (interrupted or diverged run), or "unknown" when the attribute is missing."""
        return str(self.attrs.get("status", "unknown"))

    @property
    def kind(self):
        """"dynamic" (a run: /time), "static" (a static analysis: one row per load position) or "receptance" (what
        ``trackdyn receptance -o`` writes: /receptance)."""
        if RECEPTANCE in self._file:
            return "receptance"
        return "dynamic" if TIME in self._file else "static"

    @property
    def is_static(self):
        """A static analysis has one row per load position and no /time."""
        return self.kind == "static"

    def receptance(self):
        """(frequency [Hz], receptance [m/N], complex) of a receptance file (``kind == "receptance"``)."""
        if self.kind != "receptance":
            raise KeyError(f"trackdyn: '{self.path}' is a {self.kind} run file, not a receptance (no {RECEPTANCE})")
        f, _ = self.get(RECEPTANCE + "/frequency")
        h, units = self.get(RECEPTANCE + "/point")
        if h.ndim != 2 or h.shape != (f.shape[0], 2):
            raise ValueError(f"trackdyn: {RECEPTANCE}/point has shape {h.shape}, expected {f.shape[0]} x 2 (real, "
                             "imaginary)")
        if units not in ("m/N", ""):
            raise ValueError(f"trackdyn: {RECEPTANCE}/point in '{units}', expected m/N")
        return f, h[:, 0] + 1j * h[:, 1]

    @property
    def time(self):
        """Time of each sample [s]."""
        if self.kind != "dynamic":
            what = "a static analysis" if self.is_static else "a receptance file"
            use = ".position" if self.is_static else ".receptance()"
            raise KeyError(f"trackdyn: '{self.path}' is {what}: no {TIME} (use {use})")
        return self.get(TIME)[0]

    @property
    def position(self):
        """x [m] of the leading wheelset at each sample or load position."""
        if self.kind == "receptance":
            raise KeyError(f"trackdyn: '{self.path}' is a receptance file: no vehicle (use .receptance())")
        return self.get(POSITION)[0]

    @property
    def n_wheelsets(self):
        """The number of wheelsets, nw: they are labelled 1..nw from the leading one."""
        for path in (STATIC_FORCE, CONTACT_FORCE, WHEELSET_OFFSET):
            obj = self._file.get(path)
            if isinstance(obj, h5py.Dataset):
                return obj.shape[-2] if path != WHEELSET_OFFSET else obj.shape[0]
        raise KeyError(f"trackdyn: '{self.path}' has none of {STATIC_FORCE}, {CONTACT_FORCE}, {WHEELSET_OFFSET}")

    @property
    def wheelsets(self):
        """The wheelset labels 1..nw (1 = leading)."""
        return list(range(1, self.n_wheelsets + 1))

    def wheelset_position(self, wheelset=1):
        """x [m] of wheelset ``wheelset`` (a label: 1 = leading) at each sample.

        Uses the wheelset offsets (each wheelset's distance behind the leading one) when the file has them;
        otherwise the leading wheelset's position is returned for every wheelset, with a warning.
        """
        k = wheelset_position(wheelset, self.n_wheelsets)
        position = self.position
        if k == 0:
            return position
        if WHEELSET_OFFSET in self._file:
            offsets, units = self.get(WHEELSET_OFFSET)
            if units not in ("m", ""):
                raise ValueError(f"trackdyn: {WHEELSET_OFFSET} in '{units}', expected m")
            return position - float(offsets[k])
        warnings.warn(
            f"trackdyn: '{self.path}' has no {WHEELSET_OFFSET}; the position of wheelset {wheelset} is "
            "that of the leading wheelset",
            stacklevel=3,
        )
        return position

    def contact_force(self, wheelset=1, rail="left"):
        """(position [m], force [N]) of the wheel of ``wheelset`` (a label: 1 = leading) on ``rail`` ("left" or
        "right", seen in the direction of travel; an integer is a ValueError: rails are named, not numbered).

        The position is that of the wheelset itself (see wheelset_position). Wheelset 0 is a ValueError:
        wheelsets are numbered from 1.
        """
        force, units = self.get(CONTACT_FORCE)
        if force.ndim != 3 or force.shape[2] != 2:
            raise ValueError(f"trackdyn: {CONTACT_FORCE} has shape {force.shape}, expected nt x nw x 2")
        k = wheelset_position(wheelset, force.shape[1])
        j = rail_position(rail)
        if units not in ("N", ""):
            raise ValueError(f"trackdyn: {CONTACT_FORCE} in '{units}', expected N")
        return self.wheelset_position(wheelset), force[:, k, j]

    def sleeper_forces(self):
        """(ballast force [N], nt x ns: from each sleeper into the ballast; sleeper x [m], ns). Sleeper label n is
        column n - 1 (``trackdyn.labels.sleeper_position``); ``track`` gives the labels, sections and voids."""
        force, _ = self.get(BALLAST_FORCE)
        x, _ = self.get(SLEEPER_X)
        if force.ndim != 2 or force.shape[1] != x.shape[0]:
            raise ValueError(f"trackdyn: {BALLAST_FORCE} {force.shape} does not match {SLEEPER_X} {x.shape}")
        return force, x

    @property
    def track(self):
        """The track as built (trackdyn.track.Track): sleeper labels and positions, sections and voids."""
        from .track import Track

        return Track.from_result(self)

    # --------------------------------------------------------------------------------------------------- xarray
    def groups(self):
        """Every group that holds a dataset, as paths ("/contact", "/modes/rail", "/" for the root), sorted."""
        found = set()

        def visit(name, obj):
            if isinstance(obj, h5py.Dataset):
                parent = "/" + name.rsplit("/", 1)[0] if "/" in name else "/"
                found.add(parent)

        self._file.visititems(visit)
        return sorted(found)

    def to_xarray(self, group=None):
        """Group ``group`` ("/contact" or "contact") as an xarray.Dataset with named dimensions and coordinates
        (time or position, wheelset 1..nw, rail "left"/"right", sleeper 1..ns with x, ...), values in the file's
        SI units and each variable's ``units`` attribute; without ``group``, a dict of every group (``groups()``)
        to its Dataset.

        A group whose datasets have dimension scales (every group from schema_version 2 on) is opened with
        ``xarray.open_dataset(path, group=G, engine="h5netcdf")``, lazily (values are read when used). One without
        (a schema_version 1 file, a receptance file), which h5netcdf refuses, is built with h5py from the dimension
        table of trackdyn.h5dims, read at once.
        """
        import xarray as xr

        from . import h5dims

        version = self.schema_version
        groups = self.groups() if group is None else [self._normalise(group)]
        datasets = {}
        for g in groups:
            if not isinstance(self._file.get(g), h5py.Group):
                left_out = [d for d in self.omitted if d.startswith(g.rstrip("/") + "/")]
                if left_out:
                    raise OmittedError(f"trackdyn: group '{g}' was left out of '{self.path}' by the case key "
                                       f"{OMIT_KEY} ([output] omit: {', '.join(left_out)})")
                raise KeyError(f"trackdyn: no group '{g}' in '{self.path}' (groups: {', '.join(self.groups())})")
            try:
                # SI numbers as stored: no CF decoding of "s" or "seconds" into timedeltas.
                ds = xr.open_dataset(self.path, group=g, engine="h5netcdf", decode_times=False,
                                     decode_timedelta=False)
            except ValueError as error:
                if NO_DIMENSION_SCALE in str(error):
                    datasets[g] = h5dims.group_dataset(self._file, g, self.is_static)
                    continue
                raise SchemaError(f"trackdyn: '{self.path}' (schema_version {version}): group '{g}' does not open "
                                  f"with xarray: {error}") from error
            # Fixed-length string labels ("left", "right") as str, so that .sel(rail="left") works.
            ds = ds.assign_coords({name: ds[name].astype(str) for name in ds.coords if ds[name].dtype.kind == "S"})
            datasets[g] = ds
        return datasets[groups[0]] if group is not None else datasets

    @property
    def summary(self):
        """The /summary datasets as a dict name -> value (scalars as float/int, arrays as numpy arrays),
        nested groups as "group/name". A wheelset that never entered the summary window has missing (NaN)
        extremes and ``in_window`` 0 (a warning says which); see ``wheelsets_outside_window``."""
        return {name: value for name, (value, _) in self._summary_items().items()}

    @property
    def wheelsets_outside_window(self):
        """1-based wheelsets that never entered the summary window (their extremes are NaN)."""
        with warnings.catch_warnings():
            warnings.simplefilter("ignore")
            return missing_wheelsets(self._summary_items())

    @property
    def summary_units(self):
        """Units of each /summary entry, name -> units string."""
        return {name: units for name, (_, units) in self._summary_items().items()}

    def _summary_items(self):
        group = self._file.get("/summary")
        if not isinstance(group, h5py.Group):
            return {}
        items = {}
        # the group's coordinates (wheelset, rail, bound and their auxiliaries, docs/outputs.md) are not metrics
        coordinates = set()
        for obj in group.values():
            if isinstance(obj, h5py.Dataset):
                coordinates.update(str(_attribute_value(obj.attrs.get("coordinates", ""))).split())
                if obj.attrs.get("CLASS") == b"DIMENSION_SCALE":
                    coordinates.add(obj.name.rsplit("/", 1)[1])

        def visit(name, obj):
            if isinstance(obj, h5py.Dataset) and name not in coordinates:
                value = missing_as_nan(name, _read(obj))
                if isinstance(value, np.ndarray) and value.shape == ():
                    value = value.item()
                items[name] = (value, _units(obj))

        group.visititems(visit)
        outside = missing_wheelsets(items)
        if outside:
            warnings.warn(f"trackdyn: {self.path}: wheelset(s) {', '.join(str(w) for w in outside)} never entered "
                          "the summary window: their extremes are missing (NaN)", stacklevel=3)
        return items


def open_result(path):
    """Open a run file: ``with trackdyn.open("out.h5") as r: x, f = r.contact_force(wheelset=1, rail="right")``."""
    return Result(path)
