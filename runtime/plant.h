/*
 * plant.h — the baseline vehicle as the runtime sees it (not installed).
 *
 * A plant is a linear model with named channels in one of three forms:
 *   RQ_PLANT_SS     x' = A x + B f,  y = C x + D f          (state space)
 *   RQ_PLANT_MCK    M q'' + C q' + K q = V f,  y = V^T q     (structural)
 *   RQ_PLANT_MODAL  the MCK form in modal coordinates, diagonal matrices
 *   RQ_PLANT_SPARSE the MCK form with sparse M, C, K (runtime/sparse.h)
 * Inputs are forces (or moments); outputs have a quantity (displacement,
 * velocity, acceleration).  In the MCK and modal forms every channel is both
 * an input and a displacement output through one column of V (collocated),
 * so every channel is a port.  In the SS form a port is a channel that is
 * both an input and an output.
 *
 * The runtime only needs receptances — displacement per force — between a
 * few channels at a few frequencies (rq_plant_receptance); outputs of other
 * quantities are converted exactly at omega != 0 (x = v / (j omega) =
 * a / (j omega)^2).  For the monolithic check the same model is written as
 * E(s) z = Bin f, d = Cout z (rq_plant_dynamic): E = sI - A (SS) or
 * s^2 M + s C + K (MCK, modal).
 *
 * Matrices are column-major, leading dimension = rows, owned by the plant.
 */
#ifndef RQ_PLANT_H
#define RQ_PLANT_H

#include <stddef.h>

#include "la.h"
#include "rideq.h"

/* RQ_PLANT_SPARSE: the MCK form with sparse M, C, K (runtime/sparse.h),
 * n DOFs, the channels sparse columns of V; only its receptance is
 * available (no dense E, state space or poles). */
typedef enum { RQ_PLANT_SS, RQ_PLANT_MCK, RQ_PLANT_MODAL, RQ_PLANT_SPARSE } rq_plant_form;

typedef struct rq_plant {
    char *name;
    rq_plant_form form;
    size_t n;                /* states (SS), DOFs (MCK), modes (modal) */
    /* SS */
    double *A, *B, *C, *D;   /* n×n, n×m, p×n, p×m */
    /* MCK and modal: M, Cv, K (n×n; modal: diagonal, stored full) and the
     * channel matrix V (n × nchan) */
    double *M, *Cv, *K;
    double *V;
    /* modal: the residual (static) flexibility of the channels, nchan ×
     * nchan, symmetric, added to the displacement receptance as a
     * frequency-independent term (docs/theory.md); NULL when none */
    double *Rf;
    /* modal: the diagonal of the channels' static flexibility when known
     * (given, or the modes' plus the residual), for the truncation check;
     * NULL otherwise */
    double *Gs;
    /* inputs (m) and outputs (p); for MCK/modal m == p == nchan and the
     * names coincide */
    size_t m, p;
    char **in_name;
    char **out_name;
    int *out_order;          /* 0 displacement, 1 velocity, 2 acceleration */
    /* optional node positions of a network plant (for axial channels) */
    size_t nnodes;
    char **node_name;
    double *node_xyz;        /* 3 × nnodes */
    /* sparse: M, C, K, the loss factor, the channel columns and the
     * symbolic factorisation (runtime/sparse.h), owned */
    struct rq_sparse *sp;
} rq_plant;

void rq_plant_free(rq_plant *p);
/* Index of an input / output channel, or -1. */
long rq_plant_find_input(const rq_plant *p, const char *name);
long rq_plant_find_output(const rq_plant *p, const char *name);
/* A port: an input with an output of the same name; returns the input
 * index and sets *out (the output index), or -1. */
long rq_plant_find_port(const rq_plant *p, const char *name, size_t *out);

/* Receptance G[i + j*ld + k*ld*nin] = displacement at output rows[i] per
 * unit force at input cols[j], at s = j omega[k] (omega > 0), computed by
 * the structure of the form (runtime/frf.c: Hessenberg for SS).  rcond_min
 * (may be NULL) gets the smallest reciprocal condition seen.  RQ_ERR_NUMERIC
 * when a frequency sits on a pole; *bad (may be NULL) is then its index. */
struct rq_frf_plan;
/* keep (may be NULL) receives the frequency-response plan (runtime/frf.h)
 * for further use, e.g. its poles; the caller frees it with
 * rq_frf_plan_free. */
