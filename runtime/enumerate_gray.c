/*
 * enumerate_gray.c — the exhaustive overall rating: every seating
 * distribution of every configuration, as a Gray-code walk.
 *
 * The 2^N_s distributions are the leaves of the depth-first walk of the
 * binary tree "seat 0, seat 1, ... empty or occupied", children ordered so
 * that the leaves come in binary-reflected Gray-code order (consecutive
 * distributions differ by one occupant).  A node at depth d keeps only the
 * columns of the undecided seats d..N_s-1; its "empty" child is a view of
 * the same memory, its "occupied" child one update of the remaining columns
 * (enumerate_solve.c), so a leaf costs about 2 x rows complex multiply-adds
 * on average (sum_j j 2^-j = 2) plus its rating.  Every block of
 * 2^refactor_depth leaves starts from a fresh solve (refactorisation), so a
 * leaf is at most refactor_depth updates away from a factored system; one
 * fully occupied leaf of each task is re-solved from scratch and the
 * relative difference kept as the measured drift.
 *
 * The tree is cut at a depth fixed by N_s alone into tasks; each task's
 * statistics per n_p (count, shifted sums, extremes with their seat masks)
 * are kept apart and reduced in task order.
 */
#include <math.h>
#include <stdio.h>
#include <string.h>

#include "enumerate_internal.h"
#include "mem.h"

#define TASK_DEPTH_MAX 10       /* at most 1024 tasks per configuration */

/* Per task and n_p: count, sums of (PI - shift) and its square (shift: the
 * task's first PI), extremes with their masks. */
typedef struct npstat {
    unsigned long long n, amin, amax;
    double shift, s1, s2, min, max;
} npstat;

static void stat_add(npstat *t, double pi, unsigned long long mask)
{
    if (t->n == 0) {
        t->shift = pi;
        t->min = t->max = pi;
        t->amin = t->amax = mask;
    } else {
        if (pi < t->min || (pi == t->min && mask < t->amin)) {
            t->min = pi;
            t->amin = mask;
        }
        if (pi > t->max || (pi == t->max && mask < t->amax)) {
            t->max = pi;
            t->amax = mask;
        }
    }
    t->n++;
    double d = pi - t->shift;
    t->s1 += d;
    t->s2 += d * d;
}

static void accum_stat(accum *A, const npstat *t)
{
    if (!t->n) return;
    double n = (double)t->n, m2 = t->s2 - t->s1 * t->s1 / n;
    rq_enum_accum_add(A, n, t->shift + t->s1 / n, m2 > 0 ? m2 : 0);
}

typedef struct xjob {
    const size_t *confs;
    size_t nconf;
    size_t t;                /* task depth: 2^t tasks per configuration */
    size_t df;               /* fresh-solve depth */
    npstat *stat;            /* per task: npass + 1 */
    double *drift;           /* per task */
    unsigned long long *checks;
    sbuf **buf;              /* per worker: depth 0 … npass */
    sbuf *check;             /* per worker: responses only */
    unsigned char **occ;     /* per worker */
    unsigned char *ext;      /* the reduction's seat sets of the extremes */
} xjob;

typedef struct walker {
    pool *pl;
    const plan *p;
    xjob *job;
    size_t conf, task, wid;
    work *w;
    sbuf *buf;
    unsigned char *occ;
    npstat *stat;
    unsigned long long leaves;
    double drift;
    unsigned long long checks;
    int checked;
    rq_status rc;
    int stopped;
} walker;

static void walk_fail(walker *k, rq_status rc, const char *msg)
{
    k->rc = rc;
    rq_enum_fail(k->pl, k->task, rc, msg);
}

/* a_v^2 of a seat in the straight-line form (plan->fast): once per seated
 * person per leaf, so inline, keeping the leaf's sum in a register. */
