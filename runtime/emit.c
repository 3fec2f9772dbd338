/*
 * emit.c — a study's results as results.json (schemas/results.schema.json),
 * seats.csv, harmonics.csv (runtime/emit_harmonics.c) and a text table; with the overall rating attached
 * (rq_results_set_overall) also results.json's "overall" rows (paper Eq.
 * 16 per configuration and n_p), overall.csv and the per-n_p most and least
 * comfortable seat sets in the table.  Numbers are written with 17
 * significant digits; files are written atomically (temp file + rename).
 */
#include <errno.h>
#include <math.h>
#include <stdio.h>
#include <string.h>
#include <sys/stat.h>
#include <unistd.h>

#include "atomic.h"
#include "emit_active.h"
#include "emit_band.h"
#include "emit_contact.h"
#include "emit_psd.h"
#include "timesim.h"
#include "emit_harmonics.h"
#include "enumerate.h"
#include "frf.h"
#include "jsonw.h"
#include "mem.h"
#include "plant.h"
#include "results.h"

static const char axis_name[3] = {'x', 'y', 'z'};

static void json_seat(rq_jsonw *w, const rq_results *r, size_t c, size_t s)
{
    const rq_rt_study *st = r->st;
    const rq_seat_result *sr = &r->conf[c].seat[s];
    rq_jsonw_obj_begin(w);
    rq_jsonw_kbool(w, "occupied", sr->occupied);
    rq_jsonw_kstr(w, "role", st->seat[s].crew ? "crew" : "passenger");
    rq_jsonw_key(w, "a_w");
    rq_jsonw_obj_begin(w);
    for (int a = 0; a < 3; a++) {
        char k[2] = {axis_name[a], 0};
        rq_jsonw_knum(w, k, sr->a_w[a]);
    }
    rq_jsonw_obj_end(w);
    rq_jsonw_knum(w, "a_v", sr->a_v);
    if (st->rating.purpose == RQ_PURPOSE_COMFORT) { /* health: Annex B below instead */
        rq_jsonw_key(w, "comfort");
        rq_jsonw_arr_begin(w, 1);
        for (int i = 0; i < sr->ncomfort; i++) rq_jsonw_str(w, sr->comfort[i]);
        rq_jsonw_arr_end(w);
    }
    rq_jsonw_knum(w, "vdv", sr->vdv);
    if (!r->conf[st->baseline].failure) rq_jsonw_knum(w, "vdv_rel", sr->vdv_rel);
    else { /* a partial result without its baseline */
        rq_jsonw_key(w, "vdv_rel");
        rq_jsonw_null(w);
    }
    rq_jsonw_knum(w, "crest_factor", sr->crest_factor);
    rq_jsonw_key(w, "acceleration");
    rq_jsonw_obj_begin(w);
    for (int a = 0; a < 3; a++) {
        char k[2] = {axis_name[a], 0};
        rq_jsonw_key(w, k);
        rq_jsonw_obj_begin(w);
        rq_jsonw_key(w, "re");
        rq_jsonw_arr_begin(w, 1);
        for (size_t h = 0; h < st->nh; h++) rq_jsonw_num(w, creal(r->conf[c].acc[(size_t)a + 3 * (h + s * st->nh)]));
        rq_jsonw_arr_end(w);
        rq_jsonw_key(w, "im");
        rq_jsonw_arr_begin(w, 1);
        for (size_t h = 0; h < st->nh; h++) rq_jsonw_num(w, cimag(r->conf[c].acc[(size_t)a + 3 * (h + s * st->nh)]));
        rq_jsonw_arr_end(w);
        rq_jsonw_obj_end(w);
    }
    rq_jsonw_obj_end(w);
    rq_emit_seat_levels_json(w, r, c, s);
    rq_emit_seat_extra_json(w, r, c, s);
    rq_emit_seat_contact_json(w, r, c, s);
    rq_jsonw_obj_end(w);
}

/* The passenger seats of a set (crew omitted: always seated). */
static void json_seatset(rq_jsonw *w, const rq_rt_study *st, const unsigned char *set)
{
    rq_jsonw_arr_begin(w, 1);
    for (size_t s = 0; s < st->nseats; s++)
        if (set[s] && !st->seat[s].crew) rq_jsonw_str(w, st->seat[s].name);
    rq_jsonw_arr_end(w);
}

