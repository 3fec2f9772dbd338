/*
 * report_frf.c — the report's frequency-domain figures: the coupled
 * frequency responses per seat (plots/frf-SEAT.svg) and the ISO 2631-1
 * weightings used (plots/weighting.svg, paper Fig. 1).
 *
 * The responses come from the same coupled solver as the run
 * (runtime/couple.c, paper Eq. 5): the study's loads of one harmonic, scaled
 * to a unit norm, applied on a log-spaced grid that contains the harmonics
 * (a shallow copy of the study takes the grid as its harmonics, as
 * compiler/modelfrf.c does for `rideq frf`).  Resonances are marked where a
 * peak stands PEAK_PROMINENCE above the valleys on both sides.
 */
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "mem.h"
#include "plot.h"
#include "report_internal.h"

#define MAX_PEAKS 6       /* resonance markers per curve */
#define PEAK_PROMINENCE 2 /* a peak at least this factor above the valleys around it */

static const char *const axis_title[3] = {"x (longitudinal)", "y (lateral)", "z (vertical)"};

/* ---- frequency responses ------------------------------------------------- */

void rq_report_frf_free(rq_report_frf *f)
{
    if (!f) return;
    rq_free(f->f_hz);
    rq_free(f->acc);
    memset(f, 0, sizeof *f);
}

static int cmp_double(const void *a, const void *b)
{
    double x = *(const double *)a, y = *(const double *)b;
    return (x > y) - (x < y);
}

rq_status rq_report_frf_compute(const rq_results *r, size_t npoints, double from_hz, double to_hz, int nthreads,
                                rq_report_frf *out, char *err, size_t errlen)
{
    const rq_rt_study *st = r->st;
    memset(out, 0, sizeof *out);
    if (errlen) err[0] = '\0';
    if (!st->nh || !st->h[0].nf) {
        snprintf(err, errlen, "the study has no loads");
        return RQ_ERR_INPUT;
    }
    const rq_rt_harmonic *hp = &st->h[0];
    double norm = 0;
    for (size_t i = 0; i < hp->nf; i++) norm += creal(hp->amp[i] * conj(hp->amp[i]));
    norm = sqrt(norm);
    if (!(norm > 0) || !isfinite(norm)) {
        snprintf(err, errlen, "the loads of the %.6g Hz harmonic are zero", hp->f_hz);
        return RQ_ERR_INPUT;
    }
    double fmin = INFINITY, fmax = 0;
    for (size_t h = 0; h < st->nh; h++) {
        fmin = fmin < st->h[h].f_hz ? fmin : st->h[h].f_hz;
        fmax = fmax > st->h[h].f_hz ? fmax : st->h[h].f_hz;
    }
    /* whole decades from a fifth of the lowest harmonic to twice the highest */
    if (!(from_hz > 0)) from_hz = pow(10, floor(log10(fmin / 5)));
    if (!(to_hz > from_hz)) to_hz = pow(10, ceil(log10(fmax * 2)));
    if (npoints < 2) npoints = 2;
    rq_status rc = RQ_ERR_NOMEM;
    rq_rt_harmonic *hh = NULL;
    rq_cplx *u = NULL;
    rq_interface *ifc = NULL;
    size_t cap = npoints + st->nh;
    out->f_hz = rq_malloc_array(cap, sizeof *out->f_hz);
    if (!out->f_hz) goto fail;
    size_t nf = 0;
    for (size_t k = 0; k < npoints; k++)
        out->f_hz[nf++] = from_hz * pow(to_hz / from_hz, (double)k / (double)(npoints - 1));
    for (size_t h = 0; h < st->nh; h++)
        if (st->h[h].f_hz >= from_hz && st->h[h].f_hz <= to_hz) out->f_hz[nf++] = st->h[h].f_hz;
    qsort(out->f_hz, nf, sizeof *out->f_hz, cmp_double);
    /* a grid point within 1e-9 of a harmonic gives way to the harmonic */
    size_t m = 0;
    for (size_t k = 0; k < nf; k++) {
        int is_h = 0;
        for (size_t h = 0; h < st->nh; h++) is_h |= out->f_hz[k] == st->h[h].f_hz;
        if (m && fabs(out->f_hz[k] - out->f_hz[m - 1]) <= 1e-9 * out->f_hz[k]) {
            if (is_h) out->f_hz[m - 1] = out->f_hz[k];
            continue;
        }
        out->f_hz[m++] = out->f_hz[k];
    }
    nf = m;
    out->nf = nf;
    out->pattern = 0;
    out->load_norm = norm;
    out->nconf = st->nconf;
    out->nseats = st->nseats;
    hh = rq_calloc(nf + 1, sizeof *hh);
    u = rq_malloc_array(hp->nf + 1, sizeof *u);
    out->acc = rq_malloc_array(3 * nf * st->nseats * st->nconf + 1, sizeof *out->acc);
    if (!hh || !u || !out->acc) goto fail;
    for (size_t i = 0; i < hp->nf; i++) u[i] = hp->amp[i] / norm;
    for (size_t k = 0; k < nf; k++) {
        hh[k].f_hz = out->f_hz[k];
        hh[k].nf = hp->nf;
        hh[k].in = hp->in;
        hh[k].amp = u;
    }
    rq_rt_study grid = *st; /* shallow: the study itself is not touched */
    grid.h = hh;
    grid.nh = nf;
    if ((rc = rq_interface_new(&grid, nthreads, &ifc, err, errlen)) != RQ_OK) goto fail;
    for (size_t c = 0; c < st->nconf; c++) {
        rq_eval_out eo = {out->acc + 3 * nf * st->nseats * c, 1.0, 0, NULL, NULL};
        if ((rc = rq_eval_coupled(&grid, ifc, c, r->occ, &eo, err, errlen)) != RQ_OK) goto fail;
    }
    rq_interface_free(ifc);
    rq_free(hh);
    rq_free(u);
    return RQ_OK;
fail:
    if (rc == RQ_ERR_NOMEM) snprintf(err, errlen, "out of memory");
    rq_interface_free(ifc);
    rq_free(hh);
    rq_free(u);
    rq_report_frf_free(out);
    return rc;
}

