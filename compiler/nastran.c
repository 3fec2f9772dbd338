/*
 * nastran.c — OUTPUT4 matrices and punch eigenvectors (see nastran.h).
 *
 * A file is read whole into memory (within the file-bytes limit) and parsed
 * from there, so a truncated file is an error at the place it ends, never
 * a read past it.  Text positions are 1-based line and byte column; binary
 * positions are the 1-based Fortran record and its byte offset.
 */
#include "nastran.h"
#include "mem.h"

#include <ctype.h>
#include <errno.h>
#include <math.h>
#include <stdarg.h>
#include <stdint.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

__attribute__((format(printf, 4, 5))) static void set_err(rq_read_err *e, long line, long col, const char *fmt, ...)
{
    if (!e) return;
    e->line = line > 0 && line < 2147483647L ? (int)line : 0;
    e->col = col > 0 && col < 2147483647L ? (int)col : 0;
    e->over_limit = 0;
    va_list ap;
    va_start(ap, fmt);
    vsnprintf(e->msg, sizeof e->msg, fmt, ap);
    va_end(ap);
}

static size_t lim_of(size_t limit) { return limit ? limit : RQ_MATRIX_MAX_ENTRIES; }

/* The whole file, NUL-terminated; *len its bytes. */
static rq_status slurp(const char *path, long long max_bytes, char **buf, size_t *len, rq_read_err *err)
{
    FILE *f;
    char msg[200];
    int over = 0;
    *buf = NULL;
    *len = 0;
    rq_status st = rq_file_open(path, max_bytes > 0 ? max_bytes : RQ_READ_MAX_BYTES, &f, msg, sizeof msg, &over);
    static const char io[] = "cannot open file";
    if (st == RQ_ERR_IO && !strncmp(msg, io, sizeof io - 1)) {
        set_err(err, 0, 0, "cannot open '%s'%s", path, msg + sizeof io - 1);
        return st;
    }
    if (st != RQ_OK) {
        set_err(err, 0, 0, "'%s': %s", path, msg);
        if (err) err->over_limit = over ? 2 : 0;
        return st;
    }
    size_t cap = 1 << 16, n = 0;
    char *b = rq_malloc(cap);
    if (!b) {
        fclose(f);
        return RQ_ERR_NOMEM;
    }
    for (;;) {
        if (n + 1 >= cap) {
            char *nb = rq_realloc(b, cap * 2);
            if (!nb) {
                rq_free(b);
                fclose(f);
                return RQ_ERR_NOMEM;
            }
            b = nb, cap *= 2;
        }
        size_t got = fread(b + n, 1, cap - n - 1, f);
        n += got;
        if (got == 0) break;
    }
    int bad = ferror(f);
    fclose(f);
    if (bad) {
        rq_free(b);
        set_err(err, 0, 0, "'%s': read error: %s", path, strerror(errno));
        return RQ_ERR_IO;
    }
    b[n] = '\0';
    *buf = b;
    *len = n;
    return RQ_OK;
}

void rq_op4_free(rq_op4 *m)
{
    if (!m) return;
    rq_free(m->ri);
    rq_free(m->ci);
    rq_free(m->re);
    rq_free(m->im);
    memset(m, 0, sizeof *m);
}

/* Appends one entry (exact zeros left out). */
static int op4_push(rq_op4 *m, size_t *cap, size_t r, size_t c, double re, double im, size_t limit)
{
    if (re == 0 && im == 0) return 0;
    if (m->nnz == *cap) {
        if (*cap >= lim_of(limit)) return 1;
        size_t nc = *cap ? 2 * *cap : 256;
        if (nc > lim_of(limit)) nc = lim_of(limit);
        size_t *ri = rq_realloc(m->ri, nc * sizeof *ri);
        if (ri) m->ri = ri;
        size_t *ci = rq_realloc(m->ci, nc * sizeof *ci);
        if (ci) m->ci = ci;
        double *rv = rq_realloc(m->re, nc * sizeof *rv);
        if (rv) m->re = rv;
        double *iv = m->type >= 3 ? rq_realloc(m->im, nc * sizeof *iv) : NULL;
        if (iv) m->im = iv;
        if (!ri || !ci || !rv || (m->type >= 3 && !iv)) return -1;
        *cap = nc;
    }
    m->ri[m->nnz] = r;
    m->ci[m->nnz] = c;
    m->re[m->nnz] = re;
    if (m->im) m->im[m->nnz] = im;
    m->nnz++;
    return 0;
}

static void name_norm(char out[9], const char *in, size_t n)
{
    size_t k = 0;
    for (size_t i = 0; i < n && k < 8; i++)
        if (in[i] != ' ' && in[i] != '\0') out[k++] = (char)toupper((unsigned char)in[i]);
    out[k] = '\0';
}

static int name_eq(const char *a, const char *b)
{
    for (; *a && *b; a++, b++)
        if (toupper((unsigned char)*a) != toupper((unsigned char)*b)) return 0;
    return *a == *b;
}

/* ---- binary ------------------------------------------------------------------- */

