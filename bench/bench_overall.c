/*
 * bench_overall.c — the overall rating at scale (runtime/enumerate.c,
 * docs/overall.md): examples/large-cabin (24 passenger seats + 2 crew,
 * 2^24 = 16.8 M seating distributions) for one configuration (baseline)
 * and one harmonic, enumerated exhaustively with 1 and with 2 threads.
 *
 * Reported: wall and CPU time, distributions per second, ns per
 * distribution (wall x threads / distributions: the CPU cost of one), the
 * parallel overhead (CPU time with 2 threads against 1: the measure that
 * survives a shared, busy machine), whether the rows are
 * bitwise the same with 1 and 2 threads, the largest drift of the updated
 * states against fresh solves; the cost of solving a distribution from
 * scratch (Z_PP assembled and I + H_PP Z_PP factored, with a prepared
 * plan; and through rq_eval_coupled + rq_rate_seat, the path of
 * `rideq run --occupied`) and its ratio to the enumeration's; a long
 * Gray-code walk of full-state updates (seating and vacating, as the search
 * does) with and without refactorisation; and the search on the same cabin
 * against the exhaustive answer (how many per-n_p minima and maxima it
 * finds).  BENCH=smoke runs the 8-seat example helicopter instead.
 * Output: CSV "metric,value,unit".
 */
#include <math.h>
#include <stdint.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <time.h>

#include "enumerate.h"
#include "results.h"
#include "study.h"

static double now(void)
{
    struct timespec t;
    clock_gettime(CLOCK_MONOTONIC, &t);
    return (double)t.tv_sec + 1e-9 * (double)t.tv_nsec;
}

static double cpu(void)
{
    struct timespec t;
    clock_gettime(CLOCK_PROCESS_CPUTIME_ID, &t);
    return (double)t.tv_sec + 1e-9 * (double)t.tv_nsec;
}

static void die(const char *what, const char *err)
{
    fprintf(stderr, "bench_overall: %s: %s\n", what, err);
    exit(1);
}

static rq_overall *run(rq_study *st, int threads, rq_overall_method method)
{
    rq_overall_options o;
    rq_overall_options_init(&o);
    o.conf = 0;
    o.nthreads = threads;
    o.method = method;
    rq_overall *ov = NULL;
    char err[512];
    if (rq_overall_run(st, &o, &ov, err, sizeof err) != RQ_OK) die("rq_overall_run", err);
    return ov;
}

static int same_rows(const rq_overall *a, const rq_overall *b, size_t nseats)
{
    for (size_t n = 0; n <= rq_overall_passenger_count(a); n++) {
        rq_overall_row x, y;
        rq_overall_get_row(a, 0, n, &x);
        rq_overall_get_row(b, 0, n, &y);
        if (x.distributions != y.distributions || memcmp(&x.pi_min, &y.pi_min, sizeof(double)) ||
            memcmp(&x.pi_max, &y.pi_max, sizeof(double)) || memcmp(&x.pi_mean, &y.pi_mean, sizeof(double)) ||
            memcmp(&x.pi_std, &y.pi_std, sizeof(double)) || memcmp(x.seats_min, y.seats_min, nseats) ||
            memcmp(x.seats_max, y.seats_max, nseats))
            return 0;
    }
    return 1;
}