static double frf_mag(const rep *R, size_t c, size_t s, int a, size_t k)
{
    const rq_report_frf *f = &R->frf;
    return cabs(f->acc[(size_t)a + 3 * (k + f->nf * (s + f->nseats * c))]);
}

/* ---- Fig. 1: the weightings used ------------------------------------------- */

typedef struct used_w {
    rq_weighting w;
    double k;
    char axes[8];
} used_w;

static size_t weightings_used(const rq_rt_study *st, used_w *u)
{
    size_t n = 0;
    for (int a = 0; a < 3; a++) {
        int rated = 0;
        for (size_t s = 0; s < st->nseats; s++) rated |= st->seat[s].rate_axis[a];
        rq_weighting w;
        double k;
        if (!rated || rq_iso_axis_factor(st->rating.posture, st->rating.location, st->rating.purpose, (rq_axis)a,
                                         &w, &k, NULL) != RQ_OK || k == 0)
            continue;
        size_t i = 0;
        while (i < n && !(u[i].w == w && u[i].k == k)) i++;
        if (i == n) {
            u[n].w = w;
            u[n].k = k;
            u[n].axes[0] = '\0';
            n++;
        }
        size_t l = strlen(u[i].axes);
        if (l) u[i].axes[l++] = ',';
        u[i].axes[l++] = (char)('x' + a);
        u[i].axes[l] = '\0';
    }
    return n;
}