typedef struct bin {
    const unsigned char *b;
    size_t len, pos;
    int swap;
    long rec; /* records read */
} bin;

static uint32_t u32(const bin *f, size_t at)
{
    const unsigned char *p = f->b + at;
    return f->swap ? (uint32_t)p[0] << 24 | (uint32_t)p[1] << 16 | (uint32_t)p[2] << 8 | p[3]
                   : (uint32_t)p[3] << 24 | (uint32_t)p[2] << 16 | (uint32_t)p[1] << 8 | p[0];
}

static int32_t i32(const bin *f, size_t at) { return (int32_t)u32(f, at); }

static double f32(const bin *f, size_t at)
{
    uint32_t u = u32(f, at);
    float x;
    memcpy(&x, &u, sizeof x);
    return x;
}

static double f64(const bin *f, size_t at)
{
    /* the first 4-byte word holds the low half of a little-endian double,
     * the high half of a big-endian one */
    uint64_t lo = u32(f, at), hi = u32(f, at + 4);
    uint64_t u = f->swap ? lo << 32 | hi : hi << 32 | lo;
    double x;
    memcpy(&x, &u, sizeof x);
    return x;
}

/* The next record: *start its first payload byte, *n its bytes. */
static int bin_record(bin *f, size_t *start, size_t *n, const char *what, rq_read_err *err)
{
    size_t at = f->pos;
    f->rec++;
    if (f->len - f->pos < 4) {
        set_err(err, 0, 0, "record %ld (byte %zu): the file ends inside %s", f->rec, at, what);
        return -1;
    }
    uint32_t l = u32(f, f->pos);
    if (l > f->len - f->pos - 4 || f->len - f->pos - 4 - l < 4) {
        set_err(err, 0, 0, "record %ld (byte %zu): the file ends inside %s (the record needs %llu more bytes, %zu are left)",
                f->rec, at, what, (unsigned long long)l + 4, f->len - f->pos - 4);
        return -1;
    }
    if (u32(f, f->pos + 4 + l) != l) {
        set_err(err, 0, 0,
                "record %ld (byte %zu): %s: the record's trailing length %u differs from its leading length %u (not "
                "a Fortran unformatted file, or a damaged one)",
                f->rec, at, what, u32(f, f->pos + 4 + l), l);
        return -1;
    }
    *start = f->pos + 4;
    *n = l;
    f->pos += 8 + (size_t)l;
    return 0;
}

