/*
 * load.c — YAML text to a syntax tree that remembers where everything was.
 *
 * The only file that includes <yaml.h>.  libyaml's event parser drives a
 * small stack machine that builds rq_node trees in the session arena; every
 * node keeps its 1-based line/column span (libyaml marks are 0-based).
 *
 * Policy (docs/format.md):
 *  - exactly one document per file;
 *  - plain scalars are typed by the YAML 1.2 core schema (so `yes`, `no`,
 *    `on`, `off` stay strings); quoted and block scalars are strings; the
 *    only tag accepted is !!str;
 *  - anchors and aliases are supported; an alias shares the anchored
 *    subtree, and the total number of nodes reachable through aliases is
 *    bounded (RQ_LIMIT_ALIAS_NODES) so an alias bomb is refused quickly;
 *  - duplicate mapping keys, keys that are not scalars, invalid UTF-8,
 *    nesting deeper than RQ_LIMIT_DEPTH, files over RQ_LIMIT_FILE_BYTES and
 *    scalars over RQ_LIMIT_STRING are positioned errors.
 */
#include <errno.h>
#include <math.h>
#include <stdint.h>
#include <stdlib.h>
#include <string.h>
#include <yaml.h>

#include "front.h"
#include "matread.h"

/* ---- helpers on the tree ------------------------------------------------ */

const rq_pair *rq_map_pair(const rq_node *map, const char *key)
{
    if (!map || map->type != RQ_MAP) return NULL;
    for (size_t i = 0; i < map->n; i++)
        if (map->pairs[i].key->text && strcmp(map->pairs[i].key->text, key) == 0)
            return &map->pairs[i];
    return NULL;
}

rq_node *rq_map_get(const rq_node *map, const char *key)
{
    const rq_pair *p = rq_map_pair(map, key);
    return p ? p->val : NULL;
}

int rq_node_is(const rq_node *n, const char *str)
{
    return n && n->type == RQ_STR && strcmp(n->text, str) == 0;
}

const char *rq_type_phrase(const rq_node *n)
{
    if (!n) return "nothing";
    switch (n->type) {
    case RQ_NULL: return "null";
    case RQ_BOOL: return "a boolean";
    case RQ_INT: return "an integer";
    case RQ_FLOAT: return "a number";
    case RQ_STR: return "a string";
    case RQ_MAP: return "a mapping";
    case RQ_SEQ: return "a sequence";
    }
    return "a value";
}

/* ---- scalar typing (YAML 1.2 core schema) ------------------------------- */

static int all_digits(const char *p, const char *set)
{
    if (!*p) return 0;
    for (; *p; p++)
        if (!strchr(set, *p)) return 0;
    return 1;
}

static int is_float_text(const char *t)
{
    /* [-+]? ( \. [0-9]+ | [0-9]+ ( \. [0-9]* )? ) ( [eE] [-+]? [0-9]+ )? */
    const char *p = t;
    if (*p == '+' || *p == '-') p++;
    int digits = 0;
    while (*p >= '0' && *p <= '9') p++, digits++;
    if (*p == '.') {
        p++;
        int frac = 0;
        while (*p >= '0' && *p <= '9') p++, frac++;
        if (!digits && !frac) return 0;
    } else if (!digits) {
        return 0;
    }
    if (*p == 'e' || *p == 'E') {
        p++;
        if (*p == '+' || *p == '-') p++;
        if (!(*p >= '0' && *p <= '9')) return 0;
        while (*p >= '0' && *p <= '9') p++;
    }
    return *p == '\0';
}

