# The overall rating says which method it uses and what it will cost before
# it starts, and refuses a run over its budget (issue: "auto in the overall
# rating chooses a method it can finish and says which, with an estimate,
# before it starts"; docs/overall.md).
#  - a cabin of 2000 passenger seats (the large-cabin study, its 24 floor
#    points each carrying many seats) in auto mode: the search is chosen and
#    said, with its estimate, then refused over the default budget (exit 2,
#    within a bounded time, no result file) - it once ran without end;
#  - the estimate's distribution count against the count the run reports:
#    exact for the exhaustive walk (4 x 2^8 for the example), within 25 %
#    for the search of a 40-seat cabin (its descents' step count is an
#    expectation, docs/overall.md);
#  - --overall-budget 0 lifts the limit; bad values are usage errors.
set -eu
R=${RIDEQ:-build/rideq}
T=$(mktemp -d)
trap 'rm -rf "$T"' EXIT
fail() { echo "FAIL: $*"; exit 1; }
export OPENBLAS_NUM_THREADS=1
EX=$(pwd)/examples/large-cabin

# cabin N DIR: the large-cabin study with 2 crew and N passenger seats
cabin() {
  mkdir -p "$2"
  sed -e "s#use: \.\./#use: $EX/../#" -e '/^seats:/q' "$EX/seats.yaml" > "$2/seats.yaml"
  grep 'role: crew' "$EX/seats.yaml" >> "$2/seats.yaml"
  python3 - "$1" "$EX/seats.yaml" >> "$2/seats.yaml" <<'PY'
import re, sys
n, path = int(sys.argv[1]), sys.argv[2]
floors = [m.group(1) for m in re.finditer(r"role: passenger, floor: (\w+)", open(path).read())]
for i in range(n):
    print("  - {name: P%d, role: passenger, floor: %s, at: [%.1f, 0.5]}" % (i, floors[i % len(floors)], 3 + i / 4))
PY
  sed -e "s#^plant: plant.yaml#plant: $EX/plant.yaml#" -e "s#^loads: loads.yaml#loads: $EX/loads.yaml#" \
      -e "s#use: \.\./#use: $EX/../#g" "$EX/study.yaml" > "$2/study.yaml"
}

# 2000 passenger seats, auto: chosen, said, refused
cabin 2000 "$T/big"
st=0
timeout 300 "$R" run "$T/big/study.yaml" --no-report -o "$T/big/out" > "$T/big.out" 2> "$T/big.err" || st=$?
cat "$T/big.err"
[ "$st" -eq 2 ] || fail "2000 seats: exit $st, expected 2 (refused over the budget)"
head -1 "$T/big.err" | grep -q '^overall rating: search, not exhaustive (auto: 2000 passenger seats, more than 30), 4 configurations: .* distributions, about .* on [0-9]* thread' \
  || fail "2000 seats: the method and its estimate are not said first"
grep -q 'error: the overall rating of 2000 passenger seats by the search would take about .*, over the budget of 60 min; raise the budget or lower the search' "$T/big.err" \
  || fail "2000 seats: the refusal"
[ -e "$T/big/out/results.json" ] && fail "2000 seats: results written after a refusal"

# the exhaustive count is exact: refuse with a budget nothing meets
mkdir -p "$T/examples"
cp -r examples/helicopter examples/seats examples/occupants examples/absorbers "$T/examples/"
st=0
"$R" run "$T/examples/helicopter/study.yaml" --overall --overall-budget 1e-12 --no-report -o "$T/ex" 2> "$T/ex.err" > /dev/null || st=$?
[ "$st" -eq 2 ] || fail "tiny budget: exit $st"
npass=$(grep -c 'role: passenger' examples/helicopter/seats.yaml)
want=$(python3 -c "print('%.3g' % (4 * 2 ** $npass))")
grep -q "by the exhaustive enumeration would take about .* ($want distributions, 4 configurations" "$T/ex.err" \
  || { cat "$T/ex.err"; fail "exhaustive estimate: expected $want distributions"; }
grep -q 'raise the budget or use the search' "$T/ex.err" || fail "exhaustive refusal: what to do"

# the search's expected count against the run's own count (40 seats)
cabin 40 "$T/mid"
st=0
"$R" run "$T/mid/study.yaml" --overall=search --restarts 2 --samples 32 --overall-budget 1e-12 --no-report \
  -o "$T/mid/out" 2> "$T/mid.err" > /dev/null || st=$?
[ "$st" -eq 2 ] || fail "40 seats, tiny budget: exit $st"
est=$(sed -n 's/.*would take about .* (\([0-9.e+]*\) distributions.*/\1/p' "$T/mid.err")
[ -n "$est" ] || { cat "$T/mid.err"; fail "40 seats: no estimate"; }
"$R" run "$T/mid/study.yaml" --overall=search --restarts 2 --samples 32 --overall-budget 0 --no-report --json \
  -o "$T/mid/out" > "$T/mid.json" 2> "$T/mid.err2" || { cat "$T/mid.err2"; fail "40 seats, budget 0"; }
python3 - "$T/mid.json" "$est" <<'PY' || fail "40 seats: estimated distributions"
import json, sys
d = json.load(open(sys.argv[1]))
est = float(sys.argv[2])
got = sum(r["distributions"] for rows in d["overall"].values() for r in rows)
print("distributions: estimated %.4g, evaluated %d (ratio %.3f)" % (est, got, est / got))
sys.exit(0 if 0.75 <= est / got <= 1.25 else 1)
PY

# bad values
for v in -1 abc nan 1e13; do
  st=0
  "$R" run "$T/examples/helicopter/study.yaml" --overall --overall-budget "$v" -o "$T/x" 2> "$T/bad.err" > /dev/null || st=$?
  [ "$st" -eq 2 ] || fail "--overall-budget $v: exit $st"
  grep -q -- "--overall-budget needs seconds (0: no limit), got '$v'" "$T/bad.err" || { cat "$T/bad.err"; fail "--overall-budget $v: message"; }
done
echo "overall_budget: ok"