/* One matrix from f->pos: its header and columns.  keep: store the entries. */
static rq_status bin_matrix(bin *f, rq_op4 *m, int keep, size_t limit, rq_read_err *err)
{
    size_t s, n, cap = 0;
    if (bin_record(f, &s, &n, "a matrix header", err)) return RQ_ERR_INPUT;
    long hrec = f->rec;
    if (n != 24) {
        set_err(err, 0, 0, "record %ld (byte %zu): a matrix header of %zu bytes, expected 24 (4 integers and an 8-character name)",
                f->rec, s - 4, n);
        return RQ_ERR_INPUT;
    }
    int32_t ncol = i32(f, s), nrow = i32(f, s + 4), form = i32(f, s + 8), type = i32(f, s + 12);
    name_norm(m->name, (const char *)f->b + s + 16, 8);
    if (ncol < 0 || nrow == INT32_MIN || type < 1 || type > 4) {
        set_err(err, 0, 0, "record %ld (byte %zu): matrix '%s': bad header (columns %d, rows %d, type %d; the type must be 1 to 4)",
                f->rec, s - 4, m->name, ncol, nrow, type);
        return RQ_ERR_INPUT;
    }
    m->cols = (size_t)ncol;
    m->rows = (size_t)(nrow < 0 ? -nrow : nrow);
    m->form = form;
    m->type = type;
    m->binary = 1;
    m->bigmat = nrow < 0 || m->rows >= 65536;
    size_t wper = type == 2 || type == 4 ? 2 : 1, vals = type >= 3 ? 2 : 1;
    long lastcol = 0;
    for (;;) {
        char what[64];
        snprintf(what, sizeof what, "a column record of matrix '%s'", m->name);
        if (bin_record(f, &s, &n, what, err)) return RQ_ERR_INPUT;
        size_t at = s - 4;
        if (n < 12) {
            set_err(err, 0, 0, "record %ld (byte %zu): matrix '%s': a column record of %zu bytes, shorter than its header", f->rec,
                    at, m->name, n);
            return RQ_ERR_INPUT;
        }
        int32_t icol = i32(f, s), irow = i32(f, s + 4), nw = i32(f, s + 8);
        if (icol < 1 || (size_t)icol > m->cols + 1 || icol <= lastcol) {
            set_err(err, 0, 0, "record %ld (byte %zu): matrix '%s' (header record %ld): column %d, expected %s%ld to %zu",
                    f->rec, at, m->name, hrec, icol, lastcol ? "a column after " : "", lastcol ? lastcol : 1L,
                    m->cols + 1);
            if (lastcol) snprintf(err->msg, sizeof err->msg,
                                  "record %ld (byte %zu): matrix '%s': column %d after column %ld (columns must increase, up to %zu)",
                                  f->rec, at, m->name, icol, lastcol, m->cols + 1);
            return RQ_ERR_INPUT;
        }
        if ((size_t)icol == m->cols + 1) break; /* the closing record */
        lastcol = icol;
        if (nw < 0 || (size_t)nw * 4 != n - 12) {
            set_err(err, 0, 0, "record %ld (byte %zu): matrix '%s', column %d: %d words announced, the record holds %zu",
                    f->rec, at, m->name, icol, nw, (n - 12) / 4);
            return RQ_ERR_INPUT;
        }
        size_t c = (size_t)icol - 1, p = s + 12, left = (size_t)nw;
        while (left > 0) {
            size_t r0, L;
            if (irow > 0) { /* dense: the whole record from row irow */
                r0 = (size_t)irow - 1;
                L = left;
                left = 0;
            } else if (!m->bigmat) {
                int32_t is = i32(f, p);
                L = (size_t)(is >> 16) - 1;
                r0 = (size_t)(is - (int32_t)((L + 1) << 16)) - 1;
                if (is < 65536 || L + 1 > left) {
                    set_err(err, 0, 0, "record %ld (byte %zu): matrix '%s', column %d: a bad string header %d", f->rec, p,
                            m->name, icol, is);
                    return RQ_ERR_INPUT;
                }
                p += 4;
                left -= L + 1;
            } else {
                if (left < 2) {
                    set_err(err, 0, 0, "record %ld (byte %zu): matrix '%s', column %d: a string header cut short", f->rec,
                            p, m->name, icol);
                    return RQ_ERR_INPUT;
                }
                int32_t l1 = i32(f, p), r1 = i32(f, p + 4);
                if (l1 < 1 || r1 < 1 || (size_t)l1 - 1 > left - 2) {
                    set_err(err, 0, 0, "record %ld (byte %zu): matrix '%s', column %d: a bad string header (%d, %d)",
                            f->rec, p, m->name, icol, l1, r1);
                    return RQ_ERR_INPUT;
                }
                L = (size_t)l1 - 1;
                r0 = (size_t)r1 - 1;
                p += 8;
                left -= L + 2;
            }
            if (L % (wper * vals)) {
                set_err(err, 0, 0, "record %ld (byte %zu): matrix '%s', column %d: %zu words do not make whole %s numbers",
                        f->rec, p, m->name, icol, L, type >= 3 ? "complex" : "real");
                return RQ_ERR_INPUT;
            }
            size_t cnt = L / (wper * vals);
            if (r0 >= m->rows || cnt > m->rows - r0) {
                set_err(err, 0, 0, "record %ld (byte %zu): matrix '%s', column %d: rows %zu to %zu, the matrix has %zu", f->rec,
                        p, m->name, icol, r0 + 1, r0 + cnt, m->rows);
                return RQ_ERR_INPUT;
            }
            for (size_t k = 0; k < cnt; k++) {
                double re, im = 0;
                size_t q = p + 4 * wper * vals * k;
                re = wper == 2 ? f64(f, q) : f32(f, q);
                if (vals == 2) im = wper == 2 ? f64(f, q + 8) : f32(f, q + 4);
                if (!isfinite(re) || !isfinite(im)) {
                    set_err(err, 0, 0, "record %ld (byte %zu): matrix '%s': entry (%zu, %zu) is not finite", f->rec, q,
                            m->name, r0 + k + 1, c + 1);
                    return RQ_ERR_INPUT;
                }
                if (keep) {
                    int rc = op4_push(m, &cap, r0 + k, c, re, im, limit);
                    if (rc < 0) return RQ_ERR_NOMEM;
                    if (rc > 0) {
                        set_err(err, 0, 0, "matrix '%s' has more than %zu nonzero entries (the limit 'matrix-entries')",
                                m->name, lim_of(limit));
                        err->over_limit = 1;
                        return RQ_ERR_INPUT;
                    }
                }
            }
            p += 4 * L;
        }
    }
    return RQ_OK;
}

/* ---- formatted (ASCII) ------------------------------------------------------------- */

typedef struct txt {
    const char *b;
    size_t len, pos;
    long line;
    const char *l; /* the current line */
    size_t ll;     /* its length without the newline */
} txt;

static int next_line(txt *t)
{
    if (t->pos >= t->len) return 0;
    t->l = t->b + t->pos;
    const char *nl = memchr(t->l, '\n', t->len - t->pos);
    t->ll = nl ? (size_t)(nl - t->l) : t->len - t->pos;
    t->pos += t->ll + (nl ? 1 : 0);
    if (t->ll && t->l[t->ll - 1] == '\r') t->ll--;
    t->line++;
    return 1;
}

