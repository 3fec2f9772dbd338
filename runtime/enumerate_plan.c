/*
 * enumerate_plan.c — the plan of the overall rating: everything about a
 * study that does not change from one seating distribution to the next.
 *
 * The output rows (every interface channel a seat network touches, then the
 * floor sensors, padded to a multiple of 4 for the vectorised updates), the
 * columns (each passenger seat's channels), the blocks D_s = Z_occupied -
 * Z_empty of every passenger seat per harmonic, the ISO 2631-1 factors
 * k |W(f)| / sqrt(2) folded into each seat's rating coefficients (frequencies
 * merged as rq_iso_rate_harmonic merges them), the loads through the plant
 * alone, and Z0 of each configuration (devices, crew seated, passenger
 * seats empty).  Built once per run; read-only while the tasks run.
 */
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "enumerate_internal.h"
#include "interface.h"
#include "mem.h"

void rq_enum_plan_free(plan *p)
{
    if (!p) return;
    rq_free(p->pass);
    rq_free(p->crew);
    rq_free(p->ks);
    rq_free(p->cstart);
    rq_free(p->colP);
    rq_free(p->colrow);
    rq_free(p->rowP);
    if (p->dz)
        for (size_t s = 0; s < p->npass; s++) rq_free(p->dz[s]);
    rq_free(p->dz);
    if (p->rs)
        for (size_t s = 0; s < p->nseats; s++)
            for (int k = 0; k < 2; k++) {
                if (!k) rq_free(p->rs[s].w2);
                rq_free(p->rs[s].z[k].row);
                rq_free(p->rs[s].z[k].cr);
                rq_free(p->rs[s].z[k].ci);
            }
    rq_free(p->rs);
    rq_free(p->wx);
    rq_free(p->wy);
    rq_free(p->gstart);
    rq_free(p->glist);
    rq_free(p->u0);
    rq_free(p->y0);
    rq_free(p->fr);
    if (p->Z0)
        for (size_t c = 0; c < p->st->nconf; c++) rq_free(p->Z0[c]);
    rq_free(p->Z0);
    rq_free(p);
}

static double omega_of(const rq_rt_study *st, size_t h) { return 2 * M_PI * st->h[h].f_hz; }

typedef struct fsort {
    double f;
    size_t h;
} fsort;

static int by_f(const void *a, const void *b)
{
    const fsort *x = a, *y = b;
    if (x->f != y->f) return x->f < y->f ? -1 : 1;
    return x->h < y->h ? -1 : x->h > y->h;
}

/* Harmonic groups as rq_iso_rate_harmonic merges them: ascending frequency,
 * a new group when f exceeds the group's first by more than 1e-12 f.  gf
 * receives each group's frequency (the weighting is taken there). */
static rq_status harmonic_groups(plan *p, double *gf)
{
    const rq_rt_study *st = p->st;
    fsort *v = rq_malloc((p->nh + 1) * sizeof *v);
    p->gstart = rq_malloc((p->nh + 2) * sizeof *p->gstart);
    p->glist = rq_malloc((p->nh + 1) * sizeof *p->glist);
    if (!v || !p->gstart || !p->glist) {
        rq_free(v);
        return RQ_ERR_NOMEM;
    }
    for (size_t h = 0; h < p->nh; h++) v[h] = (fsort){st->h[h].f_hz, h};
    qsort(v, p->nh, sizeof *v, by_f);
    p->ng = 0;
    for (size_t i = 0; i < p->nh; i++) {
        if (p->ng == 0 || v[i].f - gf[p->ng - 1] > 1e-12 * v[i].f) {
            gf[p->ng] = v[i].f;
            p->gstart[p->ng++] = i;
        }
        p->glist[i] = v[i].h;
    }
    p->gstart[p->ng] = p->nh;
    rq_free(v);
    return RQ_OK;
}

