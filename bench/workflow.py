#!/usr/bin/python3
"""workflow.py - the paper's workflow on a big plant: rideq vs conventional Octave.

The example study's devices and seats (examples/helicopter/study.yaml: its
loads, its seat map of 2 crew + 8 passengers, and its four configurations
baseline, msa, mva, msa+mva) attached to a generated n-state plant
(bench/gen_plant.py, default n = 2000, seed 1) that carries exactly the
channels the study uses: 21 inputs (hub.x/y/z, the eight strut ends, every
seat floor's z) and 40 outputs (hub.x/y, strut ends, every seat floor's
x, y, z).  The job: all configurations x all 2^8 = 256 seating
distributions, every seat rated, the performance index (paper Eq. 16) of
each distribution, and the overall rating (PI min/max/mean/std per
passenger count).

  rideq    `rideq run STUDY --overall --no-report -o DIR`: the whole
           process (parse, read the plant, plant FRF at the harmonic, every
           configuration and occupancy, results files), median of --runs
           runs; the headline ratio, being the same computation
  rideq-report  the same without --no-report, as a user runs it: also
           report.html and its SVG figures (frequency-response sweeps of
           every seat), work the Octave path does not do
  octave   bench/workflow.m: for every case, connect() the plant and the
           blocks of `rideq compile -o` state-space models of the devices
           and seats, freqresp() at the harmonic, rate, PI; the time of that
           loop only (loading the plant and building the blocks excluded)

The conventional path costs about a second per case at n = 2000, so by
default (--octave-np 0,1,7,8) Octave evaluates only the seating
distributions with 0, 1, 7 or 8 passengers: 18 of the 256 per
configuration, 72 cases, whole passenger-count classes (so their PI
min/max/mean can be checked) and symmetric about 4 passengers (the same
mean number of seated occupants, hence of connected blocks and states, as
the full enumeration).  Its time for all 1024 cases is extrapolated as
per-case time x 1024 and reported as such (column octave_cases_timed);
--octave-np all runs the whole enumeration.

Agreement: for every passenger count Octave evaluated, the PI min, max and
mean of its distributions against rideq's overall.csv (largest relative
difference printed; the script fails above 1e-6).  Writes
bench/results/workflow.csv.

Usage: workflow.py [--n 2000] [--runs 3] [--passengers K] [--octave-np LIST|all] [--smoke]
  --smoke: n = 50, the crew and 2 passengers (16 cases), 1 run, every
  distribution.  Octave missing is a skip.
"""
import argparse
import csv
import math
import os
import re
import subprocess
import sys

sys.dont_write_bytecode = True  # no bench/__pycache__ in the source tree
sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
from compare_frf import (HERE, ROOT, bench_env, ensure_plant, machine, median, octave_cmd, run_measured,
                         threads)

EX = os.path.join(ROOT, "examples", "helicopter")
TOL = 1e-6


def yaml_load(path):
    import yaml
    with open(path) as fh:
        return yaml.safe_load(fh)


def evaluate(expr, params):
    """A rideq expression (docs/format.md) over numbers: + - * / ^, pi, g, sqrt."""
    if isinstance(expr, (int, float)):
        return float(expr)
    env = {"pi": math.pi, "g": 9.80665, "sqrt": math.sqrt, "sin": math.sin, "cos": math.cos,
           "__builtins__": {}}
    env.update(params)
    return float(eval(str(expr).replace("^", "**"), env))


def params_of(doc):
    out = {}
    for k, v in (doc.get("params") or {}).items():
        out[k] = evaluate(v, out)
    return out


def rel(path, start):
    return os.path.relpath(path, start)


def rewrite_paths(text, src_dir, wdir, plant_yaml=None, seatmap=None):
    """Paths of plant/loads/seatmap/use: keys made relative to wdir."""
    def fix(m):
        key, val = m.group(1), m.group(2)
        if key == "plant" and plant_yaml:
            return "%s: %s" % (key, rel(plant_yaml, wdir))
        if key == "seatmap" and seatmap:
            return "%s: %s" % (key, rel(seatmap, wdir))
        return "%s: %s" % (key, rel(os.path.normpath(os.path.join(src_dir, val)), wdir))
    return re.sub(r"\b(plant|loads|seatmap|use):\s*([^\s,}]+)", fix, text)


