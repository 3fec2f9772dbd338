/*
 * test_api.c — the session's public error interface as an embedder sees it
 * (a ctypes binding, a loop of threads each with its own session): the
 * diagnostics read as data and rendered one by one, the session's status
 * and last message, limits named in messages, and the numeric version.
 * Only rideq.h is used, except the allocation-failure hook of mem.h.
 */
#include <stdarg.h>
#include <stddef.h>
#include <setjmp.h>
#include <stdint.h>
#include <cmocka.h>

#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <unistd.h>

#include "rideq.h"
#include "mem.h"

/* A directory of its own for the files each test writes. */
static char dir[64];

static int setup(void **state)
{
    (void)state;
    strcpy(dir, "/tmp/rq-test-api-XXXXXX");
    return mkdtemp(dir) ? 0 : -1;
}

static int teardown(void **state)
{
    (void)state;
    char cmd[128];
    snprintf(cmd, sizeof cmd, "rm -rf '%s'", dir);
    return system(cmd) == 0 ? 0 : -1;
}

/* Write text to DIR/name; returns the path (static buffer per slot). */
static const char *write_file(const char *name, const char *text)
{
    static char paths[4][128];
    static int next;
    char *p = paths[next++ % 4];
    snprintf(p, sizeof paths[0], "%s/%s", dir, name);
    FILE *f = fopen(p, "w");
    assert_non_null(f);
    fputs(text, f);
    assert_int_equal(fclose(f), 0);
    return p;
}

/* What rq_session_print_diagnostics prints, as a malloc'ed string. */
static char *printed(const rq_session *s)
{
    FILE *f = tmpfile();
    assert_non_null(f);
    rq_session_print_diagnostics(s, f, 0);
    long n = ftell(f);
    assert_true(n >= 0);
    rewind(f);
    char *text = calloc((size_t)n + 1, 1);
    assert_non_null(text);
    assert_int_equal(fread(text, 1, (size_t)n, f), (size_t)n);
    fclose(f);
    return text;
}

/* Every diagnostic rendered, concatenated (the trailer of dropped errors
 * and out-of-memory is print_diagnostics' own). */
static char *rendered(const rq_session *s, int color)
{
    size_t cap = 1, len = 0;
    char *all = calloc(1, 1);
    assert_non_null(all);
    for (size_t i = 0; i < rq_session_diagnostic_count(s); i++) {
        size_t n = rq_session_diagnostic_render(s, i, NULL, 0, color);
        assert_true(n > 0);
        all = realloc(all, cap += n);
        assert_non_null(all);
        assert_int_equal(rq_session_diagnostic_render(s, i, all + len, n + 1, color), n);
        len += n;
    }
    return all;
}

static const char unknown_key[] = "rideq: 1\nkind: network\nname: typo\nports: [seat]\nnodse:\n"
                                  "  body: {mass: 60}\nelements:\n  - {spring: [seat, body], k: 1000}\n";