int main(void)
{
    /* as the rideq command does at start (rideq.h, rq_blas_set_threads) */
    rq_blas_set_threads(1);
    const char *mode = getenv("BENCH");
    int smoke = mode && !strcmp(mode, "smoke");
    const char *path = smoke ? "examples/helicopter/study.yaml" : "examples/large-cabin/study.yaml";
    rq_session *s = rq_session_new();
    rq_study *st = NULL;
    rq_study_load(s, path, &st);
    rq_session_free(s);
    if (!st) die("cannot load", path);
    char err[512];
    rq_interface *ifc = NULL;
    if (rq_interface_new(st, 1, &ifc, err, sizeof err) != RQ_OK) die("interface", err);
    size_t npass = 0;
    for (size_t i = 0; i < st->nseats; i++) npass += !st->seat[i].crew;

    printf("metric,value,unit\n");
    printf("mode,%s,\n", smoke ? "smoke" : "full");
    printf("study,%s,\n", path);
    printf("passenger_seats,%zu,\n", npass);
    printf("interface_channels,%zu,(P: seats and devices)\n", ifc->nP);
    printf("interface_sensors,%zu,(S: floor x and y)\n", ifc->nS);
    printf("harmonics,%zu,\n", st->nh);

    /* exhaustive, 1 and 2 threads; CPU time too, since the machine is shared */
    double c0 = cpu();
    rq_overall *one = run(st, 1, RQ_OVERALL_EXHAUSTIVE);
    double c1 = cpu();
    rq_overall *two = run(st, 2, RQ_OVERALL_EXHAUSTIVE);
    double c2 = cpu();
    rq_overall_stats t1, t2;
    rq_overall_get_stats(one, &t1);
    rq_overall_get_stats(two, &t2);
    double e1 = t1.seconds - t1.setup_seconds, e2 = t2.seconds - t2.setup_seconds;
    printf("distributions,%.0f,(one configuration)\n", t1.distributions);
    printf("setup_seconds,%.3f,s (plant receptances and plan; in the totals)\n", t1.setup_seconds);
    printf("seconds_1_thread,%.3f,s (whole run)\n", t1.seconds);
    printf("seconds_2_threads,%.3f,s (whole run; %d threads)\n", t2.seconds, t2.nthreads);
    printf("distributions_per_s_1_thread,%.4g,1/s (enumeration)\n", t1.distributions / e1);
    printf("distributions_per_s_2_threads,%.4g,1/s (enumeration)\n", t2.distributions / e2);
    double ns1 = 1e9 * e1 / t1.distributions;
    printf("ns_per_distribution,%.1f,ns (1 thread)\n", ns1);
    printf("ns_per_distribution_cpu_2_threads,%.1f,ns (wall x threads)\n", 1e9 * e2 * t2.nthreads / t2.distributions);
    printf("speedup_2_threads,%.2f,(wall; on a busy machine less than the CPU figures allow)\n", e1 / e2);
    printf("cpu_seconds_1_thread,%.3f,s (process CPU time)\n", c1 - c0);
    printf("cpu_seconds_2_threads,%.3f,s (process CPU time; 2 threads: both cores' work)\n", c2 - c1);
    printf("parallel_overhead,%.3f,(CPU time with 2 threads / with 1 - 1)\n", (c2 - c1) / (c1 - c0) - 1);
    double cns1 = 1e9 * (c1 - c0) / t1.distributions; /* setup included: a few ms */
    printf("cpu_ns_per_distribution,%.1f,ns (CPU time / distributions; 1 thread)\n", cns1);
    printf("quiet_machine_seconds_2_threads,%.2f,s (CPU time with 2 threads / 2)\n", (c2 - c1) / 2);
    printf("threads_identical,%d,(rows bitwise equal with 1 and 2 threads)\n", same_rows(one, two, st->nseats));
    printf("refactor_period,%u,distributions per fresh solve\n", t1.refactor_period);
    printf("fresh_solves,%llu,\n", t1.fresh_solves);
    printf("max_drift,%.3g,(relative; %llu checks against fresh solves)\n", t1.max_drift, t1.drift_checks);

    /* from scratch */
    size_t nf = smoke ? 256 : 4000;
    double nsf, sum;
    double c3 = cpu();
    if (rq_overall_time_fresh(st, ifc, 0, nf, 12345, &nsf, &sum, err, sizeof err) != RQ_OK) die("fresh", err);
    double cnsf = 1e9 * (cpu() - c3) / (double)nf;
    printf("ns_per_distribution_from_scratch,%.0f,ns (wall; prepared plan; %zu random distributions)\n", nsf, nf);
    printf("cpu_ns_per_distribution_from_scratch,%.0f,ns (CPU time)\n", cnsf);
    printf("ratio_from_scratch,%.1f,(from scratch / enumeration; CPU time)\n", cnsf / cns1);
    size_t nr = smoke ? 64 : 500;
    rq_cplx *acc = malloc(3 * st->nh * st->nseats * sizeof *acc);
    unsigned char *occ = malloc(st->nseats);
    uint64_t x = 99;
    double t0 = now(), c4 = cpu(), chk = 0;
    for (size_t k = 0; k < nr; k++) {
        for (size_t i = 0; i < st->nseats; i++) {
            x = x * 6364136223846793005ull + 1442695040888963407ull;
            occ[i] = st->seat[i].crew || (x >> 62) & 1;
        }
        rq_eval_out eo = {acc, 1, 0, NULL, NULL};
        if (rq_eval_coupled(st, ifc, 0, occ, &eo, err, sizeof err) != RQ_OK) die("rq_eval_coupled", err);
        double s2 = 0;
        size_t n = 0;
        for (size_t i = 0; i < st->nseats; i++) {
            rq_seat_result sr;
            rq_rate_seat(st, acc + 3 * st->nh * i, &sr, NULL);
            if (occ[i]) s2 += sr.a_v * sr.a_v, n++;
        }
        chk += sqrt(s2) / (double)n;
    }
    double nsr = 1e9 * (now() - t0) / (double)nr, cnsr = 1e9 * (cpu() - c4) / (double)nr;
    printf("ns_per_distribution_rideq_run_path,%.0f,ns (wall; rq_eval_coupled + rq_rate_seat; %zu distributions)\n",
           nsr, nr);
    printf("cpu_ns_per_distribution_rideq_run_path,%.0f,ns (CPU time)\n", cnsr);
    printf("ratio_rideq_run_path,%.0f,(rq_eval_coupled path / enumeration; CPU time)\n", cnsr / cns1);
    printf("check_pi_sum,%.6g,\n", sum + chk);

    /* a long Gray-code walk of full-state updates */
    unsigned long long steps = smoke ? 10000 : 1000000;
    double d0, d1, nsu;
    if (rq_overall_gray_drift(st, ifc, 0, steps, steps / 20, 0, &d0, &nsu, err, sizeof err) != RQ_OK)
        die("gray", err);
    if (rq_overall_gray_drift(st, ifc, 0, steps, steps / 20, 4096, &d1, NULL, err, sizeof err) != RQ_OK)
        die("gray", err);
    printf("gray_steps,%llu,updates (seat and vacate; no refactorisation)\n", steps);
    printf("gray_drift_no_refactor,%.3g,(relative; largest of 20 checks)\n", d0);
    printf("gray_drift_refactor_4096,%.3g,(relative)\n", d1);
    printf("ns_per_full_update,%.0f,ns (all columns; the search's commit)\n", nsu);

    /* the search against the exhaustive answer */
    if (!smoke) {
        rq_overall *se = run(st, 2, RQ_OVERALL_SEARCH);
        rq_overall_stats ts;
        rq_overall_get_stats(se, &ts);
        int found = 0, rows = 0;
        for (size_t n = 1; n < npass; n++) {
            rq_overall_row a, b;
            rq_overall_get_row(one, 0, n, &a);
            rq_overall_get_row(se, 0, n, &b);
            found += fabs(b.pi_min - a.pi_min) <= 1e-9 * a.pi_min;
            found += fabs(b.pi_max - a.pi_max) <= 1e-9 * a.pi_max;
            rows += 2;
        }
        printf("search_seconds,%.2f,s (2 threads; 16 restarts, 256 samples per n_p)\n", ts.seconds);
        printf("search_distributions,%.0f,evaluated\n", ts.distributions);
        printf("search_extremes_found,%d,of %d exhaustive minima and maxima (0 < n_p < N_s)\n", found, rows);
        rq_overall_free(se);
    }
    free(acc);
    free(occ);
    rq_overall_free(one);
    rq_overall_free(two);
    rq_interface_free(ifc);
    rq_study_free(st);
    return 0;
}