/* "overall_method" (how the rows were obtained) and "overall": per
 * configuration, one row per passenger count (paper Eq. 14-16). */
static void json_overall(rq_jsonw *w, const rq_results *r)
{
    const rq_rt_study *st = r->st;
    const rq_overall *ov = r->overall;
    rq_overall_stats t;
    rq_overall_get_stats(ov, &t);
    int ex = rq_overall_exhaustive(ov);
    rq_jsonw_key(w, "overall_method");
    rq_jsonw_obj_begin(w);
    rq_jsonw_kstr(w, "method", ex ? "exhaustive" : "local search");
    rq_jsonw_kbool(w, "exhaustive", ex);
    rq_jsonw_kint(w, "passenger_seats", (long long)rq_overall_passenger_count(ov));
    rq_jsonw_kint(w, "crew", (long long)rq_overall_crew_count(ov));
    rq_jsonw_knum(w, "distributions", t.distributions);
    rq_jsonw_kint(w, "refactor_period", (long long)t.refactor_period);
    rq_jsonw_kint(w, "drift_checks", (long long)t.drift_checks);
    rq_jsonw_knum(w, "max_drift", t.max_drift);
    rq_jsonw_obj_end(w);
    rq_jsonw_key(w, "overall");
    rq_jsonw_obj_begin(w);
    for (size_t k = 0; k < rq_overall_config_count(ov); k++) {
        rq_jsonw_key(w, st->conf[rq_overall_config(ov, k)].name);
        rq_jsonw_arr_begin(w, 0);
        for (size_t n = 0; n <= rq_overall_passenger_count(ov); n++) {
            rq_overall_row row;
            rq_overall_get_row(ov, k, n, &row);
            rq_jsonw_obj_begin(w);
            rq_jsonw_kint(w, "n_p", (long long)row.n_p);
            rq_jsonw_kint(w, "distributions", (long long)row.distributions);
            rq_jsonw_knum(w, "pi_min", row.pi_min);
            rq_jsonw_knum(w, "pi_max", row.pi_max);
            rq_jsonw_key(w, "seats_min");
            json_seatset(w, st, row.seats_min);
            rq_jsonw_key(w, "seats_max");
            json_seatset(w, st, row.seats_max);
            rq_jsonw_knum(w, "pi_mean", row.pi_mean);
            rq_jsonw_knum(w, "pi_std", row.pi_std);
            rq_jsonw_kbool(w, "exhaustive", row.exhaustive);
            rq_jsonw_obj_end(w);
        }
        rq_jsonw_arr_end(w);
    }
    rq_jsonw_obj_end(w);
}

void rq_results_set_overall(rq_results *r, const rq_overall *ov) { r->overall = ov; }

void rq_results_set_overrides(rq_results *r, size_t n, const char *const *paths, const double *values)
{
    r->noverrides = paths && values ? n : 0;
    r->override_path = paths;
    r->override_value = values;
}

/* The highest harmonic of the study, its rotor-speed band's included. */
static double study_top_harmonic_hz(const rq_rt_study *st)
{
    double fh = 0;
    for (size_t h = 0; h < st->nh; h++) fh = fmax(fh, st->h[h].f_hz);
    for (size_t h = 0; h < st->band.n * st->nh; h++) fh = fmax(fh, st->band.h[h].f_hz);
    return fh;
}

/* "plant_truncation" of a modal plant (docs/theory.md, "Residual
 * flexibility"): the highest retained mode against the highest harmonic
 * and each channel's captured share of its static flexibility. */
static void emit_truncation_json(rq_jsonw *w, const rq_rt_study *st)
{
    rq_plant_trunc t;
    const rq_plant *p = st->plant;
    rq_plant_truncation(p, study_top_harmonic_hz(st), &t);
    if (!t.modal) return;
    rq_jsonw_key(w, "plant_truncation");
    rq_jsonw_obj_begin(w);
    rq_jsonw_kint(w, "modes", (long long)p->n);
    rq_jsonw_knum(w, "highest_mode_hz", t.f_top_hz);
    rq_jsonw_knum(w, "highest_harmonic_hz", t.f_harm_hz);
    rq_jsonw_knum(w, "harmonic_to_mode", t.f_top_hz > 0 ? t.f_harm_hz / t.f_top_hz : 0.0);
    rq_jsonw_knum(w, "frequency_fraction", RQ_MODAL_FREQ_FRACTION);
    rq_jsonw_kbool(w, "residual", t.residual);
    rq_jsonw_knum(w, "share_min", RQ_MODAL_SHARE_MIN);
    if (t.has_share) {
        rq_jsonw_key(w, "static_share");
        rq_jsonw_obj_begin(w);
        for (size_t c = 0; c < p->m; c++) rq_jsonw_knum(w, p->in_name[c], rq_plant_static_share(p, c));
        rq_jsonw_obj_end(w);
    }
    rq_jsonw_key(w, "warnings");
    rq_jsonw_arr_begin(w, 0);
    if (t.freq_warn) rq_jsonw_str(w, "harmonics");
    if (t.nlow) rq_jsonw_str(w, "static_share");
    rq_jsonw_arr_end(w);
    rq_jsonw_obj_end(w);
}

