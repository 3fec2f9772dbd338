# Stations (issue 16): plant outputs rated without an occupant.  On the
# example helicopter with a cockpit-floor station (node CKPT1) and an
# instrument-panel station (n1, x and z only): the floor station's x and y
# are the CKPT1 seat's floor accelerations (the same plant outputs) bit for
# bit, the interface path agrees with the monolithic one (a second method)
# to 1e-9, the levels are the polar form of the acceleration, harmonics.csv
# has the stations' rated axes only, and results.json validates.
set -eu
R=${RIDEQ:-build/rideq}
T=$(mktemp -d)
trap 'rm -rf "$T"' EXIT
fail() { echo "FAIL: $*"; exit 1; }
mkdir -p "$T/examples"
cp -r examples/helicopter examples/seats examples/occupants examples/absorbers "$T/examples/"
H=$T/examples/helicopter
cat >> "$H/study.yaml" <<'YAML'
stations:
  - {name: cockpit_floor, node: CKPT1}
  - {name: panel, channels: {z: n1.z, x: n1.x}}
YAML
"$R" run "$H/study.yaml" -o "$T/i" --no-report > /dev/null || fail "run"
"$R" run "$H/study.yaml" -o "$T/m" --no-report --monolithic > /dev/null || fail "run --monolithic"
python3 - "$T" schemas/results.output.schema.json <<'PY' || fail "stations"
import csv, json, math, sys
t = sys.argv[1]
d = json.load(open(t + "/i/results.json"))
m = json.load(open(t + "/m/results.json"))
import jsonschema
jsonschema.validate(d, json.load(open(sys.argv[2])))
assert d["stations"] == [{"name": "cockpit_floor", "channels": {"x": "CKPT1.x", "y": "CKPT1.y", "z": "CKPT1.z"}},
                         {"name": "panel", "channels": {"x": "n1.x", "z": "n1.z"}}], d["stations"]
nh = len(d["harmonics_hz"])
for cname, conf in d["configurations"].items():
    st = conf["stations"]
    assert sorted(st) == ["cockpit_floor", "panel"]
    assert sorted(st["panel"]["acceleration"]) == ["x", "z"] and sorted(st["panel"]["levels"]) == ["x", "z"]
    for ax in "xy":
        assert st["cockpit_floor"]["acceleration"][ax] == conf["seats"]["CKPT1"]["acceleration"][ax], (cname, ax)
    for name, s in st.items():
        for ax, acc in s["acceleration"].items():
            mo = m["configurations"][cname]["stations"][name]["acceleration"][ax]
            for h in range(nh):
                a, b = complex(acc["re"][h], acc["im"][h]), complex(mo["re"][h], mo["im"][h])
                assert abs(a) > 1e-6, (cname, name, ax, a)
                assert abs(a - b) <= 1e-9 * abs(a), (cname, name, ax, a, b)
                lv = s["levels"][ax]
                assert abs(lv["peak"][h] - abs(a)) <= 1e-15 * abs(a)
                assert abs(lv["peak_g"][h] - abs(a) / 9.80665) <= 1e-15 * abs(a) / 9.80665
                ph = math.degrees(math.atan2(a.imag, a.real))
                assert abs(lv["phase_deg"][h] - ph) <= 1e-15 * max(abs(ph), 1.0)
rows = [r for r in csv.DictReader(open(t + "/i/harmonics.csv")) if r["role"] == "station"]
assert len(rows) == len(d["configurations"]) * nh * (3 + 2), len(rows)
for r in rows:
    lv = d["configurations"][r["configuration"]]["stations"][r["station"]]["levels"][r["axis"]]
    h = int(r["harmonic"]) - 1
    assert (float(r["peak_m_s2"]), float(r["peak_g"]), float(r["phase_deg"])) == \
        (lv["peak"][h], lv["peak_g"][h], lv["phase_deg"][h]), r
PY
# the report's table has the stations' rows, a dash for an axis not rated
"$R" run "$H/study.yaml" -o "$T/r" > /dev/null || fail "run with the report"
python3 - "$T/r/report.html" <<'PY' || fail "report"
import re, sys
html = open(sys.argv[1]).read()
sec = html[html.index('id="levels"'):]
sec = sec[:sec.index("</table>")]
assert "<th>seat / station</th>" in sec
row = re.search(r"<tr><td>panel</td>(.*?)</tr>", sec, re.S).group(1)
cells = re.findall(r'<td class="n">([^<]*)</td>', row)
assert len(cells) == 12 and cells[1::3] == ["\u2013"] * 4, cells
PY
echo "stations: ok"
