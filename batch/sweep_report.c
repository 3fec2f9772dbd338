/*
 * sweep_report.c — the pictures of a batch run: report.html and the figures in plots/
 * of a sweep, a population or a tuning (docs/batch.md, docs/report.md).
 *
 * A sweep's report is drawn from what sweep.csv is assembled from — the
 * manifest and the point records (batch/manifest.c, rq_batch_assemble) — and from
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
#include "sweep_report.h"

void rq_srep_set_err(srep *R, const char *fmt, ...)
{
    if (!R->errlen) return;
    va_list ap;
    va_start(ap, fmt);
    vsnprintf(R->err, R->errlen, fmt, ap);
    va_end(ap);
}

/* ---- figures: bookkeeping ------------------------------------------------- */

sfig *rq_srep_fig_new(srep *R, const char *stem, const char *part) { return rq_figs_new(&R->figs, stem, part); }

void rq_srep_fig_writer(const srep *R, const sfig *f, rq_svg *w) { rq_figs_writer(&R->figs, f, w); }

/* Keep the finished document; a figure that failed is dropped and the
 * status says why. */
rq_status rq_srep_fig_done(srep *R, sfig *f, rq_svg *w, const char *caption)
{
    return rq_figs_done(&R->figs, f, w, caption, R->err, R->errlen);
}

void rq_srep_fig_title(rq_svg *w, const char *title)
{
    rq_svg_label(w, FIG_W / 2, 22, "middle", 15, INK, 0, "bold", title);
}

/* "%.6g" with -0 shown as 0 */
void rq_srep_num6(char *buf, size_t n, double v)
{
    snprintf(buf, n, "%.6g", v == 0 ? 0.0 : v);
}

/* ---- values and scales -------------------------------------------------------- */



/* Range of the finite values of column k; argmin (SIZE_MAX: none). */
size_t rq_srep_col_range(const srep *R, size_t k, double *lo, double *hi)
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

cscale rq_srep_cscale_of(double lo, double hi)
{
    cscale c = {lo, hi, lo > 0 && hi / lo > 10};
    return c;
}

double rq_srep_cscale_t(const cscale *c, double v)
{
    if (!(c->hi > c->lo)) return 0.5;
    if (c->log) return (log10(v) - log10(c->lo)) / (log10(c->hi) - log10(c->lo));
    return (v - c->lo) / (c->hi - c->lo);
}

void rq_srep_colour_bar(rq_svg *w, const cscale *c, double x, double y, double h, const char *label)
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
        rq_srep_num6(b, sizeof b, c->lo);
        rq_svg_label(w, x + 24, y + h / 2 + 4, "start", 10, INK, 0, NULL, b);
    }
    rq_svg_label(w, x + 8, y - 10, "middle", 11, INK, 0, NULL, label);
    rq_svg_close(w);
}

/* Tooltip text of point i: its parameters, then "COL = value". */
void rq_srep_point_text(const srep *R, size_t i, long k, char *buf, size_t n)
{
    const rq_batch *b = R->b;
    size_t off = (size_t)snprintf(buf, n, "point %zu", i);
    for (size_t p = 0; p < b->nparams && p < 4 && off < n; p++) {
        char v[32];
        rq_srep_num6(v, sizeof v, param(R, i, p));
        off += (size_t)snprintf(buf + off, n - off, "%s %s = %s", p ? "," : ":", b->param[p].path, v);
    }
    if (b->nparams > 4 && off < n) off += (size_t)snprintf(buf + off, n - off, ", ...");
    if (k < 0 || off >= n) return;
    double v = value(R, i, (size_t)k);
    if (isfinite(v)) snprintf(buf + off, n - off, "; %s = %.6g", b->col[k].name, v);
    else if (!R->have[i]) snprintf(buf + off, n - off, "; not computed (missing from this directory)");
    else snprintf(buf + off, n - off, "; failed");
}

/* y range of a set of values: nice, logarithmic when positive over more
 * than a factor 20. */
void rq_srep_y_range(double lo, double hi, double *a, double *bb, int *lg)
{
    *lg = lo > 0 && hi / lo > 20;
    rq_plot_nice_range(lo, hi, *lg, a, bb);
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
        char fopt[RQ_NUM_BUFSIZE];
        rq_num_format(fopt, R->fopt);
        h_fmt(&w, "p", "meta", "optimum %s = %s at %s", b->objective.name, fopt, vars);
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
        rq_srep_set_err(R, e & RQ_SVG_ERR_NOMEM ? "out of memory" : "report.html: a value is not finite or bad nesting");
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
    R.val = rq_malloc_array(R.np * R.nc + 1, sizeof *R.val);
    double *xs = rq_malloc_array(nbuf, sizeof *xs), *ys = rq_malloc_array(nbuf, sizeof *ys);
    size_t *idx = rq_malloc_array(nbuf, sizeof *idx), *amin = rq_malloc_array(R.nc + 1, sizeof *amin);
    size_t *cols = rq_malloc_array(R.nc + 1, sizeof *cols);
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
        amin[k] = rq_srep_col_range(&R, k, &lo, &hi);
    }
    rc = RQ_OK;
    if (b->kind == RQ_SWEEP_POPULATION) {
        if (R.present > R.failed) {
            if ((rc = rq_srep_fig_pop_av(&R, xs)) == RQ_OK) rc = rq_srep_fig_pop_pi(&R, xs);
        }
    } else if (b->kind == RQ_SWEEP_GRID && b->ndims == 2 && b->nparams == 2 && b->shape[0] * b->shape[1] == R.np &&
               R.np <= MAX_CELLS) {
        for (size_t k = 0; k < R.nc && rc == RQ_OK; k++) {
            if (amin[k] == (size_t)-1) continue;
            if ((rc = rq_srep_fig_heat(&R, k)) == RQ_OK && b->shape[1] > 1) rc = rq_srep_fig_rows(&R, k, xs, ys, idx);
        }
    } else if (b->nparams == 1) {
        xkey *key = rq_malloc_array(R.np + 1, sizeof *key);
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
            if (with) rc = rq_srep_fig_sweep1(&R, col_body(b, k), cols, n, idx, xs, ys);
        }
    } else if (b->nparams >= 2) {
        for (size_t k = 0; k < R.nc && rc == RQ_OK; k++)
            if (amin[k] != (size_t)-1) rc = rq_srep_fig_scatter(&R, k);
    }
    if (rc == RQ_OK) rc = write_all(&R, dir, amin);
    if (rc == RQ_ERR_NOMEM && errlen && !err[0]) snprintf(err, errlen, "out of memory");
    goto done;
nomem:
    rq_srep_set_err(&R, "out of memory");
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
    double *xs = rq_malloc_array(2 * nhist + 2, sizeof *xs), *ys = rq_malloc_array(2 * nhist + 2, sizeof *ys);
    rq_status rc = RQ_ERR_NOMEM;
    if (!xs || !ys) rq_srep_set_err(&R, "out of memory");
    else if ((rc = rq_srep_fig_history(&R, xs, ys)) == RQ_OK && (rc = rq_srep_fig_variables(&R, xs, ys)) == RQ_OK)
        rc = write_all(&R, dir, NULL);
    if (rc == RQ_ERR_NOMEM && errlen && !err[0]) snprintf(err, errlen, "out of memory");
    rq_free(xs);
    rq_free(ys);
    srep_free(&R);
    return rc;
}
