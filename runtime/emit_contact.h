/*
 * emit_contact.h — contact points and seat transmissibility in the
 * outputs of a run (runtime/emit_contact.c; not installed).
 */
#ifndef RQ_EMIT_CONTACT_H
#define RQ_EMIT_CONTACT_H

#include <stdio.h>

#include "jsonw.h"
#include "results.h"

/* results.json: a seat's "seat_value" ({axes, overall, floor_a_v} or null
 * for a seat with several floor ports) and, with contact points, its
 * "contacts" {POINT: {from, channels, factors, a_w | a_hw, a_v | a_hv}}
 * and "a_v_total". */
void rq_emit_seat_contact_json(rq_jsonw *w, const rq_results *r, size_t c, size_t s);
/* contacts.csv: per configuration and seat the seat surface (with its SEAT
 * value), each contact point and the overall vibration total value. */
void rq_write_contacts_csv(const rq_results *r, FILE *f);

#endif
