/*
 * report_seats.c — the report's per-seat bar figures (paper Fig. 6):
 * VDV_rel of every seat and configuration (plots/vdv-rel.svg), and per
 * configuration VDV_rel and a_v against the baseline with the ISO 2631-1
 * Annex C.2.3 comfort classes as a ruler (plots/comfort-CONF.svg).
 */
#include <math.h>
#include <stdio.h>
#include <string.h>

#include "plot.h"
#include "report_internal.h"

/* ISO 2631-1 Annex C.2.3 comfort reactions and their a_v ranges (m/s^2):
 * the rating's own table (rq_iso_comfort_band), read once per figure. */
typedef struct cband {
    double lo, hi;
    const char *name;
} cband;

static void comfort_bands(cband c[RQ_ISO_COMFORT_MAX])
{
    for (int i = 0; i < RQ_ISO_COMFORT_MAX; i++) rq_iso_comfort_band(i, &c[i].lo, &c[i].hi, &c[i].name);
}

/* ---- Fig. 6: per-seat comparison --------------------------------------------- */

/* Seat names under a category axis of n seats, rotated when they crowd. */
static void seat_labels(rq_svg *w, const rq_rt_study *st, double x, double width, double y)
{
    double gw = width / (double)st->nseats, maxw = 0;
    for (size_t s = 0; s < st->nseats; s++) {
        double tw = rq_plot_text_width(st->seat[s].name, 11);
        if (tw > maxw) maxw = tw;
    }
    int rot = maxw > gw - 4;
    for (size_t s = 0; s < st->nseats; s++) {
        double cx = x + gw * ((double)s + 0.5);
        if (rot) rq_svg_label(w, cx + 4, y + 10, "end", 11, INK, -40, st->seat[s].crew ? "bold" : NULL, st->seat[s].name);
        else rq_svg_label(w, cx, y + 16, "middle", 11, INK, 0, st->seat[s].crew ? "bold" : NULL, st->seat[s].name);
    }
}

static double seat_label_room(const rq_rt_study *st, double width)
{
    double gw = width / (double)st->nseats, maxw = 0;
    for (size_t s = 0; s < st->nseats; s++) {
        double tw = rq_plot_text_width(st->seat[s].name, 11);
        if (tw > maxw) maxw = tw;
    }
    return maxw > gw - 4 ? 0.7 * maxw + 18 : 24;
}

static void bar(rq_svg *w, const rq_plot_panel *p, double x, double bw, double v, const char *color,
                const rq_rt_study *st, size_t c, size_t s, const char *comfort)
{
    double y0 = rq_plot_map(&p->sy, 0), y1 = rq_plot_map(&p->sy, v);
    rq_svg_open(w, "rect");
    rq_svg_attr(w, "class", "bar");
    rq_svg_attr(w, "data-conf", st->conf[c].name);
    rq_svg_attr(w, "data-seat", st->seat[s].name);
    rq_svg_attr_val(w, "data-value", v);
    rq_svg_attr_num(w, "x", x);
    rq_svg_attr_num(w, "y", y1 < y0 ? y1 : y0);
    rq_svg_attr_num(w, "width", bw);
    rq_svg_attr_num(w, "height", fabs(y0 - y1));
    rq_svg_attr(w, "fill", color);
    char tt[320];
    snprintf(tt, sizeof tt, "%s, %s: VDV_rel = %.4g%s%s", st->conf[c].name, st->seat[s].name, v,
             comfort ? "; " : "", comfort ? comfort : "");
    rq_page_tooltip(w, tt);
    rq_svg_close(w);
}

static double max_vdv_rel(const rep *R, long only)
{
    double m = 1;
    for (size_t c = 0; c < R->st->nconf; c++) {
        if (c == R->st->baseline || (only >= 0 && c != (size_t)only)) continue;
        for (size_t s = 0; s < R->st->nseats; s++)
            if (R->r->conf[c].seat[s].vdv_rel > m) m = R->r->conf[c].seat[s].vdv_rel;
    }
    return m;
}

/* "the baseline" when the baseline configuration is called so, "the
 * baseline (NAME)" otherwise: never "the baseline baseline". */
static const char *baseline_name(const rq_rt_study *st, char *buf, size_t n)
{
    const char *name = st->conf[st->baseline].name;
    if (!strcmp(name, "baseline")) snprintf(buf, n, "the baseline");
    else snprintf(buf, n, "the baseline (%s)", name);
    return buf;
}

