/*
 * resolve.c — documents, parameters and expressions.
 *
 * A document is loaded (load.c), its header checked, validated against its
 * kind's schema (validate.c), and its `params:` turned into a scope.  Any
 * numeric field may be an expression string over the scope's params and the
 * constants pi and g (standard gravity, 9.80665 m/s^2, by definition of the
 * CGPM 1901):
 *
 *   expr    := term (('+' | '-') term)*
 *   term    := unary (('*' | '/') unary)*
 *   unary   := ('-' | '+') unary | power
 *   power   := primary ('^' unary)?             right-associative; -2^2 = -4
 *   primary := NUMBER | NAME | NAME '(' expr (',' expr)* ')' | '(' expr ')'
 *
 * Functions: sqrt exp log sin cos tan abs min max (min/max take two or
 * more arguments).  Params are evaluated lazily and once; a param that
 * refers to itself through others is a cycle error naming the chain.
 * Errors point at the offending character inside the expression.
 *
 * `use: other.yaml` at the top of a document makes it other.yaml with this
 * document's params overriding other.yaml's; include cycles are errors.
 */
#include <pthread.h>
#include <errno.h>
#include <limits.h>
#include <math.h>
#include <stdint.h>
#include <stdlib.h>
#include <string.h>
#include <unistd.h>

#include "front.h"
#include "schema_table.h"

#define RQ_G 9.80665
#define RQ_PI 3.14159265358979323846

typedef enum { P_TODO, P_BUSY, P_DONE, P_FAILED } pstate;

typedef struct param {
    const char *name;
    rq_span span;          /* the key in params: */
    const rq_node *expr;   /* value node (number or expression string) */
    rq_scope *expr_scope;  /* scope the expression is evaluated in */
    pstate state;
    double value;
    int used;
} param;

struct rq_scope {
    param *p;
    size_t n;
    const char *owner;     /* file, for messages */
    int warned;
    size_t *slot;          /* many params: hash of the names, index + 1 (0 empty) */
    size_t mask;
};

static const char *const constants[] = {"pi", "g"};
static const char *const functions[] = {"sqrt", "exp", "log", "sin", "cos", "tan", "abs", "min", "max"};
#define NCONST (sizeof constants / sizeof constants[0])
#define NFUNC (sizeof functions / sizeof functions[0])

/* ---- expression evaluation ---------------------------------------------- */

/* The params being evaluated, innermost first, to name a cycle's chain. */
typedef struct chain {
    const char *name;
    const struct chain *up;
} chain;

typedef struct ectx {
    rq_session *s;
    rq_scope *scope;
    const char *text;
    const char *p;
    const rq_node *node;   /* where the text came from (for positions) */
    rq_span span;          /* fallback span when node is NULL */
    int depth;
    int failed;
    const chain *chain;
} ectx;

static int param_value(rq_session *s, param *pr, double *out, int depth, const chain *up);

/* Span of the character at offset off in the expression text. */
static rq_span at(ectx *e, const char *where, size_t width)
{
    rq_span sp = e->node ? e->node->span : e->span;
    if (!e->node || e->node->quoted == 3) return sp;
    /* single-line scalars: the text starts after an opening quote */
    if (e->node->span.start.line != e->node->span.end.line) return sp;
    size_t off = 0;
    for (const char *q = e->text; q < where; q++)
        if (((unsigned char)*q & 0xC0) != 0x80) off++;
    sp.start.col += (int)off + (e->node->quoted ? 1 : 0);
    sp.end = sp.start;
    sp.end.col += (int)(width ? width : 1);
    return sp;
}

static rq_diag *eerr(ectx *e, const char *where, size_t width, const char *code, const char *fmt, ...)
    __attribute__((format(printf, 5, 6)));
static rq_diag *eerr(ectx *e, const char *where, size_t width, const char *code, const char *fmt, ...)
{
    if (e->failed) return NULL;
    e->failed = 1;
    va_list ap;
    va_start(ap, fmt);
    rq_diag *d = rq_verror(e->s, RQ_SEV_ERROR, at(e, where, width), code, fmt, ap);
    va_end(ap);
    return d;
}

