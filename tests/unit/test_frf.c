/*
 * test_frf.c — the plant frequency-response engine (runtime/frf.c): the
 * Hessenberg path against a direct dense solve, closed forms, the three plant
 * kinds against each other, thread-count independence, the same bits from
 * every kernel path (portable, AVX2, AVX-512) and their choice by RQ_KERNEL,
 * poles, frequencies on a pole, and the guarded modal form of a state space
 * (RQ_FRF_MODAL_FAST) against the Hessenberg path and the exact response of
 * plants built from known eigenvalues, with its fallback on a defective A
 * and on clustered poles.
 *
 * Tolerances: the Hessenberg path and the dense LU are both backward stable,
 * so they agree to about kappa * eps; the test plants keep kappa below ~1e4
 * (damping >= 1 %), hence 1e-10.  Closed forms of a 1-DOF oscillator are
 * matched to 1e-13.
 */
#include <stdarg.h>
#include <stddef.h>
#include <setjmp.h>
#include <stdint.h>
#include <cmocka.h>

#include <complex.h>
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "frf.h"
#include "la.h"
#include "mem.h"

/* ---- helpers ------------------------------------------------------------------- */

static uint64_t rng_state;
static void rng_seed(uint64_t s) { rng_state = s * 0x9E3779B97F4A7C15ull + 1; }
static double urand(void) /* uniform in [-1, 1) */
{
    rng_state ^= rng_state >> 12;
    rng_state ^= rng_state << 25;
    rng_state ^= rng_state >> 27;
    uint64_t x = rng_state * 0x2545F4914F6CDD1Dull;
    return (double)(x >> 11) * (2.0 / 9007199254740992.0) - 1.0;
}

static double *rmat(size_t r, size_t c)
{
    double *a = rq_malloc(r * c * sizeof *a + 1);
    for (size_t k = 0; k < r * c; k++) a[k] = urand();
    return a;
}

/* A = Q L Q^T with L block diagonal (modes f_k Hz, damping z_k) and Q a
 * product of four random Householder reflectors: dense, with known poles.
 * n even. */
static double *oscillators(size_t n, double fmin, double fmax, double zmin, double zmax)
{
    double *A = calloc(n * n, sizeof *A);
    for (size_t k = 0; k < n / 2; k++) {
        double t = (urand() + 1.0) / 2.0;
        double w = 2.0 * M_PI * fmin * pow(fmax / fmin, t);
        double z = zmin + (zmax - zmin) * (urand() + 1.0) / 2.0;
        double wd = w * sqrt(1.0 - z * z);
        size_t i = 2 * k;
        A[i + i * n] = -z * w;
        A[i + 1 + (i + 1) * n] = -z * w;
        A[i + (i + 1) * n] = wd;
        A[i + 1 + i * n] = -wd;
    }
    double *v = malloc(n * sizeof *v), *y = malloc(n * sizeof *y);
    for (int h = 0; h < 4; h++) {
        double nv = 0.0;
        for (size_t i = 0; i < n; i++) {
            v[i] = urand();
            nv += v[i] * v[i];
        }
        for (size_t i = 0; i < n; i++) v[i] /= sqrt(nv);
        /* A := (I - 2vv^T) A (I - 2vv^T) */
        for (size_t j = 0; j < n; j++) { /* rows */
            double s = 0.0;
            for (size_t i = 0; i < n; i++) s += v[i] * A[i + j * n];
            for (size_t i = 0; i < n; i++) A[i + j * n] -= 2.0 * v[i] * s;
        }
        for (size_t i = 0; i < n; i++) y[i] = 0.0;
        for (size_t j = 0; j < n; j++)
            for (size_t i = 0; i < n; i++) y[i] += A[i + j * n] * v[j];
        for (size_t j = 0; j < n; j++)
            for (size_t i = 0; i < n; i++) A[i + j * n] -= 2.0 * y[i] * v[j];
    }
    free(v);
    free(y);
    return A;
}

/* Reference: G = C (jwI - A)^-1 B + D by a dense complex LU. */
static int direct_ss(size_t n, size_t m, size_t p, const double *A, const double *B,
                     const double *C, const double *D, double w, rq_cplx *G)
{
    rq_cplx *Z = malloc(n * n * sizeof *Z), *X = malloc(n * m * sizeof *X);
    for (size_t j = 0; j < n; j++)
        for (size_t i = 0; i < n; i++) Z[i + j * n] = (i == j ? I * w : 0.0) - A[i + j * n];
    for (size_t k = 0; k < n * m; k++) X[k] = B[k];
    rq_zlu lu;
    rq_la_err e = rq_zlu_factor(&lu, n, Z, n);
    if (e == RQ_LA_OK) e = rq_zlu_solve(&lu, m, X, n);
    rq_zlu_free(&lu);
    for (size_t r = 0; r < m; r++)
        for (size_t o = 0; o < p; o++) {
            rq_cplx s = D ? D[o + r * p] : 0.0;
            for (size_t i = 0; i < n; i++) s += C[o + i * p] * X[i + r * n];
            G[o + r * p] = s;
        }
    free(Z);
    free(X);
    return e == RQ_LA_OK;
}

/* max |a - b| / max |b| over a p-by-m block. */
static double relerr(size_t p, size_t m, const rq_cplx *a, const rq_cplx *b)
{
    double num = 0.0, den = 0.0;
    for (size_t k = 0; k < p * m; k++) {
        if (cabs(a[k] - b[k]) > num) num = cabs(a[k] - b[k]);
        if (cabs(b[k]) > den) den = cabs(b[k]);
    }
    return den > 0.0 ? num / den : num;
}

static double *logspace(size_t nw, double f0, double f1)
{
    double *w = malloc(nw * sizeof *w);
    for (size_t k = 0; k < nw; k++)
        w[k] = 2.0 * M_PI * f0 * pow(f1 / f0, nw > 1 ? (double)k / (double)(nw - 1) : 0.0);
    return w;
}

static int all_finite(size_t k, const rq_cplx *G)
{
    for (size_t i = 0; i < k; i++)
        if (!isfinite(creal(G[i])) || !isfinite(cimag(G[i]))) return 0;
    return 1;
}

/* ---- state space ------------------------------------------------------------------ */

static double check_ss_vs_direct(size_t n, size_t m, size_t p, const double *A, unsigned flags,
                                 size_t nw, const double *w)
{
    double *B = rmat(n, m), *C = rmat(p, n), *D = rmat(p, m);
    rq_frf_plan *pl;
    assert_int_equal(rq_frf_plan_ss(n, m, p, A, n, B, n, C, p, D, p, flags, &pl), RQ_OK);
    rq_cplx *G = malloc(nw * p * m * sizeof *G), *R = malloc(p * m * sizeof *R);
    double *rc = malloc(nw * sizeof *rc);
    assert_int_equal(rq_frf_eval_many(pl, nw, w, G, p, 2, rc), RQ_OK);
    double worst = 0.0;
    for (size_t k = 0; k < nw; k++) {
        assert_true(direct_ss(n, m, p, A, B, C, D, w[k], R));
        double e = relerr(p, m, G + k * p * m, R);
        if (e > worst) worst = e;
        assert_true(rc[k] >= RQ_FRF_RCOND_MIN && rc[k] <= 1.0);
    }
    rq_frf_plan_free(pl);
    rq_free(B);
    rq_free(C);
    rq_free(D);
    free(G);
    free(R);
    free(rc);
    return worst;
}