/* Returns 0, or -1 when a non-finite number would have been written. */
static int write_json(const rq_results *r, FILE *out)
{
    const rq_rt_study *st = r->st;
    rq_jsonw w;
    rq_jsonw_init(&w, out);
    rq_jsonw_obj_begin(&w);
    rq_jsonw_kstr(&w, "rideq", rq_version());
    rq_jsonw_kstr(&w, "study", st->name);
    rq_jsonw_kstr(&w, "plant", st->plant->name);
    rq_jsonw_kstr(&w, "method", r->monolithic ? "monolithic" : "interface");
    rq_jsonw_kstr(&w, "baseline", st->conf[st->baseline].name);
    rq_emit_model_json(&w, r);
    if (r->nfailed) {
        /* a partial result: the configurations that could not be evaluated
         * and why; "configurations" holds only the others */
        rq_jsonw_kbool(&w, "complete", 0);
        rq_jsonw_key(&w, "failures");
        rq_jsonw_arr_begin(&w, 0);
        for (size_t c = 0; c < st->nconf; c++) {
            if (!r->conf[c].failure) continue;
            rq_jsonw_obj_begin(&w);
            rq_jsonw_kstr(&w, "configuration", st->conf[c].name);
            rq_jsonw_kstr(&w, "error", r->conf[c].failure);
            rq_jsonw_obj_end(&w);
        }
        rq_jsonw_arr_end(&w);
    }
    rq_jsonw_key(&w, "rating");
    rq_jsonw_obj_begin(&w);
    rq_jsonw_kstr(&w, "posture", rq_iso_posture_name(st->rating.posture));
    rq_jsonw_kstr(&w, "location", rq_iso_location_name(st->rating.location));
    rq_jsonw_kstr(&w, "purpose", rq_iso_purpose_name(st->rating.purpose));
    rq_jsonw_knum(&w, "exposure_s", st->rating.exposure_s);
    rq_jsonw_obj_end(&w);
    rq_jsonw_key(&w, "harmonics_hz");
    rq_jsonw_arr_begin(&w, 1);
    for (size_t h = 0; h < st->nh; h++) rq_jsonw_num(&w, st->h[h].f_hz);
    rq_jsonw_arr_end(&w);
    rq_jsonw_key(&w, "plant_poles");
    rq_jsonw_obj_begin(&w);
    rq_jsonw_kint(&w, "unstable", (long long)r->nunstable);
    rq_jsonw_kint(&w, "marginal", (long long)r->nmarginal);
    rq_jsonw_key(&w, "near_harmonics");
    rq_jsonw_arr_begin(&w, 0);
    for (size_t k = 0; k < r->npoles; k++) {
        const rq_frf_pole_note *pn = &r->poles[k];
        if (!(pn->flags & RQ_POLE_NEAR)) continue;
        rq_jsonw_obj_begin(&w);
        rq_jsonw_knum(&w, "frequency_hz", pn->freq_hz);
        rq_jsonw_knum(&w, "damping_ratio", pn->zeta);
        rq_jsonw_knum(&w, "harmonic_hz", st->h[pn->near].f_hz);
        rq_jsonw_knum(&w, "relative_distance", pn->dist);
        rq_jsonw_obj_end(&w);
    }
    rq_jsonw_arr_end(&w);
    rq_jsonw_obj_end(&w);
    emit_truncation_json(&w, st);
    rq_emit_psd_json(&w, r);
    rq_jsonw_key(&w, "seats");
    rq_jsonw_arr_begin(&w, 0);
    for (size_t s = 0; s < st->nseats; s++) {
        rq_jsonw_obj_begin(&w);
        rq_jsonw_kstr(&w, "name", st->seat[s].name);
        rq_jsonw_kstr(&w, "role", st->seat[s].crew ? "crew" : "passenger");
        if (st->seat[s].has_at) {
            rq_jsonw_key(&w, "at");
            rq_jsonw_numarr(&w, st->seat[s].at, 2, 1);
        }
        rq_emit_seat_states_json(&w, &st->seat[s]);
        rq_jsonw_obj_end(&w);
    }
    rq_jsonw_arr_end(&w);
    rq_emit_stations_json(&w, st);
    rq_jsonw_key(&w, "configurations");
    rq_jsonw_obj_begin(&w);
    for (size_t c = 0; c < st->nconf; c++) {
        if (r->conf[c].failure) continue;
        rq_jsonw_key(&w, st->conf[c].name);
        rq_jsonw_obj_begin(&w);
        rq_jsonw_key(&w, "devices");
        rq_jsonw_arr_begin(&w, 1);
        for (size_t d = 0; d < st->conf[c].ndev; d++) rq_jsonw_str(&w, st->conf[c].dev[d].name);
        for (size_t d = 0; d < st->conf[c].nact; d++) rq_jsonw_str(&w, st->conf[c].act[d].name);
        rq_jsonw_arr_end(&w);
        rq_emit_conf_active_json(&w, r, c);
        rq_jsonw_knum(&w, "pi", r->pi[c]);
        rq_emit_conf_band_json(&w, r, c);
        rq_jsonw_knum(&w, "rcond_min", r->conf[c].rcond_min);
        rq_jsonw_knum(&w, "rcond_min_hz", r->conf[c].rcond_f_hz);
        rq_jsonw_key(&w, "seats");
        rq_jsonw_obj_begin(&w);
        for (size_t s = 0; s < st->nseats; s++) {
            rq_jsonw_key(&w, st->seat[s].name);
            json_seat(&w, r, c, s);
        }
        rq_jsonw_obj_end(&w);
        rq_emit_conf_stations_json(&w, r, c);
        rq_emit_conf_psd_json(&w, r, c);
        rq_jsonw_obj_end(&w);
    }
    rq_jsonw_obj_end(&w);
    if (r->overall) json_overall(&w, r);
    if (r->noverrides) {
        rq_jsonw_key(&w, "overrides");
        rq_jsonw_arr_begin(&w, 0);
        for (size_t k = 0; k < r->noverrides; k++) {
            rq_jsonw_obj_begin(&w);
            rq_jsonw_kstr(&w, "path", r->override_path[k]);
            rq_jsonw_knum(&w, "value", r->override_value[k]);
            rq_jsonw_obj_end(&w);
        }
        rq_jsonw_arr_end(&w);
    }
    rq_jsonw_obj_end(&w);
    rq_jsonw_end(&w);
    return w.nonfinite ? -1 : 0;
}

