# rating: {purpose: health} (ISO 2631-1 Annex B) on the example helicopter:
# results carry the health guidance instead of comfort classes.  Checked
# against values computed here from the standard's text: the health
# k-factors (7.2.3: 1.4, 1.4, 1.0 against comfort's 1, 1, 1 for a seat), the
# worst axis's k a_w, its VDV in closed form for a single harmonic
# (a_peak (3T/8)^(1/4)), the B.1 zone a_w T^(1/2) = const through 0.43 and
# 0.86 m/s^2 at 8 h, B.2 through 8.5 and 17 m/s^1.75, the position in each
# and the exposure at which each reaches its lower bound.
set -eu
R=${RIDEQ:-build/rideq}
T=$(mktemp -d)
trap 'rm -rf "$T"' EXIT
fail() { echo "FAIL: $*"; exit 1; }
mkdir -p "$T/examples"
cp -r examples/helicopter examples/seats examples/occupants examples/absorbers "$T/examples/"
H=$T/examples/helicopter
sed 's/^rating: {purpose: comfort, exposure: 3600,/rating: {purpose: health, exposure: 14400,/' "$H/study.yaml" > "$H/study-health.yaml"
grep -q 'purpose: health' "$H/study-health.yaml" || fail "sed"

"$R" run "$H/study.yaml" -o "$T/c" --no-report > /dev/null || fail "comfort run"
"$R" run "$H/study-health.yaml" -o "$T/h" --no-report > "$T/h.txt" || fail "health run"
grep -q 'health (ISO 2631-1 Annex B)' "$T/h.txt" || fail "table heading"
grep -q 'comfort (ISO' "$T/h.txt" && fail "comfort heading in a health run"
grep -q 'uncomfortable' "$T/h.txt" && fail "comfort classes in a health run"
python3 - "$T/c/results.json" "$T/h/results.json" <<'PY' || fail "Annex B values"
import json, math, sys
import jsonschema
c, h = (json.load(open(p)) for p in sys.argv[1:3])
jsonschema.validate(h, json.load(open("schemas/results.output.schema.json")))
T = 14400.0
assert h["rating"]["purpose"] == "health" and h["rating"]["exposure_s"] == T
ref = 8 * 3600.0
lo1, hi1 = 0.43 * math.sqrt(ref / T), 0.86 * math.sqrt(ref / T)   # Eq. B.1
lo2, hi2 = 8.5, 17.0                                              # Eq. B.2
def where(v, lo, hi):
    return "below" if v < lo else "above" if v > hi else "within"
seen = set()
for conf, ch in h["configurations"].items():
    for s, sh in ch["seats"].items():
        sc = c["configurations"][conf]["seats"][s]
        assert "comfort" not in sh and "comfort" in sc
        # k-factors: health 1.4 on x and y, 1.0 on z; comfort 1, 1, 1
        for ax, k in (("x", 1.4), ("y", 1.4), ("z", 1.0)):
            assert abs(sh["a_w"][ax] - k * sc["a_w"][ax]) <= 1e-14 * max(sc["a_v"], 1e-300), (conf, s, ax)
        aw = max(sh["a_w"].values())
        vdv = aw * math.sqrt(2) * (3 * T / 8) ** 0.25   # one harmonic: a_peak (3T/8)^(1/4)
        g = sh["health"]
        assert abs(g["a_w"] - aw) <= 1e-14 * aw
        assert abs(g["vdv"] - vdv) <= 1e-6 * vdv, (g["vdv"], vdv)
        assert abs(g["b1_lower"] - lo1) <= 1e-15 and abs(g["b1_upper"] - hi1) <= 1e-15
        assert g["b1"] == where(aw, lo1, hi1), (conf, s, aw)
        assert g["b2"] == where(vdv, lo2, hi2), (conf, s, vdv)
        assert abs(g["allowed_b1_s"] - ref * (0.43 / aw) ** 2) <= 1e-12 * g["allowed_b1_s"]
        assert abs(g["allowed_b2_s"] - T * (8.5 / vdv) ** 4) <= 1e-5 * g["allowed_b2_s"]
        assert g["outside_range"] is False
        seen.add(g["b1"])
# the example's baseline puts some seats in the zone and the devices others below it
assert seen >= {"below", "within"}, seen
PY
echo "paper_health: ok"