static void test_bad_file(void **state)
{
    (void)state;
    const char *path = write_file("bad.yaml", unknown_key);
    rq_session *s = rq_session_new();
    assert_non_null(s);
    assert_int_equal(rq_session_status(s), RQ_OK);
    assert_string_equal(rq_session_errmsg(s), "ok");
    assert_int_equal(rq_check_file(s, path), RQ_ERR_INPUT);

    assert_true(rq_session_diagnostic_count(s) >= 1);
    rq_diagnostic d;
    assert_int_equal(rq_session_diagnostic(s, 0, &d), 0);
    assert_int_equal(d.severity, RQ_SEV_ERROR);
    assert_string_equal(d.file, path);
    assert_int_equal(d.line, 5);
    assert_int_equal(d.column, 1);
    assert_int_equal(d.end_line, 5);
    assert_int_equal(d.end_column, 6); /* "nodse", end exclusive */
    assert_string_equal(d.code, "unknown-key");
    assert_string_equal(d.message, "unknown key 'nodse'");
    assert_null(d.setting);
    assert_int_equal(d.nnotes, 1);
    rq_diagnostic_note n;
    assert_int_equal(rq_session_diagnostic_note(s, 0, 0, &n), 0);
    assert_string_equal(n.message, "did you mean 'nodes'?");
    assert_null(n.file);
    assert_int_equal(n.line, 0);
    assert_int_equal(rq_session_diagnostic_note(s, 0, 1, &n), -1);
    assert_int_equal(rq_session_diagnostic(s, rq_session_diagnostic_count(s), &d), -1);

    /* the text of one diagnostic, as the CLI prints it */
    char want[512];
    snprintf(want, sizeof want,
             "%s:5:1: error: unknown key 'nodse'\n"
             "    5 | nodse:\n"
             "      | ^~~~~\n"
             "note: did you mean 'nodes'?\n",
             path);
    char buf[512];
    size_t len = rq_session_diagnostic_render(s, 0, buf, sizeof buf, 0);
    assert_string_equal(buf, want);
    assert_int_equal(len, strlen(want));
    /* snprintf semantics: truncated to size - 1, the whole length returned */
    char small[8];
    assert_int_equal(rq_session_diagnostic_render(s, 0, small, sizeof small, 0), len);
    assert_int_equal(strlen(small), sizeof small - 1);
    assert_memory_equal(small, want, sizeof small - 1);
    assert_int_equal(rq_session_diagnostic_render(s, 99, buf, sizeof buf, 0), 0);
    assert_string_equal(buf, "");

    /* the whole rendering is what print_diagnostics prints, colour too */
    char *p = printed(s), *r = rendered(s, 0);
    assert_string_equal(p, r);
    free(p);
    free(r);
    r = rendered(s, 1);
    assert_non_null(strstr(r, "\033[1;31merror:"));
    free(r);

    assert_int_equal(rq_session_status(s), RQ_ERR_INPUT);
    assert_string_equal(rq_session_errmsg(s), d.message);

    /* clearing forgets the failure, not the counts */
    rq_session_clear_diagnostics(s);
    assert_int_equal(rq_session_diagnostic_count(s), 0);
    assert_int_equal(rq_session_status(s), RQ_OK);
    assert_string_equal(rq_session_errmsg(s), "ok");
    assert_true(rq_session_error_count(s) >= 1);
    rq_session_free(s);
}

/* A YAML syntax error, and a context note with a position. */
static void test_syntax_and_context(void **state)
{
    (void)state;
    const char *path = write_file("syntax.yaml", "rideq: 1\nkind: network\nname: [a\n");
    rq_session *s = rq_session_new();
    assert_int_equal(rq_check_file(s, path), RQ_ERR_INPUT);
    rq_diagnostic d;
    assert_int_equal(rq_session_diagnostic(s, 0, &d), 0);
    assert_string_equal(d.file, path);
    assert_true(d.line >= 3);
    assert_true(d.column >= 1);
    assert_true(strlen(d.code) > 0);
    assert_int_equal(rq_session_status(s), RQ_ERR_INPUT);
    assert_string_equal(rq_session_errmsg(s), d.message);
    rq_session_free(s);

    path = write_file("dup.yaml", "rideq: 1\nkind: network\nname: a\nname: b\n");
    s = rq_session_new();
    assert_int_equal(rq_check_file(s, path), RQ_ERR_INPUT);
    assert_int_equal(rq_session_diagnostic(s, 0, &d), 0);
    assert_string_equal(d.code, "duplicate-key");
    assert_string_equal(d.message, "duplicate key 'name'");
    assert_int_equal(d.line, 4);
    assert_int_equal(d.nnotes, 1);
    rq_diagnostic_note n;
    assert_int_equal(rq_session_diagnostic_note(s, 0, 0, &n), 0);
    assert_string_equal(n.message, "first defined here");
    assert_string_equal(n.file, path);
    assert_int_equal(n.line, 3);
    assert_int_equal(n.column, 1);
    char *p = printed(s), *r = rendered(s, 0);
    assert_string_equal(p, r);
    free(p);
    free(r);
    rq_session_free(s);
}

