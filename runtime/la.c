/*
 * la.c — the dense linear-algebra wrapper; see la.h.
 *
 * The only file that includes LAPACKE and CBLAS.  It uses the *_work
 * LAPACKE entry points with workspaces from rq_malloc, so that the
 * allocation-failure tests reach LAPACK's workspaces too, and it maps every
 * `info` to an rq_la_err: info < 0 (a bad argument, a bug of ours) becomes
 * RQ_LA_BADARG, info > 0 the routine's documented failure (zero pivot, not
 * positive definite, no convergence).  Methods: LU with partial pivoting and
 * Hager–Higham 1-norm condition estimation (dgecon/zgecon); the QR algorithm
 * on the balanced Hessenberg form (dgeev); implicit QL/QR for symmetric
 * matrices (dsyev); Golub–Kahan–Reinsch SVD (dgesvd).
 */
#include "la.h"
#include "mem.h"

#include <limits.h>
#include <complex.h>
#include <math.h>
#include <string.h>

#include <cblas.h>
#include <lapacke.h>

_Static_assert(sizeof(lapack_int) == sizeof(int), "rq_lu.piv stores lapack_int as int");

const char *rq_la_strerror(rq_la_err e)
{
    switch (e) {
    case RQ_LA_OK: return "no error";
    case RQ_LA_SINGULAR: return "singular matrix";
    case RQ_LA_NOTPD: return "matrix not positive definite";
    case RQ_LA_NOCONV: return "iteration did not converge";
    case RQ_LA_NOMEM: return "out of memory";
    case RQ_LA_BADARG: return "invalid argument to a LAPACK routine";
    }
    return "unknown linear-algebra error";
}

/* Sizes must fit LAPACK's 32-bit integers. */
static int fits(size_t n) { return n <= (size_t)INT_MAX / 2; }
static lapack_int li(size_t n) { return (lapack_int)n; }

static rq_la_err info_err(lapack_int info, rq_la_err positive)
{
    if (info == 0) return RQ_LA_OK;
    if (info == LAPACK_WORK_MEMORY_ERROR || info == LAPACK_TRANSPOSE_MEMORY_ERROR)
        return RQ_LA_NOMEM;
    return info < 0 ? RQ_LA_BADARG : positive;
}

/* ---- real LU -------------------------------------------------------------- */

rq_la_err rq_lu_factor(rq_lu *lu, size_t n, const double *A, size_t lda)
{
    memset(lu, 0, sizeof *lu);
    if (!fits(n) || (n && lda < n)) return RQ_LA_BADARG;
    lu->n = n;
    lu->rcond = 1.0;
    if (n == 0) return RQ_LA_OK;
    lu->a = rq_malloc_array(n * n, sizeof *lu->a);
    lu->piv = rq_malloc_array(n, sizeof *lu->piv);
    double *work = rq_malloc_array(4 * n, sizeof *work);
    lapack_int *iwork = rq_malloc_array(n, sizeof *iwork);
    rq_la_err err = RQ_LA_NOMEM;
    if (!lu->a || !lu->piv || !work || !iwork) goto fail;
    double anorm = 0.0;
    for (size_t j = 0; j < n; j++) {
        double colsum = 0.0;
        for (size_t i = 0; i < n; i++) {
            double v = RQ_IJ(A, lda, i, j);
            RQ_IJ(lu->a, n, i, j) = v;
            colsum += fabs(v);
        }
        if (colsum > anorm || isnan(colsum)) anorm = colsum;
    }
    if (!isfinite(anorm)) {
        /* A NaN or Inf entry: LAPACK's pivots would be meaningless. */
        lu->rcond = 0.0;
        err = RQ_LA_SINGULAR;
        goto fail_keep;
    }
    lapack_int info = LAPACKE_dgetrf_work(LAPACK_COL_MAJOR, li(n), li(n), lu->a, li(n), lu->piv);
    if (info > 0) {
        lu->rcond = 0.0;
        err = RQ_LA_SINGULAR;
        goto fail_keep;
    }
    if ((err = info_err(info, RQ_LA_SINGULAR)) != RQ_LA_OK) goto fail;
    double rc = 0.0;
    info = LAPACKE_dgecon_work(LAPACK_COL_MAJOR, '1', li(n), lu->a, li(n), anorm, &rc, work, iwork);
    if ((err = info_err(info, RQ_LA_SINGULAR)) != RQ_LA_OK) goto fail;
    lu->rcond = anorm == 0.0 ? 0.0 : rc;
    rq_free(work);
    rq_free(iwork);
    return lu->rcond == 0.0 ? RQ_LA_SINGULAR : RQ_LA_OK;
fail_keep:
    rq_free(work);
    rq_free(iwork);
    return err;
fail:
    rq_free(work);
    rq_free(iwork);
    rq_lu_free(lu);
    return err;
}

