/*
 * iso_harmonic.c — ISO 2631-1 metrics of a steady periodic response given
 * as complex amplitudes per axis at a few frequencies (the N_b/rev
 * harmonics the study runtime computes).
 *
 * Method (paper Eq. 7-11 generalised to several harmonics):
 *  - weighted amplitudes B = W(f) A with the exact analogue weighting;
 *  - a_w^2 = (1/2) sum |B_n|^2 exactly;
 *  - the frequencies are written as n_i f0 with integers n_i <= 4096
 *    (continued fractions, relative tolerance 1e-9) and the signal is
 *    synthesised over the common period P = 1/f0 on M = 2^m >= 16 N samples
 *    (N = max n_i) by an inverse FFT.  The rectangle rule over a period is
 *    exact for a trigonometric polynomial of degree < M, and a^4 (and
 *    |k a|^4) has degree 4N < M, so <a^4> and VDV = (T <a^4>)^(1/4) are
 *    exact up to rounding — for one tone this is 0.7825 A T^(1/4);
 *  - the peak: by Bernstein's inequality a trigonometric polynomial of
 *    degree N sampled 16 N times per period is within (1/8)(2 pi/16)^2 =
 *    1.9 % of its maximum at the nearest sample, so every sampled local
 *    maximum within 2.5 % of the largest (10 % of the ripple about the
 *    mean for the degree-2N squared magnitude and running mean squares) is
 *    refined by golden-section search on the exact sum;
 *  - MTVV in the steady state: the linear and exponential running mean
 *    squares are linear time-invariant operators on a^2 with frequency
 *    responses G_lin(W) = exp(-j W tau/2) sin(W tau/2)/(W tau/2) and
 *    G_exp(W) = 1/(1 + j W tau), applied to the Fourier coefficients of a^2
 *    (degree 2N, from a forward FFT), then maximised the same way.
 * Frequencies that admit no such period: the signal is synthesised over the
 * exposure (at most 2^24 samples at 16 per period of the highest frequency,
 * after a 10 tau warm-up) and the sums are taken there; commensurate = 0.
 * RQ_ERR_INPUT when the warm-up alone exceeds the budget of 2^27 phasor
 * updates (incommensurate harmonics above about 100 kHz).
 */
#include <math.h>
#include <stdlib.h>
#include <string.h>

#include "iso_internal.h"
#include "mem.h"

#define PI 3.14159265358979323846
#define MAX_ORDER 4096ul
#define COMM_TOL 1e-9
#define WINDOW_MAX_SAMPLES (1ul << 24)
#define GOLDEN_ITERS 80

typedef struct hwork {
    size_t naxes, nf;     /* axes, merged frequencies */
    double *f;            /* merged frequencies, ascending */
    double *bre, *bim;    /* weighted amplitudes, nf per axis */
    double k[RQ_ISO_MAX_AXES];
    unsigned long *n;     /* harmonic numbers (commensurate) */
    size_t M;             /* samples per period */
    double tau;
} hwork;

/* ---- commensurability ------------------------------------------------- */

static unsigned long gcd_ul(unsigned long a, unsigned long b)
{
    while (b) {
        unsigned long t = a % b;
        a = b;
        b = t;
    }
    return a;
}

/* Best p/q ~ r with q <= qmax within rel tolerance; 0 on failure. */
static int rational(double r, unsigned long qmax, unsigned long *p, unsigned long *q)
{
    double x = r;
    double h1 = 1, h2 = 0, k1 = 0, k2 = 1;
    for (int it = 0; it < 64; it++) {
        double a = floor(x);
        double h = a * h1 + h2, k = a * k1 + k2;
        if (k > (double)qmax || h > 1e15) return 0;
        if (fabs(r - h / k) <= COMM_TOL * r) {
            *p = (unsigned long)h;
            *q = (unsigned long)k;
            return 1;
        }
        double fr = x - a;
        if (fr <= 0) return 0;
        x = 1.0 / fr;
        h2 = h1;
        h1 = h;
        k2 = k1;
        k1 = k;
    }
    return 0;
}

