"""Sweeps, tuning and batches from Python against `rideq sweep`, `rideq
optimize` and `rideq batch` on the same studies: the same files."""
import filecmp
import json
import os
import shutil
import tempfile
import unittest

import rideq
from util import cli, path, same


class TestBatch(unittest.TestCase):
    def setUp(self):
        self.tmp = tempfile.mkdtemp()

    def tearDown(self):
        shutil.rmtree(self.tmp)

    def d(self, name):
        return os.path.join(self.tmp, name)

    def test_sweep_shard(self):
        f = "examples/helicopter/sweep-msa.yaml"
        cli("sweep", f, "-o", self.d("cli"), "--shard", "2/9", "--no-report", "--quiet", "--jobs", "2")
        rep = rideq.sweep(path(f), self.d("py"), threads=2, shard=(2, 9), report=False)
        self.assertEqual((rep.points, rep.selected, rep.computed, rep.failed), (45, 5, 5, 0))
        self.assertFalse(rep.complete)
        pts = sorted(os.listdir(self.d("cli/points")))
        self.assertEqual(pts, sorted(os.listdir(self.d("py/points"))))
        self.assertEqual(len(pts), 5)
        for p in pts:
            self.assertTrue(filecmp.cmp(self.d("cli/points/" + p), self.d("py/points/" + p), shallow=False), p)
        for name in ("sweep.json", "manifest.json"):
            with open(self.d("cli/" + name)) as a, open(self.d("py/" + name)) as b:
                same(self, json.load(b), json.load(a), name)
        again = rideq.sweep(path(f), self.d("py"), threads=2, shard=(2, 9), report=False)
        self.assertEqual((again.computed, again.reused), (0, 5))  # resumed, not recomputed

    def test_optimize(self):
        study = self.d("opt.yaml")
        with open(study, "w") as f:
            f.write("rideq: 1\nkind: study\nuse: %s\nname: opt\n"
                    "optimize:\n  variables:\n    study.m_msa: {from: 5, to: 20, start: 12, step: 3}\n"
                    "  objective: \"msa:a_v.max\"\n  method: bobyqa\n  max_evaluations: 8\n"
                    % path("examples", "helicopter", "study.yaml"))
        cli("optimize", study, "-o", self.d("cli"), "--no-report", "--quiet", "--jobs", "1")
        rep = rideq.optimize(study, self.d("py"), threads=1, report=False)
        with open(self.d("cli/optimize.json")) as a:
            ref = json.load(a)
        with open(self.d("py/optimize.json")) as b:
            same(self, json.load(b), ref, "optimize.json")
        self.assertLessEqual(rep.evaluations, 8)
        self.assertEqual(len(rep.x), 1)
        self.assertTrue(5 <= rep.x[0] <= 20)
        self.assertTrue(filecmp.cmp(self.d("cli/optimize-history.csv"), self.d("py/optimize-history.csv"),
                                    shallow=False))

    def test_batch_with_a_failure(self):
        good = path("examples", "helicopter", "study.yaml")
        bad = self.d("broken.yaml")
        with open(bad, "w") as f:
            f.write("rideq: 1\nkind: study\nplant: nosuch.yaml\n")
        st, _, err = cli("batch", good, bad, "-o", self.d("cli"), "--quiet", "--jobs", "2", check=False)
        self.assertEqual(st, 1)
        out = rideq.batch([good, bad], self.d("py"), jobs=2)
        self.assertIsNone(out[good])
        self.assertIsInstance(out[bad], rideq.Error)
        self.assertIn(str(out[bad]).strip().splitlines()[0], err)
        for name in ("results.json", "seats.csv"):
            self.assertTrue(filecmp.cmp(self.d("cli/study/" + name), self.d("py/study/" + name), shallow=False))


if __name__ == "__main__":
    unittest.main()
