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
 *
 * This file is the entry point, the warnings, the plant's modes and the
 * figure bookkeeping; the figure families and the page are the files named
 * in report_internal.h.
 */
#include "report.h"

#include <math.h>
#include <stdarg.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "la_hess.h"
#include "mem.h"
#include "plant.h"
#include "plot.h"
#include "report_internal.h"

void rq_report_options_init(rq_report_options *o) { memset(o, 0, sizeof *o); }

void rq_rep_warn(rep *R, const char *fmt, ...)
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

void rq_rep_err(rep *R, const char *fmt, ...)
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

size_t rq_rep_conf_style(const rq_rt_study *st, size_t c)
{
    return c == st->baseline ? 0 : c < st->baseline ? c + 1 : c;
}

void rq_rep_fmt_g(char *b, size_t n, double v, int digits)
{
    snprintf(b, n, "%.*g", digits, v == 0 ? 0.0 : v);
}

void rq_rep_comfort_join(const rq_seat_result *sr, char *buf, size_t n)
{
    size_t off = 0;
    buf[0] = '\0';
    for (int i = 0; i < sr->ncomfort && off < n; i++)
        off += (size_t)snprintf(buf + off, n - off, "%s%s", i ? " / " : "", sr->comfort[i]);
}

static int cmp_mode(const void *a, const void *b)
{
    const double *x = a, *y = b;
    return (x[0] > y[0]) - (x[0] < y[0]);
}

static rq_status plant_modes(rep *R)
{
    const rq_plant *pl = R->st->plant;
    size_t n = pl->form == RQ_PLANT_SS ? pl->n : 2 * pl->n;
    rq_cplx *p = rq_malloc_array(n + 1, sizeof *p);
    double *fz = rq_malloc_array(2 * n + 2, sizeof *fz);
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
    if (rc != RQ_OK) rq_rep_warn(R, "the plant's poles could not be computed: no mode list");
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
    R->mode_f = rq_malloc_array(m + 1, sizeof *R->mode_f);
    R->mode_z = rq_malloc_array(m + 1, sizeof *R->mode_z);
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

fig *rq_rep_fig_new(rep *R, const char *stem, const char *part, int section)
{
    fig *f = rq_figs_new(&R->figs, stem, part);
    if (f) f->section = section;
    return f;
}

/* Finish the figure's writer and keep the document; on an error the figure
 * is dropped and the status says why. */
rq_status rq_rep_fig_done(rep *R, fig *f, rq_svg *w, const char *caption)
{
    return rq_figs_done(&R->figs, f, w, caption, R->err, R->errlen);
}

void rq_rep_fig_begin(const rep *R, const fig *f, rq_svg *w, double width, double height, const char *desc)
{
    rq_figs_writer(&R->figs, f, w);
    rq_plot_svg_begin(w, width, height, f->title, desc);
    rq_svg_label(w, width / 2, 22, "middle", 15, INK, 0, "bold", f->title);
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

    rq_rep_gather_warnings(&R);
    if ((rc = plant_modes(&R)) != RQ_OK) goto nomem;
    /* Hundreds of small solves on threads of our own: with a threaded BLAS
     * they were ten times slower on two cores (rq_blas_set_threads). */
    char ferr[256];
    /* a sparse plant costs one sparse factorisation per point: fewer points */
    size_t frf_default = r->st->plant->form == RQ_PLANT_SPARSE ? SPARSE_POINTS : DEFAULT_POINTS;
    rc = rq_report_frf_compute(r, R.o.frf_points ? R.o.frf_points : frf_default, R.o.frf_from_hz, R.o.frf_to_hz,
                               R.o.nthreads, &R.frf, ferr, sizeof ferr);
    R.has_frf = rc == RQ_OK;
    rq_status rd = RQ_OK;
    if (rc != RQ_ERR_NOMEM && R.ov) rd = rq_rep_dists_compute(&R);
    if (rc == RQ_ERR_NOMEM || rd == RQ_ERR_NOMEM) goto nomem;
    if (!R.has_frf) rq_rep_warn(&R, "frequency responses not drawn: %s", ferr);
    if ((rc = rd) != RQ_OK) goto fail;

    if ((rc = rq_rep_fig_vdv_rel(&R)) != RQ_OK) goto fail;
    for (size_t c = 0; c < st->nconf; c++)
        if (c != st->baseline && (rc = rq_rep_fig_comfort(&R, c)) != RQ_OK) goto fail;
    if ((rc = rq_rep_fig_transmissibility(&R)) != RQ_OK) goto fail;
    if ((rc = rq_rep_fig_levels(&R)) != RQ_OK) goto fail;
    if ((rc = rq_rep_fig_band(&R)) != RQ_OK) goto fail;
    if (R.ov) {
        if ((rc = rq_rep_fig_overall(&R)) != RQ_OK) goto fail;
        if (R.nps >= 2 && R.nov && (rc = rq_rep_seatmaps(&R)) != RQ_OK) goto fail;
    }
    if (R.has_frf) {
        buf = rq_malloc_array(R.frf.nf + 1, sizeof *buf);
        if (!buf) goto nomem;
        for (size_t s = 0; s < st->nseats; s++)
            if ((rc = rq_rep_fig_frf(&R, s, buf)) != RQ_OK) goto fail;
    }
    if ((rc = rq_rep_fig_weighting(&R)) != RQ_OK) goto fail;
    if ((rc = rq_rep_build_html(&R, &html)) != RQ_OK) goto fail;

    if ((rc = rq_figs_write(&R.figs, dir, html, err, errlen)) != RQ_OK) goto fail;
    goto done;
nomem:
    rc = RQ_ERR_NOMEM;
    rq_rep_err(&R, "out of memory");
fail:
    if (rc == RQ_ERR_NOMEM && errlen && !err[0]) snprintf(err, errlen, "out of memory");
done:
    rq_free(html);
    rq_free(buf);
    rq_figs_free(&R.figs);
    rq_report_frf_free(&R.frf);
    rq_rep_dists_free(&R);
    rq_free(R.mode_f);
    rq_free(R.mode_z);
    return rc;
}