static void skip(ectx *e)
{
    while (*e->p == ' ' || *e->p == '\t' || *e->p == '\n') e->p++;
}

static int is_ident0(char c) { return (c >= 'a' && c <= 'z') || (c >= 'A' && c <= 'Z') || c == '_'; }
static int is_ident(char c) { return is_ident0(c) || (c >= '0' && c <= '9'); }

static double expr(ectx *e);

/* FNV-1a over n bytes: scopes with many params look names up by hash, so
 * that a file of many params and many references resolves in linear time. */
static size_t name_hash(const char *name, size_t n)
{
    uint64_t h = 14695981039346656037u;
    for (size_t i = 0; i < n; i++) h = (h ^ (unsigned char)name[i]) * 1099511628211u;
    return (size_t)h;
}

/* The table slot of name (n bytes), or the empty slot where it belongs. */
static size_t param_slot(const rq_scope *sc, const char *name, size_t n)
{
    size_t h = name_hash(name, n) & sc->mask;
    for (; sc->slot[h]; h = (h + 1) & sc->mask) {
        const char *pn = sc->p[sc->slot[h] - 1].name;
        if (strlen(pn) == n && memcmp(pn, name, n) == 0) break;
    }
    return h;
}

static param *find_param(rq_scope *sc, const char *name, size_t n)
{
    if (!sc) return NULL;
    if (sc->slot) {
        size_t h = param_slot(sc, name, n);
        return sc->slot[h] ? &sc->p[sc->slot[h] - 1] : NULL;
    }
    for (size_t i = 0; i < sc->n; i++)
        if (strlen(sc->p[i].name) == n && memcmp(sc->p[i].name, name, n) == 0) return &sc->p[i];
    return NULL;
}

static void suggest_name(ectx *e, rq_diag *d, const char *word)
{
    const char *cands[256];
    size_t nc = 0;
    for (size_t i = 0; i < NCONST; i++) cands[nc++] = constants[i];
    for (size_t i = 0; e->scope && i < e->scope->n && nc < 256; i++) cands[nc++] = e->scope->p[i].name;
    rq_diag_suggest(e->s, d, word, cands, nc);
}

static double call(ectx *e, const char *name, size_t n, const char *where)
{
    size_t f = NFUNC;
    for (size_t i = 0; i < NFUNC; i++)
        if (strlen(functions[i]) == n && memcmp(functions[i], name, n) == 0) f = i;
    char word[64];
    snprintf(word, sizeof word, "%.*s", (int)(n < 60 ? n : 60), name);
    if (f == NFUNC) {
        rq_diag *d = eerr(e, where, n, "unknown-function", "unknown function '%s'", word);
        rq_diag_suggest(e->s, d, word, functions, NFUNC);
        return 0;
    }
    e->p++; /* '(' */
    double args[16];
    int na = 0;
    skip(e);
    if (*e->p == ')') {
        eerr(e, e->p, 1, "expr-syntax", "function '%s' needs an argument", word);
        return 0;
    }
    for (;;) {
        double v = expr(e);
        if (e->failed) return 0;
        if (na < 16) args[na] = v;
        na++;
        skip(e);
        if (*e->p == ',') {
            e->p++;
            continue;
        }
        if (*e->p == ')') {
            e->p++;
            break;
        }
        eerr(e, e->p, 1, "expr-syntax", "expected ',' or ')' in the arguments of '%s'", word);
        return 0;
    }
    int variadic = !strcmp(word, "min") || !strcmp(word, "max");
    if ((variadic && na < 2) || (!variadic && na != 1) || na > 16) {
        eerr(e, where, n, "expr-arity", variadic ? "function '%s' takes 2 to 16 arguments, got %d"
                                                  : "function '%s' takes 1 argument, got %d", word, na);
        return 0;
    }
    double x = args[0], r = 0;
    switch (f) {
    case 0:
        if (x < 0) {
            eerr(e, where, n, "expr-domain", "sqrt of a negative number (%.17g)", x);
            return 0;
        }
        r = sqrt(x);
        break;
    case 1: r = exp(x); break;
    case 2:
        if (x <= 0) {
            eerr(e, where, n, "expr-domain", "log of a number that is not positive (%.17g)", x);
            return 0;
        }
        r = log(x);
        break;
    case 3: r = sin(x); break;
    case 4: r = cos(x); break;
    case 5: r = tan(x); break;
    case 6: r = fabs(x); break;
    case 7:
        r = x;
        for (int i = 1; i < na; i++) r = args[i] < r ? args[i] : r;
        break;
    case 8:
        r = x;
        for (int i = 1; i < na; i++) r = args[i] > r ? args[i] : r;
        break;
    default: break;
    }
    if (!isfinite(r)) eerr(e, where, n, "expr-overflow", "'%s' gives a non-finite result", word);
    return r;
}

