/*
 * batch.c — the elaboration of a study's sweep:, population: and optimize:
 * sections (docs/batch.md).
 *
 * rq_batch_load validates the study, loads it once with every path of its
 * batch sections as a *probe* (an override, compiler/override.c, that must
 * take and whose nominal value is recorded: a population's default mean),
 * and turns the sections into points, columns, distributions and bounds
 * (batch/sweep.h).
 */
#include <math.h>
#include <stdlib.h>
#include <string.h>

#include "front.h"
#include "la.h"
#include "studyc.h"
#include "sweep.h"

/* ---- batch specs ----------------------------------------------------------- */

static char *cp(const char *t)
{
    return rq_strdup(t ? t : "");
}

void rq_batch_clear(rq_batch *b)
{
    rq_free(b->study_path);
    rq_free(b->study_name);
    for (size_t i = 0; i < b->nconf; i++) rq_free(b->conf_name[i]);
    for (size_t i = 0; i < b->nseats; i++) rq_free(b->seat_name[i]);
    rq_free(b->conf_name);
    rq_free(b->seat_name);
    rq_free(b->crew);
    for (size_t i = 0; i < b->nfixed; i++) rq_free(b->fixed_path[i]);
    rq_free(b->fixed_path);
    rq_free(b->fixed_value);
    rq_bparam *lists[3] = {b->param, b->var, b->over_param};
    size_t counts[3] = {b->nparams, b->nvar, b->nover_params};
    for (int l = 0; l < 3; l++) {
        for (size_t i = 0; lists[l] && i < counts[l]; i++) {
            rq_free(lists[l][i].path);
            rq_free(lists[l][i].file);
        }
        rq_free(lists[l]);
    }
    rq_free(b->values);
    for (size_t i = 0; i < b->ncols; i++) rq_free(b->col[i].name);
    rq_free(b->col);
    rq_free(b->objective.name);
    rq_free(b->lo);
    rq_free(b->hi);
    rq_free(b->x0);
    rq_free(b->step);
    rq_free(b->over_values);
    memset(b, 0, sizeof *b);
}

void rq_batch_free(rq_batch *b)
{
    if (!b) return;
    rq_batch_clear(b);
    rq_free(b);
}

int rq_batch_has_sweep(const rq_batch *b) { return b->has_sweep; }
int rq_batch_has_optimize(const rq_batch *b) { return b->has_optimize; }
size_t rq_batch_point_count(const rq_batch *b) { return b->has_sweep ? b->npoints : 0; }

void rq_batch_options_init(rq_batch_options *o)
{
    memset(o, 0, sizeof *o);
}

/* A parameter path entry: the key node of a `path: ...` pair. */
static int bparam_set(rq_bparam *p, const rq_node *key)
{
    p->path = cp(key->text);
    p->file = cp(key->span.start.file);
    p->line = key->span.start.line;
    p->col = key->span.start.col;
    return p->path && p->file ? 0 : -1;
}

static rq_span bparam_span(const rq_bparam *p)
{
    rq_span sp = {{p->file, p->line, p->col}, {p->file, p->line, p->col + (int)strlen(p->path)}};
    return sp;
}

/* A list of values: [numbers or expressions] or {from, to, steps, scale}. */
static int value_list(rq_session *s, rq_scope *sc, const rq_node *n, double **out, size_t *count)
{
    *out = NULL;
    *count = 0;
    if (n->type == RQ_SEQ) {
        double *v = rq_malloc((n->n + 1) * sizeof *v);
        if (!v) return -1;
        for (size_t i = 0; i < n->n; i++)
            if (rq_eval(s, sc, n->items[i], &v[i]) != 0) {
                rq_free(v);
                return -1;
            }
        *out = v;
        *count = n->n;
        return 0;
    }
    double from, to, steps;
    const rq_node *sn = rq_map_get(n, "steps"), *scale = rq_map_get(n, "scale");
    if (rq_eval(s, sc, rq_map_get(n, "from"), &from) || rq_eval(s, sc, rq_map_get(n, "to"), &to) ||
        rq_eval(s, sc, sn, &steps))
        return -1;
    int logs = scale && !strcmp(scale->text, "log");
    if (!(steps >= 1 && steps == floor(steps) && steps <= 1e6)) {
        rq_error(s, sn->span, "range", "steps must be a whole number from 1 to 1000000, got %.17g", steps);
        return -1;
    }
    if (logs && !(from > 0 && to > 0)) {
        rq_error(s, n->span, "range", "a log scale needs positive bounds, got %.17g and %.17g", from, to);
        return -1;
    }
    size_t k = (size_t)steps;
    double *v = rq_malloc(k * sizeof *v);
    if (!v) return -1;
    for (size_t i = 0; i < k; i++) {
        double t = k == 1 ? 0.0 : (double)i / (double)(k - 1);
        v[i] = logs ? exp(log(from) + t * (log(to) - log(from))) : from + t * (to - from);
        if (i == k - 1 && k > 1) v[i] = to; /* the end point exactly */
    }
    *out = v;
    *count = k;
    return 0;
}

