/*
 * emit_active.h — active devices in the outputs of a run (issue 23;
 * runtime/emit_active.c; not installed).
 */
#ifndef RQ_EMIT_ACTIVE_H
#define RQ_EMIT_ACTIVE_H

#include <stdio.h>

#include "jsonw.h"
#include "results.h"

/* results.json: a configuration's "active" (its active devices, the
 * closed-loop poles, the harmonic optimal control's forces); nothing
 * without active devices. */
void rq_emit_conf_active_json(rq_jsonw *w, const rq_results *r, size_t c);
/* The table: the closed-loop line and the forces' lines. */
void rq_print_conf_active(const rq_results *r, size_t c, FILE *out);

#endif