static inline double frate_av2(const frate *f, const double *rr, const double *ri)
{
    double vr = rr[f->z], vi = ri[f->z];
    double zr = f->cr * vr - f->ci * vi, zi = f->cr * vi + f->ci * vr;
    double xr = rr[f->x], xi = ri[f->x], yr = rr[f->y], yi = ri[f->y];
    return zr * zr + zi * zi + f->wx2 * (xr * xr + xi * xi) + f->wy2 * (yr * yr + yi * yi);
}

static void leaf(walker *k, const state *S, unsigned long long mask, size_t np)
{
    const plan *p = k->p;
    double sum = 0;
    if (p->fast) {
        for (size_t c = 0; c < p->ncrew; c++) sum += frate_av2(&p->fr[p->crew[c]], S->rr, S->ri);
        for (unsigned long long m = mask; m; m &= m - 1)
            sum += frate_av2(&p->fr[p->pass[__builtin_ctzll(m)]], S->rr, S->ri);
    } else {
        for (size_t c = 0; c < p->ncrew; c++) sum += rq_enum_seat_av2(p, &p->rs[p->crew[c]], 1, S->rr, S->ri);
        for (unsigned long long m = mask; m; m &= m - 1)
            sum += rq_enum_seat_av2(p, &p->rs[p->pass[__builtin_ctzll(m)]], 1, S->rr, S->ri);
    }
    size_t n = np + p->ncrew;
    double pi = n ? sqrt(sum) / (double)n : 0.0;
    stat_add(&k->stat[np], pi, mask);
    k->leaves++;
    if (k->pl->o->visit) k->pl->o->visit(k->pl->o->ctx, k->conf, mask, pi);
    /* drift: the task's first leaf that is fully occupied below the last
     * fresh solve (the longest chain of updates) against a fresh solve */
    size_t d0 = k->job->df > k->job->t ? k->job->df : k->job->t; /* npass <= 40 */
    unsigned long long below = ((1ull << p->npass) - 1) & ~((1ull << d0) - 1);
    if (!k->checked && p->npass > d0 && (mask & below) == below) {
        k->checked = 1;
        char err[512] = "";
        const state *C = &k->job->check[k->wid].s;
        rq_status rc = rq_enum_fresh(p, k->conf, k->occ, p->mcols, k->w, C, err, sizeof err);
        if (rc != RQ_OK) {
            walk_fail(k, rc, err);
            return;
        }
        double d = rq_enum_resp_diff(p, S, C), pf = rq_enum_rate_pi(p, C, k->occ);
        double dp = pf > 0 ? fabs(pi - pf) / pf : fabs(pi - pf);
        k->drift = fmax(k->drift, fmax(d, dp));
        k->checks++;
    }
}

/* The state of the child at depth d + 1 (k->occ set) from scratch into
 * next: 0, or -1 with the failure recorded. */
static int fresh_child(walker *k, size_t d, const state *next)
{
    char err[512] = "";
    rq_status rc = rq_enum_fresh(k->p, k->conf, k->occ, k->p->cstart[d + 1], k->w, next, err, sizeof err);
    if (rc == RQ_OK) return 0;
    walk_fail(k, rc, err);
    return -1;
}

/* Depth-first walk below a node at depth d with state S; leaves in Gray
 * order (children: bit = parity first, then its complement). */
static void dfs(walker *k, size_t d, const state *S, int parity, unsigned long long mask, size_t np)
{
    const plan *p = k->p;
    if (k->rc != RQ_OK || k->stopped) return;
    if (d == p->npass) {
        leaf(k, S, mask, np);
        return;
    }
    for (int pass = 0; pass < 2; pass++) {
        int bit = pass ? !parity : parity;
        k->occ[d] = (unsigned char)bit;
        state C;
        const state *next = &k->buf[d + 1].s;
        if (d + 1 == k->job->df && d + 1 > k->job->t) {
            if (rq_enum_pool_stop(k->pl)) {
                k->stopped = 1;
                break;
            }
            if (fresh_child(k, d, next) != 0) break;
            C = *next;
        } else if (!bit || p->ks[d] == 0) {
            C = *S;
            size_t drop = p->cstart[d + 1] - p->cstart[d];
            C.xr += drop * p->nrows;
            C.xi += drop * p->nrows;
            C.col0 = p->cstart[d + 1];
        } else {
            if (rq_enum_update(p, S, d, +1, p->cstart[d + 1], next, k->w) != 0) {
                k->w->fallbacks++;
                if (fresh_child(k, d, next) != 0) break;
            }
            C = *next;
        }
        dfs(k, d + 1, &C, parity ^ bit, bit ? mask | (1ull << d) : mask, np + (size_t)bit);
        if (k->rc != RQ_OK || k->stopped) break;
    }
    k->occ[d] = 0;
}

