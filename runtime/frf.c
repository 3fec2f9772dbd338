/*
 * frf.c — plant frequency response; see frf.h and docs/theory.md
 * ("Plant frequency response").
 *
 * State space (Laub 1981).  The plan balances A (dgebal), reduces it to
 * upper Hessenberg form H = Q^T A Q (dgehrd) and keeps H, Q^T B and C Q
 * (dormhr): G(s) = (C Q)(sI - H)^-1 (Q^T B) + D.  Per frequency the system
 * M = j omega I - H is solved for all m right-hand sides at once in O(n^2 m):
 *
 *  - elimination by column operations from the last column to the first,
 *    pivoting between adjacent columns: M F = R with R upper triangular and
 *    F a product of 2-by-2 transformations (this is Gaussian elimination with
 *    partial pivoting on the reversed transpose, upper Hessenberg again, so
 *    it is as stable as the row-wise Hessenberg LU of Laub's paper);
 *  - because columns of R are finished from right to left, the back
 *    substitution R Z = Q^T B runs in step with the elimination, a block of
 *    RQ_FRF_NB columns at a time, and R is never stored: per frequency the
 *    only large operand read is H itself;
 *  - X = F Z, then G = (C Q) X + D.
 *
 * The hot loops (the column update and the blocked rank-NB update of the
 * right-hand sides) have AVX2+FMA and AVX-512VL versions chosen once per plan
 * (RQ_KERNEL overrides the choice; see kernel_choice); complex numbers are
 * kept split (re | im) so that the real factors (H, C Q) multiply complex
 * vectors without wasted products.  Every version performs, per element, the
 * same fused multiply-adds in the same order — the portable C ones through
 * fma() — so the choice changes the speed and never a bit of G or rcond
 * (a shard's numbers must not depend on the CPU it ran on: docs/cluster.md).
 * The build keeps -std=c11, under which GCC does not contract a*b + c into
 * an fma on its own: the only fused operations are the ones written here.
 * A condition estimate comes with each solve: one extra right-hand side whose entries (of modulus one) are
 * chosen during the back substitution to make the solution grow, as in the
 * LINPACK estimator (Cline, Moler, Stewart & Wilkinson 1979), together with
 * the actual right-hand sides: ||M^-1||_inf >= ||x||_inf / ||b||_inf for
 * each, and rcond = 1 / (||M||_inf * that bound).
 *
 * Every frequency is computed by the same sequential code with its own
 * workspace; threads only pick which frequencies they do, so the results do
 * not depend on the number of threads.
 */
#include "frf.h"
#include "la_hess.h"
#include "mem.h"
#include "pool.h"

#include <math.h>
#include <stdatomic.h>
#include <stdlib.h>
#include <string.h>

#if defined(__GNUC__) && (defined(__x86_64__) || defined(__i386__))
#define RQ_FRF_X86 1
#include <immintrin.h>
#endif

/* Columns of R per block of the back substitution: the right-hand sides are
 * read and written once per block. */
#ifndef RQ_FRF_NB
#define RQ_FRF_NB 16
#endif

struct rq_frf_plan {
    rq_frf_kind kind;
    size_t n, m, p;
    unsigned flags;
    int avx2; /* kernels: 0 portable, 1 AVX2+FMA, 2 AVX2+FMA with AVX-512VL registers
               * (the same bits from each; only the speed differs) */
    /* state space: negH = -H (n-by-n, ld n; the off-diagonal part of M),
     * Bt = Q^T B (n-by-m), negCt = -(C Q) stored row by row (p rows of n),
     * D (p-by-m or NULL), offsum[i] = sum_{j != i} |H_ij| (row sums),
     * bnorm[r] = ||Bt(:, r)||_inf, the rows ilo..ihi not isolated by the
     * balancing. */
    double *negH, *Bt, *negCt, *D, *offsum, *bnorm;
    size_t ilo, ihi;
    /* second order (dense path); fo is the first-order plan when used */
    double *M, *Cv, *K, *Bf, *Cd;
    rq_frf_plan *fo;
    /* modal: w (rad/s), zeta, mu, Phi_in (m-by-nm), Phi_out (p-by-nm) */
    double *w, *zeta, *mu, *Phi_in, *Phi_out;
    /* state space in modal form (RQ_FRF_MODAL_FAST and the guard passed):
     * the eigenvalues lr + j li of the balanced A, Cv = C V (p-by-n, split
     * re | im), Y = V^-1 B (n-by-m, split), offsum / adiag the off-diagonal
     * row sums and the diagonal of the balanced A, kappa the estimate of
     * cond_1(V) (also set when the guard failed; 0 when not computed) */
    int modal_fast;
    double kappa;
    double *lr, *li, *Cvr, *Cvi, *Yr, *Yi, *adiag;
};

/* ---- small helpers ------------------------------------------------------------ */

static double *dup_mat(size_t r, size_t c, const double *a, size_t lda)
{
    double *d = rq_malloc_array(r * c, sizeof *d);
    if (!d) return NULL;
    for (size_t j = 0; j < c; j++)
        for (size_t i = 0; i < r; i++) d[i + j * r] = a[i + j * lda];
    return d;
}

static int finite_mat(size_t r, size_t c, const double *a, size_t lda)
{
    for (size_t j = 0; j < c; j++)
        for (size_t i = 0; i < r; i++)
            if (!isfinite(a[i + j * lda])) return 0;
    return 1;
}

/* A matrix argument is usable: a pointer when it has entries, ld >= rows. */
static int mat_ok(size_t r, size_t c, const double *a, size_t ld)
{
    if (r == 0 || c == 0) return 1;
    return a && ld >= r && finite_mat(r, c, a, ld);
}

static int cpu_avx2(void)
{
#ifdef RQ_FRF_X86
    __builtin_cpu_init();
    if (!__builtin_cpu_supports("avx2") || !__builtin_cpu_supports("fma")) return 0;
    return __builtin_cpu_supports("avx512f") && __builtin_cpu_supports("avx512vl") ? 2 : 1;
#else
    return 0;
#endif
}

/* The kernels a new plan uses: the best the CPU has, unless the flags or the
 * environment variable RQ_KERNEL (portable, avx2, avx512 or auto; unset or
 * any other value means auto) ask for fewer.  A request for kernels the CPU
 * lacks gets the best it has, so RQ_KERNEL=avx512 is safe everywhere.  Read
 * at each plan, not cached: the library writes no process-wide state. */
static int kernel_choice(unsigned flags)
{
    int best = cpu_avx2(), want = best;
    const char *env = getenv("RQ_KERNEL");
    if (env && strcmp(env, "portable") == 0) want = 0;
    else if (env && strcmp(env, "avx2") == 0) want = 1;
    else if (env && strcmp(env, "avx512") == 0) want = 2;
    if (flags & RQ_FRF_PORTABLE) want = 0;
    if ((flags & RQ_FRF_NO_AVX512) && want > 1) want = 1;
    return want < best ? want : best;
}

const char *rq_frf_plan_kernels(const rq_frf_plan *plan)
{
    static const char *const name[] = {"portable", "avx2", "avx512"};
    const rq_frf_plan *pl = plan->kind == RQ_FRF_MCK && plan->fo ? plan->fo : plan;
    return name[pl->avx2];
}

static rq_status la_status(rq_la_err e)
{
    return e == RQ_LA_OK ? RQ_OK : e == RQ_LA_NOMEM ? RQ_ERR_NOMEM : RQ_ERR_NUMERIC;
}

static size_t round4(size_t k) { return (k + 3) / 4 * 4; }

void rq_frf_plan_free(rq_frf_plan *plan)
{
    if (!plan) return;
    rq_free(plan->negH);
    rq_free(plan->Bt);
    rq_free(plan->negCt);
    rq_free(plan->D);
    rq_free(plan->offsum);
    rq_free(plan->bnorm);
    rq_free(plan->M);
    rq_free(plan->Cv);
    rq_free(plan->K);
    rq_free(plan->Bf);
    rq_free(plan->Cd);
    rq_frf_plan_free(plan->fo);
    rq_free(plan->w);
    rq_free(plan->zeta);
    rq_free(plan->mu);
    rq_free(plan->Phi_in);
    rq_free(plan->Phi_out);
    rq_free(plan->lr);
    rq_free(plan->li);
    rq_free(plan->Cvr);
    rq_free(plan->Cvi);
    rq_free(plan->Yr);
    rq_free(plan->Yi);
    rq_free(plan->adiag);
    rq_free(plan);
}

rq_frf_kind rq_frf_plan_kind(const rq_frf_plan *plan) { return plan->kind; }

const char *rq_frf_plan_path(const rq_frf_plan *plan)
{
    const rq_frf_plan *pl = plan->kind == RQ_FRF_MCK && plan->fo ? plan->fo : plan;
    if (pl->kind == RQ_FRF_MODAL) return "modal";
    if (pl->kind == RQ_FRF_MCK) return "dense";
    return pl->modal_fast ? "eigenvectors" : "hessenberg";
}

double rq_frf_plan_kappa(const rq_frf_plan *plan)
{
    const rq_frf_plan *pl = plan->kind == RQ_FRF_MCK && plan->fo ? plan->fo : plan;
    return pl->kappa;
}

unsigned rq_frf_path_flags(size_t n, size_t m, size_t p, size_t nw)
{
    const char *env = getenv("RQ_FRF_PATH");
    if (env && strcmp(env, "hessenberg") == 0) return 0;
    if (env && strcmp(env, "eigenvectors") == 0) return RQ_FRF_MODAL_FAST;
    return rq_frf_modal_pays(n, m, p, nw) ? RQ_FRF_MODAL_FAST : 0;
}

