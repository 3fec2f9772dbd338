/*
 * couple.c — the coupled response of plant + devices + seats + occupants.
 *
 * Two independent ways, which the tests compare:
 *
 * Interface (paper Eq. 5, solved on the interface only; docs/theory.md).  With
 * the plant receptances H between the interface channels P (every channel
 * a device or seat attaches to), the load inputs L and the sensors S (seat
 * floor x, y outputs), and Z_PP the dynamic stiffness of everything attached
 * (each network condensed to its ports, scattered onto P):
 *     u_P = (I + H_PP Z_PP)^-1 H_PL f_L,    y_S = H_SL f_L - H_SP Z_PP u_P.
 * A network's port force is the force the plant applies to it, F = Z u, so
 * the plant feels -F: u = H (f - Z u).  The cost per configuration is set by
 * the interface size, not by the plant size; H is computed once per study.
 * Seat rating points follow from each seat network's port motion.  The
 * assembly of Z_PP and the factorisation of I + H_PP Z_PP with its
 * conditioning test are runtime/interface.c, shared with the overall rating.
 *
 * Monolithic (the check).  One linear system per harmonic in the plant's own
 * unknowns z (E(jw) z = Bin f: state space or structural form) and the
 * states of every attached network in its state-space form, with the port
 * motions u = Cout z fed in and the port forces fed back.  Nothing of the
 * interface path (receptances, condensed stiffness) is used; its system is
 * held to the same conditioning limit (RQ_LA_RCOND_MIN, la.h), so that the
 * check never accepts what the interface path refuses.
 */
#include <math.h>
#include <stdio.h>
#include <string.h>

#include "frf.h"
#include "interface.h"
#include "mem.h"
#include "study.h"


void rq_interface_free(rq_interface *ifc)
{
    if (!ifc) return;
    rq_free(ifc->P);
    rq_free(ifc->Pout);
    rq_free(ifc->pidx);
    rq_free(ifc->oidx);
    rq_free(ifc->L);
    rq_free(ifc->S);
    rq_free(ifc->sidx);
    rq_free(ifc->G);
    rq_free(ifc->f);
    rq_free(ifc->H);
    rq_free(ifc->GH);
    rq_frf_plan_free(ifc->plan);
    rq_free(ifc);
}

static void add_P(rq_interface *ifc, const rq_rt_attach *a)
{
    if (!a->net) return;
    for (size_t k = 0; k < a->nports; k++) {
        size_t c = a->chan[k];
        if (ifc->pidx[c] >= 0) continue;
        ifc->pidx[c] = (long)ifc->nP;
        ifc->Pout[ifc->nP] = a->pout[k];
        ifc->P[ifc->nP++] = c;
    }
}

/* The hidden stations' receptances GH (rq_interface, runtime/study.h). */
static rq_status hidden_receptance(const rq_rt_study *st, rq_interface *ifc, size_t ncol, const size_t *cols,
                                   const double *omega, int nthreads, size_t *bad)
{
    ifc->H = rq_malloc_array(3 * st->nsta_hidden + 1, sizeof *ifc->H);
    if (!ifc->H) return RQ_ERR_NOMEM;
    for (size_t k = st->nstations; k < rq_study_nsta(st); k++)
        for (int a = 0; a < 3; a++)
            if (st->station[k].out[a] >= 0) ifc->H[ifc->nH++] = (size_t)st->station[k].out[a];
    if (!ifc->nH) return RQ_OK;
    ifc->GH = rq_calloc(ifc->nH * ncol * (st->nh ? st->nh : 1), sizeof *ifc->GH);
    if (!ifc->GH) return RQ_ERR_NOMEM;
    return rq_plant_receptance(st->plant, ifc->nH, ifc->H, ncol, cols, st->nh, omega, ifc->GH, ifc->nH, nthreads,
                               NULL, bad, NULL);
}

static size_t count_ports(const rq_rt_study *st)
{
    size_t n = 0;
    for (size_t c = 0; c < st->nconf; c++)
        for (size_t d = 0; d < st->conf[c].ndev; d++) n += st->conf[c].dev[d].nports;
    for (size_t s = 0; s < st->nseats; s++) n += st->seat[s].empty.at.nports + st->seat[s].occupied.at.nports;
    for (size_t c = 0; c < st->nconf; c++)
        for (size_t d = 0; d < st->conf[c].nact; d++) n += st->conf[c].act[d].na + st->conf[c].act[d].ns;
    return n;
}

/* The active devices' channels (issue 23), after every passive one so that
 * a study without them keeps its interface: each actuator input not yet in
 * P (with its port's output when it is a port), then each sensor output
 * not yet among P's outputs (an output-only channel). */
static void add_active(rq_interface *ifc, const rq_rt_study *st)
{
    const rq_plant *pl = st->plant;
    for (size_t c = 0; c < st->nconf; c++)
        for (size_t d = 0; d < st->conf[c].nact; d++) {
            const rq_rt_active *a = &st->conf[c].act[d];
            for (size_t k = 0; k < a->na; k++) {
                size_t in = a->act[k], out = 0;
                if (ifc->pidx[in] >= 0) continue;
                long port = rq_plant_find_port(pl, pl->in_name[in], &out);
                ifc->pidx[in] = (long)ifc->nP;
                ifc->Pout[ifc->nP] = port >= 0 && ifc->oidx[out] < 0 ? out : RQ_IFC_NONE;
                if (ifc->Pout[ifc->nP] != RQ_IFC_NONE) ifc->oidx[out] = (long)ifc->nP;
                ifc->P[ifc->nP++] = in;
            }
        }
    for (size_t c = 0; c < st->nconf; c++)
        for (size_t d = 0; d < st->conf[c].nact; d++) {
            const rq_rt_active *a = &st->conf[c].act[d];
            for (size_t k = 0; k < a->ns; k++) {
                size_t o = a->sens[k];
                if (ifc->oidx[o] >= 0) continue;
                ifc->oidx[o] = (long)ifc->nP;
                ifc->Pout[ifc->nP] = o;
                ifc->P[ifc->nP++] = RQ_IFC_NONE;
            }
        }
}