static rq_status xtask(pool *pl, size_t task, size_t wid)
{
    const plan *p = pl->p;
    xjob *job = pl->job;
    size_t per = (size_t)1 << job->t, ci = task / per, kk = task % per;
    walker k = {pl, p, job, job->confs[ci], task, wid, &pl->w[wid], job->buf[wid], job->occ[wid],
                job->stat + task * (p->npass + 1), 0, 0, 0, 0, RQ_OK, 0};
    memset(k.occ, 0, p->npass + 1);
    unsigned long long g = kk ^ (kk >> 1), mask = 0;
    size_t np = 0;
    for (size_t s = 0; s < job->t; s++)
        if ((g >> (job->t - 1 - s)) & 1) {
            k.occ[s] = 1;
            mask |= 1ull << s;
            np++;
        }
    char err[512] = "";
    const state *root = &k.buf[job->t].s;
    rq_status rc = rq_enum_fresh(p, k.conf, k.occ, p->cstart[job->t], k.w, root, err, sizeof err);
    if (rc != RQ_OK) {
        rq_enum_fail(pl, task, rc, err);
        return rc;
    }
    dfs(&k, job->t, root, (int)(kk & 1), mask, np);
    for (size_t s = 0; s < job->t; s++) k.occ[s] = 0;
    atomic_fetch_add(&pl->evaluated, k.leaves);
    job->drift[task] = k.drift;
    job->checks[task] = k.checks;
    return k.rc;
}

/* Per task: statistics, drift, checks; per worker: the states of every
 * depth below the tasks' root, the drift check's responses, an occupancy.
 * -1 when out of memory (gray_free releases what was allocated). */
static int gray_alloc(const plan *p, xjob *job, size_t ntask, size_t nworkers)
{
    size_t m = p->npass;
    job->stat = rq_calloc(ntask * (m + 1) + 1, sizeof *job->stat);
    job->drift = rq_calloc(ntask + 1, sizeof *job->drift);
    job->checks = rq_calloc(ntask + 1, sizeof *job->checks);
    job->buf = rq_calloc(nworkers, sizeof *job->buf);
    job->check = rq_calloc(nworkers, sizeof *job->check);
    job->occ = rq_calloc(nworkers, sizeof *job->occ);
    if (!job->stat || !job->drift || !job->checks || !job->buf || !job->check || !job->occ) return -1;
    for (size_t i = 0; i < nworkers; i++) {
        job->buf[i] = rq_calloc(m + 2, sizeof *job->buf[i]);
        job->occ[i] = rq_calloc(m + 1, 1);
        if (!job->buf[i] || !job->occ[i] || rq_enum_sbuf_init(p, p->mcols, &job->check[i]) != 0) return -1;
        for (size_t d = job->t; d <= m; d++)
            if (rq_enum_sbuf_init(p, p->cstart[d], &job->buf[i][d]) != 0) return -1;
    }
    job->ext = rq_calloc(2 * (m + 1), 1);
    return job->ext ? 0 : -1;
}

