/*
 * enumerate.c — the overall cabin rating over every seating distribution
 * (paper §2.4.2 and §4.2, Eq. 14–16; DESIGN §4; docs/overall.md).
 *
 * The coupled system of a distribution is the interface system of
 * runtime/couple.c: (I + H_PP Z_PP) u = H_PL f, y_S = H_SL f - H_SP Z_PP u,
 * with Z_PP the devices, the crew seats with their occupants, and every
 * passenger seat empty (its seat network) or occupied (seat + occupant).
 * Seating passenger s changes Z_PP by D_s = Z_occ - Z_empty in the block of
 * its floor channels only (k_s of them, 1 for a vertical seat).
 *
 * State.  For a distribution, X holds the coupled receptance from a unit
 * force at each passenger seat's channels (columns) to every output row (the
 * channels of every seat network, where the rating-point z follows, then the
 * floor sensors, where x and y are measured), r the response to the rotor
 * loads at the same rows.  Seating (sign +1) or vacating (-1) seat s is the
 * structural-modification form of the Sherman–Morrison–Woodbury identity
 * (Woodbury 1950; Sherman & Morrison 1950):
 *     G   = (I + sign D_s P_ss)^-1 sign D_s          (k_s x k_s)
 *     X' = X - X[:, s] G X[s, :],   r' = r - X[:, s] G r[s],
 * P_ss = X[s, s], so one occupant costs O(rows x columns) instead of a new
 * factorisation of I + H Z, and it is exact: the occupant's feedback on the
 * whole cabin is kept.
 *
 * Exhaustive enumeration visits the 2^N_s distributions as the depth-first
 * walk of the binary tree "seat 0, seat 1, ... empty or occupied", children
 * ordered so that the leaves come in binary-reflected Gray-code order
 * (consecutive distributions differ by one occupant).  A node at depth d
 * keeps only the columns of the undecided seats d..N_s-1; its "empty" child
 * is a view of the same memory, its "occupied" child one update of the
 * remaining columns, so a leaf costs about 2 x rows complex multiply-adds on
 * average (sum_j j 2^-j = 2) plus its rating.  Every block of
 * 2^refactor_depth leaves starts from a fresh solve (refactorisation), so a
 * leaf is at most refactor_depth updates away from a factored system; the
 * all-occupied leaf of each task is re-solved from scratch and the relative
 * difference kept as the measured drift.  An update whose capacitance
 * matrix I + D P_ss loses more than six digits to cancellation is replaced
 * by a fresh solve.
 *
 * Parallel: the tree is cut at a depth fixed by N_s alone (not by the thread
 * count) into tasks; each task's statistics are kept apart and reduced in
 * task order (Chan et al. 1979 for the variance), so results are bitwise
 * independent of the number of threads.
 *
 * Search (cabins too large to enumerate): per n_p, local searches from
 * seeded random distributions, each a steepest descent over the swap
 * neighbourhood (move one passenger to an empty seat: two updates, evaluated
 * without committing), refactorised every 16 moves; mean and spread from
 * seeded uniform random distributions.  It does not prove optimality: the
 * results say exhaustive = false.
 *
 * Rating (ISO 2631-1, as rq_rate_seat through rq_iso_rate_harmonic): per
 * axis a_w^2 = 1/2 sum_f |W(f) A(f)|^2 with equal frequencies merged, a_v^2
 * = sum_axes k^2 a_w^2; the k |W| / sqrt(2) factors are folded into the
 * output rows once, so a distribution's rating is a few dot products.
 */
#include <math.h>
#include <pthread.h>
#include <stdatomic.h>
#include <stdint.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <time.h>
#include <unistd.h>

#include "enumerate.h"
#include "interface.h"
#include "la_hess.h"
#include "mem.h"
#include "pool.h"
#include "study.h"

#define EXHAUSTIVE_LIMIT 40     /* passenger seats: 2^40 distributions */
#define TASK_DEPTH_MAX 10       /* at most 1024 tasks per configuration */
#define CANCEL_LIMIT 1e-6       /* |pivot| / scale of I + D P below this: fresh solve */
#define SEARCH_REFACTOR 16      /* committed moves between fresh solves */
#define KMAX 64                 /* channels of one seat */

static double now_s(void)
{
    struct timespec t;
    clock_gettime(CLOCK_MONOTONIC, &t);
    return (double)t.tv_sec + 1e-9 * (double)t.tv_nsec;
}

/* ---- the plan: everything fixed for a study ----------------------------------- */

/* z at a seat's rating point for one state: sum_k c[h n + k] r_h[row[k]],
 * with the ISO factor k |W(f)| / sqrt(2) folded into c. */
typedef struct zcoef {
    size_t n;
    size_t *row;
    double *cr, *ci;
} zcoef;

typedef struct rseat {
    zcoef z[2];      /* empty, occupied */
    long sx, sy;     /* sensor rows for x and y (weights wx, wy), -1: not rated */
    size_t sxr, syr; /* the same rows, 0 when not rated */
    double *w2;      /* per harmonic: wx^2, wy^2 (0 when not rated) */
} rseat;

typedef struct plan {
    const rq_rt_study *st;
    const rq_interface *ifc;
    size_t nP, nS, nL, nh;
    size_t nseats, npass, ncrew;
    size_t *pass;     /* study seat of each passenger seat */
    size_t *crew;     /* study seat of each crew seat */
    size_t *ks, *cstart;
    size_t mcols;
    size_t *colP, *colrow;
    size_t nchan, nrows; /* nrows: channels + sensors, padded to a multiple of 4 */
    size_t *rowP;     /* P position of each channel row */
    rq_cplx **dz;     /* per passenger seat: nh blocks of ks x ks */
    rseat *rs;        /* per study seat */
    double *wx, *wy;  /* per harmonic: -omega^2 k |W| / sqrt(2) */
    size_t ng;
    size_t *gstart, *glist;
    rq_cplx *u0, *y0; /* per harmonic: H_PL f (nP), H_SL f (nS) */
    rq_cplx **Z0;     /* per study configuration: nh blocks nP x nP, or NULL */
    int fast;         /* one harmonic, one rating channel per seat: fr[] */
    struct frate {
        size_t z, x, y;
        double cr, ci, wx2, wy2;
    } *fr;            /* per study seat, occupied state */
} plan;

static void plan_free(plan *p)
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

/* Z0 of configuration c: its devices, the crew seated, every passenger seat
 * empty (in rq_eval_coupled's order: devices, then seats). */
static rq_status plan_conf(plan *p, size_t c, rq_cplx *work, char *err, size_t errlen)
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
            if ((rc = rq_interface_scatter(p->ifc, &st->conf[c].dev[d], omega, Z, nP, work, err, errlen)) != RQ_OK) return rc;
        for (size_t s = 0; s < st->nseats; s++)
            if ((rc = rq_interface_scatter(p->ifc, &rq_seat_net(&st->seat[s], st->seat[s].crew)->at, omega, Z, nP,
                                           work, err, errlen)) != RQ_OK)
                return rc;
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

