#!/usr/bin/python3
"""Run rideq on every case of a tests/hostile/gen.py manifest.

usage: tests/hostile/run.py RIDEQ OUTDIR [--timeout S] [--write-timeout S]
                            [--wall-factor F] [--mem-mib N] [--no-ulimit]
                            [--jobs N] [--every K]

(--every K runs every K-th case only, for slow runners such as valgrind.)

For each case the binary runs in its own process group with (unless
--no-ulimit, which AddressSanitizer needs for its shadow memory) an address
space limit of --mem-mib MiB (default 1024).  A case fails when rideq

  - is killed by a signal (a crash, an abort from a sanitizer, SIGXCPU),
  - takes longer than --timeout seconds (default 5) of wall time, or of CPU
    time for the commands that write results (their fsync calls are the
    file system's time, bounded separately by --write-timeout, default 60);
    --wall-factor F allows F times --timeout of wall time (CPU time stays
    bounded by --timeout): sanitizer runs on a loaded machine,
  - exits with a status other than 0 or 2 (`check`), or 0, 1 or 2 (the
    commands that compute numbers: 1 is the documented "cannot produce
    trustworthy numbers"), or exits non-zero without an error message,
  - prints a NaN or an infinity on a successful run,
  - reports a sanitizer error on stderr,
  - ends otherwise than its FILE.expect says, when there is one (exit
    status on the first line, the exact stderr after it),
  - changes a previous result on a failed run (compile -o, run -o), or
    leaves a temporary file behind.

Prints a summary per category (count, exit statuses, worst time and
resident memory) and the failures; exit status 0 when none failed.
"""
import concurrent.futures
import os
import re
import resource
import shutil
import signal
import subprocess
import sys
import threading
import time

NONFINITE = re.compile(rb"(?i)(?<![A-Za-z0-9_.\"'])-?(nan|inf|infinity)(?![A-Za-z0-9_])")
SANITIZER = re.compile(rb"AddressSanitizer|LeakSanitizer|UndefinedBehaviorSanitizer|runtime error:")
PREVIOUS = b'{"previous": "a good result that a failed run must not touch"}\n'
# OpenBLAS reserves a buffer per thread at start-up: on a many-core machine
# that alone can exceed the 1 GiB address-space limit, which is meant for
# what rideq itself allocates
ENV = dict(os.environ)
ENV.setdefault("OPENBLAS_NUM_THREADS", "2")


def parse_args(argv):
    opts = {"timeout": 5.0, "write_timeout": 60.0, "wall_factor": 1.0, "mem": 1024, "ulimit": True, "jobs": 2, "every": 1}
    pos = []
    i = 1
    while i < len(argv):
        a = argv[i]
        if a == "--timeout":
            opts["timeout"] = float(argv[i + 1]); i += 1
        elif a == "--wall-factor":
            opts["wall_factor"] = float(argv[i + 1]); i += 1
        elif a == "--write-timeout":
            opts["write_timeout"] = float(argv[i + 1]); i += 1
        elif a == "--mem-mib":
            opts["mem"] = int(argv[i + 1]); i += 1
        elif a == "--no-ulimit":
            opts["ulimit"] = False
        elif a == "--jobs":
            opts["jobs"] = int(argv[i + 1]); i += 1
        elif a == "--every":
            opts["every"] = max(1, int(argv[i + 1])); i += 1
        else:
            pos.append(a)
        i += 1
    if len(pos) != 2:
        sys.stderr.write(__doc__)
        sys.exit(2)
    return pos[0], pos[1], opts


def command(rideq, case, work):
    cid, cat, cmd, path = case[:4]
    args = list(case[4:])
    if cmd == "check":
        return [rideq, "check"] + args + [path]
    if cmd == "compile":
        return [rideq, "compile", path, "--json"] + args
    if cmd == "compile-o":
        return [rideq, "compile", path, "-o", os.path.join(work, "out.json")] + args
    if cmd == "frf":
        return [rideq, "frf", path] + args + ["--json"]
    if cmd == "rate":
        return [rideq, "iso", "rate", path] + args + ["--json"]
    if cmd == "run":
        return [rideq, "run", path, "-o", os.path.join(work, "results"), "--json", "--threads", "1"] + args
    raise ValueError("unknown command " + cmd)


def previous_files(cmd, work):
    if cmd == "compile-o":
        return [os.path.join(work, "out.json")]
    if cmd == "run":
        return [os.path.join(work, "results", "results.json"), os.path.join(work, "results", "seats.csv")]
    return []


