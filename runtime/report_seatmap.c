/*
 * report_seatmap.c — the seat maps of the report (plots/seatmap-CONF.svg,
 * paper Fig. 8): for each passenger count the most and the least
 * comfortable distribution, seats placed by their `at` positions (or a
 * grid) and coloured by a_v on one viridis scale per configuration.
 */
#include <math.h>
#include <stdio.h>
#include <string.h>

#include "mem.h"
#include "plot.h"
#include "report_internal.h"

/* ---- Fig. 8: seat maps ---------------------------------------------------------- */

typedef struct cabin {
    double *px, *py;      /* seat positions in metres (from `at`, or a fallback grid) */
    double xmin, xmax, ymin, ymax;
    double lo, hi;        /* colour scale of a_v */
    int log;
} cabin;

static void cabin_free(cabin *cb)
{
    rq_free(cb->px);
    rq_free(cb->py);
}

static rq_status cabin_init(rep *R, cabin *cb)
{
    const rq_rt_study *st = R->st;
    memset(cb, 0, sizeof *cb);
    cb->px = rq_malloc_array(st->nseats + 1, sizeof *cb->px);
    cb->py = rq_malloc_array(st->nseats + 1, sizeof *cb->py);
    if (!cb->px || !cb->py) return RQ_ERR_NOMEM;
    int all = 1;
    for (size_t s = 0; s < st->nseats; s++) all &= st->seat[s].has_at;
    if (!all) rq_rep_warn(R, "some seats have no cabin position ('at:' in the seat map): the seat maps place every seat in "
                      "seat-map order, two abreast");
    cb->xmin = cb->ymin = INFINITY;
    cb->xmax = cb->ymax = -INFINITY;
    for (size_t s = 0; s < st->nseats; s++) {
        cb->px[s] = all ? st->seat[s].at[0] : (double)(s / 2);
        cb->py[s] = all ? st->seat[s].at[1] : (s % 2 ? -0.5 : 0.5);
        cb->xmin = fmin(cb->xmin, cb->px[s]);
        cb->xmax = fmax(cb->xmax, cb->px[s]);
        cb->ymin = fmin(cb->ymin, cb->py[s]);
        cb->ymax = fmax(cb->ymax, cb->py[s]);
    }
    cb->lo = INFINITY;
    cb->hi = 0;
    for (size_t k = 0; k < R->nov; k++)
        for (size_t np = 1; np < R->nps; np++)
            for (int kind = 0; kind < 2; kind++) {
                const dist *d = rq_rep_dist_at(R, k, np, kind);
                for (size_t s = 0; s < st->nseats; s++)
                    if (d->occ[s]) {
                        cb->lo = fmin(cb->lo, d->a_v[s]);
                        cb->hi = fmax(cb->hi, d->a_v[s]);
                    }
            }
    if (!(cb->hi > 0)) cb->lo = 0, cb->hi = 1;
    cb->log = cb->lo > 0 && cb->hi / cb->lo > 10;
    if (!cb->log) {
        double a, b;
        rq_plot_nice_range(cb->lo, cb->hi, 0, &a, &b);
        if (a < 0 && cb->lo >= 0) a = 0;
        cb->lo = a;
        cb->hi = b;
    }
    return RQ_OK;
}

static double colour_t(const cabin *cb, double v)
{
    if (cb->log) return (log10(v) - log10(cb->lo)) / (log10(cb->hi) - log10(cb->lo));
    return (v - cb->lo) / (cb->hi - cb->lo);
}

/* Where a cabin's seats go in a box: scale, glyph size, seat centres. */
typedef struct cabin_fit {
    double sc, g, cx, cy, lab;
} cabin_fit;

static void cabin_place(const rep *R, const cabin *cb, double x, double y, double wd, double ht, double lab,
                        cabin_fit *f)
{
    const rq_rt_study *st = R->st;
    const double NOSE = 30, GMAX = 22, MX = 10, MY = 6;
    double dx = cb->xmax - cb->xmin, dy = cb->ymax - cb->ymin;
    /* the scale that fits the seats with the largest glyph and the margins */
    double aw = wd - NOSE - 2 * (GMAX / 2 + MX), ah = ht - lab - 2 * (GMAX / 2 + MY);
    double sc = dx > 0 && dy > 0 ? fmin(aw / dx, ah / dy) : dx > 0 ? aw / dx : dy > 0 ? ah / dy : 1;
    if (!(sc > 0)) sc = 1;
    /* glyph: 70 % of the closest spacing, 8-22 px */
    double mind = INFINITY;
    for (size_t i = 0; i < st->nseats; i++)
        for (size_t j = i + 1; j < st->nseats; j++)
            mind = fmin(mind, sc * fmax(fabs(cb->px[i] - cb->px[j]), fabs(cb->py[i] - cb->py[j])));
    f->sc = sc;
    f->g = fmin(GMAX, fmax(8, 0.7 * (isfinite(mind) ? mind : GMAX)));
    f->cx = x + NOSE + (wd - NOSE) / 2 - sc * (cb->xmin + cb->xmax) / 2;
    f->cy = y + (ht - lab) / 2 + sc * (cb->ymin + cb->ymax) / 2;
    f->lab = lab;
}