rq_status rq_interface_new(const rq_rt_study *st, int nthreads, rq_interface **out, char *err, size_t errlen)
{
    const rq_plant *pl = st->plant;
    rq_status rc = RQ_ERR_NOMEM;
    *out = NULL;
    rq_interface *ifc = rq_calloc(1, sizeof *ifc);
    if (!ifc) return RQ_ERR_NOMEM;
    size_t maxp = count_ports(st) + 1, maxl = 1, maxs = 2 * st->nseats + 3 * st->nstations + 1;
    for (size_t h = 0; h < st->nh; h++) maxl += st->h[h].nf;
    ifc->P = rq_malloc_array(maxp, sizeof *ifc->P);
    ifc->Pout = rq_malloc_array(maxp, sizeof *ifc->Pout);
    ifc->pidx = rq_malloc_array(pl->m + 1, sizeof *ifc->pidx);
    ifc->L = rq_malloc_array(maxl, sizeof *ifc->L);
    ifc->S = rq_malloc_array(maxs, sizeof *ifc->S);
    ifc->sidx = rq_malloc_array(pl->p + 1, sizeof *ifc->sidx);
    ifc->oidx = rq_malloc_array(pl->p + 1, sizeof *ifc->oidx);
    if (!ifc->P || !ifc->Pout || !ifc->pidx || !ifc->L || !ifc->S || !ifc->sidx || !ifc->oidx) goto fail;
    for (size_t i = 0; i < pl->m; i++) ifc->pidx[i] = -1;
    for (size_t i = 0; i < pl->p; i++) ifc->sidx[i] = ifc->oidx[i] = -1;
    for (size_t c = 0; c < st->nconf; c++)
        for (size_t d = 0; d < st->conf[c].ndev; d++) add_P(ifc, &st->conf[c].dev[d]);
    for (size_t s = 0; s < st->nseats; s++) {
        add_P(ifc, &st->seat[s].empty.at);
        add_P(ifc, &st->seat[s].occupied.at);
        for (int a = 0; a < 2; a++) {
            long o = st->seat[s].floor_out[a];
            if (o >= 0 && ifc->sidx[o] < 0) {
                ifc->sidx[o] = (long)ifc->nS;
                ifc->S[ifc->nS++] = (size_t)o;
            }
        }
    }
    for (size_t i = 0; i < ifc->nP; i++)
        if (ifc->oidx[ifc->Pout[i]] < 0) ifc->oidx[ifc->Pout[i]] = (long)i;
    add_active(ifc, st);
    for (size_t k = 0; k < st->nstations; k++)
        for (int a = 0; a < 3; a++) {
            long o = st->station[k].out[a];
            if (o >= 0 && ifc->sidx[o] < 0) {
                ifc->sidx[o] = (long)ifc->nS;
                ifc->S[ifc->nS++] = (size_t)o;
            }
        }
    /* loads: the union of the harmonics' input channels */
    for (size_t h = 0; h < st->nh; h++)
        for (size_t k = 0; k < st->h[h].nf; k++) {
            size_t in = st->h[h].in[k], j = 0;
            while (j < ifc->nL && ifc->L[j] != in) j++;
            if (j == ifc->nL) ifc->L[ifc->nL++] = in;
        }
    ifc->nh = st->nh;
    size_t nr = ifc->nP + ifc->nS, ncol = ifc->nP + ifc->nL;
    ifc->G = rq_calloc(nr * ncol * (st->nh ? st->nh : 1), sizeof *ifc->G);
    ifc->f = rq_calloc(ifc->nL * (st->nh ? st->nh : 1) + 1, sizeof *ifc->f);
    size_t *rows = rq_malloc_array(nr + 1, sizeof *rows), *cols = rq_malloc_array(ncol + 1, sizeof *cols);
    double *omega = rq_malloc_array(st->nh + 1, sizeof *omega);
    if (!ifc->G || !ifc->f || !rows || !cols || !omega) {
        rq_free(rows);
        rq_free(cols);
        rq_free(omega);
        goto fail;
    }
    /* a one-sided channel's missing side is computed for channel 0 and
     * zeroed below */
    for (size_t i = 0; i < ifc->nP; i++)
        rows[i] = ifc->Pout[i] == RQ_IFC_NONE ? 0 : ifc->Pout[i], cols[i] = ifc->P[i] == RQ_IFC_NONE ? 0 : ifc->P[i];
    for (size_t i = 0; i < ifc->nS; i++) rows[ifc->nP + i] = ifc->S[i];
    for (size_t j = 0; j < ifc->nL; j++) cols[ifc->nP + j] = ifc->L[j];
    for (size_t h = 0; h < st->nh; h++) {
        omega[h] = 2 * M_PI * st->h[h].f_hz;
        for (size_t k = 0; k < st->h[h].nf; k++)
            for (size_t j = 0; j < ifc->nL; j++)
                if (ifc->L[j] == st->h[h].in[k]) ifc->f[j + h * ifc->nL] += st->h[h].amp[k];
    }
    size_t bad = 0;
    rc = rq_plant_receptance(pl, nr, rows, ncol, cols, st->nh, omega, ifc->G, nr, nthreads, &ifc->plant_rcond, &bad,
                              &ifc->plan);
    if (rc == RQ_OK && st->nsta_hidden) rc = hidden_receptance(st, ifc, ncol, cols, omega, nthreads, &bad);
    rq_free(rows);
    rq_free(cols);
    rq_free(omega);
    for (size_t h = 0; rc == RQ_OK && h < st->nh; h++)
        for (size_t i = 0; i < ifc->nP; i++) {
            rq_cplx *G = ifc->G + h * nr * ncol;
            if (ifc->Pout[i] == RQ_IFC_NONE)
                for (size_t j = 0; j < ncol; j++) G[i + j * nr] = 0;
            if (ifc->P[i] == RQ_IFC_NONE) {
                for (size_t j = 0; j < nr; j++) G[j + i * nr] = 0;
                for (size_t j = 0; j < ifc->nH; j++) ifc->GH[j + i * ifc->nH + h * ifc->nH * ncol] = 0;
            }
        }
    if (rc != RQ_OK) {
        if (rc == RQ_ERR_NUMERIC)
            snprintf(err, errlen, "the plant's frequency response is singular at %.6g Hz (a pole of the plant)",
                     st->h[bad].f_hz);
        goto fail;
    }
    *out = ifc;
    return RQ_OK;
fail:
    rq_interface_free(ifc);
    return rc;
}

