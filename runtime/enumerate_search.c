/*
 * enumerate_search.c — the overall rating of cabins too large to enumerate.
 *
 * Per configuration and n_p: when C(N_s, n_p) is within the sample count,
 * every distribution (fresh solves, in lexicographic order of the seat
 * sets); otherwise seeded uniform random distributions for the mean and
 * spread, and local searches from seeded random starts for the extremes,
 * each a steepest descent (or ascent) over the swap neighbourhood — move one
 * passenger to an empty seat: two updates, evaluated without committing —
 * refactorised every SEARCH_REFACTOR moves.  It does not prove optimality:
 * the results say exhaustive = false.  Each task's random stream is fixed by
 * the seed and the task, so results do not depend on the thread count.
 */
#include <math.h>
#include <stdio.h>
#include <string.h>

#include "enumerate_internal.h"
#include "mem.h"

#define SEARCH_REFACTOR 16      /* committed moves between fresh solves */
#define SAMPLE_BLOCK 32         /* random distributions per sampling task */

typedef struct sres {
    unsigned long long evals, n;
    double shift, s1, s2, min, max;
    unsigned char *omin, *omax; /* per passenger seat */
    int any;
} sres;

/* a < b as passenger masks (bit i = seat i), the exhaustive tie-break */
static int occ_less(const unsigned char *a, const unsigned char *b, size_t n)
{
    for (size_t i = n; i-- > 0;)
        if (a[i] != b[i]) return a[i] < b[i];
    return 0;
}

static void sres_extreme(sres *r, double pi, const unsigned char *occ, size_t n)
{
    if (!r->any || pi < r->min || (pi == r->min && occ_less(occ, r->omin, n))) {
        r->min = pi;
        memcpy(r->omin, occ, n);
    }
    if (!r->any || pi > r->max || (pi == r->max && occ_less(occ, r->omax, n))) {
        r->max = pi;
        memcpy(r->omax, occ, n);
    }
    r->any = 1;
}

static void sres_sample(sres *r, double pi)
{
    if (r->n == 0) r->shift = pi;
    r->n++;
    double d = pi - r->shift;
    r->s1 += d;
    r->s2 += d * d;
}

typedef struct sdesc {
    size_t ci, n;
    int kind;        /* 0 samples, 1 every distribution, 2 minimise, 3 maximise */
    size_t idx;
} sdesc;

typedef struct sjob {
    const size_t *confs;
    sdesc *desc;
    sres *res;
    unsigned restarts, samples;
    unsigned long long seed;
    sbuf *full, *alt;        /* per worker: full states */
    double **scratch;        /* per worker */
    size_t **idx;            /* per worker */
    unsigned char **occ;     /* per worker */
    double *drift;           /* per task */
    unsigned long long *checks;
    unsigned char *omem;     /* the tasks' seat sets of their extremes, and one more */
    size_t nt, cap;          /* tasks, and the room for them */
} sjob;

uint64_t rq_enum_splitmix(uint64_t *x)
{
    uint64_t z = (*x += 0x9E3779B97F4A7C15ull);
    z = (z ^ (z >> 30)) * 0xBF58476D1CE4E5B9ull;
    z = (z ^ (z >> 27)) * 0x94D049BB133111EBull;
    return z ^ (z >> 31);
}

/* n seats out of m, uniformly (partial Fisher–Yates); idx is scratch. */
void rq_enum_random_occ(uint64_t *rng, size_t m, size_t n, unsigned char *occ, size_t *idx)
{
    for (size_t i = 0; i < m; i++) {
        idx[i] = i;
        occ[i] = 0;
    }
    for (size_t i = 0; i < n; i++) {
        size_t j = i + (size_t)(rq_enum_splitmix(rng) % (uint64_t)(m - i));
        size_t t = idx[i];
        idx[i] = idx[j];
        idx[j] = t;
        occ[idx[i]] = 1;
    }
}

