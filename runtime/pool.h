/*
 * pool.h — the one thread pool of rideq (not installed).
 *
 * Every parallel loop in rideq has the same shape: tasks 0..n-1, handed out
 * in order from an atomic counter to a fixed set of workers, the calling
 * thread being worker 0.  Which worker runs a task never changes its
 * result (each worker owns its workspace, every task writes only its own
 * outputs), so results are the same bits on any thread count.
 */
#ifndef RQ_POOL_H
#define RQ_POOL_H

#include <stddef.h>

/* Most workers a pool starts (the machine's core count is the default). */
#define RQ_POOL_MAX_WORKERS 256

/* Run one task: i the task, worker in [0, nworkers).  Return 0 to go on, or
 * nonzero to stop every worker from taking further tasks (tasks already
 * running finish). */
typedef int (*rq_pool_task)(size_t i, size_t worker, void *ctx);

/* The workers to use for ntask tasks when the caller asked for `requested`
 * (<= 0: one per online core): at least 1, at most max(ntask, 1) and
 * RQ_POOL_MAX_WORKERS. */
size_t rq_pool_workers(long requested, size_t ntask);

/* Run fn over tasks 0..ntask-1 on nworkers workers (clamped to
 * [1, RQ_POOL_MAX_WORKERS]), the calling thread being worker 0.  A thread
 * that cannot be started leaves its share to the others.  Returns 1 when
 * some task returned nonzero (not every task ran), else 0.  Changes no
 * process-wide state. */
int rq_pool_run(size_t ntask, size_t nworkers, rq_pool_task fn, void *ctx);

#endif
