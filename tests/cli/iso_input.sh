# rideq iso rate on rates it cannot honour (issue 18): a rate too low for a
# weighting is an error (exit 2) unless --allow-low-rate, whose warning goes
# to stderr with nothing on stdout but the rating; a rate past the designed
# bound is named with its bound, not called too low; a --fs that the time
# column contradicts is an error at the first row that shows it, unless
# --ignore-time (once it was accepted silently).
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
python3 -c "
import math
print('t,z')
for i in range(3000): print('%.4f,%.6f' % (i / 1000.0, math.sin(i * 0.3)))" > "$T/tz.csv"
"$R" iso rate "$T/tz.csv" --fs 2000 >"$T/out" 2>"$T/err"; st=$?
[ "$st" -eq 2 ] || fail "--fs against the time column: exit $st, expected 2"
grep -qx "$T/tz.csv:3:1: error: time step 0.001 s differs from the sampling interval 0.0005 s by more than 1 %" "$T/err" \
  || fail "--fs against the time column: $(cat "$T/err")"
grep -qx "note: the sampling rate was given as 2000 Hz" "$T/err" || fail "no note naming the given rate"
grep -q "add --ignore-time" "$T/err" || fail "no --ignore-time note"
[ "$(grep -c error "$T/err")" -eq 1 ] || fail "the contradiction said more than once"
"$R" iso rate "$T/tz.csv" --fs 2000 --ignore-time >/dev/null 2>"$T/err" || fail "--ignore-time: $(cat "$T/err")"
"$R" iso rate "$T/tz.csv" --fs 1000 >"$T/a" 2>"$T/err" || fail "--fs agreeing with the time column: $(cat "$T/err")"
"$R" iso rate "$T/tz.csv" >"$T/b" 2>"$T/err" || fail "the rate from the time column: $(cat "$T/err")"
# the same rating; only the first line says where the rate came from
[ "$(tail -n +2 "$T/a")" = "$(tail -n +2 "$T/b")" ] || fail "--fs 1000 and the time column's 1000 Hz rate differently"
echo "iso input ok"
