/*
 * diag.c — diagnostics: one structure per message, accumulated on the
 * session up to a cap, rendered GCC-style:
 *
 *   path:line:col: error: message
 *      12 |   k: -5
 *         |      ^~
 *   path:line:col: note: while reading ...
 *   note: did you mean 'x'?
 *
 * Columns are 1-based and count characters (UTF-8 code points), as libyaml
 * marks do.  Out-of-memory while reporting sets the session's sticky flag.
 *
 * The same diagnostics are readable as data (rq_session_diagnostic and its
 * notes) and one by one as text (rq_session_diagnostic_render), which is
 * what rq_session_print_diagnostics prints; a front end that wants to add
 * its own notes (the CLI's flags, from rq_diagnostic.setting) renders them
 * itself.
 */
#include <dirent.h>
#include <stdarg.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <unistd.h>

#include "front.h"

static rq_diag *push(rq_session *s, rq_diag *d)
{
    if (s->ndiags == s->capdiags) {
        int cap = s->capdiags ? 2 * s->capdiags : 16;
        rq_diag **nd = rq_realloc(s->diags, (size_t)cap * sizeof *nd);
        if (!nd) {
            s->oom = 1;
            return NULL;
        }
        s->diags = nd;
        s->capdiags = cap;
    }
    s->diags[s->ndiags++] = d;
    return d;
}

rq_diag *rq_verror(rq_session *s, rq_severity sev, rq_span span, const char *code,
                   const char *fmt, va_list ap)
{
    if (sev == RQ_SEV_ERROR) s->nerrors++;
    else s->nwarnings++;
    if (sev == RQ_SEV_ERROR && s->nerrors > s->max_errors) {
        s->dropped++;
        return NULL;
    }
    rq_diag *d = rq_salloc(s, sizeof *d);
    if (!d) return NULL;
    va_list ap2;
    va_copy(ap2, ap);
    int n = vsnprintf(NULL, 0, fmt, ap2);
    va_end(ap2);
    char *msg = n >= 0 ? rq_salloc(s, (size_t)n + 1) : NULL;
    if (!msg) return NULL;
    vsnprintf(msg, (size_t)n + 1, fmt, ap);
    d->severity = sev;
    d->code = code;
    d->span = span;
    d->msg = msg;
    return push(s, d);
}

rq_diag *rq_error(rq_session *s, rq_span span, const char *code, const char *fmt, ...)
{
    va_list ap;
    va_start(ap, fmt);
    rq_diag *d = rq_verror(s, RQ_SEV_ERROR, span, code, fmt, ap);
    va_end(ap);
    return d;
}

rq_diag *rq_warning(rq_session *s, rq_span span, const char *code, const char *fmt, ...)
{
    va_list ap;
    va_start(ap, fmt);
    rq_diag *d = rq_verror(s, RQ_SEV_WARNING, span, code, fmt, ap);
    va_end(ap);
    return d;
}

void rq_session_report(rq_session *s, const char *fmt, ...)
{
    va_list ap;
    va_start(ap, fmt);
    rq_verror(s, RQ_SEV_ERROR, rq_nospan, "report", fmt, ap);
    va_end(ap);
}

void rq_diag_note(rq_session *s, rq_diag *d, const char *fmt, ...)
{
    if (!d || d->nnotes >= RQ_DIAG_MAX_NOTES) return;
    va_list ap;
    va_start(ap, fmt);
    int n = vsnprintf(NULL, 0, fmt, ap);
    va_end(ap);
    char *msg = n >= 0 ? rq_salloc(s, (size_t)n + 1) : NULL;
    if (!msg) return;
    va_start(ap, fmt);
    vsnprintf(msg, (size_t)n + 1, fmt, ap);
    va_end(ap);
    d->notes[d->nnotes++] = msg;
}

void rq_diag_context(rq_session *s, rq_diag *d, rq_span ctx, const char *fmt, ...)
{
    if (!d) return;
    va_list ap;
    va_start(ap, fmt);
    int n = vsnprintf(NULL, 0, fmt, ap);
    va_end(ap);
    char *msg = n >= 0 ? rq_salloc(s, (size_t)n + 1) : NULL;
    if (!msg) return;
    va_start(ap, fmt);
    vsnprintf(msg, (size_t)n + 1, fmt, ap);
    va_end(ap);
    d->ctx = ctx;
    d->ctx_msg = msg;
}