/* grid: / list: of a sweep or of optimize.over: paths with value lists. */
static int points_from(rq_session *s, rq_scope *sc, const rq_node *grid, const rq_node *list, size_t *np, rq_bparam **params,
                       size_t *npts, double **values, size_t *ndims, size_t *shape)
{
    const rq_node *m = grid ? grid : list;
    size_t d = m->n;
    *np = d;
    *params = rq_calloc(d + 1, sizeof **params);
    double **vals = rq_calloc(d + 1, sizeof *vals);
    size_t *cnt = rq_calloc(d + 1, sizeof *cnt);
    int rc = -1;
    if (!*params || !vals || !cnt) goto done;
    size_t total = 1;
    for (size_t k = 0; k < d; k++) {
        if (bparam_set(&(*params)[k], m->pairs[k].key) != 0) goto done;
        for (size_t j = 0; j < k; j++)
            if (!strcmp((*params)[j].path, m->pairs[k].key->text)) {
                rq_error(s, m->pairs[k].key->span, "duplicate", "'%s' is swept twice", m->pairs[k].key->text);
                goto done;
            }
        if (value_list(s, sc, m->pairs[k].val, &vals[k], &cnt[k]) != 0) goto done;
        if (list && cnt[k] != cnt[0]) {
            rq_diag *d2 = rq_error(s, m->pairs[k].val->span, "list-length",
                                   "'%s' has %zu values but '%s' has %zu; every list of a sweep list has one value per point",
                                   m->pairs[k].key->text, cnt[k], m->pairs[0].key->text, cnt[0]);
            (void)d2;
            goto done;
        }
        if (grid) {
            if (total > 10000000 / (cnt[k] ? cnt[k] : 1)) {
                rq_error(s, m->pairs[k].key->span, "too-many-points", "the grid has more than 10 000 000 points");
                goto done;
            }
            total *= cnt[k];
        }
        if (shape && k < 16) shape[k] = cnt[k];
    }
    if (list) total = d ? cnt[0] : 0;
    if (ndims) *ndims = d;
    *npts = total;
    *values = rq_malloc((total * d + 1) * sizeof **values);
    if (!*values) goto done;
    for (size_t i = 0; i < total; i++) {
        size_t rem = i;
        for (size_t k = d; k-- > 0;) { /* the first path varies slowest */
            size_t idx = list ? i : rem % cnt[k];
            if (!list) rem /= cnt[k];
            (*values)[i * d + k] = vals[k][idx];
        }
    }
    rc = 0;
done:
    for (size_t k = 0; vals && k < d; k++) rq_free(vals[k]);
    rq_free(vals);
    rq_free(cnt);
    return rc;
}

/* Canonical serialisation of a tree for the content hash. */
static void hash_node(rq_sha256 *h, const rq_node *n, int top)
{
    char tag[32];
    int len = snprintf(tag, sizeof tag, "%d:%zu:", (int)n->type, n->type == RQ_MAP || n->type == RQ_SEQ ? n->n : n->len);
    rq_sha256_update(h, tag, (size_t)len);
    if (n->type == RQ_MAP) {
        for (size_t i = 0; i < n->n; i++) {
            const char *k = n->pairs[i].key->text;
            if (top && (!strcmp(k, "sweep") || !strcmp(k, "optimize") || !strcmp(k, "population") || !strcmp(k, "doc")))
                continue;
            hash_node(h, n->pairs[i].key, 0);
            hash_node(h, n->pairs[i].val, 0);
        }
    } else if (n->type == RQ_SEQ) {
        for (size_t i = 0; i < n->n; i++) hash_node(h, n->items[i], 0);
    } else if (n->text) {
        rq_sha256_update(h, n->text, n->len);
    }
}

/* Source paths relative to the study's directory, so that a shard started
 * from another working directory (or with an absolute path) hashes alike. */
static const char *rel_path(const char *path, const char *dir, size_t ndir)
{
    return ndir && !strncmp(path, dir, ndir) ? path + ndir : path;
}

/* Insertion sort of k files by relative path (a few files). */
static void sort_by_rel_path(const rq_source **v, size_t k, const char *study_path, size_t ndir)
{
    for (size_t i = 1; i < k; i++)
        for (size_t j = i; j > 0 && strcmp(rel_path(v[j - 1]->path, study_path, ndir),
                                           rel_path(v[j]->path, study_path, ndir)) > 0; j--) {
            const rq_source *t = v[j];
            v[j] = v[j - 1];
            v[j - 1] = t;
        }
}

/* The study's content: the top-level file's tree without its batch
 * sections and doc:, and the text of every other file the session read
 * (the study it uses, plant, loads, networks) and the bytes of every matrix
 * file it read (rq_data_file_add), by relative path. */