def write_study(wdir, plant_yaml, passengers=None):
    """examples/helicopter/study.yaml with its plant replaced, paths rewritten,
    on the series seat map (seats-series.yaml: the paper seat with the
    Wan-Schimmels occupant on its surface, the wiring workflow.m models);
    with passengers = K, of the crew and the first K passengers only."""
    with open(os.path.join(EX, "seats-series.yaml")) as fh:
        lines = fh.read().splitlines(True)
    keep, seen = [], 0
    for line in lines:
        if "role: passenger" in line:
            seen += 1
            if passengers is not None and seen > passengers:
                continue
        keep.append(line)
    seatmap = os.path.join(wdir, "seats.yaml")
    with open(seatmap, "w") as fh:
        fh.write(rewrite_paths("".join(keep), EX, wdir))
    with open(os.path.join(EX, "study.yaml")) as fh:
        text = rewrite_paths(fh.read(), EX, wdir, plant_yaml, seatmap)
    text = text.replace("name: example-helicopter", "name: bench-workflow", 1)
    path = os.path.join(wdir, "study.yaml")
    with open(path, "w") as fh:
        fh.write(text)
    return path


def empty_seat(wdir, seat_yaml):
    """The seat network with nobody on it: its surface a free (internal) node."""
    with open(seat_yaml) as fh:
        text = fh.read()
    text = text.replace("ports: [floor, surface]", "ports: [floor]", 1)
    text = text.replace("nodes:\n", "nodes:\n  surface: {}\n", 1)
    text = re.sub(r"name: (\S+)", r"name: \1-empty", text, count=1)
    path = os.path.join(wdir, "seat-empty.yaml")
    with open(path, "w") as fh:
        fh.write(text)
    return path


def octave_str(s):
    return '"%s"' % s.replace('"', '""')


def cellstr(xs):
    return "{" + ", ".join(octave_str(x) for x in xs) + "}"


def setup(wdir, rideq, plant_mat, study_yaml):
    """Compile the networks and write SETUP.m for workflow.m."""
    study = yaml_load(study_yaml)
    sdir = os.path.dirname(study_yaml)
    seatmap = yaml_load(os.path.join(sdir, study["seatmap"]))
    loads = yaml_load(os.path.join(sdir, study["loads"]))
    smdir = os.path.dirname(os.path.normpath(os.path.join(sdir, study["seatmap"])))
    seat_use = os.path.normpath(os.path.join(smdir, seatmap["seat"]["use"]))
    occ_use = os.path.normpath(os.path.join(smdir, seatmap["occupant"]["use"]))
    if (os.path.basename(seat_use), os.path.basename(occ_use)) != ("paper-seat.yaml", "wan-schimmels-1995.yaml"):
        raise SystemExit("workflow: this script knows the paper seat + Wan-Schimmels occupant only")
    nets = {"seat_empty": empty_seat(wdir, seat_use),
            "seat_occupied": os.path.join(ROOT, "examples", "seats", "paper-seat-occupied.yaml")}
    configs, order = {}, list(study["configurations"])

    def devices_of(name, seen=()):
        c = study["configurations"][name] or {}
        if "compose" in c:
            return [d for part in c["compose"] for d in devices_of(part, seen + (name,))]
        return c.get("devices", []) or []
    for name in order:
        devs = []
        for d in devices_of(name):
            use = os.path.normpath(os.path.join(sdir, d["use"]))
            key = "net_" + re.sub(r"[^A-Za-z0-9]", "_", os.path.splitext(os.path.basename(use))[0])
            nets[key] = use
            ports, chans = [], []
            net = yaml_load(use)
            for pt in net["ports"]:
                if isinstance(pt, dict):       # 3-D port {node, dofs}: node.dof labels
                    for dof in pt["dofs"]:
                        ports.append("%s.%s" % (pt["node"], dof))
                        ch = d["attach"][pt["node"]]
                        chans.append(ch if "." in ch else "%s.%s" % (ch, dof))
                else:
                    ports.append(pt)
                    chans.append(d["attach"][pt])
            devs.append((key, ports, chans))
        configs[name] = devs
    mats = {}
    for key, path in nets.items():
        mat = os.path.join(wdir, key + ".mat")
        subprocess.run([rideq, "compile", path, "-o", mat], check=True, stdout=subprocess.DEVNULL)
        mats[key] = mat
    lp = params_of(loads)
    harm = []
    for h in loads["harmonics"]:
        ins, amp = [], []
        for ch, v in h["forces"].items():
            a, ph = (v.get("amplitude"), v.get("phase", 0)) if isinstance(v, dict) else (v, 0)
            a, ph = evaluate(a, lp), evaluate(ph, lp)
            ins.append(ch)
            amp.append(complex(a * math.cos(math.radians(ph)), a * math.sin(math.radians(ph))))
        harm.append((evaluate(h["frequency"], lp), ins, amp))
    lines = ["plant_mat = %s;" % octave_str(plant_mat),
             "net = struct(%s);" % ", ".join("%s, %s" % (octave_str(k), octave_str(v)) for k, v in mats.items()),
             "configs = struct (\"name\", {}, \"devices\", {});"]
    for i, name in enumerate(order, 1):
        devs = ", ".join("struct(\"network\", %s, \"ports\", {%s}, \"channels\", {%s})"
                         % (octave_str(k), cellstr(p), cellstr(c)) for k, p, c in configs[name])
        lines.append("configs(%d).name = %s; configs(%d).devices = {%s};" % (i, octave_str(name), i, devs))
    lines.append("seats = struct (\"name\", {}, \"floor\", {}, \"crew\", {});")
    for i, s in enumerate(seatmap["seats"], 1):
        lines.append("seats(%d).name = %s; seats(%d).floor = %s; seats(%d).crew = %d;"
                     % (i, octave_str(s["name"]), i, octave_str(s["floor"]), i, s.get("role") == "crew"))
    lines.append("harmonics = struct (\"frequency_hz\", {}, \"inputs\", {}, \"amplitude\", {});")
    for i, (fq, ins, amp) in enumerate(harm, 1):
        lines.append("harmonics(%d).frequency_hz = %.17g; harmonics(%d).inputs = %s; "
                     "harmonics(%d).amplitude = [%s];" % (
                         i, fq, i, cellstr(ins), i, ", ".join("%.17g%+.17gi" % (a.real, a.imag) for a in amp)))
    path = os.path.join(wdir, "setup.m")
    with open(path, "w") as fh:
        fh.write("% written by bench/workflow.py\n" + "\n".join(lines) + "\n")
    npass = sum(1 for s in seatmap["seats"] if s.get("role") != "crew")
    return path, len(order), npass