void rq_diag_setting(rq_diag *d, const char *setting)
{
    if (d) d->setting = setting;
}

void rq_diag_limit(rq_diag *d, rq_limit which)
{
    rq_diag_setting(d, rq_limit_name(which));
}

/* Edit distance with adjacent transpositions (optimal string alignment:
 * "rnu" is one edit from "run", as a typist sees it), capped: returns a
 * value > cap as soon as it is sure. */
static size_t distance(const char *a, const char *b, size_t cap)
{
    size_t la = strlen(a), lb = strlen(b);
    if (la > 64 || lb > 64) return cap + 1;
    if ((la > lb ? la - lb : lb - la) > cap) return cap + 1;
    size_t r0[65], r1[65], r2[65]; /* rows i-2, i-1, i */
    size_t *pp = r0, *prev = r1, *cur = r2;
    for (size_t j = 0; j <= lb; j++) prev[j] = j;
    for (size_t i = 1; i <= la; i++) {
        cur[0] = i;
        size_t best = cur[0];
        for (size_t j = 1; j <= lb; j++) {
            size_t cost = a[i - 1] == b[j - 1] ? 0 : 1;
            size_t v = prev[j - 1] + cost;
            if (prev[j] + 1 < v) v = prev[j] + 1;
            if (cur[j - 1] + 1 < v) v = cur[j - 1] + 1;
            if (i > 1 && j > 1 && a[i - 1] == b[j - 2] && a[i - 2] == b[j - 1] && pp[j - 2] + 1 < v) v = pp[j - 2] + 1;
            cur[j] = v;
            if (v < best) best = v;
        }
        if (best > cap) return cap + 1;
        size_t *t = pp;
        pp = prev;
        prev = cur;
        cur = t;
    }
    return prev[lb];
}

const char *rq_suggest(const char *word, const char *const *cands, size_t ncands)
{
    if (!word) return NULL;
    size_t lw = strlen(word);
    /* allow one edit for short words, two from 5 characters, three from 9 */
    size_t cap = lw < 5 ? 1 : lw < 9 ? 2 : 3;
    const char *best = NULL;
    size_t bestd = cap + 1;
    for (size_t i = 0; i < ncands; i++) {
        if (!cands[i] || strcmp(cands[i], word) == 0) continue;
        size_t d = distance(word, cands[i], cap);
        if (d < bestd) {
            bestd = d;
            best = cands[i];
        }
    }
    return best;
}

const char *rq_suggest_file(const char *path, char *buf, size_t size)
{
    if (!buf || size == 0) return NULL;
    buf[0] = '\0';
    if (!path || !*path) return NULL;
    const char *slash = strrchr(path, '/');
    const char *base = slash ? slash + 1 : path;
    size_t nd = slash ? (size_t)(slash - path) + 1 : 0; /* the directory, with its '/' */
    if (!*base) return NULL;
    char *dir = malloc(nd + 2);
    if (!dir) return NULL;
    if (nd) memcpy(dir, path, nd);
    else dir[nd++] = '.';
    dir[nd] = '\0';
    DIR *dp = opendir(dir);
    free(dir);
    if (!dp) return NULL;
    /* the candidates, a few thousand at most (a bigger directory is not
     * searched beyond them) */
    enum { MAXN = 4096 };
    char **names = malloc(MAXN * sizeof *names);
    size_t n = 0;
    struct dirent *e;
    while (names && n < MAXN && (e = readdir(dp)) != NULL) {
        if (!strcmp(e->d_name, ".") || !strcmp(e->d_name, "..")) continue;
        if (!(names[n] = strdup(e->d_name))) break;
        n++;
    }
    closedir(dp);
    /* the stems of the names with the same extension ("plnat" for "plant"),
     * so that a shared ".yaml" does not make unrelated names near; then the
     * other names whole ("plant.yml" for "plant.yaml") */
    const char *best = NULL, *ext = strrchr(base, '.');
    if (names && ext && ext != base) {
        char **stems = calloc(n + 1, sizeof *stems);
        char *stem = strndup(base, (size_t)(ext - base));
        for (size_t i = 0; stems && stem && i < n; i++) {
            const char *dot = strrchr(names[i], '.');
            if (dot && dot != names[i] && !strcmp(dot, ext)) stems[i] = strndup(names[i], (size_t)(dot - names[i]));
        }
        const char *bs = stems && stem ? rq_suggest(stem, (const char *const *)stems, n) : NULL;
        for (size_t i = 0; bs && i < n; i++)
            if (stems[i] == bs) best = names[i];
        for (size_t i = 0; stems && i < n; i++) free(stems[i]);
        free(stems);
        free(stem);
    }
    if (!best && names) {
        /* the others whole, those of the same extension left out (their
         * stems were not near) */
        const char **other = calloc(n + 1, sizeof *other);
        for (size_t i = 0; other && i < n; i++) {
            const char *dot = strrchr(names[i], '.');
            if (!(ext && ext != base && dot && dot != names[i] && !strcmp(dot, ext))) other[i] = names[i];
        }
        best = other ? rq_suggest(base, other, n) : NULL;
        free(other);
    }
    const char *out = NULL;
    size_t keep = slash ? (size_t)(slash - path) + 1 : 0;
    if (best && keep + strlen(best) < size) {
        memcpy(buf, path, keep);
        strcpy(buf + keep, best);
        out = buf;
    }
    for (size_t i = 0; i < n; i++) free(names[i]);
    free(names);
    return out;
}