static int base_hash(rq_session *s, const rq_node *raw, const char *study_path, char hex[65])
{
    rq_sha256 h;
    rq_sha256_init(&h);
    rq_sha256_update(&h, "rideq-batch-1\n" RIDEQ_VERSION "\n", strlen("rideq-batch-1\n" RIDEQ_VERSION "\n"));
    hash_node(&h, raw, 1);
    const char *slash = strrchr(study_path, '/');
    size_t ndir = slash ? (size_t)(slash - study_path) + 1 : 0;
    size_t n = 0;
    for (const rq_source *src = s->sources; src; src = src->next) n++;
    const rq_source **v = rq_salloc(s, (n + 1) * sizeof *v);
    if (!v) return -1;
    size_t k = 0;
    for (const rq_source *src = s->sources; src; src = src->next) {
        if (src->path[0] == '<' || !strcmp(src->path, study_path)) continue;
        int dup = 0;
        for (size_t j = 0; j < k; j++) dup |= !strcmp(v[j]->path, src->path);
        if (!dup) v[k++] = src;
    }
    sort_by_rel_path(v, k, study_path, ndir);
    for (size_t i = 0; i < k; i++) {
        char tag[64];
        const char *rp = rel_path(v[i]->path, study_path, ndir);
        int len = snprintf(tag, sizeof tag, "\nfile:%zu:", v[i]->len);
        rq_sha256_update(&h, rp, strlen(rp));
        rq_sha256_update(&h, tag, (size_t)len);
        rq_sha256_update(&h, v[i]->text, v[i]->len);
    }
    /* and the bytes of every data file (matrices), by relative path */
    n = 0;
    for (const rq_source *d = s->data; d; d = d->next) n++;
    const rq_source **dv = rq_salloc(s, (n + 1) * sizeof *dv);
    unsigned char *buf = rq_malloc(1 << 16);
    if (!dv || !buf) {
        rq_free(buf);
        s->oom = 1;
        return -1;
    }
    k = 0;
    for (const rq_source *d = s->data; d; d = d->next) dv[k++] = d;
    sort_by_rel_path(dv, k, study_path, ndir);
    for (size_t i = 0; i < k; i++) {
        const char *rp = rel_path(dv[i]->path, study_path, ndir);
        rq_sha256_update(&h, "\ndata:", 6);
        rq_sha256_update(&h, rp, strlen(rp));
        FILE *f = fopen(dv[i]->path, "rb");
        if (!f) {
            rq_sha256_update(&h, "\nunreadable", 11); /* the run will say why */
            continue;
        }
        size_t got, total = 0;
        while ((got = fread(buf, 1, 1 << 16, f)) > 0) {
            rq_sha256_update(&h, buf, got);
            total += got;
        }
        fclose(f);
        char tag[32];
        int len = snprintf(tag, sizeof tag, "\n%zu", total);
        rq_sha256_update(&h, tag, (size_t)len);
    }
    rq_free(buf);
    rq_sha256_hex(&h, hex);
    return 0;
}

static int metric_at(rq_session *s, const rq_batch *b, const rq_node *n, rq_metric *m)
{
    char err[256];
    if (rq_metric_parse(b, n->text, m, err, sizeof err) != 0) {
        rq_error(s, n->span, "bad-metric", "%s", err);
        return -1;
    }
    return 0;
}

/* Default columns: per configuration pi and a_v.max, and the overall
 * maximum PI when the study rates the overall cabin. */
static int default_columns(rq_batch *b)
{
    size_t per = b->overall ? 3 : 2;
    b->col = rq_calloc(b->nconf * per + 1, sizeof *b->col);
    if (!b->col) return -1;
    const char *names[3] = {"pi", "a_v.max", "overall.pi_max"};
    for (size_t c = 0; c < b->nconf; c++)
        for (size_t k = 0; k < per; k++) {
            char text[512];
            snprintf(text, sizeof text, "%s:%s", b->conf_name[c], names[k]);
            char err[256];
            if (rq_metric_parse(b, text, &b->col[b->ncols], err, sizeof err) != 0) return -1;
            b->ncols++;
        }
    return 0;
}

static int columns(rq_session *s, rq_batch *b, const rq_node *res)
{
    if (!res) return default_columns(b);
    b->col = rq_calloc(res->n * b->nconf + 1, sizeof *b->col);
    if (!b->col) return -1;
    int bad = 0;
    for (size_t i = 0; i < res->n; i++) {
        const char *t = res->items[i]->text;
        if (strchr(t, ':') || b->nconf == 1) {
            if (metric_at(s, b, res->items[i], &b->col[b->ncols]) != 0) bad++;
            else b->ncols++;
            continue;
        }
        for (size_t c = 0; c < b->nconf; c++) { /* no configuration: one column each */
            char text[512];
            snprintf(text, sizeof text, "%s:%s", b->conf_name[c], t);
            char err[256];
            if (rq_metric_parse(b, text, &b->col[b->ncols], err, sizeof err) != 0) {
                rq_error(s, res->items[i]->span, "bad-metric", "%s", err);
                bad++;
                break;
            }
            b->ncols++;
        }
    }
    return bad ? -1 : 0;
}

/* Population: distributions per parameter; independent draws per seat for
 * occupant./seat. paths when per_seat (the default). */
typedef struct popspec {
    size_t n;
    const rq_node **key;
    rq_dist *d;
    int *mean_given;
    double *nominal;
} popspec;