/* A value label's anchor y moved, when its text (from ty - up to ty + down)
 * would cross the dashed baseline at VDV_rel = 1, to just above the line:
 * a label on the line can be read as neither. */
static double clear_of_baseline(const rq_plot_panel *p, double ty, double up, double down)
{
    double yl = rq_plot_map(&p->sy, 1), gap = 2.5; /* half the 1.2 line and a margin */
    if (ty - up < yl + gap && ty + down > yl - gap) ty = yl - gap - down;
    return ty;
}

static void baseline_line(rq_svg *w, const rq_plot_panel *p)
{
    double y = rq_plot_map(&p->sy, 1);
    rq_svg_line(w, p->x, y, p->x + p->w, y, INK, 1.2, "6 3");
    rq_svg_label(w, p->x + p->w + 4, y - 2, "start", 10, INK, 0, NULL, "baseline");
    rq_svg_label(w, p->x + p->w + 4, y + 10, "start", 10, INK, 0, NULL, "= 1");
}

rq_status rq_rep_fig_vdv_rel(rep *R)
{
    const rq_rt_study *st = R->st;
    size_t nser = st->nconf - 1;
    if (!nser || !st->nseats) return RQ_OK;
    fig *f = rq_rep_fig_new(R, "vdv-rel", NULL, SEC_SEATS);
    if (!f) return RQ_ERR_NOMEM;
    snprintf(f->title, TITLE_LEN, "Relative vibration dose value per seat");
    const double W = 760, PW = 610, PH = 250, TOP = 70;
    double room = seat_label_room(st, PW);
    const double H = TOP + PH + room + 40;
    rq_svg w;
    rq_rep_fig_begin(R, f, &w, W, H,
                     "Bars: VDV_rel (VDV over the baseline's VDV at the same seat, paper Eq. 12) per seat and "
                     "configuration.");
    rq_plot_legend_item li[16];
    size_t nl = 0;
    for (size_t c = 0; c < st->nconf && nl < 16; c++)
        if (c != st->baseline) li[nl++] = (rq_plot_legend_item){st->conf[c].name, rq_plot_color(rq_rep_conf_style(st, c)), NULL, 0};
    rq_plot_legend(&w, 86, 32, nl, li, 5, 126);
    double y0, y1;
    rq_plot_nice_range(0, max_vdv_rel(R, -1) * 1.08, 0, &y0, &y1);
    rq_plot_panel p;
    rq_plot_panel_init(&p, 86, TOP, PW, PH, 0, (double)st->nseats, 0, 0, y1, 0);
    rq_plot_panel_begin(&w, &p, "vdv-rel", RQ_PLOT_BARE, NULL, RQ_PLOT_LABELS, "VDV_rel (-)");
    double gw = PW / (double)st->nseats, bw = 0.8 * gw / (double)nser;
    int labels = nser * st->nseats <= 40;
    size_t j = 0;
    for (size_t c = 0; c < st->nconf; c++) {
        if (c == st->baseline) continue;
        const char *col = rq_plot_color(rq_rep_conf_style(st, c));
        for (size_t s = 0; s < st->nseats; s++) {
            const rq_seat_result *sr = &R->r->conf[c].seat[s];
            char cf[256];
            rq_rep_comfort_join(sr, cf, sizeof cf);
            double x = p.x + gw * ((double)s + 0.1) + bw * (double)j;
            bar(&w, &p, x, bw, sr->vdv_rel, col, st, c, s, cf);
            if (labels) {
                char v[24];
                snprintf(v, sizeof v, "%.2f", sr->vdv_rel);
                /* rotated: the text runs up from ty, about 0.6 em per character */
                double ty = clear_of_baseline(&p, rq_plot_map(&p.sy, sr->vdv_rel) - 4, 0.6 * 9 * (double)strlen(v), 0);
                rq_svg_label(&w, x + bw / 2 + 3, ty, "start", 9, INK, -90, NULL, v);
            }
        }
        j++;
    }
    for (size_t s = 1; s < st->nseats; s++) {
        double x = p.x + gw * (double)s;
        rq_svg_line(&w, x, p.y + p.h, x, p.y + p.h + 5, INK, 0, NULL);
    }
    baseline_line(&w, &p);
    rq_svg_close(&w);
    seat_labels(&w, st, p.x, p.w, p.y + p.h);
    rq_svg_label(&w, p.x + p.w / 2, H - 10, "middle", 12, INK, 0, NULL, "seat (crew in bold)");
    char cap[512], bn[160];
    snprintf(cap, sizeof cap,
             "VDV_rel per seat for every configuration: the seat's vibration dose value (paper Eq. 11, exposure %.4g s) "
             "over %s's at the same seat and occupancy (Eq. 12); below 1 is better. The paper's Fig. 6, "
             "upper plots, all configurations together.",
             st->rating.exposure_s, baseline_name(st, bn, sizeof bn));
    return rq_rep_fig_done(R, f, &w, cap);
}

