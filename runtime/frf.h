/*
 * frf.h — plant frequency response G(j omega) for the runtime (not installed).
 *
 * A plan is prepared once per plant and then evaluated at any number of
 * frequencies, from any number of threads (a plan is immutable once made).
 * Three kinds of plant, each with the method its structure allows:
 *
 *   state space  G(s) = C (sI - A)^-1 B + D  (paper Eq. 2): A is balanced and
 *                reduced once to Hessenberg form A = Q H Q^T; each frequency
 *                then costs O(n^2 m) (Laub 1981, IEEE TAC 26(2):407-408);
 *   second order G(jw) = Cd (K + jw Cv - w^2 M)^-1 Bf: a dense complex LU per
 *                frequency, or (RQ_FRF_MCK_FIRST_ORDER) the first-order form
 *                through the Hessenberg path;
 *   modal        G(jw) = sum_k Phi_out[:,k] Phi_in[:,k]^T / (mu_k (w_k^2 - w^2
 *                + 2j z_k w_k w)), O(modes m p) per frequency.
 *
 * Matrices are column-major with explicit leading dimensions; G is p-by-m
 * complex (rq_cplx = double _Complex).  Every evaluation reports a
 * reciprocal condition number rcond of the system solved at that frequency
 * (see each kind below); a frequency on a pole, or where rcond <
 * RQ_FRF_RCOND_MIN or the result is not finite, gives RQ_ERR_NUMERIC and a
 * zero G — never NaN.  Poles are available for reporting
 * (rq_frf_plan_poles, rq_frf_pole_report): an unstable pole (a free
 * helicopter's flight-mechanics modes) does not prevent a forced response.
 */
#ifndef RQ_FRF_H
#define RQ_FRF_H

#include <float.h>
#include <stddef.h>

#include "la.h"
#include "rideq.h"

/* Below this reciprocal condition number (la.h's one threshold: the
 * a-priori forward error bound eps / rcond passes 2 %, fewer than two
 * significant digits can be vouched for) the frequency is treated as lying
 * on a pole. */
#define RQ_FRF_RCOND_MIN RQ_LA_RCOND_MIN

/* Plan flags (bitwise or; 0 for the defaults). */
enum {
    RQ_FRF_NO_BALANCE = 1u << 0,     /* state space: skip the balancing (dgebal) */
    RQ_FRF_PORTABLE = 1u << 1,       /* use the portable C kernels even on AVX2+FMA CPUs
                                         (as RQ_KERNEL=portable; the same bits, slower) */
    RQ_FRF_MCK_FIRST_ORDER = 1u << 2, /* second order: use x = (q, q'), needs M nonsingular
                                         (falls back to the dense path when it is not) */
    RQ_FRF_NO_AVX512 = 1u << 3,       /* AVX2 kernels only, without AVX-512 (for testing) */
    RQ_FRF_MODAL_FAST = 1u << 4       /* state space: evaluate in modal form when the guard
                                         passes (below), else the Hessenberg path */
};

/* The modal form of a state space (RQ_FRF_MODAL_FAST).  The plan computes
 * the eigenvalues and right eigenvectors V of the balanced A (dgeev) and an
 * estimate of cond_1(V) (dgetrf + dgecon); when it is at most
 * RQ_FRF_MODAL_KAPPA_MAX, G(s) = D + (C V)(sI - Lambda)^-1 (V^-1 B), O(p n m)
 * per frequency; otherwise (a defective A, clustered poles with nearly
 * parallel eigenvectors) the plan is the Hessenberg one.  rcond in modal
 * form: min_k |j omega - lambda_k| / (||j omega I - A_b||_inf cond_1(V)), a
 * lower bound of the reciprocal condition number of j omega I - A_b. */
#define RQ_FRF_MODAL_KAPPA_MAX 1e4

/* Kernels.  The state-space solve has portable C kernels and AVX2+FMA and
 * AVX-512VL ones; all perform the same fused multiply-adds in the same
 * order, so G and rcond are bitwise the same whichever a plan uses.  A plan
 * takes the best the CPU has, or fewer when the flags above or the
 * environment variable RQ_KERNEL (portable | avx2 | avx512 | auto, default
 * auto; read when the plan is made) ask for fewer; a request for kernels
 * the CPU lacks gets the best it has. */

