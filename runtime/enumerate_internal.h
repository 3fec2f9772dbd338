/*
 * enumerate_internal.h — what the parts of the overall rating share (not
 * installed): the plan of a study, the state of one distribution with its
 * fresh solve and low-rank update, the rating of a distribution, the task
 * pool glue and the statistics.  The method is described in
 * runtime/enumerate.c; the files are
 *   enumerate.c         entry points, the result object, the direct solves
 *   enumerate_plan.c    the plan: output rows, ISO weights, blocks D_s, Z0
 *   enumerate_solve.c   states: fresh solve, Sherman–Morrison–Woodbury
 *                       update, the rating of a distribution
 *   enumerate_pool.c    tasks on the thread pool, progress, statistics
 *   enumerate_gray.c    the exhaustive Gray-code walk
 *   enumerate_search.c  the search for cabins too large to enumerate
 * Matrices are column-major; every array below is owned by the struct that
 * holds it unless said otherwise.
 */
#ifndef RQ_ENUMERATE_INTERNAL_H
#define RQ_ENUMERATE_INTERNAL_H

#include <pthread.h>
#include <stdatomic.h>
#include <stddef.h>
#include <stdint.h>

#include "enumerate.h"
#include "la.h"
#include "study.h"

#define KMAX 64                 /* channels of one seat */

/* ---- the plan: everything fixed for a study (enumerate_plan.c) ------------- */

/* z at a seat's rating point for one state: sum_k c[h n + k] r_h[row[k]],
 * with the ISO factor k |W(f)| / sqrt(2) folded into c. */
typedef struct zcoef {
    size_t n;
    size_t *row;
    double *cr, *ci;
} zcoef;

typedef struct rseat {
    zcoef z[2];      /* empty, occupied */
    long sx, sy;     /* sensor rows for x and y (weights wx, wy), -1: not rated */
    size_t sxr, syr; /* the same rows, 0 when not rated */
    double *w2;      /* per harmonic: wx^2, wy^2 (0 when not rated) */
} rseat;

/* A leaf's rating when there is one harmonic and one rating channel per
 * seat: rows and factors of the occupied state in straight-line form. */
typedef struct frate {
    size_t z, x, y;
    double cr, ci, wx2, wy2;
} frate;

typedef struct plan {
    const rq_rt_study *st;
    const rq_interface *ifc;
    size_t nP, nS, nL, nh;
    size_t nseats, npass, ncrew;
    size_t *pass;     /* study seat of each passenger seat */
    size_t *crew;     /* study seat of each crew seat */
    size_t *ks, *cstart;
    size_t mcols;
    size_t *colP, *colrow;
    size_t nchan, nrows; /* nrows: channels + sensors, padded to a multiple of 4 */
    size_t *rowP;     /* P position of each channel row */
    rq_cplx **dz;     /* per passenger seat: nh blocks of ks x ks */
    rseat *rs;        /* per study seat */
    double *wx, *wy;  /* per harmonic: -omega^2 k |W| / sqrt(2) */
    size_t ng;
    size_t *gstart, *glist;
    rq_cplx *u0, *y0; /* per harmonic: H_PL f (nP), H_SL f (nS) */
    rq_cplx **Z0;     /* per study configuration: nh blocks nP x nP, or NULL */
    int fast;         /* one harmonic, one rating channel per seat: fr[] */
    frate *fr;        /* per study seat, occupied state */
} plan;

/* The plan of study st on interface ifc (borrowed, must outlive it) for the
 * configurations with want[c] != 0.  RQ_ERR_INPUT (a seat without a rating
 * output or with more than KMAX channels), RQ_ERR_NUMERIC (a network pole
 * at a harmonic), RQ_ERR_NOMEM; the message in err. */
rq_status rq_enum_plan_new(const rq_rt_study *st, const rq_interface *ifc, const unsigned char *want, plan **out,
                           char *err, size_t errlen);
void rq_enum_plan_free(plan *p);

/* The largest channel count of a passenger seat (at least 1). */
size_t rq_enum_kmax(const plan *p);

/* ---- states (enumerate_solve.c) --------------------------------------------- */

/* X column j (>= col0) of harmonic h at xr + h xs + (j - col0) nrows; r of
 * harmonic h at rr + h nrows.  A state either owns its memory (sbuf) or is
 * a view of a parent's with fewer columns. */
typedef struct state {
    double *xr, *xi;
    size_t xs, col0;
    double *rr, *ri;
} state;

typedef struct sbuf {
    double *mem;
    state s;
} sbuf;

/* Column j of harmonic h of S, real and imaginary parts: in the hot loops
 * of the updates, so inline here. */
