#!/usr/bin/env bash
# A full disk and a read-only output folder (issue 9 "Soak"): `run` and `sweep` each give a clear file error, exit 3
# and leave no file marked complete. MODE full-disk uses a file-size limit (ulimit -f; trackdyn ignores SIGXFSZ, so
# writes fail with EFBIG); MODE read-only runs as an unprivileged user (root ignores mode bits), with setpriv as
# nobody when this is root. Where the machine does not allow the setup it prints "SKIP: ..." and exits 77
# (ctest: skipped).
# usage: disk_errors.sh TRACKDYN SOURCE_DIR full-disk|read-only
td=$1; src=$2; mode=$3
source "$(dirname "$0")/common.sh"
printf '[sweep]\n"simulation.speed" = ["60 km/h", "100 km/h"]\n' > sweep_part.toml
cat tiny.toml sweep_part.toml > sweep.toml

# No file under $1 says status = complete, and no final case file exists.
nothing_complete() {
  local f
  for f in $(find "$1" -name '*.h5' -o -name '*.part' 2> /dev/null); do
    case $f in */summary.h5) continue ;; esac
    [ "$(attr "$f" status)" != complete ] || fail "$f is marked complete"
    case $f in *.h5) fail "a final file $f exists" ;; esac
  done
}

if [ "$mode" = full-disk ]; then
  # A tiny run's file is about 200 KiB: 64 KiB cannot hold it.
  rc=0; (ulimit -f 64; exec "$td" run tiny.toml -o full.h5) > run.txt 2>&1 || rc=$?
  cat run.txt
  [ "$rc" -eq 3 ] || fail "run on a full disk: expected exit 3, got $rc"
  # Either the size check before the run (the estimate exceeds the room) or HDF5's own write error.
  grep -q "^trackdyn: file error: the run file .*full.h5.* more than the .* free there" run.txt ||
    { grep -q "^trackdyn: file error: HDF5: cannot .* in 'full.h5.part'" run.txt && grep -q "File too large" run.txt; } ||
    fail "run on a full disk: no clear file error"
  nothing_complete .
  rc=0; (ulimit -f 64; exec "$td" sweep sweep.toml -o sw --jobs 2) > sweep.txt 2>&1 || rc=$?
  cat sweep.txt
  [ "$rc" -eq 3 ] || fail "sweep on a full disk: expected exit 3, got $rc"
  [ "$(grep -c ": failed: exit status 3" sweep.txt)" -eq 2 ] || fail "sweep on a full disk: both cases must fail with exit 3"
  grep -q "File too large\|free there" sweep.txt || fail "sweep on a full disk: the case logs' file error is not quoted"
  nothing_complete sw
  echo "robust_full_disk: ok"
  exit 0
fi

[ "$mode" = read-only ] || fail "unknown mode $mode"
as_user=()
if [ "$(id -u)" -eq 0 ]; then
  as_user=(setpriv --reuid=65534 --regid=65534 --clear-groups)
  "${as_user[@]}" true 2> /dev/null || { echo "SKIP: read-only folder: setpriv cannot switch to uid 65534 here"; exit 77; }
  "${as_user[@]}" test -x "$td" -a -r tiny.toml ||
    { echo "SKIP: read-only folder: uid 65534 cannot run $td or read $work (a private build folder)"; exit 77; }
fi
mkdir ro
chmod 555 ro
"${as_user[@]}" test -w ro && { echo "SKIP: read-only folder: ro/ is writable for $(id -un) here"; exit 77; }
rc=0; "${as_user[@]}" "$td" run tiny.toml -o ro/x.h5 > run.txt 2>&1 || rc=$?
cat run.txt
[ "$rc" -eq 3 ] || fail "run into a read-only folder: expected exit 3, got $rc"
grep -q "^trackdyn: file error: HDF5: cannot create file in 'ro/x.h5.part'" run.txt || fail "run: no clear file error"
rc=0; "${as_user[@]}" "$td" sweep sweep.toml -o ro > sweep.txt 2>&1 || rc=$?
cat sweep.txt
[ "$rc" -eq 3 ] || fail "sweep into a read-only folder: expected exit 3, got $rc"
grep -q "^trackdyn: file error: cannot write in the output folder ro: Permission denied" sweep.txt ||
  fail "sweep: no clear file error"
[ -z "$(ls -A ro)" ] || fail "files were left in the read-only folder: $(ls -A ro)"
echo "robust_read_only: ok"
