#!/bin/sh
# tests/tsan.sh — the threaded paths under ThreadSanitizer: the library is
# rebuilt with SANITIZE=thread (build/sanitize-thread) and runs
#   - unit tests that start threads: two studies in two threads of one
#     process (test_threads), the frequency response over many frequencies
#     (test_frf), the seating enumeration (test_enumerate), sweeps (test_sweep);
#   - the command: an FRF over 400 frequencies (a thread per core), the example
#     study with its overall rating and report, a sweep with --jobs 2 and a
#     batch of two studies with --jobs 2.
# Any data race reported fails the run (halt_on_error).  Run by .ci/run.
set -eu
cd "$(dirname "$0")/.."
B=build/sanitize-thread
make -s -j2 SANITIZE=thread all $B/tests/test_threads $B/tests/test_frf $B/tests/test_enumerate $B/tests/test_sweep
TSAN_OPTIONS="halt_on_error=1 second_deadlock_stack=1 ${TSAN_OPTIONS:-}"
# OpenBLAS's own worker threads synchronise in code ThreadSanitizer does not
# see (it is not instrumented), so a threaded BLAS reads as racy; rideq runs
# it single-threaded (rq_blas_set_threads, which the command calls), and the
# unit tests that do not call it get the same from the environment.
OPENBLAS_NUM_THREADS=1
export TSAN_OPTIONS OPENBLAS_NUM_THREADS
T=$(mktemp -d)
trap 'rm -rf "$T"' EXIT
for t in test_threads test_frf test_enumerate test_sweep; do
  echo "tsan: unit/$t"
  "$B/tests/$t" >"$T/$t.log" 2>&1 || { tail -n 60 "$T/$t.log"; echo "tsan: unit/$t FAILED"; exit 1; }
done
R=$B/rideq
echo "tsan: rideq frf (400 frequencies, a thread per core)"
"$R" frf examples/helicopter/study.yaml --drive hub.z --config msa --from 1 --to 60 --points 400 --log \
  --json >"$T/frf.json" 2>"$T/frf.err" || { cat "$T/frf.err"; exit 1; }
echo "tsan: rideq run --overall (enumeration and report)"
"$R" run examples/helicopter/study.yaml --overall -o "$T/run" >/dev/null 2>"$T/run.err" || { cat "$T/run.err"; exit 1; }
echo "tsan: rideq sweep --jobs 2"
"$R" sweep examples/helicopter/sweep-msa.yaml --jobs 2 -o "$T/sweep" >/dev/null 2>"$T/sweep.err" || { cat "$T/sweep.err"; exit 1; }
echo "tsan: rideq batch --jobs 2"
printf 'rideq: 1\nkind: study\nuse: %s/tests/cli/data/den-hartog/study.yaml\n' "$PWD" > "$T/den-hartog.yaml"
"$R" batch examples/helicopter/study.yaml "$T/den-hartog.yaml" --jobs 2 -o "$T/batch" >/dev/null \
  2>"$T/batch.err" || { cat "$T/batch.err"; exit 1; }
echo "tsan: clean"
