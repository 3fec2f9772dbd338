/*
 * devicec.c — active devices of a study's configurations (issue 23): a
 * device given as a linear system from named sensor channels (plant
 * outputs read as displacement, velocity or acceleration) to actuator
 * channels (plant inputs) instead of a network attached at ports.
 *
 *   statespace: {A, B, C, D}    inline rows, .mtx/.csv files or a MAT-file
 *                               (the plant's reader, plantc.c); w -> F
 *   transfer: {num, den}        num[i][j], den[i][j]: coefficients of s in
 *                               descending powers, actuator i, sensor j;
 *                               realised entry by entry (controllable form)
 *   zpk: [[{zeros, poles, gain}]]  the same by roots (a root is a number or
 *                               [re, im]; complex roots in conjugate pairs)
 *   frf: {table | file}         rows f, Re K_11, Im K_11, Re K_21, ...
 *                               (K column-major), f ascending; linear
 *                               interpolation, every harmonic inside
 *   hoc: {weights, effort}      harmonic optimal control (runtime/couple.c)
 *
 * Every problem is a positioned error: an unknown channel with a "did you
 * mean", a matrix of the wrong shape, an improper transfer function, a
 * table that does not cover a harmonic of the loads (the band's included).
 */
#include <complex.h>
#include <math.h>
#include <string.h>

#include "front.h"
#include "la.h"
#include "matread.h"
#include "mem.h"
#include "plant_param.h"
#include "studyc.h"

static const char *const forms[] = {"statespace", "transfer", "zpk", "frf", "hoc"};
#define NFORMS (sizeof forms / sizeof *forms)

int rq_device_is_active(const rq_node *dn)
{
    if (rq_map_get(dn, "sensors") || rq_map_get(dn, "actuators")) return 1;
    for (size_t k = 0; k < NFORMS; k++)
        if (rq_map_get(dn, forms[k])) return 1;
    return 0;
}

static int nomem(rq_session *s)
{
    s->oom = 1;
    return -1;
}

static void suggest(rq_session *s, rq_diag *d, const rq_plant *pl, const char *name, int inputs)
{
    size_t n = inputs ? pl->m : pl->p;
    const char **c = rq_salloc(s, (n + 1) * sizeof *c);
    if (!c) return;
    for (size_t i = 0; i < n; i++) c[i] = inputs ? pl->in_name[i] : pl->out_name[i];
    rq_diag_suggest(s, d, name, c, n);
}

/* sensors: [name | {channel, quantity}], actuators: [name]. */
static int channels(rq_session *s, const rq_node *dn, const rq_plant *pl, rq_rt_active *a)
{
    const rq_node *sn = rq_map_get(dn, "sensors"), *an = rq_map_get(dn, "actuators");
    int bad = 0;
    if (!sn || !an) {
        rq_error(s, dn->span, "missing-key", "device '%s': an active device needs 'sensors:' and 'actuators:'", a->name);
        return -1;
    }
    a->ns = sn->n;
    a->na = an->n;
    a->sens = rq_calloc(a->ns + 1, sizeof *a->sens);
    a->sorder = rq_calloc(a->ns + 1, sizeof *a->sorder);
    a->act = rq_calloc(a->na + 1, sizeof *a->act);
    if (!a->sens || !a->sorder || !a->act) return nomem(s);
    for (size_t k = 0; k < sn->n; k++) {
        const rq_node *it = sn->items[k];
        const rq_node *ch = it->type == RQ_MAP ? rq_map_get(it, "channel") : it;
        const rq_node *q = it->type == RQ_MAP ? rq_map_get(it, "quantity") : NULL;
        long o = rq_plant_find_output(pl, ch->text);
        if (o < 0) {
            rq_diag *d = rq_error(s, ch->span, "unknown-channel", "device '%s': the plant has no output '%s'", a->name,
                                  ch->text);
            suggest(s, d, pl, ch->text, 0);
            bad++;
            continue;
        }
        a->sens[k] = (size_t)o;
        a->sorder[k] = !q ? 0 : rq_node_is(q, "velocity") ? 1 : rq_node_is(q, "acceleration") ? 2 : 0;
        for (size_t j = 0; j < k; j++)
            if (a->sens[j] == (size_t)o && a->sorder[j] == a->sorder[k]) {
                rq_error(s, ch->span, "duplicate-channel", "device '%s': sensor '%s' (%s) is listed twice", a->name,
                         ch->text, a->sorder[k] == 0 ? "displacement" : a->sorder[k] == 1 ? "velocity" : "acceleration");
                bad++;
                break;
            }
    }
    for (size_t k = 0; k < an->n; k++) {
        const rq_node *ch = an->items[k];
        long in = rq_plant_find_input(pl, ch->text);
        if (in < 0) {
            rq_diag *d = rq_error(s, ch->span, "unknown-channel", "device '%s': the plant has no input '%s'", a->name,
                                  ch->text);
            suggest(s, d, pl, ch->text, 1);
            bad++;
            continue;
        }
        for (size_t j = 0; j < k; j++)
            if (a->act[j] == (size_t)in) {
                rq_error(s, ch->span, "duplicate-channel", "device '%s': actuator '%s' is listed twice", a->name,
                         ch->text);
                bad++;
            }
        a->act[k] = (size_t)in;
    }
    return bad ? -1 : 0;
}

