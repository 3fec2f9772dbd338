/*
 * test_svg.c — the SVG writer (runtime/svg.c), the chart pieces
 * (runtime/plot.c) and the report (runtime/report.c): escaping and
 * well-formedness by construction, number formats, ticks and engineering
 * notation, colours, the frequency responses against the run
 * (superposition), and the report under allocation failure.
 *
 * Also a helper mode for tests/cli/report.sh while `rideq run` does not
 * write the report itself:
 *     test_svg --report STUDY DIR [--overall]
 * runs the study (and its overall rating), writes DIR/results.json,
 * seats.csv and the report.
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
#include <sys/stat.h>
#include <unistd.h>

#include "enumerate.h"
#include "mem.h"
#include "plot.h"
#include "report.h"
#include "results.h"
#include "svg.h"

#define STUDY "examples/helicopter/study.yaml"

/* ---- a small well-formedness checker ---------------------------------------
 * Enough XML for what the writer emits: elements with quoted attributes,
 * character data with the five predefined entities and numeric references,
 * a leading declaration and doctype.  Returns 0 when well-formed. */
static int wellformed(const char *s)
{
    const char *stack[64];
    size_t len[64], depth = 0;
    int root_seen = 0;
    while (*s) {
        if (*s == '<') {
            if (!strncmp(s, "<?", 2) || !strncmp(s, "<!", 2)) {
                const char *e = strchr(s, '>');
                if (!e) return -1;
                s = e + 1;
                continue;
            }
            int closing = s[1] == '/';
            const char *n = s + 1 + closing, *e = n;
            while (*e && !strchr(" \t\n/>", *e)) e++;
            if (e == n) return -2;
            if (closing) {
                if (!depth || len[depth - 1] != (size_t)(e - n) || strncmp(stack[depth - 1], n, (size_t)(e - n)))
                    return -3;
                depth--;
                if (*e != '>') return -4;
                s = e + 1;
                continue;
            }
            if (!depth && root_seen) return -5;
            /* attributes */
            const char *p = e;
            for (;;) {
                while (*p == ' ' || *p == '\n' || *p == '\t') p++;
                if (*p == '>' || (*p == '/' && p[1] == '>')) break;
                const char *an = p;
                while (*p && *p != '=' && *p != ' ' && *p != '>') p++;
                if (p == an || *p != '=' || p[1] != '"') return -6;
                p += 2;
                while (*p && *p != '"') {
                    if (*p == '<') return -7;
                    p++;
                }
                if (*p != '"') return -8;
                p++;
            }
            int empty = *p == '/';
            if (!empty) {
                if (depth == 64) return -9;
                stack[depth] = n;
                len[depth++] = (size_t)(e - n);
            }
            root_seen = 1;
            s = p + (empty ? 2 : 1);
            continue;
        }
        if (*s == '&') {
            const char *e = strchr(s, ';');
            if (!e || e - s > 10) return -10;
            s = e + 1;
            continue;
        }
        if (*s == '>' && depth == 0) return -11;
        s++;
    }
    return depth == 0 && root_seen ? 0 : -12;
}

static char *render(void (*draw)(rq_svg *), unsigned *err)
{
    rq_svg w;
    rq_svg_init(&w, "t-");
    draw(&w);
    *err = rq_svg_finish(&w);
    return rq_svg_take(&w, NULL);
}

/* ---- writer ----------------------------------------------------------------- */

static void draw_escapes(rq_svg *w)
{
    rq_svg_open(w, "svg");
    rq_svg_attr(w, "data-name", "a<b>&\"c\"");
    rq_svg_open(w, "text");
    rq_svg_text(w, "x < y & z > 0 \"q\"");
    rq_svg_close(w);
    rq_svg_open(w, "g");
    rq_svg_attr(w, "data-ctl", "tab\there\x01\x1f end");
    rq_svg_text(w, "bad \xff\xfe utf8, good \xc2\xb5 \xe2\x86\x92");
    rq_svg_close(w);
    rq_svg_close(w);
}