static void test_ss_vs_direct(void **state)
{
    (void)state;
    rng_seed(1);
    size_t n = 80, m = 3, p = 5, nw = 40;
    double *A = oscillators(n, 0.5, 80.0, 0.01, 0.05);
    double *w = logspace(nw, 0.3, 100.0);
    const unsigned fl[] = {0, RQ_FRF_NO_BALANCE, RQ_FRF_PORTABLE,
                           RQ_FRF_PORTABLE | RQ_FRF_NO_BALANCE, RQ_FRF_NO_AVX512};
    for (size_t i = 0; i < sizeof fl / sizeof *fl; i++) {
        double e = check_ss_vs_direct(n, m, p, A, fl[i], nw, w);
        print_message("ss n=%zu flags=%u: max rel err vs dense LU %.2e\n", n, fl[i], e);
        assert_true(e <= 1e-10);
    }
    /* A random dense stable matrix, odd n and many inputs (several panels). */
    size_t n2 = 67, m2 = 21, p2 = 2;
    double *A2 = rmat(n2, n2);
    for (size_t i = 0; i < n2 * n2; i++) A2[i] /= sqrt((double)n2);
    for (size_t i = 0; i < n2; i++) A2[i + i * n2] -= 1.5;
    double *w2 = logspace(9, 0.01, 3.0);
    double e = check_ss_vs_direct(n2, m2, p2, A2, 0, 9, w2);
    print_message("ss random n=%zu m=%zu: max rel err %.2e\n", n2, m2, e);
    assert_true(e <= 1e-10);
    e = check_ss_vs_direct(n2, m2, p2, A2, RQ_FRF_PORTABLE, 9, w2);
    assert_true(e <= 1e-10);
    e = check_ss_vs_direct(n2, m2, p2, A2, RQ_FRF_NO_AVX512, 9, w2);
    assert_true(e <= 1e-10);
    free(A);
    free(w);
    rq_free(A2);
    free(w2);
}

/* The condition estimate against LAPACK's (zgecon on j omega I - A in the
 * infinity norm; the Hessenberg form is orthogonally similar, so the norms
 * differ by a factor n at most), sweeping through a resonance of damping
 * 0.1 %. */
static void test_rcond_estimate(void **state)
{
    (void)state;
    rng_seed(9);
    size_t n = 40;
    double *A = oscillators(n, 1.0, 20.0, 0.001, 0.001), *B = rmat(n, 2), *C = rmat(2, n);
    rq_frf_plan *pl;
    assert_int_equal(rq_frf_plan_ss(n, 2, 2, A, n, B, n, C, 2, NULL, 1, RQ_FRF_NO_BALANCE, &pl),
                     RQ_OK);
    /* the first mode's frequency, from the block placed at states 0, 1 before mixing */
    size_t np;
    double *re, *im;
    assert_int_equal(rq_frf_plan_poles(pl, &np, &re, &im), RQ_OK);
    double wr = 0.0;
    for (size_t k = 0; k < np; k++)
        if (im[k] > wr) wr = im[k];
    double lo = HUGE_VAL, hi = 0.0;
    for (int i = -20; i <= 20; i++) {
        double w = wr * (1.0 + 0.0005 * i);
        rq_cplx G[4], *Z = malloc(n * n * sizeof *Z);
        double rc;
        assert_int_equal(rq_frf_eval(pl, w, G, 2, &rc), RQ_OK);
        /* the transpose: its 1-norm condition is the infinity-norm one of Z */
        for (size_t j = 0; j < n; j++)
            for (size_t k = 0; k < n; k++) Z[j + k * n] = (k == j ? I * w : 0.0) - A[k + j * n];
        rq_zlu lu;
        assert_int_equal(rq_zlu_factor(&lu, n, Z, n), RQ_LA_OK);
        double ratio = rc / lu.rcond;
        rq_zlu_free(&lu);
        free(Z);
        if (ratio < lo) lo = ratio;
        if (ratio > hi) hi = ratio;
    }
    print_message("rcond estimate / zgecon through a resonance: %.2f .. %.2f\n", lo, hi);
    assert_true(lo >= 1.0 / (double)n && hi <= (double)n);
    rq_free(re);
    rq_free(im);
    rq_frf_plan_free(pl);
    free(A);
    rq_free(B);
    rq_free(C);
}

/* Block upper triangular A with decoupled states: the balancing permutes
 * (ilo > 0, ihi < n-1) and the permutation must be undone on B and C. */
static void test_ss_reducible(void **state)
{
    (void)state;
    rng_seed(2);
    size_t n = 30, m = 2, p = 3;
    double *A = oscillators(n, 1.0, 20.0, 0.02, 0.1);
    for (size_t j = 0; j < n; j++) A[3 + j * n] = j == 3 ? -7.0 : 0.0;    /* row 3: eigenvalue -7 */
    for (size_t i = 0; i < n; i++) A[i + 11 * n] = i == 11 ? -0.25 : 0.0; /* column 11 */
    /* bad scaling: A := S^-1 A S, S = diag(10^(-3..3)) */
    for (size_t j = 0; j < n; j++)
        for (size_t i = 0; i < n; i++)
            A[i + j * n] *= pow(10.0, 3.0 * (double)((int)(j % 7) - (int)(i % 7)) / 3.0);
    double *w = logspace(15, 0.5, 30.0);
    double e = check_ss_vs_direct(n, m, p, A, 0, 15, w);
    print_message("ss reducible + badly scaled: max rel err %.2e\n", e);
    assert_true(e <= 1e-10);
    free(A);
    free(w);
}

/* m x'' + c x' + k x = f: displacement and acceleration per unit force. */
static void test_oscillator_closed_form(void **state)
{
    (void)state;
    double mass = 2.5, c = 3.0, k = 4.0e4;
    double A[4] = {0.0, -k / mass, 1.0, -c / mass}, B[2] = {0.0, 1.0 / mass};
    double C[4] = {1.0, -k / mass, 0.0, -c / mass}, D[2] = {0.0, 1.0 / mass};
    rq_frf_plan *pl;
    assert_int_equal(rq_frf_plan_ss(2, 1, 2, A, 2, B, 2, C, 2, D, 2, 0, &pl), RQ_OK);
    double worst0 = 0.0, worst1 = 0.0;
    for (int i = 0; i < 50; i++) {
        double w = 2.0 * M_PI * 0.1 * pow(1000.0, i / 49.0);
        rq_cplx G[2], h = 1.0 / (k - mass * w * w + I * c * w);
        double rc;
        assert_int_equal(rq_frf_eval(pl, w, G, 2, &rc), RQ_OK);
        double e0 = cabs(G[0] - h) / cabs(h);
        /* a = (f - c v - k x) / m cancels below resonance: scale the error by
         * the size of the terms, |f / m|, instead of the result */
        double e1 = cabs(G[1] + w * w * h) / fmax(cabs(w * w * h), 1.0 / mass);
        if (e0 > worst0) worst0 = e0;
        if (e1 > worst1) worst1 = e1;
    }
    print_message("1-DOF closed form: displacement %.2e, acceleration %.2e (of |f/m|)\n", worst0,
                  worst1);
    assert_true(worst0 <= 1e-13);
    assert_true(worst1 <= 1e-13);
    rq_frf_plan_free(pl);
}

/* ---- second order and modal ------------------------------------------------------------ */

/* Random symmetric positive definite n-by-n: R R^T / n + s I. */
static double *spd(size_t n, double s)
{
    double *R = rmat(n, n), *S = rq_malloc(n * n * sizeof *S);
    for (size_t j = 0; j < n; j++)
        for (size_t i = 0; i < n; i++) {
            double t = 0.0;
            for (size_t k = 0; k < n; k++) t += R[i + k * n] * R[j + k * n];
            S[i + j * n] = t / (double)n + (i == j ? s : 0.0);
        }
    rq_free(R);
    return S;
}

