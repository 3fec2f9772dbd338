/*
 * test_matread.c — matrix files (compiler/matread.c, runtime/matrix.c): round trips through
 * Matrix Market and MAT v5/v7.3 bit for bit, the storage variants of each
 * format, and the exact message and position of every kind of bad input.
 * Files are written into a fresh mkdtemp directory, removed at the end.
 */
#include <stdarg.h>
#include <stddef.h>
#include <setjmp.h>
#include <stdint.h>
#include <cmocka.h>

#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <unistd.h>

#include <matio.h>

#include "matread.h"
#include "mem.h"

/* The entry limit the readers get (0: the default), as a session passes
 * its matrix-entries limit; set_limit returns the previous one. */
static size_t test_limit;
static size_t set_limit(size_t n)
{
    size_t old = test_limit;
    test_limit = n;
    return old;
}
static rq_status read_mtx(const char *path, rq_matrix *out, rq_read_err *err)
{
    return rq_matrix_read_mtx(path, test_limit, 0, out, err);
}
static rq_status read_csv(const char *path, rq_matrix *out, rq_read_err *err)
{
    return rq_matrix_read_csv(path, test_limit, 0, out, err);
}

static char dir[64];
static char pathbuf[200];

static int setup(void **state)
{
    (void)state;
    snprintf(dir, sizeof dir, "/tmp/rideq-matread-XXXXXX");
    return mkdtemp(dir) ? 0 : -1;
}

static int teardown(void **state)
{
    (void)state;
    char cmd[128];
    snprintf(cmd, sizeof cmd, "rm -rf '%s'", dir);
    return system(cmd) == 0 ? 0 : -1;
}

static const char *tpath(const char *name)
{
    snprintf(pathbuf, sizeof pathbuf, "%s/%s", dir, name);
    return pathbuf;
}

static const char *write_text(const char *name, const char *text)
{
    const char *p = tpath(name);
    FILE *f = fopen(p, "w");
    assert_non_null(f);
    fputs(text, f);
    fclose(f);
    return p;
}

static rq_matrix sample(size_t r, size_t c, double seed)
{
    rq_matrix m = {r, c, rq_malloc(r * c * sizeof(double) + 1)};
    for (size_t k = 0; k < r * c; k++) m.v[k] = sin(seed + (double)k) * pow(10.0, (double)(k % 9) * 37.0 - 150.0);
    if (r * c > 3) {
        m.v[0] = -0.0;
        m.v[1] = 4.9406564584124654e-324; /* smallest subnormal */
        m.v[2] = 1.0 / 3.0;
        m.v[3] = -1.7976931348623157e308;
    }
    return m;
}

/* Read text into a matrix with the reader and expect success. */
static rq_matrix read_ok(rq_status (*rd)(const char *, rq_matrix *, rq_read_err *),
                         const char *path)
{
    rq_matrix m;
    rq_read_err e;
    rq_status st = rd(path, &m, &e);
    if (st != RQ_OK) print_error("%s:%d:%d: %s\n", path, e.line, e.col, e.msg);
    assert_int_equal(st, RQ_OK);
    return m;
}

/* Expect a positioned error with this exact message. */
static void read_bad(rq_status (*rd)(const char *, rq_matrix *, rq_read_err *), const char *name,
                     const char *text, int line, int col, const char *msg)
{
    const char *p = write_text(name, text);
    rq_matrix m;
    rq_read_err e;
    assert_int_equal(rd(p, &m, &e), RQ_ERR_INPUT);
    if (e.line != line || e.col != col || strcmp(e.msg, msg) != 0)
        print_error("%s: got %d:%d: %s\n  want %d:%d: %s\n", name, e.line, e.col, e.msg, line, col,
                    msg);
    assert_int_equal(e.line, line);
    assert_int_equal(e.col, col);
    assert_string_equal(e.msg, msg);
    assert_null(m.v);
    assert_int_equal(m.rows, 0);
}

