"""Reading one trackdyn run file (docs/outputs.md).

Layout read here (the stable minimum of the spec): ``/time`` (nt, s; absent for a static analysis),
``/vehicle/position`` (nt, m: x of the first wheelset), ``/contact/force`` (nt x nw x 2, N; wheelset 0 = leading,
rail 0 = left), ``/sleeper/x`` (ns, m), ``/sleeper/ballast_force`` (nt x ns, N), ``/summary/*``, and the root
attributes ``schema_version``, ``trackdyn_version``, ``status``. Every dataset carries a ``units`` attribute.
"""

import warnings

import h5py
import numpy as np

__all__ = ["Result", "open_result"]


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
        kind = "static" if self.is_static else "dynamic"
        return f"<trackdyn.Result '{self.path}' {kind}, status={self.status!r}>"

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
    def status(self):
        """"complete", "partial" (interrupted or diverged run), or "unknown" when the attribute is missing."""
        return str(self.attrs.get("status", "unknown"))

    @property
    def is_static(self):
        """A static analysis has one row per load position and no /time."""
        return "/time" not in self._file

    @property
    def time(self):
        """/time [s]."""
        if self.is_static:
            raise KeyError(f"trackdyn: '{self.path}' is a static analysis: no /time (use .position)")
        return self.get("/time")[0]

    @property
    def position(self):
        """/vehicle/position [m]: x of the first (leading) wheelset at each sample or load position."""
        return self.get("/vehicle/position")[0]

    def wheelset_position(self, wheelset=0):
        """x [m] of wheelset ``wheelset`` (0 = leading) at each sample.

        Uses /vehicle/wheelset_offset (nw, m: distance of each wheelset behind the leading one) when the file has
        it; otherwise the leading wheelset's position is returned for every wheelset, with a warning.
        """
        position = self.position
        if wheelset == 0:
            return position
        if "/vehicle/wheelset_offset" in self._file:
            offsets, units = self.get("/vehicle/wheelset_offset")
            if units not in ("m", ""):
                raise ValueError(f"trackdyn: /vehicle/wheelset_offset in '{units}', expected m")
            return position - float(offsets[wheelset])
        warnings.warn(
            f"trackdyn: '{self.path}' has no /vehicle/wheelset_offset; the position of wheelset {wheelset} is "
            "that of the leading wheelset",
            stacklevel=3,
        )
        return position

    def contact_force(self, wheelset=0, rail=0):
        """(position [m], force [N]) of the wheel on ``rail`` (0 = left, 1 = right) of ``wheelset`` (0 = leading).

        The position is that of the wheelset itself (see wheelset_position).
        """
        force, units = self.get("/contact/force")
        if force.ndim != 3 or force.shape[2] != 2:
            raise ValueError(f"trackdyn: /contact/force has shape {force.shape}, expected nt x nw x 2")
        nw = force.shape[1]
        if not 0 <= wheelset < nw:
            raise IndexError(f"trackdyn: wheelset {wheelset} out of range: the file has {nw} (0..{nw - 1})")
        if rail not in (0, 1):
            raise IndexError(f"trackdyn: rail {rail} out of range: 0 (left) or 1 (right)")
        if units not in ("N", ""):
            raise ValueError(f"trackdyn: /contact/force in '{units}', expected N")
        return self.wheelset_position(wheelset), force[:, wheelset, rail]

    def sleeper_forces(self):
        """(ballast force [N], nt x ns: from each sleeper into the ballast; sleeper x [m], ns)."""
        force, _ = self.get("/sleeper/ballast_force")
        x, _ = self.get("/sleeper/x")
        if force.ndim != 2 or force.shape[1] != x.shape[0]:
            raise ValueError(f"trackdyn: /sleeper/ballast_force {force.shape} does not match /sleeper/x {x.shape}")
        return force, x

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
    """Open a run file: ``with trackdyn.open("out.h5") as r: x, f = r.contact_force(0, 1)``."""
    return Result(path)