static int pop_dist(rq_session *s, rq_scope *sc, const rq_node *key, const rq_node *v, rq_dist *d, int *mean_given)
{
    const rq_node *dist = rq_map_get(v, "dist");
    d->kind = !dist || !strcmp(dist->text, "normal") ? RQ_DIST_NORMAL
              : !strcmp(dist->text, "lognormal")     ? RQ_DIST_LOGNORMAL
                                                     : RQ_DIST_UNIFORM;
    d->lo = -INFINITY;
    d->hi = INFINITY;
    const rq_node *mn = rq_map_get(v, "mean"), *cv = rq_map_get(v, "cv"), *within = rq_map_get(v, "within");
    const rq_node *bounds = rq_map_get(v, "bounds");
    *mean_given = mn != NULL;
    if (mn && rq_eval(s, sc, mn, &d->mean) != 0) return -1;
    if (cv && rq_eval(s, sc, cv, &d->cv) != 0) return -1;
    if (d->kind != RQ_DIST_UNIFORM && !cv) {
        rq_error(s, key->span, "missing-key", "'%s': a %s distribution needs 'cv' (coefficient of variation)", key->text,
                 d->kind == RQ_DIST_NORMAL ? "normal" : "lognormal");
        return -1;
    }
    if (cv && !(d->cv >= 0)) {
        rq_error(s, cv->span, "range", "cv must not be negative, got %.17g", d->cv);
        return -1;
    }
    if (bounds) {
        if (rq_eval(s, sc, bounds->items[0], &d->lo) || rq_eval(s, sc, bounds->items[1], &d->hi)) return -1;
        if (!(d->lo < d->hi)) {
            rq_error(s, bounds->span, "range", "bounds must be increasing, got [%.17g, %.17g]", d->lo, d->hi);
            return -1;
        }
    }
    if (within) {
        double w;
        if (rq_eval(s, sc, within, &w) != 0) return -1;
        if (!(w > 0)) {
            rq_error(s, within->span, "range", "within must be a positive fraction, got %.17g", w);
            return -1;
        }
        d->cv = d->kind == RQ_DIST_UNIFORM && !cv ? 0 : d->cv;
        d->lo = -w; /* relative: fixed up once the mean is known */
        d->hi = w;
        return 1;   /* bounds relative to the mean */
    }
    if (d->kind == RQ_DIST_UNIFORM && !bounds) {
        rq_error(s, key->span, "missing-key", "'%s': a uniform distribution needs 'bounds' or 'within'", key->text);
        return -1;
    }
    return 0;
}

/* Cholesky factor (lower, row-major n x n) of a correlation matrix; -1 when
 * it is not positive definite. */
/* The lower Cholesky factor L of the correlation matrix a (n-by-n, unit
 * diagonal), kept row by row (L(i, j) at a[i n + j]): LAPACK's dpotrf of
 * the same array read column by column gives U = L^T in its upper triangle.
 * A pivot L(j, j)^2 at most 1e-12 (relative to the unit diagonal) means
 * correlations within rounding of a linear dependence: refused like a
 * matrix that is not positive definite, since the draws would amplify
 * rounding by 1e6. */
static int cholesky(double *a, size_t n)
{
    if (rq_la_cholesky(n, a, n, 1) != RQ_LA_OK) return -1;
    for (size_t j = 0; j < n; j++)
        if (!(a[j * n + j] * a[j * n + j] > 1e-12)) return -1;
    return 0;
}

static double draw_one(const rq_dist *d, double z)
{
    switch (d->kind) {
    case RQ_DIST_NORMAL: return d->mean * (1 + d->cv * z);
    case RQ_DIST_LOGNORMAL: {
        double s2 = log1p(d->cv * d->cv);
        return exp(log(d->mean) - s2 / 2 + sqrt(s2) * z);
    }
    default: return d->lo + (d->hi - d->lo) * 0.5 * erfc(-z / sqrt(2.0));
    }
}

