# Values beyond what rideq evaluates (rideq.h: RQ_FREQ_MAX_HZ, RQ_LOAD_MAX,
# RQ_PHASE_MAX_DEG, RQ_EXPOSURE_MAX_S) are refused with a positioned
# message naming the value and the reason, exit 2 — never a bare "bad
# input", "the ISO rating failed" (exit 1 or 2) or an undamped mode.
set -u
R=${RIDEQ:-build/rideq}
T=$(mktemp -d)
trap 'rm -rf "$T"' EXIT
fail() { echo "FAIL: $*"; exit 1; }
expect() { # status, grep pattern, then the command
  want=$1 pat=$2
  shift 2
  "$@" >"$T/out" 2>"$T/err"
  st=$?
  [ $st -eq "$want" ] || { cat "$T/err"; fail "status $st, not $want: $*"; }
  grep -q -- "$pat" "$T/err" || { cat "$T/err"; fail "no '$pat' from: $*"; }
}
S=examples/helicopter/study.yaml
# a load at 8.3e298 Hz (rpm = 1e300): was "study.yaml: error: bad input"
expect 2 'loads.yaml:25:16: error: a harmonic frequency of 8.3333333333333338e+298 Hz is beyond 1e+06 Hz' \
  "$R" run "$S" --no-report -o "$T/a" --set loads.rpm=1e300
# an amplitude of 3.5e299 N (TOW = 1e300): was "the ISO rating failed", exit 1
expect 2 'loads.yaml:27:26: error: a load amplitude of 3.5303939999999994e+299 is beyond 1e+12' \
  "$R" run "$S" --no-report -o "$T/b" --set loads.TOW=1e300
# an exposure of 1e308 s: was accepted (VDV 2e76)
expect 2 'exposure must be a positive time in seconds up to 1e+09 (32 years), got 1e+308' \
  "$R" run "$S" --no-report -o "$T/c" --set study.rating.exposure=1e308
# a phase of 1e308 degrees
cat > "$T/loads.yaml" <<Y
rideq: 1
kind: loads
harmonics:
  - frequency: 24.75
    forces:
      hub.z: {amplitude: 1000, phase: 1e308}
Y
cat > "$T/study.yaml" <<Y
rideq: 1
kind: study
plant: $PWD/examples/helicopter/plant.yaml
loads: loads.yaml
seatmap: $PWD/examples/helicopter/seats.yaml
configurations:
  baseline: {}
baseline: baseline
Y
expect 2 'loads.yaml:6:39: error: a phase of 1e+308 degrees is beyond 1e+06' "$R" run "$T/study.yaml" --no-report -o "$T/d"
expect 2 'loads.yaml:6:39: error: a phase of 1e+308 degrees' "$R" check "$T/study.yaml"
sed -i 's/phase: 1e308/phase: 30/' "$T/loads.yaml"
"$R" run "$T/study.yaml" --no-report -o "$T/e" >/dev/null 2>"$T/err" || { cat "$T/err"; fail "a phase of 30 degrees must run"; }
# frequencies of frf: was an undamped mode (network, exit 1) or silence (plant, study)
for f in "$S" examples/helicopter/plant.yaml examples/occupants/wan-schimmels-1995.yaml; do
  d=hub.z
  [ "$f" = examples/occupants/wan-schimmels-1995.yaml ] && d=seat
  expect 2 'a frequency of 1e+308 Hz is beyond 1e+06 Hz, the highest frequency rideq evaluates' \
    "$R" frf "$f" --drive "$d" --freq 1e308
done
# the bound itself is evaluated
"$R" frf examples/helicopter/plant.yaml --drive hub.z --freq 1e6 >/dev/null 2>"$T/err" || { cat "$T/err"; fail "1 MHz must be evaluated"; }
echo "extremes ok"
