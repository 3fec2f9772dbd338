/*
 * emit_psd.c — random loads in the outputs of a run (issue 17;
 * runtime/psd.c): the grid and the Gaussian-process estimators in
 * results.json (schemas/results.output.schema.json, "random_loads" and each
 * configuration's "random") and a line of the table.
 */
#include <stdio.h>

#include "emit_psd.h"
#include "psd.h"
#include "timesim.h"

static void th_json(rq_jsonw *w, const rq_results *r)
{
    const rq_th_result *P = r->th;
    const rq_rt_study *st = r->st;
    rq_jsonw_key(w, "time_history");
    rq_jsonw_obj_begin(w);
    rq_jsonw_key(w, "inputs");
    rq_jsonw_arr_begin(w, 1);
    for (size_t i = 0; i < st->th->nin; i++) rq_jsonw_str(w, st->plant->in_name[st->th->in[i]]);
    rq_jsonw_arr_end(w);
    rq_jsonw_kstr(w, "method", "fft");
    rq_jsonw_kbool(w, "periodic", P->periodic);
    rq_jsonw_knum(w, "fs_hz", P->fs);
    rq_jsonw_kint(w, "samples", (long long)P->nt);
    rq_jsonw_kint(w, "transform", (long long)P->n);
    rq_jsonw_kint(w, "frequencies", (long long)P->bins);
    rq_jsonw_knum(w, "rated_s", P->rated_s);
    rq_jsonw_obj_end(w);
}

void rq_emit_psd_json(rq_jsonw *w, const rq_results *r)
{
    const rq_psd_result *P = r->psd;
    const rq_rt_study *st = r->st;
    if (r->th) th_json(w, r);
    if (!P) return;
    rq_jsonw_key(w, "random_loads");
    rq_jsonw_obj_begin(w);
    rq_jsonw_key(w, "inputs");
    rq_jsonw_arr_begin(w, 1);
    for (size_t i = 0; i < st->psd->nin; i++) rq_jsonw_str(w, st->plant->in_name[st->psd->in[i]]);
    rq_jsonw_arr_end(w);
    rq_jsonw_key(w, "band_hz");
    rq_jsonw_arr_begin(w, 1);
    rq_jsonw_num(w, P->f_lo);
    rq_jsonw_num(w, P->f_hi);
    rq_jsonw_arr_end(w);
    rq_jsonw_kstr(w, "quadrature", "adaptive Gauss-Kronrod 7/15");
    rq_jsonw_knum(w, "rtol", P->rtol);
    rq_jsonw_knum(w, "error_estimate", P->err_est);
    rq_jsonw_kint(w, "rounds", (long long)P->rounds);
    rq_jsonw_kint(w, "panels", (long long)P->npanels);
    rq_jsonw_kint(w, "frequencies", (long long)P->nnodes);
    rq_jsonw_knum(w, "tau_s", P->tau);
    rq_jsonw_key(w, "panel_edges_hz");
    rq_jsonw_numarr(w, P->edge, P->npanels + 1, 1);
    rq_jsonw_obj_end(w);
}

static void th_conf_json(rq_jsonw *w, const rq_results *r, size_t c)
{
    const rq_rt_study *st = r->st;
    rq_jsonw_key(w, "time");
    rq_jsonw_obj_begin(w);
    for (size_t s = 0; s < st->nseats; s++) {
        rq_jsonw_key(w, st->seat[s].name);
        rq_jsonw_obj_begin(w);
        for (int a = 0; a < 3; a++) {
            const rq_th_axis *A = r->th->ax + (c * st->nseats + s) * 3 + (size_t)a;
            char k[2] = {(char)('x' + a), 0};
            rq_jsonw_key(w, k);
            rq_jsonw_obj_begin(w);
            rq_jsonw_knum(w, "a_w", A->a_w);
            rq_jsonw_knum(w, "vdv", A->vdv);
            rq_jsonw_knum(w, "mtvv", A->mtvv);
            rq_jsonw_knum(w, "peak", A->peak);
            rq_jsonw_knum(w, "crest_factor", A->crest_factor);
            rq_jsonw_knum(w, "mtvv_ratio", A->mtvv_ratio);
            rq_jsonw_knum(w, "vdv_ratio", A->vdv_ratio);
            rq_jsonw_obj_end(w);
        }
        rq_jsonw_obj_end(w);
    }
    rq_jsonw_obj_end(w);
}

void rq_emit_conf_psd_json(rq_jsonw *w, const rq_results *r, size_t c)
{
    const rq_psd_result *P = r->psd;
    const rq_rt_study *st = r->st;
    if (r->th) th_conf_json(w, r, c);
    if (!P) return;
    rq_jsonw_key(w, "random");
    rq_jsonw_obj_begin(w);
    for (size_t s = 0; s < st->nseats; s++) {
        rq_jsonw_key(w, st->seat[s].name);
        rq_jsonw_obj_begin(w);
        for (int a = 0; a < 3; a++) {
            const rq_psd_axis *A = P->ax + (c * st->nseats + s) * 3 + (size_t)a;
            char k[2] = {(char)('x' + a), 0};
            rq_jsonw_key(w, k);
            rq_jsonw_obj_begin(w);
            rq_jsonw_knum(w, "a_w", A->a_w);
            rq_jsonw_knum(w, "vdv", A->vdv);
            rq_jsonw_knum(w, "mtvv", A->mtvv);
            rq_jsonw_knum(w, "mtvv_ratio", A->mtvv_ratio);
            rq_jsonw_knum(w, "vdv_ratio", A->vdv_ratio);
            rq_jsonw_knum(w, "nu0_hz", A->nu0_hz);
            rq_jsonw_knum(w, "peak_factor", A->peak_factor);
            rq_jsonw_obj_end(w);
        }
        rq_jsonw_obj_end(w);
    }
    rq_jsonw_obj_end(w);
}

void rq_print_psd(const rq_results *r, FILE *out)
{
    const rq_th_result *H = r->th;
    if (H)
        fprintf(out, "load time history: %zu force%s, %zu samples at %.6g Hz (%s, transform of %zu, %zu frequencies), %.6g s rated\n",
                r->st->th->nin, r->st->th->nin == 1 ? "" : "s", H->nt, H->fs, H->periodic ? "periodic" : "transient",
                H->n, H->bins, H->rated_s);
    const rq_psd_result *P = r->psd;
    if (!P) return;
    fprintf(out,
            "random loads: %zu force%s, %.6g-%.6g Hz; %zu panels (%zu frequencies, %zu rounds), estimated relative "
            "error %.2g (asked %.2g); Gaussian estimators\n",
            r->st->psd->nin, r->st->psd->nin == 1 ? "" : "s", P->f_lo, P->f_hi, P->npanels, P->nnodes, P->rounds,
            P->err_est, P->rtol);
}
