/*
 * emit_band.c — the parts of results.json, the CSV files and the table that
 * state the model's mass, the rotor-speed band and the health guidance
 * (docs/studies.md: "Mass", "Rotor-speed bands", "Health"); called from
 * emit.c.
 */
#include <math.h>
#include <stdio.h>
#include <string.h>

#include "emit_band.h"
#include "network.h"

static void knum_or_null(rq_jsonw *w, const char *key, double v)
{
    rq_jsonw_key(w, key);
    if (isfinite(v)) rq_jsonw_num(w, v);
    else rq_jsonw_null(w);
}

void rq_emit_model_json(rq_jsonw *w, const rq_results *r)
{
    const rq_rt_study *st = r->st;
    double plant, seats, occ;
    rq_study_masses(st, r->occ, &plant, &seats, &occ);
    rq_jsonw_key(w, "mass");
    rq_jsonw_obj_begin(w);
    if (plant >= 0) {
        rq_jsonw_knum(w, "plant_kg", plant);
        rq_jsonw_knum(w, "seats_kg", seats);
        rq_jsonw_knum(w, "empty_kg", plant + seats);
        rq_jsonw_knum(w, "occupants_kg", occ);
        rq_jsonw_knum(w, "total_kg", plant + seats + occ);
    } else {
        rq_jsonw_key(w, "plant_kg");
        rq_jsonw_null(w);
        rq_jsonw_knum(w, "seats_kg", seats);
        rq_jsonw_knum(w, "occupants_kg", occ);
    }
    if (st->tow_kg > 0) {
        rq_jsonw_knum(w, "take_off_kg", st->tow_kg);
        if (plant >= 0) rq_jsonw_knum(w, "take_off_ratio", st->tow_kg / (plant + seats + occ));
    }
    rq_jsonw_obj_end(w);
    const rq_rt_band *b = &st->band;
    if (!b->n) return;
    rq_jsonw_key(w, "rotor_speed");
    rq_jsonw_obj_begin(w);
    rq_jsonw_kstr(w, "param", b->param);
    rq_jsonw_knum(w, "nominal", b->nominal);
    rq_jsonw_kstr(w, "rating", b->worst ? "worst" : "nominal");
    rq_jsonw_key(w, "speeds");
    rq_jsonw_numarr(w, b->speed, b->n, 1);
    rq_jsonw_key(w, "percent");
    rq_jsonw_numarr(w, b->percent, b->n, 1);
    rq_jsonw_key(w, "harmonics_hz");
    rq_jsonw_arr_begin(w, 0);
    for (size_t k = 0; k < b->n; k++) {
        rq_jsonw_arr_begin(w, 1);
        for (size_t h = 0; h < st->nh; h++) rq_jsonw_num(w, b->h[k * st->nh + h].f_hz);
        rq_jsonw_arr_end(w);
    }
    rq_jsonw_arr_end(w);
    rq_jsonw_obj_end(w);
}

void rq_emit_conf_band_json(rq_jsonw *w, const rq_results *r, size_t c)
{
    const rq_rt_study *st = r->st;
    const rq_rt_band *b = &st->band;
    const rq_conf_result *cr = &r->conf[c];
    if (!b->n) return;
    size_t ns = st->nseats;
    rq_jsonw_knum(w, "pi_nominal", cr->pi_nominal);
    rq_jsonw_key(w, "band");
    rq_jsonw_obj_begin(w);
    rq_jsonw_key(w, "pi");
    rq_jsonw_numarr(w, cr->band_pi, b->n, 1);
    rq_jsonw_key(w, "worst");
    rq_jsonw_obj_begin(w);
    rq_jsonw_knum(w, "pi", cr->band_pi[cr->band_worst_pi]);
    rq_jsonw_knum(w, "speed", b->speed[cr->band_worst_pi]);
    rq_jsonw_knum(w, "percent", b->percent[cr->band_worst_pi]);
    rq_jsonw_obj_end(w);
    rq_jsonw_key(w, "seats");
    rq_jsonw_obj_begin(w);
    for (size_t s = 0; s < ns; s++) {
        rq_jsonw_key(w, st->seat[s].name);
        rq_jsonw_obj_begin(w);
        rq_jsonw_key(w, "a_v");
        rq_jsonw_arr_begin(w, 1);
        for (size_t k = 0; k < b->n; k++) rq_jsonw_num(w, cr->band_seat[k * ns + s].a_v);
        rq_jsonw_arr_end(w);
        rq_jsonw_key(w, "vdv");
        rq_jsonw_arr_begin(w, 1);
        for (size_t k = 0; k < b->n; k++) rq_jsonw_num(w, cr->band_seat[k * ns + s].vdv);
        rq_jsonw_arr_end(w);
        rq_jsonw_obj_end(w);
    }
    rq_jsonw_obj_end(w);
    rq_jsonw_obj_end(w);
}

