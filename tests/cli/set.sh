# rideq run --set PATH=VALUE (docs/batch.md): an override on the command line
# gives the bytes of the same value written into the YAML (results.json
# apart from its "overrides" record, seats.csv), for a study param, a glob
# of device params and an expression over the study's params; the record
# lists every override in order; bad arguments exit 2 with a message that
# names the argument.
set -eu
R=${RIDEQ:-build/rideq}
T=$(mktemp -d)
trap 'rm -rf "$T"' EXIT
H=$PWD/examples/helicopter
S=examples/helicopter/study.yaml
# a copy of the example study that reads the same files, edited by sed
edit() { # OUT SED-SCRIPT
  sed -e "s|: plant.yaml|: $H/plant.yaml|; s|: loads.yaml|: $H/loads.yaml|; s|: seats.yaml|: $H/seats.yaml|" \
      -e "s|use: msa-absorber.yaml|use: $H/msa-absorber.yaml|g; s|use: ../absorbers/|use: $H/../absorbers/|g" \
      -e "$2" "$H/study.yaml" > "$1"
  cmp -s "$1" "$H/study.yaml" && { echo "edit of $1 changed nothing" >&2; exit 1; }
  return 0
}
same() { # A B: results.json equal but for "overrides", seats.csv equal
  python3 - "$1/results.json" "$2/results.json" <<'PY'
import re, sys
a, b = (open(p, encoding="utf-8").read() for p in sys.argv[1:3])
strip = lambda t: re.sub(r',\n  "overrides": \[.*?\n  \]', "", t, flags=re.S)
assert "overrides" in a and "overrides" not in b, "the record is missing or misplaced"
assert strip(a) == b, "results.json differs beyond the overrides"
PY
  cmp "$1/seats.csv" "$2/seats.csv"
}
run() { "$R" run "$@" --no-report > /dev/null; }

# a study param
edit "$T/m.yaml" 's|m_msa: 15.0 |m_msa: 20.0 |'
run "$S" -o "$T/set-m" --set study.m_msa=20
run "$T/m.yaml" -o "$T/yaml-m"
same "$T/set-m" "$T/yaml-m"
# every MSA device's m_b (a glob), and an expression over the study's params
edit "$T/d.yaml" 's|params: {f: f_target, m_b: m_msa}|params: {f: "1.01*f_target", m_b: 20}|'
run "$S" -o "$T/set-d" --set 'device.msa_*.m_b=20' --set 'device.msa_*.f=1.01*f_target' 2> "$T/set-d.err"
run "$T/d.yaml" -o "$T/yaml-d" 2> "$T/yaml-d.err"
same "$T/set-d" "$T/yaml-d"
# the same warnings: m_msa is unused either way; f_target is used by the expression
grep -q "'m_msa' is never used" "$T/set-d.err" && grep -q "'m_msa' is never used" "$T/yaml-d.err"
! grep -q "'f_target' is never used" "$T/set-d.err"
# the override changes the answer (so the comparisons above can fail)
run "$S" -o "$T/plain"
! cmp -s "$T/plain/seats.csv" "$T/set-d/seats.csv"
python3 - "$T" <<'PY'
import json, sys
import jsonschema
d = sys.argv[1]
schema = json.load(open("schemas/results.output.schema.json"))
doc = json.load(open(f"{d}/set-d/results.json"))
jsonschema.validate(doc, schema)
bad = dict(doc, overrides=[{"path": "study.x"}])
try:
    jsonschema.validate(bad, schema)
    raise SystemExit("the schema accepts an override without a value")
except jsonschema.ValidationError:
    pass
rec = doc["overrides"]
assert rec == [{"path": "device.msa_*.m_b", "value": 20}, {"path": "device.msa_*.f", "value": 1.01 * 24.75}], rec
assert "overrides" not in json.load(open(f"{d}/plain/results.json"))
PY
# the report says what was overridden (and a plain run's does not)
"$R" run "$S" -o "$T/rep" --set study.m_msa=20 > /dev/null
grep -q "parameters overridden for this run: study.m_msa = 20<" "$T/rep/report.html"
xmllint --noout "$T/rep/report.html"
"$R" run "$S" -o "$T/rep0" > /dev/null
! grep -q "parameters overridden" "$T/rep0/report.html"
# --json on stdout carries the record too; plant fields and per-seat paths take
"$R" run "$S" -o "$T/j" --no-report --json --set plant.damping.modal=0.03 --set seat.CBN2L.occupant.m1=50 > "$T/j.json"
python3 - "$T/j.json" <<'PY'
import json, sys
rec = json.load(open(sys.argv[1]))["overrides"]
assert [r["path"] for r in rec] == ["plant.damping.modal", "seat.CBN2L.occupant.m1"], rec
PY

# bad arguments: exit 2, the message names the argument
bad() { # EXPECTED-STDERR-FILE ARGS...
  exp=$1
  shift
  set +e
  "$R" run "$S" -o "$T/bad" --no-report "$@" > /dev/null 2> "$T/err"
  st=$?
  set -e
  [ "$st" -eq 2 ] || { echo "exit $st for $*" >&2; cat "$T/err" >&2; exit 1; }
  printf '%s\n' "$exp" | diff - "$T/err"
  test ! -e "$T/bad/results.json"
}
bad "--set device.msa.m_b=5: error: no device named 'msa' in the study's configurations
note: did you mean 'mva'?" --set device.msa.m_b=5
bad "--set device.msa_fl.mb=3: error: 'mb' is not a parameter of device 'msa_fl' (examples/helicopter/msa-absorber.yaml)
note: did you mean 'm_b'?" --set device.msa_fl.mb=3
bad "--set plant.network.k_strutt=1: error: 'k_strutt' is not a parameter of the plant's network (examples/helicopter/airframe.yaml)
note: did you mean 'k_strut'?" --set plant.network.k_strutt=1
bad "--set seat.CBN9L.occupant.m1=3: error: the seat map has no seat 'CBN9L'
note: did you mean 'CBN1L'?" --set seat.CBN9L.occupant.m1=3
bad "--set foo.x=1: error: unknown document role 'foo' in 'foo.x'
note: roles: study, loads, seatmap, plant, device, occupant, seat" --set foo.x=1
bad "--set study.m_msa: error: expected PATH=VALUE, e.g. device.msa_fl.m_b=20" --set study.m_msa
bad "--set study.m_msa=2*mm: error: unknown name 'mm' in expression" --set 'study.m_msa=2*mm'
bad "--set study.m_msa=1/0: error: division by zero" --set study.m_msa=1/0
bad "--set study.m_msa=20: error: 'study.m_msa' is set twice
note: first by --set study.m_msa=15" --set study.m_msa=15 --set study.m_msa=20
bad "--set study..x=1: error: malformed parameter path 'study..x'
note: a path is ROLE.NAME, e.g. study.f_target, device.msa_fl.m_b, occupant.m1, plant.damping.modal" --set study..x=1
bad "--set plant.damping=0.1: error: 'plant.damping': field 'damping' of the plant is a mapping, not a number
note: name a number inside it, e.g. plant.damping.modal" --set plant.damping=0.1
set +e
"$R" run "$H/sweep-msa.yaml" --set study.m_msa=3 > /dev/null 2> "$T/err"
st=$?
set -e
[ "$st" -eq 2 ] && grep -q "set applies to a single evaluation" "$T/err"
"$R" run --help | grep -q -- "--set PATH=VALUE"
echo "set ok"
