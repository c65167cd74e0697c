#!/usr/bin/env bash
# The README's test command (and CI's, through .ci/run): installs dependencies, builds into ${BUILD_DIR:-build}
# and runs the fast and verification tiers, every C++ (Catch2), command-line, sweep, Python, notebook and study
# test plus the one-pass replay of every fuzz corpus (tests/CMakeLists.txt describes the tiers).
#
#   scripts/test.sh          fast + verification
#   scripts/test.sh --slow   also: the slow tier; the fast tier built with ASan/UBSan (build-asan); the fast and
#                            verification tiers of the NaN-initialised checking build (build-nan); scripts/fuzz.sh;
#                            scripts/soak.sh
set -euo pipefail
root=$(cd "$(dirname "$0")/.." && pwd)
build=${BUILD_DIR:-$root/build}
slow=0
case "${1-}" in
  "") ;;
  --slow) slow=1 ;;
  *) echo "usage: scripts/test.sh [--slow]" >&2; exit 2 ;;
esac
jobs=$(nproc)

# ctest in build folder $1 on the tiers matching $2. A test without a tier label would run in no tier: fail.
# --timeout is the limit of a test that has no TIMEOUT of its own; $3 (default error) is what an empty tier gives.
run_tiers() {
  local dir=$1 labels=$2 empty=${3-error} unlabelled
  unlabelled=$(ctest --test-dir "$dir" -N -LE '^(fast|verification|slow)$' | grep '^ *Test *#' || true)
  if [ -n "$unlabelled" ]; then
    echo "test.sh: tests without a tier label (fast, verification or slow):" >&2
    echo "$unlabelled" >&2
    exit 1
  fi
  ctest --test-dir "$dir" --output-on-failure -j "$jobs" -L "$labels" --timeout 300 --no-tests="$empty"
}

# A script another part of the project provides; its absence is an error, not a skip.
run_script() {
  local script=$root/scripts/$1
  if [ ! -f "$script" ]; then
    echo "test.sh: $script is missing" >&2
    exit 1
  fi
  bash "$script"
}

BUILD_DIR=$build "$root/scripts/build.sh"
# The Python package into .venv (ctest's fixture python_install does it again, for a ctest run on its own).
"$root/scripts/install_python.sh"
run_tiers "$build" '^(fast|verification)$'
((slow)) || exit 0

run_tiers "$build" '^slow$' ignore  # no test is slow yet (tests/CMakeLists.txt)
# ASan/UBSan: any report fails the test (UBSan otherwise prints and continues).
BUILD_DIR=$root/build-asan "$root/scripts/build.sh" -DTRACKDYN_SANITIZE=address,undefined
ASAN_OPTIONS=detect_leaks=1:abort_on_error=1 UBSAN_OPTIONS=halt_on_error=1:print_stacktrace=1 \
  run_tiers "$root/build-asan" '^fast$'
BUILD_DIR=$root/build-nan "$root/scripts/build.sh" -DTRACKDYN_NAN_INIT=ON
run_tiers "$root/build-nan" '^(fast|verification)$'
run_script fuzz.sh
run_script soak.sh
