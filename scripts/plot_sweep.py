#!/usr/bin/env python3
"""Plots overload and unload against speed, one line per design and USP stiffness (or other sweep parameter),
from a `trackdyn sweep` summary (summary.h5 or summary.csv) into a PNG, and prints the table. Run it with the
repository's venv (scripts/install_python.sh):

usage: .venv/bin/python scripts/plot_sweep.py SUMMARY OUT.png
"""
import sys

import numpy as np

import trackdyn


def main(argv):
    if len(argv) != 3:
        print(__doc__, file=sys.stderr)
        return 1
    table = trackdyn.read_summary_table(argv[1])
    trackdyn.plot.ratios_by_design(table, path=argv[2], title=f"{argv[1]}: {table.n_rows} cases")
    print(f"{'case':60s} {'overload':>9s} {'unload':>7s}  status")
    for i in range(table.n_rows):
        over = np.nanmax(np.asarray(table["overload"][i], dtype=float))
        under = np.nanmin(np.asarray(table["unload"][i], dtype=float))
        print(f"{table['name'][i]:60s} {over:9.3f} {under:7.3f}  {table['status'][i]}")
    print(f"wrote {argv[2]}")
    return 0


if __name__ == "__main__":
    sys.exit(main(sys.argv))
