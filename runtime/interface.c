/*
 * interface.c — the interface solve of paper Eq. 5, once, for the coupled
 * evaluation (couple.c) and the overall rating (enumerate*.c).
 *
 * With H the plant receptance between the interface channels P, the loads L
 * and the sensors S (rq_interface, computed once per study) and Z_PP the
 * dynamic stiffness of everything attached, condensed to its ports and
 * scattered onto P, a harmonic's motion solves
 *     (I + H_PP Z_PP) u_P = H_PL f_L.
 * I + H_PP Z_PP is formed with one zgemm and factored by rq_zlu_factor
 * (zgetrf, zgecon); a system whose reciprocal condition estimate is not above
 * RQ_LA_RCOND_MIN (la.h) is refused, by name, rather than solved into
 * numbers with no correct digit.  Both callers go through here, so the
 * interface path of `rideq run` and every distribution of the overall rating
 * accept and refuse the same systems, with the same message.
 */
#include <math.h>
#include <stdio.h>

#include "interface.h"

const rq_rt_seatnet *rq_seat_net(const rq_rt_seat *seat, int occupied)
{
    return occupied && seat->has_occupant ? &seat->occupied : &seat->empty;
}

rq_cplx rq_jw_pow(double omega, int order)
{
    rq_cplx r = 1;
    for (int k = 0; k < order; k++) r *= I * omega;
    return r;
}

rq_status rq_interface_dynstiff(const rq_rt_attach *a, double omega, rq_cplx *Z, char *err, size_t errlen)
{
    double rc;
    rq_status s = rq_network_dynstiff(a->net, 0.0, omega, (double *)Z, a->nports, &rc);
    if (s == RQ_ERR_NUMERIC)
        snprintf(err, errlen, "'%s' has a pole at %.6g Hz with its ports held: its dynamic stiffness is singular",
                 a->name, omega / (2 * M_PI));
    return s;
}

rq_status rq_interface_scatter(const rq_interface *ifc, const rq_rt_attach *a, double omega, rq_cplx *Z,
                               size_t ldz, rq_cplx *work, char *err, size_t errlen)
{
    rq_status s = rq_interface_dynstiff(a, omega, work, err, errlen);
    if (s != RQ_OK) return s;
    size_t np = a->nports;
    for (size_t j = 0; j < np; j++)
        for (size_t i = 0; i < np; i++)
            Z[(size_t)ifc->pidx[a->chan[i]] + (size_t)ifc->pidx[a->chan[j]] * ldz] += work[i + j * np];
    return RQ_OK;
}

rq_status rq_interface_scatter_active(const rq_interface *ifc, const rq_rt_active *d, double omega, rq_cplx *Z,
                                      size_t ldz, rq_cplx *work, char *err, size_t errlen)
{
    if (d->kind == RQ_DEV_HOC) return RQ_OK;
    rq_status s = rq_active_dynstiff(d, omega, work, err, errlen);
    if (s != RQ_OK) return s;
    for (size_t j = 0; j < d->ns; j++)
        for (size_t i = 0; i < d->na; i++)
            Z[(size_t)ifc->pidx[d->act[i]] + (size_t)ifc->oidx[d->sens[j]] * ldz] += work[i + j * d->na];
    return RQ_OK;
}

void rq_interface_loads(const rq_interface *ifc, size_t h, rq_cplx *u0, rq_cplx *y0)
{
    size_t nP = ifc->nP, nr = nP + ifc->nS;
    const rq_cplx *G = ifc->G + h * nr * (nP + ifc->nL), *f = ifc->f + h * ifc->nL;
    for (size_t i = 0; i < nr; i++) {
        rq_cplx acc = 0;
        for (size_t j = 0; j < ifc->nL; j++) acc += G[i + (nP + j) * nr] * f[j];
        if (i < nP) u0[i] = acc;
        else y0[i - nP] = acc;
    }
}

void rq_coupled_singular(char *err, size_t errlen, const char *system, const rq_rt_study *st, size_t conf,
                         size_t h, double rcond)
{
    snprintf(err, errlen, "the %s of configuration '%s' is singular at %.6g Hz (reciprocal condition %.3g)", system,
             st->conf[conf].name, st->h[h].f_hz, rcond);
}

rq_status rq_interface_factor(const rq_rt_study *st, const rq_interface *ifc, size_t conf, size_t h,
                              const rq_cplx *Z, rq_cplx *S, rq_zlu *lu, char *err, size_t errlen)
{
    size_t nP = ifc->nP, nr = nP + ifc->nS;
    const rq_cplx *G = ifc->G + h * nr * (nP + ifc->nL);
    rq_la_zgemm('N', 'N', nP, nP, nP, 1.0, G, nr, Z, nP, 0.0, S, nP);
    for (size_t i = 0; i < nP; i++) S[i + i * nP] += 1.0;
    rq_la_err le = rq_zlu_factor(lu, nP, S, nP);
    if (le == RQ_LA_NOMEM) return RQ_ERR_NOMEM;
    if (le != RQ_LA_OK || !(lu->rcond > RQ_LA_RCOND_MIN)) {
        rq_coupled_singular(err, errlen, "interface system I + H Z", st, conf, h, lu->rcond);
        return RQ_ERR_NUMERIC;
    }
    return RQ_OK;
}
