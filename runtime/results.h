/*
 * results.h — ratings of a study run and their output (not installed).
 *
 * rating: seat accelerations (complex peak per axis and harmonic) -> ISO
 * 2631-1 metrics through rq_iso_rate_harmonic: a_w per axis (Wd, Wd, Wk for
 * a seat surface, with the k-factors of the posture/location/purpose), the
 * point vibration total value a_v, the comfort classes, VDV of the vector
 * magnitude for the exposure (paper Eq. 11), VDV_rel to the baseline (Eq.
 * 12) and the crest factor.
 * emit: results.json (schemas/results.output.schema.json), seats.csv and a
 * text table, written atomically; with the overall rating attached
 * (runtime/enumerate.h) also its rows in results.json, overall.csv and the
 * table.
 */
#ifndef RQ_RESULTS_H
#define RQ_RESULTS_H

#include <stdio.h>

#include "study.h"

typedef rq_seat_rating rq_seat_result;

typedef struct rq_conf_result {
    const char *name;
    rq_seat_result *seat;
    double rcond_min;     /* interface (or monolithic) system */
    double rcond_f_hz;
    rq_cplx *acc;         /* nseats * 3 * nh */
    char *failure;        /* why it could not be evaluated (partial results), or NULL */
} rq_conf_result;

struct rq_results {
    const rq_rt_study *st;
    /* plant poles worth reporting: unstable or marginal ones and those within
     * 5 % of a harmonic (rq_frf_pole_report) */
    size_t npoles, nunstable, nmarginal;
    struct rq_frf_pole_note *poles;
    int monolithic;
    unsigned char *occ;   /* occupancy used, per seat */
    rq_conf_result *conf; /* st->nconf */
    double *pi;           /* paper Eq. 16 per configuration */
    const struct rq_overall *overall; /* borrowed (rq_results_set_overall), or NULL */
    size_t noverrides;                /* rq_results_set_overrides (borrowed) */
    const char *const *override_path;
    const double *override_value;
    size_t nfailed;       /* configurations with a failure (partial results) */
};

/* Rate accelerations acc (3*nh) of one seat. */
rq_status rq_rate_seat(const rq_rt_study *st, const rq_cplx *acc, rq_seat_result *r);

#endif
