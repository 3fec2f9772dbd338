/*
 * report_contact.c — the report's contact points and seat transmissibility
 * (issue 16; runtime/contact.c): a table per seat and configuration of the
 * point values (seat surface a_v, backrest and feet a_v, hands a_hv), the
 * overall vibration total value (ISO 2631-1 8.2.3) and the SEAT value (ISO
 * 10326-1); plots/transmissibility.svg: the seat-to-floor transmissibility
 * |a_surface / a_floor| of every distinct seat network state (empty and
 * occupied), log-log over 0.5-80 Hz, with the study's harmonics marked.
 */
#include <math.h>
#include <stdio.h>
#include <string.h>

#include "contact.h"
#include "mem.h"
#include "plot.h"
#include "report_internal.h"

static void td_num(rq_svg *w, double v, int digits)
{
    char b[40];
    rq_rep_fmt_g(b, sizeof b, v, digits);
    rq_page_text(w, "td", "n", b);
}

/* The value of point p of seat s in configuration c, or -1 when it has none. */
static double point_value(const rq_results *r, size_t c, size_t s, int p)
{
    const rq_rt_study *st = r->st;
    for (size_t i = 0; i < st->ncontacts; i++)
        if (st->contact[i].seat == s && st->contact[i].point == p) return r->conf[c].contact[i].a_v;
    return -1;
}

void rq_rep_html_contacts(rq_svg *w, const rep *R)
{
    const rq_rt_study *st = R->st;
    const rq_results *r = R->r;
    int has[RQ_CP_COUNT] = {0}, any = 0;
    for (size_t c = 0; c < st->nconf; c++) any |= r->conf[c].sc != NULL;
    if (!any) return; /* random and time-history loads rate no contact points */
    for (size_t i = 0; i < st->ncontacts; i++) has[st->contact[i].point] = 1;
    rq_page_text(w, "h3", NULL, st->ncontacts ? "Contact points and seat transmissibility" : "Seat transmissibility");
    rq_page_text(w, "p", "note",
                 "Point vibration total values (m/s\xC2\xB2): the seat surface's a_v; the backrest (Wc, Wd, Wd; k 0.8, "
                 "0.5, 0.4) and the feet (Wk; k 0.25, 0.25, 0.4) of ISO 2631-1 Table 1; the total, the root-sum-square "
                 "of those three (ISO 2631-1 8.2.3); the hands' a_hv with Wh (ISO 5349-1, not part of the total). "
                 "SEAT (ISO 10326-1): the seat surface's weighted r.m.s. over the floor's, z and overall (a_v over "
                 "a_v).");
    rq_page_open(w, "table", NULL);
    rq_page_open(w, "thead", NULL);
    rq_page_open(w, "tr", NULL);
    rq_page_text(w, "th", NULL, "seat");
    rq_page_text(w, "th", NULL, "configuration");
    rq_page_text(w, "th", NULL, "seat a_v");
    for (int p = 0; p < RQ_CP_COUNT; p++)
        if (has[p]) rq_page_text(w, "th", NULL, p == RQ_CP_HANDS ? "hands a_hv" : p == RQ_CP_FEET ? "feet a_v" : "backrest a_v");
    if (has[RQ_CP_BACKREST] || has[RQ_CP_FEET]) rq_page_text(w, "th", NULL, "total");
    rq_page_text(w, "th", NULL, "SEAT z");
    rq_page_text(w, "th", NULL, "SEAT overall");
    rq_svg_close(w);
    rq_svg_close(w);
    rq_page_open(w, "tbody", NULL);
    for (size_t s = 0; s < st->nseats; s++)
        for (size_t c = 0; c < st->nconf; c++) {
            const rq_conf_result *cr = &r->conf[c];
            if (cr->failure) continue;
            rq_page_open(w, "tr", NULL);
            rq_page_text(w, "td", NULL, c == 0 || r->conf[0].failure ? st->seat[s].name : "");
            rq_page_text(w, "td", NULL, st->conf[c].name);
            td_num(w, cr->seat[s].a_v, 4);
            for (int p = 0; p < RQ_CP_COUNT; p++) {
                if (!has[p]) continue;
                double v = point_value(r, c, s, p);
                if (v < 0) rq_page_text(w, "td", "n", "\xE2\x80\x93");
                else td_num(w, v, 4);
            }
            if (has[RQ_CP_BACKREST] || has[RQ_CP_FEET]) td_num(w, cr->sc[s].a_v_total, 4);
            if (cr->sc[s].has_tx && st->seat[s].rate_axis[2]) td_num(w, cr->sc[s].tx[2], 4);
            else rq_page_text(w, "td", "n", "\xE2\x80\x93");
            if (cr->sc[s].has_tx) td_num(w, cr->sc[s].tx_overall, 4);
            else rq_page_text(w, "td", "n", "\xE2\x80\x93");
            rq_svg_close(w);
        }
    rq_svg_close(w);
    rq_svg_close(w);
}

