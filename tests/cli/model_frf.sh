# `rideq frf` on a plant and on a study: the study's coupled response per
# unit hub force, combined with the hub load amplitudes of loads.yaml, must
# reproduce `rideq run` (superposition); the plant response must validate
# against the frf schema shape and be finite.
set -eu
R=${RIDEQ:-build/rideq}
T=$(mktemp -d)
trap 'rm -rf "$T"' EXIT
S=examples/helicopter/study.yaml
"$R" frf $S --drive hub.x,hub.y,hub.z --config msa+mva --freq 24.75 --json > "$T/frf.json"
"$R" run $S -o "$T/run" --json > "$T/run.json"
"$R" frf examples/helicopter/plant.yaml --drive hub.z --from 1 --to 50 --points 25 --log --json > "$T/plant.json"
"$R" frf examples/helicopter/plant.yaml --drive nope --freq 10 2> "$T/err" && exit 1
grep -q "no input 'nope'" "$T/err"
"$R" frf $S --drive hub.z --config nosuch --freq 10 2> "$T/err" && exit 1
grep -q "no configuration 'nosuch'" "$T/err"
python3 - "$T" <<'PY'
import json, math, sys
d = sys.argv[1]
frf = json.load(open(f"{d}/frf.json"))
run = json.load(open(f"{d}/run.json"))
g = 9.80665
TOW = 7330.0  # examples/helicopter/loads.yaml: the take-off mass of the model
amp = {"hub.x": 0.036 * TOW * g, "hub.y": 0.014 * TOW * g, "hub.z": 0.164 * TOW * g}
resp = {}
for r in frf["responses"]:
    assert r["per"] == "force" and r["quantity"] == "acceleration"
    resp.setdefault(r["output"], 0)
    resp[r["output"]] += complex(r["re"][0], r["im"][0]) * amp[r["drive"]]
worst = 0
for seat, v in run["configurations"]["msa+mva"]["seats"].items():
    for ax in "xyz":
        a = complex(v["acceleration"][ax]["re"][0], v["acceleration"][ax]["im"][0])
        b = resp[f"{seat}.{ax}"]
        worst = max(worst, abs(a - b) / max(abs(a), 1e-30))
assert worst < 1e-9, worst
plant = json.load(open(f"{d}/plant.json"))
assert len(plant["frequency_hz"]) == 25
assert all(math.isfinite(x) for r in plant["responses"] for x in r["re"] + r["im"])
assert len(plant["responses"]) == 164
print(f"superposition of unit-force responses vs rideq run: {worst:.2e}")
PY
echo "model frf ok"
