#!/bin/sh
# The full hostile run (CI, under the sanitizers): generate every case of
# tests/hostile/gen.py (truncations at every line and flipped copies of
# every example, and all the hand-made adversarial inputs) and run them.
# usage: tests/hostile/run.sh RIDEQ [OUTDIR]   (default OUTDIR build/hostile)
# env:   SANITIZE set: no address-space limit (ASan needs its shadow
#        memory), a 10 s CPU limit instead of 5 s and 3 times that of wall time
#        HOSTILE_FLIPS flipped copies per example (default 10)
set -u
PATH=/usr/bin:$PATH
R=${1:?usage: tests/hostile/run.sh RIDEQ [OUTDIR]}
OUT=${2:-build/hostile}
rm -rf "$OUT"
python3 tests/hostile/gen.py "$OUT" --flips "${HOSTILE_FLIPS:-10}" || exit 1
if [ -n "${SANITIZE:-}" ]; then opts="--no-ulimit --timeout 10 --wall-factor 3"; else opts="--timeout 5 --mem-mib 1024"; fi
# shellcheck disable=SC2086
python3 tests/hostile/run.py "$R" "$OUT" $opts
st=$?
[ "$st" -eq 0 ] && rm -rf "$OUT"   # keep the evidence of a failure
exit $st
