/*
 * test_nastran.c — the NASTRAN readers (compiler/nastran.c) on files laid
 * out byte by byte here from the OUTPUT4 and punch descriptions (the
 * triplets the sparse-plant route will take, complex single precision
 * BIGMAT big-endian, a formatted non-BIGMAT file), every prefix of a file
 * (a truncated file is an error or, for text cut at a line end, a shorter
 * valid file; never a crash), allocation failures, and the punch reader's
 * points and its error for modes that list different points.  The
 * round trips through an independent writer are tests/cli/nastran_modal.sh.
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

#include "mem.h"
#include "nastran.h"

static char dir[64];
static char pathbuf[200];

static int setup(void **state)
{
    (void)state;
    snprintf(dir, sizeof dir, "/tmp/rideq-nastran-XXXXXX");
    return mkdtemp(dir) ? 0 : -1;
}

static int teardown(void **state)
{
    (void)state;
    char cmd[128];
    snprintf(cmd, sizeof cmd, "rm -rf '%s'", dir);
    return system(cmd) == 0 ? 0 : -1;
}

static const char *write_bytes(const char *name, const void *b, size_t n)
{
    snprintf(pathbuf, sizeof pathbuf, "%s/%s", dir, name);
    FILE *f = fopen(pathbuf, "wb");
    assert_non_null(f);
    assert_int_equal(fwrite(b, 1, n, f), n);
    fclose(f);
    return pathbuf;
}

/* big-endian words */
static size_t be32(unsigned char *b, size_t at, uint32_t v)
{
    b[at] = (unsigned char)(v >> 24), b[at + 1] = (unsigned char)(v >> 16);
    b[at + 2] = (unsigned char)(v >> 8), b[at + 3] = (unsigned char)v;
    return at + 4;
}
static size_t bef(unsigned char *b, size_t at, float x)
{
    uint32_t u;
    memcpy(&u, &x, 4);
    return be32(b, at, u);
}

/* A 5 x 3 complex single matrix "ZSP" in BIGMAT form, big-endian:
 * column 1: rows 1-2 (1+2i, 3-1i) and row 5 (0.5+0.25i); column 2 empty;
 * column 3: row 4 (-2+0i). */
static size_t bigmat_file(unsigned char *b)
{
    size_t p = 0;
    p = be32(b, p, 24);
    p = be32(b, p, 3), p = be32(b, p, (uint32_t)-5), p = be32(b, p, 2), p = be32(b, p, 3);
    memcpy(b + p, "ZSP     ", 8), p += 8;
    p = be32(b, p, 24);
    /* column 1: strings (L+1, row) then L words: 2 complex singles = 4 words; 1 = 2 words */
    uint32_t nw = 2 + 4 + 2 + 2, len = 12 + 4 * nw;
    p = be32(b, p, len);
    p = be32(b, p, 1), p = be32(b, p, 0), p = be32(b, p, nw);
    p = be32(b, p, 5), p = be32(b, p, 1);
    p = bef(b, p, 1), p = bef(b, p, 2), p = bef(b, p, 3), p = bef(b, p, -1);
    p = be32(b, p, 3), p = be32(b, p, 5);
    p = bef(b, p, 0.5f), p = bef(b, p, 0.25f);
    p = be32(b, p, len);
    nw = 2 + 2, len = 12 + 4 * nw;
    p = be32(b, p, len);
    p = be32(b, p, 3), p = be32(b, p, 0), p = be32(b, p, nw);
    p = be32(b, p, 3), p = be32(b, p, 4);
    p = bef(b, p, -2), p = bef(b, p, 0);
    p = be32(b, p, len);
    /* closing column */
    p = be32(b, p, 16);
    p = be32(b, p, 4), p = be32(b, p, 1), p = be32(b, p, 1), p = bef(b, p, 1);
    p = be32(b, p, 16);
    return p;
}