static rq_status plan_new(const rq_rt_study *st, const rq_interface *ifc, const unsigned char *want, plan **out,
                          char *err, size_t errlen)
{
    rq_status rc = RQ_ERR_NOMEM;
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
    size_t nP = p->nP, nS = p->nS, nh = p->nh;
    size_t maxp = 1;
    for (size_t c = 0; c < st->nconf; c++)
        for (size_t d = 0; d < st->conf[c].ndev; d++)
            if (st->conf[c].dev[d].nports > maxp) maxp = st->conf[c].dev[d].nports;
    for (size_t s = 0; s < st->nseats; s++) {
        if (st->seat[s].empty.at.nports > maxp) maxp = st->seat[s].empty.at.nports;
        if (st->seat[s].occupied.at.nports > maxp) maxp = st->seat[s].occupied.at.nports;
    }
    size_t *prow = rq_malloc((nP + 1) * sizeof *prow);
    rq_cplx *work = rq_malloc((maxp * maxp + 1) * sizeof *work);
    double *gf = rq_malloc((nh + 1) * sizeof *gf), *kwz = rq_calloc(nh + 1, sizeof *kwz);
    size_t *hgroup = rq_malloc((nh + 1) * sizeof *hgroup);
    p->pass = rq_malloc((st->nseats + 1) * sizeof *p->pass);
    p->crew = rq_malloc((st->nseats + 1) * sizeof *p->crew);
    p->rs = rq_calloc(st->nseats + 1, sizeof *p->rs);
    p->wx = rq_calloc(nh + 1, sizeof *p->wx);
    p->wy = rq_calloc(nh + 1, sizeof *p->wy);
    p->u0 = rq_malloc((nh * nP + 1) * sizeof *p->u0);
    p->y0 = rq_malloc((nh * nS + 1) * sizeof *p->y0);
    p->Z0 = rq_calloc(st->nconf + 1, sizeof *p->Z0);
    if (!prow || !work || !gf || !kwz || !hgroup || !p->pass || !p->crew || !p->rs || !p->wx || !p->wy || !p->u0 ||
        !p->y0 || !p->Z0)
        goto fail;
    for (size_t s = 0; s < st->nseats; s++) {
        if (st->seat[s].crew) p->crew[p->ncrew++] = s;
        else p->pass[p->npass++] = s;
    }
    /* rows: every channel a seat network touches, in seat order, then the
     * sensors */
    for (size_t i = 0; i < nP; i++) prow[i] = (size_t)-1;
    p->rowP = rq_malloc((nP + 1) * sizeof *p->rowP);
    if (!p->rowP) goto fail;
    for (size_t s = 0; s < st->nseats; s++)
        for (int k = 0; k < 2; k++) {
            const rq_rt_attach *a = k ? &st->seat[s].occupied.at : &st->seat[s].empty.at;
            if (!a->net) continue;
            for (size_t q = 0; q < a->nports; q++) {
                size_t c = (size_t)ifc->pidx[a->chan[q]];
                if (prow[c] != (size_t)-1) continue;
                prow[c] = p->nchan;
                p->rowP[p->nchan++] = c;
            }
        }
    p->nrows = (p->nchan + nS + 3) & ~(size_t)3;
    /* columns: the channels of each passenger seat that has an occupant */
    p->ks = rq_calloc(p->npass + 1, sizeof *p->ks);
    p->cstart = rq_calloc(p->npass + 2, sizeof *p->cstart);
    p->colP = rq_malloc((2 * maxp * p->npass + 1) * sizeof *p->colP);
    p->dz = rq_calloc(p->npass + 1, sizeof *p->dz);
    if (!p->ks || !p->cstart || !p->colP || !p->dz) goto fail;
    for (size_t s = 0; s < p->npass; s++) {
        const rq_rt_seat *seat = &st->seat[p->pass[s]];
        p->cstart[s] = p->mcols;
        if (!seat->has_occupant) continue;
        for (int k = 0; k < 2; k++) {
            const rq_rt_attach *a = k ? &seat->occupied.at : &seat->empty.at;
            for (size_t q = 0; q < a->nports; q++) {
                size_t c = (size_t)ifc->pidx[a->chan[q]], j = p->cstart[s];
                while (j < p->mcols && p->colP[j] != c) j++;
                if (j == p->mcols) p->colP[p->mcols++] = c;
            }
        }
        p->ks[s] = p->mcols - p->cstart[s];
        if (p->ks[s] > KMAX) {
            snprintf(err, errlen, "seat '%s' attaches to %zu channels; at most %d are supported", seat->name,
                     p->ks[s], KMAX);
            rc = RQ_ERR_INPUT;
            goto fail_rc;
        }
    }
    p->cstart[p->npass] = p->mcols;
    p->colrow = rq_malloc((p->mcols + 1) * sizeof *p->colrow);
    if (!p->colrow) goto fail;
    for (size_t j = 0; j < p->mcols; j++) p->colrow[j] = prow[p->colP[j]];
    /* D_s = Z_occupied - Z_empty on the seat's slots */
    for (size_t s = 0; s < p->npass; s++) {
        size_t k = p->ks[s];
        if (!k) continue;
        const rq_rt_seat *seat = &st->seat[p->pass[s]];
        p->dz[s] = rq_calloc(nh * k * k, sizeof *p->dz[s]);
        if (!p->dz[s]) goto fail;
        for (size_t h = 0; h < nh; h++) {
            double omega = omega_of(st, h);
            for (int o = 0; o < 2; o++) {
                const rq_rt_attach *a = o ? &seat->occupied.at : &seat->empty.at;
                if ((rc = rq_interface_dynstiff(a, omega, work, err, errlen)) != RQ_OK) goto fail_rc;
                size_t np = a->nports;
                for (size_t j = 0; j < np; j++)
                    for (size_t i = 0; i < np; i++) {
                        size_t si = slot_of(p, s, (size_t)ifc->pidx[a->chan[i]]);
                        size_t sj = slot_of(p, s, (size_t)ifc->pidx[a->chan[j]]);
                        p->dz[s][h * k * k + si + sj * k] += (o ? 1.0 : -1.0) * work[i + j * np];
                    }
            }
        }
    }
    /* ISO factors, as rq_rate_seat: an axis counts when the standard gives a
     * weighting and k != 0 */
    if ((rc = harmonic_groups(p, gf)) != RQ_OK) goto fail_rc;
    for (size_t g = 0; g < p->ng; g++)
        for (size_t t = p->gstart[g]; t < p->gstart[g + 1]; t++) hgroup[p->glist[t]] = g;
    double kax[3] = {0, 0, 0};
    rq_weighting wax[3] = {RQ_W_NONE, RQ_W_NONE, RQ_W_NONE};
    for (int a = 0; a < 3; a++) {
        double k;
        rq_weighting w;
        if (rq_iso_axis_factor(st->rating.posture, st->rating.location, st->rating.purpose, (rq_axis)a, &w, &k,
                               NULL) != RQ_OK)
            continue;
        kax[a] = k;
        wax[a] = w;
    }
    double *kwx = rq_calloc(p->ng + 1, sizeof *kwx), *kwy = rq_calloc(p->ng + 1, sizeof *kwy);
    if (!kwx || !kwy) {
        rq_free(kwx);
        rq_free(kwy);
        goto fail;
    }
    for (size_t g = 0; g < p->ng; g++) {
        double *dst[3] = {kwx, kwy, kwz};
        for (int a = 0; a < 3; a++) {
            if (kax[a] == 0) continue;
            double wr, wi;
            rq_iso_weight(wax[a], 0, gf[g], &wr, &wi);
            dst[a][g] = kax[a] * hypot(wr, wi) / M_SQRT2;
        }
    }
    for (size_t h = 0; h < nh; h++) {
        double w2 = omega_of(st, h) * omega_of(st, h);
        p->wx[h] = -w2 * kwx[hgroup[h]];
        p->wy[h] = -w2 * kwy[hgroup[h]];
    }
    int xrated = kax[0] != 0, yrated = kax[1] != 0;
    rq_free(kwx);
    rq_free(kwy);
    for (size_t s = 0; s < st->nseats; s++) {
        const rq_rt_seat *seat = &st->seat[s];
        rseat *q = &p->rs[s];
        long o;
        q->sx = xrated && (o = seat->floor_out[0]) >= 0 ? (long)p->nchan + ifc->sidx[o] : -1;
        q->sy = yrated && (o = seat->floor_out[1]) >= 0 ? (long)p->nchan + ifc->sidx[o] : -1;
        q->sxr = q->sx >= 0 ? (size_t)q->sx : 0;
        q->syr = q->sy >= 0 ? (size_t)q->sy : 0;
        if (!(q->w2 = rq_calloc(2 * nh + 1, sizeof *q->w2))) goto fail;
        for (size_t h = 0; h < nh; h++) {
            q->w2[2 * h] = q->sx >= 0 ? p->wx[h] * p->wx[h] : 0.0;
            q->w2[2 * h + 1] = q->sy >= 0 ? p->wy[h] * p->wy[h] : 0.0;
        }
        for (int k = 0; k < 2; k++)
            if ((rc = seat_coef(p, seat, k, prow, kwz, hgroup, err, errlen)) != RQ_OK) goto fail_rc;
    }
    /* the leaf's rating in straight-line form when it applies */
    p->fast = nh == 1;
    for (size_t s = 0; s < st->nseats; s++)
        if (p->rs[s].z[1].n != 1) p->fast = 0;
    if (p->fast) {
        if (!(p->fr = rq_malloc(st->nseats * sizeof *p->fr))) goto fail;
        for (size_t s = 0; s < st->nseats; s++) {
            const rseat *q = &p->rs[s];
            p->fr[s] = (struct frate){q->z[1].row[0], q->sxr, q->syr, q->z[1].cr[0], q->z[1].ci[0], q->w2[0], q->w2[1]};
        }
    }
    /* loads through the plant alone */
    for (size_t h = 0; h < nh; h++) rq_interface_loads(ifc, h, p->u0 + h * nP, p->y0 + h * nS);
    for (size_t c = 0; c < st->nconf; c++)
        if (want[c] && (rc = plan_conf(p, c, work, err, errlen)) != RQ_OK) goto fail_rc;
    rq_free(prow);
    rq_free(work);
    rq_free(gf);
    rq_free(kwz);
    rq_free(hgroup);
    *out = p;
    return RQ_OK;
fail:
    rc = RQ_ERR_NOMEM;
fail_rc:
    rq_free(prow);
    rq_free(work);
    rq_free(gf);
    rq_free(kwz);
    rq_free(hgroup);
    plan_free(p);
    return rc;
}

/* ---- states ------------------------------------------------------------------- */

/* X column j (>= col0) of harmonic h at xr + h xs + (j - col0) nrows; r of
 * harmonic h at rr + h nrows.  A state either owns its memory (sbuf) or is
 * a view of a parent's with fewer columns. */
typedef struct state {
    double *xr, *xi;
    size_t xs, col0;
    double *rr, *ri;
} state;

typedef struct sbuf {
    double *mem;
    state s;
} sbuf;

static int sbuf_init(const plan *p, size_t col0, sbuf *b)
{
    size_t nc = p->mcols - col0, nr = p->nrows, nh = p->nh;
    b->mem = rq_malloc((2 * nh * nr * (nc + 1) + 1) * sizeof *b->mem);
    if (!b->mem) return -1;
    b->s.xs = nr * nc;
    b->s.col0 = col0;
    b->s.xr = b->mem;
    b->s.xi = b->mem + nh * nr * nc;
    b->s.rr = b->mem + 2 * nh * nr * nc;
    b->s.ri = b->s.rr + nh * nr;
    return 0;
}

static double *col_r(const plan *p, const state *s, size_t h, size_t j)
{
    return s->xr + h * s->xs + (j - s->col0) * p->nrows;
}
static double *col_i(const plan *p, const state *s, size_t h, size_t j)
{
    return s->xi + h * s->xs + (j - s->col0) * p->nrows;
}

/* Per-thread workspace for fresh solves and updates. */
typedef struct work {
    rq_cplx *Z, *S, *Y, *ZY, *T;
    rq_cplx *g;       /* k x (columns + 1) */
    double *tmp;      /* 2 k */
    unsigned long long fresh, fallbacks;
} work;

static void work_free(work *w)
{
    if (!w) return;
    rq_free(w->Z);
    rq_free(w->S);
    rq_free(w->Y);
    rq_free(w->ZY);
    rq_free(w->T);
    rq_free(w->g);
    rq_free(w->tmp);
    memset(w, 0, sizeof *w);
}

static size_t kmax_of(const plan *p)
{
    size_t k = 1;
    for (size_t s = 0; s < p->npass; s++)
        if (p->ks[s] > k) k = p->ks[s];
    return k;
}

static int work_init(const plan *p, work *w)
{
    size_t nP = p->nP, nc = p->mcols + 1, k = kmax_of(p);
    memset(w, 0, sizeof *w);
    w->Z = rq_malloc((nP * nP + 1) * sizeof *w->Z);
    w->S = rq_malloc((nP * nP + 1) * sizeof *w->S);
    w->Y = rq_malloc((nP * nc + 1) * sizeof *w->Y);
    w->ZY = rq_malloc((nP * nc + 1) * sizeof *w->ZY);
    w->T = rq_malloc((p->nS * nc + 1) * sizeof *w->T);
    w->g = rq_malloc((k * (k + nc) + 2 * k * k + 1) * sizeof *w->g);
    w->tmp = rq_malloc((4 * k + 1) * sizeof *w->tmp);
    if (!w->Z || !w->S || !w->Y || !w->ZY || !w->T || !w->g || !w->tmp) {
        work_free(w);
        return -1;
    }
    return 0;
}

static void seat_list(const plan *p, const unsigned char *occ, char *buf, size_t n)
{
    size_t off = 0;
    buf[0] = '\0';
    for (size_t s = 0; s < p->npass && off + 1 < n; s++)
        if (occ[s]) {
            int w = snprintf(buf + off, n - off, "%s%s", off ? "," : "", p->st->seat[p->pass[s]].name);
            if (w < 0) break;
            off += (size_t)w;
        }
    if (!off) snprintf(buf, n, "(none)");
}

/* Name the seated passengers after the message of a refused interface
 * system (the same text as one snprintf of the whole, truncation too). */
static void with_passengers(const plan *p, const unsigned char *occ, char *err, size_t errlen)
{
    char seats[256];
    if (!errlen) return;
    seat_list(p, occ, seats, sizeof seats);
    size_t n = strlen(err);
    snprintf(err + n, errlen - n, " with passengers in %s", seats);
}

/* The state of occupancy occ (per passenger seat) from scratch, columns
 * col0 … mcols-1: Z_PP assembled, I + H_PP Z_PP factored (zgetrf), then
 * u for the loads and for unit forces at the columns' channels. */
