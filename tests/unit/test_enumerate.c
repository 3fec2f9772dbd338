/*
 * test_enumerate.c — the overall rating over seating distributions
 * (runtime/enumerate.c; paper Eq. 14-16): every distribution of the example
 * cabin against a direct coupled solve (rq_eval_coupled + rq_rate_seat, the
 * path of `rideq run --occupied`), with one and with several harmonics
 * (equal frequencies merged), seats with three floor channels (block
 * Woodbury) and two seats on one floor node; the trivial rows, binomial
 * counts, independence of the thread count and of the refactorisation
 * depth, a long Gray-code run of updates against refactorisation, the
 * search against the exhaustive answer, interruption, progress, the
 * exhaustive limit, and every allocation failing in turn.
 *
 * Tolerances: the updates reproduce the direct solve to rounding (observed
 * 1e-14); 1e-9 is the requirement of the issue, which leaves five orders of
 * magnitude for the interface conditioning (cond up to ~1e3 here).
 */
#include <stdatomic.h>
#include <stdarg.h>
#include <stddef.h>
#include <setjmp.h>
#include <stdint.h>
#include <cmocka.h>

#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <unistd.h>

#include "enumerate.h"
#include "mem.h"
#include "results.h"
#include "study.h"

#define TOL 1e-9

static char tmpdir[256];
static char cwd[1024];

static void write_file(const char *name, const char *fmt, ...)
{
    char path[512];
    snprintf(path, sizeof path, "%s/%s", tmpdir, name);
    FILE *f = fopen(path, "w");
    assert_non_null(f);
    va_list ap;
    va_start(ap, fmt);
    vfprintf(f, fmt, ap);
    va_end(ap);
    fclose(f);
}

static rq_study *load(const char *path)
{
    rq_session *s = rq_session_new();
    assert_non_null(s);
    rq_study *st = NULL;
    rq_study_load(s, path, &st);
    if (!st) fprintf(stderr, "cannot load %s\n", path);
    rq_session_free(s);
    assert_non_null(st);
    return st;
}

static rq_study *load_tmp(const char *name)
{
    char path[512];
    snprintf(path, sizeof path, "%s/%s", tmpdir, name);
    return load(path);
}

/* A study text on the example helicopter's plant with the given loads and
 * seat map (paths absolute): baseline, two strut absorbers, and the mast
 * absorber when all_configs. */
static void write_study(const char *name, const char *loads, const char *seatmap, int all_configs)
{
    char mva[1400] = "";
    if (all_configs)
        snprintf(mva, sizeof mva,
                 "  mva:\n    devices:\n      - {name: mva, use: %s/examples/absorbers/mva-mast-absorber.yaml, "
                 "attach: {hub: hub}}\n",
                 cwd);
    write_file(name,
               "rideq: 1\nkind: study\nname: %s\nplant: %s/examples/helicopter/plant.yaml\nloads: %s\nseatmap: %s\n"
               "configurations:\n  baseline: {}\n"
               "  msa:\n    devices:\n"
               "      - {name: msa_fl, use: %s/examples/helicopter/msa-absorber.yaml, attach: {A: strut_fl_top, B: strut_fl_bot}}\n"
               "      - {name: msa_ar, use: %s/examples/helicopter/msa-absorber.yaml, attach: {A: strut_ar_top, B: strut_ar_bot}}\n"
               "%s"
               "baseline: baseline\nrating: {purpose: comfort, exposure: 3600}\n",
               name, cwd, loads, seatmap, cwd, cwd, mva);
}

/* ---- the direct path: rq_eval_coupled + rq_rate_seat ------------------------ */

static double direct_pi(const rq_rt_study *st, const rq_interface *ifc, size_t conf, const unsigned char *occ,
                        double *av)
{
    rq_cplx *acc = calloc(3 * st->nh * st->nseats + 1, sizeof *acc);
    rq_eval_out eo = {acc, 1, 0};
    char err[512];
    assert_int_equal(rq_eval_coupled(st, ifc, conf, occ, &eo, err, sizeof err), RQ_OK);
    double sum = 0;
    size_t n = 0;
    for (size_t s = 0; s < st->nseats; s++) {
        rq_seat_result sr;
        assert_int_equal(rq_rate_seat(st, acc + 3 * st->nh * s, &sr, NULL), RQ_OK);
        if (av) av[s] = sr.a_v;
        if (occ[s]) {
            sum += sr.a_v * sr.a_v;
            n++;
        }
    }
    free(acc);
    return n ? sqrt(sum) / (double)n : 0.0;
}

