/*
 * enumerate.c — the overall cabin rating over every seating distribution
 * (paper §2.4.2 and §4.2, Eq. 14–16; docs/overall.md): its entry
 * points, the result object, and the direct solves of the tests and
 * benchmarks.
 *
 * The coupled system of a distribution is the interface system of
 * runtime/couple.c: (I + H_PP Z_PP) u = H_PL f, y_S = H_SL f - H_SP Z_PP u,
 * with Z_PP the devices, the crew seats with their occupants, and every
 * passenger seat empty (its seat network) or occupied (seat + occupant).
 * Seating passenger s changes Z_PP by D_s = Z_occ - Z_empty in the block of
 * its floor channels only (k_s of them, 1 for a vertical seat), so one
 * distribution follows from the next by an exact low-rank update.
 *
 * The parts (enumerate_internal.h): the plan of a study
 * (enumerate_plan.c), the state of a distribution with its fresh solve,
 * update and rating (enumerate_solve.c), the tasks on the thread pool
 * (enumerate_pool.c), the exhaustive Gray-code walk (enumerate_gray.c) and
 * the search for cabins too large to enumerate (enumerate_search.c).
 * Results are bitwise independent of the number of threads.
 */
#include <math.h>
#include <stdio.h>
#include <string.h>

#include "enumerate_internal.h"
#include "la_hess.h"
#include "mem.h"

#define EXHAUSTIVE_LIMIT 40     /* passenger seats: 2^40 distributions */

/* ---- the result ------------------------------------------------------------------ */

void rq_overall_free(rq_overall *ov)
{
    if (!ov) return;
    rq_free(ov->conf);
    rq_free(ov->row);
    rq_free(ov->seats);
    rq_free(ov);
}

double rq_enum_binom(size_t n, size_t k)
{
    double r = 1;
    if (k > n - k) k = n - k;
    for (size_t i = 1; i <= k; i++) r = r * (double)(n - k + i) / (double)i;
    return floor(r + 0.5);
}

static rq_overall *overall_new(const plan *p, size_t nconf)
{
    rq_overall *ov = rq_calloc(1, sizeof *ov);
    if (!ov) return NULL;
    size_t nrow = nconf * (p->npass + 1), ns = p->nseats;
    ov->st = p->st;
    ov->npass = p->npass;
    ov->ncrew = p->ncrew;
    ov->nconf = nconf;
    ov->conf = rq_calloc(nconf + 1, sizeof *ov->conf);
    ov->row = rq_calloc(nrow + 1, sizeof *ov->row);
    ov->seats = rq_calloc(2 * nrow * ns + 1, 1);
    if (!ov->conf || !ov->row || !ov->seats) {
        rq_overall_free(ov);
        return NULL;
    }
    for (size_t r = 0; r < nrow; r++) {
        rq_overall_row *w = &ov->row[r];
        w->n_p = r % (p->npass + 1);
        w->total = rq_enum_binom(p->npass, w->n_p);
        w->seats_min = ov->seats + 2 * r * ns;
        w->seats_max = ov->seats + (2 * r + 1) * ns;
        for (size_t c = 0; c < p->ncrew; c++) {
            ((unsigned char *)w->seats_min)[p->crew[c]] = 1;
            ((unsigned char *)w->seats_max)[p->crew[c]] = 1;
        }
    }
    return ov;
}

static void set_seats(const plan *p, const rq_overall_row *w, int which, const unsigned char *occ)
{
    unsigned char *dst = (unsigned char *)(which ? w->seats_max : w->seats_min);
    for (size_t s = 0; s < p->npass; s++) dst[p->pass[s]] = occ[s] ? 1 : 0;
}

void rq_enum_row_set(const plan *p, rq_overall_row *w, unsigned long long count, int exact, double min, double max,
                     const accum *A, const unsigned char *omin, const unsigned char *omax)
{
    w->distributions = count;
    w->exhaustive = exact;
    w->pi_min = min;
    w->pi_max = max;
    w->pi_mean = A->mean;
    w->pi_std = A->n > 0 ? sqrt(A->m2 / A->n) : 0.0;
    set_seats(p, w, 0, omin);
    set_seats(p, w, 1, omax);
}

