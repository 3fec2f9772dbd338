#!/usr/bin/python3
"""Generate malformed and adversarial inputs for rideq (tests/hostile/).

usage: tests/hostile/gen.py OUTDIR [--quick] [--flips N] [--seed N]

--quick (the run inside `make check`, about 150 cases): two flipped copies
and one truncation of every example and about a third of the hand-made
cases of each category.  Without it: --flips (default 10) flipped copies of
every example, its truncation at every line, and every hand-made case.

Writes OUTDIR/tree/ (a copy of examples/ and the tests/diag includes, so
that `use:`, `plant:` and matrix file references of mutated files resolve
as in the source tree), the generated inputs inside it, and
OUTDIR/manifest.tsv with one case per line:

    ID  CATEGORY  COMMAND  FILE  [ARGS...]      (tab-separated)

A case may also have FILE.expect: its exact exit status (first line) and
stderr (the rest), for inputs whose outcome is known.  COMMAND is what
tests/hostile/run.py runs: check, compile (with --json),
compile-o (compile -o into a directory holding a previous result), frf,
rate (rideq iso rate), run (rideq run -o into a directory holding a
previous result).  Categories:

  flip       random byte flips / bit flips of every example
  trunc      truncation of every example at every line (--quick: a sample)
  nest       deep nesting of flow and block collections
  alias      alias bombs, alias chains, recursive and unknown aliases, and
             200 000 anchors with 90 000 aliases (the anchor lookup's cost)
  number     giant, tiny, overflowing and denormal numbers, in files that
             otherwise compile, so the numbers reach the linear algebra
  nonfinite  .nan/.inf and overflowing literals in networks, state-space
             matrices (inline and CSV) and measured data
  utf8       invalid UTF-8, overlong forms, surrogates, BOMs, UTF-16
  binary     empty, whitespace-only, NUL bytes and random binary files
  string     scalars and keys over the string limit, very long lines
  expr       deep expressions, long parameter chains and cycles
  limit      each --limit set low so the limit itself is hit
  csv        malformed measured data for `rideq iso rate`
  size       networks large enough to stress elaboration and lowering
  special    FIFOs, /dev/zero, directories and a line without end as inputs
             of every reader (issue 18)
  bomb       compressed MAT-files whose variables inflate to gigabytes
  nul        NUL bytes in YAML strings, Matrix Market, CSV matrices and data
  dots       numbers with two decimal points
  batch      a sweep with both grid: and list:

Nothing here is committed: OUTDIR is a temporary or build/ directory.
The same --seed gives the same files.
"""
import os
import random
import shutil
import sys

