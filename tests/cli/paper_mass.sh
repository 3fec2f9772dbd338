# The example helicopter's mass (issue: the loads were scaled to another
# weight than the model's): results.json's `mass` against the sums read from
# the YAML files here — every lumped node mass of airframe.yaml plus every
# beam's mass per length times its length (a consistent mass matrix keeps
# the rigid-body mass), the seat pans of paper-seat-pan.yaml and the body
# masses of wan-schimmels-on-cushion.yaml for the occupied seats — and the
# take-off mass of loads.yaml within 5 % of the full cabin; the printed
# line; a crew-only run; a loads file 20 % off is flagged.
set -eu
R=${RIDEQ:-build/rideq}
T=$(mktemp -d)
trap 'rm -rf "$T"' EXIT
fail() { echo "FAIL: $*"; exit 1; }
mkdir -p "$T/examples"
cp -r examples/helicopter examples/seats examples/occupants examples/absorbers "$T/examples/"
H=$T/examples/helicopter
"$R" run "$H/study.yaml" --no-report -o "$T/a" > "$T/a.txt" || fail "run"
"$R" run "$H/study.yaml" --no-report -o "$T/b" --occupied CKPT1 > "$T/b.txt" || fail "crew-only run"
python3 - "$T" "$H" <<'PY' || fail "masses"
import json, math, sys, yaml
t, h = sys.argv[1:3]
af = yaml.safe_load(open(h + "/airframe.yaml"))
par = af["params"]
def val(x):
    return float(par[x]) if isinstance(x, str) else float(x)
nodes = af["nodes"]
m = sum(val(n.get("mass", 0)) for n in nodes.values())
for e in af["elements"]:
    if "beam" in e:
        a, b = (nodes[k]["at"] for k in e["beam"])
        m += val(e["mass_per_length"]) * math.dist(a, b)
seat = float(yaml.safe_load(open(h + "/../seats/paper-seat-pan.yaml"))["params"]["m_s"])
occ = yaml.safe_load(open(h + "/../occupants/wan-schimmels-on-cushion.yaml"))["params"]
body = sum(float(occ[k]) for k in ("m1", "m2", "m3", "m4"))
tow = float(yaml.safe_load(open(h + "/loads.yaml"))["params"]["TOW"])
a = json.load(open(t + "/a/results.json"))["mass"]
assert abs(a["plant_kg"] - m) <= 1e-9 * m, (a["plant_kg"], m)
assert abs(a["seats_kg"] - 10 * seat) <= 1e-9 and abs(a["occupants_kg"] - 10 * body) <= 1e-9, a
assert abs(a["total_kg"] - (m + 10 * seat + 10 * body)) <= 1e-9 * m
assert a["take_off_kg"] == tow and abs(tow / a["total_kg"] - 1) < 0.05, (tow, a["total_kg"])
b = json.load(open(t + "/b/results.json"))
nocc = sum(1 for s in b["configurations"]["baseline"]["seats"].values() if s["occupied"])
assert nocc == 2 and abs(b["mass"]["occupants_kg"] - nocc * body) <= 1e-9, (b["mass"], nocc)
print("%.1f %.1f %.1f" % (m, m + 10 * seat, m + 10 * seat + 10 * body))
PY
grep -qx 'mass: plant 6588.6 kg + seats 135.0 kg = 6723.6 kg empty; + occupants 606.7 kg = 7330.3 kg; loads scaled to a take-off mass of 7330.0 kg (-0.0 %)' "$T/a.txt" \
  || { grep mass "$T/a.txt"; fail "mass line"; }
sed 's/^  TOW: 7330.0 /  TOW: 6000.0 /' "$H/loads.yaml" > "$H/loads-light.yaml"
sed 's/^loads: loads.yaml/loads: loads-light.yaml/' "$H/study.yaml" > "$H/study-light.yaml"
"$R" run "$H/study-light.yaml" --no-report -o "$T/c" | grep -q 'take-off mass of 6000.0 kg (-18.1 %: more than 5 % from the model)' \
  || fail "a take-off mass 18 % off is not flagged"
echo "paper_mass: ok"
