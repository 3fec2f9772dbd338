# Contact points and seat transmissibility (issue 16).  On the example
# helicopter with contact points on every seat (backrest rigid on the seat
# surface, feet on the floor) and on CKPT1 the hands on a grip (node n1,
# also a station so that its acceleration is in results.json) and the feet
# on pedals (n1, z only), on CKPT2 the hands on a grip rigidly offset from
# node CKPT2 (its translations and rotations also stations):
# - the hands' a_hv equals sqrt(sum over axes |Wh(f)|^2 |a|^2 / 2) with Wh
#   computed here from ISO 5349-1's filter parameters (f1 = 10^0.8, f2 =
#   10^3.1, f3 = f4 = 100/(2 pi) Hz, Q4 = 0.64), to 1e-12; at the offset
#   grip with a = a_N + alpha x r from the node's stations, to 1e-10;
# - the backrest uses Wc, Wd, Wd with k 0.8, 0.5, 0.4 and the feet Wk with
#   0.25, 0.25, 0.4 (ISO 2631-1 Table 1; weightings from Annex A's
#   parameters, computed here), to 1e-12;
# - the overall vibration total value is the root-sum-square of the seat,
#   backrest and feet values (ISO 2631-1 8.2.3), hands excluded;
# - the monolithic path agrees to 1e-9; rating: {pi: total} gives the PI of
#   the totals; contacts.csv holds the same numbers;
# - SEAT (ISO 10326-1) of an empty rigid seat is 1 (both paths), and of the
#   empty paper seat (pan on k, c) |(k + j w c) / (k - m w^2 + j w c)| to
#   1e-12 (one harmonic: the weighting cancels), x and y 1.
set -eu
R=${RIDEQ:-build/rideq}
T=$(mktemp -d)
trap 'rm -rf "$T"' EXIT
fail() { echo "FAIL: $*"; exit 1; }
mkdir -p "$T/examples"
cp -r examples/helicopter examples/seats examples/occupants examples/absorbers "$T/examples/"
H=$T/examples/helicopter
cat >> "$H/seats.yaml" <<'YAML'
contacts:
  backrest: {from: surface}
  feet: {from: floor}
YAML
/usr/bin/python3 - "$H/seats.yaml" <<'PY'
import sys
p = sys.argv[1]
s = open(p).read()
s = s.replace("{name: CKPT1, role: crew, floor: CKPT1, at: [1.5, 0.55]}",
              "{name: CKPT1, role: crew, floor: CKPT1, at: [1.5, 0.55], "
              "contacts: {hands: {node: n1}, feet: {channels: {z: n1.z}}}}")
s = s.replace("{name: CKPT2, role: crew, floor: CKPT2, at: [1.5, -0.55]}",
              "{name: CKPT2, role: crew, floor: CKPT2, at: [1.5, -0.55], "
              "contacts: {hands: {node: CKPT2, offset: [-0.35, 0.1, 0.65]}}}")
open(p, "w").write(s)
PY
cat >> "$H/study.yaml" <<'YAML'
stations:
  - {name: grip, node: n1}
  - {name: floor1, node: CKPT1}
  - {name: n2t, node: CKPT2}
  - {name: n2r, channels: {x: CKPT2.rx, y: CKPT2.ry, z: CKPT2.rz}}
YAML
"$R" run "$H/study.yaml" -o "$T/i" --no-report > /dev/null || fail "run"
"$R" run "$H/study.yaml" -o "$T/m" --no-report --monolithic > /dev/null || fail "run --monolithic"
sed 's/^rating: {purpose: comfort, exposure: 3600, rotor_speed: nominal}/rating: {purpose: comfort, exposure: 3600, rotor_speed: nominal, pi: total}/' \
    "$H/study.yaml" > "$H/study-total.yaml"