static void type_plain(rq_node *n)
{
    const char *t = n->text;
    if (!strcmp(t, "") || !strcmp(t, "~") || !strcmp(t, "null") || !strcmp(t, "Null") ||
        !strcmp(t, "NULL")) {
        n->type = RQ_NULL;
        return;
    }
    if (!strcmp(t, "true") || !strcmp(t, "True") || !strcmp(t, "TRUE")) {
        n->type = RQ_BOOL;
        n->boolean = 1;
        return;
    }
    if (!strcmp(t, "false") || !strcmp(t, "False") || !strcmp(t, "FALSE")) {
        n->type = RQ_BOOL;
        return;
    }
    const char *d = t + (t[0] == '-' || t[0] == '+');
    int base = 0;
    const char *digits = NULL;
    if (all_digits(d, "0123456789")) base = 10, digits = t;
    else if (t[0] == '0' && t[1] == 'o' && all_digits(t + 2, "01234567")) base = 8, digits = t + 2;
    else if (t[0] == '0' && t[1] == 'x' && all_digits(t + 2, "0123456789abcdefABCDEF"))
        base = 16, digits = t + 2;
    if (base) {
        n->type = RQ_INT;
        errno = 0;
        long long v = strtoll(digits, NULL, base);
        if (errno == ERANGE) {
            /* too big for long long: keep the correctly rounded double */
            n->type = RQ_FLOAT;
            errno = 0;
            if (base == 10) {
                n->num = strtod(t, NULL);
            } else {
                long double acc = 0;
                for (const char *q = digits; *q; q++)
                    acc = acc * base + (*q <= '9' ? *q - '0' : (*q | 0x20) - 'a' + 10);
                n->num = (double)acc;
            }
            n->finite = isfinite(n->num) && errno != ERANGE;
            return;
        }
        n->ival = v;
        n->num = (double)v;
        n->finite = 1;
        return;
    }
    if (is_float_text(t)) {
        n->type = RQ_FLOAT;
        errno = 0;
        n->num = strtod(t, NULL);
        /* overflow gives ±HUGE_VAL; underflow to a denormal or zero is fine */
        n->finite = isfinite(n->num) && !(errno == ERANGE && fabs(n->num) > 1.0);
        return;
    }
    const char *inf = t + (t[0] == '-' || t[0] == '+');
    if (!strcmp(inf, ".inf") || !strcmp(inf, ".Inf") || !strcmp(inf, ".INF")) {
        n->type = RQ_FLOAT;
        n->num = t[0] == '-' ? -HUGE_VAL : HUGE_VAL;
        n->finite = 0;
        return;
    }
    if (!strcmp(t, ".nan") || !strcmp(t, ".NaN") || !strcmp(t, ".NAN")) {
        n->type = RQ_FLOAT;
        n->num = NAN;
        n->finite = 0;
        return;
    }
    n->type = RQ_STR;
}

/* ---- the builder -------------------------------------------------------- */

typedef struct frame {
    rq_node *node;   /* RQ_MAP or RQ_SEQ under construction */
    rq_node **kids;  /* collected children (keys and values alternate in maps) */
    size_t n, cap;
} frame;

typedef struct anchor {
    const char *name;
    rq_node *node;
    long long size; /* nodes in the subtree, with aliases expanded */
} anchor;

typedef struct builder {
    rq_session *s;
    const char *path;
    const char *text;
    size_t len;
    frame *stack;
    int depth, cap;
    anchor **atab;       /* anchors by name (anchor_slot), amask + 1 slots or NULL */
    size_t amask, acount; /* slots - 1, slots in use */
    rq_node *root;
    long long nodes;       /* nodes created */
    long long alias_nodes; /* nodes reachable through aliases */
    int failed;
} builder;

static rq_span mark_span(builder *b, yaml_mark_t start, yaml_mark_t end)
{
    rq_span sp;
    sp.start.file = b->path;
    sp.start.line = (int)start.line + 1;
    sp.start.col = (int)start.column + 1;
    sp.end.file = b->path;
    sp.end.line = (int)end.line + 1;
    sp.end.col = (int)end.column + 1;
    return sp;
}

static rq_span point_span(const char *path, int line, int col)
{
    rq_span sp;
    sp.start.file = sp.end.file = path;
    sp.start.line = sp.end.line = line;
    sp.start.col = col;
    sp.end.col = col + 1;
    return sp;
}

