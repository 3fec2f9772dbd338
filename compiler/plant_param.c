/*
 * plant_param.c — parametric plants (docs/studies.md, "Parametric plants").
 *
 * A plant given at several operating points, as MASST-like tools export it:
 * one state-space model (A, B, C, D) per point of a grid over one or two
 * scheduling variables (airspeed, gross weight, rotor speed), all in the
 * same state coordinates and with the plant's one list of inputs and
 * outputs.  The plant at the operating point the document asks for (`at:`,
 * or the params named like the variables, so that `plant.airspeed` in a
 * sweep and `use:` overrides move it) is the element-wise interpolant of
 * the models:
 *
 *   linear   piecewise linear in each variable (bilinear on a 2-D grid)
 *   cubic    the not-a-knot cubic spline in each variable (tensor product
 *            on a 2-D grid), C2 and exact for models cubic in the variable
 *
 * Every interpolant here is linear in the data, so the plant is
 * sum_ij w1_i w2_j M_ij with weights computed once per variable from the
 * grid alone; a model whose weight is zero is read (and checked) but not
 * added, and at a grid point the weights are exactly one and zero, which
 * returns that point's model bit for bit.  Outside the grid is an error:
 * a state-space model extrapolated element-wise has no meaning.
 *
 * Errors (all positioned): grid values that repeat or decrease, too few
 * values for the method, a point off the grid or given twice, a grid point
 * without a model, an operating point outside the grid, and models whose
 * state, input or output counts differ (both points named).
 */
#include <math.h>
#include <stdint.h>
#include <stdio.h>
#include <string.h>

#include "plant_param.h"

/* ---- interpolation weights ---------------------------------------------- */

size_t rq_interp_min_points(rq_interp method) { return method == RQ_INTERP_CUBIC ? 4 : 2; }

/* Solve M u = rhs in place (rhs becomes u) for an n x n matrix with at
 * most KL sub- and KU super-diagonals, by Gaussian elimination with
 * partial pivoting in band storage (the pivoting fills KL more upper
 * diagonals): row i keeps columns i-KL .. i+KL+KU.  O(n) time and memory.
 * -1 on a zero pivot. */
enum { KL = 2, KU = 2, BW = 2 * KL + KU + 1 };
#define BAND(b, i, c) ((b)[(i) * BW + (size_t)((c) + KL - (i))])

static int solve_band(size_t n, double *b, double *rhs)
{
    for (size_t c = 0; c < n; c++) {
        size_t last = c + KL < n - 1 ? c + KL : n - 1, right = c + KL + KU < n - 1 ? c + KL + KU : n - 1, piv = c;
        for (size_t i = c + 1; i <= last; i++)
            if (fabs(BAND(b, i, c)) > fabs(BAND(b, piv, c))) piv = i;
        if (BAND(b, piv, c) == 0) return -1;
        if (piv != c) {
            for (size_t j = c; j <= right; j++) {
                double t = BAND(b, c, j);
                BAND(b, c, j) = BAND(b, piv, j), BAND(b, piv, j) = t;
            }
            double t = rhs[c];
            rhs[c] = rhs[piv], rhs[piv] = t;
        }
        for (size_t i = c + 1; i <= last; i++) {
            double f = BAND(b, i, c) / BAND(b, c, c);
            if (f == 0) continue;
            for (size_t j = c; j <= right; j++) BAND(b, i, j) -= f * BAND(b, c, j);
            rhs[i] -= f * rhs[c];
        }
    }
    for (size_t c = n; c-- > 0;) {
        size_t right = c + KL + KU < n - 1 ? c + KL + KU : n - 1;
        double v = rhs[c];
        for (size_t j = c + 1; j <= right; j++) v -= BAND(b, c, j) * rhs[j];
        rhs[c] = v / BAND(b, c, c);
    }
    return 0;
}