static void expect_matrix(const rq_matrix *m, size_t r, size_t c, const double *colmajor)
{
    assert_int_equal(m->rows, r);
    assert_int_equal(m->cols, c);
    for (size_t k = 0; k < r * c; k++)
        if (m->v[k] != colmajor[k]) {
            print_error("entry %zu: %.17g != %.17g\n", k, m->v[k], colmajor[k]);
            fail();
        }
}

/* ---- round trips ------------------------------------------------------------------ */

static void test_mtx_roundtrip(void **state)
{
    (void)state;
    rq_matrix a = sample(7, 5, 0.3);
    const char *p = tpath("a.mtx");
    assert_int_equal(rq_matrix_write_mtx(p, &a, "written by test_matread\nsecond line"), RQ_OK);
    rq_matrix b = read_ok(read_mtx, p);
    assert_int_equal(b.rows, 7);
    assert_int_equal(b.cols, 5);
    assert_memory_equal(a.v, b.v, 35 * sizeof(double)); /* bits, including -0 and subnormals */
    rq_matrix_free(&b);
    /* no temporary left behind */
    char tmp[300];
    snprintf(tmp, sizeof tmp, "%s.tmp.%ld", p, (long)getpid());
    assert_int_equal(access(tmp, F_OK), -1);
    rq_matrix_free(&a);
    rq_matrix_free(NULL);
}

static void test_mat_roundtrip(void **state)
{
    (void)state;
    rq_matrix m[3] = {sample(6, 4, 1.0), sample(1, 1, 2.0), sample(3, 9, 3.0)};
    const char *names[3] = {"A", "B", "Cmat_2"};
    for (int v73 = 0; v73 <= 1; v73++) {
        const char *p = tpath(v73 ? "s73.mat" : "s5.mat");
        assert_int_equal(rq_matrix_write_mat(p, 3, names, m, v73), RQ_OK);
        for (int k = 2; k >= 0; k--) {
            rq_matrix r;
            rq_read_err e;
            rq_status st = rq_matrix_read_mat(p, names[k], test_limit, 0, &r, &e);
            if (st != RQ_OK) print_error("%s\n", e.msg);
            assert_int_equal(st, RQ_OK);
            assert_int_equal(r.rows, m[k].rows);
            assert_int_equal(r.cols, m[k].cols);
            assert_memory_equal(r.v, m[k].v, r.rows * r.cols * sizeof(double));
            rq_matrix_free(&r);
        }
        /* missing variable: the message lists what is there */
        rq_matrix r;
        rq_read_err e;
        assert_int_equal(rq_matrix_read_mat(p, "K", test_limit, 0, &r, &e), RQ_ERR_INPUT);
        char want[400];
        snprintf(want, sizeof want, "no variable 'K' in '%s' (variables: A, B, Cmat_2)", p);
        assert_string_equal(e.msg, want);
        assert_int_equal(e.line, 0);
        assert_null(r.v);
    }
    const char *bad[1] = {"1bad"};
    assert_int_equal(rq_matrix_write_mat(tpath("bad.mat"), 1, bad, m, 0), RQ_ERR_INPUT);
    for (int k = 0; k < 3; k++) rq_matrix_free(&m[k]);
}

