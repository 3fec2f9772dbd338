/*
 * device.c — evaluation of the active (linear-system) devices of
 * runtime/device.h: K(j omega) of a state space by one complex LU of
 * j omega I - A, of a measured table by linear interpolation.
 */
#include <math.h>
#include <stdio.h>
#include <string.h>

#include "device.h"
#include "interface.h"
#include "mem.h"

void rq_active_free(rq_rt_active *d)
{
    if (!d) return;
    rq_free(d->name);
    rq_free(d->sens);
    rq_free(d->sorder);
    rq_free(d->act);
    rq_free(d->A);
    rq_free(d->B);
    rq_free(d->C);
    rq_free(d->D);
    rq_free(d->f);
    rq_free(d->K);
    rq_free(d->w);
    memset(d, 0, sizeof *d);
}

/* K = C (j omega I - A)^-1 B + D. */
static rq_status ss_gain(const rq_rt_active *d, double omega, rq_cplx *K, char *err, size_t errlen)
{
    size_t nx = d->nx, ns = d->ns, na = d->na;
    for (size_t j = 0; j < ns; j++)
        for (size_t i = 0; i < na; i++) K[i + j * na] = d->D ? d->D[i + j * na] : 0;
    if (!nx) return RQ_OK;
    rq_cplx *E = rq_malloc_array(nx * nx, sizeof *E), *X = rq_malloc_array(nx * ns, sizeof *X);
    rq_zlu lu = {0};
    rq_status rc = RQ_ERR_NOMEM;
    if (!E || !X) goto done;
    for (size_t j = 0; j < nx; j++)
        for (size_t i = 0; i < nx; i++) E[i + j * nx] = (i == j ? I * omega : 0) - d->A[i + j * nx];
    for (size_t k = 0; k < nx * ns; k++) X[k] = d->B[k];
    rq_la_err le = rq_zlu_factor(&lu, nx, E, nx);
    if (le == RQ_LA_NOMEM) goto done;
    if (le != RQ_LA_OK || !(lu.rcond > RQ_LA_RCOND_MIN) || rq_zlu_solve(&lu, ns, X, nx) != RQ_LA_OK) {
        snprintf(err, errlen, "device '%s' has a pole at %.6g Hz: j omega I - A is singular (reciprocal condition %.3g)",
                 d->name, omega / (2 * M_PI), lu.rcond);
        rc = RQ_ERR_NUMERIC;
        goto done;
    }
    for (size_t j = 0; j < ns; j++)
        for (size_t k = 0; k < nx; k++) {
            rq_cplx x = X[k + j * nx];
            if (x == 0) continue;
            for (size_t i = 0; i < na; i++) K[i + j * na] += d->C[i + k * na] * x;
        }
    rc = RQ_OK;
done:
    rq_zlu_free(&lu);
    rq_free(E);
    rq_free(X);
    return rc;
}

/* Linear interpolation of real and imaginary parts in frequency; exact at
 * the table's frequencies; refused outside [f_1, f_nf]. */
static rq_status frf_gain(const rq_rt_active *d, double omega, rq_cplx *K, char *err, size_t errlen)
{
    double f = omega / (2 * M_PI);
    size_t m = d->na * d->ns, nf = d->nf;
    if (!nf || f < d->f[0] || f > d->f[nf - 1]) {
        snprintf(err, errlen, "device '%s': %.6g Hz is outside its table (%.6g to %.6g Hz)", d->name, f,
                 nf ? d->f[0] : 0, nf ? d->f[nf - 1] : 0);
        return RQ_ERR_INPUT;
    }
    size_t k = 0;
    while (k + 1 < nf && d->f[k + 1] < f) k++;
    if (k + 1 == nf || d->f[k] == f) {
        memcpy(K, d->K + k * m, m * sizeof *K);
        return RQ_OK;
    }
    if (d->f[k + 1] == f) {
        memcpy(K, d->K + (k + 1) * m, m * sizeof *K);
        return RQ_OK;
    }
    double t = (f - d->f[k]) / (d->f[k + 1] - d->f[k]);
    for (size_t i = 0; i < m; i++) K[i] = (1 - t) * d->K[i + k * m] + t * d->K[i + (k + 1) * m];
    return RQ_OK;
}

rq_status rq_active_gain(const rq_rt_active *d, double omega, rq_cplx *K, char *err, size_t errlen)
{
    switch (d->kind) {
    case RQ_DEV_SS: return ss_gain(d, omega, K, err, errlen);
    case RQ_DEV_FRF: return frf_gain(d, omega, K, err, errlen);
    case RQ_DEV_HOC: break;
    }
    memset(K, 0, d->na * d->ns * sizeof *K);
    return RQ_OK;
}

rq_status rq_active_dynstiff(const rq_rt_active *d, double omega, rq_cplx *K, char *err, size_t errlen)
{
    rq_status rc = rq_active_gain(d, omega, K, err, errlen);
    if (rc != RQ_OK) return rc;
    for (size_t j = 0; j < d->ns; j++) {
        rq_cplx g = rq_jw_pow(omega, d->sorder[j]);
        for (size_t i = 0; i < d->na; i++) K[i + j * d->na] *= g;
    }
    return RQ_OK;
}
