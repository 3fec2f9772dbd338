/*
 * plant_sparse.c — the `sparse:` source of a `kind: plant`: a
 * finite-element-scale structural plant M q'' + C q' + K q = V f, y = V^T q
 * with sparse M, K and optional C (viscous) and loss factor eta
 * (K (1 + j eta)), read from Matrix Market coordinate files, and a DOF map
 * giving the grid id and component (1..6, NASTRAN's T1 T2 T3 R1 R2 R3) of
 * every matrix row (docs/studies.md, "Sparse plants").
 *
 * Channels: every DOF of a grid named in `grids:` ("<name>.x" ... "<name>.rz",
 * as a network plant names node DOFs) and the `channels:` along a direction
 * at a named grid; each is a column of V (collocated force in, displacement
 * out), so every channel is a port.  The 10^5 other DOFs are not channels.
 *
 * Checks, each a positioned error (exit 2): the Matrix Market header and
 * size line; indices out of range (line and column of the index); a
 * non-finite value; entries above the diagonal of a file with symmetric
 * storage; matrices of different orders; M, C or K not symmetric to 1e-12
 * of its largest entry when stored `general` (a structural plant is
 * symmetric: the line of the first offending entry); a DOF map whose row
 * count differs from the matrices', a component outside 1..6, a repeated
 * (grid, component); a grid of `grids:` absent from the DOF map.  The
 * session's limits apply: file-bytes to each file, matrix-entries to the
 * stored entries of each matrix.
 */
#include <errno.h>
#include <math.h>
#include <stdarg.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "front.h"
#include "matread.h"
#include "nastran.h"
#include "net.h"
#include "plant.h"
#include "plant_sparse.h"
#include "sparse.h"

typedef struct mm {
    size_t n, nnz;    /* order, entries (after mirroring) */
    size_t *i, *j;
    double *v;
    int *line;        /* line of each stored entry (mirrors share it) */
    int symmetric;    /* symmetric storage */
} mm;

static void mm_free(mm *m)
{
    rq_free(m->i);
    rq_free(m->j);
    rq_free(m->v);
    rq_free(m->line);
    memset(m, 0, sizeof *m);
}

/* A positioned error in a data file, with the YAML field as context. */
static void file_error(rq_session *s, const char *path, int line, int col, const rq_node *at, const char *what,
                       const char *fmt, ...) __attribute__((format(printf, 7, 8)));
static void file_error(rq_session *s, const char *path, int line, int col, const rq_node *at, const char *what,
                       const char *fmt, ...)
{
    char msg[512];
    va_list ap;
    va_start(ap, fmt);
    vsnprintf(msg, sizeof msg, fmt, ap);
    va_end(ap);
    rq_span sp = {{path, line, col > 0 ? col : 1}, {path, line, (col > 0 ? col : 1) + 1}};
    rq_diag *d = rq_error(s, line > 0 ? sp : at->span, "matrix", "%s", msg);
    if (line > 0) rq_diag_context(s, d, at->span, "while reading %s", what);
}

static size_t limit_entries(const rq_session *s)
{
    long long v = rq_session_limit(s, RQ_LIMIT_MATRIX_ENTRIES);
    return v > 0 ? (size_t)v : RQ_MATRIX_MAX_ENTRIES;
}

/* Next token of line l from *p: its start column (1-based) and end. */
static const char *token(const char *l, const char **p, size_t *len, int *col)
{
    const char *q = *p;
    while (*q == ' ' || *q == '\t') q++;
    if (!*q || *q == '\n' || *q == '\r') return NULL;
    const char *t = q;
    while (*q && *q != ' ' && *q != '\t' && *q != '\n' && *q != '\r') q++;
    *len = (size_t)(q - t);
    *col = (int)(t - l) + 1;
    *p = q;
    return t;
}

static int tok_is(const char *t, size_t len, const char *w)
{
    if (strlen(w) != len) return 0;
    for (size_t k = 0; k < len; k++)
        if ((t[k] | 0x20) != w[k]) return 0;
    return 1;
}

