#!/usr/bin/env bash
# The size of a run file and the time of the run, with the full output and with [output] selections (issue 20
# item 4; docs/outputs.md "Output selection"). Each variant runs CASE once with `--set` overrides and prints the
# file's size, the wall and user CPU time of the run, and the stored datasets' bytes by group.
#
# usage: scripts/bench_output.sh [CASE]     (default cases/transition.toml; builds nothing)
# environment:
#   TRACKDYN=build/app/trackdyn   the program (point it at an older build for a before/after)
#   OUT=out/bench_output          work folder
#   SETS="..."                    extra --set arguments for every variant (e.g. "--set simulation.output_rate=5kHz")
#   FULL_ONLY=1                   only the full output (an older program has no [output])
set -euo pipefail
root=$(cd "$(dirname "$0")/.." && pwd)
td=${TRACKDYN:-$root/build/app/trackdyn}
case=${1:-$root/cases/transition.toml}
out=${OUT:-$root/out/bench_output}
mkdir -p "$out"
read -r -a extra <<< "${SETS:-}"
run() {  # NAME SET...
  local name=$1; shift
  local f=$out/$name.h5
  rm -f "$f"
  /usr/bin/time -f "%e %U" -o "$out/$name.time" "$td" run "$case" "${extra[@]}" "$@" -o "$f" > "$out/$name.log" 2>&1
  read -r wall user < "$out/$name.time"
  printf '%-18s %8.2f MB  wall %6.2f s  user %6.2f s\n' "$name" "$(stat -c %s "$f" | awk '{print $1 / 1e6}')" \
    "$wall" "$user"
  /usr/bin/python3 - "$f" <<'PY'
import sys
import h5py
sizes = {}
with h5py.File(sys.argv[1], "r") as f:
    def add(name, obj):
        if isinstance(obj, h5py.Dataset):
            g = "/" + name.split("/")[0] if "/" in name else "/"
            sizes[g] = sizes.get(g, 0) + obj.id.get_storage_size()
    f.visititems(add)
print("    " + "  ".join(f"{g} {b / 1e6:.2f}" for g, b in sorted(sizes.items(), key=lambda kv: -kv[1])) + " (MB stored)")
PY
}
run full
[ "${FULL_ONLY:-0}" = 1 ] && exit 0
run no-sleeper-fields --set 'output.omit=["/sleeper", "/rail/seat_displacement"]'
run contact-only --set 'output.omit=["/sleeper", "/rail", "/vehicle", "/probes"]'
run rail-1kHz --set 'output.rate={ "/rail" = "1 kHz", "/sleeper" = "1 kHz" }'
