#!/usr/bin/env bash
# The JSON of `check --json`, `modes --json` and `profiles --json` (issue 20) parses with Python's json module,
# also when a name holds a quote, a backslash and a tab (modes --json was hand-built and unescaped); `check --json`
# of a case that check refuses prints the report with the error in "errors" and exits 1.
# usage: json_output.sh TRACKDYN SOURCE_DIR
td=$1; src=$2
source "$src/tests/robust/common.sh"
name='a "quoted" \ name	with a tab'
"$td" modes tiny.toml --json --set "section.a.name=$name" --set 'section.*.sleeper.mass=300 kg' > modes.json ||
  fail "modes --json exited $?"
$py - "$name" <<'PY' || fail "modes --json: $(cat modes.json)"
import json, sys
d = json.load(open("modes.json"))
assert d["units"] == "Hz", d["units"]
assert [s["name"] for s in d["sleepers"]] == [sys.argv[1]], d["sleepers"]
assert d["rail"]["profile"] == "60E1" and d["rail"]["theory"] == "timoshenko"
f = d["rail"]["frequencies"]
assert f[0] == 0 and f[1] == 0 and all(a <= b for a, b in zip(f, f[1:])) and f[-1] <= 1000, f
PY
"$td" check tiny.toml --json > check.json || fail "check --json exited $?"
$py <<'PY' || fail "check --json: $(cat check.json)"
import json
d = json.load(open("check.json"))
assert d["errors"] == [] and d["sections"][0]["name"] == "a", d
assert d["sections"][0]["pad_stiffness_n_per_m"] == 120e6
assert 80e6 < d["sections"][0]["static_track_stiffness_n_per_m"] < 200e6
assert d["run"]["start_m"] == 2 and d["run"]["end_m"] == 5 and d["vehicle"]["wheelsets"] == 1
assert d["sleepers"]["count"] == 20 and d["run_time"]["estimate_s"] > 0
r = d["run"]  # tiny.toml fixes 50 us
assert r["time_step_s"] == 50e-6 and r["time_step_auto"] is False and r["time_step_source"] == "fixed (simulation.time_step)", r
PY
"$td" check tiny.toml --json --set simulation.time_step=auto > auto.json || fail "check --json (auto step) exited $?"
$py <<'PY' || fail "check --json (auto step): $(cat auto.json)"
import json
r = json.load(open("auto.json"))["run"]
# h_auto = min(0.8 h_stable, h_acc) rounded down to three digits; h_acc = 1 / (20 f_max) over the named terms
assert r["time_step_auto"] is True, r
assert r["h_acc_s"] == 1 / (20 * max(t["frequency_hz"] for t in r["time_step_terms"])), r
assert 0.99 * min(r["h_stable_s"], r["h_acc_s"]) < r["time_step_s"] <= min(r["h_stable_s"], r["h_acc_s"]), r
assert [t["what"] for t in r["time_step_terms"]] == ["irregularity 1 (cosine, 0.3 m)", "contact resonance (wheelset 1)"], r
PY
set +e
"$td" check tiny.toml --json --set 'simulation.time_step=1 ms' --set 'simulation.output_rate=1 kHz' > bad.json 2> bad.err; code=$?
set -e
[ "$code" -eq 1 ] || fail "check --json of a refused step: exit $code, expected 1"
$py -c 'import json; d = json.load(open("bad.json")); assert "rk4 step too large" in d["errors"][0], d["errors"]' ||
  fail "check --json of a refused step: $(cat bad.json)"
grep -q "rk4 step too large" bad.err || fail "the refused step is not reported on stderr"
"$td" profiles --json > profiles.json || fail "profiles --json exited $?"
$py -c 'import json; d = json.load(open("profiles.json")); p = d["profiles"][0]
assert p["name"] == "60E1" and abs(p["area_m2"] - 76.70e-4) < 1e-15 and "uic60" in p["aliases"], p' || fail "profiles --json"
echo "json_output: ok"
