#!/usr/bin/python3
"""summary.py - the comparison's tables in Markdown, from bench/results/*.csv.

Reads compare_frf.csv, workflow.csv, scale_overall.csv and machine.csv (as
written by bench/run.sh) from DIR (default bench/results) and prints the
tables of bench/README.md ("Against Octave and NumPy/SciPy"): the ratios
and the targets first, then the details.  Nothing is measured here, so the
README's numbers can be regenerated from the committed CSV files.

Usage: summary.py [DIR]
"""
import csv
import os
import sys

HERE = os.path.dirname(os.path.abspath(__file__))


def rows(path):
    if not os.path.exists(path):
        return []
    with open(path) as fh:
        return list(csv.DictReader(fh))


def num(x):
    try:
        return float(x)
    except (TypeError, ValueError):
        return float("nan")


def g(x, d=3):
    x = num(x)
    if x != x:
        return "–"
    return "%.*g" % (d, x)


def main():
    d = sys.argv[1] if len(sys.argv) > 1 else os.path.join(HERE, "results")
    frf = rows(os.path.join(d, "compare_frf.csv"))
    wf = rows(os.path.join(d, "workflow.csv"))
    sc = rows(os.path.join(d, "scale_overall.csv"))
    mach = {r["key"]: r["value"] for r in rows(os.path.join(d, "machine.csv"))}
    by = {(int(r["n"]), r["tool"]): r for r in frf}
    sizes = sorted({int(r["n"]) for r in frf})

    print("### Ratios and targets\n")
    print("| measure | ratio | target | met |")
    print("|---|---|---|---|")
    for n in sizes:
        rq = by.get((n, "rideq"))
        if not rq:
            continue
        for tool, label, tgt in (("octave", "Octave `freqresp`", 5), ("numpy", "NumPy direct solve", 10),
                                 ("scipy-hess", "SciPy Hessenberg + `solve_banded`", None)):
            r = by.get((n, tool))
            if not r:
                continue
            ratio = num(r["ratio_to_rideq"])
            if n == 2000 and tgt:
                print("| FRF n = %d: %s time / rideq | **%s×** | ≥ %d× | %s |"
                      % (n, label, g(ratio), tgt, "yes" if ratio >= tgt else "**no**"))
            elif n == 4000 or (n == 2000 and not tgt):
                print("| FRF n = %d: %s time / rideq | %s× | – | – |" % (n, label, g(ratio)))
    for n in sizes:
        se, rq = by.get((n, "scipy-eig")), by.get((n, "rideq"))
        if se and rq and n in (2000, 4000):
            ratio = num(rq["median_s"]) / num(se["median_s"])
            print("| FRF n = %d: rideq whole process / SciPy eigen-decomposition compute | %s | ≤ 0.5 | %s |"
                  % (n, g(ratio), "yes" if ratio <= 0.5 else "**no**"))
    for n in sizes:
        fl, rq = by.get((n, "floor")), by.get((n, "rideq"))
        if fl and rq and n in (2000, 4000) and by.get((n, "scipy-eig")):
            ratio = num(rq["median_s"]) / num(fl["median_s"])
            print("| FRF n = %d: rideq time / floor estimate (%s s) (issue 21) | %s× | ≤ 1.5× | %s |"
                  % (n, g(fl["median_s"]), g(ratio), "yes" if ratio <= 1.5 else "**no**"))
        if fl and rq and n == 4000:
            ratio = num(fl.get("rideq_over_floor") or num(rq["median_s"]) / num(fl["median_s"]))
            print("| FRF n = %d: rideq time / floor estimate (%s s) | **%s×** | ≤ 3× | %s |"
                  % (n, g(fl["median_s"]), g(ratio), "yes" if ratio <= 3 else "**no**"))
    errs = [num(r["max_relerr"]) for r in frf if r["tool"] == "rideq"]
    if errs:
        e = max(errs)
        print("| FRF max relative error of rideq vs NumPy direct, all n | %.2g | ≤ 1e-9 | %s |"
              % (e, "yes" if e <= 1e-9 else "**no**"))
    wt = {r["tool"]: r for r in wf}
    if "octave" in wt:
        o = wt["octave"]
        ext = " (extrapolated from %s of %s cases)" % (o["cases_timed"], o["cases"]) if o.get("extrapolated") == "1" else ""
        r1 = num(o["ratio_to_rideq"])
        print("| workflow n = %s: conventional Octave / rideq run --overall --no-report%s | **%s×** | ≥ 100× | %s |"
              % (o["n"], ext, g(r1), "yes" if r1 >= 100 else "**no**"))
        print("| workflow n = %s: the same / rideq run --overall with report.html | %s× | – | – |"
              % (o["n"], g(o.get("ratio_to_rideq_report"))))
        print("| workflow: largest relative difference of PI min/max/mean, Octave vs rideq | %s | ≤ 1e-6 | %s |"
              % (g(o["max_reldiff"], 2), "yes" if num(o["max_reldiff"]) <= 1e-6 else "**no**"))

    print("\n### Frequency response, 12 inputs × 40 outputs × 200 frequencies (1–50 Hz)\n")
    print("Times in seconds, median of %s runs; `freqs timed` < 200: timed on that many evenly spread"
          " frequencies and scaled (see above); error: max over frequencies of max|G − G_ref| / max|G_ref|,"
          " G_ref the NumPy direct solve.\n" % (frf[0]["runs"] if frf else "?"))
    print("| n | tool | time (s) | × rideq | CPU (s) | min–max (s) | freqs timed | peak RSS (MiB) | max rel. error | load (1 min) |")
    print("|---|---|---|---|---|---|---|---|---|---|")
    for n in sizes:
        for tool in ("rideq", "rideq-eig", "octave", "numpy", "scipy-hess", "scipy-eig"):
            r = by.get((n, tool))
            if not r:
                continue
            err = "(reference)" if tool == "numpy" else "%.2g" % num(r["max_relerr"])
            print("| %d | %s | %s | %s | %s | %s–%s | %s | %s | %s | %s |"
                  % (n, tool + (" (%s)" % r["method"] if r.get("method") else ""), g(r["median_s"], 4),
                     g(r["ratio_to_rideq"]), g(r.get("cpu_s")), g(r["min_s"]), g(r["max_s"]),
                     r["freqs_timed"], g(r["peak_rss_mib"]), err, g(r.get("loadavg_1min"), 2)))
    print("\nFloor estimate (dgehrd + 200·n²·m complex multiply-adds at the measured zgemm rate):\n")
    print("| n | dgehrd (s) | zgemm (G cMAC/s) | floor (s) | bandwidth bound (s) | copy (GB/s) | rideq (s) | rideq / floor |")
    print("|---|---|---|---|---|---|---|---|")
    for n in sizes:
        fl, rq = by.get((n, "floor")), by.get((n, "rideq"))
        if fl and rq:
            print("| %d | %s | %s | %s | %s | %s | %s | %s |"
                  % (n, g(fl["hess_s"]), g(fl["zgemm_gcmac_s"]), g(fl["median_s"]), g(fl.get("bandwidth_s")),
                     g(fl.get("copy_gb_s")), g(rq["median_s"]), g(num(rq["median_s"]) / num(fl["median_s"]))))

    if wf:
        print("\n### The paper's workflow on the n = %s plant (4 configurations × 256 distributions)\n" % wf[0]["n"])
        print("| tool | cases | cases timed | time (s) | per case (s) | × rideq | peak RSS (MiB) | max rel. diff | load (1 min) |")
        print("|---|---|---|---|---|---|---|---|---|")
        for r in wf:
            print("| %s | %s | %s | %s%s | %s | %s | %s | %s | %s |"
                  % (r["tool"], r["cases"], r["cases_timed"], g(r["median_s"], 4),
                     " (extrap.)" if r.get("extrapolated") == "1" else "", g(r["per_case_s"]),
                     g(r["ratio_to_rideq"]), g(r["peak_rss_mib"]), g(r["max_reldiff"], 2), g(r.get("loadavg_1min"), 2)))

    if sc:
        print("\n### Overall rating: time against passenger seats (rideq run --overall --no-report, n = 2000 plant)\n")
        print("| passenger seats | distributions (4 configs) | time (s) | ns / distribution | peak RSS (MiB) | Octave at its per-case time (s, extrapolated) | load (1 min) |")
        print("|---|---|---|---|---|---|---|")
        for r in sc:
            print("| %s | %s | %s | %s | %s | %s | %s |"
                  % (r["passenger_seats"], r["distributions"], g(r["median_s"], 4), g(r["ns_per_distribution"]),
                     g(r["peak_rss_mib"]), g(r["octave_extrapolated_s"]), g(r.get("loadavg_1min"), 2)))

    if mach:
        print("\n### Machine\n")
        for k in ("date_utc", "nproc", "Model name", "CPU(s)", "Thread(s) per core", "Core(s) per socket",
                  "Hypervisor vendor", "mem_total_kib", "threads", "openblas", "octave", "octave_control",
                  "numpy", "scipy", "cc", "rideq_commit", "loadavg_start", "loadavg_end"):
            if k in mach:
                print("- %s: %s" % (k, mach[k]))
    return 0


if __name__ == "__main__":
    sys.exit(main())