void rq_diag_suggest_file(rq_session *s, rq_diag *d, const char *path)
{
    char near[4096];
    if (d && path && access(path, F_OK) != 0 && rq_suggest_file(path, near, sizeof near))
        rq_diag_note(s, d, "did you mean '%s'?", near);
}

void rq_diag_suggest(rq_session *s, rq_diag *d, const char *word, const char *const *cands,
                     size_t ncands)
{
    const char *best = rq_suggest(word, cands, ncands);
    if (best) rq_diag_note(s, d, "did you mean '%s'?", best);
}

/* ---- rendering ---------------------------------------------------------- */

/* Where the lines of the sources being printed start, so that printing many
 * diagnostics of one big file does not rescan it from the top for each
 * (which is quadratic in the file's size).  A few sources are indexed at a
 * time; without memory for an index, lines are found by scanning. */
#define LINE_CACHE 4
typedef struct line_index {
    const rq_source *src;
    size_t *start; /* start[l - 1]: offset of line l */
    size_t n;      /* lines */
} line_index;

typedef struct line_cache {
    line_index ix[LINE_CACHE];
    int next;
} line_cache;

static const line_index *line_index_of(line_cache *lc, const rq_source *src)
{
    for (int i = 0; i < LINE_CACHE; i++)
        if (lc->ix[i].src == src) return lc->ix[i].start ? &lc->ix[i] : NULL;
    line_index *ix = &lc->ix[lc->next];
    lc->next = (lc->next + 1) % LINE_CACHE;
    rq_free(ix->start);
    ix->src = src;
    ix->n = 1;
    for (size_t i = 0; i < src->len; i++) ix->n += src->text[i] == '\n';
    ix->start = rq_malloc(ix->n * sizeof *ix->start);
    if (!ix->start) return NULL;
    size_t l = 0;
    ix->start[l++] = 0;
    for (size_t i = 0; i < src->len; i++)
        if (src->text[i] == '\n') ix->start[l++] = i + 1;
    return ix;
}

static void line_cache_free(line_cache *lc)
{
    for (int i = 0; i < LINE_CACHE; i++) rq_free(lc->ix[i].start);
}

static const char *line_start(line_cache *lc, const rq_source *src, int line, size_t *len)
{
    const char *p = src->text, *end = src->text + src->len;
    const line_index *ix = line_index_of(lc, src);
    if (ix) {
        if (line < 1 || (size_t)line > ix->n) return NULL;
        p = src->text + ix->start[line - 1];
    } else {
        for (int l = 1; l < line && p < end; l++) {
            const char *nl = memchr(p, '\n', (size_t)(end - p));
            if (!nl) return NULL;
            p = nl + 1;
        }
    }
    if (p > end) return NULL;
    const char *nl = memchr(p, '\n', (size_t)(end - p));
    size_t n = nl ? (size_t)(nl - p) : (size_t)(end - p);
    if (n && p[n - 1] == '\r') n--;
    *len = n;
    return p;
}