static void test_mck_vs_ss(void **state)
{
    (void)state;
    rng_seed(3);
    size_t n = 25, m = 2, p = 4, N = 50, nw = 30;
    double *M = spd(n, 1.0), *K = spd(n, 0.5), *Cv = spd(n, 0.01);
    for (size_t i = 0; i < n * n; i++) K[i] *= 4.0e3;
    double *Bf = rmat(n, m), *Cd = rmat(p, n);
    /* the state space by hand: x = (q, q') */
    double *A = calloc(N * N, sizeof *A), *B = calloc(N * m, sizeof *B);
    double *C = calloc(p * N, sizeof *C);
    double *Mi = calloc(n * n, sizeof *Mi);
    for (size_t i = 0; i < n; i++) Mi[i + i * n] = 1.0;
    rq_lu lu;
    assert_int_equal(rq_lu_factor(&lu, n, M, n), RQ_LA_OK);
    assert_int_equal(rq_lu_solve(&lu, 0, n, Mi, n), RQ_LA_OK);
    rq_lu_free(&lu);
    for (size_t i = 0; i < n; i++) {
        A[i + (n + i) * N] = 1.0;
        for (size_t j = 0; j < n; j++) {
            double sk = 0.0, sc = 0.0;
            for (size_t l = 0; l < n; l++) {
                sk += Mi[i + l * n] * K[l + j * n];
                sc += Mi[i + l * n] * Cv[l + j * n];
            }
            A[n + i + j * N] = -sk;
            A[n + i + (n + j) * N] = -sc;
        }
        for (size_t r = 0; r < m; r++) {
            double s = 0.0;
            for (size_t l = 0; l < n; l++) s += Mi[i + l * n] * Bf[l + r * n];
            B[n + i + r * N] = s;
        }
        for (size_t o = 0; o < p; o++) C[o + i * p] = Cd[o + i * p];
    }
    double *w = logspace(nw, 0.5, 40.0);
    rq_frf_plan *pm, *ps, *pf;
    assert_int_equal(rq_frf_plan_mck(n, m, p, M, Cv, K, n, Bf, n, Cd, p, 0, &pm), RQ_OK);
    assert_int_equal(rq_frf_plan_mck(n, m, p, M, Cv, K, n, Bf, n, Cd, p, RQ_FRF_MCK_FIRST_ORDER,
                                     &pf),
                     RQ_OK);
    assert_int_equal(rq_frf_plan_ss(N, m, p, A, N, B, N, C, p, NULL, 1, 0, &ps), RQ_OK);
    assert_int_equal(rq_frf_plan_kind(pf), RQ_FRF_MCK);
    size_t blk = p * m;
    rq_cplx *Gm = malloc(nw * blk * sizeof *Gm), *Gs = malloc(nw * blk * sizeof *Gs);
    rq_cplx *Gf = malloc(nw * blk * sizeof *Gf);
    assert_int_equal(rq_frf_eval_many(pm, nw, w, Gm, p, 1, NULL), RQ_OK);
    assert_int_equal(rq_frf_eval_many(ps, nw, w, Gs, p, 2, NULL), RQ_OK);
    assert_int_equal(rq_frf_eval_many(pf, nw, w, Gf, p, 2, NULL), RQ_OK);
    double e1 = 0.0, e2 = 0.0;
    for (size_t k = 0; k < nw; k++) {
        double a = relerr(p, m, Gs + k * blk, Gm + k * blk), b = relerr(p, m, Gf + k * blk, Gm + k * blk);
        if (a > e1) e1 = a;
        if (b > e2) e2 = b;
    }
    print_message("mck dense vs hand-made state space: %.2e; vs first-order plan: %.2e\n", e1, e2);
    assert_true(e1 <= 1e-10);
    assert_true(e2 <= 1e-10);
    /* poles of the pencil = eigenvalues of A */
    size_t np;
    double *re, *im;
    assert_int_equal(rq_frf_plan_poles(pm, &np, &re, &im), RQ_OK);
    assert_int_equal(np, N);
    double *er = malloc(N * sizeof *er), *ei = malloc(N * sizeof *ei);
    assert_int_equal(rq_frf_ss_poles(N, A, N, er, ei), RQ_OK);
    for (size_t k = 0; k < N; k++) { /* every pole of the pencil is an eigenvalue of A */
        double best = HUGE_VAL;
        for (size_t l = 0; l < N; l++) {
            double d = hypot(re[k] - er[l], im[k] - ei[l]);
            if (d < best) best = d;
        }
        assert_true(best <= 1e-8 * hypot(re[k], im[k]));
    }
    rq_free(re);
    rq_free(im);
    free(er);
    free(ei);
    rq_frf_plan_free(pm);
    rq_frf_plan_free(ps);
    rq_frf_plan_free(pf);
    free(Gm);
    free(Gs);
    free(Gf);
    free(A);
    free(B);
    free(C);
    free(Mi);
    free(w);
    rq_free(M);
    rq_free(K);
    rq_free(Cv);
    rq_free(Bf);
    rq_free(Cd);
}

/* Proportionally damped system built from its modes: M = Phi^-T diag(mu)
 * Phi^-1, K = Phi^-T diag(mu w^2) Phi^-1, Cv = Phi^-T diag(2 mu z w) Phi^-1,
 * so (K + jw Cv - w^2 M)^-1 = Phi diag(1 / (mu (w_k^2 - w^2 + 2j z w_k w))) Phi^T.
 * One rigid-body mode and some undamped ones. */
static void test_modal_vs_mck(void **state)
{
    (void)state;
    rng_seed(4);
    size_t n = 12, m = 3, p = 2, nw = 25;
    double *Phi = rmat(n, n), *Pi = calloc(n * n, sizeof *Pi);
    for (size_t i = 0; i < n; i++) Phi[i + i * n] += 3.0; /* well conditioned */
    for (size_t i = 0; i < n; i++) Pi[i + i * n] = 1.0;
    rq_lu lu;
    assert_int_equal(rq_lu_factor(&lu, n, Phi, n), RQ_LA_OK);
    assert_int_equal(rq_lu_solve(&lu, 0, n, Pi, n), RQ_LA_OK);
    rq_lu_free(&lu);
    double f[12], z[12], mu[12];
    for (size_t k = 0; k < n; k++) {
        f[k] = k == 0 ? 0.0 : 1.0 + 3.0 * (double)k;
        z[k] = k % 3 == 1 ? 0.0 : 0.02 + 0.01 * (double)k;
        mu[k] = 1.0 + 0.5 * (double)k;
    }
    double *M = calloc(n * n, sizeof *M), *K = calloc(n * n, sizeof *K), *Cv = calloc(n * n, sizeof *Cv);
    for (size_t i = 0; i < n; i++)
        for (size_t j = 0; j < n; j++)
            for (size_t k = 0; k < n; k++) {
                double wk = 2.0 * M_PI * f[k], t = Pi[k + i * n] * Pi[k + j * n];
                M[i + j * n] += t * mu[k];
                K[i + j * n] += t * mu[k] * wk * wk;
                Cv[i + j * n] += t * 2.0 * mu[k] * z[k] * wk;
            }
    double *Bf = rmat(n, m), *Cd = rmat(p, n);
    double *Pin = calloc(m * n, sizeof *Pin), *Pout = calloc(p * n, sizeof *Pout);
    for (size_t k = 0; k < n; k++) {
        for (size_t r = 0; r < m; r++)
            for (size_t i = 0; i < n; i++) Pin[r + k * m] += Bf[i + r * n] * Phi[i + k * n];
        for (size_t o = 0; o < p; o++)
            for (size_t i = 0; i < n; i++) Pout[o + k * p] += Cd[o + i * p] * Phi[i + k * n];
    }
    double *w = logspace(nw, 0.7, 45.0);
    rq_frf_plan *pm, *pd;
    assert_int_equal(rq_frf_plan_modal(n, m, p, f, z, mu, Pin, m, Pout, p, 0, &pd), RQ_OK);
    assert_int_equal(rq_frf_plan_mck(n, m, p, M, Cv, K, n, Bf, n, Cd, p, 0, &pm), RQ_OK);
    size_t blk = p * m;
    rq_cplx *G1 = malloc(nw * blk * sizeof *G1), *G2 = malloc(nw * blk * sizeof *G2);
    assert_int_equal(rq_frf_eval_many(pd, nw, w, G1, p, 2, NULL), RQ_OK);
    assert_int_equal(rq_frf_eval_many(pm, nw, w, G2, p, 2, NULL), RQ_OK);
    double worst = 0.0;
    for (size_t k = 0; k < nw; k++) {
        double e = relerr(p, m, G1 + k * blk, G2 + k * blk);
        if (e > worst) worst = e;
    }
    print_message("modal vs mck (rigid + undamped + proportional): %.2e\n", worst);
    assert_true(worst <= 1e-10);
    /* the modal poles, and a report: the rigid-body pair and undamped ones are marginal */
    size_t np, nn;
    double *re, *im;
    rq_frf_pole_note *notes;
    assert_int_equal(rq_frf_plan_poles(pd, &np, &re, &im), RQ_OK);
    assert_int_equal(np, 2 * n);
    assert_true(re[0] == 0.0 && im[0] == 0.0 && re[1] == 0.0 && im[1] == 0.0);
    assert_true(fabs(im[2] - 2.0 * M_PI * 4.0 * sqrt(1 - z[1] * z[1])) < 1e-12);
    assert_int_equal(rq_frf_pole_report(np, re, im, 0, NULL, 0.05, 1e-9, &nn, &notes), RQ_OK);
    size_t marg = 0;
    for (size_t k = 0; k < nn; k++)
        if (notes[k].flags & RQ_POLE_MARGINAL) marg++;
    assert_int_equal(marg, 2 + 4); /* both rigid-body poles (im = 0) and 4 undamped modes */
    rq_free(notes);
    rq_free(re);
    rq_free(im);
    rq_frf_plan_free(pm);
    rq_frf_plan_free(pd);
    free(G1);
    free(G2);
    free(w);
    rq_free(Phi);
    free(Pi);
    free(M);
    free(K);
    free(Cv);
    rq_free(Bf);
    rq_free(Cd);
    free(Pin);
    free(Pout);
}

