/*
 * test_iso_assess.c — k-factors, comfort reactions, health guidance,
 * motion sickness, and rating CSV files with positioned errors.
 *
 * The expected k-factors and class bounds are ISO 2631-1:1997 clauses
 * 7.2.3, 8.2.2, 9 and Annex C.2.3, typed in here from the standard's tables.
 */
#include <math.h>
#include <setjmp.h>
#include <stdarg.h>
#include <stddef.h>
#include <stdint.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <unistd.h>
#include <cmocka.h>

#include "front.h"
#include "rideq.h"

static void expect_factor(rq_posture p, rq_location l, rq_purpose pu, rq_axis a, rq_weighting w, double k)
{
    rq_weighting gw;
    double gk;
    const char *why;
    rq_status st = rq_iso_axis_factor(p, l, pu, a, &gw, &gk, &why);
    if (st != RQ_OK || gw != w || gk != k) {
        print_error("%s %s %s %s: got %d %s %g (%s), want %s %g\n", rq_iso_posture_name(p), rq_iso_location_name(l),
                    rq_iso_purpose_name(pu), rq_iso_axis_name(a), st, rq_iso_weighting_name(gw), gk, why ? why : "",
                    rq_iso_weighting_name(w), k);
        fail();
    }
}

static void expect_refused(rq_posture p, rq_location l, rq_purpose pu, rq_axis a)
{
    rq_weighting gw;
    double gk;
    const char *why = NULL;
    assert_int_equal(rq_iso_axis_factor(p, l, pu, a, &gw, &gk, &why), RQ_ERR_INPUT);
    assert_non_null(why);
}

