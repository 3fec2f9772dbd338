# The Python package (python/rideq, docs/python.md): its unit tests against
# this build's command (python/tests: the same doubles as --json, the same
# diagnostics, threads, the leak loop), then the ways to get it: the
# README's PYTHONPATH=python from the source tree, `make install` into a
# staging prefix, and an offline `pip install` (--prefix and --target).
set -eu
BUILD=${BUILD:-build}
if [ -n "${RQ_UNDER_VALGRIND:-}" ]; then
  # make leakcheck: the command under valgrind; the package checks its own
  # leaks (python/tests/test_leak.py) in make check
  echo "skip: the Python package is not run under make leakcheck"; exit 0
fi
if [ -n "${SANITIZE:-}" ]; then
  # an instrumented librideq.so needs its sanitizer runtime loaded first,
  # which Debian's python3 is not built with
  echo "skip: the Python package is tested on the uninstrumented build"; exit 0
fi
PY=/usr/bin/python3
root=$(pwd)
tmp=$(mktemp -d)
trap 'rm -rf "$tmp"' EXIT
unset RIDEQ_LIB PYTHONPATH || true
export OPENBLAS_NUM_THREADS=1
rideq_abs=$(cd "$(dirname "$RIDEQ")" && pwd)/$(basename "$RIDEQ")
want=$("$RIDEQ" --version | sed 's/^rideq \([^ ]*\).*/\1/')

# 1. the package's tests, on this build's library
(cd python/tests && RIDEQ="$rideq_abs" RIDEQ_LIB="$root/$BUILD/librideq.so" PYTHONPATH="$root/python" \
  $PY -m unittest -v) 2>&1

# 2. README: from the source tree, the build's library found by itself
if [ "$BUILD" = build ]; then
  got=$(PYTHONPATH=python $PY -c "import rideq; print(rideq.version())")
  [ "$got" = "$want" ] || { echo "PYTHONPATH=python: version '$got', want '$want'"; exit 1; }
  lib=$(PYTHONPATH=python $PY -c "import rideq; print(rideq.library_path)")
  [ "$lib" = "$root/build/librideq.so" ] || { echo "source tree found $lib"; exit 1; }
fi

# 3. make install: the package where python3 looks for the prefix, finding
# the installed library beside it (no environment needed but the path)
make -s install DESTDIR="$tmp/stage" PREFIX=/usr BUILD="$BUILD" >/dev/null
pkg=$tmp/stage/usr/lib/python3/dist-packages
[ -f "$pkg/rideq/__init__.py" ] || { echo "make install: no $pkg/rideq"; exit 1; }
got=$(cd "$tmp" && PYTHONPATH="$pkg" $PY -c "import rideq; print(rideq.version(), rideq.library_path)")
[ "$got" = "$want $tmp/stage/usr/lib/librideq.so.0" ] || { echo "installed: '$got'"; exit 1; }
make -s uninstall DESTDIR="$tmp/stage" PREFIX=/usr BUILD="$BUILD" >/dev/null
[ ! -e "$pkg/rideq" ] || { echo "make uninstall left $pkg/rideq"; exit 1; }

# 4. pip, offline, with Debian's pip and setuptools (a copy of python/, so
# the build leaves nothing in the source tree)
cp -r python "$tmp/src"
rm -rf "$tmp/src/build" "$tmp/src"/*.egg-info
$PY -m pip install -q --no-build-isolation --no-index --no-warn-script-location --root-user-action=ignore \
  --prefix "$tmp/prefix" "$tmp/src" 2>&1
site=$(find "$tmp/prefix" -type d -name dist-packages | head -n 1)
[ -f "$site/rideq/__init__.py" ] || { echo "pip --prefix: no package under $tmp/prefix"; exit 1; }
$PY -m pip install -q --no-build-isolation --no-index --no-deps --root-user-action=ignore \
  --target "$tmp/target" "$tmp/src" 2>&1
for d in "$site" "$tmp/target"; do
  got=$(cd "$tmp" && PYTHONPATH="$d" LD_LIBRARY_PATH="$root/$BUILD" $PY -c "import rideq; print(rideq.version())")
  [ "$got" = "$want" ] || { echo "pip install ($d): '$got'"; exit 1; }
done
# the version pip records is the library's
meta=$(find "$site" -name METADATA | head -n 1)
grep -qx "Version: $want" "$meta" || { echo "pip records $(grep '^Version' "$meta"), the library is $want"; exit 1; }
echo "python ok"
