/*
 * bench_frf.c — speed of the state-space frequency response (runtime/frf.c).
 *
 * Seeded dense lightly damped plants (n states, 12 inputs, 40 outputs, 200
 * log-spaced frequencies 1-50 Hz).  For each n: the Hessenberg path (plan =
 * balancing + reduction; evaluation with 1 and 2 threads) against a direct
 * dense complex LU per frequency (zgetrf/zgetrs, timed on a sample of the
 * frequencies and scaled to all of them), the largest relative difference
 * between the two on the sample, and a floor estimate: the time of the
 * Hessenberg reduction alone plus n^2 m complex multiply-adds per frequency at
 * the rate zgemm reaches on an in-cache product with the same number of
 * threads.  BENCH=smoke runs a tiny case; BENCH_FRF_N=1000,2000 picks the sizes.  Prints a table, then one
 * "csv,..." line per n.
 */
#include <complex.h>
#include <math.h>
#include <stdint.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <time.h>

#include "frf.h"
#include "la.h"
#include "la_hess.h"
#include "mem.h"

static uint64_t rng_state = 0x1234567u;
static double urand(void)
{
    rng_state ^= rng_state >> 12;
    rng_state ^= rng_state << 25;
    rng_state ^= rng_state >> 27;
    uint64_t x = rng_state * 0x2545F4914F6CDD1Dull;
    return (double)(x >> 11) * (2.0 / 9007199254740992.0) - 1.0;
}

static double now(void)
{
    struct timespec t;
    clock_gettime(CLOCK_MONOTONIC, &t);
    return (double)t.tv_sec + 1e-9 * (double)t.tv_nsec;
}

/* Q L Q^T: modes 0.5-100 Hz, damping 0.5-3 %, Q = four Householder reflectors. */
static double *plant(size_t n)
{
    double *A = calloc(n * n, sizeof *A), *v = malloc(n * sizeof *v), *y = malloc(n * sizeof *y);
    if (!A || !v || !y) exit(1);
    for (size_t k = 0; k < n / 2; k++) {
        double w = 2.0 * M_PI * 0.5 * pow(200.0, (urand() + 1.0) / 2.0);
        double z = 0.005 + 0.0125 * (urand() + 1.0), wd = w * sqrt(1.0 - z * z);
        size_t i = 2 * k;
        A[i + i * n] = A[i + 1 + (i + 1) * n] = -z * w;
        A[i + (i + 1) * n] = wd;
        A[i + 1 + i * n] = -wd;
    }
    if (n % 2) A[(n - 1) * (n + 1)] = -1.0;
    for (int h = 0; h < 4; h++) {
        double nv = 0.0;
        for (size_t i = 0; i < n; i++) {
            v[i] = urand();
            nv += v[i] * v[i];
        }
        for (size_t i = 0; i < n; i++) v[i] /= sqrt(nv);
        for (size_t j = 0; j < n; j++) {
            double s = 0.0;
            for (size_t i = 0; i < n; i++) s += v[i] * A[i + j * n];
            for (size_t i = 0; i < n; i++) A[i + j * n] -= 2.0 * v[i] * s;
        }
        memset(y, 0, n * sizeof *y);
        for (size_t j = 0; j < n; j++)
            for (size_t i = 0; i < n; i++) y[i] += A[i + j * n] * v[j];
        for (size_t j = 0; j < n; j++)
            for (size_t i = 0; i < n; i++) A[i + j * n] -= 2.0 * y[i] * v[j];
    }
    free(v);
    free(y);
    return A;
}

/* G = C (jwI - A)^-1 B by a dense complex LU (the per-frequency baseline). */
static void direct(size_t n, size_t m, size_t p, const double *A, const double *B, double w,
                   rq_cplx *Z, rq_cplx *X, const rq_cplx *Cz, rq_cplx *G)
{
    for (size_t j = 0; j < n; j++)
        for (size_t i = 0; i < n; i++) Z[i + j * n] = (i == j ? I * w : 0.0) - A[i + j * n];
    for (size_t k = 0; k < n * m; k++) X[k] = B[k];
    rq_zlu lu;
    if (rq_zlu_factor(&lu, n, Z, n) != RQ_LA_OK || rq_zlu_solve(&lu, m, X, n) != RQ_LA_OK) {
        fprintf(stderr, "bench_frf: direct solve failed\n");
        exit(1);
    }
    rq_zlu_free(&lu);
    rq_la_zgemm('N', 'N', p, m, n, 1.0, Cz, p, X, n, 0.0, G, p);
}