/* An unsigned index token: 1..max, else -1 (not a number) or 0 (out of range). */
static long long parse_index(const char *t, size_t len, size_t max, size_t *out)
{
    size_t v = 0;
    if (len == 0 || len > 19) return -1;
    for (size_t k = 0; k < len; k++) {
        if (t[k] < '0' || t[k] > '9') return -1;
        v = v * 10 + (size_t)(t[k] - '0');
    }
    *out = v;
    return v >= 1 && v <= max ? 1 : 0;
}

/* Read a Matrix Market coordinate file (real or integer; general or
 * symmetric) into triplets, the mirror of a symmetric file's off-diagonal
 * entries added; n_expect > 0 demands that order. */
static int mm_read(rq_session *s, const char *path, const rq_node *at, const char *what, size_t n_expect,
                   const char *n_from, mm *m)
{
    memset(m, 0, sizeof *m);
    FILE *f = NULL;
    char msg[256];
    int over = 0, rc = -1;
    if (rq_file_open(path, rq_session_limit(s, RQ_LIMIT_FILE_BYTES), &f, msg, sizeof msg, &over) != RQ_OK) {
        rq_diag *d = rq_error(s, at->span, "matrix", "%s: %s: %s", what, path, msg);
        if (over) rq_diag_limit(d, RQ_LIMIT_FILE_BYTES);
        return -1;
    }
    rq_data_file_add(s, path);
    char *l = NULL;
    size_t cap = 0, stored = 0, have = 0;
    int line = 0, header = 0, sized = 0;
    ssize_t got;
    while ((got = getline(&l, &cap, f)) > 0) {
        line++;
        if ((size_t)got != strlen(l)) {
            file_error(s, path, line, 1, at, what, "a NUL byte in the file");
            goto done;
        }
        const char *p = l, *t;
        size_t len;
        int col;
        if (!header) {
            const char *w[5];
            size_t wl[5];
            int wc[5], k = 0;
            while (k < 5 && (t = token(l, &p, &len, &col))) w[k] = t, wl[k] = len, wc[k] = col, k++;
            if (k < 5 || !tok_is(w[0], wl[0], "%%matrixmarket") || !tok_is(w[1], wl[1], "matrix")) {
                file_error(s, path, line, 1, at, what,
                           "expected the Matrix Market header '%%%%MatrixMarket matrix coordinate real general|symmetric'");
                goto done;
            }
            if (!tok_is(w[2], wl[2], "coordinate")) {
                file_error(s, path, line, wc[2], at, what,
                           "a sparse plant matrix must be in 'coordinate' format, got '%.*s'", (int)wl[2], w[2]);
                goto done;
            }
            if (!tok_is(w[3], wl[3], "real") && !tok_is(w[3], wl[3], "integer")) {
                file_error(s, path, line, wc[3], at, what, "expected the field 'real' or 'integer', got '%.*s'",
                           (int)wl[3], w[3]);
                goto done;
            }
            if (tok_is(w[4], wl[4], "symmetric")) m->symmetric = 1;
            else if (!tok_is(w[4], wl[4], "general")) {
                file_error(s, path, line, wc[4], at, what,
                           "expected the symmetry 'general' or 'symmetric' (a structural matrix), got '%.*s'",
                           (int)wl[4], w[4]);
                goto done;
            }
            header = 1;
            continue;
        }
        if (l[0] == '%') continue;
        t = token(l, &p, &len, &col);
        if (!t) continue; /* a blank line */
        if (!sized) {
            size_t v[3];
            int c[3];
            for (int k = 0; k < 3; k++) {
                if (k > 0 && !(t = token(l, &p, &len, &col))) {
                    file_error(s, path, line, (int)(p - l) + 1, at, what, "expected the size line 'rows cols entries'");
                    goto done;
                }
                c[k] = col;
                if (parse_index(t, len, (size_t)-1 / 4, &v[k]) < 0 && !(len == 1 && t[0] == '0')) {
                    file_error(s, path, line, col, at, what, "expected a non-negative integer, got '%.*s'", (int)len, t);
                    goto done;
                }
                if (len == 1 && t[0] == '0') v[k] = 0;
            }
            if (v[0] != v[1] || v[0] == 0) {
                file_error(s, path, line, c[0], at, what, "%s must be square and not empty, got %zu x %zu", what, v[0],
                           v[1]);
                goto done;
            }
            if (n_expect && v[0] != n_expect) {
                file_error(s, path, line, c[0], at, what, "%s is %zu x %zu, %s is %zu x %zu", what, v[0], v[1], n_from,
                           n_expect, n_expect);
                goto done;
            }
            size_t lim = limit_entries(s);
            if (v[2] > lim) {
                char m2[200];
                snprintf(m2, sizeof m2, "%s has %zu stored entries, more than the limit of %zu", what, v[2], lim);
                rq_span sp = {{path, line, c[2]}, {path, line, c[2] + 1}};
                rq_diag *d = rq_error(s, sp, "matrix", "%s", m2);
                rq_diag_limit(d, RQ_LIMIT_MATRIX_ENTRIES);
                goto done;
            }
            m->n = v[0];
            stored = v[2];
            size_t room = m->symmetric ? 2 * stored : stored;
            m->i = rq_malloc((room + 1) * sizeof *m->i);
            m->j = rq_malloc((room + 1) * sizeof *m->j);
            m->v = rq_malloc((room + 1) * sizeof *m->v);
            m->line = rq_malloc((room + 1) * sizeof *m->line);
            if (!m->i || !m->j || !m->v || !m->line) {
                s->oom = 1;
                goto done;
            }
            sized = 1;
            continue;
        }
        if (have == stored) {
            file_error(s, path, line, col, at, what, "more entries than the %zu the size line announces", stored);
            goto done;
        }
        size_t ij[2];
        for (int k = 0; k < 2; k++) {
            if (k > 0 && !(t = token(l, &p, &len, &col))) {
                file_error(s, path, line, (int)(p - l) + 1, at, what, "expected 'row col value'");
                goto done;
            }
            long long r = parse_index(t, len, m->n, &ij[k]);
            if (r < 0) {
                file_error(s, path, line, col, at, what, "expected a %s index, got '%.*s'", k ? "column" : "row",
                           (int)len, t);
                goto done;
            }
            if (r == 0) {
                file_error(s, path, line, col, at, what, "%s index %.*s is out of range 1..%zu", k ? "column" : "row",
                           (int)len, t, m->n);
                goto done;
            }
        }
        if (!(t = token(l, &p, &len, &col))) {
            file_error(s, path, line, (int)(p - l) + 1, at, what, "expected a value after the indices");
            goto done;
        }
        char *end;
        errno = 0;
        double v = strtod(t, &end);
        if (end != t + len || !isfinite(v) || errno == ERANGE) {
            if (!(errno == ERANGE && isfinite(v) && end == t + len)) { /* underflow to a denormal or 0 is fine */
                file_error(s, path, line, col, at, what, "expected a finite number, got '%.*s'", (int)len, t);
                goto done;
            }
        }
        if (token(l, &p, &len, &col)) {
            file_error(s, path, line, col, at, what, "unexpected text after 'row col value'");
            goto done;
        }
        if (m->symmetric && ij[1] > ij[0]) {
            file_error(s, path, line, 1, at, what,
                       "entry (%zu, %zu) is above the diagonal: a symmetric file stores the lower triangle", ij[0],
                       ij[1]);
            goto done;
        }
        size_t e = m->nnz++;
        m->i[e] = ij[0] - 1, m->j[e] = ij[1] - 1, m->v[e] = v, m->line[e] = line;
        if (m->symmetric && ij[0] != ij[1]) {
            e = m->nnz++;
            m->i[e] = ij[1] - 1, m->j[e] = ij[0] - 1, m->v[e] = v, m->line[e] = line;
        }
        have++;
    }
    if (!header || !sized) {
        file_error(s, path, line + 1, 1, at, what, "%s", !header ? "an empty file (expected a Matrix Market header)"
                                                                 : "no size line 'rows cols entries'");
        goto done;
    }
    if (have < stored) {
        file_error(s, path, line + 1, 1, at, what, "%zu entries, the size line announces %zu", have, stored);
        goto done;
    }
    rc = 0;
done:
    free(l);
    fclose(f);
    if (rc != 0) mm_free(m);
    return rc;
}