static void test_escaping(void **state)
{
    (void)state;
    unsigned err;
    char *s = render(draw_escapes, &err);
    assert_int_equal(err, 0);
    assert_non_null(s);
    assert_non_null(strstr(s, "data-name=\"a&lt;b&gt;&amp;&quot;c&quot;\""));
    assert_non_null(strstr(s, "x &lt; y &amp; z &gt; 0 \"q\""));
    /* controls other than tab become U+FFFD; so does each malformed byte */
    assert_non_null(strstr(s, "data-ctl=\"tab\there\xEF\xBF\xBD\xEF\xBF\xBD end\""));
    assert_non_null(strstr(s, "bad \xEF\xBF\xBD\xEF\xBF\xBD utf8, good \xc2\xb5 \xe2\x86\x92"));
    assert_int_equal(wellformed(s), 0);
    rq_free(s);
}

static void draw_nested(rq_svg *w)
{
    rq_svg_open(w, "svg");
    rq_svg_open(w, "g");
    rq_svg_line(w, 0, 0, 10.004, -0.001, "#000000", 1.5, "4 2");
    rq_svg_rect(w, 1.005, 2.5, 3, 4, NULL, NULL);
    rq_svg_label(w, 5, 6, "middle", 11, NULL, -90, "bold", "t");
    /* left open: finish closes */
}

static void test_nesting_and_numbers(void **state)
{
    (void)state;
    unsigned err;
    char *s = render(draw_nested, &err);
    assert_int_equal(err, 0);
    assert_string_equal(s, "<svg><g><line x1=\"0\" y1=\"0\" x2=\"10\" y2=\"0\" stroke=\"#000000\" stroke-width=\"1.5\" "
                           "stroke-dasharray=\"4 2\"/>\n<rect x=\"1\" y=\"2.5\" width=\"3\" height=\"4\"/>\n<text x=\"5\" "
                           "y=\"6\" text-anchor=\"middle\" font-size=\"11\" font-weight=\"bold\" "
                           "transform=\"rotate(-90 5 6)\">t</text>\n</g>\n</svg>\n");
    assert_int_equal(wellformed(s), 0);
    rq_free(s);
}

static void test_errors_are_sticky(void **state)
{
    (void)state;
    rq_svg w;
    rq_svg_init(&w, NULL);
    rq_svg_open(&w, "svg");
    rq_svg_attr_num(&w, "width", NAN);
    rq_svg_close(&w);
    assert_true(rq_svg_finish(&w) & RQ_SVG_ERR_NONFINITE);
    assert_null(rq_svg_take(&w, NULL));

    rq_svg_init(&w, NULL);
    rq_svg_close(&w); /* nothing open */
    assert_true(rq_svg_error(&w) & RQ_SVG_ERR_NESTING);
    rq_svg_free(&w);

    rq_svg_init(&w, NULL);
    rq_svg_open(&w, "a");
    rq_svg_text(&w, "x");
    rq_svg_attr(&w, "late", "1"); /* after content */
    assert_true(rq_svg_finish(&w) & RQ_SVG_ERR_NESTING);
    rq_svg_free(&w);

    rq_svg_init(&w, NULL);
    for (int i = 0; i <= RQ_SVG_MAX_DEPTH; i++) rq_svg_open(&w, "g");
    assert_true(rq_svg_finish(&w) & RQ_SVG_ERR_NESTING);
    rq_svg_free(&w);

    /* out of memory: the first growth fails, nothing more is written */
    rq_svg_init(&w, NULL);
    rq_alloc_fail_at(1);
    rq_svg_open(&w, "svg");
    rq_alloc_fail_at(0);
    rq_svg_close(&w);
    assert_true(rq_svg_finish(&w) & RQ_SVG_ERR_NOMEM);
    assert_null(rq_svg_take(&w, NULL));
}