/* Harmonic numbers n_i with f_i = n_i f0; returns N = max n_i or 0. */
static unsigned long commensurate(const double *f, size_t nf, unsigned long *n, double *f0)
{
    unsigned long L = 1;
    unsigned long *pp = n; /* numerators first, then scaled in place */
    unsigned long qs[64];
    unsigned long *q = nf <= 64 ? qs : rq_malloc(nf * sizeof *q);
    if (!q) return 0;
    unsigned long N = 0;
    for (size_t i = 0; i < nf; i++) {
        if (!rational(f[i] / f[0], MAX_ORDER, &pp[i], &q[i])) goto done;
        L = L / gcd_ul(L, q[i]) * q[i];
        if (L > MAX_ORDER) goto done;
    }
    for (size_t i = 0; i < nf; i++) {
        double ni = (double)pp[i] * (double)(L / q[i]);
        if (ni > (double)MAX_ORDER) goto done;
        n[i] = (unsigned long)ni;
    }
    N = n[nf - 1];
    *f0 = f[0] / (double)L;
done:
    if (q != qs) rq_free(q);
    return N;
}

/* ---- FFT (iterative radix 2, unscaled) --------------------------------- */

static void fft(double *re, double *im, size_t n, int inverse, const double *cs, const double *sn)
{
    for (size_t i = 1, j = 0; i < n; i++) {
        size_t bit = n >> 1;
        for (; j & bit; bit >>= 1) j ^= bit;
        j ^= bit;
        if (i < j) {
            double t = re[i];
            re[i] = re[j];
            re[j] = t;
            t = im[i];
            im[i] = im[j];
            im[j] = t;
        }
    }
    double sg = inverse ? 1.0 : -1.0;
    for (size_t len = 2; len <= n; len <<= 1) {
        size_t step = n / len;
        for (size_t i = 0; i < n; i += len)
            for (size_t j = 0; j < len / 2; j++) {
                double wr = cs[j * step], wi = sg * sn[j * step];
                size_t a = i + j, b = i + j + len / 2;
                double xr = re[b] * wr - im[b] * wi, xi = re[b] * wi + im[b] * wr;
                re[b] = re[a] - xr;
                im[b] = im[a] - xi;
                re[a] += xr;
                im[a] += xi;
            }
    }
}

/* ---- exact evaluation at a continuous sample position u in [0, M) ------ */

static double phase_of(unsigned long n, double u, size_t M)
{
    /* the signal has period M: the refinement brackets reach one sample
     * either side of [0, M) */
    if (u < 0.0) u += (double)M;
    else if (u >= (double)M) u -= (double)M;
    double fl = floor(u);
    double q = (double)((n * (unsigned long)fl) % M) + (double)n * (u - fl);
    return 2.0 * PI * q / (double)M;
}

static double axis_at(const hwork *w, size_t a, double u)
{
    double s = 0.0;
    for (size_t i = 0; i < w->nf; i++) {
        double th = phase_of(w->n[i], u, w->M);
        s += w->bre[a * w->nf + i] * cos(th) - w->bim[a * w->nf + i] * sin(th);
    }
    return s;
}

static double vec2_at(const hwork *w, double u)
{
    double g = 0.0;
    for (size_t a = 0; a < w->naxes; a++) {
        double v = w->k[a] * axis_at(w, a, u);
        g += v * v;
    }
    return g;
}

/* Running mean square from coefficients c[0..deg] (two-sided c_k of a^2,
 * already multiplied by G): E(u) = c0 + 2 Re sum c_k exp(j 2 pi k u/M). */
static double ms_at(const double *cre, const double *cim, size_t deg, double u, size_t M)
{
    double s = cre[0];
    for (size_t k = 1; k <= deg; k++) {
        double th = phase_of((unsigned long)k, u, M);
        s += 2.0 * (cre[k] * cos(th) - cim[k] * sin(th));
    }
    return s;
}

typedef double (*evalfn)(const void *ctx, double u);

typedef struct evctx {
    const hwork *w;
    size_t a;
    double sign;
    const double *cre, *cim;
    size_t deg;
} evctx;

static double ev_axis(const void *c, double u)
{
    const evctx *e = c;
    return e->sign * axis_at(e->w, e->a, u);
}
static double ev_vec(const void *c, double u) { return vec2_at(((const evctx *)c)->w, u); }
static double ev_ms(const void *c, double u)
{
    const evctx *e = c;
    return ms_at(e->cre, e->cim, e->deg, u, e->w->M);
}

