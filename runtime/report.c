/*
 * report.c — the pictures of a study run: standalone SVG figures and one
 * self-contained HTML page (docs/report.md).
 *
 * What is drawn comes from the results of rq_study_run (per configuration
 * and seat a_w, a_v, comfort classes, VDV, VDV_rel; the plant pole report)
 * and, when given, the overall rating of rq_overall_run (PI min/max per
 * passenger count and the seat sets reaching them).  Two things are
 * computed here, both through the same coupled solver as the run
 * (runtime/couple.c, paper Eq. 5):
 *   - frequency responses: the study's loads of one harmonic, scaled to a
 *     unit norm, applied on a log-spaced grid that contains the harmonics
 *     (a shallow copy of the study takes the grid as its harmonics, as
 *     compiler/modelfrf.c does for `rideq frf`);
 *   - the a_v of every seat for the most and least comfortable
 *     distributions (rq_overall_row seat sets), rated as rq_study_run rates
 *     (runtime/run.c, rq_rate_seat), and their PI checked against the
 *     enumeration's (a mismatch is a warning in the report).
 * Every figure is drawn by runtime/plot.c into memory, written atomically
 * as DIR/plots/NAME.svg, and inlined in DIR/report.html, which has no
 * script, no link to another file and nothing to fetch.
 */
#include "report.h"

#include <math.h>
#include <stdarg.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <sys/stat.h>

#include "enumerate.h"
#include "frf.h"
#include "la_hess.h"
#include "mem.h"
#include "page.h"
#include "plant.h"
#include "plot.h"
#include "results.h"
#include "study.h"
#include "svg.h"

#define MAX_WARN 40
#define DEFAULT_POINTS 400
#define INK "#222222"
#define MUTED "#666666"
#define MAX_PEAKS 6       /* resonance markers per curve */
#define PEAK_PROMINENCE 2 /* a peak at least this factor above the valleys around it */

static const char *const axis_title[3] = {"x (longitudinal)", "y (lateral)", "z (vertical)"};

/* ISO 2631-1 Annex C.2.3 comfort reactions and their a_v ranges (m/s^2). */
static const struct {
    double lo, hi;
    const char *name;
} comfort_class[6] = {{0, 0.315, "not uncomfortable"},  {0.315, 0.63, "a little uncomfortable"},
                      {0.5, 1.0, "fairly uncomfortable"}, {0.8, 1.6, "uncomfortable"},
                      {1.25, 2.5, "very uncomfortable"},  {2.0, INFINITY, "extremely uncomfortable"}};

typedef rq_fig fig; /* runtime/page.h; section is one of SEC_* */
#define TITLE_LEN 160     /* a figure title is cut at TITLE_LEN - 1 bytes */

enum { SEC_SEATS, SEC_OVERALL, SEC_SEATMAP, SEC_FRF, SEC_WEIGHT, SEC_COUNT };

typedef struct dist { /* one seating distribution of the overall rating */
    unsigned char *occ;   /* per seat */
    double *a_v;          /* per seat */
    double pi;            /* recomputed here */
    double pi_row;        /* the enumeration's */
} dist;

typedef struct rep {
    const rq_results *r;
    const rq_rt_study *st;
    rq_report_options o;
    const rq_overall *ov;
    rq_figs figs;         /* ids "f<index>-" */
    char warn[MAX_WARN][256];
    size_t nwarn, nwarn_lost;
    int has_frf;
    rq_report_frf frf;
    size_t nmodes;        /* elastic plant modes (Im lambda > 0), ascending in frequency */
    double *mode_f, *mode_z;
    size_t nov, nps;      /* configurations rated overall; passenger seats */
    dist *dist;           /* [(k (nps + 1) + n_p) 2 + kind], kind 0 min, 1 max */
    char *err;
    size_t errlen;
} rep;

void rq_report_options_init(rq_report_options *o) { memset(o, 0, sizeof *o); }

static void warn(rep *R, const char *fmt, ...) __attribute__((format(printf, 2, 3)));
static void warn(rep *R, const char *fmt, ...)
{
    if (R->nwarn >= MAX_WARN) {
        R->nwarn_lost++;
        return;
    }
    va_list ap;
    va_start(ap, fmt);
    vsnprintf(R->warn[R->nwarn++], sizeof R->warn[0], fmt, ap);
    va_end(ap);
}

static void set_err(rep *R, const char *fmt, ...) __attribute__((format(printf, 2, 3)));
static void set_err(rep *R, const char *fmt, ...)
{
    if (!R->errlen) return;
    va_list ap;
    va_start(ap, fmt);
    vsnprintf(R->err, R->errlen, fmt, ap);
    va_end(ap);
}

void rq_report_file_part(const char *name, char *out, size_t n)
{
    size_t k = 0;
    if (!n) return;
    for (const char *p = name; *p && k + 1 < n; p++) {
        char c = *p;
        int ok = (c >= 'a' && c <= 'z') || (c >= 'A' && c <= 'Z') || (c >= '0' && c <= '9') || c == '_' || c == '-' ||
                 c == '+' || (c == '.' && k > 0);
        out[k++] = ok ? c : '_';
    }
    if (!k && n > 1) out[k++] = '_';
    out[k] = '\0';
}

/* Colour and dash index of a configuration: the baseline black and solid,
 * the others in study order. */
static size_t conf_style(const rq_rt_study *st, size_t c)
{
    return c == st->baseline ? 0 : c < st->baseline ? c + 1 : c;
}

static void fmt_g(char *b, size_t n, double v, int digits)
{
    snprintf(b, n, "%.*g", digits, v == 0 ? 0.0 : v);
}

static void comfort_join(const rq_seat_result *sr, char *buf, size_t n)
{
    size_t off = 0;
    buf[0] = '\0';
    for (int i = 0; i < sr->ncomfort && off < n; i++)
        off += (size_t)snprintf(buf + off, n - off, "%s%s", i ? " / " : "", sr->comfort[i]);
}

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
    out->f_hz = rq_malloc(cap * sizeof *out->f_hz);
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
    u = rq_malloc((hp->nf + 1) * sizeof *u);
    out->acc = rq_malloc((3 * nf * st->nseats * st->nconf + 1) * sizeof *out->acc);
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
        rq_eval_out eo = {out->acc + 3 * nf * st->nseats * c, 1.0, 0};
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

/* ---- overall: the extreme distributions, rated seat by seat -------------- */

static dist *dist_at(const rep *R, size_t k, size_t np, int kind)
{
    return &R->dist[(k * (R->nps + 1) + np) * 2 + (size_t)kind];
}

