# rideq iso rate on generated CSV files: closed forms, purposes, schema,
# positioned errors (file:line:col) and usage errors (exit 2).
set -u
R=${RIDEQ:-build/rideq}
T=$(mktemp -d)
trap 'rm -rf "$T"' EXIT
fail() { echo "FAIL: $*"; exit 1; }

# 60 s at 1 kHz: x 0.1 sin(2 pi 5 t), y 0.05 sin(2 pi 10 t), z 9.81 + 0.5 sin(2 pi 4 t)
awk 'BEGIN { pi = atan2(0, -1); print "t,x,y,z";
  for (i = 0; i < 60000; i++) { t = i / 1000;
    printf "%.3f,%.17g,%.17g,%.17g\n", t, 0.1 * sin(2*pi*5*t), 0.05 * sin(2*pi*10*t), 9.81 + 0.5 * sin(2*pi*4*t) } }' \
  > "$T/tone.csv"

"$R" iso rate "$T/tone.csv" --json --settle 20 --exposure 2h > "$T/r.json" 2> "$T/e" || { cat "$T/e"; fail "rate"; }
"$R" iso weights --weighting Wk --freq 4 --digital --fs 1000 --csv 2>/dev/null | sed -n 2p | cut -d, -f2 > "$T/wk4"
"$R" iso weights --weighting Wd --freq 5,10 --digital --fs 1000 --csv 2>/dev/null | sed -n '2,3p' | cut -d, -f2 > "$T/wd"
python3 - "$T/r.json" "$T/wk4" "$T/wd" <<'PY' || fail "tone ratings"
import json, math, sys
import jsonschema
r = json.load(open(sys.argv[1]))
jsonschema.Draft202012Validator(json.load(open("schemas/iso-rate.output.schema.json"))).validate(r)
wk4 = float(open(sys.argv[2]).read())
wd5, wd10 = (float(v) for v in open(sys.argv[3]).read().split())
assert r["rows"] == 60000 and r["fs_source"] == "time column" and abs(r["fs_hz"] - 1000) < 1e-9
assert abs(r["duration_s"] - 40) < 1e-6 and r["exposure_s"] == 7200
ch = {c["axis"]: c for c in r["channels"]}
assert [c["weighting"] for c in r["channels"]] == ["Wd", "Wd", "Wk"]
# after settling, a pure tone: a_w = A |Hd(f)| / sqrt 2, VDV = (3/8)^(1/4) A |Hd| T^(1/4), crest sqrt 2
# (the CSV holds 17 digits, the time column 3 decimals: exact; 1e-6 covers the sampled peak)
for ax, A, h in (("x", 0.1, wd5), ("y", 0.05, wd10), ("z", 0.5, wk4)):
    c = ch[ax]
    aw = A * h / math.sqrt(2)
    assert abs(c["a_w"] / aw - 1) < 1e-9, (ax, c["a_w"], aw)
    assert abs(c["vdv"] / (0.375 ** 0.25 * A * h * 40 ** 0.25) - 1) < 1e-9
    assert abs(c["vdv_exposure"] / (c["vdv"] * (7200 / 40) ** 0.25) - 1) < 1e-12
    assert abs(c["crest_factor"] - math.sqrt(2)) < 1e-3
    assert abs(c["mtvv"] / c["a_w"] - 1) < 1e-9      # whole periods in every 1 s window
    assert c["filter"]["within_tolerance"]
av = math.sqrt(sum(c["a_w"] ** 2 for c in r["channels"]))
assert abs(r["a_v"] - av) < 1e-12 * av
assert r["comfort"] == ["a little uncomfortable"], r["comfort"]
assert r["triggers"]["additional_methods"] is False
assert r["motion_sickness"]["weighting"] == "Wf" and r["health"] is None and r["perception"] is None
PY

# the same through standard input with --fs and explicit columns
cut -d, -f2- "$T/tone.csv" | sed '1s/.*/ax,ay,az/' |
  "$R" iso rate - --fs 1000 --axis z=az --axis x=ax --json > "$T/s.json" || fail "stdin"
python3 - "$T/s.json" <<'PY' || fail "stdin ratings"
import json, sys
r = json.load(open(sys.argv[1]))
assert r["file"] == "-" and r["fs_source"] == "option" and [c["axis"] for c in r["channels"]] == ["x", "z"]
PY

# purposes
"$R" iso rate "$T/tone.csv" --purpose health --exposure 8h --json > "$T/h.json" || fail "health"
"$R" iso rate "$T/tone.csv" --purpose sickness --exposure 2h --json > "$T/m.json" || fail "sickness"
"$R" iso rate "$T/tone.csv" --purpose perception --json > "$T/p.json" || fail "perception"
"$R" iso rate "$T/tone.csv" --purpose health --exposure 8h --health-b1 0.1,0.2 --json > "$T/h2.json" || fail "health bounds"
python3 - "$T" <<'PY' || fail "purposes"
import json, sys
import jsonschema
d = sys.argv[1]
schema = json.load(open("schemas/iso-rate.output.schema.json"))
h, m, p, h2 = (json.load(open(f"{d}/{n}.json")) for n in ("h", "m", "p", "h2"))
for r in (h, m, p, h2):
    jsonschema.Draft202012Validator(schema).validate(r)
