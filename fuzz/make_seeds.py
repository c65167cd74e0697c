#!/usr/bin/env python3
"""Writes the seed inputs of the fuzz harnesses into OUT/<harness>/ from the bundled cases (cases/)
and the test cases (tests/): every case file with its includes as one bundle (fuzz_case.cpp), every
quantity string in them (fuzz_units.cpp), every CSV table (fuzz_csv.cpp), and overrides like those
of the tests on a small case (fuzz_override.cpp). scripts/fuzz.sh runs it; usage: make_seeds.py ROOT OUT."""
import hashlib
import os
import posixpath
import re
import sys
import tomllib

root, out = sys.argv[1], sys.argv[2]


def write(harness, data: bytes):
    d = os.path.join(out, harness)
    os.makedirs(d, exist_ok=True)
    with open(os.path.join(d, hashlib.sha1(data).hexdigest()), "wb") as f:
        f.write(data)


def files(ext):
    for top in ("cases", "tests"):
        for dirpath, _, names in os.walk(os.path.join(root, top)):
            for n in sorted(names):
                if n.endswith(ext):
                    yield os.path.join(dirpath, n)


def includes(path):
    """The files `path` includes (top-level include and [[train.vehicle]] include), as real paths."""
    try:
        with open(path, "rb") as f:
            doc = tomllib.load(f)
    except (tomllib.TOMLDecodeError, OSError):
        return []
    names = doc.get("include", [])
    names = [names] if isinstance(names, str) else [n for n in names if isinstance(n, str)]
    for v in doc.get("train", {}).get("vehicle", []) if isinstance(doc.get("train"), dict) else []:
        if isinstance(v, dict) and isinstance(v.get("include"), str):
            names.append(v["include"])
    return [os.path.normpath(os.path.join(os.path.dirname(path), n)) for n in names]


def bundle(main):
    """The case at /fuzz/case.toml and each included file at the path the reader asks for."""
    text = open(main, "rb").read()
    seen, todo = {}, includes(main)
    while todo:
        p = todo.pop()
        if p in seen or not os.path.isfile(p):
            continue
        virtual = posixpath.normpath("/fuzz/" + os.path.relpath(p, os.path.dirname(main)))
        seen[p] = virtual
        todo += includes(p)
    for p, virtual in sorted(seen.items(), key=lambda kv: kv[1]):
        text += b"\n#@file " + virtual.encode() + b"\n" + open(p, "rb").read()
    return text


OVERRIDES = [
    'simulation.speed="300 km/h"', "simulation.speed=300 km/h", 'simulation.end="28 m"',
    'simulation.time_step="200 us"', 'simulation.output_rate="5 kHz"', "simulation.integrator=rk4",
    'section.*.pad.stiffness="120 kN/mm"', "section.bridge.usp=none", "section.x.pad=none",
    'rail.max_frequency="1 MHz"', "sleeper.bed_points=10000", "section.*.ballast.tensionless=false",
    'title="swept"', "section.a.usp={ stiffness = \"0.1 N/mm^3\", damping = \"40 kN s/m\" }",
    "simulation.speed.x=1", "a.b=", "=1", "simulation.speed",
]

cases = sorted(files(".toml"))
for c in cases:
    write("case", bundle(c))
small = os.path.join(root, "tests/case/data/with_include.toml")
for o in OVERRIDES[:8]:
    write("case", b"#@set " + o.encode() + b"\n" + bundle(small))
base = bundle(small).split(b"\n#@file ")[0]
for o in OVERRIDES:
    write("override", o.encode() + b"\n" + base)
    write("override", o.encode() + b"\n")

quantities = set()
for c in cases:
    quantities |= set(re.findall(rb'"([-+]?[0-9][^"\n]*)"', open(c, "rb").read()))
quantities |= {b"1 deg", b"1e400 m", b"1 m^1.5", b"1 kg m^2", b"1 N s/m", b"1 \xc2\xb5m", b"1 km/h^2"}
for q in sorted(quantities):
    write("units", b"\x00" + q)

for csv in sorted(files(".csv")):
    for selector in (0, 1, 2):
        write("csv", bytes([selector]) + open(csv, "rb").read())
write("csv", b"\x01x [m], z [m]\n0, 0\n1.5, -0.001 # dip\n\n3, 0\n")
write("csv", b"\x02# angle, depth\n0, 0\n0.1, -1e-4\n3.2, 0\n")
write("csv", b"\x00x,F\n-0.002,-1e5\n0,0\n+0.002,1e5\n")