/* Subtree size with aliases expanded is tracked per anchor; a plain node
 * counts 1 and a collection sums its children.  We only need the size of
 * anchored subtrees, computed when the anchor is defined. */
static long long subtree_size(const rq_node *n, long long cap)
{
    long long total = 1;
    if (n->type == RQ_SEQ) {
        for (size_t i = 0; i < n->n && total <= cap; i++) total += subtree_size(n->items[i], cap - total);
    } else if (n->type == RQ_MAP) {
        for (size_t i = 0; i < n->n && total <= cap; i++)
            total += 1 + subtree_size(n->pairs[i].val, cap - total);
    }
    return total;
}

/* FNV-1a over a key's text up to its NUL (keys compare with strcmp). */
static size_t key_hash(const char *t)
{
    uint64_t h = 14695981039346656037u;
    for (; *t; t++) h = (h ^ (unsigned char)*t) * 1099511628211u;
    return (size_t)h;
}

static int add_child(builder *b, rq_node *child)
{
    if (b->depth == 0) {
        b->root = child;
        return 0;
    }
    frame *f = &b->stack[b->depth - 1];
    if (f->n == f->cap) {
        size_t cap = f->cap ? 2 * f->cap : 8;
        rq_node **k = rq_realloc(f->kids, cap * sizeof *k);
        if (!k) {
            b->s->oom = 1;
            return -1;
        }
        f->kids = k;
        f->cap = cap;
    }
    f->kids[f->n++] = child;
    return 0;
}

static rq_node *new_node(builder *b, rq_type t, rq_span sp)
{
    if (++b->nodes > b->s->limit[RQ_LIMIT_NODES]) {
        rq_error(b->s, sp, "too-many-nodes", "file has more than %lld YAML nodes",
                 b->s->limit[RQ_LIMIT_NODES]);
        return NULL;
    }
    rq_node *n = rq_salloc(b->s, sizeof *n);
    if (!n) return NULL;
    n->type = t;
    n->span = sp;
    return n;
}

/* Anchors by name, for the aliases: open addressing with linear probing in
 * a power-of-two table kept at most half full, so that each alias costs
 * O(1) however many anchors came before it (a list walk took 98 s on a file
 * of 200 000 anchors and 90 000 aliases).  The slot of name: its entry, or
 * the empty slot where it belongs. */
static anchor **anchor_slot(anchor **tab, size_t mask, const char *name)
{
    size_t i = key_hash(name) & mask;
    while (tab[i] && strcmp(tab[i]->name, name) != 0) i = (i + 1) & mask;
    return &tab[i];
}

/* Twice the slots (64 at first), entries moved over; -1 on no memory. */
static int anchor_grow(builder *b)
{
    size_t cap = b->atab ? 2 * (b->amask + 1) : 64;
    anchor **tab = rq_calloc(cap, sizeof *tab);
    if (!tab) {
        b->s->oom = 1;
        return -1;
    }
    for (size_t i = 0; b->atab && i <= b->amask; i++)
        if (b->atab[i]) *anchor_slot(tab, cap - 1, b->atab[i]->name) = b->atab[i];
    rq_free(b->atab);
    b->atab = tab;
    b->amask = cap - 1;
    return 0;
}

/* A name defined again replaces its entry: in YAML an alias refers to the
 * latest definition of its anchor before the alias. */
static int remember_anchor(builder *b, const yaml_char_t *name, rq_node *n)
{
    if (!name) return 0;
    if ((!b->atab || 2 * (b->acount + 1) > b->amask + 1) && anchor_grow(b)) return -1;
    anchor *a = rq_salloc(b->s, sizeof *a);
    if (!a) return -1;
    a->name = rq_sstrdup(b->s, (const char *)name);
    if (!a->name) return -1;
    a->node = n;
    a->size = -1; /* computed on first use (collections are not complete yet) */
    anchor **slot = anchor_slot(b->atab, b->amask, a->name);
    if (!*slot) b->acount++;
    *slot = a;
    return 0;
}

