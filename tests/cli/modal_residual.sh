# Residual flexibility of modal plants (issue 24) against the full model it
# came from: a 6-DOF spring-mass chain with Rayleigh damping C = a M + b K,
# its modes from numpy's symmetric eigensolver, its receptance by a direct
# complex solve of (K - w^2 M + j w C) x = f.
#  (a) all 6 modes: the modal plant equals the full model to 1e-10;
#  (b) 2 modes + the exact residual K^-1 - sum_2 phi phi^T / w^2, given as
#      `residual:` and computed by rideq from `static:` K^-1: exact at zero
#      frequency (1e-12 at 1e-12 Hz) and far closer than without it below
#      the third mode; the state-space export carries it as D;
#  (c) a free chain (one rigid-body mode) with `static:` its elastic
#      flexibility P G_c P^T (inertia-relief projector P = I - r r^T M, a second route to
#      sum over every elastic mode of phi phi^T / w^2);
#  (d) the truncation warnings: `residual: false` with 2 modes warns, the
#      corrected plant does not; a harmonic above half the highest retained
#      mode warns in a study.
set -eu
PATH=/usr/bin:$PATH  # Debian's python3, with python3-numpy
R=${RIDEQ:-build/rideq}
T=$(mktemp -d)
trap 'rm -rf "$T"' EXIT
fail() { echo "FAIL: $*"; exit 1; }
python3 - "$T" <<'PY'
import numpy as np, sys, json
d = sys.argv[1]
m = np.array([12.0, 8.0, 10.0, 6.0, 9.0, 5.0])
k = np.array([4.0e4, 2.5e4, 3.0e4, 1.8e4, 2.2e4, 1.5e4])  # ground-1, 1-2, ..., 5-6
n = len(m)
def chain(grounded):
    K = np.zeros((n, n))
    for i in range(n):
        if i == 0:
            if grounded: K[0, 0] += k[0]
        else:
            K[i - 1, i - 1] += k[i]; K[i, i] += k[i]; K[i - 1, i] -= k[i]; K[i, i - 1] -= k[i]
    return K
M = np.diag(m)
def modes(K):
    # M^-1/2 K M^-1/2 = U diag(w^2) U^T, Phi = M^-1/2 U (mass-normalised)
    Mh = np.diag(1 / np.sqrt(m))
    w2, U = np.linalg.eigh(Mh @ K @ Mh)
    w2[np.abs(w2) < 1e-9 * w2.max()] = 0.0
    return np.sqrt(w2), Mh @ U
chans = [f"x{i + 1}" for i in range(n)]
def csv(path, A):
    with open(path, "w") as f:
        for row in np.atleast_2d(A):
            f.write(", ".join(repr(float(v)) for v in row) + "\n")
def plant(name, w, Phi, zeta, extra=""):
    csv(f"{d}/{name}_shapes.csv", Phi)
    open(f"{d}/{name}.yaml", "w").write(f"""rideq: 1
kind: plant
source:
  modal:
    frequencies: [{", ".join(repr(float(x / (2 * np.pi))) for x in w)}]
    damping: [{", ".join(repr(float(z)) for z in zeta)}]
    shapes: {name}_shapes.csv
{extra}inputs: [{", ".join(chans)}]
""")
a_r, b_r = 0.8, 2.0e-4
cases = {}
for grounded in (True, False):
    K = chain(grounded)
    a = a_r if grounded else 0.0   # a free chain: C = b K leaves the rigid mode undamped
    C = a * M + b_r * K
    w, Phi = modes(K)
    zeta = np.array([(a / wk + b_r * wk) / 2 if wk > 0 else 0.0 for wk in w])
    tag = "g" if grounded else "f"
    if grounded:
        G = np.linalg.inv(K)
        plant("all", w, Phi, zeta)
    else:
        # elastic flexibility by inertia relief: ground DOF 1, project out the rigid motion
        Gc = np.zeros((n, n)); Gc[1:, 1:] = np.linalg.inv(K[1:, 1:])
        r = np.ones(n) / np.sqrt(m.sum())            # the mass-normalised rigid-body mode
        P = np.eye(n) - np.outer(r, r) @ M
        G = P @ Gc @ P.T
        el = w > 0
        G2 = (Phi[:, el] / w[el] ** 2) @ Phi[:, el].T
        assert np.abs(G - G2).max() < 1e-12 * np.abs(G).max(), "inertia-relief flexibility"
    keep = [0, 1] if grounded else [0, 1, 2]          # 2 elastic modes (the free chain: + its rigid mode)
    wk, Pk, zk = w[keep], Phi[:, keep], zeta[keep]
    el = wk > 0
    Rres = G - (Pk[:, el] / wk[el] ** 2) @ Pk[:, el].T
    csv(f"{d}/{tag}_static.csv", G)
    csv(f"{d}/{tag}_residual.csv", Rres)
    plant(f"{tag}_trunc", wk, Pk, zk)
    plant(f"{tag}_res", wk, Pk, zk, f"    residual: {tag}_residual.csv\n")
    plant(f"{tag}_static", wk, Pk, zk, f"    static: {tag}_static.csv\n")
    plant(f"{tag}_check", wk, Pk, zk, f"    static: {tag}_static.csv\n    residual: false\n")
    share = np.diag(G - Rres) / np.diag(G)            # captured share per channel
    cases[tag] = {"w": w.tolist(), "K": K.tolist(), "C": C.tolist(), "G": G.tolist(),
                  "share": float(share.min()), "worst": chans[int(share.argmin())], "low": int((share < 0.9).sum())}