static void test_k_factors(void **state)
{
    (void)state;
    const rq_posture S = RQ_POSTURE_SEATED, ST = RQ_POSTURE_STANDING, R = RQ_POSTURE_RECUMBENT;
    const rq_purpose C = RQ_PURPOSE_COMFORT, H = RQ_PURPOSE_HEALTH, P = RQ_PURPOSE_PERCEPTION,
                     M = RQ_PURPOSE_SICKNESS;
    /* comfort, seated (8.2.2.2) */
    expect_factor(S, RQ_LOC_SEAT, C, RQ_AXIS_X, RQ_W_D, 1);
    expect_factor(S, RQ_LOC_SEAT, C, RQ_AXIS_Y, RQ_W_D, 1);
    expect_factor(S, RQ_LOC_SEAT, C, RQ_AXIS_Z, RQ_W_K, 1);
    expect_factor(S, RQ_LOC_SEAT, C, RQ_AXIS_RX, RQ_W_E, 0.63);
    expect_factor(S, RQ_LOC_SEAT, C, RQ_AXIS_RY, RQ_W_E, 0.4);
    expect_factor(S, RQ_LOC_SEAT, C, RQ_AXIS_RZ, RQ_W_E, 0.2);
    expect_factor(S, RQ_LOC_BACKREST, C, RQ_AXIS_X, RQ_W_C, 0.8);
    expect_factor(S, RQ_LOC_BACKREST, C, RQ_AXIS_Y, RQ_W_D, 0.5);
    expect_factor(S, RQ_LOC_BACKREST, C, RQ_AXIS_Z, RQ_W_D, 0.4);
    expect_factor(S, RQ_LOC_FEET, C, RQ_AXIS_X, RQ_W_K, 0.25);
    expect_factor(S, RQ_LOC_FEET, C, RQ_AXIS_Y, RQ_W_K, 0.25);
    expect_factor(S, RQ_LOC_FEET, C, RQ_AXIS_Z, RQ_W_K, 0.4);
    expect_refused(S, RQ_LOC_BACKREST, C, RQ_AXIS_RX);
    expect_refused(S, RQ_LOC_HEAD, C, RQ_AXIS_Z);
    /* standing (floor) and recumbent */
    expect_factor(ST, RQ_LOC_FEET, C, RQ_AXIS_X, RQ_W_D, 1);
    expect_factor(ST, RQ_LOC_SEAT, C, RQ_AXIS_Z, RQ_W_K, 1);
    expect_refused(ST, RQ_LOC_BACKREST, C, RQ_AXIS_Z);
    expect_factor(R, RQ_LOC_SEAT, C, RQ_AXIS_Y, RQ_W_D, 1);
    expect_factor(R, RQ_LOC_SEAT, C, RQ_AXIS_Z, RQ_W_K, 1);
    expect_factor(R, RQ_LOC_HEAD, C, RQ_AXIS_Z, RQ_W_J, 1);
    expect_refused(R, RQ_LOC_HEAD, C, RQ_AXIS_X);
    /* health (7.2.3): seat surface, kx = ky = 1.4 */
    expect_factor(S, RQ_LOC_SEAT, H, RQ_AXIS_X, RQ_W_D, 1.4);
    expect_factor(S, RQ_LOC_SEAT, H, RQ_AXIS_Y, RQ_W_D, 1.4);
    expect_factor(S, RQ_LOC_SEAT, H, RQ_AXIS_Z, RQ_W_K, 1.0);
    expect_refused(ST, RQ_LOC_FEET, H, RQ_AXIS_Z);
    expect_refused(S, RQ_LOC_BACKREST, H, RQ_AXIS_X);
    /* perception (8.3): k = 1 at the supporting surface */
    expect_factor(S, RQ_LOC_SEAT, P, RQ_AXIS_X, RQ_W_D, 1);
    expect_factor(ST, RQ_LOC_FEET, P, RQ_AXIS_Z, RQ_W_K, 1);
    expect_refused(S, RQ_LOC_FEET, P, RQ_AXIS_Z);
    /* motion sickness (9.2): Wf on z; x, y not part of it */
    expect_factor(S, RQ_LOC_SEAT, M, RQ_AXIS_Z, RQ_W_F, 1);
    expect_factor(ST, RQ_LOC_FEET, M, RQ_AXIS_Z, RQ_W_F, 1);
    rq_weighting w;
    double k;
    const char *why = NULL;
    assert_int_equal(rq_iso_axis_factor(S, RQ_LOC_SEAT, M, RQ_AXIS_X, &w, &k, &why), RQ_OK);
    assert_true(k == 0 && why != NULL);
    assert_int_equal(rq_iso_axis_factor(S, RQ_LOC_SEAT, (rq_purpose)9, RQ_AXIS_X, &w, &k, &why), RQ_ERR_INPUT);
    assert_int_equal(rq_iso_axis_factor(S, RQ_LOC_SEAT, C, (rq_axis)9, &w, &k, NULL), RQ_ERR_INPUT);
    /* names */
    rq_posture p;
    rq_location l;
    rq_purpose pu;
    rq_axis a;
    assert_int_equal(rq_iso_posture_parse("recumbent", &p), 0);
    assert_int_equal(p, R);
    assert_int_equal(rq_iso_location_parse("floor", &l), 0);
    assert_int_equal(l, RQ_LOC_FEET);
    assert_int_equal(rq_iso_purpose_parse("motion-sickness", &pu), 0);
    assert_int_equal(pu, M);
    assert_int_equal(rq_iso_axis_parse("rz", &a), 0);
    assert_int_equal(a, RQ_AXIS_RZ);
    assert_int_equal(rq_iso_axis_parse("w", &a), -1);
    assert_int_equal(rq_iso_purpose_parse("fun", &pu), -1);
}

static int classes(double av, const char **out) { return rq_iso_comfort_classes(av, out); }

/* The bands (what the report draws) are the standard's Annex C.2.3 ranges
 * and name the same classes the rating gives inside them. */
static void test_comfort_bands(void **state)
{
    (void)state;
    static const double want[RQ_ISO_COMFORT_MAX][2] = {{0, 0.315}, {0.315, 0.63}, {0.5, 1.0},
                                                       {0.8, 1.6}, {1.25, 2.5},   {2.0, INFINITY}};
    const char *c[RQ_ISO_COMFORT_MAX];
    for (int k = 0; k < RQ_ISO_COMFORT_MAX; k++) {
        double lo, hi;
        const char *label;
        assert_int_equal(rq_iso_comfort_band(k, &lo, &hi, &label), 1);
        assert_true(lo == want[k][0] && hi == want[k][1]);
        /* the middle of a band that overlaps no other is that class alone */
        double mid = isfinite(hi) ? 0.5 * (lo + hi) : 2 * lo;
        int n = classes(mid, c), found = 0;
        for (int i = 0; i < n; i++) found |= strcmp(c[i], label) == 0;
        assert_true(found);
    }
    assert_int_equal(rq_iso_comfort_band(-1, NULL, NULL, NULL), 0);
    assert_int_equal(rq_iso_comfort_band(RQ_ISO_COMFORT_MAX, NULL, NULL, NULL), 0);
}

