# rideq frf: the JSON contract (schemas/frf.output.schema.json), CSV and text
# forms, usage errors, and published / closed-form properties of the examples.
set -u
R=${RIDEQ:-build/rideq}
T=$(mktemp -d)
trap 'rm -rf "$T"' EXIT
fail() { echo "FAIL: $*"; exit 1; }
ws=examples/occupants/wan-schimmels-1995.yaml

"$R" frf --help | grep -q '^usage: rideq frf' || fail "frf --help"
"$R" frf "$ws" --freq 1,2 2>"$T/err"; [ $? -eq 2 ] || fail "missing --drive must exit 2"
"$R" frf "$ws" --drive seat 2>"$T/err"; [ $? -eq 2 ] || fail "missing frequencies must exit 2"
"$R" frf "$ws" --drive seat --freq 0,1 2>"$T/err"; [ $? -eq 2 ] || fail "zero frequency must exit 2"
"$R" frf "$ws" --drive seat --freq 1 --json --csv 2>"$T/err"; [ $? -eq 2 ] || fail "--json --csv must exit 2"
"$R" frf "$ws" --drive seet --freq 1 2>"$T/err"; [ $? -eq 2 ] || fail "unknown port must exit 2"
grep -q "has no port 'seet'" "$T/err" || fail "unknown port message"
grep -q "(one of seat)" "$T/err" || fail "port list"
grep -q "did you mean 'seat'?" "$T/err" || fail "port suggestion"
"$R" frf "$ws" --drive seat --output nose --freq 1 2>"$T/err"; [ $? -eq 2 ] || fail "unknown output must exit 2"
"$R" frf "$ws" --drive seat --frob --freq 1 2>"$T/err"; [ $? -eq 2 ] || fail "unknown option must exit 2"
# an undamped network driven exactly at its fixed-port mode is singular: exit 1
printf 'rideq: 1\nkind: network\nports: [s]\nnodes: {a: {mass: 1}}\nelements:\n  - {spring: [s, a], k: "(2*pi)^2"}\n' >"$T/undamped.yaml"
"$R" frf "$T/undamped.yaml" --drive s --freq 1 >/dev/null 2>"$T/err"; [ $? -eq 1 ] || fail "singular frequency must exit 1"
grep -q "singular at 1 Hz" "$T/err" || fail "singular frequency message"

# text and CSV forms
"$R" frf "$ws" --drive seat --freq 1,4 >"$T/txt" || fail "text frf"
grep -q '^# wan-schimmels-1995: response per unit acceleration of port seat' "$T/txt" || fail "text header"
"$R" frf "$ws" --drive seat --output head --freq 1,4 --csv >"$T/csv" || fail "csv frf"
[ "$(head -1 "$T/csv")" = "frequency_hz,head.re,head.im" ] || fail "csv header"
[ "$(wc -l <"$T/csv")" -eq 3 ] || fail "csv rows"

run() { "$R" frf "$@" --json || fail "frf $*"; }
run "$ws" --drive seat --from 0.05 --to 20 --points 400 --log >"$T/ws.json"
run examples/absorbers/msa-gearbox-strut.yaml --drive A --freq 20,24.75,30 >"$T/msa.json"
run examples/absorbers/davi-antiresonance.yaml --drive pylon --output airframe.force --freq 15,24.75 >"$T/davi.json"
run examples/absorbers/den-hartog-absorber.yaml --drive host --output host.force --from 5 --to 15 --points 2001 >"$T/dh.json"
run examples/absorbers/mva-mast-absorber.yaml --drive hub.x --freq 10,20 >"$T/mva.json"
run examples/seats/paper-seat-occupied.yaml --drive floor --output surface --output head --freq 0.05,5 >"$T/seat.json"

python3 - "$T" <<'PY' || fail "frf checks"
import json, math, sys
import jsonschema
d = sys.argv[1]
schema = json.load(open("schemas/frf.output.schema.json"))
jsonschema.Draft202012Validator.check_schema(schema)
def load(n):
    doc = json.load(open(f"{d}/{n}.json"))
    jsonschema.validate(doc, schema)
    return doc
def resp(doc, out):
    r = [x for x in doc["responses"] if x["output"] == out][0]
    return [complex(a, b) for a, b in zip(r["re"], r["im"])]
ws = load("ws")
f = ws["frequency_hz"]
am, stht = resp(ws, "seat.force"), resp(ws, "head")
assert [x["output"] for x in ws["responses"]] == ["seat.force", "head", "chest"]
assert ws["responses"][0]["unit"] == "kg" and ws["responses"][1]["per"] == "acceleration"
total = 36 + 5.5 + 15 + 4.17
assert abs(abs(am[0]) / total - 1) < 1e-3, abs(am[0])       # apparent mass -> total mass
assert abs(abs(stht[0]) - 1) < 1e-3                          # STHT -> 1
fpk = f[max(range(len(f)), key=lambda i: abs(am[i]))]
assert 3 < fpk < 6, fpk                                      # seated-body resonance
msa = load("msa")
b = resp(msa, "B.force")
assert abs(b[1]) < 1e-8 * abs(b[0]), b                       # Eq. 17 isolation at 24.75 Hz
davi = load("davi")
t = resp(davi, "airframe.force")
assert abs(t[1]) < 1e-9 * abs(t[0])                          # anti-resonance at sqrt(k/b)
# Den Hartog: couple the device to the host's primary M, K on the interface
dh = load("dh")
M, K, mu = 500.0, 2.0e6, 0.1
wp = math.sqrt(K / M)
comp = []
for fr, a in zip(dh["frequency_hz"], resp(dh, "host.force")):
    w = 2 * math.pi * fr
    comp.append(abs(K / (K - M * w * w - w * w * a)))
h = math.sqrt(1 + 2 / mu)
peak = max(comp)
assert h <= peak < 1.01 * h, (peak, h)                       # peaks at the fixed-point height
mva = load("mva")
fx, fy = resp(mva, "hub.x.force"), resp(mva, "hub.y.force")
assert abs(fy[0]) > 0 and abs(fx[0]) > 10 * abs(fy[0])      # small circulatory cross term
seat = load("seat")
assert abs(abs(resp(seat, "surface")[0]) - 1) < 1e-3
print("frf checks ok: den hartog peak %.4f vs %.4f" % (peak, h))
PY
echo "network frf ok"