static int population(rq_session *s, rq_scope *sc, rq_batch *b, const rq_node *pop, const rq_rt_study *st,
                      const double *nominal)
{
    const rq_node *params = rq_map_get(pop, "params"), *samples = rq_map_get(pop, "samples");
    const rq_node *seed = rq_map_get(pop, "seed"), *ps = rq_map_get(pop, "per_seat");
    const rq_node *corr = rq_map_get(pop, "correlation"), *pct = rq_map_get(pop, "percentiles");
    int per_seat = !ps || ps->boolean;
    size_t np = params->n;
    double ns, sd = 1;
    if (rq_eval(s, sc, samples, &ns) != 0 || (seed && rq_eval(s, sc, seed, &sd) != 0)) return -1;
    if (!(ns >= 1 && ns <= 1e6 && ns == floor(ns))) {
        rq_error(s, samples->span, "range", "samples must be a whole number from 1 to 1000000, got %.17g", ns);
        return -1;
    }
    b->seed = (unsigned long long)fabs(sd);
    rq_dist *d = rq_calloc(np + 1, sizeof *d);
    double *L = rq_calloc(np * np + 1, sizeof *L);
    size_t *units = rq_calloc(st->nseats + 1, sizeof *units);
    double *z = rq_calloc(np + 1, sizeof *z), *zc = rq_calloc(np + 1, sizeof *zc);
    int rc = -1;
    if (!d || !L || !units || !z || !zc) goto done;
    for (size_t k = 0; k < np; k++) {
        const rq_node *key = params->pairs[k].key;
        int mg;
        int rel = pop_dist(s, sc, key, params->pairs[k].val, &d[k], &mg);
        if (rel < 0) goto done;
        if (!mg) d[k].mean = nominal[k];
        if (!(d[k].mean > 0) && d[k].kind == RQ_DIST_LOGNORMAL) {
            rq_error(s, key->span, "range", "'%s': a lognormal distribution needs a positive mean, got %.17g", key->text,
                     d[k].mean);
            goto done;
        }
        if (rel) {
            double w = d[k].hi;
            d[k].lo = d[k].mean * (1 - w);
            d[k].hi = d[k].mean * (1 + w);
            if (d[k].lo > d[k].hi) {
                double t = d[k].lo;
                d[k].lo = d[k].hi;
                d[k].hi = t;
            }
        }
        if (per_seat && strncmp(key->text, "occupant.", 9) != 0 && strncmp(key->text, "seat.", 5) != 0) {
            rq_diag *dg = rq_error(s, key->span, "override-path",
                                   "'%s': with per_seat (the default) every parameter is an occupant.P or seat.P path",
                                   key->text);
            rq_diag_note(s, dg, "write per_seat: false to draw one value per sample for every seat");
            goto done;
        }
    }
    for (size_t i = 0; i < np; i++) L[i * np + i] = 1;
    if (corr) {
        if (corr->n != np) {
            rq_error(s, corr->span, "correlation", "the correlation matrix has %zu rows for %zu parameters", corr->n, np);
            goto done;
        }
        for (size_t i = 0; i < np; i++) {
            const rq_node *row = corr->items[i];
            if (row->n != np) {
                rq_error(s, row->span, "correlation", "row %zu has %zu entries for %zu parameters", i + 1, row->n, np);
                goto done;
            }
            for (size_t j = 0; j < np; j++)
                if (rq_eval(s, sc, row->items[j], &L[i * np + j]) != 0) goto done;
        }
        for (size_t i = 0; i < np; i++)
            for (size_t j = 0; j < np; j++)
                if (L[i * np + j] != L[j * np + i] || (i == j && L[i * np + j] != 1) || fabs(L[i * np + j]) > 1) {
                    rq_error(s, corr->items[i]->items[j]->span, "correlation",
                             "a correlation matrix is symmetric with a unit diagonal and entries in [-1, 1]");
                    goto done;
                }
        if (cholesky(L, np) != 0) {
            rq_error(s, corr->span, "correlation", "the correlation matrix is not positive definite");
            goto done;
        }
    }
    /* units: the seats drawn independently (every seat with the network) */
    size_t nu = 0;
    if (per_seat) {
        for (size_t i = 0; i < st->nseats; i++) {
            int all_have = 1;
            for (size_t k = 0; k < np; k++)
                if (!strncmp(params->pairs[k].key->text, "occupant.", 9) && !st->seat[i].has_occupant) all_have = 0;
            if (all_have) units[nu++] = i;
        }
    } else {
        nu = 1;
    }
    b->kind = RQ_SWEEP_POPULATION;
    b->nparams = nu * np;
    b->npoints = (size_t)ns;
    b->param = rq_calloc(b->nparams + 1, sizeof *b->param);
    b->values = rq_malloc((b->npoints * b->nparams + 1) * sizeof *b->values);
    if (!b->param || !b->values) goto done;
    for (size_t u = 0; u < nu; u++)
        for (size_t k = 0; k < np; k++) {
            const rq_node *key = params->pairs[k].key;
            rq_bparam *p = &b->param[u * np + k];
            if (bparam_set(p, key) != 0) goto done;
            if (per_seat) {
                rq_free(p->path);
                char *path = rq_sprintf(s, "seat.%s.%s", st->seat[units[u]].name, key->text);
                p->path = cp(path);
                if (!p->path) goto done;
            }
        }
    rq_rng rng;
    rq_rng_seed(&rng, b->seed);
    for (size_t i = 0; i < b->npoints; i++)
        for (size_t u = 0; u < nu; u++) {
            int tries = 0;
            for (;;) {
                for (size_t k = 0; k < np; k++) z[k] = rq_norm_ppf(rq_rng_uniform(&rng));
                int ok = 1;
                for (size_t k = 0; k < np; k++) {
                    zc[k] = 0;
                    for (size_t j = 0; j <= k; j++) zc[k] += L[k * np + j] * z[j];
                    double x = draw_one(&d[k], zc[k]);
                    if (!(x >= d[k].lo && x <= d[k].hi)) ok = 0;
                    b->values[i * b->nparams + u * np + k] = x;
                }
                if (ok) break;
                if (++tries == 1000) {
                    rq_error(s, params->span, "truncation",
                             "1000 draws in a row fell outside the bounds; widen them or lower cv");
                    goto done;
                }
            }
        }
    b->npct = 0;
    if (pct) {
        for (size_t i = 0; i < pct->n && i < 16; i++) {
            if (rq_eval(s, sc, pct->items[i], &b->pct[i]) != 0) goto done;
            if (!(b->pct[i] >= 0 && b->pct[i] <= 100)) {
                rq_error(s, pct->items[i]->span, "range", "a percentile is between 0 and 100, got %.17g", b->pct[i]);
                goto done;
            }
            b->npct++;
        }
    } else {
        b->pct[0] = 5;
        b->pct[1] = 50;
        b->pct[2] = 95;
        b->npct = 3;
    }
    rc = 0;
done:
    rq_free(d);
    rq_free(L);
    rq_free(units);
    rq_free(z);
    rq_free(zc);
    return rc;
}