/* Print the source line and a caret under [col, endcol). Tabs become one
 * space so the caret lines up; columns count UTF-8 code points. */
static void show_line(FILE *out, line_cache *lc, const rq_source *src, rq_span sp, int color)
{
    size_t len;
    const char *p = line_start(lc, src, sp.start.line, &len);
    if (!p) return;
    if (len > 400 || len == 0) return; /* nothing useful to show */
    fprintf(out, "%5d | ", sp.start.line);
    for (size_t i = 0; i < len; i++) {
        unsigned char c = (unsigned char)p[i];
        if (c == '\t') {
            fputc(' ', out);
        } else if (c < 0x20 || c == 0x7f) {
            fputc('?', out);
        } else if (c < 0x80) {
            fputc(c, out);
        } else {
            /* copy a well-formed UTF-8 sequence, '?' for a stray byte */
            size_t n = (c & 0xE0) == 0xC0 ? 2 : (c & 0xF0) == 0xE0 ? 3 : (c & 0xF8) == 0xF0 ? 4 : 0;
            int ok = n > 0 && i + n <= len;
            for (size_t k = 1; ok && k < n; k++) ok = ((unsigned char)p[i + k] & 0xC0) == 0x80;
            if (ok) {
                fwrite(p + i, 1, n, out);
                i += n - 1;
            } else {
                fputc('?', out);
            }
        }
    }
    fputs("\n      | ", out);
    int chars = 0; /* code points on the line */
    for (size_t i = 0; i < len; i++)
        if (((unsigned char)p[i] & 0xC0) != 0x80) chars++;
    int col = sp.start.col < 1 ? 1 : sp.start.col;
    if (col > chars + 1) col = chars + 1;
    for (int i = 1; i < col; i++) fputc(' ', out);
    int width = 1;
    if (sp.end.line == sp.start.line && sp.end.col > col) width = sp.end.col - col;
    if (col + width - 1 > chars && chars >= col) width = chars - col + 1;
    if (width < 1) width = 1;
    if (color) fputs("\033[1;32m", out);
    fputc('^', out);
    for (int i = 1; i < width; i++) fputc('~', out);
    if (color) fputs("\033[0m", out);
    fputc('\n', out);
}

static void print_pos(FILE *out, rq_span sp)
{
    if (sp.start.file && sp.start.line > 0)
        fprintf(out, "%s:%d:%d: ", sp.start.file, sp.start.line, sp.start.col);
    else if (sp.start.file)
        fprintf(out, "%s: ", sp.start.file);
    else
        fputs("rideq: ", out);
}

/* One diagnostic: position, message, source line and caret, notes. */
static void print_one(const rq_session *s, const rq_diag *d, FILE *out, line_cache *lc, int color)
{
    const char *bold = color ? "\033[1m" : "", *reset = color ? "\033[0m" : "";
    const char *sev = d->severity == RQ_SEV_ERROR ? "error" : "warning";
    const char *sevc = !color ? "" : d->severity == RQ_SEV_ERROR ? "\033[1;31m" : "\033[1;35m";
    fputs(bold, out);
    print_pos(out, d->span);
    fprintf(out, "%s%s:%s%s %s%s\n", sevc, sev, reset, bold, d->msg, reset);
    const rq_source *src = rq_source_find(s, d->span.start.file);
    if (src && d->span.start.line > 0) show_line(out, lc, src, d->span, color);
    if (d->ctx_msg) {
        print_pos(out, d->ctx);
        fprintf(out, "note: %s\n", d->ctx_msg);
    }
    for (int k = 0; k < d->nnotes; k++) fprintf(out, "note: %s\n", d->notes[k]);
}

/* The session's line cache, made on first use; a rendering without memory
 * for it uses the caller's empty one (and scans lines instead).  The cache
 * is not part of the session's observable state: rendering through a const
 * session may fill it. */
static line_cache *cache_of(const rq_session *cs, line_cache *fallback)
{
    rq_session *s = (rq_session *)cs;
    if (!s->lines) s->lines = rq_calloc(1, sizeof *s->lines);
    if (s->lines) return s->lines;
    memset(fallback, 0, sizeof *fallback);
    return fallback;
}

