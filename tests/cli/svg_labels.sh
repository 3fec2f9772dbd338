# The report's labels read (issue 19): the example study's report read back;
# every text label's box, estimated from its font size, character count,
# anchor and rotation, overlaps no other label and no dashed baseline line
# (VDV_rel = 1: the mva configuration's bars end just below it); tick labels
# are numbers in the axis unit (no SI prefix: "100m" on m/s²); no caption,
# title or figure text repeats a word ("against the baseline baseline"); the
# terminal, results.json and the report name one conditioning measure,
# rcond_min, with the same value.
set -eu
R=${RIDEQ:-build/rideq}
T=$(mktemp -d)
trap 'rm -rf "$T"' EXIT
S=examples/helicopter/study.yaml
OPENBLAS_NUM_THREADS=1 "$R" run $S -o "$T/out" --overall >"$T/run.txt"
test -f "$T/out/report.html"

python3 - "$T/out" "$T/run.txt" <<'PY'
import glob, json, math, re, sys
import xml.etree.ElementTree as ET
out, run_txt = sys.argv[1], sys.argv[2]
NS = "{http://www.w3.org/2000/svg}"
# Average advance of a sans-serif glyph in em: 0.556 for the digits of
# Helvetica/Arial/DejaVu Sans is the widest common case of these labels.
W_CHAR, ASC, DESC = 0.56, 0.75, 0.22

def boxes(root):
    """(box, text) of every <text>: [x0, y0, x1, y1] in user units."""
    res = []
    def walk(e, fs):
        fs = float(e.get("font-size", fs))
        if e.tag == NS + "text":
            txt = "".join(e.itertext())
            if txt.strip():
                x, y = float(e.get("x", 0)), float(e.get("y", 0))
                w = W_CHAR * fs * len(txt)
                a = e.get("text-anchor", "start")
                x0 = x - (w / 2 if a == "middle" else w if a == "end" else 0)
                b = [x0, y - ASC * fs, x0 + w, y + DESC * fs]
                t = e.get("transform")
                if t:
                    m = re.fullmatch(r"rotate\(([-\d.]+) ([-\d.]+) ([-\d.]+)\)", t)
                    assert m, t
                    ang, cx, cy = (float(v) for v in m.groups())
                    c, s = math.cos(math.radians(ang)), math.sin(math.radians(ang))
                    pts = [(px, py) for px in (b[0], b[2]) for py in (b[1], b[3])]
                    rp = [(cx + (px - cx) * c - (py - cy) * s, cy + (px - cx) * s + (py - cy) * c) for px, py in pts]
                    b = [min(p[0] for p in rp), min(p[1] for p in rp), max(p[0] for p in rp), max(p[1] for p in rp)]
                res.append((b, txt))
        for ch in e:
            walk(ch, fs)
    walk(root, 12.0)
    return res

def overlap(a, b, pad=0.0):
    return a[0] < b[2] - pad and b[0] < a[2] - pad and a[1] < b[3] - pad and b[1] < a[3] - pad

def repeated(text):
    m = re.search(r"\b(\w+) \1\b", text, re.IGNORECASE)
    return m and not m.group(1).isdigit() and m.group(0)

SI = re.compile(r"^-?[0-9.]+ ?[yzafpnµumkMGTPEZY]$")
problems, figs, labels = [], 0, 0
for f in sorted(glob.glob(out + "/plots/*.svg")):
    name = f.rsplit("/", 1)[1]
    root = ET.parse(f).getroot()
    figs += 1
    bx = boxes(root)
    labels += len(bx)
    for i in range(len(bx)):
        for j in range(i + 1, len(bx)):
            if overlap(bx[i][0], bx[j][0], 0.5):
                problems.append(f"{name}: labels {bx[i][1]!r} and {bx[j][1]!r} overlap")
    lines = 0
    for ln in root.iter(NS + "line"):
        if ln.get("stroke-dasharray") != "6 3":  # the baseline's dash (runtime/report_seats.c)
            continue
        lines += 1
        x1, y1, x2, y2 = (float(ln.get(k)) for k in ("x1", "y1", "x2", "y2"))
        hw = float(ln.get("stroke-width", 1)) / 2
        lb = [min(x1, x2), min(y1, y2) - hw, max(x1, x2), max(y1, y2) + hw]
        for b, t in bx:
            if overlap(b, lb):
                problems.append(f"{name}: label {t!r} on the dashed baseline")
    if name == "vdv-rel.svg" or name.startswith("comfort-"):
        assert lines >= 1, f"{name}: no baseline line found (the check would pass vacuously)"
    for b, t in bx:
        if SI.match(t.strip()):
            problems.append(f"{name}: tick label {t!r} has an SI prefix")
        if repeated(t):
            problems.append(f"{name}: {t!r} repeats a word")
    for tag in ("title", "desc"):
        for e in root.iter(NS + tag):
            if e.text and repeated(e.text):
                problems.append(f"{name}: <{tag}> repeats a word: {repeated(e.text)!r}")
html = open(out + "/report.html", encoding="utf-8").read()
caps = re.findall(r"<figcaption>(.*?)</figcaption>", html, re.S)
assert caps, "no captions"
for c in caps:
    c = re.sub(r"<[^>]+>", "", c)
    if repeated(c):
        problems.append(f"caption repeats a word: {repeated(c)!r} in {c[:80]!r}")
for p in problems:
    print("FAIL:", p)
assert not problems, f"{len(problems)} problems"

# one conditioning measure: rcond_min in the terminal, results.json and the report
res = json.load(open(out + "/results.json"))
txt = open(run_txt).read()
assert " cond " not in txt and "smallest rcond" not in html, "an old name for the conditioning measure"
assert "rcond_min (at Hz)" in html
n = 0
for name, conf in res["configurations"].items():
    rc, hz = conf["rcond_min"], conf["rcond_min_hz"]
    m = re.search(r"^%s(?: \[baseline\])?  \(PI [^,]+, rcond_min ([0-9.e+-]+) at ([0-9.e+-]+) Hz\)$" % re.escape(name), txt, re.M)
    assert m, (name, "no rcond_min in the table")
    assert abs(float(m.group(1)) - rc) <= 5e-3 * rc and abs(float(m.group(2)) - hz) <= 1e-3 * hz, (name, m.groups(), rc, hz)
    n += 1
assert n >= 2
print(f"{figs} figures, {labels} labels: no overlaps, none on a baseline, no SI prefixes, no repeated words; rcond_min of {n} configurations agrees")
PY
