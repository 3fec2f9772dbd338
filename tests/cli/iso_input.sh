# rideq iso rate on rates it cannot honour (issue 18): a rate too low for a
# weighting is an error (exit 2) unless --allow-low-rate, whose warning goes
# to stderr with nothing on stdout but the rating; a rate past the designed
# bound is named with its bound, not called too low.
set -u
R=${RIDEQ:-build/rideq}
T=$(mktemp -d)
trap 'rm -rf "$T"' EXIT
fail() { echo "FAIL: $*"; exit 1; }
python3 -c "
import math
print('z')
for i in range(3000): print(math.sin(i * 0.3))" > "$T/z.csv"
"$R" iso rate "$T/z.csv" --fs 100 >"$T/out" 2>"$T/err"; st=$?
[ "$st" -eq 2 ] || fail "too low a rate: exit $st, expected 2"
grep -q "sampling rate 100 Hz is too low for Wk: .*--allow-low-rate rates it anyway" "$T/err" || fail "too low a rate: $(cat "$T/err")"
[ -s "$T/out" ] && fail "too low a rate: output on stdout"
"$R" iso rate "$T/z.csv" --fs 100 --allow-low-rate >"$T/out" 2>"$T/err"; st=$?
[ "$st" -eq 0 ] || fail "--allow-low-rate: exit $st"
grep -q "warning" "$T/out" && fail "a warning on stdout"
grep -q "^rideq: warning: axis z: the digital Wk at 100 Hz deviates" "$T/err" || fail "no warning on stderr"
"$R" iso rate "$T/z.csv" --fs 1e308 >"$T/out" 2>"$T/err"; st=$?
[ "$st" -eq 2 ] || fail "--fs 1e308: exit $st"
grep -qx "rideq: error: sampling rate 1e+308 Hz is beyond the 1e+08 Hz the digital weightings are designed for" "$T/err" \
  || fail "--fs 1e308: $(cat "$T/err")"
"$R" iso rate "$T/z.csv" --fs 1000 >/dev/null 2>"$T/err" || fail "a good rate: $(cat "$T/err")"
echo "iso input ok"
