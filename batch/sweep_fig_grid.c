/*
 * sweep_fig_grid.c — the figures of a sweep's points (batch/sweep_report.h):
 * the heat map of a 2-D grid with its colour bar and minimum, its rows as
 * lines, a 1-D sweep per metric, and the scatter of other designs.
 */
#include <math.h>
#include <stdarg.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "mem.h"
#include "sweep_report.h"

/* ---- 2-D grid: heat map ------------------------------------------------------- */

rq_status rq_srep_fig_heat(srep *R, size_t k)
{
    const rq_batch *b = R->b;
    size_t nr = b->shape[0], ncl = b->shape[1];
    double lo, hi;
    size_t amin = rq_srep_col_range(R, k, &lo, &hi);
    sfig *f = rq_srep_fig_new(R, "heat", b->col[k].name);
    if (!f) return RQ_ERR_NOMEM;
    snprintf(f->title, sizeof f->title, "%s over the grid", b->col[k].name);
    double gx = 110, gy = 56, gw = 520, ch = fmin(40, fmax(8, 340.0 / (double)nr)), gh = ch * (double)nr;
    double cw = gw / (double)ncl, height = gy + gh + 70;
    cscale cs = rq_srep_cscale_of(lo, hi);
    rq_svg w;
    rq_srep_fig_writer(R, f, &w);
    char desc[400];
    snprintf(desc, sizeof desc, "Heat map of %s: %s across (%zu values), %s up (%zu values); the minimum is marked.",
             b->col[k].name, b->param[1].path, ncl, b->param[0].path, nr);
    rq_plot_svg_begin(&w, FIG_W, height, f->title, desc);
    rq_srep_fig_title(&w, f->title);
    rq_svg_open(&w, "g");
    rq_svg_attr(&w, "class", "heatmap");
    rq_svg_attr(&w, "data-column", b->col[k].name);
    rq_svg_attr(&w, "data-rows", b->param[0].path);
    rq_svg_attr(&w, "data-cols", b->param[1].path);
    int show_num = cw >= 46 && ch >= 16;
    for (size_t r = 0; r < nr; r++)
        for (size_t c = 0; c < ncl; c++) {
            size_t i = r * ncl + c;
            double v = value(R, i, k);
            double x = gx + cw * (double)c, y = gy + gh - ch * (double)(r + 1);
            char col[8], tip[512];
            if (isfinite(v)) rq_plot_viridis(rq_srep_cscale_t(&cs, v), col);
            rq_srep_point_text(R, i, (long)k, tip, sizeof tip);
            rq_svg_open(&w, "rect");
            rq_svg_attr(&w, "class", "cell");
            rq_svg_attr_num(&w, "x", x);
            rq_svg_attr_num(&w, "y", y);
            rq_svg_attr_num(&w, "width", cw);
            rq_svg_attr_num(&w, "height", ch);
            rq_svg_attr_fmt(&w, "data-point", "%zu", i);
            rq_svg_attr_fmt(&w, "data-row", "%zu", r);
            rq_svg_attr_fmt(&w, "data-col", "%zu", c);
            rq_svg_attr_val(&w, "data-x", param(R, i, 1));
            rq_svg_attr_val(&w, "data-y", param(R, i, 0));
            if (isfinite(v)) {
                rq_svg_attr_val(&w, "data-value", v);
                rq_svg_attr(&w, "fill", col);
            } else {
                rq_svg_attr(&w, "data-status", R->have[i] ? "error" : "missing");
                rq_svg_attr(&w, "fill", R->have[i] ? "#b0b0b0" : "#f0f0f0");
            }
            rq_svg_attr(&w, "stroke", "#ffffff");
            rq_svg_attr_num(&w, "stroke-width", 0.5);
            rq_page_tooltip(&w, tip);
            rq_svg_close(&w);
            if (show_num) {
                char t[32];
                if (isfinite(v)) snprintf(t, sizeof t, "%.3g", v);
                else snprintf(t, sizeof t, "%s", R->have[i] ? "failed" : "\xE2\x80\x94");
                rq_svg_label(&w, x + cw / 2, y + ch / 2 + 4, "middle", 9.5,
                             isfinite(v) ? rq_plot_ink_on(col) : INK, 0, NULL, t);
            }
        }
    rq_svg_close(&w);
    /* axes: a tick label at every cell (every k-th when they would crowd) */
    rq_svg_open(&w, "g");
    rq_svg_attr(&w, "class", "axes");
    rq_svg_open(&w, "rect");
    rq_svg_attr_num(&w, "x", gx);
    rq_svg_attr_num(&w, "y", gy);
    rq_svg_attr_num(&w, "width", gw);
    rq_svg_attr_num(&w, "height", gh);
    rq_svg_attr(&w, "fill", "none");
    rq_svg_attr(&w, "stroke", INK);
    rq_svg_close(&w);
    size_t xs = (size_t)ceil(44.0 / cw), ys = (size_t)ceil(14.0 / ch);
    for (size_t c = 0; c < ncl; c += xs ? xs : 1) {
        char t[32];
        rq_srep_num6(t, sizeof t, param(R, c, 1));
        double px = gx + cw * ((double)c + 0.5);
        rq_svg_line(&w, px, gy + gh, px, gy + gh + 4, INK, 0, NULL);
        rq_svg_label(&w, px, gy + gh + 17, "middle", 10.5, INK, 0, NULL, t);
    }
    for (size_t r = 0; r < nr; r += ys ? ys : 1) {
        char t[32];
        rq_srep_num6(t, sizeof t, param(R, r * ncl, 0));
        double py = gy + gh - ch * ((double)r + 0.5);
        rq_svg_line(&w, gx - 4, py, gx, py, INK, 0, NULL);
        rq_svg_label(&w, gx - 7, py + 4, "end", 10.5, INK, 0, NULL, t);
    }
    rq_svg_label(&w, gx + gw / 2, gy + gh + 36, "middle", 12, INK, 0, NULL, b->param[1].path);
    rq_svg_label(&w, gx - 62, gy + gh / 2, "middle", 12, INK, -90, NULL, b->param[0].path);
    rq_svg_close(&w);
    if (amin != (size_t)-1) {
        size_t r = amin / ncl, c = amin % ncl;
        double cx = gx + cw * ((double)c + 0.5), cy = gy + gh - ch * ((double)r + 0.5);
        char tip[512], t2[600];
        rq_srep_point_text(R, amin, (long)k, tip, sizeof tip);
        snprintf(t2, sizeof t2, "minimum: %s", tip);
        rq_svg_open(&w, "g");
        rq_svg_attr(&w, "class", "minimum");
        rq_svg_attr_fmt(&w, "data-point", "%zu", amin);
        rq_svg_attr_val(&w, "data-value", lo);
        rq_svg_attr_val(&w, "data-x", param(R, amin, 1));
        rq_svg_attr_val(&w, "data-y", param(R, amin, 0));
        rq_page_tooltip(&w, t2);
                for (int pass = 0; pass < 2; pass++) { /* a black frame inside a white one: seen on any colour */
            double in = pass ? 3.2 : 1.4;
            rq_svg_open(&w, "rect");
            rq_svg_attr_num(&w, "x", cx - cw / 2 + in);
            rq_svg_attr_num(&w, "y", cy - ch / 2 + in);
            rq_svg_attr_num(&w, "width", fmax(1, cw - 2 * in));
            rq_svg_attr_num(&w, "height", fmax(1, ch - 2 * in));
            rq_svg_attr(&w, "fill", "none");
            rq_svg_attr(&w, "stroke", pass ? INK : "#ffffff");
            rq_svg_attr_num(&w, "stroke-width", pass ? 2.2 : 2.8);
            rq_svg_close(&w);
        }
        rq_svg_close(&w);
        char lab[64];
        snprintf(lab, sizeof lab, "min %.4g", lo);
        rq_svg_label(&w, gx + gw, gy - 8, "end", 11, INK, 0, "bold", lab);
    }
    rq_srep_colour_bar(&w, &cs, gx + gw + 44, gy + 10, fmin(gh - 10, 260), b->col[k].name);
    char cap[600];
    snprintf(cap, sizeof cap,
             "%s at every point of the grid, %s across and %s up; colour: viridis%s from %.6g to %.6g; the frame marks "
             "the smallest value%s.",
             b->col[k].name, b->param[1].path, b->param[0].path, cs.log ? " (log scale)" : "", lo, hi,
             R->present < R->np || R->failed ? " among the points computed (grey: failed, light: not in this directory)"
                                              : "");
    if (amin == (size_t)-1)
        snprintf(cap, sizeof cap, "%s over the grid: no point has a value yet.", b->col[k].name);
    return rq_srep_fig_done(R, f, &w, cap);
}