/* ---- threads ------------------------------------------------------------------------ */

static void same_for_threads(const rq_frf_plan *pl, size_t nw, const double *w, size_t blk,
                             size_t p)
{
    rq_cplx *G[3];
    double *rc[3];
    for (int t = 0; t < 3; t++) {
        G[t] = malloc(nw * blk * sizeof **G);
        rc[t] = malloc(nw * sizeof **rc);
        memset(G[t], 0xA5, nw * blk * sizeof **G);
        assert_int_equal(rq_frf_eval_many(pl, nw, w, G[t], p, t + 1, rc[t]), RQ_OK);
    }
    assert_memory_equal(G[0], G[1], nw * blk * sizeof **G);
    assert_memory_equal(G[0], G[2], nw * blk * sizeof **G);
    assert_memory_equal(rc[0], rc[1], nw * sizeof **rc);
    assert_memory_equal(rc[0], rc[2], nw * sizeof **rc);
    /* and the same as one frequency at a time */
    rq_cplx *g = malloc(blk * sizeof *g);
    for (size_t k = 0; k < nw; k += 7) {
        double r;
        assert_int_equal(rq_frf_eval(pl, w[k], g, p, &r), RQ_OK);
        assert_memory_equal(g, G[0] + k * blk, blk * sizeof *g);
        assert_memory_equal(&r, &rc[0][k], sizeof r);
    }
    free(g);
    for (int t = 0; t < 3; t++) {
        free(G[t]);
        free(rc[t]);
    }
}

static void test_threads_bitwise(void **state)
{
    (void)state;
    rng_seed(5);
    size_t n = 150, m = 12, p = 7, nw = 37;
    double *A = oscillators(n, 0.5, 60.0, 0.01, 0.03);
    double *B = rmat(n, m), *C = rmat(p, n);
    double *w = logspace(nw, 1.0, 50.0);
    rq_frf_plan *pl;
    assert_int_equal(rq_frf_plan_ss(n, m, p, A, n, B, n, C, p, NULL, 1, 0, &pl), RQ_OK);
    same_for_threads(pl, nw, w, p * m, p);
    rq_frf_plan_free(pl);
    size_t nd = 30;
    double *M = spd(nd, 1.0), *K = spd(nd, 1.0), *Bf = rmat(nd, m), *Cd = rmat(p, nd);
    for (size_t i = 0; i < nd * nd; i++) K[i] *= 1e4;
    assert_int_equal(rq_frf_plan_mck(nd, m, p, M, NULL, K, nd, Bf, nd, Cd, p, 0, &pl), RQ_OK);
    /* (undamped: keep clear of its poles by using damped-looking points is not needed,
     * frequencies between resonances are fine) */
    double wm[5] = {3.1, 7.7, 12.9, 18.3, 25.0};
    same_for_threads(pl, 5, wm, p * m, p);
    rq_frf_plan_free(pl);
    free(A);
    rq_free(B);
    rq_free(C);
    free(w);
    rq_free(M);
    rq_free(K);
    rq_free(Bf);
    rq_free(Cd);
}

/* ---- kernel paths ---------------------------------------------------------------------- */

/* The kernel paths this CPU has, as plan flags: portable always, then AVX2
 * and AVX-512 when present (the flags of a path the CPU lacks would give a
 * path already listed). */
static size_t kernel_paths(unsigned fl[3], const char *name[3])
{
    const unsigned cand[3] = {RQ_FRF_PORTABLE, RQ_FRF_NO_AVX512, 0};
    double A = -1.0, B = 1.0, C = 1.0;
    size_t k = 0;
    for (int i = 0; i < 3; i++) {
        rq_frf_plan *pl;
        assert_int_equal(rq_frf_plan_ss(1, 1, 1, &A, 1, &B, 1, &C, 1, NULL, 1, cand[i], &pl), RQ_OK);
        const char *nm = rq_frf_plan_kernels(pl);
        rq_frf_plan_free(pl);
        if (k == 0 || strcmp(nm, name[k - 1]) != 0) {
            fl[k] = cand[i];
            name[k++] = nm;
        }
    }
    return k;
}

/* G and rcond of one plant at nw frequencies on every path: the same bytes
 * (the kernels perform the same fused operations in the same order), the
 * statuses too.  Returns the number of paths compared. */
static size_t same_on_paths(size_t n, size_t m, size_t p, const double *A, const double *B,
                            const double *C, const double *D, size_t nw, const double *w)
{
    unsigned fl[3];
    const char *name[3];
    size_t np = kernel_paths(fl, name), blk = p * m;
    rq_cplx *G[3] = {NULL, NULL, NULL};
    double *rc[3] = {NULL, NULL, NULL};
    rq_status st[3] = {RQ_OK, RQ_OK, RQ_OK};
    for (size_t k = 0; k < np; k++) {
        rq_frf_plan *pl;
        assert_int_equal(rq_frf_plan_ss(n, m, p, A, n, B, n, C, p, D, p, fl[k], &pl), RQ_OK);
        assert_string_equal(rq_frf_plan_kernels(pl), name[k]);
        G[k] = malloc(nw * blk * sizeof **G);
        rc[k] = malloc(nw * sizeof **rc);
        memset(G[k], 0xA5, nw * blk * sizeof **G);
        st[k] = rq_frf_eval_many(pl, nw, w, G[k], p, 2, rc[k]);
        rq_frf_plan_free(pl);
    }
    assert_int_equal(st[0], RQ_OK);
    assert_true(all_finite(nw * blk, G[0]));
    for (size_t k = 1; k < np; k++) {
        assert_int_equal(st[k], st[0]);
        assert_memory_equal(G[k], G[0], nw * blk * sizeof **G);
        assert_memory_equal(rc[k], rc[0], nw * sizeof **rc);
    }
    for (size_t k = 0; k < np; k++) {
        free(G[k]);
        free(rc[k]);
    }
    return np;
}

