/*
 * la_hess.h — LAPACK wrappers for the frequency-response engine (not
 * installed).
 *
 * The Hessenberg reduction, balancing and eigenvalue routines that
 * runtime/frf.c needs beyond the general wrapper runtime/la.h.  Like la.c,
 * runtime/la_hess.c is a linear-algebra wrapper file: it is the only other
 * file that includes LAPACKE/CBLAS.  Same conventions as la.h: column-major
 * with explicit leading dimensions, LAPACK's `info` mapped to rq_la_err,
 * workspaces from rq_malloc.  Index ranges (ilo, ihi) are 0-based and
 * inclusive here, unlike LAPACK's 1-based ones.
 */
#ifndef RQ_LA_HESS_H
#define RQ_LA_HESS_H

#include <stddef.h>

#include "la.h"

/* Balance the n-by-n matrix A in place (dgebal): job 'N' (nothing), 'P'
 * (permute only), 'S' (scale only) or 'B' (both).  On return A is
 * D^-1 P^T A P D, rows/columns outside [*ilo, *ihi] are isolated eigenvalues
 * (A is upper triangular there), and scale[] is LAPACK's description of P
 * and D (n entries; permutation indices are stored 1-based, as LAPACK does).
 * Use rq_hess_balance_rows / _cols to apply the same similarity to B and C. */
rq_la_err rq_hess_balance(char job, size_t n, double *A, size_t lda, size_t *ilo, size_t *ihi,
                          double *scale);
/* B := D^-1 P^T B (n-by-m), the input side of the balancing similarity. */
void rq_hess_balance_rows(size_t n, size_t ilo, size_t ihi, const double *scale, size_t m,
                          double *B, size_t ldb);
/* C := C P D (p-by-n), the output side of the balancing similarity. */
void rq_hess_balance_cols(size_t n, size_t ilo, size_t ihi, const double *scale, size_t p,
                          double *C, size_t ldc);

/* Reduce A to upper Hessenberg form H = Q^T A Q in place (dgehrd; only rows
 * and columns ilo..ihi are touched, as after balancing) and apply the same
 * orthogonal similarity to the inputs and outputs: B := Q^T B (n-by-m) and
 * C := C Q (p-by-n) (dormhr; Q is never formed).  Entries of A below the
 * first subdiagonal are set to zero.  m or p may be 0 (B or C unused). */
rq_la_err rq_hess_reduce(size_t n, size_t ilo, size_t ihi, double *A, size_t lda, size_t m,
                         double *B, size_t ldb, size_t p, double *C, size_t ldc);

/* Eigenvalues wr + i wi of the upper Hessenberg matrix sign * H (copied
 * with the sign, sign = 1 or -1: so that a caller keeping -H needs no copy
 * of its own) by the small-bulge multishift QR algorithm (dhseqr,
 * eigenvalues only).  Complex pairs are adjacent, positive imaginary part
 * first. */
rq_la_err rq_hess_eig(size_t n, size_t ilo, size_t ihi, const double *H, size_t ldh, double sign,
                      double *wr, double *wi);

/* Eigenvalues wr + i wi and right eigenvectors of the n-by-n A (dgeev; A is
 * overwritten): V (ld ldv) in LAPACK's real form, column k the eigenvector
 * of a real eigenvalue, columns k, k+1 the real and imaginary parts of the
 * eigenvector of wr_k + i wi_k (wi_k > 0; its conjugate belongs to
 * wr_k - i wi_k), each of unit 2-norm. */
rq_la_err rq_hess_eigvec(size_t n, double *A, size_t lda, double *wr, double *wi, double *V,
                         size_t ldv);

/* Generalised eigenvalues of the real pencil (A, B): lambda_k =
 * (alphar_k + i alphai_k) / beta_k, beta_k = 0 for an infinite eigenvalue
 * (dggev, QZ algorithm; A and B are copied). */
rq_la_err rq_hess_ggev(size_t n, const double *A, size_t lda, const double *B, size_t ldb,
                       double *alphar, double *alphai, double *beta);

#endif