void rq_results_print_json(const rq_results *r, FILE *out) { write_json(r, out); }


static void write_csv(const rq_results *r, FILE *f)
{
    const rq_rt_study *st = r->st;
    fprintf(f, "configuration,seat,role,occupied,a_w_x,a_w_y,a_w_z,a_v,comfort,vdv,vdv_rel,crest_factor\n");
    for (size_t c = 0; c < st->nconf; c++)
        for (size_t s = 0; s < st->nseats; s++) {
            const rq_seat_result *sr = &r->conf[c].seat[s];
            fprintf(f, "%s,%s,%s,%d", st->conf[c].name, st->seat[s].name, st->seat[s].crew ? "crew" : "passenger",
                    sr->occupied);
            for (int a = 0; a < 3; a++) rq_emit_csv_num(f, sr->a_w[a]);
            rq_emit_csv_num(f, sr->a_v);
            fputs(",\"", f);
            for (int i = 0; i < sr->ncomfort; i++) fprintf(f, "%s%s", i ? "; " : "", sr->comfort[i]);
            fputc('"', f);
            rq_emit_csv_num(f, sr->vdv);
            rq_emit_csv_num(f, sr->vdv_rel);
            rq_emit_csv_num(f, sr->crest_factor);
            fputc('\n', f);
        }
}

