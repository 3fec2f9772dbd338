/*
 * run.c — evaluate a study: every configuration at one seat occupancy, each
 * seat rated per ISO 2631-1, VDV relative to the baseline (paper Eq. 12).
 */
#include <math.h>
#include <stdio.h>
#include <string.h>

#include "frf.h"
#include "la_hess.h"
#include "contact.h"
#include "mem.h"
#include "psd.h"
#include "timesim.h"
#include "results.h"
#include "stability.h"

/* The health guidance (ISO 2631-1 Annex B) of a seat from its worst
 * axis's k-weighted a_w and VDV over exposure T (s): the zone and the
 * exposures the lower bounds of the B.1 and B.2 zones allow. */
rq_status rq_seat_health_assess(double aw, double vdv, double T, rq_seat_health *hl)
{
    rq_iso_health_zone z;
    rq_iso_health_zone_default(&z);
    rq_status rc = rq_iso_health_assess(&z, aw, vdv, T, &hl->h);
    if (rc != RQ_OK) return rc;
    hl->allowed_b1_s = aw > 0 ? z.ref_s * (z.b1_lower / aw) * (z.b1_lower / aw) : INFINITY;
    double q = vdv > 0 ? z.b2_lower / vdv : INFINITY;
    hl->allowed_b2_s = vdv > 0 ? T * q * q * q * q : INFINITY;
    return RQ_OK;
}

rq_status rq_rate_seat(const rq_rt_study *st, const rq_cplx *acc, rq_seat_result *r, rq_seat_health *hl)
{
    size_t nh = st->nh;
    double *re = rq_malloc_array(3 * nh + 1, sizeof *re), *im = rq_malloc_array(3 * nh + 1, sizeof *im);
    double *f = rq_malloc_array(nh + 1, sizeof *f);
    rq_iso_harmonic_axis ax[3];
    size_t nax = 0;
    size_t axis_of[3];
    rq_status rc = RQ_ERR_NOMEM;
    if (!re || !im || !f) goto done;
    for (size_t h = 0; h < nh; h++) f[h] = st->h[h].f_hz;
    for (size_t a = 0; a < 3; a++) {
        r->a_w[a] = 0;
        rq_weighting w;
        double k;
        if (rq_iso_axis_factor(st->rating.posture, st->rating.location, st->rating.purpose, (rq_axis)a, &w, &k, NULL) !=
            RQ_OK)
            continue;
        if (k == 0) continue;
        for (size_t h = 0; h < nh; h++) {
            re[a * nh + h] = creal(acc[a + 3 * h]);
            im[a * nh + h] = cimag(acc[a + 3 * h]);
        }
        ax[nax].weighting = w;
        ax[nax].k = k;
        ax[nax].re = re + a * nh;
        ax[nax].im = im + a * nh;
        axis_of[nax++] = a;
    }
    rq_iso_harmonic_result res;
    rc = rq_iso_rate_harmonic(nax, ax, nh, f, st->rating.exposure_s, 1.0, &res);
    if (rc != RQ_OK) goto done;
    for (size_t i = 0; i < nax; i++) r->a_w[axis_of[i]] = ax[i].k * res.axis[i].a_w;
    r->a_v = res.a_v;
    r->vdv = res.vdv_vector;
    r->crest_factor = res.crest_vector;
    /* comfort classes (Annex C) for comfort only; health gets Annex B */
    r->ncomfort = st->rating.purpose == RQ_PURPOSE_COMFORT ? rq_iso_comfort_classes(r->a_v, r->comfort) : 0;
    if (hl && st->rating.purpose == RQ_PURPOSE_HEALTH) {
        /* the worst axis's k-weighted a_w and VDV (ISO 2631-1 7.2.2) */
        double aw = 0, vdv = 0;
        for (size_t i = 0; i < nax; i++) {
            aw = fmax(aw, ax[i].k * res.axis[i].a_w);
            vdv = fmax(vdv, ax[i].k * res.axis[i].vdv);
        }
        if ((rc = rq_seat_health_assess(aw, vdv, st->rating.exposure_s, hl)) != RQ_OK) goto done;
    }
done:
    rq_free(re);
    rq_free(im);
    rq_free(f);
    return rc;
}

/* ---- running a study ---------------------------------------------------- */

static void attach_free(rq_rt_attach *a)
{
    rq_free(a->name);
    rq_network_free(a->net);
    rq_free(a->chan);
    rq_free(a->pout);
    memset(a, 0, sizeof *a);
}