/* Classes other than double, sparse, and refused kinds, written with matio. */
static void mat_classes(int v73)
{
    char p[256];
    snprintf(p, sizeof p, "%s", tpath(v73 ? "classes73.mat" : "classes5.mat"));
    mat_t *mat = Mat_CreateVer(p, NULL, v73 ? MAT_FT_MAT73 : MAT_FT_MAT5);
    assert_non_null(mat);
    size_t d23[2] = {2, 3}, d33[2] = {3, 3}, d222[3] = {2, 2, 2};
    mat_int32_t i32[6] = {1, -2, 3, -4, 5, 2147483647};
    float f32[6] = {0.5f, 1.25f, -3.0f, 1e-3f, 7.0f, 8.0f};
    double re[6] = {1, 2, 3, 4, 5, 6}, im[6] = {0, 0, 1, 0, 0, 0}, cube[8] = {0};
    mat_complex_split_t z = {re, im};
    /* sparse 3x3: (1,1)=4, (3,1)=-1, (2,2)=2.5, (1,3)=7 */
    mat_uint32_t ir[4] = {0, 2, 1, 0}, jc[4] = {0, 2, 3, 4};
    double sd[4] = {4.0, -1.0, 2.5, 7.0};
    mat_sparse_t sp = {4, ir, 4, jc, 4, 4, sd};
    matvar_t *v[5] = {
        Mat_VarCreate("I", MAT_C_INT32, MAT_T_INT32, 2, d23, i32, 0),
        Mat_VarCreate("F", MAT_C_SINGLE, MAT_T_SINGLE, 2, d23, f32, 0),
        Mat_VarCreate("Z", MAT_C_DOUBLE, MAT_T_DOUBLE, 2, d23, &z, MAT_F_COMPLEX),
        Mat_VarCreate("S", MAT_C_SPARSE, MAT_T_DOUBLE, 2, d33, &sp, 0),
        Mat_VarCreate("T", MAT_C_DOUBLE, MAT_T_DOUBLE, 3, d222, cube, 0),
    };
    for (int k = 0; k < 5; k++) {
        assert_non_null(v[k]);
        assert_int_equal(Mat_VarWrite(mat, v[k], MAT_COMPRESSION_NONE), 0);
        Mat_VarFree(v[k]);
    }
    Mat_Close(mat);
    rq_matrix m;
    rq_read_err e;
    assert_int_equal(rq_matrix_read_mat(p, "I", test_limit, 0, &m, &e), RQ_OK);
    double wi[6] = {1, -2, 3, -4, 5, 2147483647.0};
    expect_matrix(&m, 2, 3, wi);
    rq_matrix_free(&m);
    assert_int_equal(rq_matrix_read_mat(p, "F", test_limit, 0, &m, &e), RQ_OK);
    double wf[6] = {0.5, 1.25, -3.0, (double)1e-3f, 7.0, 8.0};
    expect_matrix(&m, 2, 3, wf);
    rq_matrix_free(&m);
    assert_int_equal(rq_matrix_read_mat(p, "S", test_limit, 0, &m, &e), RQ_OK);
    double ws[9] = {4, 0, -1, 0, 2.5, 0, 7, 0, 0};
    expect_matrix(&m, 3, 3, ws);
    rq_matrix_free(&m);
    assert_int_equal(rq_matrix_read_mat(p, "Z", test_limit, 0, &m, &e), RQ_ERR_INPUT);
    assert_string_equal(e.msg, "variable 'Z' is complex: plant matrices are real");
    assert_int_equal(rq_matrix_read_mat(p, "T", test_limit, 0, &m, &e), RQ_ERR_INPUT);
    assert_string_equal(e.msg, "variable 'T' has 3 dimensions, expected a 2-d matrix");
    size_t old = set_limit(5);
    assert_int_equal(rq_matrix_read_mat(p, "I", test_limit, 0, &m, &e), RQ_ERR_INPUT);
    assert_string_equal(e.msg, "variable 'I': a 2 x 3 matrix exceeds the limit of 5 entries"
             " (the limit 'matrix-entries')");
    set_limit(old);
    /* not a MAT-file at all, and a missing file */
    const char *t = write_text("text.mat", "this is not a MAT-file\n");
    assert_int_equal(rq_matrix_read_mat(t, "A", test_limit, 0, &m, &e), RQ_ERR_INPUT);
    assert_true(strncmp(e.msg, "'", 1) == 0 && strstr(e.msg, "is not a MAT-file (v5 or v7.3)"));
    assert_int_equal(rq_matrix_read_mat(tpath("none.mat"), "A", test_limit, 0, &m, &e), RQ_ERR_IO);
    assert_true(strstr(e.msg, "cannot open") == e.msg);
}