static void test_comfort_classes(void **state)
{
    (void)state;
    const char *c[RQ_ISO_COMFORT_MAX];
    assert_int_equal(classes(0.1, c), 1);
    assert_string_equal(c[0], "not uncomfortable");
    assert_int_equal(classes(0.315, c), 1); /* "less than 0.315" is open */
    assert_string_equal(c[0], "a little uncomfortable");
    assert_int_equal(classes(0.55, c), 2);
    assert_string_equal(c[0], "a little uncomfortable");
    assert_string_equal(c[1], "fairly uncomfortable");
    assert_int_equal(classes(0.63, c), 2); /* closed at both ends */
    assert_int_equal(classes(0.7, c), 1);
    assert_string_equal(c[0], "fairly uncomfortable");
    assert_int_equal(classes(0.9, c), 2);
    assert_string_equal(c[1], "uncomfortable");
    assert_int_equal(classes(1.3, c), 2);
    assert_string_equal(c[1], "very uncomfortable");
    assert_int_equal(classes(2.0, c), 1); /* "greater than 2" is open */
    assert_string_equal(c[0], "very uncomfortable");
    assert_int_equal(classes(2.2, c), 2);
    assert_string_equal(c[1], "extremely uncomfortable");
    assert_int_equal(classes(3.0, c), 1);
    assert_string_equal(c[0], "extremely uncomfortable");
    assert_int_equal(classes(0.0, c), 1);
    assert_int_equal(classes(NAN, c), 0);
    assert_int_equal(classes(-1, c), 0);
    /* every non-negative value is in at least one class, at most two */
    for (int i = 0; i <= 4000; i++) {
        int n = classes(i * 1e-3, c);
        assert_true(n >= 1 && n <= 2);
    }
}

static void test_health_and_sickness(void **state)
{
    (void)state;
    rq_iso_health_zone z;
    rq_iso_health_zone_default(&z);
    assert_true(z.b1_lower == 0.43 && z.b1_upper == 0.86 && z.b2_lower == 8.5 && z.b2_upper == 17 &&
                z.ref_s == 28800);
    rq_iso_health h;
    /* 2 h: Eq. B.1 scales the bounds by sqrt(8/2) = 2 */
    assert_int_equal(rq_iso_health_assess(&z, 1.0, 9.0, 7200, &h), RQ_OK);
    assert_true(fabs(h.b1_lower - 0.86) < 1e-15 && fabs(h.b1_upper - 1.72) < 1e-15);
    assert_int_equal(h.b1, RQ_HEALTH_WITHIN);
    assert_int_equal(h.b2, RQ_HEALTH_WITHIN);
    assert_int_equal(rq_iso_health_assess(&z, 0.5, 5, 7200, &h), RQ_OK);
    assert_int_equal(h.b1, RQ_HEALTH_BELOW);
    assert_int_equal(h.b2, RQ_HEALTH_BELOW);
    assert_int_equal(rq_iso_health_assess(&z, 2.0, 20, 7200, &h), RQ_OK);
    assert_int_equal(h.b1, RQ_HEALTH_ABOVE);
    assert_int_equal(h.b2, RQ_HEALTH_ABOVE);
    assert_false(h.outside_range);
    assert_int_equal(rq_iso_health_assess(&z, 2.0, 20, 60, &h), RQ_OK);
    assert_true(h.outside_range);
    assert_string_equal(rq_iso_health_position_name(RQ_HEALTH_WITHIN), "within");
    assert_int_equal(rq_iso_health_assess(&z, 1.0, 1.0, 0, &h), RQ_ERR_INPUT);
    z.b1_upper = 0.1;
    assert_int_equal(rq_iso_health_assess(&z, 1.0, 1.0, 100, &h), RQ_ERR_INPUT);
    /* Annex D: K_m = 1/3 */
    assert_true(fabs(rq_iso_sickness_percent(30) - 10) < 1e-14);
    assert_true(rq_iso_vdv_for_exposure(1, 0, 10) == 0);
}

/* ---- CSV ------------------------------------------------------------------ */