/* The a_v axis range of the comfort figure: whole decades around the data. */
static void av_range(const rep *R, size_t c, double *y0, double *y1)
{
    double lo = INFINITY, hi = 0;
    for (size_t s = 0; s < R->st->nseats; s++) {
        double a = R->r->conf[c].seat[s].a_v, b = R->r->conf[R->st->baseline].seat[s].a_v;
        lo = fmin(lo, fmin(a > 0 ? a : INFINITY, b > 0 ? b : INFINITY));
        hi = fmax(hi, fmax(a, b));
    }
    if (!(hi > 0)) lo = 0.1, hi = 1;
    rq_plot_nice_range(lo / 1.2, hi * 1.2, 1, y0, y1);
}

/* The comfort classes of ISO 2631-1 C.2.3 as a ruler beside a log a_v panel:
 * one bar per class over its range, neighbours side by side where the
 * ranges overlap. */
static void comfort_ruler(rq_svg *w, const rq_plot_panel *p, double x)
{
    rq_svg_open(w, "g");
    rq_svg_attr(w, "class", "comfort-ruler");
    cband comfort_class[RQ_ISO_COMFORT_MAX];
    comfort_bands(comfort_class);
    double last = -1e9;
    for (int i = 0; i < RQ_ISO_COMFORT_MAX; i++) {
        double lo = fmax(comfort_class[i].lo, p->sy.v0), hi = fmin(comfort_class[i].hi, p->sy.v1);
        if (!(hi > lo)) continue;
        double ya = rq_plot_map(&p->sy, lo), yb = rq_plot_map(&p->sy, hi);
        double bx = x + (i % 2) * 7;
        char col[8];
        rq_plot_viridis((double)i / 5, col);
        rq_svg_open(w, "rect");
        rq_svg_attr(w, "data-class", comfort_class[i].name);
        rq_svg_attr_num(w, "x", bx);
        rq_svg_attr_num(w, "y", yb);
        rq_svg_attr_num(w, "width", 5);
        rq_svg_attr_num(w, "height", ya - yb);
        rq_svg_attr(w, "fill", col);
        rq_svg_close(w);
        /* the label at the middle (in log) of the visible part of the range */
        double ym = rq_plot_map(&p->sy, sqrt(lo * hi));
        if (ya - yb >= 8 && fabs(ym - last) >= 12) {
            char lab[48];
            snprintf(lab, sizeof lab, "%d %s", i + 1, comfort_class[i].name);
            rq_svg_label(w, x + 18, ym + 4, "start", 10, INK, 0, NULL, lab);
            last = ym;
        }
        if (comfort_class[i].hi < p->sy.v1 && comfort_class[i].hi > p->sy.v0)
            rq_svg_line(w, p->x, yb, p->x + p->w, yb, "#9a9a9a", 0.8, "2 3");
    }
    rq_svg_close(w);
}

