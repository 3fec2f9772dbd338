/*
 * emit_harmonics.c — per-harmonic levels (issue 16): for every rated seat,
 * configuration and harmonic the peak acceleration per axis (|a| of the
 * complex peak acceleration, in m/s^2 and in g) and its phase (arg a, in
 * degrees), in results.json (a seat's "levels") and harmonics.csv (one row
 * per configuration, seat, harmonic and axis); the same for the study's
 * stations (plant outputs rated without an occupant, `stations:`), with
 * their complex acceleration.  Unweighted, like
 * "acceleration", of which they are the polar form.
 */
#include <math.h>
#include <stdio.h>

#include "criteria.h"
#include "emit_harmonics.h"
#include "emit_band.h"

static const char axis_name[3] = {'x', 'y', 'z'};

void rq_harmonic_level(rq_cplx a, double *peak, double *peak_g, double *phase_deg)
{
    double m = hypot(creal(a), cimag(a));
    *peak = m;
    *peak_g = m / RQ_STANDARD_GRAVITY;
    *phase_deg = atan2(cimag(a), creal(a)) * (180.0 / 3.14159265358979323846);
    if (*phase_deg == 0) *phase_deg = 0.0; /* -0 as 0 */
}

/* "levels" of one rated point: acc holds 3 * nh values, rated[a] says
 * which axes are written. */
void rq_emit_levels_json(rq_jsonw *w, const rq_rt_study *st, const rq_cplx *acc, const int rated[3])
{
    rq_jsonw_key(w, "levels");
    rq_jsonw_obj_begin(w);
    for (int a = 0; a < 3; a++) {
        if (!rated[a]) continue;
        char k[2] = {axis_name[a], 0};
        static const char *const field[3] = {"peak", "peak_g", "phase_deg"};
        rq_jsonw_key(w, k);
        rq_jsonw_obj_begin(w);
        for (int f = 0; f < 3; f++) {
            rq_jsonw_key(w, field[f]);
            rq_jsonw_arr_begin(w, 1);
            for (size_t h = 0; h < st->nh; h++) {
                double v[3];
                rq_harmonic_level(acc[(size_t)a + 3 * h], &v[0], &v[1], &v[2]);
                rq_jsonw_num(w, v[f]);
            }
            rq_jsonw_arr_end(w);
        }
        rq_jsonw_obj_end(w);
    }
    rq_jsonw_obj_end(w);
}

/* "criteria" of one rated point of class cls (nothing when no limit
 * applies to it): per axis the limit and the ratio per harmonic (null
 * where none), pass, the worst ratio and where, the exceedance index. */
static void criteria_json(rq_jsonw *w, const rq_rt_study *st, int cls, const rq_cplx *acc, const int rated[3])
{
    rq_crit_result cr;
    if (!st->crit) return;
    rq_criteria_eval(st, cls, acc, rated, &cr);
    if (!cr.nlimits) return;
    rq_jsonw_key(w, "criteria");
    rq_jsonw_obj_begin(w);
    rq_jsonw_kstr(w, "class", rq_criteria_class_name(cls));
    static const char *const field[2] = {"limit", "ratio"};
    for (int f = 0; f < 2; f++) {
        rq_jsonw_key(w, field[f]);
        rq_jsonw_obj_begin(w);
        for (int a = 0; a < 3; a++) {
            if (!rated[a]) continue;
            char k[2] = {axis_name[a], 0};
            rq_jsonw_key(w, k);
            rq_jsonw_arr_begin(w, 1);
            for (size_t h = 0; h < st->nh; h++) {
                double L = rq_criteria_limit(st, cls, h, a);
                if (!(L > 0)) rq_jsonw_null(w);
                else rq_jsonw_num(w, f ? cabs(acc[(size_t)a + 3 * h]) / L : L);
            }
            rq_jsonw_arr_end(w);
        }
        rq_jsonw_obj_end(w);
    }
    rq_jsonw_kbool(w, "pass", cr.pass);
    rq_jsonw_key(w, "worst");
    rq_jsonw_obj_begin(w);
    rq_jsonw_knum(w, "ratio", cr.worst);
    char k[2] = {axis_name[cr.worst_axis], 0};
    rq_jsonw_kstr(w, "axis", k);
    rq_jsonw_kint(w, "harmonic", (long long)cr.worst_h + 1);
    rq_jsonw_knum(w, "frequency_hz", st->h[cr.worst_h].f_hz);
    rq_jsonw_obj_end(w);
    rq_jsonw_knum(w, "exceedance_index", cr.index);
    rq_jsonw_obj_end(w);
}