int rq_interp_weights(rq_interp method, size_t n, const double *x, double xq, double *w)
{
    if (n < rq_interp_min_points(method) || !(xq >= x[0] && xq <= x[n - 1])) return -1;
    for (size_t i = 0; i < n; i++) w[i] = 0;
    size_t lo = 0, hi = n - 1; /* bisection: x[lo] <= xq <= x[hi], hi = lo + 1 */
    while (hi - lo > 1) {
        size_t mid = lo + (hi - lo) / 2;
        if (xq < x[mid]) hi = mid;
        else lo = mid;
    }
    if (xq == x[lo] || xq == x[hi]) { /* both methods interpolate: exactly the knot's value */
        w[xq == x[lo] ? lo : hi] = 1;
        return 0;
    }
    size_t k = lo;
    double h = x[k + 1] - x[k], a = (x[k + 1] - xq) / h, b = (xq - x[k]) / h;
    w[k] = a;
    w[k + 1] = b;
    if (method == RQ_INTERP_LINEAR) return 0;
    /* Moments (second derivatives) M = T^-1 R y: interior rows of T and R
     * the C2 conditions
     *   h_{i-1} M_{i-1} + 2 (h_{i-1} + h_i) M_i + h_i M_{i+1}
     *     = 6 ((y_{i+1} - y_i) / h_i - (y_i - y_{i-1}) / h_{i-1}),
     * first and last rows not-a-knot (the third derivative continuous at
     * x_1 and x_{n-2}): h_1 M_0 - (h_0 + h_1) M_1 + h_0 M_2 = 0 and its
     * mirror.  On [x_k, x_{k+1}], with a, b the normalised distances,
     *   S = a y_k + b y_{k+1} + ca M_k + cb M_{k+1},
     *   ca = h^2/6 (a^3 - a),  cb = h^2/6 (b^3 - b),
     * so the weights add R^T u with T^T u = ca e_k + cb e_{k+1}: one banded
     * solve (T has two sub- and two super-diagonals at most). */
    double *band = rq_calloc(n * BW + n, sizeof *band);
    if (!band) return -1;
    double *u = band + n * BW;
#define TT(row, col, v) (BAND(band, (col), (row)) = (v)) /* T(row, col) into T^T */
    for (size_t i = 1; i + 1 < n; i++) {
        double h0 = x[i] - x[i - 1], h1 = x[i + 1] - x[i];
        TT(i, i - 1, h0);
        TT(i, i, 2 * (h0 + h1));
        TT(i, i + 1, h1);
    }
    double h0 = x[1] - x[0], h1 = x[2] - x[1];
    TT(0, 0, h1);
    TT(0, 1, -(h0 + h1));
    TT(0, 2, h0);
    h0 = x[n - 2] - x[n - 3], h1 = x[n - 1] - x[n - 2];
    TT(n - 1, n - 3, h1);
    TT(n - 1, n - 2, -(h0 + h1));
    TT(n - 1, n - 1, h0);
#undef TT
    u[k] = h * h / 6 * (a * a * a - a);
    u[k + 1] = h * h / 6 * (b * b * b - b);
    int rc = solve_band(n, band, u);
    if (rc == 0)
        for (size_t i = 1; i + 1 < n; i++) { /* w += R^T u, R's rows 0 and n-1 are zero */
            double r0 = 6 / (x[i] - x[i - 1]), r1 = 6 / (x[i + 1] - x[i]);
            w[i - 1] += u[i] * r0;
            w[i] -= u[i] * (r0 + r1);
            w[i + 1] += u[i] * r1;
        }
    rq_free(band);
    return rc;
}

/* ---- the parametric source ---------------------------------------------- */

typedef struct gvar {
    const rq_pair *decl; /* name: [values] in grid: */
    size_t n;
    double *x;           /* grid values (arena) */
    double xq;           /* the operating point */
    double *w;           /* weights (arena) */
} gvar;

typedef struct ptab {
    size_t d;            /* scheduling variables: 1 or 2 */
    gvar g[2];
    size_t total;        /* grid points */
    size_t *item;        /* flat grid index -> index in points:, SIZE_MAX when none */
} ptab;

static long find_var(const ptab *t, const char *name)
{
    for (size_t k = 0; k < t->d; k++)
        if (!strcmp(t->g[k].decl->key->text, name)) return (long)k;
    return -1;
}

static void suggest_var(rq_session *s, rq_diag *d, const ptab *t, const char *word)
{
    const char *cands[2];
    for (size_t k = 0; k < t->d; k++) cands[k] = t->g[k].decl->key->text;
    rq_diag_suggest(s, d, word, cands, t->d);
}

/* "airspeed = 40, weight = 6000" for the grid point of flat index f */
static const char *label(rq_session *s, const ptab *t, size_t f)
{
    size_t i0 = f % t->g[0].n, i1 = f / t->g[0].n;
    const char *l = t->d == 1 ? rq_sprintf(s, "%s = %.15g", t->g[0].decl->key->text, t->g[0].x[i0])
                              : rq_sprintf(s, "%s = %.15g, %s = %.15g", t->g[0].decl->key->text, t->g[0].x[i0],
                                           t->g[1].decl->key->text, t->g[1].x[i1]);
    return l ? l : "?";
}

/* The grid values of one variable: evaluated, strictly increasing, enough
 * of them for the method. */