static char *write_tmp(const char *text)
{
    char *path = strdup("/tmp/rq_iso_csv_XXXXXX");
    int fd = mkstemp(path);
    assert_true(fd >= 0);
    size_t n = strlen(text);
    assert_true(write(fd, text, n) == (ssize_t)n);
    close(fd);
    return path;
}

/* Rate text as a CSV; returns the status, fills rep, and the first
 * diagnostic's line/col/message. */
typedef struct outcome {
    rq_status st;
    int nerr, line, col;
    char msg[256];
} outcome;

static outcome rate_text(const char *text, rq_iso_rate_request *req, rq_iso_report *rep)
{
    char *path = write_tmp(text);
    rq_session *s = rq_session_new();
    outcome o = {0, 0, 0, 0, ""};
    o.st = rq_iso_rate_csv(s, path, req, rep);
    o.nerr = rq_session_error_count(s);
    if (s->ndiags > 0) {
        o.line = s->diags[0]->span.start.line;
        o.col = s->diags[0]->span.start.col;
        snprintf(o.msg, sizeof o.msg, "%s", s->diags[0]->msg);
    }
    rq_session_free(s);
    unlink(path);
    free(path);
    return o;
}

static char *tone_csv(size_t rows, double fs, int with_time)
{
    size_t cap = rows * 100 + 100, len = 0;
    char *t = malloc(cap);
    assert_non_null(t);
    len += (size_t)snprintf(t + len, cap - len, with_time ? "# made by a test\ntime,ax,ay,az,label\n" : "ax;ay;az\n");
    for (size_t i = 0; i < rows; i++) {
        double tt = (double)i / fs;
        double x = 0.1 * sin(2 * M_PI * 5 * tt), y = 0.05 * cos(2 * M_PI * 3 * tt), z = 9.81 + 0.3 * sin(2 * M_PI * 4 * tt);
        if (with_time) len += (size_t)snprintf(t + len, cap - len, "%.17g, %.17g,%.17g,%.17g,run1\r\n", tt, x, y, z);
        else len += (size_t)snprintf(t + len, cap - len, "%.17g;%.17g;%.17g\n", x, y, z);
    }
    return t;
}

/* Parsed values are the printed ones (%.17g round-trips), so the report
 * must equal a rater fed the same numbers, bit for bit. */
static void test_csv_good(void **state)
{
    (void)state;
    size_t rows = 5000;
    char *text = tone_csv(rows, 500, 1);
    rq_iso_rate_request req;
    rq_iso_rate_request_init(&req);
    rq_iso_report *rep = calloc(1, sizeof *rep);
    outcome o = rate_text(text, &req, rep);
    assert_int_equal(o.st, RQ_OK);
    assert_int_equal(o.nerr, 0);
    assert_true(rep->rows == rows && rep->fs_from_time);
    assert_true(fabs(rep->fs_hz - 500) < 1e-9);
    assert_int_equal(rep->nchannels, 3);
    assert_string_equal(rep->ch[2].column, "az");
    rq_weighting w[4] = {RQ_W_D, RQ_W_D, RQ_W_K, RQ_W_F};
    rq_iso_rater *r;
    assert_int_equal(rq_iso_rater_new(4, w, rep->fs_hz, NULL, &r), RQ_OK);
    for (size_t i = 0; i < rows; i++) {
        double tt = (double)i / 500, fr[4];
        fr[0] = 0.1 * sin(2 * M_PI * 5 * tt);
        fr[1] = 0.05 * cos(2 * M_PI * 3 * tt);
        fr[2] = fr[3] = 9.81 + 0.3 * sin(2 * M_PI * 4 * tt);
        rq_iso_rater_push(r, fr, 1);
    }
    double av2 = 0;
    for (size_t c = 0; c < 3; c++) {
        rq_iso_metrics m;
        rq_iso_rater_metrics(r, c, &m);
        assert_true(fabs(m.a_w - rep->ch[c].m.a_w) <= 1e-14 * m.a_w);
        assert_true(m.peak == rep->ch[c].m.peak && m.mtvv == rep->ch[c].m.mtvv);
        av2 += m.a_w * m.a_w;
    }
    assert_true(fabs(rep->a_v - sqrt(av2)) <= 1e-14 * rep->a_v);
    rq_iso_metrics mf;
    rq_iso_rater_metrics(r, 3, &mf);
    assert_true(rep->has_sickness && fabs(rep->msdv_z - mf.msdv) <= 1e-14 * mf.msdv);
    assert_true(rep->ncomfort >= 1);
    rq_iso_rater_free(r);
    free(text);
    /* semicolons, no time column: --fs needed */
    text = tone_csv(100, 500, 0);
    o = rate_text(text, &req, rep);
    assert_int_equal(o.st, RQ_ERR_INPUT);
    assert_int_equal(o.line, 1);
    assert_non_null(strstr(o.msg, "no sampling rate"));
    req.fs_hz = 500;
    o = rate_text(text, &req, rep);
    assert_int_equal(o.st, RQ_OK);
    assert_int_equal(rep->nchannels, 3);
    /* health purpose, exposure */
    req.purpose = RQ_PURPOSE_HEALTH;
    req.exposure_s = 4 * 3600;
    o = rate_text(text, &req, rep);
    assert_int_equal(o.st, RQ_OK);
    assert_true(rep->has_health && rep->ncomfort == -1 && rep->ch[0].k == 1.4);
    assert_true(fabs(rep->ch[2].vdv_exposure - rep->ch[2].m.vdv * pow(4 * 3600 / rep->duration_s, 0.25)) <
                1e-12 * rep->ch[2].vdv_exposure);
    /* standing with health: refused by the standard */
    req.posture = RQ_POSTURE_STANDING;
    o = rate_text(text, &req, rep);
    assert_int_equal(o.st, RQ_ERR_INPUT);
    assert_non_null(strstr(o.msg, "health guidance"));
    free(text);
    free(rep);
}

