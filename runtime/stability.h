/*
 * stability.h — closed-loop poles of a configuration with active devices
 * (issue 23; not installed).  A harmonic response of an unstable closed
 * loop is meaningless, so rideq computes the poles of plant + every
 * attached system (the configuration's networks and active state-space
 * devices, every seat in its occupancy) and refuses an unstable one.
 */
#ifndef RQ_STABILITY_H
#define RQ_STABILITY_H

#include <stddef.h>

#include "study.h"

#define RQ_STAB_KEEP 6 /* least-damped poles kept */

typedef struct rq_stability {
    size_t n;               /* closed-loop states */
    size_t nunstable;       /* poles with Re > tol */
    size_t nmarginal;       /* |Re| <= tol (rigid-body modes of a free plant) */
    size_t nskipped;        /* active devices without a state space (tables, hoc): not in the loop */
    size_t nkeep;           /* least-damped (non-marginal) poles below, by damping ratio */
    double re[RQ_STAB_KEEP], im[RQ_STAB_KEEP];
    double abscissa;        /* largest Re over the non-marginal poles (1/s) */
    double min_zeta;        /* smallest damping ratio -Re/|lambda| over them */
    double worst_re, worst_im; /* the most unstable pole (when nunstable) */
    double tol;             /* the marginal band |Re| <= tol */
} rq_stability;

/* Whether configuration conf has an active device with a state space (a
 * controller whose loop the check closes). */
int rq_conf_has_loop(const rq_rt_study *st, size_t conf);

/* The closed-loop poles of configuration conf at occupancy occ: one real
 * matrix A_cl of every state (the plant in first-order form, by
 * rq_plant_state_space; every network and state-space device), its
 * eigenvalues by the Hessenberg QR algorithm (dgeev, LAPACK).
 * RQ_ERR_NUMERIC with a message when the loop cannot be formed (a sensor
 * quantity the plant's output cannot give as a state output, an
 * algebraic loop I + S D_K W_D that is singular, a massless DOF) or the
 * eigenvalues do not converge; RQ_ERR_NOMEM. */
rq_status rq_closed_loop_poles(const rq_rt_study *st, size_t conf, const unsigned char *occ, rq_stability *out,
                               char *err, size_t errlen);

#endif
