/*
 * la_hess.c — balancing, Hessenberg reduction and eigenvalue wrappers for
 * the frequency-response engine; see la_hess.h.
 *
 * A linear-algebra wrapper file (with la.c, the only files that include
 * LAPACKE/CBLAS).  Methods: Parlett–Reinsch balancing (dgebal); blocked
 * Householder reduction to Hessenberg form (dgehrd, Quintana-Ortí & van de
 * Geijn) with the reflectors applied to B and C by dormhr; the multishift QR
 * algorithm for the eigenvalues of a Hessenberg matrix (dhseqr); the QZ
 * algorithm for a real pencil (dggev).
 */
#include "la_hess.h"
#include "rideq.h"
#include "mem.h"

#include <limits.h>
#include <math.h>
#include <string.h>

#include <cblas.h>
#include <lapacke.h>

static int fits(size_t n) { return n <= (size_t)INT_MAX / 2; }
static lapack_int li(size_t n) { return (lapack_int)n; }
static lapack_int ldx(size_t ld) { return (lapack_int)(ld ? ld : 1); }

static rq_la_err info_err(lapack_int info, rq_la_err positive)
{
    if (info == 0) return RQ_LA_OK;
    if (info == LAPACK_WORK_MEMORY_ERROR || info == LAPACK_TRANSPOSE_MEMORY_ERROR)
        return RQ_LA_NOMEM;
    return info < 0 ? RQ_LA_BADARG : positive;
}

static int all_finite(size_t m, size_t n, const double *A, size_t lda)
{
    for (size_t j = 0; j < n; j++)
        for (size_t i = 0; i < m; i++)
            if (!isfinite(RQ_IJ(A, lda, i, j))) return 0;
    return 1;
}

/* ---- balancing -------------------------------------------------------------- */

rq_la_err rq_hess_balance(char job, size_t n, double *A, size_t lda, size_t *ilo, size_t *ihi,
                          double *scale)
{
    *ilo = 0;
    *ihi = n ? n - 1 : 0;
    if (!fits(n) || (n && lda < n)) return RQ_LA_BADARG;
    if (n == 0) return RQ_LA_OK;
    lapack_int lo = 1, hi = li(n);
    lapack_int info = LAPACKE_dgebal_work(LAPACK_COL_MAJOR, job, li(n), A, li(lda), &lo, &hi, scale);
    if (info != 0) return info_err(info, RQ_LA_BADARG);
    *ilo = (size_t)(lo - 1);
    *ihi = (size_t)(hi - 1);
    return RQ_LA_OK;
}

/* dgebal records the permutation as exchanges S_j of j and scale[j] (1-based),
 * made in the order j = n-1 .. ihi+1, then j = 0 .. ilo-1 (0-based), and
 * A_bal = D^-1 P^T A P D with P = S_{n-1} ... S_{ihi+1} S_0 ... S_{ilo-1}.
 * Both P^T B (rows) and C P (columns) apply the exchanges in that order. */
static size_t perm_at(size_t step, size_t n, size_t ihi)
{
    size_t nhigh = n - 1 - ihi;
    return step < nhigh ? n - 1 - step : step - nhigh;
}

void rq_hess_balance_rows(size_t n, size_t ilo, size_t ihi, const double *scale, size_t m,
                          double *B, size_t ldb)
{
    if (n == 0) return;
    size_t nsteps = (n - 1 - ihi) + ilo;
    for (size_t s = 0; s < nsteps; s++) {
        size_t j = perm_at(s, n, ihi), k = (size_t)scale[j] - 1;
        if (k == j) continue;
        for (size_t c = 0; c < m; c++) {
            double t = RQ_IJ(B, ldb, j, c);
            RQ_IJ(B, ldb, j, c) = RQ_IJ(B, ldb, k, c);
            RQ_IJ(B, ldb, k, c) = t;
        }
    }
    for (size_t i = ilo; i <= ihi; i++)
        for (size_t c = 0; c < m; c++) RQ_IJ(B, ldb, i, c) /= scale[i];
}

void rq_hess_balance_cols(size_t n, size_t ilo, size_t ihi, const double *scale, size_t p,
                          double *C, size_t ldc)
{
    if (n == 0) return;
    size_t nsteps = (n - 1 - ihi) + ilo;
    for (size_t s = 0; s < nsteps; s++) {
        size_t j = perm_at(s, n, ihi), k = (size_t)scale[j] - 1;
        if (k == j) continue;
        for (size_t r = 0; r < p; r++) {
            double t = RQ_IJ(C, ldc, r, j);
            RQ_IJ(C, ldc, r, j) = RQ_IJ(C, ldc, r, k);
            RQ_IJ(C, ldc, r, k) = t;
        }
    }
    for (size_t i = ilo; i <= ihi; i++)
        for (size_t r = 0; r < p; r++) RQ_IJ(C, ldc, r, i) *= scale[i];
}