static void test_kernels_bitwise(void **state)
{
    (void)state;
    rng_seed(11);
    /* m = 1, 3, 4, 5, 12, 13: mp = round4(m) = 4, 4, 4, 8, 12, 16, so one to
     * four vector panels of the AVX kernels and the padding columns, the
     * estimator in the first padding column or (m = 4, 12: no padding) in
     * vectors of its own, its kernel's 16- and 8-row blocks and tail; n = 520, 61
     * and 7 put the elimination's vector tails at every offset (j runs over
     * 1..n-1) and 520 spans many blocks of RQ_FRF_NB; the block update takes a
     * complex R, G = (C Q) X a real one; with and without D. */
    const size_t ms[] = {1, 3, 4, 5, 12, 13};
    struct { size_t n, p; int dense; } pl[] = {{520, 6, 0}, {61, 5, 1}, {7, 3, 1}};
    size_t nw = 5, paths = 0;
    double *w = logspace(nw, 0.7, 60.0);
    for (size_t c = 0; c < sizeof pl / sizeof *pl; c++) {
        size_t n = pl[c].n, p = pl[c].p;
        double *A;
        if (pl[c].dense) {
            A = rmat(n, n);
            for (size_t i = 0; i < n * n; i++) A[i] /= sqrt((double)n);
            for (size_t i = 0; i < n; i++) A[i + i * n] -= 1.5;
        } else {
            A = oscillators(n, 0.5, 80.0, 0.01, 0.04);
        }
        for (size_t k = 0; k < sizeof ms / sizeof *ms; k++) {
            size_t m = ms[k];
            double *B = rmat(n, m), *C = rmat(p, n), *D = rmat(p, m);
            paths = same_on_paths(n, m, p, A, B, C, k % 2 ? D : NULL, nw, w);
            rq_free(B);
            rq_free(C);
            rq_free(D);
        }
        if (pl[c].dense) rq_free(A);
        else free(A);
    }
    print_message("kernels: %zu paths on this CPU give the same bits\n", paths);
    free(w);
}

/* RQ_KERNEL picks the kernels of each new plan; a path the CPU lacks gives
 * the best it has; anything else is auto.  The flags still win. */
static void test_kernel_env(void **state)
{
    (void)state;
    unsigned fl[3];
    const char *name[3];
    size_t np = kernel_paths(fl, name);
    const char *best = name[np - 1];
    struct { const char *env, *want; unsigned flags; } cs[] = {
        {"portable", "portable", 0}, {"avx2", np > 1 ? "avx2" : "portable", 0},
        {"avx512", best, 0},         {"auto", best, 0},
        {"fast", best, 0},           {NULL, best, 0},
        {"avx512", "portable", RQ_FRF_PORTABLE}, {"auto", np > 1 ? "avx2" : "portable", RQ_FRF_NO_AVX512},
    };
    double A = -1.0, B = 1.0, C = 1.0;
    for (size_t i = 0; i < sizeof cs / sizeof *cs; i++) {
        if (cs[i].env) assert_int_equal(setenv("RQ_KERNEL", cs[i].env, 1), 0);
        else assert_int_equal(unsetenv("RQ_KERNEL"), 0);
        rq_frf_plan *pl;
        assert_int_equal(rq_frf_plan_ss(1, 1, 1, &A, 1, &B, 1, &C, 1, NULL, 1, cs[i].flags, &pl), RQ_OK);
        assert_string_equal(rq_frf_plan_kernels(pl), cs[i].want);
        rq_frf_plan_free(pl);
    }
    unsetenv("RQ_KERNEL");
}

/* ---- poles --------------------------------------------------------------------------- */

static void test_on_pole(void **state)
{
    (void)state;
    /* undamped 1-DOF, k/m = (2 pi 3.7)^2: at its natural frequency */
    double w0 = 2.0 * M_PI * 3.7, A[4] = {0.0, -w0 * w0, 1.0, 0.0}, B[2] = {0.0, 1.0};
    double C[2] = {1.0, 0.0};
    rq_frf_plan *pl;
    assert_int_equal(rq_frf_plan_ss(2, 1, 1, A, 2, B, 2, C, 1, NULL, 1, 0, &pl), RQ_OK);
    rq_cplx G[4] = {1, 1, 1, 1};
    double rc = 1.0;
    assert_int_equal(rq_frf_eval(pl, w0, G, 1, &rc), RQ_ERR_NUMERIC);
    print_message("ss on an undamped pole: rcond %.2e\n", rc);
    assert_true(rc < RQ_FRF_RCOND_MIN);
    assert_true(G[0] == 0.0);
    double ws[3] = {w0 * 0.5, w0, w0 * 2.0}, rcs[3];
    assert_int_equal(rq_frf_eval_many(pl, 3, ws, G, 1, 2, rcs), RQ_ERR_NUMERIC);
    assert_true(all_finite(3, G));
    assert_true(G[1] == 0.0);
    assert_true(cabs(G[0] - 1.0 / (w0 * w0 * 0.75)) < 1e-12 * cabs(G[0]));
    assert_true(rcs[0] > 1e-3 && rcs[2] > 1e-3 && rcs[1] < RQ_FRF_RCOND_MIN);
    rq_frf_plan_free(pl);

    /* a pole inside a larger plant: one undamped pair among damped ones */
    rng_seed(6);
    size_t n = 40;
    double *Ab = oscillators(n, 1.0, 30.0, 0.02, 0.05);
    double *Bb = rmat(n, 2), *Cb = rmat(3, n);
    /* undamped pair at 5 Hz on states 0,1 (coupled one way into the rest) */
    double wp = 2.0 * M_PI * 5.0;
    for (size_t j = 0; j < n; j++) Ab[0 + j * n] = Ab[1 + j * n] = 0.0;
    Ab[0 + 1 * n] = wp;
    Ab[1 + 0 * n] = -wp;
    assert_int_equal(rq_frf_plan_ss(n, 2, 3, Ab, n, Bb, n, Cb, 3, NULL, 1, 0, &pl), RQ_OK);
    rq_cplx Gb[6];
    assert_int_equal(rq_frf_eval(pl, wp, Gb, 3, &rc), RQ_ERR_NUMERIC);
    print_message("ss n=%zu on an embedded undamped pole: rcond %.2e\n", n, rc);
    assert_true(all_finite(6, Gb));
    assert_int_equal(rq_frf_eval(pl, wp * 1.01, Gb, 3, &rc), RQ_OK);
    assert_true(rc > 1e-6);
    rq_frf_plan_free(pl);
    free(Ab);
    rq_free(Bb);
    rq_free(Cb);

    /* modal, undamped mode and a rigid-body mode at w = 0 */
    double f[2] = {0.0, 2.0}, z[2] = {0.0, 0.0}, mu[2] = {1.0, 1.0}, phi[2] = {1.0, 1.0};
    assert_int_equal(rq_frf_plan_modal(2, 1, 1, f, z, mu, phi, 1, phi, 1, 0, &pl), RQ_OK);
    assert_int_equal(rq_frf_eval(pl, 2.0 * M_PI * 2.0, G, 1, &rc), RQ_ERR_NUMERIC);
    assert_true(rc == 0.0 && G[0] == 0.0);
    assert_int_equal(rq_frf_eval(pl, 0.0, G, 1, &rc), RQ_ERR_NUMERIC);
    assert_int_equal(rq_frf_eval(pl, 1.0, G, 1, &rc), RQ_OK);
    rq_frf_plan_free(pl);

    /* mck, K - w^2 M exactly zero */
    double Mm = 1.0, Kk = 4.0, Bf = 1.0, Cd = 1.0;
    assert_int_equal(rq_frf_plan_mck(1, 1, 1, &Mm, NULL, &Kk, 1, &Bf, 1, &Cd, 1, 0, &pl), RQ_OK);
    assert_int_equal(rq_frf_eval(pl, 2.0, G, 1, &rc), RQ_ERR_NUMERIC);
    assert_true(rc == 0.0 && G[0] == 0.0);
    assert_int_equal(rq_frf_eval(pl, 1.0, G, 1, &rc), RQ_OK);
    assert_true(cabs(G[0] - 1.0 / 3.0) < 1e-15);
    rq_frf_plan_free(pl);
}