/* Whether the seat names fit under the seats of the key without touching
 * each other or another seat. */
static int names_fit(const rep *R, const cabin *cb, const cabin_fit *f)
{
    const rq_rt_study *st = R->st;
    for (size_t i = 0; i < st->nseats; i++) {
        double xi = f->cx + f->sc * cb->px[i], yi = f->cy - f->sc * cb->py[i];
        double hw = rq_plot_text_width(st->seat[i].name, 9) / 2 + 2;
        double ly0 = yi + f->g / 2 + 1, ly1 = ly0 + 11; /* label box of seat i */
        for (size_t j = 0; j < st->nseats; j++) {
            if (j == i) continue;
            double xj = f->cx + f->sc * cb->px[j], yj = f->cy - f->sc * cb->py[j];
            double hwj = rq_plot_text_width(st->seat[j].name, 9) / 2 + 2;
            double my0 = yj + f->g / 2 + 1, my1 = my0 + 11;
            /* label vs label, label vs glyph */
            if (fabs(xi - xj) < hw + hwj && ly0 < my1 && my0 < ly1) return 0;
            if (fabs(xi - xj) < hw + f->g / 2 && ly0 < yj + f->g / 2 && yj - f->g / 2 < ly1) return 0;
        }
    }
    return 1;
}

/* One cabin drawn as placed by f: the fuselage outline, nose to the left (x
 * aft, y to the right side, which is up in a top view), each seat a square
 * coloured by its a_v when occupied, outlined when empty.  The key (d NULL)
 * names the seats: under them (names 1) or by their number inside (names 2,
 * with the list written by the caller). */
static void cabin_draw(rq_svg *w, const rep *R, const cabin *cb, const cabin_fit *f, const dist *d, int names)
{
    const rq_rt_study *st = R->st;
    const double MX = 10, MY = 6;
    double sc = f->sc, g = f->g, cx = f->cx, cy = f->cy;
    double fx0 = cx + sc * cb->xmin - g / 2 - MX, fx1 = cx + sc * cb->xmax + g / 2 + MX;
    double fy0 = cy - sc * cb->ymax - g / 2 - MY, fy1 = cy - sc * cb->ymin + g / 2 + MY + f->lab;
    rq_svg_open(w, "rect");
    rq_svg_attr(w, "class", "fuselage");
    rq_svg_attr_num(w, "x", fx0);
    rq_svg_attr_num(w, "y", fy0);
    rq_svg_attr_num(w, "width", fx1 - fx0);
    rq_svg_attr_num(w, "height", fy1 - fy0);
    rq_svg_attr_num(w, "rx", fmin(20, (fy1 - fy0) / 2));
    rq_svg_attr(w, "fill", "#f4f4f4");
    rq_svg_attr(w, "stroke", "#9a9a9a");
    rq_svg_close(w);
    rq_svg_label(w, fx0 - 4, (fy0 + fy1) / 2 + 3, "end", 9, MUTED, 0, NULL, "nose");
    for (size_t s = 0; s < st->nseats; s++) {
        double px = cx + sc * cb->px[s], py = cy - sc * cb->py[s];
        int occ = d ? d->occ[s] : 1;
        char col[8] = "#ffffff";
        if (d && occ) rq_plot_viridis(colour_t(cb, d->a_v[s]), col);
        if (!d) snprintf(col, sizeof col, "%s", st->seat[s].crew ? "#d9d9d9" : "#ffffff");
        rq_svg_open(w, "rect");
        rq_svg_attr(w, "class", "seat");
        rq_svg_attr(w, "data-seat", st->seat[s].name);
        if (d) {
            rq_svg_attr(w, "data-occupied", occ ? "1" : "0");
            if (occ) rq_svg_attr_val(w, "data-av", d->a_v[s]);
        }
        rq_svg_attr_num(w, "x", px - g / 2);
        rq_svg_attr_num(w, "y", py - g / 2);
        rq_svg_attr_num(w, "width", g);
        rq_svg_attr_num(w, "height", g);
        rq_svg_attr_num(w, "rx", g / 6);
        rq_svg_attr(w, "fill", col);
        rq_svg_attr(w, "stroke", st->seat[s].crew ? "#000000" : occ ? "#444444" : "#8a8a8a");
        rq_svg_attr_num(w, "stroke-width", st->seat[s].crew ? 2.4 : 1);
        if (!occ) rq_svg_attr(w, "stroke-dasharray", "2 2");
        char tt[200];
        if (d && occ)
            snprintf(tt, sizeof tt, "%s (%s): a_v = %.4g m/s\xC2\xB2", st->seat[s].name,
                     st->seat[s].crew ? "crew" : "passenger", d->a_v[s]);
        else
            snprintf(tt, sizeof tt, "%s (%s)%s", st->seat[s].name, st->seat[s].crew ? "crew" : "passenger",
                     d ? ": empty" : "");
        rq_page_tooltip(w, tt);
        rq_svg_close(w);
        if (names == 1) rq_svg_label(w, px, py + g / 2 + 10, "middle", 9, INK, 0, NULL, st->seat[s].name);
        if (names == 2) {
            char num[24];
            snprintf(num, sizeof num, "%zu", s + 1);
            rq_svg_label(w, px, py + fmin(g, 12) / 3, "middle", fmin(9, 0.5 * g), INK, 0, NULL, num);
        }
    }
}

