#!/bin/sh
# Compile time and peak memory of large networks (bench/README.md, "Compile
# time and memory of large networks"): chain, ladder and 3-D lattice
# networks written by bench/gen_network.py, each compiled once by
# `rideq compile --json` under /usr/bin/time -v.  Sizes above the default
# `dofs` limit run with --limit dofs=6N (a 3-D node counts 6 DOFs before the unused rotations are dropped), in an address space of MEM_KB
# (default 2 GiB) and for at most TIMEOUT seconds (default 120), so that
# the CSV shows where a size stops fitting.
#   bench/compile_scale.sh [RIDEQ] [OUT.csv] [SIZES...]
set -u
R=${1:-build/rideq}
OUT=${2:-bench/results/compile_scale.csv}
shift 2 2>/dev/null || shift $#
SIZES=${*:-500 1000 2000 4000 8000}
SHAPES=${SHAPES:-chain ladder grid3d}
MEM_KB=${MEM_KB:-2097152}
TIMEOUT=${TIMEOUT:-120}
T=$(mktemp -d)
trap 'rm -rf "$T"' EXIT
here=$(dirname "$0")
echo "shape,n_requested,dofs_limit,status,wall_s,user_s,peak_rss_mb" > "$OUT"
for shape in $SHAPES; do
  for n in $SIZES; do
    python3 "$here/gen_network.py" "$shape" "$n" > "$T/net.yaml"
    ( ulimit -v "$MEM_KB"; exec timeout "$TIMEOUT" /usr/bin/time -v -o "$T/time" \
        "$R" compile "$T/net.yaml" --json --limit dofs=$((6 * n + 16)) ) > /dev/null 2> "$T/err"
    st=$?
    wall=$(awk -F': ' '/Elapsed \(wall clock\)/ {n = split($2, t, ":"); s = 0; for (i = 1; i <= n; i++) s = s * 60 + t[i]; print s}' "$T/time" 2>/dev/null)
    user=$(awk -F': ' '/User time/ {print $2}' "$T/time" 2>/dev/null)
    rss=$(awk -F': ' '/Maximum resident/ {printf "%.0f", $2 / 1024}' "$T/time" 2>/dev/null)
    [ "$st" = 124 ] && st=timeout
    echo "$shape,$n,$((6 * n + 16)),$st,${wall:-},${user:-},${rss:-}" | tee -a "$OUT"
  done
done
