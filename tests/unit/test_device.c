/*
 * test_device.c — active devices (issue 23): a transfer matrix's
 * realisation against its polynomials evaluated directly at j omega; zeros,
 * poles and gain against the same polynomials; the measured table's
 * interpolation (exact at rows and for a linear K(f), refused outside); an
 * allocation-failure sweep over loading and running a study with every
 * kind of active device (each run fails with RQ_ERR_NOMEM or gives the
 * reference forces and ratings bit for bit).
 */
#include <stdarg.h>
#include <stddef.h>
#include <setjmp.h>
#include <stdint.h>
#include <cmocka.h>

#include <complex.h>
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <unistd.h>

#include "device.h"
#include "mem.h"
#include "results.h"
#include "stability.h"
#include "study.h"

static char dir[64];

static const char *write_file(const char *name, const char *text)
{
    static char paths[8][128];
    static int next;
    char *p = paths[next++ % 8];
    snprintf(p, sizeof paths[0], "%s/%s", dir, name);
    FILE *f = fopen(p, "w");
    assert_non_null(f);
    fputs(text, f);
    assert_int_equal(fclose(f), 0);
    return p;
}

static const char plant[] =
    "rideq: 1\nkind: plant\nname: three-dof\nsource:\n  network: net3.yaml\n";
static const char net3[] =
    "rideq: 1\nkind: network\nname: net3\n"
    "nodes:\n  x1: {mass: 20.0}\n  x2: {mass: 12.0}\n  S1: {mass: 30.0}\n"
    "elements:\n  - {spring: [ground, x1], k: 6.0e4}\n  - {spring: [x1, x2], k: 3.0e4}\n"
    "  - {spring: [ground, x2], k: 2.0e4}\n  - {damper: [x1, x2], c: 10.0}\n  - {damper: [ground, x1], c: 30.0}\n"
    "  - {spring: [ground, S1], k: 2.0e5}\n  - {damper: [ground, S1], c: 800.0}\n";
static const char loads[] =
    "rideq: 1\nkind: loads\nharmonics:\n  - {frequency: 3.0, forces: {x1.z: 100}}\n"
    "  - {frequency: 7.0, forces: {x1.z: 50, x2.z: -30}}\n";
static char seats[512];
static const char study[] =
    "rideq: 1\nkind: study\nplant: plant3.yaml\nloads: loads3.yaml\nseatmap: seats3.yaml\n"
    "configurations:\n  baseline: {}\n"
    "  tf:\n    devices:\n      - name: tf\n        sensors: [{channel: x2.z, quantity: velocity}, x1.z]\n"
    "        actuators: [x1.z, x2.z]\n"
    "        transfer:\n          num: [[[150], [2, 3, 4]], [[0.5, 0], [0]]]\n"
    "          den: [[[1, 40], [1, 5, 900]], [[1, 60], [1]]]\n"
    "  zpk:\n    devices:\n      - name: zpk\n        sensors: [{channel: x2.z, quantity: velocity}, x1.z]\n"
    "        actuators: [x1.z, x2.z]\n"
    "        zpk:\n          - [{gain: 150, poles: [-40]}, {gain: 2, zeros: [[-0.75, \"sqrt(1.4375)\"], [-0.75, \"-sqrt(1.4375)\"]],"
    " poles: [[-2.5, \"sqrt(893.75)\"], [-2.5, \"-sqrt(893.75)\"]]}]\n"
    "          - [{gain: 0.5, zeros: [0], poles: [-60]}, {gain: 0}]\n"
    "  table:\n    devices:\n      - name: kc\n        sensors: [x1.z, x2.z]\n        actuators: [x1.z, x2.z]\n"
    "        frf: {table: [[2, 1e4, 100, -1e4, -100, -1e4, -100, 1e4, 100],"
    " [8, 1e4, 400, -1e4, -400, -1e4, -400, 1e4, 400]]}\n"
    "  hoc:\n    devices:\n      - name: avc\n        sensors: [{channel: x1.z, quantity: acceleration}, x2.z]\n"
    "        actuators: [x2.z]\n        hoc: {weights: [1, 4e4], effort: 1e-6}\n"
    "      - name: tf2\n        sensors: [{channel: x2.z, quantity: velocity}]\n        actuators: [x1.z]\n"
    "        transfer: {num: [[[150]]], den: [[[1, 40]]]}\n"
    "baseline: baseline\n";

