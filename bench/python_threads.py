#!/usr/bin/python3
"""Study runs from a Python thread pool (bench/README.md, "Python").

N points of the example study (a different MSA mass and rotor speed each),
each loaded in its own session and run with threads=1, sequentially and
from pools of 2 and 10 threads: ctypes releases the GIL inside every C
call, so the pool runs on both cores.  Prints wall and CPU seconds and the
speed-up, the share of the time two or more runs were inside the C call
at once (0 % if the GIL were held), and checks that every pool gives the
bytes of the sequential run.  Usage: bench/python_threads.py [N] (default 40), from the repository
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


SPANS = []  # (start, end) of every st.run call, to measure how they overlap


def run(i):
    with rideq.load(STUDY, set=point(i)) as st:
        t0 = time.perf_counter()
        res = st.run(threads=1)
        SPANS.append((t0, time.perf_counter()))
        with res:
            return res.json_text()


def overlap(spans):
    """Seconds during which two or more runs were inside rq_study_run at
    once, and the seconds during which at least one was."""
    ev = sorted([(a, 1) for a, _ in spans] + [(b, -1) for _, b in spans])
    both = any_ = 0.0
    depth, last = 0, None
    for t, d in ev:
        if last is not None:
            if depth >= 2:
                both += t - last
            if depth >= 1:
                any_ += t - last
        depth += d
        last = t
    return both, any_


def timed(fn):
    w, c = time.perf_counter(), time.process_time()
    out = fn()
    return out, time.perf_counter() - w, time.process_time() - c


def main():
    n = int(sys.argv[1]) if len(sys.argv) > 1 else 40
    run(0)  # warm-up
    seq, w1, c1 = timed(lambda: [run(i) for i in range(n)])
    print("cores online: %d; load average %.2f %.2f %.2f" % ((os.cpu_count() or 0,) + os.getloadavg()))
    print("%-22s %8s %8s %8s %9s" % ("", "wall s", "cpu s", "speed-up", "overlap"))
    print("%-22s %8.2f %8.2f %8.2f %9s" % ("sequential, %d runs" % n, w1, c1, 1.0, "-"))
    for k in (2, 10):
        del SPANS[:]
        with concurrent.futures.ThreadPoolExecutor(max_workers=k) as pool:
            par, w, c = timed(lambda: list(pool.map(run, range(n))))
        same = par == seq
        both, any_ = overlap(SPANS)
        print("%-22s %8.2f %8.2f %8.2f %8.0f%%%s" % ("pool of %d threads" % k, w, c, w1 / w, 100 * both / any_,
                                                    "" if same else "  RESULTS DIFFER"))
        if not same:
            sys.exit(1)


if __name__ == "__main__":
    main()