static double primary(ectx *e)
{
    skip(e);
    const char *start = e->p;
    char c = *e->p;
    if (c == '(') {
        e->p++;
        double v = expr(e);
        if (e->failed) return 0;
        skip(e);
        if (*e->p != ')') {
            eerr(e, e->p, 1, "expr-syntax", *e->p ? "expected ')'" : "missing ')' at the end of the expression");
            return 0;
        }
        e->p++;
        return v;
    }
    if ((c >= '0' && c <= '9') || (c == '.' && e->p[1] >= '0' && e->p[1] <= '9')) {
        char *end;
        errno = 0;
        double v = strtod(e->p, &end);
        /* strtod accepts hex and "inf"; only plain decimals are numbers here */
        /* digits, at most one decimal point, digits: a second point makes
         * the whole token an error rather than two numbers read as one */
        const char *q = e->p;
        while (*q >= '0' && *q <= '9') q++;
        if (*q == '.') q++;
        while (*q >= '0' && *q <= '9') q++;
        if (*q == '.') {
            const char *t = q;
            while (is_ident(*t) || *t == '.') t++;
            eerr(e, start, (size_t)(t - start), "expr-number", "malformed number '%.*s': more than one decimal point",
                 (int)(t - start > 60 ? 60 : t - start), start);
            return 0;
        }
        if (*q == 'e' || *q == 'E') {
            const char *r = q + 1;
            if (*r == '+' || *r == '-') r++;
            if (*r >= '0' && *r <= '9') {
                q = r;
                while (*q >= '0' && *q <= '9') q++;
            }
        }
        if (end != q) end = (char *)q, v = strtod(e->p, NULL);
        if (errno == ERANGE && fabs(v) > 1) {
            eerr(e, start, (size_t)(end - start), "expr-overflow", "number %.*s is out of range",
                 (int)(end - start), start);
            return 0;
        }
        e->p = end;
        if (is_ident0(*e->p)) {
            eerr(e, e->p, 1, "expr-syntax", "unexpected '%c' after a number", *e->p);
            return 0;
        }
        return v;
    }
    if (is_ident0(c)) {
        while (is_ident(*e->p)) e->p++;
        size_t n = (size_t)(e->p - start);
        const char *after = e->p;
        skip(e);
        if (*e->p == '(') return call(e, start, n, start);
        e->p = after;
        char word[64];
        snprintf(word, sizeof word, "%.*s", (int)(n < 60 ? n : 60), start);
        param *pr = find_param(e->scope, start, n);
        if (pr) {
            double v;
            pr->used = 1;
            if (param_value(e->s, pr, &v, e->depth, e->chain) != 0) {
                e->failed = 1; /* reported at the param */
                return 0;
            }
            return v;
        }
        if (!strcmp(word, "pi")) return RQ_PI;
        if (!strcmp(word, "g")) return RQ_G;
        for (size_t i = 0; i < NFUNC; i++)
            if (!strcmp(word, functions[i])) {
                eerr(e, start, n, "expr-syntax", "function '%s' needs arguments in parentheses", word);
                return 0;
            }
        rq_diag *d = eerr(e, start, n, "unknown-name", "unknown name '%s' in expression", word);
        suggest_name(e, d, word);
        return 0;
    }
    if (c == '\0') eerr(e, e->p, 1, "expr-syntax", "expression ends where a value is expected");
    else if (c == ')') eerr(e, e->p, 1, "expr-syntax", "expected a value before ')'");
    else if ((unsigned char)c >= 0x80 || c < 0x20)
        eerr(e, e->p, 1, "expr-syntax", "unexpected character in expression");
    else eerr(e, e->p, 1, "expr-syntax", "unexpected '%c' in expression", c);
    return 0;
}