rq_status rq_rep_fig_weighting(rep *R)
{
    const rq_rt_study *st = R->st;
    used_w u[3];
    size_t nu = weightings_used(st, u);
    if (!nu) {
        rq_rep_warn(R, "no axis is rated with a frequency weighting: the weighting figure is left out");
        return RQ_OK;
    }
    fig *f = rq_rep_fig_new(R, "weighting", NULL, SEC_WEIGHT);
    if (!f) return RQ_ERR_NOMEM;
    snprintf(f->title, TITLE_LEN, "ISO 2631-1 frequency weightings used");
    double fmin = INFINITY, fmax = 0;
    for (size_t h = 0; h < st->nh; h++) {
        fmin = fmin < st->h[h].f_hz ? fmin : st->h[h].f_hz;
        fmax = fmax > st->h[h].f_hz ? fmax : st->h[h].f_hz;
    }
    double x0, x1;
    rq_plot_nice_range(fmin < 1 ? fmin / 10 : 0.1, fmax > 50 ? 2 * fmax : 100, 1, &x0, &x1);
    enum { NP = 301 };
    double fx[NP], fy[3][NP], ymin = INFINITY, ymax = 0;
    for (size_t i = 0; i < NP; i++) {
        fx[i] = x0 * pow(x1 / x0, (double)i / (NP - 1));
        for (size_t j = 0; j < nu; j++) {
            double fac, ph;
            rq_iso_weight_polar(u[j].w, 0, fx[i], &fac, &ph);
            fy[j][i] = fac;
            if (fac > ymax) ymax = fac;
            if (fac > 0 && fac < ymin) ymin = fac;
        }
    }
    if (ymin < ymax * 1e-4) ymin = ymax * 1e-4;
    double y0 = pow(10, floor(log10(ymin))), y1 = ymax < 2 ? 2 : pow(10, ceil(log10(ymax)));
    rq_svg w;
    const double W = 760, H = 440;
    rq_rep_fig_begin(R, f, &w, W, H,
                     "Weighting factor |W(f)| of the ISO 2631-1 weightings this study rates with, log-log, "
                     "with the study's harmonics marked.");
    rq_plot_legend_item li[3];
    char lab[3][64];
    for (size_t j = 0; j < nu; j++) {
        char kb[24];
        rq_rep_fmt_g(kb, sizeof kb, u[j].k, 3);
        snprintf(lab[j], sizeof lab[j], "%s: %s (k = %s)", rq_iso_weighting_name(u[j].w), u[j].axes, kb);
        li[j] = (rq_plot_legend_item){lab[j], rq_plot_color(j + 1), rq_plot_dash(j), 0};
    }
    rq_plot_legend(&w, 80, 34, nu, li, 3, 210);
    rq_plot_panel p;
    rq_plot_panel_init(&p, 80, 74, 640, 300, x0, x1, 1, y0, y1, 1);
    rq_plot_panel_begin(&w, &p, "weighting", RQ_PLOT_LABELS, "frequency (Hz)", RQ_PLOT_LABELS,
                        "weighting factor |W(f)| (-)");
    rq_plot_clip_begin(&w, &p);
    /* the paper's Fig. 1 shades the typical N_b/rev range of helicopters */
    double bx0 = rq_plot_map(&p.sx, 10), bx1 = rq_plot_map(&p.sx, 30);
    rq_svg_open(&w, "rect");
    rq_svg_attr(&w, "class", "band");
    rq_svg_attr_num(&w, "x", bx0);
    rq_svg_attr_num(&w, "y", p.y);
    rq_svg_attr_num(&w, "width", bx1 - bx0);
    rq_svg_attr_num(&w, "height", p.h);
    rq_svg_attr(&w, "fill", "#000000");
    rq_svg_attr(&w, "fill-opacity", "0.06");
    rq_page_tooltip(&w, "typical helicopter N_b/rev range, 10-30 Hz (paper Fig. 1)");
    rq_svg_close(&w);
    rq_svg_label(&w, (bx0 + bx1) / 2, p.y + p.h - 8, "middle", 10, MUTED, 0, NULL, "typical N_b/rev");
    for (size_t j = 0; j < nu; j++)
        rq_plot_line(&w, &p, NP, fx, fy[j], rq_plot_color(j + 1), rq_plot_dash(j), 2.2,
                     rq_iso_weighting_name(u[j].w), lab[j]);
    for (size_t h = 0; h < st->nh; h++) {
        char t[48];
        snprintf(t, sizeof t, "%.4g Hz", st->h[h].f_hz);
        rq_plot_vmark(&w, &p, st->h[h].f_hz, MUTED, "5 3", h < 6 ? t : NULL);
        for (size_t j = 0; j < nu; j++) {
            double fac, ph;
            rq_iso_weight_polar(u[j].w, 0, st->h[h].f_hz, &fac, &ph);
            if (!(fac > 0)) continue;
            rq_page_circle(&w, rq_plot_map(&p.sx, st->h[h].f_hz), rq_plot_map(&p.sy, fac), 4, rq_plot_color(j + 1),
                           INK, 0.8);
            rq_svg_attr(&w, "class", "at-harmonic");
            rq_svg_attr(&w, "data-weighting", rq_iso_weighting_name(u[j].w));
            rq_svg_attr_val(&w, "data-f", st->h[h].f_hz);
            rq_svg_attr_val(&w, "data-value", fac);
            char tt[96];
            snprintf(tt, sizeof tt, "%s at %.4g Hz: %.4g", rq_iso_weighting_name(u[j].w), st->h[h].f_hz, fac);
            rq_page_tooltip(&w, tt);
            rq_svg_close(&w);
        }
    }
    rq_svg_close(&w); /* clip */
    rq_svg_close(&w); /* panel */
    char cap[512];
    snprintf(cap, sizeof cap,
             "Weighting factor |W(f)| of the exact ISO 2631-1 weightings (Annex A) this study rates with (posture %s, "
             "location %s, purpose %s), with their k-factors; dashed lines and dots: the study's harmonics; shaded: "
             "the typical helicopter N_b/rev range, 10-30 Hz (the paper's Fig. 1).",
             rq_iso_posture_name(st->rating.posture), rq_iso_location_name(st->rating.location),
             rq_iso_purpose_name(st->rating.purpose));
    return rq_rep_fig_done(R, f, &w, cap);
}