static int dims(rq_session *s, const rq_node *at, const rq_rt_active *a, const char *what, const rq_matrix *m,
                size_t rows, size_t cols, const char *why)
{
    if (m->rows == rows && m->cols == cols) return 0;
    rq_error(s, at->span, "dimension", "device '%s': %s is %zu x %zu, expected %zu x %zu (%s)", a->name, what, m->rows,
             m->cols, rows, cols, why);
    return -1;
}

static int form_statespace(rq_session *s, const rq_doc *sd, const rq_node *src, rq_rt_active *a)
{
    rq_matrix m[4];
    int rc = -1;
    if (rq_plant_ss_read(s, sd, src, m) != 0) goto done;
    size_t nx = m[0].rows;
    if (m[0].rows != m[0].cols) {
        rq_error(s, rq_plant_ss_where(src, "A")->span, "dimension", "device '%s': A must be square, got %zu x %zu",
                 a->name, m[0].rows, m[0].cols);
        goto done;
    }
    if (dims(s, rq_plant_ss_where(src, "B"), a, "B", &m[1], nx, a->ns, "states x sensors") ||
        dims(s, rq_plant_ss_where(src, "C"), a, "C", &m[2], a->na, nx, "actuators x states") ||
        (m[3].v && dims(s, rq_plant_ss_where(src, "D"), a, "D", &m[3], a->na, a->ns, "actuators x sensors")))
        goto done;
    a->kind = RQ_DEV_SS;
    a->nx = nx;
    a->A = m[0].v, m[0].v = NULL;
    a->B = m[1].v, m[1].v = NULL;
    a->C = m[2].v, m[2].v = NULL;
    a->D = m[3].v, m[3].v = NULL;
    rc = 0;
done:
    for (int k = 0; k < 4; k++) rq_matrix_free(&m[k]);
    return rc;
}

/* One transfer function b(s)/a(s) (coefficients descending, trailing
 * degree 0), realised in controllable canonical form into the device's
 * block (states from off, actuator i, sensor j). */
typedef struct tf {
    size_t nb, na;     /* coefficient counts after leading zeros dropped */
    double *b, *a;     /* descending */
} tf;

/* Drop leading zeros; -1 when all zero. */
static int trim(double **c, size_t *n)
{
    while (*n && (*c)[0] == 0) (*c)++, (*n)--;
    return *n ? 0 : -1;
}

