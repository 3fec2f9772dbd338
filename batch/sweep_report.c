/*
 * sweep_report.c — the pictures of a batch run: report.html and the figures in plots/
 * of a sweep, a population or a tuning (docs/batch.md, docs/report.md).
 *
 * A sweep's report is drawn from what sweep.csv is assembled from — the
 * manifest and the point records (runtime/sweep.c, assemble) — and from
 * nothing else: no path, no time, no machine.  So a run, a resumed run and
 * a merge of shards write the same bytes, as they do for sweep.csv.
 *
 *   grid of 2 axes   heat-COL.svg: the column over the grid (viridis, colour
 *                    bar, the minimum marked), rows-COL.svg: one line per
 *                    value of the first axis against the second
 *   1 parameter      sweep-METRIC.svg: each metric against the swept value,
 *                    one line per configuration
 *   otherwise        scatter-COL.svg: the first two parameters, each point
 *                    coloured by the column (Latin hypercube, lists, grids
 *                    of more axes)
 *   population       population-av.svg: the percentiles of a_v per seat and
 *                    configuration (the numbers of population.json),
 *                    population-pi.svg: histograms of PI per configuration
 *   optimize         history.svg: the objective of every evaluation and
 *                    the best so far, variables.svg: the variables tried
 * and tables of the points.  Figures are drawn with runtime/plot.c into
 * memory, written atomically, and inlined in report.html (no script, no
 * reference outside the page); every cell, marker and bar carries its value
 * in data-* attributes and a <title> tooltip, so tests/cli/sweep_report.sh
 * reads the numbers back.
 */
#include <math.h>
#include <stdarg.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "mem.h"
#include "page.h"
#include "plot.h"
#include "report.h"
#include "svg.h"
#include "sweep.h"

#define INK "#222222"
#define MUTED "#666666"
#define FIG_W 780.0
#define MAX_CELLS 40000     /* heat-map cells drawn (larger grids: table and CSV only) */
#define MAX_MARKS 20000     /* scatter and line markers */
#define MAX_ROWS_TABLE 1000 /* rows of the points table */
#define MAX_LINES 8         /* lines of a rows-COL figure (rows chosen evenly) */

typedef rq_fig sfig; /* runtime/page.h */

typedef struct srep {
    const rq_batch *b;
    const rq_pt_record *rec;
    const char *have;
    size_t np, nc;          /* points, columns */
    double *val;            /* np x nc: NaN when missing or failed */
    size_t present, failed;
    /* optimize */
    size_t nhist;
    const double *hx, *hf;
    const double *xopt;
    double fopt;
    const char *stop;
    int evals;
    rq_figs figs;           /* ids "s<index>-" */
    int nomem;
    char *err;
    size_t errlen;
} srep;

static void set_err(srep *R, const char *fmt, ...) __attribute__((format(printf, 2, 3)));
static void set_err(srep *R, const char *fmt, ...)
{
    if (!R->errlen) return;
    va_list ap;
    va_start(ap, fmt);
    vsnprintf(R->err, R->errlen, fmt, ap);
    va_end(ap);
}

/* ---- figures: bookkeeping ------------------------------------------------- */

static sfig *fig_new(srep *R, const char *stem, const char *part) { return rq_figs_new(&R->figs, stem, part); }

static void fig_writer(const srep *R, const sfig *f, rq_svg *w) { rq_figs_writer(&R->figs, f, w); }

/* Keep the finished document; a figure that failed is dropped and the
 * status says why. */
static rq_status fig_done(srep *R, sfig *f, rq_svg *w, const char *caption)
{
    return rq_figs_done(&R->figs, f, w, caption, R->err, R->errlen);
}

static void fig_title(rq_svg *w, const char *title)
{
    rq_svg_label(w, FIG_W / 2, 22, "middle", 15, INK, 0, "bold", title);
}

/* "%.6g" with -0 shown as 0 */
static void num6(char *buf, size_t n, double v)
{
    snprintf(buf, n, "%.6g", v == 0 ? 0.0 : v);
}

/* ---- values and scales -------------------------------------------------------- */

static double value(const srep *R, size_t i, size_t k) { return R->val[i * R->nc + k]; }

static double param(const srep *R, size_t i, size_t k) { return R->b->values[i * R->b->nparams + k]; }

/* Range of the finite values of column k; argmin (SIZE_MAX: none). */
static size_t col_range(const srep *R, size_t k, double *lo, double *hi)
{
    size_t arg = (size_t)-1;
    *lo = INFINITY;
    *hi = -INFINITY;
    for (size_t i = 0; i < R->np; i++) {
        double v = value(R, i, k);
        if (!isfinite(v)) continue;
        if (v < *lo) {
            *lo = v;
            arg = i;
        }
        if (v > *hi) *hi = v;
    }
    return arg;
}

