/*
 * test_threads.c — the library from several threads of one process: two
 * studies evaluated at once (run, overall rating, results files and the
 * report) give the bytes of the same two studies evaluated one after the
 * other.  Under `make SANITIZE=thread` (tests/tsan.sh) this is also the
 * data-race check of the public API.
 */
#include <dirent.h>
#include <pthread.h>
#include <setjmp.h>
#include <stdarg.h>
#include <stddef.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <sys/stat.h>

#include <cmocka.h>

#include "rideq.h"

typedef struct job {
    const char *study;
    char dir[512];
    int overall;
    rq_status st;
    char err[512];
} job;

/* Everything an embedder does with a study: load, run, rate the cabin,
 * write the results and the report into job->dir. */
static void *run_job(void *arg)
{
    job *j = arg;
    rq_session *s = rq_session_new();
    rq_study *st = NULL;
    rq_results *r = NULL;
    rq_overall *ov = NULL;
    j->st = RQ_ERR_NOMEM;
    if (!s) return NULL;
    if ((j->st = rq_study_load(s, j->study, &st)) != RQ_OK) goto done;
    rq_run_options ro;
    rq_run_options_init(&ro);
    if ((j->st = rq_study_run(st, &ro, &r, j->err, sizeof j->err)) != RQ_OK) goto done;
    if (j->overall) {
        rq_overall_options oo;
        rq_overall_options_init(&oo);
        oo.nthreads = 2;
        if ((j->st = rq_overall_run(st, &oo, &ov, j->err, sizeof j->err)) != RQ_OK) goto done;
        rq_results_set_overall(r, ov);
    }
    if ((j->st = rq_results_write(r, j->dir)) != RQ_OK) goto done;
    rq_report_options rp;
    rq_report_options_init(&rp);
    rp.nthreads = 2;
    j->st = rq_report_write(r, &rp, j->dir, j->err, sizeof j->err);
done:
    rq_overall_free(ov);
    rq_results_free(r);
    rq_study_free(st);
    rq_session_free(s);
    return NULL;
}

static char *slurp(const char *path, size_t *n)
{
    FILE *f = fopen(path, "rb");
    if (!f) return NULL;
    size_t cap = 1 << 16, len = 0;
    char *b = malloc(cap);
    size_t k;
    while (b && (k = fread(b + len, 1, cap - len, f)) > 0) {
        len += k;
        if (len == cap) {
            char *nb = realloc(b, cap *= 2);
            if (!nb) {
                free(b);
                b = NULL;
            }
            b = nb;
        }
    }
    fclose(f);
    *n = len;
    return b;
}

/* Every regular file of dir a (and of its plots/) is in b with the same
 * bytes; returns the number of files compared. */
static int same_tree(const char *a, const char *b)
{
    DIR *d = opendir(a);
    assert_non_null(d);
    int count = 0;
    struct dirent *e;
    while ((e = readdir(d)) != NULL) {
        if (e->d_name[0] == '.') continue;
        char pa[1024], pb[1024];
        snprintf(pa, sizeof pa, "%s/%s", a, e->d_name);
        snprintf(pb, sizeof pb, "%s/%s", b, e->d_name);
        struct stat sa;
        assert_int_equal(stat(pa, &sa), 0);
        if (S_ISDIR(sa.st_mode)) {
            count += same_tree(pa, pb);
            continue;
        }
        size_t na = 0, nb = 0;
        char *ba = slurp(pa, &na), *bb = slurp(pb, &nb);
        assert_non_null(ba);
        if (!bb) fail_msg("%s is missing", pb);
        if (na != nb || memcmp(ba, bb, na) != 0) fail_msg("%s and %s differ", pa, pb);
        free(ba);
        free(bb);
        count++;
    }
    closedir(d);
    return count;
}

static void test_two_studies_two_threads(void **state)
{
    (void)state;
    char root[] = "/tmp/rq-threads-XXXXXX";
    assert_non_null(mkdtemp(root));
    const char *studies[2] = {"examples/helicopter/study.yaml", "examples/large-cabin/study.yaml"};
    job seq[2], par[2];
    for (int k = 0; k < 2; k++) {
        memset(&seq[k], 0, sizeof seq[k]);
        seq[k].study = studies[k];
        seq[k].overall = k == 0;
        snprintf(seq[k].dir, sizeof seq[k].dir, "%s/seq%d", root, k);
        par[k] = seq[k];
        snprintf(par[k].dir, sizeof par[k].dir, "%s/par%d", root, k);
    }
    for (int k = 0; k < 2; k++) {
        run_job(&seq[k]);
        if (seq[k].st != RQ_OK) fail_msg("%s: %s: %s", studies[k], rq_status_string(seq[k].st), seq[k].err);
    }
    pthread_t th[2];
    for (int k = 0; k < 2; k++) assert_int_equal(pthread_create(&th[k], NULL, run_job, &par[k]), 0);
    for (int k = 0; k < 2; k++) pthread_join(th[k], NULL);
    for (int k = 0; k < 2; k++) {
        if (par[k].st != RQ_OK) fail_msg("%s: %s: %s", studies[k], rq_status_string(par[k].st), par[k].err);
        int n = same_tree(seq[k].dir, par[k].dir);
        assert_true(n >= 4); /* results.json, seats.csv, report.html and the figures at least */
        assert_int_equal(same_tree(par[k].dir, seq[k].dir), n);
    }
    char cmd[600];
    snprintf(cmd, sizeof cmd, "rm -rf '%s'", root);
    assert_int_equal(system(cmd), 0);
}

int main(void)
{
    /* what the rideq command does at start (rideq.h, rq_blas_set_threads) */
    rq_blas_set_threads(1);
    const struct CMUnitTest tests[] = {
        cmocka_unit_test(test_two_studies_two_threads),
    };
    return cmocka_run_group_tests(tests, NULL, NULL);
}