ROOT = os.path.normpath(os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", ".."))


class Gen:
    def __init__(self, out, quick, seed, nflips):
        self.out = out
        self.tree = os.path.join(out, "tree")
        self.quick = quick
        self.nflips = nflips
        self.rng = random.Random(seed)
        self.cases = []
        self.always = set()  # indices of cases in every run, --quick too

    def add(self, category, command, rel, data, *args):
        """Write data (bytes or str) at tree/rel and record a case."""
        path = os.path.join(self.tree, rel)
        os.makedirs(os.path.dirname(path), exist_ok=True)
        if isinstance(data, str):
            data = data.encode("utf-8")
        if data is not None:
            with open(path, "wb") as f:
                f.write(data)
        self.cases.append((category, command, os.path.join("tree", rel)) + tuple(args))

    def expect(self, status, stderr):
        """The last case must end with this exit status and exactly this
        stderr (written beside the input as FILE.expect, for run.py); such a
        case is also part of the --quick set."""
        path = os.path.join(self.out, self.cases[-1][2]) + ".expect"
        with open(path, "w") as f:
            f.write("%d\n%s" % (status, stderr))
        self.always.add(len(self.cases) - 1)

    def write_manifest(self):
        cases = self.cases
        if self.quick:  # every mutation, about a third of each hand-made category
            cases, seen = [], {}
            for k, c in enumerate(self.cases):
                n = seen[c[0]] = seen.get(c[0], 0) + 1
                if c[0] in ("flip", "trunc") or n % 3 == 1 or k in self.always:
                    cases.append(c)
        with open(os.path.join(self.out, "manifest.tsv"), "w") as f:
            for i, c in enumerate(cases):
                f.write("%04d\t%s\n" % (i, "\t".join(c)))


def copy_tree(g):
    """examples/* and the tests/diag includes, mirrored under tree/."""
    if os.path.exists(g.tree):
        shutil.rmtree(g.tree)
    shutil.copytree(os.path.join(ROOT, "examples"), g.tree, symlinks=False,
                    ignore=shutil.ignore_patterns("results", "fe"))  # fe: generated airframe matrices (60 MB)
    diag = os.path.join(g.tree, "diag")
    os.makedirs(diag)
    for sub in ("inc", "data"):
        src = os.path.join(ROOT, "tests", "diag", sub)
        if os.path.isdir(src):
            shutil.copytree(src, os.path.join(diag, sub))


def examples():
    """(relative path under tree/, bytes, kind) of every example YAML."""
    res = []
    base = os.path.join(ROOT, "examples")
    for dirpath, _, files in sorted(os.walk(base)):
        for name in sorted(files):
            if not name.endswith(".yaml"):
                continue
            p = os.path.join(dirpath, name)
            with open(p, "rb") as f:
                data = f.read()
            kind = "other"
            for line in data.decode("utf-8", "replace").splitlines():
                if line.startswith("kind:"):
                    kind = line.split(":", 1)[1].strip()
                    break
            res.append((os.path.relpath(p, base), data, kind))
    return res


def command_for(kind):
    return "compile" if kind == "network" else "check"


# ---- mutations of the examples ------------------------------------------------

def flips(g):
    per_file = 2 if g.quick else g.nflips
    for rel, data, kind in examples():
        d, stem = os.path.split(rel)
        for k in range(per_file):
            b = bytearray(data)
            nflip = g.rng.choice([1, 1, 2, 3, 8, 32])
            for _ in range(nflip):
                i = g.rng.randrange(len(b))
                mode = g.rng.randrange(4)
                if mode == 0:
                    b[i] ^= 1 << g.rng.randrange(8)          # a bit flip
                elif mode == 1:
                    b[i] = g.rng.randrange(256)              # any byte
                elif mode == 2:
                    b[i] = ord(g.rng.choice("[]{}:,-&*!|>'\"#\t\n 0.e"))  # YAML syntax
                else:
                    del b[i]                                 # a deletion
            cmd = command_for(kind)
            g.add("flip", cmd, os.path.join(d, "h-flip-%02d-%s" % (k, stem)), bytes(b))
            # results written over a previous one: compile -o for networks,
            # run -o for the example study (the others are long on purpose:
            # the large cabin's overall rating takes seconds when intact)
            if k == 0 and (kind == "network" or rel == os.path.join("helicopter", "study.yaml")):
                g.add("flip", "run" if kind == "study" else "compile-o",
                      os.path.join(d, "h-flip-%02d-%s" % (k, stem)), None)


def truncations(g):
    for rel, data, kind in examples():
        d, stem = os.path.split(rel)
        ends = [i + 1 for i, c in enumerate(data) if c == 0x0A]
        cuts = [0] + ends[:-1]
        if g.quick:
            cuts = sorted(g.rng.sample(cuts, min(1, len(cuts))))
        for n, cut in enumerate(cuts):
            # cut at the start of a line, and one mid-line cut per file
            g.add("trunc", command_for(kind), os.path.join(d, "h-trunc-%03d-%s" % (n, stem)), data[:cut])
        if not g.quick:
            mid = g.rng.randrange(1, len(data))
            g.add("trunc", command_for(kind), os.path.join(d, "h-trunc-mid-%s" % stem), data[:mid])


# ---- hand-made adversarial inputs ---------------------------------------------

HDR = "rideq: 1\nkind: network\n"
NET = HDR + """ports: [seat]
nodes: {m: {mass: %s}}
elements:
  - {kelvin: [seat, m], k: %s, c: %s}
outputs: {a: {node: m, quantity: acceleration}}
"""


def nesting(g):
    for n in (65, 1000, 100000):
        g.add("nest", "check", "diag/h-nest-flow-seq-%d.yaml" % n, HDR + "x: " + "[" * n + "]" * n + "\n")
        g.add("nest", "check", "diag/h-nest-flow-map-%d.yaml" % n, HDR + "x: " + "{a: " * n + "1" + "}" * n + "\n")
    g.add("nest", "check", "diag/h-nest-unclosed.yaml", HDR + "x: " + "[" * 200000 + "\n")
    lines = [HDR.rstrip("\n")] + ["  " * i + "k%d:" % i for i in range(300)]
    g.add("nest", "check", "diag/h-nest-block-map.yaml", "\n".join(lines) + " 1\n")
    lines = [HDR + "x:"] + ["  " * i + "-" for i in range(1, 300)]
    g.add("nest", "check", "diag/h-nest-block-seq.yaml", "\n".join(lines) + " 1\n")
    g.add("nest", "compile", "diag/h-nest-in-element.yaml",
          HDR + "ports: [s]\nnodes: {m: {mass: 1}}\nelements: [" + "[" * 60 + "]" * 60 + "]\n")


def aliases(g):
    # billion laughs in several shapes; every one must stop at alias-nodes
    for width, depth in ((10, 9), (2, 40), (1000, 3)):
        lines = [HDR + "lol:", "  a0: &a0 [x]"]
        for i in range(1, depth + 1):
            lines.append("  a%d: &a%d [%s]" % (i, i, ", ".join(["*a%d" % (i - 1)] * width)))
        g.add("alias", "check", "diag/h-alias-bomb-%dx%d.yaml" % (width, depth), "\n".join(lines) + "\n")
    lines = [HDR + "lol:", "  a0: &a0 {k: v}"]
    for i in range(1, 12):
        lines.append("  a%d: &a%d {%s}" % (i, i, ", ".join("k%d: *a%d" % (j, i - 1) for j in range(10))))
    g.add("alias", "check", "diag/h-alias-bomb-maps.yaml", "\n".join(lines) + "\n")
    # a long chain: each level nests the previous (depth through aliases)
    lines = [HDR + "c:", "  - &c0 [1]"]
    for i in range(1, 2000):
        lines.append("  - &c%d [*c%d]" % (i, i - 1))
    g.add("alias", "check", "diag/h-alias-chain.yaml", "\n".join(lines) + "\n")
    g.add("alias", "check", "diag/h-alias-recursive.yaml", HDR + "x: &a [1, *a]\n")
    g.add("alias", "check", "diag/h-alias-recursive-map.yaml", HDR + "x: &a {b: *a}\n")
    g.add("alias", "check", "diag/h-alias-unknown.yaml", HDR + "x: *nothing\n")
    g.add("alias", "check", "diag/h-alias-as-key.yaml", HDR + "a: &k [1]\n*k : 2\n")
    g.add("alias", "check", "diag/h-alias-scalar-key.yaml", HDR + "a: &k name\n*k : 2\n")
    # aliases used where numbers are expected, in a network that compiles
    g.add("alias", "compile", "diag/h-alias-values.yaml",
          HDR + "ports: [seat]\nnodes: {m: {mass: &v 10}, n: {mass: *v}}\nelements:\n"
          "  - &e {kelvin: [seat, m], k: 1000, c: 10}\n  - *e\n  - {spring: [m, n], k: *v}\n"
          "outputs: {a: {node: n, quantity: acceleration}}\n")
    g.add("alias", "compile", "diag/h-alias-element-list.yaml",
          HDR + "ports: [seat]\nnodes: {m: {mass: 1}}\nelements: &l [{spring: [seat, m], k: 1}]\nx: *l\n")
    many_anchors(g)


def many_anchors(g):
    """200 000 anchors and 90 000 aliases (about 3.6 MB, inside every limit).

    Alias lookup used to walk a list of all anchors so far: this file took
    98 s in `rideq check`; it must now finish well inside the CPU bound.  The
    last 10 000 anchors reuse earlier names, and so does the value of m's
    mass: an anchor name defined twice refers to its latest definition (a
    sequence first, the number 10 later), so the only errors are the two
    unknown keys, with the text of EXPECT (run.py compares it exactly)."""
    distinct, total, naliases = 190000, 200000, 90000
    rows = ["  - &v [1]"]
    for r in range(0, total, 20):
        rows.append("  - [" + ", ".join("&a%d %d" % (i % distinct, i % 1000) for i in range(r, r + 20)) + "]")
    rows.append("  - &v 10")
    arows = []
    for r in range(0, naliases, 20):
        arows.append("  - [" + ", ".join("*a%d" % (k * 7919 % distinct) for k in range(r, r + 20)) + "]")
    lines = [HDR + "ports: [seat]", "anchors:"] + rows + [
        "nodes: {m: {mass: *v}, n: {mass: 2}}", "aliases:"] + arows + [
        "elements:", "  - {kelvin: [seat, m], k: 1000, c: 10}", "  - {spring: [m, n], k: 1}",
        "outputs: {a: {node: n, quantity: acceleration}}"]
    rel = "diag/h-alias-many-anchors.yaml"
    aline = 4 + len(rows) + 2  # after the rows and the nodes line
    keys = "rideq, kind, name, doc, space, axis, params, ports, nodes, elements, outputs"
    expect = ("tree/{f}:4:1: error: unknown key 'anchors'\n"
              "    4 | anchors:\n      | ^~~~~~~\nnote: allowed keys here: {k}\n"
              "tree/{f}:{n}:1: error: unknown key 'aliases'\n"
              "{n:5d} | aliases:\n      | ^~~~~~~\nnote: allowed keys here: {k}\n").format(f=rel, n=aline, k=keys)
    g.add("alias", "check", rel, "\n".join(lines) + "\n")
    g.expect(status=2, stderr=expect)


def numbers(g):
    values = [
        ("1e308", "1e308", "1e308"), ("1e-300", "1e300", "1"), ("5e-324", "1", "1"),
        ("1", "5e-324", "5e-324"), ("1e300", "1e-300", "1e-300"), ("1.7976931348623157e308", "1", "1"),
        ("1", "1.7976931348623157e308", "1"), ("1e154", "1e-154", "1e154"), ("1e-5", "1e15", "1e-15"),
        ("1e999", "1", "1"), ("1", "-1e999", "1"), ("1e-400", "1", "1"),
        ("9" * 400, "1", "1"), ("0x" + "F" * 300, "1", "1"), ("0o" + "7" * 400, "1", "1"),
        ("-0", "1", "1"), ("0.0", "1", "1"), ("1", "0", "1"), ("1", "1", "0"),
        ('"1e308*10"', "1", "1"), ('"exp(709)"', '"exp(709)"', "1"), ('"10^308"', '"10^-308"', "1"),
        ("1", '"1/3*3-1"', "1"), ('"2^1023*2"', "1", "1"), ('"-(-(-(1)))"', "1", "1"),
    ]
    for i, (m, k, c) in enumerate(values):
        g.add("number", "compile", "diag/h-number-%02d.yaml" % i, NET % (m, k, c))
    for i, (m, k, c) in enumerate(values[:9]):
        g.add("number", "frf", "diag/h-number-%02d.yaml" % i, None, "--drive", "seat",
              "--freq", "1e-300,1e-3,1,5,80,1e300")
    # a stiff chain whose condition number spans the double range
    els = "\n".join("  - {spring: [n%d, n%d], k: %s}" % (i, i + 1, "1e%d" % (300 if i % 2 else -300))
                    for i in range(6))
    nodes = ", ".join("n%d: {mass: %s}" % (i, "1e-300" if i % 2 else "1e300") for i in range(1, 7))
    g.add("number", "compile", "diag/h-number-stiff-chain.yaml",
          HDR + "ports: [n0]\nnodes: {%s}\nelements:\n%s\noutputs: {a: {node: n6, quantity: acceleration}}\n"
          % (nodes, els))
    # 3-D beam with extreme properties
    g.add("number", "compile", "diag/h-number-beam.yaml",
          "rideq: 1\nkind: network\nspace: 3d\nports: [a]\nnodes:\n  a: {at: [0, 0, 0]}\n"
          "  b: {mass: 1e-300, inertia: 1e-300, at: [1e-300, 0, 0]}\nelements:\n"
          "  - {beam: [a, b], EA: 1e300, EIy: 1e300, EIz: 1e-300, GJ: 1e300}\n")
    g.add("number", "compile", "diag/h-number-beam-far.yaml",
          "rideq: 1\nkind: network\nspace: 3d\nports: [a]\nnodes:\n  a: {at: [0, 0, 0]}\n"
          "  b: {mass: 1, inertia: 1, at: [1e300, 1e300, 1e300]}\nelements:\n"
          "  - {beam: [a, b], EA: 1, EIy: 1, EIz: 1, GJ: 1, mass_per_length: 1e300}\n")
    g.add("number", "compile", "diag/h-number-rotating.yaml",
          "rideq: 1\nkind: network\nspace: 3d\nports: [hub]\nnodes: {m: {mass: 1}}\nelements:\n"
          "  - {spring: [hub, m], k: 1e300, frame: {rotating: 1e300}}\n"
          "  - {damper: [hub, m], c: 1e300, frame: {rotating: 1e300}}\n")


def nonfinite(g):
    for i, v in enumerate((".nan", ".NaN", ".inf", "-.inf", ".Inf", "1e999", "-1e999", '"0/0"', '"log(0)"',
                           '"sqrt(-1)"', '"1e308+1e308"')):
        g.add("nonfinite", "compile", "diag/h-nonfinite-%02d.yaml" % i, NET % ("1", v, "1"))
    ss = """rideq: 1
kind: plant
name: small
source:
  statespace:
    A: %s
    B: [[0], [1]]
    C: [[1, 0]]
inputs: [f]
outputs: [d]
"""
    for i, a in enumerate(("[[0, 1], [.nan, 0]]", "[[0, 1], [-.inf, 0]]", "[[0, 1], [1e999, 0]]",
                           "[[0, 1], [-1, -1], [3, 4]]", "[[]]", "[]", "[[0, 1]]", '[["x", 1], [1, 1]]',
                           "[[1e308, 1e308], [1e308, 1e308]]")):
        g.add("nonfinite", "check", "diag/h-ss-%02d.yaml" % i, ss % a)
    csvs = {
        "nan": "0, 1\nnan, 0\n", "inf": "0, 1\n-inf, inf\n", "big": "0, 1\n1e999, 0\n",
        "hex": "0x10, 1\n0, 0\n", "ragged": "0, 1\n1\n", "empty": "", "text": "a, b\nc, d\n",
        "huge": "1e308, 1e308\n1e308, 1e308\n", "nul": "0, 1\n\x00, 0\n",
        "wide": ", ".join(["0"] * 5000) + "\n",
    }
    for name, text in csvs.items():
        g.add("nonfinite", None, "diag/data/h-%s.csv" % name, text)
        g.cases.pop()  # the CSV itself is data, not a case
        g.add("nonfinite", "check", "diag/h-ss-csv-%s.yaml" % name, ss % ("data/h-%s.csv" % name))


def utf8(g):
    base = HDR + "name: %s\n"
    bad = [b"\xff", b"\xc0\xaf", b"\xe0\x80\xaf", b"\xed\xa0\x80", b"\xf4\x90\x80\x80", b"\xc3",
           b"\xe2\x82", b"\x80", b"\xf8\x88\x80\x80\x80", b"a\xc3(b"]
    for i, s in enumerate(bad):
        g.add("utf8", "check", "diag/h-utf8-%02d.yaml" % i, base.encode() % s)
        g.add("utf8", "check", "diag/h-utf8-key-%02d.yaml" % i, HDR.encode() + b"k" + s + b": 1\n")
    g.add("utf8", "check", "diag/h-utf8-bom.yaml", b"\xef\xbb\xbf" + HDR.encode())
    g.add("utf8", "check", "diag/h-utf8-bom-only.yaml", b"\xef\xbb\xbf")
    g.add("utf8", "check", "diag/h-utf16le.yaml", b"\xff\xfe" + HDR.encode("utf-16-le"))
    g.add("utf8", "check", "diag/h-utf16be.yaml", b"\xfe\xff" + HDR.encode("utf-16-be"))
    g.add("utf8", "check", "diag/h-utf8-wide.yaml", (HDR + "name: " + "\U0001F681" * 2000 + "\n"))
    g.add("utf8", "check", "diag/h-utf8-caret.yaml", (HDR + "\u00e9\u00e9\u00e9: " + "\u4e2d" * 50 + "\n"))
    g.add("utf8", "check", "diag/h-utf8-expr.yaml",
          (HDR + "params: {a: \"2\u00d73\"}\nports: [s]\nnodes: {m: {mass: a}}\n"
           "elements: [{spring: [s, m], k: 1}]\n"))


def binary(g):
    g.add("binary", "check", "diag/h-empty.yaml", b"")
    g.add("binary", "check", "diag/h-space.yaml", b"   \n\n\t\n")
    g.add("binary", "check", "diag/h-comments.yaml", b"# a\n# b\n")
    g.add("binary", "check", "diag/h-nul.yaml", HDR.encode() + b"\x00name: x\n")
    g.add("binary", "check", "diag/h-nuls.yaml", b"\x00" * 4096)
    g.add("binary", "check", "diag/h-doc-end.yaml", b"...\n")
    g.add("binary", "check", "diag/h-docs.yaml", b"---\n---\n---\n")
    g.add("binary", "check", "diag/h-cr.yaml", HDR.replace("\n", "\r").encode())
    for n in (1, 17, 4096, 1 << 20):
        data = bytes(g.rng.randrange(256) for _ in range(min(n, 65536)))
        data = (data * (n // len(data) + 1))[:n]
        g.add("binary", "check", "diag/h-random-%d.yaml" % n, data)
        g.add("binary", "rate", "diag/h-random-%d.csv" % n, data, "--fs", "100")
    ascii_noise = "".join(g.rng.choice("abc:-[]{}, \n\t#&*!|>'\"0123456789.") for _ in range(20000))
    g.add("binary", "check", "diag/h-yaml-noise.yaml", ascii_noise)
    g.add("binary", "check", "diag/h-directory.yaml", None)
    os.makedirs(os.path.join(g.tree, "diag", "h-directory.yaml"), exist_ok=True)
    g.add("binary", "check", "diag/h-missing.yaml", None)
    g.add("binary", "check", "diag/h-devnull.yaml", None)
    g.cases[-1] = ("binary", "check", "/dev/null")
    g.add("binary", "check", "diag/h-devzero.yaml", None, "--limit", "file-bytes=1048576")
    g.cases[-1] = ("binary", "check", "/dev/zero", "--limit", "file-bytes=1048576")
    g.add("binary", "check", "diag/h-use-devzero.yaml", HDR + "use: /dev/zero\n")
    g.add("binary", "check", "diag/h-use-dir.yaml", HDR + "use: .\n")
    g.add("binary", "check", "diag/h-use-self.yaml", HDR + "use: h-use-self.yaml\n")
    g.add("binary", "check", "diag/h-use-long-path.yaml", HDR + "use: " + "a/" * 3000 + "x.yaml\n")


def strings(g):
    big = "x" * 70000
    g.add("string", "check", "diag/h-string-long.yaml", HDR + "name: " + big + "\n")
    g.add("string", "check", "diag/h-string-long-quoted.yaml", HDR + 'doc: "' + big + '"\n')
    g.add("string", "check", "diag/h-string-long-key.yaml", HDR + big + ": 1\n")
    g.add("string", "check", "diag/h-string-block.yaml", HDR + "doc: |\n" + ("  " + "y" * 1000 + "\n") * 80)
    g.add("string", "check", "diag/h-string-name.yaml", HDR + "name: " + "n" * 60000 + "\n")
    g.add("string", "check", "diag/h-string-long-line.yaml", HDR + "x: [" + "1, " * 300000 + "1]\n")
    g.add("string", "compile", "diag/h-string-node-name.yaml",
          HDR + "ports: [s]\nnodes: {%s: {mass: 1}}\nelements: [{spring: [s, %s], k: 1}]\n" % ("m" * 60000, "m" * 60000))
    g.add("string", "check", "diag/h-string-escapes.yaml", HDR + 'name: "\\x00\\uD800\\U0010FFFF\\a\\e"\n')
    g.add("string", "check", "diag/h-string-typo-long.yaml", HDR + "nodess" + "s" * 5000 + ": {}\n")


def expressions(g):
    def net(expr):
        return HDR + 'params: {a: 2}\nports: [s]\nnodes: {m: {mass: 1}}\nelements: [{spring: [s, m], k: "%s"}]\n' % expr
    cases = {
        "parens-99": "(" * 99 + "a" + ")" * 99, "parens-5000": "(" * 5000 + "a" + ")" * 5000,
        "unary-5000": "-" * 5000 + "a", "power-chain": "^".join(["a"] * 3000), "plus-chain": "+".join(["a"] * 20000),
        "unclosed": "(" * 3000, "calls": "sqrt(" * 2000 + "a" + ")" * 2000, "args-17": "max(" + ",".join(["a"] * 17) + ")",
        "args-10000": "min(" + ",".join(["a"] * 10000) + ")", "long-name": "b" * 60000, "long-number": "1" * 60000,
        "exp-overflow": "exp(a*1000)", "tiny-power": "a^-1075", "pow-nan": "(-a)^0.5", "tan-pole": "tan(pi/2)",
        "zero-div-zero": "0/0", "control": "a\\u0001", "junk": "a $ b",
    }
    for name, e in cases.items():
        g.add("expr", "compile", "diag/h-expr-%s.yaml" % name, net(e))
    chain = ", ".join(["p0: 1"] + ["p%d: p%d" % (i, i - 1) for i in range(1, 400)])
    g.add("expr", "compile", "diag/h-expr-param-chain.yaml",
          HDR + "params: {%s}\nports: [s]\nnodes: {m: {mass: p399}}\nelements: [{spring: [s, m], k: 1}]\n" % chain)
    cyc = ", ".join(["q%d: q%d" % (i, (i + 1) % 300) for i in range(300)])
    g.add("expr", "compile", "diag/h-expr-param-cycle.yaml",
          HDR + "params: {%s}\nports: [s]\nnodes: {m: {mass: q0}}\nelements: [{spring: [s, m], k: 1}]\n" % cyc)
    fan = ", ".join(["r0: 1"] + ["r%d: \"r%d+r%d\"" % (i, i - 1, i - 1) for i in range(1, 60)])
    g.add("expr", "compile", "diag/h-expr-param-fan.yaml",
          HDR + "params: {%s}\nports: [s]\nnodes: {m: {mass: r59}}\nelements: [{spring: [s, m], k: 1}]\n" % fan)


def limits(g):
    src = os.path.join("occupants", "wan-schimmels-1995.yaml")
    for lim in ("file-bytes=10", "depth=1", "nodes=5", "alias-nodes=1", "expr-depth=1", "string-bytes=3"):
        g.add("limit", "check", src, None, "--limit", lim)
    for bad in ("depth=0", "depth=-1", "depth=1e99", "nodes=x", "frob=1", "depth"):
        g.add("limit", "check", src, None, "--limit", bad)
    g.add("limit", "check", src, None, "--max-errors", "0")
    many = HDR + "".join("bad%d: 1\n" % i for i in range(5000))
    g.add("limit", "check", "diag/h-many-errors.yaml", many)
    g.add("limit", "check", "diag/h-many-errors.yaml", None, "--max-errors", "1000000")
    dup = HDR + "nodes:\n" + "".join("  n%d: {}\n" % i for i in range(20000)) + "  n0: {}\n"
    g.add("limit", "check", "diag/h-many-keys-dup.yaml", dup)


def csvs(g):
    def add(name, text, *args):
        g.add("csv", "rate", "diag/h-%s.csv" % name, text, *(args or ("--fs", "100")))
    tone = "t,x,y,z\n" + "".join("%.2f,0.1,0.2,%.3f\n" % (i / 100, (i % 7) / 7.0) for i in range(300))
    add("tone", tone)
    add("tone-time", tone, "--settle", "0")
    add("empty", "")
    add("header-only", "t,x,y,z\n")
    add("comments-only", "# a\n# b\n")
    add("blank-header", " , ,\n1,2,3\n")
    add("nan", "x,y,z\n1,2,3\nnan,0,0\n")
    add("inf", "x,y,z\n1,2,3\n0,inf,-inf\n")
    add("overflow", "x,y,z\n1e999,0,0\n")
    add("underflow", "x,y,z\n1e-999,0,0\n4.9e-324,0,0\n")
    add("giant", "x,y,z\n" + "1e300,1e300,1e300\n-1e300,-1e300,-1e300\n" * 200)
    add("giant-near-max", "z\n" + "1.7e308\n-1.7e308\n" * 100)
    add("hex", "x\n0x10\n0x1p3\n")
    add("quoted", '"x","y"\n"1","2"\n""1"",2\n')
    add("ragged", "x,y,z\n1,2\n1,2,3,4\n")
    add("crlf", "t,x\r\n0,1\r\n0.01,2\r\n0.02,1\r\n", "--settle", "0")
    add("cr-only", "t,x\r0,1\r0.01,2\r")
    add("semicolons", "t;x;y\n0;1;2\n0,01;1;2\n")
    add("time-backwards", "t,z\n0,1\n0.01,1\n0.005,1\n0.03,1\n", "--settle", "0")
    add("time-constant", "t,z\n" + "0,1\n" * 50, "--settle", "0")
    add("time-tiny-step", "t,z\n" + "".join("%r,1\n" % (i * 1e-300) for i in range(50)), "--settle", "0")
    add("time-huge-step", "t,z\n" + "".join("%r,1\n" % (i * 1e300) for i in range(50)), "--settle", "0")
    add("time-nan", "t,z\n0,1\nnan,1\n", "--settle", "0")
    add("time-jitter", "t,z\n" + "".join("%r,1\n" % (i * 0.01 * (1 + (0.02 if i % 3 == 0 else 0))) for i in range(3000)), "--settle", "0")
    add("wide", ",".join("c%d" % i for i in range(5000)) + ",z\n" + ",".join(["0"] * 5001) + "\n")
    add("wide-4096", ",".join("c%d" % i for i in range(4095)) + ",z\n" + ",".join(["1"] * 4096) + "\n")
    add("dup-columns", "z,z,z\n1,2,3\n")
    add("bad-utf8-header", b"z\xff,x\n1,2\n".decode("latin-1"))
    g.cases.pop()
    g.add("csv", "rate", "diag/h-bad-utf8-header.csv", b"z\xff,x\n1,2\n", "--fs", "100")
    add("nul", "z\n1\n\x00\n2\n")
    add("long-field", "z\n" + "1" * 200 + "\n")
    add("long-line", "z\n" + "1" * (17 << 20) + "\n")
    add("many-rows", "z\n" + "0.5\n-0.5\n" * 100000)
    add("fs-tiny", tone, "--fs", "1e-300")
    add("fs-huge", tone, "--fs", "1e300")
    add("fs-5", tone, "--fs", "5")
    add("exposure-huge", tone, "--exposure", "1e300")
    add("exposure-tiny", tone, "--exposure", "1e-300")
    add("tau-tiny", tone, "--tau", "1e-300")
    add("health", tone, "--purpose", "health", "--exposure", "8h")
    add("sickness", tone, "--purpose", "sickness", "--exposure", "2h")
    add("health-bounds", tone, "--purpose", "health", "--health-b1", "1e-300,1e300")
    add("axis-by-number", tone, "--fs", "100", "--axis", "z=99999999999999999999")
    add("stdin-like-name", "z\n1\n", "--fs", "100", "--axis", "z=-")


def sizes(g):
    # networks big enough to stress elaboration and the dense lowering
    # (kept to sizes that compile within the time limit; see
    # docs/robustness.md for the limits that are still missing)
    for n in (50, 300):
        nodes = ", ".join("n%d: {mass: 1}" % i for i in range(1, n + 1))
        els = "\n".join("  - {kelvin: [n%d, n%d], k: 1000, c: 1}" % (i, i + 1) for i in range(n))
        g.add("size", "compile", "diag/h-size-chain-%d.yaml" % n,
              HDR + "ports: [n0]\nnodes: {%s}\nelements:\n%s\n" % (nodes, els))
    n = 20000
    nodes = "".join("  n%d: {}\n" % i for i in range(n))
    g.add("size", "check", "diag/h-size-floating-%d.yaml" % n,
          HDR + "ports: [p]\nnodes:\n%selements: [{spring: [p, n0], k: 1}]\n" % nodes)
    els = "".join("  - {spring: [p, q%d], k: 1}\n" % i for i in range(5000))
    g.add("size", "check", "diag/h-size-undeclared.yaml", HDR + "ports: [p]\nnodes: {}\nelements:\n" + els)
    els = "".join("  - {spring: [p, m], k: 1, name: e}\n" for _ in range(3000))
    g.add("size", "check", "diag/h-size-dup-names.yaml", HDR + "ports: [p]\nnodes: {m: {mass: 1}}\nelements:\n" + els)
    ports = ", ".join("p%d" % i for i in range(3000))
    g.add("size", "check", "diag/h-size-ports.yaml",
          HDR + "ports: [%s, p0]\nnodes: {m: {mass: 1}}\nelements: [{spring: [p1, m], k: 1}]\n" % ports)
    # what used to be quadratic: each must stay linear (tens of thousands
    # of keys, names, params, unique items and warnings)
    g.add("size", "check", "diag/h-size-keys-200k.yaml",
          HDR + "x: {" + ", ".join("k%d: 1" % i for i in range(200000)) + ", k7: 2}\n")
    g.add("size", "check", "diag/h-size-unconnected-40k.yaml",
          HDR + "ports: [s]\nnodes: {" + ", ".join("n%d: {}" % i for i in range(40000)) +
          ", m: {mass: 1}}\nelements: [{spring: [s, m], k: 1}]\n")
    g.add("size", "check", "diag/h-size-element-names-40k.yaml",
          HDR + "ports: [s]\nnodes: {m: {mass: 1}}\nelements:\n" +
          "".join("  - {spring: [s, m], k: 1, name: e%d}\n" % i for i in range(40000)) +
          "  - {spring: [s, m], k: 1, name: e17}\n")
    g.add("size", "compile", "diag/h-size-params-40k.yaml",
          HDR + "params: {" + ", ".join("p%d: 1" % i for i in range(40000)) +
          "}\nports: [s]\nnodes: {m: {mass: 1}}\nelements:\n" +
          "".join("  - {spring: [s, m], k: p%d}\n" % i for i in range(40000)))
    g.add("size", "check", "diag/h-size-warnings-40k.yaml",
          HDR + "params:\n" + "".join("  p%d: 1\n" % i for i in range(40000)) +
          "ports: [s]\nnodes: {m: {mass: 1}}\nelements: [{spring: [s, m], k: 1}]\n")
    g.add("size", "check", "diag/h-size-unique-100k.yaml",
          "rideq: 1\nkind: plant\nsource: {modal: {frequencies: [5], shapes: s.csv}}\ninputs: [" +
          ", ".join("c%d.z" % i for i in range(100000)) + ", c99.z]\n")
    g.add("size", "check", "diag/h-size-dofs-100k.yaml",
          "rideq: 1\nkind: network\nspace: 3d\nports: [{node: p, dofs: [" + ", ".join(["x"] * 100000) +
          "]}]\nnodes: {m: {mass: 1}}\nelements: [{spring: [p, m], k: 1, axis: z}]\n")
    g.add("size", "check", "diag/h-size-sparse.yaml", None, "--limit", "file-bytes=1000000")
    with open(os.path.join(g.tree, "diag", "h-size-sparse.yaml"), "wb") as f:
        f.truncate(70 << 20)  # sparse: over the default 64 MiB limit
    g.cases[-1] = ("size", "check", os.path.join("tree", "diag", "h-size-sparse.yaml"))


# ---- special files, bombs and exact lexers (issue 18) ---------------------------

def mat_bomb(path, name, dims):
    """A MAT v5 file holding one compressed double variable of zeros with
    these dimensions: 10000 x 10000 is a 780 KB file that inflates to 800 MB."""
    import struct
    import zlib

    def el(t, data):
        return struct.pack("<II", t, len(data)) + data + b"\0" * ((-len(data)) % 8)
    n = 1
    for d in dims:
        n *= d
    head = el(6, struct.pack("<II", 6, 0)) + el(5, struct.pack("<%di" % len(dims), *dims)) + el(1, name.encode())
    nbytes = 8 * n + ((-8 * n) % 8)
    c = zlib.compressobj(9)
    out = [c.compress(struct.pack("<II", 14, len(head) + 8 + nbytes) + head + struct.pack("<II", 9, 8 * n))]
    chunk, left = b"\0" * (1 << 22), nbytes
    while left:
        k = min(left, len(chunk))
        out.append(c.compress(chunk[:k]))
        left -= k
    out.append(c.flush())
    z = b"".join(out)
    hdr = b"MATLAB 5.0 MAT-file, rideq hostile test".ljust(116, b" ") + b"\0" * 8 + struct.pack("<H", 0x0100) + b"IM"
    with open(path, "wb") as f:
        f.write(hdr + struct.pack("<II", 15, len(z)) + z)


def special(g):
    d = os.path.join(g.tree, "diag")
    plant = ("rideq: 1\nkind: plant\nname: p\nsource:\n  statespace:\n%s"
             "inputs: [f]\noutputs: [d]\n")
    mtx = "    A: %s\n    B: [[0], [1]]\n    C: [[1, 0]]\n"
    os.mkfifo(os.path.join(d, "h-fifo.yaml"))
    os.mkfifo(os.path.join(d, "h-fifo.mtx"))
    os.mkfifo(os.path.join(d, "h-fifo.csv"))
    os.symlink("/dev/zero", os.path.join(d, "h-zero.mtx"))
    os.makedirs(os.path.join(d, "h-dir.mtx"))
    g.add("special", "check", "diag/h-fifo.yaml", None)
    g.expect(2, "tree/diag/h-fifo.yaml: error: expected a regular file, got a FIFO\n")
    g.add("special", "check", "diag/h-use-fifo.yaml", HDR + "use: h-fifo.yaml\n")
    g.expect(2, "tree/diag/h-fifo.yaml: error: expected a regular file, got a FIFO\n"
                "tree/diag/h-use-fifo.yaml:3:6: note: while loading 'h-fifo.yaml'\n")
    for name, what, kind in (("h-fifo.mtx", "A", "a FIFO"), ("h-zero.mtx", "A", "a character device"),
                             ("h-dir.mtx", "A", "a directory"), ("h-fifo.csv", "A", "a FIFO")):
        rel = "diag/h-plant-%s.yaml" % name.replace(".", "-")
        g.add("special", "check", rel, plant % (mtx % name))
        g.expect(2, "tree/%s:6:8: error: A: 'tree/diag/%s': expected a regular file, got %s\n"
                    "    6 |     A: %s\n      |        ^%s\n" % (rel, name, kind, name, "~" * (len(name) - 1)))
    for name, kind in (("h-fifo.mtx", "a FIFO"), ("h-dir.mtx", "a directory")):
        rel = "diag/h-mat-%s.yaml" % name.replace(".", "-")
        g.add("special", "check", rel, plant % ("    mat: %s\n" % name))
        g.expect(2, "tree/%s:6:10: error: 'tree/diag/%s': expected a regular file, got %s\n"
                    "    6 |     mat: %s\n      |          ^%s\n" % (rel, name, kind, name, "~" * (len(name) - 1)))
    g.add("special", "rate", "diag/h-rate-fifo.csv", None, "--fs", "100")
    g.expect(2, "tree/diag/h-rate-fifo.csv: error: expected a regular file, got a FIFO\n")
    g.cases[-1] = ("special", "rate", "tree/diag/h-fifo.csv", "--fs", "100")
    # a matrix of one line and no newline: bounded by the line limit
    with open(os.path.join(d, "h-noline.mtx"), "wb") as f:
        f.write(b"1" * ((16 << 20) + 10))
    g.add("special", "check", "diag/h-plant-noline.yaml", plant % (mtx % "h-noline.mtx"))
    g.expect(2, "tree/diag/h-noline.mtx:1:1: error: line longer than 16777216 bytes\n"
                "tree/diag/h-plant-noline.yaml:6:8: note: while reading matrix A\n")
    # decompression bombs: refused from the variable's header
    mat_bomb(os.path.join(d, "h-bomb3.mat"), "A", [10000, 10000, 2])
    g.add("bomb", "check", "diag/h-bomb-rank3.yaml", plant % "    mat: h-bomb3.mat\n")
    g.expect(2, "tree/diag/h-bomb-rank3.yaml:6:10: error: variable 'A' has 3 dimensions, expected a 2-d matrix\n"
                "    6 |     mat: h-bomb3.mat\n      |          ^~~~~~~~~~~\n")
    mat_bomb(os.path.join(d, "h-bomb2.mat"), "A", [10000, 10000])
    g.add("bomb", "check", "diag/h-bomb-limit.yaml", plant % "    mat: h-bomb2.mat\n",
          "--limit", "matrix-entries=1000000")
    g.expect(2, "tree/diag/h-bomb-limit.yaml:6:10: error: variable 'A': a 10000 x 10000 matrix exceeds the limit "
                "of 1000000 entries (the limit 'matrix-entries')\n"
                "    6 |     mat: h-bomb2.mat\n      |          ^~~~~~~~~~~\n"
                "note: raise it with --limit matrix-entries=N\n")
    # NUL bytes and double dots
    with open(os.path.join(d, "h-nul.mtx"), "wb") as f:
        f.write(b"%%MatrixMarket matrix array real general\n2 2\n0\n-10\0 00\n1\n0\n")
    g.add("nul", "check", "diag/h-plant-nul.yaml", plant % (mtx % "h-nul.mtx"))
    g.expect(2, "tree/diag/h-nul.mtx:4:4: error: NUL byte in the line: a text file holds none\n"
                "tree/diag/h-plant-nul.yaml:6:8: note: while reading matrix A\n")
    with open(os.path.join(d, "h-nul-m.csv"), "wb") as f:
        f.write(b"0, 1\n-10\0, 0\n")
    g.add("nul", "check", "diag/h-plant-nul-csv.yaml", plant % (mtx % "h-nul-m.csv"))
    g.expect(2, "tree/diag/h-nul-m.csv:2:4: error: NUL byte in the line: a text file holds none\n"
                "tree/diag/h-plant-nul-csv.yaml:6:8: note: while reading matrix A\n")
    g.add("nul", "rate", "diag/h-nul-rate.csv", b"t,z\n0,1\n0.01,2\0\n")
    g.expect(2, "tree/diag/h-nul-rate.csv:3:7: error: NUL byte in the line: a text file holds none\n")
    g.add("nul", "check", "diag/h-nul-use.yaml", HDR + 'use: "a\\0b.yaml"\n')
    g.add("nul", "check", "diag/h-nul-node.yaml",
          HDR + 'ports: [p]\nnodes: {"b\\0x": {mass: 1}}\nelements: [{spring: [p, b], k: 1}]\n')
    for k in ("1.5.5", "2.5.7*3", "1..5", "0.1.2e3"):
        g.add("dots", "check", "diag/h-dots-%s.yaml" % k.replace("*", "x"),
              HDR + 'ports: [p]\nnodes: {m: {mass: 1}}\nelements: [{spring: [p, m], k: "%s"}]\n' % k)
    g.add("batch", "check", "h-grid-list.yaml",
          "rideq: 1\nkind: study\nuse: helicopter/study.yaml\nname: x\nsweep:\n  grid:\n    study.m_msa: [5]\n"
          "  list:\n    study.f_target: [24]\n  results: [\"msa:pi\"]\n")
    g.expect(2, "tree/h-grid-list.yaml:8:3: error: the sweep has both grid: and list:; give one\n"
                "    8 |   list:\n      |   ^~~~\n"
                "note: grid: runs every combination of its values, list: runs its rows of values in step\n")


def main(argv):
    if len(argv) < 2 or argv[1].startswith("-"):
        sys.stderr.write(__doc__)
        return 2
    out = argv[1]
    quick = "--quick" in argv
    seed = 2631
    if "--seed" in argv:
        seed = int(argv[argv.index("--seed") + 1])
    os.makedirs(out, exist_ok=True)
    nflips = int(argv[argv.index("--flips") + 1]) if "--flips" in argv else 10
    g = Gen(out, quick, seed, nflips)
    copy_tree(g)
    flips(g)
    truncations(g)
    nesting(g)
    aliases(g)
    numbers(g)
    nonfinite(g)
    utf8(g)
    binary(g)
    strings(g)
    expressions(g)
    limits(g)
    csvs(g)
    sizes(g)
    special(g)
    g.write_manifest()
    with open(os.path.join(out, "manifest.tsv")) as f:
        print("%d cases in %s/manifest.tsv" % (sum(1 for _ in f), out))
    return 0


if __name__ == "__main__":
    sys.exit(main(sys.argv))