static int on_scalar(builder *b, yaml_event_t *ev)
{
    rq_span sp = mark_span(b, ev->start_mark, ev->end_mark);
    size_t len = ev->data.scalar.length;
    if ((long long)len > b->s->limit[RQ_LIMIT_STRING]) {
        rq_error(b->s, sp, "string-too-long", "scalar of %zu bytes exceeds the limit of %lld bytes",
                 len, b->s->limit[RQ_LIMIT_STRING]);
        return -1;
    }
    const char *tag = (const char *)ev->data.scalar.tag;
    if (tag && strcmp(tag, "tag:yaml.org,2002:str") != 0 && strcmp(tag, "!") != 0) {
        const char *pre = "tag:yaml.org,2002:";
        int std = strncmp(tag, pre, strlen(pre)) == 0;
        rq_error(b->s, sp, "unsupported-tag", "unsupported tag '%s%s'; only !!str is accepted",
                 std ? "!!" : "", std ? tag + strlen(pre) : tag);
        return -1;
    }
    /* libyaml gives the length: an escaped NUL ("a\0b") is inside it, and
     * every later use of the text as a C string would cut it there */
    if (len && memchr(ev->data.scalar.value, '\0', len)) {
        rq_error(b->s, sp, "nul-in-string",
                 "NUL character (\\0) in a scalar: names, paths and values cannot hold one");
        return -1;
    }
    rq_node *n = new_node(b, RQ_STR, sp);
    if (!n) return -1;
    n->text = rq_sstrndup(b->s, (const char *)ev->data.scalar.value, len);
    if (!n->text) return -1;
    n->len = len;
    switch (ev->data.scalar.style) {
    case YAML_PLAIN_SCALAR_STYLE: n->quoted = 0; break;
    case YAML_SINGLE_QUOTED_SCALAR_STYLE: n->quoted = 1; break;
    case YAML_DOUBLE_QUOTED_SCALAR_STYLE: n->quoted = 2; break;
    default: n->quoted = 3; break;
    }
    if (!n->quoted && !tag) type_plain(n);
    if (remember_anchor(b, ev->data.scalar.anchor, n)) return -1;
    return add_child(b, n);
}

static int on_start(builder *b, yaml_event_t *ev, rq_type t)
{
    rq_span sp = mark_span(b, ev->start_mark, ev->end_mark);
    const yaml_char_t *tag = t == RQ_MAP ? ev->data.mapping_start.tag : ev->data.sequence_start.tag;
    if (tag) {
        rq_error(b->s, sp, "unsupported-tag", "unsupported tag '%s' on a collection", (const char *)tag);
        return -1;
    }
    if (b->depth >= b->s->limit[RQ_LIMIT_DEPTH]) {
        rq_error(b->s, sp, "too-deep", "nesting deeper than %lld levels", b->s->limit[RQ_LIMIT_DEPTH]);
        return -1;
    }
    rq_node *n = new_node(b, t, sp);
    if (!n) return -1;
    const yaml_char_t *anc = t == RQ_MAP ? ev->data.mapping_start.anchor : ev->data.sequence_start.anchor;
    if (remember_anchor(b, anc, n)) return -1;
    if (b->depth == b->cap) {
        int cap = b->cap ? 2 * b->cap : 16;
        frame *st = rq_realloc(b->stack, (size_t)cap * sizeof *st);
        if (!st) {
            b->s->oom = 1;
            return -1;
        }
        b->stack = st;
        b->cap = cap;
    }
    frame *f = &b->stack[b->depth++];
    memset(f, 0, sizeof *f);
    f->node = n;
    return 0;
}

