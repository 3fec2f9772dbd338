# A sweep resumes by content hash, and the hash covers the bytes of the
# matrix files the plant reads, not only the YAML: after a matrix file is
# changed no point is served from the earlier run, and restoring the file
# brings the earlier points back.
set -eu
R=${RIDEQ:-build/rideq}
T=$(mktemp -d)
trap 'rm -rf "$T"' EXIT
D=$PWD/tests/cli/data/numeric

# a 100 kg floor on a 2 % damped 3 Hz mode, as a state space with A in a file
mtx() { # k c: A = [0 1; -k/m -c/m]
  awk -v k="$1" -v c="$2" 'BEGIN { m = 100; print "%%MatrixMarket matrix array real general"; print "2 2";
    printf "0\n%.17g\n1\n%.17g\n", -k / m, -c / m }'
}
mtx 35530.575843921688 150.79644737231007 > "$T/A.mtx"
cat > "$T/plant.yaml" <<'EOF'
rideq: 1
kind: plant
name: floor
source:
  statespace:
    A: A.mtx
    B: [[0], [0.01]]
    C: [[1, 0]]
inputs: [S1.z]
outputs: [S1.z]
EOF
cat > "$T/sweep.yaml" <<EOF
rideq: 1
kind: study
name: absorber-mass
plant: plant.yaml
loads: $D/loads.yaml
seatmap: $D/seats.yaml
configurations:
  baseline: {}
  tmd:
    devices:
      - {name: tmd, use: $PWD/examples/absorbers/den-hartog-absorber.yaml, params: {M: 100, K: 35530.575843921688}, attach: {host: S1.z}}
baseline: baseline
sweep:
  list:
    device.tmd.mu: [0.02, 0.05, 0.1]
  results: ["tmd:a_v.max", "baseline:a_v.max"]
EOF
"$R" sweep "$T/sweep.yaml" -o "$T/out" --no-report > "$T/1.out"
grep -q "(3 computed, 0 reused, 0 failed)" "$T/1.out"
cp "$T/out/sweep.csv" "$T/first.csv"
"$R" sweep "$T/sweep.yaml" -o "$T/out" --no-report > "$T/2.out"
grep -q "(0 computed, 3 reused, 0 failed)" "$T/2.out"
# a stiffer floor: same YAML, other matrix bytes
cp "$T/A.mtx" "$T/A.orig"
mtx 45530.575843921688 150.79644737231007 > "$T/A.mtx"
"$R" sweep "$T/sweep.yaml" -o "$T/out" --no-report > "$T/3.out"
grep -q "(3 computed, 0 reused, 0 failed)" "$T/3.out" || { cat "$T/3.out"; echo "FAIL: points reused after A.mtx changed"; exit 1; }
! cmp -s "$T/first.csv" "$T/out/sweep.csv" || { echo "FAIL: same results for another plant"; exit 1; }
# the original bytes again: the first run's points are still there
cp "$T/A.orig" "$T/A.mtx"
"$R" sweep "$T/sweep.yaml" -o "$T/out" --no-report > "$T/4.out"
grep -q "(0 computed, 3 reused, 0 failed)" "$T/4.out"
cmp "$T/first.csv" "$T/out/sweep.csv"
echo "sweep data-file hash: ok"