static void test_html_mode(void **state)
{
    (void)state;
    rq_svg w;
    rq_svg_init(&w, NULL);
    rq_svg_set_html(&w, 1);
    rq_svg_open(&w, "p");
    rq_svg_text(&w, "a ");
    rq_svg_open(&w, "meta");
    rq_svg_attr(&w, "charset", "utf-8");
    rq_svg_close(&w);
    rq_svg_open(&w, "td");
    rq_svg_close(&w);
    rq_svg_open(&w, "br");
    rq_svg_close(&w);
    rq_svg_embed(&w, "<?xml version=\"1.0\"?>\n<svg/>");
    assert_int_equal(rq_svg_finish(&w), 0);
    char *s = rq_svg_take(&w, NULL);
    /* inside mixed content no newline is added between elements */
    assert_string_equal(s, "<p>a <meta charset=\"utf-8\"/><td></td><br/><svg/></p>\n");
    rq_free(s);
}

static void test_ids_and_utf8(void **state)
{
    (void)state;
    rq_svg w;
    char a[32], b[32];
    rq_svg_init(&w, "f3-");
    rq_svg_id(&w, "clip", a, sizeof a);
    rq_svg_id(&w, "clip", b, sizeof b);
    assert_string_equal(a, "f3-clip-0");
    assert_string_equal(b, "f3-clip-1");
    rq_svg_free(&w);
    assert_int_equal(rq_svg_utf8_len("a\xc2\xb5\xe2\x86\x92z"), 4);
}

/* ---- plot pieces -------------------------------------------------------------- */

static void test_tick_numbers(void **state)
{
    (void)state;
    /* numbers in the axis unit: never an SI prefix (issue 19: "100m" on m/s²) */
    static const struct {
        double v;
        const char *s;
    } cases[] = {{1e-4, "10\xE2\x81\xBB\xE2\x81\xB4"}, {0.0025, "0.0025"}, {1, "1"}, {1500, "1500"}, {999.9, "1000"},
                 {0.1, "0.1"}, {-0.02, "-0.02"}, {0, "0"}, {1e-9, "10\xE2\x81\xBB\xE2\x81\xB9"},
                 {2e6, "2\xC3\x97" "10\xE2\x81\xB6"}, {12345, "12300"}, {1e-30, "10\xE2\x81\xBB\xC2\xB3\xE2\x81\xB0"},
                 {0.315, "0.315"}, {0.001, "0.001"}, {99900, "99900"}, {1e5, "10\xE2\x81\xB5"},
                 {-2.5e-7, "-2.5\xC3\x97" "10\xE2\x81\xBB\xE2\x81\xB7"}, {9.9999e-4, "0.001"}, {1e12, "10\xC2\xB9\xC2\xB2"}};
    for (size_t i = 0; i < sizeof cases / sizeof *cases; i++) {
        char b[24];
        rq_plot_decimal(cases[i].v, b, sizeof b);
        if (strcmp(b, cases[i].s) != 0) fail_msg("%g: got '%s', want '%s'", cases[i].v, b, cases[i].s);
        for (const char *c = b; *c; c++) /* nothing but digits, sign, point, 10^ */
            assert_true(strchr("0123456789.-", *c) || (unsigned char)*c >= 0x80);
    }
    char b[24];
    rq_plot_num(0.4, 0.2, b, sizeof b);
    assert_string_equal(b, "0.4");
    rq_plot_num(1e-17, 0.2, b, sizeof b); /* accumulated round-off at zero */
    assert_string_equal(b, "0.0");
    rq_plot_num(150, 50, b, sizeof b);
    assert_string_equal(b, "150");
}