size_t rq_study_max_ports(const rq_rt_study *st, size_t conf)
{
    size_t m = 1;
    for (size_t c = conf == RQ_ALL_CONFS ? 0 : conf; c < (conf == RQ_ALL_CONFS ? st->nconf : conf + 1); c++)
        for (size_t d = 0; d < st->conf[c].ndev; d++)
            if (st->conf[c].dev[d].nports > m) m = st->conf[c].dev[d].nports;
    for (size_t s = 0; s < st->nseats; s++) {
        if (st->seat[s].empty.at.nports > m) m = st->seat[s].empty.at.nports;
        if (st->seat[s].occupied.at.nports > m) m = st->seat[s].occupied.at.nports;
    }
    return m;
}

size_t rq_study_max_outputs(const rq_rt_study *st)
{
    size_t m = 1;
    for (size_t s = 0; s < st->nseats; s++) {
        const rq_rt_seatnet *nets[2] = {&st->seat[s].empty, &st->seat[s].occupied};
        for (int k = 0; k < 2; k++)
            if (nets[k]->at.net) {
                size_t n = rq_network_output_count(nets[k]->at.net);
                if (n > m) m = n;
            }
    }
    return m;
}

size_t rq_conf_hoc_count(const rq_rt_study *st, size_t conf)
{
    size_t n = 0;
    for (size_t d = 0; d < st->conf[conf].nact; d++)
        if (st->conf[conf].act[d].kind == RQ_DEV_HOC) n += st->conf[conf].act[d].na;
    return n;
}

/* ---- harmonic optimal control -------------------------------------------------
 *
 * The steady state of adaptive AVC (issue 23; docs/theory.md): at each
 * harmonic, with the coupled system of everything else attached factored
 * (S = I + H Z), the interface motion is u = u0 + U f with u0 = S^-1 H_PL
 * f_L and U = S^-1 H_PA the coupled receptance of the actuator forces f
 * (applied to the plant).  The sensors read a = a0 + T f, a_j = (j w)^o_j
 * u_j; the forces minimise sum_j w_j |a_j|^2 + sum_k beta_k |f_k|^2:
 *     (T^H W T + B) f = -T^H W a0      (the T-matrix solution).
 * Several such devices of one configuration are optimised together. */
typedef struct hoc_work {
    size_t nA, nSn;     /* actuators, sensors of every HOC device */
    size_t *ach, *sch;  /* their interface positions */
    int *sord;
    double *wt, *beta;
    rq_cplx *U, *T, *M, *a0, *K; /* nP x nA, nSn x nA, nA x nA, nSn; K: one device's gain */
} hoc_work;

static void hoc_free(hoc_work *w)
{
    rq_free(w->ach);
    rq_free(w->sch);
    rq_free(w->sord);
    rq_free(w->wt);
    rq_free(w->beta);
    rq_free(w->U);
    rq_free(w->T);
    rq_free(w->M);
    rq_free(w->a0);
    rq_free(w->K);
}

static rq_status hoc_init(hoc_work *w, const rq_rt_study *st, size_t conf, size_t nP, size_t nS)
{
    memset(w, 0, sizeof *w);
    size_t mk = 1;
    (void)nS;
    for (size_t d = 0; d < st->conf[conf].nact; d++) {
        const rq_rt_active *a = &st->conf[conf].act[d];
        if (a->na * a->ns > mk) mk = a->na * a->ns;
        if (a->kind != RQ_DEV_HOC) continue;
        w->nA += a->na;
        w->nSn += a->ns;
    }
    size_t nA = w->nA, nSn = w->nSn;
    w->K = rq_malloc_array(mk, sizeof *w->K);
    w->ach = rq_malloc_array(nA + 1, sizeof *w->ach);
    w->sch = rq_malloc_array(nSn + 1, sizeof *w->sch);
    w->sord = rq_malloc_array(nSn + 1, sizeof *w->sord);
    w->wt = rq_malloc_array(nSn + 1, sizeof *w->wt);
    w->beta = rq_malloc_array(nA + 1, sizeof *w->beta);
    w->U = rq_malloc_array(nP * nA + 1, sizeof *w->U);
    w->T = rq_malloc_array(nSn * nA + 1, sizeof *w->T);
    w->M = rq_malloc_array(nA * nA + 1, sizeof *w->M);
    w->a0 = rq_malloc_array(nSn + nA + 1, sizeof *w->a0);
    if (!w->K || !w->ach || !w->sch || !w->sord || !w->wt || !w->beta || !w->U || !w->T || !w->M || !w->a0)
        return RQ_ERR_NOMEM;
    return RQ_OK;
}

/* Fill the channel lists once the interface is known. */
static void hoc_channels(hoc_work *w, const rq_rt_study *st, const rq_interface *ifc, size_t conf)
{
    size_t ka = 0, ks = 0;
    for (size_t d = 0; d < st->conf[conf].nact; d++) {
        const rq_rt_active *a = &st->conf[conf].act[d];
        if (a->kind != RQ_DEV_HOC) continue;
        for (size_t k = 0; k < a->na; k++) {
            w->ach[ka] = (size_t)ifc->pidx[a->act[k]];
            w->beta[ka++] = a->effort;
        }
        for (size_t k = 0; k < a->ns; k++) {
            w->sch[ks] = (size_t)ifc->oidx[a->sens[k]];
            w->sord[ks] = a->sorder[k];
            w->wt[ks++] = a->w[k];
        }
    }
}

/* The forces f (nA) minimising sum_j w_j |a0_j + (T f)_j|^2 + sum_k beta_k
 * |f_k|^2 from w->T and w->a0, by the normal equations. */