/* Golden-section maximum of fn on [lo, hi]. */
static double golden_max(evalfn fn, const void *ctx, double lo, double hi)
{
    const double gr = 0.6180339887498949;
    double c = hi - gr * (hi - lo), d = lo + gr * (hi - lo);
    double fc = fn(ctx, c), fd = fn(ctx, d), best = fc > fd ? fc : fd;
    for (int it = 0; it < GOLDEN_ITERS && hi - lo > 1e-13; it++) {
        if (fc > fd) {
            hi = d;
            d = c;
            fd = fc;
            c = hi - gr * (hi - lo);
            fc = fn(ctx, c);
            if (fc > best) best = fc;
        } else {
            lo = c;
            c = d;
            fc = fd;
            d = lo + gr * (hi - lo);
            fd = fn(ctx, d);
            if (fd > best) best = fd;
        }
    }
    return best;
}

/* Maximum of a periodic function given M samples v of it, a trigonometric
 * polynomial with mean c: every sampled local maximum within margin times
 * the sampled ripple max |v - c| of the largest is refined (the Bernstein
 * bound in the file comment applies to v - c), the REFINE_MAX highest of
 * them when there are more (then they are ripples of one height). */
#define REFINE_MAX 64
static double refine_max(const double *v, size_t M, double margin, double c, evalfn fn, const void *ctx)
{
    double S = v[0], ripple = 0.0;
    for (size_t m = 0; m < M; m++) {
        if (v[m] > S) S = v[m];
        if (fabs(v[m] - c) > ripple) ripple = fabs(v[m] - c);
    }
    double thr = S - margin * ripple, best = S;
    size_t cand[REFINE_MAX], nc = 0;
    for (size_t m = 0; m < M; m++) {
        double prev = v[(m + M - 1) % M], next = v[(m + 1) % M];
        if (v[m] < thr || !(v[m] > prev) || v[m] < next) continue;
        if (nc < REFINE_MAX) {
            cand[nc++] = m;
            continue;
        }
        size_t lo = 0; /* replace the lowest candidate kept */
        for (size_t i = 1; i < nc; i++)
            if (v[cand[i]] < v[cand[lo]]) lo = i;
        if (v[m] > v[cand[lo]]) cand[lo] = m;
    }
    for (size_t i = 0; i < nc; i++) {
        double b = golden_max(fn, ctx, (double)cand[i] - 1.0, (double)cand[i] + 1.0);
        if (b > best) best = b;
    }
    return best;
}

/* ---- the commensurate path -------------------------------------------- */

static void g_lin(double Om, double tau, double *re, double *im)
{
    double x = 0.5 * Om * tau;
    double s = x == 0.0 ? 1.0 : sin(x) / x;
    *re = s * cos(x);
    *im = -s * sin(x);
}

static void g_exp(double Om, double tau, double *re, double *im)
{
    double x = Om * tau, d = 1.0 + x * x;
    *re = 1.0 / d;
    *im = -x / d;
}