/* The upper panel of comfort-CONF: VDV_rel bars of configuration c. */
static void comfort_upper(rq_svg *w, const rep *R, size_t c, double top, double pw, double ph)
{
    const rq_rt_study *st = R->st;
    const char *col = rq_plot_color(rq_rep_conf_style(st, c));
    double y0, y1;
    rq_plot_nice_range(0, max_vdv_rel(R, (long)c) * 1.12, 0, &y0, &y1);
    rq_plot_panel p;
    rq_plot_panel_init(&p, 86, top, pw, ph, 0, (double)st->nseats, 0, 0, y1, 0);
    rq_plot_panel_begin(w, &p, "vdv-rel", RQ_PLOT_BARE, NULL, RQ_PLOT_LABELS, "VDV_rel (-)");
    double gw = pw / (double)st->nseats;
    for (size_t s = 0; s < st->nseats; s++) {
        const rq_seat_result *sr = &R->r->conf[c].seat[s];
        char cf[256], v[24];
        rq_rep_comfort_join(sr, cf, sizeof cf);
        double x = p.x + gw * ((double)s + 0.2);
        bar(w, &p, x, 0.6 * gw, sr->vdv_rel, col, st, c, s, cf);
        snprintf(v, sizeof v, "%.2f", sr->vdv_rel);
        if (0.6 * 10 * (double)strlen(v) > gw - 2) continue; /* no room beside the next seat's: the tooltip has it */
        double ty = clear_of_baseline(&p, rq_plot_map(&p.sy, sr->vdv_rel) - 4, 0.8 * 10, 0.25 * 10);
        rq_svg_label(w, x + 0.3 * gw, ty, "middle", 10, INK, 0, NULL, v);
    }
    baseline_line(w, &p);
    rq_svg_close(w);
    seat_labels(w, st, p.x, p.w, p.y + p.h);
}

/* The lower panel of comfort-CONF: a_v of every seat, baseline (open) and
 * configuration c (filled), on a log scale beside the comfort ruler; q gets
 * the panel. */
static void comfort_lower(rq_svg *w, const rep *R, size_t c, double top2, double pw, double ph2, rq_plot_panel *qp)
{
    const rq_rt_study *st = R->st;
    size_t b = st->baseline;
    const char *col = rq_plot_color(rq_rep_conf_style(st, c));
    double y0, y1, gw = pw / (double)st->nseats;
    av_range(R, c, &y0, &y1);
    rq_plot_panel q;
    rq_plot_panel_init(&q, 86, top2, pw, ph2, 0, (double)st->nseats, 0, y0, y1, 1);
    rq_plot_panel_begin(w, &q, "a_v", RQ_PLOT_BARE, NULL, RQ_PLOT_LABELS, "a_v (m/s\xC2\xB2)");
    rq_svg_label(w, q.x, top2 - 8, "start", 12, INK, 0, "bold", "point vibration total value a_v, ISO 2631-1");
    comfort_ruler(w, &q, q.x + q.w + 10);
    rq_plot_clip_begin(w, &q);
    for (size_t s = 0; s < st->nseats; s++) {
        const rq_seat_result *s0 = &R->r->conf[b].seat[s], *s1 = &R->r->conf[c].seat[s];
        double cx = q.x + gw * ((double)s + 0.5);
        double ya = rq_plot_map(&q.sy, s0->a_v), yb = rq_plot_map(&q.sy, s1->a_v);
        rq_svg_line(w, cx, ya, cx, yb, MUTED, 1.2, NULL);
        for (int k = 0; k < 2; k++) {
            const rq_seat_result *sr = k ? s1 : s0;
            size_t cc = k ? c : b;
            char cf[256], tt[400];
            rq_rep_comfort_join(sr, cf, sizeof cf);
            rq_page_circle(w, cx, k ? yb : ya, 5, k ? col : "#ffffff", k ? INK : INK, k ? 0.8 : 1.6);
            rq_svg_attr(w, "class", "a_v");
            rq_svg_attr(w, "data-conf", st->conf[cc].name);
            rq_svg_attr(w, "data-seat", st->seat[s].name);
            rq_svg_attr_val(w, "data-value", sr->a_v);
            snprintf(tt, sizeof tt, "%s, %s: a_v = %.4g m/s\xC2\xB2 (%s)", st->conf[cc].name, st->seat[s].name,
                     sr->a_v, cf);
            rq_page_tooltip(w, tt);
            rq_svg_close(w);
        }
    }
    rq_svg_close(w); /* clip */
    rq_svg_close(w); /* panel */
    seat_labels(w, st, q.x, q.w, q.y + q.h);
    *qp = q;
}

/* The comfort class of each seat before and after, by the numbers of the
 * ruler (the paper's Fig. 6, lower plots), in a row of chips below q. */
