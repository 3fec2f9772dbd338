# rideq info: every example file, whatever its kind, is described (text and
# --json); the JSON validates against schemas/info.output.schema.json and
# agrees with independent readings of the same models: the YAML itself
# (python3-yaml), `rideq compile --json` for networks, closed forms for the
# example loads and params.  The generated files of the examples (the
# state-space plant of the statespace route, the operating points of the
# envelope) are written into a copy of examples/ first, as `make demo` does.
set -u
R=${RIDEQ:-build/rideq}
case $R in /*) ;; *) R=$(pwd)/$R ;; esac
T=$(mktemp -d)
trap 'rm -rf "$T"' EXIT
fail() { echo "FAIL: $*"; exit 1; }
export OPENBLAS_NUM_THREADS=1
cp -r examples "$T/examples"
mkdir -p "$T/json"
rm -rf "$T"/examples/*/results "$T"/examples/*/*/results
"$R" export "$T/examples/helicopter/plant.yaml" -o "$T/examples/helicopter/statespace/plant.mat" >/dev/null \
  || fail "export for the statespace route"
sh "$T/examples/helicopter/envelope/generate.sh" "$R" >/dev/null || fail "envelope/generate.sh"
# the finite-element airframe's matrices (not committed): its small variant
# (one element per member, the same grid ids)
rm -rf "$T/examples/airframe/sparse/fe"
/usr/bin/python3 "$T/examples/airframe/gen_airframe.py" --elements 1 >/dev/null || fail "gen_airframe.py"

n=0
for f in $(cd "$T" && find examples -name '*.yaml' | sort); do
  case $f in */results/*) continue ;; esac
  (cd "$T" && "$R" info "$f") > "$T/out.txt" 2> "$T/err" || { cat "$T/err"; fail "info $f"; }
  kind=$(sed -n 's/^kind: *//p' "$T/$f" | head -1)
  head -1 "$T/out.txt" | grep -q "^$kind " || fail "info $f: headline is not the kind $kind"
  (cd "$T" && "$R" info --json "$f") > "$T/json/$(echo "$f" | tr / _).json" 2> "$T/err" || fail "info --json $f"
  n=$((n + 1))
done
[ "$n" -ge 25 ] || fail "only $n example files"

# networks: the compile route
for f in $(cd "$T" && find examples -name '*.yaml' | sort); do
  grep -q '^kind: network' "$T/$f" || continue
  (cd "$T" && "$R" compile --json "$f") > "$T/json/$(echo "$f" | tr / _).compile" || fail "compile $f"
done

cd "$T" && python3 - "$T/json" <<'PY' || exit 1
import glob, json, math, os, sys, warnings
warnings.simplefilter("ignore", DeprecationWarning)
import jsonschema, yaml
here = os.environ.get("OLDPWD", ".")
d = sys.argv[1]
schema = json.load(open(os.path.join(here, "schemas/info.output.schema.json")))
jsonschema.Draft202012Validator.check_schema(schema)
def fail(msg):
    print("FAIL:", msg); sys.exit(1)
kinds = set()
for p in sorted(glob.glob(os.path.join(d, "*.json"))):
    doc = json.load(open(p))
    jsonschema.validate(doc, schema)
    src = yaml.safe_load(open(doc["file"]))
    derived = "use" in src
    path = doc["file"]
    while "use" in src:  # a document that is another with its params changed
        path = os.path.join(os.path.dirname(path), src["use"])
        src = yaml.safe_load(open(path))
    kinds.add(doc["kind"])
    if doc["kind"] != src.get("kind"):
        fail(f"{p}: kind {doc['kind']}")
    if not derived and "name" in src and doc["name"] != src["name"]:
        fail(f"{p}: name {doc['name']} != {src['name']}")
    k = doc["kind"]
    if k == "network":
        comp = json.load(open(p[:-5] + ".compile"))
        if doc["ports"] != comp["ports"] or doc["states"] != comp["states"]:
            fail(f"{p}: ports/states differ from rideq compile")
        if doc["modes"]["count"] != len(comp["modes"]):
            fail(f"{p}: mode count")
        if comp["modes"]:
            lo = min(m["frequency_hz"] for m in comp["modes"])
            if abs(doc["modes"]["lowest_hz"] - lo) > 1e-12 * lo:
                fail(f"{p}: lowest mode")
        if doc["modes"]["rigid_body_modes"] != comp["rigid_body_modes"]:
            fail(f"{p}: rigid-body modes")
        if True:
            if doc["nodes"] != list((src.get("nodes") or {}).keys()):
                fail(f"{p}: nodes")
            if not derived and set(doc["params"]) != set((src.get("params") or {}).keys()):
                fail(f"{p}: params")
            outs = [o["name"] for o in doc["outputs"]]
            for o in (src.get("outputs") or {}):
                if o not in outs:
                    fail(f"{p}: output {o} missing")
    elif k == "plant":
        if doc["form"] == "structural" and doc["states"] != 2 * doc["dofs"]:
            fail(f"{p}: states != 2 dofs")
        for ch in (src.get("channels") or {}):
            if ch not in doc["inputs"]:
                fail(f"{p}: channel {ch} not an input")
        if len(doc["outputs"]) == 0 or len(doc["inputs"]) == 0:
            fail(f"{p}: no channels")
    elif k == "seatmap":
        names = [s["name"] for s in src["seats"]]
        if [s["name"] for s in doc["seats"]] != names:
            fail(f"{p}: seats")
        for s, y in zip(doc["seats"], src["seats"]):
            if s["role"] != y.get("role", "passenger") or s["floor"] != y["floor"]:
                fail(f"{p}: seat {s['name']}")
            if "at" in y and s["at"] != [float(v) for v in y["at"]]:
                fail(f"{p}: seat {s['name']} at")
    elif k == "loads":
        names = [h.get("name") for h in src.get("harmonics", [])]  # a spectrum or a time history: none
        if [h["name"] for h in doc["harmonics"]] != names:
            fail(f"{p}: harmonics")
        for h, y in zip(doc["harmonics"], src.get("harmonics", [])):
            if h["forces"] != list(y["forces"].keys()):
                fail(f"{p}: forces of {h['name']}")
    elif k == "study":
        confs = src["configurations"]
        if [c["name"] for c in doc["configurations"]] != list(confs.keys()):
            fail(f"{p}: configurations")
        for c in doc["configurations"]:
            y = confs[c["name"]] or {}
            devs = y.get("devices", [])
            if [dv["name"] for dv in c["devices"]] != [dv["name"] for dv in devs]:
                fail(f"{p}: devices of {c['name']}")
            for dv, ydv in zip(c["devices"], devs):
                if "use" not in ydv:  # an active device (issue 23): its form and channels
                    form = [f for f in ("statespace", "transfer", "zpk", "frf", "hoc") if f in ydv]
                    sens = [f"{x['channel']} ({x.get('quantity', 'displacement')})" if isinstance(x, dict)
                            else f"{x} (displacement)" for x in ydv["sensors"]]
                    if [dv["form"]] != form or dv["sensors"] != sens or dv["actuators"] != ydv["actuators"]:
                        fail(f"{p}: active device {dv['name']}")
                    continue
                if dv["use"] != ydv["use"] or dv["attach"] != ydv["attach"]:
                    fail(f"{p}: device {dv['name']}")
        for key in ("plant", "loads", "seatmap"):
            if doc["references"][key] != src.get(key):
                fail(f"{p}: reference {key}")
        if doc["baseline"] != src.get("baseline", list(confs.keys())[0]):
            fail(f"{p}: baseline {doc['baseline']}")
        for key in ("sweep", "population", "optimize"):
            if doc["batch"][key] != (key in src):
                fail(f"{p}: batch {key}")
