# `rideq frf` of a state-space plant: the modal form ("method":
# "eigenvectors") is chosen for many frequencies and the Hessenberg path for
# few (rq_frf_modal_pays); the two agree with each other and with the exact
# response of a plant built from known poles and eigenvectors
# (A = T L T^-1, G = C T (jw - L)^-1 T^-1 B, numpy) to 1e-10; a defective
# A (a Jordan block) and a cluster of two poles with nearly parallel
# eigenvectors fall back to the Hessenberg path even when the modal form
# is asked for (RQ_FRF_PATH=eigenvectors), with the same bytes.
set -eu
PATH=/usr/bin:$PATH
R=${RIDEQ:-build/rideq}
T=$(mktemp -d)
trap 'rm -rf "$T"' EXIT
python3 -c 'import numpy' 2>/dev/null || { echo "frf_method: skipped, no numpy"; exit 77; }
python3 - "$T" <<'PY'
import sys
import numpy as np
d = sys.argv[1]
rng = np.random.default_rng(2101)
def mtx(name, M):
    with open("%s/%s.mtx" % (d, name), "w") as f:
        f.write("%%%%MatrixMarket matrix array real general\n%d %d\n" % M.shape)
        for x in M.T.ravel():
            f.write("%.17g\n" % x)
def plant(tag, A, B, C):
    mtx(tag + "_A", A); mtx(tag + "_B", B); mtx(tag + "_C", C)
    with open("%s/%s.yaml" % (d, tag), "w") as f:
        f.write("rideq: 1\nkind: plant\nname: %s\nsource:\n"
                "  statespace: {A: %s_A.mtx, B: %s_B.mtx, C: %s_C.mtx}\n"
                "inputs: [%s]\noutputs: [%s]\n" % (tag, tag, tag, tag,
                ", ".join("u%d" % i for i in range(B.shape[1])), ", ".join("y%d" % i for i in range(C.shape[0]))))
# 40 states: 20 modes 1-40 Hz, 1-3 % damping, T = I + 0.2 R
n, m, p = 40, 3, 4
L = np.zeros((n, n))
for k in range(n // 2):
    w = 2 * np.pi * 40 ** rng.random(); z = 0.01 + 0.02 * rng.random(); wd = w * np.sqrt(1 - z * z)
    L[2*k:2*k+2, 2*k:2*k+2] = [[-z * w, wd], [-wd, -z * w]]
Tm = np.eye(n) + 0.2 * rng.uniform(-1, 1, (n, n))
A = Tm @ L @ np.linalg.inv(Tm)
B = rng.uniform(-1, 1, (n, m)); C = rng.uniform(-1, 1, (p, n))
plant("ss", A, B, C)
f = np.logspace(0, np.log10(50), 600)
np.savetxt(d + "/freqs", f, fmt="%.17g", newline=",")
CT, TB = C @ Tm, np.linalg.solve(Tm, B)
G = np.array([CT @ np.linalg.solve(2j * np.pi * x * np.eye(n) - L, TB) for x in f])
np.save(d + "/exact.npy", G)
# 4 states: a Jordan block [-3 1; 0 -3], then two poles 1e-9 apart coupled
# by 1e3, rotated by a Householder reflector
for tag, J in (("jordan", [[-3, 1, 0, 0], [0, -3, 0, 0], [0, 0, -1, 0], [0, 0, 0, -5]]),
               ("cluster", [[-3, 0, 0, 0], [0, -4, 0, 0], [0, 0, -1, 1e3], [0, 0, 0, -1 - 1e-9]])):
    v = rng.uniform(-1, 1, 4); v /= np.linalg.norm(v); H = np.eye(4) - 2 * np.outer(v, v)
    plant(tag, H @ np.array(J, float) @ H, rng.uniform(-1, 1, (4, 1)), rng.uniform(-1, 1, (2, 4)))
PY
F=$(cat "$T/freqs"); F=${F%,}
"$R" frf "$T/ss.yaml" --drive all --freq "$F" --json > "$T/auto.json"
RQ_FRF_PATH=hessenberg "$R" frf "$T/ss.yaml" --drive all --freq "$F" --json > "$T/hess.json"
"$R" frf "$T/ss.yaml" --drive all --freq 1,2,3 --json > "$T/few.json"
"$R" frf "$T/ss.yaml" --drive u0 --freq 1,2,3 | head -1 | grep -q "; method: hessenberg$"
for tag in jordan cluster; do
  RQ_FRF_PATH=eigenvectors "$R" frf "$T/$tag.yaml" --drive all --from 0.01 --to 10 --points 600 --json > "$T/$tag-e.json"
  RQ_FRF_PATH=hessenberg "$R" frf "$T/$tag.yaml" --drive all --from 0.01 --to 10 --points 600 --json > "$T/$tag-h.json"
  grep -q '"method": "hessenberg"' "$T/$tag-e.json"
  cmp "$T/$tag-e.json" "$T/$tag-h.json"
done
python3 - "$T" <<'PY'
import json, sys
import numpy as np
d = sys.argv[1]
def G(name):
    doc = json.load(open("%s/%s.json" % (d, name)))
    nf, g = len(doc["frequency_hz"]), {}
    for r in doc["responses"]:
        g[(int(r["output"][1:]), int(r["drive"][1:]))] = np.array(r["re"]) + 1j * np.array(r["im"])
    p, m = max(k[0] for k in g) + 1, max(k[1] for k in g) + 1
    out = np.zeros((nf, p, m), complex)
    for (o, i), v in g.items():
        out[:, o, i] = v
    return doc["method"], out
def rel(a, b):
    return max(np.abs(a[k] - b[k]).max() / np.abs(b[k]).max() for k in range(len(a)))
ma, Ga = G("auto"); mh, Gh = G("hess"); mf, _ = G("few")
assert (ma, mh, mf) == ("eigenvectors", "hessenberg", "hessenberg"), (ma, mh, mf)
X = np.load(d + "/exact.npy")
e1, e2, e3 = rel(Ga, Gh), rel(Ga, X), rel(Gh, X)
print("modal form vs Hessenberg %.2e, vs exact %.2e (Hessenberg vs exact %.2e)" % (e1, e2, e3))
assert max(e1, e2, e3) <= 1e-10
PY
echo "frf method ok"
