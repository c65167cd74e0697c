"""trackdyn post-processing: read run files and sweep summaries written by the trackdyn solver (docs/outputs.md).

    import trackdyn
    with trackdyn.open("out.h5") as r:
        x, f = r.contact_force(wheelset=0, rail=0)     # m, N
    table = trackdyn.read_summary_table("sweep/summary.csv")

Plots: ``trackdyn.plot`` (matplotlib, imported on demand).
"""

from .result import Result, open_result as open  # noqa: A001 (trackdyn.open is the documented entry point)
from .table import SummaryTable, read_summary_table

__all__ = ["Result", "SummaryTable", "open", "read_summary_table"]
__version__ = "0.1.0"
