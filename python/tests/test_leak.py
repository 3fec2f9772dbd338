"""No leaks across 10^5 calls: the resident set size after a loop of 10^5
calls that each make and free C objects (sessions, raters, frequency
responses, diagnostics, networks) stays within a generous bound of what
it is after a warm-up; and handles are freed deterministically by close(),
`with` and the garbage collector.  bench/python_leak.py measures the RSS
over 10^5 loads and runs (bench/README.md)."""
import gc
import os
import unittest

import numpy as np

import rideq
from rideq import iso
from rideq._core import Session
from util import path

NET = path("examples", "absorbers", "den-hartog-absorber.yaml")
BAD = path("tests", "diag", "unknown-key.yaml")


def rss_kb():
    with open("/proc/self/status") as f:
        for line in f:
            if line.startswith("VmRSS:"):
                return int(line.split()[1])
    raise RuntimeError("no VmRSS")


class TestLeak(unittest.TestCase):
    def loop(self, n, net, x):
        for i in range(n):
            k = i % 5
            if k == 0:
                with Session(limits={"dofs": 100}):
                    pass
            elif k == 1:
                iso.rate(x, 100.0, "none")
            elif k == 2:
                net.frf("host", [1.0 + i % 7, 9.0])
            elif k == 3:
                net.statespace()
                net.modes()
            else:
                iso.comfort_classes(0.1 * (i % 30))
            if i % 50 == 0:  # the costly ones, 2 000 times each over the loop
                rideq.load(NET).close()
                try:
                    rideq.check(BAD)
                except rideq.Error:
                    pass

    def test_100k_calls(self):
        x = np.sin(np.arange(64) * 0.3)
        with rideq.load(NET) as net:
            self.loop(5000, net, x)  # warm-up: allocator pools, caches
            gc.collect()
            before = rss_kb()
            self.loop(100000, net, x)
            gc.collect()
            after = rss_kb()
        growth = after - before
        print("\nRSS over 1e5 calls: %d kB -> %d kB (%+d kB)" % (before, after, growth))
        # one leaked session, network or rater per call would be > 100 MB
        self.assertLess(growth, 16 * 1024)


class TestHandles(unittest.TestCase):
    def test_close_and_with(self):
        net = rideq.load(NET)
        fin = net._fin
        self.assertTrue(fin.alive)
        net.close()
        self.assertFalse(fin.alive)
        net.close()  # twice is fine
        with self.assertRaises(ValueError):
            net.statespace()
        with rideq.load(NET) as n2:
            f2 = n2._fin
        self.assertFalse(f2.alive)
        with iso.Filter("Wk", 400.0) as flt:
            f3 = flt._fin
        self.assertFalse(f3.alive)

    def test_garbage_collector_frees(self):
        net = rideq.load(NET)
        fin = net._fin
        del net
        gc.collect()
        self.assertFalse(fin.alive)
        st = rideq.load(path("examples", "helicopter", "study.yaml"))
        res = st.run(threads=1)
        fs, fr = st._fin, res._fin
        del st  # the results keep the study they borrow alive
        gc.collect()
        self.assertTrue(fs.alive)
        del res
        gc.collect()
        self.assertFalse(fr.alive)
        self.assertFalse(fs.alive)


if __name__ == "__main__":
    unittest.main()