static rq_status fresh(const plan *p, size_t conf, const unsigned char *occ, size_t col0, work *w, const state *out,
                       char *err, size_t errlen)
{
    size_t nP = p->nP, nS = p->nS, nr = nP + nS, nc = p->mcols - col0 + 1, NR = p->nrows;
    w->fresh++;
    for (size_t h = 0; h < p->nh; h++) {
        const rq_cplx *G = p->ifc->G + h * nr * (nP + p->nL);
        memcpy(w->Z, p->Z0[conf] + h * nP * nP, nP * nP * sizeof *w->Z);
        for (size_t s = 0; s < p->npass; s++) {
            size_t k = p->ks[s], c0 = p->cstart[s];
            if (!occ[s] || !k) continue;
            const rq_cplx *D = p->dz[s] + h * k * k;
            for (size_t b = 0; b < k; b++)
                for (size_t a = 0; a < k; a++) w->Z[p->colP[c0 + a] + p->colP[c0 + b] * nP] += D[a + b * k];
        }
        rq_zlu lu;
        rq_status rc = rq_interface_factor(p->st, p->ifc, conf, h, w->Z, w->S, &lu, err, errlen);
        if (rc != RQ_OK) {
            rq_zlu_free(&lu);
            if (rc == RQ_ERR_NUMERIC) with_passengers(p, occ, err, errlen);
            return rc;
        }
        for (size_t j = 0; j + 1 < nc; j++) memcpy(w->Y + j * nP, G + p->colP[col0 + j] * nr, nP * sizeof *w->Y);
        memcpy(w->Y + (nc - 1) * nP, p->u0 + h * nP, nP * sizeof *w->Y);
        rq_la_err le = rq_zlu_solve(&lu, nc, w->Y, nP);
        rq_zlu_free(&lu);
        if (le != RQ_LA_OK) return le == RQ_LA_NOMEM ? RQ_ERR_NOMEM : RQ_ERR_NUMERIC;
        /* sensors: y_S = H_SL f + H_SP (g - Z u) */
        rq_la_zgemm('N', 'N', nP, nc, nP, 1.0, w->Z, nP, w->Y, nP, 0.0, w->ZY, nP);
        if (nS) rq_la_zgemm('N', 'N', nS, nc, nP, 1.0, G + nP, nr, w->ZY, nP, 0.0, w->T, nS);
        for (size_t j = 0; j < nc; j++) {
            double *xr, *xi;
            if (j + 1 < nc) {
                xr = col_r(p, out, h, col0 + j);
                xi = col_i(p, out, h, col0 + j);
            } else {
                xr = out->rr + h * NR;
                xi = out->ri + h * NR;
            }
            const rq_cplx *y = w->Y + j * nP;
            for (size_t i = 0; i < p->nchan; i++) {
                xr[i] = creal(y[p->rowP[i]]);
                xi[i] = cimag(y[p->rowP[i]]);
            }
            for (size_t q = 0; q < nS; q++) {
                rq_cplx v = (j + 1 < nc ? G[nP + q + p->colP[col0 + j] * nr] : p->y0[h * nS + q]) - w->T[q + j * nS];
                xr[p->nchan + q] = creal(v);
                xi[p->nchan + q] = cimag(v);
            }
            for (size_t i = p->nchan + nS; i < NR; i++) xr[i] = xi[i] = 0.0;
        }
    }
    return RQ_OK;
}

/* G = (I + sign D P)^-1 sign D for seat s at harmonic h, P = X[rows, cols]
 * of the seat (k x k, from the columns pr/pi with row stride 1 and column
 * stride ld).  Gaussian elimination with partial pivoting; -1 when a pivot
 * is below CANCEL_LIMIT of the matrix's scale (cancellation). */
static int gamma_of(const plan *p, size_t s, int sign, size_t h, const double *const *pr, const double *const *pi,
                    rq_cplx *Gm, rq_cplx *M)
{
    size_t k = p->ks[s], c0 = p->cstart[s];
    const rq_cplx *D = p->dz[s] + h * k * k;
    if (k == 1) {
        /* the common vertical seat: scalars, no hypot */
        size_t row = p->colrow[c0];
        double dr = sign * creal(D[0]), di = sign * cimag(D[0]), pr0 = pr[0][row], pi0 = pi[0][row];
        double er = dr * pr0 - di * pi0, ei = dr * pi0 + di * pr0; /* sign D P */
        double mr = 1.0 + er, mi = ei, m2 = mr * mr + mi * mi, e2 = er * er + ei * ei;
        double sc2 = e2 > 1.0 ? e2 : 1.0;
        if (!(m2 > CANCEL_LIMIT * CANCEL_LIMIT * sc2)) return -1;
        Gm[0] = CMPLX((dr * mr + di * mi) / m2, (di * mr - dr * mi) / m2);
        (void)M;
        return 0;
    }
    double sc = 1.0;
    for (size_t b = 0; b < k; b++)
        for (size_t a = 0; a < k; a++) {
            rq_cplx acc = 0;
            for (size_t e = 0; e < k; e++) {
                size_t row = p->colrow[c0 + e];
                acc += D[a + e * k] * CMPLX(pr[b][row], pi[b][row]);
            }
            acc *= sign;
            sc = fmax(sc, cabs(acc));
            M[a + b * k] = (a == b ? 1.0 : 0.0) + acc;
            Gm[a + b * k] = sign * D[a + b * k];
        }
    for (size_t c = 0; c < k; c++) {
        size_t piv = c;
        for (size_t i = c + 1; i < k; i++)
            if (cabs(M[i + c * k]) > cabs(M[piv + c * k])) piv = i;
        if (!(cabs(M[piv + c * k]) > CANCEL_LIMIT * sc)) return -1;
        if (piv != c)
            for (size_t j = 0; j < k; j++) {
                rq_cplx t = M[c + j * k];
                M[c + j * k] = M[piv + j * k];
                M[piv + j * k] = t;
                t = Gm[c + j * k];
                Gm[c + j * k] = Gm[piv + j * k];
                Gm[piv + j * k] = t;
            }
        for (size_t i = c + 1; i < k; i++) {
            rq_cplx l = M[i + c * k] / M[c + c * k];
            for (size_t j = c; j < k; j++) M[i + j * k] -= l * M[c + j * k];
            for (size_t j = 0; j < k; j++) Gm[i + j * k] -= l * Gm[c + j * k];
        }
    }
    for (size_t c = k; c-- > 0;)
        for (size_t j = 0; j < k; j++) {
            rq_cplx acc = Gm[c + j * k];
            for (size_t e = c + 1; e < k; e++) acc -= M[c + e * k] * Gm[e + j * k];
            Gm[c + j * k] = acc / M[c + c * k];
        }
    return 0;
}

/* out = in - x c over n rows (n a multiple of 4), out not overlapping in
 * or x: the hot loop of the enumeration, unrolled so that the compiler's
 * basic-block vectoriser pairs the lanes. */
static void axpy1(size_t n, const double *restrict xr, const double *restrict xi, double cr, double ci,
                  const double *restrict inr, const double *restrict ini, double *restrict outr,
                  double *restrict outi)
{
    for (size_t i = 0; i < n; i += 4) {
        double a0 = xr[i], a1 = xr[i + 1], a2 = xr[i + 2], a3 = xr[i + 3];
        double b0 = xi[i], b1 = xi[i + 1], b2 = xi[i + 2], b3 = xi[i + 3];
        outr[i] = inr[i] - (a0 * cr - b0 * ci);
        outr[i + 1] = inr[i + 1] - (a1 * cr - b1 * ci);
        outr[i + 2] = inr[i + 2] - (a2 * cr - b2 * ci);
        outr[i + 3] = inr[i + 3] - (a3 * cr - b3 * ci);
        outi[i] = ini[i] - (a0 * ci + b0 * cr);
        outi[i + 1] = ini[i + 1] - (a1 * ci + b1 * cr);
        outi[i + 2] = ini[i + 2] - (a2 * ci + b2 * cr);
        outi[i + 3] = ini[i + 3] - (a3 * ci + b3 * cr);
    }
}

/* out = in - sum_a x_a coef_a over n rows; out may be in (element by
 * element), never one of the x_a. */
static void axpy_k(size_t n, size_t k, const double *const *xr, const double *const *xi, const rq_cplx *coef,
                   const double *inr, const double *ini, double *outr, double *outi, int distinct)
{
    if (k == 1) {
        if (distinct) {
            axpy1(n, xr[0], xi[0], creal(coef[0]), cimag(coef[0]), inr, ini, outr, outi);
            return;
        }
        const double *ar = xr[0], *ai = xi[0];
        double cr = creal(coef[0]), ci = cimag(coef[0]);
        for (size_t i = 0; i < n; i++) {
            double vr = ar[i], vi = ai[i], pr = inr[i], pi = ini[i];
            outr[i] = pr - (vr * cr - vi * ci);
            outi[i] = pi - (vr * ci + vi * cr);
        }
        return;
    }
    for (size_t i = 0; i < n; i++) {
        double sr = inr[i], si = ini[i];
        for (size_t a = 0; a < k; a++) {
            double vr = xr[a][i], vi = xi[a][i], cr = creal(coef[a]), ci = cimag(coef[a]);
            sr -= vr * cr - vi * ci;
            si -= vr * ci + vi * cr;
        }
        outr[i] = sr;
        outi[i] = si;
    }
}

/* Seat (sign +1) or vacate (-1) passenger seat s: out gets columns
 * [keep0, mcols) and r.  out may be in (in place, keep0 <= cstart[s]: the
 * seat's own columns then become X[:, s] (I - G P_ss)); otherwise out must
 * not overlap in and keep0 >= cstart[s + 1].  Returns -1 (nothing written
 * when out != in) when the capacitance matrix is too ill-conditioned. */
static int update(const plan *p, const state *in, size_t s, int sign, size_t keep0, const state *out, work *w)
{
    size_t k = p->ks[s], c0 = p->cstart[s], nr = p->nrows;
    const double *Xr[KMAX], *Xi[KMAX];
    rq_cplx *Gm = w->g, *M = w->g + k * k, *coef = w->g + 2 * k * k;
    for (size_t h = 0; h < p->nh; h++) {
        for (size_t a = 0; a < k; a++) {
            Xr[a] = col_r(p, in, h, c0 + a);
            Xi[a] = col_i(p, in, h, c0 + a);
        }
        if (gamma_of(p, s, sign, h, Xr, Xi, Gm, M) != 0) return -1;
        /* columns other than the seat's own */
        for (size_t j = keep0; j < p->mcols; j++) {
            if (j >= c0 && j < c0 + k) continue;
            const double *jr = col_r(p, in, h, j), *ji = col_i(p, in, h, j);
            for (size_t a = 0; a < k; a++) {
                rq_cplx acc = 0;
                for (size_t e = 0; e < k; e++) {
                    size_t row = p->colrow[c0 + e];
                    acc += Gm[a + e * k] * CMPLX(jr[row], ji[row]);
                }
                coef[a] = acc;
            }
            axpy_k(nr, k, Xr, Xi, coef, jr, ji, col_r(p, out, h, j), col_i(p, out, h, j), out != in);
        }
        /* the response */
        const double *rr = in->rr + h * nr, *ri = in->ri + h * nr;
        for (size_t a = 0; a < k; a++) {
            rq_cplx acc = 0;
            for (size_t e = 0; e < k; e++) acc += Gm[a + e * k] * CMPLX(rr[p->colrow[c0 + e]], ri[p->colrow[c0 + e]]);
            coef[a] = acc;
        }
        axpy_k(nr, k, Xr, Xi, coef, rr, ri, out->rr + h * nr, out->ri + h * nr, out != in);
        /* the seat's own columns, kept: X[:, s] (I - G P_ss), row by row */
        if (keep0 <= c0) {
            rq_cplx *R = M; /* I - G P_ss, k x k */
            for (size_t b = 0; b < k; b++)
                for (size_t a = 0; a < k; a++) {
                    rq_cplx acc = a == b ? 1.0 : 0.0;
                    for (size_t e = 0; e < k; e++)
                        acc -= Gm[a + e * k] * CMPLX(Xr[b][p->colrow[c0 + e]], Xi[b][p->colrow[c0 + e]]);
                    R[a + b * k] = acc;
                }
            double *t = w->tmp;
            for (size_t i = 0; i < nr; i++) {
                for (size_t b = 0; b < k; b++) {
                    rq_cplx acc = 0;
                    for (size_t a = 0; a < k; a++) acc += CMPLX(Xr[a][i], Xi[a][i]) * R[a + b * k];
                    t[2 * b] = creal(acc);
                    t[2 * b + 1] = cimag(acc);
                }
                for (size_t b = 0; b < k; b++) {
                    col_r(p, out, h, c0 + b)[i] = t[2 * b];
                    col_i(p, out, h, c0 + b)[i] = t[2 * b + 1];
                }
            }
        }
    }
    return 0;
}