/* A free flying vehicle: rigid-body (zero) poles and an unstable
 * flight-mechanics pair are reported, the forced response still evaluates. */
static void test_unstable_reported(void **state)
{
    (void)state;
    rng_seed(7);
    size_t n = 20;
    double *A = oscillators(n, 2.0, 30.0, 0.02, 0.05);
    /* states 0,1: rigid body (double integrator); 2,3: pair 0.05 +- 0.3j */
    for (size_t j = 0; j < n; j++)
        for (size_t i = 0; i < 4; i++) A[i + j * n] = 0.0;
    A[0 + 1 * n] = 1.0;
    A[2 + 2 * n] = 0.05;
    A[3 + 3 * n] = 0.05;
    A[2 + 3 * n] = 0.3;
    A[3 + 2 * n] = -0.3;
    double *B = rmat(n, 2), *C = rmat(2, n);
    rq_frf_plan *pl;
    assert_int_equal(rq_frf_plan_ss(n, 2, 2, A, n, B, n, C, 2, NULL, 1, 0, &pl), RQ_OK);
    double *w = logspace(10, 1.0, 40.0);
    rq_cplx G[40];
    double e = check_ss_vs_direct(n, 2, 2, A, 0, 10, w);
    assert_true(e <= 1e-10);
    assert_int_equal(rq_frf_eval_many(pl, 10, w, G, 2, 0, NULL), RQ_OK);
    size_t np, nn;
    double *re, *im;
    assert_int_equal(rq_frf_plan_poles(pl, &np, &re, &im), RQ_OK);
    assert_int_equal(np, n);
    rq_frf_pole_note *notes;
    double wn[1] = {2.0 * M_PI * 2.0};
    assert_int_equal(rq_frf_pole_report(np, re, im, 1, wn, 0.5, 1e-6, &nn, &notes), RQ_OK);
    size_t unst = 0, marg = 0;
    for (size_t k = 0; k < nn; k++) {
        if (notes[k].flags & RQ_POLE_UNSTABLE) {
            unst++;
            assert_true(fabs(notes[k].re - 0.05) < 1e-10 && fabs(notes[k].im - 0.3) < 1e-10);
        }
        if (notes[k].flags & RQ_POLE_MARGINAL) marg++;
    }
    assert_int_equal(unst, 1);
    assert_true(marg >= 1); /* the double zero (both listed when computed with im = 0) */
    rq_free(notes);
    rq_free(re);
    rq_free(im);
    rq_frf_plan_free(pl);
    free(A);
    rq_free(B);
    rq_free(C);
    free(w);
}

/* ---- arguments and allocation failures ------------------------------------------------ */

/* ---- the modal form of a state space (RQ_FRF_MODAL_FAST) ---------------------------- */

/* A = T L T^-1 with L block diagonal (modes f_k Hz, damping z_k, 2-by-2
 * blocks [-zw wd; -wd -zw]) and T = I + s R (R random, s scales the
 * non-normality); also returns T and T^-1 B for the exact response. */
static double *modal_plant(size_t n, double s, double **Tout, double **L)
{
    double *Lm = calloc(n * n, sizeof *Lm), *T = rmat(n, n);
    for (size_t k = 0; k < n * n; k++) T[k] *= s;
    for (size_t i = 0; i < n; i++) T[i + i * n] += 1.0;
    for (size_t k = 0; k < n / 2; k++) {
        double w = 2.0 * M_PI * pow(10.0, 1.5 * (urand() + 1.0) / 2.0);
        double z = 0.01 + 0.02 * (urand() + 1.0) / 2.0, wd = w * sqrt(1.0 - z * z);
        size_t i = 2 * k;
        Lm[i + i * n] = Lm[i + 1 + (i + 1) * n] = -z * w;
        Lm[i + (i + 1) * n] = wd;
        Lm[i + 1 + i * n] = -wd;
    }
    /* A = T L T^-1: solve T^T A^T = (T L)^T */
    double *TL = calloc(n * n, sizeof *TL), *A = calloc(n * n, sizeof *A);
    for (size_t j = 0; j < n; j++)
        for (size_t k = 0; k < n; k++)
            for (size_t i = 0; i < n; i++) TL[i + j * n] += T[i + k * n] * Lm[k + j * n];
    rq_lu lu;
    assert_int_equal(rq_lu_factor(&lu, n, T, n), RQ_LA_OK);
    double *X = calloc(n * n, sizeof *X); /* X = (T L)^T */
    for (size_t j = 0; j < n; j++)
        for (size_t i = 0; i < n; i++) X[j + i * n] = TL[i + j * n];
    assert_int_equal(rq_lu_solve(&lu, 1, n, X, n), RQ_LA_OK); /* T^T X' = X: X' = A^T */
    for (size_t j = 0; j < n; j++)
        for (size_t i = 0; i < n; i++) A[i + j * n] = X[j + i * n];
    rq_lu_free(&lu);
    free(TL);
    free(X);
    *Tout = T;
    *L = Lm;
    return A;
}

/* Exact G = (C T)(jw - L)^-1 (T^-1 B) + D, the 2-by-2 blocks inverted in
 * closed form. */
static void modal_exact(size_t n, size_t m, size_t p, const double *T, const double *Lm,
                        const double *B, const double *C, const double *D, double w, rq_cplx *G)
{
    double *Y = malloc(n * m * sizeof *Y);
    memcpy(Y, B, n * m * sizeof *Y);
    rq_lu lu;
    assert_int_equal(rq_lu_factor(&lu, n, T, n), RQ_LA_OK);
    assert_int_equal(rq_lu_solve(&lu, 0, m, Y, n), RQ_LA_OK);
    rq_lu_free(&lu);
    rq_cplx *Z = calloc(n * m, sizeof *Z);
    for (size_t k = 0; k + 1 < n; k += 2) {
        double a = Lm[k + k * n], b = Lm[k + (k + 1) * n]; /* [a b; -b a] */
        rq_cplx s = I * w - a, det = s * s + b * b;
        for (size_t r = 0; r < m; r++) {
            double y0 = Y[k + r * n], y1 = Y[k + 1 + r * n];
            Z[k + r * n] = (s * y0 + b * y1) / det;
            Z[k + 1 + r * n] = (-b * y0 + s * y1) / det;
        }
    }
    for (size_t r = 0; r < m; r++)
        for (size_t o = 0; o < p; o++) {
            rq_cplx g = D ? D[o + r * p] : 0.0;
            for (size_t i = 0; i < n; i++) {
                double ct = 0.0;
                for (size_t k = 0; k < n; k++) ct += C[o + k * p] * T[k + i * n];
                g += ct * Z[i + r * n];
            }
            G[o + r * p] = g;
        }
    free(Y);
    free(Z);
}