/* ---- Hessenberg reduction ---------------------------------------------------- */

rq_la_err rq_hess_reduce(size_t n, size_t ilo, size_t ihi, double *A, size_t lda, size_t m,
                         double *B, size_t ldb, size_t p, double *C, size_t ldc)
{
    if (!fits(n) || !fits(m) || !fits(p) || (n && lda < n)) return RQ_LA_BADARG;
    if (n == 0) return RQ_LA_OK;
    if (ilo > ihi || ihi >= n) return RQ_LA_BADARG;
    if ((m && ldb < n) || (p && ldc < p)) return RQ_LA_BADARG;
    if (!all_finite(n, n, A, lda)) return RQ_LA_NOCONV;
    lapack_int lo = li(ilo + 1), hi = li(ihi + 1);
    double *tau = rq_malloc_array(n, sizeof *tau);
    if (!tau) return RQ_LA_NOMEM;
    double q = 0.0, q1 = 0.0, q2 = 0.0;
    lapack_int info = LAPACKE_dgehrd_work(LAPACK_COL_MAJOR, li(n), lo, hi, A, li(lda), tau, &q, -1);
    rq_la_err err = info_err(info, RQ_LA_BADARG);
    if (err == RQ_LA_OK && m) {
        info = LAPACKE_dormhr_work(LAPACK_COL_MAJOR, 'L', 'T', li(n), li(m), lo, hi, A, li(lda),
                                   tau, B, ldx(ldb), &q1, -1);
        err = info_err(info, RQ_LA_BADARG);
    }
    if (err == RQ_LA_OK && p) {
        info = LAPACKE_dormhr_work(LAPACK_COL_MAJOR, 'R', 'N', li(p), li(n), lo, hi, A, li(lda),
                                   tau, C, ldx(ldc), &q2, -1);
        err = info_err(info, RQ_LA_BADARG);
    }
    if (err != RQ_LA_OK) {
        rq_free(tau);
        return err;
    }
    size_t lwork = (size_t)fmax(fmax(q, q1), fmax(q2, (double)n));
    double *work = rq_malloc_array(lwork, sizeof *work);
    if (!work) {
        rq_free(tau);
        return RQ_LA_NOMEM;
    }
    info = LAPACKE_dgehrd_work(LAPACK_COL_MAJOR, li(n), lo, hi, A, li(lda), tau, work, li(lwork));
    err = info_err(info, RQ_LA_BADARG);
    if (err == RQ_LA_OK && m) {
        info = LAPACKE_dormhr_work(LAPACK_COL_MAJOR, 'L', 'T', li(n), li(m), lo, hi, A, li(lda),
                                   tau, B, ldx(ldb), work, li(lwork));
        err = info_err(info, RQ_LA_BADARG);
    }
    if (err == RQ_LA_OK && p) {
        info = LAPACKE_dormhr_work(LAPACK_COL_MAJOR, 'R', 'N', li(p), li(n), lo, hi, A, li(lda),
                                   tau, C, ldx(ldc), work, li(lwork));
        err = info_err(info, RQ_LA_BADARG);
    }
    rq_free(work);
    rq_free(tau);
    if (err != RQ_LA_OK) return err;
    for (size_t j = 0; j + 2 < n; j++)
        for (size_t i = j + 2; i < n; i++) RQ_IJ(A, lda, i, j) = 0.0;
    return RQ_LA_OK;
}

/* ---- eigenvalues ----------------------------------------------------------------- */