/* a_v^2 of a seat in one state from the responses r (rr, ri). */
static double seat_av2(const plan *p, const rseat *q, int occupied, const double *rr, const double *ri)
{
    const zcoef *z = &q->z[occupied];
    size_t nr = p->nrows;
    double sum = 0;
    if (p->ng == p->nh) {
        /* distinct frequencies: sum of squares per harmonic */
        for (size_t h = 0; h < p->nh; h++) {
            const double *Rr = rr + h * nr, *Ri = ri + h * nr;
            const double *cr = z->cr + h * z->n, *ci = z->ci + h * z->n;
            double zr = 0, zi = 0;
            for (size_t k = 0; k < z->n; k++) {
                double vr = Rr[z->row[k]], vi = Ri[z->row[k]];
                zr += cr[k] * vr - ci[k] * vi;
                zi += cr[k] * vi + ci[k] * vr;
            }
            double xr = Rr[q->sxr], xi = Ri[q->sxr], yr = Rr[q->syr], yi = Ri[q->syr];
            sum += zr * zr + zi * zi + q->w2[2 * h] * (xr * xr + xi * xi) + q->w2[2 * h + 1] * (yr * yr + yi * yi);
        }
        return sum;
    }
    for (size_t g = 0; g < p->ng; g++) {
        double zr = 0, zi = 0, xr = 0, xi = 0, yr = 0, yi = 0;
        for (size_t t = p->gstart[g]; t < p->gstart[g + 1]; t++) {
            size_t h = p->glist[t];
            const double *Rr = rr + h * nr, *Ri = ri + h * nr;
            const double *cr = z->cr + h * z->n, *ci = z->ci + h * z->n;
            for (size_t k = 0; k < z->n; k++) {
                double vr = Rr[z->row[k]], vi = Ri[z->row[k]];
                zr += cr[k] * vr - ci[k] * vi;
                zi += cr[k] * vi + ci[k] * vr;
            }
            if (q->sx >= 0) {
                xr += p->wx[h] * Rr[q->sx];
                xi += p->wx[h] * Ri[q->sx];
            }
            if (q->sy >= 0) {
                yr += p->wy[h] * Rr[q->sy];
                yi += p->wy[h] * Ri[q->sy];
            }
        }
        sum += zr * zr + zi * zi + xr * xr + xi * xi + yr * yr + yi * yi;
    }
    return sum;
}

/* PI (Eq. 16) of occupancy occ (per passenger seat) from its responses. */
static double rate_pi(const plan *p, const state *S, const unsigned char *occ)
{
    double sum = 0;
    size_t n = p->ncrew;
    for (size_t c = 0; c < p->ncrew; c++) sum += seat_av2(p, &p->rs[p->crew[c]], 1, S->rr, S->ri);
    for (size_t s = 0; s < p->npass; s++)
        if (occ[s]) {
            sum += seat_av2(p, &p->rs[p->pass[s]], 1, S->rr, S->ri);
            n++;
        }
    return n ? sqrt(sum) / (double)n : 0.0;
}

/* Relative difference of two states' responses (largest over rows and
 * harmonics, against the largest response of b). */
static double resp_diff(const plan *p, const state *a, const state *b)
{
    double num = 0, den = 0;
    for (size_t i = 0; i < p->nh * p->nrows; i++) {
        num = fmax(num, hypot(a->rr[i] - b->rr[i], a->ri[i] - b->ri[i]));
        den = fmax(den, hypot(b->rr[i], b->ri[i]));
    }
    return den > 0 ? num / den : num;
}

/* ---- tasks and threads ---------------------------------------------------------- */

typedef struct pool pool;
typedef rq_status (*task_fn)(pool *pl, size_t task, size_t worker);

struct pool {
    const plan *p;
    const rq_overall_options *o;
    task_fn fn;
    void *job;                 /* the engine's shared data */
    size_t ntask, nworkers;
    work *w;                   /* per worker */
    atomic_int abort;          /* error or stop */
    atomic_ullong evaluated;   /* distributions */
    atomic_size_t done;        /* tasks */
    pthread_mutex_t mu;        /* err, rc, progress */
    rq_status rc;
    size_t rc_task;
    char err[512];
    int stopped;
    double t0, last_report;    /* last_report: under mu */
    const char *what;
};

static int pool_stop(pool *pl)
{
    if (atomic_load(&pl->abort)) return 1;
    if (pl->o->stop && pl->o->stop(pl->o->ctx)) {
        atomic_store(&pl->abort, 1);
        pthread_mutex_lock(&pl->mu);
        pl->stopped = 1;
        pthread_mutex_unlock(&pl->mu);
        return 1;
    }
    return 0;
}

static void report(pool *pl, int force)
{
    if (!pl->o->progress) return;
    double t = now_s();
    if (force) pthread_mutex_lock(&pl->mu);
    else if (pthread_mutex_trylock(&pl->mu) != 0) return;
    if (force || t - pl->last_report >= 0.1) {
        pl->last_report = t;
        rq_overall_progress pr = {pl->what, pl->ntask ? (double)atomic_load(&pl->done) / (double)pl->ntask : 1.0,
                                  (double)atomic_load(&pl->evaluated), t - pl->t0};
        pl->o->progress(pl->o->ctx, &pr);
    }
    pthread_mutex_unlock(&pl->mu);
}

static void fail_task(pool *pl, size_t task, rq_status rc, const char *msg)
{
    pthread_mutex_lock(&pl->mu);
    if (pl->rc == RQ_OK || task < pl->rc_task) {
        pl->rc = rc;
        pl->rc_task = task;
        snprintf(pl->err, sizeof pl->err, "%s", rc == RQ_ERR_NOMEM ? "out of memory" : msg ? msg : "");
    }
    pthread_mutex_unlock(&pl->mu);
    atomic_store(&pl->abort, 1);
}

/* One task on the shared pool (runtime/pool.c): 0 to go on, 1 to stop the
 * others after an error or a stop request. */
static int pool_task(size_t t, size_t worker, void *ctx)
{
    pool *pl = ctx;
    if (pool_stop(pl)) return 1;
    rq_status rc = pl->fn(pl, t, worker);
    if (rc != RQ_OK) return 1;
    atomic_fetch_add(&pl->done, 1);
    report(pl, 0);
    return 0;
}

/* Run every task; the pool's workspaces must be ready.  Returns the error of
 * the lowest failing task, or RQ_OK (pl->stopped when interrupted). */
static rq_status pool_run(pool *pl)
{
    atomic_init(&pl->abort, 0);
    atomic_init(&pl->done, 0);
    pl->t0 = now_s();
    pl->last_report = pl->t0;
    rq_pool_run(pl->ntask, pl->nworkers, pool_task, pl);
    report(pl, 1);
    return pl->rc;
}

static int pool_init(pool *pl, const plan *p, const rq_overall_options *o, size_t ntask, const char *what)
{
    memset(pl, 0, sizeof *pl);
    pl->p = p;
    pl->o = o;
    pl->ntask = ntask;
    pl->what = what;
    pl->nworkers = rq_pool_workers(o->nthreads, ntask);
    atomic_init(&pl->evaluated, 0);
    pthread_mutex_init(&pl->mu, NULL);
    pl->w = rq_calloc(pl->nworkers, sizeof *pl->w);
    if (!pl->w) return -1;
    for (size_t i = 0; i < pl->nworkers; i++)
        if (work_init(p, &pl->w[i]) != 0) return -1;
    return 0;
}

static void pool_free(pool *pl)
{
    if (pl->w)
        for (size_t i = 0; i < pl->nworkers; i++) work_free(&pl->w[i]);
    rq_free(pl->w);
    pthread_mutex_destroy(&pl->mu);
}

/* ---- statistics --------------------------------------------------------------- */

/* Per task and n_p: count, sums of (PI - shift) and its square (shift: the
 * task's first PI), extremes with their masks. */
typedef struct npstat {
    unsigned long long n, amin, amax;
    double shift, s1, s2, min, max;
} npstat;

static void stat_add(npstat *t, double pi, unsigned long long mask)
{
    if (t->n == 0) {
        t->shift = pi;
        t->min = t->max = pi;
        t->amin = t->amax = mask;
    } else {
        if (pi < t->min || (pi == t->min && mask < t->amin)) {
            t->min = pi;
            t->amin = mask;
        }
        if (pi > t->max || (pi == t->max && mask < t->amax)) {
            t->max = pi;
            t->amax = mask;
        }
    }
    t->n++;
    double d = pi - t->shift;
    t->s1 += d;
    t->s2 += d * d;
}

/* Running combination (Chan, Golub & LeVeque 1979). */
typedef struct accum {
    double n, mean, m2;
} accum;

static void accum_add(accum *A, double n, double mean, double m2)
{
    if (n <= 0) return;
    if (A->n == 0) {
        *A = (accum){n, mean, m2};
        return;
    }
    double N = A->n + n, d = mean - A->mean;
    A->mean += d * n / N;
    A->m2 += m2 + d * d * A->n * n / N;
    A->n = N;
}

static void accum_stat(accum *A, const npstat *t)
{
    if (!t->n) return;
    double n = (double)t->n, m2 = t->s2 - t->s1 * t->s1 / n;
    accum_add(A, n, t->shift + t->s1 / n, m2 > 0 ? m2 : 0);
}

/* ---- the result ------------------------------------------------------------------ */

struct rq_overall {
    const rq_rt_study *st;
    int interrupted, exhaustive;
    size_t npass, ncrew, nconf;
    size_t *conf;
    rq_overall_row *row;       /* nconf * (npass + 1) */
    unsigned char *seats;      /* 2 per row, nseats each */
    rq_overall_stats stats;
};

