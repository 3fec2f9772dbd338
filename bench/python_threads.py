#!/usr/bin/python3
"""Study runs from a Python thread pool (bench/README.md, "Python").

N points of the example study (a different MSA mass and rotor speed each),
each loaded in its own session and run with threads=1, sequentially and
from pools of 2 and 10 threads: ctypes releases the GIL inside every C
call, so the pool runs on both cores.  Prints wall and CPU seconds and the
speed-up, and checks that every pool gives the bytes of the sequential
run.  Usage: bench/python_threads.py [N] (default 40), from the repository
root (PYTHONPATH=python, or the package installed)."""
import concurrent.futures
import os
import sys
import time

sys.path.insert(0, os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", "python"))
import rideq  # noqa: E402

STUDY = os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", "examples", "helicopter", "study.yaml")


def point(i):
    return {"study.m_msa": 5.0 + 0.37 * i, "loads.rpm": 291.0 + 0.3 * i}


def run(i):
    with rideq.load(STUDY, set=point(i)) as st, st.run(threads=1) as res:
        return res.json_text()


def timed(fn):
    w, c = time.perf_counter(), time.process_time()
    out = fn()
    return out, time.perf_counter() - w, time.process_time() - c


def main():
    n = int(sys.argv[1]) if len(sys.argv) > 1 else 40
    run(0)  # warm-up
    seq, w1, c1 = timed(lambda: [run(i) for i in range(n)])
    print("cores online: %d; load average %.2f %.2f %.2f" % ((os.cpu_count() or 0,) + os.getloadavg()))
    print("%-22s %8s %8s %8s" % ("", "wall s", "cpu s", "speed-up"))
    print("%-22s %8.2f %8.2f %8.2f" % ("sequential, %d runs" % n, w1, c1, 1.0))
    for k in (2, 10):
        with concurrent.futures.ThreadPoolExecutor(max_workers=k) as pool:
            par, w, c = timed(lambda: list(pool.map(run, range(n))))
        same = par == seq
        print("%-22s %8.2f %8.2f %8.2f%s" % ("pool of %d threads" % k, w, c, w1 / w,
                                             "" if same else "  RESULTS DIFFER"))
        if not same:
            sys.exit(1)


if __name__ == "__main__":
    main()
