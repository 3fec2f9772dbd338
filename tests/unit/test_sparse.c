/*
 * test_sparse.c — runtime/sparse.c against closed forms and a dense solve:
 *  - a grounded 2-DOF spring-mass chain with a dashpot and a loss factor:
 *    the 2 x 2 receptance equals the closed-form inverse of the 2 x 2
 *    dynamic stiffness to 1e-13, duplicates in the triplets are summed,
 *    a direction channel is the weighted sum of the unit ones;
 *  - a 40-DOF chain against a dense complex LU (runtime/la.h) at three
 *    frequencies, with 1 and 2 threads giving the same bits;
 *  - an undamped 1-DOF oscillator exactly at its natural frequency: the
 *    numerical failure with the frequency's index and rcond 0;
 *  - the mass of the z components;
 *  - every allocation failing in turn: RQ_ERR_NOMEM or success, never a
 *    crash or a leak (AddressSanitizer / valgrind runs of the suite).
 */
#include <setjmp.h>
#include <stdarg.h>
#include <stddef.h>
#include <stdint.h>
#include <cmocka.h>

#include <complex.h>
#include <math.h>
#include <stdlib.h>
#include <string.h>

#include "la.h"
#include "mem.h"
#include "sparse.h"

typedef struct tri {
    size_t i[400], j[400];
    double v[400];
    size_t n;
} tri;

static void add(tri *t, size_t i, size_t j, double v)
{
    t->i[t->n] = i, t->j[t->n] = j, t->v[t->n] = v, t->n++;
}

/* a spring k between DOFs a and b (b = SIZE_MAX: ground) */
static void spring(tri *t, size_t a, size_t b, double k)
{
    add(t, a, a, k);
    if (b == SIZE_MAX) return;
    add(t, b, b, k);
    add(t, a, b, -k);
    add(t, b, a, -k);
}

static rq_triplets view(tri *t) { return (rq_triplets){t->n, t->i, t->j, t->v}; }

static void two_dof(void **state)
{
    (void)state;
    tri M = {0}, C = {0}, K = {0};
    add(&M, 0, 0, 2.0);
    add(&M, 1, 1, 0.5);
    add(&M, 1, 1, 0.5); /* duplicates sum: m2 = 1 */
    spring(&K, 0, SIZE_MAX, 4.0e4);
    spring(&K, 0, 1, 1.0e4);
    spring(&C, 1, SIZE_MAX, 3.0);
    double eta = 0.02;
    /* channels: q1, q2 and 0.6 q1 + 0.8 q2 */
    size_t vp[4] = {0, 1, 2, 4}, vi[4] = {0, 1, 0, 1};
    double vv[4] = {1, 1, 0.6, 0.8};
    rq_triplets tm = view(&M), tc = view(&C), tk = view(&K);
    rq_sparse *sp = NULL;
    char err[128];
    assert_int_equal(rq_sparse_new(2, &tm, &tc, &tk, eta, 3, vp, vi, vv, &sp, err, sizeof err), RQ_OK);
    size_t rows[3] = {0, 1, 2}, cols[3] = {0, 1, 2};
    double w[2] = {2 * M_PI * 7.0, 2 * M_PI * 31.0}, rc = -1;
    rq_cplx G[3 * 3 * 2];
    size_t bad = 99;
    assert_int_equal(rq_sparse_receptance(sp, 3, rows, 3, cols, 2, w, G, 3, 1, &rc, &bad), RQ_OK);
    assert_true(rc > 1e-6 && rc <= 1.0);
    for (int k = 0; k < 2; k++) {
        rq_cplx kf = 1 + I * eta;
        rq_cplx z11 = 5.0e4 * kf - w[k] * w[k] * 2.0, z22 = 1.0e4 * kf - w[k] * w[k] + I * w[k] * 3.0,
                z12 = -1.0e4 * kf;
        rq_cplx det = z11 * z22 - z12 * z12;
        rq_cplx H[2][2] = {{z22 / det, -z12 / det}, {-z12 / det, z11 / det}};
        double scale = cabs(H[0][0]);
        for (int i = 0; i < 2; i++)
            for (int j = 0; j < 2; j++) assert_true(cabs(G[i + 3 * j + 9 * k] - H[i][j]) < 1e-13 * scale);
        /* the direction channel: v^T H v */
        rq_cplx d = 0.36 * H[0][0] + 0.48 * (H[0][1] + H[1][0]) + 0.64 * H[1][1];
        assert_true(cabs(G[2 + 3 * 2 + 9 * k] - d) < 1e-13 * scale);
        assert_true(cabs(G[2 + 3 * 0 + 9 * k] - (0.6 * H[0][0] + 0.8 * H[1][0])) < 1e-13 * scale);
    }
    /* the mass of the z components: both rows are z */
    int comp[2] = {3, 3};
    assert_true(rq_sparse_mass_z(sp) < 0); /* no components yet */
    assert_int_equal(rq_sparse_set_components(sp, comp), RQ_OK);
    assert_true(fabs(rq_sparse_mass_z(sp) - 3.0) < 1e-14);
    comp[1] = 1;
    assert_int_equal(rq_sparse_set_components(sp, comp), RQ_OK);
    assert_true(fabs(rq_sparse_mass_z(sp) - 2.0) < 1e-14);
    rq_sparse_free(sp);
    rq_sparse_free(NULL);
}

