/*
 * test_sweep_report.c — batch/sweep_report.c on synthetic batches (no
 * model is evaluated): a 2-D grid with a failed and a missing point, a 1-D
 * list, a Latin hypercube, a population and a tuning history each write
 * report.html and their figures, the same bytes twice; a column without any
 * value draws no figure; and every allocation failing in turn gives
 * RQ_ERR_NOMEM with a message, never a crash, a leak (the suite runs under
 * AddressSanitizer) or a half-written file.  The plotted values against
 * sweep.csv are checked end to end by tests/cli/sweep_report.sh.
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
#include "sweep.h"

enum { NCONF = 2, NSEAT = 3, MAXPTS = 64 };

typedef struct fixture {
    rq_batch b;
    char *conf[NCONF], *seat[NSEAT];
    unsigned char crew[NSEAT];
    rq_bparam param[4], var[2];
    char *param_path[4];
    double values[MAXPTS * 4];
    rq_metric col[3];
    rq_pt_record rec[MAXPTS];
    char have[MAXPTS];
    double lo[2], hi[2], hx[2 * 20], hf[20], x[2];
    char dir[64];
} fixture;

static void fx_free(fixture *fx)
{
    for (size_t i = 0; i < MAXPTS; i++) rq_pt_record_clear(&fx->rec[i]);
    for (size_t k = 0; k < fx->b.ncols; k++) rq_free(fx->col[k].name);
    rq_free(fx->b.objective.name);
    fx->b.ncols = 0;
    fx->b.objective.name = NULL;
}

/* A batch of n points over np parameters; column texts cols[]. */
static void fx_init(fixture *fx, rq_batch_kind kind, size_t np, size_t n, size_t ncols, const char *const *cols)
{
    static char *const conf[NCONF] = {"baseline", "msa"};
    static char *const seat[NSEAT] = {"CKPT1", "CBN1L", "CBN1R"};
    static char *const paths[4] = {"study.m_msa", "study.f_target", "occupant.m1", "loads.rpm"};
    fx_free(fx);
    rq_batch *b = &fx->b;
    memset(b, 0, sizeof *b);
    b->study_name = "synthetic";
    b->nconf = NCONF;
    b->nseats = NSEAT;
    b->conf_name = (char **)conf;
    b->seat_name = (char **)seat;
    fx->crew[0] = 1;
    b->crew = fx->crew;
    b->kind = kind;
    b->has_sweep = 1;
    b->nparams = np;
    for (size_t k = 0; k < np; k++) fx->param[k].path = paths[k];
    b->param = fx->param;
    b->npoints = n;
    b->values = fx->values;
    b->ndims = 1;
    b->shape[0] = n;
    for (size_t i = 0; i < n; i++)
        for (size_t k = 0; k < np; k++) fx->values[i * np + k] = 5.0 * (double)(k + 1) + 0.37 * (double)((i * (k + 3)) % 11);
    b->col = fx->col;
    char err[256];
    for (size_t k = 0; k < ncols; k++) {
        assert_int_equal(rq_metric_parse(b, cols[k], &fx->col[k], err, sizeof err), 0);
        b->ncols++;
    }
    b->npct = 3;
    b->pct[0] = 5, b->pct[1] = 50, b->pct[2] = 95;
    for (size_t i = 0; i < n; i++) {
        rq_pt_record *r = &fx->rec[i];
        memset(r, 0, sizeof *r);
        r->ok = 1;
        r->nconf = NCONF;
        r->nseats = NSEAT;
        r->conf = rq_calloc(NCONF, sizeof *r->conf);
        assert_non_null(r->conf);
        for (size_t c = 0; c < NCONF; c++) {
            rq_pt_conf *pc = &r->conf[c];
            pc->seat = rq_calloc(NSEAT * RQ_PT_NSEAT, sizeof *pc->seat);
            assert_non_null(pc->seat);
            double t = sin(0.7 * (double)i + (double)c);
            pc->pi = 0.04 + 0.01 * t + 0.002 * (double)c;
            pc->rcond = 1e-3;
            for (size_t s = 0; s < NSEAT; s++) {
                double *v = pc->seat + s * RQ_PT_NSEAT;
                v[RQ_PT_OCC] = s == 0 ? 2 : 1;
                v[RQ_PT_AV] = 0.1 + 0.05 * t + 0.01 * (double)s;
                v[RQ_PT_VDV] = 2 * v[RQ_PT_AV];
                v[RQ_PT_VDVREL] = 1 + 0.1 * t;
            }
        }
        fx->have[i] = 1;
    }
}

static int setup(void **state)
{
    fixture *fx = calloc(1, sizeof *fx);
    if (!fx) return -1;
    snprintf(fx->dir, sizeof fx->dir, "/tmp/rq-test-sweep-report-%ld", (long)getpid());
    *state = fx;
    return 0;
}