/* ---- entry points ----------------------------------------------------------------- */

void rq_overall_options_init(rq_overall_options *o)
{
    memset(o, 0, sizeof *o);
    o->method = RQ_OVERALL_AUTO;
    o->exhaustive_max = 30;
    o->refactor_depth = 14;
    o->restarts = 16;
    o->samples = 256;
    o->seed = 20240521ull;
    o->conf = -1;
    o->budget_s = 3600;
}

/* The method of o for a cabin of npass passenger seats, and why (static
 * text); RQ_ERR_INPUT when an exhaustive run is out of reach. */
static rq_status choose_method(const rq_overall_options *o, size_t npass, rq_overall_method *method,
                               const char **why, char *err, size_t errlen)
{
    *method = o->method;
    *why = "asked for";
    if (*method == RQ_OVERALL_AUTO) {
        *method = npass <= o->exhaustive_max ? RQ_OVERALL_EXHAUSTIVE : RQ_OVERALL_SEARCH;
        *why = "auto";
    }
    if (*method == RQ_OVERALL_EXHAUSTIVE && npass > EXHAUSTIVE_LIMIT) {
        snprintf(err, errlen,
                 "an exhaustive overall rating of %zu passenger seats (2^%zu distributions) is out of reach; "
                 "use the search",
                 npass, npass);
        return RQ_ERR_INPUT;
    }
    return RQ_OK;
}

/* A duration for a message: seconds, minutes, hours, days or years. */
static void span(double s, char *buf, size_t n)
{
    if (s < 120) snprintf(buf, n, "%.2g s", s);
    else if (s < 7200) snprintf(buf, n, "%.3g min", s / 60);
    else if (s < 172800) snprintf(buf, n, "%.3g h", s / 3600);
    else if (s < 3.15576e7 * 2) snprintf(buf, n, "%.3g days", s / 86400);
    else snprintf(buf, n, "%.3g years", s / 3.15576e7);
}

/* The estimate of the chosen method: told to o->chosen, and a refusal when
 * it is over o->budget_s. */
static rq_status estimate(const plan *p, const rq_overall_options *o, rq_overall_method method, const char *why,
                          size_t nconf, size_t first, rq_overall_estimate *e, char *err, size_t errlen)
{
    rq_status rc = rq_enum_estimate(p, o, method, nconf, first, e, err, errlen);
    if (rc != RQ_OK) return rc;
    e->reason = why;
    if (o->chosen) o->chosen(o->ctx, e);
    if (o->budget_s > 0 && e->seconds > o->budget_s) {
        char t[32], b[32];
        span(e->seconds, t, sizeof t);
        span(o->budget_s, b, sizeof b);
        snprintf(err, errlen,
                 "the overall rating of %zu passenger seats by the %s would take about %s "
                 "(%.3g distributions, %zu configuration%s, %d thread%s), over the budget of %s; "
                 "raise the budget%s",
                 p->npass, method == RQ_OVERALL_EXHAUSTIVE ? "exhaustive enumeration" : "search", t,
                 e->distributions, nconf, nconf == 1 ? "" : "s", e->nthreads, e->nthreads == 1 ? "" : "s", b,
                 method == RQ_OVERALL_EXHAUSTIVE ? " or use the search" : " or lower the search's restarts and samples");
        return RQ_ERR_INPUT;
    }
    return RQ_OK;
}

/* Rate the configurations of ov with the plan p (method chosen); the
 * statistics' times from t0 (start) and t1 (plan ready). */
static rq_status overall_rate(const plan *p, const rq_overall_options *o, rq_overall *ov, double t0, double t1,
                              char *err, size_t errlen)
{
    /* The fresh solves are small (the interface size) and run on our own
     * threads: run the BLAS single-threaded (rq_blas_set_threads). */
    rq_status rc = ov->exhaustive ? rq_enum_exhaustive(p, o, ov, err, errlen) : rq_enum_search(p, o, ov, err, errlen);
    if (rc != RQ_OK) return rc;
    ov->stats.seconds = rq_enum_now() - t0;
    ov->stats.setup_seconds = t1 - t0;
    ov->stats.ns_per_distribution =
        ov->stats.distributions > 0 ? 1e9 * (ov->stats.seconds - ov->stats.setup_seconds) / ov->stats.distributions
                                    : 0.0;
    return RQ_OK;
}