/* The study owns its plant, networks and names (runtime/study.h). */
void rq_rt_study_free(rq_rt_study *st)
{
    if (!st) return;
    rq_free(st->name);
    rq_plant_free(st->plant);
    for (size_t h = 0; h < st->nh; h++) {
        rq_free(st->h[h].in);
        rq_free(st->h[h].amp);
    }
    rq_free(st->h);
    for (size_t h = 0; h < st->band.n * st->nh && st->band.h; h++) {
        rq_free(st->band.h[h].in);
        rq_free(st->band.h[h].amp);
    }
    rq_free(st->band.h);
    rq_free(st->band.speed);
    rq_free(st->band.percent);
    rq_free(st->band.param);
    for (size_t s = 0; s < st->nseats; s++) {
        rq_free(st->seat[s].name);
        attach_free(&st->seat[s].empty.at);
        attach_free(&st->seat[s].occupied.at);
    }
    rq_free(st->seat);
    for (size_t k = 0; k < rq_study_nsta(st); k++) rq_free(st->station[k].name);
    for (size_t k = 0; k < st->ncontacts; k++) rq_free(st->contact[k].source);
    rq_free(st->contact);
    rq_free(st->station);
    if (st->crit) {
        rq_free(st->crit->name);
        rq_free(st->crit->limit);
        rq_free(st->crit);
    }
    for (size_t c = 0; c < st->nconf; c++) {
        rq_free(st->conf[c].name);
        for (size_t d = 0; d < st->conf[c].ndev; d++) attach_free(&st->conf[c].dev[d]);
        rq_free(st->conf[c].dev);
        for (size_t d = 0; d < st->conf[c].nact; d++) rq_active_free(&st->conf[c].act[d]);
        rq_free(st->conf[c].act);
    }
    rq_free(st->conf);
    rq_free(st->eval_occ);
    if (st->th) {
        rq_free(st->th->in);
        rq_free(st->th->F);
        rq_free(st->th);
    }
    if (st->psd) {
        rq_free(st->psd->in);
        rq_free(st->psd->f);
        rq_free(st->psd->S);
        rq_free(st->psd);
    }
    rq_free(st);
}

void rq_study_free(rq_study *st) { rq_rt_study_free(st); }

void rq_run_options_init(rq_run_options *o)
{
    memset(o, 0, sizeof *o);
}

const char *rq_study_name(const rq_study *st) { return st->name; }
size_t rq_study_seat_count(const rq_study *st) { return st->nseats; }
const char *rq_study_seat_name(const rq_study *st, size_t i) { return i < st->nseats ? st->seat[i].name : NULL; }
int rq_study_seat_is_crew(const rq_study *st, size_t i) { return i < st->nseats && st->seat[i].crew; }
size_t rq_study_config_count(const rq_study *st) { return st->nconf; }
const char *rq_study_config_name(const rq_study *st, size_t c) { return c < st->nconf ? st->conf[c].name : NULL; }
size_t rq_study_baseline(const rq_study *st) { return st->baseline; }
size_t rq_study_harmonic_count(const rq_study *st) { return st->nh; }
double rq_study_harmonic_hz(const rq_study *st, size_t h) { return h < st->nh ? st->h[h].f_hz : 0.0; }
int rq_study_wants_overall(const rq_study *st) { return st->eval_overall; }

long rq_study_find_seat(const rq_study *st, const char *name)
{
    for (size_t i = 0; i < st->nseats; i++)
        if (!strcmp(st->seat[i].name, name)) return (long)i;
    return -1;
}

void rq_results_free(rq_results *r)
{
    if (!r) return;
    for (size_t c = 0; r->conf && c < r->nconf; c++) {
        rq_free(r->conf[c].seat);
        rq_free(r->conf[c].acc);
        rq_free(r->conf[c].sta);
        rq_free(r->conf[c].floor_z);
        rq_free(r->conf[c].contact);
        rq_free(r->conf[c].sc);
        rq_free(r->conf[c].cacc);
        rq_free(r->conf[c].failure);
        rq_free(r->conf[c].health);
        rq_free(r->conf[c].band_pi);
        rq_free(r->conf[c].band_seat);
        rq_free(r->conf[c].band_health);
        rq_free(r->conf[c].band_worst_seat);
        rq_free(r->conf[c].stab);
        rq_free(r->conf[c].hoc_f);
    }
    rq_free(r->conf);
    rq_psd_result_free(r->psd);
    rq_th_result_free(r->th);
    rq_free(r->poles);
    rq_free(r->occ);
    rq_free(r->pi);
    rq_free(r);
}

