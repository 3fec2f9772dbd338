# Sparse structural plants (issue 22) against two independent routes on a
# 72-DOF free-free lattice small enough for dense algebra
# (tests/cli/data/sparse_gen.py writes M, C, K, the DOF map, the plant and
# the references):
#  (a) sparse M, C (viscous), K through UMFPACK equals the same model as a
#      dense state space x = [q; q'] (Hessenberg route, runtime/frf.c) to
#      1e-10 of each receptance column's largest entry, at five frequencies,
#      for 19 channels (grid DOFs and a direction);
#  (b) with a structural loss factor K (1 + j eta), which no state space
#      holds, against NumPy's dense complex solve of Z(w) to 1e-10;
#  (c) bad inputs: positioned errors with exit 2 (K stored `general` and not
#      symmetric, an index out of range, a DOF map shorter than the matrices,
#      a repeated DOF, a grid missing from the DOF map, entries above the
#      diagonal of a symmetric file), and an undamped plant at its natural
#      frequency: a numerical failure, exit 1;
#  (d) `rideq info` names the form;
#  (e) a study (two seats, two harmonics, an absorber, the overall rating)
#      on the sparse plant equals the same study on the state-space twin to
#      1e-10 (seat a_w, accelerations, PI).
set -eu
PATH=/usr/bin:$PATH  # Debian's python3, with python3-numpy
R=${RIDEQ:-build/rideq}
T=$(mktemp -d)
trap 'rm -rf "$T"' EXIT
fail() { echo "FAIL: $*"; exit 1; }
FN=$(python3 tests/cli/data/sparse_gen.py "$T" --singular)
FREQ=0.7,3.3,11.0,24.75,61.0
ALL=a.x,a.y,a.z,a.rx,a.ry,a.rz,b.x,b.y,b.z,b.rx,b.ry,b.rz,c.x,c.y,c.z,c.rx,c.ry,c.rz,diag
"$R" frf "$T/sparse.yaml" --drive $ALL --freq $FREQ --csv > "$T/sparse.csv" || fail "frf of the sparse plant"
"$R" frf "$T/ss.yaml" --drive $ALL --freq $FREQ --csv > "$T/ss.csv" || fail "frf of the state space"
"$R" frf "$T/sparse-eta.yaml" --drive $ALL --freq $FREQ --csv > "$T/eta.csv" || fail "frf with a loss factor"
python3 - "$T" <<'PY' || fail "receptances differ"
import csv, sys
import numpy as np
d = sys.argv[1]
def load(p):
    rows = list(csv.reader(open(p)))
    head = rows[0]
    out = {}
    for r in rows[1:]:
        f = float(r[0])
        for k in range(1, len(head), 2):
            key = head[k][:-3]  # "out/in"
            out[(f, key)] = complex(float(r[k]), float(r[k + 1]))
    return out
sp, ss, eta = load(d + "/sparse.csv"), load(d + "/ss.csv"), load(d + "/eta.csv")
assert sp.keys() == ss.keys() and len(sp) == 5 * 19 * 19, len(sp)
ref = {}
for r in csv.reader(open(d + "/reference.csv")):
    ref[(float(r[0]), r[1] + "/" + r[2])] = complex(float(r[3]), float(r[4]))
def worst(a, b):
    w = 0.0
    for f in sorted({k[0] for k in a}):
        for j in sorted({k[1].split("/")[1] for k in a}):
            keys = [k for k in a if k[0] == f and k[1].endswith("/" + j)]
            scale = max(abs(b[k]) for k in keys)
            w = max(w, max(abs(a[k] - b[k]) for k in keys) / scale)
    return w
e1, e2 = worst(sp, ss), worst(eta, ref)
print("sparse vs state space: %.3g; loss factor vs numpy: %.3g" % (e1, e2))
assert e1 < 1e-10, e1
assert e2 < 1e-10, e2
# the loss factor changes the answer (the test can fail)
assert worst(eta, ss) > 1e-3
PY
# (e) the whole study on it: seats on grids a and c, hub-like loads at b,
# an absorber between b.z and the direction channel; the sparse plant
# against its state-space twin, every configuration and distribution
cat >"$T/seats.yaml" <<EOF2
rideq: 1
kind: seatmap
seat: {use: $(pwd)/examples/seats/paper-seat.yaml, floor: floor, surface: surface}
rating: {node: surface, axes: [z]}
seats:
  - {name: S1, role: crew, floor: a}
  - {name: S2, role: passenger, floor: c}