assert [c["k"] for c in h["channels"]] == [1.4, 1.4, 1.0] and h["comfort"] is None
hz = h["health"]
assert hz["b1_zone"] == [0.43, 0.86] and hz["b1"] == "below" and hz["b2"] == "below"
assert h2["health"]["b1"] == "above"   # 0.34 m/s^2 for 8 h against 0.1-0.2 m/s^2
assert [c["weighting"] for c in m["channels"]] == ["Wd", "Wd", "Wf"] and [c["k"] for c in m["channels"]] == [0, 0, 1]
ms = m["motion_sickness"]
assert abs(ms["percent_vomiting"] - ms["msdv_exposure"] / 3) < 1e-12
assert any("vertical axis only" in w for w in m["warnings"])
assert p["perception"]["perceptible"] is True
PY
"$R" iso rate "$T/tone.csv" > "$T/text" || fail "text output"
grep -q '^a_v = .*a little uncomfortable' "$T/text" || fail "text comfort line"

# positioned errors, exact text
"$R" iso rate tests/cli/data/iso_bad_value.csv 2> "$T/e"; [ $? -eq 2 ] || fail "bad value must exit 2"
grep -qx "tests/cli/data/iso_bad_value.csv:3:10: error: non-numeric value \"abc\" in column 'y'" "$T/e" ||
  { cat "$T/e"; fail "bad value message"; }
"$R" iso rate tests/cli/data/iso_missing.csv 2> "$T/e"; [ $? -eq 2 ] || fail "missing value must exit 2"
grep -qx "tests/cli/data/iso_missing.csv:4:14: error: missing value in column 'z'" "$T/e" ||
  { cat "$T/e"; fail "missing value message"; }
grep -qx "tests/cli/data/iso_missing.csv:5:1: error: row has 3 fields, the header has 4" "$T/e" ||
  { cat "$T/e"; fail "short row message"; }
printf 'a,b\n1,2\n' > "$T/nocol.csv"
"$R" iso rate "$T/nocol.csv" --fs 100 2> "$T/e"; [ $? -eq 2 ] || fail "no axis columns"
grep -q "nocol.csv:1:1: error: no acceleration columns" "$T/e" || fail "no axis column message"
grep -q "note: columns: 'a', 'b'" "$T/e" || fail "column list note"
"$R" iso rate "$T/nocol.csv" --fs 100 --axis z=c 2> "$T/e"; [ $? -eq 2 ] || fail "unknown column"
grep -q "error: no column 'c' in the header" "$T/e" || fail "unknown column message"
printf 'x\n1\n' > "$T/nofs.csv"
"$R" iso rate "$T/nofs.csv" 2> "$T/e"; [ $? -eq 2 ] || fail "no rate"
grep -q "no sampling rate: give the rate or a time column" "$T/e" || fail "no rate message"
grep -q "^note: give the rate with --fs FS$" "$T/e" || fail "no --fs note"
"$R" iso rate "$T/does-not-exist.csv" 2> "$T/e"; [ $? -eq 2 ] || fail "missing file"
grep -q "does-not-exist.csv: error: cannot open file: No such file or directory" "$T/e" || fail "missing file message"
"$R" iso rate "$T/tone.csv" --posture standing --location backrest 2> "$T/e"; [ $? -eq 2 ] || fail "no guidance"
grep -q "rated at the floor" "$T/e" || fail "no guidance message"

# usage errors
for args in "" "--fs 100" "$T/tone.csv --fs 0" "$T/tone.csv --exposure 2x" "$T/tone.csv --posture lying" \
            "$T/tone.csv --purpose fun" "$T/tone.csv --axis q=x" "$T/tone.csv --axis z" \
            "$T/tone.csv --weighting z=Wq" "$T/tone.csv --bogus" "$T/tone.csv $T/tone.csv" \
            "$T/tone.csv --health-b1 2,1" "$T/tone.csv --fs 100 --time t" "$T/tone.csv --tau 0"; do
  "$R" iso rate $args > /dev/null 2> "$T/e"
  st=$?
  [ $st -eq 2 ] || fail "'$args' must exit 2, got $st"
  grep -q '^usage: rideq iso rate' "$T/e" || fail "'$args' prints the usage"
done
"$R" iso rate --help | grep -q '^usage: rideq iso rate' || fail "rate --help"
echo "iso rate ok"
