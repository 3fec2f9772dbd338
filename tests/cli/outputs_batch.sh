# `rideq optimize` and the studies of `rideq batch` write their results as
# one set, like `rideq run` and `rideq sweep` (docs/batch.md, issue "a
# result directory is one set"):
#  - optimize: optimize.json, optimize-history.csv and the report appear
#    together with the manifest that names them, no staging left; a second
#    writer into the directory is refused before any work, and the
#    previous set stays as it was;
#  - batch: a study with optimize: optimizes (once it ran as a plain study);
#    each DIR/NAME is one set with its manifest; a DIR/NAME that would write
#    over a file the study read is refused for that study (the input stays
#    as it was) while the others run; a locked DIR/NAME fails that study
#    only; two studies whose names differ only after the last dot
#    (a.yaml, a.yml) are refused before anything runs.
set -eu
R=${RIDEQ:-build/rideq}
T=$(mktemp -d)
trap 'rm -rf "$T"' EXIT
fail() { echo "FAIL: $*"; exit 1; }
DH=tests/cli/data/den-hartog
manifest_names() { sed 1d "$1/.rideq-manifest" | awk '{print $1}' | sort | tr '\n' ' '; }

# a small copy of the Den Hartog optimisation (11 excitation points, 12 evaluations)
mkdir -p "$T/in"
cp "$DH"/*.yaml "$T/in/"
sed -e "s#use: \.\./\.\./\.\./\.\./#use: $(pwd)/#" -e 's/steps: 121/steps: 11/' -e 's/max_evaluations: 150/max_evaluations: 12/' \
  "$DH/study.yaml" > "$T/in/dh-opt.yaml"
rm "$T/in/study.yaml"
grep -q 'max_evaluations: 12' "$T/in/dh-opt.yaml" && grep -q 'steps: 11}' "$T/in/dh-opt.yaml" || fail "test set-up: the small study"

# optimize: one set
"$R" optimize "$T/in/dh-opt.yaml" -o "$T/o" > /dev/null 2> "$T/o.err" || { cat "$T/o.err"; fail "optimize"; }
for f in optimize.json optimize-history.csv report.html; do
  [ -s "$T/o/$f" ] || fail "optimize: $f missing"
done
m=$(manifest_names "$T/o")
for f in optimize.json optimize-history.csv report.html plots/history.svg; do
  case " $m" in *" $f "*) ;; *) fail "optimize: the manifest ($m) does not name $f";; esac
done
[ -z "$(ls -a "$T/o" | grep -e rideq-staging -e '\.tmp' || true)" ] || fail "optimize: staging left behind"

# optimize: a second writer is refused before any work; the set is kept
python3 - "$R" "$T/in/dh-opt.yaml" "$T/o" <<'PY' || fail "optimize: concurrent writer"
import fcntl, os, subprocess, sys
r, s, d = sys.argv[1:]
before = {f: open(os.path.join(d, f), "rb").read() for f in ("optimize.json", "optimize-history.csv", ".rideq-manifest")}
fd = os.open(os.path.join(d, ".rideq-lock"), os.O_RDWR | os.O_CREAT)
fcntl.flock(fd, fcntl.LOCK_EX)
p = subprocess.run([r, "optimize", s, "-o", d], capture_output=True, text=True)
assert p.returncode == 1, (p.returncode, p.stderr)
assert "another rideq is writing into" in p.stderr, p.stderr
assert {f: open(os.path.join(d, f), "rb").read() for f in before} == before
os.close(fd)
PY

# batch: an optimize study optimizes, a plain study and a sweep each one set
sed -e '/^optimize:/,$d' "$T/in/dh-opt.yaml" > "$T/in/dh-plain.yaml"
grep -q '^optimize:' "$T/in/dh-opt.yaml" || fail "the Den Hartog study has no optimize: section"
"$R" batch "$T/in/dh-opt.yaml" "$T/in/dh-plain.yaml" -o "$T/b" > "$T/b.out" 2> "$T/b.err" \
  || { cat "$T/b.out" "$T/b.err"; fail "batch"; }
[ -s "$T/b/dh-opt/optimize.json" ] || fail "batch: the optimize: study did not optimize"
[ ! -e "$T/b/dh-opt/results.json" ] || fail "batch: the optimize: study ran as a plain study"
cmp "$T/o/optimize.json" "$T/b/dh-opt/optimize.json" || fail "batch: optimize.json differs from rideq optimize's"
[ "$(manifest_names "$T/b/dh-plain")" = "contacts.csv harmonics.csv results.json seats.csv " ] || fail "batch: plain study's manifest: $(manifest_names "$T/b/dh-plain")"
case "$(manifest_names "$T/b/dh-opt")" in *optimize.json*) ;; *) fail "batch: optimize study's manifest";; esac

# batch: a DIR/NAME over an input of that study is refused; the others run
mkdir -p "$T/b2/dh-plain"
cp "$T/in/loads.yaml" "$T/b2/dh-plain/seats.csv"
sed -e "s#^loads: .*#loads: $T/b2/dh-plain/seats.csv#" "$T/in/dh-plain.yaml" > "$T/in/x.yaml"
grep -q "^loads: $T/b2/dh-plain/seats.csv" "$T/in/x.yaml" || fail "test set-up: the study's loads line"
mv "$T/in/x.yaml" "$T/in/dh-plain.yaml"
cp "$T/b2/dh-plain/seats.csv" "$T/loads.before"
st=0
"$R" batch "$T/in/dh-plain.yaml" "$T/in/dh-opt.yaml" -o "$T/b2" > "$T/b2.out" 2> "$T/b2.err" || st=$?
[ "$st" -eq 1 ] || { cat "$T/b2.out" "$T/b2.err"; fail "batch over an input: exit $st, expected 1"; }
grep -q "is the input '.*seats.csv' of this run: not overwritten" "$T/b2.err" || { cat "$T/b2.err"; fail "batch over an input: message"; }
cmp "$T/loads.before" "$T/b2/dh-plain/seats.csv" || fail "batch wrote over an input"
[ -s "$T/b2/dh-opt/optimize.json" ] || fail "batch over an input: the other study did not run"
grep -q '^1 of 2 studies failed' "$T/b2.out" || fail "batch over an input: the count"

# batch: a locked DIR/NAME fails that study only, and leaves its set
python3 - "$R" "$T/in/dh-opt.yaml" "$T/b" <<'PY' || fail "batch: locked study directory"
import fcntl, os, subprocess, sys
r, s, d = sys.argv[1:]
sd = os.path.join(d, "dh-opt")
before = open(os.path.join(sd, "optimize.json"), "rb").read()
fd = os.open(os.path.join(sd, ".rideq-lock"), os.O_RDWR | os.O_CREAT)
fcntl.flock(fd, fcntl.LOCK_EX)
p = subprocess.run([r, "batch", s, "-o", d], capture_output=True, text=True)
assert p.returncode == 1, (p.returncode, p.stdout, p.stderr)
assert "another rideq is writing into" in p.stderr, p.stderr
assert open(os.path.join(sd, "optimize.json"), "rb").read() == before
os.close(fd)
PY

# batch: names that collide once the extension is dropped
cp "$T/in/dh-opt.yaml" "$T/in/dh-opt.yml"
st=0
"$R" batch "$T/in/dh-opt.yaml" "$T/in/dh-opt.yml" -o "$T/b3" 2> "$T/b3.err" > /dev/null || st=$?
[ "$st" -eq 2 ] || fail "a.yaml + a.yml: exit $st"
grep -q "would both write $T/b3/dh-opt; rename one" "$T/b3.err" || { cat "$T/b3.err"; fail "a.yaml + a.yml: message"; }
[ ! -e "$T/b3/dh-opt" ] || fail "a.yaml + a.yml: something ran"
echo "outputs_batch: ok"
