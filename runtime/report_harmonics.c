/*
 * report_harmonics.c — the report's per-harmonic levels (issue 16): per
 * seat (then per station of the study) and harmonic the peak acceleration
 * per axis in g of every configuration (results.json "levels",
 * harmonics.csv), unweighted; a dash for a station's axis not rated.  With
 * criteria, a second table: per point and configuration the exceedance
 * index, the worst ratio and where, pass or fail (docs/criteria.md).
 */
#include <stdio.h>

#include "criteria.h"
#include "emit_harmonics.h"
#include "report_internal.h"

static void td_num(rq_svg *w, double v, int digits)
{
    char b[40];
    rq_rep_fmt_g(b, sizeof b, v, digits);
    rq_page_text(w, "td", "n", b);
}

void rq_rep_html_levels(rq_svg *w, const rep *R)
{
    const rq_rt_study *st = R->st;
    const rq_results *r = R->r;
    rq_page_text(w, "h3", NULL, "Peak acceleration per harmonic (g)");
    rq_page_open(w, "table", NULL);
    rq_page_open(w, "thead", NULL);
    rq_page_open(w, "tr", NULL);
    rq_page_text(w, "th", NULL, st->nstations ? "seat / station" : "seat");
    rq_page_text(w, "th", NULL, "harmonic (Hz)");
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
    for (size_t c = 0; c < st->nconf; c++) {
        rq_page_text(w, "th", NULL, "x");
        rq_page_text(w, "th", NULL, "y");
        rq_page_text(w, "th", NULL, "z");
    }
    rq_svg_close(w);
    rq_svg_close(w);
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
    rq_page_open(w, "table", NULL);
    rq_page_open(w, "thead", NULL);
    rq_page_open(w, "tr", NULL);
    rq_page_text(w, "th", NULL, "seat / station");
    rq_page_text(w, "th", NULL, "class");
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
    for (size_t c = 0; c < st->nconf; c++) {
        rq_page_text(w, "th", NULL, "index");
        rq_page_text(w, "th", NULL, "worst ratio (axis, harmonic)");
        rq_page_text(w, "th", NULL, "");
    }
    rq_svg_close(w);
    rq_svg_close(w);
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
