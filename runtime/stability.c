/*
 * stability.c — closed-loop poles (issue 23; docs/theory.md, "Closed-loop
 * stability").
 *
 * Every attached system k is x_k' = A_k x_k + B_k w_k, F_k = C_k x_k + D_k
 * w_k from its inputs w_k (plant outputs times s^order: a network's port
 * displacements/velocities/accelerations, an active device's sensors) to
 * the forces F_k the host applies to it; the plant receives f = -S F (S
 * scatters F onto the plant inputs).  The plant in first-order form x' =
 * A x + B f, y = C x + D f gives each input as a state output, w = W_c X +
 * W_d f (an output of quantity q read as order k >= q: k - q derivatives,
 * which need the feedthrough of the lower ones to vanish).  With X every
 * state and F = C_b X + D_b w,
 *     (I + S D_b W_d) f = -S (C_b + D_b W_c) X =: L f = R X,
 *     X' = (A_blk + B_k (W_c + W_d F_m) + B_p F_m) X,   F_m = L^-1 R.
 * The poles are the eigenvalues of that one real matrix (dgeev: balancing,
 * Hessenberg reduction, multishift QR), O(N^3) with N the plant's states
 * plus the devices': the same cost as the plant's own pole report, about
 * 10 s at N = 2000 on one core (bench/README.md), once per configuration,
 * not per harmonic.  A device known only by a table (kind frf) or a
 * harmonic optimal control has no state space; the check leaves it out
 * and says so (nskipped).
 */
#include <math.h>
#include <stdio.h>
#include <string.h>

#include "interface.h"
#include "mem.h"
#include "stability.h"

int rq_conf_has_loop(const rq_rt_study *st, size_t conf)
{
    for (size_t d = 0; d < st->conf[conf].nact; d++)
        if (st->conf[conf].act[d].kind == RQ_DEV_SS) return 1;
    return 0;
}

/* One attached system in the loop. */
typedef struct sys {
    const char *name;
    size_t nx, nu, nF, off;           /* states (from off in X), inputs, forces */
    const double *A, *B, *C, *D;
    size_t lda, ldb, ldc, ldd;
    const rq_network *net;            /* or NULL: an active device */
    const rq_rt_active *act;
    const rq_rt_attach *at;
} sys;

static size_t sys_in_out(const sys *k, size_t q, int *order)
{
    if (k->net) {
        size_t port = rq_network_input_port(k->net, q);
        *order = rq_network_input_order(k->net, q);
        return k->at->pout[port];
    }
    *order = k->act->sorder[q];
    return k->act->sens[q];
}

static size_t sys_force_in(const sys *k, size_t p) { return k->net ? k->at->chan[p] : k->act->act[p]; }

static size_t find(const size_t *v, size_t n, size_t x)
{
    for (size_t i = 0; i < n; i++)
        if (v[i] == x) return i;
    return n;
}

typedef struct loop {
    sys *k;
    size_t nk, N, nxp, nin, nout, nw, nF;
    size_t *in, *out;                 /* plant inputs and outputs used */
    double *Ap, *Bp, *Cp, *Dp;        /* plant first-order form */
    double *Wc, *Wd;                  /* nw x N, nw x nin */
    double *Acl;
} loop;

static void loop_free(loop *l)
{
    rq_free(l->k);
    rq_free(l->in);
    rq_free(l->out);
    rq_free(l->Ap);
    rq_free(l->Bp);
    rq_free(l->Cp);
    rq_free(l->Dp);
    rq_free(l->Wc);
    rq_free(l->Wd);
    rq_free(l->Acl);
}

/* Row r of s^k y_o as (W_c row, W_d row): (C A^j, C A^{j-1} B) after
 * checking that the lower derivatives have no feedthrough. */
