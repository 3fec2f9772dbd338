/*
 * studyc.h — compiler entry points for plants and studies (not installed).
 */
#ifndef RQ_STUDYC_H
#define RQ_STUDYC_H

#include "front.h"
#include "plant.h"
#include "study.h"

/* A seat's network for one occupancy state (compose.c): the seat network
 * with only its floor ports left as ports, the occupant (NULL: empty seat)
 * merged at its port occ_port onto the seat's surface node, and an output
 * "rating" = acceleration of rate_node in z.  Errors on s at span, an
 * unknown rate_node at rate_span (where it is named). */
rq_status rq_net_seat(rq_session *s, const rq_network *seat, const char *floor_node, const rq_network *occ,
                      const char *occ_port, const char *surface_node, const char *rate_node, rq_span span,
                      rq_span rate_span, rq_network **out);

/* Load a `kind: plant` file (plant.c). */
rq_status rq_plant_load(rq_session *s, const char *path, rq_span from, rq_plant **out);

rq_status rq_plant_from_doc(rq_session *s, const rq_doc *doc, rq_plant **out);
/* rq_plant_load that also gives the plant's document (docp may be NULL). */
rq_status rq_plant_load_doc(rq_session *s, const char *path, rq_span from, rq_plant **out, const rq_doc **docp);
/* rq_plant_static_share, rq_plant_highest_mode_hz: runtime/plant.h. */
/* The truncation check of a modal plant (docs/theory.md): a positioned
 * warning on its `frequencies:` (context: loads_at) when the study's
 * highest harmonic, the band's included, is above 0.5 of the highest
 * retained mode.  No-op for other plants. */
void rq_plant_check_truncation(rq_session *s, const rq_doc *doc, const rq_rt_study *st, rq_span loads_at);

/* Active devices (devicec.c, issue 23): whether a configuration's device
 * entry dn is one (sensors, actuators, or a statespace/transfer/zpk/frf/hoc
 * form), and its compilation into a (0, or -1 with errors on s; a is
 * freed by the caller with rq_active_free either way). */
int rq_device_is_active(const rq_node *dn);
int rq_device_active(rq_session *s, const rq_doc *sd, const rq_node *dn, const rq_rt_study *st, rq_rt_active *a);

/* Elaborate a resolved study document (study.c). */
rq_status rq_study_elaborate(rq_session *s, const rq_doc *doc, rq_rt_study **out);

/* `criteria:` of a study into st->crit (NULL without); `rideq check` of a
 * kind: criteria file alone (criteria.c).  0, or -1 with errors on s. */
int rq_criteria_load(rq_session *s, rq_rt_study *st, const rq_doc *sd);
int rq_kind_check_criteria(rq_session *s, const rq_doc *doc);

/* `contacts:` of the seat map sm (after its seats and the study's
 * stations) into st->contact and hidden stations, and `rating: {pi}` of
 * the study sd (after evaluate: and the loads' band; contact.c).  0, or -1
 * with errors on s. */
int rq_contacts_load(rq_session *s, rq_rt_study *st, const rq_doc *sm, const rq_doc *sd);
/* `psd:` of a loads document (random loads, issue 17; loadsc.c) into
 * st->psd, the plant inputs checked against st->plant (NULL: `rideq check`
 * of the loads alone).  0, or -1 with errors on s. */
int rq_loads_psd(rq_session *s, rq_rt_study *st, const rq_doc *ld, const rq_node *psd);
/* `time_history:` of a loads document (load time histories, issue 17;
 * loadsc.c) into st->th.  0, or -1 with errors on s. */
int rq_loads_time_history(rq_session *s, rq_rt_study *st, const rq_doc *ld, const rq_node *th);

/* The seats of a seat-map document into st (st->plant NULL: nothing is
 * attached); study.c.  0, or -1 with errors on s. */
int rq_study_seats(rq_session *s, rq_rt_study *st, const rq_doc *sm);

#endif
