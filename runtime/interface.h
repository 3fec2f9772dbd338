/*
 * interface.h — the interface solve shared by the coupled evaluation
 * (runtime/couple.c) and the overall rating (runtime/enumerate*.c); not
 * installed.
 *
 * Both solve the interface system of paper Eq. 5 (docs/theory.md):
 *     (I + H_PP Z_PP) u_P = H_PL f_L,    y_S = H_SL f_L - H_SP Z_PP u_P,
 * H the plant receptance of rq_interface, Z_PP the dynamic stiffness of the
 * attached networks scattered onto the interface channels P.  The pieces
 * below are that solve once: assembling Z_PP, the loads through the plant
 * alone, and the factorisation of I + H_PP Z_PP with its conditioning test
 * (RQ_LA_RCOND_MIN) and its failure message, so that the two callers accept
 * and refuse the same systems with the same words.
 */
#ifndef RQ_INTERFACE_H
#define RQ_INTERFACE_H

#include <stddef.h>

#include "la.h"
#include "study.h"

/* The network that stands for seat in occupancy state occupied (the empty
 * seat's when it has no occupant model). */
const rq_rt_seatnet *rq_seat_net(const rq_rt_seat *seat, int occupied);

/* (j omega)^order, by repeated multiplication (order >= 0). */
rq_cplx rq_jw_pow(double omega, int order);

/* The dynamic stiffness of attachment a at its ports, nports x nports
 * column-major into Z.  RQ_ERR_NUMERIC with "'<name>' has a pole at ... Hz
 * with its ports held: ..." in err when it is singular there. */
rq_status rq_interface_dynstiff(const rq_rt_attach *a, double omega, rq_cplx *Z, char *err, size_t errlen);

/* Z += a's dynamic stiffness scattered onto the interface channels P (Z has
 * leading dimension ldz); work holds nports^2 values.  Errors as
 * rq_interface_dynstiff. */
rq_status rq_interface_scatter(const rq_interface *ifc, const rq_rt_attach *a, double omega, rq_cplx *Z,
                               size_t ldz, rq_cplx *work, char *err, size_t errlen);

/* Z += active device d's K(j omega) (times (j omega)^order per sensor)
 * scattered onto the interface: rows at its actuators' input channels,
 * columns at its sensors' output channels (issue 23: not co-located, not
 * square).  work holds na * ns values.  Errors as rq_active_gain; a
 * harmonic-optimal-control device adds nothing. */
rq_status rq_interface_scatter_active(const rq_interface *ifc, const rq_rt_active *d, double omega, rq_cplx *Z,
                                      size_t ldz, rq_cplx *work, char *err, size_t errlen);

/* The loads of harmonic h through the plant alone: u0 = H_PL f (nP values)
 * and y0 = H_SL f (nS values). */
void rq_interface_loads(const rq_interface *ifc, size_t h, rq_cplx *u0, rq_cplx *y0);

/* Factor S = I + H_PP Z at harmonic h of configuration conf (Z nP x nP with
 * leading dimension nP; S is the caller's nP x nP workspace and gets the
 * unfactored matrix; lu gets the factors, to be freed by the caller with
 * rq_zlu_free whatever the result).  lu->rcond is the estimate unless out of
 * memory.  RQ_ERR_NUMERIC with rq_coupled_singular's message for "the
 * interface system I + H Z" when S is singular or its reciprocal condition
 * is not above RQ_LA_RCOND_MIN; RQ_ERR_NOMEM. */
rq_status rq_interface_factor(const rq_rt_study *st, const rq_interface *ifc, size_t conf, size_t h,
                              const rq_cplx *Z, rq_cplx *S, rq_zlu *lu, char *err, size_t errlen);

/* The message of a coupled system that cannot be trusted: "the <system> of
 * configuration '<name>' is singular at <f> Hz (reciprocal condition <r>)". */
void rq_coupled_singular(char *err, size_t errlen, const char *system, const rq_rt_study *st, size_t conf,
                         size_t h, double rcond);

#endif
