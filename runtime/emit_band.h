/*
 * emit_band.h — mass, rotor-speed band and health guidance in the outputs of
 * a run (runtime/emit_band.c; not installed).
 */
#ifndef RQ_EMIT_BAND_H
#define RQ_EMIT_BAND_H

#include <stdio.h>

#include "results.h"

/* results.json: "mass" and, with a band, "rotor_speed" (top level). */
void rq_emit_model_json(rq_jsonw *w, const rq_results *r);
/* results.json: a configuration's "pi_nominal" and "band" (with a band). */
void rq_emit_conf_band_json(rq_jsonw *w, const rq_results *r, size_t c);
/* results.json: a seat's "band_worst" (with a band) and "health" (purpose health). */
void rq_emit_seat_extra_json(rq_jsonw *w, const rq_results *r, size_t c, size_t s);
/* results.json: a seat's "states" {empty, occupied} (of its networks). */
void rq_emit_seat_states_json(rq_jsonw *w, const rq_rt_seat *seat);
/* band.csv: one row per configuration and speed. */
void rq_write_band_csv(const rq_results *r, FILE *f);
/* The table: the mass line (and the band line), and a configuration's band line. */
void rq_print_model(const rq_results *r, FILE *out);
void rq_print_conf_band(const rq_results *r, size_t c, FILE *out);
/* The table's health column of a seat (purpose health). */
void rq_health_text(const rq_results *r, size_t c, size_t s, char *buf, size_t n);

/* ",v" to a CSV row: v in its shortest round-trip form (rq_num_format),
 * -0 as 0. */
void rq_emit_csv_num(FILE *f, double v);

#endif