/* ---- line plots --------------------------------------------------------------- */


/* Markers of one series: class "point" with the point, x and value. */
static void markers(rq_svg *w, const srep *R, const rq_plot_panel *p, size_t n, const size_t *idx, const double *x,
                    const double *y, size_t k, const char *color, int filled, const char *extra_name,
                    const char *extra_val)
{
    for (size_t j = 0; j < n; j++) {
        if (!isfinite(y[j])) continue;
        char tip[512];
        rq_srep_point_text(R, idx[j], (long)k, tip, sizeof tip);
        rq_page_circle(w, rq_plot_map(&p->sx, x[j]), rq_plot_map(&p->sy, y[j]), 3.2, filled ? color : "#ffffff",
                       color, 1.4);
        rq_svg_attr(w, "class", "point");
        rq_svg_attr_fmt(w, "data-point", "%zu", idx[j]);
        rq_svg_attr(w, "data-column", R->b->col[k].name);
        if (extra_name) rq_svg_attr(w, extra_name, extra_val);
        rq_svg_attr_val(w, "data-x", x[j]);
        rq_svg_attr_val(w, "data-value", y[j]);
        rq_page_tooltip(w, tip);
        rq_svg_close(w);
    }
}

static void min_marker(rq_svg *w, const srep *R, const rq_plot_panel *p, size_t i, double x, size_t k)
{
    double v = value(R, i, k);
    char tip[512], t2[600];
    rq_srep_point_text(R, i, (long)k, tip, sizeof tip);
    snprintf(t2, sizeof t2, "minimum: %s", tip);
    rq_svg_open(w, "g");
    rq_svg_attr(w, "class", "minimum");
    rq_svg_attr(w, "data-column", R->b->col[k].name);
    rq_svg_attr_fmt(w, "data-point", "%zu", i);
    rq_svg_attr_val(w, "data-x", x);
    rq_svg_attr_val(w, "data-value", v);
    rq_page_tooltip(w, t2);
    rq_page_circle(w, rq_plot_map(&p->sx, x), rq_plot_map(&p->sy, v), 7, "none", INK, 1.6);
    rq_svg_close(w);
    rq_svg_close(w);
}

