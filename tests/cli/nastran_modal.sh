# Modal plants from NASTRAN data (issue 24): OUTPUT4 (formatted and binary,
# both byte orders, single and double precision, dense, sparse and BIGMAT
# columns) and punch eigenvectors, written by the independent writer
# tests/data/nastran/nastran_write.py from the format description, against
#  (1) the same plant in rideq's native modal form (frequencies, masses and
#      shapes the writer's numbers give, as the file holds them): the
#      receptances of `rideq frf` agree to 1e-12 (they come out the same bits);
#  (2) the full model the modes came from (a 25-DOF M, K with one rigid-body
#      mode; 4 grids and a scalar point), solved directly: all modes give its
#      receptance at the channels to 1e-10;
#  (3) positioned errors for missing grids, components and modes, bad and
#      truncated files.
set -eu
PATH=/usr/bin:$PATH  # Debian's python3, with python3-numpy and scipy
R=${RIDEQ:-build/rideq}
T=$(mktemp -d)
trap 'rm -rf "$T"' EXIT
fail() { echo "FAIL: $*"; exit 1; }
W=$(cd "$(dirname "$0")/../data/nastran" && pwd)
python3 - "$T" "$W" <<'PY'
import sys, json
import numpy as np
import scipy.linalg as sl
d, wdir = sys.argv[1], sys.argv[2]
sys.path.insert(0, wdir)
import nastran_write as nw
rng = np.random.default_rng(24)
pts = [(1201, "G"), (1202, "G"), (1203, "G"), (1204, "G"), (5001, "S")]
n = 25
B = rng.standard_normal((n, n - 1)) * 60.0
K = B @ B.T                                   # rank n - 1: one rigid-body mode
A = rng.standard_normal((n, n)) * 0.05
M = np.diag(rng.uniform(0.5, 3.0, n)) + A @ A.T
lam, Phi = sl.eigh(K, M)                     # mass-normalised: Phi^T M Phi = I
Phi = Phi * np.sign(Phi[0])                  # a sign convention, any is fine
mu = rng.uniform(0.5, 4.0, n)                # generalized masses of a second normalisation
# channels: grid 1203 T3, 1201 R2, scalar point 5001, 1204 T1
chan = [("strut", 1203, "T3"), ("G1201.R2", 1201, "R2"), ("S5001", 5001, None), ("G1204.T1", 1204, "T1")]
def row(g, c):
    r = 0
    for pid, ty in pts:
        if pid == g:
            return r + (0 if c is None else ["T1", "T2", "T3", "R1", "R2", "R3"].index(c))
        r += 6 if ty == "G" else 1
rows = [row(g, c) for _, g, c in chan]
inputs = "inputs:\n" + "".join(
    f"  - {{name: {nm}, grid: {g}" + (f", component: {c}}}\n" if c else "}\n") if nm == "strut" else
    f"  - {{grid: {g}" + (f", component: {c}}}\n" if c else "}\n") for nm, g, c in chan)
names = [nm for nm, _, _ in chan]
def freqs(l):
    lmax = np.abs(l).max()
    return [0.0 if abs(x) <= 1e-8 * lmax else float(np.sqrt(x) / (2 * np.pi)) for x in l]
