/*
 * report.h — pictures of a study run: SVG figures and a self-contained
 * HTML report (docs/report.md; not installed).
 *
 * rq_report_write (public, rideq.h) draws, from the results of rq_study_run
 * and optionally the overall rating of rq_overall_run:
 *   plots/weighting.svg        ISO 2631-1 weightings used, harmonics marked (paper Fig. 1)
 *   plots/frf-SEAT.svg         rating-point acceleration per unit load, x/y/z, every
 *                              configuration, resonances and harmonics marked
 *   plots/vdv-rel.svg          VDV_rel per seat and configuration (paper Fig. 6, top)
 *   plots/comfort-CONF.svg     VDV_rel and a_v with the ISO comfort classes, baseline vs
 *                              CONF (paper Fig. 6 a-c)
 *   plots/overall.svg          PI min and max vs passengers, spread shaded (paper Fig. 7)
 *   plots/seatmap-CONF.svg     most / least comfortable distributions per n_p, seats
 *                              coloured by a_v (paper Fig. 8)
 *   report.html                all of them inline, with the tables and the model summary
 * The last two figures need the overall rating; without it the report says so.
 */
#ifndef RQ_REPORT_H
#define RQ_REPORT_H

#include <stddef.h>

#include "la.h"
#include "rideq.h"

/* The entry point, public in rideq.h (repeated here for the internal
 * callers): figures and report.html into dir. */
rq_status rq_report_write(const rq_results *r, const rq_report_options *o, const char *dir, char *err,
                          size_t errlen);

/* The grid and the load pattern of the frequency-response figures
 * (internal; tests).  The pattern is harmonic `pattern`'s forces divided by
 * their norm |F| = (sum |F_i|^2)^(1/2), applied at every frequency, so the
 * response at that harmonic's frequency times |F| is the acceleration
 * rq_study_run reports for it. */
typedef struct rq_report_frf {
    size_t nf;
    double *f_hz;        /* ascending; contains every harmonic frequency in range */
    size_t pattern;      /* harmonic whose forces make the pattern */
    double load_norm;    /* |F| of that harmonic (N) */
    size_t nconf, nseats;
    rq_cplx *acc;        /* acc[a + 3 (k + nf (s + nseats c))], (m/s^2) per N */
} rq_report_frf;

/* Frequency responses of every configuration at the occupancy of r (the
 * study's own harmonics are not touched: a shallow copy of the study takes
 * the grid as unit harmonics).  *out owns its arrays: free with
 * rq_report_frf_free.  RQ_ERR_NUMERIC with a message when a grid frequency
 * is a pole or the coupled system is singular, RQ_ERR_INPUT when the study
 * has no loads, RQ_ERR_NOMEM. */
rq_status rq_report_frf_compute(const rq_results *r, size_t npoints, double from_hz, double to_hz, int nthreads,
                                rq_report_frf *out, char *err, size_t errlen);
void rq_report_frf_free(rq_report_frf *f);

/* File-name form of a seat or configuration name: [A-Za-z0-9._+-] kept,
 * anything else '_', never starting with '.'; at most n - 1 bytes. */
void rq_report_file_part(const char *name, char *out, size_t n);

#endif