int rq_frf_modal_pays(size_t n, size_t m, size_t p, size_t nw)
{
    /* CPU time, in units of the Hessenberg plan's n^3 (about 3.2e-10 n^3 s
     * on the development machine, one thread): bench/bench_frf_paths.c at
     * n = 1000 and 2000 measured the eigenvectors + LU of V at 2.9 n^3, a
     * Hessenberg solve at 0.71 n^2 (m + 2) and a modal-form frequency at
     * 3.1 n p m. */
    double N = (double)n, M = (double)m, P = (double)p, W = (double)nw;
    double modal = 2.9 * N * N * N + W * 3.1 * N * P * M;
    double hess = N * N * N + W * 0.71 * N * N * (M + 2.0);
    return n > 0 && modal < hess;
}
size_t rq_frf_plan_order(const rq_frf_plan *plan) { return plan->n; }
size_t rq_frf_plan_inputs(const rq_frf_plan *plan) { return plan->m; }
size_t rq_frf_plan_outputs(const rq_frf_plan *plan) { return plan->p; }

static rq_frf_plan *plan_new(rq_frf_kind kind, size_t n, size_t m, size_t p, unsigned flags)
{
    rq_frf_plan *pl = rq_calloc(1, sizeof *pl);
    if (!pl) return NULL;
    pl->kind = kind;
    pl->n = n;
    pl->m = m;
    pl->p = p;
    pl->flags = flags;
    pl->avx2 = kernel_choice(flags);
    return pl;
}

/* ---- state-space plan ------------------------------------------------------------ */

static rq_status modal_fast_setup(rq_frf_plan *pl, const double *Cq);

rq_status rq_frf_plan_ss(size_t n, size_t m, size_t p, const double *A, size_t lda,
                         const double *B, size_t ldb, const double *C, size_t ldc,
                         const double *D, size_t ldd, unsigned flags, rq_frf_plan **out)
{
    *out = NULL;
    if (!mat_ok(n, n, A, lda) || !mat_ok(n, m, B, ldb) || !mat_ok(p, n, C, ldc) ||
        (D && !mat_ok(p, m, D, ldd)))
        return RQ_ERR_INPUT;
    rq_status st = RQ_ERR_NOMEM;
    double *scale = NULL, *Cq = NULL;
    rq_frf_plan *pl = plan_new(RQ_FRF_SS, n, m, p, flags);
    if (!pl) return RQ_ERR_NOMEM;
    pl->negH = dup_mat(n, n, A, lda);
    pl->Bt = dup_mat(n, m, B, ldb);
    Cq = dup_mat(p, n, C, ldc);
    pl->negCt = rq_malloc_array(p * n, sizeof *pl->negCt);
    pl->offsum = rq_malloc_array(n, sizeof *pl->offsum);
    pl->bnorm = rq_malloc_array(m, sizeof *pl->bnorm);
    scale = rq_malloc_array(n, sizeof *scale);
    if (!pl->negH || !pl->Bt || !Cq || !pl->negCt || !pl->offsum || !pl->bnorm || !scale)
        goto fail;
    if (D && !(pl->D = dup_mat(p, m, D, ldd))) goto fail;

    /* H = Q^T D^-1 P^T A P D Q with the inputs and outputs transformed alike. */
    rq_la_err e = rq_hess_balance((flags & RQ_FRF_NO_BALANCE) ? 'N' : 'B', n, pl->negH, n,
                                  &pl->ilo, &pl->ihi, scale);
    if (e != RQ_LA_OK) {
        st = la_status(e);
        goto fail;
    }
    if (!(flags & RQ_FRF_NO_BALANCE)) {
        rq_hess_balance_rows(n, pl->ilo, pl->ihi, scale, m, pl->Bt, n);
        rq_hess_balance_cols(n, pl->ilo, pl->ihi, scale, p, Cq, p);
    }
    if ((flags & RQ_FRF_MODAL_FAST) && n > 0) {
        st = modal_fast_setup(pl, Cq);
        if (st == RQ_OK) {
            rq_free(scale);
            rq_free(Cq);
            *out = pl;
            return RQ_OK;
        }
        if (st != RQ_ERR_NUMERIC) goto fail;
        st = RQ_ERR_NOMEM; /* the guard failed: the Hessenberg path */
    }
    e = rq_hess_reduce(n, pl->ilo, pl->ihi, pl->negH, n, m, pl->Bt, n, p, Cq, p);
    if (e != RQ_LA_OK) {
        st = la_status(e);
        goto fail;
    }
    for (size_t i = 0; i < n; i++) pl->offsum[i] = 0.0;
    for (size_t j = 0; j < n; j++)
        for (size_t i = 0; i < n; i++) {
            double *h = &pl->negH[i + j * n];
            if (i != j) pl->offsum[i] += fabs(*h);
            *h = -*h;
        }
    for (size_t o = 0; o < p; o++)
        for (size_t i = 0; i < n; i++) pl->negCt[o * n + i] = -Cq[o + i * p];
    for (size_t r = 0; r < m; r++) {
        double s = 0.0;
        for (size_t i = 0; i < n; i++) s = fmax(s, fabs(pl->Bt[i + r * n]));
        pl->bnorm[r] = s;
    }
    rq_free(scale);
    rq_free(Cq);
    *out = pl;
    return RQ_OK;
fail:
    rq_free(scale);
    rq_free(Cq);
    rq_frf_plan_free(pl);
    return st;
}

/* ---- state space in modal form ------------------------------------------------ */
/*
 * A_b = V Lambda V^-1 (dgeev on the balanced A), so G(s) = D + (C V)(sI -
 * Lambda)^-1 (V^-1 B): O(p n m) per frequency after the eigenvectors.  The
 * guard: V is factored (dgetrf) and cond_1(V) estimated (dgecon); above
 * RQ_FRF_MODAL_KAPPA_MAX — a defective A (a Jordan block), or clustered
 * poles with nearly parallel eigenvectors — the plan takes the Hessenberg
 * path.  V is real in LAPACK's form: a pair's columns a, b are the real
 * and imaginary parts of v = a + j b (and of conj v = a - j b), so with
 * V y = B solved in real arithmetic the complex coefficients of v and
 * conj v are (y_a - j y_b) / 2 and (y_a + j y_b) / 2, and C v = C a + j C b.
 */
static rq_status modal_fast_setup(rq_frf_plan *pl, const double *Cq)
{
    size_t n = pl->n, m = pl->m, p = pl->p;
    double *Ab = rq_malloc_array(n * n, sizeof *Ab), *V = rq_malloc_array(n * n, sizeof *V);
    double *Y = rq_malloc_array(n * (m ? m : 1), sizeof *Y);
    rq_lu lu;
    memset(&lu, 0, sizeof lu);
    rq_status st = RQ_ERR_NOMEM;
    pl->lr = rq_malloc_array(n, sizeof *pl->lr);
    pl->li = rq_malloc_array(n, sizeof *pl->li);
    pl->adiag = rq_malloc_array(n, sizeof *pl->adiag);
    pl->Cvr = rq_malloc_array(p * n + 1, sizeof *pl->Cvr);
    pl->Cvi = rq_malloc_array(p * n + 1, sizeof *pl->Cvi);
    pl->Yr = rq_malloc_array(n * m + 1, sizeof *pl->Yr);
    pl->Yi = rq_malloc_array(n * m + 1, sizeof *pl->Yi);
    if (!Ab || !V || !Y || !pl->lr || !pl->li || !pl->adiag || !pl->Cvr || !pl->Cvi || !pl->Yr ||
        !pl->Yi)
        goto done;
    memcpy(Ab, pl->negH, n * n * sizeof *Ab); /* the balanced A (not yet reduced) */
    for (size_t i = 0; i < n; i++) pl->offsum[i] = 0.0;
    for (size_t j = 0; j < n; j++)
        for (size_t i = 0; i < n; i++)
            if (i != j) pl->offsum[i] += fabs(Ab[i + j * n]);
    for (size_t i = 0; i < n; i++) pl->adiag[i] = Ab[i + i * n];
    rq_la_err e = rq_hess_eigvec(n, Ab, n, pl->lr, pl->li, V, n);
    if (e != RQ_LA_OK) {
        st = e == RQ_LA_NOMEM ? RQ_ERR_NOMEM : RQ_ERR_NUMERIC;
        goto done;
    }
    e = rq_lu_factor(&lu, n, V, n);
    if (e == RQ_LA_NOMEM) goto done;
    pl->kappa = e == RQ_LA_OK && lu.rcond > 0.0 ? 1.0 / lu.rcond : HUGE_VAL;
    if (e != RQ_LA_OK || !(pl->kappa <= RQ_FRF_MODAL_KAPPA_MAX)) {
        st = RQ_ERR_NUMERIC;
        goto done;
    }
    memcpy(Y, pl->Bt, n * m * sizeof *Y);
    if (m && (e = rq_lu_solve(&lu, 0, m, Y, n)) != RQ_LA_OK) {
        st = e == RQ_LA_NOMEM ? RQ_ERR_NOMEM : RQ_ERR_NUMERIC;
        goto done;
    }
    /* Cv = C V and the complex coefficients Y */
    for (size_t k = 0; k < n; k++) {
        int pair = pl->li[k] > 0.0 && k + 1 < n;
        for (size_t o = 0; o < p; o++) {
            double a = 0.0, b = 0.0;
            for (size_t i = 0; i < n; i++) {
                double c = Cq[o + i * p];
                a += c * V[i + k * n];
                if (pair) b += c * V[i + (k + 1) * n];
            }
            pl->Cvr[o + k * p] = a;
            pl->Cvi[o + k * p] = b;
            if (pair) {
                pl->Cvr[o + (k + 1) * p] = a;
                pl->Cvi[o + (k + 1) * p] = -b;
            }
        }
        for (size_t r = 0; r < m; r++) {
            double ya = Y[k + r * n], yb = pair ? Y[k + 1 + r * n] : 0.0;
            if (pair) {
                pl->Yr[k + r * n] = 0.5 * ya;
                pl->Yi[k + r * n] = -0.5 * yb;
                pl->Yr[k + 1 + r * n] = 0.5 * ya;
                pl->Yi[k + 1 + r * n] = 0.5 * yb;
            } else {
                pl->Yr[k + r * n] = ya;
                pl->Yi[k + r * n] = 0.0;
            }
        }
        if (pair) k++;
    }
    pl->modal_fast = 1;
    rq_free(pl->negH); /* the Hessenberg operands are not needed */
    pl->negH = NULL;
    st = RQ_OK;
done:
    rq_lu_free(&lu);
    rq_free(Ab);
    rq_free(V);
    rq_free(Y);
    if (st != RQ_OK) { /* keep kappa (for the report), drop the rest */
        rq_free(pl->lr);
        rq_free(pl->li);
        rq_free(pl->adiag);
        rq_free(pl->Cvr);
        rq_free(pl->Cvi);
        rq_free(pl->Yr);
        rq_free(pl->Yi);
        pl->lr = pl->li = pl->adiag = pl->Cvr = pl->Cvi = pl->Yr = pl->Yi = NULL;
    }
    return st;
}