grep -q 'pi: total' "$H/study-total.yaml" || fail "pi: total not set"
"$R" run "$H/study-total.yaml" -o "$T/t" --no-report > /dev/null || fail "run pi: total"
python3 - "$T" schemas/results.output.schema.json <<'PY' || fail "contacts"
import cmath, csv, json, math, sys
t = sys.argv[1]
d = json.load(open(t + "/i/results.json"))
m = json.load(open(t + "/m/results.json"))
tot = json.load(open(t + "/t/results.json"))
import jsonschema
jsonschema.validate(d, json.load(open(sys.argv[2])))
inf = math.inf
# ISO 2631-1 Annex A / ISO 5349-1 Annex A filter parameters:
# f1 f2 f3 f4 Q4 f5 Q5 f6 Q6
P = {"Wk": (0.4, 100, 12.5, 12.5, 0.63, 2.37, 0.91, 3.35, 0.91),
     "Wd": (0.4, 100, 2.0, 2.0, 0.63, inf, 0, inf, 0),
     "Wc": (0.4, 100, 8.0, 8.0, 0.63, inf, 0, inf, 0),
     "Wh": (10 ** 0.8, 10 ** 3.1, 100 / (2 * math.pi), 100 / (2 * math.pi), 0.64, inf, 0, inf, 0)}
def W(name, f):
    f1, f2, f3, f4, Q4, f5, Q5, f6, Q6 = P[name]
    s = 2j * math.pi * f
    w1, w2, w3, w4 = (2 * math.pi * x for x in (f1, f2, f3, f4))
    q = 1 / math.sqrt(2)
    H = s * s / (s * s + w1 / q * s + w1 * w1) * w2 * w2 / (s * s + w2 / q * s + w2 * w2)
    H *= (1 + s / w3) / (1 + s / (Q4 * w4) + (s / w4) ** 2)
    if f5 != inf:
        w5, w6 = 2 * math.pi * f5, 2 * math.pi * f6
        H *= (s * s + w5 / Q5 * s + w5 * w5) / (s * s + w6 / Q6 * s + w6 * w6)
    return abs(H)
fh = d["harmonics_hz"]
assert len(fh) == 1
f = fh[0]
def acc(o, ax):
    return complex(o["acceleration"][ax]["re"][0], o["acceleration"][ax]["im"][0])
def close(a, b, tol, what):
    assert abs(a - b) <= tol * max(abs(b), 1e-300), (what, a, b, abs(a - b) / abs(b))
FACT = {"backrest": {"x": ("Wc", 0.8), "y": ("Wd", 0.5), "z": ("Wd", 0.4)},
        "feet": {"x": ("Wk", 0.25), "y": ("Wk", 0.25), "z": ("Wk", 0.4)},
        "hands": {a: ("Wh", 1.0) for a in "xyz"}}