static int read_grid(rq_session *s, const rq_doc *doc, gvar *g, rq_interp method)
{
    const rq_node *list = g->decl->val;
    const char *name = g->decl->key->text;
    int bad = 0;
    g->n = list->n;
    g->x = rq_salloc(s, (g->n + 1) * sizeof *g->x);
    g->w = rq_salloc(s, (g->n + 1) * sizeof *g->w);
    if (!g->x || !g->w) return -1;
    for (size_t i = 0; i < g->n; i++)
        if (rq_eval(s, doc->scope, list->items[i], &g->x[i]) != 0) return -1;
    for (size_t i = 1; i < g->n && !bad; i++) { /* strictly increasing: neighbours suffice */
        if (g->x[i] == g->x[i - 1]) {
            rq_diag *d = rq_error(s, list->items[i]->span, "grid", "grid of '%s': the value %.15g is listed twice",
                                  name, g->x[i]);
            rq_diag_context(s, d, list->items[i - 1]->span, "first listed here");
            bad = 1;
        } else if (g->x[i] < g->x[i - 1]) {
            rq_diag *d = rq_error(s, list->items[i]->span, "grid",
                                  "grid of '%s' must increase: %.15g follows %.15g", name, g->x[i], g->x[i - 1]);
            rq_diag_note(s, d, "list the grid values in increasing order (the points may come in any order)");
            bad = 1;
        }
    }
    if (!bad && g->n < rq_interp_min_points(method)) {
        rq_diag *d = rq_error(s, list->span, "grid", "%s interpolation needs at least %zu grid values of '%s', got %zu",
                              method == RQ_INTERP_CUBIC ? "cubic" : "linear", rq_interp_min_points(method), name, g->n);
        if (method == RQ_INTERP_CUBIC && g->n >= 2) rq_diag_note(s, d, "use 'method: linear' for fewer values");
        bad = 1;
    }
    return bad ? -1 : 0;
}

/* The operating point of one variable: `at:` or the param of its name. */
static int operating_point(rq_session *s, const rq_doc *doc, const rq_node *at, gvar *g, rq_interp method)
{
    const char *name = g->decl->key->text;
    const rq_node *an = rq_map_get(at, name), *where = an;
    if (an) {
        if (rq_eval(s, doc->scope, an, &g->xq) != 0) return -1;
    } else {
        int before = rq_session_error_count(s);
        if (rq_scope_get(s, doc->scope, name, &g->xq) != 0) {
            if (rq_session_error_count(s) == before) {
                rq_diag *d = rq_error(s, g->decl->key->span, "operating-point",
                                      "no operating point for '%s': the plant has no param '%s' and 'at:' does not give it",
                                      name, name);
                rq_diag_note(s, d, "add 'params: {%s: VALUE}' to the plant (a sweep can then vary plant.%s), or 'at: {%s: VALUE}'",
                             name, name, name);
            }
            return -1;
        }
        where = rq_map_get(rq_map_get(doc->root, "params"), name);
        if (!where) where = g->decl->key;
    }
    if (!(g->xq >= g->x[0] && g->xq <= g->x[g->n - 1])) {
        rq_diag *d = rq_error(s, where->span, "outside-grid", "%s = %.15g is outside the grid of the plant, [%.15g, %.15g]",
                              name, g->xq, g->x[0], g->x[g->n - 1]);
        rq_diag_context(s, d, g->decl->val->span, "the grid of '%s'", name);
        /* the param's value came from elsewhere: a `use:` file, a sweep */
        if (!an && where != g->decl->key && (where->type == RQ_INT || where->type == RQ_FLOAT) && where->num != g->xq)
            rq_diag_note(s, d, "the param '%s' is overridden (by a file that uses this one, a sweep or a parameter override); this file gives %.15g",
                         name, where->num);
        rq_diag_note(s, d, "a parametric plant is not extrapolated: add models covering the operating points needed");
        return -1;
    }
    if (rq_interp_weights(method, g->n, g->x, g->xq, g->w) != 0) {
        s->oom = 1;
        return -1;
    }
    return 0;
}

/* Place every entry of points: on the grid; report entries off the grid or
 * twice on a point, and grid points left without a model. */