static rq_status signal_row(loop *l, const rq_rt_study *st, size_t o, int order, size_t r, const char *who, char *err,
                            size_t errlen)
{
    const rq_plant *pl = st->plant;
    size_t oi = find(l->out, l->nout, o), nx = l->nxp, nin = l->nin, nw = l->nw;
    int q = pl->form == RQ_PLANT_SS ? pl->out_order[o] : 0, j = order - q;
    static const char *const qn[3] = {"displacement", "velocity", "acceleration"};
    if (j < 0) {
        snprintf(err, errlen, "%s reads the %s of plant output '%s', a %s: its loop has no state space", who,
                 qn[order], pl->out_name[o], qn[q]);
        return RQ_ERR_NUMERIC;
    }
    double *c = rq_malloc_array(nx + 1, sizeof *c), *t = rq_malloc_array(nx + 1, sizeof *t);
    if (!c || !t) {
        rq_free(c);
        rq_free(t);
        return RQ_ERR_NOMEM;
    }
    for (size_t i = 0; i < nx; i++) c[i] = l->Cp[oi + i * l->nout];
    const double *dcur = NULL; /* feedthrough of the current derivative */
    int dzero = 1;
    for (size_t b = 0; b < nin; b++) dzero &= l->Dp[oi + b * l->nout] == 0;
    for (int s = 0; s < j; s++) {
        if (!dzero) {
            snprintf(err, errlen,
                     "%s reads the %s of plant output '%s', whose lower derivative has a feedthrough from the forces: "
                     "its loop has no state space",
                     who, qn[order], pl->out_name[o]);
            rq_free(c);
            rq_free(t);
            return RQ_ERR_NUMERIC;
        }
        /* next: c <- c A, feedthrough c B */
        /* c B vanishes for a mechanical plant's displacement or velocity
         * (force does not move them instantly); in a transformed state
         * space it comes out as rounding, |c B| ~ eps sum |c_i| |B_ib|,
         * which is taken as the zero it is */
        dzero = 1;
        for (size_t b = 0; b < nin; b++) {
            double v = 0, mag = 0;
            for (size_t i = 0; i < nx; i++) {
                v += c[i] * l->Bp[i + b * nx];
                mag += fabs(c[i] * l->Bp[i + b * nx]);
            }
            if (fabs(v) <= 1e-12 * mag) v = 0;
            l->Wd[r + b * nw] = v;
            dzero &= v == 0;
        }
        for (size_t i = 0; i < nx; i++) {
            double v = 0;
            for (size_t m = 0; m < nx; m++) v += c[m] * l->Ap[m + i * nx];
            t[i] = v;
        }
        memcpy(c, t, nx * sizeof *c);
        dcur = l->Wd;
    }
    if (!dcur)
        for (size_t b = 0; b < nin; b++) l->Wd[r + b * nw] = l->Dp[oi + b * l->nout];
    for (size_t i = 0; i < nx; i++) l->Wc[r + i * nw] = c[i];
    rq_free(c);
    rq_free(t);
    return RQ_OK;
}

static rq_status loop_build(loop *l, const rq_rt_study *st, size_t conf, const unsigned char *occ, size_t *skipped,
                            char *err, size_t errlen)
{
    const rq_rt_config *cf = &st->conf[conf];
    size_t nk = 0, cap = cf->ndev + st->nseats + cf->nact;
    memset(l, 0, sizeof *l);
    l->k = rq_calloc(cap + 1, sizeof *l->k);
    if (!l->k) return RQ_ERR_NOMEM;
    *skipped = 0;
    for (size_t i = 0; i < cf->ndev + st->nseats; i++) {
        const rq_rt_attach *a = i < cf->ndev ? &cf->dev[i] : &rq_seat_net(&st->seat[i - cf->ndev], occ[i - cf->ndev])->at;
        rq_statespace_view v;
        rq_network_statespace(a->net, &v);
        sys *k = &l->k[nk++];
        *k = (sys){a->name, v.nx, v.nu, a->nports, 0, v.A, v.B, v.C, v.D, v.lda, v.ldb, v.ldc, v.ldd, a->net, NULL, a};
    }
    for (size_t d = 0; d < cf->nact; d++) {
        const rq_rt_active *a = &cf->act[d];
        if (a->kind != RQ_DEV_SS) {
            (*skipped)++;
            continue;
        }
        sys *k = &l->k[nk++];
        *k = (sys){a->name, a->nx, a->ns, a->na, 0, a->A, a->B, a->C, a->D, a->nx, a->nx, a->na, a->na, NULL, a, NULL};
    }
    l->nk = nk;
    size_t maxio = 1;
    for (size_t i = 0; i < nk; i++) maxio += l->k[i].nu + l->k[i].nF;
    l->in = rq_malloc_array(maxio, sizeof *l->in);
    l->out = rq_malloc_array(maxio, sizeof *l->out);
    if (!l->in || !l->out) return RQ_ERR_NOMEM;
    for (size_t i = 0; i < nk; i++) {
        const sys *k = &l->k[i];
        for (size_t p = 0; p < k->nF; p++) {
            size_t c = sys_force_in(k, p);
            if (find(l->in, l->nin, c) == l->nin) l->in[l->nin++] = c;
        }
        for (size_t q = 0; q < k->nu; q++) {
            int o;
            size_t c = sys_in_out(k, q, &o);
            if (find(l->out, l->nout, c) == l->nout) l->out[l->nout++] = c;
        }
        l->nw += k->nu;
        l->nF += k->nF;
    }
    rq_status rc = rq_plant_state_space(st->plant, l->nin, l->in, l->nout, l->out, &l->nxp, &l->Ap, &l->Bp, &l->Cp,
                                        &l->Dp);
    if (rc == RQ_ERR_NUMERIC)
        snprintf(err, errlen, "the plant has no first-order form for the closed-loop poles (a massless DOF)");
    if (rc != RQ_OK) return rc;
    l->N = l->nxp;
    for (size_t i = 0; i < nk; i++) {
        l->k[i].off = l->N;
        l->N += l->k[i].nx;
    }
    l->Wc = rq_calloc(l->nw * l->N + 1, sizeof *l->Wc);
    l->Wd = rq_calloc(l->nw * l->nin + 1, sizeof *l->Wd);
    if (!l->Wc || !l->Wd) return RQ_ERR_NOMEM;
    size_t r = 0;
    for (size_t i = 0; i < nk; i++)
        for (size_t q = 0; q < l->k[i].nu; q++, r++) {
            int o;
            size_t c = sys_in_out(&l->k[i], q, &o);
            char who[160];
            snprintf(who, sizeof who, "%s '%s'", l->k[i].net ? "network" : "device", l->k[i].name);
            if ((rc = signal_row(l, st, c, o, r, who, err, errlen)) != RQ_OK) return rc;
        }
    return RQ_OK;
}

