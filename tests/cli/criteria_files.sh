# Criteria (issue 16, docs/criteria.md): a constant-velocity band (the
# limit given at `from`, rising as f / from above it) and a study naming two
# criteria files (the strictest limit of each class, harmonic and axis, the
# name "first + second"), on the example helicopter with two harmonics
# (24.75 and 49.5 Hz); limits written here against results.json, to 1e-15;
# the ratios against the levels; a class with no point in the study is a
# warning when another class applies.
set -eu
R=${RIDEQ:-build/rideq}
T=$(mktemp -d)
trap 'rm -rf "$T"' EXIT
fail() { echo "FAIL: $*"; exit 1; }
mkdir -p "$T/examples"
cp -r examples/helicopter examples/seats examples/occupants examples/absorbers examples/criteria "$T/examples/"
H=$T/examples/helicopter
cat > "$H/loads2.yaml" <<'YAML'
rideq: 1
kind: loads
params: {TOW: 7330.0, rpm: 297.0, N_b: 5}
harmonics:
  - name: Nb_rev
    frequency: "N_b*rpm/60"
    forces:
      hub.x: {amplitude: "0.036*TOW*g", phase: 30}
      hub.z: {amplitude: "0.164*TOW*g", phase: 0}
  - name: twoNb_rev
    frequency: "2*N_b*rpm/60"
    forces:
      hub.z: {amplitude: "0.05*TOW*g", phase: -90}
YAML
cat > "$T/examples/criteria/a.yaml" <<'YAML'
rideq: 1
kind: criteria
name: spec-a
unit: g
classes:
  crew:
    bands:
      - {from: 0, to: 20, z: 0.05}
      - {from: 20, to: 100, constant: velocity, x: 0.2, z: 0.1}
  station:
    bands:
      - {from: 0, to: 100, z: 1}
YAML
cat > "$T/examples/criteria/b.yaml" <<'YAML'
rideq: 1
kind: criteria
name: spec-b
unit: m/s^2
classes:
  crew:
    bands:
      - {from: 0, to: 30, z: 0.5, y: 0.4}
      - {from: 30, to: 100, z: 3}
  passenger:
    bands:
      - {from: 0, to: 100, z: 2}
YAML
sed -e 's#^loads: .*#loads: loads2.yaml#' "$H/study.yaml" > "$H/study-ab.yaml"
echo 'criteria: [../criteria/a.yaml, ../criteria/b.yaml]' >> "$H/study-ab.yaml"
"$R" run "$H/study-ab.yaml" -o "$T/ab" --no-report > /dev/null 2> "$T/ab.err" || { cat "$T/ab.err"; fail "run"; }
# spec-a's station class: the study has no stations
grep -q "warning: class station: the study has no stations, so these limits rate nothing" "$T/ab.err" \
    || { cat "$T/ab.err"; fail "no warning for the class without points"; }
python3 - "$T" <<'PY' || fail "criteria files"
import json, math, sys
t = sys.argv[1]
d = json.load(open(t + "/ab/results.json"))
assert d["criteria"] == "spec-a + spec-b", d["criteria"]
g = 9.80665
f = d["harmonics_hz"]
assert len(f) == 2 and abs(f[0] - 24.75) < 1e-12 and abs(f[1] - 49.5) < 1e-12, f
# a: constant velocity from 20 Hz: 0.2 g and 0.1 g at 20 Hz, times f / 20
# b: z 0.5 m/s^2 below 30 Hz, 3 above; y 0.4 below 30 Hz
crew = {"x": [0.2 * g * f[0] / 20, 0.2 * g * f[1] / 20],
        "y": [0.4, None],
        "z": [min(0.1 * g * f[0] / 20, 0.5), min(0.1 * g * f[1] / 20, 3.0)]}
assert crew["z"][0] == 0.5 and crew["z"][1] == 0.1 * g * f[1] / 20  # each file's limit wins once
passenger = {"x": [None, None], "y": [None, None], "z": [2.0, 2.0]}
for cname, conf in d["configurations"].items():
    for sname, s in conf["seats"].items():
        c = s["criteria"]
        want = crew if c["class"] == "crew" else passenger
        assert c["class"] == ("crew" if sname.startswith("CKPT") else "passenger")
        for ax in "xyz":
            for h in range(2):
                L, W = c["limit"][ax][h], want[ax][h]
                if W is None:
                    assert L is None and c["ratio"][ax][h] is None, (sname, ax, h, L)
                    continue
                assert abs(L - W) <= 1e-15 * W, (sname, ax, h, L, W)
                pk = s["levels"][ax]["peak"][h]
                assert abs(c["ratio"][ax][h] - pk / W) <= 1e-14 * pk / W, (sname, ax, h)
PY
# a class no point of the study has, and no other: an error with the context
cat > "$T/examples/criteria/c.yaml" <<'YAML'
rideq: 1
kind: criteria
unit: g
classes:
  station:
    bands:
      - {from: 0, to: 100, z: 1}
YAML
sed -e 's#^loads: .*#loads: loads2.yaml#' "$H/study.yaml" > "$H/study-c.yaml"
echo 'criteria: [../criteria/b.yaml, ../criteria/c.yaml]' >> "$H/study-c.yaml"
set +e
"$R" check "$H/study-c.yaml" > /dev/null 2> "$T/c.err"
st=$?
set -e
[ "$st" -eq 2 ] || { cat "$T/c.err"; fail "a criteria file rating nothing: exit $st"; }
grep -q "error: class station: no seat or station of the study has it" "$T/c.err" || { cat "$T/c.err"; fail "message"; }
echo "ok"
