# The layer rule (tools/layers.sh, docs/architecture.md): the real tree
# passes, and a tree with a wrong include, a call that climbs a layer, a
# command that includes an internal header and a library that exports more
# than its header each fail with a line naming the file and the offence.
set -u
T=$(mktemp -d)
trap 'rm -rf "$T"' EXIT
B=${BUILD:-build}
CC=${CC:-cc}
fail() { echo "FAIL: $*"; exit 1; }

# 1. this tree, its objects and its shared library
tools/layers.sh -o "$B/obj" -l "$B/librideq.so" >"$T/real" 2>&1 || { cat "$T/real"; fail "the tree breaks its layers"; }
grep -q '^layers: ok' "$T/real" || fail "no summary line"

# 2. a small tree that breaks every rule once
mkdir -p "$T/t/runtime" "$T/t/compiler" "$T/t/cli" "$T/t/obj/runtime" "$T/t/obj/compiler" "$T/t/obj/cli"
cat > "$T/t/compiler/front.h" <<'H'
void rq_front(void);
H
cat > "$T/t/compiler/front.c" <<'C'
#include "front.h"
void rq_front(void) {}
C
cat > "$T/t/runtime/mem.h" <<'H'
void rq_mem(void);
void rq_climb(void);
H
cat > "$T/t/runtime/mem.c" <<'C'
#include "mem.h"
#include "front.h"
#include <yaml.h>
void rq_mem(void) {}
C
# climbs without an include: only the object check can see it
cat > "$T/t/runtime/climb.c" <<'C'
void rq_front(void);
void rq_climb(void);
void rq_climb(void) { rq_front(); }
C
cat > "$T/t/cli/main.c" <<'C'
#include "rideq.h"
#include "mem.h"
int main(void) { return 0; }
C
cat > "$T/t/rideq.h" <<'H'
#define RQ_API
RQ_API void rq_mem(void);
RQ_API void rq_missing(void);
H
"$CC" -c -o "$T/t/obj/compiler/front.o" "$T/t/compiler/front.c" || fail "cc front.c"
"$CC" -c -o "$T/t/obj/runtime/climb.o" "$T/t/runtime/climb.c" || fail "cc climb.c"
printf 'void rq_mem(void) {}\nvoid rq_extra(void) {}\n' > "$T/lib.c"
"$CC" -shared -fPIC -o "$T/lib.so" "$T/lib.c" || fail "cc lib.so"
tools/layers.sh -s "$T/t" -o "$T/t/obj" -l "$T/lib.so" >"$T/out" 2>&1
st=$?
[ $st -eq 1 ] || { cat "$T/out"; fail "a broken tree must fail the check (status $st)"; }
for want in \
  'runtime/mem.c:2: runtime/ includes "front.h" of compiler/, a higher layer' \
  'runtime/mem.c:3: only compiler/load.c includes <yaml.h>' \
  'cli/main.c:2: cli/ includes "mem.h"; the command may use only rideq.h' \
  'runtime/climb.o: calls rq_front of compiler/, a higher layer' \
  'exported but not in rideq.h: rq_extra' \
  'in rideq.h but not exported: rq_missing'; do
  grep -qxF "$want" "$T/out" || { cat "$T/out"; fail "missing: $want"; }
done
# nothing else is flagged
[ "$(grep -c . "$T/out")" -eq 7 ] || { cat "$T/out"; fail "unexpected lines"; }
echo "layers ok"
