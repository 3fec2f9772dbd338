#!/usr/bin/python3
"""compare_frf.py - plant frequency response: rideq vs Octave vs NumPy/SciPy.

All inputs to all outputs of the plants of bench/gen_plant.py (12 inputs,
40 outputs) at log-spaced frequencies 1-50 Hz, by four tools in one run on
the same machine, each in its own process with the same BLAS (Debian's
OpenBLAS through libblas.so.3) and the same thread count (OMP_NUM_THREADS =
OPENBLAS_NUM_THREADS = the number of cores, which is also what rideq uses):

  rideq        `rideq frf PLANT.yaml --drive all --freq ... --json`: the
               whole process (read the MAT-file, plan, evaluate, print JSON)
  octave       Octave control `freqresp(ss(A, B, C, 0), w)` (prescale, then
               a dense solve per frequency), time inside Octave
  numpy        NumPy direct solve per frequency, np.linalg.solve(jwI - A, B)
  scipy-hess   SciPy Hessenberg variant: scipy.linalg.hessenberg once, then
               solve_banded((1, n-1), ...) per frequency (LAPACK zgbsv on the
               Hessenberg form: O(n^2) per frequency and right-hand side)
  scipy-eig    SciPy eigen-decomposition (modal) path: scipy.linalg.eig(A)
               and V^-1 B once (LAPACK dgeev, zgesv), then
               (C V) diag(1/(jw - lambda)) (V^-1 B) per frequency
  rideq-eig    rideq's own modal form forced (RQ_FRF_PATH=eigenvectors: the
               eigenvectors of the balanced A and their condition estimate,
               then O(p n m) per frequency); the whole process, like rideq

Times are medians of --runs runs (rideq: separate processes; the others:
repeats inside one process, so their start-up and file reading are not
counted - which favours them).  Above --direct-max states the other three
(octave, numpy, scipy-hess) are timed on an evenly spread sample of the
frequencies and scaled to all of them: their one-time work (Octave's
prescale, SciPy's Hessenberg reduction and band set-up) once, plus the
sampled solves times (frequencies / sample); each frequency costs the same
in these methods, so the scaling is exact up to timing noise.  Peak memory is each process's peak resident set
(wait4).  Errors: per frequency max|G - G_ref| / max|G_ref| over the 40x12
matrix, G_ref the NumPy direct solve, the largest over the frequencies it
was computed at (relerr_vs_scipy_hess: the same against the SciPy
Hessenberg variant).  The floor (bench_frf.c's definition): LAPACK dgehrd on A
plus nw n^2 m complex multiply-adds at the zgemm rate of an in-cache
400x400 product, both measured here with the same threads (the best of
--runs reductions, the best of three zgemm timings); the bandwidth bound
(the reduction plus nw reads of n^2/2 doubles) is printed beside it.

Usage: compare_frf.py [--sizes 200,1000,2000,4000] [--runs 3] [--freqs 200]
         [--direct-max 1000] [--sample 2000=20,4000=8] [--smoke] [--csv FILE]
Exit 1 if a tool failed or an error exceeds 1e-9; Octave missing is a skip.
"""
import argparse
import json
import os
import shutil
import statistics
import subprocess
import sys
import time

HERE = os.path.dirname(os.path.abspath(__file__))
ROOT = os.path.dirname(HERE)
PY = "/usr/bin/python3"
TOL = 1e-9


# ---- shared helpers (workflow.py and scale_overall.py import these) ----

def threads():
    return int(os.environ.get("BENCH_THREADS", os.cpu_count() or 1))


def bench_env():
    env = dict(os.environ)
    t = str(threads())
    env["OMP_NUM_THREADS"] = env["OPENBLAS_NUM_THREADS"] = t
    return env