static int tf_check(rq_session *s, const rq_rt_active *a, tf *t, rq_span at, size_t i, size_t j)
{
    if (trim(&t->a, &t->na) != 0) {
        rq_error(s, at, "transfer", "device '%s': the denominator of entry (%zu, %zu) is zero", a->name, i + 1, j + 1);
        return -1;
    }
    if (trim(&t->b, &t->nb) != 0) t->nb = 0; /* a zero entry */
    if (t->nb > t->na) {
        rq_error(s, at, "improper",
                 "device '%s': entry (%zu, %zu) is improper (numerator degree %zu above denominator degree %zu): it "
                 "has no state space",
                 a->name, i + 1, j + 1, t->nb - 1, t->na - 1);
        return -1;
    }
    return 0;
}

/* The block-diagonal realisation of na x ns entries into a. */
static int realise(rq_session *s, rq_rt_active *a, tf *t)
{
    size_t nx = 0, na = a->na, ns = a->ns;
    for (size_t k = 0; k < na * ns; k++)
        if (t[k].nb) nx += t[k].na - 1;
    a->kind = RQ_DEV_SS;
    a->nx = nx;
    a->A = rq_calloc(nx * nx + 1, sizeof *a->A);
    a->B = rq_calloc(nx * ns + 1, sizeof *a->B);
    a->C = rq_calloc(na * nx + 1, sizeof *a->C);
    a->D = rq_calloc(na * ns + 1, sizeof *a->D);
    if (!a->A || !a->B || !a->C || !a->D) return nomem(s);
    size_t off = 0;
    for (size_t j = 0; j < ns; j++)
        for (size_t i = 0; i < na; i++) {
            const tf *e = &t[i + j * na];
            if (!e->nb) continue;
            size_t d = e->na - 1;
            double a0 = e->a[0];
            /* monic a: s^d + c_{d-1} s^{d-1} + ... ; b padded to d+1 */
            double bd = e->nb == e->na ? e->b[0] / a0 : 0;
            a->D[i + j * na] = bd;
            for (size_t k = 0; k < d; k++) {
                /* coefficient of s^k */
                double ak = e->a[d - k] / a0;
                double bk = d - k < e->na - e->nb + 0 ? 0 : e->b[(d - k) - (e->na - e->nb)] / a0;
                a->A[off + d - 1 + (off + k) * nx] = -ak;
                a->C[i + (off + k) * na] = bk - bd * ak;
                if (k + 1 < d) a->A[off + k + (off + k + 1) * nx] = 1;
            }
            if (d) a->B[off + d - 1 + j * nx] = 1;
            off += d;
        }
    return 0;
}

static int coeffs(rq_session *s, const rq_doc *sd, const rq_node *n, double **c, size_t *nc)
{
    if (n->type != RQ_SEQ) {
        rq_error(s, n->span, "transfer", "expected a list of coefficients");
        return -1;
    }
    *nc = n->n;
    *c = rq_salloc(s, (n->n + 1) * sizeof **c);
    if (!*c) return nomem(s);
    for (size_t k = 0; k < n->n; k++)
        if (rq_eval(s, sd->scope, n->items[k], &(*c)[k]) != 0) return -1;
    return 0;
}

/* An na x ns list of lists (entry (i, j) at node[i][j]); a 1 x 1 device may
 * give the entry alone when depth says how to recognise it. */
static const rq_node *entry(rq_session *s, const rq_rt_active *a, const rq_node *m, const char *what, size_t i,
                            size_t j)
{
    if (m->type != RQ_SEQ || m->n != a->na) {
        rq_error(s, m->span, "dimension", "device '%s': %s has %zu rows, expected %zu (one per actuator)", a->name, what,
                 m->type == RQ_SEQ ? m->n : 0, a->na);
        return NULL;
    }
    const rq_node *r = m->items[i];
    if (r->type != RQ_SEQ || r->n != a->ns) {
        rq_error(s, r->span, "dimension", "device '%s': row %zu of %s has %zu entries, expected %zu (one per sensor)",
                 a->name, i + 1, what, r->type == RQ_SEQ ? r->n : 0, a->ns);
        return NULL;
    }
    return r->items[j];
}