/* Rating coefficients of seat s in one state (see zcoef). */
static rq_status seat_coef(plan *p, const rq_rt_seat *seat, int occupied, const size_t *prow, const double *kwz,
                           const size_t *hgroup, char *err, size_t errlen)
{
    const rq_rt_seatnet *sn = rq_seat_net(seat, occupied);
    zcoef *z = &p->rs[seat - p->st->seat].z[occupied];
    size_t np = sn->at.nports, no = rq_network_output_count(sn->at.net);
    if (sn->rate_out < 0 || (size_t)sn->rate_out >= no) {
        snprintf(err, errlen, "seat '%s': its network has no rating output", seat->name);
        return RQ_ERR_INPUT;
    }
    z->n = np;
    z->row = rq_malloc((np + 1) * sizeof *z->row);
    z->cr = rq_malloc((np * p->nh + 1) * sizeof *z->cr);
    z->ci = rq_malloc((np * p->nh + 1) * sizeof *z->ci);
    rq_cplx *xp = rq_calloc(np + 1, sizeof *xp), *y = rq_malloc((no + 1) * sizeof *y);
    rq_status rc = RQ_ERR_NOMEM;
    if (!z->row || !z->cr || !z->ci || !xp || !y) goto done;
    for (size_t k = 0; k < np; k++) z->row[k] = prow[p->ifc->pidx[sn->at.chan[k]]];
    for (size_t h = 0; h < p->nh; h++) {
        double omega = omega_of(p->st, h);
        rq_cplx g = rq_jw_pow(omega, 2 - sn->rate_order) * kwz[hgroup[h]];
        for (size_t k = 0; k < np; k++) {
            memset(xp, 0, np * sizeof *xp);
            xp[k] = 1;
            rc = rq_network_response(sn->at.net, 0.0, omega, (const double *)xp, NULL, (double *)y);
            if (rc != RQ_OK) {
                if (rc == RQ_ERR_NUMERIC)
                    snprintf(err, errlen, "seat '%s': its network has a pole at %.6g Hz", seat->name, p->st->h[h].f_hz);
                goto done;
            }
            rq_cplx c = g * y[sn->rate_out];
            z->cr[h * np + k] = creal(c);
            z->ci[h * np + k] = cimag(c);
        }
    }
    rc = RQ_OK;
done:
    rq_free(xp);
    rq_free(y);
    return rc;
}

/* Z0 += configuration c's active devices (issue 23).  Harmonic optimal
 * control re-optimises its forces for every occupancy, which the updates
 * of the overall rating do not carry: refused by name. */
static rq_status plan_active(plan *p, size_t c, double omega, rq_cplx *Z, char *err, size_t errlen)
{
    const rq_rt_config *cf = &p->st->conf[c];
    for (size_t d = 0; d < cf->nact; d++) {
        const rq_rt_active *a = &cf->act[d];
        if (a->kind == RQ_DEV_HOC) {
            snprintf(err, errlen,
                     "configuration '%s': the overall rating does not take harmonic optimal control (device '%s')",
                     cf->name, a->name);
            return RQ_ERR_NUMERIC;
        }
        rq_cplx *K = rq_malloc_array(a->na * a->ns + 1, sizeof *K);
        if (!K) return RQ_ERR_NOMEM;
        rq_status rc = rq_interface_scatter_active(p->ifc, a, omega, Z, p->nP, K, err, errlen);
        rq_free(K);
        if (rc != RQ_OK) return rc;
    }
    return RQ_OK;
}

/* Z0 of configuration c: its devices, the crew seated, every passenger seat
 * empty (in rq_eval_coupled's order: devices, then seats). */
static rq_status plan_conf(plan *p, size_t c, rq_cplx *zw, char *err, size_t errlen)
{
    const rq_rt_study *st = p->st;
    size_t nP = p->nP;
    p->Z0[c] = rq_calloc(p->nh * nP * nP + 1, sizeof *p->Z0[c]);
    if (!p->Z0[c]) return RQ_ERR_NOMEM;
    for (size_t h = 0; h < p->nh; h++) {
        double omega = omega_of(st, h);
        rq_cplx *Z = p->Z0[c] + h * nP * nP;
        rq_status rc;
        for (size_t d = 0; d < st->conf[c].ndev; d++)
            if ((rc = rq_interface_scatter(p->ifc, &st->conf[c].dev[d], omega, Z, nP, zw, err, errlen)) != RQ_OK) return rc;
        for (size_t s = 0; s < st->nseats; s++)
            if ((rc = rq_interface_scatter(p->ifc, &rq_seat_net(&st->seat[s], st->seat[s].crew)->at, omega, Z, nP,
                                           zw, err, errlen)) != RQ_OK)
                return rc;
        if ((rc = plan_active(p, c, omega, Z, err, errlen)) != RQ_OK) return rc;
    }
    return RQ_OK;
}

/* Slot of P position c among a passenger seat's columns. */
static size_t slot_of(const plan *p, size_t s, size_t c)
{
    for (size_t a = 0; a < p->ks[s]; a++)
        if (p->colP[p->cstart[s] + a] == c) return a;
    return 0; /* not reached: every port channel is a slot */
}