static int setup(void **state)
{
    (void)state;
    strcpy(dir, "/tmp/rq-test-device-XXXXXX");
    if (!mkdtemp(dir)) return -1;
    char cwd[256];
    if (!getcwd(cwd, sizeof cwd)) return -1;
    snprintf(seats, sizeof seats,
             "rideq: 1\nkind: seatmap\nseat: {use: %s/examples/seats/paper-seat.yaml, floor: floor, surface: surface}\n"
             "rating: {node: surface, axes: [z]}\nseats:\n  - {name: S1, role: crew, floor: S1}\n",
             cwd);
    write_file("net3.yaml", net3);
    write_file("plant3.yaml", plant);
    write_file("loads3.yaml", loads);
    write_file("seats3.yaml", seats);
    write_file("study3.yaml", study);
    return 0;
}

static int teardown(void **state)
{
    (void)state;
    const char *names[] = {"net3.yaml", "plant3.yaml", "loads3.yaml", "seats3.yaml", "study3.yaml"};
    char p[128];
    for (size_t k = 0; k < 5; k++) {
        snprintf(p, sizeof p, "%s/%s", dir, names[k]);
        unlink(p);
    }
    rmdir(dir);
    return 0;
}

static rq_study *load(void)
{
    char path[128];
    snprintf(path, sizeof path, "%s/study3.yaml", dir);
    rq_session *s = rq_session_new();
    rq_study *st = NULL;
    rq_status rc = rq_study_load(s, path, &st);
    if (rc != RQ_OK) rq_session_print_diagnostics(s, stderr, 0);
    rq_session_free(s);
    assert_int_equal(rc, RQ_OK);
    return st;
}

static rq_cplx poly(const double *c, size_t n, rq_cplx s)
{
    rq_cplx v = 0;
    for (size_t k = 0; k < n; k++) v = v * s + c[k];
    return v;
}

static size_t conf_of(const rq_rt_study *st, const char *name)
{
    for (size_t c = 0; c < st->nconf; c++)
        if (!strcmp(st->conf[c].name, name)) return c;
    fail_msg("no configuration %s", name);
    return 0;
}

/* The realised state space of the transfer matrix (and of its zpk form)
 * against num/den at j omega. */
static void test_transfer_realisation(void **state)
{
    (void)state;
    rq_study *st = load();
    const rq_rt_active *tf = &st->conf[conf_of(st, "tf")].act[0], *zk = &st->conf[conf_of(st, "zpk")].act[0];
    assert_int_equal(tf->kind, RQ_DEV_SS);
    assert_int_equal(tf->nx, 1 + 2 + 1); /* 150/(s+40), (2s^2+3s+4)/(s^2+5s+900), 0.5s/(s+60), 0 */
    static const double n11[] = {150}, d11[] = {1, 40}, n12[] = {2, 3, 4}, d12[] = {1, 5, 900};
    static const double n21[] = {0.5, 0}, d21[] = {1, 60};
    char err[256];
    double worst = 0, worst_zpk = 0;
    for (int k = 0; k < 40; k++) {
        double w = 2 * M_PI * (0.1 + 1.7 * k);
        rq_cplx s = I * w, K[4], Kz[4];
        assert_int_equal(rq_active_gain(tf, w, K, err, sizeof err), RQ_OK);
        assert_int_equal(rq_active_gain(zk, w, Kz, err, sizeof err), RQ_OK);
        rq_cplx ref[4] = {poly(n11, 1, s) / poly(d11, 2, s), poly(n21, 2, s) / poly(d21, 2, s),
                          poly(n12, 3, s) / poly(d12, 3, s), 0};
        for (int i = 0; i < 4; i++) {
            double sc = cabs(ref[i]) > 0 ? cabs(ref[i]) : 1;
            worst = fmax(worst, cabs(K[i] - ref[i]) / sc);
            worst_zpk = fmax(worst_zpk, cabs(Kz[i] - ref[i]) / sc);
        }
    }
    assert_true(worst < 1e-13);
    assert_true(worst_zpk < 1e-12);
    rq_study_free(st);
}

