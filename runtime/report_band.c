/*
 * report_band.c — the rotor-speed band in the report (docs/report.md):
 * plots/band-pi.svg, the performance index of every configuration against
 * the rotor speed, and plots/band-av-CONF.svg, each seat's a_v against the
 * rotor speed for one configuration.  The values are the run's own band
 * ratings (runtime/band.c); the nominal speed is marked.
 */
#include <math.h>
#include <stdio.h>
#include <string.h>

#include "mem.h"
#include "plot.h"
#include "report_internal.h"

#define BW 760.0
#define BH 450.0

/* A panel over the band's percentages and [0, ymax]. */
static void band_panel(rq_svg *w, rq_plot_panel *p, const rq_rt_band *b, double top, double ymax, const char *name,
                       const char *ylabel)
{
    double y0, y1;
    rq_plot_nice_range(0, ymax, 0, &y0, &y1);
    double x0 = b->percent[0], x1 = b->percent[b->n - 1];
    double pad = (x1 - x0) * 0.02;
    rq_plot_panel_init(p, 86, top, 640, BH - top - 56, x0 - pad, x1 + pad, 0, 0, y1, 0);
    char xl[96];
    snprintf(xl, sizeof xl, "rotor speed (%% of nominal %s = %.6g)", b->param, b->nominal);
    rq_plot_panel_begin(w, p, name, RQ_PLOT_LABELS, xl, RQ_PLOT_LABELS, ylabel);
    rq_plot_clip_begin(w, p);
    rq_plot_vmark(w, p, 100.0, MUTED, "4 3", "nominal");
}

/* Markers with tooltips at every speed of one series. */
static void band_points(rq_svg *w, const rq_plot_panel *p, const rq_rt_band *b, const double *y,
                        const char *col, const char *series, const char *what)
{
    for (size_t k = 0; k < b->n; k++) {
        char tt[200];
        rq_page_circle(w, rq_plot_map(&p->sx, b->percent[k]), rq_plot_map(&p->sy, y[k]), 2.8, col, col, 1.0);
        rq_svg_attr(w, "class", "band");
        rq_svg_attr(w, "data-series", series);
        rq_svg_attr_val(w, "data-percent", b->percent[k]);
        rq_svg_attr_val(w, "data-value", y[k]);
        snprintf(tt, sizeof tt, "%s, %s = %.6g (%.4g %%): %s = %.4g m/s\xC2\xB2", series, b->param, b->speed[k],
                 b->percent[k], what, y[k]);
        rq_page_tooltip(w, tt);
        rq_svg_close(w);
    }
}

static rq_status fig_pi(rep *R)
{
    const rq_rt_study *st = R->st;
    const rq_results *r = R->r;
    const rq_rt_band *b = &st->band;
    fig *f = rq_rep_fig_new(R, "band-pi", NULL, SEC_BAND);
    if (!f) return RQ_ERR_NOMEM;
    snprintf(f->title, TITLE_LEN, "Performance index against the rotor speed");
    rq_svg w;
    rq_rep_fig_begin(R, f, &w, BW, BH,
                     "PI (paper Eq. 16) of every configuration at each rotor speed of the band, the nominal speed "
                     "marked.");
    rq_plot_legend_item li[16];
    size_t nl = 0;
    double ymax = 0;
    for (size_t c = 0; c < st->nconf; c++) {
        if (r->conf[c].failure) continue;
        size_t cs = rq_rep_conf_style(st, c);
        if (nl < 16) li[nl++] = (rq_plot_legend_item){st->conf[c].name, rq_plot_color(cs), rq_plot_dash(cs), 1};
        for (size_t k = 0; k < b->n; k++) ymax = fmax(ymax, r->conf[c].band_pi[k]);
    }
    double lh = rq_plot_legend(&w, 86, 32, nl, li, 4, 160);
    rq_plot_panel p;
    band_panel(&w, &p, b, 32 + lh + 14, ymax, "band-pi", "PI (m/s\xC2\xB2)");
    for (size_t c = 0; c < st->nconf; c++) {
        if (r->conf[c].failure) continue;
        size_t cs = rq_rep_conf_style(st, c);
        char tt[96];
        snprintf(tt, sizeof tt, "%s: PI", st->conf[c].name);
        rq_plot_line(&w, &p, b->n, b->percent, r->conf[c].band_pi, rq_plot_color(cs), rq_plot_dash(cs), 2,
                     st->conf[c].name, tt);
        band_points(&w, &p, b, r->conf[c].band_pi, rq_plot_color(cs), st->conf[c].name, "PI");
    }
    rq_svg_close(&w); /* clip */
    rq_svg_close(&w); /* panel */
    char cap[512];
    snprintf(cap, sizeof cap,
             "Performance index (paper Eq. 16, the occupancy of the run) at %zu rotor speeds from %.4g to %.4g %% "
             "of the nominal %s = %.6g: the harmonics follow the rotor speed, the load amplitudes are the loads "
             "file's at each speed; the ratings of the run are %s.",
             b->n, b->percent[0], b->percent[b->n - 1], b->param, b->nominal,
             b->worst ? "the band's worst (rating: {rotor_speed: worst})" : "at the nominal speed");
    return rq_rep_fig_done(R, f, &w, cap);
}

