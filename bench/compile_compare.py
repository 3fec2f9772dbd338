#!/usr/bin/python3
"""compile_compare.py - network compile time against NumPy/SciPy dense
assembly + scipy.linalg.eig (bench/README.md, issue 21).

For each size N: the chain of bench/gen_network.py (N masses in a line on
Kelvin elements from a fixed base) compiled by `rideq compile` (text
summary: assembly, condensation, state space, the modes with the port held
fixed; --limit dofs above N), against the same model in NumPy: M, C, K
assembled dense (N x N), the state matrix A = [0 I; -M^-1 K  -M^-1 C]
(2N x 2N) formed and its eigenvalues taken by scipy.linalg.eigvals (LAPACK
dgeev) - what one would write by hand.  Each in its own process with the
same BLAS threads (BENCH_THREADS, default all cores); wall time, CPU time
(rusage, so a loaded machine shows in cpu/wall) and peak RSS.  The modes
(frequency |lambda| / 2 pi) rideq prints are compared with NumPy's: the
largest relative difference of the sorted frequencies.

Usage: compile_compare.py [--sizes 250,500,1000,2000] [--csv FILE] [--rideq PATH]
"""
import argparse
import os
import re
import subprocess
import sys
import tempfile
import time

HERE = os.path.dirname(os.path.abspath(__file__))
ROOT = os.path.dirname(HERE)
sys.path.insert(0, HERE)
from compare_frf import run_measured, bench_env, threads  # noqa: E402


def worker(n, out):
    import numpy as np
    import scipy.linalg
    t0, c0 = time.perf_counter(), time.process_time()
    i = np.arange(1, n + 1)
    m = 1.0 + (i % 7) * 0.1
    k = 1e4 * (1 + i % 3)
    c = np.full(n, 10.0)
    K, C = np.zeros((n, n)), np.zeros((n, n))
    for e in range(n):  # element e joins node e-1 (the base for e = 0) and node e
        K[e, e] += k[e]
        C[e, e] += c[e]
        if e:
            K[e - 1, e - 1] += k[e]
            C[e - 1, e - 1] += c[e]
            K[e - 1, e] -= k[e]
            K[e, e - 1] -= k[e]
            C[e - 1, e] -= c[e]
            C[e, e - 1] -= c[e]
    A = np.zeros((2 * n, 2 * n))
    A[:n, n:] = np.eye(n)
    A[n:, :n] = -K / m[:, None]
    A[n:, n:] = -C / m[:, None]
    t1 = time.perf_counter()
    lam = scipy.linalg.eigvals(A, overwrite_a=True, check_finite=False)
    t2, c2 = time.perf_counter(), time.process_time()
    f = np.sort(np.abs(lam[lam.imag > 0]) / (2 * np.pi))
    np.save(out, f)
    print("%.6f %.6f %.6f" % (t1 - t0, t2 - t1, c2 - c0))


def main():
    ap = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    ap.add_argument("--sizes", default="250,500,1000,2000")
    ap.add_argument("--csv", default=os.path.join(HERE, "results", "compile_compare.csv"))
    ap.add_argument("--rideq", default=os.environ.get("RIDEQ") or os.path.join(ROOT, os.environ.get("BUILD", "build"), "rideq"))
    ap.add_argument("--worker", nargs=2)
    o = ap.parse_args()
    if o.worker:
        worker(int(o.worker[0]), o.worker[1])
        return 0
    import numpy as np
    rows = []
    print("compile_compare: chain networks, %d BLAS threads; wall s (CPU s), peak RSS MiB" % threads())
    print("%6s %22s %22s %8s %10s %9s" % ("N", "rideq compile", "numpy+scipy eig", "ratio", "max_rdiff", "load"))
    with tempfile.TemporaryDirectory() as T:
        for n in [int(x) for x in o.sizes.split(",") if x]:
            net = os.path.join(T, "chain.yaml")
            with open(net, "w") as fh:
                subprocess.run([sys.executable, os.path.join(HERE, "gen_network.py"), "chain", str(n)], stdout=fh, check=True)
            txt = os.path.join(T, "rq.txt")
            load = os.getloadavg()[0]
            wr, rr, rc, cr = run_measured([o.rideq, "compile", net, "--limit", "dofs=%d" % (n + 16)], stdout=txt)
            fr = []
            with open(txt) as fh:
                for line in fh:
                    mm = re.match(r"\s+\d+\s+(\S+)\s+(\S+)\s*$", line)
                    if mm:
                        fr.append(float(mm.group(1)))
            out = os.path.join(T, "np.npy")
            res = os.path.join(T, "np.txt")
            wp, rp, rcp, cp = run_measured([sys.executable, os.path.abspath(__file__), "--worker", str(n), out], stdout=res)
            with open(res) as fh:
                t_asm, t_eig, c_in = (float(x) for x in fh.read().split())
            fn = np.load(out)
            fr = np.sort(np.array(fr))
            rd = float(np.max(np.abs(fr - fn) / fn)) if len(fr) == len(fn) and rc == 0 else float("nan")
            row = dict(n=n, rideq_wall_s=wr, rideq_cpu_s=cr, rideq_rss_mib=rr, rideq_status=rc,
                       numpy_wall_s=wp, numpy_cpu_s=cp, numpy_rss_mib=rp, numpy_assembly_s=t_asm,
                       numpy_eig_s=t_eig, ratio_numpy_over_rideq=wp / wr, max_rel_diff_modes=rd,
                       loadavg_1min=load)
            rows.append(row)
            print("%6d %8.3f (%6.3f) %6.0f %8.3f (%6.3f) %6.0f %8.3g %10.2e %9.2f" % (
                n, wr, cr, rr, wp, cp, rp, wp / wr, rd, load))
            sys.stdout.flush()
    cols = list(rows[0].keys()) if rows else []
    os.makedirs(os.path.dirname(o.csv), exist_ok=True)
    with open(o.csv, "w") as fh:
        fh.write(",".join(cols) + "\n")
        for r in rows:
            fh.write(",".join(("%.4g" % r[c]) if isinstance(r[c], float) else str(r[c]) for c in cols) + "\n")
    print("wrote %s" % os.path.relpath(o.csv, ROOT))
    return 0


if __name__ == "__main__":
    sys.exit(main())
