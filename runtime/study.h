/*
 * study.h — a study ready to evaluate (not installed).
 *
 * compiler/study.c elaborates the YAML study, plant, loads and seat map into
 * this structure; runtime/couple.c evaluates it.  The runtime never sees
 * YAML: everything here is resolved numbers, compiled networks and channel
 * indices into the plant.
 */
#ifndef RQ_STUDY_H
#define RQ_STUDY_H

#include <stddef.h>

#include "device.h"
#include "la.h"
#include "plant.h"
#include "rideq.h"

/* One network attached to the plant: network port k drives plant channel
 * chan[k] (an input index that is a port of the plant; pout[k] is the
 * matching output index). */
typedef struct rq_rt_attach {
    char *name;
    rq_network *net;   /* owned */
    size_t nports;
    size_t *chan;
    size_t *pout;
} rq_rt_attach;

typedef struct rq_rt_harmonic {
    double f_hz;
    size_t nf;
    size_t *in;        /* plant input index of each force */
    rq_cplx *amp;      /* complex peak amplitude (N or N m) */
} rq_rt_harmonic;

/* A rotor-speed band of the loads (`rotor_speed:` of a loads file,
 * docs/studies.md): the loads re-evaluated with their rotor-speed param at
 * each speed of the band, so the harmonics' frequencies (and any amplitude
 * written in terms of that param) follow the rotor speed.  h holds n * nh
 * harmonics, speed-major, each speed's in the order of the nominal ones. */
typedef struct rq_rt_band {
    char *param;       /* the loads param that is the rotor speed */
    double nominal;    /* its value in the loads file (the nominal speed) */
    size_t n;          /* speeds in the band; 0: no band */
    double *speed;     /* values of the param */
    double *percent;   /* 100 speed / nominal */
    rq_rt_harmonic *h; /* n * nh */
    int worst;         /* rating: {rotor_speed: worst} */
} rq_rt_band;

/* The network state of a seat: empty (the seat alone) or occupied (seat and
 * occupant composed).  rate_out is the network output at the rating node
 * (rate_order: 0 displacement, 1 velocity, 2 acceleration). */
typedef struct rq_rt_seatnet {
    rq_rt_attach at;
    long rate_out;
    int rate_order;
} rq_rt_seatnet;

typedef struct rq_rt_seat {
    char *name;
    int crew;          /* always occupied */
    int has_at;
    double at[2];      /* cabin position for pictures */
    rq_rt_seatnet empty, occupied;
    int has_occupant;  /* occupied.at.net != NULL */
    long floor_out[2]; /* plant output (displacement-convertible) for x, y; -1 none */
    int rate_axis[3];  /* axes rated: x, y, z */
} rq_rt_seat;

/* A station (`stations:` of the study, issue 16): plant outputs rated
 * without an occupant, one per axis (-1: axis not rated); the plant's
 * outputs are displacement-normalized (runtime/plant.h), so the
 * acceleration is -omega^2 y. */
typedef struct rq_rt_station {
    char *name;
    long out[3];
} rq_rt_station;

/* A contact point of a seat's occupant other than the seat surface (the
 * seat map's `contacts:`, issue 16; docs/iso.md): the backrest and the feet
 * rated with ISO 2631-1's weightings and k-factors (Table 1, 8.2.2), the
 * hands with ISO 5349-1's Wh and the vibration total value a_hv.  Its
 * acceleration is the seat's rated one (from surface), the seat's floor
 * (from floor: the floor x and y the seat rates, z at the seat's floor
 * port) or plant outputs (a hidden station st->station[sta], sta >=
 * nstations, evaluated with the named stations); a point offset r from a
 * plant node moves with it rigidly, a = a_N + (d^2 theta_N / dt^2) x r
 * (small rotations). */
enum { RQ_CP_BACKREST, RQ_CP_FEET, RQ_CP_HANDS, RQ_CP_COUNT };
enum { RQ_CP_FROM_SURFACE, RQ_CP_FROM_FLOOR, RQ_CP_FROM_OUTPUTS };
typedef struct rq_rt_contact {
    size_t seat;
    int point;         /* RQ_CP_* */
    int from;          /* RQ_CP_FROM_* */
    size_t sta;        /* RQ_CP_FROM_OUTPUTS: its station */
    int axis[3];       /* axes rated */
    char *source;      /* "surface", "floor", the plant node, or "channels" */
    int has_offset;    /* node: N with offset: a point rigidly offset from N */
    double offset[3];  /* m, from N */
    size_t sta_rot;    /* with an offset: the station of N.rx, N.ry, N.rz */
} rq_rt_contact;

/* "backrest", "feet", "hands" (runtime/contact.c). */
const char *rq_contact_point_name(int point);

/* Vibration criteria (`criteria:` of the study, kind: criteria; issue 16,
 * compiler/criteria.c): one limit (peak, m/s^2; 0: none) per station class
 * (RQ_CRIT_CREW, _PASSENGER, _STATION), harmonic and axis. */
