#!/bin/sh
# `make leakcheck`: the test suite under valgrind memcheck.  Every unit test
# runs under valgrind (LEAKCHECK_JOBS at a time, default 2), then
# tests/run.sh runs the CLI and diagnostic tests through
# BUILD/leakcheck/rideq, a wrapper that runs rideq under valgrind.  A
# definite or indirect leak, or any memory error, makes valgrind exit 99 and
# the check fail.  LEAKCHECK_SKIP lists unit tests left out; by default
#   test_enumerate test_svg  take tens of minutes each under valgrind
#   test_iso_filter          compares against long double, which valgrind
#                            computes in double precision: an assertion fails
#                            (and cmocka's early exit then leaks its filter)
# CI checks all three for leaks under AddressSanitizer; LEAKCHECK_SKIP=
# (empty) runs them here too.
set -u
PATH=/usr/bin:$PATH
B=${BUILD:-build}
VG="valgrind -q --error-exitcode=99 --leak-check=full --errors-for-leak-kinds=definite,indirect --show-leak-kinds=definite,indirect"
OPENBLAS_NUM_THREADS=1
export VG B OPENBLAS_NUM_THREADS
mkdir -p "$B/leakcheck"
real=$(cd "$B" && pwd)/rideq
printf '#!/bin/sh\nexec %s "%s" "$@"\n' "$VG" "$real" > "$B/leakcheck/rideq"
chmod +x "$B/leakcheck/rideq"
start=$(date +%s)

set --
for t in "$B"/tests/test_*; do
  [ -x "$t" ] && [ -f "$t" ] || continue
  case " ${LEAKCHECK_SKIP-test_enumerate test_svg test_iso_filter} " in
    *" $(basename "$t") "*) echo "skip valgrind unit/$(basename "$t")"; continue ;;
  esac
  set -- "$@" "$t"
done
unit=0
# shellcheck disable=SC2016
printf '%s\n' "$@" | xargs -P "${LEAKCHECK_JOBS:-2}" -n 1 sh -c '
  n=$(basename "$1"); s=$(date +%s)
  if $VG "$1" > "$B/leakcheck/$n.log" 2>&1; then
    echo "ok   valgrind unit/$n ($(( $(date +%s) - s )) s)"
  else
    echo "FAIL valgrind unit/$n (log: $B/leakcheck/$n.log)"; tail -n 20 "$B/leakcheck/$n.log"; exit 1
  fi' sh || unit=1

RQ_UNDER_VALGRIND=1 RIDEQ=$B/leakcheck/rideq BUILD=$B tests/run.sh
suite=$?
echo "leakcheck: $(( $(date +%s) - start )) s"
[ "$unit" -eq 0 ] && [ "$suite" -eq 0 ]