rq_status rq_overall_run(const rq_study *st, const rq_overall_options *o_in, rq_overall **out, char *err,
                         size_t errlen)
{
    rq_overall_options dflt;
    if (!o_in) {
        rq_overall_options_init(&dflt);
        o_in = &dflt;
    }
    const rq_overall_options *o = o_in;
    *out = NULL;
    if (errlen) err[0] = '\0';
    if (st->psd || st->th) { /* issue 17: the enumeration rates harmonics only */
        snprintf(err, errlen, "the overall rating needs harmonic loads; these loads are %s",
                 st->psd ? "a spectrum" : "a time history");
        return RQ_ERR_INPUT;
    }
    if (o->conf >= 0 && (size_t)o->conf >= st->nconf) {
        snprintf(err, errlen, "the study has no configuration %ld", o->conf);
        return RQ_ERR_INPUT;
    }
    if (st->pi_point != RQ_PI_SEAT) { /* rating: {pi: ...} (issue 16): the enumeration rates the seat surface */
        snprintf(err, errlen, "the overall rating sums the seat surface's a_v; the study's rating asks for another "
                              "point value (pi:)");
        return RQ_ERR_INPUT;
    }
    double t0 = rq_enum_now();
    unsigned char *want = rq_calloc(st->nconf + 1, 1);
    if (!want) {
        snprintf(err, errlen, "out of memory");
        return RQ_ERR_NOMEM;
    }
    size_t nconf = 0;
    /* every configuration but those with harmonic optimal control, whose
     * forces change with the occupancy (issue 23; asked for by name, one is
     * refused with the reason) */
    for (size_t c = 0; c < st->nconf; c++)
        if ((o->conf < 0 && !rq_conf_hoc_count(st, c)) || (o->conf >= 0 && (size_t)o->conf == c)) {
            want[c] = 1;
            nconf++;
        }
    rq_interface *ifc = NULL;
    plan *p = NULL;
    rq_overall *ov = NULL;
    rq_overall_method method;
    rq_status rc = rq_interface_new(st, o->nthreads, &ifc, err, errlen);
    if (rc != RQ_OK) goto done;
    if ((rc = rq_enum_plan_new(st, ifc, want, &p, err, errlen)) != RQ_OK) goto done;
    double t1 = rq_enum_now();
    const char *why;
    if ((rc = choose_method(o, p->npass, &method, &why, err, errlen)) != RQ_OK) goto done;
    rc = RQ_ERR_NOMEM;
    if (!(ov = overall_new(p, nconf))) goto done;
    for (size_t c = 0, k = 0; c < st->nconf; c++)
        if (want[c]) ov->conf[k++] = c;
    if (nconf && (rc = estimate(p, o, method, why, nconf, ov->conf[0], &ov->estimate, err, errlen)) != RQ_OK)
        goto done;
    t1 = rq_enum_now();
    ov->exhaustive = method == RQ_OVERALL_EXHAUSTIVE;
    if ((rc = overall_rate(p, o, ov, t0, t1, err, errlen)) != RQ_OK) goto done;
    *out = ov;
    ov = NULL;
done:
    rq_overall_free(ov);
    rq_enum_plan_free(p);
    rq_interface_free(ifc);
    rq_free(want);
    if (rc == RQ_ERR_NOMEM && errlen && !err[0]) snprintf(err, errlen, "out of memory");
    return rc;
}

int rq_overall_interrupted(const rq_overall *ov) { return ov->interrupted; }
int rq_overall_exhaustive(const rq_overall *ov) { return ov->exhaustive; }
size_t rq_overall_passenger_count(const rq_overall *ov) { return ov->npass; }
size_t rq_overall_crew_count(const rq_overall *ov) { return ov->ncrew; }
size_t rq_overall_config_count(const rq_overall *ov) { return ov->nconf; }
size_t rq_overall_config(const rq_overall *ov, size_t k) { return ov->conf[k]; }