static int on_end(builder *b, yaml_event_t *ev)
{
    frame *f = &b->stack[b->depth - 1];
    rq_node *n = f->node;
    n->span.end.line = (int)ev->end_mark.line + 1;
    n->span.end.col = (int)ev->end_mark.column + 1;
    int rc = 0;
    if (n->type == RQ_SEQ) {
        n->n = f->n;
        n->items = rq_salloc(b->s, (f->n ? f->n : 1) * sizeof *n->items);
        if (!n->items) rc = -1;
        else if (f->n) memcpy(n->items, f->kids, f->n * sizeof *n->items);
    } else {
        n->n = f->n / 2;
        n->pairs = rq_salloc(b->s, (n->n ? n->n : 1) * sizeof *n->pairs);
        if (!n->pairs) rc = -1;
        /* duplicate keys: a hash of the keys seen for big mappings, so a
         * mapping of a million keys is not a million-squared comparisons */
        size_t *slot = NULL, mask = 0;
        if (rc == 0 && n->n > 8) {
            size_t cap = 16;
            while (cap < 2 * n->n) cap *= 2;
            slot = rq_calloc(cap, sizeof *slot);
            if (!slot) {
                b->s->oom = 1;
                rc = -1;
            }
            mask = cap - 1;
        }
        for (size_t i = 0; rc == 0 && i < n->n; i++) {
            rq_node *k = f->kids[2 * i], *v = f->kids[2 * i + 1];
            if (k->type == RQ_MAP || k->type == RQ_SEQ) {
                rq_error(b->s, k->span, "complex-key", "mapping keys must be plain scalars, got %s",
                         rq_type_phrase(k));
                rc = -1;
                break;
            }
            size_t first = (size_t)-1; /* an earlier pair with the same key */
            if (slot) {
                size_t h = key_hash(k->text) & mask;
                for (; slot[h]; h = (h + 1) & mask)
                    if (strcmp(n->pairs[slot[h] - 1].key->text, k->text) == 0) {
                        first = slot[h] - 1;
                        break;
                    }
                if (first == (size_t)-1) slot[h] = i + 1;
            } else {
                for (size_t j = 0; j < i && first == (size_t)-1; j++)
                    if (strcmp(n->pairs[j].key->text, k->text) == 0) first = j;
            }
            if (first != (size_t)-1) {
                rq_diag *d = rq_error(b->s, k->span, "duplicate-key", "duplicate key '%s'", k->text);
                rq_diag_context(b->s, d, n->pairs[first].key->span, "first defined here");
                rc = -1;
            }
            n->pairs[i].key = k;
            n->pairs[i].val = v;
        }
        rq_free(slot);
    }
    rq_free(f->kids);
    f->kids = NULL;
    b->depth--;
    if (rc) return rc;
    return add_child(b, n);
}

static int on_alias(builder *b, yaml_event_t *ev)
{
    rq_span sp = mark_span(b, ev->start_mark, ev->end_mark);
    const char *name = (const char *)ev->data.alias.anchor;
    anchor *a = b->atab ? *anchor_slot(b->atab, b->amask, name) : NULL;
    if (!a) {
        rq_error(b->s, sp, "unknown-anchor", "alias '*%s' refers to no anchor", name);
        return -1;
    }
    /* an anchor still open (a recursive alias) is refused */
    for (int i = 0; i < b->depth; i++)
        if (b->stack[i].node == a->node) {
            rq_error(b->s, sp, "recursive-alias", "alias '*%s' refers to a collection that contains it",
                     name);
            return -1;
        }
    long long cap = b->s->limit[RQ_LIMIT_ALIAS_NODES];
    if (a->size < 0) a->size = subtree_size(a->node, cap + 1);
    b->alias_nodes += a->size;
    if (b->alias_nodes > cap) {
        rq_error(b->s, sp, "alias-limit", "aliases expand to more than %lld nodes (alias bomb?)", cap);
        return -1;
    }
    return add_child(b, a->node);
}

/* Check UTF-8 before libyaml sees it so the error has an exact line and
 * column; also rejects NUL and C0 control characters other than tab, LF
 * and CR, which YAML does not allow. */