/* One metric (the body of the columns after "CONF:") against the one
 * swept parameter, a line per configuration. */
rq_status rq_srep_fig_sweep1(srep *R, const char *body, const size_t *cols, size_t ncols, const size_t *order,
                            double *xs, double *ys)
{
    const rq_batch *b = R->b;
    double lo = INFINITY, hi = -INFINITY, xlo = INFINITY, xhi = -INFINITY;
    for (size_t j = 0; j < ncols; j++)
        for (size_t i = 0; i < R->np; i++) {
            double v = value(R, i, cols[j]);
            if (isfinite(v)) lo = fmin(lo, v), hi = fmax(hi, v);
        }
    for (size_t i = 0; i < R->np; i++) xlo = fmin(xlo, param(R, i, 0)), xhi = fmax(xhi, param(R, i, 0));
    sfig *f = rq_srep_fig_new(R, "sweep", body);
    if (!f) return RQ_ERR_NOMEM;
    snprintf(f->title, sizeof f->title, "%s against %s", body, b->param[0].path);
    double y0, y1, x0, x1;
    int lg;
    rq_srep_y_range(lo, hi, &y0, &y1, &lg);
    rq_plot_nice_range(xlo, xhi, 0, &x0, &x1);
    double height = 400;
    rq_plot_panel p;
    rq_plot_panel_init(&p, 90, 50, 560, 280, x0, x1, 0, y0, y1, lg);
    rq_svg w;
    rq_srep_fig_writer(R, f, &w);
    rq_plot_svg_begin(&w, FIG_W, height, f->title, "One line per configuration; the circles are the points.");
    rq_srep_fig_title(&w, f->title);
    rq_plot_panel_begin(&w, &p, body, RQ_PLOT_LABELS, b->param[0].path, RQ_PLOT_LABELS, body);
    rq_plot_clip_begin(&w, &p);
    rq_plot_legend_item items[64];
    size_t nleg = 0;
    for (size_t j = 0; j < ncols; j++) {
        size_t k = cols[j], n = 0;
        size_t cf = b->col[k].conf;
        const char *color = rq_plot_color(cf), *dash = rq_plot_dash(cf);
        for (size_t t = 0; t < R->np; t++) {
            xs[n] = param(R, order[t], 0);
            ys[n++] = value(R, order[t], k);
        }
        rq_plot_line(&w, &p, n, xs, ys, color, dash, 2, b->conf_name[cf], b->col[k].name);
        if (n <= MAX_MARKS) markers(&w, R, &p, n, order, xs, ys, k, color, 1, NULL, NULL);
        double mlo, mhi;
        size_t am = rq_srep_col_range(R, k, &mlo, &mhi);
        if (am != (size_t)-1) min_marker(&w, R, &p, am, param(R, am, 0), k);
        if (nleg < 64) items[nleg++] = (rq_plot_legend_item){b->conf_name[cf], color, dash, 1};
    }
    rq_svg_close(&w); /* clip */
    rq_svg_close(&w); /* panel */
    rq_plot_legend(&w, 656, 50, nleg, items, 1, 108);
    char cap[400];
    snprintf(cap, sizeof cap, "%s of each configuration against %s; the large circles mark each line's minimum.", body,
             b->param[0].path);
    return rq_srep_fig_done(R, f, &w, cap);
}