static void comfort_classes(rq_svg *w, const rep *R, size_t c, const rq_plot_panel *q, double room)
{
    const rq_rt_study *st = R->st;
    size_t b = st->baseline;
    double gw = q->w / (double)st->nseats;
    double ry = q->y + q->h + room + 8;
    rq_svg_open(w, "g");
    rq_svg_attr(w, "class", "comfort-classes");
    cband comfort_class[RQ_ISO_COMFORT_MAX];
    comfort_bands(comfort_class);
    for (int k = 0; k < 2; k++) {
        double y = ry + 17 * k;
        rq_svg_label(w, q->x - 8, y + 10, "end", 10, INK, 0, NULL, k ? "class after" : "class before");
        for (size_t s = 0; s < st->nseats; s++) {
            const rq_seat_result *sr = &R->r->conf[k ? c : b].seat[s];
            int lo = RQ_ISO_COMFORT_MAX, hi = -1;
            for (int i = 0; i < sr->ncomfort; i++)
                for (int j = 0; j < RQ_ISO_COMFORT_MAX; j++)
                    if (!strcmp(sr->comfort[i], comfort_class[j].name)) {
                        lo = j < lo ? j : lo;
                        hi = j > hi ? j : hi;
                    }
            if (hi < 0) continue;
            char cc[8], t[16], cf[256];
            rq_plot_viridis((double)(lo + hi) / 10, cc);
            double x = q->x + gw * ((double)s + 0.1);
            rq_svg_open(w, "rect");
            rq_svg_attr(w, "data-conf", st->conf[k ? c : b].name);
            rq_svg_attr(w, "data-seat", st->seat[s].name);
            rq_svg_attr_num(w, "x", x);
            rq_svg_attr_num(w, "y", y);
            rq_svg_attr_num(w, "width", 0.8 * gw);
            rq_svg_attr_num(w, "height", 14);
            rq_svg_attr_num(w, "rx", 3);
            rq_svg_attr(w, "fill", cc);
            rq_rep_comfort_join(sr, cf, sizeof cf);
            rq_page_tooltip(w, cf);
            rq_svg_close(w);
            if (lo == hi) snprintf(t, sizeof t, "%d", lo + 1);
            else snprintf(t, sizeof t, "%d\xE2\x80\x93%d", lo + 1, hi + 1);
            rq_svg_label(w, x + 0.4 * gw, y + 11, "middle", 10, rq_plot_ink_on(cc), 0, "bold", t);
        }
    }
    rq_svg_close(w);
}

rq_status rq_rep_fig_comfort(rep *R, size_t c)
{
    const rq_rt_study *st = R->st;
    size_t b = st->baseline;
    fig *f = rq_rep_fig_new(R, "comfort", st->conf[c].name, SEC_SEATS);
    if (!f) return RQ_ERR_NOMEM;
    snprintf(f->title, TITLE_LEN, "%s against %s: VDV_rel and comfort per seat", st->conf[c].name,
             st->conf[b].name);
    const double W = 760, PW = 500, TOP = 70, PH1 = 170, PH2 = 230;
    double room = seat_label_room(st, PW);
    double top2 = TOP + PH1 + room + 34;
    const double H = top2 + PH2 + room + 56; /* with the two rows of classes */
    rq_svg w;
    rq_rep_fig_begin(R, f, &w, W, H,
                     "Upper: VDV_rel per seat. Lower: a_v per seat before (baseline) and after, against the ISO "
                     "2631-1 comfort classes.");
    const char *col = rq_plot_color(rq_rep_conf_style(st, c));
    char lb[2][96];
    snprintf(lb[0], sizeof lb[0], "%s (before)", st->conf[b].name);
    snprintf(lb[1], sizeof lb[1], "%s (after)", st->conf[c].name);
    rq_plot_legend_item li[2] = {{lb[0], INK, NULL, 2}, {lb[1], col, NULL, 1}};
    rq_plot_legend(&w, 86, 32, 2, li, 2, 200);
    comfort_upper(&w, R, c, TOP, PW, PH1);
    rq_plot_panel q;
    comfort_lower(&w, R, c, top2, PW, PH2, &q);
    comfort_classes(&w, R, c, &q, room);
    char cap[640], bn[160];
    snprintf(cap, sizeof cap,
             "%s against %s, as the paper's Fig. 6: upper, VDV_rel per seat (Eq. 12; below 1 is better); "
             "lower, a_v per seat before (open) and after (filled) on a log scale, with the ISO 2631-1 C.2.3 comfort "
             "classes beside it (the ranges overlap, as in the standard), and the class of each seat before and "
             "after by its number (2\xE2\x80\x93" "3: a_v lies where classes 2 and 3 overlap).",
             st->conf[c].name, baseline_name(st, bn, sizeof bn));
    return rq_rep_fig_done(R, f, &w, cap);
}

