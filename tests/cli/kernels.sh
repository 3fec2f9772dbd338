# The same bytes from every kernel path (runtime/frf.c: portable C, AVX2+FMA,
# AVX-512VL) chosen with RQ_KERNEL, as docs/cluster.md promises: the example
# study (network plant, and the same plant exported to a state space, whose
# response goes through the kernels) and `rideq frf` of a generated
# 520-state plant with 5 inputs (padding and tails of the vector kernels).
# Compares results.json, seats.csv, overall.csv and the frf JSON with cmp.
# Skips (exit 0, with a message) when the CPU has only the portable path.
set -eu
PATH=/usr/bin:$PATH
R=${RIDEQ:-build/rideq}
T=$(mktemp -d)
trap 'rm -rf "$T"' EXIT
flags=$(grep -o -w 'avx2\|fma\|avx512f\|avx512vl' /proc/cpuinfo 2>/dev/null | sort -u | tr '\n' ' ' || true)
has() { case " $flags " in *" $1 "*) return 0 ;; esac; return 1; }
paths=portable
if has avx2 && has fma; then
  paths="$paths avx2"
  if has avx512f && has avx512vl; then paths="$paths avx512"; fi
fi
if [ "$paths" = portable ]; then
  echo "kernels: skipped, this CPU has only the portable kernels (no AVX2+FMA)"
  exit 77 # skipped (tests/run.sh)
fi
echo "kernel paths on this CPU: $paths"

mkdir -p "$T/examples"
cp -r examples/helicopter examples/seats examples/occupants examples/absorbers "$T/examples/"
H=$T/examples/helicopter
"$R" export "$H/plant.yaml" -o "$H/ss.mat"
sed "s|plant: plant.yaml|plant: ss.mat.yaml|" "$H/study.yaml" > "$H/study-ss.yaml"

# a dense 520-state plant: lightly damped modes (1-60 Hz, 2-5 %) coupled by a
# small seeded dense perturbation, in Matrix Market files
python3 - "$T" <<'PY'
import math, random, sys
d, n, m, p = sys.argv[1], 520, 5, 7
rng = random.Random(2631)
A = [[0.0] * n for _ in range(n)]
for k in range(n // 2):
    w = 2 * math.pi * 60 ** (rng.random())
    z = 0.02 + 0.03 * rng.random()
    i = 2 * k
    A[i][i] = A[i + 1][i + 1] = -z * w
    A[i][i + 1], A[i + 1][i] = w * math.sqrt(1 - z * z), -w * math.sqrt(1 - z * z)
for i in range(n):
    for j in range(n):
        A[i][j] += 0.002 * (2 * rng.random() - 1)
def mtx(name, rows):
    with open("%s/%s.mtx" % (d, name), "w") as f:
        f.write("%%%%MatrixMarket matrix array real general\n%d %d\n" % (len(rows), len(rows[0])))
        for j in range(len(rows[0])):
            for r in rows:
                f.write("%.17g\n" % r[j])
mtx("A", A)
mtx("B", [[rng.uniform(-1, 1) for _ in range(m)] for _ in range(n)])
mtx("C", [[rng.uniform(-1, 1) for _ in range(n)] for _ in range(p)])
with open(d + "/big.yaml", "w") as f:
    f.write("rideq: 1\nkind: plant\nname: kernels-520\nsource:\n"
            "  statespace: {A: A.mtx, B: B.mtx, C: C.mtx}\n"
            "inputs: [%s]\noutputs: [%s]\n" % (", ".join("u%d" % i for i in range(m)),
                                                ", ".join("y%d" % i for i in range(p))))
PY

for k in $paths; do
  RQ_KERNEL=$k "$R" run "$H/study.yaml" -o "$T/net-$k" --overall --no-report > /dev/null
  RQ_KERNEL=$k "$R" run "$H/study-ss.yaml" -o "$T/ss-$k" --overall --no-report > /dev/null
  RQ_KERNEL=$k "$R" frf "$T/big.yaml" --drive all --from 0.5 --to 80 --points 40 --log --json > "$T/frf-$k.json"
done
for k in $paths; do
  [ "$k" = portable ] && continue
  for f in results.json seats.csv overall.csv; do
    cmp "$T/net-portable/$f" "$T/net-$k/$f"
    cmp "$T/ss-portable/$f" "$T/ss-$k/$f"
  done
  cmp "$T/frf-portable.json" "$T/frf-$k.json"
done
# the frf is a real result, not an empty or failed one
python3 - "$T/frf-portable.json" <<'PY'
import json, math, sys
doc = json.load(open(sys.argv[1]))
assert len(doc["frequency_hz"]) == 40
assert len(doc["responses"]) == 35
assert all(math.isfinite(x) for r in doc["responses"] for x in r["re"] + r["im"])
assert any(x != 0 for r in doc["responses"] for x in r["re"])
PY
# a request for kernels the CPU lacks falls back; an unknown value is auto
RQ_KERNEL=avx512 "$R" frf "$T/big.yaml" --drive u0 --freq 10 --json > "$T/a.json"
RQ_KERNEL=nonsense "$R" frf "$T/big.yaml" --drive u0 --freq 10 --json > "$T/b.json"
cmp "$T/a.json" "$T/b.json"
echo "kernels ok: $paths give the same bytes"