/* Harmonic h of vacating passenger seat i of S without committing: the
 * response (rr, ri) into (o1r, o1i), and seat j's kj columns (yr, yi)
 * updated into x1 (2 kj nr), yr and yi then pointing there.  g: the
 * workspace's K-sized blocks.  -1 when ill-conditioned. */
static int vacate_h(const plan *p, const state *S, size_t i, size_t h, size_t kj, const double **yr,
                    const double **yi, double *o1r, double *o1i, double *x1, rq_cplx *g, size_t K)
{
    size_t nr = p->nrows, ki = p->ks[i], ci0 = p->cstart[i];
    const double *rr = S->rr + h * nr, *ri = S->ri + h * nr;
    rq_cplx *Gm = g, *M = g + K * K, *coef = g + 2 * K * K;
    const double *xr[KMAX], *xi[KMAX];
    if (!ki) {
        memcpy(o1r, rr, nr * sizeof *o1r);
        memcpy(o1i, ri, nr * sizeof *o1i);
        return 0;
    }
    for (size_t a = 0; a < ki; a++) {
        xr[a] = col_r(p, S, h, ci0 + a);
        xi[a] = col_i(p, S, h, ci0 + a);
    }
    if (rq_enum_gamma(p, i, -1, h, xr, xi, Gm, M) != 0) return -1;
    rq_enum_gcoef(p, ci0, ki, Gm, rr, ri, coef);
    rq_enum_axpy(nr, ki, xr, xi, coef, rr, ri, o1r, o1i, 1);
    for (size_t b = 0; b < kj; b++) {
        rq_enum_gcoef(p, ci0, ki, Gm, yr[b], yi[b], coef);
        double *dr = x1 + 2 * b * nr, *di = dr + nr;
        rq_enum_axpy(nr, ki, xr, xi, coef, yr[b], yi[b], dr, di, 1);
        yr[b] = dr;
        yi[b] = di;
    }
    return 0;
}

/* Harmonic h of seating passenger seat j after vacate_h: the response
 * (o1r, o1i) into (o2r, o2i) through j's updated columns (yr, yi).  -1
 * when ill-conditioned. */
static int seat_h(const plan *p, size_t j, size_t h, const double *const *yr, const double *const *yi,
                  const double *o1r, const double *o1i, double *o2r, double *o2i, rq_cplx *g, size_t K)
{
    size_t nr = p->nrows, kj = p->ks[j], cj0 = p->cstart[j];
    rq_cplx *Gm = g, *M = g + K * K, *coef = g + 2 * K * K;
    if (!kj) {
        memcpy(o2r, o1r, nr * sizeof *o2r);
        memcpy(o2i, o1i, nr * sizeof *o2i);
        return 0;
    }
    if (rq_enum_gamma(p, j, +1, h, yr, yi, Gm, M) != 0) return -1;
    rq_enum_gcoef(p, cj0, kj, Gm, o1r, o1i, coef);
    rq_enum_axpy(nr, kj, yr, yi, coef, o1r, o1i, o2r, o2i, 1);
    return 0;
}

double rq_enum_swap_eval(const plan *p, const state *S, size_t i, size_t j, unsigned char *occ, work *w, double *scr,
                         int *ok)
{
    size_t nr = p->nrows, nh = p->nh, kj = p->ks[j], cj0 = p->cstart[j], K = rq_enum_kmax(p);
    double *r1r = scr, *r1i = scr + nh * nr, *r2r = scr + 2 * nh * nr, *r2i = scr + 3 * nh * nr;
    double *x1 = scr + 4 * nh * nr; /* 2 kj nr */
    const double *yr[KMAX], *yi[KMAX];
    *ok = 1;
    for (size_t h = 0; h < nh; h++) {
        double *o1r = r1r + h * nr, *o1i = r1i + h * nr;
        for (size_t b = 0; b < kj; b++) {
            yr[b] = col_r(p, S, h, cj0 + b);
            yi[b] = col_i(p, S, h, cj0 + b);
        }
        if (vacate_h(p, S, i, h, kj, yr, yi, o1r, o1i, x1, w->g, K) != 0 ||
            seat_h(p, j, h, yr, yi, o1r, o1i, r2r + h * nr, r2i + h * nr, w->g, K) != 0) {
            *ok = 0;
            return 0;
        }
    }
    state T = {NULL, NULL, 0, 0, r2r, r2i};
    occ[i] = 0;
    occ[j] = 1;
    double v = rq_enum_rate_pi(p, &T, occ);
    occ[i] = 1;
    occ[j] = 0;
    return v;
}

