/*
 * enumerate.h — the overall cabin rating over seating distributions (paper
 * §2.4.2 and §4.2, Eq. 14–16; docs/overall.md).
 *
 * For every configuration of a study and every passenger count
 * n_p = 0 … N_s, rideq evaluates the C(N_s, n_p) seating distributions
 * (Eq. 14; the crew are always seated), each one a full coupled solve of the
 * interface system with the occupant networks of the seated passengers, and
 * reports the performance index (Eq. 16)
 *     PI = sqrt(y^T W y) / (n_p + n_crew),   y = a_v of every seat (Eq. 15),
 * W = 1 for an occupied seat, 0 for an empty one: its minimum and maximum
 * with the seat sets that reach them, and its mean and spread.
 *
 * The public API is in rideq.h ("overall rating"); this header adds the
 * internal entry points of the tests and benchmarks.
 */
#ifndef RQ_ENUMERATE_H
#define RQ_ENUMERATE_H

#include <stddef.h>

#include "rideq.h"

#ifdef __cplusplus
extern "C" {
#endif

/* The public part (rq_overall_*) is in rideq.h, section "overall rating". */

/* ---- internal (tests, benchmarks) ----------------------------------------- */

struct rq_interface;

/* One distribution solved from scratch with the enumeration's own rating
 * (Z_PP assembled, I + H_PP Z_PP factored): occ per study seat (crew taken
 * as seated whatever occ says); a_v per study seat (empty seats too, may be
 * NULL) and *pi.  The reference for the updates and for the benchmarks. */
rq_status rq_overall_direct(const rq_study *st, const struct rq_interface *ifc, size_t conf,
                            const unsigned char *occ, double *a_v, double *pi, char *err, size_t errlen);

/* A long Gray-code walk over the passenger seats of configuration conf
 * (steps occupant changes, each a Sherman–Morrison–Woodbury update of the
 * full state, adding and removing), compared with a fresh solve every
 * check_every steps; refactor_every > 0 replaces the state by the fresh one
 * every that many steps.  *max_drift: the largest relative difference seen
 * (state and PI).  Also gives the ns per update in *ns_update (may be NULL). */
rq_status rq_overall_gray_drift(const rq_study *st, const struct rq_interface *ifc, size_t conf,
                                unsigned long long steps, unsigned long long check_every,
                                unsigned long long refactor_every, double *max_drift, double *ns_update,
                                char *err, size_t errlen);

/* Benchmarks: n distributions (seeded, uniformly random passenger sets)
 * each solved from scratch with one prepared plan — Z_PP assembled,
 * I + H_PP Z_PP factored, responses and ratings — the cost the updates
 * avoid.  *ns: wall time per distribution; *checksum: sum of their PI. */
rq_status rq_overall_time_fresh(const rq_study *st, const struct rq_interface *ifc, size_t conf, size_t n,
                                unsigned long long seed, double *ns, double *checksum, char *err, size_t errlen);

#ifdef __cplusplus
}
#endif

#endif