/* The integer in columns [a, a + w) of the current line (blank: 0). */
static int int_field(const txt *t, size_t a, size_t w, long *v, rq_read_err *err, const char *what)
{
    char buf[32];
    size_t n = 0;
    for (size_t i = a; i < a + w && i < t->ll; i++) buf[n++] = t->l[i];
    buf[n] = '\0';
    char *e;
    errno = 0;
    long x = strtol(buf, &e, 10);
    while (*e == ' ') e++;
    if (*e || errno) {
        size_t c = a + 1;
        while (c - 1 < a + w && c - 1 < t->ll && t->l[c - 1] == ' ') c++;
        set_err(err, t->line, (long)c, "expected %s (an integer in columns %zu-%zu), got '%s'", what, a + 1, a + w, buf);
        return -1;
    }
    *v = x;
    return 0;
}

typedef struct fmt {
    size_t perline, width;
} fmt;

/* cnt numbers in fields of the format from the next lines. */
static int txt_numbers(txt *t, const fmt *fm, size_t cnt, double *out, const char *what, rq_read_err *err)
{
    for (size_t k = 0; k < cnt; k++) {
        size_t fld = k % fm->perline;
        if (fld == 0 && !next_line(t)) {
            set_err(err, t->line, 0, "the file ends inside %s (%zu of %zu numbers read)", what, k, cnt);
            return -1;
        }
        size_t a = fld * fm->width;
        char buf[64];
        size_t n = 0;
        for (size_t i = a; i < a + fm->width && i < t->ll && n < sizeof buf - 1; i++)
            buf[n++] = t->l[i] == 'D' || t->l[i] == 'd' ? 'E' : t->l[i];
        buf[n] = '\0';
        char *e, *s = buf;
        while (*s == ' ') s++;
        errno = 0;
        double x = strtod(s, &e);
        while (*e == ' ') e++;
        if (!*s || *e || e == s) {
            set_err(err, t->line, (long)a + 1, "%s: expected a number in columns %zu-%zu (%zu per line), got '%s'", what,
                    a + 1, a + fm->width, fm->perline, s);
            return -1;
        }
        if (!isfinite(x)) {
            set_err(err, t->line, (long)a + 1, "%s: the number '%s' is not finite", what, s);
            return -1;
        }
        out[k] = x;
    }
    return 0;
}

/* The Fortran format after the name: [(][1P,]nEw.d or nDw.d. */
static int parse_fmt(const txt *t, fmt *fm, rq_read_err *err)
{
    fm->perline = 5;
    fm->width = 16;
    if (t->ll <= 40) return 0;
    const char *s = t->l + 40, *end = t->l + t->ll;
    for (const char *p = s; p < end; p++) {
        if ((*p == 'E' || *p == 'D' || *p == 'e' || *p == 'd') && p > s && isdigit((unsigned char)p[-1]) &&
            p + 1 < end && isdigit((unsigned char)p[1])) {
            const char *q = p - 1;
            while (q > s && isdigit((unsigned char)q[-1])) q--;
            long n = strtol(q, NULL, 10), w = strtol(p + 1, NULL, 10);
            /* "1P,3E23.16": the digits before E; a "1P" scale factor has no E after it */
            if (n < 1 || n > 100 || w < 2 || w > 60) break;
            fm->perline = (size_t)n;
            fm->width = (size_t)w;
            return 0;
        }
    }
    set_err(err, t->line, 41, "expected the format of the numbers (such as 1P,3E23.16) from column 41, got '%.*s'",
            (int)(end - s > 40 ? 40 : end - s), s);
    return -1;
}