def run_measured(cmd, stdout=None, cwd=None, env=None):
    """Run cmd; return (wall seconds, peak RSS in MiB, exit status, CPU
    seconds).  CPU / wall against the thread count shows how much of the
    machine the process got (other load on a shared machine)."""
    out = open(stdout, "wb") if stdout else subprocess.DEVNULL
    t0 = time.perf_counter()
    p = subprocess.Popen(cmd, stdout=out, stderr=subprocess.PIPE, cwd=cwd, env=env or bench_env())
    err = p.stderr.read()
    _, status, ru = os.wait4(p.pid, 0)
    wall = time.perf_counter() - t0
    p.returncode = os.waitstatus_to_exitcode(status)
    p.stderr.close()
    if stdout:
        out.close()
    if p.returncode != 0:
        sys.stderr.write("%s: exit %d\n%s" % (" ".join(cmd[:3]), p.returncode, err.decode(errors="replace")))
    return wall, ru.ru_maxrss / 1024.0, p.returncode, ru.ru_utime + ru.ru_stime


def octave_cmd():
    """The Octave command line, or None when Octave or its control package is
    missing (or BENCH_NO_OCTAVE is set: to try the harness without it)."""
    exe = shutil.which("octave-cli") or shutil.which("octave")
    if not exe or os.environ.get("BENCH_NO_OCTAVE"):
        return None
    r = subprocess.run([exe, "--no-gui", "--norc", "--quiet", "--eval", "pkg load control"],
                       stdout=subprocess.DEVNULL, stderr=subprocess.DEVNULL)
    return [exe, "--no-gui", "--norc", "--quiet"] if r.returncode == 0 else None


def ensure_plant(work, n, seats=10, inputs=0, name=None, mtx=True, seed=1):
    """The YAML path of a generated plant, regenerated when missing or stale."""
    name = name or "plant-n%d%s" % (n, "-in%d" % inputs if inputs else "")
    out = os.path.join(work, "plants")
    yml = os.path.join(out, name + ".yaml")
    gen = os.path.join(HERE, "gen_plant.py")
    if not os.path.exists(yml) or os.path.getmtime(yml) < os.path.getmtime(gen):
        cmd = [PY, gen, "--n", str(n), "--seed", str(seed), "--seats", str(seats), "--out", out, "--name", name]
        if inputs:
            cmd += ["--inputs", str(inputs)]
        if not mtx:
            cmd.append("--no-mtx")
        subprocess.run(cmd, check=True, stdout=subprocess.DEVNULL)
    return yml


def machine():
    cpu = "unknown"
    try:
        with open("/proc/cpuinfo") as fh:
            for line in fh:
                if line.startswith("model name"):
                    cpu = line.split(":", 1)[1].strip()
                    break
    except OSError:
        pass
    mem = 0
    try:
        with open("/proc/meminfo") as fh:
            mem = int(fh.readline().split()[1]) // 1024
    except OSError:
        pass
    return "%s, %d cores, %d MiB" % (cpu, os.cpu_count() or 0, mem)


def median(xs):
    return statistics.median(xs) if xs else float("nan")


# ---- workers (run in their own process) ----

def relerr(G, R):
    """Per frequency max|G - R| / max|R|; the largest over frequencies."""
    import numpy as np
    return float(max(np.abs(G[k] - R[k]).max() / np.abs(R[k]).max() for k in range(len(R))))


def load_plant(mat):
    import scipy.io
    d = scipy.io.loadmat(mat)
    return d["A"], d["B"], d["C"]


def worker_numpy(mat, w, idx, runs):
    import numpy as np
    A, B, C = load_plant(mat)
    n = A.shape[0]
    times, cpu = [], []
    for _ in range(runs):
        G = np.empty((len(idx), C.shape[0], B.shape[1]), complex)
        t0, c0 = time.perf_counter(), time.process_time()
        for r, k in enumerate(idx):
            M = -A.astype(complex)
            M[np.diag_indices(n)] += 1j * w[k]
            G[r] = C @ np.linalg.solve(M, B)
        times.append(time.perf_counter() - t0)
        cpu.append(time.process_time() - c0)
    return G, {"times": times, "cpu": cpu}


def worker_scipy_eig(mat, w, idx, runs):
    """The eigen-decomposition path: A = V diag(lambda) V^-1 once, then
    G = (C V) diag(1 / (jw - lambda)) (V^-1 B) per frequency."""
    import numpy as np
    import scipy.linalg
    A, B, C = load_plant(mat)
    times, t_eig, cpu = [], [], []
    for _ in range(runs):
        G = np.empty((len(idx), C.shape[0], B.shape[1]), complex)
        t0, c0 = time.perf_counter(), time.process_time()
        lam, V = scipy.linalg.eig(A, check_finite=False)
        Y = scipy.linalg.solve(V, B.astype(complex), check_finite=False)
        CV = C @ V
        t1 = time.perf_counter()
        for r, k in enumerate(idx):
            G[r] = CV @ (Y / (1j * w[k] - lam)[:, None])
        times.append(time.perf_counter() - t0)
        t_eig.append(t1 - t0)
        cpu.append(time.process_time() - c0)
    return G, {"times": times, "hess": t_eig, "cpu": cpu}


