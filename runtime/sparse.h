/*
 * sparse.h — finite-element-scale structural plants (not installed).
 *
 * A sparse plant is M q'' + C q' + K q = V f, y = V^T q with M, C, K real,
 * sparse and symmetric (n up to 10^5..10^6 DOFs) and V the few channel
 * columns (each a unit DOF or a direction at a grid).  The runtime needs
 * only the channel receptance G(jw) = V_r^T Z(w)^-1 V_c at a few
 * frequencies, where
 *
 *     Z(w) = K (1 + j eta) + j w C - w^2 M
 *
 * is complex symmetric (Z^T = Z, not Hermitian).  Each frequency factors Z
 * once with UMFPACK's complex sparse LU (Davis 2004, ACM TOMS 30(2)
 * 196-199), the fill-reducing ordering and symbolic analysis of the pattern
 * of M + C + K computed once (rq_sparse_new) and reused; the channel
 * columns are the right-hand sides.  The reciprocal 1-norm condition
 * rcond = 1 / (||Z||_1 est||Z^-1||_1) is estimated per frequency with
 * Hager's method as refined by Higham (1988, ACM TOMS 14(4) 381-396, the
 * algorithm of LAPACK's zlacn2), a few extra solves with the same factors,
 * so it means what the dense paths' rcond means.
 *
 * runtime/sparse.c is the only file that includes SuiteSparse's headers.
 * Storage: compressed sparse columns, 0-based, rows sorted within a column,
 * both triangles stored, all three matrices on one union pattern.
 */
#ifndef RQ_SPARSE_H
#define RQ_SPARSE_H

#include <stddef.h>

#include "la.h"
#include "rideq.h"

typedef struct rq_sparse rq_sparse;

/* Triplets (i, j, v), 0-based, both triangles present (a symmetric file's
 * mirror added by the reader), duplicates summed. */
typedef struct rq_triplets {
    size_t nnz;
    size_t *i, *j;
    double *v;
} rq_triplets;

/* The factorisation statistics of a plant and of its last evaluation. */
typedef struct rq_sparse_info {
    size_t n, nnz;         /* order, entries of the union pattern */
    double t_symbolic;     /* seconds for the ordering and symbolic analysis */
} rq_sparse_info;

/* New sparse plant data of order n from M, K (required) and C (may be NULL
 * or empty) with the loss factor eta (>= 0), and the nchan channel columns
 * V (vi[k], vv[k] for k in vp[c] .. vp[c+1]-1: rows and weights of column
 * c).  Copies everything; computes the ordering and symbolic analysis.
 * RQ_ERR_NOMEM, RQ_ERR_NUMERIC when UMFPACK refuses the pattern (message in
 * err). */
rq_status rq_sparse_new(size_t n, const rq_triplets *M, const rq_triplets *C, const rq_triplets *K, double eta,
                        size_t nchan, const size_t *vp, const size_t *vi, const double *vv, rq_sparse **out,
                        char *err, size_t errlen);
void rq_sparse_free(rq_sparse *sp);
/* The components (1..6: x y z rx ry rz) of the n rows, for the mass: copied;
 * RQ_ERR_NOMEM. */
rq_status rq_sparse_set_components(rq_sparse *sp, const int *comp);
/* r^T M r with r the unit z translation of every row of component 3 (the
 * mass the loads' take-off mass is checked against); -1 without components. */
double rq_sparse_mass_z(const rq_sparse *sp);
void rq_sparse_get_info(const rq_sparse *sp, rq_sparse_info *info);

/* Receptance G[i + j*ld + k*ld*ncols] = V[:, rows[i]]^T Z(omega[k])^-1
 * V[:, cols[j]] (displacement per force), omega >= 0.  rcond_min (may be
 * NULL) gets the smallest reciprocal condition estimate; on RQ_ERR_NUMERIC
 * (Z singular, rcond below RQ_LA_RCOND_MIN or a non-finite result) *bad
 * (may be NULL) is the lowest such frequency's index.  The frequencies are
 * tasks of the pool on nthreads workers (<= 0: one per core), each worker
 * holding one factorisation at a time; the result does not depend on the
 * thread count. */
rq_status rq_sparse_receptance(const rq_sparse *sp, size_t nrows, const size_t *rows, size_t ncols, const size_t *cols,
                               size_t nw, const double *omega, rq_cplx *G, size_t ld, int nthreads, double *rcond_min,
                               size_t *bad);

#endif