static void test_mat_classes(void **state)
{
    (void)state;
    mat_classes(0);
    mat_classes(1);
}

/* ---- Matrix Market variants ----------------------------------------------------------- */

static void test_mtx_variants(void **state)
{
    (void)state;
    /* coordinate, symmetric, duplicates summed, comments and blank lines */
    const char *p = write_text("sym.mtx", "%%MatrixMarket matrix coordinate real symmetric\n"
                                          "% a comment\n"
                                          "%\n"
                                          "\n"
                                          "3 3 5\n"
                                          "1 1 2.0\n"
                                          "2 1 -1\n"
                                          "2 1 -0.5\n"
                                          "  3   3   4e0  \n"
                                          "3 2 0.25\n");
    rq_matrix m = read_ok(read_mtx, p);
    double w1[9] = {2, -1.5, 0, -1.5, 0, 0.25, 0, 0.25, 4};
    expect_matrix(&m, 3, 3, w1);
    rq_matrix_free(&m);
    /* coordinate, general, integer, rectangular, duplicates */
    p = write_text("gen.mtx", "%%MatrixMarket matrix coordinate integer general\n"
                              "2 3 4\n"
                              "1 3 5\n"
                              "2 1 -7\n"
                              "1 3 1\n"
                              "2 2 3\n");
    m = read_ok(read_mtx, p);
    double w2[6] = {0, -7, 0, 3, 6, 0};
    expect_matrix(&m, 2, 3, w2);
    rq_matrix_free(&m);
    /* coordinate, skew-symmetric */
    p = write_text("skew.mtx", "%%MatrixMarket matrix coordinate real skew-symmetric\n"
                               "3 3 2\n"
                               "2 1 1.5\n"
                               "3 2 -2\n");
    m = read_ok(read_mtx, p);
    double w3[9] = {0, 1.5, 0, -1.5, 0, -2, 0, 2, 0};
    expect_matrix(&m, 3, 3, w3);
    rq_matrix_free(&m);
    /* array, general (column-major), several values on a line, CRLF */
    p = write_text("arr.mtx", "%%MatrixMarket matrix array real general\r\n"
                              "2 2\r\n"
                              "1\r\n"
                              "2 3\r\n"
                              "4\r\n");
    m = read_ok(read_mtx, p);
    double w4[4] = {1, 2, 3, 4};
    expect_matrix(&m, 2, 2, w4);
    rq_matrix_free(&m);
    /* array, symmetric: lower triangle column by column */
    p = write_text("arrsym.mtx", "%%MatrixMarket matrix array real symmetric\n"
                                 "3 3\n1\n2\n3\n4\n5\n6\n");
    m = read_ok(read_mtx, p);
    double w5[9] = {1, 2, 3, 2, 4, 5, 3, 5, 6};
    expect_matrix(&m, 3, 3, w5);
    rq_matrix_free(&m);
    /* array, skew-symmetric: strictly lower triangle */
    p = write_text("arrskew.mtx", "%%MatrixMarket matrix array real skew-symmetric\n"
                                  "3 3\n1\n2\n3\n");
    m = read_ok(read_mtx, p);
    double w6[9] = {0, 1, 2, -1, 0, 3, -2, -3, 0};
    expect_matrix(&m, 3, 3, w6);
    rq_matrix_free(&m);
}

