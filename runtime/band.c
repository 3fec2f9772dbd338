/*
 * band.c — a study rated over a rotor-speed band (docs/studies.md,
 * "Rotor-speed bands").
 *
 * The compiler evaluated the loads at every speed of the band with the
 * loads' rotor-speed param set to it (compiler/study.c, load_band): the
 * harmonics' frequencies follow the speed and the amplitudes are whatever
 * the loads file makes of the param (the nominal amplitudes unless an
 * amplitude is written in terms of it).  Here the band's harmonics of all
 * speeds form one list: one interface (rq_interface_new) holds the plant's
 * receptances at every band frequency from one frequency-response plan (the
 * Hessenberg reduction or the structural factors do not depend on
 * frequency), the networks are the study's compiled ones, and every
 * configuration costs one coupled solve per speed and harmonic.  Each
 * harmonic's solve is the one `rideq run` does at that frequency, so a band
 * point equals a run with the param set to that speed (tests/cli/band_run.sh).
 */
#include <math.h>
#include <stdio.h>
#include <string.h>

#include "mem.h"
#include "network.h"
#include "results.h"
#include "sparse.h"

static double pi_of(const rq_rt_study *st, const unsigned char *occ, const rq_seat_result *seat)
{
    double sum = 0;
    size_t nocc = 0;
    for (size_t s = 0; s < st->nseats; s++)
        if (occ[s]) {
            sum += seat[s].a_v * seat[s].a_v;
            nocc++;
        }
    return nocc ? sqrt(sum) / (double)nocc : 0.0;
}

rq_status rq_band_run(const rq_rt_study *st, const rq_run_options *o, rq_results *r, char *err, size_t errlen)
{
    const rq_rt_band *b = &st->band;
    if (!b->n) return RQ_OK;
    size_t nh = st->nh, N = b->n * nh, ns = st->nseats;
    int health = st->rating.purpose == RQ_PURPOSE_HEALTH;
    rq_rt_study view = *st;
    view.nh = N;
    view.h = b->h;
    rq_interface *ifc = NULL;
    rq_status rc = RQ_OK;
    rq_cplx *acc = rq_calloc(3 * N * ns + 1, sizeof *acc);
    if (!acc) return RQ_ERR_NOMEM;
    if (!o->monolithic && (rc = rq_interface_new(&view, o->nthreads, &ifc, err, errlen)) != RQ_OK) goto done;
    for (size_t c = 0; c < st->nconf; c++) {
        rq_conf_result *cr = &r->conf[c];
        if (cr->failure) continue;
        cr->band_pi = rq_calloc(b->n + 1, sizeof *cr->band_pi);
        cr->band_seat = rq_calloc(b->n * ns + 1, sizeof *cr->band_seat);
        cr->band_worst_seat = rq_calloc(ns + 1, sizeof *cr->band_worst_seat);
        if (health) cr->band_health = rq_calloc(b->n * ns + 1, sizeof *cr->band_health);
        if (!cr->band_pi || !cr->band_seat || !cr->band_worst_seat || (health && !cr->band_health)) {
            rc = RQ_ERR_NOMEM;
            goto done;
        }
        rq_eval_out eo = {acc, 1.0, 0, NULL, NULL};
        rc = o->monolithic ? rq_eval_monolithic(&view, c, r->occ, &eo, err, errlen)
                           : rq_eval_coupled(&view, ifc, c, r->occ, &eo, err, errlen);
        if (rc != RQ_OK) goto done; /* the message names the frequency */
        for (size_t k = 0; k < b->n; k++) {
            rq_rt_study sv = *st;
            sv.h = b->h + k * nh;
            rq_seat_result *row = cr->band_seat + k * ns;
            for (size_t s = 0; s < ns; s++) {
                if ((rc = rq_rate_seat(&sv, acc + 3 * (k * nh + N * s), row + s,
                                       health ? cr->band_health + k * ns + s : NULL)) != RQ_OK) {
                    snprintf(err, errlen, "seat '%s' at rotor speed %s = %.6g: the ISO rating failed", st->seat[s].name,
                             b->param, b->speed[k]);
                    goto done;
                }
                row[s].occupied = r->occ[s];
            }
            cr->band_pi[k] = pi_of(st, r->occ, row);
            if (cr->band_pi[k] > cr->band_pi[cr->band_worst_pi]) cr->band_worst_pi = k;
            for (size_t s = 0; s < ns; s++)
                if (row[s].a_v > cr->band_seat[cr->band_worst_seat[s] * ns + s].a_v) cr->band_worst_seat[s] = k;
        }
    }
    /* VDV_rel along the band: to the baseline at the same speed */
    const rq_conf_result *br = &r->conf[st->baseline];
    for (size_t c = 0; c < st->nconf && !br->failure; c++)
        for (size_t i = 0; i < b->n * ns && !r->conf[c].failure; i++) {
            double v0 = br->band_seat[i].vdv;
            r->conf[c].band_seat[i].vdv_rel = c == st->baseline ? 1.0 : v0 > 0 ? r->conf[c].band_seat[i].vdv / v0 : 0.0;
        }
    if (b->worst) {
        /* the rated values become the band's worst: each seat at the speed
         * of its largest a_v, the PI the largest over the band (VDV_rel is
         * then formed from these by the caller) */
        for (size_t c = 0; c < st->nconf; c++) {
            rq_conf_result *cr = &r->conf[c];
            if (cr->failure) continue;
            for (size_t s = 0; s < ns; s++) {
                size_t k = cr->band_worst_seat[s];
                cr->seat[s] = cr->band_seat[k * ns + s];
                if (health) cr->health[s] = cr->band_health[k * ns + s];
            }
            r->pi[c] = cr->band_pi[cr->band_worst_pi];
        }
    }
done:
    rq_interface_free(ifc);
    rq_free(acc);
    return rc;
}

