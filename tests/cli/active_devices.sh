# Active and measured devices (issue 23) against independent references.
#  (a) a device given as a state space equal to a network's own (`rideq
#      compile -o`, Matrix Market and MAT-file) gives the network's results
#      (1e-10; interface and monolithic paths);
#  (b) the same from its measured dynamic-stiffness table (`rideq frf` of
#      the network at every harmonic, the band's included): 1e-10; and a
#      spring-damper table at two frequencies interpolated linearly (exact
#      for k + j w c) against the spring and damper as a network;
#  (c) a non-collocated, non-square transfer-matrix controller: interface
#      against monolithic (controller states in the monolithic system), 1e-9;
#      zpk of the same entries equals it;
#  (d) harmonic optimal control on a 2-DOF plant: the forces against the
#      closed-form weighted least squares (numpy), 1e-12, both paths;
#  (e) closed-loop poles: a stable non-collocated loop reports the least
#      damped poles numpy finds for the hand-built closed loop (1e-9); a
#      negative-damping loop is refused with exit 1, naming the device and
#      the pole numpy finds.
set -eu
PATH=/usr/bin:$PATH  # Debian's python3, with python3-numpy
R=${RIDEQ:-build/rideq}
H=$(pwd)/examples/helicopter
T=$(mktemp -d)
trap 'rm -rf "$T"' EXIT
fail() { echo "FAIL: $*"; exit 1; }
export OPENBLAS_NUM_THREADS=1
cat >"$T/net.yaml" <<'EOF'
rideq: 1
kind: network
name: test-absorber
ports: [A, B]
nodes:
  m: {mass: 12.0}
elements:
  - {spring: [A, m], k: 2.0e5}
  - {damper: [A, m], c: 150.0}
  - {spring: [m, B], k: 3.0e5}
  - {damper: [A, B], c: 80.0}
