/*
 * emit_harmonics.c — per-harmonic levels (issue 16): for every rated seat,
 * configuration and harmonic the peak acceleration per axis (|a| of the
 * complex peak acceleration, in m/s^2 and in g) and its phase (arg a, in
 * degrees), in results.json (a seat's "levels") and harmonics.csv (one row
 * per configuration, seat, harmonic and axis).  Unweighted, like
 * "acceleration", of which they are the polar form.
 */
#include <math.h>
#include <stdio.h>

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

void rq_emit_seat_levels_json(rq_jsonw *w, const rq_results *r, size_t c, size_t s)
{
    const rq_rt_study *st = r->st;
    rq_jsonw_key(w, "levels");
    rq_jsonw_obj_begin(w);
    for (int a = 0; a < 3; a++) {
        char k[2] = {axis_name[a], 0};
        static const char *const field[3] = {"peak", "peak_g", "phase_deg"};
        rq_jsonw_key(w, k);
        rq_jsonw_obj_begin(w);
        for (int f = 0; f < 3; f++) {
            rq_jsonw_key(w, field[f]);
            rq_jsonw_arr_begin(w, 1);
            for (size_t h = 0; h < st->nh; h++) {
                double v[3];
                rq_harmonic_level(r->conf[c].acc[(size_t)a + 3 * (h + s * st->nh)], &v[0], &v[1], &v[2]);
                rq_jsonw_num(w, v[f]);
            }
            rq_jsonw_arr_end(w);
        }
        rq_jsonw_obj_end(w);
    }
    rq_jsonw_obj_end(w);
}

void rq_write_harmonics_csv(const rq_results *r, FILE *f)
{
    const rq_rt_study *st = r->st;
    fprintf(f, "configuration,station,role,harmonic,frequency_hz,axis,peak_m_s2,peak_g,phase_deg\n");
    for (size_t c = 0; c < st->nconf; c++)
        for (size_t s = 0; s < st->nseats; s++)
            for (size_t h = 0; h < st->nh; h++)
                for (int a = 0; a < 3; a++) {
                    double pk, g, ph;
                    rq_harmonic_level(r->conf[c].acc[(size_t)a + 3 * (h + s * st->nh)], &pk, &g, &ph);
                    fprintf(f, "%s,%s,%s,%zu", st->conf[c].name, st->seat[s].name,
                            st->seat[s].crew ? "crew" : "passenger", h + 1);
                    rq_emit_csv_num(f, st->h[h].f_hz);
                    fprintf(f, ",%c", axis_name[a]);
                    rq_emit_csv_num(f, pk);
                    rq_emit_csv_num(f, g);
                    rq_emit_csv_num(f, ph);
                    fputc('\n', f);
                }
}