static void test_bigmat_triplets(void **state)
{
    (void)state;
    unsigned char b[512];
    size_t n = bigmat_file(b);
    const char *path = write_bytes("z.op4", b, n);
    rq_op4 m;
    rq_read_err e;
    assert_int_equal(rq_op4_read(path, "zsp", 0, 0, &m, &e), RQ_OK);
    assert_string_equal(m.name, "ZSP");
    assert_int_equal(m.rows, 5);
    assert_int_equal(m.cols, 3);
    assert_int_equal(m.type, 3);
    assert_true(m.binary && m.bigmat);
    assert_int_equal(m.nnz, 4);
    const size_t ri[4] = {0, 1, 4, 3}, ci[4] = {0, 0, 0, 2};
    const double re[4] = {1, 3, 0.5, -2}, im[4] = {2, -1, 0.25, 0};
    for (int k = 0; k < 4; k++) {
        assert_int_equal(m.ri[k], ri[k]);
        assert_int_equal(m.ci[k], ci[k]);
        assert_true(m.re[k] == re[k] && m.im[k] == im[k]);
    }
    rq_matrix d;
    assert_int_equal(rq_op4_dense(&m, 0, &d, &e), RQ_ERR_INPUT);
    assert_string_equal(e.msg, "matrix 'ZSP' is complex (type 3); rideq needs it real");
    rq_op4_free(&m);
    assert_int_equal(rq_op4_read(path, "KAA", 0, 0, &m, &e), RQ_ERR_INPUT);
    assert_non_null(strstr(e.msg, "no matrix 'KAA'"));
    assert_non_null(strstr(e.msg, "its matrices: ZSP"));
    /* every prefix is an error, none a crash */
    for (size_t k = 0; k < n; k++) {
        path = write_bytes("zt.op4", b, k);
        rq_status st = rq_op4_read(path, NULL, 0, 0, &m, &e);
        assert_int_equal(st, RQ_ERR_INPUT);
        assert_true(e.msg[0] != '\0');
        assert_int_equal(m.nnz, 0);
    }
    /* the entry limit counts stored entries */
    path = write_bytes("z.op4", b, n);
    assert_int_equal(rq_op4_read(path, NULL, 3, 0, &m, &e), RQ_ERR_INPUT);
    assert_int_equal(e.over_limit, 1);
}

/* Formatted, non-BIGMAT: a 4 x 2 real double matrix, column 1 rows 2-3,
 * column 2 row 1 and row 4; IS = row + 65536 (L + 1), L in words. */
static const char sparse_txt[] =
    "       2       4       2       2SPR     1P,3E23.16\n"
    "       1       0       5\n"
    "      327682\n"
    " 1.5000000000000000E+00-2.5000000000000000D-01\n"
    "       2       0       6\n"
    "      196609\n"
    " 4.0000000000000000E+00\n"
    "      196612\n"
    "-1.0000000000000000E+01\n"
    "       3       1       1\n"
    " 1.0000000000000000E+00\n";

static void test_sparse_text(void **state)
{
    (void)state;
    const char *path = write_bytes("s.op4", sparse_txt, sizeof sparse_txt - 1);
    rq_op4 m;
    rq_read_err e;
    assert_int_equal(rq_op4_read(path, NULL, 0, 0, &m, &e), RQ_OK);
    assert_false(m.binary || m.bigmat);
    rq_matrix d;
    assert_int_equal(rq_op4_dense(&m, 0, &d, &e), RQ_OK);
    const double want[8] = {0, 1.5, -0.25, 0, 4, 0, 0, -10};
    for (int k = 0; k < 8; k++) assert_true(d.v[k] == want[k]);
    rq_matrix_free(&d);
    rq_op4_free(&m);
    for (size_t k = 0; k < sizeof sparse_txt - 1; k++) {
        path = write_bytes("st.op4", sparse_txt, k);
        rq_status st = rq_op4_read(path, NULL, 0, 0, &m, &e);
        assert_true(st == RQ_ERR_INPUT || st == RQ_OK);
        if (st != RQ_OK) assert_true(e.msg[0] != '\0');
        rq_op4_free(&m);
    }
    /* a string that runs past the matrix */
    char bad[sizeof sparse_txt];
    memcpy(bad, sparse_txt, sizeof bad);
    memcpy(strstr(bad, "      196612"), "      196613", 12);
    path = write_bytes("sb.op4", bad, sizeof bad - 1);
    assert_int_equal(rq_op4_read(path, NULL, 0, 0, &m, &e), RQ_ERR_INPUT);
    assert_int_equal(e.line, 8);
    assert_string_equal(e.msg, "column 2 of matrix 'SPR': rows 5 to 5, the matrix has 4");
}

static const char punch_txt[] =
    "$TITLE   = T                                                                    1\n"
    "$EIGENVECTOR                                                                    2\n"
    "$REAL OUTPUT                                                                    3\n"
    "$SUBCASE ID =           1                                                       4\n"
    "$EIGENVALUE =  3.9478418E+03  MODE =     1                                      5\n"
    "        11       G      1.000000E+00      2.000000E+00      3.000000E+00       6\n"
    "-CONT-                  4.000000E+00      5.000000E+00      6.000000E+00       7\n"
    "        90       S     -7.500000E-01                                           8\n"
    "$TITLE   = T                                                                    9\n"
    "$EIGENVECTOR                                                                   10\n"
    "$REAL OUTPUT                                                                   11\n"
    "$SUBCASE ID =           1                                                      12\n"
    "$EIGENVALUE =  1.5791367E+04  MODE =     2                                     13\n"
    "        11       G     -1.000000E+00      0.000000E+00      0.000000E+00      14\n"
    "-CONT-                  0.000000E+00      0.000000E+00      1.250000E-01      15\n"
    "        90       S      2.000000E+00                                          16\n";

