/*
 * test_plant_param.c — parametric plants (compiler/plant_param.c).
 *
 * The weights against independent references: linear against the affine
 * formula, the not-a-knot spline against the Lagrange cubic (four knots,
 * where the spline is that cubic) and against a piecewise-cubic solve
 * written here from the spline's defining conditions (interpolation, C1, C2,
 * not-a-knot third derivatives) on a non-uniform grid.  Then whole plants
 * from YAML: families of models affine (linear), cubic (cubic) and bilinear
 * (2-D linear) in the scheduling variables are reproduced exactly between
 * the grid points, a grid point returns its model bit for bit (negative
 * zero included), the order of points: does not change a bit, and every
 * allocation failure unwinds to RQ_ERR_NOMEM.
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

#include "front.h"
#include "mem.h"
#include "plant.h"
#include "plant_param.h"
#include "studyc.h"

/* ---- weights ------------------------------------------------------------- */

static void test_linear_weights(void **state)
{
    (void)state;
    const double x[4] = {0, 40, 80, 150};
    double w[4];
    const double q[5] = {0, 13.25, 40, 99.9, 150};
    for (int k = 0; k < 5; k++) {
        assert_int_equal(rq_interp_weights(RQ_INTERP_LINEAR, 4, x, q[k], w), 0);
        /* the affine data 3 - 0.7 x and the constant 1 */
        double y = 0, one = 0;
        for (int i = 0; i < 4; i++) y += w[i] * (3 - 0.7 * x[i]), one += w[i];
        assert_true(fabs(y - (3 - 0.7 * q[k])) <= 1e-14 * 105);
        assert_true(fabs(one - 1) <= 2e-16);
    }
    /* a knot: exactly e_j */
    assert_int_equal(rq_interp_weights(RQ_INTERP_LINEAR, 4, x, 80, w), 0);
    assert_true(w[0] == 0 && w[1] == 0 && w[2] == 1 && w[3] == 0);
    /* outside, too few */
    assert_int_equal(rq_interp_weights(RQ_INTERP_LINEAR, 4, x, -1e-9, w), -1);
    assert_int_equal(rq_interp_weights(RQ_INTERP_LINEAR, 4, x, 150.5, w), -1);
    assert_int_equal(rq_interp_weights(RQ_INTERP_LINEAR, 1, x, 0, w), -1);
    assert_int_equal(rq_interp_weights(RQ_INTERP_CUBIC, 3, x, 10, w), -1);
    assert_int_equal(rq_interp_weights(RQ_INTERP_LINEAR, 4, x, NAN, w), -1);
}

/* With four knots the not-a-knot spline is the cubic through them: its
 * weights are the Lagrange basis polynomials. */
static void test_cubic_four_knots_lagrange(void **state)
{
    (void)state;
    const double x[4] = {-1, 0.5, 2, 7};
    double w[4];
    for (double q = -1; q <= 7; q += 0.37) {
        assert_int_equal(rq_interp_weights(RQ_INTERP_CUBIC, 4, x, q, w), 0);
        for (int i = 0; i < 4; i++) {
            double l = 1;
            for (int j = 0; j < 4; j++)
                if (j != i) l *= (q - x[j]) / (x[i] - x[j]);
            assert_true(fabs(w[i] - l) <= 1e-13);
        }
    }
}

/* The reference spline: on each interval c0 + c1 t + c2 t^2 + c3 t^3 with
 * t = x - x_i, the 4(n-1) coefficients from interpolation at both ends,
 * continuity of S' and S'' at interior knots, and c3 equal on the first two
 * and the last two intervals; dense Gaussian elimination, partial pivoting. */