void rq_emit_seat_levels_json(rq_jsonw *w, const rq_results *r, size_t c, size_t s)
{
    static const int all[3] = {1, 1, 1};
    const rq_cplx *acc = r->conf[c].acc + 3 * s * r->st->nh;
    rq_emit_levels_json(w, r->st, acc, all);
    criteria_json(w, r->st, rq_seat_class(r->st, s), acc, all);
}

static void station_rated(const rq_rt_station *sta, int rated[3])
{
    for (int a = 0; a < 3; a++) rated[a] = sta->out[a] >= 0;
}

void rq_emit_stations_json(rq_jsonw *w, const rq_rt_study *st)
{
    if (st->crit) rq_jsonw_kstr(w, "criteria", st->crit->name);
    if (!st->nstations) return;
    rq_jsonw_key(w, "stations");
    rq_jsonw_arr_begin(w, 0);
    for (size_t k = 0; k < st->nstations; k++) {
        rq_jsonw_obj_begin(w);
        rq_jsonw_kstr(w, "name", st->station[k].name);
        rq_jsonw_key(w, "channels");
        rq_jsonw_obj_begin(w);
        for (int a = 0; a < 3; a++) {
            char ax[2] = {axis_name[a], 0};
            if (st->station[k].out[a] >= 0) rq_jsonw_kstr(w, ax, st->plant->out_name[st->station[k].out[a]]);
        }
        rq_jsonw_obj_end(w);
        rq_jsonw_obj_end(w);
    }
    rq_jsonw_arr_end(w);
}

void rq_emit_conf_stations_json(rq_jsonw *w, const rq_results *r, size_t c)
{
    const rq_rt_study *st = r->st;
    if (!st->nstations) return;
    rq_jsonw_key(w, "stations");
    rq_jsonw_obj_begin(w);
    for (size_t k = 0; k < st->nstations; k++) {
        const rq_cplx *acc = r->conf[c].sta + 3 * k * st->nh;
        int rated[3];
        station_rated(&st->station[k], rated);
        rq_jsonw_key(w, st->station[k].name);
        rq_jsonw_obj_begin(w);
        rq_jsonw_key(w, "acceleration");
        rq_jsonw_obj_begin(w);
        for (int a = 0; a < 3; a++) {
            if (!rated[a]) continue;
            char ax[2] = {axis_name[a], 0};
            rq_jsonw_key(w, ax);
            rq_jsonw_obj_begin(w);
            rq_jsonw_key(w, "re");
            rq_jsonw_arr_begin(w, 1);
            for (size_t h = 0; h < st->nh; h++) rq_jsonw_num(w, creal(acc[(size_t)a + 3 * h]));
            rq_jsonw_arr_end(w);
            rq_jsonw_key(w, "im");
            rq_jsonw_arr_begin(w, 1);
            for (size_t h = 0; h < st->nh; h++) rq_jsonw_num(w, cimag(acc[(size_t)a + 3 * h]));
            rq_jsonw_arr_end(w);
            rq_jsonw_obj_end(w);
        }
        rq_jsonw_obj_end(w);
        rq_emit_levels_json(w, st, acc, rated);
        criteria_json(w, st, RQ_CRIT_STATION, acc, rated);
        rq_jsonw_obj_end(w);
    }
    rq_jsonw_obj_end(w);
}