static int form_transfer(rq_session *s, const rq_doc *sd, const rq_node *src, rq_rt_active *a)
{
    const rq_node *num = rq_map_get(src, "num"), *den = rq_map_get(src, "den");
    tf *t = rq_salloc(s, (a->na * a->ns + 1) * sizeof *t);
    if (!t) return nomem(s);
    for (size_t i = 0; i < a->na; i++)
        for (size_t j = 0; j < a->ns; j++) {
            const rq_node *bn = entry(s, a, num, "num", i, j), *an = bn ? entry(s, a, den, "den", i, j) : NULL;
            tf *e = &t[i + j * a->na];
            if (!an || coeffs(s, sd, bn, &e->b, &e->nb) || coeffs(s, sd, an, &e->a, &e->na) ||
                tf_check(s, a, e, bn->span, i, j))
                return -1;
        }
    return realise(s, a, t);
}

/* A root: a number or [re, im]. */
static int root(rq_session *s, const rq_doc *sd, const rq_node *n, rq_cplx *r)
{
    double re = 0, im = 0;
    if (n->type == RQ_SEQ) {
        if (n->n != 2) {
            rq_error(s, n->span, "zpk", "expected a root as a number or [re, im], got %zu numbers", n->n);
            return -1;
        }
        if (rq_eval(s, sd->scope, n->items[0], &re) || rq_eval(s, sd->scope, n->items[1], &im)) return -1;
    } else if (rq_eval(s, sd->scope, n, &re)) {
        return -1;
    }
    *r = re + I * im;
    return 0;
}

/* gain * prod (s - r_k), descending coefficients, real (conjugate pairs
 * checked). */
static int expand(rq_session *s, const rq_doc *sd, const rq_node *roots, double gain, double **c, size_t *nc,
                  const rq_rt_active *a, const char *what)
{
    size_t n = roots ? roots->n : 0;
    rq_cplx *p = rq_salloc(s, (n + 1) * sizeof *p), *r = rq_salloc(s, (n + 1) * sizeof *r);
    *c = rq_salloc(s, (n + 1) * sizeof **c);
    if (!p || !r || !*c) return nomem(s);
    for (size_t k = 0; k < n; k++)
        if (root(s, sd, roots->items[k], &r[k])) return -1;
    for (size_t k = 0; k < n; k++) {
        if (cimag(r[k]) == 0) continue;
        size_t m = 0;
        for (size_t l = 0; l < n; l++) m += r[l] == conj(r[k]);
        size_t q = 0;
        for (size_t l = 0; l < n; l++) q += r[l] == r[k];
        if (m != q) {
            rq_error(s, roots->items[k]->span, "zpk", "device '%s': the complex %s %g%+gj has no conjugate partner",
                     a->name, what, creal(r[k]), cimag(r[k]));
            return -1;
        }
    }
    p[0] = 1;
    for (size_t k = 0; k < n; k++) {
        p[k + 1] = 0;
        for (size_t l = k + 1; l > 0; l--) p[l] -= r[k] * p[l - 1];
    }
    for (size_t k = 0; k <= n; k++) (*c)[k] = gain * creal(p[k]);
    *nc = n + 1;
    return 0;
}

static int form_zpk(rq_session *s, const rq_doc *sd, const rq_node *src, rq_rt_active *a)
{
    tf *t = rq_salloc(s, (a->na * a->ns + 1) * sizeof *t);
    if (!t) return nomem(s);
    for (size_t i = 0; i < a->na; i++)
        for (size_t j = 0; j < a->ns; j++) {
            const rq_node *e = entry(s, a, src, "zpk", i, j);
            if (!e) return -1;
            const rq_node *g = rq_map_get(e, "gain");
            double gain = 1;
            if (g && rq_eval(s, sd->scope, g, &gain)) return -1;
            tf *x = &t[i + j * a->na];
            if (expand(s, sd, rq_map_get(e, "zeros"), gain, &x->b, &x->nb, a, "zero") ||
                expand(s, sd, rq_map_get(e, "poles"), 1.0, &x->a, &x->na, a, "pole") ||
                tf_check(s, a, x, e->span, i, j))
                return -1;
        }
    return realise(s, a, t);
}