static rq_status hoc_ls(hoc_work *w, const rq_rt_study *st, size_t conf, size_t h, rq_cplx *f, char *err,
                        size_t errlen)
{
    size_t nA = w->nA, nSn = w->nSn;
    for (size_t k = 0; k < nA; k++) {
        rq_cplx r = 0;
        for (size_t j = 0; j < nSn; j++) r += conj(w->T[j + k * nSn]) * w->wt[j] * w->a0[j];
        f[k] = -r;
        for (size_t l = 0; l < nA; l++) {
            rq_cplx m = 0;
            for (size_t j = 0; j < nSn; j++) m += conj(w->T[j + k * nSn]) * w->wt[j] * w->T[j + l * nSn];
            w->M[k + l * nA] = m + (k == l ? w->beta[k] : 0);
        }
    }
    rq_zlu lm = {0};
    rq_la_err le = rq_zlu_factor(&lm, nA, w->M, nA);
    if (le == RQ_LA_NOMEM) return RQ_ERR_NOMEM;
    if (le != RQ_LA_OK || !(lm.rcond > RQ_LA_RCOND_MIN) || rq_zlu_solve(&lm, 1, f, nA) != RQ_LA_OK) {
        rq_coupled_singular(err, errlen, "harmonic optimal control's normal matrix T^H W T + beta I", st, conf, h,
                            lm.rcond);
        rq_zlu_free(&lm);
        return RQ_ERR_NUMERIC;
    }
    rq_zlu_free(&lm);
    return RQ_OK;
}

/* u and ys (the loads through the plant, u already S^-1-solved) become the
 * response with the optimal forces; the forces go to out->hoc_f. */
static rq_status hoc_solve(const rq_rt_study *st, const rq_interface *ifc, size_t conf, size_t h, double omega,
                           const rq_zlu *lu, rq_cplx *u, rq_cplx *ys, hoc_work *w, rq_cplx *hoc_f, char *err,
                           size_t errlen)
{
    size_t nP = ifc->nP, nS = ifc->nS, nr = nP + nS, nA = w->nA, nSn = w->nSn;
    const rq_cplx *G = ifc->G + h * nr * (nP + ifc->nL);
    hoc_channels(w, st, ifc, conf);
    for (size_t k = 0; k < nA; k++)
        for (size_t i = 0; i < nP; i++) w->U[i + k * nP] = G[i + w->ach[k] * nr];
    if (rq_zlu_solve(lu, nA, w->U, nP) != RQ_LA_OK) return RQ_ERR_NUMERIC;
    for (size_t j = 0; j < nSn; j++) {
        rq_cplx g = rq_jw_pow(omega, w->sord[j]);
        w->a0[j] = g * u[w->sch[j]];
        for (size_t k = 0; k < nA; k++) w->T[j + k * nSn] = g * w->U[w->sch[j] + k * nP];
    }
    rq_cplx *f = w->a0 + nSn;
    rq_status rc = hoc_ls(w, st, conf, h, f, err, errlen);
    if (rc != RQ_OK) return rc;
    for (size_t k = 0; k < nA; k++) {
        for (size_t i = 0; i < nP; i++) u[i] += w->U[i + k * nP] * f[k];
        for (size_t i = 0; i < nS; i++) ys[i] += G[nP + i + w->ach[k] * nr] * f[k];
        if (hoc_f) hoc_f[k + nA * h] = f[k];
    }
    return RQ_OK;
}

/* The hidden stations' accelerations at harmonic h: y = GH_L f - GH_P (Z u)
 * + GH_A f_A, the last term for the forces of harmonic optimal control (w,
 * its nA actuators' forces at w->a0 + w->nSn), which enter the plant
 * directly rather than through Z. */
static void hidden_outputs(const rq_rt_study *st, const rq_interface *ifc, size_t h, double omega, const rq_cplx *Zu,
                           const hoc_work *w, rq_cplx *sta)
{
    const rq_cplx *fa = w->a0 + w->nSn;
    size_t nP = ifc->nP, nH = ifc->nH, i = 0;
    const rq_cplx *G = ifc->GH + h * nH * (nP + ifc->nL), *f = ifc->f + h * ifc->nL;
    for (size_t k = st->nstations; k < rq_study_nsta(st); k++)
        for (int a = 0; a < 3; a++) {
            if (st->station[k].out[a] < 0) {
                sta[(size_t)a + 3 * (h + k * st->nh)] = 0;
                continue;
            }
            rq_cplx y = 0;
            for (size_t j = 0; j < ifc->nL; j++) y += G[i + (nP + j) * nH] * f[j];
            for (size_t j = 0; j < nP; j++) y -= G[i + j * nH] * Zu[j];
            for (size_t j = 0; j < w->nA; j++) y += G[i + w->ach[j] * nH] * fa[j];
            sta[(size_t)a + 3 * (h + k * st->nh)] = -omega * omega * y;
            i++;
        }
}

rq_status rq_eval_coupled(const rq_rt_study *st, const rq_interface *ifc, size_t conf, const unsigned char *occ,
                          rq_eval_out *out, char *err, size_t errlen)
{
    return rq_eval_coupled_hoc(st, ifc, conf, occ, out, NULL, err, errlen);
}

