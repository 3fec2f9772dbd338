/*
 * matread.c — reading Matrix Market, CSV and MAT-file matrices (the plant's
 * input front end); see matread.h.  The writers are runtime/matrix.c.
 *
 * The text readers go line by line (getline), so a position is known for
 * every token: errors carry the 1-based line and the 1-based byte column of
 * the offending token.  Storage for a matrix is allocated once its size is
 * known and checked against the entry limit (the CSV reader, which learns the
 * size as it goes, checks as it grows).  Matrix Market follows the NIST
 * format description (Boisvert, Pozo & Remington 1996); MAT-files go through
 * libmatio.  matio's log goes to the handler of runtime/matrix.c, which
 * keeps the last message (per thread) for the error text instead of
 * printing it.
 */
#include "matread.h"
#include "mem.h"

#include <ctype.h>
#include <errno.h>
#include <fcntl.h>
#include <math.h>
#include <stdarg.h>
#include <stdio.h>
#include <stdint.h>
#include <stdlib.h>
#include <string.h>
#include <sys/stat.h>
#include <sys/types.h>
#include <unistd.h>

#include <matio.h>

#define RAISE " (the limit 'matrix-entries')"

__attribute__((format(printf, 4, 5))) static void set_err(rq_read_err *e, long line, long col,
                                                          const char *fmt, ...)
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

static void clear_err(rq_read_err *e)
{
    if (!e) return;
    e->line = e->col = 0;
    e->msg[0] = '\0';
}

/* rows * cols within the limit (and without overflow). */
/* The entry limit a reader applies: the caller's, or the default. */
static size_t lim_of(size_t limit) { return limit ? limit : RQ_MATRIX_MAX_ENTRIES; }

static int size_ok(size_t rows, size_t cols, size_t limit)
{
    size_t lim = lim_of(limit);
    return cols == 0 || rows <= lim / cols;
}

static const char *file_type(mode_t m)
{
    if (S_ISDIR(m)) return "a directory";
    if (S_ISFIFO(m)) return "a FIFO";
    if (S_ISCHR(m)) return "a character device";
    if (S_ISBLK(m)) return "a block device";
    if (S_ISSOCK(m)) return "a socket";
    return "not a regular file";
}

rq_status rq_file_open(const char *path, long long max_bytes, FILE **f, char *msg, size_t cap, int *over)
{
    *f = NULL;
    if (over) *over = 0;
    int fd = open(path, O_RDONLY | O_NONBLOCK | O_CLOEXEC | O_NOCTTY);
    if (fd < 0) {
        snprintf(msg, cap, "cannot open file: %s", strerror(errno));
        return RQ_ERR_IO;
    }
    struct stat sb;
    if (fstat(fd, &sb) != 0) {
        snprintf(msg, cap, "cannot open file: %s", strerror(errno));
        close(fd);
        return RQ_ERR_IO;
    }
    if (!S_ISREG(sb.st_mode)) {
        snprintf(msg, cap, "expected a regular file, got %s", file_type(sb.st_mode));
        close(fd);
        return RQ_ERR_INPUT;
    }
    if (max_bytes > 0 && (long long)sb.st_size > max_bytes) {
        snprintf(msg, cap, "file of %lld bytes exceeds the limit of %lld bytes (the limit 'file-bytes')",
                 (long long)sb.st_size, max_bytes);
        if (over) *over = 1;
        close(fd);
        return RQ_ERR_INPUT;
    }
    int fl = fcntl(fd, F_GETFL);
    if (fl == -1 || fcntl(fd, F_SETFL, fl & ~O_NONBLOCK) == -1 || !(*f = fdopen(fd, "rb"))) {
        snprintf(msg, cap, "cannot open file: %s", strerror(errno));
        close(fd);
        return RQ_ERR_IO;
    }
    return RQ_OK;
}

static long long bytes_of(long long max_bytes) { return max_bytes > 0 ? max_bytes : RQ_READ_MAX_BYTES; }

static rq_status open_file(const char *path, long long max_bytes, FILE **f, rq_read_err *err)
{
    char msg[200];
    int over = 0;
    rq_status st = rq_file_open(path, bytes_of(max_bytes), f, msg, sizeof msg, &over);
    static const char io[] = "cannot open file";
    char near[4096];
    if (st == RQ_ERR_IO && !strncmp(msg, io, sizeof io - 1) && access(path, F_OK) != 0 &&
        rq_suggest_file(path, near, sizeof near))
        set_err(err, 0, 0, "cannot open '%s'%s (did you mean '%s'?)", path, msg + sizeof io - 1, near);
    else if (st == RQ_ERR_IO && !strncmp(msg, io, sizeof io - 1))
        set_err(err, 0, 0, "cannot open '%s'%s", path, msg + sizeof io - 1);
    else if (st != RQ_OK)
        set_err(err, 0, 0, "'%s': %s", path, msg);
    if (err) err->over_limit = over ? 2 : 0;
    return st;
}

