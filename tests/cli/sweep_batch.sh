# `rideq batch`: several studies in parallel, a broken one reported without
# stopping the others (exit 1, the count printed), the same bytes whatever
# --jobs (a plain study, a small optimisation, a sweep), and a plain study's
# results equal to `rideq run`'s.
set -eu
R=${RIDEQ:-build/rideq}
T=$(mktemp -d)
trap 'rm -rf "$T"' EXIT
printf 'rideq: 1\nkind: study\nuse: %s/examples/helicopter/study.yaml\nparams: {m_msa: 99x}\n' "$PWD" > "$T/broken.yaml"
sed -e 's/steps: 121/steps: 11/' -e 's/max_evaluations: 150/max_evaluations: 12/' tests/cli/data/den-hartog/study.yaml \
  > tests/cli/data/den-hartog/batch-dh.yaml
trap 'rm -rf "$T" tests/cli/data/den-hartog/batch-dh.yaml' EXIT
cat > "$T/small-sweep.yaml" <<EOF
rideq: 1
kind: study
use: $PWD/examples/helicopter/study.yaml
sweep:
  list: {study.m_msa: [10, 20]}
EOF
set +e
"$R" batch examples/helicopter/study.yaml "$T/broken.yaml" tests/cli/data/den-hartog/batch-dh.yaml "$T/small-sweep.yaml" \
  -o "$T/j2" --jobs 2 > "$T/j2.out" 2> "$T/j2.err"
st=$?
set -e
[ "$st" -eq 1 ]
grep -q "1 of 4 studies failed" "$T/j2.out"
grep -q "broken.yaml:4:19: error: unexpected 'x' after a number" "$T/j2.err"
grep -q "FAILED $T/broken.yaml (bad input)" "$T/j2.err"
"$R" batch examples/helicopter/study.yaml tests/cli/data/den-hartog/batch-dh.yaml "$T/small-sweep.yaml" \
  -o "$T/j1" --jobs 1 --quiet
for f in study/results.json study/seats.csv batch-dh/optimize.json batch-dh/optimize-history.csv small-sweep/sweep.csv small-sweep/sweep.json; do
  cmp "$T/j1/$f" "$T/j2/$f"
done
[ ! -e "$T/j2/broken" ]
"$R" run examples/helicopter/study.yaml -o "$T/run" --json > /dev/null
python3 - "$T" <<'PY'
import json, sys
d = sys.argv[1]
a = json.load(open(f"{d}/j2/study/results.json"))["configurations"]
b = json.load(open(f"{d}/run/results.json"))["configurations"]
for c in b:
    for s in b[c]["seats"]:
        x, y = a[c]["seats"][s]["a_v"], b[c]["seats"][s]["a_v"]
        assert abs(x - y) <= 1e-6 * y, (c, s, x, y)   # BLAS threads change digits 8+ (see docs/cluster.md)
PY
echo "sweep batch ok"