static int optimize(rq_session *s, rq_scope *sc, rq_batch *b, const rq_node *opt)
{
    const rq_node *vars = rq_map_get(opt, "variables"), *obj = rq_map_get(opt, "objective");
    const rq_node *over = rq_map_get(opt, "over"), *agg = rq_map_get(opt, "aggregate");
    const rq_node *meth = rq_map_get(opt, "method"), *maxe = rq_map_get(opt, "max_evaluations");
    const rq_node *xt = rq_map_get(opt, "xtol_rel"), *ft = rq_map_get(opt, "ftol_rel");
    const rq_node *mx = rq_map_get(opt, "maximize");
    b->nvar = vars->n;
    if (b->nvar > RQ_OPT_MAX_VARS) {
        rq_error(s, vars->span, "too-many-variables", "at most %d variables, got %zu", RQ_OPT_MAX_VARS, b->nvar);
        return -1;
    }
    b->var = rq_calloc(b->nvar + 1, sizeof *b->var);
    b->lo = rq_calloc(b->nvar + 1, sizeof *b->lo);
    b->hi = rq_calloc(b->nvar + 1, sizeof *b->hi);
    b->x0 = rq_calloc(b->nvar + 1, sizeof *b->x0);
    b->step = rq_calloc(b->nvar + 1, sizeof *b->step);
    if (!b->var || !b->lo || !b->hi || !b->x0 || !b->step) return -1;
    for (size_t k = 0; k < b->nvar; k++) {
        const rq_node *key = vars->pairs[k].key, *v = vars->pairs[k].val;
        if (bparam_set(&b->var[k], key) != 0) return -1;
        const rq_node *st = rq_map_get(v, "start"), *step = rq_map_get(v, "step");
        if (rq_eval(s, sc, rq_map_get(v, "from"), &b->lo[k]) || rq_eval(s, sc, rq_map_get(v, "to"), &b->hi[k])) return -1;
        if (!(b->lo[k] < b->hi[k])) {
            rq_error(s, v->span, "range", "'%s': from must be below to, got %.17g and %.17g", key->text, b->lo[k], b->hi[k]);
            return -1;
        }
        b->x0[k] = (b->lo[k] + b->hi[k]) / 2;
        if (st && rq_eval(s, sc, st, &b->x0[k]) != 0) return -1;
        if (!(b->x0[k] >= b->lo[k] && b->x0[k] <= b->hi[k])) {
            rq_error(s, st->span, "range", "'%s': start %.17g is outside [%.17g, %.17g]", key->text, b->x0[k], b->lo[k],
                     b->hi[k]);
            return -1;
        }
        b->step[k] = (b->hi[k] - b->lo[k]) / 4;
        if (step && rq_eval(s, sc, step, &b->step[k]) != 0) return -1;
    }
    if (metric_at(s, b, obj, &b->objective) != 0) return -1;
    b->maximize = mx && mx->boolean;
    b->agg_mean = agg && !strcmp(agg->text, "mean");
    b->method = meth && !strcmp(meth->text, "cobyla") ? RQ_OPT_COBYLA : RQ_OPT_BOBYQA;
    double v = 200;
    if (maxe && rq_eval(s, sc, maxe, &v) != 0) return -1;
    b->max_evals = (int)v;
    b->xtol_rel = 1e-6;
    b->ftol_rel = 1e-10;
    if (xt && rq_eval(s, sc, xt, &b->xtol_rel) != 0) return -1;
    if (ft && rq_eval(s, sc, ft, &b->ftol_rel) != 0) return -1;
    if (over) {
        if (points_from(s, sc, rq_map_get(over, "grid"), rq_map_get(over, "list"), &b->nover_params, &b->over_param,
                        &b->nover, &b->over_values, NULL, NULL) != 0)
            return -1;
        for (size_t i = 0; i < b->nover_params; i++)
            for (size_t k = 0; k < b->nvar; k++)
                if (!strcmp(b->over_param[i].path, b->var[k].path)) {
                    rq_error(s, bparam_span(&b->over_param[i]), "duplicate", "'%s' is both a variable and swept by over:",
                             b->var[k].path);
                    return -1;
                }
    }
    b->has_optimize = 1;
    return 0;
}

/* Probe every path of the batch sections by loading the study once:
 * errors for paths that take nowhere; nominal values recorded. */
static int probe_load(rq_session *s, const rq_batch *b, const char *path, size_t n, const rq_node **keys,
                      double *nominal, rq_rt_study **out)
{
    /* a table of its own, with the session's --set (carry_session) first:
     * the probe load sees the study as every point will */
    s->ovr = NULL;
    for (size_t k = 0; k < b->nfixed; k++) {
        const char *label = "--set";
        rq_span sp = {{label, 0, 0}, {label, 0, 0}};
        if (rq_override_add(s, b->fixed_path[k], b->fixed_value[k], sp, 0) < 0) return -1;
    }
    long *ids = rq_salloc(s, (n + 1) * sizeof *ids);
    if (!ids) return -1;
    for (size_t i = 0; i < n; i++)
        if ((ids[i] = rq_override_add(s, keys[i]->text, 0, keys[i]->span, 1)) < 0) return -1;
    rq_status st = rq_study_load(s, path, out);
    if (st != RQ_OK) return -1;
    if (rq_session_check_overrides(s)) return -1;
    for (size_t i = 0; i < n; i++)
        if (rq_override_probed(s, ids[i], &nominal[i]) != 0) nominal[i] = NAN;
    return 0;
}

static void collect_keys(const rq_node *m, const rq_node **keys, size_t *n)
{
    for (size_t i = 0; m && i < m->n; i++) keys[(*n)++] = m->pairs[i].key;
}

/* The --set overrides and the limits of s, for the points (each in a
 * session of its own).  A path both set and swept is an error. */