rq_la_err rq_lu_solve(const rq_lu *lu, int trans, size_t nrhs, double *B, size_t ldb)
{
    if (lu->n == 0 || nrhs == 0) return RQ_LA_OK;
    if (!lu->a || !fits(nrhs) || ldb < lu->n) return RQ_LA_BADARG;
    lapack_int info = LAPACKE_dgetrs_work(LAPACK_COL_MAJOR, trans ? 'T' : 'N', li(lu->n),
                                          li(nrhs), lu->a, li(lu->n), lu->piv, B, li(ldb));
    return info_err(info, RQ_LA_SINGULAR);
}

void rq_lu_free(rq_lu *lu)
{
    if (!lu) return;
    rq_free(lu->a);
    rq_free(lu->piv);
    lu->a = NULL;
    lu->piv = NULL;
}

/* ---- complex LU ------------------------------------------------------------ */

rq_la_err rq_zlu_factor(rq_zlu *lu, size_t n, const rq_cplx *A, size_t lda)
{
    memset(lu, 0, sizeof *lu);
    if (!fits(n) || (n && lda < n)) return RQ_LA_BADARG;
    lu->n = n;
    lu->rcond = 1.0;
    if (n == 0) return RQ_LA_OK;
    lu->a = rq_malloc_array(n * n, sizeof *lu->a);
    lu->piv = rq_malloc_array(n, sizeof *lu->piv);
    rq_cplx *work = rq_malloc_array(2 * n, sizeof *work);
    double *rwork = rq_malloc_array(2 * n, sizeof *rwork);
    rq_la_err err = RQ_LA_NOMEM;
    if (!lu->a || !lu->piv || !work || !rwork) goto fail;
    double anorm = 0.0;
    for (size_t j = 0; j < n; j++) {
        double colsum = 0.0;
        for (size_t i = 0; i < n; i++) {
            rq_cplx v = RQ_IJ(A, lda, i, j);
            RQ_IJ(lu->a, n, i, j) = v;
            colsum += cabs(v);
        }
        if (colsum > anorm || isnan(colsum)) anorm = colsum;
    }
    if (!isfinite(anorm)) {
        lu->rcond = 0.0;
        err = RQ_LA_SINGULAR;
        goto fail_keep;
    }
    lapack_int info = LAPACKE_zgetrf_work(LAPACK_COL_MAJOR, li(n), li(n), lu->a, li(n), lu->piv);
    if (info > 0) {
        lu->rcond = 0.0;
        err = RQ_LA_SINGULAR;
        goto fail_keep;
    }
    if ((err = info_err(info, RQ_LA_SINGULAR)) != RQ_LA_OK) goto fail;
    double rc = 0.0;
    info = LAPACKE_zgecon_work(LAPACK_COL_MAJOR, '1', li(n), lu->a, li(n), anorm, &rc, work, rwork);
    if ((err = info_err(info, RQ_LA_SINGULAR)) != RQ_LA_OK) goto fail;
    lu->rcond = anorm == 0.0 ? 0.0 : rc;
    rq_free(work);
    rq_free(rwork);
    return lu->rcond == 0.0 ? RQ_LA_SINGULAR : RQ_LA_OK;
fail_keep:
    rq_free(work);
    rq_free(rwork);
    return err;
fail:
    rq_free(work);
    rq_free(rwork);
    rq_zlu_free(lu);
    return err;
}

rq_la_err rq_zlu_solve(const rq_zlu *lu, size_t nrhs, rq_cplx *B, size_t ldb)
{
    if (lu->n == 0 || nrhs == 0) return RQ_LA_OK;
    if (!lu->a || !fits(nrhs) || ldb < lu->n) return RQ_LA_BADARG;
    lapack_int info = LAPACKE_zgetrs_work(LAPACK_COL_MAJOR, 'N', li(lu->n), li(nrhs), lu->a,
                                          li(lu->n), lu->piv, B, li(ldb));
    return info_err(info, RQ_LA_SINGULAR);
}