/* ---- line reading and tokens ------------------------------------------------------ */

typedef struct reader {
    FILE *f;
    char *buf;
    size_t cap;
    size_t len;  /* of the current line, without the newline */
    long line;   /* 1-based number of the current line */
    long long bytes, max_bytes; /* read so far; the file-bytes limit */
    int ioerr;
    int bad;     /* a line too long, a NUL byte or the file grew past max_bytes: err is set */
    rq_read_err *err;
} reader;

/* Both text readers start the same way: *out empty, err cleared, r
 * reading path within its byte bound. */
static rq_status reader_open(reader *r, const char *path, long long max_bytes, rq_matrix *out, rq_read_err *err)
{
    memset(out, 0, sizeof *out);
    clear_err(err);
    memset(r, 0, sizeof *r);
    r->err = err;
    r->max_bytes = bytes_of(max_bytes);
    return open_file(path, max_bytes, &r->f, err);
}

/* Next line into r->buf (newline and a trailing CR removed); 0 at the end,
 * on a read error (r->ioerr) and on a line that cannot be a line of a text
 * file (r->bad, with the error set): a NUL byte, more than RQ_READ_MAX_LINE
 * bytes, or more bytes than the file-bytes limit in all.  The line is read
 * with a bound, so /dev/zero or a file without newlines costs no more than
 * the limit. */
static int next_line(reader *r)
{
    size_t k = 0;
    int c = EOF, any = 0;
    for (;;) {
        c = getc(r->f);
        if (c == EOF || c == '\n') break;
        any = 1;
        if (++r->bytes > r->max_bytes) {
            set_err(r->err, r->line + 1, 1, "file exceeds the limit of %lld bytes (the limit 'file-bytes')",
                    r->max_bytes);
            if (r->err) r->err->over_limit = 2;
            r->bad = 1;
            return 0;
        }
        if (c == '\0') {
            set_err(r->err, r->line + 1, (long)k + 1, "NUL byte in the line: a text file holds none");
            r->bad = 1;
            return 0;
        }
        if (k >= RQ_READ_MAX_LINE) {
            set_err(r->err, r->line + 1, 1, "line longer than %zu bytes", RQ_READ_MAX_LINE);
            r->bad = 1;
            return 0;
        }
        if (k + 2 > r->cap) {
            size_t nc = r->cap ? 2 * r->cap : 256;
            char *nb = realloc(r->buf, nc);
            if (!nb) {
                set_err(r->err, r->line + 1, 0, "out of memory for a line");
                r->bad = 1;
                return 0;
            }
            r->buf = nb;
            r->cap = nc;
        }
        r->buf[k++] = (char)c;
    }
    if (c == EOF) {
        if (ferror(r->f)) {
            r->ioerr = errno ? errno : EIO;
            return 0;
        }
        if (!any) return 0;
    } else r->bytes++;
    if (!r->buf) { /* an empty first line */
        if (!(r->buf = malloc(r->cap = 256))) {
            set_err(r->err, r->line + 1, 0, "out of memory for a line");
            r->bad = 1;
            return 0;
        }
    }
    r->line++;
    if (k && r->buf[k - 1] == '\r') k--;
    r->buf[k] = '\0';
    r->len = k;
    return 1;
}

static int blank(char c) { return c == ' ' || c == '\t'; }

/* The next blank-separated token of s from *pos: start and length; 0 if none. */
static int token(const char *s, size_t *pos, size_t *start, size_t *len)
{
    size_t i = *pos;
    while (blank(s[i])) i++;
    if (!s[i]) {
        *pos = i;
        return 0;
    }
    *start = i;
    while (s[i] && !blank(s[i])) i++;
    *len = i - *start;
    *pos = i;
    return 1;
}

/* A number filling the whole token: 0 ok, 1 not a number, 2 not finite. */
static int parse_num(const char *t, size_t len, double *v)
{
    char tmp[128];
    if (len == 0 || len >= sizeof tmp) return 1;
    memcpy(tmp, t, len);
    tmp[len] = '\0';
    char *end;
    errno = 0;
    double x = strtod(tmp, &end);
    if (end == tmp || *end) return 1;
    *v = x;
    return isfinite(x) ? 0 : 2;
}

/* A positive decimal integer filling the token. */
static int parse_index(const char *t, size_t len, size_t *v)
{
    if (len == 0 || len > 19) return 0;
    size_t x = 0;
    for (size_t i = 0; i < len; i++) {
        if (!isdigit((unsigned char)t[i])) return 0;
        x = x * 10 + (size_t)(t[i] - '0');
    }
    *v = x;
    return 1;
}

