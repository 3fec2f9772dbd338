# Writes verified or not made (issue 18): on a full disk (a small tmpfs)
# every output kind fails with exit 1 and leaves the previous file as it
# was: a run's set (results.json JSON, seats.csv CSV, plots/*.svg SVG,
# report.html HTML), export's MAT v5, v7.3 and Matrix Market, compile's MAT
# v5 and JSON.  Once the MAT v5 writer ignored the write errors and renamed
# a truncated file over a good one with exit 0.  Two rounds: no space left
# at all, and 48 KiB left (a write that fails part-way).  Needs root to
# mount the tmpfs; skipped otherwise.
set -eu
R=${RIDEQ:-build/rideq}
skip() { echo "outputs_fulldisk: skipped: $*"; exit 77; } # 77: skipped (tests/run.sh)
[ "$(id -u)" -eq 0 ] || skip "not root (mounting a tmpfs needs it)"
T=$(mktemp -d)
M=$T/disk
mkdir -p "$M"
mount -t tmpfs -o size=24m tmpfs "$M" 2>/dev/null || { rm -rf "$T"; skip "mount -t tmpfs failed"; }
trap 'umount "$M" 2>/dev/null; rm -rf "$T"' EXIT
fail() { echo "outputs_fulldisk: $*" >&2; exit 1; }
# under the sanitizers: libhdf5's own blocks after a failed close are not
# rideq's leaks (tests/lsan.supp)
LSAN_OPTIONS="suppressions=$PWD/tests/lsan.supp${LSAN_OPTIONS:+:$LSAN_OPTIONS}"
export LSAN_OPTIONS
H=examples/helicopter

# the previous outputs, written while there is room
"$R" run "$H/study.yaml" --overall -o "$M/run" > /dev/null
"$R" export "$H/plant.yaml" -o "$M/p5.mat" > /dev/null
"$R" export "$H/plant.yaml" -o "$M/p73.mat" --v73 > /dev/null
"$R" export "$H/plant.yaml" -o "$M/pm.mtx" > /dev/null
"$R" compile "$H/airframe.yaml" -o "$M/af.mat" > /dev/null
"$R" compile "$H/airframe.yaml" -o "$M/af.json" > /dev/null
"$R" compile "$H/airframe.yaml" -o "$M/af.mtx" > /dev/null
cp -a "$M" "$T/before"

for free_kib in 0 48; do
  # fill the disk, then give back free_kib
  dd if=/dev/zero of="$M/slack" bs=1k count="$free_kib" 2>/dev/null
  dd if=/dev/zero of="$M/fill" bs=64k 2>/dev/null || true
  rm -f "$M/slack"
  for cmd in "run $H/study.yaml --overall -o $M/run" "run $H/study.yaml --set study.m_msa=12 -o $M/run" \
             "export $H/plant.yaml -o $M/p5.mat" "export $H/plant.yaml -o $M/p73.mat --v73" \
             "export $H/plant.yaml -o $M/pm.mtx" "compile $H/airframe.yaml -o $M/af.mat" \
             "compile $H/airframe.yaml -o $M/af.json" "compile $H/airframe.yaml -o $M/af.mtx"; do
    set +e
    # shellcheck disable=SC2086
    "$R" $cmd > /dev/null 2> "$T/err"; rc=$?
    set -e
    [ $rc -eq 1 ] || fail "$free_kib KiB free: '$cmd': exit $rc (want 1): $(cat "$T/err")"
  done
  rm -f "$M/fill"
  diff -r "$T/before" "$M" > "$T/diff" || fail "$free_kib KiB free: outputs changed: $(cat "$T/diff")"
done
echo "outputs_fulldisk: ok"
