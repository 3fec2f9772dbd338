# A result directory is one set (issue 18).  `rideq run -o DIR` stages its
# files in DIR/.rideq-staging-PID and makes them visible together, the
# manifest DIR/.rideq-manifest last:
# - re-using DIR for another run removes the files of the previous set this
#   one did not write (overall.csv, stale SVGs) and keeps the user's own;
# - a second writer into DIR (run or sweep) is refused (exit 1) while the
#   first holds the lock;
# - kill -9 at random moments (at least 20 kills each of `rideq run` and
#   `rideq sweep`, alternating two runs whose sets differ) never leaves a
#   manifest that does not describe the visible files, and those files are
#   always the bytes of one complete run; the next run finishes or drops
#   what the killed one left.
set -eu
R=${RIDEQ:-build/rideq}
T=$(mktemp -d)
trap 'rm -rf "$T"' EXIT
fail() { echo "outputs_set: $*" >&2; exit 1; }
S=examples/helicopter/study.yaml

# stale files of the old set go, the user's stay
"$R" run "$S" --overall -o "$T/d" > /dev/null
[ -f "$T/d/overall.csv" ] && [ -f "$T/d/plots/overall.svg" ] && [ -f "$T/d/.rideq-manifest" ] || fail "first set incomplete"
echo mine > "$T/d/notes.txt"
echo mine > "$T/d/plots/mine.svg"
"$R" run "$S" -o "$T/d" > /dev/null
[ ! -e "$T/d/overall.csv" ] || fail "stale overall.csv kept"
[ ! -e "$T/d/plots/overall.svg" ] || fail "stale plots/overall.svg kept"
[ -f "$T/d/notes.txt" ] && [ -f "$T/d/plots/mine.svg" ] || fail "a user's file was removed"
[ -z "$(ls -a "$T/d" | grep rideq-staging || true)" ] || fail "staging left behind"

# the lock: a second writer is refused with a message, and writes nothing
python3 - "$R" "$S" "$T/d" <<'PY' || fail "concurrent writer"
import fcntl, os, subprocess, sys
r, s, d = sys.argv[1:]
before = {f: open(os.path.join(d, f), "rb").read() for f in ("results.json", "seats.csv")}
fd = os.open(os.path.join(d, ".rideq-lock"), os.O_RDWR | os.O_CREAT)
fcntl.flock(fd, fcntl.LOCK_EX)
p = subprocess.run([r, "run", s, "--overall", "-o", d], capture_output=True, text=True)
assert p.returncode == 1, p.returncode
assert "another rideq is writing into" in p.stderr, p.stderr
assert {f: open(os.path.join(d, f), "rb").read() for f in before} == before
p = subprocess.run([r, "sweep", "examples/helicopter/sweep-msa.yaml", "-o", d], capture_output=True, text=True)
assert p.returncode == 1 and "another rideq is writing into" in p.stderr, (p.returncode, p.stderr)
assert not os.path.exists(os.path.join(d, "sweep.csv")) and not os.path.exists(os.path.join(d, "points"))
os.close(fd)
PY

# kill -9 at random moments, of `rideq run` and of `rideq sweep` (two small
# sweeps of different shapes into one directory: their point files are
# outside the set, each complete on its own)
mkdir -p "$T/sw"
cp -r examples/helicopter examples/seats examples/occupants examples/absorbers "$T/sw/"
cat > "$T/sw/helicopter/sw-a.yaml" <<'YAML'
rideq: 1
kind: study
use: study.yaml
name: sw-a
sweep:
  grid:
    study.m_msa: [10, 20]
    study.f_target: [24.5, 25.0]
  results: ["msa:pi", "msa:a_v.max"]
YAML
cat > "$T/sw/helicopter/sw-b.yaml" <<'YAML'
rideq: 1
kind: study
use: study.yaml
name: sw-b
sweep:
  grid:
    study.m_msa: [12, 18, 24]
  results: ["msa:pi", "msa+mva:a_v.max"]