static int place_points(rq_session *s, const rq_doc *doc, const rq_node *src, const rq_node *pts, ptab *t)
{
    int bad = 0;
    if (t->total > pts->n && t->total > 1000000) { /* too many to list which: do not allocate for them */
        rq_error(s, rq_map_pair(src, "points")->key->span, "missing-point",
                 "the grid has %zu points but 'points:' gives %zu model%s", t->total, pts->n,
                 pts->n == 1 ? "" : "s");
        return -1;
    }
    t->item = rq_salloc(s, (t->total + 1) * sizeof *t->item);
    if (!t->item) return -1;
    for (size_t f = 0; f < t->total; f++) t->item[f] = SIZE_MAX;
    for (size_t i = 0; i < pts->n; i++) {
        const rq_node *it = pts->items[i];
        size_t idx[2] = {SIZE_MAX, SIZE_MAX};
        int ok = 1;
        for (size_t k = 0; k < it->n; k++) {
            const rq_pair *pp = &it->pairs[k];
            if (!strcmp(pp->key->text, "statespace")) continue;
            long v = find_var(t, pp->key->text);
            if (v < 0) {
                rq_diag *d = rq_error(s, pp->key->span, "unknown-variable", "'%s' is not a scheduling variable of the grid",
                                      pp->key->text);
                suggest_var(s, d, t, pp->key->text);
                ok = 0;
                continue;
            }
            const gvar *g = &t->g[v];
            double val;
            if (rq_eval(s, doc->scope, pp->val, &val) != 0) {
                ok = 0;
                continue;
            }
            size_t lo = 0, hi = g->n; /* bisection on the increasing grid */
            while (lo < hi) {
                size_t mid = lo + (hi - lo) / 2;
                if (g->x[mid] < val) lo = mid + 1;
                else hi = mid;
            }
            if (lo < g->n && g->x[lo] == val) idx[v] = lo;
            if (idx[v] == SIZE_MAX) {
                rq_diag *d = rq_error(s, pp->val->span, "off-grid", "%s = %.15g is not a value of the grid of '%s'",
                                      pp->key->text, val, pp->key->text);
                rq_diag_context(s, d, g->decl->val->span, "the grid of '%s'", pp->key->text);
                ok = 0;
            }
        }
        for (size_t k = 0; k < t->d && ok; k++)
            if (idx[k] == SIZE_MAX) {
                rq_error(s, it->span, "missing-key", "point %zu does not say its '%s'", i + 1, t->g[k].decl->key->text);
                ok = 0;
            }
        if (!ok) {
            bad = 1;
            continue;
        }
        size_t f = idx[0] + (t->d > 1 ? idx[1] * t->g[0].n : 0);
        if (t->item[f] != SIZE_MAX) {
            rq_diag *d = rq_error(s, it->span, "duplicate", "a second model at %s", label(s, t, f));
            rq_diag_context(s, d, pts->items[t->item[f]]->span, "first given here");
            bad = 1;
            continue;
        }
        t->item[f] = i;
    }
    if (bad) return -1;
    size_t missing = 0, first = 0;
    for (size_t f = 0; f < t->total; f++)
        if (t->item[f] == SIZE_MAX && missing++ == 0) first = f;
    if (missing) {
        const rq_pair *pp = rq_map_pair(src, "points");
        rq_diag *d = rq_error(s, pp->key->span, "missing-point", "no model at %s", label(s, t, first));
        if (t->d > 1)
            rq_diag_note(s, d, "a %zu x %zu grid needs a model at every combination; %zu of its %zu points %s none",
                         t->g[0].n, t->g[1].n, missing, t->total, missing == 1 ? "has" : "have");
        else if (missing > 1)
            rq_diag_note(s, d, "%zu of the %zu grid values have no model", missing, t->total);
        return -1;
    }
    return 0;
}

/* Same shape as the reference model (the first grid point), naming both. */
static int same_shape(rq_session *s, const ptab *t, const rq_node *pts, size_t f, const rq_node *ss,
                      const rq_matrix *m, const size_t ref[3])
{
    static const char *const what[3] = {"states", "inputs (columns of B)", "outputs (rows of C)"};
    static const char *const mat[3] = {"A", "B", "C"};
    size_t got[3] = {m[0].rows, m[1].cols, m[2].rows};
    for (int k = 0; k < 3; k++)
        if (got[k] != ref[k]) {
            rq_diag *d = rq_error(s, rq_plant_ss_where(ss, mat[k])->span, "dimension",
                                  "the model at %s has %zu %s, the model at %s has %zu", label(s, t, f), got[k], what[k],
                                  label(s, t, 0), ref[k]);
            rq_diag_context(s, d, pts->items[t->item[0]]->span, "the model at %s is given here", label(s, t, 0));
            rq_diag_note(s, d, "every point of a parametric plant is a model in the same state coordinates");
            return -1;
        }
    return 0;
}