static void test_modal_fast_vs_hess(void **state)
{
    (void)state;
    rng_seed(21);
    const size_t n = 60, m = 3, p = 5, nw = 40;
    double *T, *Lm, *A = modal_plant(n, 0.2, &T, &Lm);
    double *B = rmat(n, m), *C = rmat(p, n), *D = rmat(p, m), *w = logspace(nw, 0.5, 60.0);
    rq_frf_plan *ph, *pm;
    assert_int_equal(rq_frf_plan_ss(n, m, p, A, n, B, n, C, p, D, p, 0, &ph), RQ_OK);
    assert_int_equal(rq_frf_plan_ss(n, m, p, A, n, B, n, C, p, D, p, RQ_FRF_MODAL_FAST, &pm), RQ_OK);
    assert_string_equal(rq_frf_plan_path(ph), "hessenberg");
    assert_string_equal(rq_frf_plan_path(pm), "eigenvectors");
    assert_true(rq_frf_plan_kappa(ph) == 0.0);
    double kappa = rq_frf_plan_kappa(pm);
    assert_true(kappa >= 1.0 && kappa <= RQ_FRF_MODAL_KAPPA_MAX);
    rq_cplx *Gh = malloc(nw * p * m * sizeof *Gh), *Gm = malloc(nw * p * m * sizeof *Gm);
    rq_cplx *R = malloc(p * m * sizeof *R);
    double *rh = malloc(nw * sizeof *rh), *rm = malloc(nw * sizeof *rm);
    assert_int_equal(rq_frf_eval_many(ph, nw, w, Gh, p, 2, rh), RQ_OK);
    assert_int_equal(rq_frf_eval_many(pm, nw, w, Gm, p, 2, rm), RQ_OK);
    double e_hm = 0.0, e_m = 0.0, e_h = 0.0;
    for (size_t k = 0; k < nw; k++) {
        modal_exact(n, m, p, T, Lm, B, C, D, w[k], R);
        e_hm = fmax(e_hm, relerr(p, m, Gm + k * p * m, Gh + k * p * m));
        e_m = fmax(e_m, relerr(p, m, Gm + k * p * m, R));
        e_h = fmax(e_h, relerr(p, m, Gh + k * p * m, R));
        assert_true(rm[k] > 0.0 && rm[k] <= 1.0);
    }
    print_message("modal form n=%zu, kappa(V) %.3g: vs Hessenberg %.2e, vs exact %.2e (Hessenberg %.2e)\n",
                  n, kappa, e_hm, e_m, e_h);
    assert_true(e_hm <= 1e-10);
    assert_true(e_m <= 1e-10);
    assert_true(e_h <= 1e-10);
    /* the poles are the eigenvalues either way */
    size_t nph, npm;
    double *hr, *hi, *mr, *mi;
    assert_int_equal(rq_frf_plan_poles(ph, &nph, &hr, &hi), RQ_OK);
    assert_int_equal(rq_frf_plan_poles(pm, &npm, &mr, &mi), RQ_OK);
    assert_int_equal(nph, npm);
    for (size_t k = 0; k < npm; k++) { /* every modal-form pole is a Hessenberg pole */
        double best = HUGE_VAL;
        for (size_t q = 0; q < nph; q++) best = fmin(best, hypot(mr[k] - hr[q], mi[k] - hi[q]));
        assert_true(best <= 1e-9 * hypot(mr[k], mi[k]));
    }
    rq_free(hr);
    rq_free(hi);
    rq_free(mr);
    rq_free(mi);
    /* the same bits from every kernel */
    rq_frf_plan *pp;
    assert_int_equal(rq_frf_plan_ss(n, m, p, A, n, B, n, C, p, D, p,
                                    RQ_FRF_MODAL_FAST | RQ_FRF_PORTABLE, &pp), RQ_OK);
    rq_cplx *Gp = malloc(nw * p * m * sizeof *Gp);
    double *rp = malloc(nw * sizeof *rp);
    assert_int_equal(rq_frf_eval_many(pp, nw, w, Gp, p, 1, rp), RQ_OK);
    assert_memory_equal(Gp, Gm, nw * p * m * sizeof *Gp);
    assert_memory_equal(rp, rm, nw * sizeof *rp);
    rq_frf_plan_free(pp);
    free(Gp);
    free(rp);
    rq_frf_plan_free(ph);
    rq_frf_plan_free(pm);
    free(A);
    free(T);
    free(Lm);
    rq_free(B);
    rq_free(C);
    rq_free(D);
    free(w);
    free(Gh);
    free(Gm);
    free(R);
    free(rh);
    free(rm);
}

/* Plants the modal form must not take: a Jordan block (defective A) and a
 * cluster of two poles 1e-9 apart with nearly parallel eigenvectors; both
 * fall back to the Hessenberg plan (the same bits as asking for it) and
 * match the closed form.  A repeated eigenvalue with orthogonal
 * eigenvectors (A = -2 I) is fine and takes the modal form. */