static int deeper(ectx *e)
{
    if (++e->depth > e->s->limit[RQ_LIMIT_EXPR_DEPTH]) {
        eerr(e, e->p, 1, "expr-depth", "expression nested deeper than %lld levels",
             e->s->limit[RQ_LIMIT_EXPR_DEPTH]);
        return 0;
    }
    return 1;
}

static double unary(ectx *e);

static double power(ectx *e)
{
    double base = primary(e);
    if (e->failed) return 0;
    skip(e);
    if (*e->p != '^') return base;
    const char *op = e->p++;
    if (!deeper(e)) return 0;
    double ex = unary(e);
    e->depth--;
    if (e->failed) return 0;
    double r = pow(base, ex);
    if (!isfinite(r)) {
        if (base == 0 && ex < 0) eerr(e, op, 1, "expr-divzero", "zero raised to a negative power");
        else eerr(e, op, 1, "expr-overflow", "'^' gives a non-finite result (%.17g ^ %.17g)", base, ex);
    }
    return r;
}

static double unary(ectx *e)
{
    skip(e);
    if (*e->p == '-' || *e->p == '+') {
        int neg = *e->p == '-';
        e->p++;
        if (!deeper(e)) return 0;
        double v = unary(e);
        e->depth--;
        return neg ? -v : v;
    }
    return power(e);
}

static double term(ectx *e)
{
    double v = unary(e);
    for (;;) {
        if (e->failed) return 0;
        skip(e);
        char c = *e->p;
        if (c != '*' && c != '/') return v;
        const char *op = e->p++;
        double r = unary(e);
        if (e->failed) return 0;
        if (c == '/' && r == 0) {
            eerr(e, op, 1, "expr-divzero", "division by zero");
            return 0;
        }
        v = c == '*' ? v * r : v / r;
        if (!isfinite(v)) {
            eerr(e, op, 1, "expr-overflow", "'%c' overflows to a non-finite result", c);
            return 0;
        }
    }
}

static double expr(ectx *e)
{
    if (!deeper(e)) return 0;
    double v = term(e);
    for (;;) {
        if (e->failed) break;
        skip(e);
        char c = *e->p;
        if (c != '+' && c != '-') break;
        const char *op = e->p++;
        double r = term(e);
        if (e->failed) break;
        v = c == '+' ? v + r : v - r;
        if (!isfinite(v)) {
            eerr(e, op, 1, "expr-overflow", "'%c' overflows to a non-finite result", c);
            break;
        }
    }
    e->depth--;
    return v;
}

static int eval_text(rq_session *s, rq_scope *sc, const char *text, const rq_node *node, rq_span span,
                     int depth, const chain *ch, double *out)
{
    ectx e = {s, sc, text, text, node, span, depth, 0, ch};
    skip(&e);
    if (*e.p == '\0') {
        rq_error(s, node ? node->span : span, "expr-empty", "expected a number or expression, got an empty string");
        return -1;
    }
    double v = expr(&e);
    if (!e.failed) {
        skip(&e);
        if (*e.p != '\0') {
            if (*e.p == ')') eerr(&e, e.p, 1, "expr-syntax", "unmatched ')'");
            else eerr(&e, e.p, 1, "expr-syntax", "unexpected '%c' after a complete expression", *e.p);
        }
    }
    if (e.failed) return -1;
    *out = v;
    return 0;
}

