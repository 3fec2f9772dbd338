/*
 * sweep_fig_pop.c — the figures of a population (percentiles of a_v per
 * seat and configuration, histograms of PI) and of a tuning (the objective
 * of every evaluation with the best so far, the variables tried)
 * (batch/sweep_report.h).
 */
#include <math.h>
#include <stdarg.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "mem.h"
#include "sweep_report.h"

/* ---- population ------------------------------------------------------------------ */

static int cmp_double(const void *a, const void *c)
{
    double x = *(const double *)a, y = *(const double *)c;
    return x < y ? -1 : x > y;
}

/* Sorted a_v of seat s (s < 0: PI) of configuration c over the samples that
 * succeeded (occupied seats only), as write_population gathers them. */
static size_t pop_sample(const srep *R, size_t c, long s, double *v)
{
    size_t k = 0;
    for (size_t i = 0; i < R->np; i++) {
        if (!R->have[i] || !R->rec[i].ok) continue;
        const rq_pt_conf *pc = &R->rec[i].conf[c];
        if (s < 0) v[k++] = pc->pi;
        else if (pc->seat[(size_t)s * RQ_PT_NSEAT + RQ_PT_OCC] != 0) v[k++] = pc->seat[(size_t)s * RQ_PT_NSEAT + RQ_PT_AV];
    }
    qsort(v, k, sizeof *v, cmp_double);
    return k;
}

rq_status rq_srep_fig_pop_av(srep *R, double *v)
{
    const rq_batch *b = R->b;
    size_t ns = b->nseats, ncf = b->nconf;
    double lo = INFINITY, hi = -INFINITY;
    for (size_t c = 0; c < ncf; c++)
        for (size_t s = 0; s < ns; s++) {
            size_t n = pop_sample(R, c, (long)s, v);
            for (size_t q = 0; n && q < b->npct; q++) {
                double x = rq_percentile(v, n, b->pct[q]);
                lo = fmin(lo, x), hi = fmax(hi, x);
            }
        }
    sfig *f = rq_srep_fig_new(R, "population-av", NULL);
    if (!f) return RQ_ERR_NOMEM;
    snprintf(f->title, sizeof f->title, "a_v per seat over the population");
    double y0, y1;
    int lg;
    rq_srep_y_range(lo, hi, &y0, &y1, &lg);
    rq_plot_panel p;
    rq_plot_panel_init(&p, 90, 50, 620, 300, 0, (double)(ns ? ns : 1), 0, y0, y1, lg);
    rq_svg w;
    rq_srep_fig_writer(R, f, &w);
    rq_plot_svg_begin(&w, FIG_W, 450, f->title, "Percentiles of a_v per seat and configuration over the samples.");
    rq_srep_fig_title(&w, f->title);
    rq_plot_panel_begin(&w, &p, "a_v", RQ_PLOT_BARE, NULL, RQ_PLOT_LABELS, "a_v (m/s\xC2\xB2)");
    double slot = p.w / (double)(ns ? ns : 1);
    for (size_t s = 0; s < ns; s++)
        rq_svg_label(&w, p.x + slot * ((double)s + 0.5), p.y + p.h + 16, "middle", 10, INK, 0, NULL, b->seat_name[s]);
    /* the middle percentile (the one nearest 50) is the filled dot */
    size_t mid = 0;
    for (size_t q = 1; q < b->npct; q++)
        if (fabs(b->pct[q] - 50) < fabs(b->pct[mid] - 50)) mid = q;
    for (size_t c = 0; c < ncf; c++) {
        const char *color = rq_plot_color(c);
        for (size_t s = 0; s < ns; s++) {
            size_t n = pop_sample(R, c, (long)s, v);
            if (!n || !b->npct) continue;
            double px = p.x + slot * ((double)s + (double)(c + 1) / (double)(ncf + 1));
            double qlo = rq_percentile(v, n, b->pct[0]), qhi = qlo;
            for (size_t q = 0; q < b->npct; q++) {
                double x = rq_percentile(v, n, b->pct[q]);
                qlo = fmin(qlo, x), qhi = fmax(qhi, x);
            }
            rq_svg_open(&w, "g");
            rq_svg_attr(&w, "class", "percentiles");
            rq_svg_attr(&w, "data-conf", b->conf_name[c]);
            rq_svg_attr(&w, "data-seat", b->seat_name[s]);
            rq_svg_attr_fmt(&w, "data-samples", "%zu", n);
            rq_svg_line(&w, px, rq_plot_map(&p.sy, qlo), px, rq_plot_map(&p.sy, qhi), color, 1.6, NULL);
            for (size_t q = 0; q < b->npct; q++) {
                double x = rq_percentile(v, n, b->pct[q]);
                char tip[256];
                snprintf(tip, sizeof tip, "%s, seat %s: p%g of a_v = %.6g m/s\xC2\xB2 (%zu samples)", b->conf_name[c],
                         b->seat_name[s], b->pct[q], x, n);
                double py = rq_plot_map(&p.sy, x);
                if (q == mid) rq_page_circle(&w, px, py, 3.4, color, INK, 0.6);
                else {
                    rq_svg_open(&w, "rect");
                    rq_svg_attr_num(&w, "x", px - 4);
                    rq_svg_attr_num(&w, "y", py - 1);
                    rq_svg_attr_num(&w, "width", 8);
                    rq_svg_attr_num(&w, "height", 2);
                    rq_svg_attr(&w, "fill", color);
                }
                rq_svg_attr(&w, "class", "pct");
                rq_svg_attr_fmt(&w, "data-pct", "%g", b->pct[q]);
                rq_svg_attr_val(&w, "data-value", x);
                rq_svg_attr_val(&w, "data-py", py);
                rq_page_tooltip(&w, tip);
                rq_svg_close(&w);
            }
            rq_svg_close(&w);
        }
    }
    rq_svg_close(&w); /* panel */
    rq_plot_legend_item items[64];
    size_t nleg = 0;
    for (size_t c = 0; c < ncf && nleg < 64; c++) items[nleg++] = (rq_plot_legend_item){b->conf_name[c], rq_plot_color(c), NULL, 1};
    rq_plot_legend(&w, 90, 382, nleg, items, 5, 124);
    char pcts[128];
    size_t off = 0;
    pcts[0] = '\0';
    for (size_t q = 0; q < b->npct && off < sizeof pcts; q++)
        off += (size_t)snprintf(pcts + off, sizeof pcts - off, "%s%g", q ? ", " : "", b->pct[q]);
    char cap[500];
    snprintf(cap, sizeof cap,
             "a_v of every occupied seat over the samples: for each configuration a line over the percentiles %s "
             "(dot: the %g th; the numbers of population.csv).",
             pcts, b->npct ? b->pct[mid] : 50.0);
    return rq_srep_fig_done(R, f, &w, cap);
}