/* A colour scale over [lo, hi]: logarithmic when the values are positive
 * and span more than a factor 10 (as the seat maps of the study report). */
typedef struct cscale {
    double lo, hi;
    int log;
} cscale;

static cscale cscale_of(double lo, double hi)
{
    cscale c = {lo, hi, lo > 0 && hi / lo > 10};
    return c;
}

static double cscale_t(const cscale *c, double v)
{
    if (!(c->hi > c->lo)) return 0.5;
    if (c->log) return (log10(v) - log10(c->lo)) / (log10(c->hi) - log10(c->lo));
    return (v - c->lo) / (c->hi - c->lo);
}

static void colour_bar(rq_svg *w, const cscale *c, double x, double y, double h, const char *label)
{
    rq_plot_colour_bar_begin(w, c->lo, c->hi, c->log, x, y, h);
    if (c->hi > c->lo) {
        rq_plot_scale s = {c->lo, c->hi, y + h, y, c->log};
        rq_plot_tick t[RQ_PLOT_MAX_TICKS];
        size_t n = rq_plot_ticks(&s, 5, t, RQ_PLOT_MAX_TICKS);
        for (size_t i = 0; i < n; i++) {
            if (t[i].v < c->lo || t[i].v > c->hi) continue;
            double py = rq_plot_map(&s, t[i].v);
            rq_svg_line(w, x + 16, py, x + (t[i].major ? 21 : 19), py, INK, 0, NULL);
            if (t[i].major) rq_svg_label(w, x + 24, py + 4, "start", 10, INK, 0, NULL, t[i].label);
        }
    } else {
        char b[32];
        num6(b, sizeof b, c->lo);
        rq_svg_label(w, x + 24, y + h / 2 + 4, "start", 10, INK, 0, NULL, b);
    }
    rq_svg_label(w, x + 8, y - 10, "middle", 11, INK, 0, NULL, label);
    rq_svg_close(w);
}

/* Tooltip text of point i: its parameters, then "COL = value". */
static void point_text(const srep *R, size_t i, long k, char *buf, size_t n)
{
    const rq_batch *b = R->b;
    size_t off = (size_t)snprintf(buf, n, "point %zu", i);
    for (size_t p = 0; p < b->nparams && p < 4 && off < n; p++) {
        char v[32];
        num6(v, sizeof v, param(R, i, p));
        off += (size_t)snprintf(buf + off, n - off, "%s %s = %s", p ? "," : ":", b->param[p].path, v);
    }
    if (b->nparams > 4 && off < n) off += (size_t)snprintf(buf + off, n - off, ", ...");
    if (k < 0 || off >= n) return;
    double v = value(R, i, (size_t)k);
    if (isfinite(v)) snprintf(buf + off, n - off, "; %s = %.6g", b->col[k].name, v);
    else if (!R->have[i]) snprintf(buf + off, n - off, "; not computed (missing from this directory)");
    else snprintf(buf + off, n - off, "; failed");
}

/* ---- 2-D grid: heat map ------------------------------------------------------- */

static rq_status fig_heat(srep *R, size_t k)
{
    const rq_batch *b = R->b;
    size_t nr = b->shape[0], ncl = b->shape[1];
    double lo, hi;
    size_t amin = col_range(R, k, &lo, &hi);
    sfig *f = fig_new(R, "heat", b->col[k].name);
    if (!f) return RQ_ERR_NOMEM;
    snprintf(f->title, sizeof f->title, "%s over the grid", b->col[k].name);
    double gx = 110, gy = 56, gw = 520, ch = fmin(40, fmax(8, 340.0 / (double)nr)), gh = ch * (double)nr;
    double cw = gw / (double)ncl, height = gy + gh + 70;
    cscale cs = cscale_of(lo, hi);
    rq_svg w;
    fig_writer(R, f, &w);
    char desc[400];
    snprintf(desc, sizeof desc, "Heat map of %s: %s across (%zu values), %s up (%zu values); the minimum is marked.",
             b->col[k].name, b->param[1].path, ncl, b->param[0].path, nr);
    rq_plot_svg_begin(&w, FIG_W, height, f->title, desc);
    fig_title(&w, f->title);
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
            if (isfinite(v)) rq_plot_viridis(cscale_t(&cs, v), col);
            point_text(R, i, (long)k, tip, sizeof tip);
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
        num6(t, sizeof t, param(R, c, 1));
        double px = gx + cw * ((double)c + 0.5);
        rq_svg_line(&w, px, gy + gh, px, gy + gh + 4, INK, 0, NULL);
        rq_svg_label(&w, px, gy + gh + 17, "middle", 10.5, INK, 0, NULL, t);
    }
    for (size_t r = 0; r < nr; r += ys ? ys : 1) {
        char t[32];
        num6(t, sizeof t, param(R, r * ncl, 0));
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
        point_text(R, amin, (long)k, tip, sizeof tip);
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
    colour_bar(&w, &cs, gx + gw + 44, gy + 10, fmin(gh - 10, 260), b->col[k].name);
    char cap[600];
    snprintf(cap, sizeof cap,
             "%s at every point of the grid, %s across and %s up; colour: viridis%s from %.6g to %.6g; the frame marks "
             "the smallest value%s.",
             b->col[k].name, b->param[1].path, b->param[0].path, cs.log ? " (log scale)" : "", lo, hi,
             R->present < R->np || R->failed ? " among the points computed (grey: failed, light: not in this directory)"
                                              : "");
    if (amin == (size_t)-1)
        snprintf(cap, sizeof cap, "%s over the grid: no point has a value yet.", b->col[k].name);
    return fig_done(R, f, &w, cap);
}

