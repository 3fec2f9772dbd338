/*
 * enumerate_pool.c — the overall rating's tasks on the shared thread pool
 * (runtime/pool.c): stop requests, progress reports, the first failure, and
 * the combination of statistics.
 *
 * The work is cut into tasks fixed by the problem alone (not by the thread
 * count); each task keeps its statistics apart and the engines reduce them
 * in task order (Chan, Golub & LeVeque 1979 for the variance), and the
 * failure reported is the lowest task's, so results and messages are
 * bitwise independent of the number of threads.
 */
#include <pthread.h>
#include <stdio.h>
#include <string.h>
#include <time.h>

#include "enumerate_internal.h"
#include "mem.h"
#include "pool.h"

double rq_enum_now(void)
{
    struct timespec t;
    clock_gettime(CLOCK_MONOTONIC, &t);
    return (double)t.tv_sec + 1e-9 * (double)t.tv_nsec;
}

int rq_enum_pool_stop(pool *pl)
{
    if (atomic_load(&pl->abort)) return 1;
    if (pl->o->stop && pl->o->stop(pl->o->ctx)) {
        atomic_store(&pl->abort, 1);
        pthread_mutex_lock(&pl->mu);
        pl->stopped = 1;
        pthread_mutex_unlock(&pl->mu);
        return 1;
    }
    return 0;
}

static void report(pool *pl, int force)
{
    if (!pl->o->progress) return;
    double t = rq_enum_now();
    if (force) pthread_mutex_lock(&pl->mu);
    else if (pthread_mutex_trylock(&pl->mu) != 0) return;
    if (force || t - pl->last_report >= 0.1) {
        pl->last_report = t;
        rq_overall_progress pr = {pl->what, pl->ntask ? (double)atomic_load(&pl->done) / (double)pl->ntask : 1.0,
                                  (double)atomic_load(&pl->evaluated), t - pl->t0};
        pl->o->progress(pl->o->ctx, &pr);
    }
    pthread_mutex_unlock(&pl->mu);
}

void rq_enum_fail(pool *pl, size_t task, rq_status rc, const char *msg)
{
    pthread_mutex_lock(&pl->mu);
    if (pl->rc == RQ_OK || task < pl->rc_task) {
        pl->rc = rc;
        pl->rc_task = task;
        snprintf(pl->err, sizeof pl->err, "%s", rc == RQ_ERR_NOMEM ? "out of memory" : msg ? msg : "");
    }
    pthread_mutex_unlock(&pl->mu);
    atomic_store(&pl->abort, 1);
}

/* One task on the shared pool (runtime/pool.c): 0 to go on, 1 to stop the
 * others after an error or a stop request. */
static int pool_task(size_t t, size_t worker, void *ctx)
{
    pool *pl = ctx;
    if (rq_enum_pool_stop(pl)) return 1;
    rq_status rc = pl->fn(pl, t, worker);
    if (rc != RQ_OK) return 1;
    atomic_fetch_add(&pl->done, 1);
    report(pl, 0);
    return 0;
}

/* Run every task; the pool's workspaces must be ready.  Returns the error of
 * the lowest failing task, or RQ_OK (pl->stopped when interrupted). */
rq_status rq_enum_pool_run(pool *pl)
{
    atomic_init(&pl->abort, 0);
    atomic_init(&pl->done, 0);
    pl->t0 = rq_enum_now();
    pl->last_report = pl->t0;
    rq_pool_run(pl->ntask, pl->nworkers, pool_task, pl);
    report(pl, 1);
    return pl->rc;
}

int rq_enum_pool_init(pool *pl, const plan *p, const rq_overall_options *o, size_t ntask, const char *what)
{
    memset(pl, 0, sizeof *pl);
    pl->p = p;
    pl->o = o;
    pl->ntask = ntask;
    pl->what = what;
    pl->nworkers = rq_pool_workers(o->nthreads, ntask);
    atomic_init(&pl->evaluated, 0);
    pthread_mutex_init(&pl->mu, NULL);
    pl->w = rq_calloc(pl->nworkers, sizeof *pl->w);
    if (!pl->w) return -1;
    for (size_t i = 0; i < pl->nworkers; i++)
        if (rq_enum_work_init(p, &pl->w[i]) != 0) return -1;
    return 0;
}

void rq_enum_pool_free(pool *pl)
{
    if (pl->w)
        for (size_t i = 0; i < pl->nworkers; i++) rq_enum_work_free(&pl->w[i]);
    rq_free(pl->w);
    pthread_mutex_destroy(&pl->mu);
}

void rq_enum_accum_add(accum *A, double n, double mean, double m2)
{
    if (n <= 0) return;
    if (A->n == 0) {
        *A = (accum){n, mean, m2};
        return;
    }
    double N = A->n + n, d = mean - A->mean;
    A->mean += d * n / N;
    A->m2 += m2 + d * d * A->n * n / N;
    A->n = N;
}

void rq_enum_pool_stats(const pool *pl, rq_overall *ov, unsigned period)
{
    for (size_t i = 0; i < pl->nworkers; i++) ov->stats.fresh_solves += pl->w[i].fresh;
    ov->stats.distributions = (double)atomic_load(&pl->evaluated);
    ov->stats.nthreads = (int)pl->nworkers;
    ov->stats.refactor_period = period;
}