static rq_status txt_matrix(txt *t, rq_op4 *m, int keep, size_t limit, rq_read_err *err)
{
    long v[4];
    static const char *const hw[4] = {"the number of columns", "the number of rows", "the form", "the type"};
    for (int k = 0; k < 4; k++)
        if (int_field(t, 8 * (size_t)k, 8, &v[k], err, hw[k])) return RQ_ERR_INPUT;
    long hline = t->line;
    name_norm(m->name, t->ll > 32 ? t->l + 32 : "", t->ll > 32 ? (t->ll - 32 < 8 ? t->ll - 32 : 8) : 0);
    if (v[0] < 0 || v[0] > INT32_MAX || v[1] < -(long)INT32_MAX || v[1] > INT32_MAX || v[3] < 1 || v[3] > 4) {
        set_err(err, t->line, 1, "matrix '%s': bad header (columns %ld, rows %ld, type %ld; the type must be 1 to 4)",
                m->name, v[0], v[1], v[3]);
        return RQ_ERR_INPUT;
    }
    fmt fm;
    if (parse_fmt(t, &fm, err)) return RQ_ERR_INPUT;
    m->cols = (size_t)v[0];
    m->rows = (size_t)(v[1] < 0 ? -v[1] : v[1]);
    m->form = (int)v[2];
    m->type = (int)v[3];
    m->bigmat = v[1] < 0 || m->rows >= 65536;
    size_t wper = m->type == 2 || m->type == 4 ? 2 : 1, vals = m->type >= 3 ? 2 : 1, cap = 0;
    long lastcol = 0;
    double *buf = NULL;
    size_t bcap = 0;
    rq_status rc = RQ_ERR_INPUT;
    char what[96];
    for (;;) {
        if (!next_line(t)) {
            set_err(err, t->line, 0, "the file ends inside matrix '%s' (header line %ld): no closing column %zu", m->name,
                    hline, m->cols + 1);
            goto done;
        }
        long icol, irow, nw;
        if (int_field(t, 0, 8, &icol, err, "a column number") || int_field(t, 8, 8, &irow, err, "a row number") ||
            int_field(t, 16, 8, &nw, err, "a word count"))
            goto done;
        if (icol < 1 || (size_t)icol > m->cols + 1 || icol <= lastcol) {
            set_err(err, t->line, 1, "matrix '%s': column %ld %s (columns increase from 1 to %zu, the closing one)", m->name,
                    icol, lastcol ? "out of order" : "out of range", m->cols + 1);
            goto done;
        }
        if (nw < 0 || nw > INT32_MAX || irow < 0) {
            set_err(err, t->line, 9, "matrix '%s', column %ld: bad row %ld or word count %ld", m->name, icol, irow, nw);
            goto done;
        }
        snprintf(what, sizeof what, "column %ld of matrix '%s'", icol, m->name);
        if ((size_t)icol == m->cols + 1) { /* closing column: skip its numbers */
            size_t cnt = irow > 0 ? (size_t)nw : 0;
            if (cnt > bcap) {
                rq_free(buf);
                bcap = 0;
                if (!(buf = rq_malloc(cnt * sizeof *buf))) {
                    rc = RQ_ERR_NOMEM;
                    goto done;
                }
                bcap = cnt;
            }
            if (txt_numbers(t, &fm, cnt, buf, what, err)) goto done;
            break;
        }
        lastcol = icol;
        size_t c = (size_t)icol - 1, left = (size_t)nw;
        long hl = t->line;
        while (left > 0) {
            size_t r0, cnt;
            if (irow > 0) { /* dense: NW numbers (not words) from row irow */
                if (left % vals) {
                    set_err(err, hl, 17, "matrix '%s', column %ld: %zu numbers do not make whole complex numbers", m->name,
                            icol, left);
                    goto done;
                }
                r0 = (size_t)irow - 1;
                cnt = left / vals;
                left = 0;
            } else {
                if (!next_line(t)) {
                    set_err(err, t->line, 0, "the file ends inside %s", what);
                    goto done;
                }
                size_t L;
                if (!m->bigmat) {
                    long is;
                    char *e;
                    char tmp[32];
                    size_t n = t->ll < sizeof tmp - 1 ? t->ll : sizeof tmp - 1;
                    memcpy(tmp, t->l, n);
                    tmp[n] = '\0';
                    is = strtol(tmp, &e, 10);
                    while (*e == ' ') e++;
                    if (*e || is < 65536 || ((size_t)(is >> 16) - 1) + 1 > left) {
                        set_err(err, t->line, 1, "%s: expected a string header IS = row + 65536 (words + 1), got '%s'", what,
                                tmp);
                        goto done;
                    }
                    L = (size_t)(is >> 16) - 1;
                    r0 = (size_t)(is - (long)((L + 1) << 16)) - 1;
                    left -= L + 1;
                } else {
                    long l1, r1;
                    if (int_field(t, 0, 8, &l1, err, "a string length") || int_field(t, 8, 8, &r1, err, "a string row"))
                        goto done;
                    if (l1 < 1 || r1 < 1 || left < 2 || (size_t)l1 - 1 > left - 2) {
                        set_err(err, t->line, 1, "%s: a bad string header (%ld, %ld)", what, l1, r1);
                        goto done;
                    }
                    L = (size_t)l1 - 1;
                    r0 = (size_t)r1 - 1;
                    left -= L + 2;
                }
                if (L % (wper * vals)) {
                    set_err(err, t->line, 1, "%s: %zu words do not make whole %s numbers", what, L,
                            vals == 2 ? "complex" : "real");
                    goto done;
                }
                cnt = L / (wper * vals);
            }
            if (r0 >= m->rows || cnt > m->rows - r0) {
                set_err(err, t->line, 1, "%s: rows %zu to %zu, the matrix has %zu", what, r0 + 1, r0 + cnt, m->rows);
                goto done;
            }
            if (cnt * vals > bcap) {
                rq_free(buf);
                bcap = 0;
                if (!(buf = rq_malloc(cnt * vals * sizeof *buf))) {
                    rc = RQ_ERR_NOMEM;
                    goto done;
                }
                bcap = cnt * vals;
            }
            if (txt_numbers(t, &fm, cnt * vals, buf, what, err)) goto done;
            for (size_t k = 0; keep && k < cnt; k++) {
                int pr = op4_push(m, &cap, r0 + k, c, buf[vals * k], vals == 2 ? buf[2 * k + 1] : 0.0, limit);
                if (pr < 0) {
                    rc = RQ_ERR_NOMEM;
                    goto done;
                }
                if (pr > 0) {
                    set_err(err, t->line, 0, "matrix '%s' has more than %zu nonzero entries (the limit 'matrix-entries')",
                            m->name, lim_of(limit));
                    err->over_limit = 1;
                    goto done;
                }
            }
        }
    }
    rc = RQ_OK;
done:
    rq_free(buf);
    return rc;
}

