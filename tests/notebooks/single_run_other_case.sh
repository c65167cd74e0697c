#!/usr/bin/env bash
# Notebook 01 on a run file of another case (tests/python/small.toml: 22 sleepers, sections "ballast" and "slab",
# sleepers 10 and 11 over a void) marks that file's hanging sleepers, not the bundled case's 58-60.
# usage: single_run_other_case.sh TRACKDYN SOURCE_DIR WORK_DIR
set -euo pipefail
td=$1; src=$2; work=$3
rm -rf "$work"; mkdir -p "$work"
"$td" run "$src/tests/python/small.toml" -o "$work/small.h5" 2>/dev/null >/dev/null
TRACKDYN_RUN_FILE=$work/small.h5 TRACKDYN_FIGURES=$work/figures PYDEVD_DISABLE_FILE_VALIDATION=1 \
  "$src/.venv/bin/python" -m nbconvert --to notebook --execute --output-dir "$work" \
  "$src/scripts/notebooks/01_single_run.ipynb" 2>"$work/nbconvert.log" || { cat "$work/nbconvert.log"; exit 1; }
# The printed table of the executed notebook: the sleepers around the void, each with its section, the void marked.
out=$("$src/.venv/bin/python" -c 'import json, sys
print("".join("".join(o.get("text", "")) for c in json.load(open(sys.argv[1]))["cells"] for o in c.get("outputs", [])))' \
  "$work/01_single_run.ipynb")
fail() { echo "FAIL: $*"; echo "$out"; exit 1; }
[ "$(grep -cE '^ +(10|11)  ballast .*\(void\)$' <<<"$out")" -eq 2 ] || fail "sleepers 10 and 11 not marked (void)"
[ "$(grep -c '(void)' <<<"$out")" -eq 2 ] || fail "other sleepers marked (void)"
grep -qE '^ +13  slab ' <<<"$out" || fail "sleeper 13 not in section slab"
echo "notebook 01 on small.toml: sleepers 10 and 11 marked (void), sections from the file"