/* The plant's poles near the harmonics and the unstable/marginal ones (a
 * free helicopter has rigid-body and flight-mechanics poles there: they are
 * reported, not refused). */
static rq_status plant_poles(const rq_rt_study *st, const rq_interface *ifc, rq_results *r)
{
    size_t n = st->plant->form == RQ_PLANT_SS ? st->plant->n : 2 * st->plant->n, np = 0;
    rq_cplx *p = NULL;
    double *re = NULL, *im = NULL;
    double *w = rq_malloc_array(st->nh + 1, sizeof *w);
    rq_status rc = RQ_ERR_NOMEM;
    if (!w) goto done;
    if (ifc && ifc->plan) {
        /* the interface's plan already holds the reduced plant */
        if ((rc = rq_frf_plan_poles(ifc->plan, &np, &re, &im)) != RQ_OK) goto done;
    } else {
        p = rq_malloc_array(n + 1, sizeof *p);
        re = rq_malloc_array(n + 1, sizeof *re);
        im = rq_malloc_array(n + 1, sizeof *im);
        if (!p || !re || !im) goto done;
        np = rq_plant_poles(st->plant, p, n, &rc);
        if (rc != RQ_OK) goto done;
        for (size_t k = 0; k < np; k++) {
            re[k] = creal(p[k]);
            im[k] = cimag(p[k]);
        }
    }
    for (size_t h = 0; h < st->nh; h++) w[h] = 2 * M_PI * st->h[h].f_hz;
    /* Marginal: |Re| within 1e-7 of the largest |lambda|.  A rigid-body mode
     * is a double zero (a Jordan block), which eigensolvers return as a pair
     * of size about sqrt(eps) |lambda|_max; 1e-7 sits above that (1.5e-8)
     * and far below any physical damping. */
    double big = 0;
    for (size_t k = 0; k < np; k++) big = fmax(big, hypot(re[k], im[k]));
    rc = rq_frf_pole_report(np, re, im, st->nh, w, 0.05, 1e-7 * big + 1e-12, &r->npoles, &r->poles);
    for (size_t k = 0; rc == RQ_OK && k < r->npoles; k++) {
        if (r->poles[k].flags & RQ_POLE_UNSTABLE) r->nunstable++;
        if (r->poles[k].flags & RQ_POLE_MARGINAL) r->nmarginal++;
    }
done:
    rq_free(p);
    rq_free(re);
    rq_free(im);
    rq_free(w);
    return rc;
}

/* Active devices of configuration c (issue 23): the closed-loop poles when
 * a controller closes a loop, refused (RQ_ERR_NUMERIC, naming the device
 * and the pole) when the loop has an unstable pole beyond the plant's own
 * (a free helicopter's flight mechanics, which the plant's report states);
 * the storage of the harmonic optimal control's forces. */
static rq_status active_prepare(const rq_rt_study *st, size_t c, rq_results *r, char *err, size_t errlen)
{
    rq_conf_result *cr = &r->conf[c];
    if ((cr->nhoc = rq_conf_hoc_count(st, c)) &&
        !(cr->hoc_f = rq_calloc(cr->nhoc * st->nh + 1, sizeof *cr->hoc_f)))
        return RQ_ERR_NOMEM;
    if (!rq_conf_has_loop(st, c)) return RQ_OK;
    if (!(cr->stab = rq_calloc(1, sizeof *cr->stab))) return RQ_ERR_NOMEM;
    rq_status rc = rq_closed_loop_poles(st, c, r->occ, cr->stab, err, errlen);
    if (rc != RQ_OK) return rc;
    const rq_stability *sb = cr->stab;
    if (sb->nunstable > r->nunstable) {
        char devs[256];
        size_t off = 0;
        devs[0] = '\0';
        for (size_t d = 0; d < st->conf[c].nact && off < sizeof devs; d++)
            if (st->conf[c].act[d].kind == RQ_DEV_SS)
                off += (size_t)snprintf(devs + off, sizeof devs - off, "%s'%s'", off ? ", " : "", st->conf[c].act[d].name);
        snprintf(err, errlen,
                 "the closed loop with active device %s is unstable: pole %.6g %c %.6gj (%.6g Hz, "
                 "growing at %.6g 1/s; %zu unstable closed-loop poles, the plant alone has %zu)",
                 devs, sb->worst_re, '+', sb->worst_im, sb->worst_im / (2 * M_PI), sb->worst_re,
                 sb->nunstable, r->nunstable);
        return RQ_ERR_NUMERIC;
    }
    return RQ_OK;
}