static size_t passengers(const rq_rt_study *st, size_t *pass)
{
    size_t m = 0;
    for (size_t s = 0; s < st->nseats; s++)
        if (!st->seat[s].crew) pass[m++] = s;
    return m;
}

static void occ_of(const rq_rt_study *st, const size_t *pass, size_t m, unsigned long long mask, unsigned char *occ)
{
    for (size_t s = 0; s < st->nseats; s++) occ[s] = (unsigned char)st->seat[s].crew;
    for (size_t k = 0; k < m; k++)
        if ((mask >> k) & 1) occ[pass[k]] = 1;
}

typedef struct visits {
    size_t m;
    double *pi;        /* conf * 2^m + mask */
    unsigned char *seen;
} visits;

static void visit(void *ctx, size_t conf, unsigned long long mask, double pi)
{
    visits *v = ctx;
    v->pi[(conf << v->m) + mask] = pi;
    v->seen[(conf << v->m) + mask]++;
}

static double rel(double a, double b) { return b != 0 ? fabs(a - b) / fabs(b) : fabs(a - b); }

/* Every distribution of every configuration: the enumeration's PI and the
 * rows' min/max/mean/std/seat sets against direct solves. */
static void check_exhaustive(rq_study *st, int nthreads, unsigned depth)
{
    size_t pass[64], m = passengers(st, pass);
    assert_true(m <= 12);
    visits v = {m, calloc(st->nconf << m, sizeof(double)), calloc(st->nconf << m, 1)};
    rq_overall_options o;
    rq_overall_options_init(&o);
    o.nthreads = nthreads;
    o.visit = visit;
    o.ctx = &v;
    if (depth) o.refactor_depth = depth;
    rq_overall *ov = NULL;
    char err[512];
    assert_int_equal(rq_overall_run(st, &o, &ov, err, sizeof err), RQ_OK);
    assert_true(rq_overall_exhaustive(ov));
    assert_false(rq_overall_interrupted(ov));
    rq_interface *ifc = NULL;
    assert_int_equal(rq_interface_new(st, 1, &ifc, err, sizeof err), RQ_OK);
    unsigned char occ[128];
    double worst = 0;
    double *dpi = calloc(1ull << m, sizeof *dpi);
    for (size_t c = 0; c < st->nconf; c++) {
        for (unsigned long long mask = 0; mask < (1ull << m); mask++) {
            assert_int_equal(v.seen[(c << m) + mask], 1);
            occ_of(st, pass, m, mask, occ);
            dpi[mask] = direct_pi(st, ifc, c, occ, NULL);
            worst = fmax(worst, rel(v.pi[(c << m) + mask], dpi[mask]));
        }
        for (size_t n = 0; n <= m; n++) {
            rq_overall_row row;
            rq_overall_get_row(ov, c, n, &row);
            double mn = INFINITY, mx = -INFINITY, s1 = 0, s2 = 0, cnt = 0;
            unsigned long long amin = 0, amax = 0;
            for (unsigned long long mask = 0; mask < (1ull << m); mask++) {
                if ((size_t)__builtin_popcountll(mask) != n) continue;
                double x = dpi[mask];
                if (x < mn) mn = x, amin = mask;
                if (x > mx) mx = x, amax = mask;
                s1 += x;
                cnt++;
            }
            for (unsigned long long mask = 0; mask < (1ull << m); mask++)
                if ((size_t)__builtin_popcountll(mask) == n) s2 += (dpi[mask] - s1 / cnt) * (dpi[mask] - s1 / cnt);
            assert_int_equal(row.distributions, (unsigned long long)cnt);
            assert_true(row.exhaustive);
            assert_true(rel(row.pi_min, mn) < TOL);
            assert_true(rel(row.pi_max, mx) < TOL);
            assert_true(rel(row.pi_mean, s1 / cnt) < TOL);
            assert_true(fabs(row.pi_std - sqrt(s2 / cnt)) < TOL * mx);
            occ_of(st, pass, m, amin, occ);
            assert_memory_equal(row.seats_min, occ, st->nseats);
            occ_of(st, pass, m, amax, occ);
            assert_memory_equal(row.seats_max, occ, st->nseats);
        }
    }
    print_message("  %zu configurations x %llu distributions: largest relative difference %.3g\n", st->nconf,
                  1ull << m, worst);
    assert_true(worst < TOL);
    free(dpi);
    free(v.pi);
    free(v.seen);
    rq_interface_free(ifc);
    rq_overall_free(ov);
}

/* ---- tests ------------------------------------------------------------------------ */