def worker_scipy(mat, w, idx, runs):
    import numpy as np
    import scipy.linalg
    A, B, C = load_plant(mat)
    n = A.shape[0]
    u = n - 1
    times, t_hess, cpu = [], [], []
    for _ in range(runs):
        G = np.empty((len(idx), C.shape[0], B.shape[1]), complex)
        t0, c0 = time.perf_counter(), time.process_time()
        H, Q = scipy.linalg.hessenberg(A, calc_q=True)
        Bt, Ct = Q.T @ B, C @ Q
        # band storage of -H for solve_banded((1, n-1)): ab[u + i - j, j] = M[i, j]
        ab0 = np.zeros((n + 1, n))
        j = np.arange(n)
        for d in range(-1, n):          # diagonal i - j = -d ... kept as rows
            i = j[: n - d] if d >= 0 else j[1:]
            jj = i + d
            ab0[u - d, jj] = -H[i, jj]
        t1 = time.perf_counter()
        for r, k in enumerate(idx):
            ab = ab0.astype(complex)
            ab[u] += 1j * w[k]
            G[r] = Ct @ scipy.linalg.solve_banded((1, u), ab, Bt, overwrite_ab=True, check_finite=False)
        t2 = time.perf_counter()
        times.append(t2 - t0)
        t_hess.append(t1 - t0)
        cpu.append(time.process_time() - c0)
    return G, {"times": times, "hess": t_hess, "cpu": cpu}


def worker_floor(mat, w, idx, runs):
    """dgehrd on A, the zgemm rate (complex MAC/s) and a copy bandwidth."""
    import numpy as np
    import scipy.linalg.lapack as lp
    A, B, C = load_plant(mat)
    n, m = A.shape[0], B.shape[1]
    th = []
    for _ in range(max(runs, 1)):
        a = np.asfortranarray(A.copy())
        # the optimal workspace: with the wrapper's default (n) LAPACK falls
        # back to the unblocked dgehd2, 2-3x slower at n = 2000
        lwork = int(lp.dgehrd_lwork(n)[0])
        t0 = time.perf_counter()
        h, tau, info = lp.dgehrd(a, lwork=lwork, overwrite_a=1)
        th.append(time.perf_counter() - t0)
        if info != 0:
            raise SystemExit("dgehrd info %d" % info)
    s = 400
    rng = np.random.default_rng(1)
    x = rng.standard_normal((s, s)) + 1j * rng.standard_normal((s, s))
    y = rng.standard_normal((s, s)) + 1j * rng.standard_normal((s, s))
    x @ y
    best = 0.0
    for _ in range(3):
        reps, t0 = 0, time.perf_counter()
        while True:
            x @ y
            reps += 1
            t = time.perf_counter() - t0
            if t >= 0.2:
                break
        best = max(best, reps * s ** 3 / t)
    big = np.ones(32 * 1024 * 1024)     # 256 MiB
    dst = np.empty_like(big)
    bw = 0.0
    for _ in range(3):
        t0 = time.perf_counter()
        np.copyto(dst, big)
        bw = max(bw, 2 * big.nbytes / (time.perf_counter() - t0))
    nw = len(w)
    macs = nw * n * n * m
    # a floor: the best of the reductions (on a shared machine the median
    # carries other processes' load)
    return None, {"hess": th, "zgemm_cmac_per_s": best, "copy_bytes_per_s": bw,
                  "floor_s": min(th) + macs / best,
                  "bandwidth_s": min(th) + nw * (n * n / 2) * 8 / bw}


