# Models whose scales surprise (issue 19): a mass so small that lowering
# drops it, a stiffness so large that the port forces lose their digits,
# massless nodes held only by inerters.  Each is a positioned warning naming
# the node or element (exit 0: the model is valid), and `rideq frf` refuses
# (exit 1) the frequencies where the port forces of a too-stiff network are
# untrustworthy, giving the others right: against the closed-form apparent
# mass of the Wan-Schimmels occupant with its abdomen rigid on the seat.
set -u
R=${RIDEQ:-build/rideq}
T=$(mktemp -d)
trap 'rm -rf "$T"' EXIT
fail() { echo "FAIL: $*"; exit 1; }
ws=examples/occupants/wan-schimmels-1995.yaml

# the examples compile without any of these warnings
for f in examples/occupants/*.yaml examples/seats/*.yaml examples/absorbers/*.yaml; do
  "$R" check "$f" 2>"$T/err" || fail "check $f"
  [ ! -s "$T/err" ] || { cat "$T/err"; fail "$f warns"; }
done

# 1. a mass of 1e-12 kg among tens of kg: dropped (8 -> 7 states), said
sed 's/^  m2: 5.5 /  m2: 1e-12/' "$ws" >"$T/tiny.yaml"
"$R" compile "$T/tiny.yaml" >"$T/out" 2>"$T/err" || fail "tiny mass compiles"
grep -q '^network wan-schimmels-1995: 7 states' "$T/out" || fail "the tiny mass is dropped"
cat >"$T/want" <<EOW
$T/tiny.yaml:31:3: warning: node 'bowels': its mass 1e-12 kg is 2.8e-14 of the largest mass (36 kg at 'abdomen'), below the 1e-12 that the mass matrix resolves: it is treated as massless
   31 |   bowels: {mass: m2}
      |   ^~~~~~
note: leave 'mass' out for a massless node, or give it a mass on the scale of the others
EOW
diff "$T/want" "$T/err" || fail "tiny-mass warning"
# kept, but far from the others: 8 states, the other wording
sed 's/^  m2: 5.5 /  m2: 1e-9 /' "$ws" >"$T/small.yaml"
"$R" compile "$T/small.yaml" >"$T/out" 2>"$T/err" || fail "small mass compiles"
grep -q '^network wan-schimmels-1995: 8 states' "$T/out" || fail "the small mass is kept"
grep -q "^$T/small.yaml:31:3: warning: node 'bowels': its mass 1e-09 kg is 2.8e-11 of the largest mass (36 kg at 'abdomen'): its mode is far above the others and the state space is ill-conditioned\$" "$T/err" || fail "small-mass warning"

# 2. k = 1e15 N/m between the seat and the abdomen
sed 's/^  k1: 49341.6 /  k1: 1e15    /' "$ws" >"$T/stiff.yaml"
"$R" check "$T/stiff.yaml" 2>"$T/err" || fail "stiff network is valid"
cat >"$T/want" <<EOW
$T/stiff.yaml:35:5: warning: kelvin element 1: k = 1e+15 N/m is so stiff for masses of 36 kg (node 'abdomen') that the port forces keep fewer than 6 digits below about 12 Hz
   35 |   - {kelvin: [seat, abdomen], k: k1, c: c1}
      |     ^~~~~~~~~~~~~~~~~~~~~~~~~~~~~~~~~~~~~~~
note: the rounding of k (0.22 N/m) outweighs the inertia forces there; join the two ends as one node if the element is meant to be rigid, or give a k on the scale of the others
EOW
diff "$T/want" "$T/err" || fail "stiffness warning"
# the apparent mass at 0.001 and 0.01 Hz was 0 kg and 63.3 kg (true 60.67), exit 0: now refused
"$R" frf "$T/stiff.yaml" --drive seat --output seat.force --freq 0.001,0.01,1,20,50 >"$T/out" 2>"$T/err"
[ $? -eq 1 ] || fail "ill-conditioned forces must exit 1"
[ ! -s "$T/out" ] || fail "no numbers printed when refused"
grep -q "^rideq: $T/stiff.yaml: the port forces are ill-conditioned at 3 of 5 frequencies (0.001 to 1 Hz): estimated condition .* at 0.001 Hz, so an estimated relative error of .*, more than 1e-06\$" "$T/err" || { cat "$T/err"; fail "refusal message"; }
# accelerations are not refused; where the forces are trustworthy they are right
"$R" frf "$T/stiff.yaml" --drive seat --output head --freq 0.001,1 >/dev/null 2>&1 || fail "accelerations are not refused"
"$R" frf "$T/stiff.yaml" --drive seat --output seat.force --from 20 --to 80 --points 13 --csv >"$T/csv" 2>/dev/null || fail "high frequencies are trustworthy"
python3 - "$T/csv" <<'PY' || fail "apparent mass against the closed form"
import cmath, csv, math, sys
# Wan & Schimmels (examples/occupants/wan-schimmels-1995.yaml) with the
# abdomen rigid on the seat (k1 -> infinity; 1e15 N/m differs from it by
# w^2 m / k1 < 2e-8 here): M(w) = F / a with the seat moving X = 1.
m1, m2, m3, m4 = 36.0, 5.5, 15.0, 4.17
k2, c2, k3, c3, k4, c4, k31, c31 = 20000.0, 330.0, 10000.0, 200.0, 134400.0, 250.0, 192000.0, 909.09
def mass(f):
    w = 2 * math.pi * f
    z = lambda k, c: k + 1j * w * c
    # unknowns bowels, chest, head; abdomen = seat = 1
    A = [[z(k2, c2) + z(k3, c3) - w * w * m2, -z(k3, c3), 0],
         [-z(k3, c3), z(k3, c3) + z(k4, c4) + z(k31, c31) - w * w * m3, -z(k4, c4)],
         [0, -z(k4, c4), z(k4, c4) - w * w * m4]]
    b = [z(k2, c2), z(k31, c31), 0]
    for i in range(3):  # Gaussian elimination, no pivoting needed (diagonally dominant here)
        for r in range(i + 1, 3):
            q = A[r][i] / A[i][i]
            for c in range(i, 3):
                A[r][c] -= q * A[i][c]
            b[r] -= q * b[i]
    x = [0, 0, 0]
    for i in (2, 1, 0):
        x[i] = (b[i] - sum(A[i][c] * x[c] for c in range(i + 1, 3))) / A[i][i]
    F = -w * w * m1 + z(k2, c2) * (1 - x[0]) + z(k31, c31) * (1 - x[1])
    return F / (-w * w)
rows = list(csv.reader(open(sys.argv[1])))[1:]
assert len(rows) == 13
worst = 0
for r in rows:
    f, got = float(r[0]), complex(float(r[1]), float(r[2]))
    want = mass(f)
    err = abs(got - want) / abs(want)
    worst = max(worst, err)
    assert err < 2e-6, (f, got, want, err)
print("apparent mass 20-80 Hz: worst relative error %.2g" % worst)
PY

# 3. massless nodes joined only by inerters: two rigid-body modes
cat >"$T/loop.yaml" <<'EOY'
rideq: 1
kind: network
name: inerter-loop
ports: [p]
nodes:
  a: {}
  b: {}
elements:
  - {inerter: [p, a], b: 1}
  - {inerter: [a, b], b: 2}
  - {inerter: [b, p], b: 3}
EOY
"$R" compile "$T/loop.yaml" >"$T/out" 2>"$T/err" || fail "inerter loop compiles"
grep -q '^rigid-body modes: 2$' "$T/out" || fail "two rigid-body modes"
cat >"$T/want" <<EOW
$T/loop.yaml:6:3: warning: massless nodes 'a', 'b' are joined to the rest only by inerters: nothing holds them statically, so with the ports fixed the network has 2 rigid-body modes
    6 |   a: {}
      |   ^
note: add a spring or damper that holds them, or give them a mass
EOW
diff "$T/want" "$T/err" || fail "inerter-loop warning"
# a spring that holds one of them: no warning for it
sed 's/^  - {inerter: \[b, p\], b: 3}/  - {kelvin: [b, p], k: 1000, c: 10}/' "$T/loop.yaml" >"$T/held.yaml"
"$R" compile "$T/held.yaml" >"$T/out" 2>"$T/err" || fail "held loop compiles"
grep -q "massless node 'a' is joined" "$T/err" || { cat "$T/err" "$T/out"; fail "a alone is held only by inerters"; }
echo ok
