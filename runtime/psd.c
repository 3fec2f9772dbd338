/*
 * psd.c — a study under random loads (issue 17): the forces' one-sided
 * cross-spectral density S_F(f) (runtime/study.h, rq_rt_psd) through the
 * coupled system to every seat's rating point, rated per ISO 2631-1 as a
 * stationary Gaussian process (docs/studies.md, "Random loads"; the
 * estimators in docs/theory.md).
 *
 * Response.  With t_a(f) the row of the coupled transfer matrix from the
 * forces to the acceleration of axis a at a seat's rating point (computed
 * by the same coupled solve as the harmonics, runtime/couple.c, one unit
 * force per input), W_a the ISO weighting of the axis and k_a its factor,
 * the weighted cross-spectral density between axes is
 *     S_ab(f) = k_a k_b W_a(f) t_a(f) S_F(f) t_b(f)^H conj(W_b(f)),
 * and a_w,a^2 = int S_aa df over the band of the spectrum.
 *
 * Quadrature.  Globally adaptive Gauss–Kronrod (7/15 points, Piessens et
 * al. 1983, QUADPACK qk15) over panels: the initial panels split every
 * interval of the table geometrically with ratio at most 1.02 (so a peak of
 * relative half-power width 2 zeta >= 1e-3 holds several nodes), and the
 * panels within 10 zeta f of every lightly damped plant pole (zeta < 0.05)
 * are cut to a width of at most zeta f.  Each round evaluates the coupled
 * response at the nodes of the new panels (one interface per round, all its
 * frequencies at once); for every rated axis of every configuration and
 * seat the estimate of a panel's error is |K15 - G7|, and every panel whose
 * estimate exceeds its share rtol I_q / n_panels of some quantity q is
 * bisected, until sum_p |K15 - G7| <= rtol I_q for every q.  The K15 sums
 * are the result; |K15 - G7| bounds the G7 error, and K15's is smaller by
 * orders of magnitude for a resolved integrand, so the stated rtol (1e-6)
 * is a conservative bound.  The grid used (panels, nodes, rounds, the
 * largest estimate) goes into the results.
 */
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "frf.h"
#include "interface.h"
#include "network.h"
#include "pool.h"
#include "mem.h"
#include "psd.h"
#include "results.h"

/* QUADPACK qk15: Kronrod abscissae (xgk[1], [3], [5], [7] are the Gauss
 * points) and weights, and the 7-point Gauss weights. */
static const double xgk[8] = {0.991455371120812639206854697526329, 0.949107912342758524526189684047851,
                              0.864864423359769072789712788640926, 0.741531185599394439863864773280788,
                              0.586087235467691130294144845693013, 0.405845151377397166906606412076961,
                              0.207784955007898467600689403773245, 0.0};
static const double wgk[8] = {0.022935322010529224963732008058970, 0.063092092629978553290700663189204,
                              0.104790010322250183839876322541518, 0.140653259715525918745189590510238,
                              0.169004726639267902826583426598550, 0.190350578064785409913256402421014,
                              0.204432940075298892414161999234649, 0.209482141084727828012999174891714};
static const double wg[4] = {0.129484966168869693270611432679082, 0.279705391489276667901467771423780,
                             0.381830050505118944950369775488975, 0.417959183673469387755102040816327};

#define NK 15          /* nodes of a panel */
#define NCROSS 6       /* S_xx S_yy S_zz Re S_xy Re S_xz Re S_yz */
#define MAX_PANELS 200000
#define MAX_ROUNDS 40
#define RATIO0 1.1      /* largest ratio of the ends of an initial panel */

/* Node i of panel [a, b] and its Kronrod and Gauss weights (0 for a Kronrod-only node). */
static void node(double a, double b, int i, double *x, double *wk, double *wgs)
{
    double c = 0.5 * (a + b), h = 0.5 * (b - a);
    int j = i < 7 ? i : i == 7 ? 7 : 14 - i;
    double s = i < 7 ? -1.0 : 1.0;
    *x = c + s * h * xgk[j];
    *wk = h * wgk[j];
    *wgs = (j % 2 == 1) ? h * wg[j / 2] : (j == 7 ? h * wg[3] : 0.0);
}

typedef struct panel {
    double a, b;
    double *v;     /* NK * nq * NCROSS integrand values, or NULL: not yet evaluated */
} panel;

typedef struct ctx {
    const rq_rt_study *st;
    const unsigned char *occ;
    size_t nc, ns, nin;    /* configurations, seats, inputs */
    size_t nq;             /* nc * ns */
    rq_weighting w[3];
    double k[3];
    int rated[3];
} ctx;