/* ---- state-space kernels -------------------------------------------------------- */
/*
 * Right-hand sides live in rows of 2*mp doubles: mp real parts, then mp
 * imaginary parts (mp = m rounded up to 4: the m inputs, zero padding).  The
 * estimator column takes the first padding column when there is one (m not a
 * multiple of 4); otherwise it lives in two vectors of its own (est_in == 0),
 * updated by est_c / est_avx2 with the same fused operations per element as
 * upd_c, so where it lives changes no bit of rcond.
 */

/* W[i] -= sum_t R(i, t) Z[t] for rows i < nr, R(i, t) = Rr[i*si + t*st] +
 * j Ri[..] (Ri NULL: real R), Z[t] the row at Z + t*2*mp.  Per element and
 * term t, in this order (the vector kernels do exactly the same):
 *   wr = fma(-br, zr, wr);  wi = fma(-br, zi, wi);
 *   wr = fma( bi, zi, wr);  wi = fma(-bi, zr, wi);   (complex R only)
 * A real R skips the bi terms rather than multiplying by 0: 0 * inf would be
 * NaN and -0 + 0 would lose the sign of a zero. */
static void upd_c(size_t nr, size_t nt, const double *Rr, const double *Ri, size_t si, size_t st,
                  const double *Z, double *W, size_t mp)
{
    size_t w2 = 2 * mp;
    for (size_t i = 0; i < nr; i++) {
        double *wr = W + i * w2, *wi = wr + mp;
        for (size_t t = 0; t < nt; t++) {
            double br = Rr[i * si + t * st];
            const double *zr = Z + t * w2, *zi = zr + mp;
            if (Ri) {
                double bi = Ri[i * si + t * st];
                for (size_t r = 0; r < mp; r++) {
                    double a = fma(-br, zr[r], wr[r]), b = fma(-br, zi[r], wi[r]);
                    wr[r] = fma(bi, zi[r], a);
                    wi[r] = fma(-bi, zr[r], b);
                }
            } else {
                for (size_t r = 0; r < mp; r++) {
                    wr[r] = fma(-br, zr[r], wr[r]);
                    wi[r] = fma(-br, zi[r], wi[r]);
                }
            }
        }
    }
}

#ifdef RQ_FRF_X86
/* One panel of NV vectors (4 NV right-hand sides) starting at column q. */
__attribute__((target("avx2,fma"), always_inline)) static inline void
upd_panel(size_t nr, size_t nt, const double *Rr, const double *Ri, size_t si, size_t st,
          const double *Z, double *W, size_t mp, size_t q, const int NV)
{
    size_t w2 = 2 * mp;
    for (size_t i = 0; i < nr; i++) {
        double *wr = W + i * w2 + q, *wi = wr + mp;
        __m256d ar[4], ai[4];
#pragma GCC unroll 4
        for (int v = 0; v < NV; v++) {
            ar[v] = _mm256_loadu_pd(wr + 4 * v);
            ai[v] = _mm256_loadu_pd(wi + 4 * v);
        }
        const double *rr = Rr + i * si;
        if (Ri) {
            const double *ri = Ri + i * si;
            for (size_t t = 0; t < nt; t++) {
                __m256d br = _mm256_broadcast_sd(rr + t * st);
                __m256d bi = _mm256_broadcast_sd(ri + t * st);
                const double *zr = Z + t * w2 + q, *zi = zr + mp;
#pragma GCC unroll 4
                for (int v = 0; v < NV; v++) {
                    __m256d xr = _mm256_loadu_pd(zr + 4 * v), xi = _mm256_loadu_pd(zi + 4 * v);
                    ar[v] = _mm256_fnmadd_pd(br, xr, ar[v]);
                    ai[v] = _mm256_fnmadd_pd(br, xi, ai[v]);
                    ar[v] = _mm256_fmadd_pd(bi, xi, ar[v]);
                    ai[v] = _mm256_fnmadd_pd(bi, xr, ai[v]);
                }
            }
        } else {
            for (size_t t = 0; t < nt; t++) {
                __m256d br = _mm256_broadcast_sd(rr + t * st);
                const double *zr = Z + t * w2 + q, *zi = zr + mp;
#pragma GCC unroll 4
                for (int v = 0; v < NV; v++) {
                    ar[v] = _mm256_fnmadd_pd(br, _mm256_loadu_pd(zr + 4 * v), ar[v]);
                    ai[v] = _mm256_fnmadd_pd(br, _mm256_loadu_pd(zi + 4 * v), ai[v]);
                }
            }
        }
#pragma GCC unroll 4
        for (int v = 0; v < NV; v++) {
            _mm256_storeu_pd(wr + 4 * v, ar[v]);
            _mm256_storeu_pd(wi + 4 * v, ai[v]);
        }
    }
}

__attribute__((target("avx2,fma"))) static void upd_avx2(size_t nr, size_t nt, const double *Rr,
                                                         const double *Ri, size_t si, size_t st,
                                                         const double *Z, double *W, size_t mp)
{
    size_t q = 0;
    for (; q + 16 <= mp; q += 16) upd_panel(nr, nt, Rr, Ri, si, st, Z, W, mp, q, 4);
    switch ((mp - q) / 4) {
    case 3: upd_panel(nr, nt, Rr, Ri, si, st, Z, W, mp, q, 3); break;
    case 2: upd_panel(nr, nt, Rr, Ri, si, st, Z, W, mp, q, 2); break;
    case 1: upd_panel(nr, nt, Rr, Ri, si, st, Z, W, mp, q, 1); break;
    default: break;
    }
}
#endif

#ifdef RQ_FRF_X86
/* Two rows at a time: the loads of Z are shared and there are twice as many
 * independent accumulators (needs the 32 vector registers of AVX-512VL).
 * Each row gets exactly upd_panel's operations in upd_panel's order (the
 * interleaving of the two rows changes no row's arithmetic), and an odd
 * last row goes to upd_avx2: the same bits as the one-row kernels. */
__attribute__((target("avx2,fma,avx512f,avx512vl"), always_inline)) static inline void
upd_panel2(size_t nr, size_t nt, const double *Rr, const double *Ri, size_t si, size_t st,
           const double *Z, double *W, size_t mp, size_t q, const int NV)
{
    size_t w2 = 2 * mp, i = 0;
    for (; i + 2 <= nr; i += 2) {
        double *wr0 = W + i * w2 + q, *wi0 = wr0 + mp, *wr1 = wr0 + w2, *wi1 = wi0 + w2;
        __m256d ar0[4], ai0[4], ar1[4], ai1[4];
#pragma GCC unroll 4
        for (int v = 0; v < NV; v++) {
            ar0[v] = _mm256_loadu_pd(wr0 + 4 * v);
            ai0[v] = _mm256_loadu_pd(wi0 + 4 * v);
            ar1[v] = _mm256_loadu_pd(wr1 + 4 * v);
            ai1[v] = _mm256_loadu_pd(wi1 + 4 * v);
        }
        const double *rr = Rr + i * si;
        if (Ri) {
            const double *ri = Ri + i * si;
            for (size_t t = 0; t < nt; t++) {
                __m256d br0 = _mm256_broadcast_sd(rr + t * st), bi0 = _mm256_broadcast_sd(ri + t * st);
                __m256d br1 = _mm256_broadcast_sd(rr + si + t * st);
                __m256d bi1 = _mm256_broadcast_sd(ri + si + t * st);
                const double *zr = Z + t * w2 + q, *zi = zr + mp;
#pragma GCC unroll 4
                for (int v = 0; v < NV; v++) {
                    __m256d xr = _mm256_loadu_pd(zr + 4 * v), xi = _mm256_loadu_pd(zi + 4 * v);
                    ar0[v] = _mm256_fnmadd_pd(br0, xr, ar0[v]);
                    ai0[v] = _mm256_fnmadd_pd(br0, xi, ai0[v]);
                    ar1[v] = _mm256_fnmadd_pd(br1, xr, ar1[v]);
                    ai1[v] = _mm256_fnmadd_pd(br1, xi, ai1[v]);
                    ar0[v] = _mm256_fmadd_pd(bi0, xi, ar0[v]);
                    ai0[v] = _mm256_fnmadd_pd(bi0, xr, ai0[v]);
                    ar1[v] = _mm256_fmadd_pd(bi1, xi, ar1[v]);
                    ai1[v] = _mm256_fnmadd_pd(bi1, xr, ai1[v]);
                }
            }
        } else {
            for (size_t t = 0; t < nt; t++) {
                __m256d br0 = _mm256_broadcast_sd(rr + t * st);
                __m256d br1 = _mm256_broadcast_sd(rr + si + t * st);
                const double *zr = Z + t * w2 + q, *zi = zr + mp;
#pragma GCC unroll 4
                for (int v = 0; v < NV; v++) {
                    __m256d xr = _mm256_loadu_pd(zr + 4 * v), xi = _mm256_loadu_pd(zi + 4 * v);
                    ar0[v] = _mm256_fnmadd_pd(br0, xr, ar0[v]);
                    ai0[v] = _mm256_fnmadd_pd(br0, xi, ai0[v]);
                    ar1[v] = _mm256_fnmadd_pd(br1, xr, ar1[v]);
                    ai1[v] = _mm256_fnmadd_pd(br1, xi, ai1[v]);
                }
            }
        }
#pragma GCC unroll 4
        for (int v = 0; v < NV; v++) {
            _mm256_storeu_pd(wr0 + 4 * v, ar0[v]);
            _mm256_storeu_pd(wi0 + 4 * v, ai0[v]);
            _mm256_storeu_pd(wr1 + 4 * v, ar1[v]);
            _mm256_storeu_pd(wi1 + 4 * v, ai1[v]);
        }
    }
}

