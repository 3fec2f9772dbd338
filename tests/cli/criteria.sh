# Criteria (issue 16, docs/criteria.md): the example helicopter with two
# harmonics (N_b/rev, 2 N_b/rev), a station, and a criteria file of known
# limits: every ratio, pass, the worst and the exceedance index
# sqrt(sum of ratio^2 over axes and harmonics) against a hand computation
# from the levels and the limits written here; an order limit before a band;
# the same criteria in m/s^2 give the same ratios; criteria.csv, the limit
# and ratio columns of harmonics.csv and the report's table agree.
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
      hub.y: {amplitude: "0.014*TOW*g", phase: -120}
      hub.z: {amplitude: "0.164*TOW*g", phase: 0}
  - name: twoNb_rev
    frequency: "2*N_b*rpm/60"
    forces:
      hub.x: {amplitude: "0.01*TOW*g", phase: 170}
      hub.z: {amplitude: "0.05*TOW*g", phase: -90}
YAML
cat > "$T/examples/criteria/test-g.yaml" <<'YAML'
rideq: 1
kind: criteria
unit: g
classes:
  crew:
    harmonics:
      - {order: 1, of: blade_passage, x: 0.2, z: 0.1}
      - {order: 10, of: rev, z: 0.05}
  passenger:
    harmonics:
      - {order: 2, of: blade_passage, z: 0.3}
    bands:
      - {from: 0, to: 30, y: 0.02, z: 0.2}
      - {from: 30, to: 60, z: 0.1}
  station:
    harmonics:
      - {order: 5, of: rev, x: 0.3, z: 0.3}
YAML
sed -e 's/unit: g/unit: m\/s^2/' -e 's/\(x\|y\|z\): \([0-9.]*\)/\1: "\2*9.80665"/g' \
  "$T/examples/criteria/test-g.yaml" > "$T/examples/criteria/test-si.yaml"
grep -q 'z: "0.1\*9.80665"' "$T/examples/criteria/test-si.yaml" || fail "test set-up: the m/s^2 file"
for u in g si; do
  sed -e 's#^loads: .*#loads: loads2.yaml#' "$H/study.yaml" > "$H/study-$u.yaml"
  cat >> "$H/study-$u.yaml" <<YAML
stations:
  - {name: panel, channels: {x: n1.x, z: n1.z}}
criteria: ../criteria/test-$u.yaml
rotor: {frequency: "f_target/5", blades: 5}
YAML
done
"$R" run "$H/study-g.yaml" -o "$T/g" > /dev/null || fail "run"
"$R" run "$H/study-si.yaml" -o "$T/si" --no-report > /dev/null || fail "run (m/s^2)"
grep -q '^criteria.csv ' "$T/g/.rideq-manifest" || fail "criteria.csv not in the manifest"
python3 - "$T" schemas/results.output.schema.json <<'PY' || fail "criteria"
import csv, json, math, sys
t = sys.argv[1]
d = json.load(open(t + "/g/results.json"))
si = json.load(open(t + "/si/results.json"))
import jsonschema
jsonschema.validate(d, json.load(open(sys.argv[2])))
assert d["criteria"] == "test-g", d["criteria"]
# the limits written above, in g, per class: {(harmonic, axis): limit}
lim = {"crew": {(0, "x"): 0.2, (0, "z"): 0.1, (1, "z"): 0.05},
       "passenger": {(0, "y"): 0.02, (0, "z"): 0.2, (1, "z"): 0.3},   # 49.5 Hz: the order limit, not the band's 0.1
       "station": {(0, "x"): 0.3, (0, "z"): 0.3}}
rows = {(r["configuration"], r["station"]): r for r in csv.DictReader(open(t + "/g/criteria.csv"))}
hrows = {(r["configuration"], r["station"], r["harmonic"], r["axis"]): r
         for r in csv.DictReader(open(t + "/g/harmonics.csv"))}
n = 0
for cname, conf in d["configurations"].items():
    points = [(k, v, "crew" if k.startswith("CKPT") else "passenger") for k, v in conf["seats"].items()]
    points += [(k, v, "station") for k, v in conf["stations"].items()]
    for name, p, cls in points:
        c = p["criteria"]
        assert c["class"] == cls
        ratios = []
        for (h, ax), L in sorted(lim[cls].items()):
            r = p["levels"][ax]["peak_g"][h] / L          # the hand computation
            assert abs(c["ratio"][ax][h] - r) <= 1e-14 * r, (cname, name, h, ax, c["ratio"][ax][h], r)
            assert abs(c["limit"][ax][h] - L * 9.80665) <= 1e-15 * L * 9.80665
            rs = si["configurations"][cname]["seats" if cls != "station" else "stations"][name]["criteria"]["ratio"][ax][h]
            assert abs(rs - r) <= 1e-14 * r, (cname, name, "m/s^2", rs, r)
            hr = hrows[(cname, name, str(h + 1), ax)]
            assert float(hr["ratio"]) == c["ratio"][ax][h] and float(hr["limit_m_s2"]) == c["limit"][ax][h]
            ratios.append((r, ax, h))
        for ax in c["ratio"]:
            for h in range(2):
                if (h, ax) not in lim[cls]:
                    assert c["ratio"][ax][h] is None and c["limit"][ax][h] is None, (name, ax, h)
                    assert hrows[(cname, name, str(h + 1), ax)]["ratio"] == ""
        ei = math.sqrt(sum(r * r for r, _, _ in ratios))
        assert abs(c["exceedance_index"] - ei) <= 1e-14 * ei, (cname, name, c["exceedance_index"], ei)
        w = max(ratios)
        assert c["worst"]["axis"] == w[1] and c["worst"]["harmonic"] == w[2] + 1, (name, c["worst"], w)
        assert c["pass"] == all(r <= 1 for r, _, _ in ratios)
        row = rows[(cname, name)]
        assert float(row["exceedance_index"]) == c["exceedance_index"] and float(row["worst_ratio"]) == c["worst"]["ratio"]
        assert row["pass"] == str(int(c["pass"])) and int(row["limits"]) == len(ratios) and row["class"] == cls
        n += 1
assert n == len(rows) == 4 * 11, (n, len(rows))
# both outcomes occur: the test can tell pass from fail
assert {r["pass"] for r in rows.values()} == {"0", "1"}
PY
python3 - "$T/g" <<'PY' || fail "report"
import csv, re, sys
html = open(sys.argv[1] + "/report.html").read()
sec = html[html.index("<h3>Criteria: test-g</h3>"):]
sec = sec[:sec.index("</table>")]
rows = {(r["configuration"], r["station"]): r for r in csv.DictReader(open(sys.argv[1] + "/criteria.csv"))}
body = re.findall(r"<tr><td>([^<]*)</td>\s*<td>([a-z]+)</td>(.*?)</tr>", sec, re.S)
assert len(body) == 11, len(body)
confs = ["baseline", "msa", "mva", "msa+mva"]
for name, cls, cells in body:
    verdicts = re.findall(r'<td class="(?:better|worse)">(pass|FAIL)</td>', cells)
    assert verdicts == ["pass" if rows[(c, name)]["pass"] == "1" else "FAIL" for c in confs], (name, verdicts)
PY
# the illustrative example file checks, and says what it is
"$R" check examples/criteria/illustrative-vibration-limits.yaml || fail "the example criteria"
grep -q 'ILLUSTRATIVE ONLY - NOT A STANDARD' examples/criteria/illustrative-vibration-limits.yaml || fail "label"
echo "criteria: ok"