static int carry_session(rq_session *s, rq_batch *b, const rq_node **keys, size_t nk)
{
    memcpy(b->limit, s->limit, sizeof b->limit);
    b->max_errors = s->max_errors;
    size_t n = rq_override_list(s, NULL, NULL, 0);
    if (!n) return 0;
    const char **paths = rq_salloc(s, n * sizeof *paths);
    double *values = rq_salloc(s, n * sizeof *values);
    b->fixed_path = rq_calloc(n, sizeof *b->fixed_path);
    b->fixed_value = rq_calloc(n, sizeof *b->fixed_value);
    if (!paths || !values || !b->fixed_path || !b->fixed_value) return -1;
    rq_override_list(s, paths, values, n);
    for (size_t i = 0; i < n; i++) {
        for (size_t k = 0; k < nk; k++)
            if (!strcmp(keys[k]->text, paths[i])) {
                rq_diag *d = rq_error(s, keys[k]->span, "override-swept", "'%s' is both swept here and set with --set",
                                      paths[i]);
                rq_diag_note(s, d, "give it in one place: the sweep's values, or --set and no sweep of it");
                return -1;
            }
        if (!(b->fixed_path[i] = cp(paths[i]))) return -1;
        b->fixed_value[i] = values[i];
        b->nfixed = i + 1;
    }
    return 0;
}

/* The --set values enter the base hash: a sweep resumed with other values
 * computes its points again. */
static void hash_fixed(rq_batch *b)
{
    if (!b->nfixed) return;
    rq_sha256 h;
    rq_sha256_init(&h);
    rq_sha256_update(&h, b->base_hash, strlen(b->base_hash));
    for (size_t i = 0; i < b->nfixed; i++) {
        char v[40];
        int len = snprintf(v, sizeof v, "=%.17g", b->fixed_value[i]);
        rq_sha256_update(&h, "\nset:", 5);
        rq_sha256_update(&h, b->fixed_path[i], strlen(b->fixed_path[i]));
        rq_sha256_update(&h, v, (size_t)len);
    }
    rq_sha256_hex(&h, b->base_hash);
}