static double ref_spline(size_t n, const double *x, const double *y, double q)
{
    size_t N = 4 * (n - 1), r = 0;
    double *M = calloc(N * (N + 1), sizeof *M); /* row-major, augmented */
    assert_non_null(M);
#define E(i, j) M[(i) * (N + 1) + (j)]
    for (size_t i = 0; i + 1 < n; i++) {
        double h = x[i + 1] - x[i];
        E(r, 4 * i) = 1, E(r, N) = y[i], r++;
        E(r, 4 * i) = 1, E(r, 4 * i + 1) = h, E(r, 4 * i + 2) = h * h, E(r, 4 * i + 3) = h * h * h, E(r, N) = y[i + 1], r++;
        if (i + 2 < n) {
            E(r, 4 * i + 1) = 1, E(r, 4 * i + 2) = 2 * h, E(r, 4 * i + 3) = 3 * h * h, E(r, 4 * i + 5) = -1, r++;
            E(r, 4 * i + 2) = 2, E(r, 4 * i + 3) = 6 * h, E(r, 4 * i + 6) = -2, r++;
        }
    }
    E(r, 3) = 1, E(r, 7) = -1, r++;
    E(r, 4 * (n - 3) + 3) = 1, E(r, 4 * (n - 2) + 3) = -1, r++;
    assert_int_equal(r, N);
    for (size_t c = 0; c < N; c++) {
        size_t p = c;
        for (size_t i = c + 1; i < N; i++)
            if (fabs(E(i, c)) > fabs(E(p, c))) p = i;
        for (size_t j = 0; j <= N; j++) {
            double t = E(c, j);
            E(c, j) = E(p, j), E(p, j) = t;
        }
        for (size_t i = c + 1; i < N; i++) {
            double f = E(i, c) / E(c, c);
            for (size_t j = c; j <= N; j++) E(i, j) -= f * E(c, j);
        }
    }
    for (size_t c = N; c-- > 0;) {
        for (size_t j = c + 1; j < N; j++) E(c, N) -= E(c, j) * E(j, N);
        E(c, N) /= E(c, c);
    }
    size_t k = 0;
    while (k + 2 < n && q > x[k + 1]) k++;
    double t = q - x[k];
    double v = E(4 * k, N) + t * (E(4 * k + 1, N) + t * (E(4 * k + 2, N) + t * E(4 * k + 3, N)));
#undef E
    free(M);
    return v;
}

static void test_cubic_against_reference(void **state)
{
    (void)state;
    double x[40], y[40], w[40];
    const size_t sizes[3] = {5, 7, 40};
    for (int c = 0; c < 3; c++) { /* non-uniform grids: steps of 10 to 40 */
        size_t n = sizes[c];
        x[0] = 0;
        for (size_t i = 1; i < n; i++) x[i] = x[i - 1] + 10 + 30 * fabs(sin(3.7 * (double)i));
        for (size_t i = 0; i < n; i++) y[i] = sin(x[i] / 30) + 0.01 * x[i];
        for (double q = 0; q <= x[n - 1]; q += x[n - 1] / 53) {
            assert_int_equal(rq_interp_weights(RQ_INTERP_CUBIC, n, x, q, w), 0);
            double v = 0;
            for (size_t i = 0; i < n; i++) v += w[i] * y[i];
            assert_true(fabs(v - ref_spline(n, x, y, q)) <= 1e-12 * (1 + 0.01 * x[n - 1]));
        }
        /* a cubic polynomial is reproduced (the spline's exactness) */
        for (size_t i = 0; i < n; i++) y[i] = 2 - 0.3 * x[i] + 1e-3 * x[i] * x[i] - 2e-6 * x[i] * x[i] * x[i];
        double scale = 0;
        for (size_t i = 0; i < n; i++) scale = fmax(scale, fabs(y[i]));
        for (double q = 0; q <= x[n - 1]; q += x[n - 1] / 41) {
            assert_int_equal(rq_interp_weights(RQ_INTERP_CUBIC, n, x, q, w), 0);
            double v = 0;
            for (size_t i = 0; i < n; i++) v += w[i] * y[i];
            double want = 2 - 0.3 * q + 1e-3 * q * q - 2e-6 * q * q * q;
            assert_true(fabs(v - want) <= 1e-12 * scale);
        }
        assert_int_equal(rq_interp_weights(RQ_INTERP_CUBIC, n, x, x[3], w), 0);
        for (size_t i = 0; i < n; i++) assert_true(w[i] == (i == 3 ? 1.0 : 0.0));
    }
}

/* ---- plants from YAML ------------------------------------------------------ */

enum { NS = 3, NI = 2, NO = 2 };

typedef struct model {
    double A[NS * NS], B[NS * NI], C[NO * NS], D[NO * NI]; /* column-major */
} model;

/* A coefficient matrix of the family, deterministic and dense. */
static double coef(int term, int mat, size_t i, size_t j)
{
    return sin(1.3 * (double)term + 2.1 * mat + 0.7 * (double)i + 1.9 * (double)j + 0.5) * (term ? 1.0 : 10.0);
}