void rq_overall_get_row(const rq_overall *ov, size_t k, size_t n_p, rq_overall_row *row)
{
    *row = ov->row[k * (ov->npass + 1) + n_p];
}

void rq_overall_get_stats(const rq_overall *ov, rq_overall_stats *s) { *s = ov->stats; }
void rq_overall_get_estimate(const rq_overall *ov, rq_overall_estimate *e) { *e = ov->estimate; }

/* ---- internal: direct solves and the long Gray-code run ----------------------- */

static rq_status one_conf_plan(const rq_rt_study *st, const rq_interface *ifc, size_t conf, plan **p, char *err,
                               size_t errlen)
{
    unsigned char *want = rq_calloc(st->nconf + 1, 1);
    rq_status rc = RQ_ERR_NOMEM;
    if (want) {
        want[conf] = 1;
        rc = rq_enum_plan_new(st, ifc, want, p, err, errlen);
        rq_free(want);
    }
    if (rc == RQ_ERR_NOMEM && errlen && !err[0]) snprintf(err, errlen, "out of memory");
    return rc;
}

rq_status rq_overall_direct(const rq_study *st, const rq_interface *ifc, size_t conf, const unsigned char *occ_seat,
                            double *a_v, double *pi, char *err, size_t errlen)
{
    plan *p = NULL;
    work w;
    sbuf b = {0};
    unsigned char *occ = NULL;
    int have_w = 0;
    if (errlen) err[0] = '\0';
    rq_status rc = one_conf_plan(st, ifc, conf, &p, err, errlen);
    if (rc != RQ_OK) return rc;
    rc = RQ_ERR_NOMEM;
    occ = rq_calloc(p->npass + 1, 1);
    if (!occ || rq_enum_work_init(p, &w) != 0) goto done;
    have_w = 1;
    if (rq_enum_sbuf_init(p, p->mcols, &b) != 0) goto done;
    for (size_t s = 0; s < p->npass; s++) occ[s] = occ_seat[p->pass[s]] ? 1 : 0;
    if ((rc = rq_enum_fresh(p, conf, occ, p->mcols, &w, &b.s, err, errlen)) != RQ_OK) goto done;
    if (a_v)
        for (size_t s = 0; s < st->nseats; s++)
            a_v[s] = sqrt(rq_enum_seat_av2(p, &p->rs[s], st->seat[s].crew || occ_seat[s], b.s.rr, b.s.ri));
    *pi = rq_enum_rate_pi(p, &b.s, occ);
done:
    rq_free(b.mem);
    if (have_w) rq_enum_work_free(&w);
    rq_free(occ);
    rq_enum_plan_free(p);
    if (rc == RQ_ERR_NOMEM && errlen && !err[0]) snprintf(err, errlen, "out of memory");
    return rc;
}