static int better(int maximise, double v, double best)
{
    double tol = 1e-12 * fabs(best);
    return maximise ? v > best + tol : v < best - tol;
}

/* One search task on one worker: what its parts share. */
typedef struct seeker {
    pool *pl;
    const plan *p;
    sjob *job;
    const sdesc *d;
    sres *res;
    size_t task, wid, m, conf;
    work *w;
    unsigned char *occ;
    uint64_t rng;
    char err[512];
} seeker;

/* A fresh solve of the occupancy k->occ into T, rated and counted. */
static rq_status rate_fresh(seeker *k, const state *T)
{
    rq_status rc = rq_enum_fresh(k->p, k->conf, k->occ, k->p->mcols, k->w, T, k->err, sizeof k->err);
    if (rc != RQ_OK) return rc;
    double pi = rq_enum_rate_pi(k->p, T, k->occ);
    k->res->evals++;
    sres_sample(k->res, pi);
    sres_extreme(k->res, pi, k->occ, k->m);
    return RQ_OK;
}

/* Every distribution of n_p passengers, in lexicographic order of the seat
 * sets (a count within the samples). */
static rq_status task_all(seeker *k, const state *T)
{
    size_t m = k->m;
    unsigned char *occ = k->occ;
    for (size_t s = 0; s < m; s++) occ[s] = s < k->d->n;
    for (;;) {
        if (rq_enum_pool_stop(k->pl)) return RQ_OK;
        rq_status rc = rate_fresh(k, T);
        if (rc != RQ_OK) return rc;
        /* next combination: move the lowest movable passenger right */
        size_t run = 0, s = 0;
        while (s < m && !occ[s]) s++;
        while (s < m && occ[s]) {
            occ[s] = 0;
            run++;
            s++;
        }
        if (s >= m) break;
        occ[s] = 1;
        for (size_t q = 0; q + 1 < run; q++) occ[q] = 1;
    }
    atomic_fetch_add(&k->pl->evaluated, k->res->evals);
    return RQ_OK;
}

/* Block d->idx of the random distributions (SAMPLE_BLOCK of them). */
static rq_status task_sample(seeker *k, const state *T)
{
    size_t first = k->d->idx * SAMPLE_BLOCK, count = k->job->samples;
    size_t nb = count - first < SAMPLE_BLOCK ? count - first : SAMPLE_BLOCK;
    for (size_t i = 0; i < nb; i++) {
        if (rq_enum_pool_stop(k->pl)) return RQ_OK;
        rq_enum_random_occ(&k->rng, k->m, k->d->n, k->occ, k->job->idx[k->wid]);
        rq_status rc = rate_fresh(k, T);
        if (rc != RQ_OK) return rc;
    }
    atomic_fetch_add(&k->pl->evaluated, k->res->evals);
    return RQ_OK;
}

/* PI after moving the passenger of seat i to the empty seat j: the swap's
 * two updates, or a fresh solve into T when they are ill-conditioned.  The
 * move is counted and its extremes kept; occ is left as it was. */
