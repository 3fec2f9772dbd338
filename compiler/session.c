/*
 * session.c — the compilation context: arena, limits, source texts, the
 * session's status and last message (rq_session_status/errmsg, the one
 * error mechanism of a session: see rideq.h), and the public rq_check_file
 * entry point that runs load -> validate -> resolve -> kind checks for one
 * file.
 */
#include <stdarg.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "front.h"
#include "matread.h"

const rq_span rq_nospan = {{NULL, 0, 0}, {NULL, 0, 0}};

rq_session *rq_session_new(void)
{
    rq_session *s = rq_calloc(1, sizeof *s);
    if (!s) return NULL;
    s->arena = rq_arena_new();
    if (!s->arena) {
        rq_free(s);
        return NULL;
    }
    s->max_errors = RQ_DEFAULT_MAX_ERRORS;
    s->limit[RQ_LIMIT_FILE_BYTES] = RQ_DEFAULT_MAX_FILE_BYTES;
    s->limit[RQ_LIMIT_DEPTH] = RQ_DEFAULT_MAX_DEPTH;
    s->limit[RQ_LIMIT_NODES] = RQ_DEFAULT_MAX_NODES;
    s->limit[RQ_LIMIT_ALIAS_NODES] = RQ_DEFAULT_MAX_ALIAS_NODES;
    s->limit[RQ_LIMIT_EXPR_DEPTH] = RQ_DEFAULT_MAX_EXPR_DEPTH;
    s->limit[RQ_LIMIT_STRING] = RQ_DEFAULT_MAX_STRING;
    s->limit[RQ_LIMIT_ELEMENTS] = RQ_DEFAULT_MAX_ELEMENTS;
    s->limit[RQ_LIMIT_DOFS] = RQ_DEFAULT_MAX_DOFS;
    s->limit[RQ_LIMIT_STATES] = RQ_DEFAULT_MAX_STATES;
    s->limit[RQ_LIMIT_MATRIX_ENTRIES] = (long long)RQ_MATRIX_MAX_ENTRIES;
    s->limit[RQ_LIMIT_CSV_ROWS] = RQ_DEFAULT_MAX_CSV_ROWS;
    s->limit[RQ_LIMIT_CSV_COLS] = RQ_DEFAULT_MAX_CSV_COLS;
    return s;
}

void rq_session_free(rq_session *s)
{
    if (!s) return;
    rq_diag_cache_free(s);
    rq_free(s->failmsg);
    rq_free(s->diags);
    rq_arena_free(s->arena);
    rq_free(s);
}

/* The names users see, in messages ("the limit 'dofs'") and settings. */
static const char *const limit_names[RQ_LIMIT_COUNT] = {
    [RQ_LIMIT_FILE_BYTES] = "file-bytes",   [RQ_LIMIT_DEPTH] = "depth",
    [RQ_LIMIT_NODES] = "nodes",             [RQ_LIMIT_ALIAS_NODES] = "alias-nodes",
    [RQ_LIMIT_EXPR_DEPTH] = "expr-depth",   [RQ_LIMIT_STRING] = "string-bytes",
    [RQ_LIMIT_ELEMENTS] = "elements",       [RQ_LIMIT_DOFS] = "dofs",
    [RQ_LIMIT_STATES] = "states",           [RQ_LIMIT_MATRIX_ENTRIES] = "matrix-entries",
    [RQ_LIMIT_CSV_ROWS] = "csv-rows",       [RQ_LIMIT_CSV_COLS] = "csv-cols",
};

const char *rq_limit_name(rq_limit which)
{
    return (int)which >= 0 && which < RQ_LIMIT_COUNT ? limit_names[which] : NULL;
}

rq_status rq_session_set_limit(rq_session *s, rq_limit which, long long value)
{
    if ((int)which < 0 || which >= RQ_LIMIT_COUNT)
        return rq_session_fail(s, RQ_ERR_INPUT, "unknown limit");
    if (value <= 0) {
        char msg[96];
        snprintf(msg, sizeof msg, "the limit '%s' must be positive, got %lld", limit_names[which], value);
        return rq_session_fail(s, RQ_ERR_INPUT, msg);
    }
    s->limit[which] = value;
    return RQ_OK;
}

long long rq_session_limit(const rq_session *s, rq_limit which)
{
    if ((int)which < 0 || which >= RQ_LIMIT_COUNT) return 0;
    return s->limit[which];
}

void rq_session_set_max_errors(rq_session *s, int n) { s->max_errors = n > 0 ? n : 1; }
int rq_session_error_count(const rq_session *s) { return s->nerrors + (s->oom ? 1 : 0); }
int rq_session_warning_count(const rq_session *s) { return s->nwarnings; }

/* ---- status and last message ------------------------------------------- */

