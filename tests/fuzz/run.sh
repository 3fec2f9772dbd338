#!/bin/sh
# Run the libFuzzer targets and the allocation-failure sweep (`make fuzz`).
# usage: tests/fuzz/run.sh [BUILD_DIR]     (default build/fuzz)
# env:   FUZZ_SECONDS   seconds per target (default 60)
#        FUZZ_TARGETS   which targets (default: check network csv)
#        ALLOCFAIL=0    skip the allocation-failure sweep
#
# Seeds come from examples/ and tests/diag/ (YAML) and from the CSV files
# of the tests plus a few generated here; the growing corpus lives in
# BUILD_DIR/corpus/TARGET (never committed).  A crash, leak, UB report or
# an input slower than 10 s is saved as BUILD_DIR/artifacts/TARGET-* and
# fails the run; turn it into a regression file in tests/diag/ (see
# docs/robustness.md).  Exit status 0 when every target ran clean.
set -u
PATH=/usr/bin:$PATH
B=${1:-build/fuzz}
secs=${FUZZ_SECONDS:-60}
targets=${FUZZ_TARGETS:-check network csv}
status=0
mkdir -p "$B/artifacts" "$B/logs"

seed_yaml() { # dir filter: examples and diag inputs (for network: networks only)
  mkdir -p "$1"
  for f in examples/*/*.yaml tests/diag/*.yaml tests/diag/inc/*.yaml tests/diag/data/*.yaml \
           tests/cli/data/*.yaml tests/cli/data/*/*.yaml; do
    [ -f "$f" ] || continue
    if [ "$2" = network ] && ! grep -q '^kind: *network' "$f"; then continue; fi
    cp "$f" "$1/$(echo "$f" | tr / _)"
  done
}

seed_csv() {
  mkdir -p "$1"
  for f in tests/cli/data/*.csv tests/diag/data/*.csv; do
    [ -f "$f" ] || continue
    cp "$f" "$1/$(echo "$f" | tr / _)"
  done
  # a clean signal with a time column, and the same behind option bytes
  # (tests/fuzz/fuzz_csv.c: fs from time, 100 Hz, 1000 Hz; purposes)
  awk 'BEGIN { print "t,x,y,z"; for (i = 0; i < 300; i++) { t = i / 100;
       printf "%.2f,%.4f,%.4f,%.4f\n", t, 0.3*sin(6.283*2*t), 0.2*cos(6.283*5*t), 9.81 + sin(6.283*4*t) } }' \
    > "$1/tone.csv"
  printf '# comment\ntime;ax;az\n0;0.1;1\n0.01;0.2;-1\n0.02;0.1;1\n0.03;0;0\n' > "$1/semicolon.csv"
  printf 't\tz\n0\t1e-3\n0.5\t2e-3\n1\t-1e-3\n' > "$1/tab.csv"
  for o in 01 02 05 09 0d 12; do
    printf "\\0$(printf %o 0x$o)" > "$1/opt-$o.csv"
    tail -n +1 "$1/tone.csv" | sed 's/^t,//; s/^[0-9.]*,//' >> "$1/opt-$o.csv"
  done
}

for t in $targets; do
  bin=$B/fuzz_$t
  [ -x "$bin" ] || { echo "FAIL fuzz_$t: $bin not built (make fuzz-build)"; status=1; continue; }
  seeds=$B/seed/$t
  rm -rf "$seeds"
  case $t in
    csv) seed_csv "$seeds" ;;
    *) seed_yaml "$seeds" "$t" ;;
  esac
  corpus=$B/corpus/$t
  mkdir -p "$corpus"
  log=$B/logs/fuzz_$t.log
  start=$(date +%s)
  # detect_leaks: a leak is a failure; -timeout: an input slower than 10 s
  # is a hang; -rss_limit_mb: 2 GiB is an out-of-memory failure.
  ASAN_OPTIONS=detect_leaks=1:allocator_may_return_null=1 \
  UBSAN_OPTIONS=print_stacktrace=1:halt_on_error=1 OPENBLAS_NUM_THREADS=1 \
    "$bin" -max_total_time="$secs" -timeout=10 -rss_limit_mb=2048 -max_len=16384 \
      -print_final_stats=1 -artifact_prefix="$B/artifacts/$t-" "$corpus" "$seeds" \
      </dev/null >"$log" 2>&1
  rc=$?
  took=$(( $(date +%s) - start ))
  execs=$(sed -n 's/^stat::number_of_executed_units: *//p' "$log" | tail -n 1)
  cov=$(grep -E '^#[0-9]+' "$log" | tail -n 1 | sed -n 's/.*cov: \([0-9]*\).*/\1/p')
  if [ "$rc" -eq 0 ]; then
    echo "ok   fuzz_$t: ${took} s, ${execs:-?} executions, coverage ${cov:-?}, corpus $(ls "$corpus" | wc -l)"
  else
    echo "FAIL fuzz_$t (exit $rc after ${took} s; log: $log)"
    grep -E 'ERROR|SUMMARY|runtime error|fuzz:|Test unit written' "$log" | head -n 10
    status=1
  fi
done

if [ "${ALLOCFAIL:-1}" != 0 ]; then
  log=$B/logs/allocfail.log
  start=$(date +%s)
  # every N for the small networks and a few bad inputs; a spread of 400 N
  # over the 3-D airframe; a spread of 200 N over the example study and of
  # 100 over a study with a failing configuration, each loaded and run
  # (elaboration, coupling, rating: 19 000 allocations in the example)
  export ASAN_OPTIONS=detect_leaks=1 UBSAN_OPTIONS=print_stacktrace=1:halt_on_error=1 OPENBLAS_NUM_THREADS=1
  if "$B/allocfail" examples/occupants/*.yaml examples/seats/*.yaml examples/absorbers/*.yaml \
       tests/diag/net-floating.yaml tests/diag/param-cycle.yaml tests/diag/use-unknown-param.yaml \
       >"$log" 2>&1 &&
     "$B/allocfail" --budget 400 examples/helicopter/airframe.yaml >>"$log" 2>&1 &&
     "$B/allocfail" --run --budget 200 examples/helicopter/study.yaml >>"$log" 2>&1 &&
     "$B/allocfail" --run --budget 100 tests/cli/data/numeric/partial.yaml >>"$log" 2>&1; then
    echo "ok   allocfail: $(grep -c '^allocfail ' "$log") files, $(awk '/^allocfail /{n += $5} END {print n}' "$log") runs, $(( $(date +%s) - start )) s"
  else
    echo "FAIL allocfail (log: $log)"
    grep -vE '^allocfail ' "$log" | head -n 30
    status=1
  fi
fi
exit $status