EOF2
cat >"$T/loads.yaml" <<'EOF2'
rideq: 1
kind: loads
harmonics:
  - {frequency: 24.75, forces: {b.z: 100, b.x: 30}}
  - {frequency: 11.0, forces: {diag: 50}}
EOF2
for pl in sparse ss; do
  cat >"$T/study-$pl.yaml" <<EOF2
rideq: 1
kind: study
plant: $pl.yaml
loads: loads.yaml
seatmap: seats.yaml
configurations:
  baseline: {}
  msa:
    devices:
      - {name: a1, use: $(pwd)/examples/helicopter/msa-absorber.yaml, params: {f: 24.75, m_b: 0.5, k_s: 2.0e4}, attach: {A: b.z, B: diag}}
baseline: baseline
EOF2
  "$R" run "$T/study-$pl.yaml" -o "$T/r-$pl" --json --no-report --overall >"$T/r-$pl.json" 2>"$T/r-$pl.err" ||
    { cat "$T/r-$pl.err"; fail "run on $pl"; }
done
python3 - "$T" <<'PY' || fail "the studies differ"
import json, sys
d = sys.argv[1]
a, b = (json.load(open(f"{d}/r-{p}.json")) for p in ("sparse", "ss"))
w = 0.0
assert len(a["configurations"]) == 2
for c in a["configurations"]:
    ca, cb = a["configurations"][c], b["configurations"][c]
    w = max(w, abs(ca["pi"] - cb["pi"]) / cb["pi"])
    for s in ("S1", "S2"):
        x, y = ca["seats"][s], cb["seats"][s]
        w = max(w, abs(x["a_w"]["z"] - y["a_w"]["z"]) / y["a_w"]["z"])
        z1, z2 = x["acceleration"]["z"], y["acceleration"]["z"]
        for r1, i1, r2, i2 in zip(z1["re"], z1["im"], z2["re"], z2["im"]):
            w = max(w, abs(complex(r1, i1) - complex(r2, i2)) / abs(complex(r2, i2)))
assert w < 1e-10, w
assert a["overall"] and json.dumps(a["overall"]) != "null"
print(f"study on the sparse plant vs its state-space twin: {w:.2e}")
PY
# (d)
"$R" info "$T/sparse.yaml" | grep -q "form: sparse" || fail "info form"
"$R" info "$T/sparse.yaml" | grep -q "dofs: 72" || fail "info dofs"
# (c) bad inputs
expect() { # expect CODE PATTERN -- command...
  code=$1 pat=$2; shift 3
  set +e; "$@" > "$T/out" 2> "$T/err"; rc=$?; set -e
  [ "$rc" = "$code" ] || { cat "$T/err"; fail "exit $rc (expected $code): $*"; }
  grep -q -- "$pat" "$T/err" || { cat "$T/err"; fail "no '$pat' in the message"; }
}
mk() { mkdir -p "$T/$1"; cp "$T"/M.mtx "$T"/K.mtx "$T"/C.mtx "$T"/dofs.csv "$T"/sparse.yaml "$T/$1/"; }
# K general and not symmetric
mk ns
python3 - "$T/ns/K.mtx" <<'PY'
import sys
p = sys.argv[1]
L = open(p).read().splitlines()
body = [l.split() for l in L[3:]]
out = [L[0].replace("symmetric", "general"), L[1]]
ent = []
for i, j, v in body:
    ent.append((i, j, v))
    if i != j:
        ent.append((j, i, v))
# perturb the first off-diagonal upper entry
for k, (i, j, v) in enumerate(ent):
    if int(i) < int(j):
        ent[k] = (i, j, repr(float(v) * 1.001)); break