rq_status rq_srep_fig_pop_pi(srep *R, double *v)
{
    const rq_batch *b = R->b;
    size_t ncf = b->nconf;
    sfig *f = rq_srep_fig_new(R, "population-pi", NULL);
    if (!f) return RQ_ERR_NOMEM;
    snprintf(f->title, sizeof f->title, "PI over the population");
    double ph = 96, top = 44, gap = 50, height = top + (double)ncf * (ph + gap) + 10;
    rq_svg w;
    rq_srep_fig_writer(R, f, &w);
    rq_plot_svg_begin(&w, FIG_W, height, f->title, "Histograms of the performance index per configuration.");
    rq_srep_fig_title(&w, f->title);
    for (size_t c = 0; c < ncf; c++) {
        size_t n = pop_sample(R, c, -1, v);
        double lo = n ? v[0] : 0, hi = n ? v[n - 1] : 1;
        size_t nb = (size_t)ceil(sqrt((double)n));
        nb = nb < 5 ? 5 : nb > 30 ? 30 : nb;
        double blo = lo, bhi = hi;
        if (!(bhi > blo)) blo = lo - 0.5 * fabs(lo) - 1e-300, bhi = hi + 0.5 * fabs(hi) + 1e-300;
        size_t cnt[30] = {0}, cmax = 1;
        double edge[31];
        for (size_t j = 0; j <= nb; j++) edge[j] = j == nb ? bhi : blo + (bhi - blo) * (double)j / (double)nb;
        for (size_t i = 0; i < n; i++) { /* bin j holds edge[j] <= v < edge[j + 1]; the last one its end too */
            size_t j = (size_t)((v[i] - blo) / (bhi - blo) * (double)nb);
            if (j >= nb) j = nb - 1;
            while (j > 0 && v[i] < edge[j]) j--;
            while (j + 1 < nb && v[i] >= edge[j + 1]) j++;
            cnt[j]++;
        }
        for (size_t j = 0; j < nb; j++) cmax = cnt[j] > cmax ? cnt[j] : cmax;
        double x0, x1;
        rq_plot_nice_range(blo, bhi, 0, &x0, &x1);
        rq_plot_panel p;
        rq_plot_panel_init(&p, 90, top + (double)c * (ph + gap), 560, ph, x0, x1, 0, 0, (double)cmax * 1.1, 0);
        p.ytarget = 3;
        rq_plot_panel_begin(&w, &p, b->conf_name[c], RQ_PLOT_LABELS, c + 1 == ncf ? "PI (m/s\xC2\xB2)" : NULL,
                            RQ_PLOT_LABELS, "samples");
        rq_svg_label(&w, p.x + p.w + 10, p.y + 14, "start", 12, INK, 0, "bold", b->conf_name[c]);
        const char *color = rq_plot_color(c);
        for (size_t j = 0; j < nb && n; j++) {
            double a = edge[j], e = edge[j + 1];
            double pxa = rq_plot_map(&p.sx, a), pxe = rq_plot_map(&p.sx, e), py = rq_plot_map(&p.sy, (double)cnt[j]);
            char tip[200];
            snprintf(tip, sizeof tip, "%s: %zu of %zu samples with PI in [%.6g, %.6g%c", b->conf_name[c], cnt[j], n, a, e,
                     j + 1 == nb ? ']' : ')');
            rq_svg_open(&w, "rect");
            rq_svg_attr(&w, "class", "bin");
            rq_svg_attr_num(&w, "x", pxa);
            rq_svg_attr_num(&w, "y", py);
            rq_svg_attr_num(&w, "width", pxe - pxa);
            rq_svg_attr_num(&w, "height", p.y + p.h - py);
            rq_svg_attr(&w, "fill", color);
            rq_svg_attr(&w, "fill-opacity", "0.75");
            rq_svg_attr(&w, "stroke", "#ffffff");
            rq_svg_attr_num(&w, "stroke-width", 0.5);
            rq_svg_attr_val(&w, "data-lo", a);
            rq_svg_attr_val(&w, "data-hi", e);
            rq_svg_attr_fmt(&w, "data-count", "%zu", cnt[j]);
            rq_page_tooltip(&w, tip);
            rq_svg_close(&w);
        }
        for (size_t q = 0; q < b->npct && n; q++) {
            double x = rq_percentile(v, n, b->pct[q]), px = rq_plot_map(&p.sx, x);
            char tip[160];
            snprintf(tip, sizeof tip, "%s: p%g of PI = %.6g", b->conf_name[c], b->pct[q], x);
            rq_svg_open(&w, "g");
            rq_svg_attr(&w, "class", "pct");
            rq_svg_attr_fmt(&w, "data-pct", "%g", b->pct[q]);
            rq_svg_attr_val(&w, "data-value", x);
            rq_page_tooltip(&w, tip);
            rq_svg_line(&w, px, p.y, px, p.y + p.h, INK, 1.2, "4 3");
            char lab[32];
            snprintf(lab, sizeof lab, "p%g", b->pct[q]);
            rq_svg_label(&w, px, p.y - 3, "middle", 9, INK, 0, NULL, lab);
            rq_svg_close(&w);
        }
        rq_svg_close(&w); /* panel */
    }
    char cap[300];
    snprintf(cap, sizeof cap,
             "PI (paper Eq. 16) of each configuration over the samples that succeeded, with its percentiles dashed.");
    return rq_srep_fig_done(R, f, &w, cap);
}