/* Sort key of a general file's entries: the unordered pair (lo, hi). */
typedef struct ent {
    size_t lo, hi;
    size_t e;
} ent;

static int ent_cmp(const void *a, const void *b)
{
    const ent *x = a, *y = b;
    if (x->lo != y->lo) return x->lo < y->lo ? -1 : 1;
    if (x->hi != y->hi) return x->hi < y->hi ? -1 : 1;
    return x->e < y->e ? -1 : x->e > y->e;
}

/* A general file: symmetric to 1e-12 of its largest entry (sums of
 * duplicates compared). */
static int mm_check_symmetric(rq_session *s, const char *path, const rq_node *at, const char *what, const mm *m)
{
    if (m->symmetric || m->nnz == 0) return 0;
    ent *E = rq_malloc(m->nnz * sizeof *E);
    if (!E) {
        s->oom = 1;
        return -1;
    }
    double big = 0;
    size_t ne = 0;
    for (size_t e = 0; e < m->nnz; e++) {
        big = fmax(big, fabs(m->v[e]));
        if (m->i[e] == m->j[e]) continue;
        E[ne].lo = m->i[e] < m->j[e] ? m->i[e] : m->j[e];
        E[ne].hi = m->i[e] < m->j[e] ? m->j[e] : m->i[e];
        E[ne].e = e;
        ne++;
    }
    qsort(E, ne, sizeof *E, ent_cmp);
    int rc = 0;
    for (size_t a = 0; a < ne && rc == 0;) {
        size_t b = a;
        double low = 0, up = 0; /* sums of (hi, lo) and (lo, hi) */
        size_t first = E[a].e;
        while (b < ne && E[b].lo == E[a].lo && E[b].hi == E[a].hi) {
            size_t e = E[b].e;
            if (m->i[e] > m->j[e]) low += m->v[e];
            else up += m->v[e];
            b++;
        }
        if (fabs(low - up) > 1e-12 * big) {
            /* an OUTPUT4 matrix has no lines: at the YAML field */
            rq_span sp = m->line[first] > 0 ? (rq_span){{path, m->line[first], 1}, {path, m->line[first], 2}} : at->span;
            rq_diag *d = rq_error(s, sp, "not-symmetric",
                                  "%s is not symmetric: entry (%zu, %zu) is %.17g, entry (%zu, %zu) is %.17g", what,
                                  E[a].hi + 1, E[a].lo + 1, low, E[a].lo + 1, E[a].hi + 1, up);
            rq_diag_context(s, d, at->span, "while reading %s", what);
            rq_diag_note(s, d, "a structural plant's M, C and K are symmetric (to 1e-12 of the largest entry); write "
                               "the lower triangle with 'symmetric' storage, or both triangles equal");
            rc = -1;
        }
        a = b;
    }
    rq_free(E);
    return rc;
}