void rq_zlu_free(rq_zlu *lu)
{
    if (!lu) return;
    rq_free(lu->a);
    rq_free(lu->piv);
    lu->a = NULL;
    lu->piv = NULL;
}

/* ---- eigenvalues and singular values ----------------------------------------- */

static double *copy_mat(size_t m, size_t n, const double *A, size_t lda)
{
    double *c = rq_malloc_array((m * n) > 0 ? m * n : 1, sizeof *c);
    if (!c) return NULL;
    for (size_t j = 0; j < n; j++)
        for (size_t i = 0; i < m; i++) RQ_IJ(c, m, i, j) = RQ_IJ(A, lda, i, j);
    return c;
}

static int all_finite(size_t m, size_t n, const double *A, size_t lda)
{
    for (size_t j = 0; j < n; j++)
        for (size_t i = 0; i < m; i++)
            if (!isfinite(RQ_IJ(A, lda, i, j))) return 0;
    return 1;
}

rq_la_err rq_la_eig(size_t n, const double *A, size_t lda, double *wr, double *wi)
{
    if (!fits(n) || (n && lda < n)) return RQ_LA_BADARG;
    if (n == 0) return RQ_LA_OK;
    if (!all_finite(n, n, A, lda)) return RQ_LA_NOCONV;
    double *a = copy_mat(n, n, A, lda);
    if (!a) return RQ_LA_NOMEM;
    double q, dummy = 0.0;
    lapack_int info = LAPACKE_dgeev_work(LAPACK_COL_MAJOR, 'N', 'N', li(n), a, li(n), wr, wi,
                                         &dummy, 1, &dummy, 1, &q, -1);
    rq_la_err err = info_err(info, RQ_LA_NOCONV);
    if (err == RQ_LA_OK) {
        size_t lwork = (size_t)q;
        if (lwork < 3 * n) lwork = 3 * n;
        double *work = rq_malloc_array(lwork, sizeof *work);
        if (!work) err = RQ_LA_NOMEM;
        else {
            info = LAPACKE_dgeev_work(LAPACK_COL_MAJOR, 'N', 'N', li(n), a, li(n), wr, wi, &dummy,
                                      1, &dummy, 1, work, li(lwork));
            err = info_err(info, RQ_LA_NOCONV);
            rq_free(work);
        }
    }
    rq_free(a);
    return err;
}

rq_la_err rq_la_syev(size_t n, double *A, size_t lda, double *w)
{
    if (!fits(n) || (n && lda < n)) return RQ_LA_BADARG;
    if (n == 0) return RQ_LA_OK;
    if (!all_finite(n, n, A, lda)) return RQ_LA_NOCONV;
    double q;
    lapack_int info = LAPACKE_dsyev_work(LAPACK_COL_MAJOR, 'V', 'L', li(n), A, li(lda), w, &q, -1);
    rq_la_err err = info_err(info, RQ_LA_NOCONV);
    if (err != RQ_LA_OK) return err;
    size_t lwork = (size_t)q;
    if (lwork < 3 * n) lwork = 3 * n;
    double *work = rq_malloc_array(lwork, sizeof *work);
    if (!work) return RQ_LA_NOMEM;
    info = LAPACKE_dsyev_work(LAPACK_COL_MAJOR, 'V', 'L', li(n), A, li(lda), w, work, li(lwork));
    rq_free(work);
    return info_err(info, RQ_LA_NOCONV);
}

