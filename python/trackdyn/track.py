"""The track of a run file as it was built: sleeper labels and positions, sections and voids, so that a plot can
mark them from the file rather than from a case it assumes.

Read from the datasets of ``/track`` (schema_version 2: per section its name and spacing, per sleeper its section
and void label, per void its gaps; docs/outputs.md) and the sleeper positions (``/track/x``, else ``/sleeper/x``).
A file without ``/track`` (schema_version 1) is read from the resolved case it stores (``/case/resolved``, TOML in
SI, parsed with tomllib): the test compares the two on one file.
"""

import dataclasses
import tomllib

import numpy as np

from .labels import sleeper_position

__all__ = ["Section", "Track", "Void"]

# The /track datasets read below (docs/outputs.md, schema_version 2).
TRACK_X = "/track/x"                                # sleeper, m: the group's own copy of the sleeper positions
TRACK_SECTION_NAME = "/track/section_name"          # section
TRACK_SPACING = "/track/spacing"                    # section, m
TRACK_SLEEPER_SECTION = "/track/sleeper_section"    # sleeper: the section label of each sleeper
TRACK_SLEEPER_VOID = "/track/sleeper_void"          # sleeper: the void label of each sleeper, 0 = none
TRACK_VOID_GAP_FROM = "/track/void_gap_from"        # void, m
TRACK_VOID_GAP_TO = "/track/void_gap_to"            # void, m


@dataclasses.dataclass(frozen=True)
class Section:
    """Section ``label`` (1..n in case order): sleepers ``first``..``last`` (labels), from ``start`` to ``end`` [m]
    (half a spacing either side of its outer sleepers: where the next section's bays begin)."""
    label: int
    name: str
    first: int
    last: int
    start: float
    end: float

    @property
    def sleepers(self):
        return list(range(self.first, self.last + 1))


@dataclasses.dataclass(frozen=True)
class Void:
    """A ``[[void]]``: its sleeper labels and the gap under them [m], from the first to the last sleeper."""
    sleepers: tuple
    gap_from: float
    gap_to: float


def _si(value, units, where):
    """The number of a resolved quantity "0.6 m" in ``units`` (the resolved case is SI)."""
    if isinstance(value, (int, float)) and not isinstance(value, bool):
        return float(value)
    number, _, given = str(value).partition(" ")
    if given.strip() != units:
        raise ValueError(f"trackdyn: /case/resolved: {where} = {value!r}, expected a value in {units}")
    return float(number)