/* Quote a token for a message, shortened. */
static const char *quote(const char *t, size_t len, char *buf, size_t cap)
{
    size_t k = len < cap - 4 ? len : cap - 4;
    memcpy(buf, t, k);
    if (k < len) memcpy(buf + k, "...", 4);
    else buf[k] = '\0';
    return buf;
}

static int ieq(const char *a, size_t alen, const char *b)
{
    size_t blen = strlen(b);
    if (alen != blen) return 0;
    for (size_t i = 0; i < alen; i++)
        if (tolower((unsigned char)a[i]) != tolower((unsigned char)b[i])) return 0;
    return 1;
}

/* ---- Matrix Market ------------------------------------------------------------------- */

enum { SYM_GENERAL, SYM_SYMMETRIC, SYM_SKEW };

/* The next line that is neither blank nor a '%' comment; 0 at the end. */
static int data_line(reader *r)
{
    while (next_line(r)) {
        size_t i = 0;
        while (blank(r->buf[i])) i++;
        if (r->buf[i] && r->buf[i] != '%') return 1;
    }
    return 0;
}

/* The next value token of an array file, across lines. */
static int next_value(reader *r, size_t *pos, size_t *start, size_t *len, int *have)
{
    for (;;) {
        if (*have && token(r->buf, pos, start, len)) return 1;
        if (!data_line(r)) return 0;
        *have = 1;
        *pos = 0;
    }
}