static void test_av_equals_rate_seat(void **state)
{
    (void)state;
    const char *studies[] = {"examples/helicopter/study.yaml", NULL, NULL};
    char a[512], b[512];
    snprintf(a, sizeof a, "%s/two-harmonics.yaml", tmpdir);
    snprintf(b, sizeof b, "%s/merged-harmonics.yaml", tmpdir);
    studies[1] = a;
    studies[2] = b;
    for (int k = 0; k < 3; k++) {
        rq_study *st = load(studies[k]);
        rq_interface *ifc = NULL;
        char err[512];
        assert_int_equal(rq_interface_new(st, 1, &ifc, err, sizeof err), RQ_OK);
        size_t pass[64], m = passengers(st, pass);
        unsigned char occ[128];
        double av[128], dav[128], worst = 0;
        for (size_t c = 0; c < st->nconf; c++)
            for (unsigned long long mask = 0; mask < (1ull << m); mask += 37) {
                occ_of(st, pass, m, mask, occ);
                double pi, dpi = direct_pi(st, ifc, c, occ, dav);
                assert_int_equal(rq_overall_direct(st, ifc, c, occ, av, &pi, err, sizeof err), RQ_OK);
                for (size_t s = 0; s < st->nseats; s++) worst = fmax(worst, rel(av[s], dav[s]));
                worst = fmax(worst, rel(pi, dpi));
            }
        print_message("  %s (%zu harmonics): a_v against rq_rate_seat %.3g\n", studies[k], st->nh, worst);
        assert_true(worst < 1e-12);
        rq_interface_free(ifc);
        rq_study_free(st);
    }
}

static void test_every_distribution_helicopter(void **state)
{
    (void)state;
    rq_study *st = load("examples/helicopter/study.yaml");
    check_exhaustive(st, 2, 0);
    rq_study_free(st);
}

static void test_every_distribution_harmonics(void **state)
{
    (void)state;
    rq_study *st = load_tmp("two-harmonics.yaml");
    assert_int_equal(st->nh, 2);
    check_exhaustive(st, 1, 3);
    rq_study_free(st);
    st = load_tmp("merged-harmonics.yaml");
    assert_int_equal(st->nh, 3);
    check_exhaustive(st, 2, 0);
    rq_study_free(st);
}

/* Seats with floor x, y, z channels (k = 3) and two seats on one floor node. */
static void test_every_distribution_block_seats(void **state)
{
    (void)state;
    rq_study *st = load_tmp("block-seats.yaml");
    size_t pass[64];
    assert_int_equal(passengers(st, pass), 6);
    assert_int_equal(st->seat[pass[0]].occupied.at.nports, 3);
    check_exhaustive(st, 2, 2);
    /* a long run of block updates, seating and vacating */
    rq_interface *ifc = NULL;
    char err[512];
    double drift;
    assert_int_equal(rq_interface_new(st, 1, &ifc, err, sizeof err), RQ_OK);
    assert_int_equal(rq_overall_gray_drift(st, ifc, 1, 20000, 97, 0, &drift, NULL, err, sizeof err), RQ_OK);
    print_message("  block seats: 20000 updates without refactorisation, drift %.3g\n", drift);
    assert_true(drift < TOL);
    rq_interface_free(ifc);
    rq_study_free(st);
}