void rq_overall_free(rq_overall *ov)
{
    if (!ov) return;
    rq_free(ov->conf);
    rq_free(ov->row);
    rq_free(ov->seats);
    rq_free(ov);
}

static double binom(size_t n, size_t k)
{
    double r = 1;
    if (k > n - k) k = n - k;
    for (size_t i = 1; i <= k; i++) r = r * (double)(n - k + i) / (double)i;
    return floor(r + 0.5);
}

static rq_overall *overall_new(const plan *p, size_t nconf)
{
    rq_overall *ov = rq_calloc(1, sizeof *ov);
    if (!ov) return NULL;
    size_t nrow = nconf * (p->npass + 1), ns = p->nseats;
    ov->st = p->st;
    ov->npass = p->npass;
    ov->ncrew = p->ncrew;
    ov->nconf = nconf;
    ov->conf = rq_calloc(nconf + 1, sizeof *ov->conf);
    ov->row = rq_calloc(nrow + 1, sizeof *ov->row);
    ov->seats = rq_calloc(2 * nrow * ns + 1, 1);
    if (!ov->conf || !ov->row || !ov->seats) {
        rq_overall_free(ov);
        return NULL;
    }
    for (size_t r = 0; r < nrow; r++) {
        rq_overall_row *w = &ov->row[r];
        w->n_p = r % (p->npass + 1);
        w->total = binom(p->npass, w->n_p);
        w->seats_min = ov->seats + 2 * r * ns;
        w->seats_max = ov->seats + (2 * r + 1) * ns;
        for (size_t c = 0; c < p->ncrew; c++) {
            ((unsigned char *)w->seats_min)[p->crew[c]] = 1;
            ((unsigned char *)w->seats_max)[p->crew[c]] = 1;
        }
    }
    return ov;
}

static void set_seats(const plan *p, const rq_overall_row *w, int which, const unsigned char *occ)
{
    unsigned char *dst = (unsigned char *)(which ? w->seats_max : w->seats_min);
    for (size_t s = 0; s < p->npass; s++) dst[p->pass[s]] = occ[s] ? 1 : 0;
}

/* ---- exhaustive enumeration ----------------------------------------------------- */

typedef struct xjob {
    const size_t *confs;
    size_t nconf;
    size_t t;                /* task depth: 2^t tasks per configuration */
    size_t df;               /* fresh-solve depth */
    npstat *stat;            /* per task: npass + 1 */
    double *drift;           /* per task */
    unsigned long long *checks;
    sbuf **buf;              /* per worker: depth 0 … npass */
    sbuf *check;             /* per worker: responses only */
    unsigned char **occ;     /* per worker */
} xjob;

typedef struct walker {
    pool *pl;
    const plan *p;
    xjob *job;
    size_t conf, task, wid;
    work *w;
    sbuf *buf;
    unsigned char *occ;
    npstat *stat;
    unsigned long long leaves;
    double drift;
    unsigned long long checks;
    int checked;
    rq_status rc;
    int stopped;
} walker;

static void walk_fail(walker *k, rq_status rc, const char *msg)
{
    k->rc = rc;
    fail_task(k->pl, k->task, rc, msg);
}

static double frate_av2(const struct frate *f, const double *rr, const double *ri)
{
    double vr = rr[f->z], vi = ri[f->z];
    double zr = f->cr * vr - f->ci * vi, zi = f->cr * vi + f->ci * vr;
    double xr = rr[f->x], xi = ri[f->x], yr = rr[f->y], yi = ri[f->y];
    return zr * zr + zi * zi + f->wx2 * (xr * xr + xi * xi) + f->wy2 * (yr * yr + yi * yi);
}

static void leaf(walker *k, const state *S, unsigned long long mask, size_t np)
{
    const plan *p = k->p;
    double sum = 0;
    if (p->fast) {
        for (size_t c = 0; c < p->ncrew; c++) sum += frate_av2(&p->fr[p->crew[c]], S->rr, S->ri);
        for (unsigned long long m = mask; m; m &= m - 1)
            sum += frate_av2(&p->fr[p->pass[__builtin_ctzll(m)]], S->rr, S->ri);
    } else {
        for (size_t c = 0; c < p->ncrew; c++) sum += seat_av2(p, &p->rs[p->crew[c]], 1, S->rr, S->ri);
        for (unsigned long long m = mask; m; m &= m - 1)
            sum += seat_av2(p, &p->rs[p->pass[__builtin_ctzll(m)]], 1, S->rr, S->ri);
    }
    size_t n = np + p->ncrew;
    double pi = n ? sqrt(sum) / (double)n : 0.0;
    stat_add(&k->stat[np], pi, mask);
    k->leaves++;
    if (k->pl->o->visit) k->pl->o->visit(k->pl->o->ctx, k->conf, mask, pi);
    /* drift: the task's first leaf that is fully occupied below the last
     * fresh solve (the longest chain of updates) against a fresh solve */
    size_t d0 = k->job->df > k->job->t ? k->job->df : k->job->t; /* npass <= 40 */
    unsigned long long below = ((1ull << p->npass) - 1) & ~((1ull << d0) - 1);
    if (!k->checked && p->npass > d0 && (mask & below) == below) {
        k->checked = 1;
        char err[512] = "";
        const state *C = &k->job->check[k->wid].s;
        rq_status rc = fresh(p, k->conf, k->occ, p->mcols, k->w, C, err, sizeof err);
        if (rc != RQ_OK) {
            walk_fail(k, rc, err);
            return;
        }
        double d = resp_diff(p, S, C), pf = rate_pi(p, C, k->occ);
        double dp = pf > 0 ? fabs(pi - pf) / pf : fabs(pi - pf);
        k->drift = fmax(k->drift, fmax(d, dp));
        k->checks++;
    }
}

/* Depth-first walk below a node at depth d with state S; leaves in Gray
 * order (children: bit = parity first, then its complement). */
static void dfs(walker *k, size_t d, const state *S, int parity, unsigned long long mask, size_t np)
{
    const plan *p = k->p;
    if (k->rc != RQ_OK || k->stopped) return;
    if (d == p->npass) {
        leaf(k, S, mask, np);
        return;
    }
    for (int pass = 0; pass < 2; pass++) {
        int bit = pass ? !parity : parity;
        k->occ[d] = (unsigned char)bit;
        state C;
        const state *next = &k->buf[d + 1].s;
        if (d + 1 == k->job->df && d + 1 > k->job->t) {
            if (pool_stop(k->pl)) {
                k->stopped = 1;
                break;
            }
            char err[512] = "";
            rq_status rc = fresh(p, k->conf, k->occ, p->cstart[d + 1], k->w, next, err, sizeof err);
            if (rc != RQ_OK) {
                walk_fail(k, rc, err);
                break;
            }
            C = *next;
        } else if (!bit || p->ks[d] == 0) {
            C = *S;
            size_t drop = p->cstart[d + 1] - p->cstart[d];
            C.xr += drop * p->nrows;
            C.xi += drop * p->nrows;
            C.col0 = p->cstart[d + 1];
        } else {
            if (update(p, S, d, +1, p->cstart[d + 1], next, k->w) != 0) {
                k->w->fallbacks++;
                char err[512] = "";
                rq_status rc = fresh(p, k->conf, k->occ, p->cstart[d + 1], k->w, next, err, sizeof err);
                if (rc != RQ_OK) {
                    walk_fail(k, rc, err);
                    break;
                }
            }
            C = *next;
        }
        dfs(k, d + 1, &C, parity ^ bit, bit ? mask | (1ull << d) : mask, np + (size_t)bit);
        if (k->rc != RQ_OK || k->stopped) break;
    }
    k->occ[d] = 0;
}

static rq_status xtask(pool *pl, size_t task, size_t wid)
{
    const plan *p = pl->p;
    xjob *job = pl->job;
    size_t per = (size_t)1 << job->t, ci = task / per, kk = task % per;
    walker k = {pl, p, job, job->confs[ci], task, wid, &pl->w[wid], job->buf[wid], job->occ[wid],
                job->stat + task * (p->npass + 1), 0, 0, 0, 0, RQ_OK, 0};
    memset(k.occ, 0, p->npass + 1);
    unsigned long long g = kk ^ (kk >> 1), mask = 0;
    size_t np = 0;
    for (size_t s = 0; s < job->t; s++)
        if ((g >> (job->t - 1 - s)) & 1) {
            k.occ[s] = 1;
            mask |= 1ull << s;
            np++;
        }
    char err[512] = "";
    const state *root = &k.buf[job->t].s;
    rq_status rc = fresh(p, k.conf, k.occ, p->cstart[job->t], k.w, root, err, sizeof err);
    if (rc != RQ_OK) {
        fail_task(pl, task, rc, err);
        return rc;
    }
    dfs(&k, job->t, root, (int)(kk & 1), mask, np);
    for (size_t s = 0; s < job->t; s++) k.occ[s] = 0;
    atomic_fetch_add(&pl->evaluated, k.leaves);
    job->drift[task] = k.drift;
    job->checks[task] = k.checks;
    return k.rc;
}