rq_la_err rq_hess_eig(size_t n, size_t ilo, size_t ihi, const double *H, size_t ldh, double sign,
                      double *wr, double *wi)
{
    if (!fits(n) || (n && ldh < n)) return RQ_LA_BADARG;
    if (n == 0) return RQ_LA_OK;
    if (ilo > ihi || ihi >= n) return RQ_LA_BADARG;
    if (!all_finite(n, n, H, ldh)) return RQ_LA_NOCONV;
    double *h = rq_malloc_array(n * n, sizeof *h);
    if (!h) return RQ_LA_NOMEM;
    for (size_t j = 0; j < n; j++)
        for (size_t i = 0; i < n; i++) h[i + j * n] = i <= j + 1 ? sign * RQ_IJ(H, ldh, i, j) : 0.0;
    double q = 0.0, dummy = 0.0;
    lapack_int lo = li(ilo + 1), hi = li(ihi + 1);
    lapack_int info = LAPACKE_dhseqr_work(LAPACK_COL_MAJOR, 'E', 'N', li(n), lo, hi, h, li(n), wr,
                                          wi, &dummy, 1, &q, -1);
    rq_la_err err = info_err(info, RQ_LA_NOCONV);
    if (err == RQ_LA_OK) {
        size_t lwork = (size_t)fmax(q, (double)n);
        double *work = rq_malloc_array(lwork, sizeof *work);
        if (!work) err = RQ_LA_NOMEM;
        else {
            info = LAPACKE_dhseqr_work(LAPACK_COL_MAJOR, 'E', 'N', li(n), lo, hi, h, li(n), wr, wi,
                                       &dummy, 1, work, li(lwork));
            err = info_err(info, RQ_LA_NOCONV);
            rq_free(work);
        }
    }
    rq_free(h);
    return err;
}

rq_la_err rq_hess_ggev(size_t n, const double *A, size_t lda, const double *B, size_t ldb,
                       double *alphar, double *alphai, double *beta)
{
    if (!fits(n) || (n && (lda < n || ldb < n))) return RQ_LA_BADARG;
    if (n == 0) return RQ_LA_OK;
    if (!all_finite(n, n, A, lda) || !all_finite(n, n, B, ldb)) return RQ_LA_NOCONV;
    double *a = rq_malloc_array(n * n, sizeof *a), *b = rq_malloc_array(n * n, sizeof *b);
    rq_la_err err = RQ_LA_NOMEM;
    if (!a || !b) goto done;
    for (size_t j = 0; j < n; j++)
        for (size_t i = 0; i < n; i++) {
            a[i + j * n] = RQ_IJ(A, lda, i, j);
            b[i + j * n] = RQ_IJ(B, ldb, i, j);
        }
    double q = 0.0, dummy = 0.0;
    lapack_int info = LAPACKE_dggev_work(LAPACK_COL_MAJOR, 'N', 'N', li(n), a, li(n), b, li(n),
                                         alphar, alphai, beta, &dummy, 1, &dummy, 1, &q, -1);
    err = info_err(info, RQ_LA_NOCONV);
    if (err != RQ_LA_OK) goto done;
    size_t lwork = (size_t)fmax(q, 8.0 * (double)n);
    double *work = rq_malloc_array(lwork, sizeof *work);
    if (!work) {
        err = RQ_LA_NOMEM;
        goto done;
    }
    info = LAPACKE_dggev_work(LAPACK_COL_MAJOR, 'N', 'N', li(n), a, li(n), b, li(n), alphar, alphai,
                              beta, &dummy, 1, &dummy, 1, work, li(lwork));
    err = info_err(info, RQ_LA_NOCONV);
    rq_free(work);
done:
    rq_free(a);
    rq_free(b);
    return err;
}

int rq_blas_set_threads(int n)
{
#ifdef OPENBLAS_VERSION
    int old = openblas_get_num_threads();
    if (n >= 1) openblas_set_num_threads(n);
    return old;
#else
    (void)n;
    return 0;
#endif
}

/* ---- eigenvectors ------------------------------------------------------------------ */

rq_la_err rq_hess_eigvec(size_t n, double *A, size_t lda, double *wr, double *wi, double *V,
                         size_t ldv)
{
    if (!fits(n) || (n && (lda < n || ldv < n))) return RQ_LA_BADARG;
    if (n == 0) return RQ_LA_OK;
    if (!all_finite(n, n, A, lda)) return RQ_LA_NOCONV;
    double q = 0.0, dummy = 0.0;
    lapack_int info = LAPACKE_dgeev_work(LAPACK_COL_MAJOR, 'N', 'V', li(n), A, li(lda), wr, wi,
                                         &dummy, 1, V, li(ldv), &q, -1);
    rq_la_err err = info_err(info, RQ_LA_NOCONV);
    if (err != RQ_LA_OK) return err;
    size_t lwork = (size_t)fmax(q, 4.0 * (double)n);
    double *work = rq_malloc_array(lwork, sizeof *work);
    if (!work) return RQ_LA_NOMEM;
    info = LAPACKE_dgeev_work(LAPACK_COL_MAJOR, 'N', 'V', li(n), A, li(lda), wr, wi, &dummy, 1, V,
                              li(ldv), work, li(lwork));
    rq_free(work);
    return info_err(info, RQ_LA_NOCONV);
}