/* acc += w m, or acc = w m (taking m's storage) when acc is still empty. */
static int accumulate(double **acc, rq_matrix *m, double w, size_t rows, size_t cols)
{
    size_t len = rows * cols;
    if (!m->v) return 0; /* an absent D: zero */
    if (!*acc) {
        *acc = m->v;
        m->v = NULL;
        if (w != 1)
            for (size_t i = 0; i < len; i++) (*acc)[i] *= w;
        return 0;
    }
    for (size_t i = 0; i < len; i++) (*acc)[i] += w * m->v[i];
    return 0;
}

int rq_plant_source_parametric(rq_session *s, const rq_doc *doc, const rq_node *src, rq_plant *p)
{
    const rq_node *inputs = rq_map_get(doc->root, "inputs"), *outputs = rq_map_get(doc->root, "outputs");
    const rq_node *grid = rq_map_get(src, "grid"), *pts = rq_map_get(src, "points");
    const rq_node *mn = rq_map_get(src, "method"), *at = rq_map_get(src, "at");
    rq_interp method = mn && rq_node_is(mn, "cubic") ? RQ_INTERP_CUBIC : RQ_INTERP_LINEAR;
    if (!inputs || !outputs) {
        rq_error(s, src->span, "missing-key",
                 "a parametric plant needs 'inputs:' and 'outputs:' naming B's columns and C's rows");
        return -1;
    }
    ptab t;
    memset(&t, 0, sizeof t);
    t.d = grid->n;
    t.total = 1;
    int bad = 0;
    for (size_t k = 0; k < t.d; k++) {
        t.g[k].decl = &grid->pairs[k];
        if (read_grid(s, doc, &t.g[k], method) != 0) bad = 1;
        else t.total *= t.g[k].n;
    }
    if (bad) return -1;
    for (size_t k = 0; at && k < at->n; k++)
        if (find_var(&t, at->pairs[k].key->text) < 0) {
            rq_diag *d = rq_error(s, at->pairs[k].key->span, "unknown-variable",
                                  "'%s' is not a scheduling variable of the grid", at->pairs[k].key->text);
            suggest_var(s, d, &t, at->pairs[k].key->text);
            bad = 1;
        }
    for (size_t k = 0; k < t.d; k++)
        if (operating_point(s, doc, at, &t.g[k], method) != 0) bad = 1;
    if (bad || place_points(s, doc, src, pts, &t) != 0) return -1;

    /* Read every model in grid order (so that the sum does not depend on
     * the order of points:), check it, add it with its weight. */
    size_t ref[3] = {0, 0, 0}, nin = inputs->n, nout = outputs->n;
    double *acc[4] = {NULL, NULL, NULL, NULL};
    int rc = -1;
    for (size_t f = 0; f < t.total; f++) {
        const rq_node *ss = rq_map_get(pts->items[t.item[f]], "statespace");
        rq_matrix m[4];
        if (rq_plant_ss_read(s, doc, ss, m) != 0) goto fail_m;
        if (m[0].rows == m[0].cols && f > 0 && same_shape(s, &t, pts, f, ss, m, ref) != 0) goto fail_m;
        if (rq_plant_ss_check(s, ss, m, nin, nout) != 0) goto fail_m;
        if (f == 0) ref[0] = m[0].rows, ref[1] = m[1].cols, ref[2] = m[2].rows;
        double w = t.g[0].w[f % t.g[0].n] * (t.d > 1 ? t.g[1].w[f / t.g[0].n] : 1.0);
        if (w != 0) {
            size_t n = ref[0];
            accumulate(&acc[0], &m[0], w, n, n);
            accumulate(&acc[1], &m[1], w, n, nin);
            accumulate(&acc[2], &m[2], w, nout, n);
            accumulate(&acc[3], &m[3], w, nout, nin);
        }
        for (int k = 0; k < 4; k++) rq_matrix_free(&m[k]);
        continue;
    fail_m:
        for (int k = 0; k < 4; k++) rq_matrix_free(&m[k]);
        goto done;
    }
    size_t n = ref[0], len[4] = {n * n, n * nin, nout * n, nout * nin};
    for (int k = 0; k < 4; k++)
        for (size_t i = 0; acc[k] && i < len[k]; i++)
            if (!isfinite(acc[k][i])) {
                rq_error(s, src->span, "range", "the interpolated model has a non-finite entry in %c", "ABCD"[k]);
                goto done;
            }
    p->form = RQ_PLANT_SS;
    p->n = n;
    p->A = acc[0], p->B = acc[1], p->C = acc[2], p->D = acc[3];
    acc[0] = acc[1] = acc[2] = acc[3] = NULL;
    if (rq_plant_ss_channels(s, doc, p) != 0) goto done;
    rc = 0;
done:
    for (int k = 0; k < 4; k++) rq_free(acc[k]);
    return rc;
}
