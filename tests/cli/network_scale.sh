# A network of moderate size compiles (the dense lowering without its
# needless n-by-n work: docs/robustness.md "Limits"), keeps every mode, and
# the default `dofs` limit refuses one DOF more than it allows before any
# dense matrix is allocated.  No timing: speed is measured in
# bench/compile_scale.sh, not asserted here.
set -u
R=${RIDEQ:-build/rideq}
T=$(mktemp -d)
trap 'rm -rf "$T"' EXIT
fail() { echo "FAIL: $*"; exit 1; }
G="$(dirname "$0")/../../bench/gen_network.py"

# a chain of 300 damped masses: 301 DOFs, 600 states, 300 modes
python3 "$G" chain 300 > "$T/chain.yaml" || fail "generator"
"$R" compile "$T/chain.yaml" --json > "$T/c.json" 2> "$T/err" || { cat "$T/err"; fail "chain of 300 did not compile"; }
python3 - "$T/c.json" <<'PY' || fail "chain of 300: wrong state space"
import json, sys
d = json.load(open(sys.argv[1]))
assert d["states"] == 600, d["states"]
modes = d["modes"]
assert len(modes) == 300, len(modes)
assert all(m["damping_ratio"] > 0 for m in modes)
PY

# a ladder and a 3-D lattice of the same order compile too
for shape in ladder grid3d; do
  python3 "$G" $shape 300 > "$T/$shape.yaml" || fail "generator"
  "$R" compile "$T/$shape.yaml" > /dev/null 2> "$T/err" || { cat "$T/err"; fail "$shape did not compile"; }
done

# the default limit: 2048 DOFs; a chain of 2048 masses has 2049
python3 "$G" chain 2048 > "$T/big.yaml"
"$R" check "$T/big.yaml" > /dev/null 2> "$T/err"
[ $? = 2 ] || fail "2049 DOFs not refused by default"
grep -q 'the network has 2049 degrees of freedom, more than the limit of 2048' "$T/err" || { cat "$T/err"; fail "message"; }
echo "network_scale: ok"