static int eval_node(rq_session *s, rq_scope *sc, const rq_node *n, int depth, const chain *ch, double *out)
{
    if (!n) return -1;
    if (n->type == RQ_INT || n->type == RQ_FLOAT) {
        if (!n->finite) {
            if (n->text[0] == '.' || n->text[1] == '.')
                rq_error(s, n->span, "non-finite", "expected a finite number, got %s", n->text);
            else
                rq_error(s, n->span, "out-of-range", "number %s is out of the range of a double", n->text);
            return -1;
        }
        *out = n->num;
        return 0;
    }
    if (n->type == RQ_STR) return eval_text(s, sc, n->text, n, n->span, depth, ch, out);
    rq_error(s, n->span, "type", "expected a number or expression, got %s", rq_type_phrase(n));
    return -1;
}

static int param_value(rq_session *s, param *pr, double *out, int depth, const chain *up)
{
    if (pr->state == P_DONE) {
        *out = pr->value;
        return 0;
    }
    if (pr->state == P_FAILED) return -1;
    if (pr->state == P_BUSY) {
        /* name the loop: pr -> ... -> pr, outermost first */
        char buf[512];
        const char *names[64];
        int n = 0;
        for (const chain *c = up; c && n < 64; c = c->up) {
            names[n++] = c->name;
            if (!strcmp(c->name, pr->name)) break;
        }
        size_t off = (size_t)snprintf(buf, sizeof buf, "%s", pr->name);
        for (int i = n - 2; i >= 0 && off < sizeof buf - 70; i--)
            off += (size_t)snprintf(buf + off, sizeof buf - off, " -> %s", names[i]);
        if (off < sizeof buf - 70) snprintf(buf + off, sizeof buf - off, " -> %s", pr->name);
        rq_error(s, pr->span, "param-cycle", "parameter '%s' depends on itself: %s", pr->name, buf);
        pr->state = P_FAILED;
        return -1;
    }
    pr->state = P_BUSY;
    chain me = {pr->name, up};
    double v;
    int rc = eval_node(s, pr->expr_scope, pr->expr, depth + 1, &me, &v);
    if (pr->state == P_FAILED) return -1; /* cycle found below */
    if (rc != 0) {
        pr->state = P_FAILED;
        return -1;
    }
    pr->value = v;
    pr->state = P_DONE;
    *out = v;
    return 0;
}

int rq_eval(rq_session *s, rq_scope *scope, const rq_node *n, double *out)
{
    return eval_node(s, scope, n, 0, NULL, out);
}

int rq_eval_text(rq_session *s, rq_scope *scope, const char *text, rq_span span, double *out)
{
    return eval_text(s, scope, text, NULL, span, 0, NULL, out);
}

int rq_scope_get(rq_session *s, rq_scope *scope, const char *name, double *out)
{
    param *pr = find_param(scope, name, strlen(name));
    if (!pr) return -1;
    pr->used = 1;
    return param_value(s, pr, out, 0, NULL);
}

int rq_scope_eval_all(rq_session *s, rq_scope *scope)
{
    int bad = 0;
    for (size_t i = 0; scope && i < scope->n; i++) {
        double v;
        if (param_value(s, &scope->p[i], &v, 0, NULL) != 0) bad++;
    }
    return bad;
}

void rq_scope_warn_unused(rq_session *s, rq_scope *scope)
{
    if (!scope || scope->warned) return;
    scope->warned = 1;
    for (size_t i = 0; i < scope->n; i++)
        if (!scope->p[i].used)
            rq_warning(s, scope->p[i].span, "unused-param", "parameter '%s' is never used", scope->p[i].name);
}

/* ---- scopes --------------------------------------------------------------- */

static int valid_param_name(rq_session *s, const rq_node *key)
{
    const char *t = key->text;
    int ok = is_ident0(t[0]);
    for (const char *q = t; ok && *q; q++) ok = is_ident(*q);
    if (!ok) {
        rq_error(s, key->span, "param-name",
                 "parameter name '%s' is not an identifier (letters, digits, '_', not starting with a digit)", t);
        return 0;
    }
    for (size_t i = 0; i < NCONST; i++)
        if (!strcmp(t, constants[i])) {
            rq_error(s, key->span, "param-name", "parameter name '%s' would hide the built-in constant", t);
            return 0;
        }
    for (size_t i = 0; i < NFUNC; i++)
        if (!strcmp(t, functions[i])) {
            rq_error(s, key->span, "param-name", "parameter name '%s' would hide the built-in function", t);
            return 0;
        }
    return 1;
}

