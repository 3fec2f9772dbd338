# The pictures of batch runs (docs/batch.md "Report"): the example sweep's
# heat maps and row lines, a 1-D sweep's lines, a Latin hypercube's scatter,
# a population's percentiles and PI histograms, a tuning's history.  Every
# SVG and report.html is well-formed (xmllint); every plotted value read back
# from its data-* attributes equals sweep.csv / sweep.json /
# population.json / optimize-history.csv (to 1e-9 relative, most exactly)
# and sits where the panel's mapping puts it; each heat-map colour is
# viridis at its value; the minimum marker is at the true minimum.  A re-run,
# a run with another --jobs and a merge of shards write the same bytes;
# --no-report writes none; a shard's report says it is partial.
set -eu
R=${RIDEQ:-build/rideq}
T=$(mktemp -d)
trap 'rm -rf "$T"' EXIT
H=$PWD/examples/helicopter
wellformed() { # DIR
  n=0
  for f in "$1"/plots/*.svg; do xmllint --noout "$f"; n=$((n+1)); done
  xmllint --noout "$1/report.html"
  [ "$n" -gt 0 ]
  echo "$1: $n SVG files and report.html are well-formed"
}
same_report() { # A B
  cmp "$1/report.html" "$2/report.html"
  [ "$(ls "$1/plots")" = "$(ls "$2/plots")" ]
  for f in "$1"/plots/*.svg; do cmp "$f" "$2/plots/$(basename "$f")"; done
}

# --- the example grid: 5 masses x 9 frequencies ---------------------------
"$R" sweep "$H/sweep-msa.yaml" -o "$T/a" --jobs 2 --quiet
wellformed "$T/a"
"$R" sweep "$H/sweep-msa.yaml" -o "$T/a" --jobs 2 > "$T/again.out"   # every point reused
grep -q "(0 computed, 45 reused, 0 failed)" "$T/again.out"
cp -r "$T/a" "$T/a0"
"$R" sweep "$H/sweep-msa.yaml" -o "$T/a" --jobs 1 --quiet
same_report "$T/a0" "$T/a"
# shards, merged: the bytes of the single run (report included)
# (each shard directory starts with its own points of the run above, so
# the shards assemble without computing again)
python3 - "$T" <<'PY'
import json, os, shutil, sys
d = sys.argv[1]
pts = json.load(open(f"{d}/a/manifest.json"))["points"]
for k in (1, 2, 3):
    os.makedirs(f"{d}/shard-{k}/points")
    for i, p in enumerate(pts):
        if i % 3 == k - 1:
            shutil.copy(f"{d}/a/points/{p['hash']}.json", f"{d}/shard-{k}/points/")
PY
for k in 1 2 3; do "$R" sweep "$H/sweep-msa.yaml" -o "$T/shard-$k" --shard "$k/3" --jobs 2 > "$T/shard.out"; done
grep -q "15 of 45 points (0 computed, 15 reused, 0 failed)" "$T/shard.out"
grep -q "Partial: 15 of 45 points" "$T/shard-2/report.html"
grep -q 'data-status="missing"' "$T/shard-2/plots/heat-msa_a_v.max.svg"
wellformed "$T/shard-2"
"$R" merge "$T"/shard-* -o "$T/merged" --quiet
same_report "$T/a" "$T/merged"
for f in sweep.csv sweep.json manifest.json; do cmp "$T/a/$f" "$T/merged/$f"; done
"$R" merge "$T"/shard-* -o "$T/merged-bare" --quiet --no-report
test ! -e "$T/merged-bare/report.html" && test ! -e "$T/merged-bare/plots"
cmp "$T/a/sweep.csv" "$T/merged-bare/sweep.csv"
echo "re-run, --jobs 1 and merged shards write the same report"

cat > "$T/check.py" <<'PY'
import csv, json, math, os, sys
import xml.etree.ElementTree as ET
NS = "{http://www.w3.org/2000/svg}"
PX = 0.02  # coordinates are written rounded to 0.01 px

def rel(a, b):
    return abs(a - b) <= 1e-9 * max(abs(b), 1e-300)

def panels(root):
    for g in root.iter(NS + "g"):
        if g.get("class") != "panel":
            continue
        def mk(ax, g=g):
            v0, v1 = float(g.get(f"data-{ax}0")), float(g.get(f"data-{ax}1"))
            p0, p1 = float(g.get(f"data-p{ax}0")), float(g.get(f"data-p{ax}1"))
            if g.get(f"data-{ax}log") == "1":
                return lambda v: p0 + (math.log10(v) - math.log10(v0)) / (math.log10(v1) - math.log10(v0)) * (p1 - p0)
            return lambda v: p0 + (v - v0) / (v1 - v0) * (p1 - p0)
        yield g, mk("x"), mk("y")

VIR = [(0x44,0x01,0x54),(0x48,0x24,0x75),(0x41,0x44,0x87),(0x35,0x5f,0x8d),(0x2a,0x78,0x8e),(0x21,0x91,0x8c),
       (0x22,0xa8,0x84),(0x44,0xbf,0x70),(0x7a,0xd1,0x51),(0xbd,0xdf,0x26),(0xfd,0xe7,0x25)]
def viridis(t):
    t = min(max(t, 0.0), 1.0) * 10
    i = min(int(math.floor(t)), 9)
    f = t - i
    return tuple(round(VIR[i][k] + f * (VIR[i + 1][k] - VIR[i][k])) for k in range(3))

def colour_check(root, items):
    """items: (element, value); the colour bar's scale; each fill viridis(t)."""
    bar = next(e for e in root.iter(NS + "g") if e.get("class") == "colour-bar")
    lo, hi, lg = float(bar.get("data-lo")), float(bar.get("data-hi")), bar.get("data-log") == "1"
    t = (lambda v: (math.log10(v) - math.log10(lo)) / (math.log10(hi) - math.log10(lo))) if lg else (lambda v: (v - lo) / (hi - lo))
    vals = [v for _, v in items]
    assert lo == min(vals) and hi == max(vals), (lo, hi)
    for e, v in items:
        got = tuple(int(e.get("fill")[i:i + 2], 16) for i in (1, 3, 5))
        want = viridis(t(v))
        assert max(abs(a - b) for a, b in zip(got, want)) <= 1, (got, want, v)

def sweep_data(d):
    doc = json.load(open(f"{d}/sweep.json"))
    rows = {r["point"]: r for r in doc["rows"]}
    csvrows = {int(r["point"]): r for r in csv.DictReader(open(f"{d}/sweep.csv"))}
    for i, r in rows.items():   # sweep.json and sweep.csv agree
        if r["status"] == "ok":
            assert [float(csvrows[i][c]) for c in doc["columns"]] == r["results"]
    return doc, rows

def value(rows, doc, i, col):
    r = rows[i]
    return r["results"][doc["columns"].index(col)] if r["status"] == "ok" else None
PY

python3 - "$T/a" "$T/check.py" <<'PY'
import sys
exec(open(sys.argv[2]).read())
d = sys.argv[1]
doc, rows = sweep_data(d)
cols, (nr, nc) = doc["columns"], doc["shape"]
seen = {"cells": 0, "minima": 0, "line points": 0}
for col in cols:
    part = col.replace(":", "_")
    root = ET.parse(f"{d}/plots/heat-{part}.svg").getroot()
    hm = next(e for e in root.iter(NS + "g") if e.get("class") == "heatmap")
    assert hm.get("data-column") == col and hm.get("data-rows") == doc["parameters"][0]
    cells = {int(r.get("data-point")): r for r in hm.iter(NS + "rect") if r.get("class") == "cell"}
    assert sorted(cells) == list(range(nr * nc)), len(cells)
    items = []
    for i, r in cells.items():
        want = value(rows, doc, i, col)
        assert float(r.get("data-value")) == want, (col, i)
        assert [float(r.get("data-y")), float(r.get("data-x"))] == rows[i]["values"]
        assert (int(r.get("data-row")), int(r.get("data-col"))) == divmod(i, nc)
        items.append((r, want))
        seen["cells"] += 1
    # the grid's geometry: columns left to right, rows bottom to top
    x = lambda i: float(cells[i].get("x"))
    y = lambda i: float(cells[i].get("y"))
    assert all(x(i + 1) > x(i) for i in range(nc - 1)) and all(y(i + nc) < y(i) for i in range(nc * (nr - 1)))
    colour_check(root, items)
    best = min(range(nr * nc), key=lambda i: value(rows, doc, i, col))
    mk = next(e for e in root.iter(NS + "g") if e.get("class") == "minimum")
    assert int(mk.get("data-point")) == best and float(mk.get("data-value")) == value(rows, doc, best, col), (col, best)
    c = cells[best]
    cx0, cy0 = float(c.get("x")), float(c.get("y"))
    cx1, cy1 = cx0 + float(c.get("width")), cy0 + float(c.get("height"))
    for fr in mk.iter(NS + "rect"):   # the frame lies inside the minimum's cell
        fx, fy = float(fr.get("x")), float(fr.get("y"))
        assert cx0 <= fx and fx + float(fr.get("width")) <= cx1 + PX and cy0 <= fy and fy + float(fr.get("height")) <= cy1 + PX
    seen["minima"] += 1
    # rows: one line per mass against the frequency, markers where the values map
    root = ET.parse(f"{d}/plots/rows-{part}.svg").getroot()
    (g, mx, my), = panels(root)
    n = 0
    for ci in g.iter(NS + "circle"):
        if ci.get("class") != "point":
            continue
        i = int(ci.get("data-point"))
        v = float(ci.get("data-value"))
        assert v == value(rows, doc, i, col) and int(ci.get("data-row")) == i // nc
        assert float(ci.get("data-x")) == rows[i]["values"][1]
        assert abs(float(ci.get("cx")) - mx(rows[i]["values"][1])) <= PX and abs(float(ci.get("cy")) - my(v)) <= PX
        n += 1
    assert n == nr * nc, n
    seen["line points"] += n
    mk = next(e for e in g.iter(NS + "g") if e.get("class") == "minimum")
    assert int(mk.get("data-point")) == best
# the table: one row per point, the values of sweep.csv
page = ET.parse(f"{d}/report.html").getroot()
XNS = "{http://www.w3.org/1999/xhtml}"
trs = [tr for tr in page.iter(XNS + "tr") if tr.get("data-point") is not None]
assert len(trs) == nr * nc
for tr in trs:
    i = int(tr.get("data-point"))
    tds = [td.text or "" for td in tr.iter(XNS + "td")]
    for k, col in enumerate(cols):
        assert rel(float(tds[4 + k]), value(rows, doc, i, col)) or abs(float(tds[4 + k]) / value(rows, doc, i, col) - 1) < 1e-5
assert len([e for e in page.iter(NS + "svg")]) == 2 * len(cols)
ids = [e.get("id") for e in page.iter() if e.get("id")]
assert len(ids) == len(set(ids)), "duplicate ids"
b = min(range(nr * nc), key=lambda i: value(rows, doc, i, "msa:a_v.max"))
print("grid report:", ", ".join(f"{v} {k}" for k, v in seen.items()), "; msa:a_v.max minimum at", rows[b]["values"])
PY

# --- no report -------------------------------------------------------------
"$R" sweep "$H/sweep-msa.yaml" -o "$T/a" --quiet --no-report --shard 1/45
# the earlier report belonged to the previous set, which this one replaces
# whole (docs/robustness.md, "Atomic outputs"); a fresh directory gets none:
test ! -e "$T/a/report.html" && [ -z "$(ls "$T/a/plots" 2>/dev/null)" ] && test -f "$T/a/sweep.csv"
"$R" sweep "$H/sweep-msa.yaml" -o "$T/bare" --quiet --no-report --shard 1/45
test ! -e "$T/bare/report.html" && test ! -e "$T/bare/plots" && test -f "$T/bare/sweep.csv"

# --- one parameter: lines per configuration, a failed point --------------
cat > "$T/one.yaml" <<EOF
rideq: 1
kind: study
use: $H/study.yaml
name: one-d
sweep:
  list:
    study.m_msa: [25, 5, 15, -5]
  results: ["msa:a_v.max", "msa+mva:a_v.max", "msa:pi"]
EOF
set +e
"$R" sweep "$T/one.yaml" -o "$T/one" --jobs 2 --quiet 2> /dev/null
st=$?
set -e
[ "$st" -eq 1 ]
wellformed "$T/one"
[ "$(ls "$T/one/plots")" = "sweep-a_v.max.svg
sweep-pi.svg" ]
grep -q "Failed points" "$T/one/report.html"
python3 - "$T/one" "$T/check.py" <<'PY'
import sys
exec(open(sys.argv[2]).read())
d = sys.argv[1]
doc, rows = sweep_data(d)
root = ET.parse(f"{d}/plots/sweep-a_v.max.svg").getroot()
(g, mx, my), = panels(root)
series = [s.get("data-series") for s in g.iter(NS + "g") if s.get("class") == "series"]
assert series == ["msa", "msa+mva"], series
n = 0
for ci in g.iter(NS + "circle"):
    if ci.get("class") != "point":
        continue
    i, col, v = int(ci.get("data-point")), ci.get("data-column"), float(ci.get("data-value"))
    assert v == value(rows, doc, i, col) and float(ci.get("data-x")) == rows[i]["values"][0]
    assert abs(float(ci.get("cy")) - my(v)) <= PX and abs(float(ci.get("cx")) - mx(rows[i]["values"][0])) <= PX
    n += 1
assert n == 2 * 3, n        # the failed point has no marker
for mk in (e for e in g.iter(NS + "g") if e.get("class") == "minimum"):
    col = mk.get("data-column")
    ok = [i for i in rows if rows[i]["status"] == "ok"]
    assert int(mk.get("data-point")) == min(ok, key=lambda i: value(rows, doc, i, col)), col
# the lines run in the order of the swept value, not of the points
pl = next(s for s in g.iter(NS + "g") if s.get("data-series") == "msa").find(NS + "polyline")
xs = [float(p.split(",")[0]) for p in pl.get("points").split()]
assert xs == sorted(xs) and len(xs) == 3, xs
print("1-D report ok:", n, "markers")
PY

# --- Latin hypercube: scatter coloured by value ----------------------------
cat > "$T/lhs.yaml" <<EOF
rideq: 1
kind: study
use: $H/study.yaml
name: lhs
sweep:
  lhs:
    samples: 6
    seed: 5
    params:
      study.m_msa: {from: 5, to: 25}
      study.f_target: {from: 24, to: 25.5}
  results: ["msa:a_v.max"]
EOF
"$R" sweep "$T/lhs.yaml" -o "$T/lhs" --jobs 2 --quiet
wellformed "$T/lhs"
python3 - "$T/lhs" "$T/check.py" <<'PY'
import sys
exec(open(sys.argv[2]).read())
d = sys.argv[1]
doc, rows = sweep_data(d)
root = ET.parse(f"{d}/plots/scatter-msa_a_v.max.svg").getroot()
(g, mx, my), = panels(root)
items = []
for ci in g.iter(NS + "circle"):
    if ci.get("class") != "point":
        continue
    i, v = int(ci.get("data-point")), float(ci.get("data-value"))
    assert v == value(rows, doc, i, "msa:a_v.max")
    x, y = rows[i]["values"]
    assert abs(float(ci.get("cx")) - mx(x)) <= PX and abs(float(ci.get("cy")) - my(y)) <= PX
    items.append((ci, v))
assert len(items) == 6
colour_check(root, items)
mk = next(e for e in g.iter(NS + "g") if e.get("class") == "minimum")
assert int(mk.get("data-point")) == min(rows, key=lambda i: value(rows, doc, i, "msa:a_v.max"))
print("scatter ok")
PY

# --- population: percentiles of a_v per seat, PI histograms ------------------
cat > "$T/pop.yaml" <<EOF
rideq: 1
kind: study
use: $H/study.yaml
name: pop
population:
  samples: 9
  seed: 3
  per_seat: false
  params:
    occupant.m1: {dist: normal, cv: 0.1, within: 0.2}
    occupant.k_c: {dist: normal, cv: 0.1, within: 0.2}
  results: ["pi"]
EOF
"$R" sweep "$T/pop.yaml" -o "$T/pop" --jobs 2 --quiet
wellformed "$T/pop"
python3 - "$T/pop" "$T/check.py" <<'PY'
import sys
exec(open(sys.argv[2]).read())
d = sys.argv[1]
pop = json.load(open(f"{d}/population.json"))
doc, rows = sweep_data(d)
root = ET.parse(f"{d}/plots/population-av.svg").getroot()
(g, mx, my), = panels(root)
n = 0
for grp in g.iter(NS + "g"):
    if grp.get("class") != "percentiles":
        continue
    c, s = grp.get("data-conf"), grp.get("data-seat")
    want = pop["configurations"][c]["seats"][s]
    assert int(grp.get("data-samples")) == want["samples"]
    for e in grp:
        if e.get("class") != "pct":
            continue
        v = float(e.get("data-value"))
        assert v == want["p" + e.get("data-pct")], (c, s, e.get("data-pct"))
        assert abs(float(e.get("data-py")) - my(v)) <= 1e-6
        n += 1
assert n == len(pop["configurations"]) * 10 * 3, n
root = ET.parse(f"{d}/plots/population-pi.svg").getroot()
for g, mx, my in panels(root):
    c = g.get("data-name")   # the panel of configuration c
    pis = [value(rows, doc, i, f"{c}:pi") for i in rows]
    bins = [e for e in g.iter(NS + "rect") if e.get("class") == "bin"]
    for k, e in enumerate(bins):
        lo, hi = float(e.get("data-lo")), float(e.get("data-hi"))
        last = k == len(bins) - 1
        cnt = sum(1 for p in pis if lo <= p < hi or (last and p == hi))
        assert int(e.get("data-count")) == cnt, (c, k, cnt)
        assert abs(float(e.get("x")) - mx(lo)) <= PX and abs(float(e.get("y")) - my(cnt)) <= PX
    assert sum(int(e.get("data-count")) for e in bins) == len(pis) == 9
    for e in g.iter(NS + "g"):
        if e.get("class") == "pct":
            assert float(e.get("data-value")) == pop["configurations"][c]["pi"]["p" + e.get("data-pct")]
print("population report ok:", n, "percentile markers")
PY

# --- tuning: the objective history and the best so far -----------------------
cat > "$T/tune.yaml" <<EOF
rideq: 1
kind: study
use: $PWD/tests/cli/data/den-hartog/study.yaml
name: tune
optimize:
  variables:
    device.tmd.f_a: {from: 8.0, to: 10.5, start: 10.0, step: 0.5}
    device.tmd.zeta: {from: 0.03, to: 0.4, start: 0.1, step: 0.05}
  objective: "tmd:disp.S.z"
  over:
    grid:
      loads.f_load: {from: 7.5, to: 12.0, steps: 19}
  max_evaluations: 14
EOF
"$R" optimize "$T/tune.yaml" -o "$T/opt" --jobs 2 --quiet
wellformed "$T/opt"
python3 - "$T/opt" "$T/check.py" <<'PY'
import sys
exec(open(sys.argv[2]).read())
d = sys.argv[1]
hist = list(csv.DictReader(open(f"{d}/optimize-history.csv")))
obj = json.load(open(f"{d}/optimize.json"))["objective"]
f = [float(r[obj["metric"]]) for r in hist]
root = ET.parse(f"{d}/plots/history.svg").getroot()
(g, mx, my), = panels(root)
marks = [e for e in g.iter(NS + "circle") if e.get("class") == "evaluation"]
assert len(marks) == len(f)
best = math.inf
for e in marks:
    k = int(e.get("data-eval"))
    best = min(best, f[k - 1])
    assert float(e.get("data-value")) == f[k - 1] and float(e.get("data-best")) == best
    assert abs(float(e.get("cx")) - mx(k)) <= PX and abs(float(e.get("cy")) - my(f[k - 1])) <= PX
opt = next(e for e in g.iter(NS + "g") if e.get("class") == "optimum")
assert float(opt.get("data-value")) == min(f) == obj["value"]
assert int(opt.get("data-eval")) == f.index(min(f)) + 1
print(f"history ok: {len(f)} evaluations, best {min(f):.6g} at {f.index(min(f)) + 1}")
PY
"$R" optimize "$T/tune.yaml" -o "$T/opt-bare" --jobs 2 --quiet --no-report
test ! -e "$T/opt-bare/report.html"
# RQ_UPDATE_DOCS_IMG=1: refresh the example sweep's heat map in docs/img/
if [ "${RQ_UPDATE_DOCS_IMG:-}" = 1 ]; then
  cp "$T/a/plots/heat-msa_a_v.max.svg" docs/img/sweep-heat.svg
  echo "docs/img/sweep-heat.svg updated"
fi
echo "sweep report ok"
