#!/usr/bin/python3
"""Resident set size over many calls from Python (bench/README.md,
"Python"): N network loads (each compiles the file in a session and frees
both), N bad documents raising rideq.Error with its diagnostics, N ISO
raters over a short signal, and N/100 study loads and runs.  Prints the RSS
after a warm-up and at each quarter.  Usage: bench/python_leak.py [N]
(default 100000), from the repository root."""
import gc
import os
import sys
import time

sys.path.insert(0, os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", "python"))
import numpy as np  # noqa: E402

import rideq  # noqa: E402

ROOT = os.path.join(os.path.dirname(os.path.abspath(__file__)), "..")
NET = os.path.join(ROOT, "examples", "absorbers", "den-hartog-absorber.yaml")
BAD = os.path.join(ROOT, "tests", "diag", "unknown-key.yaml")
STUDY = os.path.join(ROOT, "examples", "helicopter", "study.yaml")
X = np.sin(np.arange(256) * 0.1)


def rss_kb():
    with open("/proc/self/status") as f:
        for line in f:
            if line.startswith("VmRSS:"):
                return int(line.split()[1])


def net(i):
    with rideq.load(NET) as n:
        n.frf("host", [1.0, 9.0])


def bad(i):
    try:
        rideq.check(BAD)
    except rideq.Error as e:
        str(e)


def rater(i):
    rideq.iso.rate(X, 100.0, "none")


def study(i):
    with rideq.load(STUDY, set={"study.m_msa": 10 + i % 7}) as st, st.run(threads=1) as r:
        r.json_text()


def measure(name, fn, n):
    for i in range(max(n // 100, 10)):
        fn(i)
    gc.collect()
    marks = [rss_kb()]
    t = time.perf_counter()
    for q in range(4):
        for i in range(n // 4):
            fn(i)
        gc.collect()
        marks.append(rss_kb())
    dt = time.perf_counter() - t
    print("%-34s %8d calls %7.1f s  RSS kB: %s  (%+d kB)" % (name, n, dt, " ".join(map(str, marks)),
                                                            marks[-1] - marks[0]))
    sys.stdout.flush()


def main():
    n = int(sys.argv[1]) if len(sys.argv) > 1 else 100000
    measure("network load + frf + close", net, n)
    measure("bad document -> rideq.Error", bad, n)
    measure("iso.rate (rater new/push/free)", rater, n)
    measure("study load + run + json", study, max(n // 100, 4))


if __name__ == "__main__":
    main()