/* ---- optimize --------------------------------------------------------------------- */

rq_status rq_srep_fig_history(srep *R, double *xs, double *ys)
{
    const rq_batch *b = R->b;
    size_t n = R->nhist;
    double lo = INFINITY, hi = -INFINITY;
    size_t best = (size_t)-1;
    for (size_t i = 0; i < n; i++) {
        double f = R->hf[i];
        if (!isfinite(f)) continue;
        lo = fmin(lo, f), hi = fmax(hi, f);
        if (best == (size_t)-1 || (b->maximize ? f > R->hf[best] : f < R->hf[best])) best = i;
    }
    sfig *f = rq_srep_fig_new(R, "history", NULL);
    if (!f) return RQ_ERR_NOMEM;
    snprintf(f->title, sizeof f->title, "%s at every evaluation", b->objective.name);
    double y0, y1, x0, x1;
    int lg;
    rq_srep_y_range(lo, hi, &y0, &y1, &lg);
    rq_plot_nice_range(0, (double)(n ? n : 1), 0, &x0, &x1);
    rq_plot_panel p;
    rq_plot_panel_init(&p, 90, 50, 560, 280, x0, x1, 0, y0, y1, lg);
    rq_svg w;
    rq_srep_fig_writer(R, f, &w);
    rq_plot_svg_begin(&w, FIG_W, 400, f->title, "The objective of every evaluation and the best so far.");
    rq_srep_fig_title(&w, f->title);
    rq_plot_panel_begin(&w, &p, b->objective.name, RQ_PLOT_LABELS, "evaluation", RQ_PLOT_LABELS, b->objective.name);
    rq_plot_clip_begin(&w, &p);
    /* best so far: a step line */
    size_t m = 0;
    double run = NAN;
    for (size_t i = 0; i < n; i++) {
        double fv = R->hf[i];
        if (isfinite(fv) && (!isfinite(run) || (b->maximize ? fv > run : fv < run))) run = fv;
        if (!isfinite(run)) continue;
        if (m) {
            xs[m] = (double)(i + 1);
            ys[m] = ys[m - 1];
            m++;
        }
        xs[m] = (double)(i + 1);
        ys[m++] = run;
    }
    rq_plot_line(&w, &p, m, xs, ys, rq_plot_color(5), "", 2.2, "best", "best so far");
    run = NAN;
    for (size_t i = 0; i < n; i++) {
        double fv = R->hf[i];
        if (isfinite(fv) && (!isfinite(run) || (b->maximize ? fv > run : fv < run))) run = fv;
        if (!isfinite(fv)) continue;
        char tip[300];
        size_t off = (size_t)snprintf(tip, sizeof tip, "evaluation %zu: %s = %.6g at", i + 1, b->objective.name, fv);
        for (size_t k = 0; k < b->nvar && off < sizeof tip; k++)
            off += (size_t)snprintf(tip + off, sizeof tip - off, "%s %s = %.6g", k ? "," : "", b->var[k].path,
                                    R->hx[i * b->nvar + k]);
        rq_page_circle(&w, rq_plot_map(&p.sx, (double)(i + 1)), rq_plot_map(&p.sy, fv), 3, "#ffffff",
                       rq_plot_color(0), 1.2);
        rq_svg_attr(&w, "class", "evaluation");
        rq_svg_attr_fmt(&w, "data-eval", "%zu", i + 1);
        rq_svg_attr_val(&w, "data-value", fv);
        rq_svg_attr_val(&w, "data-best", run);
        rq_page_tooltip(&w, tip);
        rq_svg_close(&w);
    }
    if (best != (size_t)-1) {
        char tip[200];
        char num[RQ_NUM_BUFSIZE];
        rq_num_format(num, R->hf[best]);
        snprintf(tip, sizeof tip, "best: evaluation %zu, %s = %s", best + 1, b->objective.name, num);
        rq_svg_open(&w, "g");
        rq_svg_attr(&w, "class", "optimum");
        rq_svg_attr_fmt(&w, "data-eval", "%zu", best + 1);
        rq_svg_attr_val(&w, "data-value", R->hf[best]);
        rq_page_tooltip(&w, tip);
        rq_page_circle(&w, rq_plot_map(&p.sx, (double)(best + 1)), rq_plot_map(&p.sy, R->hf[best]), 7, "none", INK,
                       1.8);
        rq_svg_close(&w);
        rq_svg_close(&w);
    }
    rq_svg_close(&w);
    rq_svg_close(&w);
    rq_plot_legend_item items[3] = {{"evaluation", rq_plot_color(0), NULL, 2},
                                    {"best so far", rq_plot_color(5), "", 0},
                                    {"best", INK, NULL, 2}};
    rq_plot_legend(&w, 656, 50, 3, items, 1, 108);
    char cap[400];
    snprintf(cap, sizeof cap, "The objective %s (%s over %zu point%s of over:) of every evaluation NLopt asked for, in "
                              "order, and the best so far; stopped: %s.",
             b->objective.name, b->agg_mean ? "mean" : "max", b->nover ? b->nover : 1, b->nover > 1 ? "s" : "",
             R->stop ? R->stop : "");
    return rq_srep_fig_done(R, f, &w, cap);
}