rq_status rq_study_run(const rq_study *st, const rq_run_options *o, rq_results **out, char *err, size_t errlen)
{
    rq_run_options dflt;
    if (!o) {
        rq_run_options_init(&dflt);
        o = &dflt;
    }
    *out = NULL;
    if (errlen) err[0] = '\0';
    rq_status rc = RQ_ERR_NOMEM;
    rq_interface *ifc = NULL;
    rq_results *r = rq_calloc(1, sizeof *r);
    if (!r) return RQ_ERR_NOMEM;
    r->st = st;
    r->monolithic = o->monolithic;
    r->occ = rq_malloc(st->nseats + 1);
    r->conf = rq_calloc(st->nconf + 1, sizeof *r->conf);
    r->nconf = st->nconf;
    r->pi = rq_calloc(st->nconf + 1, sizeof *r->pi);
    if (!r->occ || !r->conf || !r->pi) goto fail;
    const unsigned char *want = o->occupied ? o->occupied : st->eval_occ;
    for (size_t s = 0; s < st->nseats; s++) r->occ[s] = st->seat[s].crew || !want || want[s];
    if (st->psd || st->th) {
        /* random loads (runtime/psd.c) and load time histories
         * (runtime/timesim.c): the same coupled solve over frequencies */
        for (size_t c = 0; c < st->nconf; c++) {
            rq_conf_result *cr = &r->conf[c];
            cr->name = st->conf[c].name;
            cr->seat = rq_calloc(st->nseats + 1, sizeof *cr->seat);
            cr->acc = rq_calloc(1, sizeof *cr->acc);
            cr->sta = rq_calloc(1, sizeof *cr->sta);
            if (!cr->seat || !cr->acc || !cr->sta) goto nomem;
            if (st->rating.purpose == RQ_PURPOSE_HEALTH && !(cr->health = rq_calloc(st->nseats + 1, sizeof *cr->health)))
                goto nomem;
        }
        if ((rc = st->psd ? rq_psd_run(st, o, r, err, errlen) : rq_timesim_run(st, o, r, err, errlen)) != RQ_OK)
            goto fail;
        if ((rc = plant_poles(st, NULL, r)) != RQ_OK) goto fail;
        goto relative;
    }
    if (!o->monolithic && (rc = rq_interface_new(st, o->nthreads, &ifc, err, errlen)) != RQ_OK) {
        /* nothing is evaluated, but the plant's poles still say why */
        if (rc != RQ_ERR_NUMERIC || !o->keep_partial) goto fail;
        for (size_t c = 0; c < st->nconf; c++) {
            r->conf[c].name = st->conf[c].name;
            if (!(r->conf[c].failure = rq_strdup(errlen && err[0] ? err : "numerical failure"))) goto nomem;
        }
        r->nfailed = st->nconf;
        if ((rc = plant_poles(st, NULL, r)) != RQ_OK) goto fail;
        *out = r;
        return RQ_ERR_NUMERIC;
    }
    if ((rc = plant_poles(st, ifc, r)) != RQ_OK) goto fail;
    for (size_t c = 0; c < st->nconf; c++) {
        rq_conf_result *cr = &r->conf[c];
        cr->name = st->conf[c].name;
        cr->seat = rq_calloc(st->nseats + 1, sizeof *cr->seat);
        cr->acc = rq_calloc(3 * st->nh * st->nseats + 1, sizeof *cr->acc);
        cr->sta = rq_calloc(3 * st->nh * rq_study_nsta(st) + 1, sizeof *cr->sta);
        cr->floor_z = rq_calloc(st->nh * st->nseats + 1, sizeof *cr->floor_z);
        cr->contact = rq_calloc(st->ncontacts + 1, sizeof *cr->contact);
        cr->sc = rq_calloc(st->nseats + 1, sizeof *cr->sc);
        cr->cacc = rq_calloc(3 * st->nh * st->ncontacts + 1, sizeof *cr->cacc);
        if (st->rating.purpose == RQ_PURPOSE_HEALTH && !(cr->health = rq_calloc(st->nseats + 1, sizeof *cr->health))) {
            rc = RQ_ERR_NOMEM;
            goto fail;
        }
        if (!cr->seat || !cr->acc || !cr->sta || !cr->floor_z || !cr->contact || !cr->sc || !cr->cacc) {
            rc = RQ_ERR_NOMEM;
            goto fail;
        }
        rq_eval_out eo = {cr->acc, 1.0, 0, cr->sta, cr->floor_z};
        rc = active_prepare(st, c, r, err, errlen); /* closed-loop stability, the forces' storage (issue 23) */
        if (rc == RQ_OK)
            rc = o->monolithic ? rq_eval_monolithic_hoc(st, c, r->occ, &eo, cr->hoc_f, err, errlen)
                               : rq_eval_coupled_hoc(st, ifc, c, r->occ, &eo, cr->hoc_f, err, errlen);
        if (rc == RQ_ERR_NUMERIC && o->keep_partial) {
            if (!(cr->failure = rq_strdup(errlen && err[0] ? err : "numerical failure"))) goto nomem;
            r->nfailed++;
            if (errlen) err[0] = '\0';
            continue;
        }
        if (rc != RQ_OK) goto fail;
        cr->rcond_min = eo.rcond_min;
        cr->rcond_f_hz = st->nh ? st->h[eo.rcond_h].f_hz : 0;
        double sum = 0;
        size_t nocc = 0;
        for (size_t s = 0; s < st->nseats; s++) {
            rq_seat_result *sr = &cr->seat[s];
            if ((rc = rq_rate_seat(st, cr->acc + 3 * st->nh * s, sr, cr->health ? cr->health + s : NULL)) != RQ_OK) {
                snprintf(err, errlen, "seat '%s': the ISO rating failed", st->seat[s].name);
                goto fail;
            }
            sr->occupied = r->occ[s];
        }
        if ((rc = rq_contact_rate(r, c)) != RQ_OK) {
            snprintf(err, errlen, "configuration '%s': the contact points' ISO rating failed", st->conf[c].name);
            goto fail;
        }
        for (size_t s = 0; s < st->nseats; s++) {
            if (!r->occ[s]) continue;
            double v = rq_contact_pi_value(r, c, s); /* the seat surface's a_v unless rating: {pi: ...} */
            sum += v * v;
            nocc++;
        }
        r->pi[c] = nocc ? sqrt(sum) / (double)nocc : 0.0;
        cr->pi_nominal = r->pi[c];
    }
    /* the rotor-speed band (runtime/band.c); with rotor_speed: worst the
     * ratings above become the band's worst before VDV_rel is formed */
    if ((rc = rq_band_run(st, o, r, err, errlen)) != RQ_OK) goto fail;
relative:
    /* VDV relative to the baseline at the same seat (paper Eq. 12); none
     * when the baseline itself failed */
    for (size_t c = 0; c < st->nconf && !r->conf[st->baseline].failure; c++)
        for (size_t s = 0; s < st->nseats && !r->conf[c].failure; s++) {
            double v0 = r->conf[st->baseline].seat[s].vdv;
            r->conf[c].seat[s].vdv_rel = c == st->baseline ? 1.0 : v0 > 0 ? r->conf[c].seat[s].vdv / v0 : 0.0;
        }
    rq_interface_free(ifc);
    *out = r;
    if (r->nfailed) {
        /* err: the first failure */
        for (size_t c = 0; c < st->nconf; c++)
            if (r->conf[c].failure) {
                snprintf(err, errlen, "%s", r->conf[c].failure);
                break;
            }
        return RQ_ERR_NUMERIC;
    }
    return RQ_OK;
nomem:
    rc = RQ_ERR_NOMEM;
fail:
    rq_interface_free(ifc);
    rq_results_free(r);
    if (rc == RQ_OK) rc = RQ_ERR_NUMERIC;
    if (rc == RQ_ERR_NOMEM && errlen) snprintf(err, errlen, "out of memory");
    return rc;
}

void rq_results_seat(const rq_results *r, size_t conf, size_t seat, rq_seat_rating *out)
{
    *out = r->conf[conf].seat[seat];
}

void rq_results_acc(const rq_results *r, size_t conf, size_t seat, size_t h, int axis, double *re, double *im)
{
    rq_cplx a = r->conf[conf].acc[(size_t)axis + 3 * (h + seat * r->st->nh)];
    *re = creal(a);
    *im = cimag(a);
}

double rq_results_pi(const rq_results *r, size_t conf) { return r->pi[conf]; }
int rq_results_complete(const rq_results *r) { return r->nfailed == 0; }
const char *rq_results_failure(const rq_results *r, size_t conf)
{
    return conf < r->st->nconf ? r->conf[conf].failure : NULL;
}
double rq_results_rcond(const rq_results *r, size_t conf) { return r->conf[conf].rcond_min; }