/* model = sum over terms of f_term * coefficient matrices */
static void family(model *m, const double *f, int nterms)
{
    size_t rows[4] = {NS, NS, NO, NO}, cols[4] = {NS, NI, NS, NI};
    double *dst[4] = {m->A, m->B, m->C, m->D};
    for (int k = 0; k < 4; k++)
        for (size_t j = 0; j < cols[k]; j++)
            for (size_t i = 0; i < rows[k]; i++) {
                double v = 0;
                for (int t = 0; t < nterms; t++) v += f[t] * coef(t, k, i, j);
                dst[k][i + j * rows[k]] = v;
            }
}

static size_t put_matrix(char *b, size_t cap, const char *name, const double *v, size_t rows, size_t cols)
{
    size_t len = (size_t)snprintf(b, cap, "%s: [", name);
    for (size_t i = 0; i < rows; i++) {
        len += (size_t)snprintf(b + len, cap - len, "%s[", i ? ", " : "");
        for (size_t j = 0; j < cols; j++)
            len += (size_t)snprintf(b + len, cap - len, v[i + j * rows] == 0 && signbit(v[i + j * rows]) ? "%s-0.0" : "%s%.17g",
                                    j ? ", " : "", v[i + j * rows]); /* "-0" would be the integer 0 */
        len += (size_t)snprintf(b + len, cap - len, "]");
    }
    return len + (size_t)snprintf(b + len, cap - len, "]");
}

/* A plant document: grid and at given as YAML text, one point per model. */
static char *plant_text(const char *method, const char *grid, const char *at, size_t npts, const char *const *where,
                        const model *ms)
{
    size_t cap = 200000, len = 0;
    char *b = malloc(cap);
    assert_non_null(b);
    len += (size_t)snprintf(b + len, cap - len,
                            "rideq: 1\nkind: plant\nname: t\nsource:\n  parametric:\n    method: %s\n    grid: %s\n"
                            "    at: %s\n    points:\n",
                            method, grid, at);
    for (size_t p = 0; p < npts; p++) {
        len += (size_t)snprintf(b + len, cap - len, "      - {%s, statespace: {", where[p]);
        len += put_matrix(b + len, cap - len, "A", ms[p].A, NS, NS);
        len += (size_t)snprintf(b + len, cap - len, ", ");
        len += put_matrix(b + len, cap - len, "B", ms[p].B, NS, NI);
        len += (size_t)snprintf(b + len, cap - len, ", ");
        len += put_matrix(b + len, cap - len, "C", ms[p].C, NO, NS);
        len += (size_t)snprintf(b + len, cap - len, ", ");
        len += put_matrix(b + len, cap - len, "D", ms[p].D, NO, NI);
        len += (size_t)snprintf(b + len, cap - len, "}}\n");
    }
    snprintf(b + len, cap - len, "inputs: [f1, f2]\noutputs: [y1, {name: y2, quantity: acceleration}]\n");
    return b;
}

static const char *write_tmp(const char *text)
{
    static char path[64];
    snprintf(path, sizeof path, "/tmp/rq-plant-param-XXXXXX");
    int fd = mkstemp(path);
    assert_true(fd >= 0);
    size_t n = strlen(text);
    assert_int_equal(write(fd, text, n), (ssize_t)n);
    close(fd);
    return path;
}

static rq_plant *load(const char *text)
{
    const char *path = write_tmp(text);
    rq_session *s = rq_session_new();
    rq_plant *p = NULL;
    rq_status st = rq_plant_load(s, path, rq_nospan, &p);
    if (st != RQ_OK || rq_session_warning_count(s)) rq_session_print_diagnostics(s, stderr, 0);
    assert_int_equal(st, RQ_OK);
    rq_session_free(s);
    unlink(path);
    assert_non_null(p);
    assert_int_equal(p->form, RQ_PLANT_SS);
    assert_int_equal(p->n, NS);
    assert_int_equal(p->m, NI);
    assert_int_equal(p->p, NO);
    return p;
}

/* largest |got - want| / (largest |want|) over the four matrices */
static double model_err(const rq_plant *p, const model *want)
{
    const double *got[4] = {p->A, p->B, p->C, p->D}, *ref[4] = {want->A, want->B, want->C, want->D};
    size_t len[4] = {NS * NS, NS * NI, NO * NS, NO * NI};
    double e = 0, scale = 0;
    for (int k = 0; k < 4; k++)
        for (size_t i = 0; i < len[k]; i++) {
            e = fmax(e, fabs(got[k][i] - ref[k][i]));
            scale = fmax(scale, fabs(ref[k][i]));
        }
    return e / scale;
}