/* The DOF map: "grid,component" per matrix row ('#' comments, blank lines
 * skipped); grid and comp arrays of n entries. */
static int read_dofmap(rq_session *s, const char *path, const rq_node *at, size_t n, long long *grid, int *comp,
                       int **lines_out)
{
    FILE *f = NULL;
    char msg[256];
    int over = 0, rc = -1;
    if (rq_file_open(path, rq_session_limit(s, RQ_LIMIT_FILE_BYTES), &f, msg, sizeof msg, &over) != RQ_OK) {
        rq_diag *d = rq_error(s, at->span, "dofmap", "the DOF map: %s: %s", path, msg);
        if (over) rq_diag_limit(d, RQ_LIMIT_FILE_BYTES);
        return -1;
    }
    rq_data_file_add(s, path);
    int *lines = rq_malloc((n + 1) * sizeof *lines);
    char *l = NULL;
    size_t cap = 0, row = 0;
    int line = 0;
    ssize_t got;
    if (!lines) {
        s->oom = 1;
        goto done;
    }
    while ((got = getline(&l, &cap, f)) > 0) {
        line++;
        char *p = l;
        while (*p == ' ' || *p == '\t') p++;
        if (*p == '#' || *p == '\n' || *p == '\r' || !*p) continue;
        rq_span sp = {{path, line, 1}, {path, line, 2}};
        if (row == n) {
            rq_diag *d = rq_error(s, sp, "dofmap", "the DOF map has more rows than the matrices' %zu DOFs", n);
            rq_diag_context(s, d, at->span, "while reading the DOF map");
            goto done;
        }
        char *end;
        errno = 0;
        long long g = strtoll(p, &end, 10);
        char *q = end;
        while (*q == ' ' || *q == '\t') q++;
        long c = 0;
        int ok = end != p && errno == 0 && g >= 0 && *q == ',';
        if (ok) {
            char *r = q + 1;
            c = strtol(r, &end, 10);
            while (*end == ' ' || *end == '\t' || *end == '\r' || *end == '\n') end++;
            ok = end != r && *end == '\0';
        }
        if (!ok || c < 1 || c > 6) {
            rq_diag *d = ok ? rq_error(s, sp, "dofmap", "component %ld is not one of 1..6 (T1 T2 T3 R1 R2 R3)", c)
                            : rq_error(s, sp, "dofmap", "expected 'grid,component' (a grid id and a component 1..6)");
            rq_diag_context(s, d, at->span, "while reading the DOF map");
            goto done;
        }
        grid[row] = g;
        comp[row] = (int)c;
        lines[row] = line;
        row++;
    }
    if (row < n) {
        rq_span sp = {{path, line + 1, 1}, {path, line + 1, 2}};
        rq_diag *d = rq_error(s, sp, "dofmap", "the DOF map has %zu rows, the matrices %zu DOFs", row, n);
        rq_diag_context(s, d, at->span, "while reading the DOF map");
        goto done;
    }
    rc = 0;
done:
    free(l);
    fclose(f);
    if (rc == 0) *lines_out = lines;
    else rq_free(lines);
    return rc;
}

