# Per-harmonic levels (issue 16): a seat's "levels" in results.json and
# harmonics.csv are the polar form of its complex peak acceleration
# ("acceleration": |a|, |a| / 9.80665, arg a in degrees) to 1e-15 relative,
# on the example helicopter with two harmonics (N_b/rev and 2 N_b/rev, with
# phases); results.json validates against its schema and harmonics.csv is
# part of the result set.
set -eu
R=${RIDEQ:-build/rideq}
T=$(mktemp -d)
trap 'rm -rf "$T"' EXIT
fail() { echo "FAIL: $*"; exit 1; }
mkdir -p "$T/examples"
cp -r examples/helicopter examples/seats examples/occupants examples/absorbers "$T/examples/"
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
      hub.y: {amplitude: "0.014*TOW*g", phase: -120}
      hub.z: {amplitude: "0.164*TOW*g", phase: 0}
  - name: twoNb_rev
    frequency: "2*N_b*rpm/60"
    forces:
      hub.x: {amplitude: "0.01*TOW*g", phase: 170}
      hub.z: {amplitude: "0.05*TOW*g", phase: -90}
YAML
sed -e 's#^loads: .*#loads: loads2.yaml#' "$H/study.yaml" > "$H/study2.yaml"
"$R" run "$H/study2.yaml" -o "$T/o" --no-report > "$T/run.txt" || { cat "$T/run.txt"; fail "run"; }
[ -f "$T/o/harmonics.csv" ] || fail "no harmonics.csv"
grep -q '^harmonics.csv ' "$T/o/.rideq-manifest" || fail "harmonics.csv not in the manifest"
python3 - "$T/o" schemas/results.output.schema.json <<'PY' || fail "levels"
import csv, json, math, sys
d = json.load(open(sys.argv[1] + "/results.json"))
try:
    import jsonschema
    jsonschema.validate(d, json.load(open(sys.argv[2])))
except ImportError:
    pass
nh = len(d["harmonics_hz"])
assert nh == 2, d["harmonics_hz"]
def close(a, b, what):
    assert abs(a - b) <= 1e-15 * abs(b), (what, a, b)
rows = list(csv.DictReader(open(sys.argv[1] + "/harmonics.csv")))
want = {}
n = 0
for cname, conf in d["configurations"].items():
    for sname, seat in conf["seats"].items():
        for ax in "xyz":
            acc, lv = seat["acceleration"][ax], seat["levels"][ax]
            for h in range(nh):
                a = complex(acc["re"][h], acc["im"][h])
                close(lv["peak"][h], abs(a), (cname, sname, ax, h))
                close(lv["peak_g"][h], abs(a) / 9.80665, (cname, sname, ax, h))
                ph = math.degrees(math.atan2(a.imag, a.real))
                assert abs(lv["phase_deg"][h] - ph) <= 1e-15 * max(abs(ph), 1.0), (cname, sname, ax, h)
                want[(cname, sname, str(h + 1), ax)] = (lv["peak"][h], lv["peak_g"][h], lv["phase_deg"][h])
                n += 1
assert n == 4 * 10 * 3 * 2 and len(rows) == n, (n, len(rows))
for r in rows:
    k = (r["configuration"], r["station"], r["harmonic"], r["axis"])
    assert (float(r["peak_m_s2"]), float(r["peak_g"]), float(r["phase_deg"])) == want.pop(k), k
    assert float(r["frequency_hz"]) == d["harmonics_hz"][int(r["harmonic"]) - 1]
    assert r["role"] == ("crew" if r["station"].startswith("CKPT") else "passenger"), r
assert not want
# the second harmonic is really there: 2 N_b/rev at the cockpit is not zero
z2 = d["configurations"]["baseline"]["seats"]["CKPT1"]["levels"]["z"]["peak"][1]
assert z2 > 1e-3, z2
PY
# the report's table: one row per seat and harmonic, the peaks in g to 3 digits
"$R" run "$H/study2.yaml" -o "$T/r" > /dev/null || fail "run with the report"
python3 - "$T/r" <<'PY' || fail "report table"
import json, re, sys
d = json.load(open(sys.argv[1] + "/results.json"))
html = open(sys.argv[1] + "/report.html").read()
sec = html[html.index('id="levels"'):]
sec = sec[:sec.index("</table>")]
rows = re.findall(r"<tr><td>([^<]*)</td>\s*<td>(\d+) \(([^)]*)\)</td>((?:\s*<td class=\"n\">[^<]*</td>)+)", sec)
assert len(rows) == 10 * 2, len(rows)
seat = None
for name, h, f, cells in rows:
    seat = name or seat
    vals = [float(v) for v in re.findall(r'<td class="n">([^<]*)</td>', cells)]
    want = [conf["seats"][seat]["levels"][ax]["peak_g"][int(h) - 1]
            for conf in d["configurations"].values() for ax in "xyz"]
    assert len(vals) == len(want) == 12, (seat, h)
    for v, w in zip(vals, want):
        assert float("%.3g" % w) == v, (seat, h, v, w)
PY
echo "harmonic levels: ok"
