/*
 * timesim.c — a study under load time histories (issue 17; `time_history:`
 * of a loads file, docs/studies.md "Load time histories"): the coupled
 * response of every seat's rating point in the time domain, rated by the
 * ISO 2631-1 time-history metrics (a_w, MTVV, VDV, crest factor).
 *
 * Method: the FFT (frequency-domain) method.  The record of N samples is
 * transformed (any N: Bluestein's chirp z-transform over a radix-2 FFT;
 * Bluestein 1970, IEEE Trans. Audio Electroacoust. 18(4):451-455); at every
 * bin frequency k fs / N the coupled transfer from each force to each
 * seat's acceleration is the interface solve of the harmonic study
 * (runtime/psd.c, rq_coupled_transfer: the same solve as runtime/couple.c),
 * the ISO weighting is applied exactly there (the analogue weighting of
 * ISO 2631-1 Annex A, not a digital approximation), and the inverse
 * transform gives the weighted acceleration histories.
 *   periodic: the record is taken as one period of a periodic load; the
 *     result is the exact steady state (no start transient, no settling).
 *   transient (default): pad seconds of zeros are appended so that the
 *     response to the end of the record decays inside the transform (the
 *     circular convolution then equals the linear one to the decay left).
 * Bins where every force is below 1e-15 of the largest are skipped (their
 * response is below the rounding of the others); the zero-frequency bin
 * gives no weighted response (every weighting has a zero there) and the
 * Nyquist bin of an even N is dropped.
 *
 * Why not a time-stepping discretisation of the coupled state space: for
 * an n-state plant a ZOH/FOH step costs a dense n x n product per sample
 * (2000 states at 250 Hz over 60 s: 1.2e11 flops) after an O(n^3)
 * exponential, and the plant here is only known through its receptances at
 * the interface; the FFT method costs one interface solve per bin in band
 * (the plant's size enters through its frequency-response plan, once) and
 * the transforms, O(N log N) per signal.  Its price is memory: the whole
 * record and each rated signal (N doubles each) are held.
 */
#include <math.h>
#include <stdio.h>
#include <string.h>

#include "mem.h"
#include "psd.h"
#include "results.h"
#include "timesim.h"

/* ---- FFT ------------------------------------------------------------------ */

/* In-place radix-2 FFT of n (a power of 2) complex values; sign -1 forward. */
static void fft2(rq_cplx *x, size_t n, int sign)
{
    for (size_t i = 1, j = 0; i < n; i++) {
        size_t bit = n >> 1;
        for (; j & bit; bit >>= 1) j ^= bit;
        j ^= bit;
        if (i < j) {
            rq_cplx t = x[i];
            x[i] = x[j];
            x[j] = t;
        }
    }
    for (size_t len = 2; len <= n; len <<= 1) {
        double ang = sign * 2 * M_PI / (double)len;
        for (size_t j = 0; j < len / 2; j++) {
            rq_cplx w = cos(ang * (double)j) + I * sin(ang * (double)j);
            for (size_t i = 0; i < n; i += len) {
                rq_cplx a = x[i + j], b = x[i + j + len / 2] * w;
                x[i + j] = a + b;
                x[i + j + len / 2] = a - b;
            }
        }
    }
}

typedef struct bluestein {
    size_t n, m;
    rq_cplx *w;   /* chirp exp(-i pi k^2 / n), n */
    rq_cplx *bf;  /* FFT of the conjugate chirp, m */
    rq_cplx *a;   /* work, m */
} bluestein;

static void blue_free(bluestein *b)
{
    rq_free(b->w);
    rq_free(b->bf);
    rq_free(b->a);
}

static rq_status blue_init(bluestein *b, size_t n)
{
    memset(b, 0, sizeof *b);
    b->n = n;
    b->m = 1;
    while (b->m < 2 * n - 1) b->m <<= 1;
    b->w = rq_malloc_array(n, sizeof *b->w);
    b->bf = rq_calloc(b->m, sizeof *b->bf);
    b->a = rq_malloc_array(b->m, sizeof *b->a);
    if (!b->w || !b->bf || !b->a) return RQ_ERR_NOMEM;
    for (size_t k = 0; k < n; k++) {
        /* k^2 mod 2n keeps the angle exact for large k */
        unsigned long long q = ((unsigned long long)k * k) % (2ull * n);
        double ang = M_PI * (double)q / (double)n;
        b->w[k] = cos(ang) - I * sin(ang);
    }
    b->bf[0] = conj(b->w[0]);
    for (size_t k = 1; k < n; k++) b->bf[k] = b->bf[b->m - k] = conj(b->w[k]);
    fft2(b->bf, b->m, -1);
    return RQ_OK;
}