typedef struct gkey {
    long long grid;
    int comp;
    size_t row;
} gkey;

static int gkey_cmp(const void *a, const void *b)
{
    const gkey *x = a, *y = b;
    if (x->grid != y->grid) return x->grid < y->grid ? -1 : 1;
    if (x->comp != y->comp) return x->comp < y->comp ? -1 : 1;
    return x->row < y->row ? -1 : x->row > y->row;
}

/* The row of (grid, comp) in the sorted keys, or -1. */
static long find_dof(const gkey *k, size_t n, long long grid, int comp)
{
    size_t lo = 0, hi = n;
    while (lo < hi) {
        size_t mid = lo + (hi - lo) / 2;
        if (k[mid].grid < grid || (k[mid].grid == grid && k[mid].comp < comp)) lo = mid + 1;
        else hi = mid;
    }
    return lo < n && k[lo].grid == grid && k[lo].comp == comp ? (long)k[lo].row : -1;
}

/* Matrix `what` named by the field at (its text: the matrix's name) of the
 * OUTPUT4 file path into triplets, like a general Matrix Market file: both
 * triangles as written (NASTRAN writes a symmetric matrix whole), checked
 * for symmetry by the caller.  Square, real, of order n_expect when that is
 * not 0. */
static int op4_read_mm(rq_session *s, const char *path, const rq_node *at, const char *what, size_t n_expect,
                       const char *n_from, mm *out)
{
    rq_op4 m;
    rq_read_err e = {0, 0, "", 0};
    rq_status st = rq_op4_read(path, at->text, limit_entries(s), rq_session_limit(s, RQ_LIMIT_FILE_BYTES), &m, &e);
    if (st != RQ_OK) {
        if (st == RQ_ERR_NOMEM) s->oom = 1;
        else rq_nastran_error(s, path, at, what, &e);
        return -1;
    }
    rq_data_file_add(s, path);
    int rc = -1;
    if (m.type >= 3) {
        rq_error(s, at->span, "nastran", "%s: matrix '%s' is complex (type %d); a sparse plant's M, C, K are real", what,
                 m.name, m.type);
        goto done;
    }
    if (m.rows != m.cols || !m.rows) {
        rq_error(s, at->span, "dimension", "%s: matrix '%s' is %zu x %zu; it must be square and not empty", what, m.name,
                 m.rows, m.cols);
        goto done;
    }
    if (n_expect && m.rows != n_expect) {
        rq_error(s, at->span, "dimension", "%s: matrix '%s' is %zu x %zu, %s is %zu x %zu", what, m.name, m.rows, m.cols,
                 n_from, n_expect, n_expect);
        goto done;
    }
    out->n = m.rows;
    out->nnz = m.nnz;
    out->symmetric = 0;
    out->i = rq_malloc((m.nnz + 1) * sizeof *out->i);
    out->j = rq_malloc((m.nnz + 1) * sizeof *out->j);
    out->v = rq_malloc((m.nnz + 1) * sizeof *out->v);
    out->line = rq_calloc(m.nnz + 1, sizeof *out->line);
    if (!out->i || !out->j || !out->v || !out->line) {
        s->oom = 1;
        mm_free(out);
        goto done;
    }
    for (size_t k = 0; k < m.nnz; k++) out->i[k] = m.ri[k], out->j[k] = m.ci[k], out->v[k] = m.re[k];
    rc = 0;
done:
    rq_op4_free(&m);
    return rc;
}

