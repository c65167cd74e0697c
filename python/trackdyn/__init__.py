"""trackdyn post-processing: read run files and sweep summaries written by the trackdyn solver (docs/outputs.md).

    import trackdyn
    with trackdyn.open("out.h5") as r:
        x, f = r.contact_force(wheelset=1, rail="left")   # the leading wheelset: m, N
        contact = r.to_xarray("contact")                  # an xarray.Dataset
    df = trackdyn.open_sweep("sweep").to_pandas()         # one row per case

Wheelsets, sleepers and sections are labelled from 1 (wheelset 1 is the leading one), rails "left" / "right".
Plots: ``trackdyn.plot`` (matplotlib's Agg canvas, imported on first use).
"""

import importlib

from .result import OmittedError, Result, SchemaError, open_result as open  # noqa: A001 (trackdyn.open is the API)
from .sweep import Sweep, open_sweep
from .table import SummaryTable, read_summary_table
from .track import Track

__all__ = ["OmittedError", "Result", "SchemaError", "Sweep", "SummaryTable", "Track", "open", "open_sweep",
           "plot", "read_summary_table"]
__version__ = "0.2.0"


def __getattr__(name):
    # trackdyn.plot without an explicit import (PEP 562), and matplotlib only for those who plot.
    if name == "plot":
        return importlib.import_module(".plot", __name__)
    raise AttributeError(f"module 'trackdyn' has no attribute '{name}'")
