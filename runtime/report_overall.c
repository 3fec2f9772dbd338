/*
 * report_overall.c — the overall rating in the report: its most and least
 * comfortable distributions re-rated seat by seat, and PI min and max
 * against the number of passengers (plots/overall.svg, paper Fig. 7).
 *
 * The seat sets of each rq_overall_row are solved again through the coupled
 * solver of the run (runtime/couple.c) and rated as rq_study_run rates
 * (runtime/run.c, rq_rate_seat); their PI is checked against the
 * enumeration's, and a mismatch is a warning on the page.
 */
#include <math.h>
#include <stdio.h>
#include <string.h>

#include "mem.h"
#include "plot.h"
#include "report_internal.h"

/* ---- overall: the extreme distributions, rated seat by seat -------------- */

dist *rq_rep_dist_at(const rep *R, size_t k, size_t np, int kind)
{
    return &R->dist[(k * (R->nps + 1) + np) * 2 + (size_t)kind];
}

rq_status rq_rep_dists_compute(rep *R)
{
    const rq_rt_study *st = R->st;
    R->nov = rq_overall_config_count(R->ov);
    R->nps = rq_overall_passenger_count(R->ov);
    if (R->nps < 2 || !R->nov) return RQ_OK;
    rq_status rc = RQ_ERR_NOMEM;
    rq_interface *ifc = NULL;
    rq_cplx *acc = rq_malloc_array(3 * st->nh * st->nseats + 1, sizeof *acc);
    size_t nd = R->nov * (R->nps + 1) * 2;
    R->dist = rq_calloc(nd + 1, sizeof *R->dist);
    if (!acc || !R->dist) goto done;
    if ((rc = rq_interface_new(st, R->o.nthreads, &ifc, R->err, R->errlen)) != RQ_OK) goto done;
    double worst = 0;
    for (size_t k = 0; k < R->nov; k++) {
        size_t c = rq_overall_config(R->ov, k);
        for (size_t np = 1; np < R->nps; np++) {
            rq_overall_row row;
            rq_overall_get_row(R->ov, k, np, &row);
            for (int kind = 0; kind < 2; kind++) {
                dist *d = rq_rep_dist_at(R, k, np, kind);
                const unsigned char *set = kind ? row.seats_max : row.seats_min;
                rc = RQ_ERR_NOMEM;
                d->occ = rq_malloc(st->nseats + 1);
                d->a_v = rq_calloc(st->nseats + 1, sizeof *d->a_v);
                if (!d->occ || !d->a_v) goto done;
                for (size_t s = 0; s < st->nseats; s++) d->occ[s] = (unsigned char)(st->seat[s].crew || (set && set[s]));
                d->pi_row = kind ? row.pi_max : row.pi_min;
                rq_eval_out eo = {acc, 1.0, 0, NULL, NULL};
                if ((rc = rq_eval_coupled(st, ifc, c, d->occ, &eo, R->err, R->errlen)) != RQ_OK) goto done;
                double sum = 0;
                size_t nocc = 0;
                for (size_t s = 0; s < st->nseats; s++) {
                    rq_seat_result sr;
                    memset(&sr, 0, sizeof sr);
                    if ((rc = rq_rate_seat(st, acc + 3 * st->nh * s, &sr, NULL)) != RQ_OK) {
                        rq_rep_err(R, "seat '%s': the ISO rating failed", st->seat[s].name);
                        goto done;
                    }
                    d->a_v[s] = sr.a_v;
                    if (d->occ[s]) {
                        sum += sr.a_v * sr.a_v;
                        nocc++;
                    }
                }
                d->pi = nocc ? sqrt(sum) / (double)nocc : 0;
                double rel = fabs(d->pi - d->pi_row) / fmax(fabs(d->pi_row), 1e-300);
                if (rel > worst) worst = rel;
            }
        }
    }
    /* the enumeration rates with its own folded factors; both are exact */
    if (worst > 1e-6)
        rq_rep_warn(R, "the PI of a seat-map distribution recomputed seat by seat differs from the overall rating's by "
                "%.2g (relative)", worst);
    rc = RQ_OK;
done:
    rq_interface_free(ifc);
    rq_free(acc);
    return rc;
}