/* A_cl into l->Acl (N x N). */
static rq_status loop_close(loop *l, const rq_rt_study *st, size_t conf, char *err, size_t errlen)
{
    size_t N = l->N, nin = l->nin, nw = l->nw, nxp = l->nxp;
    rq_status rc = RQ_ERR_NOMEM;
    /* G = D_b W_c (nF x N) + C_b, H = D_b W_d (nF x nin), per system's rows */
    double *Rm = rq_calloc(nin * N + 1, sizeof *Rm), *L = rq_calloc(nin * nin + 1, sizeof *L);
    double *Fm = NULL;
    rq_lu lu = {0};
    l->Acl = rq_calloc(N * N + 1, sizeof *l->Acl);
    if (!Rm || !L || !l->Acl) goto done;
    for (size_t i = 0; i < nin; i++) L[i + i * nin] = 1;
    size_t w0 = 0;
    for (size_t i = 0; i < l->nk; i++) {
        const sys *k = &l->k[i];
        for (size_t p = 0; p < k->nF; p++) {
            size_t fi = find(l->in, nin, sys_force_in(k, p));
            /* R row fi -= C_k[p,:] at its states + D_k[p,:] W_c rows; L row fi += D_k[p,:] W_d */
            for (size_t j = 0; j < k->nx; j++) Rm[fi + (k->off + j) * nin] -= k->C[p + j * k->ldc];
            for (size_t q = 0; q < k->nu; q++) {
                double dv = k->D[p + q * k->ldd];
                if (dv == 0) continue;
                for (size_t j = 0; j < N; j++) Rm[fi + j * nin] -= dv * l->Wc[w0 + q + j * nw];
                for (size_t b = 0; b < nin; b++) L[fi + b * nin] += dv * l->Wd[w0 + q + b * nw];
            }
        }
        w0 += k->nu;
    }
    rq_la_err le = rq_lu_factor(&lu, nin, L, nin);
    if (le == RQ_LA_NOMEM) goto done;
    if (le != RQ_LA_OK || !(lu.rcond > RQ_LA_RCOND_MIN)) {
        snprintf(err, errlen,
                 "the closed loop of configuration '%s' is ill-posed: the feedthrough loop I + S D W is singular "
                 "(reciprocal condition %.3g)",
                 st->conf[conf].name, lu.rcond);
        rc = RQ_ERR_NUMERIC;
        goto done;
    }
    if (rq_lu_solve(&lu, 0, N, Rm, nin) != RQ_LA_OK) goto done;
    Fm = Rm; /* f = Fm X */
    /* A_blk */
    for (size_t j = 0; j < nxp; j++)
        for (size_t i = 0; i < nxp; i++) l->Acl[i + j * N] = l->Ap[i + j * nxp];
    for (size_t i = 0; i < l->nk; i++) {
        const sys *k = &l->k[i];
        for (size_t j = 0; j < k->nx; j++)
            for (size_t m = 0; m < k->nx; m++) l->Acl[k->off + m + (k->off + j) * N] = k->A[m + j * k->lda];
    }
    /* + B_p F_m */
    rq_la_gemm('N', 'N', nxp, N, nin, 1.0, l->Bp, nxp, Fm, nin, 1.0, l->Acl, N);
    /* + B_k (W_c + W_d F_m) on each system's rows */
    double *Wf = rq_malloc_array(nw * N + 1, sizeof *Wf);
    if (!Wf) goto done;
    memcpy(Wf, l->Wc, nw * N * sizeof *Wf);
    if (nin) rq_la_gemm('N', 'N', nw, N, nin, 1.0, l->Wd, nw, Fm, nin, 1.0, Wf, nw);
    w0 = 0;
    for (size_t i = 0; i < l->nk; i++) {
        const sys *k = &l->k[i];
        if (k->nx && k->nu)
            rq_la_gemm('N', 'N', k->nx, N, k->nu, 1.0, k->B, k->ldb, Wf + w0, nw, 1.0, l->Acl + k->off, N);
        w0 += k->nu;
    }
    rq_free(Wf);
    rc = RQ_OK;
done:
    rq_lu_free(&lu);
    rq_free(Rm);
    rq_free(L);
    return rc;
}

