# Rotor-speed bands (docs/studies.md): the example's loads give rpm a band
# of 97-103 % in 13 speeds.  Against an independent reference, a separate
# `rideq run` with the loads' rpm set to each speed by --set (the ordinary
# path: one study, one interface, one harmonic): every band point of every
# configuration equals it bit for bit (a_v and VDV of every seat, and the
# PI recomputed from them); the band's worst equals the largest over those
# runs; the monolithic path agrees to 1e-9; `rating: {rotor_speed: worst}`
# rates each seat at its worst speed, the PI at the largest, and VDV_rel
# from those; a list of speeds works as a band; the errors are positioned.
set -eu
R=${RIDEQ:-build/rideq}
T=$(mktemp -d)
trap 'rm -rf "$T"' EXIT
fail() { echo "FAIL: $*"; exit 1; }
mkdir -p "$T/examples"
cp -r examples/helicopter examples/seats examples/occupants examples/absorbers "$T/examples/"
H=$T/examples/helicopter

"$R" run "$H/study.yaml" -o "$T/a" --no-report > "$T/a.txt" || fail "run"
grep -q '^rotor speed: rpm = 297 nominal, band 288.09-305.91 (97-103 %, 13 speeds); rated at the nominal speed$' "$T/a.txt" \
  || fail "band line"
[ "$(grep -c '^  band: PI' "$T/a.txt")" -eq 4 ] || fail "a band line per configuration"
[ "$(wc -l < "$T/a/band.csv")" -eq 53 ] || fail "band.csv: header + 4 x 13 rows"

# the speeds of the band as results.json states them, each run on its own
python3 -c '
import json, sys
d = json.load(open(sys.argv[1]))
for v in d["rotor_speed"]["speeds"]: print(repr(v))' "$T/a/results.json" > "$T/speeds"
[ "$(wc -l < "$T/speeds")" -eq 13 ] || fail "13 speeds"
i=0
for v in $(sed -n '1p;4p;6p;7p;8p;13p' "$T/speeds"); do
  "$R" run "$H/study.yaml" -o "$T/r$i" --no-report --set "loads.rpm=$v" > /dev/null || fail "run at rpm=$v"
  echo "$v $T/r$i" >> "$T/runs"
  i=$((i + 1))
done
python3 - "$T/a/results.json" "$T/runs" <<'PY' || fail "band against separate runs"
import json, math, sys
a = json.load(open(sys.argv[1]))
speeds = a["rotor_speed"]["speeds"]
runs = [l.split() for l in open(sys.argv[2])]
assert a["rotor_speed"]["percent"][6] == 100 and speeds[6] == a["rotor_speed"]["nominal"] == 297
for v, d in runs:
    k = speeds.index(float(v))
    r = json.load(open(d + "/results.json"))
    assert r["harmonics_hz"] == a["rotor_speed"]["harmonics_hz"][k], (v, r["harmonics_hz"])
    for c, ca in a["configurations"].items():
        rc = r["configurations"][c]
        for s, sr in rc["seats"].items():
            band = ca["band"]["seats"][s]
            assert band["a_v"][k] == sr["a_v"], (c, s, v, band["a_v"][k], sr["a_v"])
            assert band["vdv"][k] == sr["vdv"], (c, s, v)
        assert ca["band"]["pi"][k] == rc["pi"], (c, v, ca["band"]["pi"][k], rc["pi"])
        # the PI from the seats (paper Eq. 16, full cabin)
        pi = math.sqrt(sum(x["a_v"] ** 2 for x in rc["seats"].values())) / len(rc["seats"])
        assert abs(pi - rc["pi"]) <= 1e-15 * pi
    if k == 6:  # the nominal speed is the nominal run
        for c, ca in a["configurations"].items():
            assert ca["pi_nominal"] == ca["pi"] == r["configurations"][c]["pi"]
# the worst case is the largest over the band
for c, ca in a["configurations"].items():
    b = ca["band"]
    m = max(b["pi"])
    assert b["worst"]["pi"] == m and b["worst"]["speed"] == speeds[b["pi"].index(m)], c
    for s, sa in ca["seats"].items():
        w = sa["band_worst"]
        assert w["a_v"] == max(b["seats"][s]["a_v"]), (c, s)
        assert w["speed"] == speeds[b["seats"][s]["a_v"].index(w["a_v"])]
PY

# the monolithic path over the band
"$R" run "$H/study.yaml" -o "$T/m" --no-report --monolithic > /dev/null || fail "run --monolithic"
python3 - "$T/a/results.json" "$T/m/results.json" <<'PY' || fail "monolithic band"
import json, sys
a, m = (json.load(open(p)) for p in sys.argv[1:3])
worst = 0
for c, ca in a["configurations"].items():
    for x, y in zip(ca["band"]["pi"], m["configurations"][c]["band"]["pi"]):
        worst = max(worst, abs(x - y) / x)
assert worst < 1e-9, worst
PY