def read_overall(path):
    out = {}
    with open(path) as fh:
        for r in csv.DictReader(fh):
            out[(r["configuration"], int(r["n_p"]))] = (float(r["pi_min"]), float(r["pi_max"]),
                                                         float(r["pi_mean"]), int(r["distributions"]))
    return out


def main():
    ap = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    ap.add_argument("--n", type=int, default=2000)
    ap.add_argument("--runs", type=int, default=3)
    ap.add_argument("--smoke", action="store_true", help="n = 50, 2 passengers (16 cases), 1 run")
    ap.add_argument("--passengers", type=int, default=None, help="keep the first K passenger seats")
    ap.add_argument("--octave-np", default="0,1,7,8",
                    help="passenger counts Octave evaluates (comma-separated), or all")
    ap.add_argument("--rideq", default=os.environ.get("RIDEQ") or os.path.join(ROOT, os.environ.get("BUILD", "build"), "rideq"))
    ap.add_argument("--work", default=os.path.join(ROOT, os.environ.get("BUILD", "build"), "bench"))
    ap.add_argument("--csv", default=os.path.join(HERE, "results", "workflow.csv"))
    o = ap.parse_args()
    if o.smoke:
        o.n, o.runs, o.passengers, o.octave_np = 50, 1, 2, "all"
    wdir = os.path.abspath(os.path.join(o.work, "workflow-n%d" % o.n))
    os.makedirs(wdir, exist_ok=True)
    plant = os.path.abspath(ensure_plant(o.work, o.n, seats=10, name="plant-n%d-wf" % o.n, mtx=False))
    study = write_study(wdir, plant, o.passengers)
    T = threads()
    print("workflow: %s; OMP_NUM_THREADS=OPENBLAS_NUM_THREADS=%d, rideq --threads %d; plant n=%d (21 inputs, "
          "40 outputs), examples/helicopter study" % (machine(), T, T, o.n))
    # rideq: the same computation (--no-report), then the command as a user
    # runs it by default (also report.html and its figures: extra work the
    # Octave path does not do)
    rows, failed = [], False
    print("%-12s %6s %6s %10s %10s %12s %9s %11s %9s" % ("tool", "n", "cases", "median_s", "min_s", "per_case_s",
                                                         "rss_MiB", "max_reldiff", "x_rideq"))
    for tool, extra in (("rideq", ["--no-report"]), ("rideq-report", [])):
        rdir = os.path.join(wdir, tool)
        walls, rss, cpu = [], 0.0, 0.0
        load = os.getloadavg()[0]
        for _ in range(o.runs):
            wt, r, rc, c = run_measured([o.rideq, "run", study, "--overall", "--threads", str(T), "-o", rdir] + extra)
            if rc:
                print("workflow: rideq failed")
                return 1
            walls.append(wt)
            rss = max(rss, r)
            cpu += c
        overall = read_overall(os.path.join(rdir, "overall.csv"))
        ncase = sum(v[3] for v in overall.values())
        tm = median(walls)
        rows.append(dict(tool=tool, n=o.n, cases=ncase, cases_timed=ncase, extrapolated=0, threads=T,
                         runs=len(walls), median_s=tm, min_s=min(walls), max_s=max(walls), per_case_s=tm / ncase,
                         peak_rss_mib=rss, max_reldiff="", ratio_to_rideq=tm / rows[0]["median_s"] if rows else 1.0,
                         process_s=sum(walls), cpu_per_wall=cpu / sum(walls), loadavg_1min=load))
        print("%-12s %6d %6d %10.4g %10.4g %12.4g %9.1f %11s %9.2f" % (tool, o.n, ncase, tm, min(walls),
                                                                       tm / ncase, rss, "", rows[-1]["ratio_to_rideq"]))
        sys.stdout.flush()
    t_rq = rows[0]["median_s"]
    t_rq_report = rows[1]["median_s"]
    oct_cmd = octave_cmd()
    if not oct_cmd:
        print("workflow: Octave (with its control package) not installed: skipped")
    else:
        setup_m, _, npass = setup(wdir, o.rideq, plant[:-5] + ".mat", study)
        ocsv = os.path.join(wdir, "octave-pi.csv")
        oout = os.path.join(wdir, "octave.txt")
        np_arg = "" if o.octave_np == "all" else o.octave_np
        load = os.getloadavg()[0]
        wt, r, rc, c = run_measured(oct_cmd + [os.path.join(HERE, "workflow.m"), setup_m, ocsv, np_arg],
                                    stdout=oout)
        if rc:
            print("workflow: Octave failed")
            return 1
        info = {}
        with open(oout) as fh:
            for line in fh:
                k, _, v = line.partition(" ")
                info[k] = v.strip()
        loop = float(info["loop_s"])
        pis = {}
        with open(ocsv) as fh:
            for r_ in csv.DictReader(fh):
                pis.setdefault((r_["configuration"], int(r_["n_p"])), []).append(float(r_["pi"]))
        diff = 0.0
        keep = None if o.octave_np == "all" else {int(x) for x in o.octave_np.split(",") if x}
        for key, (mn, mx, mean, cnt) in overall.items():
            if keep is not None and key[1] not in keep:
                continue
            v = pis.get(key, [])
            if len(v) != cnt:
                print("workflow: %s n_p=%d: Octave has %d distributions, rideq %d" % (key[0], key[1], len(v), cnt))
                failed = True
                continue
            for a, b in ((min(v), mn), (max(v), mx), (sum(v) / len(v), mean)):
                diff = max(diff, abs(a - b) / abs(b))
        if diff > TOL:
            failed = True
        timed = int(info["cases"])
        per_case = loop / timed
        full = per_case * ncase   # measured when timed == ncase, else extrapolated
        rows.append(dict(tool="octave", n=o.n, cases=ncase, cases_timed=timed, threads=T, runs=1, median_s=full,
                         min_s=full, max_s=full, per_case_s=per_case, peak_rss_mib=r,
                         max_reldiff=diff, ratio_to_rideq=full / t_rq, ratio_to_rideq_report=full / t_rq_report,
                         process_s=wt, cpu_per_wall=c / wt, extrapolated=int(timed < ncase), loop_s=loop,
                         loadavg_1min=load))
        print("%-12s %6d %6d %10.4g %10.4g %12.4g %9.1f %11.2e %9.1f%s" % (
            "octave", o.n, ncase, full, full, per_case, r, diff, full / t_rq,
            "" if timed == ncase else "  (%d cases timed in %.4g s, extrapolated to %d)" % (timed, loop, ncase)))
    cols = ["tool", "n", "cases", "cases_timed", "extrapolated", "threads", "runs", "median_s", "min_s", "max_s",
            "per_case_s", "peak_rss_mib", "max_reldiff", "ratio_to_rideq", "ratio_to_rideq_report", "process_s", "cpu_per_wall", "loop_s",
            "loadavg_1min"]
    os.makedirs(os.path.dirname(o.csv), exist_ok=True)
    with open(o.csv + ".tmp", "w") as fh:
        fh.write(",".join(cols) + "\n")
        for r in rows:
            fh.write(",".join(("%.4g" % r[c]) if isinstance(r.get(c), float) else str(r.get(c, "")) for c in cols)
                     + "\n")
    os.replace(o.csv + ".tmp", o.csv)
    print("wrote %s" % os.path.relpath(o.csv, ROOT))
    if failed:
        print("workflow: FAILED (Octave and rideq disagree beyond %g, or a tool failed)" % TOL)
    return 1 if failed else 0


if __name__ == "__main__":
    sys.exit(main())