static rq_status fig_av(rep *R, size_t c)
{
    const rq_rt_study *st = R->st;
    const rq_conf_result *cr = &R->r->conf[c];
    const rq_rt_band *b = &st->band;
    size_t ns = st->nseats;
    fig *f = rq_rep_fig_new(R, "band-av", st->conf[c].name, SEC_BAND);
    if (!f) return RQ_ERR_NOMEM;
    snprintf(f->title, TITLE_LEN, "%s: a_v per seat against the rotor speed", st->conf[c].name);
    double *y = rq_malloc_array(b->n + 1, sizeof *y);
    if (!y) {
        R->figs.n--;
        return RQ_ERR_NOMEM;
    }
    rq_svg w;
    rq_rep_fig_begin(R, f, &w, BW, BH, "The point vibration total value a_v of every seat at each rotor speed of "
                                        "the band, one line per seat, the nominal speed marked.");
    rq_plot_legend_item li[24];
    size_t nl = 0;
    double ymax = 0;
    for (size_t s = 0; s < ns; s++) {
        if (nl < 24) li[nl++] = (rq_plot_legend_item){st->seat[s].name, rq_plot_color(s), rq_plot_dash(s + s / 8), 0};
        for (size_t k = 0; k < b->n; k++) ymax = fmax(ymax, cr->band_seat[k * ns + s].a_v);
    }
    double lh = rq_plot_legend(&w, 86, 32, nl, li, 6, 106);
    rq_plot_panel p;
    band_panel(&w, &p, b, 32 + lh + 14, ymax, "band-av", "a_v (m/s\xC2\xB2)");
    for (size_t s = 0; s < ns; s++) {
        for (size_t k = 0; k < b->n; k++) y[k] = cr->band_seat[k * ns + s].a_v;
        char tt[96];
        snprintf(tt, sizeof tt, "%s %s: a_v", st->conf[c].name, st->seat[s].name);
        rq_plot_line(&w, &p, b->n, b->percent, y, rq_plot_color(s), rq_plot_dash(s + s / 8), 1.6,
                     st->seat[s].name, tt);
        band_points(&w, &p, b, y, rq_plot_color(s), st->seat[s].name, "a_v");
    }
    rq_free(y);
    rq_svg_close(&w);
    rq_svg_close(&w);
    char cap[400];
    snprintf(cap, sizeof cap,
             "%s: a_v of each seat at %zu rotor speeds (%.4g to %.4g %% of nominal); the largest PI of the band is "
             "%.4g m/s\xC2\xB2 at %.4g %%.",
             st->conf[c].name, b->n, b->percent[0], b->percent[b->n - 1], cr->band_pi[cr->band_worst_pi],
             b->percent[cr->band_worst_pi]);
    return rq_rep_fig_done(R, f, &w, cap);
}

rq_status rq_rep_fig_band(rep *R)
{
    const rq_rt_study *st = R->st;
    if (!st->band.n) return RQ_OK;
    rq_status rc = fig_pi(R);
    for (size_t c = 0; rc == RQ_OK && c < st->nconf; c++)
        if (!R->r->conf[c].failure) rc = fig_av(R, c);
    return rc;
}