rq_status rq_srep_fig_variables(srep *R, double *xs, double *ys)
{
    const rq_batch *b = R->b;
    size_t n = R->nhist, nv = b->nvar;
    sfig *f = rq_srep_fig_new(R, "variables", NULL);
    if (!f) return RQ_ERR_NOMEM;
    snprintf(f->title, sizeof f->title, "Variables at every evaluation");
    double ph = 110, gap = 44, top = 46, height = top + (double)nv * (ph + gap) + 6;
    double x0, x1;
    rq_plot_nice_range(0, (double)(n ? n : 1), 0, &x0, &x1);
    rq_svg w;
    rq_srep_fig_writer(R, f, &w);
    rq_plot_svg_begin(&w, FIG_W, height, f->title, "Each variable against the evaluation, within its bounds.");
    rq_srep_fig_title(&w, f->title);
    for (size_t k = 0; k < nv; k++) {
        double y0, y1;
        rq_plot_nice_range(b->lo[k], b->hi[k], 0, &y0, &y1);
        rq_plot_panel p;
        rq_plot_panel_init(&p, 90, top + (double)k * (ph + gap), 560, ph, x0, x1, 0, y0, y1, 0);
        p.ytarget = 3;
        rq_plot_panel_begin(&w, &p, b->var[k].path, RQ_PLOT_LABELS, k + 1 == nv ? "evaluation" : NULL, RQ_PLOT_LABELS,
                            NULL);
        rq_svg_label(&w, p.x + p.w + 10, p.y + 14, "start", 11, INK, 0, "bold", b->var[k].path);
        rq_plot_clip_begin(&w, &p);
        for (int e = 0; e < 2; e++) {
            double py = rq_plot_map(&p.sy, e ? b->hi[k] : b->lo[k]);
            rq_svg_line(&w, p.x, py, p.x + p.w, py, MUTED, 1, "6 4");
        }
        for (size_t i = 0; i < n; i++) {
            xs[i] = (double)(i + 1);
            ys[i] = R->hx[i * nv + k];
        }
        rq_plot_line(&w, &p, n, xs, ys, rq_plot_color(1), "", 1.5, b->var[k].path, b->var[k].path);
        for (size_t i = 0; i < n; i++) {
            char tip[160];
            snprintf(tip, sizeof tip, "evaluation %zu: %s = %.6g", i + 1, b->var[k].path, ys[i]);
            rq_page_circle(&w, rq_plot_map(&p.sx, xs[i]), rq_plot_map(&p.sy, ys[i]), 2.4, rq_plot_color(1), NULL, 0);
            rq_svg_attr(&w, "class", "variable");
            rq_svg_attr_fmt(&w, "data-eval", "%zu", i + 1);
            rq_svg_attr_val(&w, "data-value", ys[i]);
            rq_page_tooltip(&w, tip);
            rq_svg_close(&w);
        }
        if (R->xopt) {
            double py = rq_plot_map(&p.sy, R->xopt[k]);
            rq_svg_line(&w, p.x, py, p.x + p.w, py, INK, 1.2, NULL);
        }
        rq_svg_close(&w);
        rq_svg_close(&w);
    }
    return rq_srep_fig_done(R, f, &w, "Each variable at every evaluation (dashed: its bounds; solid: the optimum reported).");
}