class Track:
    """``sleepers`` (labels 1..ns), ``x`` (their positions [m]), ``sections`` and ``voids`` (lists in case order)."""

    def __init__(self, x, sections, voids):
        self.x = np.asarray(x, dtype=float)
        self.sleepers = np.arange(1, len(self.x) + 1)
        self.sections = list(sections)
        self.voids = list(voids)

    @classmethod
    def from_result(cls, result):
        """The track of a run file (trackdyn.Result): from /track when the file has it, else /case/resolved."""
        from .result import SLEEPER_X

        x = result.get(TRACK_X if TRACK_X in result else SLEEPER_X)[0]
        if TRACK_SLEEPER_SECTION in result:
            return cls.from_datasets(lambda name: result.get(name)[0], x)
        return cls.from_resolved_case(result, x)

    @classmethod
    def from_resolved_case(cls, result, x):
        """From the resolved case the file stores (/case/resolved) and the sleeper positions ``x`` [m]."""
        from .result import RESOLVED_CASE

        text, _ = result.get(RESOLVED_CASE)
        case = tomllib.loads(str(text.item() if isinstance(text, np.ndarray) else text))
        return cls.from_case(case, x)

    @classmethod
    def from_datasets(cls, read, x):
        """From the /track datasets (``read(path)`` gives a dataset's values) and the sleeper positions ``x`` [m].

        Section k holds the sleepers whose /track/sleeper_section is k; it starts and ends half its spacing beyond
        its outer sleepers (as from_case). Void v holds the sleepers whose /track/sleeper_void is v."""
        x = np.asarray(x, dtype=float)
        names = [str(n) for n in np.atleast_1d(read(TRACK_SECTION_NAME))]
        spacing = np.atleast_1d(np.asarray(read(TRACK_SPACING), dtype=float))
        of = np.asarray(read(TRACK_SLEEPER_SECTION), dtype=int)
        if of.shape != x.shape:
            raise ValueError(f"trackdyn: {TRACK_SLEEPER_SECTION} has {of.size} sleepers, the positions {x.size}")
        sections = []
        for label, (name, s) in enumerate(zip(names, spacing), start=1):
            held = np.flatnonzero(of == label) + 1
            if held.size == 0:
                raise ValueError(f"trackdyn: {TRACK_SLEEPER_SECTION}: section {label} ({name}) has no sleeper")
            first, last = int(held[0]), int(held[-1])
            sections.append(Section(label, name, first, last, float(x[first - 1] - 0.5 * s),
                                    float(x[last - 1] + 0.5 * s)))
        in_void = np.asarray(read(TRACK_SLEEPER_VOID), dtype=int)
        voids = []
        if in_void.any():
            gap_from = np.atleast_1d(read(TRACK_VOID_GAP_FROM))
            gap_to = np.atleast_1d(read(TRACK_VOID_GAP_TO))
            for v in range(1, len(gap_from) + 1):
                sleepers = tuple(int(n) for n in np.flatnonzero(in_void == v) + 1)
                voids.append(Void(sleepers, float(gap_from[v - 1]), float(gap_to[v - 1])))
        return cls(x, sections, voids)

    @classmethod
    def from_case(cls, case, x):
        """From a resolved case (a dict as tomllib gives it) and the sleeper positions ``x`` [m]."""
        x = np.asarray(x, dtype=float)
        sections, first = [], 1
        for label, s in enumerate(case.get("section", []), start=1):
            count = int(s["sleepers"])
            last = first + count - 1
            if last > len(x):
                raise ValueError(f"trackdyn: /case/resolved has more sleepers than /sleeper/x ({len(x)})")
            half = 0.5 * _si(s["spacing"], "m", f"section[{label}].spacing")
            sections.append(Section(label, str(s.get("name", f"section {label}")), first, last,
                                    float(x[first - 1] - half), float(x[last - 1] + half)))
            first = last + 1
        if sections and first - 1 != len(x):
            raise ValueError(f"trackdyn: /case/resolved's sections hold {first - 1} sleepers, /sleeper/x {len(x)}")
        voids = []
        for i, v in enumerate(case.get("void", []), start=1):
            sleepers = v["sleepers"]
            sleepers = tuple(int(n) for n in (sleepers if isinstance(sleepers, list) else [sleepers]))
            gap = v.get("gap")
            gap_from = _si(v.get("gap_from", gap), "m", f"void[{i}].gap_from")
            gap_to = _si(v.get("gap_to", gap), "m", f"void[{i}].gap_to")
            voids.append(Void(sleepers, gap_from, gap_to))
        return cls(x, sections, voids)

    @property
    def void_sleepers(self):
        """The labels of every sleeper over a void, sorted."""
        return sorted({n for v in self.voids for n in v.sleepers})

    def x_of(self, sleeper):
        """Position [m] of sleeper label ``sleeper``."""
        return float(self.x[sleeper_position(sleeper, len(self.x))])

    def section(self, name_or_label):
        """The section named ``name_or_label``, or with that label (1 = the first in the case)."""
        for s in self.sections:
            if s.name == name_or_label or (not isinstance(name_or_label, str) and s.label == name_or_label):
                return s
        names = ", ".join(f"{s.label} ({s.name})" for s in self.sections)
        raise KeyError(f"trackdyn: no section {name_or_label!r}; the sections are {names}")

    def section_of(self, sleeper):
        """The section that sleeper label ``sleeper`` belongs to."""
        sleeper_position(sleeper, len(self.x))
        return next(s for s in self.sections if s.first <= sleeper <= s.last)

    def __repr__(self):
        sections = ", ".join(f"{s.name} {s.first}..{s.last}" for s in self.sections)
        return f"<trackdyn.Track {len(self.x)} sleepers: {sections}; voids under {self.void_sleepers}>"