/* plan_new's scratch, freed once the plan is built. */
typedef struct pscr {
    size_t maxp;      /* ports of the largest network */
    size_t *prow;     /* output row of each interface channel, (size_t)-1: none */
    rq_cplx *zw;      /* maxp x maxp: one network's dynamic stiffness */
    double *gf;       /* per harmonic group: its frequency */
    double *kwz;      /* per group: z's k |W| / sqrt(2) */
    size_t *hgroup;   /* group of each harmonic */
    int xrated, yrated;
} pscr;

/* The arrays sized by the study alone; -1 when out of memory. */
static int plan_alloc(plan *p, pscr *w)
{
    const rq_rt_study *st = p->st;
    size_t nP = p->nP, nS = p->nS, nh = p->nh;
    w->maxp = rq_study_max_ports(st, RQ_ALL_CONFS);
    w->prow = rq_malloc((nP + 1) * sizeof *w->prow);
    w->zw = rq_malloc((w->maxp * w->maxp + 1) * sizeof *w->zw);
    w->gf = rq_malloc((nh + 1) * sizeof *w->gf);
    w->kwz = rq_calloc(nh + 1, sizeof *w->kwz);
    w->hgroup = rq_malloc((nh + 1) * sizeof *w->hgroup);
    p->pass = rq_malloc((st->nseats + 1) * sizeof *p->pass);
    p->crew = rq_malloc((st->nseats + 1) * sizeof *p->crew);
    p->rs = rq_calloc(st->nseats + 1, sizeof *p->rs);
    p->wx = rq_calloc(nh + 1, sizeof *p->wx);
    p->wy = rq_calloc(nh + 1, sizeof *p->wy);
    p->u0 = rq_malloc((nh * nP + 1) * sizeof *p->u0);
    p->y0 = rq_malloc((nh * nS + 1) * sizeof *p->y0);
    p->Z0 = rq_calloc(st->nconf + 1, sizeof *p->Z0);
    p->rowP = rq_malloc((nP + 1) * sizeof *p->rowP);
    if (!w->prow || !w->zw || !w->gf || !w->kwz || !w->hgroup || !p->pass || !p->crew || !p->rs || !p->wx ||
        !p->wy || !p->u0 || !p->y0 || !p->Z0 || !p->rowP)
        return -1;
    return 0;
}

/* Crew and passenger seats; the rows: every channel a seat network
 * touches, in seat order, then the sensors. */
static void plan_rows(plan *p, pscr *w)
{
    const rq_rt_study *st = p->st;
    for (size_t s = 0; s < st->nseats; s++) {
        if (st->seat[s].crew) p->crew[p->ncrew++] = s;
        else p->pass[p->npass++] = s;
    }
    for (size_t i = 0; i < p->nP; i++) w->prow[i] = (size_t)-1;
    for (size_t s = 0; s < st->nseats; s++)
        for (int k = 0; k < 2; k++) {
            const rq_rt_attach *a = k ? &st->seat[s].occupied.at : &st->seat[s].empty.at;
            if (!a->net) continue;
            for (size_t q = 0; q < a->nports; q++) {
                size_t c = (size_t)p->ifc->pidx[a->chan[q]];
                if (w->prow[c] != (size_t)-1) continue;
                w->prow[c] = p->nchan;
                p->rowP[p->nchan++] = c;
            }
        }
    p->nrows = (p->nchan + p->nS + 3) & ~(size_t)3;
}

/* The columns: the channels of each passenger seat that has an occupant.
 * RQ_ERR_INPUT for a seat of more than KMAX channels. */
static rq_status plan_columns(plan *p, pscr *w, char *err, size_t errlen)
{
    const rq_rt_study *st = p->st;
    p->ks = rq_calloc(p->npass + 1, sizeof *p->ks);
    p->cstart = rq_calloc(p->npass + 2, sizeof *p->cstart);
    p->colP = rq_malloc((2 * w->maxp * p->npass + 1) * sizeof *p->colP);
    p->dz = rq_calloc(p->npass + 1, sizeof *p->dz);
    if (!p->ks || !p->cstart || !p->colP || !p->dz) return RQ_ERR_NOMEM;
    for (size_t s = 0; s < p->npass; s++) {
        const rq_rt_seat *seat = &st->seat[p->pass[s]];
        p->cstart[s] = p->mcols;
        if (!seat->has_occupant) continue;
        for (int k = 0; k < 2; k++) {
            const rq_rt_attach *a = k ? &seat->occupied.at : &seat->empty.at;
            for (size_t q = 0; q < a->nports; q++) {
                size_t c = (size_t)p->ifc->pidx[a->chan[q]], j = p->cstart[s];
                while (j < p->mcols && p->colP[j] != c) j++;
                if (j == p->mcols) p->colP[p->mcols++] = c;
            }
        }
        p->ks[s] = p->mcols - p->cstart[s];
        if (p->ks[s] > KMAX) {
            snprintf(err, errlen, "seat '%s' attaches to %zu channels; at most %d are supported", seat->name,
                     p->ks[s], KMAX);
            return RQ_ERR_INPUT;
        }
    }
    p->cstart[p->npass] = p->mcols;
    p->colrow = rq_malloc((p->mcols + 1) * sizeof *p->colrow);
    if (!p->colrow) return RQ_ERR_NOMEM;
    for (size_t j = 0; j < p->mcols; j++) p->colrow[j] = w->prow[p->colP[j]];
    return RQ_OK;
}