static rq_status periodic(hwork *w, unsigned long N, double f0, double T, rq_iso_harmonic_result *out)
{
    size_t M = 64;
    while (M < 16 * (size_t)N) M <<= 1;
    w->M = M;
    size_t na = w->naxes;
    size_t deg = 2 * (size_t)N;
    /* cos/sin table (M/2 each), axis samples (na M), work (4 M), vector
     * (M), coefficients of the running mean square (2 (deg + 1)) */
    double *mem = rq_malloc((M + na * M + 5 * M + 2 * (deg + 1)) * sizeof *mem);
    if (!mem) return RQ_ERR_NOMEM;
    double *cs = mem, *sn = mem + M / 2, *A = mem + M, *re = A + na * M, *im = re + M;
    double *e1 = im + M, *e2 = e1 + M, *g = e2 + M, *cre = g + M, *cim = cre + deg + 1;
    for (size_t j = 0; j < M / 2; j++) {
        cs[j] = cos(2.0 * PI * (double)j / (double)M);
        sn[j] = sin(2.0 * PI * (double)j / (double)M);
    }
    memset(g, 0, M * sizeof *g);
    for (size_t a = 0; a < na; a++) {
        rq_iso_harmonic_metrics *hm = &out->axis[a];
        double *x = A + a * M;
        memset(re, 0, M * sizeof *re);
        memset(im, 0, M * sizeof *im);
        for (size_t i = 0; i < w->nf; i++) {
            size_t b = (size_t)w->n[i];
            double br = 0.5 * w->bre[a * w->nf + i], bi = 0.5 * w->bim[a * w->nf + i];
            re[b] += br;
            im[b] += bi;
            re[M - b] += br;
            im[M - b] -= bi;
        }
        fft(re, im, M, 1, cs, sn);
        double s4 = 0.0;
        for (size_t m = 0; m < M; m++) {
            x[m] = re[m];
            s4 += x[m] * x[m] * x[m] * x[m];
            double v = w->k[a] * x[m];
            g[m] += v * v;
        }
        double m4 = s4 / (double)M;
        hm->vdv = pow(T * m4, 0.25);
        /* peak of |a|: both signs */
        evctx ec = {w, a, 1.0, NULL, NULL, 0};
        double pk = refine_max(x, M, 0.025, 0.0, ev_axis, &ec);
        for (size_t m = 0; m < M; m++) e1[m] = -x[m];
        ec.sign = -1.0;
        double nk = refine_max(e1, M, 0.025, 0.0, ev_axis, &ec);
        hm->peak = pk > nk ? pk : nk;
        /* running mean squares: coefficients of a^2 */
        for (size_t m = 0; m < M; m++) {
            re[m] = x[m] * x[m];
            im[m] = 0.0;
        }
        fft(re, im, M, 0, cs, sn);
        for (int kind = 0; kind < 2; kind++) {
            double *er = e1, *ei = e2;
            for (size_t kk = 0; kk < M; kk++) {
                double cr = re[kk] / (double)M, ci = im[kk] / (double)M, gr, gi;
                double Om = 2.0 * PI * f0 * (kk <= M / 2 ? (double)kk : (double)kk - (double)M);
                if (kind == 0) g_lin(Om, w->tau, &gr, &gi);
                else g_exp(Om, w->tau, &gr, &gi);
                er[kk] = cr * gr - ci * gi;
                ei[kk] = cr * gi + ci * gr;
                if (kk <= deg) {
                    cre[kk] = er[kk];
                    cim[kk] = ei[kk];
                }
            }
            fft(er, ei, M, 1, cs, sn);
            evctx em = {w, a, 1.0, cre, cim, deg};
            double mx = refine_max(er, M, 0.1, cre[0], ev_ms, &em);
            if (mx < 0) mx = 0;
            if (kind == 0) hm->mtvv = sqrt(mx);
            else hm->mtvv_exponential = sqrt(mx);
        }
    }
    double s4 = 0.0;
    for (size_t m = 0; m < M; m++) s4 += g[m] * g[m];
    out->vdv_vector = pow(T * s4 / (double)M, 0.25);
    evctx ev = {w, 0, 1.0, NULL, NULL, 0};
    double gm = 0.0;
    for (size_t m = 0; m < M; m++) gm += g[m];
    out->peak_vector = sqrt(refine_max(g, M, 0.1, gm / (double)M, ev_vec, &ev));
    out->commensurate = 1;
    out->period_s = 1.0 / f0;
    out->harmonics = N;
    out->samples_per_period = (unsigned long)M;
    rq_free(mem);
    return RQ_OK;
}

/* ---- the fallback: a window of the exposure ----------------------------- */

