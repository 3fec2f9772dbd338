# The named size limits (docs/robustness.md): each one refuses an input just
# over it with a positioned error and exit 2, accepts it at the limit, and is
# taken by every command that reads that kind of input.
set -u
R=${RIDEQ:-build/rideq}
T=$(mktemp -d)
trap 'rm -rf "$T"' EXIT
fail() { echo "FAIL: $*"; exit 1; }

# expect STATUS PATTERN CMD...: the status and a line of stderr matching PATTERN
expect() {
  want=$1 pat=$2
  shift 2
  "$@" > "$T/out" 2> "$T/err"
  got=$?
  [ "$got" = "$want" ] || { cat "$T/err"; fail "status $got, not $want: $*"; }
  [ -z "$pat" ] || grep -Eq "$pat" "$T/err" || { cat "$T/err"; fail "no '$pat' from: $*"; }
  ! grep -Eiq '(^|[^a-z])(nan|inf)([^a-z]|$)' "$T/out" || fail "non-finite output: $*"
}

# a chain of 6 masses: 6 DOFs, 6 elements
{
  echo "rideq: 1"; echo "kind: network"; echo "name: chain"
  echo "nodes:"; echo "  base: {}"
  for i in 1 2 3 4 5 6; do echo "  m$i: {mass: $i}"; done
  echo "ports: [base]"; echo "elements:"
  prev=base
  for i in 1 2 3 4 5 6; do echo "  - {kelvin: [$prev, m$i], k: 1e4, c: 10}"; prev=m$i; done
} > "$T/chain.yaml"

for cmd in check compile; do
  expect 0 '' "$R" $cmd --limit elements=6 --limit dofs=7 "$T/chain.yaml"
  expect 2 'chain.yaml:19:5: error: more than 5 elements in one network' "$R" $cmd --limit elements=5 "$T/chain.yaml"
  expect 2 'chain.yaml:4:1: error: the network has 7 degrees of freedom, more than the limit of 6' \
    "$R" $cmd --limit dofs=6 "$T/chain.yaml"
done
# the library names the limit, the command its flag
expect 2 "the limit of 6 \\(the limit 'dofs'\\)" "$R" check --limit dofs=6 "$T/chain.yaml"
expect 2 '^note: raise it with --limit dofs=N$' "$R" check --limit dofs=6 "$T/chain.yaml"
expect 2 '^note: raise it with --limit elements=N$' "$R" check --limit elements=5 "$T/chain.yaml"
expect 2 'more than 5 elements' "$R" frf "$T/chain.yaml" --drive base --freq 1 --limit elements=5
expect 0 '' "$R" frf "$T/chain.yaml" --drive base --freq 1 --limit dofs=7
expect 2 'unknown limit' "$R" check --limit dof=3 "$T/chain.yaml"
expect 2 'needs a positive integer' "$R" check --limit dofs=0 "$T/chain.yaml"

# a study's networks (seats, occupants, devices, plant) obey the same limits
expect 0 '' "$R" check examples/helicopter/study.yaml
expect 2 'examples/helicopter/airframe.yaml:[0-9]+:1: error: the network has 156 degrees of freedom' \
  "$R" run --no-report -o "$T/o" --limit dofs=100 examples/helicopter/study.yaml
[ ! -e "$T/o/results.json" ] || fail "results written by a refused run"

# matrix files: rows x columns of one matrix
cat > "$T/A.mtx" <<'EOF'
%%MatrixMarket matrix array real general
3 3
-1
0
0
0
-2
0
0
0
-3
EOF
cat > "$T/plant.yaml" <<'EOF'
rideq: 1
kind: plant
name: three-lags
source:
  statespace:
    A: A.mtx
    B: [[1], [1], [1]]
    C: [[1, 1, 1]]
    D: [[0]]
inputs: [f.z]
outputs:
  - {name: a.z, quantity: acceleration}
EOF
expect 0 '' "$R" frf "$T/plant.yaml" --drive f.z --freq 1 --limit matrix-entries=9
expect 2 'A.mtx' "$R" frf "$T/plant.yaml" --drive f.z --freq 1 --limit matrix-entries=8
expect 2 '^note: raise it with --limit matrix-entries=N$' "$R" frf "$T/plant.yaml" --drive f.z --freq 1 --limit matrix-entries=8

# plant states: a state-space plant's order, twice a modal plant's modes
expect 0 '' "$R" check --limit states=3 "$T/plant.yaml"
expect 2 'plant.yaml:6:8: error: the plant has 3 states, more than the limit of 2' "$R" check --limit states=2 "$T/plant.yaml"
expect 0 '' "$R" check --limit states=2 tests/cli/data/numeric/plant-damped.yaml
expect 2 'plant-damped.yaml:9:18: error: 1 modes make 2 states, more than the limit of 1' \
  "$R" check --limit states=1 tests/cli/data/numeric/plant-damped.yaml
expect 2 'the plant has 3 states' "$R" frf "$T/plant.yaml" --drive f.z --freq 1 --limit states=2

# CSV rows and columns of rideq iso rate
awk 'BEGIN { print "t,x,y,z"; for (i = 0; i < 2000; i++) printf "%.3f,0.1,0.2,%.17g\n", i / 1000, sin(i / 10) }' > "$T/a.csv"
expect 0 '' "$R" iso rate "$T/a.csv" --limit csv-rows=2000 --limit csv-cols=4
expect 2 'a.csv:2001:1: error: more than 1999 data rows' "$R" iso rate "$T/a.csv" --limit csv-rows=1999
expect 2 'a.csv:1:1: error: 4 columns in the header, more than the limit of 3' "$R" iso rate "$T/a.csv" --limit csv-cols=3
# past the default of 4096 columns only with the limit raised
awk 'BEGIN { s = "t,x,y,z"; for (i = 0; i < 5000; i++) s = s ",c" i; print s;
  for (r = 0; r < 200; r++) { s = sprintf("%.3f,0.1,0.2,0.3", r / 1000); for (i = 0; i < 5000; i++) s = s ",0"; print s } }' > "$T/wide.csv"
expect 2 'more than the limit of 4096' "$R" iso rate "$T/wide.csv"
expect 0 '' "$R" iso rate "$T/wide.csv" --limit csv-cols=5004
echo "limits: ok"
