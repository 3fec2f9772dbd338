/*
 * enumerate_estimate.c — what an overall rating will cost, before it runs.
 *
 * The work of either method is counted from the cabin alone (passenger
 * seats N_s, configurations, the search's restarts R and samples K) and
 * priced with the measured cost of its parts on the prepared plan: one
 * fresh solve (rating columns only, and with every column), one swap
 * evaluation of the search, one committed update, one leaf of the
 * Gray-code walk.  The counts:
 *
 *   exhaustive, per configuration: 2^N_s leaves, each about two updates of
 *     the response rows plus its rating (enumerate_gray.c), and a fresh
 *     solve per 2^refactor_depth leaves and per task;
 *   search, per configuration and n_p with C(N_s, n_p) > K: K fresh solves
 *     for the samples and 2R local searches, each a fresh solve and I
 *     steepest-descent steps of n_p (N_s - n_p) swap evaluations and two
 *     updates, with a fresh solve every SEARCH_REFACTOR moves; rows with
 *     C(N_s, n_p) <= K cost C(N_s, n_p) fresh solves.
 *
 * I, the number of steps of a descent, is not known in advance.  From a
 * uniformly random start, the expected number of seats a start shares with
 * any fixed n_p-set is n_p^2 / N_s, so a descent that moves straight to its
 * local optimum takes n_p (N_s - n_p) / N_s moves; the estimate uses
 * I = 1 + n_p (N_s - n_p) / N_s (the last step finds no improvement), which
 * matched the step counts of 40- and 80-seat cabins within 15 %.  The
 * bound uses the search's cap, 4 N_s + 16 steps.
 *
 * The timings make the estimate depend on the machine; the method chosen
 * and the results do not (auto chooses by seat count, and a run over the
 * budget is refused, never shortened).
 */
#include <math.h>
#include <stdio.h>
#include <string.h>

#include "enumerate_internal.h"
#include "mem.h"
#include "pool.h"

#define CAL_MIN_S 2e-3     /* time each part for at least this long */
#define CAL_MAX_REPS 200
#define CAL_SWAP_S 1e-2    /* the swap, the inner loop of the search */
#define CAL_SWAPS 20000

/* Seconds per call of one timed part: repeat until CAL_MIN_S or the cap. */
typedef struct cal {
    double fresh_r, fresh_full, swap, change, leaf;
} cal;

static rq_status calibrate(const plan *p, size_t conf, cal *c, char *err, size_t errlen)
{
    size_t m = p->npass;
    work w;
    sbuf S = {0}, T = {0}, R = {0};
    unsigned char *occ = rq_calloc(m + 1, 1);
    double *scr = rq_malloc_array(4 * p->nh * p->nrows + 2 * rq_enum_kmax(p) * p->nrows + 1, sizeof *scr);
    int have_w = 0;
    rq_status rc = RQ_ERR_NOMEM;
    memset(c, 0, sizeof *c);
    if (!occ || !scr || rq_enum_work_init(p, &w) != 0) goto done;
    have_w = 1;
    if (rq_enum_sbuf_init(p, 0, &S) != 0 || rq_enum_sbuf_init(p, 0, &T) != 0 ||
        rq_enum_sbuf_init(p, p->mcols, &R) != 0)
        goto done;
    for (size_t s = 0; s < m; s++) occ[s] = s < m / 2;
    double t0 = rq_enum_now();
    if ((rc = rq_enum_fresh(p, conf, occ, 0, &w, &S.s, err, errlen)) != RQ_OK) goto done;
    c->fresh_full = rq_enum_now() - t0;
    unsigned n = 0;
    t0 = rq_enum_now();
    do {
        if ((rc = rq_enum_fresh(p, conf, occ, p->mcols, &w, &R.s, err, errlen)) != RQ_OK) goto done;
    } while (++n < CAL_MAX_REPS && rq_enum_now() - t0 < CAL_MIN_S);
    c->fresh_r = (rq_enum_now() - t0) / n;
    if (m >= 2) {
        /* swaps in the order of a descent's step: every passenger to every
         * empty seat in turn, so the columns come from memory as they do */
        size_t i = 0, j = m / 2;
        int ok;
        c->swap = HUGE_VAL;
        for (int rep = 0; rep < 3; rep++) { /* the least of three: other jobs only slow it */
            n = 0;
            t0 = rq_enum_now();
            do {
                (void)rq_enum_swap_eval(p, &S.s, i, j, occ, &w, scr, &ok);
                if (++j == m) {
                    j = m / 2;
                    if (++i == m / 2) i = 0;
                }
            } while (++n < CAL_SWAPS && rq_enum_now() - t0 < CAL_SWAP_S);
            c->swap = fmin(c->swap, (rq_enum_now() - t0) / n);
        }
    }
    if (m >= 1) {
        /* a committed update of every column: seat the last seat, vacate it */
        size_t j = m - 1;
        n = 0;
        t0 = rq_enum_now();
        do {
            occ[j] = 1;
            if ((rc = rq_enum_change(p, conf, &S.s, j, +1, occ, &w, err, errlen)) != RQ_OK) goto done;
            occ[j] = 0;
            if ((rc = rq_enum_change(p, conf, &S.s, j, -1, occ, &w, err, errlen)) != RQ_OK) goto done;
            n += 2;
        } while (n < CAL_MAX_REPS && rq_enum_now() - t0 < CAL_MIN_S);
        c->change = (rq_enum_now() - t0) / n;
        /* a leaf of the walk: about two updates of the rows, and a rating */
        double acc = 0;
        n = 0;
        t0 = rq_enum_now();
        do {
            occ[j] = 1;
            if (rq_enum_update(p, &S.s, j, +1, p->mcols, &R.s, &w) == 0) acc += rq_enum_rate_pi(p, &R.s, occ);
            occ[j] = 0;
        } while (++n < CAL_MAX_REPS && rq_enum_now() - t0 < CAL_MIN_S);
        double upd = (rq_enum_now() - t0) / n;
        n = 0;
        t0 = rq_enum_now();
        do acc += rq_enum_rate_pi(p, &S.s, occ);
        while (++n < CAL_MAX_REPS && rq_enum_now() - t0 < CAL_MIN_S);
        double rate = (rq_enum_now() - t0) / n;
        c->leaf = 2 * (upd > rate ? upd - rate : 0) + rate;
        volatile double sink = acc; /* keep the timed ratings */
        (void)sink;
    }
    rc = RQ_OK;
done:
    rq_free(S.mem);
    rq_free(T.mem);
    rq_free(R.mem);
    if (have_w) rq_enum_work_free(&w);
    rq_free(occ);
    rq_free(scr);
    if (rc == RQ_ERR_NOMEM && errlen && !err[0]) snprintf(err, errlen, "out of memory");
    return rc;
}