static inline double *col_r(const plan *p, const state *s, size_t h, size_t j)
{
    return s->xr + h * s->xs + (j - s->col0) * p->nrows;
}
static inline double *col_i(const plan *p, const state *s, size_t h, size_t j)
{
    return s->xi + h * s->xs + (j - s->col0) * p->nrows;
}

/* Memory for a state with columns col0 … mcols-1 (b->mem, the caller
 * frees it); -1 when out of memory. */
int rq_enum_sbuf_init(const plan *p, size_t col0, sbuf *b);

/* Per-thread workspace for fresh solves and updates. */
typedef struct work {
    rq_cplx *Z, *S, *Y, *ZY, *T;
    rq_cplx *g;       /* k x (columns + 1) */
    double *tmp;      /* 2 k */
    unsigned long long fresh, fallbacks;
} work;

/* Allocate (0) or fail with nothing held (-1); rq_enum_work_free releases
 * it and may be called on a zeroed one. */
int rq_enum_work_init(const plan *p, work *w);
void rq_enum_work_free(work *w);

/* The state of occupancy occ (per passenger seat) of configuration conf
 * from scratch into out, columns col0 … mcols-1.  RQ_ERR_NUMERIC with the
 * interface solve's message and the seated passengers when I + H Z is
 * refused; RQ_ERR_NOMEM. */
rq_status rq_enum_fresh(const plan *p, size_t conf, const unsigned char *occ, size_t col0, work *w, const state *out,
                        char *err, size_t errlen);

/* G = (I + sign D P)^-1 sign D of passenger seat s at harmonic h into Gm
 * (M is k x k scratch), P the seat's rows of the columns pr/pi.  -1 when a
 * pivot loses more than six digits to cancellation. */
int rq_enum_gamma(const plan *p, size_t s, int sign, size_t h, const double *const *pr, const double *const *pi,
                  rq_cplx *Gm, rq_cplx *M);

/* coef[a] = sum_e Gm[a + e k] v[row of column c0 + e], a < k: the
 * coefficients of one update on the vector vr + i vi (once per column in
 * the updates' hot loop, so inline here). */
static inline void rq_enum_gcoef(const plan *p, size_t c0, size_t k, const rq_cplx *Gm, const double *vr,
                                 const double *vi, rq_cplx *coef)
{
    for (size_t a = 0; a < k; a++) {
        rq_cplx acc = 0;
        for (size_t e = 0; e < k; e++) {
            size_t row = p->colrow[c0 + e];
            acc += Gm[a + e * k] * CMPLX(vr[row], vi[row]);
        }
        coef[a] = acc;
    }
}

/* out = in - sum_a x_a coef_a over n rows; out may be in (element by
 * element), never one of the x_a; distinct when out does not overlap in. */
void rq_enum_axpy(size_t n, size_t k, const double *const *xr, const double *const *xi, const rq_cplx *coef,
                  const double *inr, const double *ini, double *outr, double *outi, int distinct);

/* Seat (sign +1) or vacate (-1) passenger seat s: out gets columns
 * [keep0, mcols) and r.  out may be in (in place, keep0 <= cstart[s]);
 * otherwise out must not overlap in and keep0 >= cstart[s + 1].  -1
 * (nothing written when out != in) when the capacitance matrix is too
 * ill-conditioned. */
int rq_enum_update(const plan *p, const state *in, size_t s, int sign, size_t keep0, const state *out, work *w);

/* rq_enum_update of the full state S in place, or a fresh solve when it is
 * ill-conditioned; occ is the occupancy after the change. */
rq_status rq_enum_change(const plan *p, size_t conf, state *S, size_t s, int sign, const unsigned char *occ, work *w,
                         char *err, size_t errlen);

/* a_v^2 of a seat in one state (occupied or not) from the responses r. */
double rq_enum_seat_av2(const plan *p, const rseat *q, int occupied, const double *rr, const double *ri);

/* PI (paper Eq. 16) of occupancy occ from the responses of S. */
double rq_enum_rate_pi(const plan *p, const state *S, const unsigned char *occ);

/* Relative difference of two states' responses: the largest over rows and
 * harmonics against the largest response of b. */
double rq_enum_resp_diff(const plan *p, const state *a, const state *b);

/* ---- tasks, threads and statistics (enumerate_pool.c) ----------------------- */

typedef struct pool pool;
typedef rq_status (*task_fn)(pool *pl, size_t task, size_t worker);