static rq_status try_move(seeker *k, const state *S, const state *T, size_t i, size_t j, double *v)
{
    unsigned char *occ = k->occ;
    int ok;
    *v = rq_enum_swap_eval(k->p, S, i, j, occ, k->w, k->job->scratch[k->wid], &ok);
    if (!ok) {
        occ[i] = 0;
        occ[j] = 1;
        k->w->fallbacks++;
        rq_status rc = rq_enum_fresh(k->p, k->conf, occ, k->p->mcols, k->w, T, k->err, sizeof k->err);
        if (rc == RQ_OK) *v = rq_enum_rate_pi(k->p, T, occ);
        occ[i] = 1;
        occ[j] = 0;
        if (rc != RQ_OK) return rc;
    }
    k->res->evals++;
    occ[i] = 0;
    occ[j] = 1;
    sres_extreme(k->res, *v, occ, k->m);
    occ[i] = 1;
    occ[j] = 0;
    return RQ_OK;
}

/* The best move from the distribution of S (PI cur): *bi = m when none
 * improves on cur. */
static rq_status best_move(seeker *k, const state *S, const state *T, int maximise, double cur, size_t *bi,
                           size_t *bj)
{
    size_t m = k->m;
    double best = cur;
    *bi = *bj = m;
    for (size_t i = 0; i < m; i++) {
        if (!k->occ[i]) continue;
        for (size_t j = 0; j < m; j++) {
            if (k->occ[j]) continue;
            double v;
            rq_status rc = try_move(k, S, T, i, j, &v);
            if (rc != RQ_OK) return rc;
            if (better(maximise, v, best)) {
                best = v;
                *bi = i;
                *bj = j;
            }
        }
    }
    return RQ_OK;
}

/* A local search from a random start: steepest descent (ascent when
 * maximise) over single moves, committed by two updates, with a fresh solve
 * every SEARCH_REFACTOR moves that also measures the drift. */
static rq_status task_descend(seeker *k, int maximise)
{
    const plan *p = k->p;
    sjob *job = k->job;
    size_t m = k->m, wid = k->wid;
    unsigned char *occ = k->occ;
    state *S = &job->full[wid].s, *T = &job->alt[wid].s;
    rq_status rc;
    rq_enum_random_occ(&k->rng, m, k->d->n, occ, job->idx[wid]);
    if ((rc = rq_enum_fresh(p, k->conf, occ, 0, k->w, S, k->err, sizeof k->err)) != RQ_OK) return rc;
    double cur = rq_enum_rate_pi(p, S, occ);
    k->res->evals++;
    sres_extreme(k->res, cur, occ, m);
    unsigned long long moves = 0;
    for (size_t it = 0; it < 4 * m + 16; it++) {
        if (rq_enum_pool_stop(k->pl)) break;
        size_t bi, bj;
        if ((rc = best_move(k, S, T, maximise, cur, &bi, &bj)) != RQ_OK) return rc;
        if (bi == m) break;
        occ[bi] = 0;
        if ((rc = rq_enum_change(p, k->conf, S, bi, -1, occ, k->w, k->err, sizeof k->err)) != RQ_OK) return rc;
        occ[bj] = 1;
        if ((rc = rq_enum_change(p, k->conf, S, bj, +1, occ, k->w, k->err, sizeof k->err)) != RQ_OK) return rc;
        if (++moves % SEARCH_REFACTOR == 0) {
            if ((rc = rq_enum_fresh(p, k->conf, occ, 0, k->w, T, k->err, sizeof k->err)) != RQ_OK) return rc;
            double dr = rq_enum_resp_diff(p, S, T);
            job->drift[k->task] = fmax(job->drift[k->task], dr);
            job->checks[k->task]++;
            sbuf tb = job->full[wid];
            job->full[wid] = job->alt[wid];
            job->alt[wid] = tb;
            S = &job->full[wid].s;
            T = &job->alt[wid].s;
        }
        cur = rq_enum_rate_pi(p, S, occ);
    }
    atomic_fetch_add(&k->pl->evaluated, k->res->evals);
    return RQ_OK;
}