void rq_emit_seat_extra_json(rq_jsonw *w, const rq_results *r, size_t c, size_t s)
{
    const rq_rt_study *st = r->st;
    const rq_conf_result *cr = &r->conf[c];
    if (st->band.n) {
        size_t k = cr->band_worst_seat[s];
        const rq_seat_result *ws = &cr->band_seat[k * st->nseats + s];
        rq_jsonw_key(w, "band_worst");
        rq_jsonw_obj_begin(w);
        rq_jsonw_knum(w, "a_v", ws->a_v);
        rq_jsonw_knum(w, "vdv", ws->vdv);
        rq_jsonw_knum(w, "vdv_rel", ws->vdv_rel);
        rq_jsonw_knum(w, "speed", st->band.speed[k]);
        rq_jsonw_knum(w, "percent", st->band.percent[k]);
        rq_jsonw_obj_end(w);
    }
    if (!cr->health) return;
    const rq_seat_health *hl = &cr->health[s];
    rq_jsonw_key(w, "health");
    rq_jsonw_obj_begin(w);
    rq_jsonw_knum(w, "a_w", hl->h.a_w);
    rq_jsonw_knum(w, "vdv", hl->h.vdv);
    rq_jsonw_knum(w, "b1_lower", hl->h.b1_lower);
    rq_jsonw_knum(w, "b1_upper", hl->h.b1_upper);
    rq_jsonw_kstr(w, "b1", rq_iso_health_position_name(hl->h.b1));
    rq_jsonw_kstr(w, "b2", rq_iso_health_position_name(hl->h.b2));
    knum_or_null(w, "allowed_b1_s", hl->allowed_b1_s);
    knum_or_null(w, "allowed_b2_s", hl->allowed_b2_s);
    rq_jsonw_kbool(w, "outside_range", hl->h.outside_range);
    rq_jsonw_obj_end(w);
}

void rq_emit_seat_states_json(rq_jsonw *w, const rq_rt_seat *seat)
{
    rq_jsonw_key(w, "states");
    rq_jsonw_obj_begin(w);
    rq_jsonw_kint(w, "empty", seat->empty.at.net ? (long long)seat->empty.at.net->nx : 0);
    if (seat->has_occupant) rq_jsonw_kint(w, "occupied", (long long)seat->occupied.at.net->nx);
    rq_jsonw_obj_end(w);
}

void rq_emit_csv_num(FILE *f, double v)
{
    char b[RQ_NUM_BUFSIZE];
    rq_num_format(b, v == 0 ? 0.0 : v);
    fprintf(f, ",%s", b);
}

void rq_write_band_csv(const rq_results *r, FILE *f)
{
    const rq_rt_study *st = r->st;
    const rq_rt_band *b = &st->band;
    size_t ns = st->nseats;
    fprintf(f, "configuration,%s,percent,pi", b->param);
    for (size_t s = 0; s < ns; s++) fprintf(f, ",a_v_%s", st->seat[s].name);
    for (size_t s = 0; s < ns; s++) fprintf(f, ",vdv_%s", st->seat[s].name);
    fputc('\n', f);
    for (size_t c = 0; c < st->nconf; c++) {
        const rq_conf_result *cr = &r->conf[c];
        for (size_t k = 0; k < b->n; k++) {
            fprintf(f, "%s", st->conf[c].name);
            rq_emit_csv_num(f, b->speed[k]);
            rq_emit_csv_num(f, b->percent[k]);
            rq_emit_csv_num(f, cr->band_pi[k]);
            for (size_t s = 0; s < ns; s++) rq_emit_csv_num(f, cr->band_seat[k * ns + s].a_v);
            for (size_t s = 0; s < ns; s++) rq_emit_csv_num(f, cr->band_seat[k * ns + s].vdv);
            fputc('\n', f);
        }
    }
}

void rq_print_model(const rq_results *r, FILE *out)
{
    const rq_rt_study *st = r->st;
    double plant, seats, occ;
    rq_study_masses(st, r->occ, &plant, &seats, &occ);
    if (plant >= 0)
        fprintf(out, "mass: plant %.1f kg + seats %.1f kg = %.1f kg empty; + occupants %.1f kg = %.1f kg", plant, seats,
                plant + seats, occ, plant + seats + occ);
    else
        fprintf(out, "mass: plant not known (a state-space or modal plant); seats %.1f kg, occupants %.1f kg", seats, occ);
    if (st->tow_kg > 0) {
        fprintf(out, "; loads scaled to a take-off mass of %.1f kg", st->tow_kg);
        if (plant >= 0) {
            double d = st->tow_kg / (plant + seats + occ) - 1;
            fprintf(out, " (%+.1f %%%s)", 100 * d, fabs(d) > 0.05 ? ": more than 5 % from the model" : "");
        }
    }
    fputc('\n', out);
    const rq_rt_band *b = &st->band;
    if (b->n)
        fprintf(out, "rotor speed: %s = %.6g nominal, band %.6g-%.6g (%.6g-%.6g %%, %zu speeds); rated at the %s\n",
                b->param, b->nominal, b->speed[0], b->speed[b->n - 1], b->percent[0], b->percent[b->n - 1], b->n,
                b->worst ? "band's worst" : "nominal speed");
}

void rq_print_conf_band(const rq_results *r, size_t c, FILE *out)
{
    const rq_rt_study *st = r->st;
    const rq_rt_band *b = &st->band;
    const rq_conf_result *cr = &r->conf[c];
    if (!b->n || cr->failure) return;
    fprintf(out, "  band: PI %.6g m/s^2 nominal, worst %.6g m/s^2 at %s = %.6g (%.4g %%)\n", cr->pi_nominal,
            cr->band_pi[cr->band_worst_pi], b->param, b->speed[cr->band_worst_pi], b->percent[cr->band_worst_pi]);
}

void rq_health_text(const rq_results *r, size_t c, size_t s, char *buf, size_t n)
{
    const rq_seat_health *hl = &r->conf[c].health[s];
    char t1[32], t2[32];
    if (isfinite(hl->allowed_b1_s)) snprintf(t1, sizeof t1, "%.3g h", hl->allowed_b1_s / 3600);
    else snprintf(t1, sizeof t1, "any");
    if (isfinite(hl->allowed_b2_s)) snprintf(t2, sizeof t2, "%.3g h", hl->allowed_b2_s / 3600);
    else snprintf(t2, sizeof t2, "any");
    snprintf(buf, n, "B.1 %s, B.2 %s; zone from %s / %s", rq_iso_health_position_name(hl->h.b1),
             rq_iso_health_position_name(hl->h.b2), t1, t2);
}