static void test_rows_trivial_and_binomial(void **state)
{
    (void)state;
    rq_study *st = load("examples/helicopter/study.yaml");
    rq_overall *ov = NULL;
    char err[512];
    assert_int_equal(rq_overall_run(st, NULL, &ov, err, sizeof err), RQ_OK);
    size_t N = rq_overall_passenger_count(ov);
    assert_int_equal(N, 8);
    assert_int_equal(rq_overall_crew_count(ov), 2);
    assert_int_equal(rq_overall_config_count(ov), st->nconf);
    static const unsigned long long C8[9] = {1, 8, 28, 56, 70, 56, 28, 8, 1};
    for (size_t k = 0; k < rq_overall_config_count(ov); k++) {
        unsigned long long total = 0;
        for (size_t n = 0; n <= N; n++) {
            rq_overall_row row;
            rq_overall_get_row(ov, k, n, &row);
            assert_int_equal(row.n_p, n);
            assert_int_equal(row.distributions, C8[n]);
            assert_true(row.total == (double)C8[n]);
            total += row.distributions;
            assert_true(row.pi_min <= row.pi_mean && row.pi_mean <= row.pi_max);
            if (n == 0 || n == N) {
                assert_true(row.pi_min == row.pi_max);
                assert_true(row.pi_mean == row.pi_min);
                assert_true(row.pi_std == 0.0);
                assert_memory_equal(row.seats_min, row.seats_max, st->nseats);
            }
            size_t seated = 0;
            for (size_t s = 0; s < st->nseats; s++) {
                if (st->seat[s].crew) assert_int_equal(row.seats_min[s], 1);
                seated += row.seats_min[s];
            }
            assert_int_equal(seated, n + 2);
        }
        assert_int_equal(total, 256);
    }
    /* the fully seated row is rq_study_run's PI with every seat occupied */
    rq_results *r = NULL;
    assert_int_equal(rq_study_run(st, NULL, &r, err, sizeof err), RQ_OK);
    for (size_t k = 0; k < st->nconf; k++) {
        rq_overall_row row;
        rq_overall_get_row(ov, k, N, &row);
        assert_true(rel(row.pi_min, rq_results_pi(r, k)) < TOL);
    }
    rq_results_free(r);
    rq_overall_stats t;
    rq_overall_get_stats(ov, &t);
    assert_true(t.distributions == 4 * 256);
    assert_true(t.drift_checks >= 1 && t.max_drift < TOL);
    rq_overall_free(ov);
    rq_study_free(st);
}

static void same_rows(const rq_overall *a, const rq_overall *b, size_t nseats, double tol)
{
    size_t N = rq_overall_passenger_count(a);
    for (size_t k = 0; k < rq_overall_config_count(a); k++)
        for (size_t n = 0; n <= N; n++) {
            rq_overall_row x, y;
            rq_overall_get_row(a, k, n, &x);
            rq_overall_get_row(b, k, n, &y);
            assert_int_equal(x.distributions, y.distributions);
            if (tol == 0) {
                assert_memory_equal(&x.pi_min, &y.pi_min, sizeof(double));
                assert_memory_equal(&x.pi_max, &y.pi_max, sizeof(double));
                assert_memory_equal(&x.pi_mean, &y.pi_mean, sizeof(double));
                assert_memory_equal(&x.pi_std, &y.pi_std, sizeof(double));
            } else {
                assert_true(rel(x.pi_min, y.pi_min) < tol);
                assert_true(rel(x.pi_max, y.pi_max) < tol);
                assert_true(rel(x.pi_mean, y.pi_mean) < tol);
                assert_true(fabs(x.pi_std - y.pi_std) < tol * x.pi_max);
            }
            assert_memory_equal(x.seats_min, y.seats_min, nseats);
            assert_memory_equal(x.seats_max, y.seats_max, nseats);
        }
}

static rq_overall *run_with(rq_study *st, int threads, unsigned depth, rq_overall_method method)
{
    rq_overall_options o;
    rq_overall_options_init(&o);
    o.nthreads = threads;
    o.refactor_depth = depth;
    o.method = method;
    o.restarts = 4;
    o.samples = 40;
    rq_overall *ov = NULL;
    char err[512];
    assert_int_equal(rq_overall_run(st, &o, &ov, err, sizeof err), RQ_OK);
    return ov;
}

static void test_threads_and_refactor_depth(void **state)
{
    (void)state;
    rq_study *st = load("examples/helicopter/study.yaml");
    /* depth 3: 32 tasks per configuration, so the threads share the work */
    rq_overall *a = run_with(st, 1, 3, RQ_OVERALL_EXHAUSTIVE), *b = run_with(st, 2, 3, RQ_OVERALL_EXHAUSTIVE);
    rq_overall *c = run_with(st, 3, 3, RQ_OVERALL_EXHAUSTIVE);
    same_rows(a, b, st->nseats, 0);
    same_rows(a, c, st->nseats, 0);
    /* other update chains: a fresh solve for every pair of leaves, or one
     * per configuration */
    rq_overall *d = run_with(st, 2, 1, RQ_OVERALL_EXHAUSTIVE), *e = run_with(st, 2, 14, RQ_OVERALL_EXHAUSTIVE);
    same_rows(a, d, st->nseats, 1e-12);
    same_rows(a, e, st->nseats, 1e-12);
    rq_overall_stats t;
    rq_overall_get_stats(d, &t);
    assert_int_equal(t.refactor_period, 2);
    /* the search too is independent of the thread count */
    rq_overall *f = run_with(st, 1, 0, RQ_OVERALL_SEARCH), *g = run_with(st, 3, 0, RQ_OVERALL_SEARCH);
    same_rows(f, g, st->nseats, 0);
    rq_overall *list[] = {a, b, c, d, e, f, g};
    for (int i = 0; i < 7; i++) rq_overall_free(list[i]);
    rq_study_free(st);
}