rq_status rq_matrix_read_mtx(const char *path, size_t limit, long long max_bytes, rq_matrix *out,
                             rq_read_err *err)
{
    reader r;
    rq_status st = reader_open(&r, path, max_bytes, out, err);
    if (st != RQ_OK) return st;
    st = RQ_ERR_INPUT;
    double *v = NULL;
    char q[64];
    size_t pos = 0, ts = 0, tl = 0;

    /* %%MatrixMarket matrix <format> <field> <symmetry> */
    if (!next_line(&r) || strncmp(r.buf, "%%MatrixMarket", 14) != 0 ||
        (r.buf[14] && !blank(r.buf[14]))) {
        if (r.ioerr || r.bad) goto ioerr;
        set_err(err, 1, 1, "expected a '%%%%MatrixMarket' header line");
        goto fail;
    }
    pos = 14;
    const char *what[4] = {"object", "format", "field", "symmetry"};
    size_t hs[4], hl[4];
    for (int k = 0; k < 4; k++)
        if (!token(r.buf, &pos, &hs[k], &hl[k])) {
            set_err(err, 1, (long)r.len + 1,
                    "incomplete header: missing the %s (expected '%%%%MatrixMarket matrix "
                    "coordinate|array real|integer general|symmetric|skew-symmetric')",
                    what[k]);
            goto fail;
        }
    const char *h = r.buf;
    if (!ieq(h + hs[0], hl[0], "matrix")) {
        set_err(err, 1, (long)hs[0] + 1, "unsupported object '%s' (expected 'matrix')",
                quote(h + hs[0], hl[0], q, sizeof q));
        goto fail;
    }
    int dense;
    if (ieq(h + hs[1], hl[1], "array")) dense = 1;
    else if (ieq(h + hs[1], hl[1], "coordinate")) dense = 0;
    else {
        set_err(err, 1, (long)hs[1] + 1, "unknown format '%s' (expected 'coordinate' or 'array')",
                quote(h + hs[1], hl[1], q, sizeof q));
        goto fail;
    }
    if (ieq(h + hs[2], hl[2], "pattern")) {
        set_err(err, 1, (long)hs[2] + 1,
                "'pattern' matrices are not supported: a plant matrix needs values");
        goto fail;
    }
    if (ieq(h + hs[2], hl[2], "complex")) {
        set_err(err, 1, (long)hs[2] + 1,
                "'complex' matrices are not supported: plant matrices are real");
        goto fail;
    }
    if (!ieq(h + hs[2], hl[2], "real") && !ieq(h + hs[2], hl[2], "integer") &&
        !ieq(h + hs[2], hl[2], "double")) {
        set_err(err, 1, (long)hs[2] + 1, "unknown field '%s' (expected 'real' or 'integer')",
                quote(h + hs[2], hl[2], q, sizeof q));
        goto fail;
    }
    int sym;
    if (ieq(h + hs[3], hl[3], "general")) sym = SYM_GENERAL;
    else if (ieq(h + hs[3], hl[3], "symmetric")) sym = SYM_SYMMETRIC;
    else if (ieq(h + hs[3], hl[3], "skew-symmetric")) sym = SYM_SKEW;
    else if (ieq(h + hs[3], hl[3], "hermitian")) {
        set_err(err, 1, (long)hs[3] + 1,
                "'hermitian' symmetry is for complex matrices, which are not supported");
        goto fail;
    } else {
        set_err(err, 1, (long)hs[3] + 1,
                "unknown symmetry '%s' (expected 'general', 'symmetric' or 'skew-symmetric')",
                quote(h + hs[3], hl[3], q, sizeof q));
        goto fail;
    }
    if (token(r.buf, &pos, &ts, &tl)) {
        set_err(err, 1, (long)ts + 1, "unexpected '%s' after the header",
                quote(r.buf + ts, tl, q, sizeof q));
        goto fail;
    }

    /* size line: rows cols [entries] */
    if (!data_line(&r)) {
        if (r.ioerr || r.bad) goto ioerr;
        set_err(err, r.line ? r.line : 1, (long)r.len + 1,
                dense ? "missing the size line 'rows cols'"
                      : "missing the size line 'rows cols entries'");
        goto fail;
    }
    size_t dim[3] = {0, 0, 0}, nd = dense ? 2 : 3;
    pos = 0;
    const char *dname[3] = {"number of rows", "number of columns", "number of entries"};
    for (size_t k = 0; k < nd; k++) {
        if (!token(r.buf, &pos, &ts, &tl)) {
            set_err(err, r.line, (long)r.len + 1, "size line: missing the %s", dname[k]);
            goto fail;
        }
        if (!parse_index(r.buf + ts, tl, &dim[k])) {
            set_err(err, r.line, (long)ts + 1, "size line: expected the %s, got '%s'", dname[k],
                    quote(r.buf + ts, tl, q, sizeof q));
            goto fail;
        }
    }
    if (token(r.buf, &pos, &ts, &tl)) {
        set_err(err, r.line, (long)ts + 1, "unexpected '%s' after the size line",
                quote(r.buf + ts, tl, q, sizeof q));
        goto fail;
    }
    size_t M = dim[0], N = dim[1], nnz = dim[2];
    long size_line = r.line;
    if (!size_ok(M, N, limit)) {
        set_err(err, size_line, 1, "a %zu x %zu matrix exceeds the limit of %zu entries" RAISE, M, N,
                lim_of(limit));
        if (err) err->over_limit = 1;
        goto fail;
    }
    if (sym != SYM_GENERAL && M != N) {
        set_err(err, size_line, 1, "a %s matrix must be square, got %zu x %zu",
                sym == SYM_SKEW ? "skew-symmetric" : "symmetric", M, N);
        goto fail;
    }
    if (M * N > 0 && !(v = rq_calloc(M * N, sizeof *v))) {
        st = RQ_ERR_NOMEM;
        set_err(err, 0, 0, "out of memory for a %zu x %zu matrix", M, N);
        goto fail;
    }

    if (dense) {
        /* column by column: all rows (general), rows j.. (symmetric), rows j+1.. (skew) */
        size_t want = sym == SYM_GENERAL ? M * N : sym == SYM_SYMMETRIC ? N * (N + 1) / 2
                                                                         : (N ? N * (N - 1) / 2 : 0);
        size_t i = sym == SYM_SKEW ? 1 : 0, j = 0, got = 0;
        int have = 0;
        pos = 0;
        for (; got < want; got++) {
            if (!next_value(&r, &pos, &ts, &tl, &have)) {
                if (r.ioerr || r.bad) goto ioerr;
                set_err(err, r.line, (long)r.len + 1, "expected %zu values, found %zu", want, got);
                goto fail;
            }
            double x;
            int e = parse_num(r.buf + ts, tl, &x);
            if (e) {
                set_err(err, r.line, (long)ts + 1,
                        e == 2 ? "non-finite value '%s'" : "expected a number, got '%s'",
                        quote(r.buf + ts, tl, q, sizeof q));
                goto fail;
            }
            v[i + j * M] = x;
            if (sym == SYM_SYMMETRIC) v[j + i * M] = x;
            if (sym == SYM_SKEW) v[j + i * M] = -x;
            if (++i == M) {
                j++;
                i = sym == SYM_GENERAL ? 0 : sym == SYM_SYMMETRIC ? j : j + 1;
            }
        }
        if (next_value(&r, &pos, &ts, &tl, &have)) {
            set_err(err, r.line, (long)ts + 1, "more values than the %zu expected", want);
            goto fail;
        }
    } else {
        for (size_t k = 0; k < nnz; k++) {
            if (!data_line(&r)) {
                if (r.ioerr || r.bad) goto ioerr;
                set_err(err, r.line, (long)r.len + 1, "expected %zu entries, found %zu", nnz, k);
                goto fail;
            }
            size_t ij[2], s2[2];
            pos = 0;
            for (int c = 0; c < 2; c++) {
                const char *nm = c ? "column" : "row";
                if (!token(r.buf, &pos, &ts, &tl)) {
                    set_err(err, r.line, (long)r.len + 1, "missing the %s index", nm);
                    goto fail;
                }
                if (!parse_index(r.buf + ts, tl, &ij[c])) {
                    set_err(err, r.line, (long)ts + 1, "expected a %s index, got '%s'", nm,
                            quote(r.buf + ts, tl, q, sizeof q));
                    goto fail;
                }
                size_t lim = c ? N : M;
                if (ij[c] < 1 || ij[c] > lim) {
                    set_err(err, r.line, (long)ts + 1, "%s index %zu out of range 1..%zu", nm,
                            ij[c], lim);
                    goto fail;
                }
                s2[c] = ts;
            }
            if (!token(r.buf, &pos, &ts, &tl)) {
                set_err(err, r.line, (long)r.len + 1, "missing the value of entry (%zu, %zu)",
                        ij[0], ij[1]);
                goto fail;
            }
            double x;
            int e = parse_num(r.buf + ts, tl, &x);
            if (e) {
                set_err(err, r.line, (long)ts + 1,
                        e == 2 ? "non-finite value '%s'" : "expected a number, got '%s'",
                        quote(r.buf + ts, tl, q, sizeof q));
                goto fail;
            }
            size_t value_col = ts;
            if (token(r.buf, &pos, &ts, &tl)) {
                set_err(err, r.line, (long)ts + 1, "unexpected '%s' after the entry",
                        quote(r.buf + ts, tl, q, sizeof q));
                goto fail;
            }
            size_t i = ij[0] - 1, j = ij[1] - 1;
            if ((sym == SYM_SYMMETRIC && i < j) || (sym == SYM_SKEW && i <= j)) {
                set_err(err, r.line, (long)s2[0] + 1,
                        sym == SYM_SKEW ? "entry (%zu, %zu) is not below the diagonal: a "
                                          "skew-symmetric file stores the strictly lower triangle"
                                        : "entry (%zu, %zu) is above the diagonal: a symmetric "
                                          "file stores the lower triangle",
                        ij[0], ij[1]);
                goto fail;
            }
            v[i + j * M] += x; /* duplicates are summed */
            if (!isfinite(v[i + j * M])) {
                set_err(err, r.line, (long)value_col + 1,
                        "the sum of the entries at (%zu, %zu) is not finite", ij[0], ij[1]);
                goto fail;
            }
            if (i != j && sym == SYM_SYMMETRIC) v[j + i * M] = v[i + j * M];
            if (sym == SYM_SKEW) v[j + i * M] = -v[i + j * M];
        }
        if (data_line(&r)) {
            set_err(err, r.line, 1, "more entries than the %zu declared on line %ld", nnz,
                    size_line);
            goto fail;
        }
    }
    if (r.ioerr || r.bad) goto ioerr;
    out->rows = M;
    out->cols = N;
    out->v = v;
    free(r.buf); /* getline's buffer comes from the C library */
    fclose(r.f);
    return RQ_OK;
ioerr:
    if (r.bad) goto fail; /* the reader has set the error */
    st = RQ_ERR_IO;
    set_err(err, 0, 0, "read error on '%s': %s", path, strerror(r.ioerr));
fail:
    rq_free(v);
    free(r.buf);
    fclose(r.f);
    return st;
}

