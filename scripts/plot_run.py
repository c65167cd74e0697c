#!/usr/bin/env python3
"""Plots the leading wheelset's contact force against position from a trackdyn run (HDF5) into a PNG, with the
track's section boundaries and void sleepers marked. Run it with the repository's venv (scripts/install_python.sh):

usage: .venv/bin/python scripts/plot_run.py RESULT.h5 OUT.png
"""
import os
import sys

import trackdyn


def main(argv):
    if len(argv) != 3:
        print(__doc__, file=sys.stderr)
        return 1
    with trackdyn.open(argv[1]) as result:
        title = result.attrs.get("title", os.path.basename(argv[1]))
        trackdyn.plot.contact_force(result, wheelsets=(1,), rails=("left", "right"), path=argv[2], title=title)
    print(f"wrote {argv[2]}")
    return 0


if __name__ == "__main__":
    sys.exit(main(sys.argv))