static void csv_seatset(FILE *f, const rq_rt_study *st, const unsigned char *set)
{
    int first = 1;
    fputc(',', f);
    for (size_t s = 0; s < st->nseats; s++)
        if (set[s] && !st->seat[s].crew) {
            fprintf(f, "%s%s", first ? "" : " ", st->seat[s].name);
            first = 0;
        }
}

/* overall.csv: one line per configuration and n_p; seat sets are the
 * passengers' seats separated by spaces (crew always seated). */
static int write_overall_csv(const rq_results *r, FILE *f)
{
    const rq_rt_study *st = r->st;
    const rq_overall *ov = r->overall;
    fprintf(f, "configuration,n_p,distributions,total,exhaustive,pi_min,pi_max,pi_mean,pi_std,seats_min,seats_max\n");
    for (size_t k = 0; k < rq_overall_config_count(ov); k++)
        for (size_t n = 0; n <= rq_overall_passenger_count(ov); n++) {
            rq_overall_row row;
            rq_overall_get_row(ov, k, n, &row);
            if (!isfinite(row.pi_min) || !isfinite(row.pi_max) || !isfinite(row.pi_mean) || !isfinite(row.pi_std))
                return -1;
            char tot[RQ_NUM_BUFSIZE];
            rq_num_format(tot, row.total == 0 ? 0.0 : row.total);
            fprintf(f, "%s,%zu,%llu,%s,%d", st->conf[rq_overall_config(ov, k)].name, row.n_p, row.distributions, tot,
                    row.exhaustive);
            rq_emit_csv_num(f, row.pi_min);
            rq_emit_csv_num(f, row.pi_max);
            rq_emit_csv_num(f, row.pi_mean);
            rq_emit_csv_num(f, row.pi_std);
            csv_seatset(f, st, row.seats_min);
            csv_seatset(f, st, row.seats_max);
            fputc('\n', f);
        }
    return 0;
}

/* DIR/results.partial.json: what a run that failed in part did compute.
 * results.json and the other files of a previous good run stay as they are. */
rq_status rq_results_write_partial(const rq_results *r, const char *dir)
{
    if (rq_mkdir_p(dir) != 0) return RQ_ERR_IO;
    size_t n = strlen(dir) + 32;
    char *path = rq_malloc(n);
    if (!path) return RQ_ERR_NOMEM;
    snprintf(path, n, "%s/results.partial.json", dir);
    rq_atomic a;
    FILE *f = rq_atomic_open(&a, path);
    rq_status rc = RQ_ERR_IO;
    if (f) {
        if (write_json(r, f) != 0) {
            rq_atomic_abort(&a);
            errno = EDOM;
            rc = RQ_ERR_NUMERIC;
        } else {
            rc = rq_atomic_commit(&a) == 0 ? RQ_OK : RQ_ERR_IO;
        }
    }
    rq_free(path);
    return rc;
}