static rq_status batch_load(rq_session *s, const char *path, rq_batch **out)
{
    *out = NULL;
    rq_doc *doc = rq_doc_load(s, path, "study", NULL, NULL, rq_nospan);
    if (!doc) return s->oom ? RQ_ERR_NOMEM : RQ_ERR_INPUT;
    const rq_node *raw = rq_load_file(s, path);
    if (!raw) return RQ_ERR_INPUT;
    const rq_node *sw = rq_map_get(raw, "sweep"), *pop = rq_map_get(raw, "population");
    const rq_node *opt = rq_map_get(raw, "optimize");
    rq_rt_study *st = NULL;
    rq_batch *b = rq_calloc(1, sizeof *b);
    if (!b) return RQ_ERR_NOMEM;
    b->study_path = cp(path);
    if (!b->study_path) goto fail;
    if (sw && pop) {
        rq_error(s, pop->span, "batch", "a study has a sweep: or a population:, not both");
        goto fail;
    }
    /* every path named in the batch sections */
    size_t nk = 0, cap = 8;
    const rq_node *sw_grid = sw ? rq_map_get(sw, "grid") : NULL, *sw_list = sw ? rq_map_get(sw, "list") : NULL;
    const rq_node *sw_lhs = sw ? rq_map_get(sw, "lhs") : NULL;
    const rq_node *lhs_params = sw_lhs ? rq_map_get(sw_lhs, "params") : NULL;
    const rq_node *pop_params = pop ? rq_map_get(pop, "params") : NULL;
    const rq_node *vars = opt ? rq_map_get(opt, "variables") : NULL, *over = opt ? rq_map_get(opt, "over") : NULL;
    const rq_node *over_m = over ? (rq_map_get(over, "grid") ? rq_map_get(over, "grid") : rq_map_get(over, "list")) : NULL;
    /* a grid crosses its values and a list pairs them: one section cannot
     * be both, and taking one would drop the other's points unseen */
    const rq_node *sect[2] = {sw, over};
    for (int i = 0; i < 2; i++)
        if (sect[i] && rq_map_get(sect[i], "grid") && rq_map_get(sect[i], "list")) {
            const rq_node *at = rq_map_get(sect[i], "list");
            for (size_t k = 0; k < sect[i]->n; k++)
                if (!strcmp(sect[i]->pairs[k].key->text, "list")) at = sect[i]->pairs[k].key;
            rq_diag *d = rq_error(s, at->span, "batch", "%s has both grid: and list:; give one",
                                  i ? "optimize.over" : "the sweep");
            rq_diag_note(s, d, "grid: runs every combination of its values, list: runs its rows of values in step");
            goto fail;
        }
    const rq_node *maps[6] = {sw_grid, sw_list, lhs_params, pop_params, vars, over_m};
    for (int i = 0; i < 6; i++) cap += maps[i] ? maps[i]->n : 0;
    const rq_node **keys = rq_salloc(s, cap * sizeof *keys);
    double *nominal = rq_salloc(s, cap * sizeof *nominal);
    if (!keys || !nominal) goto fail;
    for (int i = 0; i < 6; i++) collect_keys(maps[i], keys, &nk);
    if (carry_session(s, b, keys, nk) != 0) goto fail;
    if (probe_load(s, b, path, nk, keys, nominal, &st) != 0) goto fail;
    /* names for the metrics */
    b->study_name = cp(st->name);
    b->nconf = st->nconf;
    b->nseats = st->nseats;
    b->overall = st->eval_overall;
    b->conf_name = rq_calloc(b->nconf + 1, sizeof *b->conf_name);
    b->seat_name = rq_calloc(b->nseats + 1, sizeof *b->seat_name);
    b->crew = rq_calloc(b->nseats + 1, 1);
    if (!b->study_name || !b->conf_name || !b->seat_name || !b->crew) goto fail;
    for (size_t c = 0; c < b->nconf; c++)
        if (!(b->conf_name[c] = cp(st->conf[c].name))) goto fail;
    for (size_t i = 0; i < b->nseats; i++) {
        if (!(b->seat_name[i] = cp(st->seat[i].name))) goto fail;
        b->crew[i] = (unsigned char)st->seat[i].crew;
    }
    if (base_hash(s, raw, path, b->base_hash) != 0) goto fail;
    hash_fixed(b);
    rq_scope *sc = doc->scope;
    if (sw) {
        const rq_node *seed = rq_map_get(sw_lhs, "seed");
        if (sw_grid || sw_list) {
            b->kind = sw_grid ? RQ_SWEEP_GRID : RQ_SWEEP_LIST;
            if (points_from(s, sc, sw_grid, sw_list, &b->nparams, &b->param, &b->npoints, &b->values, &b->ndims,
                            b->shape) != 0)
                goto fail;
            if (sw_list) b->ndims = 1, b->shape[0] = b->npoints;
        } else {
            double ns, sd = 1;
            const rq_node *samples = rq_map_get(sw_lhs, "samples");
            if (rq_eval(s, sc, samples, &ns) != 0 || (seed && rq_eval(s, sc, seed, &sd) != 0)) goto fail;
            if (!(ns >= 1 && ns <= 1e7 && ns == floor(ns))) {
                rq_error(s, samples->span, "range", "samples must be a whole number from 1 to 10000000, got %.17g", ns);
                goto fail;
            }
            b->kind = RQ_SWEEP_LHS;
            b->seed = (unsigned long long)fabs(sd);
            b->nparams = lhs_params->n;
            b->npoints = (size_t)ns;
            b->param = rq_calloc(b->nparams + 1, sizeof *b->param);
            double *lo = rq_salloc(s, (b->nparams + 1) * sizeof *lo), *hi = rq_salloc(s, (b->nparams + 1) * sizeof *hi);
            int *lg = rq_salloc(s, (b->nparams + 1) * sizeof *lg);
            b->values = rq_malloc((b->npoints * b->nparams + 1) * sizeof *b->values);
            if (!b->param || !b->values || !lo || !hi || !lg) goto fail;
            for (size_t k = 0; k < b->nparams; k++) {
                const rq_node *v = lhs_params->pairs[k].val, *scale = rq_map_get(v, "scale");
                if (bparam_set(&b->param[k], lhs_params->pairs[k].key) != 0) goto fail;
                if (rq_eval(s, sc, rq_map_get(v, "from"), &lo[k]) || rq_eval(s, sc, rq_map_get(v, "to"), &hi[k])) goto fail;
                lg[k] = scale && !strcmp(scale->text, "log");
                if (lg[k] && !(lo[k] > 0 && hi[k] > 0)) {
                    rq_error(s, v->span, "range", "a log scale needs positive bounds, got %.17g and %.17g", lo[k], hi[k]);
                    goto fail;
                }
            }
            rq_rng rng;
            rq_rng_seed(&rng, b->seed);
            if (rq_lhs(&rng, b->npoints, b->nparams, b->values) != 0) goto fail;
            for (size_t i = 0; i < b->npoints; i++)
                for (size_t k = 0; k < b->nparams; k++) {
                    double u = b->values[i * b->nparams + k];
                    b->values[i * b->nparams + k] =
                        lg[k] ? exp(log(lo[k]) + u * (log(hi[k]) - log(lo[k]))) : lo[k] + u * (hi[k] - lo[k]);
                }
            b->ndims = 1;
            b->shape[0] = b->npoints;
        }
        if (columns(s, b, rq_map_get(sw, "results")) != 0) goto fail;
        b->has_sweep = 1;
    }
    if (pop) {
        size_t off = (sw_grid ? sw_grid->n : 0) + (sw_list ? sw_list->n : 0) + (lhs_params ? lhs_params->n : 0);
        if (population(s, sc, b, pop, st, nominal + off) != 0) goto fail;
        if (columns(s, b, rq_map_get(pop, "results")) != 0) goto fail;
        b->has_sweep = 1;
    }
    if (opt && optimize(s, sc, b, opt) != 0) goto fail;
    if (!sw && !pop && !opt) {
        rq_error(s, raw->span, "batch", "the study has no sweep:, population: or optimize: section");
        goto fail;
    }
    rq_rt_study_free(st);
    if (rq_session_error_count(s)) {
        rq_batch_free(b);
        return RQ_ERR_INPUT;
    }
    *out = b;
    return RQ_OK;
fail:
    rq_rt_study_free(st);
    rq_batch_free(b);
    return s->oom ? RQ_ERR_NOMEM : RQ_ERR_INPUT;
}

/* The session records a failure with its status, so that
 * rq_session_status/errmsg tell an out-of-memory apart from bad input. */
rq_status rq_batch_load(rq_session *s, const char *path, rq_batch **out)
{
    return rq_session_fail(s, batch_load(s, path, out), NULL);
}
