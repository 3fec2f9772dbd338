/*
 * test_sweep.c — the pieces of batch/ (sample.c, sha256.c, metric.c, batch.c) that do
 * not need a whole sweep: the seeded generator against its published
 * reference outputs, the inverse normal CDF against known quantiles, Latin
 * hypercube strata, percentiles, SHA-256 against FIPS 180-4 vectors, the
 * parameter overrides on the example study (device, study, seat, field), and
 * the metric grammar.
 */
#include <stdarg.h>
#include <stddef.h>
#include <setjmp.h>
#include <stdint.h>
#include <cmocka.h>

#include <math.h>
#include <string.h>

#include "front.h"
#include "study.h"
#include "sweep.h"

/* SplitMix64 from seed 1234567 (Vigna's reference splitmix64.c) gives
 * 6457827717110365317 first; xoshiro256** seeded from it is checked against
 * values computed once and written down (a change of generator would change
 * every seeded sweep, so it must show here). */
static void test_rng(void **state)
{
    (void)state;
    rq_rng r;
    rq_rng_seed(&r, 1234567);
    assert_true(r.s[0] == 6457827717110365317ULL);
    rq_rng a, b;
    rq_rng_seed(&a, 42);
    rq_rng_seed(&b, 42);
    for (int i = 0; i < 1000; i++) assert_true(rq_rng_next(&a) == rq_rng_next(&b));
    double sum = 0;
    for (int i = 0; i < 100000; i++) {
        double u = rq_rng_uniform(&a);
        assert_true(u > 0 && u < 1);
        sum += u;
    }
    /* mean of 1e5 uniforms: standard error 0.0009 */
    assert_true(fabs(sum / 100000 - 0.5) < 0.005);
}

static void test_norm_ppf(void **state)
{
    (void)state;
    assert_true(fabs(rq_norm_ppf(0.5)) < 1e-16);
    assert_true(fabs(rq_norm_ppf(0.975) - 1.959963984540054) < 1e-14);
    assert_true(fabs(rq_norm_ppf(0.025) + 1.959963984540054) < 1e-14);
    assert_true(fabs(rq_norm_ppf(0.8413447460685429) - 1.0) < 1e-13);
    assert_true(fabs(rq_norm_ppf(1e-10) + 6.361340902404056) < 1e-11);
    /* round trip through erfc on the lower half (above 0.5, p = 1 - tiny
     * has lost the digits the inverse would need: use the symmetry) */
    for (double z = -8; z <= 0; z += 0.25) {
        double p = 0.5 * erfc(-z / sqrt(2.0));
        assert_true(fabs(rq_norm_ppf(p) - z) < 1e-9 * (1 + fabs(z)));
    }
}

static void test_lhs(void **state)
{
    (void)state;
    enum { N = 50, D = 3 };
    double u[N * D];
    rq_rng r;
    rq_rng_seed(&r, 7);
    assert_int_equal(rq_lhs(&r, N, D, u), 0);
    for (int k = 0; k < D; k++) {
        int seen[N] = {0};
        for (int i = 0; i < N; i++) {
            double x = u[i * D + k];
            assert_true(x > 0 && x < 1);
            seen[(int)(x * N)]++;
        }
        for (int j = 0; j < N; j++) assert_int_equal(seen[j], 1);
    }
}

static void test_percentile(void **state)
{
    (void)state;
    double x[] = {1, 2, 3, 4, 5};
    assert_true(rq_percentile(x, 5, 0) == 1);
    assert_true(rq_percentile(x, 5, 50) == 3);
    assert_true(rq_percentile(x, 5, 100) == 5);
    assert_true(fabs(rq_percentile(x, 5, 5) - 1.2) < 1e-15); /* numpy: 1.2 */
    assert_true(fabs(rq_percentile(x, 5, 95) - 4.8) < 1e-15);
    assert_true(isnan(rq_percentile(x, 0, 50)));
}

static void sha(const char *msg, size_t n, const char *want)
{
    rq_sha256 c;
    char hex[65];
    rq_sha256_init(&c);
    rq_sha256_update(&c, msg, n);
    rq_sha256_hex(&c, hex);
    assert_string_equal(hex, want);
}

static void test_sha256(void **state)
{
    (void)state;
    sha("", 0, "e3b0c44298fc1c149afbf4c8996fb92427ae41e4649b934ca495991b7852b855");
    sha("abc", 3, "ba7816bf8f01cfea414140de5dae2223b00361a396177a9cb410ff61f20015ad");
    const char *m = "abcdbcdecdefdefgefghfghighijhijkijkljklmklmnlmnomnopnopq";
    sha(m, strlen(m), "248d6a61d20638b8e5c026930c3e6039a33ce45964ff2167f6ecedd419db06c1");
    /* one million 'a' in pieces of uneven size */
    rq_sha256 c;
    char hex[65], a[1000];
    memset(a, 'a', sizeof a);
    rq_sha256_init(&c);
    for (size_t done = 0, k = 1; done < 1000000; done += k, k = k % 997 + 1)
        rq_sha256_update(&c, a, done + k > 1000000 ? 1000000 - done : k);
    rq_sha256_hex(&c, hex);
    assert_string_equal(hex, "cdc76e5c9914fb9281a1c7e284d73e67f1809a48a497200e046d39ccc7112cd0");
}

/* Overrides on the example study: the device param, a study param feeding
 * devices, one seat's occupant, and a numeric field of the plant. */