/* ---- line plots --------------------------------------------------------------- */

/* y range of a set of values: nice, logarithmic when positive over more
 * than a factor 20. */
static void y_range(double lo, double hi, double *a, double *bb, int *lg)
{
    *lg = lo > 0 && hi / lo > 20;
    rq_plot_nice_range(lo, hi, *lg, a, bb);
}

/* Markers of one series: class "point" with the point, x and value. */
static void markers(rq_svg *w, const srep *R, const rq_plot_panel *p, size_t n, const size_t *idx, const double *x,
                    const double *y, size_t k, const char *color, int filled, const char *extra_name,
                    const char *extra_val)
{
    for (size_t j = 0; j < n; j++) {
        if (!isfinite(y[j])) continue;
        char tip[512];
        point_text(R, idx[j], (long)k, tip, sizeof tip);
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
    point_text(R, i, (long)k, tip, sizeof tip);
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

/* Points ordered by their parameter 0 (equal values keep point order). */
typedef struct xkey {
    double x;
    size_t i;
} xkey;
static int cmp_xkey(const void *a, const void *c)
{
    const xkey *p = a, *q = c;
    return p->x < q->x ? -1 : p->x > q->x ? 1 : (p->i > q->i) - (p->i < q->i);
}

/* One metric (the body of the columns after "CONF:") against the one
 * swept parameter, a line per configuration. */
static rq_status fig_sweep1(srep *R, const char *body, const size_t *cols, size_t ncols, const size_t *order,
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
    sfig *f = fig_new(R, "sweep", body);
    if (!f) return RQ_ERR_NOMEM;
    snprintf(f->title, sizeof f->title, "%s against %s", body, b->param[0].path);
    double y0, y1, x0, x1;
    int lg;
    y_range(lo, hi, &y0, &y1, &lg);
    rq_plot_nice_range(xlo, xhi, 0, &x0, &x1);
    double height = 400;
    rq_plot_panel p;
    rq_plot_panel_init(&p, 90, 50, 560, 280, x0, x1, 0, y0, y1, lg);
    rq_svg w;
    fig_writer(R, f, &w);
    rq_plot_svg_begin(&w, FIG_W, height, f->title, "One line per configuration; the circles are the points.");
    fig_title(&w, f->title);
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
        size_t am = col_range(R, k, &mlo, &mhi);
        if (am != (size_t)-1) min_marker(&w, R, &p, am, param(R, am, 0), k);
        if (nleg < 64) items[nleg++] = (rq_plot_legend_item){b->conf_name[cf], color, dash, 1};
    }
    rq_svg_close(&w); /* clip */
    rq_svg_close(&w); /* panel */
    rq_plot_legend(&w, 656, 50, nleg, items, 1, 108);
    char cap[400];
    snprintf(cap, sizeof cap, "%s of each configuration against %s; the large circles mark each line's minimum.", body,
             b->param[0].path);
    return fig_done(R, f, &w, cap);
}

/* 2-D grid: column k against the second axis, one line per value of the
 * first (at most MAX_LINES of them, evenly chosen). */
static rq_status fig_rows(srep *R, size_t k, double *xs, double *ys, size_t *idx)
{
    const rq_batch *b = R->b;
    size_t nr = b->shape[0], ncl = b->shape[1];
    double lo, hi, xlo = INFINITY, xhi = -INFINITY;
    size_t amin = col_range(R, k, &lo, &hi);
    for (size_t c = 0; c < ncl; c++) xlo = fmin(xlo, param(R, c, 1)), xhi = fmax(xhi, param(R, c, 1));
    sfig *f = fig_new(R, "rows", b->col[k].name);
    if (!f) return RQ_ERR_NOMEM;
    snprintf(f->title, sizeof f->title, "%s against %s", b->col[k].name, b->param[1].path);
    double y0, y1, x0, x1;
    int lg;
    y_range(lo, hi, &y0, &y1, &lg);
    rq_plot_nice_range(xlo, xhi, 0, &x0, &x1);
    rq_plot_panel p;
    rq_plot_panel_init(&p, 90, 50, 520, 280, x0, x1, 0, y0, y1, lg);
    rq_svg w;
    fig_writer(R, f, &w);
    rq_plot_svg_begin(&w, FIG_W, 400, f->title, "One line per value of the first grid axis.");
    fig_title(&w, f->title);
    rq_plot_panel_begin(&w, &p, b->col[k].name, RQ_PLOT_LABELS, b->param[1].path, RQ_PLOT_LABELS, b->col[k].name);
    rq_plot_clip_begin(&w, &p);
    size_t nl = nr < MAX_LINES ? nr : MAX_LINES;
    rq_plot_legend_item items[MAX_LINES];
    char labels[MAX_LINES][96];
    for (size_t l = 0; l < nl; l++) {
        size_t r = nl == 1 ? 0 : (l * (nr - 1) + (nl - 1) / 2) / (nl - 1);
        const char *color = rq_plot_color(l + 1), *dash = rq_plot_dash(l + 1);
        char v0[32], rowv[32];
        num6(v0, sizeof v0, param(R, r * ncl, 0));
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
    return fig_done(R, f, &w, cap);
}

/* ---- scattered points ---------------------------------------------------------- */

static rq_status fig_scatter(srep *R, size_t k)
{
    const rq_batch *b = R->b;
    double lo, hi, xlo = INFINITY, xhi = -INFINITY, ylo = INFINITY, yhi = -INFINITY;
    size_t amin = col_range(R, k, &lo, &hi);
    for (size_t i = 0; i < R->np; i++) {
        xlo = fmin(xlo, param(R, i, 0)), xhi = fmax(xhi, param(R, i, 0));
        ylo = fmin(ylo, param(R, i, 1)), yhi = fmax(yhi, param(R, i, 1));
    }
    sfig *f = fig_new(R, "scatter", b->col[k].name);
    if (!f) return RQ_ERR_NOMEM;
    snprintf(f->title, sizeof f->title, "%s at the points", b->col[k].name);
    double x0, x1, y0, y1;
    rq_plot_nice_range(xlo, xhi, 0, &x0, &x1);
    rq_plot_nice_range(ylo, yhi, 0, &y0, &y1);
    cscale cs = cscale_of(lo, hi);
    rq_plot_panel p;
    rq_plot_panel_init(&p, 90, 50, 520, 320, x0, x1, 0, y0, y1, 0);
    rq_svg w;
    fig_writer(R, f, &w);
    rq_plot_svg_begin(&w, FIG_W, 440, f->title, "Each point at its first two parameters, coloured by the value.");
    fig_title(&w, f->title);
    rq_plot_panel_begin(&w, &p, b->col[k].name, RQ_PLOT_LABELS, b->param[0].path, RQ_PLOT_LABELS, b->param[1].path);
    rq_plot_clip_begin(&w, &p);
    for (size_t i = 0; i < R->np && i < MAX_MARKS; i++) {
        double v = value(R, i, k);
        char col[8], tip[512];
        point_text(R, i, (long)k, tip, sizeof tip);
        if (isfinite(v)) rq_plot_viridis(cscale_t(&cs, v), col);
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
        point_text(R, amin, (long)k, tip, sizeof tip);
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
    colour_bar(&w, &cs, 660, 70, 260, b->col[k].name);
    char cap[500];
    snprintf(cap, sizeof cap,
             "%s at every point (%s across, %s up%s), coloured by viridis%s; the large circle marks the smallest value.",
             b->col[k].name, b->param[0].path, b->param[1].path,
             b->nparams > 2 ? "; the other parameters are in the table" : "", cs.log ? " on a log scale" : "");
    return fig_done(R, f, &w, cap);
}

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

static rq_status fig_pop_av(srep *R, double *v)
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
    sfig *f = fig_new(R, "population-av", NULL);
    if (!f) return RQ_ERR_NOMEM;
    snprintf(f->title, sizeof f->title, "a_v per seat over the population");
    double y0, y1;
    int lg;
    y_range(lo, hi, &y0, &y1, &lg);
    rq_plot_panel p;
    rq_plot_panel_init(&p, 90, 50, 620, 300, 0, (double)(ns ? ns : 1), 0, y0, y1, lg);
    rq_svg w;
    fig_writer(R, f, &w);
    rq_plot_svg_begin(&w, FIG_W, 450, f->title, "Percentiles of a_v per seat and configuration over the samples.");
    fig_title(&w, f->title);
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
    return fig_done(R, f, &w, cap);
}

static rq_status fig_pop_pi(srep *R, double *v)
{
    const rq_batch *b = R->b;
    size_t ncf = b->nconf;
    sfig *f = fig_new(R, "population-pi", NULL);
    if (!f) return RQ_ERR_NOMEM;
    snprintf(f->title, sizeof f->title, "PI over the population");
    double ph = 96, top = 44, gap = 50, height = top + (double)ncf * (ph + gap) + 10;
    rq_svg w;
    fig_writer(R, f, &w);
    rq_plot_svg_begin(&w, FIG_W, height, f->title, "Histograms of the performance index per configuration.");
    fig_title(&w, f->title);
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
    return fig_done(R, f, &w, cap);
}

/* ---- optimize --------------------------------------------------------------------- */

static rq_status fig_history(srep *R, double *xs, double *ys)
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
    sfig *f = fig_new(R, "history", NULL);
    if (!f) return RQ_ERR_NOMEM;
    snprintf(f->title, sizeof f->title, "%s at every evaluation", b->objective.name);
    double y0, y1, x0, x1;
    int lg;
    y_range(lo, hi, &y0, &y1, &lg);
    rq_plot_nice_range(0, (double)(n ? n : 1), 0, &x0, &x1);
    rq_plot_panel p;
    rq_plot_panel_init(&p, 90, 50, 560, 280, x0, x1, 0, y0, y1, lg);
    rq_svg w;
    fig_writer(R, f, &w);
    rq_plot_svg_begin(&w, FIG_W, 400, f->title, "The objective of every evaluation and the best so far.");
    fig_title(&w, f->title);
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
        snprintf(tip, sizeof tip, "best: evaluation %zu, %s = %.17g", best + 1, b->objective.name, R->hf[best]);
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
    return fig_done(R, f, &w, cap);
}

static rq_status fig_variables(srep *R, double *xs, double *ys)
{
    const rq_batch *b = R->b;
    size_t n = R->nhist, nv = b->nvar;
    sfig *f = fig_new(R, "variables", NULL);
    if (!f) return RQ_ERR_NOMEM;
    snprintf(f->title, sizeof f->title, "Variables at every evaluation");
    double ph = 110, gap = 44, top = 46, height = top + (double)nv * (ph + gap) + 6;
    double x0, x1;
    rq_plot_nice_range(0, (double)(n ? n : 1), 0, &x0, &x1);
    rq_svg w;
    fig_writer(R, f, &w);
    rq_plot_svg_begin(&w, FIG_W, height, f->title, "Each variable against the evaluation, within its bounds.");
    fig_title(&w, f->title);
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
    return fig_done(R, f, &w, "Each variable at every evaluation (dashed: its bounds; solid: the optimum reported).");
}

/* ---- HTML ---------------------------------------------------------------------------- */

static void h_fmt(rq_svg *w, const char *tag, const char *cls, const char *fmt, ...) __attribute__((format(printf, 4, 5)));
static void h_fmt(rq_svg *w, const char *tag, const char *cls, const char *fmt, ...)
{
    char b[1200];
    va_list ap;
    va_start(ap, fmt);
    vsnprintf(b, sizeof b, fmt, ap);
    va_end(ap);
    rq_page_text(w, tag, cls, b);
}

static void h_num(rq_svg *w, double v)
{
    char b[40];
    if (isfinite(v)) snprintf(b, sizeof b, "%.6g", v == 0 ? 0.0 : v);
    else b[0] = '\0';
    rq_page_text(w, "td", "n", b);
}

/* The points: parameters (not for a population: those are hundreds of
 * per-seat draws, all in sweep.csv), status, columns; the minimum of each
 * column in bold. */
static void html_points(rq_svg *w, const srep *R, const size_t *amin)
{
    const rq_batch *b = R->b;
    int pop = b->kind == RQ_SWEEP_POPULATION;
    size_t n = R->np < MAX_ROWS_TABLE ? R->np : MAX_ROWS_TABLE;
    if (R->np > n) h_fmt(w, "p", "note", "The first %zu of %zu points; every point is in sweep.csv.", n, R->np);
    rq_svg_open(w, "table");
    rq_svg_attr(w, "class", "points");
    rq_svg_open(w, "thead");
    rq_svg_open(w, "tr");
    rq_page_text(w, "th", NULL, pop ? "sample" : "point");
    for (size_t p = 0; !pop && p < b->nparams; p++) rq_page_text(w, "th", NULL, b->param[p].path);
    rq_page_text(w, "th", NULL, "status");
    for (size_t k = 0; k < b->ncols; k++) rq_page_text(w, "th", NULL, b->col[k].name);
    rq_svg_close(w);
    rq_svg_close(w);
    rq_svg_open(w, "tbody");
    for (size_t i = 0; i < n; i++) {
        rq_svg_open(w, "tr");
        rq_svg_attr_fmt(w, "data-point", "%zu", i);
        h_fmt(w, "td", "n", "%zu", i);
        for (size_t p = 0; !pop && p < b->nparams; p++) h_num(w, param(R, i, p));
        rq_page_text(w, "td", NULL, !R->have[i] ? "missing" : R->rec[i].ok ? "ok" : "error");
        for (size_t k = 0; k < b->ncols; k++) {
            double v = value(R, i, k);
            char t[40];
            if (isfinite(v)) snprintf(t, sizeof t, "%.6g", v == 0 ? 0.0 : v);
            else t[0] = '\0';
            rq_page_text(w, "td", amin[k] == i ? "n better" : "n", t);
        }
        rq_svg_close(w);
    }
    rq_svg_close(w);
    rq_svg_close(w);
    size_t shown = 0;
    for (size_t i = 0; i < R->np && shown < 50; i++) {
        if (!R->have[i] || R->rec[i].ok) continue;
        if (!shown) rq_page_text(w, "h3", NULL, "Failed points");
        h_fmt(w, "p", "note", "point %zu: %s", i, R->rec[i].message ? R->rec[i].message : "");
        shown++;
    }
}

static void html_history(rq_svg *w, const srep *R)
{
    const rq_batch *b = R->b;
    rq_svg_open(w, "table");
    rq_svg_attr(w, "class", "points");
    rq_svg_open(w, "thead");
    rq_svg_open(w, "tr");
    rq_page_text(w, "th", NULL, "evaluation");
    for (size_t k = 0; k < b->nvar; k++) rq_page_text(w, "th", NULL, b->var[k].path);
    rq_page_text(w, "th", NULL, b->objective.name);
    rq_svg_close(w);
    rq_svg_close(w);
    rq_svg_open(w, "tbody");
    size_t best = (size_t)-1;
    for (size_t i = 0; i < R->nhist; i++)
        if (isfinite(R->hf[i]) && (best == (size_t)-1 || (b->maximize ? R->hf[i] > R->hf[best] : R->hf[i] < R->hf[best])))
            best = i;
    for (size_t i = 0; i < R->nhist && i < MAX_ROWS_TABLE; i++) {
        rq_svg_open(w, "tr");
        h_fmt(w, "td", "n", "%zu", i + 1);
        for (size_t k = 0; k < b->nvar; k++) h_num(w, R->hx[i * b->nvar + k]);
        char t[40];
        if (isfinite(R->hf[i])) snprintf(t, sizeof t, "%.9g", R->hf[i]);
        else snprintf(t, sizeof t, "failed");
        rq_page_text(w, "td", i == best ? "n better" : "n", t);
        rq_svg_close(w);
    }
    rq_svg_close(w);
    rq_svg_close(w);
}

static const char *kind_title(const rq_batch *b)
{
    if (b->has_optimize && !b->has_sweep) return "Tuning";
    switch (b->kind) {
    case RQ_SWEEP_GRID: return "Sweep (grid)";
    case RQ_SWEEP_LIST: return "Sweep (list)";
    case RQ_SWEEP_LHS: return "Sweep (Latin hypercube)";
    default: return "Population";
    }
}

static rq_status build_html(srep *R, const size_t *amin, char **out)
{
    const rq_batch *b = R->b;
    int opt = R->hf != NULL;
    rq_svg w;
    char title[1200];
    snprintf(title, sizeof title, "rideq %s report: %s", opt ? "tuning" : "sweep", b->study_name);
    rq_page_begin(&w, title);
    h_fmt(&w, "h1", NULL, "%s: %s", kind_title(b), b->study_name);
    if (opt) {
        char vars[600];
        size_t off = 0;
        vars[0] = '\0';
        for (size_t k = 0; k < b->nvar && off < sizeof vars; k++)
            off += (size_t)snprintf(vars + off, sizeof vars - off, "%s%s = %.9g (from %.6g to %.6g)", k ? ", " : "",
                                    b->var[k].path, R->xopt ? R->xopt[k] : NAN, b->lo[k], b->hi[k]);
        h_fmt(&w, "p", "meta", "%s %s with NLopt %s \xC2\xB7 %d evaluations \xC2\xB7 stopped: %s \xC2\xB7 rideq %s",
              b->maximize ? "maximise" : "minimise", b->objective.name, b->method == RQ_OPT_COBYLA ? "COBYLA" : "BOBYQA",
              R->evals, R->stop ? R->stop : "", rq_version());
        h_fmt(&w, "p", "meta", "optimum %s = %.17g at %s", b->objective.name, R->fopt, vars);
    } else {
        char par[600];
        size_t off = 0;
        par[0] = '\0';
        for (size_t p = 0; p < b->nparams && p < 8 && off < sizeof par; p++)
            off += (size_t)snprintf(par + off, sizeof par - off, "%s%s", p ? ", " : "", b->param[p].path);
        if (b->nparams > 8 && off < sizeof par) snprintf(par + off, sizeof par - off, " and %zu more", b->nparams - 8);
        h_fmt(&w, "p", "meta", "%zu points (%zu present, %zu failed) \xC2\xB7 parameters %s \xC2\xB7 rideq %s", R->np,
              R->present, R->failed, par, rq_version());
        if (R->present < R->np)
            h_fmt(&w, "p", "note",
                  "Partial: %zu of %zu points are in this directory (a shard, or an interrupted run); "
                  "merge the shards (rideq merge) or run the sweep again for the whole picture.",
                  R->present, R->np);
    }
    rq_page_text(&w, "h2", NULL, "Figures");
    rq_svg_open(&w, "section");
    rq_svg_attr(&w, "id", "figures");
    rq_page_figures(&w, &R->figs, 0);
    if (!R->figs.n) rq_page_text(&w, "p", "note", "Nothing to draw: no point has a value.");
    rq_svg_close(&w);
    rq_page_text(&w, "h2", NULL, opt ? "Evaluations" : "Points");
    rq_svg_open(&w, "section");
    rq_svg_attr(&w, "id", "points");
    if (opt) html_history(&w, R);
    else html_points(&w, R, amin);
    rq_svg_close(&w);
    rq_page_end(&w);
    unsigned e = rq_svg_finish(&w);
    if (e) {
        rq_svg_free(&w);
        set_err(R, e & RQ_SVG_ERR_NOMEM ? "out of memory" : "report.html: a value is not finite or bad nesting");
        return e & RQ_SVG_ERR_NOMEM ? RQ_ERR_NOMEM : RQ_ERR_NUMERIC;
    }
    *out = rq_svg_take(&w, NULL);
    return *out ? RQ_OK : RQ_ERR_NOMEM;
}

/* ---- files ------------------------------------------------------------------------- */

static rq_status write_all(srep *R, const char *dir, const size_t *amin)
{
    char *html = NULL;
    rq_status rc = build_html(R, amin, &html);
    if (rc != RQ_OK) return rc;
    rc = rq_figs_write(&R->figs, dir, html, R->err, R->errlen);
    rq_free(html);
    return rc;
}

static void srep_free(srep *R)
{
    rq_figs_free(&R->figs);
    rq_free(R->val);
}

/* Is column k's body (after "CONF:") the same as column j's? */
static const char *col_body(const rq_batch *b, size_t k)
{
    const char *c = strchr(b->col[k].name, ':');
    return c ? c + 1 : b->col[k].name;
}

rq_status rq_sweep_report_write(const rq_batch *b, const rq_pt_record *rec, const char *have, const char *dir,
                                char *err, size_t errlen)
{
    srep R;
    memset(&R, 0, sizeof R);
    R.figs.id_prefix = 's';
    R.b = b;
    R.rec = rec;
    R.have = have;
    R.np = b->npoints;
    R.nc = b->ncols;
    R.err = err;
    R.errlen = errlen;
    if (errlen) err[0] = '\0';
    size_t nbuf = 2 * (R.np + 1);
    R.val = rq_malloc((R.np * R.nc + 1) * sizeof *R.val);
    double *xs = rq_malloc(nbuf * sizeof *xs), *ys = rq_malloc(nbuf * sizeof *ys);
    size_t *idx = rq_malloc(nbuf * sizeof *idx), *amin = rq_malloc((R.nc + 1) * sizeof *amin);
    size_t *cols = rq_malloc((R.nc + 1) * sizeof *cols);
    char *done = rq_calloc(R.nc + 1, 1);
    rq_status rc = RQ_ERR_NOMEM;
    if (!R.val || !xs || !ys || !idx || !amin || !cols || !done) goto nomem;
    for (size_t i = 0; i < R.np; i++) {
        R.present += have[i] ? 1u : 0u;
        R.failed += have[i] && !rec[i].ok ? 1u : 0u;
        for (size_t k = 0; k < R.nc; k++)
            R.val[i * R.nc + k] = have[i] && rec[i].ok ? rq_metric_value(&b->col[k], &rec[i]) : NAN;
    }
    for (size_t k = 0; k < R.nc; k++) {
        double lo, hi;
        amin[k] = col_range(&R, k, &lo, &hi);
    }
    rc = RQ_OK;
    if (b->kind == RQ_SWEEP_POPULATION) {
        if (R.present > R.failed) {
            if ((rc = fig_pop_av(&R, xs)) == RQ_OK) rc = fig_pop_pi(&R, xs);
        }
    } else if (b->kind == RQ_SWEEP_GRID && b->ndims == 2 && b->nparams == 2 && b->shape[0] * b->shape[1] == R.np &&
               R.np <= MAX_CELLS) {
        for (size_t k = 0; k < R.nc && rc == RQ_OK; k++) {
            if (amin[k] == (size_t)-1) continue;
            if ((rc = fig_heat(&R, k)) == RQ_OK && b->shape[1] > 1) rc = fig_rows(&R, k, xs, ys, idx);
        }
    } else if (b->nparams == 1) {
        xkey *key = rq_malloc((R.np + 1) * sizeof *key);
        if (!key) goto nomem;
        for (size_t i = 0; i < R.np; i++) key[i] = (xkey){param(&R, i, 0), i};
        qsort(key, R.np, sizeof *key, cmp_xkey);
        for (size_t i = 0; i < R.np; i++) idx[i] = key[i].i;
        rq_free(key);
        /* one figure per metric, its configurations as lines */
        for (size_t k = 0; k < R.nc && rc == RQ_OK; k++) {
            if (done[k]) continue;
            size_t n = 0, with = 0;
            for (size_t j = k; j < R.nc; j++)
                if (!done[j] && !strcmp(col_body(b, j), col_body(b, k))) {
                    cols[n++] = j;
                    done[j] = 1;
                    with += amin[j] != (size_t)-1;
                }
            if (with) rc = fig_sweep1(&R, col_body(b, k), cols, n, idx, xs, ys);
        }
    } else if (b->nparams >= 2) {
        for (size_t k = 0; k < R.nc && rc == RQ_OK; k++)
            if (amin[k] != (size_t)-1) rc = fig_scatter(&R, k);
    }
    if (rc == RQ_OK) rc = write_all(&R, dir, amin);
    if (rc == RQ_ERR_NOMEM && errlen && !err[0]) snprintf(err, errlen, "out of memory");
    goto done;
nomem:
    set_err(&R, "out of memory");
done:
    rq_free(xs);
    rq_free(ys);
    rq_free(idx);
    rq_free(amin);
    rq_free(cols);
    rq_free(done);
    srep_free(&R);
    return rc;
}

rq_status rq_optimize_report_write(const rq_batch *b, size_t nhist, const double *hx, const double *hf,
                                   const double *xopt, double fopt, const char *stop, int evals, const char *dir,
                                   char *err, size_t errlen)
{
    srep R;
    memset(&R, 0, sizeof R);
    R.figs.id_prefix = 's';
    R.b = b;
    R.nhist = nhist;
    R.hx = hx;
    R.hf = hf;
    R.xopt = xopt;
    R.fopt = fopt;
    R.stop = stop;
    R.evals = evals;
    R.err = err;
    R.errlen = errlen;
    if (errlen) err[0] = '\0';
    double *xs = rq_malloc((2 * nhist + 2) * sizeof *xs), *ys = rq_malloc((2 * nhist + 2) * sizeof *ys);
    rq_status rc = RQ_ERR_NOMEM;
    if (!xs || !ys) set_err(&R, "out of memory");
    else if ((rc = fig_history(&R, xs, ys)) == RQ_OK && (rc = fig_variables(&R, xs, ys)) == RQ_OK)
        rc = write_all(&R, dir, NULL);
    if (rc == RQ_ERR_NOMEM && errlen && !err[0]) snprintf(err, errlen, "out of memory");
    rq_free(xs);
    rq_free(ys);
    srep_free(&R);
    return rc;
}