static rq_status stask(pool *pl, size_t task, size_t wid)
{
    sjob *job = pl->job;
    const sdesc *d = &job->desc[task];
    seeker k = {pl, pl->p, job, d, &job->res[task], task, wid, pl->p->npass, job->confs[d->ci], &pl->w[wid],
                job->occ[wid], 0, ""};
    /* the task's own stream: the seed, the task and what it is */
    k.rng = job->seed ^ (0x51ED27ull * (uint64_t)task + 0x9E37ull);
    uint64_t mix = ((uint64_t)d->ci << 48) ^ ((uint64_t)d->n << 32) ^ ((uint64_t)d->kind << 24) ^ (uint64_t)d->idx;
    k.rng ^= rq_enum_splitmix(&mix);
    const state *T = &job->alt[wid].s;
    rq_status rc = d->kind == 1 ? task_all(&k, T) : d->kind == 0 ? task_sample(&k, T) : task_descend(&k, d->kind == 3);
    if (rc != RQ_OK) rq_enum_fail(pl, task, rc, k.err);
    return rc;
}

/* The task list, in configuration, n_p order: one "every distribution"
 * task when C(N_s, n_p) is within the samples, else the sample blocks and
 * R local searches each way.  -1 when out of memory (search_free). */
static int search_tasks(sjob *job, size_t m, size_t nconf)
{
    unsigned R = job->restarts, K = job->samples;
    size_t cap = 0;
    for (size_t n = 0; n <= m; n++) {
        double tot = rq_enum_binom(m, n);
        cap += tot <= K ? 1 : (K + SAMPLE_BLOCK - 1) / SAMPLE_BLOCK + (n > 0 && n < m ? 2 * R : 0);
    }
    cap *= nconf;
    job->cap = cap;
    job->desc = rq_malloc((cap + 1) * sizeof *job->desc);
    job->res = rq_calloc(cap + 1, sizeof *job->res);
    job->drift = rq_calloc(cap + 1, sizeof *job->drift);
    job->checks = rq_calloc(cap + 1, sizeof *job->checks);
    job->omem = rq_calloc(2 * (cap + 1) * (m + 1), 1);
    if (!job->desc || !job->res || !job->drift || !job->checks || !job->omem) return -1;
    size_t nt = 0;
    for (size_t ci = 0; ci < nconf; ci++)
        for (size_t n = 0; n <= m; n++) {
            if (rq_enum_binom(m, n) <= K) {
                job->desc[nt++] = (sdesc){ci, n, 1, 0};
                continue;
            }
            for (size_t b = 0; b * SAMPLE_BLOCK < K; b++) job->desc[nt++] = (sdesc){ci, n, 0, b};
            for (int g = 2; g <= 3; g++)
                for (unsigned r = 0; r < R; r++) job->desc[nt++] = (sdesc){ci, n, g, r};
        }
    for (size_t t = 0; t < nt; t++) {
        job->res[t].omin = job->omem + 2 * t * (m + 1);
        job->res[t].omax = job->omem + (2 * t + 1) * (m + 1);
    }
    job->nt = nt;
    return 0;
}

/* Per worker: two full states, the swap scratch, an occupancy and the
 * sampler's index.  -1 when out of memory (search_free). */
static int search_alloc(const plan *p, sjob *job, size_t nworkers)
{
    size_t m = p->npass, k = rq_enum_kmax(p);
    job->full = rq_calloc(nworkers, sizeof *job->full);
    job->alt = rq_calloc(nworkers, sizeof *job->alt);
    job->scratch = rq_calloc(nworkers, sizeof *job->scratch);
    job->occ = rq_calloc(nworkers, sizeof *job->occ);
    job->idx = rq_calloc(nworkers, sizeof *job->idx);
    if (!job->full || !job->alt || !job->scratch || !job->occ || !job->idx) return -1;
    for (size_t i = 0; i < nworkers; i++) {
        job->scratch[i] = rq_malloc((4 * p->nh * p->nrows + 2 * k * p->nrows + 1) * sizeof(double));
        job->occ[i] = rq_calloc(m + 1, 1);
        job->idx[i] = rq_malloc((m + 1) * sizeof *job->idx[i]);
        if (!job->scratch[i] || !job->occ[i] || !job->idx[i] || rq_enum_sbuf_init(p, 0, &job->full[i]) != 0 ||
            rq_enum_sbuf_init(p, 0, &job->alt[i]) != 0)
            return -1;
    }
    return 0;
}