/* D_s = Z_occupied - Z_empty on each passenger seat's slots, per harmonic. */
static rq_status plan_dz(plan *p, pscr *w, char *err, size_t errlen)
{
    const rq_rt_study *st = p->st;
    size_t nh = p->nh;
    for (size_t s = 0; s < p->npass; s++) {
        size_t k = p->ks[s];
        if (!k) continue;
        const rq_rt_seat *seat = &st->seat[p->pass[s]];
        p->dz[s] = rq_calloc(nh * k * k, sizeof *p->dz[s]);
        if (!p->dz[s]) return RQ_ERR_NOMEM;
        for (size_t h = 0; h < nh; h++) {
            double omega = omega_of(st, h);
            for (int o = 0; o < 2; o++) {
                const rq_rt_attach *a = o ? &seat->occupied.at : &seat->empty.at;
                rq_status rc = rq_interface_dynstiff(a, omega, w->zw, err, errlen);
                if (rc != RQ_OK) return rc;
                size_t np = a->nports;
                for (size_t j = 0; j < np; j++)
                    for (size_t i = 0; i < np; i++) {
                        size_t si = slot_of(p, s, (size_t)p->ifc->pidx[a->chan[i]]);
                        size_t sj = slot_of(p, s, (size_t)p->ifc->pidx[a->chan[j]]);
                        p->dz[s][h * k * k + si + sj * k] += (o ? 1.0 : -1.0) * w->zw[i + j * np];
                    }
            }
        }
    }
    return RQ_OK;
}

/* ISO factors, as rq_rate_seat: an axis counts when the standard gives a
 * weighting and k != 0.  z's per group into w->kwz, x's and y's with
 * -omega^2 into p->wx, p->wy per harmonic. */
static rq_status plan_iso(plan *p, pscr *w)
{
    const rq_rt_study *st = p->st;
    rq_status rc = harmonic_groups(p, w->gf);
    if (rc != RQ_OK) return rc;
    for (size_t g = 0; g < p->ng; g++)
        for (size_t t = p->gstart[g]; t < p->gstart[g + 1]; t++) w->hgroup[p->glist[t]] = g;
    double kax[3] = {0, 0, 0};
    rq_weighting wax[3] = {RQ_W_NONE, RQ_W_NONE, RQ_W_NONE};
    for (int a = 0; a < 3; a++) {
        double k;
        rq_weighting wt;
        if (rq_iso_axis_factor(st->rating.posture, st->rating.location, st->rating.purpose, (rq_axis)a, &wt, &k,
                               NULL) != RQ_OK)
            continue;
        kax[a] = k;
        wax[a] = wt;
    }
    double *kwx = rq_calloc(p->ng + 1, sizeof *kwx), *kwy = rq_calloc(p->ng + 1, sizeof *kwy);
    if (!kwx || !kwy) {
        rq_free(kwx);
        rq_free(kwy);
        return RQ_ERR_NOMEM;
    }
    for (size_t g = 0; g < p->ng; g++) {
        double *dst[3] = {kwx, kwy, w->kwz};
        for (int a = 0; a < 3; a++) {
            if (kax[a] == 0) continue;
            double wr, wi;
            rq_iso_weight(wax[a], 0, w->gf[g], &wr, &wi);
            dst[a][g] = kax[a] * hypot(wr, wi) / M_SQRT2;
        }
    }
    for (size_t h = 0; h < p->nh; h++) {
        double w2 = omega_of(st, h) * omega_of(st, h);
        p->wx[h] = -w2 * kwx[w->hgroup[h]];
        p->wy[h] = -w2 * kwy[w->hgroup[h]];
    }
    w->xrated = kax[0] != 0;
    w->yrated = kax[1] != 0;
    rq_free(kwx);
    rq_free(kwy);
    return RQ_OK;
}