static int teardown(void **state)
{
    fixture *fx = *state;
    fx_free(fx);
    char cmd[128];
    snprintf(cmd, sizeof cmd, "rm -rf '%s'", fx->dir);
    int rc = system(cmd);
    free(fx);
    return rc == 0 ? 0 : -1;
}

static char *slurp(const char *dir, const char *name)
{
    char p[256];
    snprintf(p, sizeof p, "%s/%s", dir, name);
    FILE *f = fopen(p, "rb");
    if (!f) return NULL;
    fseek(f, 0, SEEK_END);
    long n = ftell(f);
    fseek(f, 0, SEEK_SET);
    char *s = malloc((size_t)n + 1);
    if (s && fread(s, 1, (size_t)n, f) != (size_t)n) {
        free(s);
        s = NULL;
    }
    if (s) s[n] = '\0';
    fclose(f);
    return s;
}

/* The file exists and is a complete document (the writer closes every
 * element: a half-written file would not end so). */
static void assert_doc(const char *dir, const char *name, const char *must)
{
    char *s = slurp(dir, name);
    if (!s) fail_msg("%s/%s is missing", dir, name);
    size_t n = strlen(s);
    int html = !strcmp(name, "report.html");
    const char *end = html ? "</html>\n" : "</svg>\n";
    assert_true(n > strlen(end) && !strcmp(s + n - strlen(end), end));
    assert_true(html ? !strncmp(s, "<!DOCTYPE html>", 15) : !strncmp(s, "<?xml", 5));
    if (must && !strstr(s, must)) fail_msg("%s: no '%s'", name, must);
    free(s);
}

static void run_twice_same(fixture *fx)
{
    char err[256];
    assert_int_equal(rq_sweep_report_write(&fx->b, fx->rec, fx->have, fx->dir, err, sizeof err), RQ_OK);
    char *a = slurp(fx->dir, "report.html");
    assert_non_null(a);
    assert_int_equal(rq_sweep_report_write(&fx->b, fx->rec, fx->have, fx->dir, err, sizeof err), RQ_OK);
    char *b = slurp(fx->dir, "report.html");
    assert_non_null(b);
    assert_string_equal(a, b);
    free(a);
    free(b);
}

static void test_grid(void **state)
{
    fixture *fx = *state;
    static const char *const cols[] = {"msa:a_v.max", "msa:pi", "baseline:overall.pi_max"};
    fx_init(fx, RQ_SWEEP_GRID, 2, 12, 0, NULL);
    fx->b.overall = 1; /* the overall column parses only with the overall rating */
    char err[256];
    for (size_t k = 0; k < 3; k++) {
        assert_int_equal(rq_metric_parse(&fx->b, cols[k], &fx->col[k], err, sizeof err), 0);
        fx->b.ncols++;
    }
    fx->b.ndims = 2;
    fx->b.shape[0] = 3;
    fx->b.shape[1] = 4;
    for (size_t i = 0; i < 12; i++) { /* a real grid: the first axis slowest */
        fx->values[2 * i] = 5.0 * (double)(1 + i / 4);
        fx->values[2 * i + 1] = 24.0 + 0.5 * (double)(i % 4);
    }
    rq_pt_record_clear(&fx->rec[5]);
    fx->rec[5].message = rq_strdup("mass must be positive, got -5");
    fx->have[7] = 0;
    run_twice_same(fx);
    assert_doc(fx->dir, "report.html", "Failed points");
    assert_doc(fx->dir, "plots/heat-msa_a_v.max.svg", "data-status=\"error\"");
    assert_doc(fx->dir, "plots/heat-msa_pi.svg", "data-status=\"missing\"");
    assert_doc(fx->dir, "plots/rows-msa_pi.svg", "class=\"minimum\"");
    /* no point has the overall rating: no figure for that column */
    char *s = slurp(fx->dir, "report.html");
    assert_non_null(s);
    assert_null(strstr(s, "heat-baseline_overall"));
    assert_non_null(strstr(s, "Partial: 11 of 12 points"));
    free(s);
}

static void test_line_and_scatter(void **state)
{
    fixture *fx = *state;
    static const char *const cols[] = {"baseline:a_v.max", "msa:a_v.max", "msa:pi"};
    fx_init(fx, RQ_SWEEP_LIST, 1, 7, 3, cols);
    run_twice_same(fx);
    assert_doc(fx->dir, "plots/sweep-a_v.max.svg", "data-series=\"msa\"");
    assert_doc(fx->dir, "plots/sweep-pi.svg", NULL);
    fx_init(fx, RQ_SWEEP_LHS, 3, 9, 2, cols);
    run_twice_same(fx);
    assert_doc(fx->dir, "plots/scatter-msa_a_v.max.svg", "class=\"colour-bar\"");
}

