/*
 * floor.c — a seat (and its occupant) driven by a measured floor
 * acceleration (issue 17, floor-acceleration records; docs/studies.md).
 *
 * The seat network's state space (runtime/network.h, from lowering) has
 * the port's displacement u, velocity u' and acceleration u'' as inputs:
 *     x' = A x + B_0 u + B_1 u' + B_2 u'',   y = C x + D_0 u + D_1 u' + D_2 u''.
 * A measured record gives u'' only, and integrating it twice would drift
 * without bound (a DC offset such as gravity).  The seat floats on its
 * floor, so its motion relative to the floor depends on u'' alone: with
 *     P = -A^-1 B_0,   Q = A^-1 (P - B_1),   z = x - P u - Q u',
 *     z' = A z + (B_2 - Q) u'',   y = C z + D_2 u'' + (C P + D_0) u + (C Q + D_1) u'
 * and for the rating output (an acceleration) the last two terms vanish: a
 * constant floor displacement or velocity gives no acceleration.  That is
 * checked (relative 1e-9 of the terms' scale) when the filter is made.
 * A is the network with its ports held: no rigid-body mode, invertible.
 *
 * Discretisation: first-order hold (the record linear between samples),
 * exact for that input through the matrix exponential of the augmented
 * matrix [[A h, b h, 0], [0, 0, 1], [0, 0, 0]] (Van Loan 1978, IEEE TAC
 * 23(3):395-404; Franklin, Powell & Workman, Digital Control, 3rd ed.,
 * 6.3.2): x_{k+1} = Phi x_k + (G0 - G1) u''_k + G1 u''_{k+1}.  The
 * exponential is by scaling and squaring with an 18-term Taylor series
 * (the networks here have a few tens of states; the scaled norm is at most
 * 1/2, where the truncation is below 1e-20).  The filter starts in the
 * steady state of the first sample, like the ISO weighting filters, so a
 * DC offset gives no start transient.
 */
#include <math.h>
#include <stdio.h>
#include <string.h>

#include "floor.h"
#include "mem.h"
#include "network.h"

struct rq_floor_filter {
    size_t n;
    double *Phi;   /* n x n */
    double *g0;    /* G0 - G1 */
    double *g1;
    double *c;     /* output row */
    double d;      /* feedthrough of u'' */
    double *x, *xn;
    double uprev;
    int started;
};

void rq_floor_filter_free(rq_floor_filter *f)
{
    if (!f) return;
    rq_free(f->Phi);
    rq_free(f->g0);
    rq_free(f->g1);
    rq_free(f->c);
    rq_free(f->x);
    rq_free(f->xn);
    rq_free(f);
}

/* C = A B (n x n, ld n). */
static void mul(size_t n, const double *A, const double *B, double *C)
{
    for (size_t j = 0; j < n; j++)
        for (size_t i = 0; i < n; i++) {
            double s = 0;
            for (size_t k = 0; k < n; k++) s += A[i + k * n] * B[k + j * n];
            C[i + j * n] = s;
        }
}

/* E = expm(M), n x n; RQ_ERR_NOMEM. */
static rq_status expm(size_t n, const double *M, double *E)
{
    double *S = rq_malloc_array(n * n, sizeof *S), *T = rq_malloc_array(n * n, sizeof *T);
    double *U = rq_malloc_array(n * n, sizeof *U);
    if (!S || !T || !U) {
        rq_free(S);
        rq_free(T);
        rq_free(U);
        return RQ_ERR_NOMEM;
    }
    double nrm = 0;
    for (size_t j = 0; j < n; j++) {
        double c = 0;
        for (size_t i = 0; i < n; i++) c += fabs(M[i + j * n]);
        nrm = fmax(nrm, c);
    }
    int sq = 0;
    double scale = 1;
    while (nrm * scale > 0.5 && sq < 200) {
        scale *= 0.5;
        sq++;
    }
    for (size_t i = 0; i < n * n; i++) S[i] = M[i] * scale;
    /* Taylor: E = I + S + S^2/2 + ... (Horner) */
    for (size_t i = 0; i < n * n; i++) E[i] = 0;
    for (size_t i = 0; i < n; i++) E[i + i * n] = 1;
    for (int k = 18; k >= 1; k--) {
        mul(n, S, E, T);
        for (size_t i = 0; i < n * n; i++) E[i] = T[i] / k;
        for (size_t i = 0; i < n; i++) E[i + i * n] += 1;
    }
    for (int k = 0; k < sq; k++) {
        mul(n, E, E, U);
        memcpy(E, U, n * n * sizeof *E);
    }
    rq_free(S);
    rq_free(T);
    rq_free(U);
    return RQ_OK;
}