static void test_gray_long_run(void **state)
{
    (void)state;
    rq_study *st = load("examples/helicopter/study.yaml");
    rq_interface *ifc = NULL;
    char err[512];
    double d0, d1, ns;
    assert_int_equal(rq_interface_new(st, 1, &ifc, err, sizeof err), RQ_OK);
    for (size_t c = 0; c < st->nconf; c++) {
        /* 200 000 updates (781 cycles of the 8-seat Gray code), checked
         * every 1 000 against a fresh solve */
        assert_int_equal(rq_overall_gray_drift(st, ifc, c, 200000, 1000, 0, &d0, &ns, err, sizeof err), RQ_OK);
        assert_int_equal(rq_overall_gray_drift(st, ifc, c, 200000, 1000, 256, &d1, NULL, err, sizeof err), RQ_OK);
        print_message("  %s: drift after 2e5 updates %.3g without, %.3g with refactorisation every 256 (%.0f ns/update)\n",
                      st->conf[c].name, d0, d1, ns);
        assert_true(d0 < TOL);
        assert_true(d1 < TOL);
    }
    rq_interface_free(ifc);
    rq_study_free(st);
    /* the 24-seat cabin: one full Gray cycle would be 16.8 M steps; 2^16 */
    st = load("examples/large-cabin/study.yaml");
    assert_int_equal(rq_interface_new(st, 1, &ifc, err, sizeof err), RQ_OK);
    assert_int_equal(rq_overall_gray_drift(st, ifc, 1, 65536, 4096, 0, &d0, &ns, err, sizeof err), RQ_OK);
    print_message("  large cabin (msa): drift after 65536 updates %.3g (%.0f ns/update)\n", d0, ns);
    assert_true(d0 < TOL);
    rq_interface_free(ifc);
    rq_study_free(st);
}

static void test_search_small(void **state)
{
    (void)state;
    rq_study *st = load("examples/helicopter/study.yaml");
    rq_overall *ex = run_with(st, 2, 0, RQ_OVERALL_EXHAUSTIVE), *se = run_with(st, 2, 0, RQ_OVERALL_SEARCH);
    assert_false(rq_overall_exhaustive(se));
    rq_interface *ifc = NULL;
    char err[512];
    assert_int_equal(rq_interface_new(st, 1, &ifc, err, sizeof err), RQ_OK);
    for (size_t k = 0; k < st->nconf; k++)
        for (size_t n = 0; n <= 8; n++) {
            rq_overall_row x, y;
            rq_overall_get_row(ex, k, n, &x);
            rq_overall_get_row(se, k, n, &y);
            /* rows of at most `samples` distributions are enumerated */
            assert_int_equal(y.exhaustive, x.total <= 40);
            assert_true(rel(y.pi_min, x.pi_min) < TOL);
            assert_true(rel(y.pi_max, x.pi_max) < TOL);
            assert_memory_equal(x.seats_min, y.seats_min, st->nseats);
            assert_memory_equal(x.seats_max, y.seats_max, st->nseats);
            /* (the search's solves have other right-hand sides: rounding) */
            assert_true(y.pi_mean >= x.pi_min * (1 - TOL) && y.pi_mean <= x.pi_max * (1 + TOL));
            if (y.exhaustive) assert_true(rel(y.pi_mean, x.pi_mean) < TOL);
            double pi;
            assert_int_equal(rq_overall_direct(st, ifc, k, y.seats_min, NULL, &pi, err, sizeof err), RQ_OK);
            assert_true(rel(pi, y.pi_min) < TOL);
        }
    rq_interface_free(ifc);
    rq_overall_free(ex);
    rq_overall_free(se);
    rq_study_free(st);
}