/* Mass of a 1-D (or 3-D) network: the z translation r of every DOF in z,
 * r^T M r. */
static double net_mass_z(const rq_network *net)
{
    double m = 0;
    for (size_t i = 0; i < net->n; i++) {
        if (strcmp(net->dof_comp[i], "z") != 0) continue;
        for (size_t j = 0; j < net->n; j++)
            if (!strcmp(net->dof_comp[j], "z")) m += net->M[i + j * net->n];
    }
    return m;
}

/* Mass of a structural plant built from a network (compiler/plantc.c: its
 * first n channels are the DOFs "<node>.<dof>", V's identity part): r^T M r
 * with r the z translation of every node; -1 for a plant without a mass
 * matrix in physical coordinates (state-space and modal plants). */
static double plant_mass_z(const rq_plant *p)
{
    if (p->form == RQ_PLANT_SPARSE) return rq_sparse_mass_z(p->sp);
    if (p->form != RQ_PLANT_MCK || p->m < p->n) return -1;
    double *r = rq_calloc(p->n + 1, sizeof *r);
    if (!r) return -1;
    for (size_t j = 0; j < p->n; j++) {
        const char *dot = strrchr(p->in_name[j], '.');
        if (!dot || strcmp(dot, ".z") != 0) continue;
        for (size_t i = 0; i < p->n; i++) r[i] += p->V[i + j * p->n];
    }
    double m = 0;
    for (size_t j = 0; j < p->n; j++)
        for (size_t i = 0; i < p->n; i++) m += r[i] * p->M[i + j * p->n] * r[j];
    rq_free(r);
    return m;
}

void rq_study_masses(const rq_rt_study *st, const unsigned char *occ, double *plant, double *seats,
                     double *occupants)
{
    *plant = plant_mass_z(st->plant);
    *seats = 0;
    *occupants = 0;
    for (size_t s = 0; s < st->nseats; s++) {
        const rq_rt_seat *se = &st->seat[s];
        double me = se->empty.at.net ? net_mass_z(se->empty.at.net) : 0;
        *seats += me;
        if (se->has_occupant && (se->crew || !occ || occ[s])) *occupants += net_mass_z(se->occupied.at.net) - me;
    }
}