/* S_F at f (linear in f between the table's frequencies) into S (nin x nin). */
static void spectrum_at(const rq_rt_psd *p, double f, rq_cplx *S)
{
    size_t n = p->nin, lo = 0, hi = p->nf - 1;
    while (hi - lo > 1) {
        size_t m = (lo + hi) / 2;
        if (p->f[m] <= f) lo = m;
        else hi = m;
    }
    double t = (f - p->f[lo]) / (p->f[hi] - p->f[lo]);
    t = t < 0 ? 0 : t > 1 ? 1 : t;
    for (size_t i = 0; i < n * n; i++) S[i] = (1 - t) * p->S[lo * n * n + i] + t * p->S[hi * n * n + i];
}

/* ---- the coupled response at many frequencies, every input at once ------ */

/* The interface solve of runtime/couple.c (rq_eval_coupled) with the nin
 * unit loads as nin right-hand sides of one factorisation, and the seats'
 * dynamic stiffness assembled once per frequency for every configuration
 * (it depends on the occupancy only).  Task k is frequency k; its
 * transfers go to T (eval_panels' layout), so the result does not depend
 * on the thread count. */
typedef struct cjob {
    const ctx *C;
    const rq_rt_study *st;  /* the study with the nodes as harmonics */
    const rq_interface *ifc;
    size_t *lcol;           /* column of H for load input j */
    rq_cplx *T;
    size_t mp, mo;
    rq_cplx **ws;           /* per worker */
    rq_status *rc;          /* per worker: first failure */
    size_t *fail_task;      /* per worker */
    char (*msg)[256];       /* per worker */
} cjob;

static int ctask(size_t k, size_t worker, void *vp)
{
    cjob *J = vp;
    const ctx *C = J->C;
    const rq_rt_study *st = J->st;
    const rq_interface *ifc = J->ifc;
    size_t nP = ifc->nP, nS = ifc->nS, nr = nP + nS, nin = C->nin;
    rq_cplx *Zs = J->ws[worker], *Z = Zs + nP * nP, *S = Z + nP * nP, *u = S + nP * nP, *ys = u + nP * nin;
    rq_cplx *Zu = ys + nS * nin, *work = Zu + nP * nin, *y = work + J->mp * J->mp + J->mp, *pv = y + J->mo;
    rq_cplx *R = pv + J->mp; /* nseats x mp: rating point per unit port motion */
    double omega = 2 * M_PI * st->h[k].f_hz;
    const rq_cplx *G = ifc->G + k * nr * (nP + ifc->nL);
    char *err = J->msg[worker];
    rq_zlu lu = {0};
    rq_status rc = RQ_OK;
    memset(Zs, 0, nP * nP * sizeof *Zs);
    for (size_t s = 0; s < st->nseats; s++) {
        const rq_rt_seatnet *sn = rq_seat_net(&st->seat[s], C->occ[s]);
        if ((rc = rq_interface_scatter(ifc, &sn->at, omega, Zs, nP, work, err, 256)) != RQ_OK) goto fail;
        /* the rating point per unit motion of each port (the network is
         * linear: one response per port instead of one per load and
         * configuration) */
        for (size_t q = 0; q < sn->at.nports; q++) {
            for (size_t i = 0; i < sn->at.nports; i++) pv[i] = i == q;
            rc = rq_network_response(sn->at.net, 0.0, omega, (const double *)pv, NULL, (double *)y);
            if (rc != RQ_OK) {
                snprintf(err, 256, "seat '%s': its network has a pole at %.6g Hz", st->seat[s].name, st->h[k].f_hz);
                goto fail;
            }
            R[s * J->mp + q] = y[sn->rate_out] * rq_jw_pow(omega, 2 - sn->rate_order);
        }
    }
    for (size_t c = 0; c < C->nc; c++) {
        memcpy(Z, Zs, nP * nP * sizeof *Z);
        for (size_t d = 0; d < st->conf[c].ndev; d++)
            if ((rc = rq_interface_scatter(ifc, &st->conf[c].dev[d], omega, Z, nP, work, err, 256)) != RQ_OK) goto fail;
        for (size_t j = 0; j < nin; j++) {
            memcpy(u + j * nP, G + J->lcol[j] * nr, nP * sizeof *u);
            memcpy(ys + j * nS, G + J->lcol[j] * nr + nP, nS * sizeof *ys);
        }
        rc = rq_interface_factor(st, ifc, c, k, Z, S, &lu, err, 256);
        if (rc != RQ_OK) goto fail;
        if (rq_zlu_solve(&lu, nin, u, nP) != RQ_LA_OK) {
            rc = RQ_ERR_NUMERIC;
            snprintf(err, 256, "the interface system of configuration '%s' could not be solved at %.6g Hz",
                     st->conf[c].name, st->h[k].f_hz);
            goto fail;
        }
        rq_zlu_free(&lu);
        rq_la_zgemm('N', 'N', nP, nin, nP, 1.0, Z, nP, u, nP, 0.0, Zu, nP);
        if (nS) rq_la_zgemm('N', 'N', nS, nin, nP, -1.0, G + nP, nr, Zu, nP, 1.0, ys, nS);
        for (size_t s = 0; s < st->nseats; s++) {
            const rq_rt_seat *seat = &st->seat[s];
            const rq_rt_seatnet *sn = rq_seat_net(seat, C->occ[s]);
            rq_cplx *t = J->T + ((k * C->nc + c) * C->ns + s) * 3 * nin;
            for (size_t j = 0; j < nin; j++) {
                for (int a = 0; a < 2; a++) {
                    long o = seat->floor_out[a];
                    t[(size_t)a * nin + j] = o >= 0 ? -omega * omega * ys[(size_t)ifc->sidx[o] + j * nS] : 0;
                }
                rq_cplx z = 0;
                for (size_t q = 0; q < sn->at.nports; q++) z += R[s * J->mp + q] * u[(size_t)ifc->pidx[sn->at.chan[q]] + j * nP];
                t[2 * nin + j] = z;
            }
        }
    }
    return 0;
fail:
    rq_zlu_free(&lu);
    if (J->rc[worker] == RQ_OK || k < J->fail_task[worker]) {
        J->rc[worker] = rc;
        J->fail_task[worker] = k;
    }
    return 1;
}

