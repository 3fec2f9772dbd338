# `make install` installs every promised file for the prefix it is given,
# after a build for another prefix (issue 19: a `make check` left a rideq.pc
# for /usr that a later `make install PREFIX=...` installed unchanged): the
# installed rideq.pc names that prefix, and a program written against the
# installed header compiles and links with nothing but
# `pkg-config --cflags --libs rideq` and runs.  The man page names the
# installed documentation, and the documentation is there.
set -eu
tmp=$(mktemp -d)
trap 'rm -rf "$tmp"' EXIT
mk() { make -s BUILD="${BUILD:-build}" SANITIZE="${SANITIZE:-}" "$@" >/dev/null; }
# 1. staged (DESTDIR) install for /usr, as a package build does
mk install DESTDIR="$tmp/stage" PREFIX=/usr
for f in usr/bin/rideq usr/lib/librideq.a usr/lib/librideq.so usr/lib/librideq.so.0 usr/include/rideq.h \
         usr/lib/pkgconfig/rideq.pc usr/share/rideq/schemas/common.schema.json usr/share/man/man1/rideq.1 \
         usr/share/doc/rideq/README.md usr/share/doc/rideq/docs/guide.md usr/share/doc/rideq/docs/format.md; do
  [ -e "$tmp/stage/$f" ] || { echo "missing $f"; exit 1; }
done
grep -qx 'prefix=/usr' "$tmp/stage/usr/lib/pkgconfig/rideq.pc" || { echo "staged rideq.pc is not for /usr"; exit 1; }
# 2. then a real install into a non-default prefix, without cleaning
pre=$tmp/opt-rideq
mk install PREFIX="$pre"
pc=$pre/lib/pkgconfig/rideq.pc
grep -qx "prefix=$pre" "$pc" || { echo "rideq.pc is not for $pre:"; cat "$pc"; exit 1; }
grep -qx "libdir=$pre/lib" "$pc" || { echo "rideq.pc libdir is not $pre/lib"; exit 1; }
"$pre/bin/rideq" --version | grep -q '^rideq ' || { echo "installed binary does not run"; exit 1; }
# the man page points at the installed documents, which exist
man1=$pre/share/man/man1/rideq.1
grep -q "$pre/share/doc/rideq" "$man1" || { echo "man page does not name $pre/share/doc/rideq"; exit 1; }
for d in $(sed -n 's|.*\('"$pre"'/share/doc/rideq/[^ ]*\.md\).*|\1|p' "$man1"); do
  [ -f "$d" ] || { echo "man page names $d, not installed"; exit 1; }
done
if command -v groff >/dev/null 2>&1; then
  # every line renders (no stray quotes: a warning-free groff run)
  w=$(groff -man -Tutf8 -ww -z "$man1" 2>&1) || true
  [ -z "$w" ] || { echo "groff warns on the man page: $w"; exit 1; }
  # the synopsis lines of the commands end in their last bracket, not a
  # quote (the stray quote of `compile FILE [--json] [-o OUT]"`)
  groff -man -Tutf8 -P-c -P-b -P-u "$man1" 2>/dev/null > "$tmp/man.txt"
  grep -q '^ *compile FILE \[--json\] \[-o OUT\]$' "$tmp/man.txt" || { echo "man page: compile synopsis"; exit 1; }
  if grep -n '[]a-zA-Z]"$' "$tmp/man.txt"; then echo "a stray quote in the rendered man page"; exit 1; fi
  grep -q "SEE ALSO" "$tmp/man.txt" && sed -n '/SEE ALSO/,$p' "$man1" | grep -q "$pre/share/doc/rideq/docs" \
    || { echo "man page SEE ALSO does not name the installed docs"; exit 1; }
fi
# 3. a client compiled only with pkg-config's flags (no -I/-L of ours)
cat > "$tmp/client.c" <<'C'
#include <rideq.h>
#include <stdio.h>
#include <string.h>
int main(void) {
    rq_session *s = rq_session_new();
    const char *cands[] = {"check", "compile", "run"};
    int ok = s != NULL && strcmp(rq_version(), RIDEQ_VERSION) == 0 &&
             rq_suggest("rnu", cands, 3) != NULL && strcmp(rq_suggest("rnu", cands, 3), "run") == 0;
    rq_session_free(s);
    if (ok) printf("client ok %s\n", rq_version());
    return ok ? 0 : 1;
}
C
san=""
[ -n "${SANITIZE:-}" ] && san="-fsanitize=$SANITIZE"
flags=$(PKG_CONFIG_PATH="$pre/lib/pkgconfig" pkg-config --cflags --libs rideq)
case $flags in *"-I$pre/include"*"-L$pre/lib"*|*"-L$pre/lib"*"-I$pre/include"*) ;;
  *) echo "pkg-config gives '$flags', not -I$pre/include -L$pre/lib"; exit 1 ;; esac
# shellcheck disable=SC2086
cc $san -o "$tmp/client" "$tmp/client.c" $flags
LD_LIBRARY_PATH="$pre/lib" "$tmp/client" | grep -q '^client ok ' || { echo "client did not run"; exit 1; }
# the staged tree resolves through the sysroot too
flags=$(PKG_CONFIG_PATH="$tmp/stage/usr/lib/pkgconfig" PKG_CONFIG_SYSROOT_DIR="$tmp/stage" pkg-config --cflags --libs rideq)
# shellcheck disable=SC2086
cc $san -o "$tmp/client2" "$tmp/client.c" $flags
LD_LIBRARY_PATH="$tmp/stage/usr/lib" "$tmp/client2" >/dev/null
# 4. uninstall removes what install wrote
mk uninstall PREFIX="$pre"
left=$(find "$pre" -type f | head -5)
[ -z "$left" ] || { echo "uninstall left: $left"; exit 1; }
echo "install ok"