/* 2-D grid: column k against the second axis, one line per value of the
 * first (at most MAX_LINES of them, evenly chosen). */
rq_status rq_srep_fig_rows(srep *R, size_t k, double *xs, double *ys, size_t *idx)
{
    const rq_batch *b = R->b;
    size_t nr = b->shape[0], ncl = b->shape[1];
    double lo, hi, xlo = INFINITY, xhi = -INFINITY;
    size_t amin = rq_srep_col_range(R, k, &lo, &hi);
    for (size_t c = 0; c < ncl; c++) xlo = fmin(xlo, param(R, c, 1)), xhi = fmax(xhi, param(R, c, 1));
    sfig *f = rq_srep_fig_new(R, "rows", b->col[k].name);
    if (!f) return RQ_ERR_NOMEM;
    snprintf(f->title, sizeof f->title, "%s against %s", b->col[k].name, b->param[1].path);
    double y0, y1, x0, x1;
    int lg;
    rq_srep_y_range(lo, hi, &y0, &y1, &lg);
    rq_plot_nice_range(xlo, xhi, 0, &x0, &x1);
    rq_plot_panel p;
    rq_plot_panel_init(&p, 90, 50, 520, 280, x0, x1, 0, y0, y1, lg);
    rq_svg w;
    rq_srep_fig_writer(R, f, &w);
    rq_plot_svg_begin(&w, FIG_W, 400, f->title, "One line per value of the first grid axis.");
    rq_srep_fig_title(&w, f->title);
    rq_plot_panel_begin(&w, &p, b->col[k].name, RQ_PLOT_LABELS, b->param[1].path, RQ_PLOT_LABELS, b->col[k].name);
    rq_plot_clip_begin(&w, &p);
    size_t nl = nr < MAX_LINES ? nr : MAX_LINES;
    rq_plot_legend_item items[MAX_LINES];
    char labels[MAX_LINES][96];
    for (size_t l = 0; l < nl; l++) {
        size_t r = nl == 1 ? 0 : (l * (nr - 1) + (nl - 1) / 2) / (nl - 1);
        const char *color = rq_plot_color(l + 1), *dash = rq_plot_dash(l + 1);
        char v0[32], rowv[32];
        rq_srep_num6(v0, sizeof v0, param(R, r * ncl, 0));
        snprintf(labels[l], sizeof labels[l], "%s = %s", b->param[0].path, v0);
        snprintf(rowv, sizeof rowv, "%zu", r);
        for (size_t c = 0; c < ncl; c++) {
            idx[c] = r * ncl + c;
            xs[c] = param(R, idx[c], 1);
            ys[c] = value(R, idx[c], k);
        }
        rq_plot_line(&w, &p, ncl, xs, ys, color, dash, 2, labels[l], labels[l]);
        markers(&w, R, &p, ncl, idx, xs, ys, k, color, 1, "data-row", rowv);
        items[l] = (rq_plot_legend_item){labels[l], color, dash, 1};
    }
    if (amin != (size_t)-1) min_marker(&w, R, &p, amin, param(R, amin, 1), k);
    rq_svg_close(&w);
    rq_svg_close(&w);
    rq_plot_legend(&w, 618, 50, nl, items, 1, 146);
    char cap[500];
    snprintf(cap, sizeof cap, "%s against %s, one line per value of %s%s; the large circle marks the grid's minimum.",
             b->col[k].name, b->param[1].path, b->param[0].path,
             nr > nl ? " (an evenly spaced choice of them; every value is in the heat map)" : "");
    return rq_srep_fig_done(R, f, &w, cap);
}