void rq_diag_cache_free(rq_session *s)
{
    if (!s->lines) return;
    line_cache_free(s->lines);
    rq_free(s->lines);
    s->lines = NULL;
}

size_t rq_session_diagnostic_render(const rq_session *s, size_t i, char *buf, size_t size, int color)
{
    if (size) buf[0] = '\0';
    if (i >= (size_t)s->ndiags) return 0;
    line_cache local, *lc = cache_of(s, &local);
    char *text = NULL;
    size_t len = 0;
    FILE *mem = open_memstream(&text, &len);
    if (mem) print_one(s, s->diags[i], mem, lc, color);
    if (lc == &local) line_cache_free(&local);
    if (!mem || fclose(mem) != 0 || !text) {
        free(text);
        return 0;
    }
    if (size) {
        size_t n = len < size - 1 ? len : size - 1;
        memcpy(buf, text, n);
        buf[n] = '\0';
    }
    free(text);
    return len;
}

void rq_session_print_diagnostics(const rq_session *s, FILE *out, int color)
{
    line_cache local, *lc = cache_of(s, &local);
    for (int i = 0; i < s->ndiags; i++) {
        /* each diagnostic is rendered in memory and written at once: stderr
         * is unbuffered, and character-by-character writes of thousands of
         * warnings cost a system call per byte */
        char *buf = NULL;
        size_t len = 0;
        FILE *mem = open_memstream(&buf, &len);
        print_one(s, s->diags[i], mem ? mem : out, lc, color);
        if (mem) {
            if (fclose(mem) == 0 && buf) fwrite(buf, 1, len, out);
            else print_one(s, s->diags[i], out, lc, color);
            free(buf);
        }
    }
    if (lc == &local) line_cache_free(&local);
    if (s->dropped)
        fprintf(out, "rideq: note: %d more error%s not shown (max-errors %d)\n", s->dropped,
                s->dropped == 1 ? "" : "s", s->max_errors);
    if (s->oom) fprintf(out, "rideq: error: out of memory\n");
}

/* ---- diagnostics as data ------------------------------------------------ */

size_t rq_session_diagnostic_count(const rq_session *s) { return (size_t)s->ndiags; }

int rq_session_diagnostics_dropped(const rq_session *s) { return s->dropped; }

int rq_session_diagnostic(const rq_session *s, size_t i, rq_diagnostic *d)
{
    if (i >= (size_t)s->ndiags) return -1;
    const rq_diag *g = s->diags[i];
    d->severity = g->severity;
    d->file = g->span.start.file;
    d->line = g->span.start.line > 0 ? g->span.start.line : 0;
    d->column = d->line && g->span.start.col > 0 ? g->span.start.col : 0;
    d->end_line = d->line && g->span.end.line > 0 ? g->span.end.line : 0;
    d->end_column = d->end_line && g->span.end.col > 0 ? g->span.end.col : 0;
    d->code = g->code ? g->code : "";
    d->message = g->msg;
    d->setting = g->setting;
    d->nnotes = (size_t)g->nnotes + (g->ctx_msg ? 1 : 0);
    return 0;
}

int rq_session_diagnostic_note(const rq_session *s, size_t i, size_t k, rq_diagnostic_note *n)
{
    if (i >= (size_t)s->ndiags) return -1;
    const rq_diag *g = s->diags[i];
    if (g->ctx_msg) {
        if (k == 0) {
            n->message = g->ctx_msg;
            n->file = g->ctx.start.file;
            n->line = g->ctx.start.line > 0 ? g->ctx.start.line : 0;
            n->column = n->line && g->ctx.start.col > 0 ? g->ctx.start.col : 0;
            return 0;
        }
        k--;
    }
    if (k >= (size_t)g->nnotes) return -1;
    n->message = g->notes[k];
    n->file = NULL;
    n->line = n->column = 0;
    return 0;
}

void rq_session_clear_diagnostics(rq_session *s)
{
    s->ndiags = 0;
    s->dropped = 0;
    s->cleared_nerrors = s->nerrors;
    s->status = RQ_OK;
    rq_free(s->failmsg);
    s->failmsg = NULL;
}