json.dump({"m": m.tolist(), "cases": cases}, open(f"{d}/model.json", "w"))
PY
for p in all g_trunc g_res g_static f_trunc f_res f_static; do
  "$R" check "$T/$p.yaml" 2>"$T/$p.err" || { cat "$T/$p.err"; fail "check $p"; }
  [ ! -s "$T/$p.err" ] || { cat "$T/$p.err"; fail "$p warns"; }
done
# frequencies: zero (1e-12 Hz) and a few across the modes, per case
freqs() {
  python3 -c "
import json, math
w = json.load(open('$T/model.json'))['cases']['$1']['w']
f = [x / (2 * math.pi) for x in w]
e = [x for x in f if x > 0]
print(','.join(repr(v) for v in [1e-12, 0.1 * e[0], 0.5 * e[0], 0.5 * (e[0] + e[1]), 0.9 * e[1], 0.5 * e[2], 0.8 * e[2], 1.3 * e[2]]))"
}
FG=$(freqs g)
FF=$(freqs f | cut -d, -f2-)   # a free plant has no zero-frequency receptance
for p in all g_trunc g_res g_static; do
  "$R" frf "$T/$p.yaml" --drive all --freq "$FG" --json >"$T/$p.json" || fail "frf $p"
done
for p in f_trunc f_res f_static; do
  "$R" frf "$T/$p.yaml" --drive all --freq "$FF" --json >"$T/$p.json" || fail "frf $p"
done
python3 - "$T" <<'PY'
import json, sys
import numpy as np
d = sys.argv[1]
model = json.load(open(f"{d}/model.json"))
M = np.diag(model["m"])
n = M.shape[0]
def H(path):
    j = json.load(open(f"{path}"))
    f = np.array(j["frequency_hz"])
    out = {}
    for r in j["responses"]:
        i, c = int(r["output"][1:]) - 1, int(r["drive"][1:]) - 1
        out[(i, c)] = np.array(r["re"]) + 1j * np.array(r["im"])
    nf = len(next(iter(out.values())))
    Hm = np.zeros((nf, n, n), complex)
    for (i, c), v in out.items(): Hm[:, i, c] = v
    return f, Hm
def full(case, f):
    K, C = np.array(case["K"]), np.array(case["C"])
    return np.array([np.linalg.solve(K - (2 * np.pi * x) ** 2 * M + 2j * np.pi * x * C, np.eye(n)) for x in f])
def err(A, B):  # relative Frobenius error per frequency
    return np.array([np.linalg.norm(A[k] - B[k]) / np.linalg.norm(B[k]) for k in range(len(A))])
for tag in ("g", "f"):
    case = model["cases"][tag]
    f, Ht = H(f"{d}/{tag}_trunc.json")
    _, Hr = H(f"{d}/{tag}_res.json")
    _, Hs = H(f"{d}/{tag}_static.json")
    Hf = full(case, f)
    if tag == "g":
        Hf[0] = np.array(case["G"])   # zero frequency: the static flexibility K^-1
        _, Ha = H(f"{d}/all.json")
        ea = err(Ha, full(case, f)).max()
        assert ea < 1e-10, f"all modes vs full model: {ea}"
        print(f"(a) all 6 modes vs the full model: {ea:.2e}")
    et, er, es = err(Ht, Hf), err(Hr, Hf), err(Hs, Hf)
    assert np.abs(er - es).max() < 1e-9, "residual given vs computed from static"
    label = "grounded" if tag == "g" else "free"
    print(f"({'b' if tag == 'g' else 'c'}) {label} chain, 2 elastic modes, relative Frobenius error of the channel receptance:")
    print("    f/Hz            without residual   with residual")
    for x, a, b in zip(f, et, er): print(f"    {x:<15.6g} {a:<18.3e} {b:.3e}")
    if tag == "g":
        assert er[0] < 1e-12, f"zero frequency with residual: {er[0]}"
        assert et[0] > 1e-3, "without the residual the static flexibility is missed"
    # well below the first omitted mode (the third elastic one) the residual
    # helps at least tenfold, up to 0.65 of it threefold; above it, nothing
    e3 = [x for x in case["w"] if x > 0][2] / (2 * np.pi)
    for x, a, b in zip(f, et, er):
        if x < 0.25 * e3: assert b < 0.1 * a, (x, a, b)
        elif x < 0.65 * e3: assert b < a / 3, (x, a, b)