/* the 40-DOF chain: M, C, K and the dense Z */
#define NC 40
static rq_sparse *chain(tri *M, tri *C, tri *K)
{
    memset(M, 0, sizeof *M), memset(C, 0, sizeof *C), memset(K, 0, sizeof *K);
    for (size_t i = 0; i < NC; i++) {
        add(M, i, i, 1.0 + 0.37 * (double)(i % 7));
        spring(K, i, i ? i - 1 : SIZE_MAX, 1.0e4 * (1.0 + 0.11 * (double)(i % 5)));
        if (i % 9 == 4) spring(C, i, i - 1, 2.0);
    }
    static size_t vp[4] = {0, 1, 2, 3}, vi[3] = {0, NC / 2, NC - 1};
    static double vv[3] = {1, 1, 1};
    rq_triplets tm = view(M), tc = view(C), tk = view(K);
    rq_sparse *sp = NULL;
    char err[128];
    rq_status st = rq_sparse_new(NC, &tm, &tc, &tk, 0.01, 3, vp, vi, vv, &sp, err, sizeof err);
    return st == RQ_OK ? sp : NULL;
}

static void chain_dense(void **state)
{
    (void)state;
    tri *M = malloc(sizeof *M), *C = malloc(sizeof *C), *K = malloc(sizeof *K);
    assert_non_null(M && C && K);
    rq_sparse *sp = chain(M, C, K);
    assert_non_null(sp);
    size_t rows[3] = {0, 1, 2}, cols[3] = {0, 1, 2}, idx[3] = {0, NC / 2, NC - 1};
    double w[3] = {2 * M_PI * 0.9, 2 * M_PI * 4.4, 2 * M_PI * 13.0}, rc1, rc2;
    rq_cplx G1[27], G2[27];
    assert_int_equal(rq_sparse_receptance(sp, 3, rows, 3, cols, 3, w, G1, 3, 1, &rc1, NULL), RQ_OK);
    assert_int_equal(rq_sparse_receptance(sp, 3, rows, 3, cols, 3, w, G2, 3, 2, &rc2, NULL), RQ_OK);
    assert_memory_equal(G1, G2, sizeof G1);
    assert_true(rc1 == rc2);
    for (int k = 0; k < 3; k++) {
        rq_cplx *Z = calloc(NC * NC, sizeof *Z), *B = calloc(NC * 3, sizeof *B);
        assert_non_null(Z && B);
        for (size_t e = 0; e < M->n; e++) Z[M->i[e] + NC * M->j[e]] -= w[k] * w[k] * M->v[e];
        for (size_t e = 0; e < C->n; e++) Z[C->i[e] + NC * C->j[e]] += I * w[k] * C->v[e];
        for (size_t e = 0; e < K->n; e++) Z[K->i[e] + NC * K->j[e]] += (1 + 0.01 * I) * K->v[e];
        for (int j = 0; j < 3; j++) B[idx[j] + NC * (size_t)j] = 1;
        rq_zlu lu = {0};
        assert_int_equal(rq_zlu_factor(&lu, NC, Z, NC), RQ_LA_OK);
        assert_int_equal(rq_zlu_solve(&lu, 3, B, NC), RQ_LA_OK);
        double scale = 0;
        for (int j = 0; j < 3; j++)
            for (int i = 0; i < 3; i++) scale = fmax(scale, cabs(B[idx[i] + NC * (size_t)j]));
        for (int j = 0; j < 3; j++)
            for (int i = 0; i < 3; i++)
                assert_true(cabs(G1[i + 3 * j + 9 * k] - B[idx[i] + NC * (size_t)j]) < 1e-11 * scale);
        /* the condition estimate is LAPACK's, within the factor an estimate may miss by */
        if (k == 0) assert_true(rc1 <= 3 * lu.rcond && rc1 >= lu.rcond / 30);
        rq_zlu_free(&lu);
        free(Z);
        free(B);
    }
    rq_sparse_free(sp);
    free(M), free(C), free(K);
}

