#!/usr/bin/env bash
# Sweep cases (issue 9): two values that resolve to one case are an input error naming both (finding 10), and an
# edited pad-curve CSV changes case_hash, so the next sweep recomputes its cases instead of reusing them (finding 6).
# usage: sweep_cases.sh TRACKDYN SOURCE_DIR
td=$1; src=$2
source "$(dirname "$0")/common.sh"

# Duplicates: "100 km/h" and "100.0 km/h" are one speed.
cp tiny.toml dup.toml
printf '[sweep]\n"simulation.speed" = ["60 km/h", "100 km/h", "100.0 km/h"]\n' >> dup.toml
rc=0; "$td" sweep dup.toml -o dup > dup.txt 2>&1 || rc=$?
cat dup.txt
[ "$rc" -eq 1 ] || fail "duplicate sweep values: expected exit 1, got $rc"
grep -q "cases 'base__speed-100kmh' (simulation.speed=\"100 km/h\") and 'base__speed-100.0kmh' (simulation.speed=\"100.0 km/h\") resolve to the same case" dup.txt ||
  fail "the message must name both values"
[ ! -e dup ] || fail "nothing may be written for an input error"

# A variant identical to the base design is a duplicate too.
cp tiny.toml var.toml
printf '[sweep]\n"simulation.speed" = ["60 km/h"]\n[[sweep.variant]]\nname = "same"\nset = { "section.a.pad.damping" = "15 kNs/m" }\n' >> var.toml
rc=0; "$td" sweep var.toml -o var > var.txt 2>&1 || rc=$?
cat var.txt
[ "$rc" -eq 1 ] && grep -q "'base__speed-60kmh' (simulation.speed=\"60 km/h\") and 'same__speed-60kmh' (simulation.speed=\"60 km/h\", section.a.pad.damping=\"15 kNs/m\") resolve to the same case" var.txt ||
  fail "a variant equal to the base: expected exit 1 naming both cases"

# Pad curve CSV: a sweep of 2 cases, rerun (reused), curve edited (recomputed), rerun (reused).
sed 's/pad = { stiffness = "120 kN\/mm", damping = "15 kNs\/m" }/pad = { curve = "pad.csv", damping = "15 kNs\/m" }/' tiny.toml > curve.toml
grep -q 'curve = "pad.csv"' curve.toml || fail "curve.toml has no pad curve"
printf '[sweep]\n"simulation.speed" = ["60 km/h", "100 km/h"]\n' >> curve.toml
printf 'chi [m], F [N]\n-0.001, -120000\n0, 0\n0.001, 120000\n0.002, 250000\n' > pad.csv
"$td" sweep curve.toml -o curve --jobs 2 > c1.txt 2>&1 || { cat c1.txt; fail "first sweep exited $?"; }
"$td" sweep curve.toml -o curve --jobs 2 > c2.txt 2>&1 || { cat c2.txt; fail "second sweep exited $?"; }
[ "$(grep -c ": reused" c2.txt || true)" -eq 2 ] || { cat c2.txt; fail "an unchanged sweep must reuse both cases"; }
sed -i 's/0.002, 250000/0.002, 260000/' pad.csv
"$td" sweep curve.toml -o curve --jobs 2 > c3.txt 2>&1 || { cat c3.txt; fail "third sweep exited $?"; }
cat c3.txt
[ "$(grep -c ": reused" c3.txt || true)" -eq 0 ] || fail "an edited pad curve must not be reused"
[ "$(grep -c ": complete, " c3.txt || true)" -eq 2 ] || fail "expected 2 recomputed cases"
echo "robust_sweep_cases: ok"