PY
# the state-space export of the corrected plant carries the residual as D
"$R" export "$T/g_static.yaml" -o "$T/ss.mtx" >/dev/null || fail "export"
"$R" frf "$T/ss.mtx.yaml" --drive all --freq "$FG" --json >"$T/ss.json" || fail "frf export"
python3 - "$T" <<'PY'
import json, sys
d = sys.argv[1]
a, b = (json.load(open(f"{d}/{p}.json")) for p in ("g_static", "ss"))
ra = {(r["drive"], r["output"]): r for r in a["responses"]}
worst = 0
for r in b["responses"]:
    s = ra[(r["drive"], r["output"])]
    for x1, y1, x2, y2 in zip(s["re"], s["im"], r["re"], r["im"]):
        worst = max(worst, abs(complex(x1, y1) - complex(x2, y2)) / abs(complex(x1, y1)))
assert len(b["responses"]) == 36 and worst < 1e-9, worst
print(f"exported state space (D = residual) vs modal plant: {worst:.2e}")
PY
# the residual from a MAT-file variable: the export's D (MAT v5) is R
"$R" export "$T/g_static.yaml" -o "$T/ss.mat" >/dev/null || fail "export mat"
sed 's|    static: g_static.csv|    residual: {mat: ss.mat, variable: D}|' "$T/g_static.yaml" >"$T/g_mat.yaml"
"$R" frf "$T/g_mat.yaml" --drive all --freq "$FG" --json >"$T/g_mat.json" || fail "frf g_mat"
python3 - "$T" <<'PY'
import json, sys
d = sys.argv[1]
a, b = (json.load(open(f"{d}/{p}.json")) for p in ("g_static", "g_mat"))
w = max(abs(complex(x1, y1) - complex(x2, y2)) / abs(complex(x1, y1))
        for r, q in zip(a["responses"], b["responses"]) for x1, y1, x2, y2 in zip(r["re"], r["im"], q["re"], q["im"]))
assert len(b["responses"]) == 36 and w == 0, ("residual from the MAT-file", w)
PY
# a study on the corrected plant: the interface path (receptances + R)
# against the monolithic one (z = [q; r], r = R f), a seat on the last
# channel and an absorber between x2 and x4
sed 's/inputs: \[x1, x2, x3, x4, x5, x6\]/inputs: [x1, x2, x3, x4, x5, S1.z]/' "$T/g_static.yaml" >"$T/sp.yaml"
cat >"$T/seats.yaml" <<EOF
rideq: 1
kind: seatmap
seat: {use: $(pwd)/examples/seats/paper-seat.yaml, floor: floor, surface: surface}
rating: {node: surface, axes: [z]}
seats:
  - {name: S1, role: crew, floor: S1}
EOF
cat >"$T/loads.yaml" <<EOF
rideq: 1
kind: loads
harmonics:
  - {frequency: 1.5, forces: {x1: 100}}
  - {frequency: 3.5, forces: {x1: 80, x3: 40}}
EOF
cat >"$T/study.yaml" <<EOF
rideq: 1
kind: study
plant: sp.yaml
loads: loads.yaml
seatmap: seats.yaml
configurations:
  baseline: {}
  msa:
    devices:
      - {name: a1, use: $(pwd)/examples/helicopter/msa-absorber.yaml, params: {f: 3.5, m_b: 2, k_s: 2.5e4}, attach: {A: x2, B: x4}}