YAML
python3 - "$R" "$S" "$T" <<'PY' || fail "kill loop"
import os, random, subprocess, sys, time
r, s, t = sys.argv[1:]
sw = f"{t}/sw/helicopter"
families = {
    "run": {"a": [r, "run", s, "--overall"], "b": [r, "run", s, "--set", "study.m_msa=12"]},
    "sweep": {"a": [r, "sweep", f"{sw}/sw-a.yaml", "--quiet"], "b": [r, "sweep", f"{sw}/sw-b.yaml", "--quiet"]},
}

def snapshot(d):
    """The visible files of the set: everything but rideq's own dot files,
    staging directories and a sweep's point files."""
    out = {}
    for root, dirs, files in os.walk(d):
        dirs[:] = [x for x in dirs if not x.startswith(".rideq-staging") and not (root == d and x == "points")]
        for f in files:
            rel = os.path.relpath(os.path.join(root, f), d)
            if f in (".rideq-lock", ".rideq-manifest"): continue
            out[rel] = open(os.path.join(root, f), "rb").read()
    return out

def manifest(d):
    try: lines = open(os.path.join(d, ".rideq-manifest")).read().splitlines()
    except FileNotFoundError: return None
    assert lines[0] == "rideq-manifest 1", lines[0]
    return {l.rsplit(" ", 1)[0]: int(l.rsplit(" ", 1)[1]) for l in lines[1:]}

random.seed(18)
for fam, runs in families.items():
    ref, span = {}, {}
    for k, cmd in runs.items():
        subprocess.run(cmd + ["-o", f"{t}/ref-{fam}-{k}"], check=True, stdout=subprocess.DEVNULL)
        t0 = time.time()  # a second run: what a run into a used directory takes (a sweep's points are there)
        subprocess.run(cmd + ["-o", f"{t}/ref-{fam}-{k}"], check=True, stdout=subprocess.DEVNULL)
        span[k] = time.time() - t0
        ref[k] = snapshot(f"{t}/ref-{fam}-{k}")
    assert set(ref["a"]) != set(ref["b"]), fam
    d = f"{t}/k-{fam}"
    subprocess.run(runs["a"] + ["-o", d], check=True, stdout=subprocess.DEVNULL)
    kills = unlisted = i = 0
    while (kills < 20 or i < 24) and i < 60:
        k = "ab"[i % 2]
        i += 1
        p = subprocess.Popen(runs[k] + ["-o", d], stdout=subprocess.DEVNULL, stderr=subprocess.DEVNULL)
        time.sleep(random.uniform(0.0, 0.95 * span[k]))
        if p.poll() is None:
            p.kill(); kills += 1
        p.wait()
        m = manifest(d)
        if m is None:  # killed while the files moved: no set is declared complete
            unlisted += 1
            continue
        vis = snapshot(d)
        which = [k for k in ref if set(m) == set(ref[k])]
        assert which, f"{fam} kill {i}: the manifest names neither set: {sorted(m)}"
        w = which[0]
        assert {f: len(b) for f, b in ref[w].items()} == m, f"{fam} kill {i}: sizes"
        assert vis == ref[w], f"{fam} kill {i}: visible files differ from one complete run ({w}): " + \
            str(sorted(f for f in set(vis) | set(ref[w]) if vis.get(f) != ref[w].get(f)))
    # the next run finishes or drops what a killed one left: one complete set
    subprocess.run(runs["b"] + ["-o", d], check=True, stdout=subprocess.DEVNULL)
    assert snapshot(d) == ref["b"] and manifest(d) is not None, fam
    assert not [f for f in os.listdir(d) if f.startswith(".rideq-staging")], fam
    assert kills >= 20, (fam, kills)
    print(f"outputs_set: {fam}: {kills} kills, {unlisted} between manifests")
PY
echo "outputs_set: ok"
