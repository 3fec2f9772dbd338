#!/bin/sh
# Install the Debian packages rideq needs, only when something is missing.
# Called by the Makefile before the first build; safe to run repeatedly.
# Usage: tools/deps.sh [build|test|all|fuzz|leak|bench|bench-smoke|slurm]
#   fuzz: clang and its libFuzzer runtime (`make fuzz`)
#   leak: valgrind (`make leakcheck`)
#   bench: Octave + control, NumPy, SciPy, PyYAML (`make bench`: bench/README.md)
#   bench-smoke: the same without Octave (`make bench BENCH=smoke`)
#   slurm: Slurm and munge for tests/cli/slurm.sh (optional: it skips without them)
set -e
what=${1:-build}
build_pkgs="pkg-config libyaml-dev libopenblas-dev liblapacke-dev libmatio-dev libnlopt-dev libsuitesparse-dev"
test_pkgs="libcmocka-dev python3 python3-jsonschema python3-yaml parallel libxml2-utils chromium fonts-dejavu-core"
# the Python package and its tests (tests/cli/python*.sh, docs/python.md):
# NumPy at run time; SciPy, matplotlib, pip, setuptools and Octave for the
# tutorial, the offline pip install and the Octave note (Octave installs
# in about a minute here)
test_pkgs="$test_pkgs python3-numpy python3-scipy python3-matplotlib python3-pip python3-setuptools octave"
fuzz_pkgs="clang libclang-rt-dev"
leak_pkgs="valgrind"
bench_py_pkgs="python3 python3-numpy python3-scipy python3-yaml"
bench_pkgs="$bench_py_pkgs octave octave-control"
slurm_pkgs="slurm-wlm munge"
case "$what" in
  build) pkgs="$build_pkgs" ;;
  test|all) pkgs="$build_pkgs $test_pkgs" ;;
  fuzz) pkgs="$build_pkgs $fuzz_pkgs" ;;
  leak) pkgs="$build_pkgs $test_pkgs $leak_pkgs" ;;
  bench) pkgs="$build_pkgs $bench_pkgs" ;;
  bench-smoke) pkgs="$build_pkgs $bench_py_pkgs" ;;
  slurm) pkgs="$build_pkgs $slurm_pkgs" ;;
  *) echo "usage: $0 [build|test|all|fuzz|leak|bench|bench-smoke|slurm]" >&2; exit 2 ;;
esac
missing=""
for p in $pkgs; do
  dpkg-query -W -f='${Status}\n' "$p" 2>/dev/null | grep -q '^install ok installed' || missing="$missing $p"
done
[ -z "$missing" ] && exit 0
echo "rideq: installing missing Debian packages:$missing" >&2
if [ "$(id -u)" -ne 0 ]; then
  if command -v sudo >/dev/null 2>&1; then SUDO=sudo; else
    echo "rideq: need root to install:$missing (run: apt-get install -y$missing)" >&2; exit 1
  fi
else SUDO=""; fi
export DEBIAN_FRONTEND=noninteractive
$SUDO apt-get update -qq >/dev/null || $SUDO apt-get update
$SUDO apt-get install -y -qq $missing >/dev/null || $SUDO apt-get install -y $missing