rq_status rq_overall_gray_drift(const rq_study *st, const rq_interface *ifc, size_t conf, unsigned long long steps,
                                unsigned long long check_every, unsigned long long refactor_every, double *max_drift,
                                double *ns_update, char *err, size_t errlen)
{
    plan *p = NULL;
    work w;
    sbuf S = {0}, T = {0};
    unsigned char *occ = NULL;
    int have_w = 0;
    *max_drift = 0;
    if (ns_update) *ns_update = 0;
    if (errlen) err[0] = '\0';
    rq_status rc = one_conf_plan(st, ifc, conf, &p, err, errlen);
    if (rc != RQ_OK) return rc;
    rc = RQ_ERR_NOMEM;
    size_t m = p->npass;
    occ = rq_calloc(m + 1, 1);
    if (!occ || rq_enum_work_init(p, &w) != 0) goto done;
    have_w = 1;
    if (rq_enum_sbuf_init(p, 0, &S) != 0 || rq_enum_sbuf_init(p, 0, &T) != 0) goto done;
    if ((rc = rq_enum_fresh(p, conf, occ, 0, &w, &S.s, err, errlen)) != RQ_OK || m == 0) goto done;
    double tup = 0;
    unsigned long long period = m >= 63 ? 0 : 1ull << m;
    for (unsigned long long t = 1; t <= steps; t++) {
        unsigned long long u = period ? t % period : t;
        size_t s = u ? (size_t)__builtin_ctzll(u) : m - 1;
        if (s >= m) s = m - 1;
        int sign = occ[s] ? -1 : +1;
        occ[s] ^= 1;
        double t1 = rq_enum_now();
        if ((rc = rq_enum_change(p, conf, &S.s, s, sign, occ, &w, err, errlen)) != RQ_OK) goto done;
        tup += rq_enum_now() - t1;
        int checked = 0;
        if (check_every && t % check_every == 0) {
            if ((rc = rq_enum_fresh(p, conf, occ, 0, &w, &T.s, err, errlen)) != RQ_OK) goto done;
            double d = rq_enum_resp_diff(p, &S.s, &T.s), a = rq_enum_rate_pi(p, &S.s, occ), b = rq_enum_rate_pi(p, &T.s, occ);
            d = fmax(d, b > 0 ? fabs(a - b) / b : fabs(a - b));
            *max_drift = fmax(*max_drift, d);
            checked = 1;
        }
        if (refactor_every && t % refactor_every == 0) {
            if (!checked && (rc = rq_enum_fresh(p, conf, occ, 0, &w, &T.s, err, errlen)) != RQ_OK) goto done;
            sbuf x = S;
            S = T;
            T = x;
        }
    }
    if (ns_update && steps) *ns_update = 1e9 * tup / (double)steps;
    rc = RQ_OK;
done:
    rq_free(S.mem);
    rq_free(T.mem);
    if (have_w) rq_enum_work_free(&w);
    rq_free(occ);
    rq_enum_plan_free(p);
    if (rc == RQ_ERR_NOMEM && errlen && !err[0]) snprintf(err, errlen, "out of memory");
    return rc;
}

rq_status rq_overall_time_fresh(const rq_study *st, const rq_interface *ifc, size_t conf, size_t n,
                                unsigned long long seed, double *ns, double *checksum, char *err, size_t errlen)
{
    plan *p = NULL;
    work w;
    sbuf b = {0};
    unsigned char *occ = NULL;
    size_t *idx = NULL;
    int have_w = 0;
    *ns = 0;
    *checksum = 0;
    if (errlen) err[0] = '\0';
    rq_status rc = one_conf_plan(st, ifc, conf, &p, err, errlen);
    if (rc != RQ_OK) return rc;
    rc = RQ_ERR_NOMEM;
    occ = rq_calloc(p->npass + 1, 1);
    idx = rq_malloc((p->npass + 1) * sizeof *idx);
    if (!occ || !idx || rq_enum_work_init(p, &w) != 0) goto done;
    have_w = 1;
    if (rq_enum_sbuf_init(p, p->mcols, &b) != 0) goto done;
    uint64_t rng = seed;
    double t0 = rq_enum_now();
    for (size_t k = 0; k < n; k++) {
        size_t np = p->npass ? (size_t)(rq_enum_splitmix(&rng) % (uint64_t)(p->npass + 1)) : 0;
        rq_enum_random_occ(&rng, p->npass, np, occ, idx);
        if ((rc = rq_enum_fresh(p, conf, occ, p->mcols, &w, &b.s, err, errlen)) != RQ_OK) break;
        *checksum += rq_enum_rate_pi(p, &b.s, occ);
    }
    double t = rq_enum_now() - t0;
    if (rc == RQ_ERR_NOMEM) goto done;
    if (rc == RQ_OK || n == 0) {
        rc = RQ_OK;
        *ns = n ? 1e9 * t / (double)n : 0.0;
    }
done:
    rq_free(b.mem);
    if (have_w) rq_enum_work_free(&w);
    rq_free(occ);
    rq_free(idx);
    rq_enum_plan_free(p);
    if (rc == RQ_ERR_NOMEM && errlen && !err[0]) snprintf(err, errlen, "out of memory");
    return rc;
}