__attribute__((target("avx2,fma,avx512f,avx512vl"))) static void
upd_avx512(size_t nr, size_t nt, const double *Rr, const double *Ri, size_t si, size_t st,
           const double *Z, double *W, size_t mp)
{
    size_t q = 0, ne = nr & ~(size_t)1;
    for (; q + 16 <= mp; q += 16) upd_panel2(ne, nt, Rr, Ri, si, st, Z, W, mp, q, 4);
    switch ((mp - q) / 4) {
    case 3: upd_panel2(ne, nt, Rr, Ri, si, st, Z, W, mp, q, 3); break;
    case 2: upd_panel2(ne, nt, Rr, Ri, si, st, Z, W, mp, q, 2); break;
    case 1: upd_panel2(ne, nt, Rr, Ri, si, st, Z, W, mp, q, 1); break;
    default: break;
    }
    if (ne < nr) upd_avx2(1, nt, Rr + ne * si, Ri ? Ri + ne * si : NULL, si, st, Z, W + ne * 2 * mp, mp);
}
#endif

/* The estimator column kept apart: w[i] -= sum_t R(i, t) z[t] for i < nr,
 * R(i, t) = Rr[i + t*ld] + j Ri[i + t*ld] (complex), z = (zr, zi) and
 * w = (wr, wi) split vectors; per element and t exactly upd_c's operations. */
static inline void est_rows(size_t i0, size_t nr, size_t nt, const double *Rr, const double *Ri,
                            size_t ld, const double *zr, const double *zi, double *wr, double *wi)
{
    for (size_t i = i0; i < nr; i++) {
        double a = wr[i], b = wi[i];
        for (size_t t = 0; t < nt; t++) {
            double br = Rr[i + t * ld], bi = Ri[i + t * ld];
            a = fma(-br, zr[t], a);
            b = fma(-br, zi[t], b);
            a = fma(bi, zi[t], a);
            b = fma(-bi, zr[t], b);
        }
        wr[i] = a;
        wi[i] = b;
    }
}

static void est_c(size_t nr, size_t nt, const double *Rr, const double *Ri, size_t ld,
                  const double *zr, const double *zi, double *wr, double *wi)
{
    est_rows(0, nr, nt, Rr, Ri, ld, zr, zi, wr, wi);
}

#ifdef RQ_FRF_X86
/* Sixteen rows at a time (four vectors of four: eight independent chains of
 * fused operations), then eight, the rest as est_c. */
__attribute__((target("avx2,fma"), always_inline)) static inline void
est_block(size_t i, size_t nt, const double *Rr, const double *Ri, size_t ld, const double *zr,
          const double *zi, double *wr, double *wi, const int NV)
{
    __m256d a[4], b[4];
#pragma GCC unroll 4
    for (int v = 0; v < NV; v++) {
        a[v] = _mm256_loadu_pd(wr + i + 4 * v);
        b[v] = _mm256_loadu_pd(wi + i + 4 * v);
    }
    for (size_t t = 0; t < nt; t++) {
        __m256d xr = _mm256_broadcast_sd(zr + t), xi = _mm256_broadcast_sd(zi + t);
        const double *rr = Rr + i + t * ld, *ri = Ri + i + t * ld;
#pragma GCC unroll 4
        for (int v = 0; v < NV; v++) {
            __m256d r = _mm256_loadu_pd(rr + 4 * v), q = _mm256_loadu_pd(ri + 4 * v);
            a[v] = _mm256_fnmadd_pd(r, xr, a[v]);
            b[v] = _mm256_fnmadd_pd(r, xi, b[v]);
            a[v] = _mm256_fmadd_pd(q, xi, a[v]);
            b[v] = _mm256_fnmadd_pd(q, xr, b[v]);
        }
    }
#pragma GCC unroll 4
    for (int v = 0; v < NV; v++) {
        _mm256_storeu_pd(wr + i + 4 * v, a[v]);
        _mm256_storeu_pd(wi + i + 4 * v, b[v]);
    }
}

__attribute__((target("avx2,fma"))) static void est_avx2(size_t nr, size_t nt, const double *Rr,
                                                         const double *Ri, size_t ld,
                                                         const double *zr, const double *zi,
                                                         double *wr, double *wi)
{
    size_t i = 0;
    for (; i + 16 <= nr; i += 16) est_block(i, nt, Rr, Ri, ld, zr, zi, wr, wi, 4);
    for (; i + 8 <= nr; i += 8) est_block(i, nt, Rr, Ri, ld, zr, zi, wr, wi, 2);
    est_rows(i, nr, nt, Rr, Ri, ld, zr, zi, wr, wi);
}
#endif

/* The column operations of one elimination step on rows 0..j-1 (j >= 1).
 * h is column j-1 of -H, (cr, ci) the carried column, (sr, si) the slot that
 * receives column j of R, (lr, li) the multiplier.
 *   keep (no exchange): slot = c;       c = h - l c
 *   swap (exchange):    slot = h;       c = c - l h
 * The diagonal term j omega of column j-1 and the pivot row j are fixed up by
 * the caller.
 *
 * elim_rows does rows i0..j-1 one at a time with the fused operations of
 * elim_avx2's vector body, in its order; the portable kernel and the vector
 * kernel's tail both use it, so a row's bits depend neither on the CPU nor
 * on where the vector boundary falls.  The fma(.., 0.0) in -(lr b + li a)
 * is the vector code's (it turns a -0 product into +0). */
static inline void elim_rows(size_t i0, size_t j, int swap, const double *h, double *cr,
                             double *ci, double *sr, double *si, double lr, double li)
{
    if (!swap) {
        for (size_t i = i0; i < j; i++) {
            double a = cr[i], b = ci[i];
            sr[i] = a;
            si[i] = b;
            cr[i] = fma(li, b, fma(-lr, a, h[i]));
            ci[i] = fma(-li, a, fma(-lr, b, 0.0));
        }
    } else {
        for (size_t i = i0; i < j; i++) {
            sr[i] = h[i];
            si[i] = 0.0;
            cr[i] = fma(-lr, h[i], cr[i]);
            ci[i] = fma(-li, h[i], ci[i]);
        }
    }
}

static void elim_c(size_t j, int swap, const double *h, double *cr, double *ci, double *sr,
                   double *si, double lr, double li)
{
    elim_rows(0, j, swap, h, cr, ci, sr, si, lr, li);
}

#ifdef RQ_FRF_X86
__attribute__((target("avx2,fma"))) static void elim_avx2(size_t j, int swap, const double *h,
                                                          double *cr, double *ci, double *sr,
                                                          double *si, double lr, double li)
{
    size_t i = 0;
    __m256d vlr = _mm256_set1_pd(lr), vli = _mm256_set1_pd(li);
    if (!swap) {
        __m256d zero = _mm256_setzero_pd();
        for (; i + 4 <= j; i += 4) {
            __m256d a = _mm256_loadu_pd(cr + i), b = _mm256_loadu_pd(ci + i);
            __m256d hv = _mm256_loadu_pd(h + i);
            _mm256_storeu_pd(sr + i, a);
            _mm256_storeu_pd(si + i, b);
            /* h - (lr a - li b) and -(lr b + li a) */
            __m256d t = _mm256_fmadd_pd(vli, b, _mm256_fnmadd_pd(vlr, a, hv));
            __m256d u = _mm256_fnmadd_pd(vli, a, _mm256_fnmadd_pd(vlr, b, zero));
            _mm256_storeu_pd(cr + i, t);
            _mm256_storeu_pd(ci + i, u);
        }
    } else {
        __m256d zero = _mm256_setzero_pd();
        for (; i + 4 <= j; i += 4) {
            __m256d hv = _mm256_loadu_pd(h + i);
            _mm256_storeu_pd(sr + i, hv);
            _mm256_storeu_pd(si + i, zero);
            _mm256_storeu_pd(cr + i, _mm256_fnmadd_pd(vlr, hv, _mm256_loadu_pd(cr + i)));
            _mm256_storeu_pd(ci + i, _mm256_fnmadd_pd(vli, hv, _mm256_loadu_pd(ci + i)));
        }
    }
    elim_rows(i, j, swap, h, cr, ci, sr, si, lr, li); /* the tail, as elim_c */
}
#endif

/* Per-call workspace of the state-space solve. */
typedef struct ss_ws {
    size_t mp;
    int est_in;     /* the estimator is column m of W (else er, ei) */
    double *W;      /* n rows of 2 mp: right-hand sides, then Z, then X */
    double *er, *ei; /* the estimator column when not in W (n each) */
    double *cr, *ci; /* carried column */
    double *Sr, *Si; /* RQ_FRF_NB slots of n: the current block of R columns */
    double *lr, *li; /* multipliers */
    unsigned char *swap;
    double *Gw;     /* p rows of 2 mp */
    double *Tr, *Ti; /* modal form: (s - lambda_k)^-1 Y, n-by-m; Gr, Gi p-by-m */
    double *Gr, *Gi;
} ss_ws;

