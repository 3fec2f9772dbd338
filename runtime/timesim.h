/*
 * timesim.h — ratings of a study under load time histories
 * (runtime/timesim.c, issue 17; not installed).
 */
#ifndef RQ_TIMESIM_H
#define RQ_TIMESIM_H

#include <stddef.h>

#include "rideq.h"



/* One axis of one seat (k applied), ISO 2631-1 6.1-6.3 of the weighted history. */
typedef struct rq_th_axis {
    double a_w, vdv, mtvv, peak, crest_factor, mtvv_ratio, vdv_ratio;
} rq_th_axis;

typedef struct rq_th_result {
    double fs;          /* Hz */
    size_t nt;          /* samples of the record */
    size_t n;           /* samples transformed (record + pad) */
    size_t bins;        /* frequencies solved */
    int periodic;
    double rated_s;     /* duration rated (after settling) */
    rq_th_axis *ax;     /* [(conf * nseats + seat) * 3 + axis] */
    size_t n0;          /* first sample rated */
    double *hist;       /* histories: true: the rated span of every weighted
                         * history, [((conf * nseats + seat) * 3 + axis) * nrated + t], or NULL */
    size_t nrated;
    int rated[3];       /* axes rated */
} rq_th_result;
/* DIR's histories.csv: time_s, then one column CONF.SEAT.AXIS per rated
 * history (k-weighted acceleration, m/s^2). */
void rq_write_histories_csv(const rq_th_result *h, const struct rq_study *st, FILE *f);

struct rq_results;

/* Rate every configuration of r (seats allocated) under st->th; sets r->th.
 * RQ_ERR_NUMERIC with a message when a coupled solve fails. */
rq_status rq_timesim_run(const struct rq_study *st, const rq_run_options *o, struct rq_results *r, char *err,
                         size_t errlen);
void rq_th_result_free(rq_th_result *r);

#endif