static void test_punch(void **state)
{
    (void)state;
    const char *path = write_bytes("m.pch", punch_txt, sizeof punch_txt - 1);
    rq_pch_modes m;
    rq_read_err e;
    assert_int_equal(rq_pch_read_modes(path, 0, 0, 0, &m, &e), RQ_OK);
    assert_int_equal(m.ndof, 7);
    assert_int_equal(m.nmodes, 2);
    assert_int_equal(m.subcase, 1);
    assert_true(m.lambda[0] == 3.9478418e3 && m.lambda[1] == 1.5791367e4);
    assert_int_equal(m.grid[5], 11);
    assert_int_equal(m.comp[5], 6);
    assert_int_equal(m.grid[6], 90);
    assert_int_equal(m.comp[6], 0);
    assert_true(m.phi[2] == 3 && m.phi[6] == -0.75 && m.phi[7 + 5] == 0.125 && m.phi[7 + 6] == 2);
    rq_pch_free(&m);
    assert_int_equal(rq_pch_read_modes(path, 2, 0, 0, &m, &e), RQ_ERR_INPUT);
    assert_non_null(strstr(e.msg, "no real eigenvectors ($EIGENVECTOR) of subcase 2"));
    /* the second mode lists another point */
    char bad[sizeof punch_txt];
    memcpy(bad, punch_txt, sizeof bad);
    memcpy(strstr(bad, "        90       S      2.0"), "        91", 10);
    path = write_bytes("b.pch", bad, sizeof bad - 1);
    assert_int_equal(rq_pch_read_modes(path, 0, 0, 0, &m, &e), RQ_ERR_INPUT);
    assert_int_equal(e.line, 16);
    assert_string_equal(e.msg, "mode 2 lists point 91 where mode 1 lists 90: every mode must list the same points in the same order");
    /* without $SUBCASE lines: every mode of the file */
    char nosub[sizeof punch_txt];
    size_t nn = 0;
    for (const char *l = punch_txt; *l;) {
        const char *nl = strchr(l, '\n') + 1;
        if (strncmp(l, "$SUBCASE", 8)) memcpy(nosub + nn, l, (size_t)(nl - l)), nn += (size_t)(nl - l);
        l = nl;
    }
    path = write_bytes("n.pch", nosub, nn);
    assert_int_equal(rq_pch_read_modes(path, 0, 0, 0, &m, &e), RQ_OK);
    assert_int_equal(m.nmodes, 2);
    assert_int_equal(m.subcase, 0);
    rq_pch_free(&m);
    for (size_t k = 0; k < sizeof punch_txt - 1; k++) {
        path = write_bytes("t.pch", punch_txt, k);
        rq_status st = rq_pch_read_modes(path, 0, 0, 0, &m, &e);
        assert_true(st == RQ_ERR_INPUT || st == RQ_OK);
        rq_pch_free(&m);
    }
}

static void test_alloc_failures(void **state)
{
    (void)state;
    unsigned char b[512];
    size_t n = bigmat_file(b);
    char p[256], q[256], r[256];
    snprintf(p, sizeof p, "%s", write_bytes("af.op4", b, n));
    snprintf(q, sizeof q, "%s", write_bytes("af.txt", sparse_txt, sizeof sparse_txt - 1));
    snprintf(r, sizeof r, "%s", write_bytes("af.pch", punch_txt, sizeof punch_txt - 1));
    int done = 0;
    for (long k = 1; k < 60 && !done; k++) {
        rq_op4 m1, m2;
        rq_pch_modes m3;
        rq_read_err e;
        rq_alloc_fail_at(k);
        rq_status s1 = rq_op4_read(p, NULL, 0, 0, &m1, &e);
        rq_alloc_fail_at(k);
        rq_status s2 = rq_op4_read(q, NULL, 0, 0, &m2, &e);
        rq_alloc_fail_at(k);
        rq_status s3 = rq_pch_read_modes(r, 0, 0, 0, &m3, &e);
        rq_alloc_fail_at(0);
        assert_true(s1 == RQ_OK || s1 == RQ_ERR_NOMEM);
        assert_true(s2 == RQ_OK || s2 == RQ_ERR_NOMEM);
        assert_true(s3 == RQ_OK || s3 == RQ_ERR_NOMEM);
        done = s1 == RQ_OK && s2 == RQ_OK && s3 == RQ_OK;
        rq_op4_free(&m1);
        rq_op4_free(&m2);
        rq_pch_free(&m3);
    }
    assert_true(done);
}

int main(void)
{
    const struct CMUnitTest tests[] = {
        cmocka_unit_test(test_bigmat_triplets),
        cmocka_unit_test(test_sparse_text),
        cmocka_unit_test(test_punch),
        cmocka_unit_test(test_alloc_failures),
    };
    return cmocka_run_group_tests(tests, setup, teardown);
}
