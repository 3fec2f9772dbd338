/*
 * report_harmonics.c — the report's per-harmonic levels (issue 16): per
 * seat (then per station of the study) and harmonic the peak acceleration
 * per axis in g of every configuration (results.json "levels",
 * harmonics.csv), unweighted; a dash for a station's axis not rated.  With
 * criteria, a second table: per point and configuration the exceedance
 * index, the worst ratio and where, pass or fail (docs/criteria.md).
 * plots/levels-POINT.svg per seat and station: bars of the peak in g
 * against the harmonic, one panel per axis, every configuration, the
 * criteria's limit dashed.
 */
#include <math.h>
#include <stdio.h>

#include "criteria.h"
#include "emit_harmonics.h"
#include "plot.h"
#include "report_internal.h"

static void td_num(rq_svg *w, double v, int digits)
{
    char b[40];
    rq_rep_fmt_g(b, sizeof b, v, digits);
    rq_page_text(w, "td", "n", b);
}

/* Open a table and write its two header rows: the two label columns, then
 * per configuration its name over three columns named sub. */
static void table_head(rq_svg *w, const rq_rt_study *st, const char *first, const char *second,
                       const char *const sub[3])
{
    rq_page_open(w, "table", NULL);
    rq_page_open(w, "thead", NULL);
    rq_page_open(w, "tr", NULL);
    rq_page_text(w, "th", NULL, first);
    rq_page_text(w, "th", NULL, second);
    for (size_t c = 0; c < st->nconf; c++) {
        rq_svg_open(w, "th");
        rq_svg_attr(w, "colspan", "3");
        rq_svg_text(w, st->conf[c].name);
        rq_svg_close(w);
    }
    rq_svg_close(w);
    rq_page_open(w, "tr", NULL);
    rq_page_text(w, "th", NULL, "");
    rq_page_text(w, "th", NULL, "");
    for (size_t c = 0; c < st->nconf; c++)
        for (int k = 0; k < 3; k++) rq_page_text(w, "th", NULL, sub[k]);
    rq_svg_close(w);
    rq_svg_close(w);
}

void rq_rep_html_levels(rq_svg *w, const rep *R)
{
    const rq_rt_study *st = R->st;
    const rq_results *r = R->r;
    rq_page_text(w, "h3", NULL, "Peak acceleration per harmonic (g)");
    static const char *const xyz[3] = {"x", "y", "z"};
    table_head(w, st, st->nstations ? "seat / station" : "seat", "harmonic (Hz)", xyz);
    rq_page_open(w, "tbody", NULL);
    for (size_t s = 0; s < st->nseats + st->nstations; s++) {
        int station = s >= st->nseats;
        size_t k = station ? s - st->nseats : s;
        const char *name = station ? st->station[k].name : st->seat[s].name;
        for (size_t h = 0; h < st->nh; h++) {
            rq_page_open(w, "tr", NULL);
            rq_page_text(w, "td", NULL, h ? "" : name);
            char b[48];
            snprintf(b, sizeof b, "%zu (%.5g)", h + 1, st->h[h].f_hz);
            rq_page_text(w, "td", NULL, b);
            for (size_t c = 0; c < st->nconf; c++)
                for (int a = 0; a < 3; a++) {
                    const rq_cplx *acc = station ? r->conf[c].sta + 3 * k * st->nh : r->conf[c].acc + 3 * s * st->nh;
                    if (station && st->station[k].out[a] < 0) {
                        rq_page_text(w, "td", "n", "\xE2\x80\x93");
                        continue;
                    }
                    double pk, g, ph;
                    rq_harmonic_level(acc[(size_t)a + 3 * h], &pk, &g, &ph);
                    td_num(w, g, 3);
                }
            rq_svg_close(w);
        }
    }
    rq_svg_close(w);
    rq_svg_close(w);
    rq_page_text(w, "p", "note",
                 "Unweighted peak acceleration |a| per axis at each seat's rating point (and each station's plant "
                 "outputs), in g (9.80665 m/s\xC2\xB2), at the nominal rotor speed; results.json (levels) and "
                 "harmonics.csv give it in m/s\xC2\xB2 and g with its phase.");
}

