/*
 * test_suggest.c — the "did you mean" rule of rideq.h (rq_suggest,
 * rq_suggest_file): the edit distance counts an adjacent transposition as
 * one edit (Damerau's optimal string alignment, checked against the
 * distances written out by hand), the cap grows with the word, and a
 * missing file is matched against the entries of its own directory only.
 */
#include <stdarg.h>
#include <stddef.h>
#include <setjmp.h>
#include <stdint.h>
#include <cmocka.h>

#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <sys/stat.h>
#include <unistd.h>

#include "rideq.h"

static void test_transpositions(void **state)
{
    (void)state;
    const char *cmds[] = {"check", "info", "compile", "frf", "export", "run", "iso", "sweep", "optimize", "merge", "batch"};
    size_t n = sizeof cmds / sizeof cmds[0];
    assert_string_equal(rq_suggest("rnu", cmds, n), "run");     /* u<->n: one edit */
    assert_string_equal(rq_suggest("inof", cmds, n), "info");   /* o<->f */
    assert_string_equal(rq_suggest("compiel", cmds, n), "compile");
    assert_string_equal(rq_suggest("swep", cmds, n), "sweep");  /* a deletion */
    assert_null(rq_suggest("nur", cmds, n));                    /* "run" reversed: two edits, cap 1 */
    assert_null(rq_suggest("run", cmds, n));                    /* the word itself is no suggestion */
    const char *opts[] = {"json", "jobs", "help"};
    assert_string_equal(rq_suggest("jsno", opts, 3), "json");
    assert_string_equal(rq_suggest("jbos", opts, 3), "jobs");
    assert_null(rq_suggest(NULL, opts, 3));
    const char *with_null[] = {NULL, "floor"};
    assert_string_equal(rq_suggest("flor", with_null, 2), "floor");
}

static void test_suggest_file(void **state)
{
    (void)state;
    char dir[] = "/tmp/rq-suggest-XXXXXX";
    assert_non_null(mkdtemp(dir));
    char path[256], buf[256];
    const char *names[] = {"plant.yaml", "study.yaml", "seats.yaml"};
    for (int k = 0; k < 3; k++) {
        snprintf(path, sizeof path, "%s/%s", dir, names[k]);
        FILE *f = fopen(path, "w");
        assert_non_null(f);
        fclose(f);
    }
    snprintf(path, sizeof path, "%s/plnat.yaml", dir);
    assert_ptr_equal(rq_suggest_file(path, buf, sizeof buf), buf);
    snprintf(path, sizeof path, "%s/plant.yaml", dir);
    assert_string_equal(buf, path);
    snprintf(path, sizeof path, "%s/stduy.yaml", dir);
    assert_non_null(rq_suggest_file(path, buf, sizeof buf));
    assert_non_null(strstr(buf, "/study.yaml"));
    snprintf(path, sizeof path, "%s/plant.yml", dir); /* another extension: the whole names */
    assert_non_null(rq_suggest_file(path, buf, sizeof buf));
    assert_non_null(strstr(buf, "/plant.yaml"));
    /* "seats" is three edits from "loads", too far for five letters, though
     * the whole names ("loads.yaml", "seats.yaml") are within the cap of ten */
    snprintf(path, sizeof path, "%s/loads.yaml", dir);
    assert_null(rq_suggest_file(path, buf, sizeof buf));
    assert_string_equal(buf, "");
    snprintf(path, sizeof path, "%s/plnat.yaml", dir); /* a buffer too small */
    assert_null(rq_suggest_file(path, buf, 8));
    snprintf(path, sizeof path, "%s-none/plnat.yaml", dir); /* no such directory */
    assert_null(rq_suggest_file(path, buf, sizeof buf));
    assert_null(rq_suggest_file(NULL, buf, sizeof buf));
    assert_null(rq_suggest_file("", buf, sizeof buf));
    for (int k = 0; k < 3; k++) {
        snprintf(path, sizeof path, "%s/%s", dir, names[k]);
        unlink(path);
    }
    rmdir(dir);
}

int main(void)
{
    const struct CMUnitTest tests[] = {
        cmocka_unit_test(test_transpositions),
        cmocka_unit_test(test_suggest_file),
    };
    return cmocka_run_group_tests(tests, NULL, NULL);
}