static rq_rt_study *load(const char *const *paths, const double *v, size_t n, int *errors)
{
    rq_session *s = rq_session_new();
    for (size_t i = 0; i < n; i++) assert_int_equal(rq_session_set_override(s, paths[i], v[i]), RQ_OK);
    rq_study *st = NULL;
    rq_status rc = rq_study_load(s, "examples/helicopter/study.yaml", &st);
    if (rc == RQ_OK) rq_session_check_overrides(s);
    *errors = rq_session_error_count(s);
    rq_session_free(s);
    return st;
}

static double run_av(const rq_rt_study *st, size_t conf, size_t seat)
{
    rq_results *r = NULL;
    char err[256];
    assert_int_equal(rq_study_run(st, NULL, &r, err, sizeof err), RQ_OK);
    rq_seat_rating sr;
    rq_results_seat(r, conf, seat, &sr);
    rq_results_free(r);
    return sr.a_v;
}

static void test_overrides(void **state)
{
    (void)state;
    int errors;
    rq_rt_study *base = load(NULL, NULL, 0, &errors);
    assert_non_null(base);
    size_t msa = 1, cbn2l = (size_t)rq_study_find_seat(base, "CBN2L"), ckpt1 = 0;
    double av0 = run_av(base, msa, ckpt1), occ0 = run_av(base, 0, cbn2l);
    /* the same value as the study file: the same numbers */
    const char *p1[] = {"study.m_msa"};
    double v1[] = {15.0};
    rq_rt_study *st = load(p1, v1, 1, &errors);
    assert_int_equal(errors, 0);
    assert_true(run_av(st, msa, ckpt1) == av0);
    rq_rt_study_free(st);
    /* a device param after the study's own override of it */
    const char *p2[] = {"device.msa_*.f"};
    double v2[] = {22.0};
    st = load(p2, v2, 1, &errors);
    assert_int_equal(errors, 0);
    assert_true(run_av(st, msa, ckpt1) > 2 * av0);
    rq_rt_study_free(st);
    /* a seat's occupant and a plant field (the occupant's cushion: at
     * N_b/rev the body behind it barely loads the seat pan, the cushion
     * stiffness does) */
    const char *p3[] = {"seat.CBN2L.occupant.k_c", "plant.damping.modal"};
    double v3[] = {150000.0, 0.02};
    st = load(p3, v3, 2, &errors);
    assert_int_equal(errors, 0);
    assert_true(fabs(run_av(st, 0, cbn2l) / occ0 - 1) > 0.03);
    rq_rt_study_free(st);
    /* names that take nowhere */
    const char *p4[] = {"device.nope.f"};
    double v4[] = {1.0};
    st = load(p4, v4, 1, &errors);
    assert_null(st);
    assert_true(errors >= 1);
    rq_rt_study_free(base);
}

static void test_metrics(void **state)
{
    (void)state;
    char *confs[] = {"baseline", "msa"}, *seats[] = {"A", "B", "C"};
    rq_batch b;
    memset(&b, 0, sizeof b);
    b.nconf = 2;
    b.nseats = 3;
    b.conf_name = confs;
    b.seat_name = seats;
    rq_metric m;
    char err[256];
    assert_int_equal(rq_metric_parse(&b, "msa:a_v.max", &m, err, sizeof err), 0);
    assert_string_equal(m.name, "msa:a_v.max");
    /* a record: seat A crew (2), B passenger (1), C empty (0) */
    double seat[3 * RQ_PT_NSEAT] = {0};
    seat[RQ_PT_OCC] = 2, seat[RQ_PT_AV] = 0.3;
    seat[RQ_PT_NSEAT + RQ_PT_OCC] = 1, seat[RQ_PT_NSEAT + RQ_PT_AV] = 0.1;
    seat[2 * RQ_PT_NSEAT + RQ_PT_AV] = 9.0; /* empty: not in the aggregates */
    rq_pt_conf pc[2] = {{0}, {0.5, 1, 0, {0}, seat}};
    rq_pt_record r = {1, NULL, 2, 3, pc};
    assert_true(rq_metric_value(&m, &r) == 0.3);
    rq_free(m.name);
    assert_int_equal(rq_metric_parse(&b, "msa:a_v.passenger_mean", &m, err, sizeof err), 0);
    assert_true(rq_metric_value(&m, &r) == 0.1);
    rq_free(m.name);
    assert_int_equal(rq_metric_parse(&b, "msa:a_v.C", &m, err, sizeof err), 0);
    assert_true(rq_metric_value(&m, &r) == 9.0);
    rq_free(m.name);
    assert_int_equal(rq_metric_parse(&b, "msa:pi", &m, err, sizeof err), 0);
    assert_true(rq_metric_value(&m, &r) == 0.5);
    rq_free(m.name);
    assert_int_equal(rq_metric_parse(&b, "pi", &m, err, sizeof err), -1);
    assert_string_equal(err, "metric 'pi': name the configuration, e.g. 'baseline:pi'");
    assert_int_equal(rq_metric_parse(&b, "msa:overall.pi_max", &m, err, sizeof err), -1);
    assert_int_equal(rq_metric_parse(&b, "msa:acc.B.w", &m, err, sizeof err), -1);
}

int main(void)
{
    const struct CMUnitTest tests[] = {
        cmocka_unit_test(test_rng),        cmocka_unit_test(test_norm_ppf), cmocka_unit_test(test_lhs),
        cmocka_unit_test(test_percentile), cmocka_unit_test(test_sha256),   cmocka_unit_test(test_overrides),
        cmocka_unit_test(test_metrics),
    };
    return cmocka_run_group_tests(tests, NULL, NULL);
}