/* After reading matrix m: 1 when it is the one asked for (name NULL: the
 * first), moved to *out; else 0, its name added to the list for the "no
 * matrix" message and m freed. */
static int take_or_list(rq_op4 *m, const char *name, rq_op4 *out, char *seen, size_t seen_size, size_t *nseen)
{
    if (!name || name_eq(m->name, name)) {
        *out = *m;
        return 1;
    }
    if ((*nseen)++ < 20 && strlen(seen) + 12 < seen_size) {
        if (seen[0]) strcat(seen, ", ");
        strcat(seen, m->name);
    }
    rq_op4_free(m);
    return 0;
}

rq_status rq_op4_read(const char *path, const char *name, size_t limit, long long max_bytes, rq_op4 *out,
                      rq_read_err *err)
{
    rq_read_err local;
    if (!err) err = &local;
    memset(out, 0, sizeof *out);
    char *buf;
    size_t len;
    rq_status st = slurp(path, max_bytes, &buf, &len, err);
    if (st != RQ_OK) return st;
    char seen[512] = "";
    size_t nseen = 0;
    st = RQ_ERR_INPUT;
    const unsigned char *u = (const unsigned char *)buf;
    int binary = len >= 4 && ((u[0] == 24 && !u[1] && !u[2] && !u[3]) || (!u[0] && !u[1] && !u[2] && u[3] == 24));
    int bin64 = len >= 4 && ((u[0] == 48 && !u[1] && !u[2] && !u[3]) || (!u[0] && !u[1] && !u[2] && u[3] == 48));
    if (len == 0) {
        set_err(err, 0, 0, "'%s' is empty: no OUTPUT4 matrix", path);
        goto done;
    }
    if (bin64) {
        set_err(err, 0, 0, "record 1: a binary OUTPUT4 file with 8-byte integers, which rideq does not read; write it with "
                           "4-byte integers or formatted (OUTPUT4 ... ITAPE negative)");
        goto done;
    }
    if (binary) {
        bin f = {u, len, 0, u[0] == 0, 0};
        for (;;) {
            if (f.pos == f.len) break;
            rq_op4 m;
            memset(&m, 0, sizeof m);
            rq_status rc = bin_matrix(&f, &m, 1, limit, err);
            if (rc != RQ_OK) rq_op4_free(&m);
            if (rc != RQ_OK || take_or_list(&m, name, out, seen, sizeof seen, &nseen)) {
                st = rc;
                goto done;
            }
        }
    } else {
        for (size_t i = 0; i < len; i++)
            if (!u[i] || (u[i] < 32 && u[i] != '\n' && u[i] != '\r' && u[i] != '\t')) {
                set_err(err, 0, 0,
                        "'%s' is neither a formatted OUTPUT4 file (byte %zu is binary) nor a binary one with 4-byte "
                        "integers (its first record length is not 24)",
                        path, i);
                goto done;
            }
        txt t = {buf, len, 0, 0, NULL, 0};
        for (;;) {
            if (!next_line(&t)) break;
            int blank = 1;
            for (size_t i = 0; i < t.ll; i++) blank &= t.l[i] == ' ' || t.l[i] == '\t';
            if (blank) continue;
            rq_op4 m;
            memset(&m, 0, sizeof m);
            rq_status rc = txt_matrix(&t, &m, 1, limit, err);
            if (rc != RQ_OK) rq_op4_free(&m);
            if (rc != RQ_OK || take_or_list(&m, name, out, seen, sizeof seen, &nseen)) {
                st = rc;
                goto done;
            }
        }
    }
    if (name)
        set_err(err, 0, 0, "no matrix '%s' in '%s' (%s%s)", name, path, nseen ? "its matrices: " : "it holds no matrix",
                seen);
    else
        set_err(err, 0, 0, "'%s' holds no matrix", path);
done:
    rq_free(buf);
    return st;
}

rq_status rq_op4_dense(const rq_op4 *m, size_t limit, rq_matrix *out, rq_read_err *err)
{
    rq_read_err local;
    if (!err) err = &local;
    memset(out, 0, sizeof *out);
    if (m->type >= 3) {
        set_err(err, 0, 0, "matrix '%s' is complex (type %d); rideq needs it real", m->name, m->type);
        return RQ_ERR_INPUT;
    }
    if (m->cols && m->rows > lim_of(limit) / m->cols) {
        set_err(err, 0, 0, "matrix '%s' is %zu x %zu, more than %zu entries (the limit 'matrix-entries')", m->name, m->rows,
                m->cols, lim_of(limit));
        err->over_limit = 1;
        return RQ_ERR_INPUT;
    }
    out->v = rq_calloc(m->rows * m->cols + 1, sizeof *out->v);
    if (!out->v) return RQ_ERR_NOMEM;
    out->rows = m->rows;
    out->cols = m->cols;
    for (size_t k = 0; k < m->nnz; k++) out->v[m->ri[k] + m->ci[k] * m->rows] = m->re[k];
    return RQ_OK;
}