/* Complex multiply-adds per second of zgemm on a 400^3 in-cache product. */
static double zgemm_rate(int threads)
{
    size_t s = 400;
    rq_cplx *a = malloc(s * s * sizeof *a), *b = malloc(s * s * sizeof *b), *c = malloc(s * s * sizeof *c);
    for (size_t k = 0; k < s * s; k++) {
        a[k] = CMPLX(urand(), urand());
        b[k] = CMPLX(urand(), urand());
    }
    int old = rq_blas_set_threads(threads);
    rq_la_zgemm('N', 'N', s, s, s, 1.0, a, s, b, s, 0.0, c, s);
    double best = 0.0; /* best of three: the rate the machine can reach */
    for (int trial = 0; trial < 3; trial++) {
        int reps = 0;
        double t0 = now(), t;
        do {
            rq_la_zgemm('N', 'N', s, s, s, 1.0, a, s, b, s, 0.0, c, s);
            reps++;
        } while ((t = now() - t0) < 0.2);
        best = fmax(best, (double)reps * (double)(s * s * s) / t);
    }
    if (old > 0) rq_blas_set_threads(old);
    free(a);
    free(b);
    free(c);
    return best;
}

static double relerr(size_t k, const rq_cplx *a, const rq_cplx *b)
{
    double num = 0.0, den = 0.0;
    for (size_t i = 0; i < k; i++) {
        num = fmax(num, cabs(a[i] - b[i]));
        den = fmax(den, cabs(b[i]));
    }
    return num / den;
}

