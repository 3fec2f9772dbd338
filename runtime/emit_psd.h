/*
 * emit_psd.h — random loads in the outputs of a run (runtime/emit_psd.c;
 * not installed).
 */
#ifndef RQ_EMIT_PSD_H
#define RQ_EMIT_PSD_H

#include <stdio.h>

#include "jsonw.h"
#include "results.h"

/* results.json: the top-level "random_loads" (grid and settings); nothing
 * without random loads. */
void rq_emit_psd_json(rq_jsonw *w, const rq_results *r);
/* results.json: a configuration's "random" {SEAT: {x, y, z: estimators}}. */
void rq_emit_conf_psd_json(rq_jsonw *w, const rq_results *r, size_t c);
/* The table's line on the grid. */
void rq_print_psd(const rq_results *r, FILE *out);

#endif
