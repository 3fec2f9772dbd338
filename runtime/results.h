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

/* ISO 2631-1 Annex B health guidance of one seat (rating purpose health):
 * the caution zone position by Eq. B.1 (k a_w of the worst axis) and Eq.
 * B.2 (k VDV of the worst axis), and the exposures at which each reaches
 * the lower bound of the zone (a_w T^(1/2) and VDV ~ T^(1/4) constant). */
typedef struct rq_seat_health {
    rq_iso_health h;
    double allowed_b1_s;  /* 8 h (b1_lower / a_w)^2 */
    double allowed_b2_s;  /* exposure (b2_lower / VDV)^4 */
} rq_seat_health;

typedef struct rq_conf_result {
    const char *name;
    rq_seat_result *seat;
    double rcond_min;     /* interface (or monolithic) system */
    double rcond_f_hz;
    rq_cplx *acc;         /* nseats * 3 * nh */
    rq_cplx *sta;         /* nstations * 3 * nh: the stations' accelerations */
    char *failure;        /* why it could not be evaluated (partial results), or NULL */
    rq_seat_health *health; /* per seat, rating purpose health only; NULL otherwise */
    /* rotor-speed band (st->band.n speeds; runtime/band.c): PI and seat
     * ratings at every speed (speed-major, VDV_rel to the baseline at the same
     * speed), the speed of the largest PI and of each seat's largest a_v */
    double *band_pi;
    rq_seat_result *band_seat;
    rq_seat_health *band_health;  /* purpose health only */
    size_t band_worst_pi;
    size_t *band_worst_seat;
    double pi_nominal;            /* PI at the nominal speed (r->pi is the rated one) */
    /* active devices (issue 23): the closed-loop poles when a controller
     * closes a loop (NULL otherwise), and the forces of the harmonic
     * optimal control's nhoc actuators per harmonic, hoc_f[k + nhoc * h] */
    struct rq_stability *stab;
    size_t nhoc;
    rq_cplx *hoc_f;
    /* contact points and seat transmissibility (runtime/contact.c) */
    rq_cplx *floor_z;             /* nseats * nh: floor z at the seat's floor port */
    struct rq_contact_result *contact; /* st->ncontacts */
    struct rq_seat_contact *sc;   /* nseats */
    rq_cplx *cacc;                /* st->ncontacts * 3 * nh: each contact point's acceleration */
} rq_conf_result;

struct rq_results {
    const rq_rt_study *st;
    /* plant poles worth reporting: unstable or marginal ones and those within
     * 5 % of a harmonic (rq_frf_pole_report) */
    size_t npoles, nunstable, nmarginal;
    struct rq_frf_pole_note *poles;
    int monolithic;
    unsigned char *occ;   /* occupancy used, per seat */
    rq_conf_result *conf; /* nconf (st->nconf) */
    size_t nconf;         /* kept so that freeing needs no study */
    double *pi;           /* paper Eq. 16 per configuration */
    const struct rq_overall *overall; /* borrowed (rq_results_set_overall), or NULL */
    size_t noverrides;                /* rq_results_set_overrides (borrowed) */
    const char *const *override_path;
    const double *override_value;
    size_t nfailed;       /* configurations with a failure (partial results) */
    struct rq_psd_result *psd; /* random loads (runtime/psd.h), or NULL */
    struct rq_th_result *th;   /* load time histories (runtime/timesim.h), or NULL */
};

/* Rate accelerations acc (3*nh) of one seat; hl (may be NULL) gets the
 * Annex B health guidance when the rating purpose is health. */
rq_status rq_rate_seat(const rq_rt_study *st, const rq_cplx *acc, rq_seat_result *r, rq_seat_health *hl);
/* Annex B health guidance of a seat from its worst axis's k-weighted a_w
 * and VDV over exposure T (s) into hl (run.c). */
rq_status rq_seat_health_assess(double aw, double vdv, double T, rq_seat_health *hl);

/* Rate every configuration of r over the study's rotor-speed band (one
 * coupled solve per speed and harmonic, through one interface holding the
 * plant's receptances at every band frequency); with rating rotor_speed
 * worst, each seat's rating becomes its worst over the band and the PI the
 * largest.  Nothing to do without a band. */
rq_status rq_band_run(const rq_rt_study *st, const rq_run_options *o, rq_results *r, char *err, size_t errlen);

/* The model's masses (kg): the plant's (negative when unknown), the seats'
 * (every seat network, occupied or not) and the occupants' of the seats
 * occupied in occ (NULL: every seat). */
void rq_study_masses(const rq_rt_study *st, const unsigned char *occ, double *plant, double *seats,
                     double *occupants);

#endif