/* ---- CSV ------------------------------------------------------------------------------- */

rq_status rq_matrix_read_csv(const char *path, size_t limit, long long max_bytes, rq_matrix *out,
                             rq_read_err *err)
{
    reader r;
    rq_status st = reader_open(&r, path, max_bytes, out, err);
    if (st != RQ_OK) return st;
    st = RQ_ERR_INPUT;
    double *rowmaj = NULL, *v = NULL;
    size_t cap = 0, rows = 0, cols = 0;
    long first_line = 0;
    char q[64];
    while (next_line(&r)) {
        const char *s = r.buf;
        size_t i = 0;
        while (blank(s[i])) i++;
        if (!s[i] || s[i] == '#') continue;
        size_t count = 0;
        for (;;) {
            while (blank(s[i])) i++;
            size_t fs = i;
            while (s[i] && s[i] != ',') i++;
            size_t fe = i;
            while (fe > fs && blank(s[fe - 1])) fe--;
            if (fe == fs) {
                set_err(err, r.line, (long)fs + 1, "empty field");
                goto fail;
            }
            double x;
            int e = parse_num(s + fs, fe - fs, &x);
            if (e) {
                set_err(err, r.line, (long)fs + 1,
                        e == 2 ? "non-finite value '%s'" : "expected a number, got '%s'",
                        quote(s + fs, fe - fs, q, sizeof q));
                goto fail;
            }
            if (rows > 0 && count == cols) {
                set_err(err, r.line, (long)fs + 1,
                        "row has more than %zu fields, expected %zu as in line %ld", cols, cols,
                        first_line);
                goto fail;
            }
            /* grow the row-major store */
            size_t need = rows * (rows ? cols : 0) + count + 1;
            if (need > lim_of(limit)) {
                set_err(err, r.line, (long)fs + 1, "more than the limit of %zu entries" RAISE,
                        lim_of(limit));
                if (err) err->over_limit = 1;
                goto fail;
            }
            if (need > cap) {
                size_t nc = cap ? 2 * cap : 256;
                double *nb = rq_realloc(rowmaj, nc * sizeof *nb);
                if (!nb) {
                    st = RQ_ERR_NOMEM;
                    set_err(err, r.line, 0, "out of memory");
                    goto fail;
                }
                rowmaj = nb;
                cap = nc;
            }
            rowmaj[need - 1] = x;
            count++;
            if (s[i] != ',') break;
            i++;
        }
        if (rows == 0) {
            cols = count;
            first_line = r.line;
        } else if (count != cols) {
            set_err(err, r.line, (long)r.len + 1, "row has %zu field%s, expected %zu as in line %ld",
                    count, count == 1 ? "" : "s", cols, first_line);
            goto fail;
        }
        rows++;
    }
    if (r.bad) goto fail;
    if (r.ioerr) {
        st = RQ_ERR_IO;
        set_err(err, 0, 0, "read error on '%s': %s", path, strerror(r.ioerr));
        goto fail;
    }
    if (rows == 0) {
        set_err(err, r.line ? r.line : 1, 1, "no numbers in the file");
        goto fail;
    }
    v = rq_malloc(rows * cols * sizeof *v);
    if (!v) {
        st = RQ_ERR_NOMEM;
        set_err(err, 0, 0, "out of memory");
        goto fail;
    }
    for (size_t i = 0; i < rows; i++)
        for (size_t j = 0; j < cols; j++) v[i + j * rows] = rowmaj[i * cols + j];
    rq_free(rowmaj);
    free(r.buf);
    fclose(r.f);
    out->rows = rows;
    out->cols = cols;
    out->v = v;
    return RQ_OK;
fail:
    rq_free(rowmaj);
    free(r.buf);
    fclose(r.f);
    return st;
}