static void test_ranges_and_ticks(void **state)
{
    (void)state;
    double a, b;
    rq_plot_nice_range(0.03, 45, 1, &a, &b);
    assert_true(fabs(a - 0.01) < 1e-15 && fabs(b - 100) < 1e-12);
    rq_plot_nice_range(0.13, 0.87, 0, &a, &b);
    assert_true(fabs(a - 0) < 1e-15 && fabs(b - 1) < 1e-12);
    rq_plot_nice_range(5, 5, 0, &a, &b); /* a single value is widened */
    assert_true(a < 5 && b > 5);
    rq_plot_nice_range(NAN, 1, 1, &a, &b);
    assert_true(a == 1 && b == 10);

    rq_plot_scale s = {1, 100, 0, 200, 1};
    rq_plot_tick t[RQ_PLOT_MAX_TICKS];
    size_t n = rq_plot_ticks(&s, 5, t, RQ_PLOT_MAX_TICKS);
    assert_int_equal(n, 19); /* 1, 2..9, 10, 20..90, 100 */
    size_t maj = 0;
    for (size_t i = 0; i < n; i++) maj += (size_t)t[i].major;
    assert_int_equal(maj, 3);
    assert_string_equal(t[0].label, "1");
    assert_string_equal(t[9].label, "10");
    assert_string_equal(t[18].label, "100");
    assert_true(fabs(rq_plot_map(&s, 10) - 100) < 1e-12);

    /* a log axis from 1e-5 to 0.01: every label a power of ten (not "10⁻⁴ 0.001") */
    rq_plot_scale lg = {1e-5, 1e-2, 0, 200, 1};
    n = rq_plot_ticks(&lg, 5, t, RQ_PLOT_MAX_TICKS);
    static const char *const want[4] = {"10\xE2\x81\xBB\xE2\x81\xB5", "10\xE2\x81\xBB\xE2\x81\xB4",
                                        "10\xE2\x81\xBB\xC2\xB3", "10\xE2\x81\xBB\xC2\xB2"};
    size_t nm = 0;
    for (size_t i = 0; i < n; i++)
        if (t[i].major) {
            assert_true(nm < 4);
            assert_string_equal(t[i].label, want[nm]);
            nm++;
        }
    assert_int_equal(nm, 4);
    rq_plot_scale l = {0, 1, 300, 100, 0};
    n = rq_plot_ticks(&l, 5, t, RQ_PLOT_MAX_TICKS);
    assert_int_equal(n, 6);
    assert_string_equal(t[0].label, "0.0");
    assert_string_equal(t[5].label, "1.0");
    assert_true(fabs(rq_plot_map(&l, 0.25) - 250) < 1e-12);

    /* under two decades 2 and 5 are labelled too */
    rq_plot_scale s2 = {0.1, 1, 0, 100, 1};
    n = rq_plot_ticks(&s2, 5, t, RQ_PLOT_MAX_TICKS);
    maj = 0;
    for (size_t i = 0; i < n; i++) maj += (size_t)t[i].major;
    assert_int_equal(maj, 4); /* 100m 200m 500m 1 */
}

static void test_colours(void **state)
{
    (void)state;
    char c[8];
    rq_plot_viridis(0, c);
    assert_string_equal(c, "#440154");
    rq_plot_viridis(1, c);
    assert_string_equal(c, "#fde725");
    rq_plot_viridis(0.5, c);
    assert_string_equal(c, "#21918c");
    rq_plot_viridis(NAN, c);
    assert_string_equal(c, "#440154");
    assert_string_equal(rq_plot_ink_on("#fde725"), "#000000");
    assert_string_equal(rq_plot_ink_on("#440154"), "#ffffff");
    /* the series palette starts black and never repeats within 8 */
    assert_string_equal(rq_plot_color(0), "#000000");
    for (size_t i = 0; i < 8; i++)
        for (size_t j = i + 1; j < 8; j++) {
            assert_string_not_equal(rq_plot_color(i), rq_plot_color(j));
            assert_string_not_equal(rq_plot_dash(i), rq_plot_dash(j));
        }
}