static void test_search_large(void **state)
{
    (void)state;
    rq_study *st = load("examples/large-cabin/study.yaml");
    rq_overall_options o;
    rq_overall_options_init(&o);
    o.method = RQ_OVERALL_SEARCH;
    o.conf = 1;
    o.restarts = 2;
    o.samples = 24;
    rq_overall *ov = NULL;
    char err[512];
    assert_int_equal(rq_overall_run(st, &o, &ov, err, sizeof err), RQ_OK);
    assert_int_equal(rq_overall_config_count(ov), 1);
    assert_int_equal(rq_overall_config(ov, 0), 1);
    rq_interface *ifc = NULL;
    assert_int_equal(rq_interface_new(st, 1, &ifc, err, sizeof err), RQ_OK);
    for (size_t n = 0; n <= 24; n++) {
        rq_overall_row row;
        rq_overall_get_row(ov, 0, n, &row);
        assert_int_equal(row.exhaustive, row.total <= 24);
        assert_true(row.pi_min <= row.pi_mean && row.pi_mean <= row.pi_max);
        for (int w = 0; w < 2; w++) {
            const unsigned char *set = w ? row.seats_max : row.seats_min;
            double pi, want = w ? row.pi_max : row.pi_min;
            size_t seated = 0;
            for (size_t s = 0; s < st->nseats; s++) seated += set[s];
            assert_int_equal(seated, n + 2);
            assert_true(rel(direct_pi(st, ifc, 1, set, NULL), want) < TOL);
            assert_int_equal(rq_overall_direct(st, ifc, 1, set, NULL, &pi, err, sizeof err), RQ_OK);
            assert_true(rel(pi, want) < TOL);
        }
    }
    rq_overall_stats t;
    rq_overall_get_stats(ov, &t);
    print_message("  large cabin search: %.0f distributions evaluated, drift %.3g over %llu checks\n",
                  t.distributions, t.max_drift, t.drift_checks);
    assert_true(t.max_drift < TOL);
    rq_interface_free(ifc);
    rq_overall_free(ov);
    rq_study_free(st);
}

/* Called from the worker threads at once (rq_overall_options.stop). */
static int stop_after(void *ctx)
{
    atomic_int *n = ctx;
    return atomic_fetch_sub(n, 1) - 1 < 0;
}

typedef struct prog {
    int calls;
    double last, maxdist;
    int monotone;
} prog;

static void on_progress(void *ctx, const rq_overall_progress *p)
{
    prog *g = ctx;
    if (p->fraction < g->last || p->fraction < 0 || p->fraction > 1) g->monotone = 0;
    g->last = p->fraction;
    g->maxdist = p->distributions;
    g->calls++;
}

static void test_interrupt_and_progress(void **state)
{
    (void)state;
    rq_study *st = load("examples/helicopter/study.yaml");
    for (int m = 0; m < 2; m++) {
        rq_overall_options o;
        rq_overall_options_init(&o);
        o.method = m ? RQ_OVERALL_SEARCH : RQ_OVERALL_EXHAUSTIVE;
        o.refactor_depth = 2;
        o.nthreads = 2;
        atomic_int budget;
        atomic_init(&budget, 5);
        o.stop = stop_after;
        o.ctx = &budget;
        rq_overall *ov = NULL;
        char err[512];
        assert_int_equal(rq_overall_run(st, &o, &ov, err, sizeof err), RQ_OK);
        assert_true(rq_overall_interrupted(ov));
        rq_overall_free(ov);
        /* progress: called, monotone, ends at 1 with every distribution */
        prog g = {0, 0, 0, 1};
        rq_overall_options_init(&o);
        o.method = m ? RQ_OVERALL_SEARCH : RQ_OVERALL_EXHAUSTIVE;
        o.progress = on_progress;
        o.ctx = &g;
        assert_int_equal(rq_overall_run(st, &o, &ov, err, sizeof err), RQ_OK);
        assert_false(rq_overall_interrupted(ov));
        rq_overall_stats t;
        rq_overall_get_stats(ov, &t);
        assert_true(g.calls >= 1 && g.monotone);
        assert_true(g.last == 1.0);
        assert_true(g.maxdist == t.distributions);
        rq_overall_free(ov);
    }
    rq_study_free(st);
}