typedef enum rq_frf_kind { RQ_FRF_SS, RQ_FRF_MCK, RQ_FRF_MODAL } rq_frf_kind;

typedef struct rq_frf_plan rq_frf_plan;

/* State space: n states, m inputs, p outputs; A n-by-n, B n-by-m, C p-by-n,
 * D p-by-m or NULL (zero).  The plan copies what it needs (balanced H, Q^T B,
 * C Q, D): the caller keeps its arrays.  rcond at a frequency is an estimate
 * of the reciprocal infinity-norm condition number of (j omega I - H), H the
 * balanced Hessenberg form (never below the true value; typically within a
 * small factor of LAPACK's zgecon).  RQ_ERR_INPUT for a bad size or leading dimension or a
 * non-finite entry, RQ_ERR_NUMERIC when the reduction fails, RQ_ERR_NOMEM. */
rq_status rq_frf_plan_ss(size_t n, size_t m, size_t p, const double *A, size_t lda,
                         const double *B, size_t ldb, const double *C, size_t ldc,
                         const double *D, size_t ldd, unsigned flags, rq_frf_plan **out);

/* Second order, n DOFs: M, Cv (NULL = undamped) and K n-by-n with leading
 * dimension ld, Bf n-by-m (force distribution), Cd p-by-n (displacement
 * selection).  Copied.  rcond is LAPACK's estimate for the dynamic stiffness
 * K + j omega Cv - omega^2 M (zgecon), or the state-space rcond with
 * RQ_FRF_MCK_FIRST_ORDER.  Errors as rq_frf_plan_ss. */
rq_status rq_frf_plan_mck(size_t n, size_t m, size_t p, const double *M, const double *Cv,
                          const double *K, size_t ld, const double *Bf, size_t ldb,
                          const double *Cd, size_t ldc, unsigned flags, rq_frf_plan **out);

/* Modal, nm modes: natural frequency f_hz[k] >= 0 (0 = rigid-body mode),
 * damping ratio zeta[k] >= 0, modal mass mu[k] > 0, mode shapes at the
 * inputs Phi_in (m-by-nm) and outputs Phi_out (p-by-nm); G is the
 * displacement receptance.  Copied.  rcond is the smallest of the modal
 * ratios |w_k^2 - w^2 + 2j z_k w_k w| / (w_k^2 + w^2 + 2 z_k w_k w): the
 * relative distance to the nearest resonance (0 on an undamped pole and on a
 * rigid-body mode at w = 0).  RQ_ERR_INPUT for a bad or non-finite value. */
rq_status rq_frf_plan_modal(size_t nm, size_t m, size_t p, const double *f_hz, const double *zeta,
                            const double *mu, const double *Phi_in, size_t ldi,
                            const double *Phi_out, size_t ldo, unsigned flags,
                            rq_frf_plan **out);

void rq_frf_plan_free(rq_frf_plan *plan); /* NULL is a no-op */

rq_frf_kind rq_frf_plan_kind(const rq_frf_plan *plan);
/* "portable", "avx2" or "avx512": the kernels the plan (or the first-order
 * plan of a second-order one) uses; static storage. */
const char *rq_frf_plan_kernels(const rq_frf_plan *plan);
/* The evaluation path: "hessenberg" or "eigenvectors" (state space: the
 * Hessenberg solves or the modal form of RQ_FRF_MODAL_FAST), "modal" (a
 * modal plan), "dense" (second order, complex LU). */
const char *rq_frf_plan_path(const rq_frf_plan *plan);
/* The estimate of cond_1(V) of RQ_FRF_MODAL_FAST (also when the guard
 * failed; HUGE_VAL for a singular V), 0 when the plan did not compute it. */
double rq_frf_plan_kappa(const rq_frf_plan *plan);
/* 1 when, for n states, m inputs, p outputs and nw frequencies, the modal
 * form is expected to cost less CPU time than the Hessenberg path (a cost
 * model with the rates bench/bench_frf_paths.c measured). */
int rq_frf_modal_pays(size_t n, size_t m, size_t p, size_t nw);
/* The plan flags of a state space evaluated at nw frequencies:
 * RQ_FRF_MODAL_FAST when rq_frf_modal_pays, else 0, unless the environment
 * variable RQ_FRF_PATH says hessenberg (0) or eigenvectors (always try the
 * modal form; its guard still applies); read at each call, like RQ_KERNEL. */