/* The table as a matrix (rows = frequencies). */
static int read_table(rq_session *s, const rq_doc *sd, const rq_node *src, rq_matrix *m, const rq_node **at)
{
    const rq_node *tb = rq_map_get(src, "table"), *fl = rq_map_get(src, "file");
    memset(m, 0, sizeof *m);
    if (tb) {
        *at = tb;
        size_t rows = tb->n, cols = rows ? tb->items[0]->n : 0;
        for (size_t i = 0; i < rows; i++)
            if (tb->items[i]->n != cols) {
                rq_error(s, tb->items[i]->span, "ragged", "frf table: row %zu has %zu entries, row 1 has %zu", i + 1,
                         tb->items[i]->n, cols);
                return -1;
            }
        m->rows = rows;
        m->cols = cols;
        if (!(m->v = rq_calloc(rows * cols + 1, sizeof *m->v))) return nomem(s);
        for (size_t i = 0; i < rows; i++)
            for (size_t j = 0; j < cols; j++)
                if (rq_eval(s, sd->scope, tb->items[i]->items[j], &m->v[i + j * rows]) != 0) return -1;
        return 0;
    }
    if (!fl) {
        rq_error(s, src->span, "missing-key", "frf needs 'table:' (rows) or 'file:' (.csv or .mtx)");
        return -1;
    }
    *at = fl;
    const char *path = rq_path_join(s, sd->path, fl->text);
    if (!path) return nomem(s);
    long long lim = rq_session_limit(s, RQ_LIMIT_MATRIX_ENTRIES), fb = rq_session_limit(s, RQ_LIMIT_FILE_BYTES);
    rq_read_err e = {0, 0, "", 0};
    size_t len = strlen(path);
    int rc;
    if (len > 4 && !strcmp(path + len - 4, ".csv")) rc = rq_matrix_read_csv(path, lim > 0 ? (size_t)lim : 0, fb, m, &e);
    else if (len > 4 && !strcmp(path + len - 4, ".mtx")) rc = rq_matrix_read_mtx(path, lim > 0 ? (size_t)lim : 0, fb, m, &e);
    else {
        rq_error(s, fl->span, "file-kind", "frf table: expected a .csv or .mtx file, got '%s'", fl->text);
        return -1;
    }
    rq_data_file_add(s, path);
    if (rc != 0) {
        if (e.line > 0) {
            rq_span sp = {{path, e.line, e.col > 0 ? e.col : 1}, {path, e.line, (e.col > 0 ? e.col : 1) + 1}};
            rq_diag *d = rq_error(s, sp, "matrix", "%s", e.msg);
            rq_diag_context(s, d, fl->span, "while reading the frf table");
        } else {
            rq_error(s, fl->span, "matrix", "frf table: %s", e.msg);
        }
        return -1;
    }
    return 0;
}

/* Every harmonic (the band's too) inside the table. */
static int covers(rq_session *s, const rq_rt_active *a, const rq_rt_study *st, const rq_node *at)
{
    size_t nb = st->band.n * st->nh;
    for (size_t k = 0; k < st->nh + nb; k++) {
        double f = k < st->nh ? st->h[k].f_hz : st->band.h[k - st->nh].f_hz;
        if (f < a->f[0] || f > a->f[a->nf - 1]) {
            rq_error(s, at->span, "table-range",
                     "device '%s': the table covers %.6g to %.6g Hz, the loads have a harmonic at %.6g Hz%s", a->name,
                     a->f[0], a->f[a->nf - 1], f, k < st->nh ? "" : " (in the rotor-speed band)");
            return -1;
        }
    }
    return 0;
}