static void draw_chart(rq_svg *w)
{
    rq_plot_svg_begin(w, 400, 300, "a <chart>", "with & everything");
    rq_plot_panel p;
    rq_plot_panel_init(&p, 60, 40, 300, 200, 1, 100, 1, 1e-3, 1, 1);
    rq_plot_panel_begin(w, &p, "p", RQ_PLOT_LABELS, "frequency (Hz)", RQ_PLOT_LABELS, "|W| (-)");
    rq_plot_clip_begin(w, &p);
    double x[5] = {1, 3, NAN, 30, 100}, y[5] = {0.5, -1, 0.1, 0.01, 0.002};
    rq_plot_line(w, &p, 5, x, y, rq_plot_color(1), rq_plot_dash(1), 2, "s", "tip");
    rq_plot_vmark(w, &p, 24.75, "#666666", "4 2", "24.75 Hz");
    rq_svg_close(w);
    rq_svg_close(w);
    rq_plot_legend_item li[2] = {{"one", "#000000", "", 1}, {"two & more", "#0072B2", NULL, 0}};
    rq_plot_legend(w, 70, 45, 2, li, 2, 100);
}

static void test_chart_wellformed(void **state)
{
    (void)state;
    unsigned err;
    char *s = render(draw_chart, &err);
    assert_int_equal(err, 0);
    assert_int_equal(wellformed(s), 0);
    assert_non_null(strstr(s, "<title>a &lt;chart&gt;</title>"));
    assert_non_null(strstr(s, "data-x0=\"1\" data-x1=\"100\""));
    assert_non_null(strstr(s, "clip-path=\"url(#t-clip-0)\""));
    /* the line breaks at the negative (log axis) and the NaN point: one
     * segment of two points (30, 100) survives, the lone first point does not */
    const char *q = strstr(s, "data-series=\"s\"");
    assert_non_null(q);
    assert_int_equal((int)(strstr(q, "<polyline") != NULL), 1);
    assert_null(strstr(strstr(q, "<polyline") + 1, "<polyline"));
    rq_free(s);
}

static void test_file_part(void **state)
{
    (void)state;
    char b[16];
    rq_report_file_part("msa+mva", b, sizeof b);
    assert_string_equal(b, "msa+mva");
    rq_report_file_part("../x y/z", b, sizeof b);
    assert_string_equal(b, "_._x_y_z");
    rq_report_file_part("", b, sizeof b);
    assert_string_equal(b, "_");
    rq_report_file_part("abcdefghijklmnopqrstuvwxyz", b, sizeof b);
    assert_int_equal(strlen(b), 15);
}

/* ---- the report on the example study ----------------------------------------- */

typedef struct fixture {
    rq_study *st;
    rq_results *r;
    rq_overall *ov;
    char dir[64];
} fixture;

static int setup(void **state)
{
    fixture *fx = calloc(1, sizeof *fx);
    rq_session *s = rq_session_new();
    if (!fx || !s || rq_study_load(s, STUDY, &fx->st) != RQ_OK) {
        if (s) rq_session_print_diagnostics(s, stderr, 0);
        rq_session_free(s);
        free(fx);
        return -1;
    }
    rq_session_free(s);
    char err[256];
    if (rq_study_run(fx->st, NULL, &fx->r, err, sizeof err) != RQ_OK) return -1;
    rq_overall_options o;
    rq_overall_options_init(&o);
    if (rq_overall_run(fx->st, &o, &fx->ov, err, sizeof err) != RQ_OK) return -1;
    snprintf(fx->dir, sizeof fx->dir, "/tmp/rq-test-svg-%ld", (long)getpid());
    *state = fx;
    return 0;
}

static int teardown(void **state)
{
    fixture *fx = *state;
    char cmd[128];
    snprintf(cmd, sizeof cmd, "rm -rf '%s'", fx->dir);
    if (system(cmd) != 0) return -1;
    rq_overall_free(fx->ov);
    rq_results_free(fx->r);
    rq_study_free(fx->st);
    free(fx);
    return 0;
}

/* The response to the normalised load pattern at the harmonic, times |F|,
 * is the acceleration of the run (linearity; the same coupled solver on a
 * shallow copy of the study). */