static void colour_bar(rq_svg *w, const cabin *cb, double x, double y, double h)
{
    rq_plot_colour_bar_begin(w, cb->lo, cb->hi, cb->log, x, y, h);
    rq_plot_scale s = {cb->lo, cb->hi, y + h, y, cb->log};
    rq_plot_tick t[RQ_PLOT_MAX_TICKS];
    size_t n = rq_plot_ticks(&s, 5, t, RQ_PLOT_MAX_TICKS);
    for (size_t i = 0; i < n; i++) {
        double py = rq_plot_map(&s, t[i].v);
        rq_svg_line(w, x + 16, py, x + (t[i].major ? 21 : 19), py, INK, 0, NULL);
        if (t[i].major) rq_svg_label(w, x + 24, py + 4, "start", 10, INK, 0, NULL, t[i].label);
    }
    if (0.315 > cb->lo && 0.315 < cb->hi) { /* "not uncomfortable" ends */
        double py = rq_plot_map(&s, 0.315);
        rq_svg_line(w, x - 4, py, x + 16, py, "#ffffff", 2, NULL);
        rq_svg_label(w, x - 6, py + 3, "end", 8, INK, 0, NULL, "0.315");
    }
    rq_svg_label(w, x + 8, y - 10, "middle", 11, INK, 0, NULL, "a_v (m/s\xC2\xB2)");
    rq_svg_close(w);
}

