# Outputs never touch inputs (issue 18): `export plant.yaml -o plant.mat`
# once wrote its companion plant file over the input plant.yaml; now the
# companion is plant.mat.yaml and an output that is a file the run read is
# refused (exit 2, naming both), as are an empty -o and the filesystem root
# for every writing command.  The --occupied error path exits 2 (it leaked
# 16 bytes, which LeakSanitizer turned into exit 1).
set -eu
R=${RIDEQ:-build/rideq}
T=$(mktemp -d)
trap 'rm -rf "$T"' EXIT
fail() { echo "outputs_inputs: $*" >&2; exit 1; }
cp -r examples/helicopter examples/seats examples/occupants examples/absorbers "$T/"
H=$T/helicopter
cp "$H/plant.yaml" "$T/plant.orig"

# the reproducer: the input stays, the companion has its own name
"$R" export "$H/plant.yaml" -o "$H/plant.mat" > /dev/null
cmp "$H/plant.yaml" "$T/plant.orig" || fail "export overwrote its input plant.yaml"
[ -f "$H/plant.mat.yaml" ] || fail "no companion plant.mat.yaml"
"$R" check "$H/plant.mat.yaml" || fail "the companion does not check"
"$R" export "$H/plant.yaml" -o "$H/m.mtx" > /dev/null
[ -f "$H/m.mtx.yaml" ] && [ -f "$H/m_A.mtx" ] || fail "no m.mtx.yaml / m_A.mtx"

# an output that is still an input: the companion, or the data file read
cp "$H/plant.mat" "$T/mat.orig"
cp "$H/plant.mat.yaml" "$T/yaml.orig"
set +e
"$R" export "$H/plant.mat.yaml" -o "$H/plant.mat" 2> "$T/e1"; rc1=$?
sed 's|mat: plant.mat|mat: other.mat|' "$H/plant.mat.yaml" > "$H/other.yaml"
cp "$H/plant.mat" "$H/other.mat"
"$R" export "$H/other.yaml" -o "$H/other.mat" 2> "$T/e2"; rc2=$?
set -e
[ $rc1 -eq 2 ] && [ $rc2 -eq 2 ] || fail "export onto an input: exit $rc1, $rc2 (want 2)"
grep -q "the output '$H/plant.mat.yaml' (.*) is the input '$H/plant.mat.yaml'" "$T/e1" || fail "message: $(cat "$T/e1")"
grep -q "is the input '.*other.mat'" "$T/e2" || fail "message: $(cat "$T/e2")"
cmp "$H/plant.mat" "$T/mat.orig" && cmp "$H/plant.mat.yaml" "$T/yaml.orig" || fail "a refused export wrote"

# compile -o onto its own input (a JSON-named network, YAML being JSON's superset)
cp examples/occupants/single-mass.yaml "$T/net.json"
cp "$T/net.json" "$T/net.orig"
set +e
"$R" compile "$T/net.json" -o "$T/net.json" > /dev/null 2> "$T/e3"; rc=$?
set -e
[ $rc -eq 2 ] && grep -q "is the input" "$T/e3" && cmp "$T/net.json" "$T/net.orig" || fail "compile -o input: exit $rc"

# empty and root outputs, for each writing command; nothing lands in /
for args in "run $H/study.yaml -o" "sweep $H/sweep-msa.yaml -o" "merge $T -o" "batch $H/study.yaml -o" \
            "export $H/plant.yaml -o"; do
  for o in '' / //; do
    set +e
    # shellcheck disable=SC2086
    "$R" $args "$o" > /dev/null 2> "$T/e"; rc=$?
    set -e
    [ $rc -eq 2 ] || fail "'$args $o': exit $rc (want 2): $(cat "$T/e")"
    grep -Eq "output path is empty|filesystem root|must end in" "$T/e" || fail "'$args $o': $(cat "$T/e")"
  done
done
[ ! -e /results.json ] && [ ! -e /sweep.csv ] || fail "something was written into /"

# a run whose output directory holds one of the study's inputs under an output's name
mkdir -p "$T/o"
cp "$H/seats.yaml" "$T/o/seats.csv"
sed "s|seatmap: seats.yaml|seatmap: $T/o/seats.csv|" "$H/study.yaml" > "$H/s-in.yaml"
set +e
"$R" run "$H/s-in.yaml" -o "$T/o" --no-report > /dev/null 2> "$T/e4"; rc=$?
set -e
[ $rc -eq 2 ] && grep -q "is the input" "$T/e4" || fail "run onto an input: exit $rc: $(cat "$T/e4")"
cmp "$T/o/seats.csv" "$H/seats.yaml" || fail "run overwrote its input"

# --occupied with an unknown seat: exit 2, and (under ASan) no leak
set +e
"$R" run "$H/study.yaml" --occupied NOPE -o "$T/occ" > /dev/null 2> "$T/e5"; rc=$?
[ ! -e "$T/occ" ] || { echo "outputs_inputs: a refused run created its directory" >&2; exit 1; }
set -e
[ $rc -eq 2 ] || fail "--occupied NOPE: exit $rc (want 2): $(cat "$T/e5")"
echo "outputs_inputs: ok"