rq_la_err rq_la_syevr(size_t n, double *A, size_t lda, size_t il, size_t iu, double *w, double *Z,
                      size_t ldz)
{
    int vec = Z != NULL;
    if (!fits(n) || (n && lda < n) || (vec && (il > iu || iu >= n || ldz < n))) return RQ_LA_BADARG;
    if (n == 0) return RQ_LA_OK;
    if (!all_finite(n, n, A, lda)) return RQ_LA_NOCONV;
    char jobz = vec ? 'V' : 'N', range = vec ? 'I' : 'A';
    lapack_int m = 0, liw = 0, ilo = li(il + 1), ihi = li(vec ? iu + 1 : n);
    double q, dummy = 0.0;
    lapack_int *isuppz = rq_malloc_array(2 * n, sizeof *isuppz);
    if (!isuppz) return RQ_LA_NOMEM;
    /* abstol 0: LAPACK's default, which dstemr refines to high relative accuracy */
    lapack_int info = LAPACKE_dsyevr_work(LAPACK_COL_MAJOR, jobz, range, 'L', li(n), A, li(lda), 0.0, 0.0,
                                          ilo, ihi, 0.0, &m, w, vec ? Z : &dummy, vec ? li(ldz) : 1,
                                          isuppz, &q, -1, &liw, -1);
    rq_la_err err = info_err(info, RQ_LA_NOCONV);
    if (err == RQ_LA_OK) {
        size_t lwork = (size_t)q, liwork = (size_t)liw;
        if (lwork < 26 * n) lwork = 26 * n;
        if (liwork < 10 * n) liwork = 10 * n;
        double *work = rq_malloc_array(lwork, sizeof *work);
        lapack_int *iwork = rq_malloc_array(liwork, sizeof *iwork);
        if (!work || !iwork) err = RQ_LA_NOMEM;
        else {
            info = LAPACKE_dsyevr_work(LAPACK_COL_MAJOR, jobz, range, 'L', li(n), A, li(lda), 0.0, 0.0, ilo,
                                       ihi, 0.0, &m, w, vec ? Z : &dummy, vec ? li(ldz) : 1, isuppz, work,
                                       li(lwork), iwork, li(liwork));
            err = info_err(info, RQ_LA_NOCONV);
            if (err == RQ_LA_OK && (size_t)m != (vec ? iu - il + 1 : n)) err = RQ_LA_NOCONV;
        }
        rq_free(work);
        rq_free(iwork);
    }
    rq_free(isuppz);
    return err;
}

rq_la_err rq_la_svals(size_t m, size_t n, const double *A, size_t lda, double *s)
{
    if (!fits(m) || !fits(n) || (m && lda < m)) return RQ_LA_BADARG;
    if (m == 0 || n == 0) return RQ_LA_OK;
    if (!all_finite(m, n, A, lda)) return RQ_LA_NOCONV;
    double *a = copy_mat(m, n, A, lda);
    if (!a) return RQ_LA_NOMEM;
    double q, dummy = 0.0;
    lapack_int info = LAPACKE_dgesvd_work(LAPACK_COL_MAJOR, 'N', 'N', li(m), li(n), a, li(m), s,
                                          &dummy, 1, &dummy, 1, &q, -1);
    rq_la_err err = info_err(info, RQ_LA_NOCONV);
    if (err == RQ_LA_OK) {
        size_t lwork = (size_t)q;
        size_t mn = m < n ? m : n, mx = m < n ? n : m;
        if (lwork < 3 * mn + mx) lwork = 3 * mn + mx;
        if (lwork < 5 * mn) lwork = 5 * mn;
        double *work = rq_malloc_array(lwork, sizeof *work);
        if (!work) err = RQ_LA_NOMEM;
        else {
            info = LAPACKE_dgesvd_work(LAPACK_COL_MAJOR, 'N', 'N', li(m), li(n), a, li(m), s,
                                       &dummy, 1, &dummy, 1, work, li(lwork));
            err = info_err(info, RQ_LA_NOCONV);
            rq_free(work);
        }
    }
    rq_free(a);
    return err;
}

rq_la_err rq_la_svd(size_t m, size_t n, const double *A, size_t lda, double *s, double *Vt)
{
    if (!fits(m) || !fits(n) || (m && lda < m)) return RQ_LA_BADARG;
    if (m == 0 || n == 0) {
        for (size_t j = 0; j < n; j++)
            for (size_t i = 0; i < n; i++) RQ_IJ(Vt, n, i, j) = i == j;
        return RQ_LA_OK;
    }
    if (!all_finite(m, n, A, lda)) return RQ_LA_NOCONV;
    double *a = copy_mat(m, n, A, lda);
    if (!a) return RQ_LA_NOMEM;
    double q, dummy = 0.0;
    lapack_int info = LAPACKE_dgesvd_work(LAPACK_COL_MAJOR, 'N', 'A', li(m), li(n), a, li(m), s,
                                          &dummy, 1, Vt, li(n), &q, -1);
    rq_la_err err = info_err(info, RQ_LA_NOCONV);
    if (err == RQ_LA_OK) {
        size_t lwork = (size_t)q;
        size_t mn = m < n ? m : n, mx = m < n ? n : m;
        if (lwork < 3 * mn + mx) lwork = 3 * mn + mx;
        if (lwork < 5 * mn) lwork = 5 * mn;
        double *work = rq_malloc_array(lwork, sizeof *work);
        if (!work) err = RQ_LA_NOMEM;
        else {
            info = LAPACKE_dgesvd_work(LAPACK_COL_MAJOR, 'N', 'A', li(m), li(n), a, li(m), s,
                                       &dummy, 1, Vt, li(n), work, li(lwork));
            err = info_err(info, RQ_LA_NOCONV);
            rq_free(work);
        }
    }
    rq_free(a);
    return err;
}

