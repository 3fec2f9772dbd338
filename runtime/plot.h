/*
 * plot.h — chart pieces drawn with the SVG writer (not installed).
 *
 * Scales (linear or logarithmic), tick placement and labels (numbers in
 * the axis unit: 0.001, 0.1, 1, 10, or powers of ten: 10⁻⁵), panels with
 * framed axes, grid, tick labels and axis titles, clipped data lines,
 * legends, and colour-blind-safe colours: the Okabe–Ito qualitative palette
 * (Okabe & Ito 2008, "Color Universal Design") for series, always paired
 * with a dash pattern so that no series is told apart by hue alone, and
 * viridis (van der Walt & Smith 2015, matplotlib) for the sequential a_v
 * scale, which stays ordered in lightness for every common colour-vision
 * deficiency and in grey scale.
 *
 * Every panel writes its value-to-pixel mapping as data-* attributes on its
 * <g class="panel">, so a test can map any drawn coordinate back to a value
 * (tests/cli/report.sh).
 */
#ifndef RQ_PLOT_H
#define RQ_PLOT_H

#include <stddef.h>

#include "svg.h"

#define RQ_PLOT_FONT "DejaVu Sans, Liberation Sans, Arial, Helvetica, sans-serif"

typedef struct rq_plot_scale {
    double v0, v1; /* values at the two ends (v0 < v1; both > 0 when log) */
    double p0, p1; /* pixels at the two ends (p1 < p0 for a y axis) */
    int log;
} rq_plot_scale;

/* Pixel of value v (log scale: v <= 0 maps far outside the range). */
double rq_plot_map(const rq_plot_scale *s, double v);

/* Widen [lo, hi] to a range worth drawing: log: whole decades (at least
 * one); linear: multiples of a 1-2-5 step.  lo == hi is widened around it;
 * non-finite inputs give [1, 10] or [0, 1]. */
void rq_plot_nice_range(double lo, double hi, int log, double *a, double *b);

#define RQ_PLOT_MAX_TICKS 64
typedef struct rq_plot_tick {
    double v;
    int major;       /* labelled */
    char label[24];
} rq_plot_tick;
/* Ticks of a scale: linear: about `target` labelled 1-2-5 steps; log: each
 * decade labelled, 2..9 unlabelled minor ticks (labelled 2 and 5 too when
 * the range spans less than about 1.5 decades; only every k-th decade
 * labelled when it spans many); log labels as rq_plot_decimal, all in
 * powers of ten when one needs it ("10⁻⁴ 10⁻³ 10⁻²", not "10⁻⁴ 0.001
 * 0.01").  Returns the count (at most max). */
size_t rq_plot_ticks(const rq_plot_scale *s, int target, rq_plot_tick *t, size_t max);

/* A number in the axis unit, 3 significant digits at most: a plain decimal
 * from 0.001 to 99 900 (0.0025 -> "0.0025", 1500 -> "1500"), a power of ten
 * with superscript digits beyond (1e-4 -> "10⁻⁴", 2.5e6 -> "2.5×10⁶");
 * 0 -> "0".  No SI prefixes: "10m" on an m/s² axis reads as metres. */
void rq_plot_decimal(double v, char *buf, size_t n);
/* Plain number for a linear axis with step `step`: enough decimals to tell
 * the ticks apart, no exponent for |v| in 1e-4 … 1e6. */
void rq_plot_num(double v, double step, char *buf, size_t n);

/* Series colours (Okabe–Ito, black first, yellow last) and dash patterns. */
const char *rq_plot_color(size_t i);
const char *rq_plot_dash(size_t i);   /* "" for a solid line */
/* viridis at t in [0, 1] (clamped) as "#rrggbb". */
void rq_plot_viridis(double t, char out[8]);
/* Black or white, whichever reads better on the colour #rrggbb. */
const char *rq_plot_ink_on(const char *rgb);

typedef struct rq_plot_panel {
    double x, y, w, h;        /* plot area (px) */
    rq_plot_scale sx, sy;     /* sx.p0 = x, sx.p1 = x + w; sy.p0 = y + h, sy.p1 = y */
    int xtarget, ytarget;     /* about how many labelled linear ticks (8, 5) */
    char clip_id[48];         /* set by rq_plot_panel_begin */
} rq_plot_panel;

/* A panel over the area with the given value ranges (both scales set up). */
void rq_plot_panel_init(rq_plot_panel *p, double x, double y, double w, double h, double x0, double x1, int xlog,
                        double y0, double y1, int ylog);
/* What an axis of a panel shows. */
enum { RQ_PLOT_BARE = 0, RQ_PLOT_MARKS = 1, RQ_PLOT_LABELS = 3 }; /* none; ticks and grid; and labels */
/* Open <g class="panel" data-...> (name: data-name), draw the background,
 * grid and frame, tick marks and labels as xticks / yticks say (RQ_PLOT_*),
 * the axis titles (NULL: none); defines the clip path used by
 * rq_plot_clip_begin.  Close it with rq_svg_close after the data. */
void rq_plot_panel_begin(rq_svg *w, rq_plot_panel *p, const char *name, int xticks, const char *xlabel,
                         int yticks, const char *ylabel);
/* <g clip-path=...> for data drawn inside the panel; close with rq_svg_close. */
void rq_plot_clip_begin(rq_svg *w, const rq_plot_panel *p);

/* A data line through (x[i], y[i]); points that are not finite, or not
 * positive on a log axis, break the line.  cls names the series for tests
 * (data-series); tooltip (may be NULL) becomes a <title>. */
void rq_plot_line(rq_svg *w, const rq_plot_panel *p, size_t n, const double *x, const double *y, const char *color,
                  const char *dash, double width, const char *series, const char *tooltip);
/* A vertical marker line at value x with a label at the top (may be NULL). */
void rq_plot_vmark(rq_svg *w, const rq_plot_panel *p, double x, const char *color, const char *dash,
                   const char *label);

typedef struct rq_plot_legend_item {
    const char *label;
    const char *color;
    const char *dash;    /* line sample; NULL: a filled swatch */
    int marker;          /* 0 none, 1 filled circle, 2 hollow circle, 3 filled square */
} rq_plot_legend_item;
/* A legend box with its top-left corner at (x, y), items in rows of
 * at most `per_row`; returns the height used. */
double rq_plot_legend(rq_svg *w, double x, double y, size_t n, const rq_plot_legend_item *items, size_t per_row,
                      double col_width);

/* Opening <svg> of a standalone figure (namespace, size, viewBox, font,
 * role="img") with <title> and <desc>; rq_svg_finish closes it. */
void rq_plot_svg_begin(rq_svg *w, double width, double height, const char *title, const char *desc);

/* A vertical viridis colour bar, 16 px wide, from (x, y) down h px (lo at
 * the bottom): opens <g class="colour-bar" data-lo data-hi data-log>, draws
 * 64 steps and the frame, and leaves the group open for the caller's
 * ticks and label (rq_svg_close ends it). */
void rq_plot_colour_bar_begin(rq_svg *w, double lo, double hi, int logscale, double x, double y, double h);

/* Estimated width in px of text at font size size (DejaVu Sans averages). */
double rq_plot_text_width(const char *text, double size);

#endif
