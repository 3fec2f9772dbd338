# The example population (Wan-Schimmels parameters about their values,
# +-15 %): 40 seeded samples drawn per seat, percentiles of a_v per seat and
# of PI per configuration, reproducible from the seed.
set -eu
R=${RIDEQ:-build/rideq}
T=$(mktemp -d)
trap 'rm -rf "$T"' EXIT
"$R" sweep examples/helicopter/population.yaml -o "$T/p" --jobs 2 > /dev/null
python3 - "$T" <<'PY'
import csv, json, sys
d = sys.argv[1]
man = json.load(open(f"{d}/p/manifest.json"))
assert man["kind"] == "population" and len(man["points"]) == 40
assert len(man["parameters"]) == 140, len(man["parameters"])   # 10 seats x 14 parameters
nominal = {"m1": 36.0, "k_c": 37700.0, "c31": 909.09}   # k_c: the cushion under the body (examples/occupants/wan-schimmels-on-cushion.yaml)
vals = {}
for i, p in enumerate(man["parameters"]):
    vals.setdefault(p.split(".")[-1], []).extend(pt["values"][i] for pt in man["points"])
for name, v in nominal.items():
    x = vals[name]
    assert all(0.85 * v <= y <= 1.15 * v for y in x), name         # truncation
    mean = sum(x) / len(x)
    sd = (sum((y - mean) ** 2 for y in x) / (len(x) - 1)) ** 0.5
    assert abs(mean / v - 1) < 0.02 and 0.04 < sd / v < 0.09, (name, mean, sd)
pop = json.load(open(f"{d}/p/population.json"))
assert pop["samples"] == 40 and pop["ok"] == 40 and pop["percentiles"] == [5, 50, 95]
rows = list(csv.DictReader(open(f"{d}/p/population.csv")))
assert len(rows) == 4 * 11
for r in rows:
    assert float(r["p5"]) <= float(r["p50"]) <= float(r["p95"]), r
    assert int(r["samples"]) == 40
msa, base = pop["configurations"]["msa"], pop["configurations"]["baseline"]
assert msa["pi"]["p95"] < base["pi"]["p5"]    # the absorbers help whoever sits there
print("population: baseline PI p5/p50/p95", base["pi"]["p5"], base["pi"]["p50"], base["pi"]["p95"])
PY
"$R" sweep examples/helicopter/population.yaml -o "$T/q" --jobs 1 > /dev/null
cmp "$T/p/manifest.json" "$T/q/manifest.json"
cmp "$T/p/population.csv" "$T/q/population.csv"
echo "sweep population ok"