/* Every node's transfers into T through the interface ifc of study tmp. */
static rq_status coupled_all(const ctx *C, const rq_rt_study *tmp, const rq_interface *ifc, const size_t *in,
                             int nthreads, rq_cplx *T, char *err, size_t errlen)
{
    size_t nw = rq_pool_workers(nthreads, tmp->nh), nP = ifc->nP, nS = ifc->nS, nin = C->nin;
    cjob J = {0};
    J.C = C;
    J.st = tmp;
    J.ifc = ifc;
    J.T = T;
    J.mp = rq_study_max_ports(tmp, RQ_ALL_CONFS);
    J.mo = rq_study_max_outputs(tmp);
    size_t per = 3 * nP * nP + 3 * nP * nin + nS * nin + J.mp * J.mp + J.mp + J.mo + J.mp + tmp->nseats * J.mp + 1;
    rq_status rc = RQ_ERR_NOMEM;
    J.lcol = rq_malloc_array(nin + 1, sizeof *J.lcol);
    J.ws = rq_calloc(nw, sizeof *J.ws);
    J.rc = rq_calloc(nw, sizeof *J.rc);
    J.fail_task = rq_calloc(nw, sizeof *J.fail_task);
    J.msg = rq_calloc(nw, sizeof *J.msg);
    if (!J.lcol || !J.ws || !J.rc || !J.fail_task || !J.msg) goto done;
    for (size_t w = 0; w < nw; w++)
        if (!(J.ws[w] = rq_malloc_array(per, sizeof **J.ws))) goto done;
    for (size_t j = 0; j < nin; j++) {
        size_t l = 0;
        while (l < ifc->nL && ifc->L[l] != in[j]) l++;
        J.lcol[j] = nP + l;
    }
    rc = RQ_OK;
    if (rq_pool_run(tmp->nh, nw, ctask, &J)) {
        size_t best = 0;
        int have = 0;
        for (size_t w = 0; w < nw; w++)
            if (J.rc[w] != RQ_OK && (!have || J.fail_task[w] < J.fail_task[best])) best = w, have = 1;
        rc = have ? J.rc[best] : RQ_ERR_NUMERIC;
        if (have) snprintf(err, errlen, "%s", J.msg[best]);
    }
done:
    for (size_t w = 0; J.ws && w < nw; w++) rq_free(J.ws[w]);
    rq_free(J.ws);
    rq_free(J.rc);
    rq_free(J.fail_task);
    rq_free(J.msg);
    rq_free(J.lcol);
    return rc;
}

/* Evaluate every panel of P[first..np) that has no values: one interface
 * for all their nodes, one coupled solve per configuration and input. */