unsigned rq_frf_path_flags(size_t n, size_t m, size_t p, size_t nw);
size_t rq_frf_plan_order(const rq_frf_plan *plan); /* states, DOFs or modes */
size_t rq_frf_plan_inputs(const rq_frf_plan *plan);
size_t rq_frf_plan_outputs(const rq_frf_plan *plan);

/* G(j omega), p-by-m into G with leading dimension ldg >= p; *rcond (may be
 * NULL) as described for each kind, 0 for an exactly singular system.
 * RQ_ERR_NUMERIC (G zeroed) on a pole, when rcond < RQ_FRF_RCOND_MIN or when
 * the result overflows; RQ_ERR_INPUT for a non-finite omega or ldg < p;
 * RQ_ERR_NOMEM.  Allocates its own workspace: safe to call concurrently on
 * one plan. */
rq_status rq_frf_eval(const rq_frf_plan *plan, double omega, rq_cplx *G, size_t ldg,
                      double *rcond);

/* G at nw frequencies omega[k] (rad/s), G[k] at G + k*ldg*m, in parallel over
 * nthreads POSIX threads (0 = one per online CPU).  Every frequency goes
 * through the same code as rq_frf_eval, independently of the others, so the
 * results are bitwise identical for any nthreads (state-space and modal
 * plans use no BLAS per frequency; the dense second-order path calls
 * zgetrf, identical as long as the BLAS is deterministic for a given size).  rcond (may be NULL) gets
 * nw entries.  Frequencies that fail are zeroed and the call returns
 * RQ_ERR_NUMERIC after computing all the others; RQ_ERR_INPUT as
 * rq_frf_eval; RQ_ERR_NOMEM (nothing computed). */
rq_status rq_frf_eval_many(const rq_frf_plan *plan, size_t nw, const double *omega, rq_cplx *G,
                           size_t ldg, int nthreads, double *rcond);

/* ---- poles ----------------------------------------------------------------- */

/* The plant's finite poles: eigenvalues of A (from the plan's Hessenberg
 * form, dhseqr), of the quadratic pencil lambda^2 M + lambda Cv + K (QZ on
 * its linearisation; infinite eigenvalues of a singular M dropped), or the
 * modal poles (-z w +- j w sqrt(1 - z^2); a rigid-body mode gives 0 twice).
 * *re and *im are new rq_malloc'ed arrays of *np entries (free with
 * rq_free); complex pairs are adjacent.  RQ_ERR_NUMERIC when QR/QZ fails. */
rq_status rq_frf_plan_poles(const rq_frf_plan *plan, size_t *np, double **re, double **im);

/* Eigenvalues of a dense n-by-n A (balanced QR algorithm), into re, im of n
 * entries each: the poles of a state-space plant without making a plan. */
rq_status rq_frf_ss_poles(size_t n, const double *A, size_t lda, double *re, double *im);

enum {
    RQ_POLE_UNSTABLE = 1u << 0, /* re > tol */
    RQ_POLE_MARGINAL = 1u << 1, /* |re| <= tol: on the imaginary axis (rigid body, undamped) */
    RQ_POLE_NEAR = 1u << 2      /* within near_rel of an evaluation frequency */
};

typedef struct rq_frf_pole_note {
    double re, im;   /* the pole; of a conjugate pair only the one with im > 0 is listed */
    double freq_hz;  /* |lambda| / 2 pi */
    double zeta;     /* -re / |lambda| (0 for lambda = 0) */
    unsigned flags;  /* RQ_POLE_* */
    size_t near;     /* index of the closest omega (meaningful when nw > 0) */
    double dist;     /* |j omega[near] - lambda| / max(omega[near], |lambda|) */
} rq_frf_pole_note;

/* The poles worth a line in a report: every unstable or marginal one
 * (Re lambda > -tol, tol absolute in rad/s, e.g. 1e-6) and every one whose
 * relative distance to an evaluation frequency is at most near_rel (e.g.
 * 0.05).  *notes is a new rq_malloc'ed array of *nnotes entries (NULL when
 * there are none), in the order of the poles given. */
rq_status rq_frf_pole_report(size_t np, const double *re, const double *im, size_t nw,
                             const double *omega, double near_rel, double tol, size_t *nnotes,
                             rq_frf_pole_note **notes);

#endif