static void test_mtx_errors(void **state)
{
    (void)state;
    rq_status (*rd)(const char *, rq_matrix *, rq_read_err *) = read_mtx;
    read_bad(rd, "e1.mtx", "", 1, 1, "expected a '%%MatrixMarket' header line");
    read_bad(rd, "e2.mtx", "%%MatrixMarket matrix coordinate\n", 1, 33,
             "incomplete header: missing the field (expected '%%MatrixMarket matrix "
             "coordinate|array real|integer general|symmetric|skew-symmetric')");
    read_bad(rd, "e3.mtx", "%%MatrixMarket matrix coordinate pattern general\n2 2 1\n1 1\n", 1,
             34, "'pattern' matrices are not supported: a plant matrix needs values");
    read_bad(rd, "e4.mtx", "%%MatrixMarket matrix array complex general\n1 1\n1 0\n", 1, 29,
             "'complex' matrices are not supported: plant matrices are real");
    read_bad(rd, "e5.mtx", "%%MatrixMarket matrix coordinate real general\n3 3 1\n4 1 1.0\n", 3,
             1, "row index 4 out of range 1..3");
    read_bad(rd, "e6.mtx", "%%MatrixMarket matrix coordinate real general\n3 3 1\n1 0 1.0\n", 3,
             3, "column index 0 out of range 1..3");
    read_bad(rd, "e7.mtx", "%%MatrixMarket matrix coordinate real general\n3 3 2\n1 1 nan\n", 3,
             5, "non-finite value 'nan'");
    read_bad(rd, "e8.mtx", "%%MatrixMarket matrix coordinate real general\n3 3 2\n1 1 1\n", 3, 6,
             "expected 2 entries, found 1");
    read_bad(rd, "e9.mtx", "%%MatrixMarket matrix coordinate real symmetric\n3 3 1\n1 3 1\n", 3,
             1, "entry (1, 3) is above the diagonal: a symmetric file stores the lower triangle");
    read_bad(rd, "e10.mtx", "%%MatrixMarket matrix array real general\n2 2\n1\n2\n3\n", 5, 2,
             "expected 4 values, found 3");
    read_bad(rd, "e11.mtx", "%%MatrixMarket matrix array real general\n1 2\n1\n2\n3\n", 5, 1,
             "more values than the 2 expected");
    read_bad(rd, "e12.mtx", "%%MatrixMarket matrix array real general\n1 2\n1\n1e999\n", 4, 1,
             "non-finite value '1e999'");
    read_bad(rd, "e13.mtx", "%%MatrixMarket matrix coordinate real general\n2 x 1\n", 2, 3,
             "size line: expected the number of columns, got 'x'");
    read_bad(rd, "e14.mtx", "%%MatrixMarket matrix coordinate real general\n% only a comment\n",
             2, 17, "missing the size line 'rows cols entries'");
    read_bad(rd, "e15.mtx", "%%MatrixMarket matrix coordinate real general\n1 1 1\n1 1 2 3\n", 3,
             7, "unexpected '3' after the entry");
    read_bad(rd, "e16.mtx", "%%MatrixMarket matrix array real symmetric\n2 3\n", 2, 1,
             "a symmetric matrix must be square, got 2 x 3");
    read_bad(rd, "e17.mtx", "%%MatrixMarket matrix coordinate real general\n1 1 1\n1 1 abc\n", 3,
             5, "expected a number, got 'abc'");
    read_bad(rd, "e18.mtx", "%%MatrixMarket matrix coordinate real general\n1 1 1\n1 1 2\n1 1 3\n",
             4, 1, "more entries than the 1 declared on line 2");
    /* the entry limit */
    size_t old = set_limit(10);
    read_bad(rd, "e19.mtx", "%%MatrixMarket matrix array real general\n4 4\n", 2, 1,
             "a 4 x 4 matrix exceeds the limit of 10 entries"
             " (the limit 'matrix-entries')");
    read_bad(rd, "e20.mtx", "%%MatrixMarket matrix coordinate real general\n100000000000 100000000000 1\n", 2, 1,
             "a 100000000000 x 100000000000 matrix exceeds the limit of 10 entries"
             " (the limit 'matrix-entries')");
    set_limit(old);
    assert_int_equal(test_limit, 0);
    rq_matrix m;
    rq_read_err e;
    assert_int_equal(read_mtx(tpath("missing.mtx"), &m, &e), RQ_ERR_IO);
    assert_true(strstr(e.msg, "cannot open") == e.msg);
}