/* x (n values) -> its DFT (sign -1) or the unscaled inverse (sign +1). */
static void blue_run(bluestein *b, rq_cplx *x, int sign)
{
    size_t n = b->n, m = b->m;
    if (sign > 0)
        for (size_t k = 0; k < n; k++) x[k] = conj(x[k]);
    for (size_t k = 0; k < n; k++) b->a[k] = x[k] * b->w[k];
    for (size_t k = n; k < m; k++) b->a[k] = 0;
    fft2(b->a, m, -1);
    for (size_t k = 0; k < m; k++) b->a[k] *= b->bf[k];
    fft2(b->a, m, 1);
    for (size_t k = 0; k < n; k++) x[k] = b->w[k] * b->a[k] / (double)m;
    if (sign > 0)
        for (size_t k = 0; k < n; k++) x[k] = conj(x[k]);
}

/* ---- metrics ---------------------------------------------------------------- */

/* ISO 2631-1 6.1-6.3 of a weighted signal v[n0..n), with the linear running
 * r.m.s. over L samples (circular for a periodic signal, zeros before the
 * start otherwise). */
static void metrics(const double *v, size_t n, size_t n0, size_t L, int periodic, double fs, rq_th_axis *m)
{
    double s2 = 0, s4 = 0, pk = 0;
    for (size_t t = n0; t < n; t++) {
        double q = v[t] * v[t];
        s2 += q;
        s4 += q * q;
        pk = fmax(pk, fabs(v[t]));
    }
    size_t cnt = n - n0;
    m->a_w = sqrt(s2 / (double)cnt);
    m->vdv = pow(s4 / fs, 0.25);
    m->peak = pk;
    m->crest_factor = m->a_w > 0 ? pk / m->a_w : 0;
    /* running mean square over the window ending at each t >= n0 */
    double run = 0, best = 0;
    if (L > n) L = n;
    /* the window of the first evaluated sample */
    for (size_t j = 0; j < L; j++) {
        long t = (long)n0 - (long)j;
        if (periodic) t = ((t % (long)n) + (long)n) % (long)n;
        if (t >= 0) run += v[t] * v[t];
    }
    best = run;
    for (size_t t = n0 + 1; t < n; t++) {
        run += v[t] * v[t];
        long o = (long)t - (long)L;
        if (periodic) o = ((o % (long)n) + (long)n) % (long)n;
        if (o >= 0) run -= v[o] * v[o];
        if (run > best) best = run;
    }
    m->mtvv = sqrt(fmax(best, 0) / (double)L);
    m->mtvv_ratio = m->a_w > 0 ? m->mtvv / m->a_w : 0;
    double T = (double)cnt / fs;
    m->vdv_ratio = m->a_w > 0 ? m->vdv / (m->a_w * pow(T, 0.25)) : 0;
}

void rq_write_histories_csv(const rq_th_result *h, const rq_rt_study *st, FILE *f)
{
    fputs("time_s", f);
    for (size_t c = 0; c < st->nconf; c++)
        for (size_t s = 0; s < st->nseats; s++)
            for (int a = 0; a < 3; a++)
                if (h->rated[a]) fprintf(f, ",%s.%s.%c", st->conf[c].name, st->seat[s].name, 'x' + a);
    fputc('\n', f);
    for (size_t t = 0; t < h->nrated; t++) {
        fprintf(f, "%.17g", (double)(h->n0 + t) / h->fs);
        for (size_t c = 0; c < st->nconf; c++)
            for (size_t s = 0; s < st->nseats; s++)
                for (int a = 0; a < 3; a++)
                    if (h->rated[a]) fprintf(f, ",%.17g", h->hist[((c * st->nseats + s) * 3 + (size_t)a) * h->nrated + t]);
        fputc('\n', f);
    }
}