def worker_main(argv):
    import numpy as np
    kind, mat, freq, out, runs = argv[:5]
    idx = [int(x) for x in argv[5].split(",")]
    f = np.loadtxt(freq, ndmin=1)
    w = 2 * np.pi * f
    fn = {"numpy": worker_numpy, "scipy-hess": worker_scipy, "scipy-eig": worker_scipy_eig,
          "floor": worker_floor}[kind]
    G, info = fn(mat, w, idx, int(runs))
    if G is not None:
        np.save(out + ".npy", G)
    with open(out + ".json", "w") as fh:
        json.dump(info, fh)
    return 0


# ---- the driver ----

def read_rideq_json(path, inputs, outputs, nw):
    import numpy as np
    with open(path) as fh:
        d = json.load(fh)
    G = np.zeros((nw, len(outputs), len(inputs)), complex)
    oi = {o: i for i, o in enumerate(outputs)}
    ii = {c: j for j, c in enumerate(inputs)}
    for r in d["responses"]:
        G[:, oi[r["output"]], ii[r["drive"]]] = np.array(r["re"]) + 1j * np.array(r["im"])
    return G


def plant_channels(mat):
    import scipy.io
    d = scipy.io.loadmat(mat)
    names = lambda a: [str(x[0]) if hasattr(x, "__len__") else str(x) for x in a.ravel()]
    return names(d["inputs"]), names(d["outputs"])