# closed forms: the example loads (N_b rpm / 60) and the study's params
ld = json.load(open(os.path.join(d, "examples_helicopter_loads.yaml.json")))
if ld["harmonics"][0]["frequency_hz"] != 5 * 297.0 / 60:
    fail("helicopter loads frequency")
st = json.load(open(os.path.join(d, "examples_helicopter_study.yaml.json")))
if st["params"] != {"f_target": 24.75, "m_msa": 15.0, "m_mva": 25.0}:
    fail(f"study params {st['params']}")
if len(st["seats"]) != 10 or st["harmonics"] != 1:
    fail("study seats / harmonics")
pl = json.load(open(os.path.join(d, "examples_helicopter_plant.yaml.json")))
air = yaml.safe_load(open("examples/helicopter/airframe.yaml"))
if pl["dofs"] != 6 * len(air["nodes"]):
    fail(f"plant dofs {pl['dofs']} != 6 x {len(air['nodes'])} nodes")
if kinds != {"plant", "network", "seatmap", "loads", "study", "criteria"}:
    fail(f"kinds {kinds}")
print(f"{len(glob.glob(os.path.join(d, '*.json')))} info documents valid")
PY
cd - >/dev/null
# text: the counts of the JSON
"$R" info examples/helicopter/plant.yaml > "$T/t" || fail "info plant"
grep -q '^  inputs (164): hub\.x\|^  inputs (164):' "$T/t" || fail "plant text: inputs (164)"
grep -q '^  states: 312$' "$T/t" || fail "plant text: states"
"$R" info examples/helicopter/study.yaml > "$T/t" || fail "info study"
grep -q '^    - msa$' "$T/t" && grep -q 'msa_fl: use: msa-absorber.yaml, attach: {A: strut_fl_top, B: strut_fl_bot}' "$T/t" \
  || fail "study text: devices of msa"
# several files: one JSON array, one entry per file
"$R" info --json examples/helicopter/plant.yaml examples/helicopter/seats.yaml > "$T/two.json" || fail "two files"
python3 -c "import json,sys; a=json.load(open(sys.argv[1])); assert [d['kind'] for d in a]==['plant','seatmap']" "$T/two.json" \
  || fail "two files: not an array of two"
# --set: the study as a run with it would see it
"$R" info --json --set study.m_msa=20 examples/helicopter/study.yaml > "$T/set.json" || fail "info --set"
python3 -c "import json,sys; d=json.load(open(sys.argv[1])); assert d['params']['m_msa'] == 20, d['params']" "$T/set.json" \
  || fail "info --set study.m_msa=20 does not show 20"
"$R" info --set study.m_mas=20 examples/helicopter/study.yaml 2> "$T/err"; [ $? -eq 2 ] || fail "info --set of no parameter"
grep -q "did you mean 'm_msa'?" "$T/err" || fail "info --set: no suggestion"
# a broken file: its diagnostics, exit 2, nothing on stdout
printf 'rideq: 1\nkind: network\nnodes: {a: {mass: -1}}\nelements: []\n' > "$T/bad.yaml"
"$R" info "$T/bad.yaml" > "$T/out" 2> "$T/err"; [ $? -eq 2 ] || fail "info on a bad file must exit 2"
grep -q "bad.yaml:[0-9]*:[0-9]*: error: " "$T/err" || fail "info on a bad file: no positioned error"
[ -s "$T/out" ] && fail "info on a bad file printed a description"
# compile refuses a plant, and says what to use
"$R" compile examples/helicopter/plant.yaml 2> "$T/err"; [ $? -eq 2 ] || fail "compile a plant must exit 2"
grep -q "rideq info examples/helicopter/plant.yaml" "$T/err" || fail "compile a plant: no pointer to info"
echo "info ok"
