/*
 * psd.h — ratings of a study under random loads (runtime/psd.c, issue 17;
 * not installed).
 */
#ifndef RQ_PSD_H
#define RQ_PSD_H

#include <stddef.h>

#include "la.h"
#include "rideq.h"

/* One axis of one seat (k applied): the Gaussian-process estimators of
 * docs/theory.md, "Random loads". */
typedef struct rq_psd_axis {
    double a_w;          /* (int S_aa df)^(1/2), m/s^2 */
    double vdv;          /* (3 a_w^4 T)^(1/4): E int a^4 dt over the exposure */
    double mtvv;         /* the 1-s running r.m.s. one window in the exposure exceeds on average */
    double mtvv_ratio;   /* mtvv / a_w */
    double vdv_ratio;    /* vdv / (a_w T^(1/4)) = 3^(1/4) */
    double nu0_hz;       /* zero up-crossing rate (m2 / m0)^(1/2) */
    double peak_factor;  /* Davenport's expected largest peak over the exposure / a_w */
} rq_psd_axis;

/* The grid and the per-axis estimators of every configuration and seat. */
typedef struct rq_psd_result {
    double f_lo, f_hi;   /* the band of the spectrum, Hz */
    size_t rounds;       /* adaptive rounds (evaluations of the coupled response) */
    size_t npanels;      /* Gauss-Kronrod panels at the end */
    size_t nnodes;       /* frequencies evaluated for them (15 a panel) */
    double *edge;        /* npanels + 1 panel edges, increasing */
    double rtol;         /* accuracy asked for */
    double err_est;      /* the largest estimated relative error of an a_w^2 */
    double tau;          /* running r.m.s. window, s */
    rq_psd_axis *ax;     /* [(conf * nseats + seat) * 3 + axis] */
} rq_psd_result;

struct rq_results;
struct rq_study;
/* Rate every configuration of r (r->occ, r->conf[].seat allocated) under
 * st->psd; sets r->psd.  RQ_ERR_NUMERIC with a message when a coupled solve
 * fails or the quadrature does not converge. */
rq_status rq_psd_run(const struct rq_study *st, const rq_run_options *o, struct rq_results *r, char *err,
                     size_t errlen);
void rq_psd_result_free(rq_psd_result *r);

/* The coupled transfer from unit forces at the nin plant inputs in[] to
 * every seat's rating-point acceleration (x, y, z; m/s^2 per N) at nh
 * frequencies f_hz, for every configuration at occupancy occ:
 * T[(((k * nconf + c) * nseats + s) * 3 + axis) * nin + j].  The interface
 * solve of runtime/couple.c with the nin loads as right-hand sides of one
 * factorisation (o->monolithic: the monolithic check, one solve per load).
 * poles_re (may be NULL; *poles_re NULL on entry) gets the plant's poles.
 * RQ_ERR_NUMERIC with a message in err. */
rq_status rq_coupled_transfer(const struct rq_study *st, const unsigned char *occ, size_t nin, const size_t *in,
                              size_t nh, const double *f_hz, const rq_run_options *o, rq_cplx *T, size_t *npoles,
                              double **poles_re, double **poles_im, char *err, size_t errlen);

#endif