static void html_criteria(rq_svg *w, const rep *R)
{
    const rq_rt_study *st = R->st;
    const rq_results *r = R->r;
    char b[160];
    snprintf(b, sizeof b, "Criteria: %s", st->crit->name);
    rq_page_text(w, "h3", NULL, b);
    static const char *const cols[3] = {"index", "worst ratio (axis, harmonic)", ""};
    table_head(w, st, "seat / station", "class", cols);
    rq_page_open(w, "tbody", NULL);
    static const int all[3] = {1, 1, 1};
    for (size_t s = 0; s < st->nseats + st->nstations; s++) {
        int station = s >= st->nseats;
        size_t k = station ? s - st->nseats : s;
        int cls = station ? RQ_CRIT_STATION : rq_seat_class(st, s), rated[3];
        for (int a = 0; a < 3; a++) rated[a] = station ? st->station[k].out[a] >= 0 : all[a];
        rq_crit_result cr;
        rq_criteria_eval(st, cls, station ? r->conf[0].sta + 3 * k * st->nh : r->conf[0].acc + 3 * s * st->nh,
                         rated, &cr);
        if (!cr.nlimits) continue; /* no limit applies to this point */
        rq_page_open(w, "tr", NULL);
        rq_page_text(w, "td", NULL, station ? st->station[k].name : st->seat[s].name);
        rq_page_text(w, "td", NULL, rq_criteria_class_name(cls));
        for (size_t c = 0; c < st->nconf; c++) {
            const rq_cplx *acc = station ? r->conf[c].sta + 3 * k * st->nh : r->conf[c].acc + 3 * s * st->nh;
            rq_criteria_eval(st, cls, acc, rated, &cr);
            td_num(w, cr.index, 3);
            char v[40];
            rq_rep_fmt_g(v, sizeof v, cr.worst, 3);
            snprintf(b, sizeof b, "%s (%c, %zu)", v, 'x' + cr.worst_axis, cr.worst_h + 1);
            rq_page_text(w, "td", "n", b);
            rq_page_text(w, "td", cr.pass ? "better" : "worse", cr.pass ? "pass" : "FAIL");
        }
        rq_svg_close(w);
    }
    rq_svg_close(w);
    rq_svg_close(w);
    rq_page_text(w, "p", "note",
                 "Each level's ratio r = |a| / limit to the criteria's limit for the point's class, axis and harmonic; "
                 "pass when every r \xE2\x89\xA4 1; index = (\xCE\xA3 r\xC2\xB2)^\xC2\xBD over the axes and "
                 "harmonics limited (docs/criteria.md). Points no limit applies to are left out.");
}

void rq_rep_html_criteria(rq_svg *w, const rep *R)
{
    if (R->st->crit) html_criteria(w, R);
}

/* ---- plots/levels-POINT.svg: bars per harmonic ------------------------------ */

#define LW 760.0
#define LPW 200.0 /* one panel per axis */
#define LPH 220.0

/* The peaks (g) of point s (a seat, then the stations) for every
 * configuration: acc of configuration c, NULL for an axis not rated. */
static const rq_cplx *point_acc(const rep *R, size_t s, size_t c)
{
    const rq_rt_study *st = R->st;
    if (s < st->nseats) return R->r->conf[c].acc + 3 * s * st->nh;
    return R->r->conf[c].sta + 3 * (s - st->nseats) * st->nh;
}