static void expect_error(const char *text, rq_iso_rate_request *req, int line, int col, const char *msg)
{
    rq_iso_report *rep = calloc(1, sizeof *rep);
    outcome o = rate_text(text, req, rep);
    free(rep);
    if (o.st != RQ_ERR_INPUT || o.line != line || o.col != col || strcmp(o.msg, msg) != 0) {
        print_error("got %d at %d:%d '%s'\nwant %d:%d '%s'\n", o.st, o.line, o.col, o.msg, line, col, msg);
        fail();
    }
}

static void test_csv_errors(void **state)
{
    (void)state;
    rq_iso_rate_request req;
    rq_iso_rate_request_init(&req);
    req.fs_hz = 100;
    /* 100 Hz is too low for Wk and Wd: an error after the data (issue 18) */
    {
        rq_iso_report *rep = calloc(1, sizeof *rep);
        outcome o = rate_text("z\n1\n2\n", &req, rep);
        assert_int_equal(o.st, RQ_ERR_INPUT);
        assert_non_null(strstr(o.msg, "sampling rate 100 Hz is too low for Wk"));
        free(rep);
    }
    req.allow_low_rate = 1; /* the CSV errors below are what is tested */
    expect_error("x,y,z\n1,2,3\n1,abc,3\n", &req, 3, 3, "non-numeric value \"abc\" in column 'y'");
    expect_error("x,y,z\n1,2,3\n1,,3\n", &req, 3, 3, "missing value in column 'y'");
    expect_error("x, y , z\n1,2,3\n1, 2 ,  nan\n", &req, 3, 7, "non-finite value \"nan\" in column 'z'");
    expect_error("x,y,z\n1,2,3\n1,2\n", &req, 3, 1, "row has 2 fields, the header has 3");
    expect_error("x,y,z\n1,2,3\n1,2,3,4\n", &req, 3, 1, "row has 4 fields, the header has 3");
    expect_error("x,y,z\n1,2,3\n1,2,1e999\n", &req, 3, 5, "non-finite value \"1e999\" in column 'z'");
    expect_error("x,y,z\n1,2,3\n1,2,3x\n", &req, 3, 5, "non-numeric value \"3x\" in column 'z'");
    expect_error("", &req, 1, 1, "no header row: the file is empty");
    expect_error("x,y,z\n", &req, 1, 1, "no data rows after the header");
    expect_error("a,b\n1,2\n", &req, 1, 1,
                 "no acceleration columns: name them x, y, z (or ax, ay, az) or choose the column of each axis");
    req.axis_column[RQ_AXIS_Z] = "acc";
    expect_error("t,x\n1,2\n", &req, 1, 1, "no column 'acc' in the header");
    req.axis_column[RQ_AXIS_Z] = "2"; /* a column number */
    {
        rq_iso_report *rep = calloc(1, sizeof *rep);
        outcome o = rate_text("t,acc\n0,1\n0.01,2\n", &req, rep);
        assert_int_equal(o.st, RQ_OK);
        assert_string_equal(rep->ch[0].column, "acc");
        assert_int_equal(rep->ch[0].axis, RQ_AXIS_Z);
        free(rep);
    }
    req.axis_column[RQ_AXIS_Z] = NULL;
    /* the time column */
    req.fs_hz = 0;
    expect_error("t,z\n0,1\n0.01,1\n0.02,1\n0.05,1\n", &req, 5, 1,
                 "time step 0.03 s differs from the sampling interval 0.01 s by more than 1 %");
    expect_error("t,z\n0,1\n", &req, 1, 1, "need at least two rows to find the sampling rate from the time column");
    expect_error("t,z\n0,1\n0,1\n", &req, 3, 1, "time does not increase (0 s after 0 s)");
    expect_error("t,z\n0,1\nx,1\n", &req, 3, 1, "non-numeric value \"x\" in column 't'");
    /* an unused column may hold anything; errors in used ones are counted */
    req.fs_hz = 100;
    {
        rq_iso_report *rep = calloc(1, sizeof *rep);
        outcome o = rate_text("note,z\nhello,1\n,2\n", &req, rep);
        assert_int_equal(o.st, RQ_OK);
        o = rate_text("z\na\nb\nc\n1\n", &req, rep);
        assert_int_equal(o.st, RQ_ERR_INPUT);
        assert_int_equal(o.nerr, 3);
        free(rep);
    }
    /* an override for a column that is not rated */
    req.noverrides = 1;
    req.override_column[0] = "q";
    req.override_weighting[0] = RQ_W_D;
    {
        rq_iso_report *rep = calloc(1, sizeof *rep);
        outcome o = rate_text("z\n1\n2\n", &req, rep);
        assert_int_equal(o.st, RQ_ERR_INPUT);
        assert_non_null(strstr(o.msg, "'q' is not a rated axis or column"));
        req.override_column[0] = "z";
        o = rate_text("z\n1\n2\n", &req, rep);
        assert_int_equal(o.st, RQ_OK);
        assert_int_equal(rep->ch[0].weighting, RQ_W_D);
        assert_true(rep->ch[0].weighting_override && rep->nwarnings >= 1);
        free(rep);
    }
    /* a missing file */
    rq_session *s = rq_session_new();
    rq_iso_report *rep = calloc(1, sizeof *rep);
    assert_int_equal(rq_iso_rate_csv(s, "/nonexistent/file.csv", &req, rep), RQ_ERR_INPUT);
    assert_int_equal(rq_session_error_count(s), 1);
    rq_session_free(s);
    free(rep);
}