/* A co-located table (each sensor the output of its actuator's port, in
 * order) of a passive device dissipates: with K_d = K diag((jw)^o) the
 * stiffness per displacement, the Hermitian (K_d - K_d^H) / 2j is positive
 * semidefinite at every w > 0 (the work done on the device per cycle is
 * pi u^H ((K_d - K_d^H) / 2j) u).  A negative eigenvalue beyond rounding
 * (usually the table of the force on the host instead of on the device, or
 * an e^{-jwt} phase convention) is a warning naming the row.  Its smallest
 * eigenvalue from the real symmetric embedding [Re H, -Im H; Im H, Re H]. */
static void passivity(rq_session *s, const rq_rt_active *a, const rq_plant *pl, const rq_node *at)
{
    size_t n = a->na;
    if (a->ns != n) return;
    for (size_t j = 0; j < n; j++)
        if (strcmp(pl->out_name[a->sens[j]], pl->in_name[a->act[j]]) != 0) return;
    double *S = rq_malloc_array(4 * n * n, sizeof *S), *w = rq_malloc_array(2 * n, sizeof *w);
    rq_cplx *Kd = rq_malloc_array(n * n, sizeof *Kd);
    for (size_t r = 0; S && w && Kd && r < a->nf; r++) {
        double om = 2 * M_PI * a->f[r], big = 0;
        for (size_t j = 0; j < n; j++) {
            rq_cplx g = cpow(I * om, a->sorder[j]);
            for (size_t i = 0; i < n; i++) {
                Kd[i + j * n] = a->K[i + j * n + r * n * n] * g;
                big = fmax(big, cabs(Kd[i + j * n]));
            }
        }
        for (size_t j = 0; j < n; j++)
            for (size_t i = 0; i < n; i++) {
                rq_cplx h = (Kd[i + j * n] - conj(Kd[j + i * n])) / (2 * I);
                S[i + j * 2 * n] = S[n + i + (n + j) * 2 * n] = creal(h);
                S[n + i + j * 2 * n] = cimag(h);
                S[i + (n + j) * 2 * n] = -cimag(h);
            }
        if (rq_la_syev(2 * n, S, 2 * n, w) != RQ_LA_OK) break;
        if (w[0] < -1e-9 * big) {
            rq_warning(s, at->span, "not-passive",
                       "device '%s': the table is not passive at %.6g Hz (row %zu): it does work on the plant "
                       "(smallest eigenvalue of (K - K^H)/2j is %.6g N/m); the forces are those the host applies "
                       "to the device",
                       a->name, a->f[r], r + 1, w[0]);
            break;
        }
    }
    rq_free(S);
    rq_free(w);
    rq_free(Kd);
}

static int form_frf(rq_session *s, const rq_doc *sd, const rq_node *src, const rq_rt_study *st, rq_rt_active *a)
{
    rq_matrix m;
    const rq_node *at = src;
    int rc = -1;
    if (read_table(s, sd, src, &m, &at) != 0) goto done;
    size_t nk = a->na * a->ns, cols = 1 + 2 * nk;
    if (m.cols != cols || m.rows < 1) {
        rq_error(s, at->span, "dimension",
                 "device '%s': the frf table has %zu columns, expected %zu (frequency, then Re and Im of each of the "
                 "%zu x %zu entries)",
                 a->name, m.cols, cols, a->na, a->ns);
        goto done;
    }
    a->kind = RQ_DEV_FRF;
    a->nf = m.rows;
    a->f = rq_malloc_array(m.rows, sizeof *a->f);
    a->K = rq_malloc_array(m.rows * nk, sizeof *a->K);
    if (!a->f || !a->K) {
        nomem(s);
        goto done;
    }
    for (size_t r = 0; r < m.rows; r++) {
        a->f[r] = m.v[r];
        if (!(a->f[r] > 0) || (r && !(a->f[r] > a->f[r - 1]))) {
            rq_error(s, at->span, "table", "device '%s': frequency %.6g Hz of row %zu %s", a->name, a->f[r], r + 1,
                     a->f[r] > 0 ? "is not above the previous row's" : "is not positive");
            goto done;
        }
        for (size_t k = 0; k < nk; k++) a->K[k + r * nk] = m.v[r + (1 + 2 * k) * m.rows] + I * m.v[r + (2 + 2 * k) * m.rows];
    }
    rc = covers(s, a, st, at);
    if (rc == 0) passivity(s, a, st->plant, at);
done:
    rq_matrix_free(&m);
    return rc;
}