static int check_text(rq_session *s, const char *path, const char *text, size_t len)
{
    int line = 1, col = 1;
    const unsigned char *p = (const unsigned char *)text, *end = p + len;
    if (len >= 3 && p[0] == 0xEF && p[1] == 0xBB && p[2] == 0xBF) p += 3; /* BOM */
    while (p < end) {
        unsigned c = *p;
        size_t n = c < 0x80 ? 1 : (c & 0xE0) == 0xC0 ? 2 : (c & 0xF0) == 0xE0 ? 3 : (c & 0xF8) == 0xF0 ? 4 : 0;
        int bad = n == 0 || (size_t)(end - p) < n;
        unsigned cp = n == 1 ? c : n == 2 ? c & 0x1F : n == 3 ? c & 0x0F : c & 0x07;
        for (size_t i = 1; !bad && i < n; i++) {
            if ((p[i] & 0xC0) != 0x80) bad = 1;
            cp = (cp << 6) | (p[i] & 0x3Fu);
        }
        if (!bad && ((n == 2 && cp < 0x80) || (n == 3 && cp < 0x800) || (n == 4 && (cp < 0x10000 || cp > 0x10FFFF)) ||
                     (cp >= 0xD800 && cp <= 0xDFFF)))
            bad = 1;
        if (bad) {
            rq_error(s, point_span(path, line, col), "bad-utf8", "invalid UTF-8 byte 0x%02x", c);
            return -1;
        }
        if (n == 1 && (c < 0x20 && c != '\t' && c != '\n' && c != '\r')) {
            rq_error(s, point_span(path, line, col), "control-char",
                     "control character 0x%02x is not allowed in YAML", c);
            return -1;
        }
        if (c == '\n') {
            line++;
            col = 1;
        } else {
            col++;
        }
        p += n;
    }
    return 0;
}

/* Turn a libyaml error into a positioned diagnostic with friendlier words
 * for the common cases. */
static void parser_error(builder *b, yaml_parser_t *p)
{
    yaml_mark_t m = p->problem_mark;
    rq_span sp = point_span(b->path, (int)m.line + 1, (int)m.column + 1);
    const char *problem = p->problem ? p->problem : "syntax error";
    if (m.index < b->len && b->text[m.index] == '\t' &&
        (strstr(problem, "cannot start any token") || strstr(problem, "tab"))) {
        rq_error(b->s, sp, "tab", "tab character where YAML expects indentation; use spaces");
        return;
    }
    rq_diag *d = rq_error(b->s, sp, "yaml-syntax", "%s", problem);
    if (p->context) {
        yaml_mark_t c = p->context_mark;
        rq_diag_context(b->s, d, point_span(b->path, (int)c.line + 1, (int)c.column + 1), "%s", p->context);
    }
}