void rq_th_result_free(rq_th_result *r)
{
    if (!r) return;
    rq_free(r->hist);
    rq_free(r->ax);
    rq_free(r);
}

rq_status rq_timesim_run(const rq_rt_study *st, const rq_run_options *o, rq_results *r, char *err, size_t errlen)
{
    const rq_rt_th *th = st->th;
    size_t nin = th->nin, nt = th->nt, nc = st->nconf, ns = st->nseats;
    size_t N = th->periodic ? nt : nt + (size_t)llround(th->pad_s * th->fs);
    double fs = th->fs;
    rq_status rc = RQ_ERR_NOMEM;
    bluestein B;
    memset(&B, 0, sizeof B);
    rq_cplx *Fk = rq_malloc_array(N * nin, sizeof *Fk), *x = rq_malloc_array(N, sizeof *x);
    double *fq = rq_malloc_array(N / 2 + 1, sizeof *fq), *v = rq_malloc_array(3 * N, sizeof *v);
    size_t *bin = rq_malloc_array(N / 2 + 1, sizeof *bin);
    rq_cplx *T = NULL, *Wk = NULL;
    rq_th_result *R = rq_calloc(1, sizeof *R);
    if (!Fk || !x || !fq || !v || !bin || !R) goto done;
    if ((rc = blue_init(&B, N)) != RQ_OK) goto done;
    rc = RQ_ERR_NOMEM;
    /* the forces' spectra */
    double big = 0;
    for (size_t j = 0; j < nin; j++) {
        for (size_t t = 0; t < N; t++) Fk[j * N + t] = t < nt ? th->F[t + j * nt] : 0;
        blue_run(&B, Fk + j * N, -1);
        for (size_t k = 0; k <= N / 2; k++) big = fmax(big, cabs(Fk[j * N + k]));
    }
    /* the bins with content (DC and an even N's Nyquist bin excluded) */
    size_t nb = 0;
    for (size_t k = 1; 2 * k < N; k++) {
        double m = 0;
        for (size_t j = 0; j < nin; j++) m = fmax(m, cabs(Fk[j * N + k]));
        if (m > 1e-15 * big) {
            bin[nb] = k;
            fq[nb++] = (double)k * fs / (double)N;
        }
    }
    T = rq_malloc_array(nb * nc * ns * 3 * nin + 1, sizeof *T);
    Wk = rq_malloc_array(3 * nb + 1, sizeof *Wk);
    if (!T || !Wk) goto done;
    if (nb && (rc = rq_coupled_transfer(st, r->occ, nin, th->in, nb, fq, o, T, NULL, NULL, NULL, err, errlen)) != RQ_OK) {
        size_t n0 = strlen(err);
        if (rc == RQ_ERR_NUMERIC && n0 < errlen) snprintf(err + n0, errlen - n0, " (load time history)");
        goto done;
    }
    rc = RQ_ERR_NOMEM;
    int rated[3];
    for (int a = 0; a < 3; a++) {
        rq_weighting w;
        double k = 0;
        rated[a] = rq_iso_axis_factor(st->rating.posture, st->rating.location, st->rating.purpose, (rq_axis)a, &w, &k,
                                      NULL) == RQ_OK &&
                   k != 0;
        for (size_t b = 0; b < nb; b++) {
            double fac = 0, ph = 0;
            if (rated[a]) rq_iso_weight_polar(w, 0, fq[b], &fac, &ph);
            Wk[(size_t)a * nb + b] = rated[a] ? k * fac * cexp(I * ph * M_PI / 180.0) : 0;
        }
    }
    R->ax = rq_calloc(nc * ns * 3 + 1, sizeof *R->ax);
    if (!R->ax) goto done;
    R->fs = fs;
    R->n = N;
    R->nt = nt;
    R->bins = nb;
    R->periodic = th->periodic;
    size_t n0 = th->periodic ? 0 : (size_t)llround(th->settle_s * fs);
    if (n0 >= nt) {
        snprintf(err, errlen, "the settle time (%.6g s) leaves nothing of the %.6g s record to rate", th->settle_s,
                 (double)nt / fs);
        rc = RQ_ERR_INPUT;
        goto done;
    }
    /* the record's own span after settling; a transient's pad only keeps
     * the response to its end from wrapping round */
    R->rated_s = (double)(nt - n0) / fs;
    R->n0 = n0;
    R->nrated = nt - n0;
    for (int a = 0; a < 3; a++) R->rated[a] = rated[a];
    if (th->histories && !(R->hist = rq_malloc_array(nc * ns * 3 * R->nrated + 1, sizeof *R->hist))) goto done;
    size_t L = (size_t)llround(1.0 * fs); /* tau = 1 s */
    if (L < 1) L = 1;
    double Te = st->rating.exposure_s, Tm = R->rated_s;
    for (size_t c = 0; c < nc; c++) {
        rq_conf_result *cr = &r->conf[c];
        double sum = 0;
        size_t nocc = 0;
        for (size_t s = 0; s < ns; s++) {
            for (int a = 0; a < 3; a++) {
                double *va = v + (size_t)a * N;
                if (!rated[a]) {
                    memset(va, 0, N * sizeof *va);
                    continue;
                }
                for (size_t k = 0; k < N; k++) x[k] = 0;
                for (size_t b = 0; b < nb; b++) {
                    const rq_cplx *t = T + (((b * nc + c) * ns + s) * 3 + (size_t)a) * nin;
                    rq_cplx acc = 0;
                    for (size_t j = 0; j < nin; j++) acc += t[j] * Fk[j * N + bin[b]];
                    x[bin[b]] = Wk[(size_t)a * nb + b] * acc;
                    x[N - bin[b]] = conj(x[bin[b]]);
                }
                blue_run(&B, x, 1);
                for (size_t k = 0; k < N; k++) va[k] = creal(x[k]) / (double)N;
                if (R->hist)
                    memcpy(R->hist + ((c * ns + s) * 3 + (size_t)a) * R->nrated, va + n0, R->nrated * sizeof *va);
            }
            rq_seat_result *sr = &cr->seat[s];
            rq_th_axis *ax = R->ax + (c * ns + s) * 3;
            double av2 = 0;
            for (int a = 0; a < 3; a++) {
                if (rated[a]) metrics(v + (size_t)a * N, nt, n0, L, th->periodic, fs, &ax[a]);
                sr->a_w[a] = ax[a].a_w;
                av2 += ax[a].a_w * ax[a].a_w;
            }
            /* the vector magnitude (paper Eq. 11) */
            double s4 = 0, pk = 0;
            for (size_t t = n0; t < nt; t++) {
                double q = v[t] * v[t] + v[N + t] * v[N + t] + v[2 * N + t] * v[2 * N + t];
                s4 += q * q;
                pk = fmax(pk, q);
            }
            sr->a_v = sqrt(av2);
            sr->vdv = pow(s4 / fs * (Te / Tm), 0.25);
            sr->crest_factor = sr->a_v > 0 ? sqrt(pk) / sr->a_v : 0;
            sr->ncomfort = st->rating.purpose == RQ_PURPOSE_COMFORT ? rq_iso_comfort_classes(sr->a_v, sr->comfort) : 0;
            sr->occupied = r->occ[s];
            if (cr->health) {
                double aw = 0, vd = 0;
                for (int a = 0; a < 3; a++) {
                    aw = fmax(aw, ax[a].a_w);
                    vd = fmax(vd, ax[a].vdv * pow(Te / Tm, 0.25));
                }
                if ((rc = rq_seat_health_assess(aw, vd, Te, cr->health + s)) != RQ_OK) goto done;
                rc = RQ_ERR_NOMEM;
            }
            if (sr->occupied) {
                sum += sr->a_v * sr->a_v;
                nocc++;
            }
        }
        r->pi[c] = nocc ? sqrt(sum) / (double)nocc : 0.0;
        cr->pi_nominal = r->pi[c];
    }
    r->th = R;
    R = NULL;
    rc = RQ_OK;
done:
    blue_free(&B);
    rq_free(Fk);
    rq_free(x);
    rq_free(fq);
    rq_free(v);
    rq_free(bin);
    rq_free(T);
    rq_free(Wk);
    rq_th_result_free(R);
    if (rc == RQ_ERR_NOMEM && errlen && !err[0]) snprintf(err, errlen, "out of memory");
    return rc;
}