/* ---- punch ----------------------------------------------------------------------- */

void rq_pch_free(rq_pch_modes *m)
{
    if (!m) return;
    rq_free(m->grid);
    rq_free(m->comp);
    rq_free(m->mode);
    rq_free(m->lambda);
    rq_free(m->phi);
    memset(m, 0, sizeof *m);
}

int rq_nastran_component(const char *s)
{
    static const char *const names[6] = {"T1", "T2", "T3", "R1", "R2", "R3"};
    for (int k = 0; k < 6; k++)
        if (name_eq(s, names[k])) return k + 1;
    if (s[0] >= '1' && s[0] <= '6' && !s[1]) return s[0] - '0';
    return 0;
}

/* Three 18-character fields from column 19 (only the first when one). */
static int pch_values(const txt *t, int nv, double *v, rq_read_err *err)
{
    size_t ll = t->ll > 72 ? 72 : t->ll;
    for (int k = 0; k < nv; k++) {
        size_t a = 18 + 18 * (size_t)k;
        char buf[24];
        size_t n = 0;
        for (size_t i = a; i < a + 18 && i < ll; i++) buf[n++] = t->l[i];
        buf[n] = '\0';
        char *s = buf, *e;
        while (*s == ' ') s++;
        double x = strtod(s, &e);
        while (*e == ' ') e++;
        if (!*s || *e || e == s || !isfinite(x)) {
            set_err(err, t->line, (long)a + 1, "expected a %snumber in columns %zu-%zu, got '%s'", *s && !*e ? "finite " : "",
                    a + 1, a + 18, s);
            return -1;
        }
        v[k] = x;
    }
    return 0;
}

/* "$KEY = value" after the key: the text after '='. */
static const char *after_eq(const char *s, const char *end)
{
    while (s < end && *s != '=') s++;
    return s < end ? s + 1 : NULL;
}