static void test_linear_affine_family(void **state)
{
    (void)state;
    const double v[3] = {0, 40, 150};
    model ms[3], want;
    const char *where[3] = {"airspeed: 0", "airspeed: 40", "airspeed: 150"};
    for (int i = 0; i < 3; i++) family(&ms[i], (double[]){1, v[i] / 50}, 2);
    family(&want, (double[]){1, 97.3 / 50}, 2);
    char *t = plant_text("linear", "{airspeed: [0, 40, 150]}", "{airspeed: 97.3}", 3, where, ms);
    rq_plant *p = load(t);
    double e = model_err(p, &want);
    assert_true(e <= 1e-14);
    assert_string_equal(p->in_name[1], "f2");
    assert_int_equal(p->out_order[1], 2);
    rq_plant_free(p);
    free(t);
}

static void test_cubic_family(void **state)
{
    (void)state;
    const double v[5] = {0, 40, 80, 120, 150};
    model ms[5], want;
    const char *where[5] = {"V: 0", "V: 40", "V: 80", "V: 120", "V: 150"};
    for (int i = 0; i < 5; i++) {
        double u = v[i] / 100;
        family(&ms[i], (double[]){1, u, u * u, u * u * u}, 4);
    }
    for (double q = 3; q < 150; q += 23.3) {
        double u = q / 100;
        family(&want, (double[]){1, u, u * u, u * u * u}, 4);
        char at[64];
        snprintf(at, sizeof at, "{V: %.17g}", q);
        char *t = plant_text("cubic", "{V: [0, 40, 80, 120, 150]}", at, 5, where, ms);
        rq_plant *p = load(t);
        assert_true(model_err(p, &want) <= 1e-13);
        rq_plant_free(p);
        /* linear on the same data is not exact (the test can fail) */
        free(t);
        t = plant_text("linear", "{V: [0, 40, 80, 120, 150]}", at, 5, where, ms);
        p = load(t);
        assert_true(model_err(p, &want) > 1e-4);
        rq_plant_free(p);
        free(t);
    }
}

static void test_grid_point_bitwise(void **state)
{
    (void)state;
    model ms[4];
    const char *where[4] = {"V: 0", "V: 40", "V: 80", "V: 120"};
    for (int i = 0; i < 4; i++) family(&ms[i], (double[]){1, i * 0.4, i * i * 0.1}, 3);
    ms[1].A[4] = -0.0; /* a negative zero survives */
    ms[1].D[1] = 1e-300;
    const char *methods[2] = {"linear", "cubic"};
    for (int k = 0; k < 2; k++) {
        char *t = plant_text(methods[k], "{V: [0, 40, 80, 120]}", "{V: 40}", 4, where, ms);
        rq_plant *p = load(t);
        assert_memory_equal(p->A, ms[1].A, sizeof ms[1].A);
        assert_memory_equal(p->B, ms[1].B, sizeof ms[1].B);
        assert_memory_equal(p->C, ms[1].C, sizeof ms[1].C);
        assert_memory_equal(p->D, ms[1].D, sizeof ms[1].D);
        assert_true(signbit(p->A[4]));
        rq_plant_free(p);
        free(t);
    }
}

/* 2-D: a family bilinear in (V, W) on a 3 x 4 grid, points in any order;
 * on a grid line (W = 6000) only that line's models count. */
static void test_bilinear_2d(void **state)
{
    (void)state;
    const double V[3] = {0, 60, 150}, W[4] = {4500, 5200, 6000, 6400};
    model ms[12];
    char labels[12][80];
    const char *where[12];
    size_t order[12] = {7, 0, 11, 3, 5, 1, 9, 2, 10, 4, 8, 6}; /* shuffled */
    for (size_t k = 0; k < 12; k++) {
        size_t f = order[k], i = f % 3, j = f / 3;
        double a = V[i] / 100, b = W[j] / 5000;
        family(&ms[k], (double[]){1, a, b, a * b}, 4);
        snprintf(labels[k], sizeof labels[k], "weight: %.17g, airspeed: %.17g", W[j], V[i]);
        where[k] = labels[k];
    }
    const double q[3][2] = {{23.5, 4800}, {149, 6399}, {90, 6000}};
    for (int c = 0; c < 3; c++) {
        model want;
        double a = q[c][0] / 100, b = q[c][1] / 5000;
        family(&want, (double[]){1, a, b, a * b}, 4);
        char at[96];
        snprintf(at, sizeof at, "{airspeed: %.17g, weight: %.17g}", q[c][0], q[c][1]);
        char *t = plant_text("linear", "{airspeed: [0, 60, 150], weight: [4500, 5200, 6000, 6400]}", at, 12, where, ms);
        rq_plant *p = load(t);
        assert_true(model_err(p, &want) <= 1e-14);
        rq_plant_free(p);
        free(t);
    }
}

