/*
 * la.h — dense linear algebra for rideq (not installed).
 *
 * A thin, general wrapper over LAPACKE/CBLAS; runtime/la.c is the only file
 * that includes them, so no BLAS type leaks into the rest of the code.
 * Conventions (GSL/SUNDIALS style): every matrix is column-major with an
 * explicit leading dimension `ld` (element (i, j) at a[i + j*ld]); functions
 * that factor copy their input, so callers keep their matrices; LAPACK's
 * `info` is mapped to one named error of rq_la_err.  Complex numbers are C99
 * `double _Complex` from <complex.h>, the same layout as LAPACK's complex*16.
 */
#ifndef RQ_LA_H
#define RQ_LA_H

#include <complex.h>
#include <stddef.h>

typedef double _Complex rq_cplx;

typedef enum rq_la_err {
    RQ_LA_OK = 0,
    RQ_LA_SINGULAR, /* ?getrf: an exactly zero pivot (info > 0) */
    RQ_LA_NOTPD,    /* ?potrf: not positive definite (info > 0) */
    RQ_LA_NOCONV,   /* an eigenvalue or SVD iteration failed to converge */
    RQ_LA_NOMEM,    /* allocation failed */
    RQ_LA_BADARG    /* a size too large for LAPACK's integers, or info < 0 */
} rq_la_err;

/* "singular matrix", ... (static text). */
const char *rq_la_strerror(rq_la_err e);

/* Element access for a column-major array with leading dimension ld. */
#define RQ_IJ(a, ld, i, j) ((a)[(size_t)(i) + (size_t)(j) * (size_t)(ld)])

/* The one conditioning threshold: the smallest reciprocal condition
 * estimate of a factorisation rideq goes on with.  Below it the a-priori
 * relative error bound eps / rcond passes 2 % (eps = 2.2e-16): fewer than
 * two significant digits would be left, so the system is reported as
 * singular instead.  Applied to the interface system I + H Z
 * (interface.c), the monolithic check (couple.c), a network's dynamic
 * stiffness with its ports held (network.c), the plant frequency response
 * per frequency (frf.c), a modal plant's mass matrix (plant.c) and the
 * condensations of lowering (K_ss, C_dd, M_mm in compiler/lower.c)
 * (docs/networks.md, docs/robustness.md, docs/theory.md). */
#define RQ_LA_RCOND_MIN 1e-14

/* ---- LU factorisation (dgetrf/dgecon/dgetrs, zgetrf/zgecon/zgetrs) ----- */

/* Holds the factors; owns a and piv.  rcond is LAPACK's estimate of the
 * reciprocal 1-norm condition number (0 for an exactly singular matrix). */
typedef struct rq_lu {
    size_t n;
    double *a;
    int *piv;
    double rcond;
} rq_lu;

typedef struct rq_zlu {
    size_t n;
    rq_cplx *a;
    int *piv;
    double rcond;
} rq_zlu;

/* Factor a copy of the n-by-n matrix A.  On RQ_LA_SINGULAR the factors are
 * still kept (rcond = 0) so that the caller may inspect them; always pair
 * with rq_lu_free.  n = 0 is allowed (rcond = 1). */
rq_la_err rq_lu_factor(rq_lu *lu, size_t n, const double *A, size_t lda);
/* Overwrite the n-by-nrhs matrix B with A^-1 B (A^-T B when trans). */
rq_la_err rq_lu_solve(const rq_lu *lu, int trans, size_t nrhs, double *B, size_t ldb);
void rq_lu_free(rq_lu *lu);

rq_la_err rq_zlu_factor(rq_zlu *lu, size_t n, const rq_cplx *A, size_t lda);
rq_la_err rq_zlu_solve(const rq_zlu *lu, size_t nrhs, rq_cplx *B, size_t ldb);
void rq_zlu_free(rq_zlu *lu);

/* ---- eigenvalues -------------------------------------------------------- */

/* Eigenvalues wr + i*wi of a general real n-by-n matrix (dgeev with its
 * default balancing; A is copied).  Complex pairs are adjacent, positive
 * imaginary part first. */
rq_la_err rq_la_eig(size_t n, const double *A, size_t lda, double *wr, double *wi);

/* Symmetric eigenproblem (dsyev, lower triangle used): on return A holds the
 * orthonormal eigenvectors as columns and w the eigenvalues, ascending. */
rq_la_err rq_la_syev(size_t n, double *A, size_t lda, double *w);

/* Symmetric eigenproblem by relatively robust representations (dsyevr;
 * Dhillon & Parlett 2004), lower triangle used, A destroyed.  With Z NULL:
 * all n eigenvalues in w, ascending, no vectors (O(n³) only for the
 * tridiagonal reduction, 4/3 n³).  With Z: the eigenvalues il..iu
 * (0-based, ascending order, inclusive) in w[0..iu-il] and their
 * orthonormal eigenvectors in the columns of Z (n-by-(iu-il+1), ld ldz). */
rq_la_err rq_la_syevr(size_t n, double *A, size_t lda, size_t il, size_t iu, double *w, double *Z,
                      size_t ldz);

/* Singular values (descending) of the m-by-n matrix A (dgesvd, A copied);
 * s has min(m, n) entries. */
rq_la_err rq_la_svals(size_t m, size_t n, const double *A, size_t lda, double *s);

/* Singular values s (descending, min(m, n)) and the right singular vectors
 * as the rows of the n-by-n matrix Vt (ld n) of the m-by-n matrix A
 * (dgesvd, A copied). */
rq_la_err rq_la_svd(size_t m, size_t n, const double *A, size_t lda, double *s, double *Vt);

/* Cholesky factorisation in place (dpotrf) of the symmetric positive
 * definite n-by-n A (ld lda): upper != 0 leaves U with A = U^T U in the
 * upper triangle, else L with A = L L^T in the lower; the other strict
 * triangle is set to zero.  RQ_LA_NOTPD when A is not positive definite or
 * has a non-finite entry (A is then unspecified). */
rq_la_err rq_la_cholesky(size_t n, double *A, size_t lda, int upper);

/* RQ_LA_OK when the symmetric matrix A is positive definite (a Cholesky
 * factorisation of a copy succeeds), RQ_LA_NOTPD otherwise. */
rq_la_err rq_la_is_pd(size_t n, const double *A, size_t lda);

/* ---- products (dgemm/zgemm) --------------------------------------------- */

/* C = alpha op(A) op(B) + beta C, op = transpose when ta/tb is 'T' (or 'C'
 * for the conjugate transpose in the complex version); m, n are C's size and
 * k the inner dimension.  Sizes of zero are allowed. */
void rq_la_gemm(char ta, char tb, size_t m, size_t n, size_t k, double alpha, const double *A,
                size_t lda, const double *B, size_t ldb, double beta, double *C, size_t ldc);
void rq_la_zgemm(char ta, char tb, size_t m, size_t n, size_t k, rq_cplx alpha, const rq_cplx *A,
                 size_t lda, const rq_cplx *B, size_t ldb, rq_cplx beta, rq_cplx *C, size_t ldc);

#endif
