# Frequency lists and grids (rideq frf, rideq iso weights): each bad value is
# named with what is wrong with it, exit 2 (issue 19: once a generic "bad
# frequency list or grid").
set -u
R=${RIDEQ:-build/rideq}
T=$(mktemp -d)
trap 'rm -rf "$T"' EXIT
fail() { echo "FAIL: $*"; exit 1; }
ws=examples/occupants/wan-schimmels-1995.yaml

# expect MESSAGE ARGS...: exit 2 and MESSAGE as the first line of stderr
expect() {
  msg=$1
  shift
  "$@" >/dev/null 2>"$T/err"
  rc=$?
  [ $rc -eq 2 ] || fail "$* exited $rc, not 2"
  [ "$(head -1 "$T/err")" = "rideq: $msg" ] || fail "$*: got '$(head -1 "$T/err")', want 'rideq: $msg'"
}
for cmd in "frf $ws --drive seat" "iso weights --weighting wk"; do
  # shellcheck disable=SC2086
  set -- $cmd
  expect "--freq item 2 is empty (a frequency between two commas, or none at all)" "$R" "$@" --freq 1,,2
  expect "--freq item 1 is empty (a frequency between two commas, or none at all)" "$R" "$@" --freq ,1
  expect "--freq item 3 is empty (a frequency between two commas, or none at all)" "$R" "$@" --freq 1,2,
  expect "--freq item 2 '4Hz' is not a number" "$R" "$@" --freq 1,4Hz
  expect "--freq item 1 '1e999' is out of range" "$R" "$@" --freq 1e999
  expect "--freq item 1 'nan' is not a finite number" "$R" "$@" --freq nan
  expect "--from 'one' is not a number" "$R" "$@" --from one --to 2 --points 3
  expect "--to 'inf' is not a finite number" "$R" "$@" --from 1 --to inf --points 3
  expect "--points '3.5x' is not a number" "$R" "$@" --from 1 --to 2 --points 3.5x
  expect "--points must be a whole number from 1 to 10000000, got '2.5'" "$R" "$@" --from 1 --to 2 --points 2.5
  expect "--points must be a whole number from 1 to 10000000, got '0'" "$R" "$@" --from 1 --to 2 --points 0
  expect "--points must be a whole number from 1 to 10000000, got '1e8'" "$R" "$@" --from 1 --to 2 --points 1e8
  expect "--to 0.5 is below --from 1 (the grid runs upwards)" "$R" "$@" --from 1 --to 0.5 --points 3
  expect "--log needs --from above 0, got '0'" "$R" "$@" --from 0 --to 2 --points 3 --log
done
# the good forms still work
"$R" frf "$ws" --drive seat --freq 1,2 --csv >"$T/ok" || fail "a good list"
[ "$(wc -l <"$T/ok")" -eq 3 ] || fail "two rows"
"$R" iso weights --weighting wk --from 1 --to 10 --points 4 --log --csv >"$T/ok" || fail "a good grid"
[ "$(sed -n 2p "$T/ok" | cut -d, -f1)" = 1 ] || fail "grid starts at 1"
[ "$(sed -n 5p "$T/ok" | cut -d, -f1)" = 10 ] || fail "grid ends at 10"
echo ok