rq_status rq_coupled_transfer(const rq_rt_study *st, const unsigned char *occ, size_t nin, const size_t *in, size_t nh,
                              const double *f_hz, const rq_run_options *o, rq_cplx *T, size_t *npoles, double **poles_re,
                              double **poles_im, char *err, size_t errlen)
{
    ctx Cs = {0}, *C = &Cs;
    C->st = st;
    C->occ = occ;
    C->nc = st->nconf;
    C->ns = st->nseats;
    C->nin = nin;
    C->nq = C->nc * C->ns;
    rq_status rc = RQ_ERR_NOMEM;
    rq_rt_harmonic *h = rq_calloc(nh + 1, sizeof *h);
    size_t *ins = rq_malloc_array(nh * nin + 1, sizeof *ins);
    rq_cplx *amp = rq_malloc_array(nh * nin + 1, sizeof *amp);
    rq_cplx *acc = rq_malloc_array(3 * nh * st->nseats + 1, sizeof *acc);
    rq_interface *ifc = NULL;
    if (!h || !ins || !amp || !acc) goto done;
    for (size_t q = 0; q < nh; q++) {
        h[q].f_hz = f_hz[q];
        h[q].nf = nin;
        h[q].in = ins + q * nin;
        h[q].amp = amp + q * nin;
        for (size_t j = 0; j < nin; j++) {
            h[q].in[j] = in[j];
            h[q].amp[j] = 1.0;
        }
    }
    rq_rt_study tmp = *st;
    tmp.h = h;
    tmp.nh = nh;
    tmp.band.n = 0;
    if (!o->monolithic) {
        if ((rc = rq_interface_new(&tmp, o->nthreads, &ifc, err, errlen)) != RQ_OK) goto done;
        if (poles_re && !*poles_re && ifc->plan) {
            if ((rc = rq_frf_plan_poles(ifc->plan, npoles, poles_re, poles_im)) != RQ_OK) goto done;
        }
        rc = coupled_all(C, &tmp, ifc, in, o->nthreads, T, err, errlen);
        goto done;
    }
    for (size_t j = 0; j < nin; j++) {
        /* the monolithic check: unit force at input j alone */
        for (size_t k = 0; k < nh; k++)
            for (size_t i = 0; i < nin; i++) amp[k * nin + i] = i == j;
        for (size_t c = 0; c < C->nc; c++) {
            rq_eval_out eo = {acc, 1.0, 0, NULL, NULL};
            rc = rq_eval_monolithic(&tmp, c, C->occ, &eo, err, errlen);
            if (rc != RQ_OK) {
                size_t n0 = strlen(err);
                if (rc == RQ_ERR_NUMERIC && n0 < errlen)
                    snprintf(err + n0, errlen - n0, " (configuration '%s')", st->conf[c].name);
                goto done;
            }
            for (size_t k = 0; k < nh; k++)
                for (size_t s = 0; s < C->ns; s++)
                    for (int a = 0; a < 3; a++)
                        T[(((k * C->nc + c) * C->ns + s) * 3 + (size_t)a) * nin + j] = acc[(size_t)a + 3 * (k + s * nh)];
        }
    }
    rc = RQ_OK;
done:
    rq_interface_free(ifc);
    rq_free(h);
    rq_free(ins);
    rq_free(amp);
    rq_free(acc);
    return rc;
}

/* Evaluate every panel of P[first..np) that has no values: one interface
 * for all their nodes, one coupled solve per configuration and node. */
