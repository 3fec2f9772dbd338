#!/usr/bin/python3
"""scale_overall.py - the overall rating's enumeration: time vs passenger seats.

`rideq run STUDY --overall` on the example study's loads and four
configurations (baseline, msa, mva, msa+mva) with a cabin of 2 crew and N
passenger seats (the paper's seat and the Wan-Schimmels occupant, as in
examples/helicopter/seats.yaml), N = 8, 10, ... 24, every one of the
4 * 2^N seating distributions solved exactly (--no-report: the ratings
and overall.csv, not the figures).  The plant is one generated
n-state plant (bench/gen_plant.py, default n = 2000) with the channels of
26 seats, so every point uses the same plant and the curve shows the
enumeration alone.  Time: the whole process, median of --runs runs.  The
last column extrapolates the conventional Octave path (bench/workflow.m) at
its per-case time measured in bench/results/workflow.csv (when present):
per_case_s * 4 * 2^N - an estimate, not a measurement.

Usage: scale_overall.py [--seats 8,10,...,24] [--n 2000] [--runs 3] [--smoke]
  --smoke: n = 50, seats 2 and 4, 1 run.
Writes bench/results/scale_overall.csv.
"""
import argparse
import csv
import os
import sys

sys.dont_write_bytecode = True  # no bench/__pycache__ in the source tree
sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
from compare_frf import HERE, ROOT, ensure_plant, machine, median, run_measured, threads
from gen_plant import seat_names
from workflow import EX, rel, rewrite_paths


def write_seatmap(wdir, npass):
    names = seat_names(npass + 2)
    with open(os.path.join(EX, "seats.yaml")) as fh:
        keep = [ln for ln in fh if ln.startswith(("seat:", "occupant:", "rating:"))]
    lines = ["rideq: 1\nkind: seatmap\nname: bench-cabin-%d\n" % npass,
             "doc: >\n  Written by bench/scale_overall.py: 2 crew and %d passenger seats, the seat,\n"
             "  occupant and rating point of examples/helicopter/seats.yaml.\n" % npass,
             rewrite_paths("".join(keep), EX, wdir), "seats:\n"]
    for i, s in enumerate(names):
        crew = i < 2
        row = 0 if crew else (i - 2) // 2 + 1
        y = (0.55 if crew else 0.6) * (1 if i % 2 == 0 else -1)
        lines.append("  - {name: %s, role: %s, floor: %s, at: [%.1f, %.2f]}\n"
                     % (s, "crew" if crew else "passenger", s, 1.5 + 0.8 * row, y))
    path = os.path.join(wdir, "seats-%d.yaml" % npass)
    with open(path, "w") as fh:
        fh.write("".join(lines))
    return path


def write_study(wdir, plant_yaml, seatmap, npass):
    with open(os.path.join(EX, "study.yaml")) as fh:
        text = rewrite_paths(fh.read(), EX, wdir, plant_yaml, seatmap)
    text = text.replace("name: example-helicopter", "name: bench-scale-%d" % npass, 1)
    path = os.path.join(wdir, "study-%d.yaml" % npass)
    with open(path, "w") as fh:
        fh.write(text)
    return path


def main():
    ap = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    ap.add_argument("--seats", default="8,10,12,14,16,18,20,22,24", help="passenger seat counts")
    ap.add_argument("--n", type=int, default=2000)
    ap.add_argument("--runs", type=int, default=3)
    ap.add_argument("--smoke", action="store_true")
    ap.add_argument("--rideq", default=os.environ.get("RIDEQ") or os.path.join(ROOT, os.environ.get("BUILD", "build"), "rideq"))
    ap.add_argument("--work", default=os.path.join(ROOT, os.environ.get("BUILD", "build"), "bench"))
    ap.add_argument("--csv", default=os.path.join(HERE, "results", "scale_overall.csv"))
    ap.add_argument("--workflow-csv", default=os.path.join(HERE, "results", "workflow.csv"))
    o = ap.parse_args()
    if o.smoke:
        o.seats, o.n, o.runs = "2,4", 50, 1
    seats = [int(x) for x in o.seats.split(",") if x]
    wdir = os.path.abspath(os.path.join(o.work, "scale-n%d" % o.n))
    os.makedirs(wdir, exist_ok=True)
    plant = os.path.abspath(ensure_plant(o.work, o.n, seats=max(seats) + 2, name="plant-n%d-cabin%d" % (o.n, max(seats) + 2),
                                         mtx=False))
    per_case = None
    if not o.smoke and os.path.exists(o.workflow_csv):
        with open(o.workflow_csv) as fh:
            for r in csv.DictReader(fh):
                if r["tool"] == "octave" and int(r["n"]) == o.n:
                    per_case = float(r["per_case_s"])
    T = threads()
    print("scale_overall: %s; rideq --threads %d; plant n=%d with %d seats' channels; 4 configurations"
          % (machine(), T, o.n, max(seats) + 2))
    print("%6s %14s %10s %10s %10s %14s %9s %16s" % ("seats", "distributions", "median_s", "min_s", "max_s",
                                                     "ns_per_dist", "rss_MiB", "octave_est_s"))
    rows, failed = [], False
    for npass in seats:
        sm = write_seatmap(wdir, npass)
        st = write_study(wdir, plant, sm, npass)
        walls, rss, cpu = [], 0.0, 0.0
        load = os.getloadavg()[0]
        for _ in range(o.runs):
            wt, r, rc, c = run_measured([o.rideq, "run", st, "--overall", "--threads", str(T), "--no-report",
                                         "-o", os.path.join(wdir, "out-%d" % npass)])
            if rc:
                failed = True
                break
            walls.append(wt)
            rss = max(rss, r)
            cpu += c
        if not walls:
            continue
        nd = 4 * 2 ** npass
        tm = median(walls)
        est = per_case * nd if per_case else float("nan")
        rows.append(dict(passenger_seats=npass, seats=npass + 2, distributions=nd, threads=T, runs=len(walls),
                         median_s=tm, min_s=min(walls), max_s=max(walls), ns_per_distribution=tm / nd * 1e9,
                         peak_rss_mib=rss, cpu_per_wall=cpu / sum(walls), octave_extrapolated_s=est,
                         loadavg_1min=load))
        print("%6d %14d %10.4g %10.4g %10.4g %14.4g %9.1f %16.3g" % (npass, nd, tm, min(walls), max(walls),
                                                                    tm / nd * 1e9, rss, est))
        sys.stdout.flush()
    cols = ["passenger_seats", "seats", "distributions", "threads", "runs", "median_s", "min_s", "max_s",
            "ns_per_distribution", "peak_rss_mib", "cpu_per_wall", "octave_extrapolated_s", "loadavg_1min"]
    os.makedirs(os.path.dirname(o.csv), exist_ok=True)
    with open(o.csv + ".tmp", "w") as fh:
        fh.write(",".join(cols) + "\n")
        for r in rows:
            fh.write(",".join(("%.4g" % r[c]) if isinstance(r[c], float) else str(r[c]) for c in cols) + "\n")
    os.replace(o.csv + ".tmp", o.csv)
    print("wrote %s" % rel(o.csv, ROOT))
    return 1 if failed else 0


if __name__ == "__main__":
    sys.exit(main())
