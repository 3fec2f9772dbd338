# Harmonic optimal control together with contact points (issues 23 and 16):
# the example AVC study on the seat map with backrests, feet, pedals and
# grips. The contact points read plant outputs outside the interface (the
# hidden stations), so the actuator forces must reach them directly; the
# interface path must agree with the monolithic one (which solves every
# state together) at every contact point to 1e-9.
set -eu
PATH=/usr/bin:$PATH
R=${RIDEQ:-build/rideq}
H=examples/helicopter
T=$(mktemp -d)
S=$H/.active-contacts-$$.yaml
trap 'rm -rf "$T" "$S"' EXIT
fail() { echo "FAIL: $*"; exit 1; }
export OPENBLAS_NUM_THREADS=1
grep -q '^seatmap: seats.yaml$' "$H/study-avc.yaml" || fail "study-avc.yaml no longer names seats.yaml"
sed 's/^seatmap: seats.yaml$/seatmap: seats-contacts.yaml/' "$H/study-avc.yaml" >"$S"
"$R" run "$S" --no-report -o "$T/i" >/dev/null 2>"$T/i.err" || { cat "$T/i.err"; fail "run"; }
"$R" run "$S" --no-report --monolithic -o "$T/m" >/dev/null 2>"$T/m.err" || { cat "$T/m.err"; fail "run --monolithic"; }
python3 - "$T" <<'PY'
import csv, sys
d = sys.argv[1]
a, b = (list(csv.DictReader(open(f"{d}/{p}/contacts.csv"))) for p in "im")
assert len(a) == len(b) and len(a) > 0, (len(a), len(b))
confs = {r["configuration"] for r in a}
assert "avc" in confs and "avc+msa" in confs, confs
worst, n = 0.0, 0
for ra, rb in zip(a, b):
    assert (ra["configuration"], ra["seat"], ra["point"]) == (rb["configuration"], rb["seat"], rb["point"])
    for k in ("a_w_x", "a_w_y", "a_w_z", "value"):
        if ra[k] in ("", "null"):
            assert rb[k] == ra[k], (k, ra, rb)
            continue
        x, y = float(ra[k]), float(rb[k])
        worst = max(worst, abs(x - y) / max(abs(x), abs(y), 1e-300))
        n += 1
print(f"{n} contact values, interface vs monolithic: worst relative difference {worst:.2e}")
assert n > 100 and worst < 1e-9, worst
PY