static rq_status fig_levels(rep *R, size_t s)
{
    const rq_rt_study *st = R->st;
    int station = s >= st->nseats;
    size_t k = station ? s - st->nseats : s;
    const char *name = station ? st->station[k].name : st->seat[s].name;
    int cls = station ? RQ_CRIT_STATION : rq_seat_class(st, s);
    fig *f = rq_rep_fig_new(R, "levels", name, SEC_LEVELS);
    if (!f) return RQ_ERR_NOMEM;
    snprintf(f->title, TITLE_LEN, "%s: peak acceleration per harmonic", name);
    const double TOP = 86, H = TOP + LPH + 70;
    rq_svg w;
    rq_rep_fig_begin(R, f, &w, LW, H,
                     "Bars: the unweighted peak acceleration in g per harmonic and configuration, one panel per axis; "
                     "the criteria's limit as a dashed line where one applies.");
    rq_plot_legend_item li[17];
    size_t nl = 0;
    for (size_t c = 0; c < st->nconf && nl < 16; c++)
        if (!R->r->conf[c].failure)
            li[nl++] = (rq_plot_legend_item){st->conf[c].name, rq_plot_color(rq_rep_conf_style(st, c)), NULL, 0};
    int any_limit = 0;
    double ymax = 0;
    for (int a = 0; a < 3; a++)
        for (size_t h = 0; h < st->nh; h++) {
            double L = rq_criteria_limit(st, cls, h, a) / RQ_STANDARD_GRAVITY;
            if (L > 0 && (!station || st->station[k].out[a] >= 0)) {
                any_limit = 1;
                ymax = fmax(ymax, L);
            }
            for (size_t c = 0; c < st->nconf; c++)
                if (!R->r->conf[c].failure)
                    ymax = fmax(ymax, cabs(point_acc(R, s, c)[(size_t)a + 3 * h]) / RQ_STANDARD_GRAVITY);
        }
    if (any_limit) li[nl++] = (rq_plot_legend_item){"limit", INK, "5 3", 0};
    rq_plot_legend(&w, 70, 32, nl, li, 5, 130);
    double y0, y1;
    rq_plot_nice_range(0, ymax > 0 ? ymax * 1.05 : 1, 0, &y0, &y1);
    size_t nser = nl - (size_t)any_limit;
    for (int a = 0; a < 3; a++) {
        rq_plot_panel p;
        double px = 70 + (double)a * (LPW + 40);
        rq_plot_panel_init(&p, px, TOP, LPW, LPH, 0, (double)st->nh, 0, 0, y1, 0);
        char pn[8], yl[16];
        snprintf(pn, sizeof pn, "%c", 'x' + a);
        snprintf(yl, sizeof yl, "%c (g)", 'x' + a);
        rq_plot_panel_begin(&w, &p, pn, RQ_PLOT_BARE, NULL, a == 0 ? RQ_PLOT_LABELS : RQ_PLOT_MARKS,
                            a == 0 ? "peak (g)" : NULL);
        rq_svg_label(&w, p.x + p.w / 2, p.y - 6, "middle", 12, INK, 0, "bold", pn);
        if (station && st->station[k].out[a] < 0) {
            rq_svg_label(&w, p.x + p.w / 2, p.y + p.h / 2, "middle", 11, MUTED, 0, NULL, "not rated");
            rq_svg_close(&w);
            continue;
        }
        double gw = LPW / (double)st->nh, bw = 0.8 * gw / (double)(nser ? nser : 1);
        for (size_t h = 0; h < st->nh; h++) {
            size_t j = 0;
            for (size_t c = 0; c < st->nconf; c++) {
                if (R->r->conf[c].failure) continue;
                double v = cabs(point_acc(R, s, c)[(size_t)a + 3 * h]) / RQ_STANDARD_GRAVITY;
                double x = p.x + gw * ((double)h + 0.1) + bw * (double)j++;
                double yb = rq_plot_map(&p.sy, 0), yt = rq_plot_map(&p.sy, v);
                rq_svg_open(&w, "rect");
                rq_svg_attr(&w, "class", "bar");
                rq_svg_attr(&w, "data-conf", st->conf[c].name);
                rq_svg_attr_fmt(&w, "data-harmonic", "%zu", h + 1);
                rq_svg_attr_val(&w, "data-value", v);
                rq_svg_attr_num(&w, "x", x);
                rq_svg_attr_num(&w, "y", yt < yb ? yt : yb);
                rq_svg_attr_num(&w, "width", bw);
                rq_svg_attr_num(&w, "height", fabs(yb - yt));
                rq_svg_attr(&w, "fill", rq_plot_color(rq_rep_conf_style(st, c)));
                char tt[200];
                snprintf(tt, sizeof tt, "%s, %s, %c, harmonic %zu (%.5g Hz): %.4g g", name, st->conf[c].name,
                         'x' + a, h + 1, st->h[h].f_hz, v);
                rq_page_tooltip(&w, tt);
                rq_svg_close(&w);
            }
            double L = rq_criteria_limit(st, cls, h, a) / RQ_STANDARD_GRAVITY;
            if (L > 0) {
                double yl2 = rq_plot_map(&p.sy, L);
                rq_svg_line(&w, p.x + gw * (double)h + 2, yl2, p.x + gw * (double)(h + 1) - 2, yl2, INK, 1.4, "5 3");
            }
            char hl[40];
            snprintf(hl, sizeof hl, "%zu: %.4g Hz", h + 1, st->h[h].f_hz);
            rq_svg_label(&w, p.x + gw * ((double)h + 0.5), p.y + p.h + 16, "middle", 10, INK, 0, NULL, hl);
        }
        rq_svg_close(&w);
    }
    rq_svg_label(&w, LW / 2, H - 12, "middle", 12, INK, 0, NULL, "harmonic (frequency)");
    char cap[400];
    snprintf(cap, sizeof cap,
             "%s (%s): the unweighted peak acceleration |a| in g at each harmonic, per axis, every configuration "
             "side by side%s.",
             name, station ? "station, plant outputs" : "seat, its rating point",
             any_limit ? "; dashed: the criteria's limit for its class" : "");
    return rq_rep_fig_done(R, f, &w, cap);
}

rq_status rq_rep_fig_levels(rep *R)
{
    rq_status rc = RQ_OK;
    for (size_t s = 0; rc == RQ_OK && s < R->st->nseats + R->st->nstations; s++) rc = fig_levels(R, s);
    return rc;
}