static rq_scope *scope_new(rq_session *s, const rq_node *params, const char *owner)
{
    rq_scope *sc = rq_salloc(s, sizeof *sc);
    if (!sc) return NULL;
    sc->owner = owner;
    size_t n = params && params->type == RQ_MAP ? params->n : 0;
    sc->p = rq_salloc(s, (n ? n : 1) * sizeof *sc->p);
    if (!sc->p) return NULL;
    if (n > 8) {
        size_t cap = 16;
        while (cap < 2 * n) cap *= 2;
        sc->slot = rq_salloc(s, cap * sizeof *sc->slot);
        if (!sc->slot) return NULL;
        sc->mask = cap - 1;
    }
    for (size_t i = 0; i < n; i++) {
        const rq_pair *pp = &params->pairs[i];
        if (!valid_param_name(s, pp->key)) continue;
        param *pr = &sc->p[sc->n++];
        pr->name = pp->key->text;
        pr->span = pp->key->span;
        pr->expr = pp->val;
        pr->expr_scope = sc;
        if (sc->slot) sc->slot[param_slot(sc, pr->name, strlen(pr->name))] = sc->n;
    }
    return sc;
}

rq_scope *rq_scope_from_map(rq_session *s, const rq_node *params, const char *owner)
{
    return scope_new(s, params, owner);
}

/* ---- paths and documents -------------------------------------------------- */

const char *rq_path_join(rq_session *s, const char *base, const char *rel)
{
    if (!base || rel[0] == '/') return rq_sstrdup(s, rel);
    const char *slash = strrchr(base, '/');
    if (!slash) return rq_sstrdup(s, rel);
    return rq_sprintf(s, "%.*s/%s", (int)(slash - base), base, rel);
}

/* The document kinds are the schema files' stems (not "common"), found once
 * per process: pthread_once, so that sessions in several threads can load
 * their first documents at the same time. */
static const char *known_kinds[16];
static size_t nknown;
static pthread_once_t kinds_once = PTHREAD_ONCE_INIT;

static void find_kinds(void)
{
    static char names[16][32];
    for (const rq_schema_file *f = rq_schema_files; f->name && nknown < 16; f++) {
        const char *dot = strstr(f->name, ".schema.json");
        if (!dot || strchr(f->name, '.') != dot || !strncmp(f->name, "common", 6)) continue;
        size_t n = (size_t)(dot - f->name);
        if (n >= 32) continue;
        memcpy(names[nknown], f->name, n);
        names[nknown][n] = '\0';
        known_kinds[nknown] = names[nknown];
        nknown++;
    }
}

static void collect_kinds(void) { pthread_once(&kinds_once, find_kinds); }

static const char *base_name(rq_session *s, const char *path)
{
    const char *b = strrchr(path, '/');
    b = b ? b + 1 : path;
    const char *dot = strrchr(b, '.');
    return dot ? rq_sstrndup(s, b, (size_t)(dot - b)) : rq_sstrdup(s, b);
}