static void csv_rows(FILE *f, const rq_rt_study *st, const char *conf, const char *name, const char *role,
                     int cls, const rq_cplx *acc, const int rated[3])
{
    for (size_t h = 0; h < st->nh; h++)
        for (int a = 0; a < 3; a++) {
            if (!rated[a]) continue;
            double pk, g, ph;
            rq_harmonic_level(acc[(size_t)a + 3 * h], &pk, &g, &ph);
            fprintf(f, "%s,%s,%s,%zu", conf, name, role, h + 1);
            rq_emit_csv_num(f, st->h[h].f_hz);
            fprintf(f, ",%c", axis_name[a]);
            rq_emit_csv_num(f, pk);
            rq_emit_csv_num(f, g);
            rq_emit_csv_num(f, ph);
            double L = rq_criteria_limit(st, cls, h, a);
            if (L > 0) {
                rq_emit_csv_num(f, L);
                rq_emit_csv_num(f, pk / L);
            } else {
                fputs(",,", f);
            }
            fputc('\n', f);
        }
}

void rq_write_harmonics_csv(const rq_results *r, FILE *f)
{
    const rq_rt_study *st = r->st;
    static const int all[3] = {1, 1, 1};
    fprintf(f, "configuration,station,role,harmonic,frequency_hz,axis,peak_m_s2,peak_g,phase_deg,limit_m_s2,ratio\n");
    for (size_t c = 0; c < st->nconf; c++) {
        for (size_t s = 0; s < st->nseats; s++)
            csv_rows(f, st, st->conf[c].name, st->seat[s].name, st->seat[s].crew ? "crew" : "passenger",
                     rq_seat_class(st, s), r->conf[c].acc + 3 * s * st->nh, all);
        for (size_t k = 0; k < st->nstations; k++) {
            int rated[3];
            station_rated(&st->station[k], rated);
            csv_rows(f, st, st->conf[c].name, st->station[k].name, "station", RQ_CRIT_STATION,
                     r->conf[c].sta + 3 * k * st->nh, rated);
        }
    }
}

static void criteria_row(FILE *f, const rq_rt_study *st, const char *conf, const char *name, int cls,
                         const rq_cplx *acc, const int rated[3])
{
    rq_crit_result cr;
    rq_criteria_eval(st, cls, acc, rated, &cr);
    if (!cr.nlimits) return;
    fprintf(f, "%s,%s,%s,%zu,%d", conf, name, rq_criteria_class_name(cls), cr.nlimits, cr.pass);
    rq_emit_csv_num(f, cr.worst);
    fprintf(f, ",%c,%zu", axis_name[cr.worst_axis], cr.worst_h + 1);
    rq_emit_csv_num(f, st->h[cr.worst_h].f_hz);
    rq_emit_csv_num(f, cr.index);
    fputc('\n', f);
}

void rq_write_criteria_csv(const rq_results *r, FILE *f)
{
    const rq_rt_study *st = r->st;
    static const int all[3] = {1, 1, 1};
    fprintf(f, "configuration,station,class,limits,pass,worst_ratio,worst_axis,worst_harmonic,worst_frequency_hz,"
               "exceedance_index\n");
    for (size_t c = 0; c < st->nconf; c++) {
        for (size_t s = 0; s < st->nseats; s++)
            criteria_row(f, st, st->conf[c].name, st->seat[s].name, rq_seat_class(st, s),
                         r->conf[c].acc + 3 * s * st->nh, all);
        for (size_t k = 0; k < st->nstations; k++) {
            int rated[3];
            station_rated(&st->station[k], rated);
            criteria_row(f, st, st->conf[c].name, st->station[k].name, RQ_CRIT_STATION,
                         r->conf[c].sta + 3 * k * st->nh, rated);
        }
    }
}