int main(void)
{
    /* as the rideq command does at start (rideq.h, rq_blas_set_threads) */
    rq_blas_set_threads(1);
    const char *mode = getenv("BENCH");
    int smoke = mode && strcmp(mode, "smoke") == 0;
    size_t sizes_full[] = {200, 1000, 2000, 4000}, sizes_smoke[] = {120};
    size_t *sizes = smoke ? sizes_smoke : sizes_full;
    size_t nsz = smoke ? 1 : 4, m = 12, p = 40, nw = smoke ? 20 : 200;
    size_t sizes_env[8];
    const char *ns_env = getenv("BENCH_FRF_N"); /* e.g. "1000,2000": other sizes */
    if (ns_env && *ns_env) {
        nsz = 0;
        for (char *e; nsz < 8 && *ns_env; ns_env = *e ? e + 1 : e) {
            sizes_env[nsz] = (size_t)strtoul(ns_env, &e, 10);
            if (e == ns_env) break;
            if (sizes_env[nsz] >= 2) nsz++;
        }
        sizes = sizes_env;
    }
    double rate1 = zgemm_rate(1), rate2 = zgemm_rate(2);
    double *w = malloc(nw * sizeof *w);
    for (size_t k = 0; k < nw; k++)
        w[k] = 2.0 * M_PI * pow(50.0, nw > 1 ? (double)k / (double)(nw - 1) : 0.0);
    printf("bench_frf: m=%zu inputs, p=%zu outputs, %zu frequencies 1-50 Hz; zgemm %.2f (1 thread), "
           "%.2f (2 threads) G complex MAC/s\n",
           m, p, nw, rate1 * 1e-9, rate2 * 1e-9);
    printf("%6s %8s %8s %8s %8s %9s %8s %8s %8s %8s %8s %9s\n", "n", "plan_s", "hess_s", "eval1_s",
           "eval2_s", "direct_s", "speedup2", "floor1_s", "ratio1", "floor2_s", "ratio2", "max_relerr");
    for (size_t is = 0; is < nsz; is++) {
        size_t n = sizes[is];
        double *A = plant(n), *B = malloc(n * m * sizeof *B), *C = malloc(p * n * sizeof *C);
        rq_cplx *Cz = malloc(p * n * sizeof *Cz);
        for (size_t k = 0; k < n * m; k++) B[k] = urand();
        for (size_t k = 0; k < p * n; k++) Cz[k] = C[k] = urand();
        rq_frf_plan *pl;
        double t0 = now();
        if (rq_frf_plan_ss(n, m, p, A, n, B, n, C, p, NULL, 1, 0, &pl) != RQ_OK) return 1;
        double t_plan = now() - t0;
        /* the reduction alone (the floor's first term) */
        double *H = malloc(n * n * sizeof *H);
        memcpy(H, A, n * n * sizeof *H);
        t0 = now();
        if (rq_hess_reduce(n, 0, n - 1, H, n, 0, NULL, 1, 0, NULL, 1) != RQ_LA_OK) return 1;
        double t_hess = now() - t0;
        free(H);
        rq_cplx *G = malloc(nw * p * m * sizeof *G);
        double t_eval[2];
        /* let the BLAS threads of the reduction go idle before timing ours */
        nanosleep(&(struct timespec){0, 300000000L}, NULL);
        for (int th = 1; th <= 2; th++) { /* best of two: the machine may be shared */
            t_eval[th - 1] = HUGE_VAL;
            for (int rep = 0; rep < 2; rep++) {
                t0 = now();
                rq_status st = rq_frf_eval_many(pl, nw, w, G, p, th, NULL);
                t_eval[th - 1] = fmin(t_eval[th - 1], now() - t0);
                if (st != RQ_OK) {
                    fprintf(stderr, "bench_frf: evaluation failed (%d)\n", (int)st);
                    return 1;
                }
            }
        }
        /* direct solves on a sample */
        size_t ns = n <= 200 ? nw : n <= 1000 ? 8 : n <= 2000 ? 4 : 2;
        if (ns > nw) ns = nw;
        rq_cplx *Z = malloc(n * n * sizeof *Z), *X = malloc(n * m * sizeof *X), R[40 * 12];
        double err = 0.0, t_dir = 0.0;
        for (size_t s = 0; s < ns; s++) {
            size_t k = ns > 1 ? s * (nw - 1) / (ns - 1) : 0;
            t0 = now();
            direct(n, m, p, A, B, w[k], Z, X, Cz, R);
            t_dir += now() - t0;
            err = fmax(err, relerr(p * m, G + k * p * m, R));
        }
        t_dir *= (double)nw / (double)ns;
        double macs = (double)nw * (double)n * (double)n * (double)m;
        double floor1 = t_hess + macs / rate1, floor2 = t_hess + macs / rate2;
        double tot1 = t_plan + t_eval[0], tot2 = t_plan + t_eval[1];
        printf("%6zu %8.3f %8.3f %8.3f %8.3f %9.2f %8.1f %8.3f %8.2f %8.3f %8.2f %9.2e\n", n,
               t_plan, t_hess, t_eval[0], t_eval[1], t_dir, t_dir / tot2, floor1, tot1 / floor1,
               floor2, tot2 / floor2, err);
        printf("csv,bench_frf,n=%zu,m=%zu,p=%zu,nw=%zu,plan_s=%.4f,hess_s=%.4f,eval1_s=%.4f,"
               "eval2_s=%.4f,direct_s=%.3f,direct_sampled=%zu,speedup1=%.2f,speedup2=%.2f,"
               "floor1_s=%.4f,floor2_s=%.4f,ratio1=%.3f,ratio2=%.3f,max_relerr=%.3e\n",
               n, m, p, nw, t_plan, t_hess, t_eval[0], t_eval[1], t_dir, ns, t_dir / tot1,
               t_dir / tot2, floor1, floor2, tot1 / floor1, tot2 / floor2, err);
        fflush(stdout);
        rq_frf_plan_free(pl);
        free(A);
        free(B);
        free(C);
        free(Cz);
        free(G);
        free(Z);
        free(X);
    }
    free(w);
    return 0;
}
