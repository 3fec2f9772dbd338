# docs/python.md runs: its ```python blocks, in order, as one script from
# the repository root (PYTHONPATH=python, matplotlib's Agg backend), then
# its ```octave block with octave-cli (skipped with a message when Octave
# is not installed; tools/deps.sh installs it for make check).
set -eu
BUILD=${BUILD:-build}
if [ -n "${RQ_UNDER_VALGRIND:-}" ]; then
  # make leakcheck: the command under valgrind; the package checks its own
  # leaks (python/tests/test_leak.py) in make check
  echo "skip: the Python package is not run under make leakcheck"; exit 0
fi
if [ -n "${SANITIZE:-}" ]; then
  echo "skip: the Python package is tested on the uninstrumented build"; exit 0
fi
tmp=$(mktemp -d)
trap 'rm -rf "$tmp"' EXIT
extract() { # LANG: the fenced blocks of that language, in order
  awk -v lang="$1" '
    $0 == "```" lang { on = 1; n++; printf "# ---- block %d (docs/python.md line %d)\n", n, NR; next }
    on && $0 == "```" { on = 0; next }
    on { print }' docs/python.md
}
extract python > "$tmp/doc.py"
extract octave > "$tmp/doc.m"
[ "$(grep -c '^# ---- block' "$tmp/doc.py")" -ge 8 ] || { echo "docs/python.md: python blocks not found"; exit 1; }
[ -s "$tmp/doc.m" ] || { echo "docs/python.md: no octave block"; exit 1; }
# the snippets call the command as build/rideq: this build's
if [ "$BUILD" != build ]; then sed -i "s#build/rideq#$BUILD/rideq#g" "$tmp/doc.py" "$tmp/doc.m"; fi
rm -rf examples/helicopter/results/python
OPENBLAS_NUM_THREADS=1 MPLBACKEND=Agg PYTHONPATH=python RIDEQ_LIB="$BUILD/librideq.so" /usr/bin/python3 "$tmp/doc.py"
for f in seats.png monte-carlo.png run/results.json run/report.html; do
  [ -s "examples/helicopter/results/python/$f" ] || { echo "the tutorial did not write $f"; exit 1; }
done
if command -v octave-cli >/dev/null 2>&1; then
  octave-cli --no-history --norc --quiet "$tmp/doc.m"
else
  echo "skip: octave-cli is not installed (tools/deps.sh test installs octave); the Octave note was not run"
fi
rm -rf examples/helicopter/results/python
echo "python docs ok"