void rq_rep_dists_free(rep *R)
{
    if (!R->dist) return;
    size_t nd = R->nov * (R->nps + 1) * 2;
    for (size_t i = 0; i < nd; i++) {
        rq_free(R->dist[i].occ);
        rq_free(R->dist[i].a_v);
    }
    rq_free(R->dist);
    R->dist = NULL;
}

/* The plant's oscillatory modes (poles with Im > 0) as frequency and
 * damping ratio, ascending: for the mode rug of the response figures and
 * the model summary.  Poles that cannot be computed are a warning. */
/* ---- Fig. 7: PI min and max against the number of passengers -------------------- */

/* The PI range of the figure: every row's min and max but those with
 * nobody aboard, padded and rounded. */
static void overall_range(const rep *R, size_t nov, size_t nps, double *y0, double *y1)
{
    double lo = INFINITY, hi = 0;
    for (size_t k = 0; k < nov; k++)
        for (size_t np = 0; np <= nps; np++) {
            rq_overall_row row;
            rq_overall_get_row(R->ov, k, np, &row);
            if (np + rq_overall_crew_count(R->ov) == 0) continue; /* nobody aboard: PI 0 by definition */
            lo = fmin(lo, row.pi_min);
            hi = fmax(hi, row.pi_max);
        }
    if (!(hi >= lo)) lo = 0, hi = 1;
    double pad = (hi - lo) * 0.06 + 1e-12 * hi;
    rq_plot_nice_range(lo - pad, hi + pad, 0, y0, y1);
    if (*y0 < 0 && lo >= 0) *y0 = 0;
}

/* Configuration k of the overall rating in panel p: its spread shaded,
 * its PI min and max lines and their points; xs and ys hold 2 nps + 3
 * values. */
static void overall_conf(rq_svg *w, const rep *R, const rq_plot_panel *p, size_t k, size_t nps, double *xs,
                         double *ys)
{
    const rq_rt_study *st = R->st;
    size_t c = rq_overall_config(R->ov, k), cs = rq_rep_conf_style(st, c);
    const char *col = rq_plot_color(cs);
    size_t n = 0;
    size_t first = rq_overall_crew_count(R->ov) ? 0 : 1;
    for (size_t np = first; np <= nps; np++) {
        rq_overall_row row;
        rq_overall_get_row(R->ov, k, np, &row);
        xs[n] = rq_plot_map(&p->sx, (double)np);
        ys[n++] = rq_plot_map(&p->sy, row.pi_max);
    }
    for (size_t np = nps + 1; np-- > first;) {
        rq_overall_row row;
        rq_overall_get_row(R->ov, k, np, &row);
        xs[n] = rq_plot_map(&p->sx, (double)np);
        ys[n++] = rq_plot_map(&p->sy, row.pi_min);
    }
    rq_svg_open(w, "polygon");
    rq_svg_attr(w, "class", "spread");
    rq_svg_attr(w, "data-conf", st->conf[c].name);
    rq_svg_attr_points(w, "points", n, xs, ys);
    rq_svg_attr(w, "fill", col);
    rq_svg_attr(w, "fill-opacity", "0.14");
    rq_svg_close(w);
    for (int kind = 0; kind < 2; kind++) {
        size_t m = 0;
        for (size_t np = first; np <= nps; np++) {
            rq_overall_row row;
            rq_overall_get_row(R->ov, k, np, &row);
            xs[m] = (double)np;
            ys[m++] = kind ? row.pi_max : row.pi_min;
        }
        char tt[96];
        snprintf(tt, sizeof tt, "%s: PI %s", st->conf[c].name, kind ? "max" : "min");
        rq_plot_line(w, p, m, xs, ys, col, kind ? "6 3" : "", 2, kind ? "max" : "min", tt);
    }
    for (size_t np = first; np <= nps; np++) {
        rq_overall_row row;
        rq_overall_get_row(R->ov, k, np, &row);
        for (int kind = 0; kind < 2; kind++) {
            double v = kind ? row.pi_max : row.pi_min;
            char tt[200];
            rq_page_circle(w, rq_plot_map(&p->sx, (double)np), rq_plot_map(&p->sy, v), kind ? 3.6 : 3.2,
                   kind ? "#ffffff" : col, col, 1.4);
            rq_svg_attr(w, "class", "pi");
            rq_svg_attr(w, "data-conf", st->conf[c].name);
            rq_svg_attr_fmt(w, "data-np", "%zu", np);
            rq_svg_attr(w, "data-kind", kind ? "max" : "min");
            rq_svg_attr_val(w, "data-value", v);
            snprintf(tt, sizeof tt, "%s, n_p = %zu: PI %s = %.4g m/s\xC2\xB2 (%.0f distributions%s)",
                     st->conf[c].name, np, kind ? "max" : "min", v, row.total,
                     row.exhaustive ? "" : ", searched");
            rq_page_tooltip(w, tt);
            rq_svg_close(w);
        }
    }
}