static void ss_ws_free(ss_ws *w)
{
    rq_free(w->W);
    rq_free(w->er);
    rq_free(w->ei);
    rq_free(w->cr);
    rq_free(w->ci);
    rq_free(w->Sr);
    rq_free(w->Si);
    rq_free(w->lr);
    rq_free(w->li);
    rq_free(w->swap);
    rq_free(w->Gw);
    rq_free(w->Tr);
    rq_free(w->Ti);
    rq_free(w->Gr);
    rq_free(w->Gi);
    memset(w, 0, sizeof *w);
}

static int ss_ws_init(ss_ws *w, const rq_frf_plan *pl)
{
    size_t n = pl->n ? pl->n : 1;
    memset(w, 0, sizeof *w);
    if (pl->modal_fast) {
        size_t nm = n * pl->m + 1, pm = pl->p * pl->m + 1;
        w->Tr = rq_malloc_array(nm, sizeof *w->Tr);
        w->Ti = rq_malloc_array(nm, sizeof *w->Ti);
        w->Gr = rq_malloc_array(pm, sizeof *w->Gr);
        w->Gi = rq_malloc_array(pm, sizeof *w->Gi);
        if (!w->Tr || !w->Ti || !w->Gr || !w->Gi) {
            ss_ws_free(w);
            return 0;
        }
        return 1;
    }
    w->mp = round4(pl->m);
    w->est_in = w->mp > pl->m;
    if (!w->est_in) {
        w->er = rq_malloc_array(n, sizeof *w->er);
        w->ei = rq_malloc_array(n, sizeof *w->ei);
        if (!w->er || !w->ei) {
            ss_ws_free(w);
            return 0;
        }
    }
    w->W = rq_malloc_array(n * 2 * (w->mp ? w->mp : 1), sizeof *w->W);
    w->cr = rq_malloc_array(n, sizeof *w->cr);
    w->ci = rq_malloc_array(n, sizeof *w->ci);
    w->Sr = rq_malloc_array(n * RQ_FRF_NB, sizeof *w->Sr);
    w->Si = rq_malloc_array(n * RQ_FRF_NB, sizeof *w->Si);
    w->lr = rq_malloc_array(n, sizeof *w->lr);
    w->li = rq_malloc_array(n, sizeof *w->li);
    w->swap = rq_malloc_array(n, sizeof *w->swap);
    w->Gw = rq_malloc_array((pl->p ? pl->p : 1) * 2 * (w->mp ? w->mp : 1), sizeof *w->Gw);
    if (!w->W || !w->cr || !w->ci || !w->Sr || !w->Si || !w->lr || !w->li || !w->swap || !w->Gw) {
        ss_ws_free(w);
        return 0;
    }
    return 1;
}

static double cabs1(double re, double im) { return fabs(re) + fabs(im); }

/* 1 / (a + j b), a + j b != 0 (Smith's algorithm). */
static void cinv(double a, double b, double *re, double *im)
{
    if (fabs(a) >= fabs(b)) {
        double r = b / a, d = a + b * r;
        *re = 1.0 / d;
        *im = -r / d;
    } else {
        double r = a / b, d = b + a * r;
        *re = r / d;
        *im = -1.0 / d;
    }
}

/* g += Cv t (p outputs, n modes; Cv split p-by-n, t and g split vectors). */
static void modal_acc(size_t n, size_t p, size_t ld, const double *restrict Cr, const double *restrict Ci,
                      const double *restrict tr, const double *restrict ti, double *restrict gr,
                      double *restrict gi)
{
    for (size_t k = 0; k < n; k++) {
        double a = tr[k], b = ti[k];
        const double *restrict cr = Cr + k * ld, *restrict ci = Ci + k * ld;
        for (size_t o = 0; o < p; o++) {
            gr[o] += cr[o] * a - ci[o] * b;
            gi[o] += cr[o] * b + ci[o] * a;
        }
    }
}

#ifdef RQ_FRF_X86
/* modal_acc with four outputs per vector: the same products and sums, unfused,
 * in the same order (the same bits). */
__attribute__((target("avx2,fma"))) static void
modal_acc_avx2(size_t n, size_t p, const double *restrict Cr, const double *restrict Ci,
               const double *restrict tr, const double *restrict ti, double *restrict gr,
               double *restrict gi)
{
    size_t o = 0;
    for (; o + 8 <= p; o += 8) {
        __m256d r0 = _mm256_loadu_pd(gr + o), r1 = _mm256_loadu_pd(gr + o + 4);
        __m256d i0 = _mm256_loadu_pd(gi + o), i1 = _mm256_loadu_pd(gi + o + 4);
        for (size_t k = 0; k < n; k++) {
            __m256d a = _mm256_broadcast_sd(tr + k), b = _mm256_broadcast_sd(ti + k);
            const double *cr = Cr + k * p + o, *ci = Ci + k * p + o;
            __m256d c0 = _mm256_loadu_pd(cr), c1 = _mm256_loadu_pd(cr + 4);
            __m256d d0 = _mm256_loadu_pd(ci), d1 = _mm256_loadu_pd(ci + 4);
            r0 = _mm256_add_pd(r0, _mm256_sub_pd(_mm256_mul_pd(c0, a), _mm256_mul_pd(d0, b)));
            r1 = _mm256_add_pd(r1, _mm256_sub_pd(_mm256_mul_pd(c1, a), _mm256_mul_pd(d1, b)));
            i0 = _mm256_add_pd(i0, _mm256_add_pd(_mm256_mul_pd(c0, b), _mm256_mul_pd(d0, a)));
            i1 = _mm256_add_pd(i1, _mm256_add_pd(_mm256_mul_pd(c1, b), _mm256_mul_pd(d1, a)));
        }
        _mm256_storeu_pd(gr + o, r0);
        _mm256_storeu_pd(gr + o + 4, r1);
        _mm256_storeu_pd(gi + o, i0);
        _mm256_storeu_pd(gi + o + 4, i1);
    }
    if (o < p) modal_acc(n, p - o, p, Cr + o, Ci + o, tr, ti, gr + o, gi + o);
}
#endif

/* G(j omega) in modal form (modal_fast_setup).  rcond = min_k |j omega -
 * lambda_k| / (||j omega I - A_b||_inf cond_1(V)): ||M^-1|| <= cond(V) /
 * min_k |j omega - lambda_k| for M = V (j omega I - Lambda) V^-1, so this is
 * a lower bound of M's reciprocal condition number (up to the estimate of
 * cond(V) and the change of norm). */
static rq_status modal_fast_solve(const rq_frf_plan *pl, ss_ws *ws, double omega, rq_cplx *G,
                                  size_t ldg, double *rcond)
{
    const size_t n = pl->n, m = pl->m, p = pl->p;
    double anorm = 0.0, dmin = HUGE_VAL;
    *rcond = 0.0;
    for (size_t i = 0; i < n; i++) {
        double s = pl->offsum[i] + hypot(pl->adiag[i], omega);
        if (s > anorm) anorm = s;
    }
    for (size_t k = 0; k < n; k++) {
        double a = -pl->lr[k], b = omega - pl->li[k], d = hypot(a, b), dr, di;
        if (d < dmin) dmin = d;
        if (a == 0.0 && b == 0.0) return RQ_ERR_NUMERIC;
        cinv(a, b, &dr, &di);
        for (size_t r = 0; r < m; r++) {
            double yr = pl->Yr[k + r * n], yi = pl->Yi[k + r * n];
            ws->Tr[k + r * n] = dr * yr - di * yi;
            ws->Ti[k + r * n] = dr * yi + di * yr;
        }
    }
    for (size_t r = 0; r < m; r++) {
        double *gr = ws->Gr + r * p, *gi = ws->Gi + r * p;
        for (size_t o = 0; o < p; o++) {
            gr[o] = pl->D ? pl->D[o + r * p] : 0.0;
            gi[o] = 0.0;
        }
#ifdef RQ_FRF_X86
        if (pl->avx2)
            modal_acc_avx2(n, p, pl->Cvr, pl->Cvi, ws->Tr + r * n, ws->Ti + r * n, gr, gi);
        else
#endif
            modal_acc(n, p, p, pl->Cvr, pl->Cvi, ws->Tr + r * n, ws->Ti + r * n, gr, gi);
        for (size_t o = 0; o < p; o++) {
            if (!isfinite(gr[o]) || !isfinite(gi[o])) return RQ_ERR_NUMERIC;
            G[o + r * ldg] = CMPLX(gr[o], gi[o]);
        }
    }
    double rc = anorm > 0.0 ? dmin / (anorm * pl->kappa) : 1.0;
    *rcond = rc < 1.0 ? rc : 1.0;
    return RQ_OK;
}

/* Solve (j omega I - H) X = Bt and form G; see the file comment.  Returns
 * RQ_OK, or RQ_ERR_NUMERIC with *rcond = 0 when a pivot is exactly zero or
 * a value is not finite (the caller zeroes G). */
