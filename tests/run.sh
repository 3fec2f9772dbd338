#!/bin/sh
# The rideq test suite: unit tests (cmocka), CLI tests, diagnostic tests.
# Run by `make check`; BUILD names the build directory (default build).
# Ends with one summary line "N passed, N skipped, N failed".  A CLI test
# that cannot run here (a tool or a privilege missing) exits 77, as in
# Automake, and is shown as "skip" with its last line (the reason), not as
# passed.
# Debian's python3 (with python3-jsonschema and python3-yaml from
# tools/deps.sh) rather than whatever other python3 comes first on PATH.
PATH=/usr/bin:$PATH
export PATH
BUILD=${BUILD:-build}
# under the sanitizers: leaks of libraries rideq does not own (tests/lsan.supp)
LSAN_OPTIONS="suppressions=$PWD/tests/lsan.supp${LSAN_OPTIONS:+:$LSAN_OPTIONS}"
export LSAN_OPTIONS
RIDEQ=${RIDEQ:-$BUILD/rideq}
export BUILD RIDEQ
pass=0
fail=0
skipped=0
failed=""
log=$BUILD/test-logs
mkdir -p "$log"

record() { # name status
  if [ "$2" -eq 0 ]; then pass=$((pass+1)); else fail=$((fail+1)); failed="$failed $1"; fi
}

# Unit tests: every build/tests/test_* binary (each is a cmocka group).
for t in "$BUILD"/tests/test_*; do
  [ -x "$t" ] || continue
  name=unit/$(basename "$t")
  if "$t" >"$log/$(basename "$t").log" 2>&1; then
    record "$name" 0
    echo "ok   $name"
  else
    record "$name" 1
    echo "FAIL $name (log: $log/$(basename "$t").log)"
    tail -n 30 "$log/$(basename "$t").log"
  fi
done

# CLI tests: tests/cli/*.sh, each exits 0 on success.
for t in tests/cli/*.sh; do
  [ -f "$t" ] || continue
  name=cli/$(basename "$t" .sh)
  sh "$t" >"$log/cli-$(basename "$t" .sh).log" 2>&1
  st=$?
  if [ "$st" -eq 0 ]; then
    record "$name" 0
    echo "ok   $name"
  elif [ "$st" -eq 77 ]; then
    skipped=$((skipped+1))
    echo "skip $name ($(tail -n 1 "$log/cli-$(basename "$t" .sh).log"))"
  else
    record "$name" 1
    echo "FAIL $name (log: $log/cli-$(basename "$t" .sh).log)"
    tail -n 30 "$log/cli-$(basename "$t" .sh).log"
  fi
done

# Diagnostic tests: tests/diag/NAME.yaml with NAME.expected = exact stderr
# of `rideq check [NAME.args] NAME.yaml`, which must exit 2.
for f in tests/diag/*.yaml; do
  [ -f "$f" ] || continue
  exp=${f%.yaml}.expected
  name=diag/$(basename "$f" .yaml)
  out=$log/diag-$(basename "$f" .yaml).out
  args=""
  [ -f "${f%.yaml}.args" ] && args=$(cat "${f%.yaml}.args")
  # shellcheck disable=SC2086
  "$RIDEQ" check $args "$f" >/dev/null 2>"$out"
  st=$?
  if [ "$st" -eq 2 ] && [ -f "$exp" ] && cmp -s "$exp" "$out"; then
    record "$name" 0
  else
    record "$name" 1
    echo "FAIL $name (exit $st)"
    if [ -f "$exp" ]; then diff "$exp" "$out" | head -20; else echo "  missing $exp"; cat "$out"; fi
  fi
done
echo "diag tests: $(ls tests/diag/*.yaml 2>/dev/null | wc -l) files checked"

[ -n "$failed" ] && echo "failed:$failed"
echo "$pass passed, $skipped skipped, $fail failed"
[ "$fail" -eq 0 ]
