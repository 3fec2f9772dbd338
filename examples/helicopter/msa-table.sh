#!/bin/sh
# Regenerates msa-table.csv: the dynamic stiffness of msa-absorber.yaml (the
# strut absorber of study.yaml, f = 24.75 Hz, m_b = 15 kg) as a bench would
# measure it, at the harmonics of loads.yaml (the nominal one and every
# speed of its rotor-speed band), from `rideq frf` of the network.  Rows:
# f (Hz), then Re and Im of K11 K21 K12 K22 (N/m; K_ij the force at port i
# per displacement at port j, ports A then B).  study-avc.yaml uses it as a
# measured device (kind frf) beside the network itself;
# tests/cli/active_example.sh regenerates it and compares.
#   usage: sh examples/helicopter/msa-table.sh [RIDEQ] > msa-table.csv
set -eu
R=${1:-rideq}
D=$(cd "$(dirname "$0")" && pwd)
T=$(mktemp -d)
trap 'rm -rf "$T"' EXIT
"$R" run "$D/study.yaml" --json --no-report -o "$T/h" >"$T/h.json" 2>/dev/null
F=$(/usr/bin/python3 -c "
import json; r = json.load(open('$T/h.json'))
print(','.join(repr(x) for x in sorted(set(r['harmonics_hz'] + [x for h in r['rotor_speed']['harmonics_hz'] for x in h]))))")
cat >"$T/msa.yaml" <<EOF
rideq: 1
kind: network
use: $D/msa-absorber.yaml
params: {f: 24.75, m_b: 15.0}
EOF
for p in A B; do "$R" frf "$T/msa.yaml" --drive $p --freq "$F" --json >"$T/$p.json"; done
/usr/bin/python3 - "$T" <<'PY'
import json, math, sys
d = sys.argv[1]
a, b = (json.load(open(f"{d}/{p}.json")) for p in "AB")
f = a["frequency_hz"]
def K(r, i, k):
    x = [q for q in r["responses"] if q["output"] == ("A.force", "B.force")[i]][0]
    w = 2 * math.pi * f[k]
    return complex(x["re"][k], x["im"][k]) * -(w * w)  # apparent mass (kg) -> N/m
print("# msa-absorber.yaml (f = 24.75 Hz, m_b = 15 kg): dynamic stiffness at the harmonics of loads.yaml")
print("# f_hz, Re K11, Im K11, Re K21, Im K21, Re K12, Im K12, Re K22, Im K22 (N/m; regenerate with msa-table.sh)")
for k in range(len(f)):
    row = [f[k]]
    for r in (a, b):
        for i in range(2):
            z = K(r, i, k)
            row += [z.real, z.imag]
    print(", ".join(repr(x) for x in row))
PY