/* Header: `rideq: 1` and a known `kind:`.  Returns the kind or NULL. */
static const char *check_header(rq_session *s, const rq_node *root, const char *path)
{
    rq_span top = {{path, 1, 1}, {path, 1, 2}};
    if (root->type != RQ_MAP) {
        rq_error(s, root->span, "not-a-document", "expected a mapping with 'rideq: 1' and 'kind:', got %s",
                 rq_type_phrase(root));
        return NULL;
    }
    const rq_node *ver = rq_map_get(root, "rideq");
    if (!ver) {
        rq_diag *d = rq_error(s, top, "no-header", "missing format header 'rideq: 1'");
        rq_diag_note(s, d, "every rideq file starts with 'rideq: 1' and 'kind: ...'");
        return NULL;
    }
    if (ver->type == RQ_STR) {
        rq_error(s, ver->span, "bad-version", "format version must be the number 1, got the string '%s'",
                 ver->text);
        return NULL;
    }
    if (ver->type != RQ_INT || ver->ival != 1) {
        rq_diag *d = rq_error(s, ver->span, "bad-version", "unsupported format version %s",
                              ver->text ? ver->text : rq_type_phrase(ver));
        rq_diag_note(s, d, "this rideq (%s) reads format version 1", RIDEQ_VERSION);
        return NULL;
    }
    const rq_node *kind = rq_map_get(root, "kind");
    collect_kinds();
    if (!kind) {
        rq_error(s, top, "no-kind", "missing 'kind:' (one of the document kinds, e.g. 'network')");
        return NULL;
    }
    if (kind->type != RQ_STR) {
        rq_error(s, kind->span, "bad-kind", "expected a document kind name, got %s", rq_type_phrase(kind));
        return NULL;
    }
    for (size_t i = 0; i < nknown; i++)
        if (!strcmp(kind->text, known_kinds[i])) return known_kinds[i];
    rq_diag *d = rq_error(s, kind->span, "bad-kind", "unknown document kind '%s'", kind->text);
    const char *best = rq_suggest(kind->text, known_kinds, nknown);
    if (best) {
        rq_diag_note(s, d, "did you mean '%s'?", best);
    } else {
        char buf[256];
        size_t off = 0;
        for (size_t i = 0; i < nknown && off < sizeof buf - 34; i++)
            off += (size_t)snprintf(buf + off, sizeof buf - off, "%s%s", i ? ", " : "", known_kinds[i]);
        rq_diag_note(s, d, "known kinds: %s", buf);
    }
    return NULL;
}

/* Apply `overrides` (a mapping of name: value) to sc; values are evaluated
 * in `caller` (or in sc itself when caller is NULL). */
static int apply_overrides(rq_session *s, rq_scope *sc, const rq_node *overrides, rq_scope *caller,
                           const char *target)
{
    int bad = 0;
    if (!overrides || overrides->type != RQ_MAP) return 0;
    for (size_t i = 0; i < overrides->n; i++) {
        const rq_pair *pp = &overrides->pairs[i];
        param *pr = find_param(sc, pp->key->text, strlen(pp->key->text));
        if (!pr) {
            rq_diag *d = rq_error(s, pp->key->span, "unknown-param", "'%s' is not a parameter of %s",
                                  pp->key->text, target);
            const char *cands[256];
            size_t nc = 0;
            for (size_t j = 0; j < sc->n && nc < 256; j++) cands[nc++] = sc->p[j].name;
            rq_diag_suggest(s, d, pp->key->text, cands, nc);
            bad++;
            continue;
        }
        pr->expr = pp->val;
        pr->expr_scope = caller ? caller : sc;
        pr->span = pp->key->span;
        pr->used = 1; /* set by the user: not "unused" in the file that defines it */
    }
    return bad;
}