static rq_status windowed(hwork *w, double T, rq_iso_harmonic_result *out)
{
    size_t na = w->naxes, nf = w->nf;
    double fmax = w->f[nf - 1], h = 1.0 / (16.0 * fmax);
    double K = floor(T / h);
    if (K < 1) K = 1;
    if (K > (double)WINDOW_MAX_SAMPLES) K = (double)WINDOW_MAX_SAMPLES;
    /* and at most 2^27 phasor updates in all, so many frequencies cannot
     * make it run for long */
    double cap = (double)(1ul << 27) / (double)(nf * na);
    if (K > cap) K = floor(cap) > 1 ? floor(cap) : 1;
    size_t nk = (size_t)K;
    /* the warm-up of the running r.m.s. (10 tau) is sampled at the same
     * step: within the same budget, or harmonics in the megahertz (a typo
     * in a loads file) would run for hours and need a tau fs ring buffer
     * of gigabytes */
    double warm_d = ceil(10.0 * w->tau / h);
    if (!(warm_d <= cap)) return RQ_ERR_INPUT;
    size_t warm = (size_t)warm_d;
    double fs = 1.0 / h;
    rq_iso_runrms rr[RQ_ISO_MAX_AXES];
    int ok = 1;
    for (size_t a = 0; a < na; a++) ok &= rq_iso_runrms_init(&rr[a], fs, w->tau) == 0;
    /* rotating phasors z_i = exp(j w_i t), re-anchored every 1024 steps */
    double *z = rq_malloc(4 * nf * sizeof *z);
    if (!ok || !z) {
        for (size_t a = 0; a < na; a++) rq_iso_runrms_free(&rr[a]);
        rq_free(z);
        return RQ_ERR_NOMEM;
    }
    double *zr = z, *zi = z + nf, *rr_ = z + 2 * nf, *ri = z + 3 * nf;
    for (size_t i = 0; i < nf; i++) {
        rr_[i] = cos(2.0 * PI * w->f[i] * h);
        ri[i] = sin(2.0 * PI * w->f[i] * h);
    }
    double s2[RQ_ISO_MAX_AXES] = {0}, s4[RQ_ISO_MAX_AXES] = {0}, pk[RQ_ISO_MAX_AXES] = {0};
    double ml[RQ_ISO_MAX_AXES] = {0}, me[RQ_ISO_MAX_AXES] = {0}, g4 = 0.0, gpk = 0.0;
    size_t total = warm + nk;
    for (size_t s = 0; s < total; s++) {
        if (s % 1024 == 0) {
            double t = ((double)s - (double)warm) * h;
            for (size_t i = 0; i < nf; i++) {
                double th = 2.0 * PI * fmod(w->f[i] * t, 1.0);
                zr[i] = cos(th);
                zi[i] = sin(th);
            }
        }
        double gv = 0.0;
        int counted = s >= warm;
        for (size_t a = 0; a < na; a++) {
            double v = 0.0;
            for (size_t i = 0; i < nf; i++) v += w->bre[a * nf + i] * zr[i] - w->bim[a * nf + i] * zi[i];
            double e, l = rq_iso_runrms_push(&rr[a], v * v, &e);
            if (!counted) continue;
            s2[a] += v * v;
            s4[a] += v * v * v * v;
            if (fabs(v) > pk[a]) pk[a] = fabs(v);
            if (l > ml[a]) ml[a] = l;
            if (e > me[a]) me[a] = e;
            gv += w->k[a] * w->k[a] * v * v;
        }
        if (counted) {
            g4 += gv * gv;
            if (gv > gpk) gpk = gv;
        }
        for (size_t i = 0; i < nf; i++) {
            double tr = zr[i] * rr_[i] - zi[i] * ri[i];
            zi[i] = zr[i] * ri[i] + zi[i] * rr_[i];
            zr[i] = tr;
        }
    }
    for (size_t a = 0; a < na; a++) {
        rq_iso_harmonic_metrics *hm = &out->axis[a];
        hm->vdv = pow(T * s4[a] / (double)nk, 0.25);
        hm->peak = pk[a];
        hm->mtvv = sqrt(ml[a]);
        hm->mtvv_exponential = sqrt(me[a]);
        rq_iso_runrms_free(&rr[a]);
    }
    out->vdv_vector = pow(T * g4 / (double)nk, 0.25);
    out->peak_vector = sqrt(gpk);
    out->commensurate = 0;
    out->window_s = (double)nk * h;
    rq_free(z);
    return RQ_OK;
}

/* ---- entry point -------------------------------------------------------- */

typedef struct fidx {
    double f;
    size_t i;
} fidx;

static int by_freq(const void *a, const void *b)
{
    double x = ((const fidx *)a)->f, y = ((const fidx *)b)->f;
    return x < y ? -1 : x > y;
}