EOF
"$R" compile "$T/net.yaml" -o "$T/ss.mtx" >/dev/null || fail "compile -o"
"$R" compile "$T/net.yaml" -o "$T/ss.mat" >/dev/null || fail "compile -o .mat"
# the harmonics of the example's loads, nominal and band
"$R" run "$H/study.yaml" --json --no-report -o "$T/h" >"$T/h.json" 2>/dev/null || fail "example run"
F=$(python3 -c "
import json; r = json.load(open('$T/h.json'))
f = sorted(set(r['harmonics_hz'] + [x for h in r['rotor_speed']['harmonics_hz'] for x in h]))
print(','.join(repr(x) for x in f))")
for p in A B; do "$R" frf "$T/net.yaml" --drive $p --freq "$F" --json >"$T/frf_$p.json" || fail "frf $p"; done
python3 - "$T" <<'PY'
import json, sys, math
d = sys.argv[1]
a, b = (json.load(open(f"{d}/frf_{p}.json")) for p in "AB")
f = a["frequency_hz"]
# K[i][j]: force at port i per displacement at port j = apparent mass * (j w)^2
def K(resp, i, k):
    r = [x for x in resp["responses"] if x["output"] == ("A.force", "B.force")[i]][0]
    w = 2 * math.pi * f[k]
    return complex(r["re"][k], r["im"][k]) * -(w * w)
with open(f"{d}/table.csv", "w") as out:
    out.write("# f_hz, then Re, Im of K11 K21 K12 K22\n")
    for k in range(len(f)):
        row = [f[k]]
        for j, resp in enumerate((a, b)):
            for i in range(2):
                z = K(resp, i, k); row += [z.real, z.imag]
        out.write(", ".join(repr(x) for x in row) + "\n")
# spring 4e5 N/m + damper 900 N s/m between the strut ends, tabulated at 20 and 30 Hz
k, c = 4.0e5, 900.0
with open(f"{d}/kc.csv", "w") as out:
    for fr in (20.0, 30.0):
        z = complex(k, 2 * math.pi * fr * c)
        row = [fr]
        for v in (z, -z, -z, z): row += [v.real, v.imag]
        out.write(", ".join(repr(x) for x in row) + "\n")
PY
cat >"$T/kc.yaml" <<'EOF'
rideq: 1
kind: network
name: kc
ports: [A, B]
elements:
  - {spring: [A, B], k: 4.0e5}
  - {damper: [A, B], c: 900.0}
EOF
SENS='[strut_fl_top, strut_fl_bot, {channel: strut_fl_top, quantity: velocity}, {channel: strut_fl_bot, quantity: velocity}]'
cat >"$T/study.yaml" <<EOF
rideq: 1
kind: study
name: active
plant: $H/plant.yaml
loads: $H/loads.yaml
seatmap: $H/seats.yaml
params: {g1: 2000.0}
configurations:
  baseline: {}
  net:
    devices:
      - {name: dev, use: net.yaml, attach: {A: strut_fl_top, B: strut_fl_bot}}
  ss:
    devices:
      - name: dev
        sensors: $SENS
        actuators: [strut_fl_top, strut_fl_bot]
        statespace: {A: ss_A.mtx, B: ss_B.mtx, C: ss_C.mtx, D: ss_D.mtx}
  ss_mat:
    devices:
      - name: dev
        sensors: $SENS
        actuators: [strut_fl_top, strut_fl_bot]
        statespace: {mat: ss.mat}
  table:
    devices:
      - name: measured
        sensors: [strut_fl_top, strut_fl_bot]
        actuators: [strut_fl_top, strut_fl_bot]
        frf: {file: table.csv}
  kc_net:
    devices:
      - {name: kc, use: kc.yaml, attach: {A: strut_fl_top, B: strut_fl_bot}}
  kc_table:
    devices:
      - name: kc
        sensors: [strut_fl_top, strut_fl_bot]
        actuators: [strut_fl_top, strut_fl_bot]
        frf: {file: kc.csv}
  tf:
    devices:
      - name: vfb
        sensors: [{channel: CBN1R.z, quantity: velocity}, {channel: hub.z, quantity: acceleration}]
        actuators: [frame_fl.z, frame_fr.z, frame_al.z]
        transfer:
          num: [[[g1], [0, 0.3]], [[1000, 0], [5]], [[0], [1, 2]]]
          den: [[[1], [1, 30, 40000]], [[1, 100], [1, 20]], [[1], [1, 50, 90000]]]
  zpk:
    devices:
      - name: vfb
        sensors: [{channel: CBN1R.z, quantity: velocity}, {channel: hub.z, quantity: acceleration}]
        actuators: [frame_fl.z, frame_fr.z, frame_al.z]
        zpk:
          - [{gain: g1}, {gain: 0.3, poles: [[-15, 199.43670675], [-15, -199.43670675]]}]
          - [{gain: 1000, zeros: [0], poles: [-100]}, {gain: 5, poles: [-20]}]
          - [{gain: 0}, {zeros: [-2], poles: [[-25, 298.95652], [-25, -298.95652]]}]
baseline: baseline
rating: {purpose: comfort, exposure: 3600}
EOF
"$R" run "$T/study.yaml" --json --no-report -o "$T/i" >"$T/i.json" 2>"$T/i.err" || { cat "$T/i.err"; fail "run"; }
"$R" run "$T/study.yaml" --json --no-report --monolithic -o "$T/m" >"$T/m.json" 2>"$T/m.err" || { cat "$T/m.err"; fail "run --monolithic"; }
! grep -q 'not passive' "$T/i.err" || { cat "$T/i.err"; fail "a passive table warned"; }
# the sign check of a co-located table: the force on the host (-K) instead
# of on the device does work on the plant, a warning at the table
python3 -c "
for line in open('$T/kc.csv'):
    v = [float(x) for x in line.split(',')]
    print(', '.join(repr(x) for x in [v[0]] + [-x for x in v[1:]]))" >"$T/kc_neg.csv"
sed 's/frf: {file: kc.csv}/frf: {file: kc_neg.csv}/' "$T/study.yaml" >"$T/neg.yaml"
"$R" check "$T/neg.yaml" 2>"$T/neg.err" || { cat "$T/neg.err"; fail "check neg"; }
grep -q "^$T/neg.yaml:[0-9]*:[0-9]*: warning: device 'kc': the table is not passive at 20 Hz (row 1): it does work on the plant" "$T/neg.err" ||
  { cat "$T/neg.err"; cat "$T/kc_neg.csv"; fail "no passivity warning for -K"; }
python3 - "$T" <<'PY'
import json, sys
d = sys.argv[1]
ri, rm = (json.load(open(f"{d}/{p}.json")) for p in "im")
def acc(r, c, band=False):
    out = []
    for s, x in sorted(r["configurations"][c]["seats"].items()):
        for ax in "xyz":
            a = x["acceleration"][ax]
            out += [complex(p, q) for p, q in zip(a["re"], a["im"])]
        if band:
            for b in r["configurations"][c]["band"]["seats"][s]["a_v"] if "seats" in r["configurations"][c].get("band", {}) else []:
                out.append(b)
    return out
def diff(a, b):
    return max(abs(x - y) for x, y in zip(a, b)) / max(abs(x) for x in a)
def bandpi(r, c):
    return r["configurations"][c]["band"]["pi"]
checks = [
    ("ss = network (interface)", diff(acc(ri, "net"), acc(ri, "ss")), 1e-10),
    ("ss = network (monolithic)", diff(acc(ri, "net"), acc(rm, "ss")), 1e-10),
    ("ss from a MAT-file = the .mtx files", diff(acc(ri, "ss"), acc(ri, "ss_mat")), 0),
    ("table = network (interface)", diff(acc(ri, "net"), acc(ri, "table")), 1e-10),
    ("table = network (monolithic)", diff(acc(ri, "net"), acc(rm, "table")), 1e-10),
    ("table = network over the band (PI)", diff(bandpi(ri, "net"), bandpi(ri, "table")), 1e-10),
    ("interpolated k + jwc table = network", diff(acc(ri, "kc_net"), acc(ri, "kc_table")), 1e-10),
    ("non-collocated tf: interface = monolithic", diff(acc(ri, "tf"), acc(rm, "tf")), 1e-9),
    ("zpk = tf", diff(acc(ri, "tf"), acc(ri, "zpk")), 1e-9),
    ("the controller changes the response", -diff(acc(ri, "baseline"), acc(ri, "tf")), -1e-4),
]
for name, v, tol in checks:
    print(f"{name}: {abs(v):.2e}")
    assert v <= tol, (name, v)
cl = ri["configurations"]["tf"]["active"]["closed_loop"]
assert cl["unstable"] == 0 and cl["not_in_loop"] == 0, cl
PY
# the overall rating with the non-collocated controller (its K in every
# distribution's interface system): the most and least comfortable
# distributions of 3 passengers against a run of exactly that seating
sed -n '1,/^  net:/p' "$T/study.yaml" | sed '$d' >"$T/ov.yaml"
sed -n '/^  tf:/,/^  zpk:/p' "$T/study.yaml" | sed '$d' >>"$T/ov.yaml"
printf 'baseline: baseline\n' >>"$T/ov.yaml"
"$R" run "$T/ov.yaml" --overall --json --no-report -o "$T/ov" >"$T/ov.json" 2>"$T/ov.err" || { cat "$T/ov.err"; fail "run --overall"; }
for k in min max; do
  seats=$(python3 -c "
import json; o = json.load(open('$T/ov.json'))['overall']['tf']
print(','.join([x for x in o if x['n_p'] == 3][0]['seats_$k']))")
  "$R" run "$T/ov.yaml" --occupied "$seats" --json --no-report -o "$T/oc$k" >"$T/oc$k.json" 2>/dev/null || fail "run --occupied $seats"
  python3 - "$T" $k <<'PY'
import json, sys
d, k = sys.argv[1], sys.argv[2]
o = [x for x in json.load(open(f"{d}/ov.json"))["overall"]["tf"] if x["n_p"] == 3][0][f"pi_{k}"]
r = json.load(open(f"{d}/oc{k}.json"))["configurations"]["tf"]["pi"]
print(f"overall with the controller, PI {k} of 3 passengers against the run: {abs(o - r) / r:.2e}")
assert abs(o - r) <= 1e-9 * r, (o, r)
PY
done
# (d), (e): a 2-DOF plant x1, x2 (and a separate seat DOF S1.z) in state-space form
python3 - "$T" <<'PY'
import numpy as np, sys, json
d = sys.argv[1]
m = np.diag([20.0, 12.0, 30.0])
k = np.array([[9.0e4, -3.0e4, 0], [-3.0e4, 5.0e4, 0], [0, 0, 2.0e5]])
c = np.array([[40.0, -10.0, 0], [-10.0, 25.0, 0], [0, 0, 800.0]])
n = 3
Mi = np.linalg.inv(m)
A = np.block([[np.zeros((n, n)), np.eye(n)], [-Mi @ k, -Mi @ c]])
B = np.vstack([np.zeros((n, n)), Mi])
C = np.hstack([np.eye(n), np.zeros((n, n))])
rows = lambda X: "[" + ", ".join("[" + ", ".join(repr(float(v)) for v in r) + "]" for r in X) + "]"
open(f"{d}/p2.yaml", "w").write(f"""rideq: 1
kind: plant
name: two-dof
source:
  statespace:
    A: {rows(A)}
    B: {rows(B)}
    C: {rows(C)}
inputs: [x1, x2, S1.z]
outputs: [x1, x2, S1.z]
""")
np.save(f"{d}/p2.npy", np.array([m, k, c]))
PY
cat >"$T/seats2.yaml" <<EOF
rideq: 1
kind: seatmap
seat: {use: $(pwd)/examples/seats/paper-seat.yaml, floor: floor, surface: surface}
rating: {node: surface, axes: [z]}
seats:
  - {name: S1, role: crew, floor: S1}
EOF
cat >"$T/loads2.yaml" <<EOF
rideq: 1
kind: loads
harmonics:
  - {frequency: 3.0, forces: {x1: 100}}
  - {frequency: 7.0, forces: {x1: 50, x2: -30}}
EOF
cat >"$T/s2.yaml" <<EOF
rideq: 1
kind: study
plant: p2.yaml
loads: loads2.yaml
seatmap: seats2.yaml
configurations:
  baseline: {}
  hoc1:
    devices:
      - name: avc
        sensors: [{channel: x1, quantity: acceleration}, {channel: x2, quantity: velocity}]
        actuators: [x2]
        hoc: {weights: [1, 3], effort: 1e-7}
  hoc2:
    devices:
      - name: avc
        sensors: [{channel: x1, quantity: acceleration}, x2]
        actuators: [x1, x2]
        hoc: {weights: [2, 5e4], effort: 1e-4}
  loop:
    devices:
      - name: ctl
        sensors: [{channel: x2, quantity: velocity}]
        actuators: [x1]
        transfer: {num: [[[150]]], den: [[[1, 40]]]}
baseline: baseline
EOF
"$R" run "$T/s2.yaml" --json --no-report -o "$T/i2" >"$T/i2.json" 2>"$T/i2.err" || { cat "$T/i2.err"; fail "run s2"; }
"$R" run "$T/s2.yaml" --json --no-report --monolithic -o "$T/m2" >"$T/m2.json" 2>/dev/null || fail "run s2 --monolithic"
python3 - "$T" <<'PY'
import numpy as np, sys, json
d = sys.argv[1]
m, k, c = np.load(f"{d}/p2.npy")
harm = [(3.0, {0: 100}), (7.0, {0: 50, 1: -30})]
def H(f):
    w = 2 * np.pi * f
    return np.linalg.inv(k - w * w * m + 1j * w * c)
def hoc(sens, orders, wts, acts, beta):
    out = []
    for f, loads in harm:
        w = 2 * np.pi * f
        h = H(f)
        fl = np.zeros(3, complex)
        for i, v in loads.items(): fl[i] = v
        g = np.array([(1j * w) ** o for o in orders])
        a0 = g * (h @ fl)[sens]
        Tm = g[:, None] * h[np.ix_(sens, acts)]
        W = np.diag(wts)
        out.append(np.linalg.solve(Tm.conj().T @ W @ Tm + beta * np.eye(len(acts)), -Tm.conj().T @ W @ a0))
    return np.array(out)  # harmonic x actuator
cases = {"hoc1": hoc([0, 1], [2, 1], [1, 3], [1], 1e-7), "hoc2": hoc([0, 1], [2, 0], [2, 5e4], [0, 1], 1e-4)}
for path in ("i2", "m2"):
    r = json.load(open(f"{d}/{path}.json"))
    for cname, ref in cases.items():
        fs = r["configurations"][cname]["active"]["forces"]
        got = np.array([[complex(x["re"][h], x["im"][h]) for x in fs] for h in range(len(harm))])
        e = np.abs(got - ref).max() / np.abs(ref).max()
        amp = np.array([x["amplitude"] for x in fs]).T
        assert np.abs(amp - np.abs(got)).max() <= 1e-15 * np.abs(got).max()
        print(f"hoc forces {cname} ({path}): {e:.2e}")
        assert e < 1e-12, (cname, path, e)
# (e) the stable loop: F = 150/(s + 40) v2 on x1, the plant receives -F
r = json.load(open(f"{d}/i2.json"))
cl = r["configurations"]["loop"]["active"]["closed_loop"]
n = 3
Mi = np.linalg.inv(m)
A = np.block([[np.zeros((n, n)), np.eye(n)], [-Mi @ k, -Mi @ c]])
B = np.vstack([np.zeros((n, n)), Mi])
Acl = np.zeros((7, 7))
Acl[:6, :6] = A
Acl[:6, 6] = -B[:, 0] * 150.0
Acl[6, 4] = 1.0     # x_c' = -40 x_c + v2
Acl[6, 6] = -40.0
lam = np.linalg.eigvals(Acl)
lam = sorted([l for l in lam if l.imag > 0], key=lambda l: -l.real / abs(l))[:2]
got = [complex(p["re"], p["im"]) for p in cl["least_damped"][:2]]
e = max(abs(a - b) / abs(b) for a, b in zip(got, lam))
print(f"closed-loop least damped poles vs numpy: {e:.2e}")
assert e < 1e-9 and cl["unstable"] == 0, (got, lam)
PY
# a negative-damping loop (F = -300 v1 on x1: the plant receives +300 v1)
sed -e 's/num: \[\[\[150\]\]\], den: \[\[\[1, 40\]\]\]/num: [[[-300]]], den: [[[1]]]/' -e 's/channel: x2, quantity: velocity/channel: x1, quantity: velocity/' "$T/s2.yaml" >"$T/s3.yaml"
set +e
"$R" run "$T/s3.yaml" --no-report -o "$T/i3" >/dev/null 2>"$T/i3.err"
st=$?
set -e
[ "$st" -eq 1 ] || { cat "$T/i3.err"; fail "unstable loop: exit $st, want 1"; }
python3 - "$T" <<'PY'
import numpy as np, sys, re
d = sys.argv[1]
m, k, c = np.load(f"{d}/p2.npy")
c2 = c.copy(); c2[0, 0] -= 300.0
n = 3
Mi = np.linalg.inv(m)
lam = np.linalg.eigvals(np.block([[np.zeros((n, n)), np.eye(n)], [-Mi @ k, -Mi @ c2]]))
p = max(lam, key=lambda l: l.real)
err = open(f"{d}/i3.err").read()
nu = int(sum(l.real > 0 for l in lam))
want = "configuration 'loop': the closed loop with active device 'ctl' is unstable: pole %.6g + %.6gj (%.6g Hz, growing at %.6g 1/s; %d unstable closed-loop poles, the plant alone has 0)" % (p.real, abs(p.imag), abs(p.imag) / (2 * np.pi), p.real, nu)
assert want in err, (err, want)
print("unstable loop refused:", err.strip().splitlines()[0])
PY
echo "active devices: ok"