rq_status rq_eval_coupled_hoc(const rq_rt_study *st, const rq_interface *ifc, size_t conf,
                              const unsigned char *occ, rq_eval_out *out, rq_cplx *hoc_f, char *err, size_t errlen)
{
    size_t nP = ifc->nP, nS = ifc->nS, nr = nP + nS;
    size_t mp = rq_study_max_ports(st, conf), mo = rq_study_max_outputs(st);
    rq_status rc = RQ_ERR_NOMEM;
    rq_cplx *Z = rq_calloc(nP * nP + 1, sizeof *Z), *S = rq_malloc_array(nP * nP + 1, sizeof *S);
    rq_cplx *u = rq_malloc_array(nP + 1, sizeof *u), *ys = rq_malloc_array(nS + 1, sizeof *ys);
    rq_cplx *Zu = rq_malloc_array(nP + 1, sizeof *Zu), *work = rq_malloc_array(mp * mp + mp + 1, sizeof *work);
    rq_cplx *y = rq_malloc_array(mo + 1, sizeof *y);
    rq_zlu lu = {0};
    hoc_work hw;
    out->rcond_min = 1;
    out->rcond_h = 0;
    if (hoc_init(&hw, st, conf, nP, nS) != RQ_OK) goto done;
    if (!Z || !S || !u || !ys || !Zu || !work || !y) goto done;
    for (size_t h = 0; h < st->nh; h++) {
        double omega = 2 * M_PI * st->h[h].f_hz;
        const rq_cplx *G = ifc->G + h * nr * (nP + ifc->nL);
        memset(Z, 0, nP * nP * sizeof *Z);
        for (size_t d = 0; d < st->conf[conf].ndev; d++)
            if ((rc = rq_interface_scatter(ifc, &st->conf[conf].dev[d], omega, Z, nP, work, err, errlen)) != RQ_OK)
                goto done;
        for (size_t s = 0; s < st->nseats; s++) {
            const rq_rt_seatnet *sn = rq_seat_net(&st->seat[s], occ[s]);
            if ((rc = rq_interface_scatter(ifc, &sn->at, omega, Z, nP, work, err, errlen)) != RQ_OK) goto done;
        }
        for (size_t d = 0; d < st->conf[conf].nact; d++)
            if ((rc = rq_interface_scatter_active(ifc, &st->conf[conf].act[d], omega, Z, nP, hw.K, err, errlen)) !=
                RQ_OK)
                goto done;
        rq_interface_loads(ifc, h, u, ys);
        rc = rq_interface_factor(st, ifc, conf, h, Z, S, &lu, err, errlen);
        if (rc == RQ_ERR_NOMEM) goto done;
        if (lu.rcond < out->rcond_min || h == 0) {
            out->rcond_min = lu.rcond;
            out->rcond_h = h;
        }
        if (rc != RQ_OK) goto done;
        if (rq_zlu_solve(&lu, 1, u, nP) != RQ_LA_OK) {
            rc = RQ_ERR_NUMERIC;
            goto done;
        }
        if (hw.nA && (rc = hoc_solve(st, ifc, conf, h, omega, &lu, u, ys, &hw, hoc_f, err, errlen)) != RQ_OK) goto done;
        rq_zlu_free(&lu);
        /* y_S = y0 - H_SP (Z u) */
        rq_la_zgemm('N', 'N', nP, 1, nP, 1.0, Z, nP, u, nP, 0.0, Zu, nP);
        if (nS) rq_la_zgemm('N', 'N', nS, 1, nP, -1.0, G + nP, nr, Zu, nP, 1.0, ys, nS);
        for (size_t s = 0; s < st->nseats; s++) {
            const rq_rt_seat *seat = &st->seat[s];
            const rq_rt_seatnet *sn = rq_seat_net(seat, occ[s]);
            rq_cplx *acc = out->acc + 3 * (h + s * st->nh);
            for (int a = 0; a < 2; a++) {
                long o = seat->floor_out[a];
                acc[a] = o >= 0 ? -omega * omega * ys[ifc->sidx[o]] : 0;
            }
            for (size_t k = 0; k < sn->at.nports; k++) work[k] = u[ifc->pidx[sn->at.chan[k]]];
            rc = rq_network_response(sn->at.net, 0.0, omega, (const double *)work, NULL, (double *)y);
            if (rc != RQ_OK) {
                snprintf(err, errlen, "seat '%s': its network has a pole at %.6g Hz", seat->name, st->h[h].f_hz);
                goto done;
            }
            acc[2] = y[sn->rate_out] * rq_jw_pow(omega, 2 - sn->rate_order);
            if (out->floor_z)
                out->floor_z[h + s * st->nh] = sn->at.nports == 1 ? -omega * omega * work[0] : 0;
        }
        for (size_t k = 0; out->sta && k < st->nstations; k++)
            for (int a = 0; a < 3; a++) {
                long o = st->station[k].out[a];
                out->sta[(size_t)a + 3 * (h + k * st->nh)] = o >= 0 ? -omega * omega * ys[ifc->sidx[o]] : 0;
            }
        if (out->sta && ifc->nH) hidden_outputs(st, ifc, h, omega, Zu, &hw, out->sta);
    }
    rc = RQ_OK;
done:
    rq_zlu_free(&lu);
    rq_free(Z);
    rq_free(S);
    rq_free(u);
    rq_free(ys);
    rq_free(Zu);
    rq_free(work);
    rq_free(y);
    hoc_free(&hw);
    return rc;
}

/* ---- monolithic ------------------------------------------------------------- */

typedef struct mono_net {
    const rq_rt_attach *a;
    rq_statespace_view ss;
    size_t off;        /* first state in the big system */
} mono_net;

/* One configuration and occupancy as one system: the plant's n unknowns z
 * then every network's states, N in all.  Plant rows: every port output,
 * then seat floor x/y; columns: every port input, then the loads. */
typedef struct mono {
    const rq_rt_study *st;
    size_t conf;
    const unsigned char *occ;
    mono_net *nets;
    size_t nnet, n, N;
    size_t nrow, nports;  /* plant rows; port rows (and columns) among them */
    size_t *rows, *cols;
    rq_cplx *E, *Bin, *Cout; /* rq_plant_dynamic's blocks */
    rq_cplx *A, *b;          /* N x N and the right-hand side, then z */
    rq_cplx *T;              /* network inputs as functions of z, nu x n */
    /* active devices (issue 23): their states from aoff[d]; their
     * actuators' plant columns after the ports' (nacol), their sensors'
     * plant rows after the seats' and stations' (from srow) */
    size_t nact, nacol, srow;
    size_t *aoff;
    rq_cplx *K;              /* one device's D, or an FRF device's K(jw) */
    hoc_work hw;             /* harmonic optimal control (nA actuators) */
    rq_cplx *X;              /* N x (1 + nA): the loads' and unit forces' solutions */
} mono;

static void mono_free(mono *m)
{
    rq_free(m->nets);
    rq_free(m->rows);
    rq_free(m->cols);
    rq_free(m->E);
    rq_free(m->Bin);
    rq_free(m->Cout);
    rq_free(m->A);
    rq_free(m->b);
    rq_free(m->T);
    rq_free(m->aoff);
    rq_free(m->K);
    rq_free(m->X);
    hoc_free(&m->hw);
}

/* The layout and the workspaces of configuration conf at occupancy occ;
 * RQ_ERR_NOMEM (mono_free still required). */
