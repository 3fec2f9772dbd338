# The example sweep (MSA tuning mass x tuning frequency): one row per point,
# sweep.json against the CSV, the best tuning at N_b/rev, a re-run that
# computes nothing (resume by content hash), an interrupted run (point files
# removed) that computes only what is missing and writes the same bytes, and
# a per-seat occupant override that changes its own seat most.
set -eu
R=${RIDEQ:-build/rideq}
T=$(mktemp -d)
trap 'rm -rf "$T"' EXIT
"$R" sweep examples/helicopter/sweep-msa.yaml -o "$T/a" --jobs 2 > "$T/a.out"
grep -q "45 of 45 points (45 computed, 0 reused, 0 failed)" "$T/a.out"
[ "$(wc -l < "$T/a/sweep.csv")" -eq 46 ]
[ "$(ls "$T/a/points" | wc -l)" -eq 45 ]
cp "$T/a/sweep.csv" "$T/a/sweep.json" "$T"
"$R" sweep examples/helicopter/sweep-msa.yaml -o "$T/a" > "$T/b.out"
grep -q "(0 computed, 45 reused, 0 failed)" "$T/b.out"
cmp "$T/sweep.csv" "$T/a/sweep.csv"
cmp "$T/sweep.json" "$T/a/sweep.json"
ls "$T/a/points" | head -7 | while read -r f; do rm "$T/a/points/$f"; done
"$R" sweep examples/helicopter/sweep-msa.yaml -o "$T/a" --jobs 1 > "$T/c.out"
grep -q "(7 computed, 38 reused, 0 failed)" "$T/c.out"
cmp "$T/sweep.csv" "$T/a/sweep.csv"
cmp "$T/sweep.json" "$T/a/sweep.json"
python3 - "$T" <<'PY'
import csv, json, sys
d = sys.argv[1]
rows = list(csv.DictReader(open(f"{d}/sweep.csv")))
doc = json.load(open(f"{d}/sweep.json"))
assert doc["complete"] and doc["points"] == 45 and doc["shape"] == [5, 9], doc["shape"]
assert doc["parameters"] == ["study.m_msa", "study.f_target"]
for r, j in zip(rows, doc["rows"]):
    assert r["status"] == "ok"
    assert [float(r[p]) for p in doc["parameters"]] == j["values"]
    assert [float(r[c]) for c in doc["columns"]] == j["results"]
# the grid: m_msa slowest, f_target fastest, end points exact
assert float(rows[0]["study.f_target"]) == 23.75 and float(rows[8]["study.f_target"]) == 25.75
assert float(rows[9]["study.m_msa"]) == 10
best = min(rows, key=lambda r: float(r["msa:a_v.max"]))
assert abs(float(best["study.f_target"]) - 24.75) < 0.3, best
tuned = [r for r in rows if float(r["study.f_target"]) == 24.75]
assert all(float(r["msa:vdv_rel.max"]) < 1 for r in tuned)
print("best tuning", best["study.m_msa"], "kg", best["study.f_target"], "Hz", best["msa:a_v.max"])
PY
# a per-seat occupant override and a field override
cat > "$T/seat.yaml" <<EOF
rideq: 1
kind: study
use: $PWD/examples/helicopter/study.yaml
sweep:
  list:
    seat.CBN2L.occupant.k_c: [37700, 150000]   # the cushion under the body (at N_b/rev the body mass behind it barely loads the pan)
    plant.damping.modal: [0.02, 0.02]
  results: ["baseline:a_v.CBN2L", "baseline:a_v.CBN2R", "baseline:a_v.CBN3L"]
EOF
"$R" sweep "$T/seat.yaml" -o "$T/seat" > /dev/null
"$R" run examples/helicopter/study.yaml -o "$T/run" --json > "$T/run.json"
python3 - "$T" <<'PY'
import csv, json, sys
d = sys.argv[1]
r0, r1 = list(csv.DictReader(open(f"{d}/seat/sweep.csv")))
run = json.load(open(f"{d}/run.json"))["configurations"]["baseline"]["seats"]
for s in ("CBN2L", "CBN2R", "CBN3L"):   # the nominal point is rideq run's
    assert abs(float(r0["baseline:a_v." + s]) - run[s]["a_v"]) <= 1e-6 * run[s]["a_v"], s
ch = {s: abs(float(r1["baseline:a_v." + s]) / float(r0["baseline:a_v." + s]) - 1) for s in ("CBN2L", "CBN2R", "CBN3L")}
assert ch["CBN2L"] > 0.03 and ch["CBN2L"] > 10 * max(ch["CBN2R"], ch["CBN3L"]), ch
print("seat override: relative change", ch)
PY
echo "sweep grid ok"
