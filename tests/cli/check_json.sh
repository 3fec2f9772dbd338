# rideq check --json: every diagnostic as data.  For every diagnostic test
# (tests/diag/NAME.yaml with the exact text of NAME.expected), the JSON of
# the same check validates against schemas/diagnostics.output.schema.json
# and carries the same diagnostics, in the same order, as the text: the
# severity, file, line, column and message of each, each note (with its
# position when it has one), the command-line hint and the count of errors
# dropped at the cap.  Clean files give an empty list and exit 0.
set -u
R=${RIDEQ:-build/rideq}
T=$(mktemp -d)
trap 'rm -rf "$T"' EXIT
fail() { echo "FAIL: $*"; exit 1; }
n=0
for f in tests/diag/*.yaml; do
  b=${f%.yaml}
  args=""
  [ -f "$b.args" ] && args=$(cat "$b.args")
  # shellcheck disable=SC2086
  "$R" check --json $args "$f" > "$T/$(basename "$b").json" 2> "$T/$(basename "$b").stderr"
  st=$?
  [ "$st" -eq 2 ] || fail "check --json $f: exit $st, want 2"
  [ -s "$T/$(basename "$b").stderr" ] && { cat "$T/$(basename "$b").stderr"; fail "check --json $f wrote to stderr"; }
  n=$((n + 1))
done
[ "$n" -gt 20 ] || fail "only $n diagnostic tests"
"$R" check --json examples/helicopter/study.yaml examples/helicopter/plant.yaml > "$T/clean.out" || fail "clean files must exit 0"
python3 - "$T" <<'PY' || exit 1
import glob, json, os, re, sys, warnings
warnings.simplefilter("ignore", DeprecationWarning)
import jsonschema
t = sys.argv[1]
schema = json.load(open("schemas/diagnostics.output.schema.json"))
jsonschema.Draft202012Validator.check_schema(schema)
def fail(m):
    print("FAIL:", m); sys.exit(1)
head = re.compile(r"^(?:(?P<file>.*?):(?:(?P<line>\d+):(?P<col>\d+):)? )?(?P<sev>error|warning|note): (?P<msg>.*)$")
for p in sorted(glob.glob(os.path.join(t, "*.json"))):
    name = os.path.basename(p)[:-5]
    doc = json.load(open(p))
    jsonschema.validate(doc, schema)
    [entry] = doc["files"]
    if entry["status"] != "error" or doc["errors"] == 0:
        fail(f"{name}: status {entry['status']}, {doc['errors']} errors")
    # the text, parsed: diagnostics with their notes; source and caret lines
    # ("   12 |   k: -5") are not data
    text, dropped = [], 0
    for line in open(f"tests/diag/{name}.expected", encoding="utf-8"):
        line = line.rstrip("\n")
        m = re.match(r"^rideq: note: (\d+) more errors? not shown", line)
        if m:
            dropped = int(m.group(1)); continue
        if line.startswith("rideq: "):  # a batch check's message without a position
            text.append({"sev": "error", "file": None, "line": 0, "col": 0, "msg": line[7:], "notes": []}); continue
        m = head.match(line)
        if not m or re.match(r"^\s+\d* *\|", line):
            continue
        d = {"sev": m.group("sev"), "file": m.group("file"), "line": int(m.group("line") or 0),
             "col": int(m.group("col") or 0), "msg": m.group("msg"), "notes": []}
        if d["sev"] == "note":
            if not text: fail(f"{name}: a note before any diagnostic")
            text[-1]["notes"].append(d)
        else:
            text.append(d)
    data = entry["diagnostics"]
    if len(data) != len(text):
        fail(f"{name}: {len(data)} diagnostics in JSON, {len(text)} in the text")
    for j, (a, b) in enumerate(zip(data, text)):
        if a["severity"] != b["sev"] or a["message"] != b["msg"]:
            fail(f"{name} #{j}: {a['severity']}: {a['message']!r} != {b['sev']}: {b['msg']!r}")
        if b["file"] is not None and (a["file"] != b["file"] or a["line"] != b["line"] or a["column"] != b["col"]):
            fail(f"{name} #{j}: position {a['file']}:{a['line']}:{a['column']} != {b['file']}:{b['line']}:{b['col']}")
        notes = list(a["notes"]) + ([{"message": a["hint"], "file": None, "line": 0, "column": 0}] if a["hint"] else [])
        if [n["message"] for n in notes] != [n["msg"] for n in b["notes"]]:
            fail(f"{name} #{j}: notes {[n['message'] for n in notes]} != {[n['msg'] for n in b['notes']]}")
        for n, m in zip(notes, b["notes"]):
            if m["file"] and (n["file"] != m["file"] or n["line"] != m["line"] or n["column"] != m["col"]):
                fail(f"{name} #{j}: note position")
    if entry["dropped"] != dropped:
        fail(f"{name}: dropped {entry['dropped']} != {dropped}")
clean = json.load(open(os.path.join(t, "clean.out")))
jsonschema.validate(clean, schema)
if [f["status"] for f in clean["files"]] != ["ok", "ok"] or clean["errors"] != 0:
    fail("clean files")
if [f["kind"] for f in clean["files"]] != ["study", "plant"]:
    fail("clean files: kinds")
print(f"{len(glob.glob(os.path.join(t, '*.json')))} diagnostic documents agree with their text")
PY
echo "check --json ok"