enum { RQ_CRIT_CREW, RQ_CRIT_PASSENGER, RQ_CRIT_STATION, RQ_CRIT_NCLASS };
#define RQ_CRIT_G 9.80665 /* standard gravity, m/s^2 */
typedef struct rq_rt_criteria {
    char *name;                   /* the criteria document's */
    int has_class[RQ_CRIT_NCLASS];
    double *limit;                /* [(class * nh + h) * 3 + axis] */
} rq_rt_criteria;

/* "crew", "passenger", "station" (runtime/criteria.c). */
const char *rq_criteria_class_name(int c);

/* Random loads (`psd:` of a loads file, issue 17; compiler/loadsc.c,
 * runtime/psd.c): the one-sided cross-spectral density matrix of the forces
 * at nin plant inputs, S(f) (N^2/Hz, Hermitian positive semidefinite),
 * tabulated at nf increasing frequencies and linear in f between them; zero
 * outside [f[0], f[nf-1]]. */
typedef struct rq_rt_psd {
    size_t nin;
    size_t *in;        /* plant input index of each force */
    size_t nf;
    double *f;         /* Hz, strictly increasing, > 0 */
    rq_cplx *S;        /* S[k * nin * nin + i + j * nin] at f[k] */
    double rtol;       /* relative accuracy of the integrals (1e-6 unless set) */
} rq_rt_psd;

/* Load time histories (`time_history:` of a loads file, issue 17;
 * compiler/loadsc.c, runtime/timesim.c): nt samples at fs of the forces at
 * nin plant inputs, F[t + j * nt] (N or N m). */
typedef struct rq_rt_th {
    size_t nin;
    size_t *in;        /* plant input index of each force */
    size_t nt;
    double fs;         /* Hz */
    double *F;         /* nt x nin, column-major */
    int periodic;      /* the record is one period of a periodic load (else a transient) */
    double pad_s;      /* transient: zeros appended so the response decays */
    double settle_s;   /* output ignored at the start */
    int histories;     /* write the weighted histories (histories.csv) */
} rq_rt_th;

typedef struct rq_rt_config {
    char *name;
    size_t ndev;
    rq_rt_attach *dev; /* owned */
    /* active devices (runtime/device.h, issue 23): linear systems from
     * sensor outputs to actuator inputs, and harmonic optimal control */
    size_t nact;
    rq_rt_active *act; /* owned */
} rq_rt_config;

/* The point value the study's PI (paper Eq. 16) sums (rating: {pi: ...}):
 * the seat surface's a_v, the overall vibration total value of the seat,
 * backrest and feet (ISO 2631-1 8.2.3), or one contact point's value. */
enum { RQ_PI_SEAT, RQ_PI_TOTAL, RQ_PI_BACKREST, RQ_PI_FEET, RQ_PI_HANDS };

typedef struct rq_rt_rating {
    rq_posture posture;
    rq_location location;
    rq_purpose purpose;
    double exposure_s; /* for VDV */
} rq_rt_rating;

struct rq_study {
    char *name;
    rq_plant *plant;   /* owned */
    size_t nh;
    rq_rt_harmonic *h;
    size_t nseats;
    rq_rt_seat *seat;
    size_t nconf;
    rq_rt_config *conf;
    size_t baseline;
    rq_rt_rating rating;
    rq_rt_band band;           /* rotor-speed band of the loads, if any */
    /* the take-off mass the loads were scaled to (`take_off_mass:` of the
     * loads file; negative when not given), stated beside the model's mass */
    double tow_kg;
    /* evaluate: {overall, occupied} of the study file */
    int eval_overall;          /* evaluate.overall: true */
    unsigned char *eval_occ;   /* evaluate.occupied as a mask, or NULL: everyone */
    size_t nstations;          /* stations: of the study */
    rq_rt_station *station;
    rq_rt_criteria *crit;      /* criteria: of the study, or NULL */
    size_t ncontacts;          /* contacts: of the seat map (issue 16) */
    rq_rt_contact *contact;
    size_t nsta_hidden;        /* stations after the named ones: the contact points' plant outputs */
    int pi_point;              /* rating: {pi: ...}: RQ_PI_SEAT (paper Eq. 16), RQ_PI_TOTAL or RQ_PI_BACKREST + point */
    rq_rt_psd *psd;            /* psd: of the loads (random loads; nh is 0), or NULL */
    rq_rt_th *th;              /* time_history: of the loads (nh is 0), or NULL */
};
typedef struct rq_study rq_rt_study;

void rq_rt_study_free(rq_rt_study *st);

/* The harmonic-optimal-control actuators of configuration conf (the sum of
 * their na). */
size_t rq_conf_hoc_count(const rq_rt_study *st, size_t conf);
/* The most ports of any network attached in configuration conf (or in
 * every configuration: RQ_ALL_CONFS) and of any seat, and the most outputs
 * of any seat network: workspace sizes (at least 1). */