static void test_csv_allocation_failure(void **state)
{
    (void)state;
    char *text = tone_csv(3000, 1000, 1);
    char *path = write_tmp(text);
    rq_iso_rate_request req;
    rq_iso_rate_request_init(&req);
    rq_iso_report *rep = calloc(1, sizeof *rep);
    int failures = 0;
    for (long k = 1; k < 400; k++) {
        rq_session *s = rq_session_new();
        rq_alloc_fail_at(k);
        rq_status st = rq_iso_rate_csv(s, path, &req, rep);
        rq_alloc_fail_at(0);
        rq_session_free(s);
        if (st == RQ_OK) break;
        assert_true(st == RQ_ERR_NOMEM || st == RQ_ERR_INPUT);
        failures++;
    }
    assert_true(failures >= 5);
    unlink(path);
    free(path);
    free(text);
    free(rep);
}

int main(void)
{
    const struct CMUnitTest tests[] = {
        cmocka_unit_test(test_k_factors),      cmocka_unit_test(test_comfort_classes), cmocka_unit_test(test_comfort_bands),
        cmocka_unit_test(test_health_and_sickness), cmocka_unit_test(test_csv_good),
        cmocka_unit_test(test_csv_errors),     cmocka_unit_test(test_csv_allocation_failure),
    };
    return cmocka_run_group_tests(tests, NULL, NULL);
}
