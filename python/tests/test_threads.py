"""A pool of threads running studies gives the bytes of sequential runs:
each thread loads with its own session, ctypes releases the GIL in the C
calls, results do not depend on the order or the thread count.  (The
speed-up is measured in bench/python_threads.py, not asserted here.)"""
import concurrent.futures
import unittest

import rideq
from util import path

STUDY = path("examples", "helicopter", "study.yaml")
POINTS = [{"study.m_msa": 8.0 + 1.5 * i, "loads.rpm": 290.0 + i} for i in range(10)]


def run(overrides):
    with rideq.load(STUDY, set=overrides) as st, st.run(threads=1) as res:
        return res.json_text(), res["msa"].pi


class TestThreads(unittest.TestCase):
    def test_pool_equals_sequential(self):
        seq = [run(p) for p in POINTS]
        with concurrent.futures.ThreadPoolExecutor(max_workers=10) as pool:
            par = list(pool.map(run, POINTS))
        self.assertEqual(len(set(t for t, _ in seq)), len(POINTS))  # the points differ
        for (a, pa), (b, pb) in zip(seq, par):
            self.assertEqual(a, b)
            self.assertEqual(pa, pb)

    def test_one_study_many_threads(self):
        # a loaded study is immutable: runs of it on several threads at once
        with rideq.load(STUDY) as st:
            ref = st.run(threads=1).json_text()
            with concurrent.futures.ThreadPoolExecutor(max_workers=10) as pool:
                outs = list(pool.map(lambda k: st.run(threads=1, occupied=None).json_text(), range(10)))
        self.assertEqual(outs, [ref] * 10)

    def test_errors_in_threads(self):
        bad = path("tests", "diag", "unknown-key.yaml")

        def check(_):
            try:
                rideq.check(bad)
            except rideq.Error as e:
                return str(e)
            return None

        with concurrent.futures.ThreadPoolExecutor(max_workers=10) as pool:
            outs = list(pool.map(check, range(40)))
        self.assertEqual(len(set(outs)), 1)
        self.assertIn("unknown key 'nodse'", outs[0])


if __name__ == "__main__":
    unittest.main()


class TestGIL(unittest.TestCase):
    def test_python_runs_during_a_study_run(self):
        # a pure-Python thread keeps running while another thread is inside
        # rq_study_run: ctypes released the GIL for the call (if it held it,
        # no iteration could fall in the middle of the call's window)
        import threading
        import time
        with rideq.load(STUDY) as st:
            stamps, stop = [], threading.Event()

            def spin():
                while not stop.is_set():
                    stamps.append(time.perf_counter())

            t = threading.Thread(target=spin)
            t.start()
            t0 = time.perf_counter()
            st.run(threads=1, overall=True).close()
            t1 = time.perf_counter()
            stop.set()
            t.join()
        lo, hi = t0 + 0.25 * (t1 - t0), t0 + 0.75 * (t1 - t0)
        inside = sum(lo < s < hi for s in stamps)
        self.assertGreater(inside, 0, "no Python ran during %.3f s of C" % (t1 - t0))
