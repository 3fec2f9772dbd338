# The paper's seat (its Fig. 4, section 3.3) as the example's default: the
# seat pan on the seat frame and, through the cushion, the modified
# Wan-Schimmels occupant (the cushion replaces k1/c1).  Checked: the
# occupied seat the seat map composes has 10 states (4 body masses + the
# seat mass, the paper's count) and the empty one 2; `rideq compile` of the
# same wiring written as one network (examples/seats/
# paper-seat-cushion-replacing.yaml) reports 10 states; and a seat map whose
# seats are that one network (no occupant model, rated at its pan) gives the
# same ratings as the composed seat + occupant to 1e-12 — two encodings of
# Fig. 4, one composed by rideq, one written by hand.  The series wiring
# (seats-series.yaml) stays available: 11 states (3 empty: the massless
# surface between two dampers is a first-order state), rated at the surface.
set -eu
R=${RIDEQ:-build/rideq}
T=$(mktemp -d)
trap 'rm -rf "$T"' EXIT
fail() { echo "FAIL: $*"; exit 1; }
mkdir -p "$T/examples"
cp -r examples/helicopter examples/seats examples/occupants examples/absorbers "$T/examples/"
H=$T/examples/helicopter

"$R" compile examples/seats/paper-seat-cushion-replacing.yaml > "$T/c.txt" || fail "compile"
grep -q '^network paper-seat-cushion-replacing: 10 states,' "$T/c.txt" || { cat "$T/c.txt"; fail "10 states"; }

"$R" run "$H/study.yaml" -o "$T/a" --no-report > "$T/a.txt" || fail "run"
python3 - "$T/a/results.json" <<'PY' || fail "states of the composed seats"
import json, sys
d = json.load(open(sys.argv[1]))
for s in d["seats"]:
    assert s["states"] == {"empty": 2, "occupied": 10}, (s["name"], s["states"])
PY

# the same seats written as one network each, no occupant model
cat > "$H/seats-one.yaml" <<'YAML'
rideq: 1
kind: seatmap
seat: {use: ../seats/paper-seat-cushion-replacing.yaml, floor: floor}
rating: {node: pan, posture: seated, location: seat, axes: [x, y, z]}
seats:
  - {name: CKPT1, role: crew, floor: CKPT1}
  - {name: CKPT2, role: crew, floor: CKPT2}
  - {name: CBN1R, role: passenger, floor: CBN1R}
  - {name: CBN1L, role: passenger, floor: CBN1L}
  - {name: CBN2R, role: passenger, floor: CBN2R}
  - {name: CBN2L, role: passenger, floor: CBN2L}
  - {name: CBN3R, role: passenger, floor: CBN3R}
  - {name: CBN3L, role: passenger, floor: CBN3L}
  - {name: CBN4R, role: passenger, floor: CBN4R}
  - {name: CBN4L, role: passenger, floor: CBN4L}
YAML
sed 's/^seatmap: seats.yaml/seatmap: seats-one.yaml/' "$H/study.yaml" > "$H/study-one.yaml"
"$R" run "$H/study-one.yaml" -o "$T/b" --no-report > /dev/null || fail "run, one network per seat"
python3 - "$T/a/results.json" "$T/b/results.json" <<'PY' || fail "composed seat differs from the one-network seat"
import json, sys
a, b = (json.load(open(p)) for p in sys.argv[1:3])
worst = 0.0
for c, ca in a["configurations"].items():
    cb = b["configurations"][c]
    for s, sa in ca["seats"].items():
        sb = cb["seats"][s]
        for k in ("a_v", "vdv"):
            worst = max(worst, abs(sa[k] - sb[k]) / sa[k])
        for ax in "xyz":
            worst = max(worst, abs(sa["a_w"][ax] - sb["a_w"][ax]) / max(sa["a_v"], 1e-300))
    assert cb["band"]["pi"] and len(cb["band"]["pi"]) == len(ca["band"]["pi"])
assert worst < 1e-12, worst
for s in b["seats"]:
    assert s["states"] == {"empty": 10}, s
PY

# the series wiring, documented as the alternative
sed 's/^seatmap: seats.yaml/seatmap: seats-series.yaml/' "$H/study.yaml" > "$H/study-series.yaml"
"$R" run "$H/study-series.yaml" -o "$T/c" --no-report > /dev/null || fail "run, series wiring"
python3 - "$T/c/results.json" <<'PY' || fail "series wiring states"
import json, sys
d = json.load(open(sys.argv[1]))
for s in d["seats"]:
    assert s["states"] == {"empty": 3, "occupied": 11}, (s["name"], s["states"])  # the massless surface between two dampers is a first-order state
PY
echo "paper_seat: ok"