static rq_status fig_seatmap(rep *R, const cabin *cb, size_t k)
{
    const rq_rt_study *st = R->st;
    size_t c = rq_overall_config(R->ov, k);
    fig *f = rq_rep_fig_new(R, "seatmap", st->conf[c].name, SEC_SEATMAP);
    if (!f) return RQ_ERR_NOMEM;
    snprintf(f->title, TITLE_LEN, "%s: most and least comfortable seating", st->conf[c].name);
    const double W = 760, CW = 300, CH = 104, X0 = 40, TOP = 40, KEYW = 2 * CW + 10;
    /* the key: as tall as needed for the seats and their names (up to 260
     * px), else numbered seats and a list of the names */
    cabin_fit kf;
    double keyh = 90;
    int names = 0;
    for (; keyh <= 260 && !names; keyh += 10) {
        cabin_place(R, cb, X0, TOP + 20, KEYW, keyh, 12, &kf);
        names = names_fit(R, cb, &kf) ? 1 : 0;
    }
    keyh -= 10;
    char list[2048];
    size_t nlines = 0;
    list[0] = '\0';
    if (!names) {
        names = 2;
        keyh = 130;
        cabin_place(R, cb, X0, TOP + 20, KEYW, keyh, 0, &kf);
    }
    double KEYH = keyh + 20;
    /* the list of numbered names, wrapped at the key's width */
    double listh = 0;
    if (names == 2) {
        size_t off = 0, line = 0;
        nlines = 1;
        for (size_t s = 0; s < st->nseats && off < sizeof list; s++) {
            char item[96];
            snprintf(item, sizeof item, "%s%zu %s", line ? "   " : "", s + 1, st->seat[s].name);
            if (line && rq_plot_text_width(list + off - line, 9) + rq_plot_text_width(item, 9) > KEYW) {
                off += (size_t)snprintf(list + off, sizeof list - off, "\n");
                nlines++;
                line = 0;
                snprintf(item, sizeof item, "%zu %s", s + 1, st->seat[s].name);
            }
            size_t kw = (size_t)snprintf(list + off, sizeof list - off, "%s", item);
            off += kw;
            line += kw;
        }
        listh = 12 * (double)nlines + 6;
    }
    double rows0 = TOP + KEYH + listh + 30;
    double H = rows0 + CH * (double)(R->nps - 1) + 24;
    rq_svg w;
    rq_rep_fig_begin(R, f, &w, W, H,
                     "Cabin seat maps of the most and least comfortable seating distributions for each number of "
                     "passengers, each occupied seat coloured by its a_v.");
    rq_svg_label(&w, X0, TOP + 14, "start", 11, INK, 0, "bold", "seats (thick outline: crew, always seated)");
    rq_svg_open(&w, "g");
    rq_svg_attr(&w, "class", "key");
    cabin_draw(&w, R, cb, &kf, NULL, names);
    if (names == 2) {
        char *p = list;
        for (size_t i = 0; i < nlines; i++) {
            char *nl = strchr(p, '\n');
            if (nl) *nl = '\0';
            rq_svg_label(&w, X0, TOP + KEYH + 12 * (double)(i + 1), "start", 9, INK, 0, NULL, p);
            if (!nl) break;
            p = nl + 1;
        }
    }
    rq_svg_close(&w);
    rq_svg_label(&w, X0 + CW / 2, rows0 - 8, "middle", 12, INK, 0, "bold", "most comfortable (PI min)");
    rq_svg_label(&w, X0 + CW * 1.5 + 10, rows0 - 8, "middle", 12, INK, 0, "bold", "least comfortable (PI max)");
    for (size_t np = 1; np < R->nps; np++) {
        double y = rows0 + CH * (double)(np - 1);
        if (np > 1) rq_svg_line(&w, X0, y, X0 + 2 * CW + 10, y, "#e2e2e2", 1, NULL);
        for (int kind = 0; kind < 2; kind++) {
            const dist *d = rq_rep_dist_at(R, k, np, kind);
            double x = X0 + (CW + 10) * kind;
            rq_svg_open(&w, "g");
            rq_svg_attr(&w, "class", "distribution");
            rq_svg_attr(&w, "data-conf", st->conf[c].name);
            rq_svg_attr_fmt(&w, "data-np", "%zu", np);
            rq_svg_attr(&w, "data-kind", kind ? "max" : "min");
            rq_svg_attr_val(&w, "data-pi", d->pi_row);
            char t[96];
            snprintf(t, sizeof t, "n_p = %zu: PI = %.4g m/s\xC2\xB2", np, d->pi_row);
            rq_svg_label(&w, x + 6, y + 14, "start", 10, INK, 0, NULL, t);
            cabin_fit cf;
            cabin_place(R, cb, x, y + 18, CW, CH - 20, 0, &cf);
            cabin_draw(&w, R, cb, &cf, d, 0);
            rq_svg_close(&w);
        }
    }
    colour_bar(&w, cb, W - 96, rows0 + 10, fmin(300, H - rows0 - 40));
    char cap[512];
    snprintf(cap, sizeof cap,
             "%s: for each number of passengers n_p (the trivial empty and full cabins left out, as in the paper's "
             "Fig. 8) the seating distributions with the lowest and the highest PI; each occupied seat is coloured "
             "by its a_v in that distribution (one scale for every configuration), empty seats are dashed, crew "
             "seats outlined thick; nose to the left.",
             st->conf[c].name);
    return rq_rep_fig_done(R, f, &w, cap);
}

rq_status rq_rep_seatmaps(rep *R)
{
    cabin cb;
    rq_status rc = cabin_init(R, &cb);
    for (size_t k = 0; rc == RQ_OK && k < R->nov; k++) rc = fig_seatmap(R, &cb, k);
    cabin_free(&cb);
    return rc;
}