baseline: baseline
EOF
"$R" run "$T/study.yaml" -o "$T/ri" --json --no-report >"$T/ri.json" 2>"$T/ri.err" || { cat "$T/ri.err"; fail "run"; }
"$R" run "$T/study.yaml" -o "$T/rm" --json --no-report --monolithic >"$T/rm.json" 2>/dev/null || fail "run --monolithic"
python3 - "$T" <<'PY'
import json, sys
d = sys.argv[1]
a, b = (json.load(open(f"{d}/{p}.json")) for p in ("ri", "rm"))
w = 0.0
for c in a["configurations"]:
    x, y = a["configurations"][c]["seats"]["S1"], b["configurations"][c]["seats"]["S1"]
    z1, z2 = x["acceleration"]["z"], y["acceleration"]["z"]
    for r1, i1, r2, i2 in zip(z1["re"], z1["im"], z2["re"], z2["im"]):
        w = max(w, abs(complex(r1, i1) - complex(r2, i2)) / abs(complex(r1, i1)))
assert len(a["configurations"]) == 2 and w < 1e-9, w
print(f"study on the corrected plant, interface vs monolithic: {w:.2e}")
PY
# (d) the truncation check.  The share: the uncorrected 2-mode plant warns
# with the share numpy computes, the corrected one (checked above) not.
for tag in g f; do
  "$R" check "$T/${tag}_check.yaml" 2>"$T/w" || fail "check ${tag}_check"
  want=$(python3 -c "
import json; c = json.load(open('$T/model.json'))['cases']['$tag']
print('%.3g %% of the static flexibility at channel \'%s\' (%d of 6 channels below 90 %%)' % (100 * c['share'], c['worst'], c['low']))")
  grep -q "^$T/${tag}_check.yaml:8:13: warning: the 2 retained elastic modes capture only $want, and no residual is applied\$" "$T/w" ||
    { cat "$T/w"; echo "want: $want"; fail "share warning ${tag}"; }
done
# The harmonics: 3.5 Hz is 0.57 of the highest retained mode (6.14 Hz):
# warned on the plant's frequencies, with or without the residual
grep -q "^$T/sp.yaml:5:18: warning: the study evaluates harmonics up to 3.5 Hz, 0.57 of the highest retained mode (mode 2, 6.13966 Hz), above the 0.5 up to which the 2 retained modes and the residual flexibility are trusted\$" "$T/ri.err" ||
  { cat "$T/ri.err"; fail "harmonic warning"; }
[ "$(grep -c warning "$T/ri.err")" -eq 1 ] || fail "one warning"
# at 1.5 Hz only (0.24 of it): no warning on the corrected plant; the
# uncorrected one (residual: false) still warns of its share, once
sed 's/^  - {frequency: 3.5.*//' "$T/loads.yaml" >"$T/loads2.yaml"
sed 's/loads: loads.yaml/loads: loads2.yaml/' "$T/study.yaml" >"$T/study2.yaml"
"$R" check "$T/study2.yaml" 2>"$T/w" || fail "check study2"
[ ! -s "$T/w" ] || { cat "$T/w"; fail "study2 warns"; }
sed 's/inputs: \[x1, x2, x3, x4, x5, x6\]/inputs: [x1, x2, x3, x4, x5, S1.z]/' "$T/g_check.yaml" >"$T/sp.yaml"
"$R" check "$T/study2.yaml" 2>"$T/w" || fail "check study2 uncorrected"
[ "$(grep -c warning "$T/w")" -eq 1 ] && grep -q "^$T/sp.yaml:8:13: warning: the 2 retained elastic modes capture only" "$T/w" ||
  { cat "$T/w"; fail "study2 uncorrected warns of its share only"; }
# `rideq info` reports every channel's share (against its schema and numpy)
for p in g_res g_static f_check; do "$R" info "$T/$p.yaml" --json >"$T/$p.info" 2>/dev/null || fail "info $p"; done
"$R" info "$T/g_trunc.yaml" --json >"$T/g_trunc.info" || fail "info g_trunc"
python3 - "$T" <<'PY'
import json, sys
import jsonschema
import numpy as np
d = sys.argv[1]
schema = json.load(open("schemas/info.output.schema.json"))
model = json.load(open(f"{d}/model.json"))
for p, residual in (("g_res", "given"), ("g_static", "computed"), ("f_check", "none"), ("g_trunc", "none")):
    doc = json.load(open(f"{d}/{p}.info"))
    jsonschema.validate(doc, schema)
    t = doc["truncation"]
    assert t["residual"] == residual, (p, t)
    case = model["cases"][p[0]]
    assert abs(t["highest_mode_hz"] - case["w"][2 if p[0] == "f" else 1] / (2 * np.pi)) < 1e-12 * t["highest_mode_hz"]
    if p == "g_trunc":
        assert "static_share" not in t
        continue
    worst = min(t["static_share"], key=t["static_share"].get)
    assert worst == case["worst"] and abs(t["static_share"][worst] - case["share"]) < 1e-12, (p, t)
print("info: shares and highest modes agree")
PY
echo "modal residual ok"