static rq_node *parse(rq_session *s, const char *path, const char *text, size_t len)
{
    if (check_text(s, path, text, len)) return NULL;
    builder b;
    memset(&b, 0, sizeof b);
    b.s = s;
    b.path = path;
    b.text = text;
    b.len = len;
    yaml_parser_t p;
    if (!yaml_parser_initialize(&p)) {
        s->oom = 1;
        return NULL;
    }
    yaml_parser_set_input_string(&p, (const unsigned char *)text, len);
    int docs = 0, done = 0, fail = 0;
    while (!done && !fail) {
        yaml_event_t ev;
        if (!yaml_parser_parse(&p, &ev)) {
            if (p.error == YAML_MEMORY_ERROR) s->oom = 1;
            else parser_error(&b, &p);
            fail = 1;
            break;
        }
        switch (ev.type) {
        case YAML_STREAM_END_EVENT: done = 1; break;
        case YAML_DOCUMENT_START_EVENT:
            if (++docs > 1) {
                rq_diag *d = rq_error(s, mark_span(&b, ev.start_mark, ev.end_mark), "multi-document",
                                      "a second YAML document in one file; a rideq file holds exactly one");
                rq_diag_note(s, d, "remove the '---' separator or split the file");
                fail = 1;
            }
            break;
        case YAML_SCALAR_EVENT: fail = on_scalar(&b, &ev) != 0; break;
        case YAML_SEQUENCE_START_EVENT: fail = on_start(&b, &ev, RQ_SEQ) != 0; break;
        case YAML_MAPPING_START_EVENT: fail = on_start(&b, &ev, RQ_MAP) != 0; break;
        case YAML_SEQUENCE_END_EVENT:
        case YAML_MAPPING_END_EVENT: fail = on_end(&b, &ev) != 0; break;
        case YAML_ALIAS_EVENT: fail = on_alias(&b, &ev) != 0; break;
        default: break;
        }
        yaml_event_delete(&ev);
    }
    yaml_parser_delete(&p);
    for (int i = 0; i < b.depth; i++) rq_free(b.stack[i].kids);
    rq_free(b.stack);
    rq_free(b.atab);
    if (fail || s->oom) return NULL;
    if (!b.root || docs == 0) {
        rq_error(s, point_span(path, 1, 1), "empty-file", "file is empty; expected a rideq document");
        return NULL;
    }
    return b.root;
}

rq_node *rq_load_buffer(rq_session *s, const char *name, const char *text, size_t len)
{
    const char *path = rq_sstrdup(s, name);
    if (!path) return NULL;
    if ((long long)len > s->limit[RQ_LIMIT_FILE_BYTES]) {
        rq_error(s, point_span(path, 1, 1), "file-too-large",
                 "file of %zu bytes exceeds the limit of %lld bytes", len, s->limit[RQ_LIMIT_FILE_BYTES]);
        return NULL;
    }
    char *copy = rq_sstrndup(s, text, len);
    if (!copy) return NULL;
    rq_source_add(s, path, copy, len);
    return parse(s, path, copy, len);
}

rq_node *rq_load_file(rq_session *s, const char *path_in)
{
    const char *path = rq_sstrdup(s, path_in);
    if (!path) return NULL;
    FILE *f;
    char msg[200];
    rq_status st = rq_file_open(path, 0, &f, msg, sizeof msg, NULL);
    if (st != RQ_OK) {
        rq_diag *d = rq_error(s, (rq_span){{path, 0, 0}, {path, 0, 0}}, st == RQ_ERR_IO ? "io" : "not-regular", "%s", msg);
        rq_diag_suggest_file(s, d, path);
        return NULL;
    }
    long long limit = s->limit[RQ_LIMIT_FILE_BYTES];
    size_t cap = 65536, len = 0;
    char *buf = rq_malloc(cap);
    int err = buf == NULL;
    while (!err) {
        if (len == cap) {
            if ((long long)cap > limit) break;
            char *nb = rq_realloc(buf, cap * 2);
            if (!nb) {
                err = 1;
                break;
            }
            buf = nb;
            cap *= 2;
        }
        size_t got = fread(buf + len, 1, cap - len, f);
        len += got;
        if (got == 0) {
            if (ferror(f)) err = 2;
            break;
        }
    }
    fclose(f);
    if (err) {
        rq_free(buf);
        if (err == 1) s->oom = 1;
        else rq_error(s, (rq_span){{path, 0, 0}, {path, 0, 0}}, "io", "cannot read file");
        return NULL;
    }
    if ((long long)len > limit) {
        rq_free(buf);
        rq_diag *d = rq_error(s, point_span(path, 1, 1), "file-too-large",
                              "file exceeds the limit of %lld bytes (the limit 'file-bytes')", limit);
        rq_diag_limit(d, RQ_LIMIT_FILE_BYTES);
        return NULL;
    }
    char *text = rq_sstrndup(s, buf, len);
    rq_free(buf);
    if (!text) return NULL;
    rq_source_add(s, path, text, len);
    return parse(s, path, text, len);
}