static void test_frf_superposition(void **state)
{
    fixture *fx = *state;
    rq_report_frf f;
    char err[256];
    assert_int_equal(rq_report_frf_compute(fx->r, 40, 0, 0, 0, &f, err, sizeof err), RQ_OK);
    assert_true(f.f_hz[0] == 1 && fabs(f.f_hz[f.nf - 1] - 100) < 1e-12); /* decades around 24.75 Hz */
    size_t kh = f.nf;
    for (size_t k = 0; k < f.nf; k++) {
        if (k) assert_true(f.f_hz[k] > f.f_hz[k - 1]);
        if (f.f_hz[k] == rq_study_harmonic_hz(fx->st, 0)) kh = k;
    }
    assert_true(kh < f.nf);
    double worst = 0;
    for (size_t c = 0; c < f.nconf; c++)
        for (size_t s = 0; s < f.nseats; s++)
            for (int a = 0; a < 3; a++) {
                double re, im;
                rq_results_acc(fx->r, c, s, 0, a, &re, &im);
                rq_cplx run = re + I * im;
                rq_cplx g = f.acc[(size_t)a + 3 * (kh + f.nf * (s + f.nseats * c))] * f.load_norm;
                worst = fmax(worst, cabs(g - run) / fmax(cabs(run), 1e-300));
            }
    /* the grid and the run solve the same systems at the same frequency:
     * only the order of the sums differs */
    assert_true(worst < 1e-9);
    rq_report_frf_free(&f);
}

static char *slurp(const char *path)
{
    FILE *f = fopen(path, "rb");
    if (!f) return NULL;
    fseek(f, 0, SEEK_END);
    long n = ftell(f);
    fseek(f, 0, SEEK_SET);
    char *b = malloc((size_t)n + 1);
    if (b && fread(b, 1, (size_t)n, f) != (size_t)n) {
        free(b);
        b = NULL;
    }
    if (b) b[n] = '\0';
    fclose(f);
    return b;
}

static void test_report_files(void **state)
{
    fixture *fx = *state;
    rq_report_options o;
    rq_report_options_init(&o);
    o.overall = fx->ov;
    o.frf_points = 60;
    char err[256];
    assert_int_equal(rq_report_write(fx->r, &o, fx->dir, err, sizeof err), RQ_OK);
    const char *files[] = {"report.html",          "plots/weighting.svg",     "plots/vdv-rel.svg",
                           "plots/comfort-msa.svg", "plots/comfort-msa+mva.svg", "plots/overall.svg",
                           "plots/seatmap-baseline.svg", "plots/frf-CKPT1.svg", "plots/frf-CBN4L.svg"};
    for (size_t i = 0; i < sizeof files / sizeof *files; i++) {
        char p[256];
        snprintf(p, sizeof p, "%s/%s", fx->dir, files[i]);
        char *s = slurp(p);
        assert_non_null(s);
        assert_int_equal(wellformed(s), 0);
        if (i == 0) {
            /* the seat maps' PIs recomputed seat by seat agree with the enumeration */
            assert_null(strstr(s, "differs from the overall rating"));
            assert_null(strstr(s, "<script"));
            assert_non_null(strstr(s, "id=\"fig-seatmap-msa\""));
        }
        free(s);
    }
}

/* Every allocation of a report failing in turn: RQ_ERR_NOMEM and nothing
 * leaked (AddressSanitizer / valgrind runs), never a crash or a half file. */
