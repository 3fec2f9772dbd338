# Floor-acceleration records (issue 17, `floor:` of a study; compiler/floorc.c,
# runtime/floor.c).  A sine floor acceleration (the floor of a harmonic study
# of a 1e9 kg mass that the seat cannot move, read from a station on it) is
# written as a record at 5 kHz; through the paper's seat and occupant its
# seat-surface a_w and VDV (time domain: exact first-order hold of the
# network, the digital ISO weighting, after 10 s of settling) equal the
# harmonic study's seat rating (frequency domain, coupled solve, analogue
# weighting) to 1e-3, at 5 Hz and at 24.75 Hz; the floor as measured
# equals `rideq iso rate` of the same file; a time column gives the same
# rating as fs; bad records and studies are positioned errors (exit 2).
set -eu
R=${RIDEQ:-build/rideq}
T=$(mktemp -d)
trap 'rm -rf "$T"' EXIT
fail() { echo "FAIL: $*"; exit 1; }
mkdir -p "$T/tests/cli/data" "$T/examples"
cp -r tests/cli/data/floor "$T/tests/cli/data/"
cp -r examples/seats examples/occupants "$T/examples/"
D=$T/tests/cli/data/floor
for f in 5.0 24.75; do
  "$R" run "$D/study-harmonic.yaml" -o "$T/h_$f" --no-report --set loads.f_hz=$f > /dev/null 2>&1 || fail "harmonic run at $f Hz"
  /usr/bin/python3 - "$T/h_$f/results.json" "$D/sine.csv" "$f" <<'PY' || fail "record at $f Hz"
import json, sys
import numpy as np
d = json.load(open(sys.argv[1]))["configurations"]["baseline"]["stations"]["floor"]["acceleration"]["z"]
A = d["re"][0] + 1j * d["im"][0]
fs, f = 5000, float(sys.argv[3])
t = np.arange(70 * fs) / fs
a = np.real(A * np.exp(2j * np.pi * f * t))
np.savetxt(sys.argv[2], np.column_stack([t, a]), header="time,z", comments="", fmt="%.17g", delimiter=",")
PY
  "$R" run "$D/study-floor.yaml" -o "$T/f_$f" > /dev/null 2>&1 || fail "floor run at $f Hz"
  sed 's/  fs: 5000//' "$D/study-floor.yaml" > "$D/study-floor-time.yaml"
  "$R" run "$D/study-floor-time.yaml" -o "$T/t_$f" > /dev/null 2>&1 || fail "floor run with a time column at $f Hz"
  "$R" iso rate "$D/sine.csv" --fs 5000 --ignore-time --settle 10 --exposure 60 --axis z=z --json > "$T/iso_$f.json" 2>/dev/null ||
    fail "iso rate at $f Hz"
  /usr/bin/python3 - "$T" "$f" <<'PY' || fail "floor ratings at $f Hz"
import json, sys
t, f = sys.argv[1], sys.argv[2]
h = json.load(open(f"{t}/h_{f}/results.json"))["configurations"]["baseline"]["seats"]["S"]
r = json.load(open(f"{t}/f_{f}/results.json"))["records"][0]
rt = json.load(open(f"{t}/t_{f}/results.json"))["records"][0]
z = r["seat_surface"]["baseline"]["axes"]["z"]
e_aw, e_vdv = abs(z["a_w"] / h["a_w"]["z"] - 1), abs(z["vdv_exposure"] / h["vdv"] - 1)
print(f"{f} Hz: seat a_w {z['a_w']:.9g} (harmonic {h['a_w']['z']:.9g}, {e_aw:.1e}), "
      f"VDV {z['vdv_exposure']:.9g} (harmonic {h['vdv']:.9g}, {e_vdv:.1e})")
assert e_aw < 1e-3 and e_vdv < 1e-3, (e_aw, e_vdv)
assert abs(r["seat_surface"]["baseline"]["a_v"] / h["a_v"] - 1) < 1e-3
iso = json.load(open(f"{t}/iso_{f}.json"))
wk = [c for c in iso["channels"] if c["axis"] == "z" and c["weighting"] == "Wk"][0]
assert r["floor"]["axes"]["z"]["a_w"] == wk["a_w"], (r["floor"]["axes"]["z"], wk)
zt = rt["seat_surface"]["baseline"]["axes"]["z"]
assert abs(zt["a_w"] / z["a_w"] - 1) < 1e-9, (zt, z)
PY
done
# bad input: each a positioned error with exit 2
bad() { # name, expected message fragment; the study is $D/bad.yaml
  set +e
  "$R" run "$D/bad.yaml" -o "$T/bad" > /dev/null 2> "$T/err"
  st=$?
  set -e
  [ "$st" -eq 2 ] || { cat "$T/err"; fail "$1: exit $st"; }
  grep -q -- "$2" "$T/err" || { cat "$T/err"; fail "$1: message"; }
}
sed 's/seat: S,/seat: SS,/' "$D/study-floor.yaml" > "$D/bad.yaml"
bad "unknown seat" "bad.yaml:9:14: error: the seat map of configuration 'baseline' has no seat 'SS'"
sed 's/  fs: 5000/  fs: 100/' "$D/study-floor.yaml" > "$D/bad.yaml"
bad "rate too low for the weighting" "error: "
/usr/bin/python3 - "$D/sine.csv" <<'PY'
import sys
lines = open(sys.argv[1]).read().split("\n")
lines[5] = lines[5].split(",")[0] + ",nan"
open(sys.argv[1], "w").write("\n".join(lines))
PY
cp "$D/study-floor.yaml" "$D/bad.yaml"
bad "NaN sample" "sine.csv:6:24: error: non-finite value \"nan\" in column 'z'"
cat > "$D/bad.yaml" <<'YAML'
rideq: 1
kind: study
seatmap: seats.yaml
floor:
  fs: 5000
  records:
    - {seat: S, file: sine.csv}
configurations:
  tmd:
    devices:
      - {use: x.yaml, attach: {A: m.z}}
YAML
bad "devices without a plant" "bad.yaml:10:5: error: configuration 'tmd': devices need a plant"
# rideq check of a study of floor records: the same checks as a run (it
# crashed on the missing plant before), with the same positioned errors
set +e
"$R" check "$D/bad.yaml" > /dev/null 2> "$T/err"; st=$?
set -e
[ "$st" -eq 2 ] || { cat "$T/err"; fail "check of a bad floor study: exit $st"; }
grep -q -- "bad.yaml:10:5: error: configuration 'tmd': devices need a plant" "$T/err" || { cat "$T/err"; fail "check: message"; }
/usr/bin/python3 - "$D/sine.csv" <<'PY'
import sys
lines = open(sys.argv[1]).read().split("\n")
lines[5] = lines[5].split(",")[0] + ",0"
open(sys.argv[1], "w").write("\n".join(lines))
PY
"$R" check "$D/study-floor.yaml" > /dev/null 2> "$T/err" || { cat "$T/err"; fail "check of the floor study"; }
echo "floor_records: ok"