/* ---- frequency responses per seat ------------------------------------------ */

/* Indices of the prominent local maxima of y (n points), largest first, at
 * most max: a peak counts when it stands PEAK_PROMINENCE times above the
 * higher of the two valleys that separate it from higher ground
 * (topographic prominence). */
static size_t find_peaks(size_t n, const double *y, size_t *idx, size_t max)
{
    size_t np = 0;
    for (size_t i = 1; i + 1 < n; i++) {
        if (!(y[i] > y[i - 1] && y[i] >= y[i + 1])) continue;
        double left = y[i], right = y[i];
        size_t j = i;
        while (j > 0 && y[j - 1] <= y[i]) left = fmin(left, y[--j]);
        if (j == 0) left = fmin(left, y[0]);
        j = i;
        while (j + 1 < n && y[j + 1] <= y[i]) right = fmin(right, y[++j]);
        double valley = fmax(left, right);
        if (!(y[i] >= PEAK_PROMINENCE * valley)) continue;
        /* insert by height, keep the largest max */
        size_t pos = np;
        while (pos > 0 && y[idx[pos - 1]] < y[i]) pos--;
        if (pos >= max) continue;
        size_t end = np < max ? np : max - 1;
        for (size_t q = end; q > pos; q--) idx[q] = idx[q - 1];
        idx[pos] = i;
        if (np < max) np++;
    }
    return np;
}

/* The y range of panel a (axis) of seat s over every configuration: the
 * largest magnitude and down to 1e-5 of it, rounded to decades. */
static void frf_range(const rep *R, size_t s, int a, double *y0, double *y1)
{
    const rq_rt_study *st = R->st;
    double ymax = 0, ymin = INFINITY;
    for (size_t c = 0; c < st->nconf; c++)
        for (size_t k = 0; k < R->frf.nf; k++) {
            double v = frf_mag(R, c, s, a, k);
            if (v > ymax) ymax = v;
            if (v > 0 && v < ymin) ymin = v;
        }
    if (!(ymax > 0)) ymax = 1, ymin = 0.1;
    if (ymin < ymax * 1e-5) ymin = ymax * 1e-5;
    rq_plot_nice_range(ymin, ymax * 1.5, 1, y0, y1);
}

/* The plant's own modes as a rug along the top edge of panel p. */
static void frf_mode_rug(rq_svg *w, const rep *R, const rq_plot_panel *p)
{
    rq_svg_open(w, "g");
    rq_svg_attr(w, "class", "plant-modes");
    for (size_t k = 0; k < R->nmodes; k++) {
        if (R->mode_f[k] < p->sx.v0 || R->mode_f[k] > p->sx.v1) continue;
        double mx = rq_plot_map(&p->sx, R->mode_f[k]);
        rq_svg_open(w, "line");
        rq_svg_attr_val(w, "data-f", R->mode_f[k]);
        rq_svg_attr_num(w, "x1", mx);
        rq_svg_attr_num(w, "y1", p->y);
        rq_svg_attr_num(w, "x2", mx);
        rq_svg_attr_num(w, "y2", p->y + 6);
        rq_svg_attr(w, "stroke", "#8a8a8a");
        rq_svg_attr(w, "stroke-width", "1.5");
        char mt[96];
        snprintf(mt, sizeof mt, "plant mode %.4g Hz, damping %.3g (baseline plant alone)", R->mode_f[k], R->mode_z[k]);
        rq_page_tooltip(w, mt);
        rq_svg_close(w);
    }
    rq_svg_close(w);
}

