/*
 * test_numfmt.c — rq_num_format (runtime/jsonw.c), the number form of every
 * JSON, CSV and Matrix Market output: the shortest decimal that reads back
 * as the same double.
 *
 * The reference is the definition itself, by brute force: for each double,
 * "%.*g" with p = 1, 2, ... 17 in the C locale, the first p whose strtod
 * gives the identical bits (an integer part below 1e21 written out with its
 * zeros: "100", not "1e+02"); the output has exactly p significant digits.  rq_num_format finds its p by bisection (and a
 * linear search only at powers of two), so the two methods differ; the
 * output must be that reference string, read back bit for bit, and no
 * shorter precision may read back.  The doubles: random bit patterns (every
 * exponent, subnormals included), every power of ten and of two in range,
 * their neighbours, decimal fractions like 0.55 and 0.1 + 0.2, DBL_MAX,
 * DBL_MIN, the smallest subnormal, -0.0.
 *
 * The locale: in a locale whose decimal point is a comma (de_DE) or a
 * two-byte character (ps_AF, U+066B) the output is the same bytes.  Those
 * locales are built with localedef into a temporary LOCPATH when the system
 * has not installed them; the test skips only when that is not possible.
 */
#include <stdarg.h>
#include <stddef.h>
#include <setjmp.h>
#include <stdint.h>
#include <cmocka.h>

#include <float.h>
#include <locale.h>
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <unistd.h>

#include "rideq.h"

static uint64_t rng = 0x9E3779B97F4A7C15u;
static uint64_t next(void) /* xorshift64* */
{
    rng ^= rng >> 12;
    rng ^= rng << 25;
    rng ^= rng >> 27;
    return rng * 2685821657736338717u;
}

static double from_bits(uint64_t u)
{
    double d;
    memcpy(&d, &u, sizeof d);
    return d;
}

static int same_bits(double a, double b) { return memcmp(&a, &b, sizeof a) == 0; }

/* The first p in 1..17 whose "%.*g" reads back; its string in ref. */
static int reference(char *ref, size_t n, double v)
{
    for (int p = 1; p <= 17; p++) {
        snprintf(ref, n, "%.*g", p, v);
        if (same_bits(strtod(ref, NULL), v)) return p;
    }
    fail_msg("17 digits did not read back for %a", v);
    return 0;
}

/* Significant digits of a decimal: leading and trailing zeros left out. */
static int sigdigits(const char *s)
{
    char d[64];
    int n = 0;
    for (; *s && *s != 'e'; s++)
        if (*s >= '0' && *s <= '9' && (n > 0 || *s != '0')) d[n++] = *s;
    while (n > 0 && d[n - 1] == '0') n--;
    return n;
}

static size_t nchecked;

static void check(double v)
{
    char got[RQ_NUM_BUFSIZE], ref[64], shorter[64];
    int len = rq_num_format(got, v);
    assert_int_equal(len, (int)strlen(got));
    assert_true(len < RQ_NUM_BUFSIZE);
    if (!same_bits(strtod(got, NULL), v)) fail_msg("%s does not read back as %a", got, v);
    int p = reference(ref, sizeof ref, v);
    /* the p digits, with their zeros when their exponent is p..20 */
    char e[64];
    snprintf(e, sizeof e, "%.*e", p - 1, v);
    int x = atoi(strchr(e, 'e') + 1);
    if (x >= p && x < 21) {
        char *o = ref;
        for (const char *c = e; *c != 'e'; c++)
            if (*c != '.') *o++ = *c;
        for (int z = p; z <= x; z++) *o++ = '0';
        *o = '\0';
    }
    if (strcmp(got, ref) != 0) fail_msg("%a: got %s, the shortest is %s", v, got, ref);
    if (sigdigits(got) != (v == 0 ? 0 : p)) fail_msg("%a: %s has not %d significant digits", v, got, p);
    for (int q = 1; q < p; q++) {
        snprintf(shorter, sizeof shorter, "%.*g", q, v);
        if (same_bits(strtod(shorter, NULL), v)) fail_msg("%a: %s is shorter than %s and reads back", v, shorter, got);
    }
    nchecked++;
}

static void check_pm(double v)
{
    if (!isfinite(v)) return; /* 5.5e308 */
    check(v);
    check(-v);
    check(nextafter(v, 0));
    if (v < DBL_MAX) check(nextafter(v, INFINITY));
}