static rq_status mono_init(mono *m, const rq_rt_study *st, size_t conf, const unsigned char *occ)
{
    memset(m, 0, sizeof *m);
    m->st = st;
    m->conf = conf;
    m->occ = occ;
    m->nnet = st->conf[conf].ndev + st->nseats;
    m->nets = rq_calloc(m->nnet, sizeof *m->nets);
    m->n = m->N = rq_plant_unknowns(st->plant);
    if (!m->nets) return RQ_ERR_NOMEM;
    mono_net *nets = m->nets;
    for (size_t d = 0; d < st->conf[conf].ndev; d++) nets[d].a = &st->conf[conf].dev[d];
    for (size_t s = 0; s < st->nseats; s++) nets[st->conf[conf].ndev + s].a = &rq_seat_net(&st->seat[s], occ[s])->at;
    size_t nrow = 0, ncol = 0, maxu = 0;
    for (size_t k = 0; k < m->nnet; k++) {
        rq_network_statespace(nets[k].a->net, &nets[k].ss);
        nets[k].off = m->N;
        m->N += nets[k].ss.nx;
        nrow += nets[k].a->nports;
        if (nets[k].ss.nu > maxu) maxu = nets[k].ss.nu;
    }
    size_t nloads = 0, nsens = 0, nact = 0, mk = 1;
    for (size_t h = 0; h < st->nh; h++) nloads += st->h[h].nf;
    const rq_rt_config *cf = &st->conf[conf];
    m->nact = cf->nact;
    m->aoff = rq_malloc_array(cf->nact + 1, sizeof *m->aoff);
    if (!m->aoff) return RQ_ERR_NOMEM;
    for (size_t d = 0; d < cf->nact; d++) {
        const rq_rt_active *a = &cf->act[d];
        m->aoff[d] = m->N;
        if (a->kind == RQ_DEV_SS) m->N += a->nx;
        nsens += a->ns;
        nact += a->na;
        if (a->ns > maxu) maxu = a->ns;
        if (a->na * a->ns > mk) mk = a->na * a->ns;
    }
    m->nacol = nact;
    m->rows = rq_malloc_array(nrow + 2 * st->nseats + 3 * rq_study_nsta(st) + nsens + 1, sizeof *m->rows);
    m->cols = rq_malloc_array(nrow + nact + nloads + 1, sizeof *m->cols);
    m->K = rq_malloc_array(mk, sizeof *m->K);
    if (!m->rows || !m->cols || !m->K || hoc_init(&m->hw, st, conf, 1, 0) != RQ_OK) return RQ_ERR_NOMEM;
    for (size_t k = 0; k < m->nnet; k++)
        for (size_t p = 0; p < nets[k].a->nports; p++) {
            m->rows[ncol] = nets[k].a->pout[p];
            m->cols[ncol++] = nets[k].a->chan[p];
        }
    nrow = ncol;
    for (size_t s = 0; s < st->nseats; s++)
        for (int a = 0; a < 2; a++)
            if (st->seat[s].floor_out[a] >= 0) m->rows[nrow++] = (size_t)st->seat[s].floor_out[a];
    for (size_t k = 0; k < rq_study_nsta(st); k++)
        for (int a = 0; a < 3; a++)
            if (st->station[k].out[a] >= 0) m->rows[nrow++] = (size_t)st->station[k].out[a];
    m->srow = nrow;
    for (size_t d = 0; d < cf->nact; d++) {
        for (size_t k = 0; k < cf->act[d].ns; k++) m->rows[nrow++] = cf->act[d].sens[k];
        for (size_t k = 0; k < cf->act[d].na; k++) m->cols[ncol + m->nacol - nact] = cf->act[d].act[k], nact--;
    }
    m->nrow = nrow;
    m->nports = ncol;
    size_t n = m->n, N = m->N;
    m->E = rq_malloc_array(n * n + 1, sizeof *m->E);
    m->Bin = rq_malloc((n * (m->nports + m->nacol + nloads) + 1) * sizeof *m->Bin);
    m->X = rq_malloc_array(N * (1 + m->hw.nA) + 1, sizeof *m->X);
    m->Cout = rq_malloc_array(nrow * n + 1, sizeof *m->Cout);
    m->A = rq_malloc_array(N * N + 1, sizeof *m->A);
    m->b = rq_malloc_array(N + 1, sizeof *m->b);
    m->T = rq_malloc_array(maxu * n + 1, sizeof *m->T);
    if (!m->E || !m->Bin || !m->Cout || !m->A || !m->b || !m->T || !m->X) return RQ_ERR_NOMEM;
    return RQ_OK;
}

/* Network k (its ports from plant row and column pbase) into A: its port
 * forces fed back into the plant rows, its own dynamics in its rows. */
static void mono_couple(mono *m, size_t k, size_t pbase, double omega)
{
    const rq_statespace_view *ss = &m->nets[k].ss;
    const rq_network *net = m->nets[k].a->net;
    size_t np = m->nets[k].a->nports, off = m->nets[k].off, n = m->n, N = m->N, nrow = m->nrow;
    rq_cplx *A = m->A, *T = m->T;
    /* T = S(w) Cout_P: network inputs as functions of z */
    for (size_t q = 0; q < ss->nu; q++) {
        size_t port = rq_network_input_port(net, q);
        rq_cplx g = rq_jw_pow(omega, rq_network_input_order(net, q));
        for (size_t j = 0; j < n; j++) T[q + j * ss->nu] = g * m->Cout[pbase + port + j * nrow];
    }
    for (size_t p = 0; p < np; p++) {
        const rq_cplx *bcol = m->Bin + (pbase + p) * n; /* plant input at this port */
        /* force F_p = C[p,:] x_d + D[p,:] T z enters the plant as -F_p:
         * E z + Bin_p F_p = B_L f */
        for (size_t j = 0; j < n; j++) {
            rq_cplx dt = 0;
            for (size_t q = 0; q < ss->nu; q++) dt += ss->D[p + q * ss->ldd] * T[q + j * ss->nu];
            if (dt != 0)
                for (size_t i = 0; i < n; i++) A[i + j * N] += bcol[i] * dt;
        }
        for (size_t j = 0; j < ss->nx; j++) {
            double c = ss->C[p + j * ss->ldc];
            if (c != 0)
                for (size_t i = 0; i < n; i++) A[i + (off + j) * N] += bcol[i] * c;
        }
    }
    /* (jw I - A_d) x_d - B_d T z = 0 */
    for (size_t j = 0; j < ss->nx; j++)
        for (size_t i = 0; i < ss->nx; i++)
            A[off + i + (off + j) * N] = (i == j ? I * omega : 0) - ss->A[i + j * ss->lda];
    for (size_t j = 0; j < n; j++)
        for (size_t i = 0; i < ss->nx; i++) {
            rq_cplx acc = 0;
            for (size_t q = 0; q < ss->nu; q++) acc += ss->B[i + q * ss->ldb] * T[q + j * ss->nu];
            A[off + i + j * N] = -acc;
        }
}