out.append("%s %s %d" % (L[2].split()[0], L[2].split()[1], len(ent)))
out += ["%s %s %s" % e for e in ent]
open(p, "w").write("\n".join(out) + "\n")
PY
expect 2 "K.mtx:[0-9]*:1: error: K is not symmetric: entry" -- "$R" check "$T/ns/sparse.yaml"
# an index out of range
mk oor
sed -i '4s/^[0-9]* /73 /' "$T/oor/K.mtx"
expect 2 "K.mtx:4:1: error: row index 73 is out of range 1..72" -- "$R" check "$T/oor/sparse.yaml"
# entries above the diagonal of a symmetric file
mk up
sed -i '4s/^\([0-9]*\) \([0-9]*\) /\2 \1 /' "$T/up/K.mtx"
awk 'NR==4 {split($0,a," "); if (a[1] < a[2]) ok=1} END {exit !ok}' "$T/up/K.mtx" &&
  expect 2 "K.mtx:4:1: error: entry .* is above the diagonal" -- "$R" check "$T/up/sparse.yaml"
# a DOF map shorter than the matrices
mk short
sed -i '$d' "$T/short/dofs.csv"
expect 2 "dofs.csv:73:1: error: the DOF map has 71 rows, the matrices 72 DOFs" -- "$R" check "$T/short/sparse.yaml"
# a repeated DOF
mk dup
sed -i '3s/.*/100,1/' "$T/dup/dofs.csv"
expect 2 "dofs.csv:3:1: error: grid 100 component 1 appears twice" -- "$R" check "$T/dup/sparse.yaml"
# a grid not in the DOF map
mk grid
sed -i 's/^  c: [0-9]*/  c: 999/' "$T/grid/sparse.yaml"
expect 2 "sparse.yaml:[0-9]*:6: error: grid 999 ('c') is not in the DOF map" -- "$R" check "$T/grid/sparse.yaml"
# matrices of different orders
mk order
sed -i '3s/^72 72/73 73/' "$T/order/K.mtx"
expect 2 "K.mtx:3:1: error: K is 73 x 73, M is 72 x 72" -- "$R" check "$T/order/sparse.yaml"
# modal damping is not for a sparse plant
mk md
printf 'damping: {modal: 0.02}\n' >> "$T/md/sparse.yaml"
expect 2 "sparse.yaml:[0-9]*:10: error: modal damping of a sparse plant is not supported" -- "$R" check "$T/md/sparse.yaml"
# singular at a natural frequency (undamped): a numerical failure
grep -v "C: C.mtx" "$T/sparse.yaml" > "$T/undamped.yaml"
expect 1 "is a pole of the plant" -- "$R" frf "$T/undamped.yaml" --drive a.z --freq "3,$FN"
# (e2) the same M, C, K as NASTRAN OUTPUT4 matrices (MGG, BGG, KGG) written
# by the independent writer of tests/data/nastran (formatted dense, binary
# big-endian sparse strings, binary little-endian BIGMAT): `op4:` gives the
# same bytes of `rideq frf` as the Matrix Market files
python3 - "$T" <<'PY' || fail "writing the OUTPUT4 files"
import sys
import numpy as np
sys.path.insert(0, "tests/data/nastran")
import nastran_write as nw
d = sys.argv[1]
def dense(name):
    A = open(f"{d}/{name}.mtx").read().splitlines()
    sym = "symmetric" in A[0]
    L = [l for l in A if not l.startswith("%")]
    n = int(L[0].split()[0])
    a = np.zeros((n, n))
    for l in L[1:]:
        i, j, v = l.split()
        a[int(i) - 1, int(j) - 1] = float(v)
        if sym:
            a[int(j) - 1, int(i) - 1] = float(v)
    return a
M, C, K = dense("M"), dense("C"), dense("K")
mats = [("KGG", K), ("MGG", M), ("BGG", C)]
nw.op4_ascii(f"{d}/fe-a.op4", mats, form="dense")
nw.op4_binary(f"{d}/fe-b.op4", mats, endian=">", form="sparse")
nw.op4_binary(f"{d}/fe-c.op4", mats, endian="<", form="bigmat")
PY
for v in a b c; do
  sed "s#    M: M.mtx#    op4: fe-$v.op4\n    M: MGG#; s#    K: K.mtx#    K: KGG#; s#    C: C.mtx#    C: BGG#" "$T/sparse.yaml" > "$T/op4-$v.yaml"
  grep -q "op4: fe-$v.op4" "$T/op4-$v.yaml" || fail "op4-$v.yaml"
  "$R" frf "$T/op4-$v.yaml" --drive $ALL --freq $FREQ --csv > "$T/op4-$v.csv" || fail "frf of the OUTPUT4 plant $v"
  cmp -s "$T/op4-$v.csv" "$T/sparse.csv" || fail "OUTPUT4 plant $v differs from the Matrix Market one"
