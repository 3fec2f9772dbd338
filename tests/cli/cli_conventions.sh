# GNU command-line conventions in every command (issue 19): did-you-mean
# for commands, options, enumerated values and file names; unambiguous
# abbreviations, --opt=value, -- and bundled short options; `rideq help`;
# the same help sections everywhere; --jobs with --threads as its alias;
# --set and --limit where a study is loaded.
set -u
R=${RIDEQ:-build/rideq}
case $R in /*) ;; *) R=$(pwd)/$R ;; esac
T=$(mktemp -d)
trap 'rm -rf "$T"' EXIT
fail() { echo "FAIL: $*"; [ -f "$T/err" ] && sed 's/^/  | /' "$T/err"; exit 1; }
S=examples/helicopter/study.yaml
NET=examples/seats/paper-seat.yaml
DH=tests/cli/data/den-hartog/study.yaml
export OPENBLAS_NUM_THREADS=1

# expect STATUS "candidate" CMD...: the exit status and "did you mean 'candidate'?"
expect() {
  want=$1 cand=$2
  shift 2
  "$R" "$@" >"$T/out" 2>"$T/err"
  st=$?
  [ "$st" -eq "$want" ] || fail "rideq $*: exit $st, want $want"
  [ -z "$cand" ] || grep -qF "did you mean '$cand'?" "$T/err" || fail "rideq $*: no \"did you mean '$cand'?\""
}

# ---- did you mean: the three of the issue --------------------------------------------
expect 2 run rnu
expect 2 --json run "$S" --jsno
expect 2 hub.z frf "$S" --drive hubz --freq 10
# and the rest: commands, options of every command, values
expect 2 compile compiel "$NET"
expect 2 info inof "$NET"
expect 2 --output compile "$NET" --outptu x.json
expect 2 --points frf "$NET" --drive floor --from 1 --to 2 --pionts 3
expect 2 --jobs sweep --jbos 2 "$S"
expect 2 --quiet merge --quiet2 a -o b
expect 2 --shard sweep --shrad 1/2 "$S"
expect 2 --max-errors check --max-erors 3 "$S"
expect 2 depth check --limit dept=3 "$S"
expect 2 floor frf "$NET" --drive flor --freq 10
expect 2 pan frf "$NET" --drive floor --output pna --freq 10
expect 2 msa frf "$S" --drive hub.z --config mas --freq 24.75
expect 2 CBN1R.z frf "$S" --drive hub.z --output CBN1Rz --freq 24.75
expect 2 Wk iso weights --weighting Wkk --freq 1
expect 2 seated iso rate x.csv --posture seeted
expect 2 comfort iso rate x.csv --purpose comfrot
expect 2 rate iso rtae
expect 2 search run "$S" --overall=serach
expect 2 CBN1R run "$S" -o "$T/run" --occupied CBN1R,CBN1X
# a file that is not there: the nearest name in its directory
expect 2 examples/helicopter/plant.yaml check examples/helicopter/plnat.yaml
expect 2 examples/helicopter/plant.yaml info examples/helicopter/plnat.yaml
expect 2 examples/helicopter/plant.yaml export examples/helicopter/plnat.yaml -o "$T/p.mat"
# ... and a `use:` that names one
mkdir -p "$T/use"
cp "$NET" "$T/use/network.yaml"
printf 'rideq: 1\nkind: network\nuse: netwrok.yaml\n' > "$T/use/derived.yaml"
expect 2 "$T/use/network.yaml" check "$T/use/derived.yaml"
grep -q "derived.yaml:3:6: note: while loading 'netwrok.yaml'" "$T/err" || fail "use: note has no position"
# nothing near: no suggestion
"$R" check "$T/use/zzzzzzzzzz.yaml" 2>"$T/err"; [ $? -eq 2 ] || fail "a missing file must exit 2"
grep -q "did you mean" "$T/err" && fail "a suggestion for a name nothing is near"

# ---- abbreviations, --opt=value, --, bundles -----------------------------------------
"$R" compile "$NET" --json > "$T/full" || fail "compile --json"
"$R" compile "$NET" --js > "$T/abbr" || fail "compile --js (abbreviation)"
cmp -s "$T/full" "$T/abbr" || fail "--js is not --json"
"$R" frf "$NET" --drive floor --freq 1,5 --csv > "$T/sep" || fail "frf separate values"
"$R" frf "$NET" --drive=floor --freq=1,5 --cs > "$T/eq" || fail "frf --opt=value"
cmp -s "$T/sep" "$T/eq" || fail "--opt=value differs from --opt value"
"$R" frf "$NET" --drive floor --fr 1 --to 2 --points 2 2>"$T/err"; [ $? -eq 2 ] || fail "an ambiguous prefix must exit 2"
grep -q "'--fr' is ambiguous" "$T/err" && grep -q "'--freq'" "$T/err" && grep -q "'--from'" "$T/err" \
  || fail "ambiguous prefix message lists the candidates"
"$R" compile "$NET" --json=yes 2>"$T/err"; [ $? -eq 2 ] || fail "--json=VALUE must exit 2"
grep -q "option '--json' takes no value" "$T/err" || fail "takes no value message"
"$R" frf "$NET" --freq 2>"$T/err"; [ $? -eq 2 ] || fail "a missing value must exit 2"
grep -q "option '--freq' needs a value" "$T/err" || fail "needs a value message"
cp "$NET" "$T/-dash.yaml"
(cd "$T" && "$R" check -- -dash.yaml) 2>"$T/err" || fail "check -- -dash.yaml"
(cd "$T" && "$R" check -dash.yaml) 2>"$T/err"; [ $? -eq 2 ] || fail "-dash.yaml without -- is an option"
"$R" compile "$NET" -o"$T/short.json" >/dev/null || fail "-oFILE"
cmp -s "$T/full" "$T/short.json" || fail "-oFILE did not write the --json document"
"$R" merge -qh | grep -q '^usage: rideq merge' || fail "bundled short flags -qh"

# ---- help ------------------------------------------------------------------------------
"$R" help > "$T/help" || fail "rideq help"
for c in check info compile frf export run iso sweep optimize merge batch help; do
  grep -q "^  $c " "$T/help" || fail "rideq help does not list $c"
done
"$R" --help | cmp -s - "$T/help" || fail "rideq --help differs from rideq help"
"$R" --he | cmp -s - "$T/help" || fail "rideq --he (abbreviation)"
"$R" help run > "$T/h1" && "$R" run --help > "$T/h2" && cmp -s "$T/h1" "$T/h2" || fail "help run != run --help"
"$R" help iso rate > "$T/h1" && "$R" iso rate --help > "$T/h2" && cmp -s "$T/h1" "$T/h2" || fail "help iso rate"
expect 2 sweep help swep
# every command's help: the same sections, in order
for c in check info compile frf export run sweep optimize merge batch iso "iso weights" "iso rate"; do
  # shellcheck disable=SC2086
  "$R" $c --help > "$T/h" 2>&1 || fail "$c --help exits non-zero"
  head -1 "$T/h" | grep -q "^usage: rideq $c" || fail "$c --help: no usage line"
  awk '/^options:$/{o=NR} /^exit status:$/{e=NR} /^examples:$/{x=NR}
       END{exit !(o>2 && e>o && x>e)}' "$T/h" || fail "$c --help: not usage, description, options, exit status, examples"
  sed -n '/^examples:$/,$p' "$T/h" | grep -q '^  rideq ' || fail "$c --help: no example"
  sed -n '/^exit status:$/,/^examples:$/p' "$T/h" | grep -q '^  2 ' || fail "$c --help: exit status 2 not described"
done
"$R" --version | grep -q '^rideq [0-9]' || fail "--version"
"$R" -V | grep -q '^rideq [0-9]' || fail "-V"

# ---- one name for parallelism: --jobs (-j), --threads its alias ---------------------------------
for c in run sweep optimize batch; do
  for o in --jobs --threads -j; do
    "$R" $c "$DH" $o x -o "$T/j" 2>"$T/err"; [ $? -eq 2 ] || fail "$c $o x must exit 2"
    grep -q "needs a whole number" "$T/err" || fail "$c does not take $o"
  done
  "$R" $c --help | grep -q -- '-j, --jobs N' || fail "$c --help does not document --jobs"
done

# ---- --limit and --set where a study is loaded -------------------------------------------------
for args in "check" "info" "run -o $T/l" "frf --drive m.z --freq 5" "sweep -o $T/l" "optimize -o $T/l"; do
  # a depth limit of 1 refuses every document: the option reached the loader
  # shellcheck disable=SC2086
  "$R" $args --limit depth=1 "$DH" 2>"$T/err" >/dev/null
  st=$?
  [ "$st" -eq 2 ] || fail "$args --limit depth=1: exit $st"
  grep -q "nesting deeper than 1 level" "$T/err" || fail "$args --limit depth=1 did not apply"
done
"$R" check --set study.m_msa=20 "$S" 2>"$T/err" || fail "check --set on a study"
expect 2 "" check --set study.m_mas=20 "$S"
grep -q "m_msa" "$T/err" || fail "check --set: no suggestion for a misspelt parameter"
# --set on a sweep: every point gets it, as if the study said so (the same
# study with the value written in), it is in the manifest, another value is
# a different sweep (its points computed anew), and a path both set and
# swept is an error
H=$T/heli
cp -r examples/helicopter "$H"
cp -r examples/seats examples/occupants examples/absorbers "$T/"
printf 'rideq: 1\nkind: study\nuse: study.yaml\nsweep:\n  list:\n    study.m_msa: [10, 20]\n  results: ["msa+mva:a_v.max"]\n' > "$H/s1.yaml"
sed 's/^  m_mva: 25.0 .*/  m_mva: 30.0/' "$H/study.yaml" > "$H/study30.yaml"
grep -q '^  m_mva: 30.0$' "$H/study30.yaml" || fail "test setup: m_mva not edited"
sed 's/use: study.yaml/use: study30.yaml/' "$H/s1.yaml" > "$H/s30.yaml"
"$R" sweep "$H/s1.yaml" -o "$T/sw-set" --set study.m_mva=30 -q || fail "sweep --set"
"$R" sweep "$H/s30.yaml" -o "$T/sw-yaml" -q || fail "sweep of the edited study"
"$R" sweep "$H/s1.yaml" -o "$T/sw-base" -q || fail "sweep without --set"
cut -d, -f2- "$T/sw-set/sweep.csv" > "$T/a.csv"; cut -d, -f2- "$T/sw-yaml/sweep.csv" > "$T/b.csv"
cut -d, -f2- "$T/sw-base/sweep.csv" > "$T/c.csv"
cmp -s "$T/a.csv" "$T/b.csv" || fail "sweep --set study.m_mva=30 differs from the study with m_mva: 30"
cmp -s "$T/a.csv" "$T/c.csv" && fail "sweep --set changed nothing"
grep -q '"study.m_mva": 30' "$T/sw-set/manifest.json" || fail "manifest.json does not record --set"
"$R" sweep "$H/s1.yaml" -o "$T/sw-set" --set study.m_mva=31 > "$T/out" || fail "sweep --set again"
grep -q "(2 computed, 0 reused" "$T/out" || fail "another --set value reused the points: $(cat "$T/out")"
expect 2 "" sweep "$H/s1.yaml" -o "$T/sw-x" --set study.m_msa=12
grep -q "'study.m_msa' is both swept here and set with --set" "$T/err" || fail "set and swept: no error"
echo "cli conventions ok"
