/*
 * iso_metrics.c — ISO 2631-1 metrics of sampled signals, streaming.
 *
 * The rater weights each channel with its digital filter (iso_filter.c) and
 * keeps, per channel, the sums that the metrics of clause 6 and clause 9
 * need, with integrals taken as sums times the sampling interval:
 *
 *   a_w  = [ (1/N) sum a^2 ]^(1/2)                     6.1 Eq. 1
 *   running r.m.s., linear: [ (1/L) sum of the last L = round(tau fs) a^2 ]^(1/2)
 *   running r.m.s., exponential: e_n = alpha e_(n-1) + (1 - alpha) a_n^2,
 *        alpha = exp(-1/(fs tau)), the discrete form of 6.3.1 Eq. 3
 *   MTVV = max over time of the running r.m.s.          6.3.1 Eq. 4
 *   VDV  = [ (1/fs) sum a^4 ]^(1/4)                     6.3.2 Eq. 5
 *   MSDV = [ (1/fs) sum a^2 ]^(1/2)                     9.2, Annex D
 *   peak = max |a|, crest factor = peak / a_w           6.2.1
 *
 * Before the start the signal is taken as zero, so the linear running value
 * over a partial window is never larger than the first full one and MTVV is
 * the largest full-window value whenever T >= tau.  Memory per channel is
 * one window of squares (tau fs doubles), independent of the signal length;
 * the window sum is recomputed exactly at each wrap so rounding cannot
 * drift.  Sums are accumulated per block of samples before being added to
 * the totals, which keeps their rounding error near sqrt(N) eps.
 */
#include <limits.h>
#include <math.h>
#include <string.h>

#include "iso_internal.h"
#include "mem.h"

#define BLOCK 1024

int rq_iso_runrms_init(rq_iso_runrms *r, double fs_hz, double tau_s)
{
    memset(r, 0, sizeof *r);
    double l = floor(tau_s * fs_hz + 0.5);
    r->len = l < 1 ? 1 : (size_t)l;
    r->ring = rq_calloc(r->len, sizeof *r->ring);
    if (!r->ring) return -1;
    r->alpha = exp(-1.0 / (fs_hz * tau_s));
    return 0;
}

void rq_iso_runrms_free(rq_iso_runrms *r)
{
    rq_free(r->ring);
    r->ring = NULL;
}

static inline double runrms_push(rq_iso_runrms *r, double x2, double *exp_ms)
{
    r->e = r->alpha * r->e + (1.0 - r->alpha) * x2;
    *exp_ms = r->e;
    r->sum += x2 - r->ring[r->pos];
    r->ring[r->pos] = x2;
    if (++r->pos == r->len) {
        r->pos = 0;
        double s = 0.0;
        for (size_t i = 0; i < r->len; i++) s += r->ring[i];
        r->sum = s;
    }
    double ms = r->sum / (double)r->len;
    return ms > 0.0 ? ms : 0.0;
}

double rq_iso_runrms_push(rq_iso_runrms *r, double x2, double *exp_ms) { return runrms_push(r, x2, exp_ms); }

rq_status rq_iso_running_rms(const double *x, size_t n, double fs_hz, double tau_s, int exponential,
                             double *out)
{
    /* the window is a ring of tau fs samples: bounded as in the rater */
    if (!isfinite(fs_hz) || !(fs_hz > 0) || !isfinite(tau_s) || !(tau_s > 0) || tau_s * fs_hz > 1e8)
        return RQ_ERR_INPUT;
    rq_iso_runrms r;
    if (rq_iso_runrms_init(&r, fs_hz, tau_s)) return RQ_ERR_NOMEM;
    for (size_t i = 0; i < n; i++) {
        double e, l = runrms_push(&r, x[i] * x[i], &e);
        out[i] = sqrt(exponential ? e : l);
    }
    rq_iso_runrms_free(&r);
    return RQ_OK;
}

/* ---- the rater ---------------------------------------------------------- */