rq_status rq_results_write(const rq_results *r, const char *dir)
{
    if (r->nfailed) return rq_results_write_partial(r, dir);
    if (rq_mkdir_p(dir) != 0) return RQ_ERR_IO;
    size_t n = strlen(dir) + 32;
    char *path = rq_malloc(n);
    if (!path) return RQ_ERR_NOMEM;
    rq_atomic a, b, c, d, e, k, t;
    memset(&t, 0, sizeof t);
    memset(&e, 0, sizeof e);
    memset(&k, 0, sizeof k);
    memset(&a, 0, sizeof a);
    memset(&b, 0, sizeof b);
    memset(&c, 0, sizeof c);
    memset(&d, 0, sizeof d);
    /* every file is produced in full before any replaces an old one */
    snprintf(path, n, "%s/results.json", dir);
    FILE *f = rq_atomic_open(&a, path);
    if (!f) goto io;
    if (write_json(r, f) != 0) goto nonfinite;
    snprintf(path, n, "%s/seats.csv", dir);
    FILE *g = rq_atomic_open(&b, path);
    if (!g) goto io;
    write_csv(r, g);
    snprintf(path, n, "%s/harmonics.csv", dir);
    FILE *hc = rq_atomic_open(&e, path);
    if (!hc) goto io;
    rq_write_harmonics_csv(r, hc);
    if (rq_atomic_commit(&e) != 0) goto io;
    snprintf(path, n, "%s/contacts.csv", dir);
    FILE *tc = rq_atomic_open(&t, path);
    if (!tc) goto io;
    rq_write_contacts_csv(r, tc);
    if (rq_atomic_commit(&t) != 0) goto io;
    if (r->st->crit) {
        snprintf(path, n, "%s/criteria.csv", dir);
        FILE *kc = rq_atomic_open(&k, path);
        if (!kc) goto io;
        rq_write_criteria_csv(r, kc);
        if (rq_atomic_commit(&k) != 0) goto io;
    }
    if (r->overall) {
        snprintf(path, n, "%s/overall.csv", dir);
        FILE *h = rq_atomic_open(&c, path);
        if (!h) goto io;
        if (write_overall_csv(r, h) != 0) goto nonfinite;
        if (rq_atomic_commit(&c) != 0) goto io;
    }
    if (r->th && r->th->hist) { /* load time histories (issue 17): the weighted histories */
        rq_atomic hh;
        memset(&hh, 0, sizeof hh);
        snprintf(path, n, "%s/histories.csv", dir);
        FILE *h = rq_atomic_open(&hh, path);
        if (!h) goto io;
        rq_write_histories_csv(r->th, r->st, h);
        if (rq_atomic_commit(&hh) != 0) goto io;
    }
    if (r->st->band.n) {
        snprintf(path, n, "%s/band.csv", dir);
        FILE *h = rq_atomic_open(&d, path);
        if (!h) goto io;
        rq_write_band_csv(r, h);
        if (rq_atomic_commit(&d) != 0) goto io;
    }
    if (rq_atomic_commit(&b) != 0 || rq_atomic_commit(&a) != 0) goto io;
    /* a partial result of an earlier failed run no longer applies */
    snprintf(path, n, "%s/results.partial.json", dir);
    int gone = unlink(path) == 0 || errno == ENOENT;
    rq_free(path);
    return gone ? RQ_OK : RQ_ERR_IO;
nonfinite:
    rq_atomic_abort(&a);
    rq_atomic_abort(&b);
    rq_atomic_abort(&c);
    rq_atomic_abort(&d);
    rq_atomic_abort(&e);
    rq_atomic_abort(&k);
    rq_atomic_abort(&t);
    rq_free(path);
    errno = EDOM;
    return RQ_ERR_NUMERIC;
io:
    rq_atomic_abort(&a);
    rq_atomic_abort(&b);
    rq_atomic_abort(&c);
    rq_atomic_abort(&d);
    rq_atomic_abort(&e);
    rq_atomic_abort(&k);
    rq_atomic_abort(&t);
    rq_free(path);
    return RQ_ERR_IO;
}

/* Shortest comfort description for the table: the classes joined by '/'. */
static void comfort_text(const rq_seat_result *sr, char *buf, size_t n)
{
    size_t off = 0;
    buf[0] = '\0';
    for (int i = 0; i < sr->ncomfort && off < n; i++)
        off += (size_t)snprintf(buf + off, n - off, "%s%s", i ? " / " : "", sr->comfort[i]);
}

static void print_seatset(FILE *out, const rq_rt_study *st, const unsigned char *set)
{
    int first = 1;
    for (size_t s = 0; s < st->nseats; s++)
        if (set[s] && !st->seat[s].crew) {
            fprintf(out, "%s%s", first ? "" : " ", st->seat[s].name);
            first = 0;
        }
    if (first) fputs("(none)", out);
}

/* The overall rating: per configuration and n_p the PI range and spread,
 * and (for 0 < n_p < N_s, paper Fig. 8) the seat sets at the extremes. */