static rq_status run_exhaustive(const plan *p, const rq_overall_options *o, rq_overall *ov, char *err, size_t errlen)
{
    size_t m = p->npass;
    unsigned R = o->refactor_depth ? o->refactor_depth : 14;
    if (R > 30) R = 30;
    xjob job = {0};
    job.confs = ov->conf;
    job.nconf = ov->nconf;
    job.df = m > R ? m - R : 0;
    job.t = job.df < TASK_DEPTH_MAX ? job.df : TASK_DEPTH_MAX;
    size_t per = (size_t)1 << job.t, ntask = per * ov->nconf;
    pool pl;
    rq_status rc = RQ_ERR_NOMEM;
    if (pool_init(&pl, p, o, ntask, "exhaustive") != 0) goto done;
    pl.fn = xtask;
    pl.job = &job;
    job.stat = rq_calloc(ntask * (m + 1) + 1, sizeof *job.stat);
    job.drift = rq_calloc(ntask + 1, sizeof *job.drift);
    job.checks = rq_calloc(ntask + 1, sizeof *job.checks);
    job.buf = rq_calloc(pl.nworkers, sizeof *job.buf);
    job.check = rq_calloc(pl.nworkers, sizeof *job.check);
    job.occ = rq_calloc(pl.nworkers, sizeof *job.occ);
    if (!job.stat || !job.drift || !job.checks || !job.buf || !job.check || !job.occ) goto done;
    for (size_t i = 0; i < pl.nworkers; i++) {
        job.buf[i] = rq_calloc(m + 2, sizeof *job.buf[i]);
        job.occ[i] = rq_calloc(m + 1, 1);
        if (!job.buf[i] || !job.occ[i] || sbuf_init(p, p->mcols, &job.check[i]) != 0) goto done;
        for (size_t d = job.t; d <= m; d++)
            if (sbuf_init(p, p->cstart[d], &job.buf[i][d]) != 0) goto done;
    }
    rc = pool_run(&pl);
    if (rc != RQ_OK) {
        snprintf(err, errlen, "%s", pl.err);
        goto done;
    }
    ov->interrupted = pl.stopped;
    /* reduce in task order */
    unsigned char *occ = job.occ[0];
    for (size_t ci = 0; ci < ov->nconf; ci++)
        for (size_t n = 0; n <= m; n++) {
            rq_overall_row *w = &ov->row[ci * (m + 1) + n];
            accum A = {0, 0, 0};
            npstat best = {0};
            for (size_t kk = 0; kk < per; kk++) {
                const npstat *t = &job.stat[(ci * per + kk) * (m + 1) + n];
                if (!t->n) continue;
                accum_stat(&A, t);
                if (!best.n || t->min < best.min || (t->min == best.min && t->amin < best.amin)) {
                    best.min = t->min;
                    best.amin = t->amin;
                }
                if (!best.n || t->max > best.max || (t->max == best.max && t->amax < best.amax)) {
                    best.max = t->max;
                    best.amax = t->amax;
                }
                best.n += t->n;
            }
            w->distributions = best.n;
            w->exhaustive = 1;
            w->pi_min = best.min;
            w->pi_max = best.max;
            w->pi_mean = A.mean;
            w->pi_std = A.n > 0 ? sqrt(A.m2 / A.n) : 0.0;
            for (size_t s = 0; s < m; s++) occ[s] = (best.amin >> s) & 1;
            set_seats(p, w, 0, occ);
            for (size_t s = 0; s < m; s++) occ[s] = (best.amax >> s) & 1;
            set_seats(p, w, 1, occ);
        }
    for (size_t t = 0; t < ntask; t++) {
        ov->stats.max_drift = fmax(ov->stats.max_drift, job.drift[t]);
        ov->stats.drift_checks += job.checks[t];
    }
    for (size_t i = 0; i < pl.nworkers; i++) ov->stats.fresh_solves += pl.w[i].fresh;
    ov->stats.distributions = (double)atomic_load(&pl.evaluated);
    ov->stats.nthreads = (int)pl.nworkers;
    ov->stats.refactor_period = m > R ? 1u << R : 1u << m;
    rc = RQ_OK;
done:
    if (job.buf)
        for (size_t i = 0; i < pl.nworkers; i++) {
            if (job.buf[i])
                for (size_t d = 0; d <= m; d++) rq_free(job.buf[i][d].mem);
            rq_free(job.buf[i]);
            if (job.check) rq_free(job.check[i].mem);
            if (job.occ) rq_free(job.occ[i]);
        }
    else if (job.check)
        for (size_t i = 0; i < pl.nworkers; i++) rq_free(job.check[i].mem);
    rq_free(job.buf);
    rq_free(job.check);
    rq_free(job.occ);
    rq_free(job.stat);
    rq_free(job.drift);
    rq_free(job.checks);
    pool_free(&pl);
    if (rc == RQ_ERR_NOMEM && errlen && !err[0]) snprintf(err, errlen, "out of memory");
    return rc;
}

/* ---- search (cabins too large to enumerate) ------------------------------------ */

#define SAMPLE_BLOCK 32

typedef struct sres {
    unsigned long long evals, n;
    double shift, s1, s2, min, max;
    unsigned char *omin, *omax; /* per passenger seat */
    int any;
} sres;

/* a < b as passenger masks (bit i = seat i), the exhaustive tie-break */
static int occ_less(const unsigned char *a, const unsigned char *b, size_t n)
{
    for (size_t i = n; i-- > 0;)
        if (a[i] != b[i]) return a[i] < b[i];
    return 0;
}

static void sres_extreme(sres *r, double pi, const unsigned char *occ, size_t n)
{
    if (!r->any || pi < r->min || (pi == r->min && occ_less(occ, r->omin, n))) {
        r->min = pi;
        memcpy(r->omin, occ, n);
    }
    if (!r->any || pi > r->max || (pi == r->max && occ_less(occ, r->omax, n))) {
        r->max = pi;
        memcpy(r->omax, occ, n);
    }
    r->any = 1;
}

static void sres_sample(sres *r, double pi)
{
    if (r->n == 0) r->shift = pi;
    r->n++;
    double d = pi - r->shift;
    r->s1 += d;
    r->s2 += d * d;
}

typedef struct sdesc {
    size_t ci, n;
    int kind;        /* 0 samples, 1 every distribution, 2 minimise, 3 maximise */
    size_t idx;
} sdesc;

typedef struct sjob {
    const size_t *confs;
    sdesc *desc;
    sres *res;
    unsigned restarts, samples;
    unsigned long long seed;
    sbuf *full, *alt;        /* per worker: full states */
    double **scratch;        /* per worker */
    size_t **idx;            /* per worker */
    unsigned char **occ;     /* per worker */
    double *drift;           /* per task */
    unsigned long long *checks;
} sjob;

static uint64_t splitmix(uint64_t *x)
{
    uint64_t z = (*x += 0x9E3779B97F4A7C15ull);
    z = (z ^ (z >> 30)) * 0xBF58476D1CE4E5B9ull;
    z = (z ^ (z >> 27)) * 0x94D049BB133111EBull;
    return z ^ (z >> 31);
}

/* n seats out of m, uniformly (partial Fisher–Yates); idx is scratch. */
static void random_occ(uint64_t *rng, size_t m, size_t n, unsigned char *occ, size_t *idx)
{
    for (size_t i = 0; i < m; i++) {
        idx[i] = i;
        occ[i] = 0;
    }
    for (size_t i = 0; i < n; i++) {
        size_t j = i + (size_t)(splitmix(rng) % (uint64_t)(m - i));
        size_t t = idx[i];
        idx[i] = idx[j];
        idx[j] = t;
        occ[idx[i]] = 1;
    }
}

/* PI after moving the passenger of seat i to the empty seat j, without
 * changing S (two updates of the response and of seat j's columns).  -1
 * in *ok when a capacitance matrix is too ill-conditioned. */
static double swap_eval(const plan *p, const state *S, size_t i, size_t j, unsigned char *occ, work *w, double *scr,
                        int *ok)
{
    size_t nr = p->nrows, nh = p->nh, ki = p->ks[i], kj = p->ks[j], ci0 = p->cstart[i], cj0 = p->cstart[j];
    double *r1r = scr, *r1i = scr + nh * nr, *r2r = scr + 2 * nh * nr, *r2i = scr + 3 * nh * nr;
    double *x1 = scr + 4 * nh * nr; /* 2 kj nr */
    size_t K = kmax_of(p);
    rq_cplx *Gm = w->g, *M = w->g + K * K, *coef = w->g + 2 * K * K;
    const double *xr[KMAX], *xi[KMAX], *yr[KMAX], *yi[KMAX];
    *ok = 1;
    for (size_t h = 0; h < nh; h++) {
        const double *rr = S->rr + h * nr, *ri = S->ri + h * nr;
        double *o1r = r1r + h * nr, *o1i = r1i + h * nr;
        for (size_t b = 0; b < kj; b++) {
            yr[b] = col_r(p, S, h, cj0 + b);
            yi[b] = col_i(p, S, h, cj0 + b);
        }
        if (ki) {
            for (size_t a = 0; a < ki; a++) {
                xr[a] = col_r(p, S, h, ci0 + a);
                xi[a] = col_i(p, S, h, ci0 + a);
            }
            if (gamma_of(p, i, -1, h, xr, xi, Gm, M) != 0) {
                *ok = 0;
                return 0;
            }
            for (size_t a = 0; a < ki; a++) {
                rq_cplx acc = 0;
                for (size_t e = 0; e < ki; e++) {
                    size_t row = p->colrow[ci0 + e];
                    acc += Gm[a + e * ki] * CMPLX(rr[row], ri[row]);
                }
                coef[a] = acc;
            }
            axpy_k(nr, ki, xr, xi, coef, rr, ri, o1r, o1i, 1);
            for (size_t b = 0; b < kj; b++) {
                for (size_t a = 0; a < ki; a++) {
                    rq_cplx acc = 0;
                    for (size_t e = 0; e < ki; e++)
                        acc += Gm[a + e * ki] * CMPLX(yr[b][p->colrow[ci0 + e]], yi[b][p->colrow[ci0 + e]]);
                    coef[a] = acc;
                }
                double *dr = x1 + 2 * b * nr, *di = dr + nr;
                axpy_k(nr, ki, xr, xi, coef, yr[b], yi[b], dr, di, 1);
                yr[b] = dr;
                yi[b] = di;
            }
        } else {
            memcpy(o1r, rr, nr * sizeof *o1r);
            memcpy(o1i, ri, nr * sizeof *o1i);
        }
        double *o2r = r2r + h * nr, *o2i = r2i + h * nr;
        if (kj) {
            if (gamma_of(p, j, +1, h, yr, yi, Gm, M) != 0) {
                *ok = 0;
                return 0;
            }
            for (size_t a = 0; a < kj; a++) {
                rq_cplx acc = 0;
                for (size_t e = 0; e < kj; e++) {
                    size_t row = p->colrow[cj0 + e];
                    acc += Gm[a + e * kj] * CMPLX(o1r[row], o1i[row]);
                }
                coef[a] = acc;
            }
            axpy_k(nr, kj, yr, yi, coef, o1r, o1i, o2r, o2i, 1);
        } else {
            memcpy(o2r, o1r, nr * sizeof *o2r);
            memcpy(o2i, o1i, nr * sizeof *o2i);
        }
    }
    state T = {NULL, NULL, 0, 0, r2r, r2i};
    occ[i] = 0;
    occ[j] = 1;
    double v = rate_pi(p, &T, occ);
    occ[i] = 1;
    occ[j] = 0;
    return v;
}

/* Apply a change to the full state in place; a fresh solve when the
 * update is ill-conditioned.  occ is the occupancy after the change. */
static rq_status change(const plan *p, size_t conf, state *S, size_t s, int sign, const unsigned char *occ, work *w,
                        char *err, size_t errlen)
{
    if (!p->ks[s]) return RQ_OK;
    if (update(p, S, s, sign, 0, S, w) == 0) return RQ_OK;
    w->fallbacks++;
    return fresh(p, conf, occ, 0, w, S, err, errlen);
}

static int better(int maximise, double v, double best)
{
    double tol = 1e-12 * fabs(best);
    return maximise ? v > best + tol : v < best - tol;
}