static void gray_free(const plan *p, xjob *job, size_t nworkers)
{
    if (job->buf)
        for (size_t i = 0; i < nworkers; i++) {
            if (job->buf[i])
                for (size_t d = 0; d <= p->npass; d++) rq_free(job->buf[i][d].mem);
            rq_free(job->buf[i]);
            if (job->check) rq_free(job->check[i].mem);
            if (job->occ) rq_free(job->occ[i]);
        }
    else if (job->check)
        for (size_t i = 0; i < nworkers; i++) rq_free(job->check[i].mem);
    rq_free(job->buf);
    rq_free(job->check);
    rq_free(job->occ);
    rq_free(job->ext);
    rq_free(job->stat);
    rq_free(job->drift);
    rq_free(job->checks);
}

/* The extremes of best and t (one task's) into best: the smaller PI, or on
 * a tie the smaller seat mask, as the walk itself decides. */
static void extremes_merge(npstat *best, const npstat *t)
{
    if (!best->n || t->min < best->min || (t->min == best->min && t->amin < best->amin)) {
        best->min = t->min;
        best->amin = t->amin;
    }
    if (!best->n || t->max > best->max || (t->max == best->max && t->amax < best->amax)) {
        best->max = t->max;
        best->amax = t->amax;
    }
    best->n += t->n;
}

/* The rows of ov from the tasks' statistics, reduced in task order (per
 * tasks per configuration). */
static void gray_reduce(const plan *p, const xjob *job, rq_overall *ov, size_t per, size_t ntask)
{
    size_t m = p->npass;
    unsigned char *omin = job->ext, *omax = job->ext + m + 1;
    for (size_t ci = 0; ci < ov->nconf; ci++)
        for (size_t n = 0; n <= m; n++) {
            accum A = {0, 0, 0};
            npstat best = {0};
            for (size_t kk = 0; kk < per; kk++) {
                const npstat *t = &job->stat[(ci * per + kk) * (m + 1) + n];
                if (!t->n) continue;
                accum_stat(&A, t);
                extremes_merge(&best, t);
            }
            for (size_t s = 0; s < m; s++) {
                omin[s] = (best.amin >> s) & 1;
                omax[s] = (best.amax >> s) & 1;
            }
            rq_enum_row_set(p, &ov->row[ci * (m + 1) + n], best.n, 1, best.min, best.max, &A, omin, omax);
        }
    for (size_t t = 0; t < ntask; t++) {
        ov->stats.max_drift = fmax(ov->stats.max_drift, job->drift[t]);
        ov->stats.drift_checks += job->checks[t];
    }
}

rq_status rq_enum_exhaustive(const plan *p, const rq_overall_options *o, rq_overall *ov, char *err, size_t errlen)
{
    size_t m = p->npass;
    unsigned R = o->refactor_depth ? o->refactor_depth : 14;
    if (R > 30) R = 30;
    xjob job = {0};
    job.confs = ov->conf;
    job.nconf = ov->nconf;
    job.df = m > R ? m - R : 0;
    job.t = job.df < TASK_DEPTH_MAX ? job.df : TASK_DEPTH_MAX;
    size_t per = (size_t)1 << job.t, ntask = per * ov->nconf;
    pool pl;
    rq_status rc = RQ_ERR_NOMEM;
    if (rq_enum_pool_init(&pl, p, o, ntask, "exhaustive") != 0) goto done;
    pl.fn = xtask;
    pl.job = &job;
    if (gray_alloc(p, &job, ntask, pl.nworkers) != 0) goto done;
    rc = rq_enum_pool_run(&pl);
    if (rc != RQ_OK) {
        snprintf(err, errlen, "%s", pl.err);
        goto done;
    }
    ov->interrupted = pl.stopped;
    gray_reduce(p, &job, ov, per, ntask);
    rq_enum_pool_stats(&pl, ov, m > R ? 1u << R : 1u << m);
    rc = RQ_OK;
done:
    gray_free(p, &job, pl.nworkers);
    rq_enum_pool_free(&pl);
    if (rc == RQ_ERR_NOMEM && errlen && !err[0]) snprintf(err, errlen, "out of memory");
    return rc;
}
