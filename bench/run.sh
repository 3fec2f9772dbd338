#!/bin/sh
# Run every build/bench/bench_* binary, print its results and keep them in
# bench/results/<name>.csv.  BENCH=smoke asks each benchmark for a tiny,
# fast run (for CI) and keeps its output in $BUILD/bench/smoke/<name>.csv
# instead; BENCH_ONLY=NAME[,NAME...] runs only build/bench/bench_NAME (or
# bench/NAME.py, below);
# BUILD names the build directory (default build); RIDEQ, the rideq binary
# the comparisons time (default $BUILD/rideq; RIDEQ_COMMIT names its commit
# in machine.csv).  BENCH_THREADS: the one thread count of every tool
# (default: all online cores).  Then the comparison
# scripts bench/compare_frf.py, workflow.py, scale_overall.py (below).
# Exit 1 if one failed.
set -u
BUILD=${BUILD:-build}
export BENCH=${BENCH:-full}
# smoke runs must not replace the committed full results
if [ "$BENCH" = smoke ]; then results=$BUILD/bench/smoke; else results=bench/results; fi
mkdir -p "$results"
# One thread count for every tool (rideq, OpenBLAS under NumPy/SciPy and
# Octave): BENCH_THREADS, default every online core.
BENCH_THREADS=${BENCH_THREADS:-$(nproc)}
export BENCH_THREADS OMP_NUM_THREADS=$BENCH_THREADS OPENBLAS_NUM_THREADS=$BENCH_THREADS
# The machine and its load, before and after (key,value lines), kept with
# the results: a shared machine's other jobs move every timing.
machine() {
  {
    echo "key,value"
    echo "date_utc,$(date -u +%Y-%m-%dT%H:%M:%SZ)"
    echo "nproc,$(nproc)"
    lscpu | sed -n 's/^\(Model name\|Thread(s) per core\|Core(s) per socket\|Socket(s)\|CPU(s)\|L2 cache\|L3 cache\|BogoMIPS\|Hypervisor vendor\):[[:space:]]*/\1,/p' |
      sed 's/^\([^,]*\),\(.*\)$/\1,"\2"/'
    echo "mem_total_kib,$(awk '/MemTotal/ {print $2}' /proc/meminfo)"
    echo "threads,$BENCH_THREADS"
    echo "rideq,${RIDEQ:-$BUILD/rideq}"
    echo "rideq_commit,${RIDEQ_COMMIT:-$(git rev-parse --short HEAD 2>/dev/null)}"
    echo "openblas,$(dpkg-query -W -f='${Version}' libopenblas0-pthread 2>/dev/null)"
    echo "blas_alternative,$(readlink -f /etc/alternatives/libblas.so.3-x86_64-linux-gnu 2>/dev/null)"
    echo "octave,$(dpkg-query -W -f='${Version}' octave 2>/dev/null)"
    echo "octave_control,$(dpkg-query -W -f='${Version}' octave-control 2>/dev/null)"
    echo "numpy,$(dpkg-query -W -f='${Version}' python3-numpy 2>/dev/null)"
    echo "scipy,$(dpkg-query -W -f='${Version}' python3-scipy 2>/dev/null)"
    echo "cc,\"$(${CC:-cc} --version | head -1)\""
    echo "loadavg_start,\"$(cut -d' ' -f1-3 /proc/loadavg)\""
  } > "$results/machine.csv.tmp"
}
machine
status=0
found=0
# BENCH_ONLY: a comma-separated list of names (iso, frf, compare_frf, ...)
only() { [ -z "${BENCH_ONLY:-}" ] || case ",$BENCH_ONLY," in *,"$1",*) true ;; *) false ;; esac; }
for b in "$BUILD"/bench/bench_*; do
  [ -x "$b" ] || continue
  found=1
  name=$(basename "$b")
  only "${name#bench_}" || continue
  out=$results/$name.csv
  echo "== $name ($BENCH)"
  if "$b" > "$out.tmp"; then
    mv "$out.tmp" "$out"
    cat "$out"
  else
    echo "FAIL $name"
    rm -f "$out.tmp"
    status=1
  fi
done
[ "$found" -eq 1 ] || echo "no benchmarks in $BUILD/bench"
# The comparisons with Octave and NumPy/SciPy (bench/README.md), each a
# script run by Debian's python (the PATH python3 may lack numpy): full runs
# keep bench/results/NAME.csv; smoke runs (a tiny plant, Octave skipped when
# not installed) check only that the harness works and the tools agree.
PY=/usr/bin/python3
for s in compare_frf workflow scale_overall; do
  only "$s" || continue
  echo "== $s ($BENCH)"
  if ! "$PY" -c 'import numpy, scipy, yaml' 2>/dev/null; then
    echo "FAIL $s: $PY lacks numpy, scipy or yaml (tools/deps.sh bench-smoke)"
    status=1
    continue
  fi
  if [ "$BENCH" = smoke ]; then
    set -- --smoke --csv "$results/$s.csv"
  else
    set --
  fi
  BUILD=$BUILD "$PY" "bench/$s.py" "$@" || { echo "FAIL $s"; status=1; }
done
echo "loadavg_end,\"$(cut -d' ' -f1-3 /proc/loadavg)\"" >> "$results/machine.csv.tmp"
# a partial run (BENCH_ONLY) that ran no comparison keeps the old record
if [ -z "${BENCH_ONLY:-}" ] || only compare_frf || only workflow || only scale_overall; then
  mv "$results/machine.csv.tmp" "$results/machine.csv"
  echo "== summary (bench/summary.py $results: the tables of bench/README.md)"
  "$PY" bench/summary.py "$results" || status=1
else
  rm -f "$results/machine.csv.tmp"
fi
exit $status