/* ---- CSV ---------------------------------------------------------------------------------- */

static void test_csv(void **state)
{
    (void)state;
    const char *p = write_text("a.csv", "# A matrix, 2 x 3\n"
                                        "\n"
                                        "1, 2.5,-3\r\n"
                                        "   # indented comment\n"
                                        "4e-3 ,5,  6  \n"
                                        "\t\n");
    rq_matrix m = read_ok(read_csv, p);
    double w[6] = {1, 4e-3, 2.5, 5, -3, 6};
    expect_matrix(&m, 2, 3, w);
    rq_matrix_free(&m);
    p = write_text("b.csv", "42\n");
    m = read_ok(read_csv, p);
    assert_true(m.rows == 1 && m.cols == 1 && m.v[0] == 42.0);
    rq_matrix_free(&m);

    rq_status (*rd)(const char *, rq_matrix *, rq_read_err *) = read_csv;
    read_bad(rd, "c1.csv", "1,2,3\n4,5\n", 2, 4, "row has 2 fields, expected 3 as in line 1");
    read_bad(rd, "c2.csv", "# x\n1,2\n3,4,5\n", 3, 5, "row has more than 2 fields, expected 2 as in line 2");
    read_bad(rd, "c3.csv", "1, abc, 3\n", 1, 4, "expected a number, got 'abc'");
    read_bad(rd, "c4.csv", "1,NaN\n", 1, 3, "non-finite value 'NaN'");
    read_bad(rd, "c5.csv", "1,2\n3,-inf\n", 2, 3, "non-finite value '-inf'");
    read_bad(rd, "c6.csv", "1,,2\n", 1, 3, "empty field");
    read_bad(rd, "c7.csv", "1,2,\n", 1, 5, "empty field");
    read_bad(rd, "c8.csv", "# nothing\n\n", 2, 1, "no numbers in the file");
    read_bad(rd, "c9.csv", "1 2,3\n", 1, 1, "expected a number, got '1 2'");
    size_t old = set_limit(5);
    read_bad(rd, "c10.csv", "1,2\n3,4\n5,6\n", 3, 3, "more than the limit of 5 entries (the limit 'matrix-entries')");
    set_limit(old);
}

static void test_alloc_failures(void **state)
{
    (void)state;
    char p[256], q[256]; /* write_text returns a shared buffer */
    snprintf(p, sizeof p, "%s", write_text("af.csv", "1,2,3\n4,5,6\n"));
    snprintf(q, sizeof q, "%s",
             write_text("af.mtx", "%%MatrixMarket matrix coordinate real general\n2 2 1\n1 1 1\n"));
    int done = 0;
    for (long k = 1; k < 50 && !done; k++) {
        rq_matrix m1, m2;
        rq_read_err e;
        rq_alloc_fail_at(k);
        rq_status s1 = read_csv(p, &m1, &e);
        rq_alloc_fail_at(k);
        rq_status s2 = read_mtx(q, &m2, &e);
        rq_alloc_fail_at(0);
        assert_true(s1 == RQ_OK || s1 == RQ_ERR_NOMEM);
        assert_true(s2 == RQ_OK || s2 == RQ_ERR_NOMEM);
        done = s1 == RQ_OK && s2 == RQ_OK;
        rq_matrix_free(&m1);
        rq_matrix_free(&m2);
    }
    assert_true(done);
}

int main(void)
{
    const struct CMUnitTest tests[] = {
        cmocka_unit_test(test_mtx_roundtrip), cmocka_unit_test(test_mat_roundtrip),
        cmocka_unit_test(test_mat_classes),   cmocka_unit_test(test_mtx_variants),
        cmocka_unit_test(test_mtx_errors),    cmocka_unit_test(test_csv),
        cmocka_unit_test(test_alloc_failures),
    };
    return cmocka_run_group_tests(tests, setup, teardown);
}