/* k + j omega c tabulated at 2 and 8 Hz: linear in f, so exact between the
 * rows; outside refused. */
static void test_table_interpolation(void **state)
{
    (void)state;
    rq_study *st = load();
    const rq_rt_active *a = &st->conf[conf_of(st, "table")].act[0];
    char err[256];
    rq_cplx K[4];
    for (double f = 2; f <= 8; f += 0.37) {
        assert_int_equal(rq_active_gain(a, 2 * M_PI * f, K, err, sizeof err), RQ_OK);
        rq_cplx z = 1e4 + I * 50 * f;
        assert_true(cabs(K[0] - z) <= 1e-12 * cabs(z) && cabs(K[1] + z) <= 1e-12 * cabs(z));
        assert_true(cabs(K[2] + z) <= 1e-12 * cabs(z) && cabs(K[3] - z) <= 1e-12 * cabs(z));
    }
    assert_int_equal(rq_active_gain(a, 2 * M_PI * 8, K, err, sizeof err), RQ_OK);
    assert_true(K[0] == 1e4 + 400 * I);
    assert_int_equal(rq_active_gain(a, 2 * M_PI * 8.001, K, err, sizeof err), RQ_ERR_INPUT);
    assert_string_equal(err, "device 'kc': 8.001 Hz is outside its table (2 to 8 Hz)");
    rq_study_free(st);
}

/* Loading and running under every allocation failure: RQ_ERR_NOMEM, or the
 * reference numbers bit for bit. */
static void test_alloc_failure(void **state)
{
    (void)state;
    rq_study *st = load();
    rq_results *ref = NULL;
    char err[512];
    assert_int_equal(rq_study_run(st, NULL, &ref, err, sizeof err), RQ_OK);
    size_t hc = conf_of(st, "hoc"), nref = 3 * st->nh * st->nseats;
    assert_int_equal(ref->conf[hc].nhoc, 1);
    assert_non_null(ref->conf[hc].stab);
    assert_int_equal(ref->conf[hc].stab->nskipped, 1);
    int ok = 0, nomem = 0;
    char path[128];
    snprintf(path, sizeof path, "%s/study3.yaml", dir);
    for (long n = 1; n < 200000 && !ok; n++) {
        rq_alloc_fail_at(n);
        rq_session *s = rq_session_new();
        rq_study *st2 = NULL;
        rq_results *r = NULL;
        rq_status rc = s ? rq_study_load(s, path, &st2) : RQ_ERR_NOMEM;
        if (rc == RQ_OK) rc = rq_study_run(st2, NULL, &r, err, sizeof err);
        rq_alloc_fail_at(0);
        if (rc == RQ_OK) {
            for (size_t c = 0; c < st->nconf; c++)
                assert_memory_equal(r->conf[c].acc, ref->conf[c].acc, nref * sizeof(rq_cplx));
            assert_memory_equal(r->conf[hc].hoc_f, ref->conf[hc].hoc_f, st->nh * sizeof(rq_cplx));
            ok = 1;
        } else {
            assert_int_equal(rc, RQ_ERR_NOMEM);
            nomem++;
        }
        rq_results_free(r);
        rq_study_free(st2);
        rq_session_free(s);
    }
    assert_true(ok && nomem > 100);
    rq_results_free(ref);
    rq_study_free(st);
}

int main(void)
{
    const struct CMUnitTest tests[] = {
        cmocka_unit_test(test_transfer_realisation),
        cmocka_unit_test(test_table_interpolation),
        cmocka_unit_test(test_alloc_failure),
    };
    return cmocka_run_group_tests(tests, setup, teardown);
}
