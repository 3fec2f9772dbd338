# The overall rating (paper Eq. 14-16) of the example helicopter from the
# command line: --overall and evaluate: {overall: true}; results.json rows
# (binomial counts, single-valued n_p = 0 and N_s rows), overall.csv, the
# printed seat sets; every reported extreme re-checked by
# `rideq run --occupied`; the same bytes with 1 and 2 threads; quiet when
# stderr is not a terminal, progress when it is; the search says it is not
# exhaustive; bad option values.
set -eu
R=${RIDEQ:-build/rideq}
T=$(mktemp -d)
trap 'rm -rf "$T"' EXIT
fail() { echo "FAIL: $*"; exit 1; }
mkdir -p "$T/examples"
cp -r examples/helicopter examples/seats examples/occupants examples/absorbers "$T/examples/"
H=$T/examples/helicopter

"$R" run "$H/study.yaml" --overall --threads 1 -o "$T/a" > "$T/a.txt" 2> "$T/a.err" || fail "run --overall"
[ -s "$T/a.err" ] && { cat "$T/a.err"; fail "stderr not quiet off a terminal"; }
grep -q '^overall rating (paper Eq. 14-16)' "$T/a.txt" || fail "summary heading"
grep -q 'every distribution solved (256 per configuration)' "$T/a.txt" || fail "summary says exhaustive"
[ "$(grep -c 'most comfortable:' "$T/a.txt")" -eq 28 ] || fail "most comfortable lines (4 x 7)"
[ "$(grep -c 'least comfortable:' "$T/a.txt")" -eq 28 ] || fail "least comfortable lines"
grep -q 'wrote .*/results.json, .*/seats.csv, .*/overall.csv' "$T/a.txt" || fail "wrote line"
[ "$(wc -l < "$T/a/overall.csv")" -eq 37 ] || fail "overall.csv: header + 4 x 9 rows"
head -1 "$T/a/overall.csv" | grep -qx 'configuration,n_p,distributions,total,exhaustive,pi_min,pi_max,pi_mean,pi_std,seats_min,seats_max' \
  || fail "overall.csv header"
ls "$T"/a | grep -q tmp && fail "temporary file left behind"

# the same bytes with two threads
"$R" run "$H/study.yaml" --overall --threads 2 -o "$T/b" > /dev/null 2>&1 || fail "run --threads 2"
cmp "$T/a/results.json" "$T/b/results.json" || fail "results.json depends on the thread count"
cmp "$T/a/overall.csv" "$T/b/overall.csv" || fail "overall.csv depends on the thread count"

# evaluate: {overall: true} in the study does the same
printf 'evaluate: {overall: true}\n' >> "$H/study.yaml"
"$R" run "$H/study.yaml" -o "$T/c" > /dev/null 2>&1 || fail "evaluate.overall"
cmp "$T/a/results.json" "$T/c/results.json" || fail "evaluate.overall differs from --overall"

python3 - "$T" > "$T/checks" <<'PY'
import json, math, sys
d = sys.argv[1]
r = json.load(open(d + "/a/results.json"))
ov, meth = r["overall"], r["overall_method"]
assert meth["method"] == "exhaustive" and meth["exhaustive"] is True, meth
assert meth["passenger_seats"] == 8 and meth["crew"] == 2 and meth["distributions"] == 4 * 256, meth
assert meth["max_drift"] < 1e-9, meth
assert list(ov) == ["baseline", "msa", "mva", "msa+mva"], list(ov)
for conf, rows in ov.items():
    assert [x["n_p"] for x in rows] == list(range(9))
    assert [x["distributions"] for x in rows] == [math.comb(8, n) for n in range(9)], conf
    for x in rows:
        assert set(x) >= {"n_p", "distributions", "pi_min", "pi_max", "seats_min", "seats_max", "pi_mean", "pi_std"}
        assert x["pi_min"] <= x["pi_mean"] <= x["pi_max"], x
        assert len(x["seats_min"]) == x["n_p"] == len(x["seats_max"]), x
    for x in (rows[0], rows[8]):
        assert x["pi_min"] == x["pi_max"] == x["pi_mean"] and x["pi_std"] == 0, x
    # the fully seated row is the individual run's PI (every seat occupied)
    assert abs(rows[8]["pi_min"] - r["configurations"][conf]["pi"]) <= 1e-9 * rows[8]["pi_min"]
# the extremes to re-check with --occupied (n_p = 1, 4, 7): one line per
# distinct seat set (the unit tests check every distribution)
sets = {}
for conf, rows in ov.items():
    for x in (rows[1], rows[4], rows[7]):
        for key, val in (("seats_min", x["pi_min"]), ("seats_max", x["pi_max"])):
            sets.setdefault(",".join(x[key]), []).append((conf, val))
for s, want in sets.items():
    print(s + " " + " ".join("%s=%r" % w for w in want))
PY
n=0
while read -r set want; do
  n=$((n + 1))
  "$R" run "$H/study.yaml" --occupied "CKPT1,CKPT2,$set" --json -o "$T/occ" > "$T/occ.json" 2>/dev/null || fail "--occupied $set"
  python3 - "$T/occ.json" $want <<'PY' || fail "--occupied $set does not give the overall rating's PI"
import json, sys
r = json.load(open(sys.argv[1]))
for w in sys.argv[2:]:
    conf, val = w.split("=")
    got = r["configurations"][conf]["pi"]
    assert abs(got - float(val)) <= 1e-9 * float(val), (conf, got, val)
PY
done < "$T/checks"
# (8 distinct sets with the paper's seat model; the bound only says the loop ran)
[ "$n" -ge 6 ] || fail "only $n seat sets re-checked"

# progress on a terminal (script(1) gives the command one)
if command -v script > /dev/null 2>&1; then
  script -qec "$R run $H/study.yaml --overall --threads 1 -o $T/d" /dev/null > "$T/tty.txt" 2>&1 || fail "run on a tty"
  grep -q 'overall rating: 1024 distributions in' "$T/tty.txt" || fail "no rate line on a terminal"
fi

# the search (not exhaustive) says so
"$R" run "$H/study.yaml" --overall=search --restarts 2 --samples 20 -o "$T/e" > "$T/e.txt" 2>&1 || fail "--overall=search"
grep -q 'NOT EXHAUSTIVE' "$T/e.txt" || fail "the search must say it is not exhaustive"
grep -q '"method": "local search"' "$T/e/results.json" || fail "results.json method"
grep -q '"exhaustive": false' "$T/e/results.json" || fail "results.json exhaustive false"

# bad values
st=0; "$R" run "$H/study.yaml" --overall=fast 2> "$T/err" || st=$?
[ "$st" -eq 2 ] || fail "--overall=fast must exit 2"
grep -q "rideq run: unknown --overall method 'fast' (one of auto, exhaustive, search)" "$T/err" || fail "--overall message"
st=0; "$R" run "$H/study.yaml" --overall --restarts x 2> "$T/err" || st=$?
[ "$st" -eq 2 ] || fail "--restarts x must exit 2"
grep -q "rideq: --restarts needs a count, got 'x'" "$T/err" || fail "--restarts message"
echo "overall example ok ($n seat sets re-checked)"