#define RQ_ALL_CONFS ((size_t)-1)
size_t rq_study_max_ports(const rq_rt_study *st, size_t conf);
size_t rq_study_max_outputs(const rq_rt_study *st);
/* Stations evaluated by a coupled solve: the named ones, then the contact
 * points' hidden ones. */
static inline size_t rq_study_nsta(const rq_rt_study *st) { return st->nstations + st->nsta_hidden; }

/* Acceleration amplitudes (complex peak, m/s^2) at one seat's rating point
 * for every harmonic: acc[axis + 3*h]. */
typedef struct rq_seat_response {
    rq_cplx *acc;      /* 3 * nh */
} rq_seat_response;

/* Per-configuration evaluation: acc[seat][axis + 3 h] for the occupancy
 * mask occ (1 occupied), interface conditioning, and the path used. */
typedef struct rq_eval_out {
    rq_cplx *acc;      /* nseats * 3 * nh, seat-major */
    double rcond_min;  /* smallest reciprocal condition of I + H Z over harmonics */
    size_t rcond_h;    /* harmonic where it occurs */
    rq_cplx *sta;      /* rq_study_nsta * 3 * nh, station-major (0 for an axis not rated), or NULL: not wanted */
    rq_cplx *floor_z;  /* nseats * nh: the floor's z acceleration at a seat's single floor port (0 for a
                          seat with several), seat-major, or NULL: not wanted (seat transmissibility) */
} rq_eval_out;

/* Plant receptances at the interface for all harmonics, computed once per
 * study and shared by every configuration and occupancy (couple.c).  The
 * interface channels P are every plant port a device or seat attaches to;
 * rows of G are P's outputs then the sensors S, columns P's inputs then the
 * loads L. */
typedef struct rq_interface rq_interface;
#define RQ_IFC_NONE ((size_t)-1)
struct rq_interface {
    size_t nP, nL, nS;
    size_t *P;        /* plant input index of each interface channel */
    size_t *Pout;     /* matching plant output index */
    long *pidx;       /* plant input index -> position in P, or -1 */
    /* An active device's sensor that is no port output and its actuator that
     * is no port input are interface channels with one side only: P[i] (or
     * Pout[i]) is RQ_IFC_NONE and G's column (or row) i is zero. */
    long *oidx;       /* plant output index -> position in P (Pout), or -1 */
    size_t *L;        /* plant input index of each load */
    size_t *S;        /* plant output index of each sensor */
    long *sidx;       /* plant output index -> position in S, or -1 */
    size_t nh;
    rq_cplx *G;       /* per harmonic (nP + nS) x (nP + nL), ld nP + nS */
    rq_cplx *f;       /* per harmonic, nL load amplitudes */
    double plant_rcond;
    struct rq_frf_plan *plan; /* the plant's frequency-response plan (its poles) */
    /* the contact points' hidden stations (rq_study_nsta > nstations): their
     * outputs' receptances apart from G, so that the seats' and named
     * stations' numbers are the same bits with or without them, and the
     * overall rating's enumeration does not carry them */
    size_t nH;
    size_t *H;        /* plant output index of each, station-major, rated axes in order */
    rq_cplx *GH;      /* per harmonic nH x (nP + nL), ld nH */
};


rq_status rq_interface_new(const rq_rt_study *st, int nthreads, rq_interface **out, char *err, size_t errlen);
void rq_interface_free(rq_interface *ifc);

/* Coupled response through the interface (paper Eq. 5; docs/theory.md):
 * u_P = (I + H_PP Z_PP)^-1 H_PL f_L,  y_S = H_SL f_L - H_SP Z_PP u_P.
 * acc must hold nseats*3*nh values.  RQ_ERR_NUMERIC with a message in err
 * when the interface system is singular at some harmonic. */
rq_status rq_eval_coupled(const rq_rt_study *st, const rq_interface *ifc, size_t conf,
                          const unsigned char *occ, rq_eval_out *out, char *err, size_t errlen);

/* rq_eval_coupled that also gives the forces (complex peak, N or N m,
 * applied to the plant) of the configuration's harmonic-optimal-control
 * actuators, in device then actuator order: hoc_f[k + nhoc * h] (nhoc =
 * rq_conf_hoc_count; hoc_f may be NULL). */
rq_status rq_eval_coupled_hoc(const rq_rt_study *st, const rq_interface *ifc, size_t conf,
                              const unsigned char *occ, rq_eval_out *out, rq_cplx *hoc_f, char *err, size_t errlen);

/* The same response from one monolithic linear system per harmonic (plant
 * dynamic matrix + every network's state space), for checking. */
rq_status rq_eval_monolithic(const rq_rt_study *st, size_t conf, const unsigned char *occ,
                             rq_eval_out *out, char *err, size_t errlen);
rq_status rq_eval_monolithic_hoc(const rq_rt_study *st, size_t conf, const unsigned char *occ, rq_eval_out *out,
                                 rq_cplx *hoc_f, char *err, size_t errlen);

#endif