def run_case(rideq, out, case, opts):
    cid, cat, cmd, path = case[:4]
    work = os.path.join(out, "work", cid)
    shutil.rmtree(work, ignore_errors=True)
    os.makedirs(work)
    prev = previous_files(cmd, work)
    for p in prev:
        os.makedirs(os.path.dirname(p), exist_ok=True)
        with open(p, "wb") as f:
            f.write(PREVIOUS)
    argv = command(rideq, case, work)
    limit = opts["timeout"]
    writes = bool(prev)
    wall_limit = opts["write_timeout"] if writes else limit * opts["wall_factor"]

    def limits():
        os.setsid()
        resource.setrlimit(resource.RLIMIT_CORE, (0, 0))
        cpu = int(limit) + 2
        resource.setrlimit(resource.RLIMIT_CPU, (cpu, cpu))
        if opts["ulimit"]:
            b = opts["mem"] << 20
            resource.setrlimit(resource.RLIMIT_AS, (b, b))

    so = open(os.path.join(work, "stdout"), "wb")
    se = open(os.path.join(work, "stderr"), "wb")
    t0 = time.monotonic()
    p = subprocess.Popen(argv, stdin=subprocess.DEVNULL, stdout=so, stderr=se, cwd=out, preexec_fn=limits,
                         env=ENV)
    killed = []

    def kill():
        killed.append(1)
        try:
            os.killpg(p.pid, signal.SIGKILL)
        except OSError:
            pass
    timer = threading.Timer(wall_limit, kill)
    timer.start()
    _, status, ru = os.wait4(p.pid, 0)
    timer.cancel()
    p.returncode = 0  # reaped here; keep Popen from waiting again
    wall = time.monotonic() - t0
    so.close()
    se.close()
    with open(os.path.join(work, "stdout"), "rb") as f:
        stdout = f.read()
    with open(os.path.join(work, "stderr"), "rb") as f:
        stderr = f.read()
    cpu = ru.ru_utime + ru.ru_stime
    res = {"case": case, "argv": argv, "wall": wall, "cpu": cpu, "rss_kib": ru.ru_maxrss,
           "status": None, "problems": [], "stderr": stderr}
    if os.WIFSIGNALED(status):
        sig = os.WTERMSIG(status)
        res["status"] = "signal %s" % signal.Signals(sig).name
        res["problems"].append("killed after %.1f s (timeout)" % wall if killed else
                               "terminated by %s" % signal.Signals(sig).name)
    else:
        code = os.WEXITSTATUS(status)
        res["status"] = code
        allowed = (0, 2) if cmd == "check" else (0, 1, 2)
        if code not in allowed:
            res["problems"].append("exit status %d (allowed: %s)" % (code, ", ".join(map(str, allowed))))
        if code != 0 and not stderr.strip():
            res["problems"].append("exit status %d without a message on stderr" % code)
        if code == 0 and NONFINITE.search(stdout):
            m = NONFINITE.search(stdout)
            res["problems"].append("non-finite number in the output: ...%r..." %
                                   stdout[max(0, m.start() - 40):m.end() + 20])
        if code != 0:
            for pth in prev:
                try:
                    with open(pth, "rb") as f:
                        same = f.read() == PREVIOUS
                except OSError:
                    same = False
                if not same:
                    res["problems"].append("the failed run changed the previous result %s" %
                                           os.path.relpath(pth, work))
    if cpu > limit:
        res["problems"].append("%.1f s of CPU time (limit %.0f s)" % (cpu, limit))
    if not writes and wall > wall_limit and not killed:
        res["problems"].append("%.1f s (limit %.0f s)" % (wall, wall_limit))
    if SANITIZER.search(stderr):
        res["problems"].append("sanitizer report")
    try:
        with open(os.path.join(out, path + ".expect"), "rb") as f:
            want_status, _, want_err = f.read().partition(b"\n")
    except OSError:
        want_status = None
    if want_status is not None and res["status"] != int(want_status):
        res["problems"].append("exit status %s, expected %d" % (res["status"], int(want_status)))
    elif want_status is not None and stderr != want_err:
        res["problems"].append("stderr differs from %s.expect" % os.path.basename(path))
    for dirpath, _, files in os.walk(work):
        for name in files:
            if ".tmp" in name:
                res["problems"].append("temporary file left behind: %s" % name)
    if not res["problems"]:
        shutil.rmtree(work, ignore_errors=True)
    return res


def main(argv):
    rideq, out, opts = parse_args(argv)
    rideq = os.path.abspath(rideq) if os.sep in rideq else rideq
    with open(os.path.join(out, "manifest.tsv")) as f:
        cases = [tuple(line.rstrip("\n").split("\t")) for line in f if line.strip()]
    cases = cases[::opts["every"]]
    t0 = time.monotonic()
    with concurrent.futures.ThreadPoolExecutor(max_workers=opts["jobs"]) as ex:
        results = list(ex.map(lambda c: run_case(rideq, out, c, opts), cases))
    total = time.monotonic() - t0
    cats = {}
    for r in results:
        cats.setdefault(r["case"][1], []).append(r)
    failed = [r for r in results if r["problems"]]
    print("%-10s %5s  %-28s %8s %8s %9s" % ("category", "cases", "exit statuses", "max wall", "max cpu", "max RSS"))
    for cat in sorted(cats):
        rs = cats[cat]
        hist = {}
        for r in rs:
            hist[r["status"]] = hist.get(r["status"], 0) + 1
        hs = " ".join("%s:%d" % (k, v) for k, v in sorted(hist.items(), key=lambda kv: str(kv[0])))
        print("%-10s %5d  %-28s %7.2fs %7.2fs %6.0f MiB" % (cat, len(rs), hs, max(r["wall"] for r in rs),
                                                           max(r["cpu"] for r in rs),
                                                           max(r["rss_kib"] for r in rs) / 1024.0))
    worst = max(results, key=lambda r: r["cpu"])
    big = max(results, key=lambda r: r["rss_kib"])
    print("%d cases in %.0f s; slowest %s (%.2f s CPU, %.2f s wall); largest %s (%.0f MiB)" %
          (len(results), total, worst["case"][0] + " " + worst["case"][3], worst["cpu"], worst["wall"],
           big["case"][0] + " " + big["case"][3], big["rss_kib"] / 1024.0))
    for r in failed:
        print("FAIL %s [%s] %s" % (r["case"][0], r["case"][1], " ".join(r["argv"][1:])))
        for p in r["problems"]:
            print("     %s" % p)
        tail = r["stderr"][-600:].decode("utf-8", "replace").strip()
        if tail:
            print("     stderr: " + tail.replace("\n", "\n             "))
    print("%d passed, %d failed" % (len(results) - len(failed), len(failed)))
    return 1 if failed else 0


if __name__ == "__main__":
    sys.exit(main(sys.argv))