static rq_status eval_panels(ctx *C, const rq_run_options *o, panel *P, size_t first, size_t np, double **poles_re,
                             double **poles_im, size_t *npoles, char *err, size_t errlen)
{
    const rq_rt_study *st = C->st;
    const rq_rt_psd *ps = st->psd;
    size_t nin = C->nin, nnew = 0;
    for (size_t p = first; p < np; p++) nnew += !P[p].v;
    if (!nnew) return RQ_OK;
    size_t nh = nnew * NK;
    rq_status rc = RQ_ERR_NOMEM;
    double *fq = rq_malloc_array(nh, sizeof *fq);
    /* T[((node * nc + c) * ns + s) * 3 + a) * nin + j] */
    rq_cplx *T = rq_malloc_array(nh * C->nq * 3 * nin, sizeof *T);
    rq_cplx *SF = rq_malloc_array(nin * nin, sizeof *SF), *u = rq_malloc_array(3 * nin, sizeof *u);
    if (!fq || !T || !SF || !u) goto done;
    size_t q = 0;
    for (size_t p = first; p < np; p++) {
        if (P[p].v) continue;
        for (int i = 0; i < NK; i++, q++) {
            double wk, wgs;
            node(P[p].a, P[p].b, i, &fq[q], &wk, &wgs);
        }
    }
    rc = rq_coupled_transfer(st, C->occ, nin, ps->in, nh, fq, o, T, npoles, poles_re, poles_im, err, errlen);
    if (rc != RQ_OK) {
        size_t n0 = strlen(err);
        if (rc == RQ_ERR_NUMERIC && n0 < errlen) snprintf(err + n0, errlen - n0, " (random loads)");
        goto done;
    }
    /* the weighted cross-spectra at every node */
    q = 0;
    for (size_t p = first; p < np; p++) {
        if (P[p].v) continue;
        double *v = rq_malloc_array((size_t)NK * C->nq * NCROSS, sizeof *v);
        if (!v) {
            rc = RQ_ERR_NOMEM;
            goto done;
        }
        P[p].v = v;
        for (int i = 0; i < NK; i++, q++) {
            double f = fq[q];
            rq_cplx W[3];
            for (int a = 0; a < 3; a++) {
                double fac = 0, ph = 0;
                if (C->rated[a]) rq_iso_weight_polar(C->w[a], 0, f, &fac, &ph);
                W[a] = C->rated[a] ? C->k[a] * fac * cexp(I * ph * M_PI / 180.0) : 0;
            }
            spectrum_at(ps, f, SF);
            for (size_t cs = 0; cs < C->nq; cs++) {
                const rq_cplx *t = T + (q * C->nq + cs) * 3 * nin;
                /* u_a = W_a t_a S_F; S_ab = u_a . conj(W_b t_b) */
                for (int a = 0; a < 3; a++)
                    for (size_t jj = 0; jj < nin; jj++) {
                        rq_cplx sum = 0;
                        for (size_t ii = 0; ii < nin; ii++) sum += t[(size_t)a * nin + ii] * SF[ii + jj * nin];
                        u[(size_t)a * nin + jj] = W[a] * sum;
                    }
                static const int pa[NCROSS] = {0, 1, 2, 0, 0, 1}, pb[NCROSS] = {0, 1, 2, 1, 2, 2};
                double *out = v + ((size_t)i * C->nq + cs) * NCROSS;
                for (int e = 0; e < NCROSS; e++) {
                    rq_cplx sum = 0;
                    for (size_t jj = 0; jj < nin; jj++)
                        sum += u[(size_t)pa[e] * nin + jj] * conj(W[pb[e]] * t[(size_t)pb[e] * nin + jj]);
                    out[e] = creal(sum);
                }
                for (int e = 0; e < 3; e++)
                    if (out[e] < 0) out[e] = 0; /* rounding of a semidefinite S_F */
            }
        }
    }
    rc = RQ_OK;
done:
    rq_free(fq);
    rq_free(T);
    rq_free(SF);
    rq_free(u);
    return rc;
}

/* Kronrod and Gauss sums of quantity (cs, e) over panel p. */
static void sums(const ctx *C, const panel *p, size_t cs, int e, double *K, double *G)
{
    double k = 0, g = 0;
    for (int i = 0; i < NK; i++) {
        double x, wk, wgs;
        node(p->a, p->b, i, &x, &wk, &wgs);
        double y = p->v[((size_t)i * C->nq + cs) * NCROSS + (size_t)e];
        k += wk * y;
        g += wgs * y;
    }
    *K = k;
    *G = g;
}

/* Regularised lower incomplete gamma P(a, x) (series for x < a + 1, Lentz's
 * continued fraction otherwise; Numerical Recipes 3rd ed. 6.2). */
static double gamma_p(double a, double x)
{
    if (x <= 0) return 0;
    double lg = lgamma(a);
    if (x < a + 1) {
        double ap = a, del = 1 / a, sum = del;
        for (int n = 0; n < 100000; n++) {
            ap += 1;
            del *= x / ap;
            sum += del;
            if (fabs(del) < fabs(sum) * 1e-15) break;
        }
        return sum * exp(-x + a * log(x) - lg);
    }
    double b = x + 1 - a, c = 1 / 1e-300, d = 1 / b, hh = d;
    for (int i = 1; i < 100000; i++) {
        double an = -i * (i - a);
        b += 2;
        d = an * d + b;
        if (fabs(d) < 1e-300) d = 1e-300;
        c = b + an / c;
        if (fabs(c) < 1e-300) c = 1e-300;
        d = 1 / d;
        double del = d * c;
        hh *= del;
        if (fabs(del - 1) < 1e-15) break;
    }
    return 1 - exp(-x + a * log(x) - lg) * hh;
}

/* x with P(a, x / theta) = pr (bisection on a bracket: monotone, robust). */
static double gamma_quantile(double a, double theta, double pr)
{
    double lo = 0, hi = a + 10 * sqrt(a) + 10;
    while (gamma_p(a, hi) < pr) hi *= 2;
    for (int i = 0; i < 200 && hi - lo > 1e-14 * hi; i++) {
        double m = 0.5 * (lo + hi);
        if (gamma_p(a, m) < pr) lo = m;
        else hi = m;
    }
    return 0.5 * (lo + hi) * theta;
}

static double sinc2(double x)
{
    if (fabs(x) < 1e-8) return 1;
    double s = sin(x) / x;
    return s * s;
}

/* The estimators of one configuration and seat from the final panels
 * (docs/theory.md, "Random loads"): a_w, VDV, MTVV, zero up-crossing rate
 * and peak factor per axis, the vector VDV. */