worst = 0
for cname, conf in d["configurations"].items():
    for sname, s in conf["seats"].items():
        c = s["contacts"]
        assert sorted(c) == (["backrest", "feet", "hands"] if sname in ("CKPT1", "CKPT2") else ["backrest", "feet"]), \
            (sname, c)
        for point, cp in c.items():
            for ax, fk in cp["factors"].items():
                assert (fk["weighting"], fk["k"]) == FACT[point][ax], (point, ax, fk)
        # backrest rigid on the seat surface: the seat's accelerations
        bw = c["backrest"]["a_w"]
        for ax in "xyz":
            wn, k = FACT["backrest"][ax]
            close(bw[ax], k * W(wn, f) * abs(acc(s, ax)) / math.sqrt(2), 1e-12, (cname, sname, "backrest", ax))
        close(c["backrest"]["a_v"], math.sqrt(sum(v * v for v in bw.values())), 1e-15, "backrest a_v")
        # feet: on the floor (x, y the seat's floor outputs, z the floor
        # station's, a second path) or, for CKPT1, on the pedals (n1.z)
        fw = c["feet"]["a_w"]
        if sname == "CKPT1":
            assert sorted(fw) == ["z"] and c["feet"]["channels"] == {"z": "n1.z"}
            g = conf["stations"]["grip"]
            close(fw["z"], 0.4 * W("Wk", f) * abs(acc(g, "z")) / math.sqrt(2), 1e-12, "pedals")
            # a contact point's levels: the polar form of its acceleration (here the station's, the same outputs)
            assert sorted(c["feet"]["levels"]) == ["z"]
            assert abs(c["feet"]["levels"]["z"]["peak"][0] - abs(acc(g, "z"))) <= 1e-12 * abs(acc(g, "z"))
            for ax in "xyz":
                lv = c["hands"]["levels"][ax]
                close(lv["peak"][0], abs(acc(g, ax)), 1e-12, ("hands level", ax))
                close(lv["peak_g"][0], abs(acc(g, ax)) / 9.80665, 1e-12, ("hands level g", ax))
            # hands on the grip: a_hv = sqrt(sum |Wh|^2 |a|^2 / 2)
            h = c["hands"]
            assert h["from"] == "plant" and h["channels"] == {"x": "n1.x", "y": "n1.y", "z": "n1.z"}
            ref = math.sqrt(sum(W("Wh", f) ** 2 * abs(acc(g, ax)) ** 2 / 2 for ax in "xyz"))
            close(h["a_hv"], ref, 1e-12, (cname, "a_hv"))
            worst = max(worst, abs(h["a_hv"] - ref) / ref)
            for ax in "xyz":
                close(h["a_hw"][ax], W("Wh", f) * abs(acc(g, ax)) / math.sqrt(2), 1e-12, ("a_hw", ax))
        else:
            if sname == "CKPT2":
                # the grip offset r from CKPT2: a = a_N + alpha x r
                tN, rN, r = conf["stations"]["n2t"], conf["stations"]["n2r"], (-0.35, 0.1, 0.65)
                aN = [acc(tN, ax) for ax in "xyz"]
                al = [acc(rN, ax) for ax in "xyz"]
                ag = [aN[0] + al[1] * r[2] - al[2] * r[1], aN[1] + al[2] * r[0] - al[0] * r[2],
                      aN[2] + al[0] * r[1] - al[1] * r[0]]
                ref = math.sqrt(sum(W("Wh", f) ** 2 * abs(a) ** 2 / 2 for a in ag))
                close(c["hands"]["a_hv"], ref, 1e-10, (cname, "offset grip a_hv"))
                worst_off = max(globals().get("worst_off", 0), abs(c["hands"]["a_hv"] - ref) / ref)
                assert abs(c["hands"]["a_hv"] - math.sqrt(sum(W("Wh", f) ** 2 * abs(a) ** 2 / 2 for a in aN))) > 1e-6 * ref, \
                    "the offset changes nothing"
            for ax in "xyz":
                wn, k = FACT["feet"][ax]
                a = acc(s, ax) if ax != "z" else None
                if ax == "z":
                    continue
                close(fw[ax], k * W(wn, f) * abs(a) / math.sqrt(2), 1e-12, (cname, sname, "feet", ax))
        if sname == "CKPT1":
            fl = conf["stations"]["floor1"]
            # CKPT1's feet are on the pedals; its floor z is still the SEAT's floor
            close(s["seat_value"]["axes"]["z"] * W("Wk", f) * abs(acc(fl, "z")) / math.sqrt(2), s["a_w"]["z"], 1e-9,
                  "SEAT z against the floor station")
        close(s["a_v_total"], math.sqrt(s["a_v"] ** 2 + c["backrest"]["a_v"] ** 2 + c["feet"]["a_v"] ** 2), 1e-15,
              "a_v_total")
        # the monolithic path
        mc = m["configurations"][cname]["seats"][sname]["contacts"]
        for point in c:
            key = "a_hv" if point == "hands" else "a_v"
            close(mc[point][key], c[point][key], 1e-9, ("monolithic", cname, sname, point))
    # pi: total
    tc = tot["configurations"][cname]
    vals = [s["a_v_total"] for s in tc["seats"].values() if s["occupied"]]
    close(tc["pi"], math.sqrt(sum(v * v for v in vals)) / len(vals), 1e-15, "pi total")
    for sname, s in tc["seats"].items():
        assert s["a_v"] == conf["seats"][sname]["a_v"], "pi: total changed a seat's a_v"
