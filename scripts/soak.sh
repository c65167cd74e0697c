#!/usr/bin/env bash
# Soak test of `trackdyn sweep` (issue 9): at least 50 random SIGINT / SIGTERM / SIGKILL to the sweep and to its
# children, resumed until complete, every case file compared with an uninterrupted sweep's. Details: scripts/soak.py.
# usage: scripts/soak.sh [--trackdyn PATH] [--kills N] [--jobs J] [--seed S] [--keep DIR]
#   (default program: ${BUILD_DIR:-build}/app/trackdyn). A few minutes on 2 cores.
set -euo pipefail
root=$(cd "$(dirname "$0")/.." && pwd)
# The package that soak.py reads the summaries with, in the repository's .venv.
bash "$root/scripts/install_python.sh"
exec "$root/.venv/bin/python" "$root/scripts/soak.py" --trackdyn "${BUILD_DIR:-$root/build}/app/trackdyn" "$@"