/* Configuration c's curve of seat s, axis a, in panel p, with its
 * resonances and its value at the pattern's harmonic; buf gets the
 * magnitudes. */
static void frf_curve(rq_svg *w, const rep *R, const rq_plot_panel *p, size_t s, int a, size_t c, double *buf)
{
    const rq_rt_study *st = R->st;
    const rq_report_frf *F = &R->frf;
    size_t cs = rq_rep_conf_style(st, c);
    for (size_t k = 0; k < F->nf; k++) buf[k] = frf_mag(R, c, s, a, k);
    char tt[128];
    snprintf(tt, sizeof tt, "%s: %s %s", st->conf[c].name, st->seat[s].name, axis_title[a]);
    rq_plot_line(w, p, F->nf, F->f_hz, buf, rq_plot_color(cs), rq_plot_dash(cs), c == st->baseline ? 2 : 1.6,
                 st->conf[c].name, tt);
    size_t pk[MAX_PEAKS];
    size_t npk = find_peaks(F->nf, buf, pk, MAX_PEAKS);
    for (size_t q = 0; q < npk; q++) {
        double x = rq_plot_map(&p->sx, F->f_hz[pk[q]]), y = rq_plot_map(&p->sy, buf[pk[q]]);
        double tx[3] = {x - 4, x + 4, x}, ty[3] = {y - 10, y - 10, y - 3};
        rq_svg_open(w, "polygon");
        rq_svg_attr(w, "class", "resonance");
        rq_svg_attr(w, "data-conf", st->conf[c].name);
        rq_svg_attr_val(w, "data-f", F->f_hz[pk[q]]);
        rq_svg_attr_points(w, "points", 3, tx, ty);
        rq_svg_attr(w, "fill", rq_plot_color(cs));
        snprintf(tt, sizeof tt, "%s: resonance near %.4g Hz, %.3g (m/s\xC2\xB2)/N", st->conf[c].name, F->f_hz[pk[q]],
                 buf[pk[q]]);
        rq_page_tooltip(w, tt);
        rq_svg_close(w);
    }
    /* the value at the pattern's own harmonic, for checking against the run */
    double fh = st->h[F->pattern].f_hz;
    for (size_t k = 0; k < F->nf; k++) {
        if (F->f_hz[k] != fh) continue;
        rq_page_circle(w, rq_plot_map(&p->sx, fh), rq_plot_map(&p->sy, buf[k]), 3.2, "#ffffff", rq_plot_color(cs),
                       1.5);
        rq_svg_attr(w, "class", "at-harmonic");
        rq_svg_attr(w, "data-conf", st->conf[c].name);
        rq_svg_attr(w, "data-axis", a == 0 ? "x" : a == 1 ? "y" : "z");
        rq_svg_attr_val(w, "data-f", fh);
        rq_svg_attr_val(w, "data-value", buf[k]);
        snprintf(tt, sizeof tt, "%s at %.4g Hz: %.4g (m/s\xC2\xB2)/N, %.4g m/s\xC2\xB2 under the study's loads",
                 st->conf[c].name, fh, buf[k], buf[k] * F->load_norm);
        rq_page_tooltip(w, tt);
        rq_svg_close(w);
    }
}