static rq_status compute_dists(rep *R)
{
    const rq_rt_study *st = R->st;
    R->nov = rq_overall_config_count(R->ov);
    R->nps = rq_overall_passenger_count(R->ov);
    if (R->nps < 2 || !R->nov) return RQ_OK;
    rq_status rc = RQ_ERR_NOMEM;
    rq_interface *ifc = NULL;
    rq_cplx *acc = rq_malloc((3 * st->nh * st->nseats + 1) * sizeof *acc);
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
                dist *d = dist_at(R, k, np, kind);
                const unsigned char *set = kind ? row.seats_max : row.seats_min;
                rc = RQ_ERR_NOMEM;
                d->occ = rq_malloc(st->nseats + 1);
                d->a_v = rq_calloc(st->nseats + 1, sizeof *d->a_v);
                if (!d->occ || !d->a_v) goto done;
                for (size_t s = 0; s < st->nseats; s++) d->occ[s] = (unsigned char)(st->seat[s].crew || (set && set[s]));
                d->pi_row = kind ? row.pi_max : row.pi_min;
                rq_eval_out eo = {acc, 1.0, 0};
                if ((rc = rq_eval_coupled(st, ifc, c, d->occ, &eo, R->err, R->errlen)) != RQ_OK) goto done;
                double sum = 0;
                size_t nocc = 0;
                for (size_t s = 0; s < st->nseats; s++) {
                    rq_seat_result sr;
                    memset(&sr, 0, sizeof sr);
                    if ((rc = rq_rate_seat(st, acc + 3 * st->nh * s, &sr)) != RQ_OK) {
                        set_err(R, "seat '%s': the ISO rating failed", st->seat[s].name);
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
        warn(R, "the PI of a seat-map distribution recomputed seat by seat differs from the overall rating's by "
                "%.2g (relative)", worst);
    rc = RQ_OK;
done:
    rq_interface_free(ifc);
    rq_free(acc);
    return rc;
}

static void dists_free(rep *R)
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
static int cmp_mode(const void *a, const void *b)
{
    const double *x = a, *y = b;
    return (x[0] > y[0]) - (x[0] < y[0]);
}

static rq_status plant_modes(rep *R)
{
    const rq_plant *pl = R->st->plant;
    size_t n = pl->form == RQ_PLANT_SS ? pl->n : 2 * pl->n;
    rq_cplx *p = rq_malloc((n + 1) * sizeof *p);
    double *fz = rq_malloc((2 * n + 2) * sizeof *fz);
    if (!p || !fz) {
        rq_free(p);
        rq_free(fz);
        return RQ_ERR_NOMEM;
    }
    rq_status rc = RQ_OK;
    size_t np = rq_plant_poles(pl, p, n, &rc);
    if (rc == RQ_ERR_NOMEM) {
        rq_free(p);
        rq_free(fz);
        return rc;
    }
    if (rc != RQ_OK) warn(R, "the plant's poles could not be computed: no mode list");
    size_t m = 0;
    for (size_t k = 0; rc == RQ_OK && k < np; k++) {
        double mag = cabs(p[k]);
        /* one of each conjugate pair; a rigid-body pair of size sqrt(eps)
         * is no mode worth drawing */
        if (!(cimag(p[k]) > 0) || !(mag > 1e-6)) continue;
        fz[2 * m] = mag / (2 * M_PI);
        fz[2 * m + 1] = -creal(p[k]) / mag;
        m++;
    }
    qsort(fz, m, 2 * sizeof *fz, cmp_mode);
    R->mode_f = rq_malloc((m + 1) * sizeof *R->mode_f);
    R->mode_z = rq_malloc((m + 1) * sizeof *R->mode_z);
    if (!R->mode_f || !R->mode_z) rc = RQ_ERR_NOMEM;
    for (size_t k = 0; rc != RQ_ERR_NOMEM && k < m; k++) {
        R->mode_f[k] = fz[2 * k];
        R->mode_z[k] = fz[2 * k + 1];
    }
    R->nmodes = rc == RQ_ERR_NOMEM ? 0 : m;
    rq_free(p);
    rq_free(fz);
    return rc == RQ_ERR_NOMEM ? rc : RQ_OK;
}

/* ---- figures: bookkeeping -------------------------------------------------- */

static fig *fig_new(rep *R, const char *stem, const char *part, int section)
{
    fig *f = rq_figs_new(&R->figs, stem, part);
    if (f) f->section = section;
    return f;
}

/* Finish the figure's writer and keep the document; on an error the figure
 * is dropped and the status says why. */
static rq_status fig_done(rep *R, fig *f, rq_svg *w, const char *caption)
{
    return rq_figs_done(&R->figs, f, w, caption, R->err, R->errlen);
}

static void fig_writer(const rep *R, const fig *f, rq_svg *w) { rq_figs_writer(&R->figs, f, w); }

static void fig_title(rq_svg *w, double width, const char *title)
{
    rq_svg_label(w, width / 2, 22, "middle", 15, INK, 0, "bold", title);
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

static rq_status fig_weighting(rep *R)
{
    const rq_rt_study *st = R->st;
    used_w u[3];
    size_t nu = weightings_used(st, u);
    if (!nu) {
        warn(R, "no axis is rated with a frequency weighting: the weighting figure is left out");
        return RQ_OK;
    }
    fig *f = fig_new(R, "weighting", NULL, SEC_WEIGHT);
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
    fig_writer(R, f, &w);
    const double W = 760, H = 440;
    rq_plot_svg_begin(&w, W, H, f->title,
                      "Weighting factor |W(f)| of the ISO 2631-1 weightings this study rates with, log-log, "
                      "with the study's harmonics marked.");
    fig_title(&w, W, f->title);
    rq_plot_legend_item li[3];
    char lab[3][64];
    for (size_t j = 0; j < nu; j++) {
        char kb[24];
        fmt_g(kb, sizeof kb, u[j].k, 3);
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
    return fig_done(R, f, &w, cap);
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

static rq_status fig_frf(rep *R, size_t s, double *buf)
{
    const rq_rt_study *st = R->st;
    const rq_report_frf *F = &R->frf;
    fig *f = fig_new(R, "frf", st->seat[s].name, SEC_FRF);
    if (!f) return RQ_ERR_NOMEM;
    snprintf(f->title, TITLE_LEN, "Seat %s: acceleration per unit load", st->seat[s].name);
    rq_svg w;
    fig_writer(R, f, &w);
    const double W = 760, PH = 130, GAP = 26, TOP = 74;
    const double H = TOP + 3 * PH + 2 * GAP + 46;
    rq_plot_svg_begin(&w, W, H, f->title,
                      "Magnitude of the rating-point acceleration per newton of the load pattern, x, y and z, for "
                      "every configuration, log-log; harmonics and resonances marked.");
    fig_title(&w, W, f->title);
    rq_plot_legend_item li[16];
    size_t nl = st->nconf < 16 ? st->nconf : 16;
    for (size_t c = 0; c < nl; c++)
        li[c] = (rq_plot_legend_item){st->conf[c].name, rq_plot_color(conf_style(st, c)),
                                      rq_plot_dash(conf_style(st, c)), 0};
    rq_plot_legend(&w, 86, 32, nl, li, 5, 126);
    rq_svg_open(&w, "g");
    rq_svg_attr(&w, "class", "frf");
    rq_svg_attr(&w, "data-seat", st->seat[s].name);
    rq_svg_attr_val(&w, "data-load-norm", F->load_norm);
    rq_svg_attr_val(&w, "data-pattern-hz", st->h[F->pattern].f_hz);
    for (int a = 0; a < 3; a++) {
        double ymax = 0, ymin = INFINITY;
        for (size_t c = 0; c < st->nconf; c++)
            for (size_t k = 0; k < F->nf; k++) {
                double v = frf_mag(R, c, s, a, k);
                if (v > ymax) ymax = v;
                if (v > 0 && v < ymin) ymin = v;
            }
        if (!(ymax > 0)) ymax = 1, ymin = 0.1;
        if (ymin < ymax * 1e-5) ymin = ymax * 1e-5;
        double y0, y1;
        rq_plot_nice_range(ymin, ymax * 1.5, 1, &y0, &y1);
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
        /* the plant's own modes as a rug along the top edge */
        rq_svg_open(&w, "g");
        rq_svg_attr(&w, "class", "plant-modes");
        for (size_t k = 0; k < R->nmodes; k++) {
            if (R->mode_f[k] < p.sx.v0 || R->mode_f[k] > p.sx.v1) continue;
            double mx = rq_plot_map(&p.sx, R->mode_f[k]);
            rq_svg_open(&w, "line");
            rq_svg_attr_val(&w, "data-f", R->mode_f[k]);
            rq_svg_attr_num(&w, "x1", mx);
            rq_svg_attr_num(&w, "y1", p.y);
            rq_svg_attr_num(&w, "x2", mx);
            rq_svg_attr_num(&w, "y2", p.y + 6);
            rq_svg_attr(&w, "stroke", "#8a8a8a");
            rq_svg_attr(&w, "stroke-width", "1.5");
            char mt[96];
            snprintf(mt, sizeof mt, "plant mode %.4g Hz, damping %.3g (baseline plant alone)", R->mode_f[k],
                     R->mode_z[k]);
            rq_page_tooltip(&w, mt);
            rq_svg_close(&w);
        }
        rq_svg_close(&w);
        for (size_t c = 0; c < st->nconf; c++) {
            size_t cs = conf_style(st, c);
            for (size_t k = 0; k < F->nf; k++) buf[k] = frf_mag(R, c, s, a, k);
            char tt[128];
            snprintf(tt, sizeof tt, "%s: %s %s", st->conf[c].name, st->seat[s].name, axis_title[a]);
            rq_plot_line(&w, &p, F->nf, F->f_hz, buf, rq_plot_color(cs), rq_plot_dash(cs), c == st->baseline ? 2 : 1.6,
                         st->conf[c].name, tt);
            size_t pk[MAX_PEAKS];
            size_t npk = find_peaks(F->nf, buf, pk, MAX_PEAKS);
            for (size_t q = 0; q < npk; q++) {
                double x = rq_plot_map(&p.sx, F->f_hz[pk[q]]), y = rq_plot_map(&p.sy, buf[pk[q]]);
                double tx[3] = {x - 4, x + 4, x}, ty[3] = {y - 10, y - 10, y - 3};
                rq_svg_open(&w, "polygon");
                rq_svg_attr(&w, "class", "resonance");
                rq_svg_attr(&w, "data-conf", st->conf[c].name);
                rq_svg_attr_val(&w, "data-f", F->f_hz[pk[q]]);
                rq_svg_attr_points(&w, "points", 3, tx, ty);
                rq_svg_attr(&w, "fill", rq_plot_color(cs));
                snprintf(tt, sizeof tt, "%s: resonance near %.4g Hz, %.3g (m/s\xC2\xB2)/N", st->conf[c].name,
                         F->f_hz[pk[q]], buf[pk[q]]);
                rq_page_tooltip(&w, tt);
                rq_svg_close(&w);
            }
            /* the value at the pattern's own harmonic, for checking against the run */
            double fh = st->h[F->pattern].f_hz;
            for (size_t k = 0; k < F->nf; k++) {
                if (F->f_hz[k] != fh) continue;
                rq_page_circle(&w, rq_plot_map(&p.sx, fh), rq_plot_map(&p.sy, buf[k]), 3.2, "#ffffff",
                               rq_plot_color(cs), 1.5);
                rq_svg_attr(&w, "class", "at-harmonic");
                rq_svg_attr(&w, "data-conf", st->conf[c].name);
                rq_svg_attr(&w, "data-axis", a == 0 ? "x" : a == 1 ? "y" : "z");
                rq_svg_attr_val(&w, "data-f", fh);
                rq_svg_attr_val(&w, "data-value", buf[k]);
                snprintf(tt, sizeof tt, "%s at %.4g Hz: %.4g (m/s\xC2\xB2)/N, %.4g m/s\xC2\xB2 under the study's loads",
                         st->conf[c].name, fh, buf[k], buf[k] * F->load_norm);
                rq_page_tooltip(&w, tt);
                rq_svg_close(&w);
            }
        }
        rq_svg_close(&w); /* clip */
        rq_svg_close(&w); /* panel */
    }
    rq_svg_close(&w); /* g.frf */
    char forces[256];
    size_t off = 0;
    const rq_rt_harmonic *hp = &st->h[F->pattern];
    forces[0] = '\0';
    for (size_t i = 0; i < hp->nf && off < sizeof forces; i++)
        off += (size_t)snprintf(forces + off, sizeof forces - off, "%s%s %.3g N", i ? ", " : "",
                                st->plant->in_name[hp->in[i]], cabs(hp->amp[i]));
    char cap[768];
    snprintf(cap, sizeof cap,
             "Seat %s (%s): magnitude of the rating-point acceleration per newton of load, in x, y and z, for every "
             "configuration at the run's occupancy, coupled as in the run. The load is the %.4g Hz harmonic's "
             "pattern (%s; |F| = %.4g N) applied at every frequency, so the value at that harmonic (open circle) "
             "times |F| is the run's acceleration. Triangles: resonances of the coupled responses (peaks at least %dx "
             "above their valleys); grey ticks along the top: the modes of the plant alone; dashed lines: the study's "
             "harmonics.",
             st->seat[s].name, st->seat[s].crew ? "crew" : "passenger", hp->f_hz, forces, F->load_norm,
             PEAK_PROMINENCE);
    return fig_done(R, f, &w, cap);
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

static void baseline_line(rq_svg *w, const rq_plot_panel *p)
{
    double y = rq_plot_map(&p->sy, 1);
    rq_svg_line(w, p->x, y, p->x + p->w, y, INK, 1.2, "6 3");
    rq_svg_label(w, p->x + p->w + 4, y - 2, "start", 10, INK, 0, NULL, "baseline");
    rq_svg_label(w, p->x + p->w + 4, y + 10, "start", 10, INK, 0, NULL, "= 1");
}

static rq_status fig_vdv_rel(rep *R)
{
    const rq_rt_study *st = R->st;
    size_t nser = st->nconf - 1;
    if (!nser || !st->nseats) return RQ_OK;
    fig *f = fig_new(R, "vdv-rel", NULL, SEC_SEATS);
    if (!f) return RQ_ERR_NOMEM;
    snprintf(f->title, TITLE_LEN, "Relative vibration dose value per seat");
    const double W = 760, PW = 610, PH = 250, TOP = 70;
    double room = seat_label_room(st, PW);
    const double H = TOP + PH + room + 40;
    rq_svg w;
    fig_writer(R, f, &w);
    rq_plot_svg_begin(&w, W, H, f->title,
                      "Bars: VDV_rel (VDV over the baseline's VDV at the same seat, paper Eq. 12) per seat and "
                      "configuration.");
    fig_title(&w, W, f->title);
    rq_plot_legend_item li[16];
    size_t nl = 0;
    for (size_t c = 0; c < st->nconf && nl < 16; c++)
        if (c != st->baseline) li[nl++] = (rq_plot_legend_item){st->conf[c].name, rq_plot_color(conf_style(st, c)), NULL, 0};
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
        const char *col = rq_plot_color(conf_style(st, c));
        for (size_t s = 0; s < st->nseats; s++) {
            const rq_seat_result *sr = &R->r->conf[c].seat[s];
            char cf[256];
            comfort_join(sr, cf, sizeof cf);
            double x = p.x + gw * ((double)s + 0.1) + bw * (double)j;
            bar(&w, &p, x, bw, sr->vdv_rel, col, st, c, s, cf);
            if (labels) {
                char v[24];
                snprintf(v, sizeof v, "%.2f", sr->vdv_rel);
                double ty = rq_plot_map(&p.sy, sr->vdv_rel) - 4;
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
    char cap[512];
    snprintf(cap, sizeof cap,
             "VDV_rel per seat for every configuration: the seat's vibration dose value (paper Eq. 11, exposure %.4g s) "
             "over the baseline's (%s) at the same seat and occupancy (Eq. 12); below 1 is better. The paper's Fig. 6, "
             "upper plots, all configurations together.",
             st->rating.exposure_s, st->conf[st->baseline].name);
    return fig_done(R, f, &w, cap);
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
    double last = -1e9;
    for (int i = 0; i < 6; i++) {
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

static rq_status fig_comfort(rep *R, size_t c)
{
    const rq_rt_study *st = R->st;
    size_t b = st->baseline;
    fig *f = fig_new(R, "comfort", st->conf[c].name, SEC_SEATS);
    if (!f) return RQ_ERR_NOMEM;
    snprintf(f->title, TITLE_LEN, "%s against %s: VDV_rel and comfort per seat", st->conf[c].name,
             st->conf[b].name);
    const double W = 760, PW = 500, TOP = 70, PH1 = 170, PH2 = 230;
    double room = seat_label_room(st, PW);
    double top2 = TOP + PH1 + room + 34;
    const double H = top2 + PH2 + room + 56; /* with the two rows of classes */
    rq_svg w;
    fig_writer(R, f, &w);
    rq_plot_svg_begin(&w, W, H, f->title,
                      "Upper: VDV_rel per seat. Lower: a_v per seat before (baseline) and after, against the ISO "
                      "2631-1 comfort classes.");
    fig_title(&w, W, f->title);
    const char *col = rq_plot_color(conf_style(st, c));
    char lb[2][96];
    snprintf(lb[0], sizeof lb[0], "%s (before)", st->conf[b].name);
    snprintf(lb[1], sizeof lb[1], "%s (after)", st->conf[c].name);
    rq_plot_legend_item li[2] = {{lb[0], INK, NULL, 2}, {lb[1], col, NULL, 1}};
    rq_plot_legend(&w, 86, 32, 2, li, 2, 200);
    /* upper: VDV_rel bars */
    double y0, y1;
    rq_plot_nice_range(0, max_vdv_rel(R, (long)c) * 1.12, 0, &y0, &y1);
    rq_plot_panel p;
    rq_plot_panel_init(&p, 86, TOP, PW, PH1, 0, (double)st->nseats, 0, 0, y1, 0);
    rq_plot_panel_begin(&w, &p, "vdv-rel", RQ_PLOT_BARE, NULL, RQ_PLOT_LABELS, "VDV_rel (-)");
    double gw = PW / (double)st->nseats;
    for (size_t s = 0; s < st->nseats; s++) {
        const rq_seat_result *sr = &R->r->conf[c].seat[s];
        char cf[256], v[24];
        comfort_join(sr, cf, sizeof cf);
        double x = p.x + gw * ((double)s + 0.2);
        bar(&w, &p, x, 0.6 * gw, sr->vdv_rel, col, st, c, s, cf);
        snprintf(v, sizeof v, "%.2f", sr->vdv_rel);
        rq_svg_label(&w, x + 0.3 * gw, rq_plot_map(&p.sy, sr->vdv_rel) - 4, "middle", 10, INK, 0, NULL, v);
    }
    baseline_line(&w, &p);
    rq_svg_close(&w);
    seat_labels(&w, st, p.x, p.w, p.y + p.h);
    /* lower: a_v before and after with the comfort classes */
    av_range(R, c, &y0, &y1);
    rq_plot_panel q;
    rq_plot_panel_init(&q, 86, top2, PW, PH2, 0, (double)st->nseats, 0, y0, y1, 1);
    rq_plot_panel_begin(&w, &q, "a_v", RQ_PLOT_BARE, NULL, RQ_PLOT_LABELS, "a_v (m/s\xC2\xB2)");
    rq_svg_label(&w, q.x, top2 - 8, "start", 12, INK, 0, "bold", "point vibration total value a_v, ISO 2631-1");
    comfort_ruler(&w, &q, q.x + q.w + 10);
    rq_plot_clip_begin(&w, &q);
    for (size_t s = 0; s < st->nseats; s++) {
        const rq_seat_result *s0 = &R->r->conf[b].seat[s], *s1 = &R->r->conf[c].seat[s];
        double cx = q.x + gw * ((double)s + 0.5);
        double ya = rq_plot_map(&q.sy, s0->a_v), yb = rq_plot_map(&q.sy, s1->a_v);
        rq_svg_line(&w, cx, ya, cx, yb, MUTED, 1.2, NULL);
        for (int k = 0; k < 2; k++) {
            const rq_seat_result *sr = k ? s1 : s0;
            size_t cc = k ? c : b;
            char cf[256], tt[400];
            comfort_join(sr, cf, sizeof cf);
            rq_page_circle(&w, cx, k ? yb : ya, 5, k ? col : "#ffffff", k ? INK : INK, k ? 0.8 : 1.6);
            rq_svg_attr(&w, "class", "a_v");
            rq_svg_attr(&w, "data-conf", st->conf[cc].name);
            rq_svg_attr(&w, "data-seat", st->seat[s].name);
            rq_svg_attr_val(&w, "data-value", sr->a_v);
            snprintf(tt, sizeof tt, "%s, %s: a_v = %.4g m/s\xC2\xB2 (%s)", st->conf[cc].name, st->seat[s].name,
                     sr->a_v, cf);
            rq_page_tooltip(&w, tt);
            rq_svg_close(&w);
        }
    }
    rq_svg_close(&w); /* clip */
    rq_svg_close(&w); /* panel */
    seat_labels(&w, st, q.x, q.w, q.y + q.h);
    /* the comfort class of each seat before and after, by the numbers of
     * the ruler (the paper's Fig. 6, lower plots) */
    double ry = q.y + q.h + room + 8;
    rq_svg_open(&w, "g");
    rq_svg_attr(&w, "class", "comfort-classes");
    for (int k = 0; k < 2; k++) {
        double y = ry + 17 * k;
        rq_svg_label(&w, q.x - 8, y + 10, "end", 10, INK, 0, NULL, k ? "class after" : "class before");
        for (size_t s = 0; s < st->nseats; s++) {
            const rq_seat_result *sr = &R->r->conf[k ? c : b].seat[s];
            int lo = 6, hi = -1;
            for (int i = 0; i < sr->ncomfort; i++)
                for (int j = 0; j < 6; j++)
                    if (!strcmp(sr->comfort[i], comfort_class[j].name)) {
                        lo = j < lo ? j : lo;
                        hi = j > hi ? j : hi;
                    }
            if (hi < 0) continue;
            char cc[8], t[16], cf[256];
            rq_plot_viridis((double)(lo + hi) / 10, cc);
            double x = q.x + gw * ((double)s + 0.1);
            rq_svg_open(&w, "rect");
            rq_svg_attr(&w, "data-conf", st->conf[k ? c : b].name);
            rq_svg_attr(&w, "data-seat", st->seat[s].name);
            rq_svg_attr_num(&w, "x", x);
            rq_svg_attr_num(&w, "y", y);
            rq_svg_attr_num(&w, "width", 0.8 * gw);
            rq_svg_attr_num(&w, "height", 14);
            rq_svg_attr_num(&w, "rx", 3);
            rq_svg_attr(&w, "fill", cc);
            comfort_join(sr, cf, sizeof cf);
            rq_page_tooltip(&w, cf);
            rq_svg_close(&w);
            if (lo == hi) snprintf(t, sizeof t, "%d", lo + 1);
            else snprintf(t, sizeof t, "%d\xE2\x80\x93%d", lo + 1, hi + 1);
            rq_svg_label(&w, x + 0.4 * gw, y + 11, "middle", 10, rq_plot_ink_on(cc), 0, "bold", t);
        }
    }
    rq_svg_close(&w);
    char cap[640];
    snprintf(cap, sizeof cap,
             "%s against the baseline %s, as the paper's Fig. 6: upper, VDV_rel per seat (Eq. 12; below 1 is better); "
             "lower, a_v per seat before (open) and after (filled) on a log scale, with the ISO 2631-1 C.2.3 comfort "
             "classes beside it (the ranges overlap, as in the standard), and the class of each seat before and "
             "after by its number (2\xE2\x80\x93" "3: a_v lies where classes 2 and 3 overlap).",
             st->conf[c].name, st->conf[b].name);
    return fig_done(R, f, &w, cap);
}

/* ---- Fig. 7: PI min and max against the number of passengers -------------------- */

static rq_status fig_overall(rep *R)
{
    const rq_rt_study *st = R->st;
    size_t nov = rq_overall_config_count(R->ov), nps = rq_overall_passenger_count(R->ov);
    if (!nov) return RQ_OK;
    fig *f = fig_new(R, "overall", NULL, SEC_OVERALL);
    if (!f) return RQ_ERR_NOMEM;
    snprintf(f->title, TITLE_LEN, "Performance index against the number of passengers");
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
    double y0, y1;
    rq_plot_nice_range(lo - pad, hi + pad, 0, &y0, &y1);
    if (y0 < 0 && lo >= 0) y0 = 0;
    const double W = 760, H = 450;
    rq_svg w;
    fig_writer(R, f, &w);
    rq_plot_svg_begin(&w, W, H, f->title,
                      "PI min and max (paper Eq. 16) over the seating distributions against the number of "
                      "passengers, one line pair per configuration, the spread shaded.");
    fig_title(&w, W, f->title);
    rq_plot_legend_item li[18];
    size_t nl = 0;
    for (size_t k = 0; k < nov && nl < 16; k++) {
        size_t c = rq_overall_config(R->ov, k);
        li[nl++] = (rq_plot_legend_item){st->conf[c].name, rq_plot_color(conf_style(st, c)), NULL, 0};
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
    double *xs = rq_malloc((2 * nps + 3) * sizeof *xs), *ys = rq_malloc((2 * nps + 3) * sizeof *ys);
    if (!xs || !ys) {
        rq_free(xs);
        rq_free(ys);
        rq_svg_free(&w);
        R->figs.n--;
        return RQ_ERR_NOMEM;
    }
    for (size_t k = 0; k < nov; k++) {
        size_t c = rq_overall_config(R->ov, k), cs = conf_style(st, c);
        const char *col = rq_plot_color(cs);
        size_t n = 0;
        size_t first = rq_overall_crew_count(R->ov) ? 0 : 1;
        for (size_t np = first; np <= nps; np++) {
            rq_overall_row row;
            rq_overall_get_row(R->ov, k, np, &row);
            xs[n] = rq_plot_map(&p.sx, (double)np);
            ys[n++] = rq_plot_map(&p.sy, row.pi_max);
        }
        for (size_t np = nps + 1; np-- > first;) {
            rq_overall_row row;
            rq_overall_get_row(R->ov, k, np, &row);
            xs[n] = rq_plot_map(&p.sx, (double)np);
            ys[n++] = rq_plot_map(&p.sy, row.pi_min);
        }
        rq_svg_open(&w, "polygon");
        rq_svg_attr(&w, "class", "spread");
        rq_svg_attr(&w, "data-conf", st->conf[c].name);
        rq_svg_attr_points(&w, "points", n, xs, ys);
        rq_svg_attr(&w, "fill", col);
        rq_svg_attr(&w, "fill-opacity", "0.14");
        rq_svg_close(&w);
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
            rq_plot_line(&w, &p, m, xs, ys, col, kind ? "6 3" : "", 2, kind ? "max" : "min", tt);
        }
        for (size_t np = first; np <= nps; np++) {
            rq_overall_row row;
            rq_overall_get_row(R->ov, k, np, &row);
            for (int kind = 0; kind < 2; kind++) {
                double v = kind ? row.pi_max : row.pi_min;
                char tt[200];
                rq_page_circle(&w, rq_plot_map(&p.sx, (double)np), rq_plot_map(&p.sy, v), kind ? 3.6 : 3.2,
                       kind ? "#ffffff" : col, col, 1.4);
                rq_svg_attr(&w, "class", "pi");
                rq_svg_attr(&w, "data-conf", st->conf[c].name);
                rq_svg_attr_fmt(&w, "data-np", "%zu", np);
                rq_svg_attr(&w, "data-kind", kind ? "max" : "min");
                rq_svg_attr_val(&w, "data-value", v);
                snprintf(tt, sizeof tt, "%s, n_p = %zu: PI %s = %.4g m/s\xC2\xB2 (%.0f distributions%s)",
                         st->conf[c].name, np, kind ? "max" : "min", v, row.total,
                         row.exhaustive ? "" : ", searched");
                rq_page_tooltip(&w, tt);
                rq_svg_close(&w);
            }
        }
    }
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
    return fig_done(R, f, &w, cap);
}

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
    cb->px = rq_malloc((st->nseats + 1) * sizeof *cb->px);
    cb->py = rq_malloc((st->nseats + 1) * sizeof *cb->py);
    if (!cb->px || !cb->py) return RQ_ERR_NOMEM;
    int all = 1;
    for (size_t s = 0; s < st->nseats; s++) all &= st->seat[s].has_at;
    if (!all) warn(R, "some seats have no cabin position ('at:' in the seat map): the seat maps place every seat in "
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
                const dist *d = dist_at(R, k, np, kind);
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
    fig *f = fig_new(R, "seatmap", st->conf[c].name, SEC_SEATMAP);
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
    fig_writer(R, f, &w);
    rq_plot_svg_begin(&w, W, H, f->title,
                      "Cabin seat maps of the most and least comfortable seating distributions for each number of "
                      "passengers, each occupied seat coloured by its a_v.");
    fig_title(&w, W, f->title);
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
            const dist *d = dist_at(R, k, np, kind);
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
    return fig_done(R, f, &w, cap);
}

/* ---- HTML ----------------------------------------------------------------------- */

static void h_fmt(rq_svg *w, const char *tag, const char *cls, const char *fmt, ...) __attribute__((format(printf, 4, 5)));
static void h_fmt(rq_svg *w, const char *tag, const char *cls, const char *fmt, ...)
{
    char b[1024];
    va_list ap;
    va_start(ap, fmt);
    vsnprintf(b, sizeof b, fmt, ap);
    va_end(ap);
    rq_page_text(w, tag, cls, b);
}

static void h_num(rq_svg *w, double v, int digits)
{
    char b[40];
    fmt_g(b, sizeof b, v, digits);
    rq_page_text(w, "td", "n", b);
}

static const char *const sec_id[SEC_COUNT] = {"seats", "overall", "seatmaps", "frf", "weighting"};
static const char *const sec_title[SEC_COUNT] = {"Per-seat comparison", "Overall rating", "Seat maps",
                                                 "Frequency responses", "Weighting curves"};

static const char *form_name(const rq_plant *pl)
{
    return pl->form == RQ_PLANT_SS ? "state space" : pl->form == RQ_PLANT_MCK ? "structural (M, C, K)" : "modal";
}

static void html_summary(rq_svg *w, const rep *R)
{
    const rq_rt_study *st = R->st;
    const rq_results *r = R->r;
    rq_page_text(w, "h2", NULL, "Summary");
    rq_svg_open(w, "section");
    rq_svg_attr(w, "id", "summary");
    rq_page_open(w, "table", NULL);
    rq_page_open(w, "thead", NULL);
    rq_page_open(w, "tr", NULL);
    const char *hd[] = {"configuration", "devices", "PI (m/s\xC2\xB2)", "PI / baseline", "VDV_rel min",
                        "VDV_rel max",   "seats better / worse", "smallest rcond (at Hz)"};
    for (size_t i = 0; i < sizeof hd / sizeof *hd; i++) rq_page_text(w, "th", NULL, hd[i]);
    rq_svg_close(w);
    rq_svg_close(w);
    rq_page_open(w, "tbody", NULL);
    for (size_t c = 0; c < st->nconf; c++) {
        rq_page_open(w, "tr", NULL);
        rq_page_open(w, "td", NULL);
        rq_svg_open(w, "span");
        rq_svg_attr(w, "class", "sw");
        rq_svg_attr_fmt(w, "style", "background:%s", rq_plot_color(conf_style(st, c)));
        rq_svg_close(w);
        rq_svg_text(w, st->conf[c].name);
        if (c == st->baseline) rq_svg_text(w, " (baseline)");
        rq_svg_close(w);
        char dev[512];
        size_t off = 0;
        dev[0] = '\0';
        for (size_t d = 0; d < st->conf[c].ndev && off < sizeof dev; d++)
            off += (size_t)snprintf(dev + off, sizeof dev - off, "%s%s", d ? ", " : "", st->conf[c].dev[d].name);
        rq_page_text(w, "td", NULL, st->conf[c].ndev ? dev : "none");
        h_num(w, r->pi[c], 4);
        h_num(w, r->pi[st->baseline] > 0 ? r->pi[c] / r->pi[st->baseline] : 0, 4);
        double lo = INFINITY, hi = 0;
        size_t better = 0, worse = 0;
        for (size_t s = 0; s < st->nseats; s++) {
            double v = r->conf[c].seat[s].vdv_rel;
            lo = fmin(lo, v);
            hi = fmax(hi, v);
            better += v < 1 - 1e-9;
            worse += v > 1 + 1e-9;
        }
        h_num(w, st->nseats ? lo : 0, 3);
        h_num(w, hi, 3);
        h_fmt(w, "td", "n", "%zu / %zu", better, worse);
        h_fmt(w, "td", "n", "%.3g (%.4g)", r->conf[c].rcond_min, r->conf[c].rcond_f_hz);
        rq_svg_close(w);
    }
    rq_svg_close(w);
    rq_svg_close(w);
    size_t nocc = 0;
    for (size_t s = 0; s < st->nseats; s++) nocc += r->occ[s] != 0;
    h_fmt(w, "p", "note",
          "PI (paper Eq. 16) of the occupancy of this run: %zu of %zu seats occupied. VDV_rel is the VDV over the "
          "baseline's at the same seat (Eq. 12); \"better\" is below 1.",
          nocc, st->nseats);
    rq_svg_close(w);
}

static void html_seat_table(rq_svg *w, const rep *R)
{
    const rq_rt_study *st = R->st;
    rq_page_text(w, "h3", NULL, "Ratings per seat");
    rq_page_open(w, "table", NULL);
    rq_page_open(w, "thead", NULL);
    rq_page_open(w, "tr", NULL);
    rq_page_text(w, "th", NULL, "seat");
    rq_page_text(w, "th", NULL, "role");
    for (size_t c = 0; c < st->nconf; c++) {
        rq_svg_open(w, "th");
        rq_svg_attr(w, "colspan", c == st->baseline ? "2" : "3");
        rq_svg_text(w, st->conf[c].name);
        rq_svg_close(w);
    }
    rq_svg_close(w);
    rq_page_open(w, "tr", NULL);
    rq_page_text(w, "th", NULL, "");
    rq_page_text(w, "th", NULL, "");
    for (size_t c = 0; c < st->nconf; c++) {
        rq_page_text(w, "th", NULL, "a_v (m/s\xC2\xB2)");
        if (c != st->baseline) rq_page_text(w, "th", NULL, "VDV_rel");
        rq_page_text(w, "th", NULL, "comfort (ISO 2631-1 C.2.3)");
    }
    rq_svg_close(w);
    rq_svg_close(w);
    rq_page_open(w, "tbody", NULL);
    for (size_t s = 0; s < st->nseats; s++) {
        rq_page_open(w, "tr", NULL);
        rq_page_text(w, "td", NULL, st->seat[s].name);
        rq_page_text(w, "td", NULL,
               st->seat[s].crew ? "crew" : R->r->conf[0].seat[s].occupied ? "passenger" : "passenger (empty)");
        for (size_t c = 0; c < st->nconf; c++) {
            const rq_seat_result *sr = &R->r->conf[c].seat[s];
            h_num(w, sr->a_v, 4);
            if (c != st->baseline) {
                char b[32];
                fmt_g(b, sizeof b, sr->vdv_rel, 3);
                rq_page_text(w, "td", sr->vdv_rel < 1 - 1e-9 ? "n better" : sr->vdv_rel > 1 + 1e-9 ? "n worse" : "n",
                             b);
            }
            char cf[256];
            comfort_join(sr, cf, sizeof cf);
            rq_page_text(w, "td", NULL, cf);
        }
        rq_svg_close(w);
    }
    rq_svg_close(w);
    rq_svg_close(w);
}

static void html_overall_table(rq_svg *w, const rep *R)
{
    const rq_rt_study *st = R->st;
    size_t nov = rq_overall_config_count(R->ov), nps = rq_overall_passenger_count(R->ov);
    rq_page_text(w, "h3", NULL, "PI per number of passengers");
    rq_page_open(w, "table", NULL);
    rq_page_open(w, "thead", NULL);
    rq_page_open(w, "tr", NULL);
    rq_page_text(w, "th", NULL, "n_p");
    rq_page_text(w, "th", NULL, "distributions");
    for (size_t k = 0; k < nov; k++) {
        rq_svg_open(w, "th");
        rq_svg_attr(w, "colspan", "2");
        rq_svg_text(w, st->conf[rq_overall_config(R->ov, k)].name);
        rq_svg_close(w);
    }
    rq_svg_close(w);
    rq_page_open(w, "tr", NULL);
    rq_page_text(w, "th", NULL, "");
    rq_page_text(w, "th", NULL, "");
    for (size_t k = 0; k < nov; k++) {
        rq_page_text(w, "th", NULL, "PI min (m/s\xC2\xB2)");
        rq_page_text(w, "th", NULL, "PI max (m/s\xC2\xB2)");
    }
    rq_svg_close(w);
    rq_svg_close(w);
    rq_page_open(w, "tbody", NULL);
    for (size_t np = 0; np <= nps; np++) {
        rq_page_open(w, "tr", NULL);
        h_fmt(w, "td", "n", "%zu", np);
        rq_overall_row row;
        rq_overall_get_row(R->ov, 0, np, &row);
        h_fmt(w, "td", "n", "%.0f%s", row.total, row.exhaustive ? "" : " (searched)");
        for (size_t k = 0; k < nov; k++) {
            rq_overall_get_row(R->ov, k, np, &row);
            h_num(w, row.pi_min, 4);
            h_num(w, row.pi_max, 4);
        }
        rq_svg_close(w);
    }
    rq_svg_close(w);
    rq_svg_close(w);
}

/* Every plant input some network or load touches, with who uses it. */
static void html_ports(rq_svg *w, const rep *R)
{
    const rq_rt_study *st = R->st;
    const rq_plant *pl = st->plant;
    rq_page_text(w, "h3", NULL, "Plant channels used");
    rq_page_open(w, "table", NULL);
    rq_page_open(w, "thead", NULL);
    rq_page_open(w, "tr", NULL);
    rq_page_text(w, "th", NULL, "channel");
    rq_page_text(w, "th", NULL, "used by");
    rq_svg_close(w);
    rq_svg_close(w);
    rq_page_open(w, "tbody", NULL);
    size_t nused = 0;
    for (size_t ch = 0; ch < pl->m; ch++) {
        char who[768];
        size_t off = 0;
        who[0] = '\0';
#define ADD(...)                                                                                           \
    do {                                                                                                   \
        if (off < sizeof who) off += (size_t)snprintf(who + off, sizeof who - off, __VA_ARGS__);           \
    } while (0)
        for (size_t h = 0; h < st->nh; h++)
            for (size_t i = 0; i < st->h[h].nf; i++)
                if (st->h[h].in[i] == ch) ADD("%sload %.4g Hz", off ? "; " : "", st->h[h].f_hz);
        for (size_t s = 0; s < st->nseats; s++) {
            const rq_rt_attach *a = &st->seat[s].empty.at;
            for (size_t k = 0; k < a->nports; k++)
                if (a->chan[k] == ch) ADD("%sseat %s", off ? "; " : "", st->seat[s].name);
        }
        for (size_t c = 0; c < st->nconf; c++)
            for (size_t d = 0; d < st->conf[c].ndev; d++) {
                const rq_rt_attach *a = &st->conf[c].dev[d];
                for (size_t k = 0; k < a->nports; k++)
                    if (a->chan[k] == ch)
                        ADD("%s%s/%s port %s", off ? "; " : "", st->conf[c].name, a->name,
                            rq_network_port_label(a->net, k));
            }
#undef ADD
        if (!off) continue;
        nused++;
        rq_page_open(w, "tr", NULL);
        rq_page_open(w, "td", NULL);
        rq_page_text(w, "code", NULL, pl->in_name[ch]);
        rq_svg_close(w);
        rq_page_text(w, "td", NULL, who);
        rq_svg_close(w);
    }
    rq_svg_close(w);
    rq_svg_close(w);
    (void)nused;
}

static void modes_text(const rq_network *net, char *buf, size_t n)
{
    const rq_net_mode *m = NULL;
    size_t nm = rq_network_modes(net, &m), off = 0;
    buf[0] = '\0';
    for (size_t i = 0; i < nm && i < 12 && off < n; i++)
        off += (size_t)snprintf(buf + off, n - off, "%s%.4g Hz (\xCE\xB6 %.3g)", i ? ", " : "", m[i].frequency_hz,
                                m[i].damping_ratio);
    if (nm > 12 && off < n) snprintf(buf + off, n - off, ", ... (%zu modes)", nm);
    if (!nm) snprintf(buf, n, "none (ports held)");
}

static void html_model(rq_svg *w, rep *R)
{
    const rq_rt_study *st = R->st;
    const rq_results *r = R->r;
    const rq_plant *pl = st->plant;
    rq_page_text(w, "h2", NULL, "Model summary");
    rq_svg_open(w, "section");
    rq_svg_attr(w, "id", "model");
    rq_page_open(w, "table", NULL);
    rq_page_open(w, "tbody", NULL);
    rq_page_open(w, "tr", NULL);
    rq_page_text(w, "th", NULL, "plant");
    h_fmt(w, "td", NULL, "%s: %s, %zu %s, %zu inputs, %zu outputs", pl->name, form_name(pl), pl->n,
          pl->form == RQ_PLANT_SS ? "states" : pl->form == RQ_PLANT_MCK ? "DOFs" : "modes", pl->m, pl->p);
    rq_svg_close(w);
    rq_page_open(w, "tr", NULL);
    rq_page_text(w, "th", NULL, "harmonics");
    char hb[512];
    size_t off = 0;
    hb[0] = '\0';
    for (size_t h = 0; h < st->nh && off < sizeof hb; h++) {
        off += (size_t)snprintf(hb + off, sizeof hb - off, "%s%.6g Hz:", h ? "; " : "", st->h[h].f_hz);
        for (size_t i = 0; i < st->h[h].nf && off < sizeof hb; i++)
            off += (size_t)snprintf(hb + off, sizeof hb - off, " %s %.4g N at %.3g\xC2\xB0", pl->in_name[st->h[h].in[i]],
                                    cabs(st->h[h].amp[i]), carg(st->h[h].amp[i]) * 180 / M_PI);
    }
    rq_page_text(w, "td", NULL, hb);
    rq_svg_close(w);
    rq_page_open(w, "tr", NULL);
    rq_page_text(w, "th", NULL, "seats");
    size_t ncrew = 0;
    for (size_t s = 0; s < st->nseats; s++) ncrew += st->seat[s].crew != 0;
    h_fmt(w, "td", NULL, "%zu (%zu crew, %zu passenger seats)", st->nseats, ncrew, st->nseats - ncrew);
    rq_svg_close(w);
    rq_page_open(w, "tr", NULL);
    rq_page_text(w, "th", NULL, "rating");
    h_fmt(w, "td", NULL, "ISO 2631-1 %s, %s, at the %s; exposure %.6g s; %s solution", rq_iso_purpose_name(st->rating.purpose),
          rq_iso_posture_name(st->rating.posture), rq_iso_location_name(st->rating.location), st->rating.exposure_s,
          r->monolithic ? "monolithic" : "interface");
    rq_svg_close(w);
    rq_svg_close(w);
    rq_svg_close(w);
    html_ports(w, R);

    rq_page_text(w, "h3", NULL, "Devices and their tuning frequencies");
    rq_page_open(w, "table", NULL);
    rq_page_open(w, "thead", NULL);
    rq_page_open(w, "tr", NULL);
    const char *hd[] = {"configuration", "device", "network", "ports", "modes with the ports held (tuning)"};
    for (size_t i = 0; i < 5; i++) rq_page_text(w, "th", NULL, hd[i]);
    rq_svg_close(w);
    rq_svg_close(w);
    rq_page_open(w, "tbody", NULL);
    size_t ndev = 0;
    for (size_t c = 0; c < st->nconf; c++)
        for (size_t d = 0; d < st->conf[c].ndev; d++) {
            const rq_rt_attach *a = &st->conf[c].dev[d];
            char ports[512], modes[768];
            off = 0;
            ports[0] = '\0';
            for (size_t k = 0; k < a->nports && off < sizeof ports; k++)
                off += (size_t)snprintf(ports + off, sizeof ports - off, "%s%s \xE2\x86\x92 %s", k ? ", " : "",
                                        rq_network_port_label(a->net, k), pl->in_name[a->chan[k]]);
            modes_text(a->net, modes, sizeof modes);
            rq_page_open(w, "tr", NULL);
            rq_page_text(w, "td", NULL, st->conf[c].name);
            rq_page_text(w, "td", NULL, a->name);
            rq_page_text(w, "td", NULL, rq_network_name(a->net));
            rq_page_text(w, "td", NULL, ports);
            rq_page_text(w, "td", NULL, modes);
            rq_svg_close(w);
            ndev++;
        }
    if (!ndev) {
        rq_page_open(w, "tr", NULL);
        rq_svg_open(w, "td");
        rq_svg_attr(w, "colspan", "5");
        rq_svg_text(w, "no devices in any configuration");
        rq_svg_close(w);
        rq_svg_close(w);
    }
    rq_svg_close(w);
    rq_svg_close(w);

    rq_page_text(w, "h3", NULL, "Seat networks");
    rq_page_open(w, "table", NULL);
    rq_page_open(w, "thead", NULL);
    rq_page_open(w, "tr", NULL);
    rq_page_text(w, "th", NULL, "network");
    rq_page_text(w, "th", NULL, "state");
    rq_page_text(w, "th", NULL, "seats");
    rq_page_text(w, "th", NULL, "modes with the floor held");
    rq_svg_close(w);
    rq_svg_close(w);
    rq_page_open(w, "tbody", NULL);
    for (size_t s = 0; s < st->nseats; s++)
        for (int occ = 0; occ < 2; occ++) {
            const rq_network *net = occ ? st->seat[s].occupied.at.net : st->seat[s].empty.at.net;
            if (!net) continue;
            /* one row per distinct network name and state */
            int seen = 0;
            for (size_t t = 0; t < s && !seen; t++) {
                const rq_network *o = occ ? st->seat[t].occupied.at.net : st->seat[t].empty.at.net;
                seen = o && !strcmp(rq_network_name(o), rq_network_name(net));
            }
            if (seen) continue;
            char seats[512], modes[768];
            off = 0;
            seats[0] = '\0';
            for (size_t t = s; t < st->nseats && off < sizeof seats; t++) {
                const rq_network *o = occ ? st->seat[t].occupied.at.net : st->seat[t].empty.at.net;
                if (o && !strcmp(rq_network_name(o), rq_network_name(net)))
                    off += (size_t)snprintf(seats + off, sizeof seats - off, "%s%s", off ? ", " : "", st->seat[t].name);
            }
            modes_text(net, modes, sizeof modes);
            rq_page_open(w, "tr", NULL);
            rq_page_text(w, "td", NULL, rq_network_name(net));
            rq_page_text(w, "td", NULL, occ ? "occupied" : "empty");
            rq_page_text(w, "td", NULL, seats);
            rq_page_text(w, "td", NULL, modes);
            rq_svg_close(w);
        }
    rq_svg_close(w);
    rq_svg_close(w);

    rq_page_text(w, "h3", NULL, "Plant modes near the evaluation frequencies");
    /* every mode within a factor 1.25 of a harmonic; those within 5 % (the
     * run's pole report, results.json) are flagged */
    size_t nnear = 0;
    for (size_t k = 0; k < R->nmodes; k++) {
        size_t hn = 0;
        double dd = INFINITY;
        for (size_t h = 0; h < st->nh; h++) {
            double d = fabs(R->mode_f[k] - st->h[h].f_hz) / st->h[h].f_hz;
            if (d < dd) dd = d, hn = h;
        }
        if (!(R->mode_f[k] <= 1.25 * st->h[hn].f_hz && R->mode_f[k] >= st->h[hn].f_hz / 1.25)) continue;
        if (!nnear++) {
            rq_page_open(w, "table", NULL);
            rq_page_open(w, "thead", NULL);
            rq_page_open(w, "tr", NULL);
            const char *ph[] = {"frequency (Hz)", "damping ratio", "nearest harmonic (Hz)", "distance", "within 5 %"};
            for (size_t i = 0; i < 5; i++) rq_page_text(w, "th", NULL, ph[i]);
            rq_svg_close(w);
            rq_svg_close(w);
            rq_page_open(w, "tbody", NULL);
        }
        rq_page_open(w, "tr", NULL);
        h_num(w, R->mode_f[k], 5);
        h_num(w, R->mode_z[k], 3);
        h_num(w, st->h[hn].f_hz, 6);
        h_fmt(w, "td", "n", "%+.1f %%", 100 * (R->mode_f[k] - st->h[hn].f_hz) / st->h[hn].f_hz);
        rq_page_text(w, "td", dd <= 0.05 ? "worse" : NULL, dd <= 0.05 ? "yes" : "");
        rq_svg_close(w);
    }
    if (nnear) {
        rq_svg_close(w);
        rq_svg_close(w);
    } else {
        rq_page_text(w, "p", "note", "No mode of the plant within a factor 1.25 of a harmonic.");
    }
    size_t n5 = 0;
    for (size_t k = 0; k < r->npoles; k++) n5 += (r->poles[k].flags & RQ_POLE_NEAR) != 0;
    h_fmt(w, "p", "note",
          "%zu of the plant's %zu modes (%.4g to %.4g Hz) shown; %zu within 5 %% of a harmonic (the run's pole "
          "report, results.json).",
          nnear, R->nmodes, R->nmodes ? R->mode_f[0] : 0.0, R->nmodes ? R->mode_f[R->nmodes - 1] : 0.0, n5);
    h_fmt(w, "p", "note",
          "The plant has %zu unstable and %zu marginally stable poles (rigid-body and flight-mechanics modes are "
          "expected on a free airframe: reported, not refused).",
          r->nunstable, r->nmarginal);

    rq_page_text(w, "h3", NULL, "Warnings");
    if (R->nwarn) {
        rq_page_open(w, "ul", "warn");
        for (size_t i = 0; i < R->nwarn; i++) rq_page_text(w, "li", NULL, R->warn[i]);
        if (R->nwarn_lost) h_fmt(w, "li", NULL, "... and %zu more", R->nwarn_lost);
        rq_svg_close(w);
    } else {
        rq_page_text(w, "p", "note", "None.");
    }
    rq_svg_close(w);
}

static void gather_warnings(rep *R)
{
    const rq_rt_study *st = R->st;
    const rq_results *r = R->r;
    if (r->nunstable)
        warn(R, "the plant has %zu unstable poles: a steady harmonic response may not exist in flight", r->nunstable);
    for (size_t k = 0; k < r->npoles; k++) {
        const rq_frf_pole_note *pn = &r->poles[k];
        if (pn->flags & RQ_POLE_NEAR)
            warn(R, "plant mode at %.4f Hz (damping %.3g) is %.1f %% from the %.4g Hz harmonic: the ratings are "
                    "sensitive to its frequency",
                 pn->freq_hz, pn->zeta, 100 * pn->dist, st->h[pn->near].f_hz);
    }
    for (size_t c = 0; c < st->nconf; c++)
        if (r->conf[c].rcond_min < 1e-10)
            warn(R, "configuration %s: the coupled system is ill-conditioned at %.4g Hz (rcond %.2g)",
                 st->conf[c].name, r->conf[c].rcond_f_hz, r->conf[c].rcond_min);
    if (R->ov) {
        if (rq_overall_interrupted(R->ov)) warn(R, "the overall rating was interrupted: its figures are partial");
        if (!rq_overall_exhaustive(R->ov))
            warn(R, "the overall rating searched the seating distributions (too many to enumerate): PI min and max "
                    "are the best found, not proven extremes");
    }
}

static rq_status build_html(rep *R, char **out)
{
    const rq_rt_study *st = R->st;
    const rq_results *r = R->r;
    rq_svg w;
    char title[1024];
    snprintf(title, sizeof title, "rideq report: %s", st->name);
    rq_page_begin(&w, title);
    h_fmt(&w, "h1", NULL, "Ride quality: %s", st->name);
    char hz[256];
    size_t off = 0;
    hz[0] = '\0';
    for (size_t h = 0; h < st->nh && off < sizeof hz; h++)
        off += (size_t)snprintf(hz + off, sizeof hz - off, "%s%.6g", h ? ", " : "", st->h[h].f_hz);
    h_fmt(&w, "p", "meta", "plant %s \xC2\xB7 %zu seats \xC2\xB7 %zu configurations, compared with '%s' \xC2\xB7 harmonics %s Hz",
          st->plant->name, st->nseats, st->nconf, st->conf[st->baseline].name, hz);
    h_fmt(&w, "p", "meta", "ISO 2631-1 %s rating, %s at the %s, exposure %.6g s \xC2\xB7 %s solution \xC2\xB7 rideq %s",
          rq_iso_purpose_name(st->rating.purpose), rq_iso_posture_name(st->rating.posture),
          rq_iso_location_name(st->rating.location), st->rating.exposure_s, r->monolithic ? "monolithic" : "interface",
          rq_version());
    if (r->noverrides) { /* rideq run --set: the model is not the files alone */
        char ov[900];
        size_t n = 0;
        ov[0] = '\0';
        for (size_t k = 0; k < r->noverrides && n < sizeof ov; k++)
            n += (size_t)snprintf(ov + n, sizeof ov - n, "%s%s = %.17g", k ? ", " : "", r->override_path[k],
                                  r->override_value[k]);
        h_fmt(&w, "p", "meta", "parameters overridden for this run: %s", ov);
    }
    rq_svg_open(&w, "nav");
    rq_page_open(&w, "ol", NULL);
    const char *ids[] = {"summary", "seats", "overall", "seatmaps", "frf", "weighting", "model"};
    const char *names[] = {"Summary", "Per-seat comparison (Fig. 6)", "Overall rating (Fig. 7)", "Seat maps (Fig. 8)",
                           "Frequency responses", "Weighting curves (Fig. 1)", "Model summary and warnings"};
    for (size_t i = 0; i < 7; i++) {
        rq_page_open(&w, "li", NULL);
        rq_svg_open(&w, "a");
        rq_svg_attr_fmt(&w, "href", "#%s", ids[i]);
        rq_svg_text(&w, names[i]);
        rq_svg_close(&w);
        rq_svg_close(&w);
    }
    rq_svg_close(&w);
    rq_svg_close(&w);
    html_summary(&w, R);
    for (int sec = 0; sec < SEC_COUNT; sec++) {
        rq_page_text(&w, "h2", NULL, sec_title[sec]);
        rq_svg_open(&w, "section");
        rq_svg_attr(&w, "id", sec_id[sec]);
        rq_page_figures(&w, &R->figs, sec);
        if (sec == SEC_SEATS) html_seat_table(&w, R);
        if ((sec == SEC_OVERALL || sec == SEC_SEATMAP) && !R->ov)
            rq_page_text(&w, "p", "note",
                   "The overall rating over the seating distributions (paper \xC2\xA7" "4.2) is not part of this run, "
                   "so there is no figure here.");
        if (sec == SEC_OVERALL && R->ov) html_overall_table(&w, R);
        if (sec == SEC_SEATMAP && R->ov && R->nps < 2)
            rq_page_text(&w, "p", "note",
                         "Fewer than two passenger seats: every passenger count has one distribution.");
        if (sec == SEC_FRF && !R->has_frf)
            rq_page_text(&w, "p", "note", "The frequency responses could not be computed; see the warnings.");
        rq_svg_close(&w);
    }
    html_model(&w, R);
    rq_page_end(&w);
    unsigned e = rq_svg_finish(&w);
    if (e) {
        rq_svg_free(&w);
        if (e & RQ_SVG_ERR_NOMEM) {
            set_err(R, "out of memory");
            return RQ_ERR_NOMEM;
        }
        set_err(R, "report.html: %s", e & RQ_SVG_ERR_NONFINITE ? "a value is not finite" : "bad nesting");
        return RQ_ERR_NUMERIC;
    }
    *out = rq_svg_take(&w, NULL);
    return *out ? RQ_OK : RQ_ERR_NOMEM;
}

rq_status rq_report_write(const rq_results *r, const rq_report_options *o, const char *dir, char *err, size_t errlen)
{
    rep R;
    memset(&R, 0, sizeof R);
    R.figs.id_prefix = 'f';
    R.r = r;
    R.st = r->st;
    if (o) R.o = *o;
    else rq_report_options_init(&R.o);
    /* the overall rating given here, else the one attached to the results */
    R.ov = R.o.overall ? R.o.overall : r->overall;
    R.err = err;
    R.errlen = errlen;
    if (errlen) err[0] = '\0';
    const rq_rt_study *st = R.st;
    rq_status rc = RQ_OK;
    double *buf = NULL;
    char *html = NULL;

    gather_warnings(&R);
    if ((rc = plant_modes(&R)) != RQ_OK) goto nomem;
    /* Hundreds of small solves on threads of our own: with a threaded BLAS
     * they were ten times slower on two cores (rq_blas_set_threads). */
    char ferr[256];
    rc = rq_report_frf_compute(r, R.o.frf_points ? R.o.frf_points : DEFAULT_POINTS, R.o.frf_from_hz, R.o.frf_to_hz,
                               R.o.nthreads, &R.frf, ferr, sizeof ferr);
    R.has_frf = rc == RQ_OK;
    rq_status rd = RQ_OK;
    if (rc != RQ_ERR_NOMEM && R.ov) rd = compute_dists(&R);
    if (rc == RQ_ERR_NOMEM || rd == RQ_ERR_NOMEM) goto nomem;
    if (!R.has_frf) warn(&R, "frequency responses not drawn: %s", ferr);
    if ((rc = rd) != RQ_OK) goto fail;

    if ((rc = fig_vdv_rel(&R)) != RQ_OK) goto fail;
    for (size_t c = 0; c < st->nconf; c++)
        if (c != st->baseline && (rc = fig_comfort(&R, c)) != RQ_OK) goto fail;
    if (R.ov) {
        if ((rc = fig_overall(&R)) != RQ_OK) goto fail;
        if (R.nps >= 2 && R.nov) {
            cabin cb;
            rc = cabin_init(&R, &cb);
            for (size_t k = 0; rc == RQ_OK && k < R.nov; k++) rc = fig_seatmap(&R, &cb, k);
            cabin_free(&cb);
            if (rc != RQ_OK) goto fail;
        }
    }
    if (R.has_frf) {
        buf = rq_malloc((R.frf.nf + 1) * sizeof *buf);
        if (!buf) goto nomem;
        for (size_t s = 0; s < st->nseats; s++)
            if ((rc = fig_frf(&R, s, buf)) != RQ_OK) goto fail;
    }
    if ((rc = fig_weighting(&R)) != RQ_OK) goto fail;
    if ((rc = build_html(&R, &html)) != RQ_OK) goto fail;

    if ((rc = rq_figs_write(&R.figs, dir, html, err, errlen)) != RQ_OK) goto fail;
    goto done;
nomem:
    rc = RQ_ERR_NOMEM;
    set_err(&R, "out of memory");
fail:
    if (rc == RQ_ERR_NOMEM && errlen && !err[0]) snprintf(err, errlen, "out of memory");
done:
    rq_free(html);
    rq_free(buf);
    rq_figs_free(&R.figs);
    rq_report_frf_free(&R.frf);
    dists_free(&R);
    rq_free(R.mode_f);
    rq_free(R.mode_z);
    return rc;
}