struct pool {
    const plan *p;
    const rq_overall_options *o;
    task_fn fn;
    void *job;                 /* the engine's shared data */
    size_t ntask, nworkers;
    work *w;                   /* per worker */
    atomic_int abort;          /* error or stop */
    atomic_ullong evaluated;   /* distributions */
    atomic_size_t done;        /* tasks */
    pthread_mutex_t mu;        /* err, rc, progress */
    rq_status rc;
    size_t rc_task;
    char err[512];
    int stopped;
    double t0, last_report;    /* last_report: under mu */
    const char *what;
};

/* Monotonic wall-clock seconds. */
double rq_enum_now(void);

/* A pool of ntask tasks named what (the progress callback's phase) with a
 * workspace per worker; -1 when out of memory (rq_enum_pool_free still
 * required). */
int rq_enum_pool_init(pool *pl, const plan *p, const rq_overall_options *o, size_t ntask, const char *what);
void rq_enum_pool_free(pool *pl);

/* Run every task (pl->fn); the error of the lowest failing task (message in
 * pl->err) or RQ_OK, pl->stopped when interrupted. */
rq_status rq_enum_pool_run(pool *pl);

/* 1 when the tasks must stop (an error, or the caller's stop callback,
 * which sets pl->stopped). */
int rq_enum_pool_stop(pool *pl);

/* Record the failure of a task; the lowest task's failure wins, so the
 * message does not depend on the thread count. */
void rq_enum_fail(pool *pl, size_t task, rq_status rc, const char *msg);

/* Running combination of counts, means and sums of squared deviations
 * (Chan, Golub & LeVeque 1979). */
typedef struct accum {
    double n, mean, m2;
} accum;

void rq_enum_accum_add(accum *A, double n, double mean, double m2);

/* ---- the search's parts (enumerate_search.c) and the estimate ---------------- */

/* PI after moving the passenger of passenger seat i to the empty seat j of
 * S, without changing S (two updates of the response and of seat j's
 * columns into scr: 4 nh nrows + 2 kmax nrows doubles); occ is restored.
 * 0 in *ok when a capacitance matrix is too ill-conditioned. */
double rq_enum_swap_eval(const plan *p, const state *S, size_t i, size_t j, unsigned char *occ, work *w, double *scr,
                         int *ok);

/* The cost of rating nconf configurations of p by method (never AUTO),
 * priced by timing its parts on configuration first_conf
 * (enumerate_estimate.c).  RQ_ERR_NUMERIC or RQ_ERR_NOMEM from the timed
 * solves, the message in err. */
rq_status rq_enum_estimate(const plan *p, const rq_overall_options *o, rq_overall_method method, size_t nconf,
                           size_t first_conf, rq_overall_estimate *e, char *err, size_t errlen);

/* ---- the result (enumerate.c) ------------------------------------------------- */

struct rq_overall {
    const rq_rt_study *st;
    int interrupted, exhaustive;
    size_t npass, ncrew, nconf;
    size_t *conf;
    rq_overall_row *row;       /* nconf * (npass + 1) */
    unsigned char *seats;      /* 2 per row, nseats each */
    rq_overall_stats stats;
    rq_overall_estimate estimate; /* made before the run */
};

/* C(n, k) as a double, rounded. */
double rq_enum_binom(size_t n, size_t k);

/* Fill row w: count distributions (exact: every one), PI extremes, mean and
 * spread from A, and the seat sets of the extremes (per passenger seat). */
void rq_enum_row_set(const plan *p, rq_overall_row *w, unsigned long long count, int exact, double min, double max,
                     const accum *A, const unsigned char *omin, const unsigned char *omax);

/* The run's statistics of a finished pool into ov: fresh solves,
 * distributions, threads, and the refactorisation period
 * (enumerate_pool.c). */
void rq_enum_pool_stats(const pool *pl, rq_overall *ov, unsigned period);

/* ---- the engines ---------------------------------------------------------------- */

/* Every distribution of every configuration of ov (enumerate_gray.c). */
rq_status rq_enum_exhaustive(const plan *p, const rq_overall_options *o, rq_overall *ov, char *err, size_t errlen);

/* Local searches and random samples (enumerate_search.c). */
rq_status rq_enum_search(const plan *p, const rq_overall_options *o, rq_overall *ov, char *err, size_t errlen);

/* splitmix64 (Steele, Lea & Flood 2014): the next value of the stream x. */
uint64_t rq_enum_splitmix(uint64_t *x);

/* n seats out of m, uniformly (partial Fisher–Yates); idx is scratch of m. */
void rq_enum_random_occ(uint64_t *rng, size_t m, size_t n, unsigned char *occ, size_t *idx);

#endif