rq_doc *rq_doc_load(rq_session *s, const char *path_in, const char *expect_kind, const rq_node *overrides,
                    rq_scope *caller, rq_span from)
{
    const char *path = from.start.file ? rq_path_join(s, from.start.file, path_in) : rq_sstrdup(s, path_in);
    if (!path) return NULL;
    /* include cycles: compare canonical paths of the files being loaded */
    char *canon = realpath(path, NULL);
    const char *key = canon ? rq_sstrdup(s, canon) : path;
    free(canon);
    if (!key) return NULL;
    for (int i = 0; i < s->include_depth; i++) {
        if (strcmp(s->include_stack[i], key) == 0) {
            rq_diag *d = rq_error(s, from, "include-cycle", "include cycle: '%s' is already being loaded", path_in);
            for (int j = i; j < s->include_depth && d && d->nnotes < RQ_DIAG_MAX_NOTES; j++)
                rq_diag_note(s, d, "%s uses %s", s->include_path[j],
                             j + 1 < s->include_depth ? s->include_path[j + 1] : path);
            return NULL;
        }
    }
    if (s->include_depth >= RQ_DEFAULT_MAX_INCLUDE) {
        rq_error(s, from, "include-depth", "files 'use' each other more than %d levels deep", RQ_DEFAULT_MAX_INCLUDE);
        return NULL;
    }
    rq_node *root = rq_load_file(s, path);
    if (!root) {
        if (from.start.file && s->ndiags > 0) {
            rq_diag *last = s->diags[s->ndiags - 1];
            if (!last->ctx_msg) rq_diag_context(s, last, from, "while loading '%s'", path_in);
        }
        return NULL;
    }
    const char *kind = check_header(s, root, path);
    if (!kind) return NULL;
    if (expect_kind && strcmp(kind, expect_kind) != 0) {
        const rq_node *k = rq_map_get(root, "kind");
        rq_diag *d = rq_error(s, k->span, "wrong-kind", "expected a '%s' document, got kind '%s'", expect_kind, kind);
        if (from.start.file) rq_diag_context(s, d, from, "referenced from here");
        return NULL;
    }
    char ref[64];
    snprintf(ref, sizeof ref, "%s.schema.json", kind);
    if (rq_validate(s, root, ref) != 0) return NULL;

    const rq_node *use = rq_map_get(root, "use");
    rq_doc *doc;
    s->include_stack[s->include_depth] = key;
    s->include_path[s->include_depth] = path;
    s->include_from[s->include_depth] = from;
    s->include_depth++;
    if (use) {
        /* this file is `other` with params overridden by ours */
        doc = rq_doc_load(s, use->text, kind, NULL, NULL, use->span);
        if (doc) {
            const rq_node *mine = rq_map_get(root, "params");
            if (apply_overrides(s, doc->scope, mine, NULL, use->text) != 0) doc = NULL;
        }
        if (doc) {
            rq_doc *d2 = rq_salloc(s, sizeof *d2);
            if (!d2) doc = NULL;
            else {
                *d2 = *doc;
                const rq_node *nm = rq_map_get(root, "name");
                if (nm) d2->name = nm->text;
                doc = d2;
            }
        }
    } else {
        doc = rq_salloc(s, sizeof *doc);
        if (doc) {
            doc->path = path;
            doc->kind = kind;
            doc->root = root;
            const rq_node *nm = rq_map_get(root, "name");
            doc->name = nm && nm->type == RQ_STR ? nm->text : base_name(s, path);
            doc->scope = scope_new(s, rq_map_get(root, "params"), path);
            if (!doc->scope) doc = NULL;
        }
    }
    s->include_depth--;
    if (doc && overrides && apply_overrides(s, doc->scope, overrides, caller, path_in) != 0) return NULL;
    if (doc && s->ovr) rq_override_apply(s, doc, from); /* batch.c; its errors fail the caller later */
    return doc;
}

/* ---- batch overrides (compiler/override.c) ----------------------------------- */

int rq_scope_set(rq_scope *sc, const char *name, const rq_node *value)
{
    param *pr = find_param(sc, name, strlen(name));
    if (!pr) return -1;
    pr->expr = value;
    pr->expr_scope = sc;
    pr->state = P_TODO;
    pr->used = 1;
    return 0;
}

int rq_scope_exchange(rq_scope *sc, const char *name, const rq_node **value, rq_scope **vscope)
{
    param *pr = find_param(sc, name, strlen(name));
    if (!pr) return -1;
    const rq_node *e = pr->expr;
    rq_scope *es = pr->expr_scope;
    pr->expr = *value;
    pr->expr_scope = *vscope ? *vscope : sc;
    *value = e;
    *vscope = es;
    pr->used = 1;
    for (size_t i = 0; i < sc->n; i++)
        if (sc->p[i].state == P_DONE) sc->p[i].state = P_TODO;
    return 0;
}

size_t rq_scope_names(const rq_scope *sc, const char **names, size_t max)
{
    size_t n = 0;
    for (size_t i = 0; sc && i < sc->n && n < max; i++) names[n++] = sc->p[i].name;
    return n;
}
