/*
 * emit_harmonics.h — per-harmonic levels in the outputs of a run
 * (runtime/emit_harmonics.c; not installed).
 */
#ifndef RQ_EMIT_HARMONICS_H
#define RQ_EMIT_HARMONICS_H

#include <stdio.h>

#include "jsonw.h"
#include "results.h"

/* Standard acceleration of gravity (m/s^2), for levels in g. */
#define RQ_STANDARD_GRAVITY 9.80665

/* The level of one complex peak acceleration a (m/s^2): |a| in m/s^2 and
 * in g, and arg a in degrees [-180, 180]. */
void rq_harmonic_level(rq_cplx a, double *peak, double *peak_g, double *phase_deg);
/* results.json: a seat's "levels" {x, y, z: {peak, peak_g, phase_deg}}. */
/* "levels" of one rated point: acc holds 3 * nh complex peaks (axis +
 * 3 h), rated[a] says which axes are written. */
void rq_emit_levels_json(rq_jsonw *w, const rq_rt_study *st, const rq_cplx *acc, const int rated[3]);
void rq_emit_seat_levels_json(rq_jsonw *w, const rq_results *r, size_t c, size_t s);
/* results.json: the top-level "stations" [{name, channels}] (with stations). */
void rq_emit_stations_json(rq_jsonw *w, const rq_rt_study *st);
/* results.json: a configuration's "stations" {NAME: {acceleration, levels}}
 * (with stations; the rated axes only). */
void rq_emit_conf_stations_json(rq_jsonw *w, const rq_results *r, size_t c);
/* harmonics.csv: one row per configuration, seat or station, harmonic and
 * (rated) axis; a station's role is "station". */
void rq_write_harmonics_csv(const rq_results *r, FILE *f);

/* criteria.csv (with criteria): one row per configuration and rated point
 * a limit applies to: class, limits, pass, the worst ratio and where, the
 * exceedance index. */
void rq_write_criteria_csv(const rq_results *r, FILE *f);

#endif