done
sed "s#    K: KGG#    K: KHH#" "$T/op4-a.yaml" > "$T/op4-bad.yaml"
expect 2 "no matrix 'KHH'" -- "$R" check "$T/op4-bad.yaml"
grep -q "op4-bad.yaml:[0-9]*:[0-9]*: error" "$T/err" || { cat "$T/err"; fail "the missing matrix is not positioned"; }
# (f) the example study on the airframe of examples/airframe (its 3 504-DOF
# variant with one element per member, the grid ids of the full model):
# it runs, the plant's mass is the generator's 6588.6 kg, and the
# monolithic check refuses a sparse plant
mkdir -p "$T/ex"
cp -r examples/airframe examples/helicopter examples/absorbers examples/seats examples/occupants "$T/ex/"
rm -rf "$T/ex/airframe/sparse/fe"
python3 "$T/ex/airframe/gen_airframe.py" --elements 1 > "$T/gen.txt" || fail "gen_airframe.py --elements 1"
grep -q "^584 nodes, 3504 DOFs" "$T/gen.txt" || { cat "$T/gen.txt"; fail "the 1-element airframe"; }
"$R" run "$T/ex/airframe/sparse/study-fe.yaml" -o "$T/fe-out" --no-report > "$T/fe.txt" 2> "$T/fe.err" || { cat "$T/fe.err"; fail "the example study"; }
grep -q "^plant fe-airframe: 3504 DOFs" "$T/fe.txt" || fail "the plant line"
grep -q "^mass: plant 6588.6 kg " "$T/fe.txt" || { cat "$T/fe.txt"; fail "the plant's mass"; }
grep -c "^msa+mva " "$T/fe.txt" | grep -q 1 || fail "four configurations"
expect 2 "the monolithic check needs a dense plant; 'fe-airframe' is sparse (3504 DOFs)" -- \
  "$R" run "$T/ex/airframe/sparse/study-fe.yaml" -o "$T/fe-mono" --no-report --monolithic
# (g) active devices on the sparse plant: harmonic optimal control runs
# (the AVC example on the airframe), a device that closes a loop is
# refused at its line (no dense state space for the pole check)
sed 's#^plant: plant.yaml#plant: ../airframe/sparse/plant-fe.yaml#; s#^loads: loads.yaml#loads: ../airframe/sparse/loads-nb.yaml#' \
  "$T/ex/helicopter/study-avc.yaml" > "$T/ex/helicopter/avc-fe.yaml"
"$R" run "$T/ex/helicopter/avc-fe.yaml" -o "$T/avc-out" --no-report > "$T/avc.txt" 2> "$T/avc.err" || { cat "$T/avc.err"; fail "the AVC study on the sparse plant"; }
grep -q "^avc+msa " "$T/avc.txt" || fail "the AVC configurations"
sed -n '/^configurations:/q;p' "$T/ex/helicopter/avc-fe.yaml" > "$T/ex/helicopter/loop-fe.yaml"
cat >> "$T/ex/helicopter/loop-fe.yaml" <<'EOF2'
configurations:
  baseline: {}
  loop:
    devices:
      - name: ctl
        sensors: [{channel: CKPT1.z, quantity: velocity}]
        actuators: [frame_fl.z]
        transfer: {num: [[[150]]], den: [[[1, 40]]]}
baseline: baseline
EOF2
expect 2 "device 'ctl' closes a loop, and the closed-loop poles of a sparse plant are not computed" -- \
  "$R" check "$T/ex/helicopter/loop-fe.yaml"
grep -q "loop-fe.yaml:[0-9]*:9: error: device 'ctl'" "$T/err" || { cat "$T/err"; fail "the error is not at the device's line"; }
echo "sparse plant: ok"
