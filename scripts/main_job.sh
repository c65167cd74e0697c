#!/usr/bin/env bash
# The README's main-job command: installs dependencies, builds, prints the modes of the bundled transition case,
# runs it, and plots the first wheelset's contact force against position.
# Then it runs a small sweep (cases/transition_sweep.toml: 3 speeds x 3 bridge USP stiffnesses and a no-USP design)
# and plots overload and unload against speed.
# Output: out/transition_modes.txt, out/transition.h5, out/transition_contact_force.png, out/transition_sweep/
# (one .h5 per case, summary.h5, summary.csv) and out/transition_sweep_overload_unload.png (OUT_DIR overrides).
set -euo pipefail
root=$(cd "$(dirname "$0")/.." && pwd)
build=${BUILD_DIR:-$root/build}
out=${OUT_DIR:-$root/out}
"$root/scripts/build.sh"
# The Python package (python/) into the repository's .venv, which the plots below run with.
"$root/scripts/install_python.sh"
py=$root/.venv/bin/python
mkdir -p "$out"
# The full table goes to a file (piping into head would end trackdyn with SIGPIPE under pipefail).
"$build/app/trackdyn" modes "$root/cases/transition.toml" > "$out/transition_modes.txt"
sed -n '1,12p' "$out/transition_modes.txt"
echo "  ... (all modes in $out/transition_modes.txt)"
"$build/app/trackdyn" run "$root/cases/transition.toml" -o "$out/transition.h5"
"$py" "$root/scripts/plot_run.py" "$out/transition.h5" "$out/transition_contact_force.png"
# The sweep is resumable: a rerun reuses every case whose file is complete and unchanged.
"$build/app/trackdyn" sweep "$root/cases/transition_sweep.toml" -o "$out/transition_sweep"
"$py" "$root/scripts/plot_sweep.py" "$out/transition_sweep/summary.h5" "$out/transition_sweep_overload_unload.png"
