"""rideq.Error against the command's stderr: every file of tests/diag
checked from Python raises an Error whose diagnostics are those `rideq
check` prints (live, and the committed .expected), position, code and
message as data, and whose str() is the same text, with the command's
flags (--limit, --max-errors) spelt as the Python arguments."""
import glob
import os
import re
import unittest

import rideq
from util import ROOT, cli

FILES = sorted(os.path.relpath(f, ROOT) for f in glob.glob(os.path.join(ROOT, "tests", "diag", "*.yaml")))
HEAD = re.compile(r"^(?P<file>[^\n]+?):(?P<line>\d+):(?P<col>\d+): (?P<sev>error|warning): (?P<msg>.*)$")


def as_cli(text):
    """The Python spelling of a flag note turned into the command's."""
    text = re.sub(r"note: raise it with limits=\{'([a-z-]+)': N\}", r"note: raise it with --limit \1=N", text)
    return text.replace("(raise the cap with max_errors=)", "(raise the cap with --max-errors)")


def args_of(f):
    a = f[:-5] + ".args"
    if not os.path.exists(os.path.join(ROOT, a)):
        return [], {}
    words = open(os.path.join(ROOT, a)).read().split()
    limits = {}
    for i, w in enumerate(words):
        if w == "--limit":
            k, v = words[i + 1].split("=")
            limits[k] = int(v)
    return words, limits


class TestDiagnostics(unittest.TestCase):
    @classmethod
    def setUpClass(cls):
        cls.cwd = os.getcwd()
        os.chdir(ROOT)  # the paths in the messages are as given: the command's, relative to the root

    @classmethod
    def tearDownClass(cls):
        os.chdir(cls.cwd)

    def test_many_files(self):
        self.assertGreater(len(FILES), 50)

    def test_every_diag_file(self):
        for f in FILES:
            with self.subTest(file=f):
                words, limits = args_of(f)
                st, _, stderr = cli("check", *words, f, check=False)
                self.assertEqual(st, 2)
                with open(f[:-5] + ".expected") as e:
                    self.assertEqual(stderr, e.read())
                with self.assertRaises(rideq.Error) as cm:
                    rideq.check(f, limits=limits)
                err = cm.exception
                self.assertEqual(err.status, 2)
                self.assertEqual(as_cli(str(err)), stderr)
                # the first error as data: what the command's first line says
                heads = [HEAD.match(line) for line in stderr.splitlines()]
                heads = [h for h in heads if h]
                if heads:
                    d = err.diagnostics[0]
                    h = heads[0]
                    self.assertEqual((d.file, d.line, d.column, d.severity, d.message),
                                     (h["file"], int(h["line"]), int(h["col"]), h["sev"], h["msg"]))
                    self.assertTrue(d.code)
                    for n in d.notes:
                        self.assertIn("note: " + n.message, stderr)

    def test_load_raises_the_same(self):
        # rideq.load reports what rideq check does for a bad network
        f = "tests/diag/unknown-key.yaml"
        with self.assertRaises(rideq.Error) as cm:
            rideq.load(f)
        self.assertEqual(str(cm.exception), cli("check", f, check=False)[2])
        d = cm.exception.diagnostics[0]
        self.assertEqual(d.code, "unknown-key")
        self.assertEqual(d.notes[0].message, "did you mean 'nodes'?")

    def test_bad_override(self):
        f = "examples/helicopter/study.yaml"
        for arg, value in (("device.nosuch.m", 1.0), ("study.m_msa", "nosuch*2"), ("bad..path", 3.0)):
            with self.subTest(override=arg):
                st, _, stderr = cli("run", f, "--no-report", "-o", "/nonexistent-dir-never-written",
                                    "--set", "%s=%s" % (arg, value if isinstance(value, str) else repr(value)),
                                    check=False)
                self.assertEqual(st, 2)
                with self.assertRaises(rideq.Error) as cm:
                    rideq.load(f, set={arg: value})
                self.assertEqual(as_cli(str(cm.exception)), stderr)

    def test_missing_file(self):
        st, _, stderr = cli("check", "no/such/file.yaml", check=False)
        with self.assertRaises(rideq.Error) as cm:
            rideq.check("no/such/file.yaml")
        self.assertEqual(str(cm.exception), stderr)
        with self.assertRaises(rideq.Error):
            rideq.load("no/such/file.yaml")

    def test_max_errors(self):
        for f in FILES:
            with open(f[:-5] + ".expected") as e:
                if "more errors not shown" in e.read():
                    break
        else:
            self.skipTest("no diag file reaches the cap")
        st, _, stderr = cli("check", "--max-errors", "3", f, check=False)
        with self.assertRaises(rideq.Error) as cm:
            rideq.check(f, max_errors=3)
        self.assertEqual(as_cli(str(cm.exception)), stderr)
        self.assertEqual(len(cm.exception.errors), 3)


if __name__ == "__main__":
    unittest.main()