static void test_population(void **state)
{
    fixture *fx = *state;
    static const char *const cols[] = {"baseline:pi", "msa:pi"};
    fx_init(fx, RQ_SWEEP_POPULATION, 4, 20, 2, cols);
    run_twice_same(fx);
    assert_doc(fx->dir, "plots/population-av.svg", "data-pct=\"95\"");
    assert_doc(fx->dir, "plots/population-pi.svg", "class=\"bin\"");
}

static void test_history(void **state)
{
    fixture *fx = *state;
    static const char *const cols[] = {"msa:a_v.max"};
    fx_init(fx, RQ_SWEEP_GRID, 2, 1, 1, cols);
    rq_batch *b = &fx->b;
    b->has_sweep = 0;
    b->has_optimize = 1;
    b->nvar = 2;
    fx->var[0].path = "study.f_target";
    fx->var[1].path = "study.m_msa";
    b->var = fx->var;
    fx->lo[0] = 23.5, fx->hi[0] = 26, fx->lo[1] = 5, fx->hi[1] = 20;
    b->lo = fx->lo;
    b->hi = fx->hi;
    char err[256];
    assert_int_equal(rq_metric_parse(b, "msa:a_v.max", &b->objective, err, sizeof err), 0);
    for (size_t i = 0; i < 20; i++) {
        fx->hx[2 * i] = 24 + 0.1 * (double)(i % 7);
        fx->hx[2 * i + 1] = 5 + 0.5 * (double)i;
        fx->hf[i] = i == 3 ? NAN : 0.2 / (1 + (double)i) + 0.01 * (double)(i % 3);
    }
    fx->x[0] = fx->hx[38], fx->x[1] = fx->hx[39];
    assert_int_equal(rq_optimize_report_write(b, 20, fx->hx, fx->hf, fx->x, fx->hf[19], "max_evaluations reached", 20,
                                              fx->dir, err, sizeof err),
                     RQ_OK);
    assert_doc(fx->dir, "plots/history.svg", "class=\"optimum\"");
    assert_doc(fx->dir, "plots/variables.svg", NULL);
    assert_doc(fx->dir, "report.html", "max_evaluations reached");
}

/* Every allocation failing in turn (about 150 points spread over a run). */
static void alloc_failures(fixture *fx, int history)
{
    char err[256];
    rq_alloc_fail_at(0);
    rq_status rc = history ? rq_optimize_report_write(&fx->b, 20, fx->hx, fx->hf, fx->x, 0.1, "stop", 20, fx->dir, err,
                                                      sizeof err)
                           : rq_sweep_report_write(&fx->b, fx->rec, fx->have, fx->dir, err, sizeof err);
    assert_int_equal(rc, RQ_OK);
    long total = rq_alloc_count();
    assert_true(total > 5);
    long step = total > 300 ? total / 150 : 1, tried = 0;
    for (long n = 1; n <= total; n += step) {
        rq_alloc_fail_at(n);
        err[0] = '\0';
        rc = history ? rq_optimize_report_write(&fx->b, 20, fx->hx, fx->hf, fx->x, 0.1, "stop", 20, fx->dir, err,
                                                sizeof err)
                     : rq_sweep_report_write(&fx->b, fx->rec, fx->have, fx->dir, err, sizeof err);
        rq_alloc_fail_at(0);
        tried++;
        if (rc == RQ_OK) continue;
        if (rc != RQ_ERR_NOMEM) print_message("allocation %ld: status %d: %s\n", n, (int)rc, err);
        assert_int_equal(rc, RQ_ERR_NOMEM);
        assert_true(err[0] != '\0');
        assert_doc(fx->dir, "report.html", NULL); /* the previous, complete one */
    }
    print_message("%s report: %ld allocations, %ld failure points tried\n", history ? "tuning" : "sweep", total, tried);
}

static void test_alloc_failures(void **state)
{
    fixture *fx = *state;
    static const char *const cols[] = {"msa:a_v.max", "msa:pi"};
    fx_init(fx, RQ_SWEEP_GRID, 2, 12, 2, cols);
    fx->b.ndims = 2;
    fx->b.shape[0] = 3;
    fx->b.shape[1] = 4;
    alloc_failures(fx, 0);
    fx_init(fx, RQ_SWEEP_POPULATION, 2, 10, 2, cols);
    alloc_failures(fx, 0);
    test_history(state);
    alloc_failures(fx, 1);
}

int main(void)
{
    const struct CMUnitTest tests[] = {
        cmocka_unit_test(test_grid),       cmocka_unit_test(test_line_and_scatter), cmocka_unit_test(test_population),
        cmocka_unit_test(test_history),    cmocka_unit_test(test_alloc_failures),
    };
    return cmocka_run_group_tests_name("sweep_report", tests, setup, teardown);
}