/* ---- scattered points ---------------------------------------------------------- */

rq_status rq_srep_fig_scatter(srep *R, size_t k)
{
    const rq_batch *b = R->b;
    double lo, hi, xlo = INFINITY, xhi = -INFINITY, ylo = INFINITY, yhi = -INFINITY;
    size_t amin = rq_srep_col_range(R, k, &lo, &hi);
    for (size_t i = 0; i < R->np; i++) {
        xlo = fmin(xlo, param(R, i, 0)), xhi = fmax(xhi, param(R, i, 0));
        ylo = fmin(ylo, param(R, i, 1)), yhi = fmax(yhi, param(R, i, 1));
    }
    sfig *f = rq_srep_fig_new(R, "scatter", b->col[k].name);
    if (!f) return RQ_ERR_NOMEM;
    snprintf(f->title, sizeof f->title, "%s at the points", b->col[k].name);
    double x0, x1, y0, y1;
    rq_plot_nice_range(xlo, xhi, 0, &x0, &x1);
    rq_plot_nice_range(ylo, yhi, 0, &y0, &y1);
    cscale cs = rq_srep_cscale_of(lo, hi);
    rq_plot_panel p;
    rq_plot_panel_init(&p, 90, 50, 520, 320, x0, x1, 0, y0, y1, 0);
    rq_svg w;
    rq_srep_fig_writer(R, f, &w);
    rq_plot_svg_begin(&w, FIG_W, 440, f->title, "Each point at its first two parameters, coloured by the value.");
    rq_srep_fig_title(&w, f->title);
    rq_plot_panel_begin(&w, &p, b->col[k].name, RQ_PLOT_LABELS, b->param[0].path, RQ_PLOT_LABELS, b->param[1].path);
    rq_plot_clip_begin(&w, &p);
    for (size_t i = 0; i < R->np && i < MAX_MARKS; i++) {
        double v = value(R, i, k);
        char col[8], tip[512];
        rq_srep_point_text(R, i, (long)k, tip, sizeof tip);
        if (isfinite(v)) rq_plot_viridis(rq_srep_cscale_t(&cs, v), col);
        rq_page_circle(&w, rq_plot_map(&p.sx, param(R, i, 0)), rq_plot_map(&p.sy, param(R, i, 1)), 4.5,
               isfinite(v) ? col : "#ffffff", isfinite(v) ? INK : MUTED, 0.6);
        rq_svg_attr(&w, "class", "point");
        rq_svg_attr_fmt(&w, "data-point", "%zu", i);
        rq_svg_attr_val(&w, "data-x", param(R, i, 0));
        rq_svg_attr_val(&w, "data-y", param(R, i, 1));
        if (isfinite(v)) rq_svg_attr_val(&w, "data-value", v);
        else rq_svg_attr(&w, "data-status", R->have[i] ? "error" : "missing");
        rq_page_tooltip(&w, tip);
        rq_svg_close(&w);
    }
    if (amin != (size_t)-1) {
        char tip[512], t2[600];
        rq_srep_point_text(R, amin, (long)k, tip, sizeof tip);
        snprintf(t2, sizeof t2, "minimum: %s", tip);
        rq_svg_open(&w, "g");
        rq_svg_attr(&w, "class", "minimum");
        rq_svg_attr_fmt(&w, "data-point", "%zu", amin);
        rq_svg_attr_val(&w, "data-value", lo);
        rq_page_tooltip(&w, t2);
        rq_page_circle(&w, rq_plot_map(&p.sx, param(R, amin, 0)), rq_plot_map(&p.sy, param(R, amin, 1)), 9, "none",
                       INK, 1.8);
        rq_svg_close(&w);
        rq_svg_close(&w);
    }
    rq_svg_close(&w);
    rq_svg_close(&w);
    rq_srep_colour_bar(&w, &cs, 660, 70, 260, b->col[k].name);
    char cap[500];
    snprintf(cap, sizeof cap,
             "%s at every point (%s across, %s up%s), coloured by viridis%s; the large circle marks the smallest value.",
             b->col[k].name, b->param[0].path, b->param[1].path,
             b->nparams > 2 ? "; the other parameters are in the table" : "", cs.log ? " on a log scale" : "");
    return rq_srep_fig_done(R, f, &w, cap);
}