static rq_status ss_solve(const rq_frf_plan *pl, ss_ws *ws, double omega, rq_cplx *G, size_t ldg,
                          double *rcond)
{
    const size_t n = pl->n, m = pl->m, p = pl->p, mp = ws->mp, w2 = 2 * mp;
    /* the estimator column: (Er[i*es], Ei[i*es]) for row i */
    const size_t es = ws->est_in ? w2 : 1;
    double *Er = ws->est_in ? ws->W + m : ws->er, *Ei = ws->est_in ? ws->W + mp + m : ws->ei;
    const double *nh = pl->negH;
    double *W = ws->W, *cr = ws->cr, *ci = ws->ci, *Sr = ws->Sr, *Si = ws->Si;
    void (*upd)(size_t, size_t, const double *, const double *, size_t, size_t, const double *,
                double *, size_t) = upd_c;
    void (*elim)(size_t, int, const double *, double *, double *, double *, double *, double,
                 double) = elim_c;
    void (*est)(size_t, size_t, const double *, const double *, size_t, const double *,
                const double *, double *, double *) = est_c;
#ifdef RQ_FRF_X86
    if (pl->avx2) {
        upd = pl->avx2 > 1 ? upd_avx512 : upd_avx2;
        elim = elim_avx2;
        est = est_avx2;
    }
#endif
    *rcond = 0.0;

    /* Right-hand sides: Q^T B, the estimator column (filled in as we go), padding. */
    for (size_t i = 0; i < n; i++) {
        double *wr = W + i * w2;
        for (size_t r = 0; r < m; r++) wr[r] = pl->Bt[i + r * n];
        for (size_t r = m; r < w2; r++) wr[r] = 0.0;
        Er[i * es] = 0.0;
        Ei[i * es] = 0.0;
    }
    double anorm = 0.0;
    for (size_t j = 0; j < n; j++) {
        double s = pl->offsum[j] + hypot(nh[j + j * n], omega);
        if (s > anorm) anorm = s;
    }

    if (n > 0) {
        /* Carried column: column n-1 of M. */
        for (size_t i = 0; i < n; i++) {
            cr[i] = nh[i + (n - 1) * n];
            ci[i] = 0.0;
        }
        ci[n - 1] = omega;
        size_t k = n - 1;
        for (;;) {
            size_t kb = k + 1 >= RQ_FRF_NB ? k + 1 - RQ_FRF_NB : 0, nt = k - kb + 1;
            /* Finish columns k down to kb of R into slots j - kb. */
            for (size_t j = k + 1; j-- > kb;) {
                double *sr = Sr + (j - kb) * n, *si = Si + (j - kb) * n;
                if (j == 0) {
                    sr[0] = cr[0];
                    si[0] = ci[0];
                    if (cr[0] == 0.0 && ci[0] == 0.0) return RQ_ERR_NUMERIC;
                    break;
                }
                const double *h = nh + (j - 1) * n;
                double a = h[j], c_r = cr[j], c_i = ci[j];
                int swap = cabs1(c_r, c_i) < fabs(a);
                double lr, li;
                if (!swap) {
                    if (c_r == 0.0 && c_i == 0.0) return RQ_ERR_NUMERIC;
                    double ir, ii;
                    cinv(c_r, c_i, &ir, &ii);
                    lr = a * ir;
                    li = a * ii;
                } else {
                    lr = c_r / a;
                    li = c_i / a;
                }
                elim(j, swap, h, cr, ci, sr, si, lr, li);
                if (!swap) {
                    sr[j] = c_r;
                    si[j] = c_i;
                    ci[j - 1] += omega; /* diagonal of column j-1 */
                } else {
                    sr[j] = a;
                    si[j] = 0.0;
                    si[j - 1] = omega;
                    cr[j - 1] += li * omega;
                    ci[j - 1] -= lr * omega;
                }
                ws->lr[j] = lr;
                ws->li[j] = li;
                ws->swap[j] = (unsigned char)swap;
            }
            /* Back substitution inside the block, rows k down to kb. */
            for (size_t j = k + 1; j-- > kb;) {
                const double *sr = Sr + (j - kb) * n, *si = Si + (j - kb) * n;
                double pr, pi;
                cinv(sr[j], si[j], &pr, &pi);
                double *zr = W + j * w2, *zi = zr + mp;
                /* Estimator: b_j of modulus one in the direction of the partial sum. */
                double *ezr = Er + j * es, *ezi = Ei + j * es;
                double er = *ezr, ei = *ezi, ea = hypot(er, ei);
                if (ea > 0.0) {
                    *ezr = er + er / ea;
                    *ezi = ei + ei / ea;
                } else {
                    *ezr = 1.0;
                    *ezi = 0.0;
                }
                for (size_t r = 0; r < m; r++) {
                    double a = zr[r], b = zi[r];
                    zr[r] = a * pr - b * pi;
                    zi[r] = a * pi + b * pr;
                }
                {
                    double a = *ezr, b = *ezi;
                    *ezr = a * pr - b * pi;
                    *ezi = a * pi + b * pr;
                }
                for (size_t i = kb; i < j; i++) {
                    double br = sr[i], bi = si[i];
                    double *wr = W + i * w2, *wi = wr + mp;
                    for (size_t r = 0; r < m; r++) {
                        wr[r] = wr[r] - br * zr[r] + bi * zi[r];
                        wi[r] = wi[r] - br * zi[r] - bi * zr[r];
                    }
                    double *fr = Er + i * es, *fi = Ei + i * es;
                    *fr = *fr - br * *ezr + bi * *ezi;
                    *fi = *fi - br * *ezi - bi * *ezr;
                }
            }
            /* The rest of the rows at once. */
            if (kb > 0) {
                upd(kb, nt, Sr, Si, 1, n, W + kb * w2, W, mp);
                if (!ws->est_in) est(kb, nt, Sr, Si, n, Er + kb, Ei + kb, Er, Ei);
            }
            if (kb == 0) break;
            k = kb - 1;
        }
        /* X = F Z: F = F_{n-1} ... F_1, F_j = (exchange of j-1, j) (I - l_j e_j e_{j-1}^T). */
        for (size_t j = 1; j < n; j++) {
            double lr = ws->lr[j], li = ws->li[j];
            double *ar = W + (j - 1) * w2, *ai = ar + mp, *br = W + j * w2, *bi = br + mp;
            size_t mw = ws->est_in ? m + 1 : m; /* the columns of W in use */
            for (size_t r = 0; r < mw; r++) {
                double xr = ar[r], xi = ai[r];
                br[r] = br[r] - (lr * xr - li * xi);
                bi[r] = bi[r] - (lr * xi + li * xr);
            }
            if (!ws->est_in) {
                double xr = Er[j - 1], xi = Ei[j - 1];
                Er[j] = Er[j] - (lr * xr - li * xi);
                Ei[j] = Ei[j] - (lr * xi + li * xr);
                if (ws->swap[j]) {
                    Er[j - 1] = Er[j];
                    Er[j] = xr;
                    double t = Ei[j - 1];
                    Ei[j - 1] = Ei[j];
                    Ei[j] = t;
                }
            }
            if (ws->swap[j])
                for (size_t r = 0; r < mw; r++) {
                    double t = ar[r];
                    ar[r] = br[r];
                    br[r] = t;
                    t = ai[r];
                    ai[r] = bi[r];
                    bi[r] = t;
                }
        }
        /* ||M^-1||_inf >= ||x||_inf / ||b||_inf for every column solved; for
         * the estimator column (|b_j| = 1) this is the measure its choice of
         * b maximises (for M^-1 ~ u v^H / sigma the best b_j is the phase of
         * v_j, giving ||M^-1||_inf exactly). */
        double inv = 0.0;
        for (size_t r = 0; r <= m; r++) {
            const double *xr = r < m ? W + r : Er, *xi = r < m ? W + mp + r : Ei;
            size_t sx = r < m ? w2 : es;
            double s2 = 0.0, s;
            for (size_t i = 0; i < n; i++) {
                double a = xr[i * sx], b = xi[i * sx];
                s2 = fmax(s2, a * a + b * b);
            }
            s = sqrt(s2);
            if (!isfinite(s2) || s2 < DBL_MIN) { /* the squares over- or underflowed */
                s = 0.0;
                for (size_t i = 0; i < n; i++) s = fmax(s, hypot(xr[i * sx], xi[i * sx]));
            }
            double b = r < m ? pl->bnorm[r] : 1.0;
            if (!isfinite(s)) return RQ_ERR_NUMERIC;
            if (b > 0.0 && s / b > inv) inv = s / b;
        }
        *rcond = anorm > 0.0 && inv > 0.0 ? 1.0 / (anorm * inv) : 1.0;
    } else {
        *rcond = 1.0;
    }

    /* G = (C Q) X + D. */
    double *Gw = ws->Gw;
    for (size_t o = 0; o < p; o++) {
        double *g = Gw + o * w2;
        for (size_t r = 0; r < w2; r++) g[r] = 0.0;
        if (pl->D)
            for (size_t r = 0; r < m; r++) g[r] = pl->D[o + r * p];
    }
    if (n > 0 && p > 0) upd(p, n, pl->negCt, NULL, n, 1, W, Gw, mp);
    for (size_t r = 0; r < m; r++)
        for (size_t o = 0; o < p; o++) {
            double a = Gw[o * w2 + r], b = Gw[o * w2 + mp + r];
            if (!isfinite(a) || !isfinite(b)) {
                *rcond = 0.0;
                return RQ_ERR_NUMERIC;
            }
            G[o + r * ldg] = CMPLX(a, b);
        }
    return RQ_OK;
}

/* ---- second-order plan ---------------------------------------------------------- */