/* ---- MAT-files (libmatio) ------------------------------------------------------------------ */

static int to_double(enum matio_types t, const void *data, size_t k, double *x)
{
    switch (t) {
    case MAT_T_DOUBLE: *x = ((const double *)data)[k]; return 1;
    case MAT_T_SINGLE: *x = (double)((const float *)data)[k]; return 1;
    case MAT_T_INT8: *x = (double)((const mat_int8_t *)data)[k]; return 1;
    case MAT_T_UINT8: *x = (double)((const mat_uint8_t *)data)[k]; return 1;
    case MAT_T_INT16: *x = (double)((const mat_int16_t *)data)[k]; return 1;
    case MAT_T_UINT16: *x = (double)((const mat_uint16_t *)data)[k]; return 1;
    case MAT_T_INT32: *x = (double)((const mat_int32_t *)data)[k]; return 1;
    case MAT_T_UINT32: *x = (double)((const mat_uint32_t *)data)[k]; return 1;
    case MAT_T_INT64: *x = (double)((const mat_int64_t *)data)[k]; return 1;
    case MAT_T_UINT64: *x = (double)((const mat_uint64_t *)data)[k]; return 1;
    default: return 0;
    }
}

static const char *class_name(enum matio_classes c)
{
    switch (c) {
    case MAT_C_CELL: return "a cell array";
    case MAT_C_STRUCT: return "a struct";
    case MAT_C_OBJECT: return "an object";
    case MAT_C_CHAR: return "a char array";
    case MAT_C_FUNCTION: return "a function handle";
    case MAT_C_OPAQUE: return "an opaque object";
    default: return "not numeric";
    }
}