rq_status rq_iso_rate_harmonic(size_t naxes, const rq_iso_harmonic_axis *axes, size_t nfreq,
                               const double *freq_hz, double exposure_s, double tau_s,
                               rq_iso_harmonic_result *out)
{
    memset(out, 0, sizeof *out);
    if (naxes == 0 || naxes > RQ_ISO_MAX_AXES || nfreq == 0 || nfreq > 1000000 || !axes ||
        !freq_hz || !isfinite(exposure_s) || !(exposure_s > 0) || !isfinite(tau_s) || !(tau_s > 0))
        return RQ_ERR_INPUT;
    for (size_t i = 0; i < nfreq; i++)
        if (!isfinite(freq_hz[i]) || !(freq_hz[i] > 0)) return RQ_ERR_INPUT;
    for (size_t a = 0; a < naxes; a++) {
        if (!rq_iso_weighting_name(axes[a].weighting) || !isfinite(axes[a].k) || axes[a].k < 0 ||
            !axes[a].re || !axes[a].im)
            return RQ_ERR_INPUT;
        for (size_t i = 0; i < nfreq; i++)
            if (!isfinite(axes[a].re[i]) || !isfinite(axes[a].im[i])) return RQ_ERR_INPUT;
    }
    hwork w = {0};
    w.naxes = naxes;
    w.tau = tau_s;
    fidx *idx = rq_malloc(nfreq * sizeof *idx);
    w.f = rq_malloc(nfreq * sizeof *w.f);
    w.bre = rq_calloc(naxes * nfreq, sizeof *w.bre);
    w.bim = rq_calloc(naxes * nfreq, sizeof *w.bim);
    w.n = rq_malloc(nfreq * sizeof *w.n);
    rq_status st = RQ_ERR_NOMEM;
    if (!idx || !w.f || !w.bre || !w.bim || !w.n) goto done;
    for (size_t i = 0; i < nfreq; i++) idx[i] = (fidx){freq_hz[i], i};
    qsort(idx, nfreq, sizeof *idx, by_freq);
    /* merge equal frequencies (relative 1e-12) and weight */
    for (size_t j = 0; j < nfreq; j++) {
        size_t i = idx[j].i;
        double f = idx[j].f;
        if (w.nf == 0 || f - w.f[w.nf - 1] > 1e-12 * f) w.f[w.nf++] = f;
        size_t m = w.nf - 1;
        for (size_t a = 0; a < naxes; a++) {
            double wr, wi;
            rq_iso_weight(axes[a].weighting, 0, w.f[m], &wr, &wi);
            double ar = axes[a].re[i], ai = axes[a].im[i];
            w.bre[a * nfreq + m] += wr * ar - wi * ai;
            w.bim[a * nfreq + m] += wr * ai + wi * ar;
        }
    }
    /* compact the per-axis rows to stride nf */
    for (size_t a = 1; a < naxes; a++)
        for (size_t m = 0; m < w.nf; m++) {
            w.bre[a * w.nf + m] = w.bre[a * nfreq + m];
            w.bim[a * w.nf + m] = w.bim[a * nfreq + m];
        }
    for (size_t a = 0; a < naxes; a++) w.k[a] = axes[a].k;
    out->naxes = naxes;
    out->exposure_s = exposure_s;
    double av2 = 0.0;
    for (size_t a = 0; a < naxes; a++) {
        double s = 0.0;
        for (size_t m = 0; m < w.nf; m++) {
            double br = w.bre[a * w.nf + m], bi = w.bim[a * w.nf + m];
            s += br * br + bi * bi;
        }
        out->axis[a].a_w = sqrt(0.5 * s);
        av2 += w.k[a] * w.k[a] * 0.5 * s;
    }
    out->a_v = sqrt(av2);
    double f0 = 0.0;
    unsigned long N = commensurate(w.f, w.nf, w.n, &f0);
    st = N ? periodic(&w, N, f0, exposure_s, out) : windowed(&w, exposure_s, out);
    if (st != RQ_OK) goto done;
    double vt = 0.0, t4 = pow(exposure_s, 0.25);
    for (size_t a = 0; a < naxes; a++) {
        rq_iso_harmonic_metrics *hm = &out->axis[a];
        double kv = w.k[a] * hm->vdv;
        vt += kv * kv * kv * kv;
        if (hm->a_w > 0) {
            hm->crest_factor = hm->peak / hm->a_w;
            hm->mtvv_ratio = hm->mtvv / hm->a_w;
            hm->vdv_ratio = hm->vdv / (hm->a_w * t4);
            hm->mtvv_trigger = hm->mtvv_ratio > RQ_ISO_MTVV_RATIO_LIMIT;
            hm->vdv_trigger = hm->vdv_ratio > RQ_ISO_VDV_RATIO_LIMIT;
        }
    }
    out->vdv_total = pow(vt, 0.25);
    if (out->a_v > 0) out->crest_vector = out->peak_vector / out->a_v;
    /* amplitudes near the top of the double range overflow a^4 */
    int finite = isfinite(out->a_v) && isfinite(out->vdv_total) && isfinite(out->vdv_vector) &&
                 isfinite(out->peak_vector) && isfinite(out->crest_vector);
    for (size_t a = 0; a < naxes; a++) {
        const rq_iso_harmonic_metrics *hm = &out->axis[a];
        finite &= isfinite(hm->a_w) && isfinite(hm->vdv) && isfinite(hm->peak) && isfinite(hm->mtvv) &&
                  isfinite(hm->mtvv_exponential) && isfinite(hm->crest_factor) && isfinite(hm->vdv_ratio);
    }
    if (!finite) st = RQ_ERR_NUMERIC;
done:
    rq_free(idx);
    rq_free(w.f);
    rq_free(w.bre);
    rq_free(w.bim);
    rq_free(w.n);
    return st;
}
