#!/usr/bin/env bash
# Performance of the coupled solver (BENCHMARKS.md): builds a Release build with TRACKDYN_BENCHMARKS=ON in its
# own folder (${BUILD_DIR:-build-bench}), runs the Google Benchmark of one RHS call and one rk4 step
# (bench/rhs_bench, JSON in out/bench/), then `trackdyn run` on the default case and on the 120-bay benchmark
# case under /usr/bin/time -v, and prints per case: RHS calls/s and µs per rk4 step (Google Benchmark, CPU
# time), wall and CPU seconds of the run, µs of CPU per step of the whole run (statics and output included),
# max RSS and output size. Extra arguments are passed to every `trackdyn run` (e.g. --set simulation.end="30 m").
# Run it on an otherwise idle machine: wall times on a shared one measure the other jobs too.
set -euo pipefail
root=$(cd "$(dirname "$0")/.." && pwd)
build=${BUILD_DIR:-$root/build-bench}
out=$root/out/bench
mkdir -p "$out"
if [[ "${SKIP_BUILD:-0}" != 1 ]]; then
  cmake -S "$root" -B "$build" -DCMAKE_BUILD_TYPE=Release -DTRACKDYN_BENCHMARKS=ON >/dev/null
  cmake --build "$build" --target trackdyn rhs_bench -j "${JOBS:-2}" >/dev/null
fi

echo "machine: $(uname -sr), $(nproc) cores, $(grep -m1 'model name' /proc/cpuinfo | cut -d: -f2 | xargs)"
echo "load average before: $(cut -d' ' -f1-3 /proc/loadavg)"
"$build/bench/rhs_bench" --benchmark_min_time=2 --benchmark_out="$out/rhs_bench.json" \
  --benchmark_out_format=json --benchmark_counters_tabular=true

# name<TAB>case file
cases=("default	$root/cases/transition.toml" "transition_120	$root/cases/bench/transition_120.toml")
bench_index=0
printf '\n%-16s %12s %12s %9s %9s %12s %10s %10s\n' case "RHS calls/s" "us/step(GB)" "wall s" "CPU s" \
  "us/step(run)" "maxRSS MB" "output MB"
for entry in "${cases[@]}"; do
  name=${entry%%	*}
  file=${entry#*	}
  rhs_rate=$(/usr/bin/python3 - "$out/rhs_bench.json" "$bench_index" <<'PY'
import json, sys
b = {x["name"]: x for x in json.load(open(sys.argv[1]))["benchmarks"]}
i = sys.argv[2]
print(f'{b["BM_rhs/" + i]["rhs_per_s"]:.0f} {b["BM_rk4_step/" + i]["cpu_time"]:.1f}')
PY
)
  steps=$("$build/app/trackdyn" check "$file" "$@" | sed -n 's/.*, \([0-9]*\) steps of.*/\1/p')
  /usr/bin/time -v "$build/app/trackdyn" run "$file" -o "$out/$name.h5" "$@" >"$out/$name.txt" 2>"$out/$name.time"
  wall=$(sed -n 's/.*Elapsed (wall clock) time (h:mm:ss or m:ss): //p' "$out/$name.time" |
         awk -F: '{ s = 0; for (i = 1; i <= NF; i++) s = s * 60 + $i; print s }')
  cpu=$(awk -F': ' '/User time/ {u = $2} /System time/ {s = $2} END {printf "%.2f", u + s}' "$out/$name.time")
  rss=$(awk -F': ' '/Maximum resident/ {printf "%.1f", $2 / 1024}' "$out/$name.time")
  size=$(stat -c %s "$out/$name.h5" | awk '{printf "%.1f", $1 / 1e6}')
  per_step=$(awk -v c="$cpu" -v n="$steps" 'BEGIN {printf "%.1f", 1e6 * c / n}')
  printf '%-16s %12s %12s %9s %9s %12s %10s %10s\n' "$name" ${rhs_rate% *} ${rhs_rate#* } "$wall" "$cpu" \
    "$per_step" "$rss" "$size"
  bench_index=$((bench_index + 1))
done
echo "load average after: $(cut -d' ' -f1-3 /proc/loadavg)"