rq_status rq_floor_filter_new(const rq_network *net, size_t port, size_t out, double fs_hz, rq_floor_filter **res,
                              char *err, size_t errlen)
{
    *res = NULL;
    rq_statespace_view ss;
    rq_network_statespace(net, &ss);
    size_t n = ss.nx, N = n + 2;
    rq_status rc = RQ_ERR_NOMEM;
    rq_floor_filter *f = rq_calloc(1, sizeof *f);
    double *b[3] = {NULL, NULL, NULL}, dd[3] = {0, 0, 0};
    double *P = rq_calloc(n + 1, sizeof *P), *Q = rq_calloc(n + 1, sizeof *Q);
    double *Mx = rq_calloc(N * N, sizeof *Mx), *E = rq_calloc(N * N, sizeof *E);
    rq_lu lu = {0};
    for (int k = 0; k < 3; k++) b[k] = rq_calloc(n + 1, sizeof *b[k]);
    if (!f || !P || !Q || !Mx || !E || !b[0] || !b[1] || !b[2]) goto done;
    if (!(fs_hz > 0) || out >= ss.ny) {
        snprintf(err, errlen, "a seat filter needs a positive sampling rate and a rating output");
        rc = RQ_ERR_INPUT;
        goto done;
    }
    for (size_t j = 0; j < ss.nu; j++) {
        if (rq_network_input_port(net, j) != port) continue;
        int o = rq_network_input_order(net, j);
        if (o < 0 || o > 2) continue;
        for (size_t i = 0; i < n; i++) b[o][i] += ss.B[i + j * ss.ldb];
        dd[o] += ss.D[out + j * ss.ldd];
    }
    f->n = n;
    f->Phi = rq_calloc(n * n + 1, sizeof *f->Phi);
    f->g0 = rq_calloc(n + 1, sizeof *f->g0);
    f->g1 = rq_calloc(n + 1, sizeof *f->g1);
    f->c = rq_calloc(n + 1, sizeof *f->c);
    f->x = rq_calloc(n + 1, sizeof *f->x);
    f->xn = rq_calloc(n + 1, sizeof *f->xn);
    if (!f->Phi || !f->g0 || !f->g1 || !f->c || !f->x || !f->xn) goto done;
    for (size_t i = 0; i < n; i++) f->c[i] = ss.C[out + i * ss.ldc];
    f->d = dd[2];
    if (n > 0) {
        if (rq_lu_factor(&lu, n, ss.A, ss.lda) != RQ_LA_OK) {
            snprintf(err, errlen, "the seat network with its floor held is singular (a free mode): it cannot be driven by "
                     "a floor acceleration");
            rc = RQ_ERR_NUMERIC;
            goto done;
        }
        for (size_t i = 0; i < n; i++) P[i] = -b[0][i];
        if (rq_lu_solve(&lu, 0, 1, P, n) != RQ_LA_OK) goto singular;
        for (size_t i = 0; i < n; i++) Q[i] = P[i] - b[1][i];
        if (rq_lu_solve(&lu, 0, 1, Q, n) != RQ_LA_OK) goto singular;
        /* the output must not see the floor's displacement or velocity */
        double cp = dd[0], cq = dd[1], sp = fabs(dd[0]), sq = fabs(dd[1]);
        for (size_t i = 0; i < n; i++) {
            cp += f->c[i] * P[i];
            cq += f->c[i] * Q[i];
            sp += fabs(f->c[i] * P[i]);
            sq += fabs(f->c[i] * Q[i]);
        }
        if (fabs(cp) > 1e-9 * sp || fabs(cq) > 1e-9 * sq) {
            snprintf(err, errlen, "the rating output of the seat depends on the floor's displacement or velocity, not "
                     "only its acceleration (the seat is not floating on its floor)");
            rc = RQ_ERR_INPUT;
            goto done;
        }
        /* Van Loan: [[A h, b h, 0], [0, 0, 1], [0, 0, 0]] */
        double h = 1.0 / fs_hz;
        for (size_t j = 0; j < n; j++)
            for (size_t i = 0; i < n; i++) Mx[i + j * N] = ss.A[i + j * ss.lda] * h;
        for (size_t i = 0; i < n; i++) Mx[i + n * N] = (b[2][i] - Q[i]) * h;
        Mx[n + (n + 1) * N] = 1;
        if ((rc = expm(N, Mx, E)) != RQ_OK) goto done;
        for (size_t j = 0; j < n; j++)
            for (size_t i = 0; i < n; i++) f->Phi[i + j * n] = E[i + j * N];
        for (size_t i = 0; i < n; i++) {
            f->g1[i] = E[i + (n + 1) * N];
            f->g0[i] = E[i + n * N] - f->g1[i];
        }
        /* the steady state of a constant u'' = 1: z = -A^-1 (B_2 - Q) */
        for (size_t i = 0; i < n; i++) f->xn[i] = -(b[2][i] - Q[i]);
        if (rq_lu_solve(&lu, 0, 1, f->xn, n) != RQ_LA_OK) goto singular;
    }
    *res = f;
    f = NULL;
    rc = RQ_OK;
    goto done;
singular:
    snprintf(err, errlen, "the seat network with its floor held is singular");
    rc = RQ_ERR_NUMERIC;
done:
    rq_lu_free(&lu);
    rq_floor_filter_free(f);
    rq_free(P);
    rq_free(Q);
    rq_free(Mx);
    rq_free(E);
    for (int k = 0; k < 3; k++) rq_free(b[k]);
    return rc;
}

void rq_floor_filter_run(rq_floor_filter *f, double *v, size_t nframes, size_t stride)
{
    size_t n = f->n;
    if (!f->started && nframes) {
        /* steady state of the first sample (xn holds it per unit u'') */
        for (size_t i = 0; i < n; i++) f->x[i] = f->xn[i] * v[0];
        f->uprev = v[0];
        f->started = 1;
    }
    for (size_t k = 0; k < nframes; k++) {
        double u = v[k * stride];
        /* advance from the previous sample to this one (the first sample
         * is its own predecessor: the steady state stays put) */
        if (k > 0 || f->started == 2) {
            for (size_t i = 0; i < n; i++) {
                double s = f->g0[i] * f->uprev + f->g1[i] * u;
                for (size_t j = 0; j < n; j++) s += f->Phi[i + j * n] * f->x[j];
                f->xn[i] = s;
            }
            double *t = f->x;
            f->x = f->xn;
            f->xn = t;
        }
        double y = f->d * u;
        for (size_t i = 0; i < n; i++) y += f->c[i] * f->x[i];
        v[k * stride] = y;
        f->uprev = u;
    }
    if (nframes) f->started = 2;
}