static rq_status finish_seat(const ctx *C, const panel *P, size_t np, size_t cs, double T, double tau,
                             rq_psd_axis *ax, double *vdv_vec, double *bins, const double *kern, size_t nb,
                             double df)
{
    double cov[NCROSS] = {0}, m2[3] = {0};
    for (size_t p = 0; p < np; p++)
        for (int i = 0; i < NK; i++) {
            double x, wk, wgs;
            node(P[p].a, P[p].b, i, &x, &wk, &wgs);
            const double *y = P[p].v + ((size_t)i * C->nq + cs) * NCROSS;
            for (int e = 0; e < NCROSS; e++) cov[e] += wk * y[e];
            for (int a = 0; a < 3; a++) m2[a] += wk * x * x * y[a];
        }
    for (int a = 0; a < 3; a++) {
        rq_psd_axis *A = &ax[a];
        memset(A, 0, sizeof *A);
        double s2 = cov[a];
        if (!C->rated[a] || !(s2 > 0)) continue;
        A->a_w = sqrt(s2);
        A->vdv = pow(3 * s2 * s2 * T, 0.25);
        A->nu0_hz = sqrt(m2[a] / s2);
        double lnu = 2 * log(A->nu0_hz * T);
        A->peak_factor = lnu > 1 ? sqrt(lnu) + 0.5772156649015329 / sqrt(lnu) : sqrt(2.0);
        /* the running mean square: mean s2, variance from the binned spectrum */
        memset(bins, 0, nb * sizeof *bins);
        for (size_t p = 0; p < np; p++)
            for (int i = 0; i < NK; i++) {
                double x, wk, wgs;
                node(P[p].a, P[p].b, i, &x, &wk, &wgs);
                size_t b = (size_t)(x / df);
                if (b >= nb) b = nb - 1;
                bins[b] += wk * P[p].v[((size_t)i * C->nq + cs) * NCROSS + (size_t)a];
            }
        /* kern[d] = sinc^2(pi d df tau), kern[nb + s] = sinc^2(pi (s + 1) df tau) */
        double var = 0;
        for (size_t i = 0; i < nb; i++) {
            if (bins[i] == 0) continue;
            for (size_t j = 0; j < nb; j++) {
                if (bins[j] == 0) continue;
                size_t d = i > j ? i - j : j - i;
                var += bins[i] * bins[j] * (kern[d] + kern[2 * nb + i + j]);
            }
        }
        double n = T / tau;
        if (var > 0) {
            double shape = s2 * s2 / var, theta = var / s2;
            A->mtvv = sqrt(gamma_quantile(shape, theta, 1 - 1 / (1 + n)));
        } else {
            A->mtvv = A->a_w;
        }
        A->mtvv_ratio = A->mtvv / A->a_w;
        A->vdv_ratio = A->vdv / (A->a_w * pow(T, 0.25));
    }
    /* E |v|^4 = (sum s_aa)^2 + 2 sum_ab s_ab^2 for a Gaussian vector v */
    static const int pa[NCROSS] = {0, 1, 2, 0, 0, 1}, pb[NCROSS] = {0, 1, 2, 1, 2, 2};
    double tr = 0, sq = 0;
    for (int e = 0; e < NCROSS; e++) {
        if (!C->rated[pa[e]] || !C->rated[pb[e]]) continue;
        if (e < 3) tr += cov[e];
        sq += (e < 3 ? 1.0 : 2.0) * cov[e] * cov[e];
    }
    *vdv_vec = pow((tr * tr + 2 * sq) * T, 0.25);
    return RQ_OK;
}

void rq_psd_result_free(rq_psd_result *r)
{
    if (!r) return;
    rq_free(r->edge);
    rq_free(r->ax);
    rq_free(r);
}

static int cmp_double(const void *a, const void *b)
{
    double x = *(const double *)a, y = *(const double *)b;
    return x < y ? -1 : x > y;
}