static void test_good_file(void **state)
{
    (void)state;
    const char *path = write_file("good.yaml", "rideq: 1\nkind: network\nname: ok\nports: [seat]\nnodes:\n"
                                               "  body: {mass: 60}\nelements:\n  - {spring: [seat, body], k: 1000}\n");
    rq_session *s = rq_session_new();
    assert_int_equal(rq_check_file(s, path), RQ_OK);
    assert_int_equal(rq_session_diagnostic_count(s), 0);
    assert_int_equal(rq_session_diagnostics_dropped(s), 0);
    assert_int_equal(rq_session_status(s), RQ_OK);
    assert_string_equal(rq_session_errmsg(s), "ok");
    rq_network *net = NULL;
    assert_int_equal(rq_network_compile_file(s, path, &net), RQ_OK);
    assert_non_null(net);
    assert_int_equal(rq_session_status(s), RQ_OK);
    rq_network_free(net);
    rq_session_free(s);
}

/* A call that fails with a message of its own, not a diagnostic. */
static void test_call_failure(void **state)
{
    (void)state;
    rq_session *s = rq_session_new();
    assert_int_equal(rq_session_set_limit(s, RQ_LIMIT_DOFS, 0), RQ_ERR_INPUT);
    assert_int_equal(rq_session_status(s), RQ_ERR_INPUT);
    assert_string_equal(rq_session_errmsg(s), "the limit 'dofs' must be positive, got 0");
    assert_int_equal(rq_session_diagnostic_count(s), 0);
    /* success leaves the status alone; clearing resets it */
    assert_int_equal(rq_session_set_limit(s, RQ_LIMIT_DOFS, 10), RQ_OK);
    assert_int_equal(rq_session_status(s), RQ_ERR_INPUT);
    rq_session_clear_diagnostics(s);
    assert_int_equal(rq_session_status(s), RQ_OK);

    /* rq_plant_export: the export's own message is the session's */
    const char *plant = write_file("plant.yaml", "rideq: 1\nkind: plant\nname: lag\nsource:\n  statespace:\n"
                                                 "    A: [[-1]]\n    B: [[1]]\n    C: [[1]]\n    D: [[0]]\n"
                                                 "inputs: [f.z]\noutputs:\n  - {name: a.z, quantity: acceleration}\n");
    char err[256] = "";
    assert_int_equal(rq_plant_export(s, plant, "out.txt", NULL, 0, err, sizeof err), RQ_ERR_INPUT);
    assert_string_equal(err, "the output must end in .mat or .mtx, got 'out.txt'");
    assert_int_equal(rq_session_status(s), RQ_ERR_INPUT);
    assert_string_equal(rq_session_errmsg(s), err);
    /* a later failure reported as diagnostics is the newer news */
    const char *bad = write_file("bad2.yaml", unknown_key);
    assert_int_equal(rq_check_file(s, bad), RQ_ERR_INPUT);
    assert_string_equal(rq_session_errmsg(s), "unknown key 'nodse'");
    rq_session_free(s);

    /* rq_session_report: an error with no position */
    s = rq_session_new();
    rq_session_report(s, "no such %s", "thing");
    rq_diagnostic d;
    assert_int_equal(rq_session_diagnostic(s, 0, &d), 0);
    assert_null(d.file);
    assert_int_equal(d.line, 0);
    assert_int_equal(d.column, 0);
    assert_int_equal(rq_session_status(s), RQ_ERR_INPUT);
    assert_string_equal(rq_session_errmsg(s), "no such thing");
    rq_session_free(s);
}

/* Limits are named in messages and in rq_diagnostic.setting, never as a
 * command-line flag; the max-errors cap likewise. */