static int form_hoc(rq_session *s, const rq_doc *sd, const rq_node *src, rq_rt_active *a)
{
    const rq_node *wn = rq_map_get(src, "weights"), *en = rq_map_get(src, "effort");
    a->kind = RQ_DEV_HOC;
    a->w = rq_malloc_array(a->ns + 1, sizeof *a->w);
    if (!a->w) return nomem(s);
    for (size_t k = 0; k < a->ns; k++) a->w[k] = 1;
    if (wn && wn->type == RQ_SEQ && wn->n != a->ns) {
        rq_error(s, wn->span, "dimension", "device '%s': %zu weights for %zu sensors", a->name, wn->n, a->ns);
        return -1;
    }
    size_t npos = 0;
    for (size_t k = 0; k < a->ns; k++) {
        const rq_node *n = !wn ? NULL : wn->type == RQ_SEQ ? wn->items[k] : wn;
        if (n && rq_eval(s, sd->scope, n, &a->w[k])) return -1;
        if (!(a->w[k] >= 0)) {
            rq_error(s, n->span, "range", "device '%s': a sensor weight must be at least 0, got %g", a->name, a->w[k]);
            return -1;
        }
        npos += a->w[k] > 0;
    }
    a->effort = 0;
    if (en && rq_eval(s, sd->scope, en, &a->effort)) return -1;
    if (!(a->effort >= 0)) {
        rq_error(s, en->span, "range", "device '%s': the effort penalty must be at least 0, got %g", a->name, a->effort);
        return -1;
    }
    if (a->effort == 0 && npos < a->na) {
        rq_error(s, (en ? en : src)->span, "underdetermined",
                 "device '%s': %zu actuators and %zu weighted sensors without an effort penalty: the forces are not "
                 "unique (give effort > 0)",
                 a->name, a->na, npos);
        return -1;
    }
    return 0;
}

int rq_device_active(rq_session *s, const rq_doc *sd, const rq_node *dn, const rq_rt_study *st, rq_rt_active *a)
{
    const rq_node *nm = rq_map_get(dn, "name");
    const rq_node *src = NULL;
    size_t which = NFORMS;
    a->name = rq_strdup(nm ? nm->text : "active");
    if (!a->name) return nomem(s);
    for (size_t k = 0; k < NFORMS; k++) {
        const rq_node *f = rq_map_get(dn, forms[k]);
        if (!f) continue;
        if (src) {
            rq_error(s, f->span, "device-form", "device '%s': give one of statespace, transfer, zpk, frf and hoc, not both '%s' and '%s'",
                     a->name, forms[which], forms[k]);
            return -1;
        }
        src = f;
        which = k;
    }
    if (!src) {
        rq_error(s, dn->span, "device-form",
                 "device '%s': an active device needs one of statespace, transfer, zpk, frf and hoc", a->name);
        return -1;
    }
    if (rq_map_get(dn, "use") || rq_map_get(dn, "attach")) {
        const rq_node *u = rq_map_get(dn, "use");
        rq_error(s, (u ? u : rq_map_get(dn, "attach"))->span, "device-form",
                 "device '%s': 'use:' and 'attach:' are for a network; an active device is its '%s:' between sensors "
                 "and actuators",
                 a->name, forms[which]);
        return -1;
    }
    if (channels(s, dn, st->plant, a) != 0) return -1;
    switch (which) {
    case 0: return form_statespace(s, sd, src, a);
    case 1: return form_transfer(s, sd, src, a);
    case 2: return form_zpk(s, sd, src, a);
    case 3: return form_frf(s, sd, src, st, a);
    default: return form_hoc(s, sd, src, a);
    }
}