static void search_free(sjob *job, size_t nworkers)
{
    for (size_t i = 0; i < nworkers; i++) {
        if (job->full) rq_free(job->full[i].mem);
        if (job->alt) rq_free(job->alt[i].mem);
        if (job->scratch) rq_free(job->scratch[i]);
        if (job->occ) rq_free(job->occ[i]);
        if (job->idx) rq_free(job->idx[i]);
    }
    rq_free(job->full);
    rq_free(job->alt);
    rq_free(job->scratch);
    rq_free(job->occ);
    rq_free(job->idx);
    rq_free(job->desc);
    rq_free(job->res);
    rq_free(job->drift);
    rq_free(job->checks);
    rq_free(job->omem);
}

/* The rows of ov from the tasks' results, in task order. */
static void search_reduce(const plan *p, const sjob *job, rq_overall *ov)
{
    size_t m = p->npass, t = 0, nt = job->nt;
    for (size_t ci = 0; ci < ov->nconf; ci++)
        for (size_t n = 0; n <= m; n++) {
            accum A = {0, 0, 0};
            sres best = {0};
            best.omin = job->occ[0];
            best.omax = job->omem + 2 * job->cap * (m + 1);
            int exact = 0;
            for (; t < nt && job->desc[t].ci == ci && job->desc[t].n == n; t++) {
                const sres *r = &job->res[t];
                if (job->desc[t].kind == 1) exact = 1;
                if (r->n) {
                    double nn = (double)r->n, m2 = r->s2 - r->s1 * r->s1 / nn;
                    rq_enum_accum_add(&A, nn, r->shift + r->s1 / nn, m2 > 0 ? m2 : 0);
                }
                if (r->any) {
                    sres_extreme(&best, r->min, r->omin, m);
                    sres_extreme(&best, r->max, r->omax, m);
                }
                best.evals += r->evals;
                ov->stats.max_drift = fmax(ov->stats.max_drift, job->drift[t]);
                ov->stats.drift_checks += job->checks[t];
            }
            rq_enum_row_set(p, &ov->row[ci * (m + 1) + n], best.evals, exact, best.min, best.max, &A, best.omin,
                            best.omax);
        }
}

rq_status rq_enum_search(const plan *p, const rq_overall_options *o, rq_overall *ov, char *err, size_t errlen)
{
    sjob job = {0};
    job.confs = ov->conf;
    job.restarts = o->restarts ? o->restarts : 16;
    job.samples = o->samples ? o->samples : 256;
    job.seed = o->seed;
    pool pl;
    memset(&pl, 0, sizeof pl);
    rq_status rc = RQ_ERR_NOMEM;
    int pool_ok = 0;
    if (search_tasks(&job, p->npass, ov->nconf) != 0) goto done;
    pool_ok = 1;
    if (rq_enum_pool_init(&pl, p, o, job.nt, "search") != 0) goto done;
    pl.fn = stask;
    pl.job = &job;
    if (search_alloc(p, &job, pl.nworkers) != 0) goto done;
    rc = rq_enum_pool_run(&pl);
    if (rc != RQ_OK) {
        snprintf(err, errlen, "%s", pl.err);
        goto done;
    }
    ov->interrupted = pl.stopped;
    search_reduce(p, &job, ov);
    rq_enum_pool_stats(&pl, ov, SEARCH_REFACTOR);
    rc = RQ_OK;
done:
    search_free(&job, pl.w ? pl.nworkers : 0);
    if (pool_ok) rq_enum_pool_free(&pl);
    if (rc == RQ_ERR_NOMEM && errlen && !err[0]) snprintf(err, errlen, "out of memory");
    return rc;
}