/* x = (q, q'):  A = [0 I; -M^-1 K  -M^-1 Cv],  B = [0; M^-1 Bf],  C = [Cd 0]. */
static rq_status mck_first_order(size_t n, size_t m, size_t p, const double *M, const double *Cv,
                                 const double *K, size_t ld, const double *Bf, size_t ldb,
                                 const double *Cd, size_t ldc, unsigned flags, rq_frf_plan **out)
{
    size_t N = 2 * n, w = 2 * n + m;
    rq_lu lu;
    rq_la_err e = rq_lu_factor(&lu, n, M, ld);
    if (e != RQ_LA_OK || lu.rcond < 1e-12) {
        rq_lu_free(&lu);
        return e == RQ_LA_NOMEM ? RQ_ERR_NOMEM : RQ_ERR_NUMERIC;
    }
    double *R = rq_malloc_array(n * w, sizeof *R), *A = rq_malloc_array(N * N, sizeof *A);
    double *B = rq_malloc_array(N * m, sizeof *B), *C = rq_malloc_array(p * N, sizeof *C);
    rq_status st = RQ_ERR_NOMEM;
    if (!R || !A || !B || !C) goto done;
    for (size_t i = 0; i < n; i++) {
        for (size_t j = 0; j < n; j++) {
            R[i + j * n] = K[i + j * ld];
            R[i + (n + j) * n] = Cv ? Cv[i + j * ld] : 0.0;
        }
        for (size_t r = 0; r < m; r++) R[i + (2 * n + r) * n] = Bf[i + r * ldb];
    }
    if ((e = rq_lu_solve(&lu, 0, w, R, n)) != RQ_LA_OK) {
        st = la_status(e);
        goto done;
    }
    memset(A, 0, N * N * sizeof *A);
    memset(B, 0, N * m * sizeof *B);
    memset(C, 0, p * N * sizeof *C);
    for (size_t i = 0; i < n; i++) {
        A[i + (n + i) * N] = 1.0;
        for (size_t j = 0; j < 2 * n; j++) A[n + i + j * N] = -R[i + j * n];
        for (size_t r = 0; r < m; r++) B[n + i + r * N] = R[i + (2 * n + r) * n];
        for (size_t o = 0; o < p; o++) C[o + i * p] = Cd[o + i * ldc];
    }
    st = rq_frf_plan_ss(N, m, p, A, N, B, N, C, p ? p : 1, NULL, 1, flags, out);
done:
    rq_lu_free(&lu);
    rq_free(R);
    rq_free(A);
    rq_free(B);
    rq_free(C);
    return st;
}

rq_status rq_frf_plan_mck(size_t n, size_t m, size_t p, const double *M, const double *Cv,
                          const double *K, size_t ld, const double *Bf, size_t ldb,
                          const double *Cd, size_t ldc, unsigned flags, rq_frf_plan **out)
{
    *out = NULL;
    if (!mat_ok(n, n, M, ld) || !mat_ok(n, n, K, ld) || (Cv && !mat_ok(n, n, Cv, ld)) ||
        !mat_ok(n, m, Bf, ldb) || !mat_ok(p, n, Cd, ldc))
        return RQ_ERR_INPUT;
    rq_frf_plan *pl = plan_new(RQ_FRF_MCK, n, m, p, flags);
    if (!pl) return RQ_ERR_NOMEM;
    if (flags & RQ_FRF_MCK_FIRST_ORDER) {
        rq_status st = mck_first_order(n, m, p, M, Cv, K, ld, Bf, ldb, Cd, ldc, flags, &pl->fo);
        if (st == RQ_ERR_NOMEM) goto fail;
        if (st == RQ_OK) { /* a singular M falls through to the dense path */
            *out = pl;
            return RQ_OK;
        }
    }
    pl->M = dup_mat(n, n, M, ld);
    pl->K = dup_mat(n, n, K, ld);
    pl->Bf = dup_mat(n, m, Bf, ldb);
    pl->Cd = dup_mat(p, n, Cd, ldc);
    if (!pl->M || !pl->K || !pl->Bf || !pl->Cd) goto fail;
    if (Cv && !(pl->Cv = dup_mat(n, n, Cv, ld))) goto fail;
    *out = pl;
    return RQ_OK;
fail:
    rq_frf_plan_free(pl);
    return RQ_ERR_NOMEM;
}

/* Dense complex LU of the dynamic stiffness (zgetrf/zgecon/zgetrs). */
static rq_status mck_solve(const rq_frf_plan *pl, double omega, rq_cplx *G, size_t ldg,
                           double *rcond)
{
    size_t n = pl->n, m = pl->m, p = pl->p;
    *rcond = 0.0;
    rq_cplx *Z = rq_malloc_array(n * n, sizeof *Z), *X = rq_malloc_array(n * m, sizeof *X);
    rq_status st = RQ_ERR_NOMEM;
    rq_zlu lu;
    memset(&lu, 0, sizeof lu);
    if (!Z || !X) goto done;
    double w2 = omega * omega;
    for (size_t j = 0; j < n; j++)
        for (size_t i = 0; i < n; i++) {
            size_t ij = i + j * n;
            Z[ij] = CMPLX(pl->K[ij] - w2 * pl->M[ij], pl->Cv ? omega * pl->Cv[ij] : 0.0);
        }
    for (size_t k = 0; k < n * m; k++) X[k] = pl->Bf[k];
    rq_la_err e = rq_zlu_factor(&lu, n, Z, n);
    *rcond = lu.rcond;
    if (e != RQ_LA_OK) {
        st = la_status(e);
        goto done;
    }
    if ((e = rq_zlu_solve(&lu, m, X, n)) != RQ_LA_OK) {
        st = la_status(e);
        goto done;
    }
    st = RQ_OK;
    for (size_t r = 0; r < m; r++)
        for (size_t o = 0; o < p; o++) {
            double a = 0.0, b = 0.0;
            for (size_t i = 0; i < n; i++) {
                double c = pl->Cd[o + i * p];
                a += c * creal(X[i + r * n]);
                b += c * cimag(X[i + r * n]);
            }
            if (!isfinite(a) || !isfinite(b)) st = RQ_ERR_NUMERIC;
            G[o + r * ldg] = CMPLX(a, b);
        }
done:
    rq_zlu_free(&lu);
    rq_free(Z);
    rq_free(X);
    return st;
}

/* ---- modal plan ------------------------------------------------------------------- */

rq_status rq_frf_plan_modal(size_t nm, size_t m, size_t p, const double *f_hz, const double *zeta,
                            const double *mu, const double *Phi_in, size_t ldi,
                            const double *Phi_out, size_t ldo, unsigned flags,
                            rq_frf_plan **out)
{
    *out = NULL;
    if (nm && (!f_hz || !zeta || !mu)) return RQ_ERR_INPUT;
    for (size_t k = 0; k < nm; k++)
        if (!isfinite(f_hz[k]) || f_hz[k] < 0.0 || !isfinite(zeta[k]) || zeta[k] < 0.0 ||
            !isfinite(mu[k]) || mu[k] <= 0.0)
            return RQ_ERR_INPUT;
    if (!mat_ok(m, nm, Phi_in, ldi) || !mat_ok(p, nm, Phi_out, ldo)) return RQ_ERR_INPUT;
    rq_frf_plan *pl = plan_new(RQ_FRF_MODAL, nm, m, p, flags);
    if (!pl) return RQ_ERR_NOMEM;
    pl->w = rq_malloc_array(nm, sizeof *pl->w);
    pl->zeta = rq_malloc_array(nm, sizeof *pl->zeta);
    pl->mu = rq_malloc_array(nm, sizeof *pl->mu);
    pl->Phi_in = dup_mat(m, nm, Phi_in, ldi);
    pl->Phi_out = dup_mat(p, nm, Phi_out, ldo);
    if (!pl->w || !pl->zeta || !pl->mu || !pl->Phi_in || !pl->Phi_out) {
        rq_frf_plan_free(pl);
        return RQ_ERR_NOMEM;
    }
    for (size_t k = 0; k < nm; k++) {
        pl->w[k] = 2.0 * M_PI * f_hz[k];
        pl->zeta[k] = zeta[k];
        pl->mu[k] = mu[k];
    }
    *out = pl;
    return RQ_OK;
}

static rq_status modal_solve(const rq_frf_plan *pl, double omega, rq_cplx *G, size_t ldg,
                             double *rcond)
{
    size_t nm = pl->n, m = pl->m, p = pl->p;
    double rc = 1.0;
    for (size_t r = 0; r < m; r++)
        for (size_t o = 0; o < p; o++) G[o + r * ldg] = 0.0;
    for (size_t k = 0; k < nm; k++) {
        double wk = pl->w[k], z = pl->zeta[k];
        double re = wk * wk - omega * omega, im = 2.0 * z * wk * omega;
        double scale = wk * wk + omega * omega + fabs(im);
        double c = scale > 0.0 ? hypot(re, im) / scale : 0.0;
        if (c < rc) rc = c;
        if (re == 0.0 && im == 0.0) {
            *rcond = 0.0;
            return RQ_ERR_NUMERIC;
        }
        double dr, di;
        cinv(pl->mu[k] * re, pl->mu[k] * im, &dr, &di);
        for (size_t r = 0; r < m; r++) {
            double fr = pl->Phi_in[r + k * m] * dr, fi = pl->Phi_in[r + k * m] * di;
            for (size_t o = 0; o < p; o++) {
                double s = pl->Phi_out[o + k * p];
                G[o + r * ldg] += CMPLX(s * fr, s * fi);
            }
        }
    }
    *rcond = rc;
    for (size_t r = 0; r < m; r++)
        for (size_t o = 0; o < p; o++)
            if (!isfinite(creal(G[o + r * ldg])) || !isfinite(cimag(G[o + r * ldg]))) {
                *rcond = 0.0;
                return RQ_ERR_NUMERIC;
            }
    return RQ_OK;
}

/* ---- evaluation ---------------------------------------------------------------------- */

static void zero_g(const rq_frf_plan *pl, rq_cplx *G, size_t ldg)
{
    for (size_t r = 0; r < pl->m; r++)
        for (size_t o = 0; o < pl->p; o++) G[o + r * ldg] = 0.0;
}