rq_status rq_session_fail(rq_session *s, rq_status st, const char *msg)
{
    if (st == RQ_OK) return st;
    rq_free(s->failmsg);
    s->failmsg = NULL;
    if (msg && *msg) {
        size_t n = strlen(msg);
        s->failmsg = rq_malloc(n + 1);
        if (s->failmsg) memcpy(s->failmsg, msg, n + 1);
        else s->oom = 1;
    }
    s->status = st;
    s->fail_nerrors = s->nerrors;
    return st;
}

/* Errors reported since the last failure recorded (or the last clear):
 * they are the newer news. */
static int newer_errors(const rq_session *s)
{
    int mark = s->status != RQ_OK ? s->fail_nerrors : s->cleared_nerrors;
    return s->nerrors > mark;
}

rq_status rq_session_status(const rq_session *s)
{
    if (s->oom) return RQ_ERR_NOMEM;
    if (s->status != RQ_OK && !newer_errors(s)) return s->status;
    if (s->nerrors > s->cleared_nerrors) return RQ_ERR_INPUT;
    return RQ_OK;
}

const char *rq_session_errmsg(const rq_session *s)
{
    rq_status st = rq_session_status(s);
    if (st == RQ_ERR_NOMEM || st == RQ_OK) return rq_status_string(st);
    if (st == s->status && s->failmsg && !newer_errors(s)) return s->failmsg;
    for (int i = 0; i < s->ndiags; i++)
        if (s->diags[i]->severity == RQ_SEV_ERROR) return s->diags[i]->msg;
    return rq_status_string(st);
}

void *rq_salloc(rq_session *s, size_t n)
{
    void *p = rq_arena_alloc(s->arena, n);
    if (!p) s->oom = 1;
    return p;
}

char *rq_sstrndup(rq_session *s, const char *str, size_t n)
{
    char *p = rq_salloc(s, n + 1);
    if (!p) return NULL;
    memcpy(p, str, n);
    p[n] = '\0';
    return p;
}

char *rq_sstrdup(rq_session *s, const char *str)
{
    return str ? rq_sstrndup(s, str, strlen(str)) : NULL;
}

char *rq_sprintf(rq_session *s, const char *fmt, ...)
{
    va_list ap;
    va_start(ap, fmt);
    int n = vsnprintf(NULL, 0, fmt, ap);
    va_end(ap);
    if (n < 0) return NULL;
    char *p = rq_salloc(s, (size_t)n + 1);
    if (!p) return NULL;
    va_start(ap, fmt);
    vsnprintf(p, (size_t)n + 1, fmt, ap);
    va_end(ap);
    return p;
}

void rq_source_add(rq_session *s, const char *path, const char *text, size_t len)
{
    rq_source *src = rq_salloc(s, sizeof *src);
    if (!src) return;
    src->path = path;
    src->text = text;
    src->len = len;
    src->next = s->sources;
    s->sources = src;
}

void rq_data_file_add(rq_session *s, const char *path)
{
    for (const rq_source *d = s->data; d; d = d->next)
        if (!strcmp(d->path, path)) return;
    rq_source *d = rq_salloc(s, sizeof *d);
    const char *p = rq_sstrdup(s, path);
    if (!d || !p) return; /* the session is out of memory and says so */
    d->path = p;
    d->text = NULL;
    d->len = 0;
    d->next = s->data;
    s->data = d;
}

/* The files read: the YAML sources, then the data files (both lists are
 * short, so walking them per index is cheaper than keeping an array). */
size_t rq_session_file_count(const rq_session *s)
{
    size_t n = 0;
    for (const rq_source *src = s ? s->sources : NULL; src; src = src->next) n++;
    for (const rq_source *d = s ? s->data : NULL; d; d = d->next) n++;
    return n;
}

const char *rq_session_file(const rq_session *s, size_t i)
{
    for (const rq_source *src = s ? s->sources : NULL; src; src = src->next)
        if (i-- == 0) return src->path;
    for (const rq_source *d = s ? s->data : NULL; d; d = d->next)
        if (i-- == 0) return d->path;
    return NULL;
}

const rq_source *rq_source_find(const rq_session *s, const char *path)
{
    if (!path) return NULL;
    for (const rq_source *src = s->sources; src; src = src->next)
        if (src->path == path || strcmp(src->path, path) == 0) return src;
    return NULL;
}

rq_status rq_check_file(rq_session *s, const char *path)
{
    rq_doc *doc = rq_doc_load(s, path, NULL, NULL, NULL, rq_nospan);
    if (doc && rq_session_error_count(s) == 0) rq_scope_eval_all(s, doc->scope);
    if (doc && rq_session_error_count(s) == 0) {
        if (strcmp(doc->kind, "network") == 0) rq_kind_check_network(s, doc);
        else rq_kind_check_study(s, doc);
        if (rq_session_error_count(s) == 0) rq_scope_warn_unused(s, doc->scope);
    }
    if (s->oom) return rq_session_fail(s, RQ_ERR_NOMEM, NULL);
    return rq_session_fail(s, rq_session_error_count(s) ? RQ_ERR_INPUT : RQ_OK, NULL);
}