rq_status rq_plant_receptance(const rq_plant *p, size_t nrows, const size_t *rows, size_t ncols,
                              const size_t *cols, size_t nw, const double *omega, rq_cplx *G,
                              size_t ld, int nthreads, double *rcond_min, size_t *bad,
                              struct rq_frf_plan **keep);
/* rq_plant_receptance with the state-space path chosen by rq_frf_path_flags
 * (runtime/frf.h: the modal form when it pays and its guard passes); *path
 * (may be NULL) receives the plan's rq_frf_plan_path. */
rq_status rq_plant_receptance_auto(const rq_plant *p, size_t nrows, const size_t *rows, size_t ncols,
                                   const size_t *cols, size_t nw, const double *omega, rq_cplx *G,
                                   size_t ld, int nthreads, double *rcond_min, size_t *bad,
                                   const char **path);

/* The plant as E(s) z = Bin f,  d = Cout z (nz = rq_plant_unknowns
 * unknowns; displacement at outputs rows[], forces at inputs cols[]): fills
 * E (nz×nz), Bin (nz×ncols), Cout (nrows×nz) at s = j omega.  For SS outputs
 * of velocity/acceleration the rows are divided by (j omega)^order so that d
 * is a displacement.  A modal plant with a residual flexibility R has nz =
 * modes + channels: z = [q; r], r = R f (an identity block of E), d = V^T q
 * + r. */
size_t rq_plant_unknowns(const rq_plant *p);
void rq_plant_dynamic(const rq_plant *p, double omega, size_t nrows, const size_t *rows, size_t ncols,
                      const size_t *cols, rq_cplx *E, rq_cplx *Bin, rq_cplx *Cout);

/* The plant as a state space for the given inputs and outputs (new
 * rq_malloc'ed column-major matrices: A nx×nx, B nx×nin, C nout×nx, D
 * nout×nin).  An MCK or modal plant becomes x = [q; q'] with displacement
 * outputs, which needs an invertible mass matrix (RQ_ERR_NUMERIC when a DOF
 * is massless); a modal plant's residual flexibility is the feedthrough D
 * of its displacement outputs; a state-space plant keeps its outputs'
 * quantities.  A sparse plant has none: RQ_ERR_INPUT. */
rq_status rq_plant_state_space(const rq_plant *p, size_t nin, const size_t *in, size_t nout, const size_t *out,
                               size_t *nx, double **A, double **B, double **C, double **D);

/* Poles of the plant (eigenvalues of A, or of the MCK pencil through its
 * first-order form when M is invertible); writes up to max and returns the
 * count (0 with RQ_ERR_NUMERIC in *st when they cannot be computed; 0 with
 * RQ_OK for a sparse plant, whose poles are not computed). */
size_t rq_plant_poles(const rq_plant *p, rq_cplx *poles, size_t max, rq_status *st);

/* The truncation check of a modal plant (docs/theory.md, "Residual
 * flexibility"): the share of channel c's static flexibility its retained
 * elastic modes capture, S_cc / G_cc (NaN when G is not known: neither
 * 'static:' nor 'residual:' given); the highest retained mode in Hz (0 for
 * other plants). */
double rq_plant_static_share(const rq_plant *p, size_t c);
double rq_plant_highest_mode_hz(const rq_plant *p);
/* Warn below this captured share (without a residual) and for harmonics
 * above this fraction of the highest retained mode. */
#define RQ_MODAL_SHARE_MIN 0.9
#define RQ_MODAL_FREQ_FRACTION 0.5
/* The check against harmonics up to f_harm_hz, for results and reports. */
typedef struct rq_plant_trunc {
    int modal;             /* a modal plant with modes: the rest is set */
    double f_top_hz;       /* the highest retained mode */
    double f_harm_hz;      /* the highest harmonic */
    int freq_warn;         /* f_harm_hz > RQ_MODAL_FREQ_FRACTION f_top_hz */
    int has_share;         /* the static flexibility is known (p->Gs) */
    int residual;          /* a residual flexibility is applied (p->Rf) */
    size_t nlow, worst;    /* without a residual: channels below RQ_MODAL_SHARE_MIN; the lowest */
    double worst_share;
} rq_plant_trunc;
void rq_plant_truncation(const rq_plant *p, double f_harm_hz, rq_plant_trunc *t);

#endif
