# Hostile input, the fast subset (docs/robustness.md): about 150 malformed
# and adversarial files from tests/hostile/gen.py --quick, each of which
# must end with exit 0 or 2 (0, 1 or 2 for the commands that compute
# numbers), never a signal, within 5 s and 1 GiB, print no NaN and leave a
# previous result alone; then SIGINT and SIGTERM at several moments of a
# `rideq run` must leave the previous results intact (or replace them by a
# complete new set).  The full set (every line truncation, more flips) runs
# in CI under the sanitizers: tests/hostile/run.sh.
set -u
PATH=/usr/bin:$PATH
R=${RIDEQ:-build/rideq}
T=$(mktemp -d)
trap 'rm -rf "$T"' EXIT
fail() { echo "FAIL: $*"; exit 1; }
python3 tests/hostile/gen.py "$T/h" --quick >/dev/null || fail "generator"
# AddressSanitizer reserves terabytes of address space and valgrind runs
# everything 20-50 times slower: no address-space limit, longer timeouts
if [ -n "${RQ_UNDER_VALGRIND:-}" ]; then
  opts="--no-ulimit --timeout 120 --write-timeout 240 --every 5"
elif [ -n "${SANITIZE:-}" ]; then
  opts="--no-ulimit --timeout 10 --wall-factor 3"
else
  opts="--timeout 5 --mem-mib 1024"
fi
# shellcheck disable=SC2086
python3 tests/hostile/run.py "$R" "$T/h" $opts || fail "hostile inputs (see above)"

# interrupts: the previous results stay, or a complete new pair replaces them
python3 - "$R" "$T" <<'PY' || fail "interrupted run"
import json, os, shutil, signal, subprocess, sys, time
r, t = sys.argv[1], sys.argv[2]
out = os.path.join(t, "int")
old = b'{"previous": "good"}\n'
t0 = time.monotonic()
subprocess.run([r, "run", "examples/helicopter/study.yaml", "-o", out, "--threads", "1", "--no-report"],
               stdout=subprocess.DEVNULL, stderr=subprocess.DEVNULL, check=True)
full = time.monotonic() - t0
interrupted = 0
for k, delay in enumerate([0.0, 0.02, 0.05] + [full * f for f in (0.2, 0.4, 0.6, 0.8, 0.9, 0.95)]):
    for f in os.listdir(out):  # a killed run may leave its staging directory (docs/robustness.md)
        p = os.path.join(out, f)
        shutil.rmtree(p) if os.path.isdir(p) else os.remove(p)
    with open(os.path.join(out, "results.json"), "wb") as f:
        f.write(old)
    p = subprocess.Popen([r, "run", "examples/helicopter/study.yaml", "-o", out, "--threads", "1", "--no-report"],
                         stdout=subprocess.DEVNULL, stderr=subprocess.DEVNULL)
    time.sleep(delay)
    p.send_signal(signal.SIGINT if k % 2 else signal.SIGTERM)
    st = p.wait(timeout=120)
    interrupted += st != 0
    with open(os.path.join(out, "results.json"), "rb") as f:
        data = f.read()
    if data != old:
        doc = json.loads(data)  # a complete new result, never half of one
        assert "configurations" in doc, "results.json is not a result"
        assert os.path.exists(os.path.join(out, "seats.csv")), "new results.json without seats.csv"
    elif st == 0:
        raise SystemExit("exit 0 but results.json not written")
print("interrupts: %d runs stopped, previous results intact or fully replaced" % interrupted)
PY
echo "hostile ok"