/* Active device d (actuators from plant column abase, sensors from plant
 * row sbase) into A: w = (jw)^o Cout_S z, F = C x_d + D w fed back as -F
 * on the actuators' inputs, (jw I - A_d) x_d - B_d w = 0.  A table device
 * is its K(jw) as D with no states. */
static rq_status mono_couple_active(mono *m, size_t d, size_t abase, size_t sbase, double omega, char *err,
                                    size_t errlen)
{
    const rq_rt_active *a = &m->st->conf[m->conf].act[d];
    size_t n = m->n, N = m->N, nrow = m->nrow, ns = a->ns, na = a->na, off = m->aoff[d];
    size_t nx = a->kind == RQ_DEV_SS ? a->nx : 0;
    rq_cplx *A = m->A, *T = m->T, *K = m->K;
    if (a->kind == RQ_DEV_FRF) {
        rq_status rc = rq_active_gain(a, omega, K, err, errlen);
        if (rc != RQ_OK) return rc;
    } else {
        for (size_t k = 0; k < na * ns; k++) K[k] = a->D ? a->D[k] : 0;
    }
    for (size_t q = 0; q < ns; q++) {
        rq_cplx g = rq_jw_pow(omega, a->sorder[q]);
        for (size_t j = 0; j < n; j++) T[q + j * ns] = g * m->Cout[sbase + q + j * nrow];
    }
    for (size_t p = 0; p < na; p++) {
        const rq_cplx *bcol = m->Bin + (abase + p) * n;
        for (size_t j = 0; j < n; j++) {
            rq_cplx dt = 0;
            for (size_t q = 0; q < ns; q++) dt += K[p + q * na] * T[q + j * ns];
            if (dt != 0)
                for (size_t i = 0; i < n; i++) A[i + j * N] += bcol[i] * dt;
        }
        for (size_t j = 0; j < nx; j++) {
            double c = a->C[p + j * na];
            if (c != 0)
                for (size_t i = 0; i < n; i++) A[i + (off + j) * N] += bcol[i] * c;
        }
    }
    for (size_t j = 0; j < nx; j++)
        for (size_t i = 0; i < nx; i++) A[off + i + (off + j) * N] = (i == j ? I * omega : 0) - a->A[i + j * nx];
    for (size_t j = 0; j < n; j++)
        for (size_t i = 0; i < nx; i++) {
            rq_cplx acc = 0;
            for (size_t q = 0; q < ns; q++) acc += a->B[i + q * nx] * T[q + j * ns];
            A[off + i + j * N] = -acc;
        }
    return RQ_OK;
}

/* A and b of harmonic h: E(jw) of the plant, the loads, every network and
 * active device. */
static rq_status mono_assemble(mono *m, size_t h, double omega, char *err, size_t errlen)
{
    rq_status rc;
    const rq_rt_study *st = m->st;
    size_t n = m->n, N = m->N, nc = m->nports + m->nacol, nl0 = nc;
    for (size_t k = 0; k < st->h[h].nf; k++) m->cols[nc++] = st->h[h].in[k];
    rq_plant_dynamic(st->plant, omega, m->nrow, m->rows, nc, m->cols, m->E, m->Bin, m->Cout);
    memset(m->A, 0, N * N * sizeof *m->A);
    memset(m->b, 0, N * sizeof *m->b);
    for (size_t j = 0; j < n; j++)
        for (size_t i = 0; i < n; i++) m->A[i + j * N] = m->E[i + j * n];
    for (size_t k = 0; k < st->h[h].nf; k++)
        for (size_t i = 0; i < n; i++) m->b[i] += m->Bin[i + (nl0 + k) * n] * st->h[h].amp[k];
    size_t pbase = 0;
    for (size_t k = 0; k < m->nnet; k++) {
        mono_couple(m, k, pbase, omega);
        pbase += m->nets[k].a->nports;
    }
    size_t abase = m->nports, sbase = m->srow;
    for (size_t d = 0; d < m->nact; d++) {
        const rq_rt_active *a = &st->conf[m->conf].act[d];
        if (a->kind != RQ_DEV_HOC && (rc = mono_couple_active(m, d, abase, sbase, omega, err, errlen)) != RQ_OK)
            return rc;
        abase += a->na;
        sbase += a->ns;
    }
    return RQ_OK;
}

/* Every seat's floor x, y and rating-point acceleration at harmonic h from
 * the solution in b. */
static void mono_outputs(const mono *m, size_t h, double omega, rq_eval_out *out)
{
    const rq_rt_study *st = m->st;
    size_t n = m->n, nrow = m->nrow, ndev = st->conf[m->conf].ndev;
    const rq_cplx *b = m->b, *Cout = m->Cout;
    size_t frow = m->nports, pbase = 0;
    for (size_t k = 0; k < ndev; k++) pbase += m->nets[k].a->nports;
    for (size_t s = 0; s < st->nseats; s++) {
        const mono_net *mn = &m->nets[ndev + s];
        const rq_statespace_view *ss = &mn->ss;
        const rq_network *net = mn->a->net;
        const rq_rt_seatnet *sn = rq_seat_net(&st->seat[s], m->occ[s]);
        rq_cplx *acc = out->acc + 3 * (h + s * st->nh);
        for (int a = 0; a < 2; a++) {
            acc[a] = 0;
            if (st->seat[s].floor_out[a] < 0) continue;
            rq_cplx d = 0;
            for (size_t j = 0; j < n; j++) d += Cout[frow + j * nrow] * b[j];
            acc[a] = -omega * omega * d;
            frow++;
        }
        /* rating output: C[r,:] x_d + D[r,:] T z */
        size_t r = (size_t)sn->rate_out;
        rq_cplx yv = 0;
        for (size_t j = 0; j < ss->nx; j++) yv += ss->C[r + j * ss->ldc] * b[mn->off + j];
        for (size_t q = 0; q < ss->nu; q++) {
            if (ss->D[r + q * ss->ldd] == 0) continue;
            size_t port = rq_network_input_port(net, q);
            rq_cplx g = rq_jw_pow(omega, rq_network_input_order(net, q)), up = 0;
            for (size_t j = 0; j < n; j++) up += Cout[pbase + port + j * nrow] * b[j];
            yv += ss->D[r + q * ss->ldd] * g * up;
        }
        acc[2] = yv * rq_jw_pow(omega, 2 - sn->rate_order);
        if (out->floor_z) {
            rq_cplx up = 0;
            for (size_t j = 0; j < n && mn->a->nports == 1; j++) up += Cout[pbase + j * nrow] * b[j];
            out->floor_z[h + s * st->nh] = -omega * omega * up;
        }
        pbase += mn->a->nports;
    }
    /* the stations' rows follow the seats' floor rows */
    for (size_t k = 0; k < rq_study_nsta(st); k++)
        for (int a = 0; a < 3; a++) {
            if (st->station[k].out[a] < 0) continue;
            rq_cplx d = 0;
            for (size_t j = 0; j < n; j++) d += Cout[frow + j * nrow] * b[j];
            if (out->sta) out->sta[(size_t)a + 3 * (h + k * st->nh)] = -omega * omega * d;
            frow++;
        }
}