/* The order of points: changes no bit of the result. */
static void test_point_order(void **state)
{
    (void)state;
    model ms[5], rev[5];
    const char *where[5] = {"V: 0", "V: 40", "V: 80", "V: 120", "V: 150"}, *wrev[5];
    for (int i = 0; i < 5; i++) family(&ms[i], (double[]){1, sin(i), cos(3 * i)}, 3);
    for (int i = 0; i < 5; i++) rev[i] = ms[4 - i], wrev[i] = where[4 - i];
    char *a = plant_text("cubic", "{V: [0, 40, 80, 120, 150]}", "{V: 71}", 5, where, ms);
    char *b = plant_text("cubic", "{V: [0, 40, 80, 120, 150]}", "{V: 71}", 5, wrev, rev);
    rq_plant *p = load(a), *r = load(b);
    assert_memory_equal(p->A, r->A, sizeof ms[0].A);
    assert_memory_equal(p->D, r->D, sizeof ms[0].D);
    rq_plant_free(p);
    rq_plant_free(r);
    free(a);
    free(b);
}

/* The operating point from the param of the variable's name. */
static void test_param_default(void **state)
{
    (void)state;
    model ms[2], want;
    const char *where[2] = {"V: 0", "V: 100"};
    family(&ms[0], (double[]){1, 0}, 2);
    family(&ms[1], (double[]){1, 1}, 2);
    family(&want, (double[]){1, 0.25}, 2);
    char *t = plant_text("linear", "{V: [0, 100]}", "{}", 2, where, ms);
    char *u = malloc(strlen(t) + 32);
    assert_non_null(u);
    const char *src = strstr(t, "source:");
    sprintf(u, "%.*sparams: {V: \"100/4\"}\n%s", (int)(src - t), t, src);
    rq_plant *p = load(u);
    assert_true(model_err(p, &want) <= 1e-15);
    rq_plant_free(p);
    free(t);
    free(u);
}

/* Every allocation failure returns RQ_ERR_NOMEM (and leaks nothing: the
 * sanitizer build checks). */
static void test_alloc_failures(void **state)
{
    (void)state;
    model ms[4];
    const char *where[4] = {"V: 0", "V: 40", "V: 80", "V: 120"};
    for (int i = 0; i < 4; i++) family(&ms[i], (double[]){1, i * 0.4}, 2);
    char *t = plant_text("cubic", "{V: [0, 40, 80, 120]}", "{V: 50}", 4, where, ms);
    const char *path = write_tmp(t);
    int ok = 0;
    for (long k = 1; k < 100000 && !ok; k++) {
        rq_session *s = rq_session_new();
        if (!s) continue;
        rq_plant *p = NULL;
        rq_alloc_fail_at(k);
        rq_status st = rq_plant_load(s, path, rq_nospan, &p);
        rq_alloc_fail_at(0);
        if (st == RQ_OK) {
            ok = 1;
            assert_non_null(p);
        } else {
            assert_int_equal(st, RQ_ERR_NOMEM);
            assert_null(p);
        }
        rq_plant_free(p);
        rq_session_free(s);
    }
    assert_true(ok);
    unlink(path);
    free(t);
}

int main(void)
{
    const struct CMUnitTest tests[] = {
        cmocka_unit_test(test_linear_weights),
        cmocka_unit_test(test_cubic_four_knots_lagrange),
        cmocka_unit_test(test_cubic_against_reference),
        cmocka_unit_test(test_linear_affine_family),
        cmocka_unit_test(test_cubic_family),
        cmocka_unit_test(test_grid_point_bitwise),
        cmocka_unit_test(test_bilinear_2d),
        cmocka_unit_test(test_point_order),
        cmocka_unit_test(test_param_default),
        cmocka_unit_test(test_alloc_failures),
    };
    return cmocka_run_group_tests(tests, NULL, NULL);
}
