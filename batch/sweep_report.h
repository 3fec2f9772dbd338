/*
 * sweep_report.h — internal to the batch report (batch/sweep_report.c, the
 * page and the files; sweep_fig_grid.c, the figures of grids, lists and
 * scattered points; sweep_fig_pop.c, populations and tunings).
 */
#ifndef RQ_SWEEP_REPORT_H
#define RQ_SWEEP_REPORT_H

#include <stddef.h>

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

typedef struct cscale {
    double lo, hi;
    int log;
} cscale;

/* The value of column k at point i (NaN when missing or failed), and the
 * value of parameter k at point i. */
static inline double value(const srep *R, size_t i, size_t k) { return R->val[i * R->nc + k]; }
static inline double param(const srep *R, size_t i, size_t k) { return R->b->values[i * R->b->nparams + k]; }

void rq_srep_set_err(srep *R, const char *fmt, ...) __attribute__((format(printf, 2, 3)));
sfig *rq_srep_fig_new(srep *R, const char *stem, const char *part);
void rq_srep_fig_writer(const srep *R, const sfig *f, rq_svg *w);
/* Keep the finished document; a figure that failed is dropped and the
 * status says why. */
rq_status rq_srep_fig_done(srep *R, sfig *f, rq_svg *w, const char *caption);
void rq_srep_fig_title(rq_svg *w, const char *title);
/* "%.6g" with -0 shown as 0 */
void rq_srep_num6(char *buf, size_t n, double v);
/* Range of the finite values of column k; argmin (SIZE_MAX: none). */
size_t rq_srep_col_range(const srep *R, size_t k, double *lo, double *hi);
cscale rq_srep_cscale_of(double lo, double hi);
double rq_srep_cscale_t(const cscale *c, double v);
void rq_srep_colour_bar(rq_svg *w, const cscale *c, double x, double y, double h, const char *label);
/* Tooltip text of point i: its parameters, then "COL = value". */
void rq_srep_point_text(const srep *R, size_t i, long k, char *buf, size_t n);
/* y range of a set of values: nice, logarithmic when positive over more
 * than a factor 20. */
void rq_srep_y_range(double lo, double hi, double *a, double *bb, int *lg);

/* The figures: RQ_OK, or RQ_ERR_NOMEM (R->nomem set); xs, ys, idx, v are
 * scratch arrays of at least a point count. */
rq_status rq_srep_fig_heat(srep *R, size_t k);
/* One metric (the body of the columns after "CONF:") against the one
 * swept parameter, a line per configuration. */
rq_status rq_srep_fig_sweep1(srep *R, const char *body, const size_t *cols, size_t ncols, const size_t *order,
                            double *xs, double *ys);
/* 2-D grid: column k against the second axis, one line per value of the
 * first (at most MAX_LINES of them, evenly chosen). */
rq_status rq_srep_fig_rows(srep *R, size_t k, double *xs, double *ys, size_t *idx);
rq_status rq_srep_fig_scatter(srep *R, size_t k);
rq_status rq_srep_fig_pop_av(srep *R, double *v);
rq_status rq_srep_fig_pop_pi(srep *R, double *v);
rq_status rq_srep_fig_history(srep *R, double *xs, double *ys);
rq_status rq_srep_fig_variables(srep *R, double *xs, double *ys);

#endif