static void test_known(void **state)
{
    (void)state;
    char b[RQ_NUM_BUFSIZE];
    rq_num_format(b, 0.55);
    assert_string_equal(b, "0.55");
    rq_num_format(b, 0.1 + 0.2);
    assert_string_equal(b, "0.30000000000000004");
    rq_num_format(b, 0.1);
    assert_string_equal(b, "0.1");
    rq_num_format(b, 55.2);
    assert_string_equal(b, "55.2");
    rq_num_format(b, 1e21);
    assert_string_equal(b, "1e+21");
    rq_num_format(b, 100);
    assert_string_equal(b, "100");
    rq_num_format(b, 1e16);
    assert_string_equal(b, "10000000000000000");
    rq_num_format(b, 1e20);
    assert_string_equal(b, "100000000000000000000");
    rq_num_format(b, -1.5e20);
    assert_string_equal(b, "-150000000000000000000");
    rq_num_format(b, 1e-4);
    assert_string_equal(b, "0.0001");
    rq_num_format(b, 1.5e-5);
    assert_string_equal(b, "1.5e-05");
    rq_num_format(b, 24.75);
    assert_string_equal(b, "24.75");
    rq_num_format(b, -0.0);
    assert_string_equal(b, "-0");
    rq_num_format(b, 0.0);
    assert_string_equal(b, "0");
    rq_num_format(b, DBL_MAX);
    assert_string_equal(b, "1.7976931348623157e+308");
    rq_num_format(b, 5e-324);
    assert_string_equal(b, "5e-324");
    rq_num_format(b, NAN);
    assert_string_equal(b, "nan");
    rq_num_format(b, -INFINITY);
    assert_string_equal(b, "-inf");
    check(0.55);
    check(0.1 + 0.2);
    check(DBL_MAX);
    check(DBL_MIN);
    check(-DBL_MAX);
    check(nextafter(DBL_MIN, 0)); /* the largest subnormal */
    check(5e-324);
    check(0.0);
    check(-0.0);
    assert_true(same_bits(strtod("-0", NULL), -0.0));
}

static void test_powers(void **state)
{
    (void)state;
    for (int e = -1074; e <= 1023; e++) check_pm(ldexp(1.0, e));
    for (int e = -323; e <= 308; e++) {
        char s[32];
        snprintf(s, sizeof s, "1e%d", e);
        check_pm(strtod(s, NULL));
        snprintf(s, sizeof s, "5.5e%d", e);
        check_pm(strtod(s, NULL));
    }
    for (int k = 1; k < 1000; k++) check_pm(k / 100.0);
}

static void test_random_bits(void **state)
{
    (void)state;
    for (int i = 0; i < 200000; i++) {
        double v = from_bits(next());
        if (!isfinite(v)) continue;
        check(v);
    }
    for (int i = 0; i < 20000; i++) check(from_bits(next() >> 12)); /* subnormals */
    for (int i = 0; i < 20000; i++) check((double)(next() >> 11) / 9007199254740992.0); /* [0, 1) */
    print_message("checked %zu doubles\n", nchecked);
}

/* A locale of the given name with LC_NUMERIC, built into dir if needed. */
static locale_t numeric_locale(const char *name, const char *source, const char *dir)
{
    locale_t l = newlocale(LC_NUMERIC_MASK, name, (locale_t)0);
    if (l) return l;
    char cmd[512];
    snprintf(cmd, sizeof cmd, "localedef -i %s -f UTF-8 %s/%s >/dev/null 2>&1", source, dir, name);
    if (system(cmd) == -1) return (locale_t)0;
    setenv("LOCPATH", dir, 1);
    l = newlocale(LC_NUMERIC_MASK, name, (locale_t)0);
    unsetenv("LOCPATH");
    return l;
}

static void test_locale(void **state)
{
    (void)state;
    char dir[] = "/tmp/rq-numfmt-XXXXXX";
    if (!mkdtemp(dir)) skip();
    static const char *const loc[][3] = {{"de_DE.UTF-8", "de_DE", ","}, {"ps_AF.UTF-8", "ps_AF", "\xD9\xAB"}};
    static const double v[] = {0.55, -1234.5678, 1e-300, 0.1 + 0.2, 3.0, DBL_MAX, 5e-324, 2.5e21};
    int tried = 0;
    for (size_t k = 0; k < sizeof loc / sizeof loc[0]; k++) {
        locale_t l = numeric_locale(loc[k][0], loc[k][1], dir);
        if (!l) continue;
        char c_form[sizeof v / sizeof v[0]][RQ_NUM_BUFSIZE];
        for (size_t i = 0; i < sizeof v / sizeof v[0]; i++) rq_num_format(c_form[i], v[i]);
        locale_t old = uselocale(l);
        char probe[32];
        snprintf(probe, sizeof probe, "%.1f", 0.5);
        int active = strstr(probe, loc[k][2]) != NULL; /* the locale really writes its own point */
        for (size_t i = 0; i < sizeof v / sizeof v[0]; i++) {
            char b[RQ_NUM_BUFSIZE];
            rq_num_format(b, v[i]);
            if (strcmp(b, c_form[i]) != 0) {
                uselocale(old);
                fail_msg("in %s: %s, in C: %s", loc[k][0], b, c_form[i]);
            }
        }
        uselocale(old);
        freelocale(l);
        assert_true(active);
        tried++;
    }
    char cmd[600];
    snprintf(cmd, sizeof cmd, "rm -rf %s", dir);
    if (system(cmd) != 0) print_message("could not remove %s\n", dir);
    if (!tried) skip();
}

int main(void)
{
    const struct CMUnitTest tests[] = {
        cmocka_unit_test(test_known),
        cmocka_unit_test(test_powers),
        cmocka_unit_test(test_random_bits),
        cmocka_unit_test(test_locale),
    };
    return cmocka_run_group_tests(tests, NULL, NULL);
}