/* Harmonic optimal control on the monolithic system: z = z0 + Z_A f with
 * Z_A the solutions for unit forces at the HOC actuators (their columns of
 * Bin), the sensors read from their Cout rows; the same least squares as
 * the interface path (hoc_ls). */
static rq_status mono_hoc(mono *m, const rq_zlu *lu, size_t h, double omega, rq_cplx *hoc_f, char *err,
                          size_t errlen)
{
    const rq_rt_config *cf = &m->st->conf[m->conf];
    size_t n = m->n, N = m->N, nA = m->hw.nA, nSn = m->hw.nSn, nrow = m->nrow;
    size_t abase = m->nports, sbase = m->srow, ka = 0, ks = 0;
    for (size_t d = 0; d < cf->nact; d++) {
        const rq_rt_active *a = &cf->act[d];
        if (a->kind == RQ_DEV_HOC) {
            for (size_t k = 0; k < a->na; k++, ka++) {
                rq_cplx *x = m->X + (1 + ka) * N;
                memset(x, 0, N * sizeof *x);
                for (size_t i = 0; i < n; i++) x[i] = m->Bin[i + (abase + k) * n];
                m->hw.beta[ka] = a->effort;
            }
            for (size_t k = 0; k < a->ns; k++, ks++) {
                m->hw.sch[ks] = sbase + k;
                m->hw.sord[ks] = a->sorder[k];
                m->hw.wt[ks] = a->w[k];
            }
        }
        abase += a->na;
        sbase += a->ns;
    }
    if (rq_zlu_solve(lu, nA, m->X + N, N) != RQ_LA_OK) return RQ_ERR_NUMERIC;
    for (size_t j = 0; j < nSn; j++) {
        rq_cplx g = rq_jw_pow(omega, m->hw.sord[j]);
        const rq_cplx *c = m->Cout + m->hw.sch[j];
        rq_cplx a0 = 0;
        for (size_t i = 0; i < n; i++) a0 += c[i * nrow] * m->b[i];
        m->hw.a0[j] = g * a0;
        for (size_t k = 0; k < nA; k++) {
            rq_cplx t = 0;
            for (size_t i = 0; i < n; i++) t += c[i * nrow] * m->X[i + (1 + k) * N];
            m->hw.T[j + k * nSn] = g * t;
        }
    }
    rq_cplx *f = m->hw.a0 + nSn;
    rq_status rc = hoc_ls(&m->hw, m->st, m->conf, h, f, err, errlen);
    if (rc != RQ_OK) return rc;
    for (size_t k = 0; k < nA; k++) {
        for (size_t i = 0; i < N; i++) m->b[i] += m->X[i + (1 + k) * N] * f[k];
        if (hoc_f) hoc_f[k + nA * h] = f[k];
    }
    return RQ_OK;
}

rq_status rq_eval_monolithic(const rq_rt_study *st, size_t conf, const unsigned char *occ, rq_eval_out *out,
                             char *err, size_t errlen)
{
    return rq_eval_monolithic_hoc(st, conf, occ, out, NULL, err, errlen);
}

rq_status rq_eval_monolithic_hoc(const rq_rt_study *st, size_t conf, const unsigned char *occ, rq_eval_out *out,
                                 rq_cplx *hoc_f, char *err, size_t errlen)
{
    mono m;
    rq_zlu lu = {0};
    out->rcond_min = 1;
    out->rcond_h = 0;
    if (st->plant->form == RQ_PLANT_SPARSE) { /* its dense E would be n x n for 10^5 DOFs */
        snprintf(err, errlen, "the monolithic check needs a dense plant; '%s' is sparse (%zu DOFs): use the interface method",
                 st->plant->name, st->plant->n);
        return RQ_ERR_INPUT;
    }
    rq_status rc = mono_init(&m, st, conf, occ);
    for (size_t h = 0; rc == RQ_OK && h < st->nh; h++) {
        double omega = 2 * M_PI * st->h[h].f_hz;
        if ((rc = mono_assemble(&m, h, omega, err, errlen)) != RQ_OK) break;
        rq_la_err le = rq_zlu_factor(&lu, m.N, m.A, m.N);
        if (le == RQ_LA_NOMEM) {
            rc = RQ_ERR_NOMEM;
            break;
        }
        if (lu.rcond < out->rcond_min || h == 0) {
            out->rcond_min = lu.rcond;
            out->rcond_h = h;
        }
        /* the interface path's test (RQ_LA_RCOND_MIN), so that the check
         * does not accept a system the interface path refuses */
        if (le != RQ_LA_OK || !(lu.rcond > RQ_LA_RCOND_MIN) || rq_zlu_solve(&lu, 1, m.b, m.N) != RQ_LA_OK) {
            rq_coupled_singular(err, errlen, "monolithic system", st, conf, h, lu.rcond);
            rc = RQ_ERR_NUMERIC;
            break;
        }
        if (m.hw.nA && (rc = mono_hoc(&m, &lu, h, omega, hoc_f, err, errlen)) != RQ_OK) break;
        rq_zlu_free(&lu);
        mono_outputs(&m, h, omega, out);
    }
    rq_zlu_free(&lu);
    mono_free(&m);
    return rc;
}