rq_status rq_closed_loop_poles(const rq_rt_study *st, size_t conf, const unsigned char *occ, rq_stability *out,
                               char *err, size_t errlen)
{
    loop l;
    memset(out, 0, sizeof *out);
    rq_status rc = loop_build(&l, st, conf, occ, &out->nskipped, err, errlen);
    if (rc == RQ_OK) rc = loop_close(&l, st, conf, err, errlen);
    double *wr = NULL, *wi = NULL;
    if (rc != RQ_OK) goto done;
    size_t N = l.N;
    out->n = N;
    wr = rq_malloc_array(N + 1, sizeof *wr);
    wi = rq_malloc_array(N + 1, sizeof *wi);
    rc = RQ_ERR_NOMEM;
    if (!wr || !wi) goto done;
    rq_la_err le = rq_la_eig(N, l.Acl, N, wr, wi);
    if (le == RQ_LA_NOMEM) goto done;
    if (le != RQ_LA_OK) {
        snprintf(err, errlen, "the closed-loop poles of configuration '%s' could not be computed (%s)",
                 st->conf[conf].name, rq_la_strerror(le));
        rc = RQ_ERR_NUMERIC;
        goto done;
    }
    /* the plant pole report's marginal band: 1e-7 of the largest |lambda| */
    double big = 0;
    for (size_t k = 0; k < N; k++) big = fmax(big, hypot(wr[k], wi[k]));
    double tol = 1e-7 * big + 1e-12;
    out->tol = tol;
    out->abscissa = -INFINITY;
    out->min_zeta = INFINITY;
    for (size_t k = 0; k < N; k++) {
        double re = wr[k], im = wi[k], mag = hypot(re, im);
        if (fabs(re) <= tol) {
            out->nmarginal++;
            continue;
        }
        if (re > tol && (!out->nunstable || re > out->worst_re)) {
            out->worst_re = re;
            out->worst_im = fabs(im);
        }
        if (re > tol) out->nunstable++;
        if (im < 0) continue; /* one of each pair */
        double z = -re / mag;
        out->abscissa = fmax(out->abscissa, re);
        /* insertion into the kept least-damped list, by damping ratio */
        size_t pos = out->nkeep;
        while (pos > 0 && -out->re[pos - 1] / hypot(out->re[pos - 1], out->im[pos - 1]) > z) pos--;
        if (pos < RQ_STAB_KEEP) {
            size_t last = out->nkeep < RQ_STAB_KEEP ? out->nkeep : RQ_STAB_KEEP - 1;
            for (size_t m = last; m > pos; m--) {
                out->re[m] = out->re[m - 1];
                out->im[m] = out->im[m - 1];
            }
            out->re[pos] = re;
            out->im[pos] = im;
            if (out->nkeep < RQ_STAB_KEEP) out->nkeep++;
        }
        out->min_zeta = fmin(out->min_zeta, z);
    }
    if (!isfinite(out->abscissa)) out->abscissa = 0;
    if (!isfinite(out->min_zeta)) out->min_zeta = 0;
    rc = RQ_OK;
done:
    rq_free(wr);
    rq_free(wi);
    loop_free(&l);
    return rc;
}
