/*
 * pool.c — the one thread pool (see pool.h).  Threads live for one call:
 * rideq's parallel loops are long (a frequency sweep, a seating
 * enumeration, a sweep's points), so starting threads per call costs
 * nothing measurable and keeps the library free of global worker state.
 */
#include "pool.h"

#include <pthread.h>
#include <stdatomic.h>
#include <unistd.h>

typedef struct run {
    rq_pool_task fn;
    void *ctx;
    size_t ntask;
    atomic_size_t next;
    atomic_int stop;
} run;

typedef struct slot {
    run *r;
    size_t id;
    pthread_t tid;
} slot;

static void *worker(void *arg)
{
    slot *s = arg;
    run *r = s->r;
    while (!atomic_load(&r->stop)) {
        size_t i = atomic_fetch_add(&r->next, 1);
        if (i >= r->ntask) break;
        if (r->fn(i, s->id, r->ctx)) atomic_store(&r->stop, 1);
    }
    return NULL;
}

size_t rq_pool_workers(long requested, size_t ntask)
{
    long n = requested;
    if (n <= 0) n = sysconf(_SC_NPROCESSORS_ONLN);
    if (n < 1) n = 1;
    if (n > RQ_POOL_MAX_WORKERS) n = RQ_POOL_MAX_WORKERS;
    if ((size_t)n > ntask) n = ntask ? (long)ntask : 1;
    return (size_t)n;
}

int rq_pool_run(size_t ntask, size_t nworkers, rq_pool_task fn, void *ctx)
{
    if (nworkers < 1) nworkers = 1;
    if (nworkers > RQ_POOL_MAX_WORKERS) nworkers = RQ_POOL_MAX_WORKERS;
    run r;
    r.fn = fn;
    r.ctx = ctx;
    r.ntask = ntask;
    atomic_init(&r.next, 0);
    atomic_init(&r.stop, 0);
    slot s[RQ_POOL_MAX_WORKERS];
    size_t started = 1;
    for (size_t t = 0; t < nworkers; t++) s[t] = (slot){&r, t, 0};
    for (size_t t = 1; t < nworkers; t++) {
        if (pthread_create(&s[t].tid, NULL, worker, &s[t]) != 0) break;
        started++;
    }
    worker(&s[0]);
    for (size_t t = 1; t < started; t++) pthread_join(s[t].tid, NULL);
    return atomic_load(&r.stop) ? 1 : 0;
}