/* The caption of seat s's figure into cap. */
static void frf_caption(const rep *R, size_t s, char *cap, size_t n)
{
    const rq_rt_study *st = R->st;
    const rq_report_frf *F = &R->frf;
    char forces[256];
    size_t off = 0;
    const rq_rt_harmonic *hp = &st->h[F->pattern];
    forces[0] = '\0';
    for (size_t i = 0; i < hp->nf && off < sizeof forces; i++)
        off += (size_t)snprintf(forces + off, sizeof forces - off, "%s%s %.3g N", i ? ", " : "",
                                st->plant->in_name[hp->in[i]], cabs(hp->amp[i]));
    snprintf(cap, n,
             "Seat %s (%s): magnitude of the rating-point acceleration per newton of load, in x, y and z, for every "
             "configuration at the run's occupancy, coupled as in the run. The load is the %.4g Hz harmonic's "
             "pattern (%s; |F| = %.4g N) applied at every frequency, so the value at that harmonic (open circle) "
             "times |F| is the run's acceleration. Triangles: resonances of the coupled responses (peaks at least %dx "
             "above their valleys); grey ticks along the top: the modes of the plant alone; dashed lines: the study's "
             "harmonics.",
             st->seat[s].name, st->seat[s].crew ? "crew" : "passenger", hp->f_hz, forces, F->load_norm,
             PEAK_PROMINENCE);
}

rq_status rq_rep_fig_frf(rep *R, size_t s, double *buf)
{
    const rq_rt_study *st = R->st;
    const rq_report_frf *F = &R->frf;
    fig *f = rq_rep_fig_new(R, "frf", st->seat[s].name, SEC_FRF);
    if (!f) return RQ_ERR_NOMEM;
    snprintf(f->title, TITLE_LEN, "Seat %s: acceleration per unit load", st->seat[s].name);
    rq_svg w;
    const double W = 760, PH = 130, GAP = 26, TOP = 74;
    const double H = TOP + 3 * PH + 2 * GAP + 46;
    rq_rep_fig_begin(R, f, &w, W, H,
                     "Magnitude of the rating-point acceleration per newton of the load pattern, x, y and z, for "
                     "every configuration, log-log; harmonics and resonances marked.");
    rq_plot_legend_item li[16];
    size_t nl = st->nconf < 16 ? st->nconf : 16;
    for (size_t c = 0; c < nl; c++)
        li[c] = (rq_plot_legend_item){st->conf[c].name, rq_plot_color(rq_rep_conf_style(st, c)),
                                      rq_plot_dash(rq_rep_conf_style(st, c)), 0};
    rq_plot_legend(&w, 86, 32, nl, li, 5, 126);
    rq_svg_open(&w, "g");
    rq_svg_attr(&w, "class", "frf");
    rq_svg_attr(&w, "data-seat", st->seat[s].name);
    rq_svg_attr_val(&w, "data-load-norm", F->load_norm);
    rq_svg_attr_val(&w, "data-pattern-hz", st->h[F->pattern].f_hz);
    for (int a = 0; a < 3; a++) {
        double y0, y1;
        frf_range(R, s, a, &y0, &y1);
        rq_plot_panel p;
        double py = TOP + a * (PH + GAP);
        rq_plot_panel_init(&p, 86, py, 640, PH, F->f_hz[0], F->f_hz[F->nf - 1], 1, y0, y1, 1);
        char pname[64];
        snprintf(pname, sizeof pname, "%s.%c", st->seat[s].name, 'x' + a);
        rq_plot_panel_begin(&w, &p, pname, a == 2 ? RQ_PLOT_LABELS : RQ_PLOT_MARKS, a == 2 ? "frequency (Hz)" : NULL,
                            RQ_PLOT_LABELS, "(m/s\xC2\xB2)/N");
        char ttl[64];
        snprintf(ttl, sizeof ttl, "%s%s", axis_title[a], st->seat[s].rate_axis[a] ? "" : " - not rated");
        rq_svg_label(&w, p.x, py - 6, "start", 12, INK, 0, "bold", ttl);
        rq_plot_clip_begin(&w, &p);
        for (size_t h = 0; h < st->nh; h++) {
            char t[48];
            snprintf(t, sizeof t, "%.4g Hz", st->h[h].f_hz);
            rq_plot_vmark(&w, &p, st->h[h].f_hz, MUTED, "5 3", a == 0 && h < 6 ? t : NULL);
        }
        frf_mode_rug(&w, R, &p);
        for (size_t c = 0; c < st->nconf; c++) frf_curve(&w, R, &p, s, a, c, buf);
        rq_svg_close(&w); /* clip */
        rq_svg_close(&w); /* panel */
    }
    rq_svg_close(&w); /* g.frf */
    char cap[768];
    frf_caption(R, s, cap, sizeof cap);
    return rq_rep_fig_done(R, f, &w, cap);
}