rq_status rq_rep_fig_overall(rep *R)
{
    const rq_rt_study *st = R->st;
    size_t nov = rq_overall_config_count(R->ov), nps = rq_overall_passenger_count(R->ov);
    if (!nov) return RQ_OK;
    fig *f = rq_rep_fig_new(R, "overall", NULL, SEC_OVERALL);
    if (!f) return RQ_ERR_NOMEM;
    snprintf(f->title, TITLE_LEN, "Performance index against the number of passengers");
    double y0, y1;
    overall_range(R, nov, nps, &y0, &y1);
    const double W = 760, H = 450;
    rq_svg w;
    rq_rep_fig_begin(R, f, &w, W, H,
                     "PI min and max (paper Eq. 16) over the seating distributions against the number of "
                     "passengers, one line pair per configuration, the spread shaded.");
    rq_plot_legend_item li[18];
    size_t nl = 0;
    for (size_t k = 0; k < nov && nl < 16; k++) {
        size_t c = rq_overall_config(R->ov, k);
        li[nl++] = (rq_plot_legend_item){st->conf[c].name, rq_plot_color(rq_rep_conf_style(st, c)), NULL, 0};
    }
    li[nl++] = (rq_plot_legend_item){"PI min", INK, "", 1};
    li[nl++] = (rq_plot_legend_item){"PI max", INK, "6 3", 2};
    rq_plot_legend(&w, 86, 32, nl, li, 6, 106);
    rq_plot_panel p;
    double top = 32 + 8 + 18 * (double)((nl + 5) / 6) + 14;
    rq_plot_panel_init(&p, 86, top, 640, H - top - 56, -0.4, (double)nps + 0.4, 0, y0, y1, 0);
    p.xtarget = nps < 12 ? (int)nps + 1 : 8; /* a tick per passenger count when they fit */
    rq_plot_panel_begin(&w, &p, "overall", RQ_PLOT_LABELS, "passengers n_p", RQ_PLOT_LABELS, "PI (m/s\xC2\xB2)");
    rq_plot_clip_begin(&w, &p);
    double *xs = rq_malloc_array(2 * nps + 3, sizeof *xs), *ys = rq_malloc_array(2 * nps + 3, sizeof *ys);
    if (!xs || !ys) {
        rq_free(xs);
        rq_free(ys);
        rq_svg_free(&w);
        R->figs.n--;
        return RQ_ERR_NOMEM;
    }
    for (size_t k = 0; k < nov; k++) overall_conf(&w, R, &p, k, nps, xs, ys);
    rq_free(xs);
    rq_free(ys);
    rq_svg_close(&w); /* clip */
    rq_svg_close(&w); /* panel */
    char cap[512];
    snprintf(cap, sizeof cap,
             "Performance index PI = (sum of a_v^2 over the occupied seats)^(1/2) / (n_p + crew) (paper Eq. 16), its "
             "minimum (solid, filled) and maximum (dashed, open) over the seating distributions of n_p passengers "
             "in %zu seats with %zu crew, one pair per configuration, the spread shaded; %s (the paper's Fig. 7).",
             nps, rq_overall_crew_count(R->ov),
             rq_overall_exhaustive(R->ov) ? "every distribution evaluated"
                                          : "large cabin: local search, extremes not proven");
    return rq_rep_fig_done(R, f, &w, cap);
}