/* One frequency with a ready workspace (NULL unless the plan is state space). */
static rq_status eval_one(const rq_frf_plan *pl, ss_ws *ws, double omega, rq_cplx *G, size_t ldg,
                          double *rcond)
{
    rq_status st;
    *rcond = 0.0;
    switch (pl->kind) {
    case RQ_FRF_SS:
        st = pl->modal_fast ? modal_fast_solve(pl, ws, omega, G, ldg, rcond)
                            : ss_solve(pl, ws, omega, G, ldg, rcond);
        break;
    case RQ_FRF_MCK: st = mck_solve(pl, omega, G, ldg, rcond); break;
    default: st = modal_solve(pl, omega, G, ldg, rcond); break;
    }
    if (st == RQ_OK && !(*rcond >= RQ_FRF_RCOND_MIN)) st = RQ_ERR_NUMERIC;
    if (st != RQ_OK) zero_g(pl, G, ldg);
    return st;
}

static const rq_frf_plan *ss_of(const rq_frf_plan *pl)
{
    return pl->kind == RQ_FRF_MCK && pl->fo ? pl->fo : pl;
}

rq_status rq_frf_eval(const rq_frf_plan *plan, double omega, rq_cplx *G, size_t ldg,
                      double *rcond)
{
    double rc = 0.0;
    if (rcond) *rcond = 0.0;
    if (!isfinite(omega) || (plan->m && plan->p && (!G || ldg < plan->p))) return RQ_ERR_INPUT;
    const rq_frf_plan *sp = ss_of(plan);
    ss_ws ws;
    memset(&ws, 0, sizeof ws);
    if (sp->kind == RQ_FRF_SS && !ss_ws_init(&ws, sp)) return RQ_ERR_NOMEM;
    rq_status st = eval_one(sp, &ws, omega, G, ldg, &rc);
    ss_ws_free(&ws);
    if (rcond) *rcond = rc;
    return st;
}

typedef struct job {
    const rq_frf_plan *pl;
    size_t ldg;
    const double *omega;
    rq_cplx *G;
    double *rcond;
    ss_ws *ws; /* one per worker */
    atomic_int numeric, nomem;
} job;

static int work(size_t k, size_t worker, void *ctx)
{
    job *jb = ctx;
    double rc = 0.0;
    rq_status st = eval_one(jb->pl, &jb->ws[worker], jb->omega[k], jb->G + k * jb->ldg * jb->pl->m,
                            jb->ldg, &rc);
    if (jb->rcond) jb->rcond[k] = rc;
    if (st == RQ_ERR_NOMEM) atomic_store(&jb->nomem, 1);
    else if (st != RQ_OK) atomic_store(&jb->numeric, 1);
    return 0;
}

rq_status rq_frf_eval_many(const rq_frf_plan *plan, size_t nw, const double *omega, rq_cplx *G,
                           size_t ldg, int nthreads, double *rcond)
{
    const rq_frf_plan *sp = ss_of(plan);
    if (nw == 0) return RQ_OK;
    if (!omega || (plan->m && plan->p && (!G || ldg < plan->p))) return RQ_ERR_INPUT;
    for (size_t k = 0; k < nw; k++)
        if (!isfinite(omega[k])) return RQ_ERR_INPUT;
    size_t nt = rq_pool_workers(nthreads, nw);
    ss_ws *ws = rq_malloc_array(nt, sizeof *ws);
    if (!ws) return RQ_ERR_NOMEM;
    memset(ws, 0, nt * sizeof *ws);
    job jb;
    jb.pl = sp;
    jb.ldg = ldg;
    jb.omega = omega;
    jb.G = G;
    jb.rcond = rcond;
    jb.ws = ws;
    atomic_init(&jb.numeric, 0);
    atomic_init(&jb.nomem, 0);
    rq_status st = RQ_OK;
    for (size_t t = 0; t < nt; t++)
        if (sp->kind == RQ_FRF_SS && !ss_ws_init(&ws[t], sp)) st = RQ_ERR_NOMEM;
    if (st == RQ_OK) {
        rq_pool_run(nw, nt, work, &jb);
        if (atomic_load(&jb.nomem)) st = RQ_ERR_NOMEM;
        else if (atomic_load(&jb.numeric)) st = RQ_ERR_NUMERIC;
    }
    for (size_t t = 0; t < nt; t++) ss_ws_free(&ws[t]);
    rq_free(ws);
    return st;
}

/* ---- poles ------------------------------------------------------------------------------ */

rq_status rq_frf_ss_poles(size_t n, const double *A, size_t lda, double *re, double *im)
{
    if (!mat_ok(n, n, A, lda)) return RQ_ERR_INPUT;
    return la_status(rq_la_eig(n, A, lda, re, im));
}

rq_status rq_frf_plan_poles(const rq_frf_plan *plan, size_t *np, double **re, double **im)
{
    *np = 0;
    *re = *im = NULL;
    const rq_frf_plan *pl = ss_of(plan);
    size_t n = pl->n, cap = pl->kind == RQ_FRF_SS ? n : 2 * n;
    double *wr = rq_malloc_array(cap, sizeof *wr), *wi = rq_malloc_array(cap, sizeof *wi);
    double *A = NULL, *E = NULL, *beta = NULL;
    rq_status st = RQ_ERR_NOMEM;
    if (!wr || !wi) goto fail;
    if (pl->kind == RQ_FRF_SS && pl->modal_fast) {
        memcpy(wr, pl->lr, n * sizeof *wr);
        memcpy(wi, pl->li, n * sizeof *wi);
        *np = n;
    } else if (pl->kind == RQ_FRF_SS) {
        st = la_status(rq_hess_eig(n, pl->ilo, pl->ihi, pl->negH, n, -1.0, wr, wi));
        if (st != RQ_OK) goto fail;
        *np = n;
    } else if (pl->kind == RQ_FRF_MODAL) {
        size_t k2 = 0;
        for (size_t k = 0; k < n; k++) {
            double w = pl->w[k], z = pl->zeta[k];
            if (z < 1.0) {
                double wd = w * sqrt(1.0 - z * z);
                wr[k2] = -z * w;
                wi[k2++] = wd;
                wr[k2] = -z * w;
                wi[k2++] = -wd;
            } else {
                double s = w * sqrt(z * z - 1.0);
                wr[k2] = -z * w + s;
                wi[k2++] = 0.0;
                wr[k2] = -z * w - s;
                wi[k2++] = 0.0;
            }
        }
        *np = k2;
    } else {
        /* lambda [I 0; 0 M] v = [0 I; -K -Cv] v */
        size_t N = 2 * n;
        A = rq_malloc_array(N * N, sizeof *A);
        E = rq_malloc_array(N * N, sizeof *E);
        beta = rq_malloc_array(N, sizeof *beta);
        if (!A || !E || !beta) goto fail;
        memset(A, 0, N * N * sizeof *A);
        memset(E, 0, N * N * sizeof *E);
        for (size_t i = 0; i < n; i++) {
            A[i + (n + i) * N] = 1.0;
            E[i + i * N] = 1.0;
            for (size_t j = 0; j < n; j++) {
                A[n + i + j * N] = -pl->K[i + j * n];
                A[n + i + (n + j) * N] = pl->Cv ? -pl->Cv[i + j * n] : 0.0;
                E[n + i + (n + j) * N] = pl->M[i + j * n];
            }
        }
        double *ar = wr, *ai = wi;
        st = la_status(rq_hess_ggev(N, A, N, E, N, ar, ai, beta));
        if (st != RQ_OK) goto fail;
        double bmax = 0.0;
        for (size_t k = 0; k < N; k++)
            if (fabs(beta[k]) > bmax) bmax = fabs(beta[k]);
        size_t k2 = 0;
        for (size_t k = 0; k < N; k++) {
            if (!(fabs(beta[k]) > 64.0 * DBL_EPSILON * bmax)) continue; /* infinite */
            wr[k2] = ar[k] / beta[k];
            wi[k2] = ai[k] / beta[k];
            k2++;
        }
        *np = k2;
    }
    rq_free(A);
    rq_free(E);
    rq_free(beta);
    *re = wr;
    *im = wi;
    return RQ_OK;
fail:
    rq_free(A);
    rq_free(E);
    rq_free(beta);
    rq_free(wr);
    rq_free(wi);
    *np = 0;
    return st;
}

rq_status rq_frf_pole_report(size_t np, const double *re, const double *im, size_t nw,
                             const double *omega, double near_rel, double tol, size_t *nnotes,
                             rq_frf_pole_note **notes)
{
    *nnotes = 0;
    *notes = NULL;
    size_t cnt = 0;
    rq_frf_pole_note *out = NULL;
    for (int pass = 0; pass < 2; pass++) {
        cnt = 0;
        for (size_t k = 0; k < np; k++) {
            if (im[k] < 0.0) continue; /* the partner of a listed pole */
            double mag = hypot(re[k], im[k]);
            rq_frf_pole_note nt;
            memset(&nt, 0, sizeof nt);
            nt.re = re[k];
            nt.im = im[k];
            nt.freq_hz = mag / (2.0 * M_PI);
            nt.zeta = mag > 0.0 ? -re[k] / mag : 0.0;
            nt.dist = HUGE_VAL;
            if (re[k] > tol) nt.flags |= RQ_POLE_UNSTABLE;
            else if (fabs(re[k]) <= tol) nt.flags |= RQ_POLE_MARGINAL;
            for (size_t i = 0; i < nw; i++) {
                double w = fabs(omega[i]);
                double den = w > mag ? w : mag;
                double d = hypot(re[k], w - im[k]);
                d = den > 0.0 ? d / den : 0.0;
                if (d < nt.dist) {
                    nt.dist = d;
                    nt.near = i;
                }
            }
            if (nw > 0 && nt.dist <= near_rel) nt.flags |= RQ_POLE_NEAR;
            if (!nt.flags) continue;
            if (pass == 1) out[cnt] = nt;
            cnt++;
        }
        if (pass == 0) {
            if (cnt == 0) return RQ_OK;
            out = rq_malloc_array(cnt, sizeof *out);
            if (!out) return RQ_ERR_NOMEM;
        }
    }
    *nnotes = cnt;
    *notes = out;
    return RQ_OK;
}