/* Each seat's sensor rows, x and y weights and z coefficients (both
 * states). */
static rq_status plan_seats(plan *p, pscr *w, char *err, size_t errlen)
{
    const rq_rt_study *st = p->st;
    size_t nh = p->nh;
    for (size_t s = 0; s < st->nseats; s++) {
        const rq_rt_seat *seat = &st->seat[s];
        rseat *q = &p->rs[s];
        long o;
        q->sx = w->xrated && (o = seat->floor_out[0]) >= 0 ? (long)p->nchan + p->ifc->sidx[o] : -1;
        q->sy = w->yrated && (o = seat->floor_out[1]) >= 0 ? (long)p->nchan + p->ifc->sidx[o] : -1;
        q->sxr = q->sx >= 0 ? (size_t)q->sx : 0;
        q->syr = q->sy >= 0 ? (size_t)q->sy : 0;
        if (!(q->w2 = rq_calloc(2 * nh + 1, sizeof *q->w2))) return RQ_ERR_NOMEM;
        for (size_t h = 0; h < nh; h++) {
            q->w2[2 * h] = q->sx >= 0 ? p->wx[h] * p->wx[h] : 0.0;
            q->w2[2 * h + 1] = q->sy >= 0 ? p->wy[h] * p->wy[h] : 0.0;
        }
        for (int k = 0; k < 2; k++) {
            rq_status rc = seat_coef(p, seat, k, w->prow, w->kwz, w->hgroup, err, errlen);
            if (rc != RQ_OK) return rc;
        }
    }
    return RQ_OK;
}

/* The leaf's rating in straight-line form when it applies: one harmonic,
 * one rating channel per seat. */
static rq_status plan_fast(plan *p)
{
    size_t ns = p->st->nseats;
    p->fast = p->nh == 1;
    for (size_t s = 0; s < ns; s++)
        if (p->rs[s].z[1].n != 1) p->fast = 0;
    if (!p->fast) return RQ_OK;
    if (!(p->fr = rq_malloc(ns * sizeof *p->fr))) return RQ_ERR_NOMEM;
    for (size_t s = 0; s < ns; s++) {
        const rseat *q = &p->rs[s];
        p->fr[s] = (frate){q->z[1].row[0], q->sxr, q->syr, q->z[1].cr[0], q->z[1].ci[0], q->w2[0], q->w2[1]};
    }
    return RQ_OK;
}

/* Everything but Z0, in the order the numbers depend on one another. */
static rq_status plan_build(plan *p, pscr *w, char *err, size_t errlen)
{
    rq_status rc;
    if (plan_alloc(p, w) != 0) return RQ_ERR_NOMEM;
    plan_rows(p, w);
    if ((rc = plan_columns(p, w, err, errlen)) != RQ_OK) return rc;
    if ((rc = plan_dz(p, w, err, errlen)) != RQ_OK) return rc;
    if ((rc = plan_iso(p, w)) != RQ_OK) return rc;
    if ((rc = plan_seats(p, w, err, errlen)) != RQ_OK) return rc;
    if ((rc = plan_fast(p)) != RQ_OK) return rc;
    /* loads through the plant alone */
    for (size_t h = 0; h < p->nh; h++) rq_interface_loads(p->ifc, h, p->u0 + h * p->nP, p->y0 + h * p->nS);
    return RQ_OK;
}

rq_status rq_enum_plan_new(const rq_rt_study *st, const rq_interface *ifc, const unsigned char *want, plan **out,
                           char *err, size_t errlen)
{
    *out = NULL;
    plan *p = rq_calloc(1, sizeof *p);
    if (!p) return RQ_ERR_NOMEM;
    p->st = st;
    p->ifc = ifc;
    p->nP = ifc->nP;
    p->nS = ifc->nS;
    p->nL = ifc->nL;
    p->nh = st->nh;
    p->nseats = st->nseats;
    pscr w = {0};
    rq_status rc = plan_build(p, &w, err, errlen);
    for (size_t c = 0; c < st->nconf && rc == RQ_OK; c++)
        if (want[c]) rc = plan_conf(p, c, w.zw, err, errlen);
    rq_free(w.prow);
    rq_free(w.zw);
    rq_free(w.gf);
    rq_free(w.kwz);
    rq_free(w.hgroup);
    if (rc != RQ_OK) {
        rq_enum_plan_free(p);
        return rc;
    }
    *out = p;
    return RQ_OK;
}