/* "A, B, C" (or "none") into buf. */
static void list_vars(mat_t *mat, char *buf, size_t cap)
{
    size_t len = 0;
    buf[0] = '\0';
    Mat_Rewind(mat);
    matvar_t *mv;
    int count = 0;
    while ((mv = Mat_VarReadNextInfo(mat)) != NULL) {
        if (mv->name && len + strlen(mv->name) + 8 < cap) {
            len += (size_t)snprintf(buf + len, cap - len, "%s%s", count ? ", " : "", mv->name);
        } else if (len + 5 < cap && count) {
            len += (size_t)snprintf(buf + len, cap - len, ", ...");
            cap = len + 1; /* stop adding */
        }
        count++;
        Mat_VarFree(mv);
    }
    if (count == 0) snprintf(buf, cap, "none");
}

/* Entries of a variable from its header: the product of its dimensions;
 * SIZE_MAX when it overflows. */
static size_t entries_of(const matvar_t *mv)
{
    size_t n = 1;
    for (int k = 0; k < mv->rank; k++) {
        size_t d = mv->dims[k];
        if (d && n > SIZE_MAX / d) return SIZE_MAX;
        n *= d;
    }
    return mv->rank > 0 ? n : 0;
}

/* The M x N values v of variable var into *out when every one is finite
 * (RQ_OK: *out owns v); otherwise RQ_ERR_INPUT naming the first that is
 * not, and v stays the caller's. */
static rq_status give(double *v, size_t M, size_t N, const char *var, rq_matrix *out, rq_read_err *err)
{
    for (size_t k = 0; k < M * N; k++)
        if (!isfinite(v[k])) {
            set_err(err, 0, 0, "variable '%s': non-finite entry at (%zu, %zu)", var, k % M + 1, k / M + 1);
            return RQ_ERR_INPUT;
        }
    out->rows = M;
    out->cols = N;
    out->v = v;
    return RQ_OK;
}

/* A dense numeric variable read straight into the result (converted to
 * double by libmatio), so that a compressed variable is inflated once into
 * storage already checked against the limit instead of into libmatio's
 * copy and then ours.  Takes ownership of mv and mat (closes both). */
static rq_status read_dense(mat_t *mat, matvar_t *mv, const char *var, const char *path, rq_matrix *out,
                            rq_read_err *err)
{
    rq_status st = RQ_ERR_INPUT;
    size_t M = mv->dims[0], N = mv->dims[1];
    double *v = NULL;
    if (M * N > 0) {
        if (!(v = rq_calloc(M * N, sizeof *v))) {
            st = RQ_ERR_NOMEM;
            set_err(err, 0, 0, "out of memory for a %zu x %zu matrix", M, N);
            goto done;
        }
        int start[2] = {0, 0}, stride[2] = {1, 1}, edge[2];
        if (M > INT32_MAX || N > INT32_MAX) {
            set_err(err, 0, 0, "variable '%s': a %zu x %zu matrix is too large to read", var, M, N);
            goto done;
        }
        edge[0] = (int)M;
        edge[1] = (int)N;
        mv->class_type = MAT_C_DOUBLE; /* the class of the output: libmatio converts */
        rq_mat_last_message()[0] = '\0';
        if (Mat_VarReadData(mat, mv, v, start, stride, edge) != 0) {
            set_err(err, 0, 0, "cannot read variable '%s' from '%s'%s%s", var, path,
                    rq_mat_last_message()[0] ? ": " : "", rq_mat_last_message());
            goto done;
        }
    }
    st = give(v, M, N, var, out, err);
    if (st == RQ_OK) v = NULL;
done:
    rq_free(v);
    Mat_VarFree(mv);
    Mat_Close(mat);
    return st;
}