/* Work of one configuration: CPU seconds (expected, and with every descent
 * at its cap), distributions and fresh solves. */
static void count_exhaustive(const plan *p, const rq_overall_options *o, const cal *c, double *cpu, double *dist,
                             double *fresh)
{
    size_t m = p->npass;
    unsigned R = o->refactor_depth ? o->refactor_depth : 14;
    if (R > 30) R = 30;
    double leaves = ldexp(1.0, (int)m);
    size_t df = m > R ? m - R : 0, t = df < 10 ? df : 10;
    *fresh = (m > R ? ldexp(1.0, (int)(m - R)) : 1.0) + ldexp(1.0, (int)t);
    *dist = leaves;
    *cpu = leaves * c->leaf + *fresh * c->fresh_full;
}

static void count_search(const plan *p, const rq_overall_options *o, const cal *c, double *cpu, double *cpu_max,
                         double *dist, double *fresh)
{
    size_t m = p->npass;
    double R = o->restarts ? o->restarts : 16, K = o->samples ? o->samples : 256;
    *cpu = *cpu_max = *dist = *fresh = 0;
    for (size_t n = 0; n <= m; n++) {
        double tot = rq_enum_binom(m, n);
        if (tot <= K) {
            *dist += tot;
            *fresh += tot;
            *cpu += tot * c->fresh_r;
            *cpu_max += tot * c->fresh_r;
            continue;
        }
        *dist += K;
        *fresh += K;
        *cpu += K * c->fresh_r;
        *cpu_max += K * c->fresh_r;
        if (n == 0 || n == m) continue;
        double nb = (double)n * (double)(m - n), steps = 1 + nb / (double)m, cap = 4.0 * (double)m + 16;
        double per = c->fresh_full + steps * (nb * c->swap + 2 * c->change) + steps / 16 * c->fresh_full;
        double per_max = c->fresh_full + cap * (nb * c->swap + 2 * c->change) + cap / 16 * c->fresh_full;
        *dist += 2 * R * (1 + steps * nb);
        *fresh += 2 * R * (1 + steps / 16);
        *cpu += 2 * R * per;
        *cpu_max += 2 * R * per_max;
    }
}

rq_status rq_enum_estimate(const plan *p, const rq_overall_options *o, rq_overall_method method, size_t nconf,
                           size_t first_conf, rq_overall_estimate *e, char *err, size_t errlen)
{
    cal c;
    memset(e, 0, sizeof *e);
    e->method = method;
    e->passengers = p->npass;
    e->configurations = nconf;
    rq_status rc = calibrate(p, first_conf, &c, err, errlen);
    if (rc != RQ_OK) return rc;
    double cpu, cpu_max, dist, fresh;
    if (method == RQ_OVERALL_EXHAUSTIVE) {
        count_exhaustive(p, o, &c, &cpu, &dist, &fresh);
        cpu_max = cpu;
        e->part_seconds = c.leaf;
    } else {
        count_search(p, o, &c, &cpu, &cpu_max, &dist, &fresh);
        e->part_seconds = c.swap;
    }
    /* the busiest worker's share; the tasks are many and small */
    e->nthreads = (int)rq_pool_workers(o->nthreads, 1u << 20);
    double nt = e->nthreads;
    e->distributions = dist * (double)nconf;
    e->fresh_solves = fresh * (double)nconf;
    e->seconds = cpu * (double)nconf / nt;
    e->seconds_max = cpu_max * (double)nconf / nt;
    e->fresh_seconds = c.fresh_full;
    return RQ_OK;
}