static void test_exhaustive_limit(void **state)
{
    (void)state;
    /* 41 passenger seats on the large cabin's 24 floor stations */
    char seats[16384];
    size_t off = (size_t)snprintf(seats, sizeof seats,
                                  "rideq: 1\nkind: seatmap\nname: crowded\n"
                                  "seat: {use: %s/examples/seats/paper-seat.yaml, floor: floor, surface: surface}\n"
                                  "occupant: {use: %s/examples/occupants/wan-schimmels-1995.yaml, port: seat}\n"
                                  "rating: {node: surface, posture: seated, location: seat, axes: [x, y, z]}\nseats:\n"
                                  "  - {name: CKPT1, role: crew, floor: CKPT1}\n",
                                  cwd, cwd);
    static const char *col[4] = {"RO", "RI", "LI", "LO"};
    for (int i = 0; i < 41; i++)
        off += (size_t)snprintf(seats + off, sizeof seats - off, "  - {name: P%d, role: passenger, floor: CBN%d%s}\n",
                                i, i % 6 + 1, col[(i / 6) % 4]);
    write_file("crowded-seats.yaml", "%s", seats);
    write_file("crowded.yaml",
               "rideq: 1\nkind: study\nname: crowded\nplant: %s/examples/large-cabin/plant.yaml\n"
               "loads: %s/examples/large-cabin/loads.yaml\nseatmap: %s/crowded-seats.yaml\n"
               "configurations:\n  baseline: {}\nbaseline: baseline\n",
               cwd, cwd, tmpdir);
    rq_study *st = load_tmp("crowded.yaml");
    rq_overall_options o;
    rq_overall_options_init(&o);
    o.method = RQ_OVERALL_EXHAUSTIVE;
    rq_overall *ov = NULL;
    char err[512];
    assert_int_equal(rq_overall_run(st, &o, &ov, err, sizeof err), RQ_ERR_INPUT);
    assert_null(ov);
    assert_string_equal(err, "an exhaustive overall rating of 41 passenger seats (2^41 distributions) is out of "
                             "reach; use the search");
    o.conf = 7;
    assert_int_equal(rq_overall_run(st, &o, &ov, err, sizeof err), RQ_ERR_INPUT);
    assert_string_equal(err, "the study has no configuration 7");
    rq_study_free(st);
}

static void test_alloc_failures(void **state)
{
    (void)state;
    rq_study *st = load_tmp("small.yaml");
    for (int m = 0; m < 2; m++) {
        rq_overall_options o;
        rq_overall_options_init(&o);
        o.nthreads = 1;
        o.method = m ? RQ_OVERALL_SEARCH : RQ_OVERALL_EXHAUSTIVE;
        o.refactor_depth = 2;
        o.restarts = 1;
        o.samples = 4;
        long n;
        for (n = 1;; n++) {
            rq_overall *ov = NULL;
            char err[512];
            rq_alloc_fail_at(n);
            rq_status rc = rq_overall_run(st, &o, &ov, err, sizeof err);
            long seen = rq_alloc_count();
            rq_alloc_fail_at(0);
            if (rc == RQ_OK) {
                rq_overall_free(ov);
                if (seen < n) break; /* no allocation failed: done */
                continue;            /* a failure that was tolerated */
            }
            assert_int_equal(rc, RQ_ERR_NOMEM);
            assert_null(ov);
            assert_string_equal(err, "out of memory");
        }
        print_message("  %s: %ld allocation failure points\n", m ? "search" : "exhaustive", n - 1);
        assert_true(n > 20);
    }
    rq_study_free(st);
}

