/*
 * contact.h — every contact point of a seated occupant and the seat's
 * transmissibility (issue 16; runtime/contact.c, docs/iso.md; not
 * installed).
 */
#ifndef RQ_CONTACT_H
#define RQ_CONTACT_H

#include "results.h"

/* One contact point's rating (st->contact[i]) in one configuration: the
 * k-weighted r.m.s. per axis (0 for an axis not rated; hands: a_hw with Wh,
 * k = 1) and the point vibration total value (hands: a_hv, ISO 5349-1). */
typedef struct rq_contact_result {
    double a_w[3];
    double a_v;
} rq_contact_result;

/* A seat's values beside its seat-surface rating in one configuration: the
 * overall vibration total value of the seat surface, backrest and feet
 * (ISO 2631-1 8.2.3: root-sum-square of the point values; hands are not
 * whole-body vibration and are not part of it), and the SEAT value (ISO
 * 10326-1): weighted seat-surface over weighted floor r.m.s. per axis
 * (with the seat surface's weightings) and overall (a_v over a_v). */
typedef struct rq_seat_contact {
    double a_v_total;
    int has_tx;          /* the floor is known on every rated axis */
    double tx[3];        /* per axis; 0 for an axis not rated */
    double tx_overall;
    double floor_a_v;    /* a_v of the floor with the seat surface's factors */
} rq_seat_contact;

/* Rate every contact point and seat of configuration c of r (r->conf[c].acc,
 * .sta and .floor_z filled): fills r->conf[c].contact (st->ncontacts) and
 * r->conf[c].sc (nseats), which the caller allocated. */
rq_status rq_contact_rate(const rq_results *r, size_t c);

/* The point value the PI sums for seat s of configuration c
 * (st->pi_point). */
double rq_contact_pi_value(const rq_results *r, size_t c, size_t s);

/* Weighting and k of axis a at a contact point for the study's rating
 * (hands: Wh, k = 1, ISO 5349-1); RQ_ERR_INPUT with *why when ISO 2631-1
 * gives no factor (compiler/contact.c reports it). */
rq_status rq_contact_factor(const rq_rt_study *st, int point, int a, rq_weighting *w, double *k, const char **why);

/* Seat-to-floor transmissibility of a seat network state at f_hz: the
 * rating point's acceleration over the floor's for a unit floor motion
 * at every floor port (one port for the vertical seats of rideq's
 * library); RQ_ERR_NUMERIC at a pole of the seat network. */
rq_status rq_seat_tx(const rq_rt_seatnet *sn, double f_hz, rq_cplx *T);

#endif
