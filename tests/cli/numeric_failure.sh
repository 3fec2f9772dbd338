# Numerical failure is reported, never silent (docs/robustness.md): a run
# that cannot produce trustworthy numbers exits 1 with a message naming the
# frequency and what is singular, prints no number, and leaves a previous
# good result untouched.  Inputs: tests/cli/data/numeric/.
set -u
R=${RIDEQ:-build/rideq}
D=tests/cli/data/numeric
T=$(mktemp -d)
trap 'rm -rf "$T"' EXIT
fail() { echo "FAIL: $*"; exit 1; }

# a study whose only harmonic sits exactly on an undamped plant mode
"$R" check "$D/study.yaml" 2>"$T/err" || fail "the study itself is valid input: $(cat "$T/err")"
mkdir -p "$T/out"
printf '{"previous": "good"}\n' > "$T/out/results.json"
printf 'previous,good\n' > "$T/out/seats.csv"
"$R" run "$D/study.yaml" -o "$T/out" >"$T/stdout" 2>"$T/err"
st=$?
[ "$st" -eq 1 ] || fail "harmonic on a pole must exit 1, got $st: $(cat "$T/err")"
grep -q "study.yaml: error: .*singular at 5 Hz" "$T/err" || fail "message must name the frequency: $(cat "$T/err")"
grep -qi "pole" "$T/err" || fail "message must say it is a pole: $(cat "$T/err")"
[ "$(cat "$T/out/results.json")" = '{"previous": "good"}' ] || fail "previous results.json was changed"
[ "$(cat "$T/out/seats.csv")" = 'previous,good' ] || fail "previous seats.csv was changed"
[ "$(ls "$T/out" | sort | tr '\n' ' ')" = "results.json results.partial.json seats.csv " ] ||
  fail "files in the output directory: $(ls "$T/out")"
grep -Eqi '(^|[^a-z])(nan|inf)([^a-z]|$)' "$T/stdout" && fail "a non-finite number was printed"
grep -q "0 of 1 configurations evaluated: partial results in $T/out/results.partial.json" "$T/err" ||
  fail "the partial result must be named: $(cat "$T/err")"
# (--monolithic couples the seat into the plant's state space first, which
# moves the pole, so it rates this study; only the interface path needs the
# plant's receptance at 5 Hz on its own)

# one configuration of two fails (a device with an undamped mode at the
# harmonic): the other is kept in results.partial.json, marked incomplete,
# with the same numbers a study of that configuration alone gives
"$R" run "$D/partial.yaml" -o "$T/out" >"$T/stdout" 2>"$T/err"
st=$?
[ "$st" -eq 1 ] || fail "a failed configuration must exit 1, got $st: $(cat "$T/err")"
grep -q "partial.yaml: error: configuration 'undamped-absorber': 'tuned' has a pole at 5 Hz" "$T/err" ||
  fail "message must name the configuration, device and frequency: $(cat "$T/err")"
grep -q "1 of 2 configurations evaluated" "$T/err" || fail "count of evaluated configurations: $(cat "$T/err")"
[ "$(cat "$T/out/results.json")" = '{"previous": "good"}' ] || fail "previous results.json was changed by a partial run"
sed '/undamped-absorber:/,$d' "$D/partial.yaml" | sed "s|: \([a-z-]*\.yaml\)|: $PWD/$D/\1|" > "$T/alone.yaml"
"$R" run "$T/alone.yaml" -o "$T/alone" --no-report >/dev/null 2>"$T/err" || fail "baseline alone: $(cat "$T/err")"
# the baseline failing leaves vdv_rel undefined (null) for the others
sed 's/^baseline: baseline/baseline: undamped-absorber/' "$D/partial.yaml" | sed "s|: \([a-z-]*\.yaml\)|: $PWD/$D/\1|" \
  > "$T/nobase.yaml"
"$R" run "$T/nobase.yaml" -o "$T/nobase" >/dev/null 2>&1
[ $? -eq 1 ] || fail "a failed baseline must exit 1"
python3 - "$T/out/results.partial.json" "$T/alone/results.json" "$T/nobase/results.partial.json" <<'PY' || fail "partial results"
import json, sys
import jsonschema
schema = json.load(open("schemas/results.output.schema.json"))
part, alone, nobase = (json.load(open(p)) for p in sys.argv[1:])
for r in (part, alone, nobase):
    jsonschema.Draft202012Validator(schema).validate(r)
assert part["complete"] is False and "complete" not in alone
assert [f["configuration"] for f in part["failures"]] == ["undamped-absorber"]
assert list(part["configurations"]) == ["baseline"]
a, b = part["configurations"]["baseline"], alone["configurations"]["baseline"]
assert a == b, (a, b)            # bitwise the same numbers
assert nobase["configurations"]["baseline"]["seats"]["S1"]["vdv_rel"] is None
# a complete result must not claim to be partial, and a partial one must say why
bad = dict(part); del bad["failures"]
try:
    jsonschema.Draft202012Validator(schema).validate(bad)
    raise SystemExit("schema accepts a partial result without failures")
except jsonschema.ValidationError:
    pass
PY
# a later good run removes the stale partial result
"$R" run "$T/alone.yaml" -o "$T/out" --no-report >/dev/null 2>"$T/err" || fail "good run: $(cat "$T/err")"
[ ! -e "$T/out/results.partial.json" ] || fail "a stale results.partial.json survived a good run"

# a network driven at its undamped fixed-port mode
"$R" frf "$D/undamped.yaml" --drive base --freq 1,5 --json >"$T/stdout" 2>"$T/err"
st=$?
[ "$st" -eq 1 ] || fail "frf on an undamped mode must exit 1, got $st"
grep -q "singular at 5 Hz" "$T/err" || fail "frf message must name 5 Hz: $(cat "$T/err")"
grep -Eqi '(^|[^a-z])(nan|inf)([^a-z]|$)' "$T/stdout" && fail "frf printed a non-finite number"
# and just off it the numbers are finite
"$R" frf "$D/undamped.yaml" --drive base --freq 1,4.999 --json >"$T/stdout" 2>"$T/err" ||
  fail "frf next to the mode must succeed: $(cat "$T/err")"

# measured data so large that the metrics overflow
printf 'z\n1e300\n-1e300\n1e300\n-1e300\n' > "$T/big.csv"
"$R" iso rate "$T/big.csv" --fs 100 --json >"$T/stdout" 2>"$T/err"
st=$?
[ "$st" -eq 1 ] || fail "overflowing metrics must exit 1, got $st"
grep -q "error: the values of column 'z' are too large" "$T/err" || fail "overflow message: $(cat "$T/err")"
[ -s "$T/stdout" ] && fail "a report was printed for overflowing data"
echo "numeric failure ok"