static int setup(void **state)
{
    (void)state;
    if (!getcwd(cwd, sizeof cwd)) return -1;
    snprintf(tmpdir, sizeof tmpdir, "/tmp/rq-enumerate-XXXXXX");
    if (!mkdtemp(tmpdir)) return -1;
    /* loads: two harmonics; three of which two are within 1e-12 of each
     * other, which rq_iso_rate_harmonic merges into one frequency (the
     * loader refuses exact duplicates) */
    write_file("loads2.yaml",
               "rideq: 1\nkind: loads\nname: two\nharmonics:\n"
               "  - {name: h1, frequency: 24.75, forces: {hub.x: {amplitude: 2260}, hub.z: {amplitude: 10300}}}\n"
               "  - {name: h2, frequency: 49.5, forces: {hub.y: {amplitude: 900, phase: 30}, hub.z: {amplitude: 3000, phase: 60}}}\n");
    write_file("loads3.yaml",
               "rideq: 1\nkind: loads\nname: merged\nharmonics:\n"
               "  - {name: h1, frequency: 24.75, forces: {hub.x: {amplitude: 2260}, hub.z: {amplitude: 10300}}}\n"
               "  - {name: h2, frequency: 49.5, forces: {hub.z: {amplitude: 3000, phase: 60}}}\n"
               "  - {name: h1b, frequency: 24.750000000001, forces: {hub.y: {amplitude: 1500, phase: 90}}}\n");
    char loads2[1400], loads3[1400], seats[1400], ex[4000];
    snprintf(loads2, sizeof loads2, "%s/loads2.yaml", tmpdir);
    snprintf(loads3, sizeof loads3, "%s/loads3.yaml", tmpdir);
    snprintf(seats, sizeof seats, "%s/examples/helicopter/seats.yaml", cwd);
    write_study("two-harmonics.yaml", loads2, seats, 1);
    write_study("merged-harmonics.yaml", loads3, seats, 0);
    /* a seat with floor x, y, z ports (its frame inclined in x-z) */
    write_file("seat3d.yaml",
               "rideq: 1\nkind: network\nname: seat-3d\nspace: 3d\n"
               "ports:\n  - {node: floor, dofs: [x, y, z]}\n  - {node: surface, dofs: [z]}\n"
               "nodes:\n  floor: {at: [0, 0, 0]}\n  pan: {at: [0.15, 0, 0.4], mass: 13.5}\n"
               "  surface: {at: [0.15, 0, 0.45]}\n"
               "elements:\n"
               "  - {axial: [floor, pan], k: 22600, c: 750, name: frame}\n"
               "  - {kelvin: [floor, pan], axis: [x, y], k: 60000, c: 300, name: guide}\n"
               "  - {kelvin: [floor, pan], axis: z, k: 8000, c: 100, name: support}\n"
               "  - {kelvin: [pan, surface], axis: z, k: 37700, c: 159, name: cushion}\n");
    write_file("block-seats-map.yaml",
               "rideq: 1\nkind: seatmap\nname: block\n"
               "seat: {use: %s/seat3d.yaml, floor: floor, surface: surface}\n"
               "occupant: {use: %s/examples/occupants/wan-schimmels-1995.yaml, port: seat}\n"
               "rating: {node: surface, posture: seated, location: seat, axes: [x, y, z]}\nseats:\n"
               "  - {name: CKPT1, role: crew, floor: CKPT1}\n"
               "  - {name: CBN1R, role: passenger, floor: CBN1R}\n"
               "  - {name: CBN1L, role: passenger, floor: CBN1L}\n"
               "  - {name: CBN2R, role: passenger, floor: CBN2R}\n"
               "  - {name: CBN2Rb, role: passenger, floor: CBN2R}\n"
               "  - {name: CBN3L, role: passenger, floor: CBN3L, seat: {use: %s/examples/seats/paper-seat.yaml, floor: floor, surface: surface}}\n"
               "  - {name: CBN4R, role: passenger, floor: CBN4R}\n",
               tmpdir, cwd, cwd);
    char bmap[1400], lh[1400];
    snprintf(bmap, sizeof bmap, "%s/block-seats-map.yaml", tmpdir);
    snprintf(lh, sizeof lh, "%s/examples/helicopter/loads.yaml", cwd);
    write_study("block-seats.yaml", lh, bmap, 0);
    /* a small cabin for the allocation-failure runs */
    snprintf(ex, sizeof ex,
             "rideq: 1\nkind: seatmap\nname: small\n"
             "seat: {use: %s/examples/seats/paper-seat.yaml, floor: floor, surface: surface}\n"
             "occupant: {use: %s/examples/occupants/wan-schimmels-1995.yaml, port: seat}\n"
             "rating: {node: surface, posture: seated, location: seat, axes: [x, y, z]}\nseats:\n"
             "  - {name: CKPT1, role: crew, floor: CKPT1}\n  - {name: CBN1R, role: passenger, floor: CBN1R}\n"
             "  - {name: CBN2L, role: passenger, floor: CBN2L}\n  - {name: CBN3R, role: passenger, floor: CBN3R}\n"
             "  - {name: CBN4L, role: passenger, floor: CBN4L}\n",
             cwd, cwd);
    write_file("small-map.yaml", "%s", ex);
    char smap[1400];
    snprintf(smap, sizeof smap, "%s/small-map.yaml", tmpdir);
    write_study("small.yaml", lh, smap, 0);
    return 0;
}

static int teardown(void **state)
{
    (void)state;
    char cmd[300];
    snprintf(cmd, sizeof cmd, "rm -rf '%s'", tmpdir);
    return system(cmd) == 0 ? 0 : -1;
}

int main(void)
{
    const struct CMUnitTest tests[] = {
        cmocka_unit_test(test_av_equals_rate_seat),
        cmocka_unit_test(test_every_distribution_helicopter),
        cmocka_unit_test(test_every_distribution_harmonics),
        cmocka_unit_test(test_every_distribution_block_seats),
        cmocka_unit_test(test_rows_trivial_and_binomial),
        cmocka_unit_test(test_threads_and_refactor_depth),
        cmocka_unit_test(test_gray_long_run),
        cmocka_unit_test(test_search_small),
        cmocka_unit_test(test_search_large),
        cmocka_unit_test(test_interrupt_and_progress),
        cmocka_unit_test(test_exhaustive_limit),
        cmocka_unit_test(test_alloc_failures),
    };
    return cmocka_run_group_tests(tests, setup, teardown);
}
