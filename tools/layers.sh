#!/bin/sh
# tools/layers.sh — the layer rule of docs/architecture.md, checked on the
# sources and on the objects, so that it cannot drift:
#
#   runtime/  <  compiler/  <  batch/  <  cli/      (each uses only lower ones)
#
#  1. includes: a "quoted" include of a layer's file must name a header of
#     the same or a lower layer (or rideq.h); cli/ may include only rideq.h
#     and its own headers.  <yaml.h> only in compiler/load.c, LAPACKE/CBLAS
#     only in runtime/la*.c, <nlopt.h> only in batch/optimize.c.
#  2. symbols: every rq_ symbol an object of a layer leaves undefined must be
#     defined by an object of the same or a lower layer (nm on the objects),
#     so a call that climbs is caught even without an include.
#  3. exports (when a shared library is given): librideq.so exports exactly
#     the functions rideq.h declares.
#
# usage: tools/layers.sh [-s SRC_ROOT] [-o OBJ_DIR] [-l LIBRIDEQ_SO] [-H HEADER]
# Prints one line per violation and exits 1 if there is any, else prints a
# summary and exits 0.
set -eu
src=.
obj=build/obj
so=
hdr=
while getopts s:o:l:H: opt; do
  case $opt in
    s) src=$OPTARG ;;
    o) obj=$OPTARG ;;
    l) so=$OPTARG ;;
    H) hdr=$OPTARG ;;
    *) echo "usage: $0 [-s SRC] [-o OBJ] [-l SO] [-H HEADER]" >&2; exit 2 ;;
  esac
done
[ -n "$hdr" ] || hdr=$src/rideq.h
LAYERS="runtime compiler batch cli"
tmp=$(mktemp -d)
trap 'rm -rf "$tmp"' EXIT
bad=0

# ---- 1. includes --------------------------------------------------------------
# header name -> layer that holds it
for l in $LAYERS; do
  [ -d "$src/$l" ] || continue
  for h in "$src/$l"/*.h; do
    [ -f "$h" ] && echo "$(basename "$h") $l"
  done
done > "$tmp/headers"
files=
for l in $LAYERS; do
  for f in "$src/$l"/*.c "$src/$l"/*.h; do
    [ -f "$f" ] && files="$files $f"
  done
done
# shellcheck disable=SC2086
awk -v hdrs="$tmp/headers" -v src="$src" '
  function rank(l) { return l == "runtime" ? 1 : l == "compiler" ? 2 : l == "batch" ? 3 : l == "cli" ? 4 : 0 }
  BEGIN { while ((getline line < hdrs) > 0) { split(line, w, " "); owner[w[1]] = w[2] } }
  FNR == 1 { n = split(FILENAME, parts, "/"); layer = parts[n - 1]; rel = layer "/" parts[n] }
  /^[ \t]*#[ \t]*include/ {
    if (match($0, /"[^"]*"/)) {
      name = substr($0, RSTART + 1, RLENGTH - 2)
      if (name ~ /\//) { print rel ":" FNR ": includes \"" name "\" by path (layers include by name from their own include path)"; next }
      if (name == "rideq.h") next
      if (layer == "cli") {
        if (owner[name] != "cli") print rel ":" FNR ": cli/ includes \"" name "\"; the command may use only rideq.h"
        next
      }
      if (name in owner && rank(owner[name]) > rank(layer))
        print rel ":" FNR ": " layer "/ includes \"" name "\" of " owner[name] "/, a higher layer"
    } else if (match($0, /<[^>]*>/)) {
      name = substr($0, RSTART + 1, RLENGTH - 2)
      if (name == "yaml.h" && rel != "compiler/load.c") print rel ":" FNR ": only compiler/load.c includes <yaml.h>"
      if (name ~ /^(lapacke|cblas|openblas)/ && rel !~ /^runtime\/la/) print rel ":" FNR ": only runtime/la*.c include <" name ">"
      if (name == "nlopt.h" && rel != "batch/optimize.c") print rel ":" FNR ": only batch/optimize.c includes <nlopt.h>"
      if (name ~ /^suitesparse\// && rel != "runtime/sparse.c") print rel ":" FNR ": only runtime/sparse.c includes <" name ">"
    }
  }' $files > "$tmp/inc"
if [ -s "$tmp/inc" ]; then cat "$tmp/inc"; bad=1; fi

# ---- 2. symbols ------------------------------------------------------------------
if [ -d "$obj" ]; then
  for l in $LAYERS; do
    [ -d "$obj/$l" ] || continue
    for o in "$obj/$l"/*.o; do
      [ -f "$o" ] || continue
      nm --defined-only -g "$o" | awk -v l="$l" '$2 ~ /[TDBRVWCG]/ && $3 ~ /^rq_/ {print $3, l}'
    done
  done | sort -u > "$tmp/defs"
  # the generated schema table belongs to the compiler
  if [ -d "$obj/gen" ]; then
    for o in "$obj/gen"/*.o; do
      [ -f "$o" ] && nm --defined-only -g "$o" | awk '$3 ~ /^rq_/ {print $3, "compiler"}'
    done | sort -u >> "$tmp/defs"
  fi
  for l in $LAYERS; do
    [ -d "$obj/$l" ] || continue
    for o in "$obj/$l"/*.o; do
      [ -f "$o" ] || continue
      nm -u "$o" | awk -v o="$l/$(basename "$o")" '$2 ~ /^rq_/ {print $2, o}'
    done
  done | sort > "$tmp/undefs"
  sort "$tmp/defs" -o "$tmp/defs"
  join "$tmp/undefs" "$tmp/defs" | awk '
    function rank(l) { return l == "runtime" ? 1 : l == "compiler" ? 2 : l == "batch" ? 3 : l == "cli" ? 4 : 0 }
    { split($2, p, "/"); if (rank($3) > rank(p[1])) print $2 ": calls " $1 " of " $3 "/, a higher layer" }' > "$tmp/sym"
  if [ -s "$tmp/sym" ]; then cat "$tmp/sym"; bad=1; fi
fi

# ---- 3. exports --------------------------------------------------------------------
if [ -n "$so" ]; then
  nm -D --defined-only "$so" | awk '$2 == "T" {print $3}' | sort -u > "$tmp/exported"
  sed -n 's/^RQ_API[^(]*[^a-zA-Z0-9_]\(rq_[a-zA-Z0-9_]*\)(.*/\1/p' "$hdr" | sort -u > "$tmp/declared"
  comm -23 "$tmp/exported" "$tmp/declared" | sed 's/^/exported but not in rideq.h: /' > "$tmp/exp"
  comm -13 "$tmp/exported" "$tmp/declared" | sed 's/^/in rideq.h but not exported: /' >> "$tmp/exp"
  if [ -s "$tmp/exp" ]; then cat "$tmp/exp"; bad=1; fi
fi

if [ "$bad" -ne 0 ]; then
  echo "layers: the rule of docs/architecture.md is broken (see above)"
  exit 1
fi
nexp=
[ -n "$so" ] && nexp=", $(wc -l < "$tmp/exported" | tr -d ' ') exported functions = rideq.h"
echo "layers: ok (includes and symbols of $LAYERS$nexp)"
