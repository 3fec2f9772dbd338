/*
 * bench_frf_paths.c — the two state-space evaluation paths of runtime/frf.c
 * side by side: the Hessenberg path (balancing + reduction, then a shifted
 * Hessenberg solve per frequency) and the guarded modal path (eigenvectors
 * of A and a condition estimate of them, then O(p n m) per frequency), on
 * the seeded plants of bench_frf.c (Q L Q^T, modes 0.5-100 Hz, damping
 * 0.5-3 %; 12 inputs, 40 outputs, 200 frequencies 1-50 Hz), one thread.
 * Wall and process CPU time of each phase (the machine may be shared: CPU
 * time is the figure that survives other jobs), the largest relative
 * difference between the paths, and the path RQ_FRF_AUTO picks.
 * BENCH=smoke: n = 60; BENCH_FRF_N=1000,2000 picks the sizes.  One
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

static double now(clockid_t c)
{
    struct timespec t;
    clock_gettime(c, &t);
    return (double)t.tv_sec + 1e-9 * (double)t.tv_nsec;
}

/* Q L Q^T as in bench_frf.c. */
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

typedef struct timing {
    double plan_w, plan_c, eval_w, eval_c;
} timing;

static rq_frf_plan *run(size_t n, size_t m, size_t p, const double *A, const double *B,
                        const double *C, unsigned flags, size_t nw, const double *w, rq_cplx *G,
                        timing *t)
{
    rq_frf_plan *pl = NULL;
    double w0 = now(CLOCK_MONOTONIC), c0 = now(CLOCK_PROCESS_CPUTIME_ID);
    if (rq_frf_plan_ss(n, m, p, A, n, B, n, C, p, NULL, 1, flags, &pl) != RQ_OK) {
        fprintf(stderr, "bench_frf_paths: plan failed\n");
        exit(1);
    }
    double w1 = now(CLOCK_MONOTONIC), c1 = now(CLOCK_PROCESS_CPUTIME_ID);
    if (rq_frf_eval_many(pl, nw, w, G, p, 1, NULL) != RQ_OK) {
        fprintf(stderr, "bench_frf_paths: evaluation failed\n");
        exit(1);
    }
    t->plan_w = w1 - w0;
    t->plan_c = c1 - c0;
    t->eval_w = now(CLOCK_MONOTONIC) - w1;
    t->eval_c = now(CLOCK_PROCESS_CPUTIME_ID) - c1;
    return pl;
}

int main(void)
{
    const char *mode = getenv("BENCH"), *ns_env = getenv("BENCH_FRF_N");
    int smoke = mode && strcmp(mode, "smoke") == 0;
    size_t sizes[16], nsz = 0;
    if (ns_env && *ns_env) {
        for (const char *s = ns_env; *s && nsz < 16;) {
            char *e;
            unsigned long v = strtoul(s, &e, 10);
            if (e == s) break;
            if (v >= 4) sizes[nsz++] = v;
            s = *e == ',' ? e + 1 : e;
        }
    } else if (smoke) {
        sizes[nsz++] = 60;
    } else {
        sizes[nsz++] = 500;
        sizes[nsz++] = 1000;
        sizes[nsz++] = 2000;
    }
    const size_t m = 12, p = 40, nw = smoke ? 20 : 200;
    double *w = malloc(nw * sizeof *w);
    for (size_t k = 0; k < nw; k++)
        w[k] = 2.0 * M_PI * pow(10.0, log10(50.0) * (double)k / (double)(nw - 1));
    printf("bench_frf_paths: m=%zu, p=%zu, %zu frequencies 1-50 Hz, 1 thread; seconds wall (CPU)\n",
           m, p, nw);
    printf("%6s %17s %17s %17s %17s %10s %6s\n", "n", "hess_plan", "hess_eval", "modal_plan",
           "modal_eval", "max_rdiff", "auto");
    for (size_t s = 0; s < nsz; s++) {
        size_t n = sizes[s];
        double *A = plant(n), *B = malloc(n * m * sizeof *B), *C = malloc(p * n * sizeof *C);
        for (size_t k = 0; k < n * m; k++) B[k] = urand();
        for (size_t k = 0; k < p * n; k++) C[k] = urand();
        rq_cplx *Gh = malloc(p * m * nw * sizeof *Gh), *Gm = malloc(p * m * nw * sizeof *Gm);
        timing th, tm;
        rq_frf_plan *ph = run(n, m, p, A, B, C, 0, nw, w, Gh, &th);
        rq_frf_plan *pm = run(n, m, p, A, B, C, RQ_FRF_MODAL_FAST, nw, w, Gm, &tm);
        const char *used = rq_frf_plan_path(pm);
        double rd = 0.0;
        for (size_t k = 0; k < nw; k++) {
            double num = 0.0, den = 0.0;
            for (size_t i = 0; i < p * m; i++) {
                num = fmax(num, cabs(Gm[k * p * m + i] - Gh[k * p * m + i]));
                den = fmax(den, cabs(Gh[k * p * m + i]));
            }
            rd = fmax(rd, num / den);
        }
        rq_frf_plan *pa = NULL;
        if (rq_frf_plan_ss(n, m, p, A, n, B, n, C, p, NULL, 1, rq_frf_modal_pays(n, m, p, nw) ? RQ_FRF_MODAL_FAST : 0, &pa) != RQ_OK) exit(1);
        printf("%6zu %7.3f (%7.3f) %7.3f (%7.3f) %7.3f (%7.3f) %7.3f (%7.3f) %10.2e %6s %s\n", n,
               th.plan_w, th.plan_c, th.eval_w, th.eval_c, tm.plan_w, tm.plan_c, tm.eval_w,
               tm.eval_c, rd, rq_frf_plan_path(pa), used);
        printf("csv,bench_frf_paths,n=%zu,m=%zu,p=%zu,nw=%zu,hess_plan_s=%.4f,hess_plan_cpu_s=%.4f,"
               "hess_eval_s=%.4f,hess_eval_cpu_s=%.4f,modal_plan_s=%.4f,modal_plan_cpu_s=%.4f,"
               "modal_eval_s=%.4f,modal_eval_cpu_s=%.4f,max_rdiff=%.3e,modal_path=%s,auto_path=%s\n",
               n, m, p, nw, th.plan_w, th.plan_c, th.eval_w, th.eval_c, tm.plan_w, tm.plan_c,
               tm.eval_w, tm.eval_c, rd, used, rq_frf_plan_path(pa));
        rq_frf_plan_free(ph);
        rq_frf_plan_free(pm);
        rq_frf_plan_free(pa);
        free(A);
        free(B);
        free(C);
        free(Gh);
        free(Gm);
    }
    free(w);
    return 0;
}