static void print_overall(const rq_results *r, FILE *out)
{
    const rq_rt_study *st = r->st;
    const rq_overall *ov = r->overall;
    rq_overall_stats t;
    rq_overall_get_stats(ov, &t);
    size_t N = rq_overall_passenger_count(ov);
    fprintf(out, "\noverall rating (paper Eq. 14-16): PI = sqrt(sum of a_v^2 over occupied seats) / (n_p + %zu)\n",
            rq_overall_crew_count(ov));
    if (rq_overall_exhaustive(ov))
        fprintf(out,
                "  %zu passenger seats, every distribution solved (%.0f per configuration): Gray-code order,\n"
                "  Sherman-Morrison-Woodbury updates, a fresh solve every %u; largest drift %.2g\n",
                N, ldexp(1.0, (int)N), t.refactor_period, t.max_drift);
    else
        fprintf(out,
                "  %zu passenger seats: NOT EXHAUSTIVE - local search with restarts (%.0f distributions\n"
                "  evaluated); min and max are the best found, mean and spread from random samples\n",
                N, t.distributions);
    for (size_t k = 0; k < rq_overall_config_count(ov); k++) {
        size_t c = rq_overall_config(ov, k);
        fprintf(out, "\n%s%s\n", st->conf[c].name, c == st->baseline ? " [baseline]" : "");
        fprintf(out, "  %4s %14s %11s %11s %11s %11s  (m/s^2)\n", "n_p", "distributions", "PI min", "PI max",
                "PI mean", "PI std");
        for (size_t n = 0; n <= N; n++) {
            rq_overall_row row;
            rq_overall_get_row(ov, k, n, &row);
            fprintf(out, "  %4zu %14llu %11.5g %11.5g %11.5g %11.3g%s\n", n, row.distributions, row.pi_min,
                    row.pi_max, row.pi_mean, row.pi_std, row.exhaustive ? "" : "  (search)");
            if (n == 0 || n == N) continue;
            fputs("         most comfortable:  ", out);
            print_seatset(out, st, row.seats_min);
            fputs("\n         least comfortable: ", out);
            print_seatset(out, st, row.seats_max);
            fputc('\n', out);
        }
    }
}

void rq_results_print_table(const rq_results *r, FILE *out)
{
    const rq_rt_study *st = r->st;
    fprintf(out, "study %s: plant %s, %zu harmonic%s (", st->name, st->plant->name, st->nh, st->nh == 1 ? "" : "s");
    for (size_t h = 0; h < st->nh; h++) fprintf(out, "%s%.6g Hz", h ? ", " : "", st->h[h].f_hz);
    fprintf(out, "), %s, exposure %.6g h, %s path\n", rq_iso_purpose_name(st->rating.purpose),
            st->rating.exposure_s / 3600, r->monolithic ? "monolithic" : "interface");
    fprintf(out, "plant %s: %zu %s; %zu unstable and %zu marginally stable poles (rigid body, flight mechanics)\n",
            st->plant->name, st->plant->n,
            st->plant->form == RQ_PLANT_SS ? "states" : st->plant->form == RQ_PLANT_MODAL ? "modes" : "DOFs", r->nunstable,
            r->nmarginal);
    rq_print_model(r, out);
    rq_print_psd(r, out);
    for (size_t k = 0; k < r->npoles; k++) {
        const rq_frf_pole_note *pn = &r->poles[k];
        if (pn->flags & RQ_POLE_NEAR)
            fprintf(out, "  plant mode at %.4f Hz (damping %.3g) is %.1f %% from the %.4g Hz harmonic\n", pn->freq_hz,
                    pn->zeta, 100 * pn->dist, st->h[pn->near].f_hz);
    }
    for (size_t c = 0; c < st->nconf; c++) {
        /* rcond_min: the one conditioning measure of the table, results.json and the report */
        fprintf(out, "\n%s%s  (PI %.6g m/s^2, rcond_min %.3g at %.4g Hz)\n", st->conf[c].name,
                c == st->baseline ? " [baseline]" : "", r->pi[c], r->conf[c].rcond_min, r->conf[c].rcond_f_hz);
        fprintf(out, "  %-8s %-3s %9s %9s %9s %9s %9s %8s  %s\n", "seat", "occ", "a_w,x", "a_w,y", "a_w,z", "a_v",
                "VDV", "VDV_rel",
                r->conf[c].health ? "health (ISO 2631-1 Annex B)" : "comfort (ISO 2631-1 C.2.3)");
        for (size_t s = 0; s < st->nseats; s++) {
            const rq_seat_result *sr = &r->conf[c].seat[s];
            char comfort[256];
            if (r->conf[c].health) rq_health_text(r, c, s, comfort, sizeof comfort);
            else comfort_text(sr, comfort, sizeof comfort);
            fprintf(out, "  %-8s %-3s %9.4f %9.4f %9.4f %9.4f %9.4f %8.4f  %s\n", st->seat[s].name,
                    sr->occupied ? "yes" : "no", sr->a_w[0], sr->a_w[1], sr->a_w[2], sr->a_v, sr->vdv, sr->vdv_rel,
                    comfort);
        }
        rq_print_conf_band(r, c, out);
        rq_print_conf_active(r, c, out);
    }
    if (r->overall) print_overall(r, out);
}
