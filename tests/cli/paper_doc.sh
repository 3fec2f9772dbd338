# Every command of docs/paper.md runs: the ```sh blocks are extracted and
# run one line at a time (a line ending in a backslash continues) from a
# copy of examples/, with rideq on the PATH; a non-zero exit of any command
# fails the test and names it.  Then the page's numbers that come straight
# from those runs are checked against the files they wrote.
set -eu
R=${RIDEQ:-build/rideq}
case $R in /*) ;; *) R=$PWD/$R ;; esac
D=$PWD/docs/paper.md
T=$(mktemp -d)
trap 'rm -rf "$T"' EXIT
fail() { echo "FAIL: $*"; exit 1; }
mkdir -p "$T/bin" "$T/work"
ln -s "$R" "$T/bin/rideq"
cp -r examples "$T/work/"
awk '/^```sh$/ { on = 1; next } /^```/ { on = 0; next } on' "$D" > "$T/cmds"
n=$(grep -c . "$T/cmds" || true)
[ "$n" -ge 20 ] || fail "only $n commands found in docs/paper.md"
(
  cd "$T/work"
  PATH=$T/bin:$PATH
  export PATH OPENBLAS_NUM_THREADS=1
  while IFS= read -r line; do
    [ -n "$line" ] || continue
    printf '%s\n' "$line" > "$T/one.sh"
    sh -e "$T/one.sh" > "$T/out" 2> "$T/err" || { cat "$T/err"; fail "docs/paper.md: '$line' exited $?"; }
  done < "$T/cmds"
)
W=$T/work/out
# what the page says the commands print
"$R" compile "$T/work/examples/seats/paper-seat-cushion-replacing.yaml" | head -1 \
  | grep -qx 'network paper-seat-cushion-replacing: 10 states, 1 port DOF, 3 outputs' || fail "10 states line"
grep -q 'prints `network paper-seat-cushion-replacing: 10 states, 1 port DOF, 3' "$D" || fail "the page's 10 states line"
"$R" run "$T/work/examples/helicopter/study.yaml" --no-report -o "$T/m" \
  | grep -qx 'mass: plant 6588.6 kg + seats 135.0 kg = 6723.6 kg empty; + occupants 606.7 kg = 7330.3 kg; loads scaled to a take-off mass of 7330.0 kg (-0.0 %)' \
  || fail "mass line"
python3 - "$W" "$D" <<'PY' || fail "docs/paper.md's numbers"
import json, re, sys
w, doc = sys.argv[1], open(sys.argv[2]).read()
fig6 = json.load(open(w + "/fig6/results.json"))
short = {"not uncomfortable": "not", "a little uncomfortable": "a little", "fairly uncomfortable": "fairly",
         "uncomfortable": "uncomf.", "very uncomfortable": "very"}
confs = ["baseline", "msa", "mva", "msa+mva"]
# the Fig. 6 table: every cell is the run's a_v, classes and VDV_rel
for s in fig6["configurations"]["baseline"]["seats"]:
    cells = []
    for c in confs:
        v = fig6["configurations"][c]["seats"][s]
        cells.append("%.3f (%s), %.3f" % (v["a_v"], " / ".join(short[x] for x in v["comfort"]), v["vdv_rel"]))
    row = "| %s | %s |" % (s, " | ".join(cells))
    assert row in doc, row
# done-when facts the page states
b = fig6["configurations"]["baseline"]["seats"]
assert len({tuple(v["comfort"]) for v in b.values()}) >= 2
for c in ("msa", "msa+mva"):
    for s, v in fig6["configurations"][c]["seats"].items():
        assert v["vdv_rel"] < 1, (c, s)
assert any(v["vdv_rel"] > 1 for v in fig6["configurations"]["mva"]["seats"].values())
m = fig6["mass"]
assert abs(m["take_off_kg"] / m["total_kg"] - 1) < 0.05
# the band table
band = json.load(open(w + "/band/results.json"))
assert band["rotor_speed"]["rating"] == "worst"
for c, v in band["configurations"].items():
    k = v["band"]["pi"].index(max(v["band"]["pi"]))
    cell = "| %.4f | %.4f (%.4g %%) |" % (v["pi_nominal"], v["band"]["worst"]["pi"], band["rotor_speed"]["percent"][k])
    assert cell in doc, (c, cell)
pct = band["rotor_speed"]["percent"]
base = band["configurations"]["baseline"]["band"]["pi"]
und = band["configurations"]["msa"]["band"]["pi"]
dmp = band["configurations"]["msa-damped"]["band"]["pi"]
near = [k for k, p in enumerate(pct) if abs(p - 100) <= 1 and p != 100]
assert any(und[k] > base[k] for k in near), "the undamped msa rises above the baseline within 1 %"
assert all(d < b0 for d, b0 in zip(dmp, base)), "the damped msa stays below the baseline"
assert und[pct.index(100)] < dmp[pct.index(100)], "the undamped msa is best at nominal"
PY
echo "paper_doc: $n commands ok"
