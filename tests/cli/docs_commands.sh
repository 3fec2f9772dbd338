# The commands the documents show are the commands rideq runs (issue 19:
# docs that had drifted).  Every line of a fenced sh/bash/shell/console
# block in README.md and docs/*.md that starts with `rideq` or
# `build/rideq` (after an optional "$ " prompt; "\" continuations joined) is
# run from a scratch copy of the repository's examples and test data, with
# the files `make demo` generates written first, and must exit 0.
#
# Not run, and listed as skipped:
#   - a block right after an HTML comment that starts "<!-- illustrative"
#     (e.g. <!-- illustrative: the reader's own file -->);
#   - a line whose trailing comment starts with "# illustrative";
#   - a line with a placeholder: an operand in capitals (STUDY, FILE, DIR_K,
#     SHARD_DIR...), "...", or a shell variable ($K).
# docs/paper.md has its own test and is left out; docs/python.md shows
# Python, not the command line.
set -u
R=${RIDEQ:-build/rideq}
case $R in /*) ;; *) R=$(pwd)/$R ;; esac
T=$(mktemp -d)
trap 'rm -rf "$T"' EXIT
fail() { echo "FAIL: $*"; exit 1; }
export OPENBLAS_NUM_THREADS=1
W=$T/work
mkdir -p "$W/tests/cli" "$W/build"
cp -r examples "$W/examples"
cp -r tests/cli/data "$W/tests/cli/data"
rm -rf "$W"/examples/*/results "$W"/examples/*/*/results
ln -s "$R" "$W/build/rideq"
"$R" export "$W/examples/helicopter/plant.yaml" -o "$W/examples/helicopter/statespace/plant.mat" >/dev/null \
  || fail "export for the statespace route"
sh "$W/examples/helicopter/envelope/generate.sh" "$R" >/dev/null || fail "envelope/generate.sh"

docs=README.md
for f in docs/*.md; do
  case $f in docs/paper.md|docs/python.md) continue ;; esac
  docs="$docs $f"
done
# shellcheck disable=SC2086
python3 - $docs > "$T/commands" <<'PY' || fail "extracting the commands"
import re, sys
for path in sys.argv[1:]:
    lines = open(path, encoding="utf-8").read().split("\n")
    inblock, lang, skip_block, prev = False, "", False, ""
    i = 0
    while i < len(lines):
        line = lines[i]
        fence = re.match(r"^\s*```\s*(\w*)", line)
        if fence:
            if not inblock:
                inblock, lang = True, fence.group(1)
                skip_block = prev.strip().startswith("<!-- illustrative")
            else:
                inblock = False
            prev = line
            i += 1
            continue
        start = i + 1
        if inblock and lang in ("sh", "bash", "shell", "console"):
            cmd = line.strip()
            while cmd.endswith("\\") and i + 1 < len(lines):
                i += 1
                cmd = cmd[:-1].rstrip() + " " + lines[i].strip()
            if cmd.startswith("$ "):
                cmd = cmd[2:]
            if re.match(r"^(build/)?rideq(\s|$)", cmd):
                # the trailing comment (a '#' after whitespace, outside quotes)
                code, comment = cmd, ""
                m = re.search(r"\s#\s?(.*)$", cmd)
                if m and cmd[:m.start()].count("'") % 2 == 0 and cmd[:m.start()].count('"') % 2 == 0:
                    code, comment = cmd[:m.start()].rstrip(), m.group(1)
                why = ""
                if skip_block:
                    why = "illustrative block"
                elif comment.startswith("illustrative"):
                    why = "illustrative"
                elif re.search(r"(^|\s)[A-Z][A-Z0-9_]*(\.\.\.)?(\s|$)|\.\.\.|\$", code):
                    why = "placeholder"
                code = re.sub(r"^(build/)?rideq", "build/rideq", code)
                print(f"{path}:{start}\x1f{why}\x1f{code}")
        prev = line
        i += 1
PY
ran=0
skipped=0
while IFS="$(printf "\037")" read -r where why cmd; do
  if [ -n "$why" ]; then
    skipped=$((skipped + 1))
    echo "skip $where ($why): $cmd"
    continue
  fi
  ran=$((ran + 1))
  (cd "$W" && timeout 600 sh -c "$cmd") > "$T/out" 2> "$T/err"
  st=$?
  if [ "$st" -ne 0 ]; then
    echo "FAIL $where: exit $st: $cmd"
    sed 's/^/  | /' "$T/err" | head -20
    exit 1
  fi
  echo "ok   $where: $cmd"
done < "$T/commands"
[ "$ran" -ge 20 ] || fail "only $ran commands ran"
echo "docs commands: $ran ran, $skipped skipped"