typedef struct chan {
    rq_weighting w;
    rq_iso_filter *f;
    rq_iso_runrms rr;
    unsigned long long n; /* samples counted */
    double s2, s4;        /* sums of a^2, a^4 */
    double peak;
    unsigned long long peak_i, lin_i;
    double max_lin;       /* largest window sum of a^2 */
    double max_exp;
} chan;

struct rq_iso_rater {
    size_t nch;
    double fs;
    rq_iso_rater_opts o;
    unsigned long long frames, settle;
    chan *ch;
    double *buf; /* BLOCK samples of one channel */
};

void rq_iso_rater_opts_default(rq_iso_rater_opts *o)
{
    o->tau_s = 1.0;
    o->settle_s = 0.0;
    o->steady_start = 1;
}

void rq_iso_rater_free(rq_iso_rater *r)
{
    if (!r) return;
    if (r->ch)
        for (size_t c = 0; c < r->nch; c++) {
            rq_iso_filter_free(r->ch[c].f);
            rq_iso_runrms_free(&r->ch[c].rr);
        }
    rq_free(r->ch);
    rq_free(r->buf);
    rq_free(r);
}

rq_status rq_iso_rater_new(size_t nch, const rq_weighting *w, double fs_hz,
                           const rq_iso_rater_opts *opts, rq_iso_rater **out)
{
    *out = NULL;
    rq_iso_rater_opts o;
    if (opts) o = *opts;
    else rq_iso_rater_opts_default(&o);
    if (nch == 0 || nch > 1024 || !isfinite(fs_hz) || !(fs_hz > 0) || !isfinite(o.tau_s) ||
        !(o.tau_s > 0) || o.tau_s * fs_hz > 1e8 || !isfinite(o.settle_s) || !(o.settle_s >= 0))
        return RQ_ERR_INPUT;
    for (size_t c = 0; c < nch; c++)
        if (!rq_iso_weighting_name(w[c])) return RQ_ERR_INPUT;
    rq_status st = RQ_ERR_NOMEM;
    rq_iso_rater *r = rq_calloc(1, sizeof *r);
    if (!r) return RQ_ERR_NOMEM;
    r->nch = nch;
    r->fs = fs_hz;
    r->o = o;
    double settle = floor(o.settle_s * fs_hz + 0.5); /* samples; any number is allowed */
    r->settle = settle < 1.8e19 ? (unsigned long long)settle : ULLONG_MAX;
    r->ch = rq_calloc(nch, sizeof *r->ch);
    r->buf = rq_malloc(BLOCK * sizeof *r->buf);
    if (!r->ch || !r->buf) goto fail;
    for (size_t c = 0; c < nch; c++) {
        chan *ch = &r->ch[c];
        ch->w = w[c];
        if (w[c] != RQ_W_NONE) {
            st = rq_iso_filter_new(w[c], 0, fs_hz, &ch->f);
            if (st != RQ_OK) goto fail;
        }
        if (rq_iso_runrms_init(&ch->rr, fs_hz, o.tau_s)) {
            st = RQ_ERR_NOMEM;
            goto fail;
        }
    }
    *out = r;
    return RQ_OK;
fail:
    rq_iso_rater_free(r);
    return st;
}

const rq_iso_filter *rq_iso_rater_filter(const rq_iso_rater *r, size_t ch)
{
    return ch < r->nch ? r->ch[ch].f : NULL;
}