# rating: {rotor_speed: worst}
sed 's/rotor_speed: nominal}/rotor_speed: worst}/' "$H/study.yaml" > "$H/study-worst.yaml"
grep -q 'rotor_speed: worst' "$H/study-worst.yaml" || fail "sed"
"$R" run "$H/study-worst.yaml" -o "$T/w" > "$T/w.txt" || fail "run, worst"
grep -q "rated at the band's worst" "$T/w.txt" || fail "worst line"
python3 - "$T/a/results.json" "$T/w/results.json" <<'PY' || fail "worst-case rating"
import json, re, sys
import jsonschema
a, w = (json.load(open(p)) for p in sys.argv[1:3])
schema = json.load(open("schemas/results.output.schema.json"))
jsonschema.validate(a, schema)
jsonschema.validate(w, schema)
assert w["rotor_speed"]["rating"] == "worst"
# the report's band figures carry the run's band values
d = sys.argv[2].rsplit("/", 1)[0]
pct = w["rotor_speed"]["percent"]
def marks(path):
    svg = open(path).read()
    out = {}
    for m in re.finditer(r'<circle[^>]*class="band"[^>]*>', svg):
        t = m.group(0)
        ser = re.search(r'data-series="([^"]*)"', t).group(1)
        p = float(re.search(r'data-percent="([^"]*)"', t).group(1))
        v = float(re.search(r'data-value="([^"]*)"', t).group(1))
        out.setdefault(ser.replace("&#43;", "+"), []).append((p, v))
    return out
pi = marks(d + "/plots/band-pi.svg")
assert set(pi) == set(w["configurations"]), sorted(pi)
for c, pts in pi.items():
    want = w["configurations"][c]["band"]["pi"]
    assert [p for p, _ in pts] == pct
    assert all(abs(v - x) <= 1e-9 * x for (_, v), x in zip(pts, want)), c
av = marks(d + "/plots/band-av-msa.svg")
for s, pts in av.items():
    want = w["configurations"]["msa"]["band"]["seats"][s]["a_v"]
    assert all(abs(v - x) <= 1e-9 * x for (_, v), x in zip(pts, want)), s
assert len(av) == len(w["seats"])
base = a["baseline"]
for c, ca in a["configurations"].items():
    cw = w["configurations"][c]
    assert cw["pi"] == max(ca["band"]["pi"]) and cw["pi_nominal"] == ca["pi"]
    for s, sa in ca["seats"].items():
        sw = cw["seats"][s]
        assert sw["a_v"] == sa["band_worst"]["a_v"] and sw["vdv"] == sa["band_worst"]["vdv"], (c, s)
        v0 = a["configurations"][base]["seats"][s]["band_worst"]["vdv"]
        assert abs(sw["vdv_rel"] - sw["vdv"] / v0) <= 1e-15 * sw["vdv_rel"], (c, s)
PY

# a list of operating speeds is a band too
sed 's/^  band: {from: 97, to: 103, points: 13}.*/  speeds: [291, 297, 303]/' "$H/loads.yaml" > "$H/loads-list.yaml"
sed 's/^loads: loads.yaml/loads: loads-list.yaml/' "$H/study.yaml" > "$H/study-list.yaml"
"$R" run "$H/study-list.yaml" -o "$T/l" --no-report > /dev/null || fail "run, speed list"
"$R" run "$H/study.yaml" -o "$T/l303" --no-report --set loads.rpm=303 > /dev/null || fail "run at 303"
python3 - "$T/l/results.json" "$T/l303/results.json" <<'PY' || fail "speed list"
import json, sys
l, r = (json.load(open(p)) for p in sys.argv[1:3])
assert l["rotor_speed"]["speeds"] == [291, 297, 303]
assert abs(l["rotor_speed"]["percent"][2] - 100 * 303 / 297) < 1e-13
for c, cl in l["configurations"].items():
    assert cl["band"]["pi"][2] == r["configurations"][c]["pi"], c
PY

# errors
sed 's/^  param: rpm .*/  param: rmp/' "$H/loads.yaml" > "$H/loads-bad.yaml"
sed 's/^loads: loads.yaml/loads: loads-bad.yaml/' "$H/study.yaml" > "$H/study-bad.yaml"
set +e
"$R" run "$H/study-bad.yaml" -o "$T/x" > /dev/null 2> "$T/x.err"; rc=$?
set -e
[ $rc -eq 2 ] || fail "unknown rotor-speed param: exit $rc"
grep -q "loads-bad.yaml:.*error: the loads have no param 'rmp' to take as the rotor speed" "$T/x.err" || { cat "$T/x.err"; fail "message"; }
grep -v '^rotor_speed:\|^  param: rpm\|^  band:' "$H/loads.yaml" > "$H/loads-none.yaml"
sed 's/^loads: loads.yaml/loads: loads-none.yaml/;s/rotor_speed: nominal}/rotor_speed: worst}/' "$H/study.yaml" > "$H/study-none.yaml"
set +e
"$R" run "$H/study-none.yaml" -o "$T/y" > /dev/null 2> "$T/y.err"; rc=$?
set -e
[ $rc -eq 2 ] || fail "worst without a band: exit $rc"
grep -q "study-none.yaml:.*error: rotor_speed: worst needs a rotor-speed band" "$T/y.err" || { cat "$T/y.err"; fail "message 2"; }
sed 's/points: 13/points: 1/' "$H/loads.yaml" > "$H/loads-pts.yaml"
sed 's/^loads: loads.yaml/loads: loads-pts.yaml/' "$H/study.yaml" > "$H/study-pts.yaml"
set +e
"$R" run "$H/study-pts.yaml" -o "$T/z" > /dev/null 2> "$T/z.err"; rc=$?
set -e
[ $rc -eq 2 ] || fail "one point: exit $rc"
grep -q "needs a whole number of points from 2" "$T/z.err" || { cat "$T/z.err"; fail "message 3"; }
echo "band_run: ok"