def native(name, l, shapes, masses=None):
    with open(f"{d}/{name}_shapes.csv", "w") as f:
        for r in rows:
            f.write(", ".join(repr(float(v)) for v in shapes[r]) + "\n")
    ms = f"    masses: [{', '.join(repr(float(x)) for x in masses)}]\n" if masses is not None else ""
    open(f"{d}/{name}_native.yaml", "w").write(f"""rideq: 1
kind: plant
source:
  modal:
    frequencies: [{", ".join(repr(x) for x in freqs(l))}]
{ms}    damping: 0.02
    shapes: {name}_shapes.csv
inputs: [{", ".join(names)}]
""")
def nastran(name, body):
    open(f"{d}/{name}.yaml", "w").write(f"""rideq: 1
kind: plant
source:
  modal:
    nastran:
{body}    damping: 0.02
{inputs}""")
grids = "      grids: [1201, 1202, 1203, 1204, {spoint: 5001}]\n"
# A: formatted, dense; eigenvalues as a column vector; all modes, mass-normalised
nw.op4_ascii(f"{d}/a.op4", [("PHG", Phi), ("LAMA", lam.reshape(-1, 1))], form="dense")
nastran("a", "      op4: a.op4\n      shapes: PHG\n      eigenvalues: LAMA\n" + grids)
native("a", lam, Phi)
# B: binary little-endian double, sparse strings; generalized masses MHH and
# stiffness KHH (diagonal, written sparse); the first 10 modes
Pg = Phi * np.sqrt(mu)
KHH, MHH = np.diag(mu * lam), np.diag(mu)
nw.op4_binary(f"{d}/b.op4", [("KHH", KHH), ("PHG", Pg), ("MHH", MHH)], endian="<", form="sparse")
nastran("b", "      op4: b.op4\n      shapes: phg\n      stiffness: KHH\n      masses: MHH\n      modes: 10\n" + grids)
native("b", (mu * lam / mu)[:10], Pg[:, :10], mu[:10])
# C: binary big-endian double, BIGMAT; eigenvalues a row vector; modes 2, 5, 7;
# a complex matrix before the ones read (skipped)
Z = rng.standard_normal((3, 4)) + 1j * rng.standard_normal((3, 4))
nw.op4_binary(f"{d}/c.op4", [("KAA", Z), ("LAMA", lam.reshape(1, -1)), ("PHG", Phi)], endian=">", form="bigmat")
nastran("c", "      op4: c.op4\n      shapes: PHG\n      eigenvalues: LAMA\n      modes: [2, 5, 7]\n" + grids)
sel = [1, 4, 6]
native("c", lam[sel], Phi[:, sel])
# D: binary little-endian single precision, dense
nw.op4_binary(f"{d}/d.op4", [("PHG", Phi), ("LAMA", lam.reshape(-1, 1))], endian="<", single=True)
nastran("d", "      op4: d.op4\n      shapes: PHG\n      eigenvalues: LAMA\n" + grids)
native("d", lam.astype(np.float32).astype(float), Phi.astype(np.float32).astype(float))
# E: formatted BIGMAT and non-BIGMAT strings: KHH, MHH; all modes
nw.op4_ascii(f"{d}/e1.op4", [("PHG", Pg), ("KHH", KHH)], form="bigmat")
nw.op4_ascii(f"{d}/e2.op4", [("MHH", MHH)], form="sparse")
with open(f"{d}/e.op4", "w") as f:
    f.write(open(f"{d}/e1.op4").read() + open(f"{d}/e2.op4").read())
nastran("e", "      op4: e.op4\n      shapes: PHG\n      stiffness: KHH\n      masses: MHH\n" + grids)
native("e", mu * lam / mu, Pg, mu)
# F: punch, two subcases; the second's modes (scaled shapes, other eigenvalues) asked for
lam2 = lam * 1.21
nw.punch(f"{d}/f.pch", [(1, pts, lam, Phi), (2, pts, lam2, 1.1 * Phi)])
nastran("f1", "      punch: f.pch\n")
nastran("f2", "      punch: f.pch\n      subcase: 2\n      modes: [3, 4, 25]\n")
pv = np.vectorize(nw.punch_value)
native("f1", np.array([nw.punch_eigenvalue(x) for x in lam]), pv(Phi))
sel = [2, 3, 24]
native("f2", np.array([nw.punch_eigenvalue(x) for x in lam2[sel]]), pv(1.1 * Phi)[:, sel])
# the full model's receptance at the channels (C = M Phi diag(2 zeta w) Phi^T M)
w = np.sqrt(np.clip(lam, 0, None)); w[0] = 0.0
C = M @ Phi @ np.diag(2 * 0.02 * w) @ Phi.T @ M
el = [x for x in freqs(lam) if x > 0]
fr = [0.3 * el[0], 0.5 * (el[0] + el[1]), 1.7 * el[2], 0.9 * el[-1], 1.4 * el[-1]]
H = []
for x in fr:
    om = 2 * np.pi * x
    G = np.linalg.inv(K - om * om * M + 1j * om * C)
    H.append([[G[ri, rj] for rj in rows] for ri in rows])
