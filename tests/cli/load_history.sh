# Load time histories (issue 17, `time_history:` of a loads file;
# runtime/timesim.c, the FFT method).  On the example helicopter (every
# configuration: baseline, msa, mva, msa+mva) the hub forces of a two-
# harmonic load (24.75 Hz and 49.5 Hz, with phases) written as a time
# history at 990 Hz reproduce the harmonic study's seat ratings:
#  - periodic (the record one period): a_w per axis and seat and VDV (the
#    vector magnitude over the exposure) to 1e-3 (the steady state is exact);
#    histories.csv holds the weighted histories they come from (a_w to 1e-12);
#  - transient (16 s, zero-padded by 4 s, 4 s of settling; baseline only): a_w and VDV
#    of the rated span to 1e-3 of the periodic-signal values.
# Bad records are positioned errors (exit 2).
set -eu
R=${RIDEQ:-build/rideq}
T=$(mktemp -d)
trap 'rm -rf "$T"' EXIT
fail() { echo "FAIL: $*"; exit 1; }
mkdir -p "$T/examples"
cp -r examples/helicopter examples/seats examples/occupants examples/absorbers "$T/examples/"
H=$T/examples/helicopter
cat > "$H/loads-h.yaml" <<'YAML'
rideq: 1
kind: loads
harmonics:
  - frequency: 24.75
    forces:
      hub.x: {amplitude: 2588.6, phase: 20}
      hub.y: {amplitude: 1006.7, phase: -75}
      hub.z: {amplitude: 11792.4, phase: 0}
  - frequency: 49.5
    forces:
      hub.z: {amplitude: 2500.0, phase: 130}
YAML
sed 's/^loads: loads.yaml/loads: loads-h.yaml/' "$H/study.yaml" > "$H/study-h.yaml"
/usr/bin/python3 - "$H" <<'PY'
import sys
import numpy as np
h = sys.argv[1]
def forces(t):
    d = np.deg2rad
    w1, w2 = 2 * np.pi * 24.75, 2 * np.pi * 49.5
    fx = 2588.6 * np.cos(w1 * t + d(20))
    fy = 1006.7 * np.cos(w1 * t + d(-75))
    fz = 11792.4 * np.cos(w1 * t) + 2500.0 * np.cos(w2 * t + d(130))
    return np.column_stack([t, fx, fy, fz])
t = np.arange(int(4 * 990)) / 990.0
np.savetxt(h + "/periodic.csv", forces(t), delimiter=",", fmt="%.17g", header="t, Fx, Fy, Fz")
t = np.arange(int(16 * 990)) / 990.0
np.savetxt(h + "/transient.csv", forces(t), delimiter=",", fmt="%.17g", header="t, Fx, Fy, Fz")
PY
cat > "$H/loads-p.yaml" <<'YAML'
rideq: 1
kind: loads
time_history:
  file: periodic.csv
  time: 1
  forces: {hub.x: 2, hub.y: 3, hub.z: 4}
  periodic: true
  histories: true
YAML
cat > "$H/loads-t.yaml" <<'YAML'
rideq: 1
kind: loads
time_history:
  file: transient.csv
  fs: 990
  forces: {hub.x: 2, hub.y: 3, hub.z: 4}
  pad: 4
  settle: 4
YAML
sed 's/^loads: loads.yaml/loads: loads-p.yaml/' "$H/study.yaml" > "$H/study-p.yaml"
cat > "$H/study-t.yaml" <<'YAML'
rideq: 1
kind: study
plant: plant.yaml
loads: loads-t.yaml
seatmap: seats.yaml
configurations:
  baseline: {}
YAML
"$R" run "$H/study-h.yaml" -o "$T/h" --no-report > /dev/null 2>&1 || fail "harmonic run"
"$R" run "$H/study-p.yaml" -o "$T/p" --no-report > /dev/null 2>&1 || fail "periodic time history"
"$R" run "$H/study-t.yaml" -o "$T/t" --no-report > /dev/null 2>&1 || fail "transient time history"
/usr/bin/python3 - "$T" schemas/results.output.schema.json <<'PY' || fail "time history against the harmonic study"
import json, sys
import jsonschema
t = sys.argv[1]
h, p, tr = (json.load(open(f"{t}/{n}/results.json")) for n in ("h", "p", "t"))
schema = json.load(open(sys.argv[2]))
jsonschema.validate(p, schema)
jsonschema.validate(tr, schema)
def worst(a, b, confs):
    ea = ev = 0.0
    for c in confs:
        for s, hs in b["configurations"][c]["seats"].items():
            ts = a["configurations"][c]["seats"][s]
            for ax in "xyz":
                if hs["a_w"][ax] > 0:
                    ea = max(ea, abs(ts["a_w"][ax] / hs["a_w"][ax] - 1))
            ev = max(ev, abs(ts["vdv"] / hs["vdv"] - 1))
    return ea, ev
ea, ev = worst(p, h, h["configurations"])
print(f"periodic: largest relative difference a_w {ea:.2e}, VDV {ev:.2e} ({p['time_history']['frequencies']} frequencies)")
assert ea < 1e-3 and ev < 1e-3
# histories.csv: the weighted histories the metrics were computed from
import csv, math
rows = list(csv.reader(open(f"{t}/p/histories.csv")))
head, data = rows[0], [[float(x) for x in r] for r in rows[1:]]
assert head[0] == "time_s" and len(data) == p["time_history"]["samples"], (head[:3], len(data))
assert abs(data[1][0] - 1 / 990) < 1e-15
for col in ("baseline.CBN2L.z", "msa+mva.CKPT1.x"):
    j = head.index(col)
    c, s, ax = col.split(".")
    aw = math.sqrt(sum(r[j] ** 2 for r in data) / len(data))
    want = p["configurations"][c]["seats"][s]["a_w"][ax]
    assert abs(aw / want - 1) < 1e-12, (col, aw, want)
ea, ev = worst(tr, h, ["baseline"])
print(f"transient: largest relative difference a_w {ea:.2e}, VDV {ev:.2e} ({tr['time_history']['frequencies']} frequencies)")
assert ea < 1e-3 and ev < 1e-3
PY
# bad input
bad() {
  set +e
  "$R" run "$H/study-t.yaml" -o "$T/bad" --no-report > /dev/null 2> "$T/err"
  st=$?
  set -e
  [ "$st" -eq 2 ] || { cat "$T/err"; fail "$1: exit $st"; }
  grep -q -- "$2" "$T/err" || { cat "$T/err"; fail "$1: message"; }
}
cp "$H/loads-t.yaml" "$H/keep.yaml"
sed 's/fs: 990/fs: 100/' "$H/keep.yaml" > "$H/loads-t.yaml"
bad "rate too low" "loads-t.yaml:5:7: error: a sampling rate of 100 Hz is too low for the ISO 2631-1 weighting"
sed 's/hub.z: 4/hub.z: 5/' "$H/keep.yaml" > "$H/loads-t.yaml"
bad "no such column" "loads-t.yaml:6:39: error: the file has 4 columns; 'hub.z' names column 5"
sed 's/hub.z: 4/hub.zz: 4/' "$H/keep.yaml" > "$H/loads-t.yaml"
bad "unknown channel" "error: the plant has no input 'hub.zz'"
cp "$H/keep.yaml" "$H/loads-t.yaml"
sed -i '7s/.*/0.006,nan,1,2/' "$H/transient.csv"
bad "NaN sample" "transient.csv:7:"
echo "load_history: ok"