static void test_modal_fast_fallback(void **state)
{
    (void)state;
    rng_seed(22);
    const size_t n = 4, m = 1, p = 4, nw = 7;
    double *w = logspace(nw, 0.1, 10.0);
    /* [J 0; 0 K]: J = [-3 1; 0 -3] (defective), K = [-1 e; 0 -1-d], rotated
     * by a random orthogonal-ish similarity (Householder) */
    struct {
        double a01, a11, a23, a33;
        const char *what;
    } cs[2] = {{1.0, -3.0, 0.0, -5.0, "Jordan block"}, {0.0, -4.0, 1e3, -1.0 - 1e-9, "clustered"}};
    for (int c = 0; c < 2; c++) {
        double L[16] = {0};
        L[0] = -3.0;
        L[0 + 1 * 4] = cs[c].a01;
        L[1 + 1 * 4] = cs[c].a11;
        L[2 + 2 * 4] = -1.0;
        L[2 + 3 * 4] = cs[c].a23;
        L[3 + 3 * 4] = cs[c].a33;
        double v[4], nv = 0.0, A[16], H[16];
        for (int i = 0; i < 4; i++) {
            v[i] = urand();
            nv += v[i] * v[i];
        }
        for (int i = 0; i < 4; i++) v[i] /= sqrt(nv);
        for (int i = 0; i < 4; i++) /* Hh = I - 2 v v^T; A = Hh L Hh */
            for (int j = 0; j < 4; j++) H[i + j * 4] = (i == j) - 2.0 * v[i] * v[j];
        for (int i = 0; i < 4; i++)
            for (int j = 0; j < 4; j++) {
                double s = 0.0;
                for (int k = 0; k < 4; k++)
                    for (int q = 0; q < 4; q++) s += H[i + k * 4] * L[k + q * 4] * H[q + j * 4];
                A[i + j * 4] = s;
            }
        double B[4] = {1.0, -0.5, 0.25, 2.0}, C[16];
        for (int k = 0; k < 16; k++) C[k] = (k % 5 == 0) + 0.1 * urand();
        rq_frf_plan *ph, *pm;
        assert_int_equal(rq_frf_plan_ss(n, m, p, A, n, B, n, C, p, NULL, 1, 0, &ph), RQ_OK);
        assert_int_equal(rq_frf_plan_ss(n, m, p, A, n, B, n, C, p, NULL, 1, RQ_FRF_MODAL_FAST, &pm),
                         RQ_OK);
        print_message("%s: path %s, kappa(V) %.3g\n", cs[c].what, rq_frf_plan_path(pm),
                      rq_frf_plan_kappa(pm));
        assert_string_equal(rq_frf_plan_path(pm), "hessenberg");
        assert_true(rq_frf_plan_kappa(pm) > RQ_FRF_MODAL_KAPPA_MAX);
        rq_cplx Gh[7 * 4], Gm[7 * 4];
        double rh[7], rm[7];
        assert_int_equal(rq_frf_eval_many(ph, nw, w, Gh, p, 1, rh), RQ_OK);
        assert_int_equal(rq_frf_eval_many(pm, nw, w, Gm, p, 1, rm), RQ_OK);
        assert_memory_equal(Gh, Gm, sizeof Gh);
        assert_memory_equal(rh, rm, sizeof rh);
        for (size_t k = 0; k < nw; k++) { /* closed form: Hh (s - L)^-1 Hh B */
            rq_cplx s = I * w[k], y[4], z[4];
            for (int i = 0; i < 4; i++) {
                y[i] = 0.0;
                for (int j = 0; j < 4; j++) y[i] += H[i + j * 4] * B[j];
            }
            /* upper triangular (s - L) z = y, back substitution */
            for (int i = 3; i >= 0; i--) {
                rq_cplx t = y[i];
                for (int j = i + 1; j < 4; j++) t += L[i + j * 4] * z[j];
                z[i] = t / (s - L[i + i * 4]);
            }
            rq_cplx x[4], R[4];
            for (int i = 0; i < 4; i++) {
                x[i] = 0.0;
                for (int j = 0; j < 4; j++) x[i] += H[i + j * 4] * z[j];
            }
            for (int o = 0; o < 4; o++) {
                R[o] = 0.0;
                for (int i = 0; i < 4; i++) R[o] += C[o + i * 4] * x[i];
            }
            assert_true(relerr(p, m, Gm + k * p, R) <= 1e-10);
        }
        rq_frf_plan_free(ph);
        rq_frf_plan_free(pm);
    }
    /* A = -2 I: one eigenvalue four times, V = I */
    double A[16] = {0}, B[4] = {1.0, 2.0, 3.0, 4.0}, C[4] = {1.0, 1.0, 1.0, 1.0};
    for (int i = 0; i < 4; i++) A[i + i * 4] = -2.0;
    rq_frf_plan *pm;
    assert_int_equal(rq_frf_plan_ss(4, 1, 1, A, 4, B, 4, C, 1, NULL, 1, RQ_FRF_MODAL_FAST, &pm), RQ_OK);
    assert_string_equal(rq_frf_plan_path(pm), "eigenvectors");
    rq_cplx G;
    double rc;
    assert_int_equal(rq_frf_eval(pm, 3.0, &G, 1, &rc), RQ_OK);
    assert_true(cabs(G - 10.0 / (3.0 * I + 2.0)) <= 1e-14 * cabs(G));
    rq_frf_plan_free(pm);
    /* an undamped pole: the frequency on it fails, as on the Hessenberg path */
    double w0 = 2.0 * M_PI * 3.7, A2[4] = {0.0, -w0 * w0, 1.0, 0.0}, B2[2] = {0.0, 1.0};
    double C2[2] = {1.0, 0.0};
    assert_int_equal(rq_frf_plan_ss(2, 1, 1, A2, 2, B2, 2, C2, 1, NULL, 1, RQ_FRF_MODAL_FAST, &pm),
                     RQ_OK);
    assert_string_equal(rq_frf_plan_path(pm), "eigenvectors");
    assert_int_equal(rq_frf_eval(pm, w0, &G, 1, &rc), RQ_ERR_NUMERIC);
    assert_true(rc < RQ_FRF_RCOND_MIN && G == 0.0);
    assert_int_equal(rq_frf_eval(pm, 0.5 * w0, &G, 1, &rc), RQ_OK);
    assert_true(cabs(G - 1.0 / (w0 * w0 * 0.75)) < 1e-12 * cabs(G));
    rq_frf_plan_free(pm);
    free(w);
}

static void test_bad_input(void **state)
{
    (void)state;
    double A[4] = {0.0, -1.0, 1.0, NAN}, B[2] = {0.0, 1.0}, C[2] = {1.0, 0.0};
    rq_frf_plan *pl = (rq_frf_plan *)1;
    assert_int_equal(rq_frf_plan_ss(2, 1, 1, A, 2, B, 2, C, 1, NULL, 1, 0, &pl), RQ_ERR_INPUT);
    assert_null(pl);
    A[3] = -0.1;
    assert_int_equal(rq_frf_plan_ss(2, 1, 1, A, 1, B, 2, C, 1, NULL, 1, 0, &pl), RQ_ERR_INPUT);
    assert_int_equal(rq_frf_plan_ss(2, 1, 1, A, 2, B, 2, C, 1, NULL, 1, 0, &pl), RQ_OK);
    rq_cplx G[1];
    assert_int_equal(rq_frf_eval(pl, NAN, G, 1, NULL), RQ_ERR_INPUT);
    assert_int_equal(rq_frf_eval(pl, 1.0, G, 0, NULL), RQ_ERR_INPUT);
    double w[2] = {1.0, INFINITY};
    assert_int_equal(rq_frf_eval_many(pl, 2, w, G, 1, 1, NULL), RQ_ERR_INPUT);
    rq_frf_plan_free(pl);
    rq_frf_plan_free(NULL);
    double f = 1.0, z = -0.1, mu = 1.0, phi = 1.0;
    assert_int_equal(rq_frf_plan_modal(1, 1, 1, &f, &z, &mu, &phi, 1, &phi, 1, 0, &pl),
                     RQ_ERR_INPUT);
    /* empty plant: G = D */
    double D[2] = {3.0, 4.0};
    rq_cplx G2[2];
    assert_int_equal(rq_frf_plan_ss(0, 1, 2, NULL, 1, NULL, 1, NULL, 2, D, 2, 0, &pl), RQ_OK);
    assert_int_equal(rq_frf_eval(pl, 5.0, G2, 2, NULL), RQ_OK);
    assert_true(G2[0] == 3.0 && G2[1] == 4.0);
    rq_frf_plan_free(pl);
}

static void test_alloc_failures(void **state)
{
    (void)state;
    rng_seed(8);
    size_t n = 10, m = 2, p = 2;
    double *A = oscillators(n, 1.0, 10.0, 0.05, 0.1), *B = rmat(n, m), *C = rmat(p, n);
    double w[3] = {1.0, 2.0, 3.0};
    rq_cplx G[12];
    int done = 0;
    for (long k = 1; k < 200 && !done; k++) {
        rq_frf_plan *pl = NULL;
        rq_alloc_fail_at(k);
        rq_status st = rq_frf_plan_ss(n, m, p, A, n, B, n, C, p, NULL, 1, 0, &pl);
        if (st == RQ_OK) {
            st = rq_frf_eval_many(pl, 3, w, G, p, 2, NULL);
            if (st == RQ_OK) done = 1;
        }
        rq_alloc_fail_at(0);
        if (!done) assert_int_equal(st, RQ_ERR_NOMEM);
        rq_frf_plan_free(pl);
    }
    assert_true(done);
    free(A);
    rq_free(B);
    rq_free(C);
}

int main(void)
{
    const struct CMUnitTest tests[] = {
        cmocka_unit_test(test_ss_vs_direct),       cmocka_unit_test(test_rcond_estimate),       cmocka_unit_test(test_ss_reducible),
        cmocka_unit_test(test_oscillator_closed_form), cmocka_unit_test(test_mck_vs_ss),
        cmocka_unit_test(test_modal_vs_mck),       cmocka_unit_test(test_threads_bitwise),
        cmocka_unit_test(test_kernels_bitwise),    cmocka_unit_test(test_kernel_env),
        cmocka_unit_test(test_on_pole),            cmocka_unit_test(test_unstable_reported),
        cmocka_unit_test(test_bad_input),          cmocka_unit_test(test_alloc_failures),
        cmocka_unit_test(test_modal_fast_vs_hess), cmocka_unit_test(test_modal_fast_fallback),
    };
    return cmocka_run_group_tests(tests, NULL, NULL);
}