static rq_status stask(pool *pl, size_t task, size_t wid)
{
    const plan *p = pl->p;
    sjob *job = pl->job;
    const sdesc *d = &job->desc[task];
    sres *res = &job->res[task];
    size_t m = p->npass, conf = job->confs[d->ci];
    work *w = &pl->w[wid];
    unsigned char *occ = job->occ[wid];
    size_t *idx = job->idx[wid];
    double *scr = job->scratch[wid];
    state *S = &job->full[wid].s, *T = &job->alt[wid].s;
    char err[512] = "";
    rq_status rc;
    uint64_t rng = job->seed ^ (0x51ED27ull * (uint64_t)task + 0x9E37ull);
    uint64_t mix = ((uint64_t)d->ci << 48) ^ ((uint64_t)d->n << 32) ^ ((uint64_t)d->kind << 24) ^ (uint64_t)d->idx;
    rng ^= splitmix(&mix);
    if (d->kind == 0 || d->kind == 1) {
        size_t count = job->samples;
        if (d->kind == 1) {
            /* every distribution, in lexicographic order of the seat sets */
            for (size_t s = 0; s < m; s++) occ[s] = s < d->n;
            for (;;) {
                if (pool_stop(pl)) return RQ_OK;
                if ((rc = fresh(p, conf, occ, p->mcols, w, T, err, sizeof err)) != RQ_OK) goto fail;
                double pi = rate_pi(p, T, occ);
                res->evals++;
                sres_sample(res, pi);
                sres_extreme(res, pi, occ, m);
                /* next combination: move the lowest movable passenger right */
                size_t run = 0, s = 0;
                while (s < m && !occ[s]) s++;
                while (s < m && occ[s]) {
                    occ[s] = 0;
                    run++;
                    s++;
                }
                if (s >= m) break;
                occ[s] = 1;
                for (size_t q = 0; q + 1 < run; q++) occ[q] = 1;
            }
        } else {
            size_t first = d->idx * SAMPLE_BLOCK;
            size_t nb = count - first < SAMPLE_BLOCK ? count - first : SAMPLE_BLOCK;
            for (size_t k = 0; k < nb; k++) {
                if (pool_stop(pl)) return RQ_OK;
                random_occ(&rng, m, d->n, occ, idx);
                if ((rc = fresh(p, conf, occ, p->mcols, w, T, err, sizeof err)) != RQ_OK) goto fail;
                double pi = rate_pi(p, T, occ);
                res->evals++;
                sres_sample(res, pi);
                sres_extreme(res, pi, occ, m);
            }
        }
        atomic_fetch_add(&pl->evaluated, res->evals);
        return RQ_OK;
    }
    /* a local search: steepest descent over single moves */
    int maximise = d->kind == 3;
    random_occ(&rng, m, d->n, occ, idx);
    if ((rc = fresh(p, conf, occ, 0, w, S, err, sizeof err)) != RQ_OK) goto fail;
    double cur = rate_pi(p, S, occ);
    res->evals++;
    sres_extreme(res, cur, occ, m);
    unsigned long long moves = 0;
    for (size_t it = 0; it < 4 * m + 16; it++) {
        if (pool_stop(pl)) break;
        double best = cur;
        size_t bi = m, bj = m;
        for (size_t i = 0; i < m; i++) {
            if (!occ[i]) continue;
            for (size_t j = 0; j < m; j++) {
                if (occ[j]) continue;
                int ok;
                double v = swap_eval(p, S, i, j, occ, w, scr, &ok);
                if (!ok) {
                    occ[i] = 0;
                    occ[j] = 1;
                    w->fallbacks++;
                    rc = fresh(p, conf, occ, p->mcols, w, T, err, sizeof err);
                    if (rc == RQ_OK) v = rate_pi(p, T, occ);
                    occ[i] = 1;
                    occ[j] = 0;
                    if (rc != RQ_OK) goto fail;
                }
                res->evals++;
                occ[i] = 0;
                occ[j] = 1;
                sres_extreme(res, v, occ, m);
                occ[i] = 1;
                occ[j] = 0;
                if (better(maximise, v, best)) {
                    best = v;
                    bi = i;
                    bj = j;
                }
            }
        }
        if (bi == m) break;
        occ[bi] = 0;
        if ((rc = change(p, conf, S, bi, -1, occ, w, err, sizeof err)) != RQ_OK) goto fail;
        occ[bj] = 1;
        if ((rc = change(p, conf, S, bj, +1, occ, w, err, sizeof err)) != RQ_OK) goto fail;
        if (++moves % SEARCH_REFACTOR == 0) {
            if ((rc = fresh(p, conf, occ, 0, w, T, err, sizeof err)) != RQ_OK) goto fail;
            double dr = resp_diff(p, S, T);
            job->drift[task] = fmax(job->drift[task], dr);
            job->checks[task]++;
            sbuf tb = job->full[wid];
            job->full[wid] = job->alt[wid];
            job->alt[wid] = tb;
            S = &job->full[wid].s;
            T = &job->alt[wid].s;
        }
        cur = rate_pi(p, S, occ);
    }
    atomic_fetch_add(&pl->evaluated, res->evals);
    return RQ_OK;
fail:
    fail_task(pl, task, rc, err);
    return rc;
}

static rq_status run_search(const plan *p, const rq_overall_options *o, rq_overall *ov, char *err, size_t errlen)
{
    size_t m = p->npass;
    unsigned R = o->restarts ? o->restarts : 16, K = o->samples ? o->samples : 256;
    sjob job = {0};
    job.confs = ov->conf;
    job.restarts = R;
    job.samples = K;
    job.seed = o->seed;
    /* the task list */
    size_t nt = 0, cap = 0;
    for (size_t n = 0; n <= m; n++) {
        double tot = binom(m, n);
        cap += tot <= K ? 1 : (K + SAMPLE_BLOCK - 1) / SAMPLE_BLOCK + (n > 0 && n < m ? 2 * R : 0);
    }
    cap *= ov->nconf;
    job.desc = rq_malloc((cap + 1) * sizeof *job.desc);
    job.res = rq_calloc(cap + 1, sizeof *job.res);
    job.drift = rq_calloc(cap + 1, sizeof *job.drift);
    job.checks = rq_calloc(cap + 1, sizeof *job.checks);
    unsigned char *omem = rq_calloc(2 * (cap + 1) * (m + 1), 1);
    pool pl;
    memset(&pl, 0, sizeof pl);
    rq_status rc = RQ_ERR_NOMEM;
    int pool_ok = 0;
    if (!job.desc || !job.res || !job.drift || !job.checks || !omem) goto done;
    for (size_t ci = 0; ci < ov->nconf; ci++)
        for (size_t n = 0; n <= m; n++) {
            if (binom(m, n) <= K) {
                job.desc[nt++] = (sdesc){ci, n, 1, 0};
                continue;
            }
            for (size_t b = 0; b * SAMPLE_BLOCK < K; b++) job.desc[nt++] = (sdesc){ci, n, 0, b};
            for (int g = 2; g <= 3; g++)
                for (unsigned r = 0; r < R; r++) job.desc[nt++] = (sdesc){ci, n, g, r};
        }
    for (size_t t = 0; t < nt; t++) {
        job.res[t].omin = omem + 2 * t * (m + 1);
        job.res[t].omax = omem + (2 * t + 1) * (m + 1);
    }
    pool_ok = 1;
    if (pool_init(&pl, p, o, nt, "search") != 0) goto done;
    pl.fn = stask;
    pl.job = &job;
    job.full = rq_calloc(pl.nworkers, sizeof *job.full);
    job.alt = rq_calloc(pl.nworkers, sizeof *job.alt);
    job.scratch = rq_calloc(pl.nworkers, sizeof *job.scratch);
    job.occ = rq_calloc(pl.nworkers, sizeof *job.occ);
    job.idx = rq_calloc(pl.nworkers, sizeof *job.idx);
    if (!job.full || !job.alt || !job.scratch || !job.occ || !job.idx) goto done;
    for (size_t i = 0; i < pl.nworkers; i++) {
        size_t k = kmax_of(p);
        job.scratch[i] = rq_malloc((4 * p->nh * p->nrows + 2 * k * p->nrows + 1) * sizeof(double));
        job.occ[i] = rq_calloc(m + 1, 1);
        job.idx[i] = rq_malloc((m + 1) * sizeof *job.idx[i]);
        if (!job.scratch[i] || !job.occ[i] || !job.idx[i] || sbuf_init(p, 0, &job.full[i]) != 0 ||
            sbuf_init(p, 0, &job.alt[i]) != 0)
            goto done;
    }
    rc = pool_run(&pl);
    if (rc != RQ_OK) {
        snprintf(err, errlen, "%s", pl.err);
        goto done;
    }
    ov->interrupted = pl.stopped;
    size_t t = 0;
    for (size_t ci = 0; ci < ov->nconf; ci++)
        for (size_t n = 0; n <= m; n++) {
            rq_overall_row *w = &ov->row[ci * (m + 1) + n];
            accum A = {0, 0, 0};
            sres best = {0};
            best.omin = job.occ[0];
            unsigned char *omax = omem + 2 * cap * (m + 1);
            best.omax = omax;
            int exact = 0;
            for (; t < nt && job.desc[t].ci == ci && job.desc[t].n == n; t++) {
                const sres *r = &job.res[t];
                if (job.desc[t].kind == 1) exact = 1;
                if (r->n) {
                    double nn = (double)r->n, m2 = r->s2 - r->s1 * r->s1 / nn;
                    accum_add(&A, nn, r->shift + r->s1 / nn, m2 > 0 ? m2 : 0);
                }
                if (r->any) {
                    sres_extreme(&best, r->min, r->omin, m);
                    sres_extreme(&best, r->max, r->omax, m);
                }
                best.evals += r->evals;
                ov->stats.max_drift = fmax(ov->stats.max_drift, job.drift[t]);
                ov->stats.drift_checks += job.checks[t];
            }
            w->distributions = best.evals;
            w->exhaustive = exact;
            w->pi_min = best.min;
            w->pi_max = best.max;
            w->pi_mean = A.mean;
            w->pi_std = A.n > 0 ? sqrt(A.m2 / A.n) : 0.0;
            set_seats(p, w, 0, best.omin);
            set_seats(p, w, 1, best.omax);
        }
    for (size_t i = 0; i < pl.nworkers; i++) ov->stats.fresh_solves += pl.w[i].fresh;
    ov->stats.distributions = (double)atomic_load(&pl.evaluated);
    ov->stats.nthreads = (int)pl.nworkers;
    ov->stats.refactor_period = SEARCH_REFACTOR;
    rc = RQ_OK;
done:
    if (pool_ok) {
        for (size_t i = 0; i < pl.nworkers; i++) {
            if (!pl.w) break;
            if (job.full) rq_free(job.full[i].mem);
            if (job.alt) rq_free(job.alt[i].mem);
            if (job.scratch) rq_free(job.scratch[i]);
            if (job.occ) rq_free(job.occ[i]);
            if (job.idx) rq_free(job.idx[i]);
        }
        pool_free(&pl);
    }
    rq_free(job.full);
    rq_free(job.alt);
    rq_free(job.scratch);
    rq_free(job.occ);
    rq_free(job.idx);
    rq_free(job.desc);
    rq_free(job.res);
    rq_free(job.drift);
    rq_free(job.checks);
    rq_free(omem);
    if (rc == RQ_ERR_NOMEM && errlen && !err[0]) snprintf(err, errlen, "out of memory");
    return rc;
}

/* ---- entry points ----------------------------------------------------------------- */

void rq_overall_options_init(rq_overall_options *o)
{
    memset(o, 0, sizeof *o);
    o->method = RQ_OVERALL_AUTO;
    o->exhaustive_max = 30;
    o->refactor_depth = 14;
    o->restarts = 16;
    o->samples = 256;
    o->seed = 20240521ull;
    o->conf = -1;
}

