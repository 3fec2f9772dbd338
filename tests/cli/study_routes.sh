# The example helicopter study end to end: the interface path against the
# monolithic path, and the network plant against the same plant exported
# to a MAT-file (v5 and v7.3) and to Matrix Market and read back through
# the statespace route; results.json against its schema; VDV_rel of the
# baseline exactly 1.
set -eu
R=${RIDEQ:-build/rideq}
T=$(mktemp -d)
trap 'rm -rf "$T"' EXIT
mkdir -p "$T/examples"
cp -r examples/helicopter examples/seats examples/occupants examples/absorbers "$T/examples/"
H=$T/examples/helicopter
"$R" export "$H/plant.yaml" -o "$H/ss5.mat"
"$R" export "$H/plant.yaml" -o "$H/ss73.mat" --v73
"$R" export "$H/plant.yaml" -o "$H/ssmtx.mtx"
for v in ss5 ss73 ssmtx; do
  sed "s|plant: plant.yaml|plant: $v.$([ $v = ssmtx ] && echo mtx || echo mat).yaml|" "$H/study.yaml" > "$H/study-$v.yaml"
done
"$R" run "$H/study.yaml" -o "$T/net" --json --overall > "$T/net.json"
"$R" run "$H/study.yaml" -o "$T/mono" --monolithic --json --no-report > "$T/mono.json"
for v in ss5 ss73 ssmtx; do "$R" run "$H/study-$v.yaml" -o "$T/$v" --json --no-report > "$T/$v.json"; done
cmp "$T/net.json" "$T/net/results.json"
# the same bytes for any thread count (ours and the BLAS's)
OPENBLAS_NUM_THREADS=1 "$R" run "$H/study.yaml" -o "$T/t1" --threads 1 --no-report > /dev/null
OPENBLAS_NUM_THREADS=2 "$R" run "$H/study.yaml" -o "$T/t2" --threads 2 --no-report > /dev/null
cmp "$T/t1/results.json" "$T/t2/results.json"
[ -f "$T/net/report.html" ] && [ ! -f "$T/t1/report.html" ]
[ -f "$T/net/seats.csv" ]
[ "$(wc -l < "$T/net/seats.csv")" -eq 41 ]   # header + 4 configurations x 10 seats
ls "$T"/net | grep -q tmp && { echo "temporary file left behind"; exit 1; }
python3 - "$T" <<'PY'
import json, sys
import jsonschema
d = sys.argv[1]
schema = json.load(open("schemas/results.output.schema.json"))
jsonschema.Draft202012Validator.check_schema(schema)
ref = json.load(open(f"{d}/net.json"))
jsonschema.validate(ref, schema)
def accel(doc, c, s):
    a = doc["configurations"][c]["seats"][s]["acceleration"]
    return [complex(re, im) for ax in "xyz" for re, im in zip(a[ax]["re"], a[ax]["im"])]
worst = {}
for other in ["mono", "ss5", "ss73", "ssmtx"]:
    doc = json.load(open(f"{d}/{other}.json"))
    jsonschema.validate(doc, schema)
    w = 0.0
    for c in ref["configurations"]:
        for s in ref["configurations"][c]["seats"]:
            a, b = accel(ref, c, s), accel(doc, c, s)
            scale = max(abs(x) for x in a)
            w = max(w, max(abs(x - y) for x, y in zip(a, b)) / scale)
            for k in ("a_v", "vdv"):
                x, y = ref["configurations"][c]["seats"][s][k], doc["configurations"][c]["seats"][s][k]
                w = max(w, abs(x - y) / abs(x))
    worst[other] = w
    assert w < 1e-9, (other, w)
base = ref["baseline"]
for s, v in ref["configurations"][base]["seats"].items():
    assert v["vdv_rel"] == 1.0, (s, v["vdv_rel"])
    assert v["occupied"] is True
print("max relative difference to the interface path on the network plant:",
      ", ".join(f"{k} {v:.2e}" for k, v in worst.items()))
PY
echo "study routes ok"