def main():
    ap = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    ap.add_argument("--sizes", default="200,1000,2000,4000")
    ap.add_argument("--runs", type=int, default=3)
    ap.add_argument("--freqs", type=int, default=200)
    ap.add_argument("--direct-max", type=int, default=1000,
                    help="above this n, time the dense methods on a sample of frequencies")
    ap.add_argument("--sample", default="2000=20,4000=8",
                    help="frequencies in that sample: N=K pairs, the pair of the largest N <= n applies")
    ap.add_argument("--smoke", action="store_true", help="n=50, 5 frequencies, 1 run")
    ap.add_argument("--rideq", default=os.environ.get("RIDEQ") or os.path.join(ROOT, os.environ.get("BUILD", "build"), "rideq"))
    ap.add_argument("--work", default=os.path.join(ROOT, os.environ.get("BUILD", "build"), "bench"))
    ap.add_argument("--csv", default=os.path.join(HERE, "results", "compare_frf.csv"))
    o = ap.parse_args()
    if o.smoke:
        o.sizes, o.freqs, o.runs = "50", 5, 1
    import numpy as np
    sizes = [int(x) for x in o.sizes.split(",") if x]
    nw = o.freqs
    f = np.logspace(0.0, np.log10(50.0), nw)
    work = os.path.join(o.work, "frf")
    os.makedirs(work, exist_ok=True)
    freq_file = os.path.join(work, "freq-%d.txt" % nw)
    np.savetxt(freq_file, f, fmt="%.17g")
    flist = ",".join("%.17g" % x for x in f)
    oct_cmd = octave_cmd()
    T = threads()
    print("compare_frf: %s; OMP_NUM_THREADS=OPENBLAS_NUM_THREADS=%d, rideq %d threads; "
          "12 inputs, 40 outputs, %d frequencies 1-50 Hz, median of %d runs%s"
          % (machine(), T, os.cpu_count() or 1, nw, o.runs, "" if oct_cmd else "; Octave not installed: skipped"))
    rows, failed = [], False
    hdr = "%6s %-11s %6s %10s %10s %10s %9s %10s %9s %8s" % (
        "n", "tool", "freqs", "median_s", "min_s", "process_s", "rss_MiB", "max_relerr", "x_rideq", "cpu_s")
    print(hdr)
    for n in sizes:
        yml = ensure_plant(o.work, n, inputs=12, mtx=not o.smoke)
        mat = yml[:-5] + ".mat"
        inputs, outputs = plant_channels(mat)
        ks = [(int(a), int(b)) for a, b in (x.split("=") for x in o.sample.split(",") if x)]
        k = ([b for a, b in sorted(ks) if a <= n] or [min(b for a, b in ks)])[-1]
        sampled = n > o.direct_max and 2 <= k < nw
        idx_all = list(range(nw))
        idx_d = sorted(set(round(i * (nw - 1) / (k - 1)) for i in range(k))) if sampled else idx_all
        res = {}
        load = os.getloadavg()[0]
        # rideq: the whole process, runs times
        for kind, path in (("rideq", None), ("rideq-eig", "eigenvectors")):
            jout = os.path.join(work, "%s-n%d.json" % (kind, n))
            walls, rss, cpu, cpus = [], 0.0, 0.0, []
            env = bench_env()
            if path:
                env["RQ_FRF_PATH"] = path
            for _ in range(o.runs):
                wt, r, rc, c = run_measured([o.rideq, "frf", yml, "--drive", "all", "--freq", flist, "--json"],
                                            stdout=jout, env=env)
                if rc:
                    failed = True
                    break
                walls.append(wt)
                rss = max(rss, r)
                cpu += c
                cpus.append(c)
            if walls:
                with open(jout) as fh:
                    method = json.load(fh).get("method", "")
                res[kind] = dict(G=read_rideq_json(jout, inputs, outputs, nw), idx=idx_all, times=walls,
                                 process=sum(walls), rss=rss, freqs=nw, cpu=cpu, cpus=cpus, method=method)
        # python workers
        for kind, idx in (("numpy", idx_d), ("scipy-hess", idx_d), ("scipy-eig", idx_all), ("floor", idx_all)):
            out = os.path.join(work, "%s-n%d" % (kind, n))
            wt, r, rc, c = run_measured([PY, os.path.abspath(__file__), "--worker", kind, mat, freq_file, out,
                                      str(o.runs), ",".join(map(str, idx))])
            if rc:
                failed = True
                continue
            with open(out + ".json") as fh:
                info = json.load(fh)
            G = np.load(out + ".npy") if kind != "floor" else None
            res[kind] = dict(G=G, idx=idx, info=info, times=info.get("times", []), process=wt, rss=r,
                             freqs=len(idx), cpu=c, cpus=info.get("cpu", []))
        # octave
        if oct_cmd:
            out = os.path.join(work, "octave-n%d.mat" % n)
            wt, r, rc, c = run_measured(oct_cmd + [os.path.join(HERE, "compare_frf.m"), mat, freq_file, out,
                                                str(o.runs), ",".join(str(k + 1) for k in idx_d)])
            if rc:
                failed = True
            else:
                import scipy.io
                d = scipy.io.loadmat(out)
                H = d["H"]                      # p x m x k
                res["octave"] = dict(G=np.moveaxis(H.reshape(H.shape[0], H.shape[1], -1), 2, 0), idx=idx_d,
                                     times=list(np.ravel(d["times"])), process=wt, rss=r, freqs=len(idx_d), cpu=c,
                                     prescale=list(np.ravel(d["prescale"])))
        # scale sampled times to all frequencies
        for kind in ("numpy", "octave", "scipy-hess"):
            if kind in res and res[kind]["freqs"] < nw:
                e = res[kind]
                pre = e.get("prescale") or e["info"].get("hess") or [0.0] * len(e["times"])
                if e.get("cpus"):  # the one-time part's CPU share taken as its wall share
                    e["cpus"] = [c * (p + (t - p) * nw / e["freqs"]) / t
                                 for c, t, p in zip(e["cpus"], e["times"], pre)]
                e["times"] = [p + (t - p) * nw / e["freqs"] for t, p in zip(e["times"], pre)]
        ref = res.get("numpy")
        t_rq = median(res["rideq"]["times"]) if "rideq" in res else float("nan")

        def compare(e, r):
            """relerr of e against r over the frequencies both computed."""
            if r is None:
                return float("nan")
            pos = {k: i for i, k in enumerate(e["idx"])}
            G = np.array([e["G"][pos[k]] for k in r["idx"] if k in pos])
            R = np.array([r["G"][i] for i, k in enumerate(r["idx"]) if k in pos])
            return relerr(G, R)
        for kind in ("rideq", "rideq-eig", "octave", "numpy", "scipy-hess", "scipy-eig"):
            if kind not in res:
                continue
            e = res[kind]
            err = compare(e, ref)
            if kind != "numpy" and not err <= TOL:
                failed = True
            err_h = compare(e, res.get("scipy-hess"))
            tm = median(e["times"])
            row = dict(n=n, tool=kind, threads=T, freqs=nw, freqs_timed=e["freqs"], runs=len(e["times"]),
                       median_s=tm, min_s=min(e["times"]), max_s=max(e["times"]), process_s=e["process"],
                       peak_rss_mib=e["rss"], cpu_per_wall=e["cpu"] / e["process"], max_relerr=err,
                       relerr_vs_scipy_hess=err_h,
                       cpu_s=median(e["cpus"]) if e.get("cpus") else float("nan"),
                       method=e.get("method", ""),
                       relerr_vs_rideq=compare(e, res.get("rideq")) if kind != "rideq" else float("nan"),
                       ratio_to_rideq=tm / t_rq, loadavg_1min=os.getloadavg()[0])
            rows.append(row)
            print("%6d %-11s %6d %10.4g %10.4g %10.4g %9.1f %10.2e %9.2f %8.4g" % (
                n, kind, e["freqs"], tm, row["min_s"], e["process"], e["rss"], err, row["ratio_to_rideq"],
                row["cpu_s"]))
        if "floor" in res:
            fi = res["floor"]["info"]
            rows.append(dict(n=n, tool="floor", threads=T, freqs=nw, freqs_timed=nw, runs=len(fi["hess"]), loadavg_1min=load,
                             median_s=fi["floor_s"], min_s=fi["floor_s"], max_s=fi["floor_s"], process_s=0,
                             peak_rss_mib=0, max_relerr=float("nan"), ratio_to_rideq=fi["floor_s"] / t_rq))
            print("%6d %-11s dgehrd %.3g s + %d n^2 m cMAC at zgemm %.3g G/s = %.4g s (rideq %.2fx); "
                  "bandwidth bound %.4g s (copy %.3g GB/s)" % (
                      n, "floor", min(fi["hess"]), nw, fi["zgemm_cmac_per_s"] * 1e-9, fi["floor_s"],
                      t_rq / fi["floor_s"], fi["bandwidth_s"], fi["copy_bytes_per_s"] * 1e-9))
            rows[-1]["hess_s"] = min(fi["hess"])
            rows[-1]["zgemm_gcmac_s"] = fi["zgemm_cmac_per_s"] * 1e-9
            rows[-1]["bandwidth_s"] = fi["bandwidth_s"]
            rows[-1]["copy_gb_s"] = fi["copy_bytes_per_s"] * 1e-9
            rows[-1]["rideq_over_floor"] = t_rq / fi["floor_s"]
            if "scipy-eig" in res:
                se = res["scipy-eig"]
                print("%6d %-11s rideq / scipy-eig compute %.3g (CPU %.3g); rideq-eig / scipy-eig %.3g; "
                      "rideq / floor %.3g" % (
                          n, "ratios", t_rq / median(se["times"]),
                          median(res["rideq"]["cpus"]) / median(se["cpus"]) if se.get("cpus") else float("nan"),
                          median(res["rideq-eig"]["times"]) / median(se["times"]) if "rideq-eig" in res else float("nan"),
                          t_rq / fi["floor_s"]))
        sys.stdout.flush()
    cols = ["n", "tool", "threads", "freqs", "freqs_timed", "runs", "median_s", "min_s", "max_s", "process_s",
            "peak_rss_mib", "cpu_per_wall", "cpu_s", "max_relerr", "relerr_vs_scipy_hess", "relerr_vs_rideq",
            "method", "ratio_to_rideq", "hess_s", "zgemm_gcmac_s", "bandwidth_s", "copy_gb_s", "rideq_over_floor", "loadavg_1min"]
    os.makedirs(os.path.dirname(o.csv), exist_ok=True)
    with open(o.csv + ".tmp", "w") as fh:
        fh.write(",".join(cols) + "\n")
        for r in rows:
            fh.write(",".join(fmt(r.get(c, "")) for c in cols) + "\n")
    os.replace(o.csv + ".tmp", o.csv)
    print("wrote %s" % os.path.relpath(o.csv, ROOT))
    if failed:
        print("compare_frf: FAILED (a tool failed or an error above %g)" % TOL)
    return 1 if failed else 0


def fmt(v):
    if isinstance(v, float):
        return "%.4g" % v
    return str(v)


if __name__ == "__main__":
    if len(sys.argv) > 1 and sys.argv[1] == "--worker":
        sys.exit(worker_main(sys.argv[2:]))
    sys.exit(main())
