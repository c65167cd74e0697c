# Shared by the robust_* tests: a scratch folder, the tiny case and small helpers. Source after setting td and src.
set -euo pipefail
fail() { echo "FAIL: $*"; exit 1; }
export TRACKDYN_SOURCE_DIR=$src
py=/usr/bin/python3
work=$(mktemp -d); trap 'rm -rf "$work"' EXIT
chmod 755 "$work"
cd "$work"
# tests/sweep/tiny.toml without its [sweep] (a fraction of a second per run).
sed '/^\[sweep\]/,$d' "$src/tests/sweep/tiny.toml" > tiny.toml
# The same track made long (60 sleepers, 28 m at 20 km/h: 100 000 steps, many seconds), for runs a test interrupts.
sed -e 's/^sleepers = 20$/sleepers = 60/' -e 's/^speed = "100 km\/h"$/speed = "20 km\/h"/' \
    -e 's/^end = "5 m"$/end = "30 m"/' tiny.toml > long.toml
[ "$(grep -c -e '^sleepers = 60$' -e '"20 km/h"' -e '"30 m"' long.toml)" -eq 3 ] || fail "long.toml"
# The root attribute $2 of HDF5 file $1 ("(unreadable)" when the file cannot be opened).
attr() { $py -c 'import h5py,sys
try: print(h5py.File(sys.argv[1], "r").attrs[sys.argv[2]])
except Exception: print("(unreadable)")' "$1" "$2"; }
# Waits up to 30 s for path $1 to exist.
wait_for() { for _ in $(seq 1 600); do [ -e "$1" ] && return 0; sleep 0.05; done; fail "$1 did not appear"; }
# Waits up to $2 s for process $1 to end; false when it is still there.
gone_within() { for _ in $(seq 1 $(( $2 * 20 ))); do kill -0 "$1" 2> /dev/null || return 0; sleep 0.05; done; return 1; }
