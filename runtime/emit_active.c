/*
 * emit_active.c — active devices in results.json and the table (issue 23):
 * the devices with their channels, the closed-loop poles (least damped,
 * abscissa, smallest damping ratio) and the actuator forces of harmonic
 * optimal control as complex peak amplitude, magnitude and phase per
 * actuator and harmonic (what sizes an actuator).
 */
#include <complex.h>
#include <math.h>

#include "emit_active.h"
#include "stability.h"

static const char *kind_name(rq_dev_kind k)
{
    return k == RQ_DEV_SS ? "statespace" : k == RQ_DEV_FRF ? "frf" : "hoc";
}

static const char *qty_name(int o) { return o == 0 ? "displacement" : o == 1 ? "velocity" : "acceleration"; }

void rq_emit_conf_active_json(rq_jsonw *w, const rq_results *r, size_t c)
{
    const rq_rt_study *st = r->st;
    const rq_rt_config *cf = &st->conf[c];
    const rq_conf_result *cr = &r->conf[c];
    if (!cf->nact) return;
    rq_jsonw_key(w, "active");
    rq_jsonw_obj_begin(w);
    rq_jsonw_key(w, "devices");
    rq_jsonw_arr_begin(w, 0);
    for (size_t d = 0; d < cf->nact; d++) {
        const rq_rt_active *a = &cf->act[d];
        rq_jsonw_obj_begin(w);
        rq_jsonw_kstr(w, "name", a->name);
        rq_jsonw_kstr(w, "kind", kind_name(a->kind));
        if (a->kind == RQ_DEV_SS) rq_jsonw_kint(w, "states", (long long)a->nx);
        rq_jsonw_key(w, "sensors");
        rq_jsonw_arr_begin(w, 0);
        for (size_t k = 0; k < a->ns; k++) {
            rq_jsonw_obj_begin(w);
            rq_jsonw_kstr(w, "channel", st->plant->out_name[a->sens[k]]);
            rq_jsonw_kstr(w, "quantity", qty_name(a->sorder[k]));
            if (a->kind == RQ_DEV_HOC) rq_jsonw_knum(w, "weight", a->w[k]);
            rq_jsonw_obj_end(w);
        }
        rq_jsonw_arr_end(w);
        rq_jsonw_key(w, "actuators");
        rq_jsonw_arr_begin(w, 1);
        for (size_t k = 0; k < a->na; k++) rq_jsonw_str(w, st->plant->in_name[a->act[k]]);
        rq_jsonw_arr_end(w);
        if (a->kind == RQ_DEV_HOC) rq_jsonw_knum(w, "effort", a->effort);
        rq_jsonw_obj_end(w);
    }
    rq_jsonw_arr_end(w);
    if (cr->stab) {
        const rq_stability *sb = cr->stab;
        rq_jsonw_key(w, "closed_loop");
        rq_jsonw_obj_begin(w);
        rq_jsonw_kint(w, "states", (long long)sb->n);
        rq_jsonw_kint(w, "unstable", (long long)sb->nunstable);
        rq_jsonw_kint(w, "marginal", (long long)sb->nmarginal);
        rq_jsonw_kint(w, "not_in_loop", (long long)sb->nskipped);
        rq_jsonw_knum(w, "abscissa", sb->abscissa);
        rq_jsonw_knum(w, "min_damping_ratio", sb->min_zeta);
        rq_jsonw_key(w, "least_damped");
        rq_jsonw_arr_begin(w, 0);
        for (size_t k = 0; k < sb->nkeep; k++) {
            double m = hypot(sb->re[k], sb->im[k]);
            rq_jsonw_obj_begin(w);
            rq_jsonw_knum(w, "re", sb->re[k]);
            rq_jsonw_knum(w, "im", sb->im[k]);
            rq_jsonw_knum(w, "frequency_hz", m / (2 * M_PI));
            rq_jsonw_knum(w, "damping_ratio", m > 0 ? -sb->re[k] / m : 0);
            rq_jsonw_obj_end(w);
        }
        rq_jsonw_arr_end(w);
        rq_jsonw_obj_end(w);
    }
    if (cr->nhoc) {
        rq_jsonw_key(w, "forces");
        rq_jsonw_arr_begin(w, 0);
        size_t k = 0;
        for (size_t d = 0; d < cf->nact; d++) {
            const rq_rt_active *a = &cf->act[d];
            if (a->kind != RQ_DEV_HOC) continue;
            for (size_t i = 0; i < a->na; i++, k++) {
                rq_jsonw_obj_begin(w);
                rq_jsonw_kstr(w, "device", a->name);
                rq_jsonw_kstr(w, "actuator", st->plant->in_name[a->act[i]]);
                const char *keys[4] = {"re", "im", "amplitude", "phase_deg"};
                for (int q = 0; q < 4; q++) {
                    rq_jsonw_key(w, keys[q]);
                    rq_jsonw_arr_begin(w, 1);
                    for (size_t h = 0; h < st->nh; h++) {
                        rq_cplx f = cr->hoc_f[k + cr->nhoc * h];
                        rq_jsonw_num(w, q == 0 ? creal(f) : q == 1 ? cimag(f) : q == 2 ? cabs(f) : carg(f) * 180 / M_PI);
                    }
                    rq_jsonw_arr_end(w);
                }
                rq_jsonw_obj_end(w);
            }
        }
        rq_jsonw_arr_end(w);
    }
    rq_jsonw_obj_end(w);
}

void rq_print_conf_active(const rq_results *r, size_t c, FILE *out)
{
    const rq_rt_study *st = r->st;
    const rq_rt_config *cf = &st->conf[c];
    const rq_conf_result *cr = &r->conf[c];
    if (cr->stab) {
        const rq_stability *sb = cr->stab;
        fprintf(out, "  closed loop: %zu states, %zu unstable, %zu marginal poles; abscissa %.4g 1/s, smallest damping %.4g",
                sb->n, sb->nunstable, sb->nmarginal, sb->abscissa, sb->min_zeta);
        if (sb->nkeep) {
            double m = hypot(sb->re[0], sb->im[0]);
            fprintf(out, " (pole at %.4g Hz)", m / (2 * M_PI));
        }
        if (sb->nskipped) fprintf(out, "; %zu device(s) without a state space not in the loop", sb->nskipped);
        fputc('\n', out);
    }
    size_t k = 0;
    for (size_t d = 0; d < cf->nact; d++) {
        const rq_rt_active *a = &cf->act[d];
        if (a->kind != RQ_DEV_HOC) continue;
        for (size_t i = 0; i < a->na; i++, k++) {
            fprintf(out, "  force %s.%s:", a->name, st->plant->in_name[a->act[i]]);
            for (size_t h = 0; h < st->nh; h++) {
                rq_cplx f = cr->hoc_f[k + cr->nhoc * h];
                fprintf(out, " %.4g N at %.1f deg (%.4g Hz)%s", cabs(f), carg(f) * 180 / M_PI, st->h[h].f_hz,
                        h + 1 < st->nh ? "," : "");
            }
            fputc('\n', out);
        }
    }
}
