#!/usr/bin/env bash
# Builds the libFuzzer harnesses of fuzz/ with clang-14 (ASan + UBSan) in ${BUILD_DIR:-build-fuzz} and runs
# each in turn, one after another, until FUZZ_RUNS executions or FUZZ_SECONDS of wall time (which bounds the
# CPU time), whichever comes first; then prints executions, time and findings per harness (docs/fuzzing.md).
#   FUZZ_RUNS=1000000 FUZZ_SECONDS=1800    the bounds per harness (defaults shown)
#   FUZZ_HARNESSES="case units csv override"
#   FUZZ_MERGE=1                           minimise fuzz/corpus/<harness> with what the run found (-merge=1)
# Exit status: 0 when no harness found anything, 1 otherwise. Findings (crash-*, timeout-*, oom-*, leak-*)
# are in $BUILD_DIR/findings/<harness>/; reproduce one with $BUILD_DIR/fuzz/fuzz_<harness> FILE.
#   scripts/fuzz.sh --coverage            no fuzzing: line coverage that the committed corpora reach in
#                                          units.cpp, case_reader.cpp and csv_table.cpp (clang source-based
#                                          coverage of the replay programs, in ${BUILD_DIR:-build-fuzz}-cov)
set -euo pipefail
root=$(cd "$(dirname "$0")/.." && pwd)
build=${BUILD_DIR:-$root/build-fuzz}
runs=${FUZZ_RUNS:-1000000}
seconds=${FUZZ_SECONDS:-1800}
read -r -a harnesses <<<"${FUZZ_HARNESSES:-case units csv override}"
"$root/scripts/install_deps.sh" clang-14 libclang-rt-14-dev llvm-14
for tool in clang-14 clang++-14; do
  command -v "$tool" >/dev/null || { echo "fuzz.sh: $tool not found (Debian: apt-get install clang-14 libclang-rt-14-dev)" >&2; exit 2; }
done

if [ "${1:-}" = --coverage ]; then
  cov=$build-cov
  flags="-fprofile-instr-generate -fcoverage-mapping"
  CC=clang-14 CXX=clang++-14 cmake -S "$root" -B "$cov" -DCMAKE_BUILD_TYPE=Debug -DTRACKDYN_NATIVE=OFF \
    -DTRACKDYN_MPI=OFF -DCMAKE_CXX_FLAGS="$flags" -DCMAKE_EXE_LINKER_FLAGS="$flags" >/dev/null
  targets=()
  for h in "${harnesses[@]}"; do targets+=("fuzz_replay_$h"); done
  cmake --build "$cov" -j "$(nproc)" --target "${targets[@]}"
  rm -rf "$cov/profiles" && mkdir -p "$cov/profiles"
  declare -A sources=(
    [case]="core/src/case_reader.cpp core/src/case_override.cpp core/src/units.cpp"
    [units]="core/src/units.cpp"
    [csv]="contact/src/csv_table.cpp contact/src/force_curve.cpp contact/src/irregularity.cpp contact/src/wheel_defect.cpp"
    [override]="core/src/case_override.cpp"
  )
  for h in "${harnesses[@]}"; do
    dirs=("$root/fuzz/corpus/$h")
    [ -d "$root/fuzz/regressions/$h" ] && dirs+=("$root/fuzz/regressions/$h")
    LLVM_PROFILE_FILE="$cov/profiles/$h.profraw" "$cov/fuzz/fuzz_replay_$h" "${dirs[@]}"
    llvm-profdata-14 merge -o "$cov/profiles/$h.profdata" "$cov/profiles/$h.profraw"
    echo "== fuzz_replay_$h on fuzz/corpus/$h ($(find "$root/fuzz/corpus/$h" -type f | wc -l) files): lines, missed, cover"
    llvm-cov-14 report "$cov/fuzz/fuzz_replay_$h" -instr-profile="$cov/profiles/$h.profdata" >"$cov/profiles/$h.txt"
    for f in ${sources[$h]}; do
      awk -v f="$f" 'index($1, f) { printf "  %-32s %5s %5s %8s\n", f, $8, $9, $10 }' "$cov/profiles/$h.txt"
    done
  done
  exit 0
fi

CC=clang-14 CXX=clang++-14 cmake -S "$root" -B "$build" -DCMAKE_BUILD_TYPE=RelWithDebInfo -DTRACKDYN_FUZZ=ON \
  -DTRACKDYN_TESTS=OFF -DTRACKDYN_NATIVE=OFF -DTRACKDYN_MPI=OFF >/dev/null
targets=()
for h in "${harnesses[@]}"; do targets+=("fuzz_$h"); done
cmake --build "$build" -j "$(nproc)" --target "${targets[@]}"
rm -rf "$build/seeds"
python3 "$root/fuzz/make_seeds.py" "$root" "$build/seeds"

summary=()
found=0
for h in "${harnesses[@]}"; do
  work=$build/corpus/$h findings=$build/findings/$h log=$build/fuzz_$h.log
  mkdir -p "$work" "$findings"
  regressions=()  # inputs of past findings: read, never rewritten
  [ -d "$root/fuzz/regressions/$h" ] && regressions=("$root/fuzz/regressions/$h")
  dict=()
  d=$h && [ "$h" = override ] && d=case  # overrides are case keys and values
  [ -f "$root/fuzz/$d.dict" ] && dict=(-dict="$root/fuzz/$d.dict")
  # Units are short in any case file; long unit text (linear since ae4ebde) only slows the search down.
  max_len=()
  [ "$h" = units ] && max_len=(-max_len=256)
  echo "fuzz.sh: fuzz_$h for $runs runs or $seconds s (log: $log)"
  start=$(date +%s)
  status=0
  nice "$build/fuzz/fuzz_$h" -runs="$runs" -max_total_time="$seconds" -timeout=5 -malloc_limit_mb=1024 \
    -rss_limit_mb=2048 -print_final_stats=1 -artifact_prefix="$findings/" "${dict[@]}" "${max_len[@]}" \
    "$work" "$root/fuzz/corpus/$h" "$build/seeds/$h" "${regressions[@]}" >"$log" 2>&1 || status=$?
  elapsed=$(($(date +%s) - start))
  execs=$(sed -n 's/^stat::number_of_executed_units: *//p' "$log" | tail -1)
  n_findings=$(find "$findings" -type f | wc -l)
  [ "$status" -eq 0 ] && [ "$n_findings" -eq 0 ] || found=1
  if [ "${FUZZ_MERGE:-0}" = 1 ] && [ "$status" -eq 0 ]; then
    merged=$build/merged/$h
    rm -rf "$merged" && mkdir -p "$merged"
    nice "$build/fuzz/fuzz_$h" -merge=1 -timeout=5 -malloc_limit_mb=1024 -rss_limit_mb=2048 "$merged" \
      "$root/fuzz/corpus/$h" "$work" "$build/seeds/$h" >>"$log" 2>&1
    rm -rf "$root/fuzz/corpus/$h" && cp -r "$merged" "$root/fuzz/corpus/$h"
  fi
  corpus=$(find "$root/fuzz/corpus/$h" -type f 2>/dev/null | wc -l)
  summary+=("$(printf '%-9s %10s execs %6s s  exit %-3s findings %s  committed corpus %s files' "$h" "${execs:-?}" \
    "$elapsed" "$status" "$n_findings" "$corpus")")
done
echo
printf '%s\n' "${summary[@]}"
if [ "$found" -ne 0 ]; then
  echo "fuzz.sh: findings in $build/findings (see the logs $build/fuzz_*.log)"
  find "$build/findings" -type f
fi
exit "$found"