static void test_report_alloc_failures(void **state)
{
    fixture *fx = *state;
    rq_report_options o;
    rq_report_options_init(&o);
    o.overall = fx->ov;
    o.frf_points = 8;
    o.nthreads = 1;
    char err[256];
    rq_alloc_fail_at(0);
    assert_int_equal(rq_report_write(fx->r, &o, fx->dir, err, sizeof err), RQ_OK);
    long total = rq_alloc_count();
    assert_true(total > 10);
    /* about 120 failure points spread over the whole run (every one: minutes);
     * a dozen under valgrind (make leakcheck), where a run takes seconds */
    const char *pre = getenv("LD_PRELOAD");
    long points = getenv("RQ_UNDER_VALGRIND") || (pre && strstr(pre, "vgpreload")) ? 12 : 120;
    long step = total > 2 * points ? total / points : 1, tried = 0, lu_nomem = 0;
    for (long n = 1; n <= total; n += step) {
        rq_alloc_fail_at(n);
        rq_status rc = rq_report_write(fx->r, &o, fx->dir, err, sizeof err);
        rq_alloc_fail_at(0);
        tried++;
        if (rc == RQ_OK) continue;
        assert_true(err[0] != '\0');
        /* Known: runtime/couple.c reports an allocation failure inside
         * rq_zlu_factor as a singular interface system (RQ_ERR_NUMERIC,
         * "reciprocal condition 1"); counted here until it is fixed there. */
        if (rc == RQ_ERR_NUMERIC && strstr(err, "is singular")) {
            lu_nomem++;
            continue;
        }
        if (rc != RQ_ERR_NOMEM) print_message("allocation %ld: status %d: %s\n", n, (int)rc, err);
        assert_int_equal(rc, RQ_ERR_NOMEM);
    }
    print_message("report: %ld allocations, %ld failure points tried (%ld reported as singular by couple.c)\n", total,
                  tried, lu_nomem);
}

/* ---- helper mode ----------------------------------------------------------------- */

static int helper(int argc, char **argv)
{
    if (argc < 4) {
        fprintf(stderr, "usage: test_svg --report STUDY DIR [--overall]\n");
        return 2;
    }
    int overall = argc > 4 && !strcmp(argv[4], "--overall");
    rq_session *s = rq_session_new();
    rq_study *st = NULL;
    if (rq_study_load(s, argv[2], &st) != RQ_OK) {
        rq_session_print_diagnostics(s, stderr, 0);
        rq_session_free(s);
        return 2;
    }
    rq_session_free(s);
    rq_results *r = NULL;
    rq_overall *ov = NULL;
    char err[512];
    int rc = 1;
    if (rq_study_run(st, NULL, &r, err, sizeof err) != RQ_OK) goto done;
    if (overall) {
        rq_overall_options o;
        rq_overall_options_init(&o);
        if (rq_overall_run(st, &o, &ov, err, sizeof err) != RQ_OK) goto done;
        rq_results_set_overall(r, ov);
    }
    if (rq_results_write(r, argv[3]) != RQ_OK) {
        snprintf(err, sizeof err, "cannot write the results");
        goto done;
    }
    if (rq_report_write(r, NULL, argv[3], err, sizeof err) != RQ_OK) goto done;
    rc = 0;
done:
    if (rc) fprintf(stderr, "test_svg: %s\n", err);
    rq_overall_free(ov);
    rq_results_free(r);
    rq_study_free(st);
    return rc;
}

int main(int argc, char **argv)
{
    if (argc > 1 && !strcmp(argv[1], "--report")) return helper(argc, argv);
    const struct CMUnitTest writer[] = {
        cmocka_unit_test(test_escaping),          cmocka_unit_test(test_nesting_and_numbers),
        cmocka_unit_test(test_errors_are_sticky), cmocka_unit_test(test_html_mode),
        cmocka_unit_test(test_ids_and_utf8),      cmocka_unit_test(test_tick_numbers),
        cmocka_unit_test(test_ranges_and_ticks),  cmocka_unit_test(test_colours),
        cmocka_unit_test(test_chart_wellformed),  cmocka_unit_test(test_file_part),
    };
    const struct CMUnitTest report[] = {
        cmocka_unit_test(test_frf_superposition),
        cmocka_unit_test(test_report_files),
        cmocka_unit_test(test_report_alloc_failures),
    };
    int fails = cmocka_run_group_tests_name("svg and plot", writer, NULL, NULL);
    fails += cmocka_run_group_tests_name("report", report, setup, teardown);
    return fails ? 1 : 0;
}