json.dump({"freq": fr, "H_re": np.real(H).tolist(), "H_im": np.imag(H).tolist(), "names": names},
          open(f"{d}/full.json", "w"))
open(f"{d}/freq", "w").write(",".join(repr(x) for x in fr))
PY
F=$(cat "$T/freq")
for c in a b c d e f1 f2; do
  "$R" check "$T/$c.yaml" 2>"$T/$c.err" || { cat "$T/$c.err"; fail "check $c"; }
  [ ! -s "$T/$c.err" ] || { cat "$T/$c.err"; fail "$c warns"; }
  "$R" frf "$T/$c.yaml" --drive all --freq "$F" --json >"$T/$c.json" || fail "frf $c"
  "$R" frf "$T/${c}_native.yaml" --drive all --freq "$F" --json >"$T/${c}_native.json" || fail "frf ${c}_native"
done
python3 - "$T" <<'PY'
import json, sys
import numpy as np
d = sys.argv[1]
def H(path):
    j = json.load(open(path))
    return {(r["drive"], r["output"]): np.array(r["re"]) + 1j * np.array(r["im"]) for r in j["responses"]}
worst = {}
for c in ("a", "b", "c", "d", "e", "f1", "f2"):
    a, b = H(f"{d}/{c}.json"), H(f"{d}/{c}_native.json")
    assert a.keys() == b.keys() and len(a) == 16, (c, sorted(a))
    e = max(float(np.max(np.abs(a[k] - b[k]) / np.abs(b[k]))) for k in a)
    same = all(np.array_equal(a[k], b[k]) for k in a)
    assert e <= 1e-12, (c, e)
    worst[c] = (e, same)
print("NASTRAN plant vs the native modal form, max relative difference (bit-identical):",
      ", ".join(f"{c} {e:.1e}{' (same bits)' if s else ''}" for c, (e, s) in worst.items()))
full = json.load(open(f"{d}/full.json"))
a = H(f"{d}/a.json")
Hf = np.array(full["H_re"]) + 1j * np.array(full["H_im"])
names = full["names"]
e = 0.0
for i, o in enumerate(names):
    for j, dr in enumerate(names):
        e = max(e, float(np.max(np.abs(a[(dr, o)] - Hf[:, i, j]) / np.abs(Hf[:, i, j]))))
assert e < 1e-10, e
print(f"all 25 modes (OUTPUT4, formatted) vs the full model solved directly: {e:.1e}")
PY