# contacts.csv carries the same numbers
n = 0
for r in csv.DictReader(open(t + "/i/contacts.csv")):
    s = d["configurations"][r["configuration"]]["seats"][r["seat"]]
    if r["point"] == "seat":
        assert float(r["value"]) == s["a_v"] and float(r["seat_overall"]) == s["seat_value"]["overall"], r
    elif r["point"] == "total":
        assert float(r["value"]) == s["a_v_total"], r
    else:
        cp = s["contacts"][r["point"]]
        assert float(r["value"]) == cp["a_hv" if r["point"] == "hands" else "a_v"], r
    n += 1
assert n == len(d["configurations"]) * (10 * 4 + 2), n
print("a_hv against the closed form: %.3g, at the offset grip %.3g (relative)" % (worst, worst_off))
PY
grep -q '^contacts.csv ' "$T/i/.rideq-manifest" || fail "contacts.csv not in the manifest"

# SEAT: an empty rigid seat (a massless pan on a spring: it follows the
# floor exactly) is 1 on every axis, on both paths
cat > "$T/examples/seats/rigid-seat.yaml" <<'YAML'
rideq: 1
kind: network
name: rigid-seat
doc: an empty rigid seat, a massless pan on a spring to the floor
axis: z
ports: [floor]
nodes:
  pan: {}
elements:
  - {spring: [floor, pan], k: 1.0e5}
outputs:
  pan: {node: pan, quantity: acceleration}
YAML
cat > "$H/seats-rigid.yaml" <<'YAML'
rideq: 1
kind: seatmap
name: rigid
seat: {use: ../seats/rigid-seat.yaml, floor: floor}
rating: {node: pan, posture: seated, location: seat, axes: [x, y, z]}
seats:
  - {name: CKPT1, role: crew, floor: CKPT1}
  - {name: CBN1R, role: passenger, floor: CBN1R}
YAML
cat > "$H/seats-empty.yaml" <<'YAML'
rideq: 1
kind: seatmap
name: empty-paper-seats
seat: {use: ../seats/paper-seat-pan.yaml, floor: floor, surface: pan}
rating: {node: pan, posture: seated, location: seat, axes: [x, y, z]}
seats:
  - {name: CKPT1, role: crew, floor: CKPT1}
  - {name: CBN2L, role: passenger, floor: CBN2L}
YAML
for k in rigid empty; do
    sed -e "s/seatmap: seats.yaml/seatmap: seats-$k.yaml/" -e '/^stations:/,$d' "$H/study.yaml" > "$H/study-$k.yaml"
    "$R" run "$H/study-$k.yaml" -o "$T/$k" --no-report > /dev/null || fail "run $k"
    "$R" run "$H/study-$k.yaml" -o "$T/$k-m" --no-report --monolithic > /dev/null || fail "run $k --monolithic"
done
python3 - "$T" <<'PY' || fail "SEAT"
import json, math, sys
t = sys.argv[1]
for path in ("rigid", "rigid-m"):
    d = json.load(open(t + "/" + path + "/results.json"))
    for cname, conf in d["configurations"].items():
        for sname, s in conf["seats"].items():
            sv = s["seat_value"]
            for v in list(sv["axes"].values()) + [sv["overall"]]:
                assert abs(v - 1) <= 1e-12, (path, cname, sname, sv)
m, k, c = 13.5, 22600.0, 750.0   # examples/seats/paper-seat-pan.yaml
worst = 0
for path in ("empty", "empty-m"):
    d = json.load(open(t + "/" + path + "/results.json"))
    w = 2 * math.pi * d["harmonics_hz"][0]
    T = abs((k + 1j * w * c) / (k - m * w * w + 1j * w * c))
    for cname, conf in d["configurations"].items():
        for sname, s in conf["seats"].items():
            sv = s["seat_value"]
            assert sv["axes"]["x"] == 1 and sv["axes"]["y"] == 1, sv
            e = abs(sv["axes"]["z"] - T) / T
            worst = max(worst, e)
            assert e <= 1e-12, (path, cname, sname, sv["axes"]["z"], T)
print("SEAT of the SDOF seat against the closed form: %.3g (relative)" % worst)
PY
echo "ok"