rq_status rq_overall_run(const rq_study *st, const rq_overall_options *o_in, rq_overall **out, char *err,
                         size_t errlen)
{
    rq_overall_options dflt;
    if (!o_in) {
        rq_overall_options_init(&dflt);
        o_in = &dflt;
    }
    const rq_overall_options *o = o_in;
    *out = NULL;
    if (errlen) err[0] = '\0';
    if (o->conf >= 0 && (size_t)o->conf >= st->nconf) {
        snprintf(err, errlen, "the study has no configuration %ld", o->conf);
        return RQ_ERR_INPUT;
    }
    double t0 = now_s();
    unsigned char *want = rq_calloc(st->nconf + 1, 1);
    if (!want) {
        snprintf(err, errlen, "out of memory");
        return RQ_ERR_NOMEM;
    }
    size_t nconf = 0;
    for (size_t c = 0; c < st->nconf; c++)
        if (o->conf < 0 || (size_t)o->conf == c) {
            want[c] = 1;
            nconf++;
        }
    rq_interface *ifc = NULL;
    plan *p = NULL;
    rq_overall *ov = NULL;
    rq_status rc = rq_interface_new(st, o->nthreads, &ifc, err, errlen);
    if (rc != RQ_OK) goto done;
    if ((rc = plan_new(st, ifc, want, &p, err, errlen)) != RQ_OK) goto done;
    double t1 = now_s();
    rq_overall_method method = o->method;
    if (method == RQ_OVERALL_AUTO) method = p->npass <= o->exhaustive_max ? RQ_OVERALL_EXHAUSTIVE : RQ_OVERALL_SEARCH;
    if (method == RQ_OVERALL_EXHAUSTIVE && p->npass > EXHAUSTIVE_LIMIT) {
        snprintf(err, errlen,
                 "an exhaustive overall rating of %zu passenger seats (2^%zu distributions) is out of reach; "
                 "use the search",
                 p->npass, p->npass);
        rc = RQ_ERR_INPUT;
        goto done;
    }
    rc = RQ_ERR_NOMEM;
    if (!(ov = overall_new(p, nconf))) goto done;
    for (size_t c = 0, k = 0; c < st->nconf; c++)
        if (want[c]) ov->conf[k++] = c;
    ov->exhaustive = method == RQ_OVERALL_EXHAUSTIVE;
    /* The fresh solves are small (the interface size) and run on our own
     * threads: the BLAS's threads would only spin beside them. */
    int blas = rq_hess_blas_threads(1);
    rc = ov->exhaustive ? run_exhaustive(p, o, ov, err, errlen) : run_search(p, o, ov, err, errlen);
    if (blas > 0) rq_hess_blas_threads(blas);
    if (rc != RQ_OK) goto done;
    ov->stats.seconds = now_s() - t0;
    ov->stats.setup_seconds = t1 - t0;
    ov->stats.ns_per_distribution =
        ov->stats.distributions > 0 ? 1e9 * (ov->stats.seconds - ov->stats.setup_seconds) / ov->stats.distributions
                                    : 0.0;
    *out = ov;
    ov = NULL;
done:
    rq_overall_free(ov);
    plan_free(p);
    rq_interface_free(ifc);
    rq_free(want);
    if (rc == RQ_ERR_NOMEM && errlen && !err[0]) snprintf(err, errlen, "out of memory");
    return rc;
}

int rq_overall_interrupted(const rq_overall *ov) { return ov->interrupted; }
int rq_overall_exhaustive(const rq_overall *ov) { return ov->exhaustive; }
size_t rq_overall_passenger_count(const rq_overall *ov) { return ov->npass; }
size_t rq_overall_crew_count(const rq_overall *ov) { return ov->ncrew; }
size_t rq_overall_config_count(const rq_overall *ov) { return ov->nconf; }
size_t rq_overall_config(const rq_overall *ov, size_t k) { return ov->conf[k]; }

void rq_overall_get_row(const rq_overall *ov, size_t k, size_t n_p, rq_overall_row *row)
{
    *row = ov->row[k * (ov->npass + 1) + n_p];
}

void rq_overall_get_stats(const rq_overall *ov, rq_overall_stats *s) { *s = ov->stats; }

/* ---- internal: direct solves and the long Gray-code run ----------------------- */

static rq_status one_conf_plan(const rq_rt_study *st, const rq_interface *ifc, size_t conf, plan **p, char *err,
                               size_t errlen)
{
    unsigned char *want = rq_calloc(st->nconf + 1, 1);
    rq_status rc = RQ_ERR_NOMEM;
    if (want) {
        want[conf] = 1;
        rc = plan_new(st, ifc, want, p, err, errlen);
        rq_free(want);
    }
    if (rc == RQ_ERR_NOMEM && errlen && !err[0]) snprintf(err, errlen, "out of memory");
    return rc;
}

rq_status rq_overall_direct(const rq_study *st, const rq_interface *ifc, size_t conf, const unsigned char *occ_seat,
                            double *a_v, double *pi, char *err, size_t errlen)
{
    plan *p = NULL;
    work w;
    sbuf b = {0};
    unsigned char *occ = NULL;
    int have_w = 0;
    if (errlen) err[0] = '\0';
    rq_status rc = one_conf_plan(st, ifc, conf, &p, err, errlen);
    if (rc != RQ_OK) return rc;
    rc = RQ_ERR_NOMEM;
    occ = rq_calloc(p->npass + 1, 1);
    if (!occ || work_init(p, &w) != 0) goto done;
    have_w = 1;
    if (sbuf_init(p, p->mcols, &b) != 0) goto done;
    for (size_t s = 0; s < p->npass; s++) occ[s] = occ_seat[p->pass[s]] ? 1 : 0;
    if ((rc = fresh(p, conf, occ, p->mcols, &w, &b.s, err, errlen)) != RQ_OK) goto done;
    if (a_v)
        for (size_t s = 0; s < st->nseats; s++)
            a_v[s] = sqrt(seat_av2(p, &p->rs[s], st->seat[s].crew || occ_seat[s], b.s.rr, b.s.ri));
    *pi = rate_pi(p, &b.s, occ);
done:
    rq_free(b.mem);
    if (have_w) work_free(&w);
    rq_free(occ);
    plan_free(p);
    if (rc == RQ_ERR_NOMEM && errlen && !err[0]) snprintf(err, errlen, "out of memory");
    return rc;
}

rq_status rq_overall_gray_drift(const rq_study *st, const rq_interface *ifc, size_t conf, unsigned long long steps,
                                unsigned long long check_every, unsigned long long refactor_every, double *max_drift,
                                double *ns_update, char *err, size_t errlen)
{
    plan *p = NULL;
    work w;
    sbuf S = {0}, T = {0};
    unsigned char *occ = NULL;
    int have_w = 0;
    *max_drift = 0;
    if (ns_update) *ns_update = 0;
    if (errlen) err[0] = '\0';
    rq_status rc = one_conf_plan(st, ifc, conf, &p, err, errlen);
    if (rc != RQ_OK) return rc;
    rc = RQ_ERR_NOMEM;
    size_t m = p->npass;
    occ = rq_calloc(m + 1, 1);
    if (!occ || work_init(p, &w) != 0) goto done;
    have_w = 1;
    if (sbuf_init(p, 0, &S) != 0 || sbuf_init(p, 0, &T) != 0) goto done;
    if ((rc = fresh(p, conf, occ, 0, &w, &S.s, err, errlen)) != RQ_OK || m == 0) goto done;
    double tup = 0;
    unsigned long long period = m >= 63 ? 0 : 1ull << m;
    for (unsigned long long t = 1; t <= steps; t++) {
        unsigned long long u = period ? t % period : t;
        size_t s = u ? (size_t)__builtin_ctzll(u) : m - 1;
        if (s >= m) s = m - 1;
        int sign = occ[s] ? -1 : +1;
        occ[s] ^= 1;
        double t1 = now_s();
        if ((rc = change(p, conf, &S.s, s, sign, occ, &w, err, errlen)) != RQ_OK) goto done;
        tup += now_s() - t1;
        int checked = 0;
        if (check_every && t % check_every == 0) {
            if ((rc = fresh(p, conf, occ, 0, &w, &T.s, err, errlen)) != RQ_OK) goto done;
            double d = resp_diff(p, &S.s, &T.s), a = rate_pi(p, &S.s, occ), b = rate_pi(p, &T.s, occ);
            d = fmax(d, b > 0 ? fabs(a - b) / b : fabs(a - b));
            *max_drift = fmax(*max_drift, d);
            checked = 1;
        }
        if (refactor_every && t % refactor_every == 0) {
            if (!checked && (rc = fresh(p, conf, occ, 0, &w, &T.s, err, errlen)) != RQ_OK) goto done;
            sbuf x = S;
            S = T;
            T = x;
        }
    }
    if (ns_update && steps) *ns_update = 1e9 * tup / (double)steps;
    rc = RQ_OK;
done:
    rq_free(S.mem);
    rq_free(T.mem);
    if (have_w) work_free(&w);
    rq_free(occ);
    plan_free(p);
    if (rc == RQ_ERR_NOMEM && errlen && !err[0]) snprintf(err, errlen, "out of memory");
    return rc;
}

rq_status rq_overall_time_fresh(const rq_study *st, const rq_interface *ifc, size_t conf, size_t n,
                                unsigned long long seed, double *ns, double *checksum, char *err, size_t errlen)
{
    plan *p = NULL;
    work w;
    sbuf b = {0};
    unsigned char *occ = NULL;
    size_t *idx = NULL;
    int have_w = 0;
    *ns = 0;
    *checksum = 0;
    if (errlen) err[0] = '\0';
    rq_status rc = one_conf_plan(st, ifc, conf, &p, err, errlen);
    if (rc != RQ_OK) return rc;
    rc = RQ_ERR_NOMEM;
    occ = rq_calloc(p->npass + 1, 1);
    idx = rq_malloc((p->npass + 1) * sizeof *idx);
    if (!occ || !idx || work_init(p, &w) != 0) goto done;
    have_w = 1;
    if (sbuf_init(p, p->mcols, &b) != 0) goto done;
    uint64_t rng = seed;
    int blas = rq_hess_blas_threads(1);
    double t0 = now_s();
    for (size_t k = 0; k < n; k++) {
        size_t np = p->npass ? (size_t)(splitmix(&rng) % (uint64_t)(p->npass + 1)) : 0;
        random_occ(&rng, p->npass, np, occ, idx);
        if ((rc = fresh(p, conf, occ, p->mcols, &w, &b.s, err, errlen)) != RQ_OK) break;
        *checksum += rate_pi(p, &b.s, occ);
    }
    double t = now_s() - t0;
    if (blas > 0) rq_hess_blas_threads(blas);
    if (rc == RQ_ERR_NOMEM) goto done;
    if (rc == RQ_OK || n == 0) {
        rc = RQ_OK;
        *ns = n ? 1e9 * t / (double)n : 0.0;
    }
done:
    rq_free(b.mem);
    if (have_w) work_free(&w);
    rq_free(occ);
    rq_free(idx);
    plan_free(p);
    if (rc == RQ_ERR_NOMEM && errlen && !err[0]) snprintf(err, errlen, "out of memory");
    return rc;
}
