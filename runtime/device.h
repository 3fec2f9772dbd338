/*
 * device.h — devices given as linear systems (issue 23; not installed).
 *
 * The paper's Eq. 5 treats everything attached to the plant as a
 * "controller" K_m from the plant's outputs to forces on its inputs; a
 * passive network (runtime/network.h) is the co-located case.  An active
 * device is that K_m in its general form: from ns sensor channels (plant
 * outputs, each read as displacement, velocity or acceleration: w_j =
 * (j omega)^order_j d_j with d the displacement-normalised output) to na
 * actuator channels (plant inputs), not necessarily co-located, square or
 * symmetric.  The sign is the networks': F = K w is the force the host
 * applies to the device, so the plant's actuator inputs receive -F (paper:
 * f = f_v - f_m, f_m = K_m y).  Units: F in N (N m), w in m, m/s, m/s^2
 * (rad, ... for rotational channels).
 *
 * Kinds:
 *   RQ_DEV_SS   x' = A x + B w, F = C x + D w  (statespace, or a transfer
 *               matrix realised entry by entry by compiler/devicec.c)
 *   RQ_DEV_FRF  a measured K(j omega) table, linear interpolation of the
 *               real and imaginary parts between its frequencies
 *   RQ_DEV_HOC  harmonic optimal control: no K; at each harmonic the
 *               actuator forces minimising sum_j w_j |a_j|^2 + beta |f|^2
 *               over the sensors' responses a (runtime/couple.c)
 */
#ifndef RQ_DEVICE_H
#define RQ_DEVICE_H

#include <stddef.h>

#include "la.h"
#include "rideq.h"

typedef enum { RQ_DEV_SS, RQ_DEV_FRF, RQ_DEV_HOC } rq_dev_kind;

typedef struct rq_rt_active {
    char *name;
    rq_dev_kind kind;
    size_t ns, na;
    size_t *sens;     /* plant output index of each sensor */
    int *sorder;      /* 0 displacement, 1 velocity, 2 acceleration */
    size_t *act;      /* plant input index of each actuator */
    /* RQ_DEV_SS: nx states; A nx x nx, B nx x ns, C na x nx, D na x ns
     * (column-major, leading dimension = rows; D zero when not given) */
    size_t nx;
    double *A, *B, *C, *D;
    /* RQ_DEV_FRF: nf ascending frequencies (Hz) and K per frequency, na x ns
     * column-major: K[i + j*na + k*na*ns] */
    size_t nf;
    double *f;
    rq_cplx *K;
    /* RQ_DEV_HOC: sensor weights (ns, >= 0) and the effort penalty beta */
    double *w;
    double effort;
} rq_rt_active;

void rq_active_free(rq_rt_active *d);

/* K(j omega) into K (na x ns, leading dimension na) in the device's own
 * units (force per sensor quantity).  RQ_ERR_NUMERIC with "device '<name>'
 * has a pole at ... Hz" when j omega I - A is singular; RQ_ERR_INPUT when
 * omega is outside an FRF table; RQ_ERR_NOMEM. */
rq_status rq_active_gain(const rq_rt_active *d, double omega, rq_cplx *K, char *err, size_t errlen);

/* K(j omega) times (j omega)^order_j on column j: force per sensor
 * displacement, ready to scatter onto the interface. */
rq_status rq_active_dynstiff(const rq_rt_active *d, double omega, rq_cplx *K, char *err, size_t errlen);

#endif