/* ---- plots/transmissibility.svg ------------------------------------------------ */

enum { NT = 241 };

typedef struct curve {
    size_t seat;
    int occupied;
    double y[NT];
} curve;

rq_status rq_rep_fig_transmissibility(rep *R)
{
    const rq_rt_study *st = R->st;
    double fx[NT];
    const double f0 = 0.5, f1 = 80;
    for (size_t i = 0; i < NT; i++) fx[i] = f0 * pow(f1 / f0, (double)i / (NT - 1));
    /* the distinct seat network states (seats of one seat map share them) */
    curve *cv = rq_calloc(2 * st->nseats + 1, sizeof *cv);
    if (!cv) return RQ_ERR_NOMEM;
    size_t nc = 0;
    double ymin = INFINITY, ymax = 0;
    for (size_t s = 0; s < st->nseats; s++)
        for (int o = 0; o < 2; o++) {
            const rq_rt_seatnet *sn = o ? &st->seat[s].occupied : &st->seat[s].empty;
            if (!sn->at.net || sn->at.nports != 1) continue;
            curve *c = &cv[nc];
            c->seat = s;
            c->occupied = o;
            int ok = 1;
            for (size_t i = 0; i < NT && ok; i++) {
                rq_cplx T;
                ok = rq_seat_tx(sn, fx[i], &T) == RQ_OK;
                c->y[i] = cabs(T);
            }
            if (!ok) continue; /* a pole of the seat on the grid: left out */
            int dup = 0;
            for (size_t k = 0; k < nc && !dup; k++)
                dup = cv[k].occupied == o && !memcmp(cv[k].y, c->y, sizeof c->y);
            if (dup) continue;
            for (size_t i = 0; i < NT; i++) {
                if (c->y[i] > ymax) ymax = c->y[i];
                if (c->y[i] > 0 && c->y[i] < ymin) ymin = c->y[i];
            }
            nc++;
        }
    if (!nc || !(ymax > 0)) {
        rq_free(cv);
        return RQ_OK;
    }
    fig *f = rq_rep_fig_new(R, "transmissibility", NULL, SEC_SEATS);
    if (!f) {
        rq_free(cv);
        return RQ_ERR_NOMEM;
    }
    snprintf(f->title, TITLE_LEN, "Seat-to-floor transmissibility");
    if (ymin < ymax * 1e-4) ymin = ymax * 1e-4;
    double y0 = pow(10, floor(log10(ymin))), y1 = pow(10, ceil(log10(ymax * 1.001)));
    rq_svg w;
    const double W = 760, H = 440;
    rq_rep_fig_begin(R, f, &w, W, H,
                     "Seat-to-floor transmissibility |a_surface / a_floor| of each distinct seat, empty and "
                     "occupied, log-log, with the study's harmonics marked.");
    size_t nl = nc < 8 ? nc : 8;
    rq_plot_legend_item li[8];
    char lab[8][96];
    for (size_t k = 0; k < nl; k++) {
        snprintf(lab[k], sizeof lab[k], "%s, %s", st->seat[cv[k].seat].name, cv[k].occupied ? "occupied" : "empty");
        li[k] = (rq_plot_legend_item){lab[k], rq_plot_color(k + 1), rq_plot_dash(k), 0};
    }
    rq_plot_legend(&w, 80, 34, nl, li, 4, 160);
    rq_plot_panel p;
    rq_plot_panel_init(&p, 80, 74, 640, 300, f0, f1, 1, y0, y1, 1);
    rq_plot_panel_begin(&w, &p, "transmissibility", RQ_PLOT_LABELS, "frequency (Hz)", RQ_PLOT_LABELS,
                        "|a_surface / a_floor| (-)");
    rq_plot_clip_begin(&w, &p);
    for (size_t k = 0; k < nc; k++)
        rq_plot_line(&w, &p, NT, fx, cv[k].y, rq_plot_color(k + 1), rq_plot_dash(k), 2.0,
                     k < nl ? lab[k] : st->seat[cv[k].seat].name, k < nl ? lab[k] : NULL);
    for (size_t h = 0; h < st->nh; h++) {
        char t[48];
        snprintf(t, sizeof t, "%.4g Hz", st->h[h].f_hz);
        if (st->h[h].f_hz >= f0 && st->h[h].f_hz <= f1) rq_plot_vmark(&w, &p, st->h[h].f_hz, MUTED, "5 3", h < 6 ? t : NULL);
    }
    rq_svg_close(&w); /* clip */
    rq_svg_close(&w); /* panel */
    rq_free(cv);
    return rq_rep_fig_done(R, f, &w,
                           "Seat-to-floor transmissibility: the rating point's acceleration over the floor's for a "
                           "floor motion alone (the seat network on a moving base), each distinct seat empty and "
                           "occupied; at a harmonic its value is the z SEAT value of a one-harmonic run (ISO 10326-1 "
                           "practice). Dashed verticals: the study's harmonics.");
}