static void test_limits_named(void **state)
{
    (void)state;
    assert_string_equal(rq_limit_name(RQ_LIMIT_DOFS), "dofs");
    assert_string_equal(rq_limit_name(RQ_LIMIT_CSV_COLS), "csv-cols");
    assert_null(rq_limit_name(RQ_LIMIT_COUNT));
    for (int k = 0; k < RQ_LIMIT_COUNT; k++) assert_non_null(rq_limit_name((rq_limit)k));

    const char *path = write_file("chain.yaml", "rideq: 1\nkind: network\nname: chain\nports: [base]\nnodes:\n"
                                                "  base: {}\n  m1: {mass: 1}\n  m2: {mass: 2}\nelements:\n"
                                                "  - {spring: [base, m1], k: 1}\n  - {spring: [m1, m2], k: 1}\n");
    rq_session *s = rq_session_new();
    assert_int_equal(rq_session_set_limit(s, RQ_LIMIT_DOFS, 2), RQ_OK);
    assert_int_equal(rq_check_file(s, path), RQ_ERR_INPUT);
    rq_diagnostic d;
    assert_int_equal(rq_session_diagnostic(s, 0, &d), 0);
    assert_string_equal(d.code, "too-many-dofs");
    assert_string_equal(d.setting, "dofs");
    assert_non_null(strstr(d.message, "the limit 'dofs'"));
    assert_null(strstr(d.message, "--"));
    rq_session_free(s);

    /* errors past the cap: counted, dropped, and said so without a flag */
    path = write_file("many.yaml", "rideq: 1\nkind: network\nname: m\nports: [a]\nnodes:\n  a: {}\n"
                                   "elements:\n  - {spring: [a, x1], k: 1}\n  - {spring: [a, x2], k: 1}\n"
                                   "  - {spring: [a, x3], k: 1}\n  - {spring: [a, x4], k: 1}\n");
    s = rq_session_new();
    rq_session_set_max_errors(s, 1);
    assert_int_equal(rq_check_file(s, path), RQ_ERR_INPUT);
    assert_int_equal(rq_session_diagnostic_count(s), 1);
    assert_true(rq_session_diagnostics_dropped(s) >= 1);
    assert_int_equal(rq_session_error_count(s), 1 + rq_session_diagnostics_dropped(s));
    char *p = printed(s);
    assert_non_null(strstr(p, "not shown (max-errors 1)\n"));
    assert_null(strstr(p, "--"));
    free(p);
    rq_session_free(s);
}

static void test_version(void **state)
{
    (void)state;
    assert_int_equal(rq_version_number(), RIDEQ_VERSION_NUMBER);
    assert_string_equal(rq_version(), RIDEQ_VERSION);
    char v[32];
    snprintf(v, sizeof v, "%d.%d.%d", RIDEQ_VERSION_MAJOR, RIDEQ_VERSION_MINOR, RIDEQ_VERSION_PATCH);
    assert_string_equal(v, RIDEQ_VERSION);
}

/* Fail the n-th allocation for every n along check + reading + rendering:
 * each run either fails with RQ_ERR_NOMEM as the session's status (and
 * "out of memory" as its message) or reads the diagnostic whole. */
static void test_alloc_failure(void **state)
{
    (void)state;
    const char *path = write_file("bad3.yaml", unknown_key);
    rq_session *ref = rq_session_new();
    assert_int_equal(rq_check_file(ref, path), RQ_ERR_INPUT);
    char want[512];
    assert_true(rq_session_diagnostic_render(ref, 0, want, sizeof want, 0) < sizeof want);
    rq_session_free(ref);
    int succeeded = 0, failed = 0;
    for (long n = 1; n < 20000 && !succeeded; n++) {
        rq_alloc_fail_at(n);
        rq_session *s = rq_session_new();
        if (!s) continue;
        rq_status st = rq_check_file(s, path);
        if (rq_session_status(s) == RQ_ERR_NOMEM) {
            assert_string_equal(rq_session_errmsg(s), "out of memory");
            failed++;
        } else {
            assert_int_equal(st, RQ_ERR_INPUT);
            rq_diagnostic d;
            assert_int_equal(rq_session_diagnostic(s, 0, &d), 0);
            assert_string_equal(d.message, "unknown key 'nodse'");
            char buf[512];
            size_t len = rq_session_diagnostic_render(s, 0, buf, sizeof buf, 0);
            assert_true(len > 0 && len < sizeof buf);
            assert_string_equal(buf, want); /* the line is found, cache or not */
            assert_int_equal(rq_session_status(s), RQ_ERR_INPUT);
            succeeded = 1;
        }
        rq_session_free(s);
    }
    rq_alloc_fail_at(0);
    assert_true(succeeded);
    assert_true(failed > 0);
}

int main(void)
{
    const struct CMUnitTest tests[] = {
        cmocka_unit_test(test_bad_file),
        cmocka_unit_test(test_syntax_and_context),
        cmocka_unit_test(test_good_file),
        cmocka_unit_test(test_call_failure),
        cmocka_unit_test(test_limits_named),
        cmocka_unit_test(test_version),
        cmocka_unit_test(test_alloc_failure),
    };
    return cmocka_run_group_tests_name("api", tests, setup, teardown);
}
