# The active-vibration-control example (examples/helicopter/study-avc.yaml,
# issue 23): its measured table regenerates from the network byte for byte
# (msa-table.sh) and reproduces the network device (1e-10 at every seat,
# at the nominal speed and over the band); harmonic optimal control never
# rates a seat worse than the baseline on the axis its accelerometers weight
# (z), and its forces and seats agree between the interface and the
# monolithic path (1e-9).
set -eu
PATH=/usr/bin:$PATH
R=${RIDEQ:-build/rideq}
H=examples/helicopter
T=$(mktemp -d)
trap 'rm -rf "$T"' EXIT
fail() { echo "FAIL: $*"; exit 1; }
export OPENBLAS_NUM_THREADS=1
sh "$H/msa-table.sh" "$R" >"$T/table.csv" || fail "msa-table.sh"
cmp -s "$T/table.csv" "$H/msa-table.csv" || { diff "$T/table.csv" "$H/msa-table.csv" | head; fail "msa-table.csv is not what msa-table.sh makes"; }
"$R" run "$H/study-avc.yaml" --json -o "$T/i" >"$T/i.json" 2>"$T/i.err" || { cat "$T/i.err"; fail "run"; }
"$R" run "$H/study-avc.yaml" --json --no-report --monolithic -o "$T/m" >"$T/m.json" 2>/dev/null || fail "run --monolithic"
grep -q 'avc+msa' "$T/i/report.html" || fail "the report names the avc configurations"
python3 - "$T" <<'PY'
import json, sys
d = sys.argv[1]
ri, rm = (json.load(open(f"{d}/{p}.json")) for p in "im")
ci, cm = ri["configurations"], rm["configurations"]
def acc(c):
    return [complex(p, q) for s, x in sorted(c["seats"].items()) for ax in "xyz"
            for p, q in zip(x["acceleration"][ax]["re"], x["acceleration"][ax]["im"])]
def diff(a, b):
    return max(abs(x - y) for x, y in zip(a, b)) / max(abs(x) for x in a)
e = diff(acc(ci["msa"]), acc(ci["msa_measured"]))
eb = diff(ci["msa"]["band"]["pi"], ci["msa_measured"]["band"]["pi"])
print(f"measured table = network: {e:.2e} (band PI {eb:.2e})")
assert e < 1e-10 and eb < 1e-10
for c in ("avc", "avc+msa"):
    e = diff(acc(ci[c]), acc(cm[c]))
    fi = [complex(p, q) for f in ci[c]["active"]["forces"] for p, q in zip(f["re"], f["im"])]
    fm = [complex(p, q) for f in cm[c]["active"]["forces"] for p, q in zip(f["re"], f["im"])]
    ef = diff(fi, fm)
    print(f"{c}: interface vs monolithic, seats {e:.2e}, forces {ef:.2e}")
    assert e < 1e-9 and ef < 1e-9 and len(fi) == 4
    ref = "baseline" if c == "avc" else "msa"
    for s, x in ci[c]["seats"].items():
        assert x["a_w"]["z"] <= ci[ref]["seats"][s]["a_w"]["z"], (c, s)
    print(f"{c}: PI {ci[c]['pi']:.4g} against {ref} {ci[ref]['pi']:.4g} m/s^2; a_w,z never above {ref}'s")
PY
echo "active example: ok"
