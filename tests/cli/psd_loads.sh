# Random loads (issue 17, `psd:` of a loads file; runtime/psd.c).
#  1. An SDOF plant (500 kg, 2 MN/m, zeta 0.01 and 0.001) under a white and
#     a tabulated force spectrum: a_w equals the integral of the analytic
#     transfer function (mass + the seat's probe solved in closed form,
#     the Wk weighting written out from ISO 8041-1) by scipy's adaptive
#     quadrature at 1e-13, to 1e-6 relative; the interface path equals the
#     monolithic one to 1e-9.
#  2. The Gaussian estimators against a simulation: a random-phase sample
#     of the same response spectrum rated by `rideq iso rate` (the
#     time-domain chain): a_w within 2 %, VDV within 5 %, MTVV within 15 %.
#  3. The cross-spectral matrix on the example helicopter: a_w^2 with the
#     coherence +rho and -rho (real, then imaginary) averages to a_w^2 of
#     uncorrelated forces (the cross term is odd in S_xz), to 1e-6.
#  4. results.json validates; unknown channels are positioned errors (exit 2).
set -eu
R=${RIDEQ:-build/rideq}
T=$(mktemp -d)
trap 'rm -rf "$T"' EXIT
fail() { echo "FAIL: $*"; exit 1; }
D=tests/cli/data/psd
cp "$D"/*.yaml "$T/"
sed 's/C: 632.455532033676/C: 63.2455532033676/' "$D/sdof.yaml" > "$T/sdof-light.yaml"
sed 's/sdof.yaml/sdof-light.yaml/' "$D/plant.yaml" > "$T/plant-light.yaml"
sed 's/plant: plant.yaml/plant: plant-light.yaml/' "$D/study.yaml" > "$T/study-light.yaml"
cat > "$T/loads-table.yaml" <<'YAML'
rideq: 1
kind: loads
psd:
  frequencies: [0.5, 10, 80]
  forces:
    m.z: [1.0e4, 5.0e3, 2.0e4]
YAML
sed 's/loads: loads.yaml/loads: loads-table.yaml/' "$D/study.yaml" > "$T/study-table.yaml"
for s in study study-light study-table; do
  "$R" run "$T/$s.yaml" -o "$T/$s" --no-report > /dev/null 2>&1 || fail "run $s"
done
"$R" run "$T/study.yaml" -o "$T/mono" --no-report --monolithic > /dev/null 2>&1 || fail "run --monolithic"
sed 's/exposure: 3600/exposure: 600/' "$T/study.yaml" > "$T/study-600.yaml"
"$R" run "$T/study-600.yaml" -o "$T/s600" --no-report > /dev/null 2>&1 || fail "run 600 s"
/usr/bin/python3 - "$T" schemas/results.output.schema.json <<'PY' || fail "sdof references"
import json, sys
import numpy as np
from scipy.integrate import quad
import jsonschema
t = sys.argv[1]
M, K, m, k = 500.0, 2.0e6, 1e-3, 1e6
def wk(f):
    s = 2j * np.pi * f
    w = lambda x: 2 * np.pi * x
    q = 1 / np.sqrt(2)
    hh = s * s / (s * s + w(0.4) / q * s + w(0.4) ** 2)
    hl = w(100.0) ** 2 / (s * s + w(100.0) / q * s + w(100.0) ** 2)
    ht = (1 + s / w(12.5)) / (1 + s / (0.63 * w(12.5)) + (s / w(12.5)) ** 2)
    hs = (s * s + w(2.37) / 0.91 * s + w(2.37) ** 2) / (s * s + w(3.35) / 0.91 * s + w(3.35) ** 2)
    return hh * hl * ht * hs
def acc(f, C):
    s = 2j * np.pi * f
    A = np.array([[M * s * s + C * s + K + k, -k], [-k, m * s * s + k]])
    return s * s * np.linalg.solve(A, np.array([1.0, 0.0]))[1]
def ref(C, S):
    g = lambda f: abs(wk(f) * acc(f, C)) ** 2 * S(f)
    fn = np.sqrt(K / M) / (2 * np.pi)
    pts = [0.5, 10.0, fn, 80.0]
    pts = sorted(set(pts))
    tot = 0.0
    for a, b in zip(pts[:-1], pts[1:]):
        tot += quad(g, a, b, epsabs=0, epsrel=1e-13, limit=5000)[0]
    return np.sqrt(tot)
white = lambda f: 1.0e4
table = lambda f: np.interp(f, [0.5, 10, 80], [1.0e4, 5.0e3, 2.0e4])
schema = json.load(open(sys.argv[2]))
cases = [("study", 632.455532033676, white), ("study-light", 63.2455532033676, white),
         ("study-table", 632.455532033676, table)]
for name, C, S in cases:
    d = json.load(open(f"{t}/{name}/results.json"))
    jsonschema.validate(d, schema)
    got = d["configurations"]["bare"]["seats"]["S"]["a_w"]["z"]
    want = ref(C, S)
    rel = abs(got / want - 1)
    print(f"{name}: a_w {got!r} reference {want!r} relative {rel:.2e}, "
          f"{d['random_loads']['panels']} panels, estimate {d['random_loads']['error_estimate']:.2e}")
    assert rel < 1e-6, (name, got, want)
    assert d["random_loads"]["error_estimate"] <= 1e-6
    assert d["random_loads"]["panel_edges_hz"][0] == 0.5 and d["random_loads"]["panel_edges_hz"][-1] == 80
i = json.load(open(f"{t}/study/results.json"))["configurations"]["bare"]["seats"]["S"]
mo = json.load(open(f"{t}/mono/results.json"))["configurations"]["bare"]["seats"]["S"]
assert abs(i["a_w"]["z"] / mo["a_w"]["z"] - 1) < 1e-9, (i["a_w"], mo["a_w"])
assert abs(i["vdv"] / mo["vdv"] - 1) < 1e-9
# a random-phase sample of the response spectrum (600 s at 500 Hz)
fs, T = 500.0, 600.0
n = int(fs * T)
f = np.arange(n // 2 + 1) / T
band = (f >= 0.5) & (f <= 80)
amp = np.zeros(f.size, complex)
rng = np.random.default_rng(17)
Sa = np.array([abs(acc(x, 632.455532033676)) ** 2 * 1.0e4 for x in f[band]])
amp[band] = np.sqrt(2 * Sa / T) * np.exp(2j * np.pi * rng.random(band.sum()))
a = np.fft.irfft(amp, n) * n / 2
np.savetxt(f"{t}/sample.csv", np.column_stack([np.zeros(n), np.zeros(n), a]), delimiter=",",
           header="x,y,z", comments="", fmt="%.9e")
PY
"$R" iso rate "$T/sample.csv" --fs 500 --exposure 600 --json > "$T/rate.json" 2>/dev/null || fail "iso rate"
/usr/bin/python3 - "$T" <<'PY' || fail "gaussian estimators against a simulation"
import json, sys
t = sys.argv[1]
r = json.load(open(t + "/rate.json"))
z = [c for c in r["channels"] if c["axis"] == "z" and c["weighting"] == "Wk"][0]
p = json.load(open(t + "/s600/results.json"))["configurations"]["bare"]["random"]["S"]["z"]
for key, tol in (("a_w", 0.02), ("vdv", 0.05), ("mtvv", 0.15)):
    sim = z["metrics"][key] if "metrics" in z else z[key]
    print(f"{key}: estimator {p[key]:.6g} simulation {sim:.6g} ratio {p[key] / sim:.4f}")
    assert abs(p[key] / sim - 1) < tol, (key, p[key], sim)
PY
# the cross-spectrum on the example helicopter (baseline, hub x and z)
mkdir -p "$T/examples"
cp -r examples/helicopter examples/seats examples/occupants examples/absorbers "$T/examples/"
H=$T/examples/helicopter
cat > "$H/study-x.yaml" <<'YAML'
rideq: 1
kind: study
plant: plant.yaml
loads: loads-x.yaml
seatmap: seats.yaml
configurations:
  baseline: {}
YAML
for c in "0 0" "0.6 0" "-0.6 0" "0 0.6" "0 -0.6"; do
  set -- $c
  cat > "$H/loads-x.yaml" <<YAML
rideq: 1
kind: loads
params: {Sx: 2.0e3, Sz: 1.0e4}
psd:
  frequencies: [2, 40]
  forces: {hub.x: Sx, hub.z: Sz}
  cross:
    - {between: [hub.x, hub.z], re: "$1*sqrt(Sx*Sz)", im: "$2*sqrt(Sx*Sz)"}
YAML
  "$R" run "$H/study-x.yaml" -o "$T/x_$1_$2" --no-report > /dev/null 2>&1 || fail "run cross $1 $2"
done
/usr/bin/python3 - "$T" <<'PY' || fail "cross-spectrum"
import json, sys
t = sys.argv[1]
g = lambda n: json.load(open(f"{t}/x_{n}/results.json"))["configurations"]["baseline"]["seats"]
z, worst = g("0_0"), 0.0
for a, b in (("0.6_0", "-0.6_0"), ("0_0.6", "0_-0.6")):
    A, B = g(a), g(b)
    for s in z:
        for ax in "xyz":
            w0 = z[s]["a_w"][ax] ** 2
            mean = 0.5 * (A[s]["a_w"][ax] ** 2 + B[s]["a_w"][ax] ** 2)
            worst = max(worst, abs(mean / w0 - 1))
    assert any(abs(A[s]["a_w"]["z"] / z[s]["a_w"]["z"] - 1) > 1e-3 for s in z), "the cross term does nothing"
print(f"cross-spectrum: largest relative deviation of the mean a_w^2 {worst:.2e}")
assert worst < 1e-6, worst
PY
# bad input against the plant: an unknown channel, positioned, exit 2
sed 's/m.z: S0/m.zz: S0/' "$D/loads.yaml" > "$T/loads.yaml"
set +e
"$R" run "$T/study.yaml" -o "$T/bad" --no-report > /dev/null 2> "$T/err"
st=$?
set -e
[ "$st" -eq 2 ] || fail "unknown channel: exit $st"
grep -q "loads.yaml:9:5: error: the plant has no input 'm.zz'" "$T/err" || { cat "$T/err"; fail "unknown channel message"; }
echo "psd_loads: ok"