rq_status rq_pch_read_modes(const char *path, int subcase, size_t limit, long long max_bytes, rq_pch_modes *out,
                            rq_read_err *err)
{
    rq_read_err local;
    if (!err) err = &local;
    memset(out, 0, sizeof *out);
    char *buf;
    size_t len;
    rq_status st = slurp(path, max_bytes, &buf, &len, err);
    if (st != RQ_OK) return st;
    st = RQ_ERR_INPUT;
    txt t = {buf, len, 0, 0, NULL, 0};
    int in_eig = 0, cur_sub = 0, taken = 0, have = 0; /* taken: the subcase being read (have: one is) */
    long mode_line = 0;
    size_t row = 0, dcap = 0, mcap = 0, pcap = 0; /* row: in the current mode */
    double *phi = NULL;
    int complex_out = 0;
    while (next_line(&t)) {
        size_t ll = t.ll > 72 ? 72 : t.ll;
        const char *l = t.l, *end = t.l + ll;
        for (size_t i = 0; i < t.ll; i++)
            if (!l[i] || (unsigned char)l[i] >= 127 || ((unsigned char)l[i] < 32 && l[i] != '\t')) {
                set_err(err, t.line, (long)i + 1, "not a punch file: byte %zu of the line is not printable text", i + 1);
                goto done;
            }
        if (ll && l[0] == '$') {
            if (!strncmp(l, "$EIGENVECTOR", 12)) in_eig = 1, complex_out = 0;
            else if (!strncmp(l, "$SUBCASE ID", 11)) {
                const char *v = after_eq(l, end);
                cur_sub = v ? (int)strtol(v, NULL, 10) : 0;
            } else if (!strncmp(l, "$REAL-IMAGINARY", 15) || !strncmp(l, "$MAGNITUDE-PHASE", 16) ||
                       !strncmp(l, "$COMPLEX", 8)) {
                complex_out = 1;
            } else if (!strncmp(l, "$EIGENVALUE", 11) && in_eig) {
                if (complex_out) {
                    set_err(err, t.line, 1, "complex eigenvectors: rideq reads real modes (SOL 103)");
                    goto done;
                }
                if (subcase ? cur_sub != subcase : have && cur_sub != taken) {
                    in_eig = 0; /* another subcase's modes */
                    continue;
                }
                taken = cur_sub;
                have = 1;
                const char *v = after_eq(l, end);
                char *e = NULL;
                double lam = v ? strtod(v, &e) : NAN;
                const char *mp = e ? strstr(e, "MODE") : NULL;
                const char *mv = mp ? after_eq(mp, end) : NULL;
                long mode = mv ? strtol(mv, NULL, 10) : 0;
                if (!v || e == v || !isfinite(lam) || !mv || mode < 1) {
                    set_err(err, t.line, 1, "expected '$EIGENVALUE = value  MODE = number'");
                    goto done;
                }
                if (out->nmodes && row != out->ndof) {
                    set_err(err, t.line, 1, "mode %d lists %zu components, mode %d lists %zu: every mode must list the same points",
                            out->mode[out->nmodes - 1], row, out->mode[0], out->ndof);
                    goto done;
                }
                if (out->nmodes == mcap) {
                    size_t nc = mcap ? 2 * mcap : 16;
                    int *mo = rq_realloc(out->mode, nc * sizeof *mo);
                    if (mo) out->mode = mo;
                    double *la = rq_realloc(out->lambda, nc * sizeof *la);
                    if (la) out->lambda = la;
                    if (!mo || !la) {
                        st = RQ_ERR_NOMEM;
                        goto done;
                    }
                    mcap = nc;
                }
                out->mode[out->nmodes] = (int)mode;
                out->lambda[out->nmodes] = lam;
                out->nmodes++;
                mode_line = t.line;
                row = 0;
            } else if (strncmp(l, "$TITLE", 6) && strncmp(l, "$SUBTITLE", 9) && strncmp(l, "$LABEL", 6) &&
                       strncmp(l, "$REAL OUTPUT", 12)) {
                in_eig = 0; /* another kind of output */
            }
            continue;
        }
        if (!in_eig || !out->nmodes || !mode_line) continue;
        int blank = 1;
        for (size_t i = 0; i < ll; i++) blank &= l[i] == ' ';
        if (blank) continue;
        if (!strncmp(l, "-CONT-", 6)) {
            set_err(err, t.line, 1, "a continuation line without a grid line before it");
            goto done;
        }
        long gid;
        if (int_field(&t, 0, 10, &gid, err, "a point id")) goto done;
        char ty = 0;
        for (size_t i = 10; i < 18 && i < ll; i++)
            if (l[i] != ' ') {
                ty = l[i];
                break;
            }
        if (gid < 1 || (ty != 'G' && ty != 'S' && ty != 'E')) {
            set_err(err, t.line, ty ? 11 : 1, "expected a point id (columns 1-10) and its type G, S or E (columns 11-18)");
            goto done;
        }
        int ncomp = ty == 'G' ? 6 : 1;
        double v[6];
        if (pch_values(&t, ty == 'G' ? 3 : 1, v, err)) goto done;
        if (ty == 'G') {
            if (!next_line(&t) || strncmp(t.l, "-CONT-", 6)) {
                set_err(err, t.line, 1, "expected the '-CONT-' line with R1 R2 R3 of grid %ld", gid);
                goto done;
            }
            if (pch_values(&t, 3, v + 3, err)) goto done;
        }
        size_t m = out->nmodes - 1;
        for (int k = 0; k < ncomp; k++, row++) {
            if (m == 0) { /* the first mode defines the rows */
                if (row == dcap) {
                    size_t nc = dcap ? 2 * dcap : 64;
                    long *g = rq_realloc(out->grid, nc * sizeof *g);
                    if (g) out->grid = g;
                    int *c = rq_realloc(out->comp, nc * sizeof *c);
                    if (c) out->comp = c;
                    if (!g || !c) {
                        st = RQ_ERR_NOMEM;
                        goto done;
                    }
                    dcap = nc;
                }
                out->grid[row] = gid;
                out->comp[row] = ty == 'G' ? k + 1 : 0;
                out->ndof = row + 1;
            } else if (row >= out->ndof || out->grid[row] != gid) {
                set_err(err, t.line - (ty == 'G'), 1,
                        "mode %d lists point %ld where mode %d lists %s%ld: every mode must list the same points in the same order",
                        out->mode[m], gid, out->mode[0], row >= out->ndof ? "no more, after " : "",
                        row >= out->ndof ? out->grid[out->ndof - 1] : out->grid[row]);
                goto done;
            }
            size_t at = row + m * out->ndof;
            if (at >= pcap) {
                size_t nc = pcap ? 2 * pcap : 256;
                while (nc <= at) nc *= 2;
                if (nc > lim_of(limit)) {
                    set_err(err, t.line, 0, "the eigenvectors have more than %zu entries (the limit 'matrix-entries')",
                            lim_of(limit));
                    err->over_limit = 1;
                    goto done;
                }
                double *np = rq_realloc(phi, nc * sizeof *np);
                if (!np) {
                    st = RQ_ERR_NOMEM;
                    goto done;
                }
                phi = np, pcap = nc;
            }
            phi[at] = v[k];
        }
    }
    if (!out->nmodes) {
        if (subcase) set_err(err, 0, 0, "'%s' has no real eigenvectors ($EIGENVECTOR) of subcase %d", path, subcase);
        else set_err(err, 0, 0, "'%s' has no real eigenvectors ($EIGENVECTOR blocks)", path);
        goto done;
    }
    if (row != out->ndof) {
        set_err(err, t.line, 0, "the last mode (%d) lists %zu components, mode %d lists %zu", out->mode[out->nmodes - 1], row,
                out->mode[0], out->ndof);
        goto done;
    }
    if (out->ndof == 0) {
        set_err(err, mode_line, 0, "mode %d lists no point", out->mode[0]);
        goto done;
    }
    out->phi = phi;
    phi = NULL;
    out->subcase = taken;
    st = RQ_OK;
done:
    rq_free(phi);
    rq_free(buf);
    if (st != RQ_OK) rq_pch_free(out);
    return st;
}