rq_la_err rq_la_cholesky(size_t n, double *A, size_t lda, int upper)
{
    if (!fits(n) || (n && lda < n)) return RQ_LA_BADARG;
    if (n == 0) return RQ_LA_OK;
    if (!all_finite(n, n, A, lda)) return RQ_LA_NOTPD;
    lapack_int info = LAPACKE_dpotrf_work(LAPACK_COL_MAJOR, upper ? 'U' : 'L', li(n), A, li(lda));
    if (info != 0) return info_err(info, RQ_LA_NOTPD);
    for (size_t j = 0; j < n; j++)
        for (size_t i = 0; i < n; i++)
            if (upper ? i > j : i < j) A[i + j * lda] = 0.0;
    return RQ_LA_OK;
}

rq_la_err rq_la_is_pd(size_t n, const double *A, size_t lda)
{
    if (!fits(n) || (n && lda < n)) return RQ_LA_BADARG;
    if (n == 0) return RQ_LA_OK;
    if (!all_finite(n, n, A, lda)) return RQ_LA_NOTPD;
    double *a = copy_mat(n, n, A, lda);
    if (!a) return RQ_LA_NOMEM;
    lapack_int info = LAPACKE_dpotrf_work(LAPACK_COL_MAJOR, 'L', li(n), a, li(n));
    rq_free(a);
    return info_err(info, RQ_LA_NOTPD);
}

/* ---- products ----------------------------------------------------------------- */

static enum CBLAS_TRANSPOSE tr(char t)
{
    if (t == 'T' || t == 't') return CblasTrans;
    if (t == 'C' || t == 'c') return CblasConjTrans;
    return CblasNoTrans;
}

/* BLAS wants ld >= 1 even for empty matrices. */
static blasint ldx(size_t ld) { return (blasint)(ld ? ld : 1); }

void rq_la_gemm(char ta, char tb, size_t m, size_t n, size_t k, double alpha, const double *A,
                size_t lda, const double *B, size_t ldb, double beta, double *C, size_t ldc)
{
    if (m == 0 || n == 0) return;
    if (k == 0) {
        for (size_t j = 0; j < n; j++)
            for (size_t i = 0; i < m; i++)
                RQ_IJ(C, ldc, i, j) = beta == 0.0 ? 0.0 : beta * RQ_IJ(C, ldc, i, j);
        return;
    }
    cblas_dgemm(CblasColMajor, tr(ta), tr(tb), (blasint)m, (blasint)n, (blasint)k, alpha, A,
                ldx(lda), B, ldx(ldb), beta, C, ldx(ldc));
}

void rq_la_zgemm(char ta, char tb, size_t m, size_t n, size_t k, rq_cplx alpha, const rq_cplx *A,
                 size_t lda, const rq_cplx *B, size_t ldb, rq_cplx beta, rq_cplx *C, size_t ldc)
{
    if (m == 0 || n == 0) return;
    if (k == 0) {
        for (size_t j = 0; j < n; j++)
            for (size_t i = 0; i < m; i++)
                RQ_IJ(C, ldc, i, j) = beta == 0.0 ? 0.0 : beta * RQ_IJ(C, ldc, i, j);
        return;
    }
    cblas_zgemm(CblasColMajor, tr(ta), tr(tb), (blasint)m, (blasint)n, (blasint)k, &alpha, A,
                ldx(lda), B, ldx(ldb), &beta, C, ldx(ldc));
}