rq_status rq_matrix_read_mat(const char *path, const char *var, size_t limit, long long max_bytes,
                             rq_matrix *out, rq_read_err *err)
{
    memset(out, 0, sizeof *out);
    clear_err(err);
    rq_mat_quiet();
    /* The same checks as the text readers (a regular file within the
     * file-bytes limit), on a descriptor held open while libmatio opens the
     * path, so that it reads the file that was checked unless it is replaced
     * in between (libmatio opens by name). */
    FILE *probe;
    rq_status st = open_file(path, max_bytes, &probe, err);
    if (st != RQ_OK) return st;
    struct stat sb;
    if (fstat(fileno(probe), &sb) == 0 && sb.st_size < 128) {
        set_err(err, 0, 0, "'%s' is not a MAT-file (v5 or v7.3): %s", path,
                sb.st_size == 0 ? "the file is empty" : "shorter than a MAT-file header (128 bytes)");
        fclose(probe);
        return RQ_ERR_INPUT;
    }
    rq_mat_last_message()[0] = '\0';
    mat_t *mat = Mat_Open(path, MAT_ACC_RDONLY);
    fclose(probe);
    if (!mat) {
        set_err(err, 0, 0, "'%s' is not a MAT-file (v5 or v7.3)%s%s", path,
                rq_mat_last_message()[0] ? ": " : "", rq_mat_last_message());
        return RQ_ERR_INPUT;
    }
    st = RQ_ERR_INPUT;
    double *v = NULL;
    /* Look at the header first, so that a variable too large, of the wrong
     * class or rank is refused before matio reads (and, for a compressed
     * variable, inflates) its data. */
    matvar_t *mv = Mat_VarReadInfo(mat, var);
    if (!mv) {
        char names[200];
        list_vars(mat, names, sizeof names);
        set_err(err, 0, 0, "no variable '%s' in '%s' (variables: %s)", var, path, names);
        goto done;
    }
    if (mv->rank != 2) {
        set_err(err, 0, 0, "variable '%s' has %d dimensions, expected a 2-d matrix", var, mv->rank);
        goto done;
    }
    if (entries_of(mv) > lim_of(limit)) {
        set_err(err, 0, 0, "variable '%s': a %zu x %zu matrix exceeds the limit of %zu entries" RAISE,
                var, mv->dims[0], mv->dims[1], lim_of(limit));
        if (err) err->over_limit = 1;
        goto done;
    }
    if (mv->isComplex) {
        set_err(err, 0, 0, "variable '%s' is complex: plant matrices are real", var);
        goto done;
    }
    if (!(mv->class_type >= MAT_C_DOUBLE && mv->class_type <= MAT_C_UINT64) &&
        mv->class_type != MAT_C_SPARSE && mv->class_type != MAT_C_EMPTY) {
        set_err(err, 0, 0, "variable '%s' is %s, expected a real numeric matrix", var,
                class_name(mv->class_type));
        goto done;
    }
    if (mv->class_type >= MAT_C_DOUBLE && mv->class_type <= MAT_C_UINT64)
        return read_dense(mat, mv, var, path, out, err);
    Mat_VarFree(mv);
    if (!(mv = Mat_VarRead(mat, var))) {
        set_err(err, 0, 0, "cannot read variable '%s' from '%s'%s%s", var, path,
                rq_mat_last_message()[0] ? ": " : "", rq_mat_last_message());
        goto done;
    }
    if (mv->isComplex) {
        set_err(err, 0, 0, "variable '%s' is complex: plant matrices are real", var);
        goto done;
    }
    if (mv->rank != 2) {
        set_err(err, 0, 0, "variable '%s' has %d dimensions, expected a 2-d matrix", var,
                mv->rank);
        goto done;
    }
    size_t M = mv->dims[0], N = mv->dims[1];
    if (!size_ok(M, N, limit)) {
        set_err(err, 0, 0, "variable '%s': a %zu x %zu matrix exceeds the limit of %zu entries" RAISE,
                var, M, N, lim_of(limit));
        if (err) err->over_limit = 1;
        goto done;
    }
    if (M * N > 0 && !(v = rq_calloc(M * N, sizeof *v))) {
        st = RQ_ERR_NOMEM;
        set_err(err, 0, 0, "out of memory for a %zu x %zu matrix", M, N);
        goto done;
    }
    double x = 0.0;
    if (mv->class_type == MAT_C_SPARSE) {
        const mat_sparse_t *sp = mv->data;
        if (!sp || (N > 0 && (!sp->jc || sp->njc < N + 1))) {
            set_err(err, 0, 0, "variable '%s': malformed sparse storage", var);
            goto done;
        }
        for (size_t j = 0; j < N; j++)
            for (size_t k = sp->jc[j]; k < sp->jc[j + 1]; k++) {
                if (k >= sp->nir || k >= sp->ndata || sp->ir[k] >= M ||
                    !to_double(mv->data_type, sp->data, k, &x)) {
                    set_err(err, 0, 0, "variable '%s': malformed sparse storage", var);
                    goto done;
                }
                v[sp->ir[k] + j * M] += x;
            }
    } else if (mv->class_type >= MAT_C_DOUBLE && mv->class_type <= MAT_C_UINT64) {
        if (M * N > 0 && (!mv->data || !to_double(mv->data_type, mv->data, 0, &x))) {
            set_err(err, 0, 0, "variable '%s': unsupported data type", var);
            goto done;
        }
        for (size_t k = 0; k < M * N; k++) to_double(mv->data_type, mv->data, k, &v[k]);
    } else if (mv->class_type == MAT_C_EMPTY) {
        /* [] : 0 x 0 */
    } else {
        set_err(err, 0, 0, "variable '%s' is %s, expected a real numeric matrix", var,
                class_name(mv->class_type));
        goto done;
    }
    st = give(v, M, N, var, out, err);
    if (st == RQ_OK) v = NULL;
done:
    rq_free(v);
    if (mv) Mat_VarFree(mv);
    Mat_Close(mat);
    return st;
}