# ---- errors --------------------------------------------------------------------------------
# expect NAME 'first line of stderr' (exit status 2)
expect() {
  name=$1; want=$2
  set +e
  "$R" check "$T/$name.yaml" 2>"$T/$name.err"
  rc=$?
  set -e
  got=$(head -n 1 "$T/$name.err" | sed "s|$T/||g")
  [ "$rc" = 2 ] || { cat "$T/$name.err"; fail "$name: exit $rc, expected 2"; }
  [ "$got" = "$want" ] || { cat "$T/$name.err"; fail "$name: got '$got', expected '$want'"; }
}
sed 's/grid: 1204, component: T1/grid: 1299, component: T1/' "$T/a.yaml" >"$T/x_grid.yaml"
expect x_grid "x_grid.yaml:15:12: error: no point 1299 in 'grids:'"
sed 's/grid: 1204, component: T1/grid: 1299, component: T1/' "$T/f1.yaml" >"$T/x_pgrid.yaml"
expect x_pgrid "x_pgrid.yaml:12:12: error: no point 1299 in the punch file"
sed 's/{grid: 5001}/{grid: 5001, component: T3}/' "$T/a.yaml" >"$T/x_comp.yaml"
expect x_comp "x_comp.yaml:14:29: error: point 5001 is a scalar point: it has no component T3"
sed 's/{grid: 1201, component: R2}/{grid: 1201}/' "$T/f1.yaml" >"$T/x_nocomp.yaml"
expect x_nocomp "x_nocomp.yaml:10:5: error: grid 1201 needs a component (T1, T2, T3, R1, R2, R3)"
sed 's/modes: \[2, 5, 7\]/modes: [2, 26, 7]/' "$T/c.yaml" >"$T/x_mode.yaml"
expect x_mode "x_mode.yaml:9:18: error: no mode 26 in the file (it has 25)"
sed 's/modes: 10/modes: 40/' "$T/b.yaml" >"$T/x_nmodes.yaml"
expect x_nmodes "x_nmodes.yaml:10:14: error: 40 modes asked for, the file has 25"
sed 's/modes: \[3, 4, 25\]/modes: [3, 4, 26]/' "$T/f2.yaml" >"$T/x_pmode.yaml"
expect x_pmode "x_pmode.yaml:8:21: error: no mode 26 in the file (its 25 modes are numbered 1 to 25)"
sed 's/grids: \[1201, /grids: [/' "$T/a.yaml" >"$T/x_grids.yaml"
expect x_grids "x_grids.yaml:9:14: error: 'grids:' give 19 rows (6 per grid, 1 per scalar point), matrix 'PHG' has 25"
sed 's/shapes: PHG/shapes: PHX/' "$T/c.yaml" >"$T/x_name.yaml"
expect x_name "x_name.yaml:7:15: error: the mode shapes: no matrix 'PHX' in 'c.op4' (its matrices: KAA, LAMA, PHG)"
sed 's/shapes: PHG/shapes: KAA/' "$T/c.yaml" >"$T/x_cplx.yaml"
expect x_cplx "x_cplx.yaml:7:15: error: the mode shapes: matrix 'KAA' is complex (type 4); rideq reads real modes"
# a damaged number in the formatted file: its line and column
python3 - "$T" <<'PY'
import sys
d = sys.argv[1]
L = open(f"{d}/a.op4").read().split("\n")
L[5] = L[5][:23] + " 1.23456789012345XYE+00" + L[5][46:]
open(f"{d}/bad.op4", "w").write("\n".join(L))
b = open(f"{d}/b.op4", "rb").read()
open(f"{d}/trunc.op4", "wb").write(b[:-30])
bb = bytearray(b); bb[32 + 4 + 24] ^= 0x40         # the trailing length of the second record
open(f"{d}/marker.op4", "wb").write(bytes(bb))
P = open(f"{d}/f.pch").read().split("\n")
del P[8]                                           # the first -CONT- line
open(f"{d}/nocont.pch", "w").write("\n".join(P))
PY
sed 's/op4: a.op4/op4: bad.op4/' "$T/a.yaml" >"$T/x_num.yaml"
expect x_num "bad.op4:6:24: error: column 1 of matrix 'PHG': expected a number in columns 24-46 (3 per line), got '1.23456789012345XYE+00'"
sed 's/op4: b.op4/op4: trunc.op4/' "$T/b.yaml" >"$T/x_trunc.yaml"
expect x_trunc "x_trunc.yaml:9:15: error: the generalized masses: record 80 (byte 7320): the file ends inside a column record of matrix 'MHH' (the record needs 28 more bytes, 26 are left)"
sed 's/op4: b.op4/op4: marker.op4/' "$T/b.yaml" >"$T/x_marker.yaml"
expect x_marker "x_marker.yaml:7:15: error: the mode shapes: record 2 (byte 32): a column record of matrix 'KHH': the record's trailing length 88 differs from its leading length 24 (not a Fortran unformatted file, or a damaged one)"
sed 's/punch: f.pch/punch: nocont.pch/' "$T/f1.yaml" >"$T/x_cont.yaml"
expect x_cont "nocont.pch:9:1: error: expected the '-CONT-' line with R1 R2 R3 of grid 1201"
echo "nastran_modal: ok"