int rq_plant_source_sparse(rq_session *s, const rq_doc *doc, const rq_node *src, rq_plant *p)
{
    static const char *const mname[3] = {"M", "C", "K"};
    const rq_node *mn[3], *dn = rq_map_get(src, "dofs"), *en = rq_map_get(src, "loss_factor");
    const rq_node *grids = rq_map_get(doc->root, "grids"), *chans = rq_map_get(doc->root, "channels");
    mm m[3];
    memset(m, 0, sizeof m);
    long long *grid = NULL;
    int *comp = NULL, *lines = NULL, rc = -1;
    gkey *keys = NULL;
    size_t *vp = NULL, *vi = NULL;
    double *vv = NULL;
    size_t n = 0, nnames = 0; /* nnames: the entries of p->in_name, p->out_name allocated */
    const char *n_from = NULL;
    const rq_node *op4n = rq_map_get(src, "op4");
    const char *op4 = op4n ? rq_path_join(s, doc->path, op4n->text) : NULL;
    if (op4n && !op4) goto done;
    for (int k = 0; k < 3; k++) {
        mn[k] = rq_map_get(src, mname[k]);
        if (!mn[k]) continue;
        /* with op4: the field names a matrix of that OUTPUT4 file */
        const char *path = op4 ? op4 : rq_path_join(s, doc->path, mn[k]->text);
        if (!path) goto done;
        char what[8];
        snprintf(what, sizeof what, "%s", mname[k]);
        if (op4 ? op4_read_mm(s, path, mn[k], what, n, n_from, &m[k]) != 0
                : mm_read(s, path, mn[k], what, n, n_from, &m[k]) != 0)
            goto done;
        if (mm_check_symmetric(s, path, mn[k], what, &m[k]) != 0) goto done;
        if (!n) n = m[k].n, n_from = mname[k];
    }
    double eta = 0;
    if (en && rq_eval(s, doc->scope, en, &eta) != 0) goto done;
    if (!(eta >= 0 && eta < 1)) {
        rq_error(s, en->span, "range", "the loss factor must be in [0, 1), got %.17g", eta);
        goto done;
    }
    /* the DOF map */
    grid = rq_malloc((n + 1) * sizeof *grid);
    comp = rq_malloc((n + 1) * sizeof *comp);
    keys = rq_malloc((n + 1) * sizeof *keys);
    if (!grid || !comp || !keys) {
        s->oom = 1;
        goto done;
    }
    const char *dpath = rq_path_join(s, doc->path, dn->text);
    if (!dpath || read_dofmap(s, dpath, dn, n, grid, comp, &lines) != 0) goto done;
    for (size_t r = 0; r < n; r++) keys[r] = (gkey){grid[r], comp[r], r};
    qsort(keys, n, sizeof *keys, gkey_cmp);
    for (size_t r = 1; r < n; r++)
        if (keys[r].grid == keys[r - 1].grid && keys[r].comp == keys[r - 1].comp) {
            int l1 = lines[keys[r - 1].row], l2 = lines[keys[r].row];
            rq_span sp = {{dpath, l2, 1}, {dpath, l2, 2}}, sp1 = {{dpath, l1, 1}, {dpath, l1, 2}};
            rq_diag *d = rq_error(s, sp, "dofmap", "grid %lld component %d appears twice in the DOF map (rows %zu and %zu)",
                                  keys[r].grid, keys[r].comp, keys[r - 1].row + 1, keys[r].row + 1);
            rq_diag_context(s, d, sp1, "first here");
            goto done;
        }
    /* channels: the DOFs of the named grids, then the directions */
    size_t ng = grids ? grids->n : 0, nd = chans ? chans->n : 0, nch = 0;
    if (ng + nd == 0) {
        rq_diag *d = rq_error(s, src->span, "missing-key", "a sparse plant needs 'grids:' (or 'channels:') naming its channels");
        rq_diag_note(s, d, "'grids: {NAME: GRID-ID}' makes every DOF of the grid a channel NAME.x ... NAME.rz");
        goto done;
    }
    size_t maxch = 6 * ng + nd;
    vp = rq_calloc(maxch + 1, sizeof *vp);
    vi = rq_malloc((6 * ng + 6 * nd + 1) * sizeof *vi);
    vv = rq_malloc((6 * ng + 6 * nd + 1) * sizeof *vv);
    p->in_name = rq_calloc(maxch + 1, sizeof *p->in_name);
    p->out_name = rq_calloc(maxch + 1, sizeof *p->out_name);
    p->out_order = rq_calloc(maxch + 1, sizeof *p->out_order);
    if (p->in_name && p->out_name) nnames = maxch;
    if (!vp || !vi || !vv || !p->in_name || !p->out_name || !p->out_order) {
        s->oom = 1;
        goto done;
    }
    size_t ne = 0;
    for (size_t g = 0; g < ng; g++) {
        const rq_pair *gp = &grids->pairs[g];
        long long id = gp->val->ival;
        int found = 0;
        for (int c = 1; c <= 6; c++) {
            long r = find_dof(keys, n, id, c);
            if (r < 0) continue;
            found = 1;
            char *nm = rq_sprintf(s, "%s.%s", gp->key->text, rq_dof_comp_names[c - 1]);
            if (!nm || !(p->in_name[nch] = rq_strdup(nm)) || !(p->out_name[nch] = rq_strdup(nm))) {
                s->oom = 1;
                goto done;
            }
            vi[ne] = (size_t)r, vv[ne] = 1.0, ne++;
            vp[++nch] = ne;
        }
        if (!found) {
            rq_diag *d = rq_error(s, gp->val->span, "unknown-grid", "grid %lld ('%s') is not in the DOF map", id,
                                  gp->key->text);
            rq_diag_context(s, d, dn->span, "the DOF map");
            goto done;
        }
    }
    for (size_t k = 0; k < nd; k++) {
        const rq_pair *cp = &chans->pairs[k];
        const rq_node *node = rq_map_get(cp->val, "node"), *dir = rq_map_get(cp->val, "direction");
        const rq_node *rot = rq_map_get(cp->val, "rotation"), *gv = rq_map_get(grids, node->text);
        int rotational = rot && rot->boolean;
        if (!gv) {
            rq_diag *d = rq_error(s, node->span, "unknown-node", "channel '%s': '%s' is not a grid named in 'grids:'",
                                  cp->key->text, node->text);
            const char **cands = rq_malloc((ng + 1) * sizeof *cands);
            for (size_t g = 0; cands && g < ng; g++) cands[g] = grids->pairs[g].key->text;
            if (cands) rq_diag_suggest(s, d, node->text, cands, ng);
            rq_free(cands);
            goto done;
        }
        for (size_t j = 0; j < nch; j++)
            if (!strcmp(p->in_name[j], cp->key->text)) {
                rq_error(s, cp->key->span, "duplicate", "channel '%s' already exists", cp->key->text);
                goto done;
            }
        double d[3], norm = 0;
        for (int a = 0; a < 3; a++) {
            if (rq_eval(s, doc->scope, dir->items[a], &d[a]) != 0) goto done;
            norm += d[a] * d[a];
        }
        if (!(norm > 0)) {
            rq_error(s, dir->span, "range", "channel '%s': the direction must not be zero", cp->key->text);
            goto done;
        }
        norm = sqrt(norm);
        for (int a = 0; a < 3; a++) {
            if (d[a] == 0) continue;
            long r = find_dof(keys, n, gv->ival, a + 1 + (rotational ? 3 : 0));
            if (r < 0) {
                rq_error(s, node->span, "unknown-node", "channel '%s': grid %lld has no component %d in the DOF map",
                         cp->key->text, gv->ival, a + 1 + (rotational ? 3 : 0));
                goto done;
            }
            vi[ne] = (size_t)r, vv[ne] = d[a] / norm, ne++;
        }
        if (!(p->in_name[nch] = rq_strdup(cp->key->text)) || !(p->out_name[nch] = rq_strdup(cp->key->text))) {
            s->oom = 1;
            goto done;
        }
        vp[++nch] = ne;
    }
    p->form = RQ_PLANT_SPARSE;
    p->n = n;
    p->m = p->p = nch;
    rq_triplets T[3];
    for (int k = 0; k < 3; k++) T[k] = (rq_triplets){m[k].nnz, m[k].i, m[k].j, m[k].v};
    char err[256];
    rq_status st = rq_sparse_new(n, &T[0], mn[1] ? &T[1] : NULL, &T[2], eta, nch, vp, vi, vv, &p->sp, err, sizeof err);
    if (st == RQ_ERR_NOMEM) {
        s->oom = 1;
        goto done;
    }
    if (st != RQ_OK) {
        rq_error(s, src->span, "sparse", "%s", err);
        goto done;
    }
    if (rq_sparse_set_components(p->sp, comp) != RQ_OK) {
        s->oom = 1;
        goto done;
    }
    rc = 0;
done:
    for (int k = 0; k < 3; k++) mm_free(&m[k]);
    rq_free(grid);
    rq_free(comp);
    rq_free(lines);
    rq_free(keys);
    rq_free(vp);
    rq_free(vi);
    rq_free(vv);
    if (rc != 0) { /* the channel names made so far (p->m counts them only on success) */
        for (size_t k = 0; k < nnames; k++) {
            rq_free(p->in_name[k]);
            rq_free(p->out_name[k]);
        }
        rq_free(p->in_name);
        rq_free(p->out_name);
        p->in_name = p->out_name = NULL;
        p->m = p->p = 0;
    }
    return rc;
}