/* Metrics of one channel over buf[0..m), whose first sample is frame i0. */
static void account(rq_iso_rater *r, chan *ch, const double *buf, size_t m, unsigned long long i0)
{
    size_t j0 = 0;
    if (i0 < r->settle) {
        unsigned long long skip = r->settle - i0;
        if (skip >= m) return;
        j0 = (size_t)skip;
    }
    /* the running-r.m.s. recurrences of runrms_push, on locals, with the
     * window's maximum kept as a sum (divided once in the metrics) */
    rq_iso_runrms *rr = &ch->rr;
    double s2 = 0.0, s4 = 0.0, peak = ch->peak, max_sum = ch->max_lin, max_exp = ch->max_exp;
    double sum = rr->sum, e = rr->e, al = rr->alpha, bl = 1.0 - rr->alpha, *ring = rr->ring;
    size_t pos = rr->pos, len = rr->len;
    size_t peak_j = (size_t)-1, lin_j = (size_t)-1;
    for (size_t j = j0; j < m; j++) {
        double x = buf[j], x2 = x * x;
        s2 += x2;
        s4 += x2 * x2;
        if (fabs(x) > peak) {
            peak = fabs(x);
            peak_j = j;
        }
        e = al * e + bl * x2;
        if (e > max_exp) max_exp = e;
        sum += x2 - ring[pos];
        ring[pos] = x2;
        if (++pos == len) {
            pos = 0;
            double t = 0.0;
            for (size_t i = 0; i < len; i++) t += ring[i];
            sum = t;
        }
        if (sum > max_sum) {
            max_sum = sum;
            lin_j = j;
        }
    }
    rr->sum = sum;
    rr->e = e;
    rr->pos = pos;
    double max_lin = max_sum;
    ch->s2 += s2;
    ch->s4 += s4;
    ch->n += m - j0;
    ch->peak = peak;
    ch->max_lin = max_lin;
    ch->max_exp = max_exp;
    if (peak_j != (size_t)-1) ch->peak_i = i0 + peak_j - r->settle;
    if (lin_j != (size_t)-1) ch->lin_i = i0 + lin_j - r->settle;
}

void rq_iso_rater_push(rq_iso_rater *r, const double *frames, size_t nframes)
{
    size_t nch = r->nch;
    for (size_t b = 0; b < nframes; b += BLOCK) {
        size_t m = nframes - b < BLOCK ? nframes - b : BLOCK;
        const double *in = frames + b * nch;
        for (size_t c = 0; c < nch; c++) {
            chan *ch = &r->ch[c];
            for (size_t j = 0; j < m; j++) r->buf[j] = in[j * nch + c];
            if (ch->f) {
                if (r->frames == 0 && b == 0 && r->o.steady_start) rq_iso_filter_reset(ch->f, r->buf[0]);
                rq_iso_filter_run(ch->f, r->buf, r->buf, m);
            }
            account(r, ch, r->buf, m, r->frames + b);
        }
    }
    r->frames += nframes;
}

void rq_iso_rater_metrics(const rq_iso_rater *r, size_t c, rq_iso_metrics *m)
{
    memset(m, 0, sizeof *m);
    if (c >= r->nch || r->ch[c].n == 0) return;
    const chan *ch = &r->ch[c];
    double fs = r->fs;
    m->samples = ch->n;
    m->duration_s = (double)ch->n / fs;
    m->a_w = sqrt(ch->s2 / (double)ch->n);
    m->mtvv = ch->max_lin > 0 ? sqrt(ch->max_lin / (double)ch->rr.len) : 0.0;
    m->mtvv_exponential = sqrt(ch->max_exp);
    m->mtvv_time_s = (double)ch->lin_i / fs;
    m->vdv = pow(ch->s4 / fs, 0.25);
    m->msdv = sqrt(ch->s2 / fs);
    m->peak = ch->peak;
    m->peak_time_s = (double)ch->peak_i / fs;
    if (m->a_w > 0) {
        m->crest_factor = m->peak / m->a_w;
        m->mtvv_ratio = m->mtvv / m->a_w;
        m->vdv_ratio = m->vdv / (m->a_w * pow(m->duration_s, 0.25));
        m->mtvv_trigger = m->mtvv_ratio > RQ_ISO_MTVV_RATIO_LIMIT;
        m->vdv_trigger = m->vdv_ratio > RQ_ISO_VDV_RATIO_LIMIT;
    }
}