static void singular(void **state)
{
    (void)state;
    tri M = {0}, K = {0};
    add(&M, 0, 0, 1.0);
    add(&K, 0, 0, 4.0); /* w_n = 2 rad/s exactly */
    size_t vp[2] = {0, 1}, vi[1] = {0};
    double vv[1] = {1}, w[3] = {1.0, 2.0, 3.0}, rc = -1;
    rq_triplets tm = view(&M), tk = view(&K);
    rq_sparse *sp = NULL;
    char err[128];
    assert_int_equal(rq_sparse_new(1, &tm, NULL, &tk, 0.0, 1, vp, vi, vv, &sp, err, sizeof err), RQ_OK);
    size_t r = 0, bad = 99;
    rq_cplx G[3];
    assert_int_equal(rq_sparse_receptance(sp, 1, &r, 1, &r, 3, w, G, 1, 2, &rc, &bad), RQ_ERR_NUMERIC);
    assert_int_equal(bad, 1);
    assert_true(rc == 0.0);
    rq_sparse_free(sp);
}

static void alloc_failures(void **state)
{
    (void)state;
    tri *M = malloc(sizeof *M), *C = malloc(sizeof *C), *K = malloc(sizeof *K);
    assert_non_null(M && C && K);
    int ok = 0;
    for (long n = 1; n < 200 && !ok; n++) {
        rq_alloc_fail_at(n);
        rq_sparse *sp = chain(M, C, K);
        if (!sp) continue;
        size_t rows[3] = {0, 1, 2};
        double w[2] = {3.0, 30.0};
        rq_cplx G[18];
        rq_status st = rq_sparse_receptance(sp, 3, rows, 3, rows, 2, w, G, 3, 2, NULL, NULL);
        assert_true(st == RQ_OK || st == RQ_ERR_NOMEM);
        ok = st == RQ_OK && rq_alloc_count() < n;
        rq_sparse_free(sp);
    }
    rq_alloc_fail_at(0);
    assert_true(ok); /* a count large enough that nothing failed was reached */
    free(M), free(C), free(K);
}

int main(void)
{
    const struct CMUnitTest tests[] = {
        cmocka_unit_test(two_dof),
        cmocka_unit_test(chain_dense),
        cmocka_unit_test(singular),
        cmocka_unit_test(alloc_failures),
    };
    return cmocka_run_group_tests(tests, NULL, NULL);
}