rq_status rq_psd_run(const rq_rt_study *st, const rq_run_options *o, rq_results *r, char *err, size_t errlen)
{
    const rq_rt_psd *ps = st->psd;
    ctx C = {0};
    C.st = st;
    C.occ = r->occ;
    C.nc = st->nconf;
    C.ns = st->nseats;
    C.nin = ps->nin;
    C.nq = C.nc * C.ns;
    for (int a = 0; a < 3; a++) {
        C.rated[a] = rq_iso_axis_factor(st->rating.posture, st->rating.location, st->rating.purpose, (rq_axis)a,
                                        &C.w[a], &C.k[a], NULL) == RQ_OK &&
                     C.k[a] != 0;
    }
    rq_status rc = RQ_ERR_NOMEM;
    size_t cap = 1024, np = 0, npoles = 0;
    panel *P = rq_calloc(cap, sizeof *P);
    double *pre = NULL, *pim = NULL, *bins = NULL, *kern = NULL, *Ktot = NULL, *Etot = NULL;
    rq_psd_result *R = rq_calloc(1, sizeof *R);
    if (!P || !R) goto done;
    /* initial panels: every table interval cut geometrically, ratio <= RATIO0 */
    for (size_t k = 0; k + 1 < ps->nf; k++) {
        double a = ps->f[k], b = ps->f[k + 1];
        size_t m = (size_t)ceil(log(b / a) / log(RATIO0));
        if (m < 1) m = 1;
        for (size_t i = 0; i < m; i++) {
            if (np == cap) {
                panel *nP = rq_realloc(P, 2 * cap * sizeof *P);
                if (!nP) goto done;
                P = nP;
                cap *= 2;
            }
            double x0 = a * pow(b / a, (double)i / (double)m), x1 = i + 1 == m ? b : a * pow(b / a, (double)(i + 1) / (double)m);
            if (i == 0) x0 = a;
            P[np].a = x0;
            P[np].b = x1;
            P[np++].v = NULL;
        }
    }
    if ((rc = eval_panels(&C, o, P, 0, np, o->monolithic ? NULL : &pre, &pim, &npoles, err, errlen)) != RQ_OK) goto done;
    /* the panels near lightly damped plant poles, cut to a width of zeta f */
    rc = RQ_ERR_NOMEM;
    for (size_t k = 0; k < npoles; k++) {
        double mag = hypot(pre[k], pim[k]), fp = mag / (2 * M_PI), z = mag > 0 ? -pre[k] / mag : 1;
        if (!(pim[k] > 0) || !(z < 0.05) || !(fp > ps->f[0]) || !(fp < ps->f[ps->nf - 1])) continue;
        double zz = z > 1e-4 ? z : 1e-4, lo = fp * (1 - 5 * zz), hi = fp * (1 + 5 * zz), wmax = 2 * zz * fp;
        for (size_t p = 0; p < np; p++) {
            if (P[p].b <= lo || P[p].a >= hi || P[p].b - P[p].a <= wmax) continue;
            size_t m = (size_t)ceil((P[p].b - P[p].a) / wmax);
            if (np + m > MAX_PANELS) break;
            while (np + m > cap) {
                panel *nP = rq_realloc(P, 2 * cap * sizeof *P);
                if (!nP) goto done;
                P = nP;
                cap *= 2;
            }
            double a = P[p].a, b = P[p].b;
            rq_free(P[p].v);
            P[p].v = NULL;
            P[p].b = a + (b - a) / (double)m;
            for (size_t i = 1; i < m; i++) {
                P[np].a = a + (b - a) * (double)i / (double)m;
                P[np].b = i + 1 == m ? b : a + (b - a) * (double)(i + 1) / (double)m;
                P[np++].v = NULL;
            }
        }
    }
    size_t nquant = C.nq * 3;
    Ktot = rq_malloc_array(nquant, sizeof *Ktot);
    Etot = rq_malloc_array(nquant, sizeof *Etot);
    if (!Ktot || !Etot) goto done;
    size_t round = 1;
    double worst = 0;
    for (;; round++) {
        if ((rc = eval_panels(&C, o, P, 0, np, NULL, NULL, NULL, err, errlen)) != RQ_OK) goto done;
        rc = RQ_ERR_NOMEM;
        double big = 0;
        for (size_t q = 0; q < nquant; q++) {
            Ktot[q] = Etot[q] = 0;
            for (size_t p = 0; p < np; p++) {
                double K, G;
                sums(&C, &P[p], q / 3, (int)(q % 3), &K, &G);
                Ktot[q] += K;
                Etot[q] += fabs(K - G);
            }
            big = fmax(big, Ktot[q]);
        }
        /* which quantities are not converged; a quantity below 1e-20 of
         * the largest is a zero of the transfer (an axis the loads do not
         * reach) and is not refined */
        worst = 0;
        int more = 0;
        for (size_t q = 0; q < nquant; q++) {
            if (!(Ktot[q] > 1e-20 * big)) continue;
            double e = Etot[q] / Ktot[q];
            worst = fmax(worst, e);
            more |= e > ps->rtol;
        }
        if (!more) break;
        if (round >= MAX_ROUNDS || np >= MAX_PANELS) {
            snprintf(err, errlen,
                     "the integral of the response spectrum did not reach a relative accuracy of %g in %zu rounds "
                     "(%zu panels; estimate %.3g): a pole too lightly damped for the grid",
                     ps->rtol, round, np, worst);
            rc = RQ_ERR_NUMERIC;
            goto done;
        }
        size_t np0 = np;
        for (size_t p = 0; p < np0; p++) {
            int cut = 0;
            for (size_t q = 0; q < nquant && !cut; q++) {
                if (!(Ktot[q] > 1e-20 * big) || !(Etot[q] > ps->rtol * Ktot[q])) continue;
                double K, G;
                sums(&C, &P[p], q / 3, (int)(q % 3), &K, &G);
                cut = fabs(K - G) > ps->rtol * Ktot[q] / (double)np0;
            }
            if (!cut) continue;
            if (np == cap) {
                panel *nP = rq_realloc(P, 2 * cap * sizeof *P);
                if (!nP) goto done;
                P = nP;
                cap *= 2;
            }
            double m = 0.5 * (P[p].a + P[p].b);
            P[np].a = m;
            P[np].b = P[p].b;
            P[np++].v = NULL;
            P[p].b = m;
            rq_free(P[p].v);
            P[p].v = NULL;
        }
    }
    /* the results: estimators per configuration, seat and axis */
    R->rounds = round;
    R->npanels = np;
    R->nnodes = np * NK;
    R->err_est = worst;
    R->rtol = ps->rtol;
    R->f_lo = ps->f[0];
    R->f_hi = ps->f[ps->nf - 1];
    R->tau = 1.0;
    R->edge = rq_malloc_array(np + 1, sizeof *R->edge);
    R->ax = rq_calloc(C.nq * 3 + 1, sizeof *R->ax);
    double df = 1.0 / (8 * R->tau);
    size_t nb = (size_t)(R->f_hi / df) + 2;
    bins = rq_malloc_array(nb, sizeof *bins);
    kern = rq_malloc_array(4 * nb, sizeof *kern);
    if (!R->edge || !R->ax || !bins || !kern) goto done;
    for (size_t d = 0; d < 2 * nb; d++) kern[d] = sinc2(M_PI * (double)d * df * R->tau);
    for (size_t d = 0; d < 2 * nb; d++) kern[2 * nb + d] = sinc2(M_PI * (double)(d + 1) * df * R->tau);
    for (size_t p = 0; p < np; p++) R->edge[p] = P[p].a;
    qsort(R->edge, np, sizeof *R->edge, cmp_double);
    R->edge[np] = R->f_hi;
    double T = st->rating.exposure_s;
    for (size_t c = 0; c < C.nc; c++) {
        rq_conf_result *cr = &r->conf[c];
        cr->name = st->conf[c].name;
        cr->rcond_min = 1;
        double sum = 0;
        size_t nocc = 0;
        for (size_t s = 0; s < C.ns; s++) {
            rq_seat_result *sr = &cr->seat[s];
            rq_psd_axis *ax = R->ax + (c * C.ns + s) * 3;
            double vv = 0;
            if ((rc = finish_seat(&C, P, np, c * C.ns + s, T, R->tau, ax, &vv, bins, kern, nb, df)) != RQ_OK) goto done;
            double av2 = 0, pk = 0, aw = 0, vd = 0;
            for (int a = 0; a < 3; a++) {
                sr->a_w[a] = ax[a].a_w;
                av2 += ax[a].a_w * ax[a].a_w;
                pk = fmax(pk, ax[a].a_w * ax[a].peak_factor);
                aw = fmax(aw, ax[a].a_w);
                vd = fmax(vd, ax[a].vdv);
            }
            sr->a_v = sqrt(av2);
            sr->vdv = vv;
            sr->crest_factor = sr->a_v > 0 ? pk / sr->a_v : 0;
            sr->ncomfort = st->rating.purpose == RQ_PURPOSE_COMFORT ? rq_iso_comfort_classes(sr->a_v, sr->comfort) : 0;
            sr->occupied = r->occ[s];
            if (cr->health) {
                if ((rc = rq_seat_health_assess(aw, vd, T, cr->health + s)) != RQ_OK) goto done;
            }
            if (sr->occupied) {
                sum += sr->a_v * sr->a_v;
                nocc++;
            }
        }
        r->pi[c] = nocc ? sqrt(sum) / (double)nocc : 0.0;
        cr->pi_nominal = r->pi[c];
    }
    r->psd = R;
    R = NULL;
    rc = RQ_OK;
done:
    for (size_t p = 0; P && p < np; p++) rq_free(P[p].v);
    rq_free(P);
    rq_free(pre);
    rq_free(pim);
    rq_free(bins);
    rq_free(kern);
    rq_free(Ktot);
    rq_free(Etot);
    rq_psd_result_free(R);
    if (rc == RQ_ERR_NOMEM && errlen && !err[0]) snprintf(err, errlen, "out of memory");
    return rc;
}
