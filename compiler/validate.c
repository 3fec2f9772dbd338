/*
 * validate.c — check a syntax tree against the embedded JSON Schemas.
 *
 * The schemas in schemas/ (JSON Schema draft 2020-12) are the single source
 * of truth for the structure of every document kind; they are compiled into
 * the binary (tools/embed.sh) and parsed with the same YAML loader, JSON
 * being YAML's flow style.  This is a validator for the subset of keywords
 * rideq's schemas use (docs/format.md lists them); unknown keywords are
 * annotations and ignored, as the specification says.
 *
 * Messages are positioned at the offending node (or key) and phrased for
 * people: the annotation "x-expected" on a schema names what was expected
 * ("a number or expression") when a type check fails.  Alternatives (anyOf,
 * oneOf) are tried quietly; on failure the errors of the closest
 * alternative are reported.
 */
#include <math.h>
#include <regex.h>
#include <stdint.h>
#include <stdlib.h>
#include <string.h>

#include "front.h"
#include "schema_table.h"

typedef struct loaded_schema {
    const char *name;
    const rq_node *root;
    struct loaded_schema *next;
} loaded_schema;

typedef struct vctx {
    rq_session *s;
    int quiet;   /* count errors without reporting */
    int errors;
    int depth;
} vctx;

static const rq_node *schema_file(rq_session *s, const char *name)
{
    for (loaded_schema *l = s->schema_cache; l; l = l->next)
        if (strcmp(l->name, name) == 0) return l->root;
    for (const rq_schema_file *f = rq_schema_files; f->name; f++) {
        if (strcmp(f->name, name) != 0) continue;
        char *label = rq_sprintf(s, "<schema %s>", f->name);
        if (!label) return NULL;
        rq_node *root = rq_load_buffer(s, label, f->text, f->len);
        if (!root) return NULL;
        loaded_schema *l = rq_salloc(s, sizeof *l);
        if (!l) return NULL;
        l->name = f->name;
        l->root = root;
        l->next = s->schema_cache;
        s->schema_cache = l;
        return root;
    }
    return NULL;
}

/* Resolve "file#/a/b" or "#/a/b" relative to the current schema file. */
static const rq_node *resolve_ref(vctx *v, const char *ref, const char **file)
{
    const char *hash = strchr(ref, '#');
    char fname[128];
    if (hash != ref) {
        size_t n = hash ? (size_t)(hash - ref) : strlen(ref);
        if (n >= sizeof fname) return NULL;
        memcpy(fname, ref, n);
        fname[n] = '\0';
        *file = NULL;
        for (const rq_schema_file *f = rq_schema_files; f->name; f++)
            if (strcmp(f->name, fname) == 0) *file = f->name;
        if (!*file) return NULL;
    }
    const rq_node *node = schema_file(v->s, *file);
    if (!node || !hash) return node;
    const char *p = hash + 1;
    while (*p == '/') {
        p++;
        const char *e = strchr(p, '/');
        size_t n = e ? (size_t)(e - p) : strlen(p);
        char key[128];
        if (n >= sizeof key) return NULL;
        memcpy(key, p, n);
        key[n] = '\0';
        node = rq_map_get(node, key);
        if (!node) return NULL;
        p += n;
    }
    return node;
}

static void verr(vctx *v, rq_span sp, const char *code, rq_diag **out, const char *fmt, ...)
    __attribute__((format(printf, 5, 6)));
static void verr(vctx *v, rq_span sp, const char *code, rq_diag **out, const char *fmt, ...)
{
    v->errors++;
    if (out) *out = NULL;
    if (v->quiet) return;
    va_list ap;
    va_start(ap, fmt);
    rq_diag *d = rq_verror(v->s, RQ_SEV_ERROR, sp, code, fmt, ap);
    va_end(ap);
    if (out) *out = d;
}

static int type_ok(const rq_node *inst, const char *t)
{
    switch (inst->type) {
    case RQ_NULL: return !strcmp(t, "null");
    case RQ_BOOL: return !strcmp(t, "boolean");
    case RQ_INT: return !strcmp(t, "integer") || !strcmp(t, "number");
    case RQ_FLOAT:
        return !strcmp(t, "number") ||
               (!strcmp(t, "integer") && inst->finite && inst->num == floor(inst->num));
    case RQ_STR: return !strcmp(t, "string");
    case RQ_MAP: return !strcmp(t, "object");
    case RQ_SEQ: return !strcmp(t, "array");
    }
    return 0;
}

static const char *type_words(const char *t)
{
    if (!strcmp(t, "object")) return "a mapping";
    if (!strcmp(t, "array")) return "a sequence";
    if (!strcmp(t, "string")) return "a string";
    if (!strcmp(t, "number")) return "a number";
    if (!strcmp(t, "integer")) return "an integer";
    if (!strcmp(t, "boolean")) return "a boolean (true or false)";
    if (!strcmp(t, "null")) return "null";
    return t;
}

/* Does the schema's own "type" keyword accept inst?  (1 when absent.) */
static int schema_type_accepts(const rq_node *schema, const rq_node *inst)
{
    const rq_node *t = rq_map_get(schema, "type");
    if (!t) return 1;
    if (t->type == RQ_STR) return type_ok(inst, t->text);
    if (t->type == RQ_SEQ)
        for (size_t i = 0; i < t->n; i++)
            if (t->items[i]->type == RQ_STR && type_ok(inst, t->items[i]->text)) return 1;
    return 0;
}

static const char *expected_phrase(vctx *v, const rq_node *schema)
{
    const rq_node *x = rq_map_get(schema, "x-expected");
    if (x && x->type == RQ_STR) return x->text;
    const rq_node *t = rq_map_get(schema, "type");
    if (t && t->type == RQ_STR) return type_words(t->text);
    if (t && t->type == RQ_SEQ && t->n > 0) {
        const char *acc = type_words(t->items[0]->text);
        for (size_t i = 1; i < t->n; i++)
            acc = rq_sprintf(v->s, "%s or %s", acc, type_words(t->items[i]->text));
        return acc ? acc : "another value";
    }
    return "another value";
}

/* How to show an instance in a message: its text for scalars. */
static const char *show(vctx *v, const rq_node *inst)
{
    if (inst->type == RQ_STR) return rq_sprintf(v->s, "'%s'", inst->text);
    if (inst->type == RQ_INT || inst->type == RQ_FLOAT || inst->type == RQ_BOOL) return inst->text;
    return rq_type_phrase(inst);
}

static int scalar_equal(const rq_node *a, const rq_node *b)
{
    if ((a->type == RQ_INT || a->type == RQ_FLOAT) && (b->type == RQ_INT || b->type == RQ_FLOAT))
        return a->num == b->num;
    if (a->type != b->type) return 0;
    if (a->type == RQ_STR) return a->len == b->len && memcmp(a->text, b->text, a->len) == 0;
    if (a->type == RQ_BOOL) return a->boolean == b->boolean;
    if (a->type == RQ_NULL) return 1;
    return 0;
}

static int node_equal(const rq_node *a, const rq_node *b)
{
    if (a->type == RQ_SEQ && b->type == RQ_SEQ) {
        if (a->n != b->n) return 0;
        for (size_t i = 0; i < a->n; i++)
            if (!node_equal(a->items[i], b->items[i])) return 0;
        return 1;
    }
    if (a->type == RQ_MAP && b->type == RQ_MAP) {
        if (a->n != b->n) return 0;
        for (size_t i = 0; i < a->n; i++) {
            const rq_node *bv = rq_map_get(b, a->pairs[i].key->text);
            if (!bv || !node_equal(a->pairs[i].val, bv)) return 0;
        }
        return 1;
    }
    return scalar_equal(a, b);
}

/* A hash consistent with node_equal (equal instances hash alike): numbers
 * by value (so 1 and 1.0, 0 and -0 agree), strings by their bytes, mappings
 * independently of the order of their keys. */
static uint64_t node_hash(const rq_node *n)
{
    uint64_t h = 14695981039346656037u;
    switch (n->type) {
    case RQ_INT:
    case RQ_FLOAT: {
        double x = n->num == 0 ? 0.0 : n->num;
        uint64_t bits;
        memcpy(&bits, &x, sizeof bits);
        return (bits ^ 1u) * 0x9E3779B97F4A7C15u;
    }
    case RQ_STR:
        for (size_t i = 0; i < n->len; i++) h = (h ^ (unsigned char)n->text[i]) * 1099511628211u;
        return h ^ 2u;
    case RQ_BOOL: return 3u + (uint64_t)n->boolean;
    case RQ_NULL: return 5u;
    case RQ_SEQ:
        for (size_t i = 0; i < n->n; i++) h = (h ^ node_hash(n->items[i])) * 1099511628211u;
        return h ^ 7u;
    case RQ_MAP: {
        uint64_t sum = 11u;
        for (size_t i = 0; i < n->n; i++) {
            uint64_t k = 14695981039346656037u;
            for (const char *t = n->pairs[i].key->text; *t; t++) k = (k ^ (unsigned char)*t) * 1099511628211u;
            sum += (k ^ node_hash(n->pairs[i].val)) * 0x9E3779B97F4A7C15u;
        }
        return sum;
    }
    }
    return h;
}

static void report_duplicate(vctx *v, const rq_node *inst, size_t i, size_t j)
{
    rq_diag *d;
    verr(v, inst->items[i]->span, "duplicate", &d, "duplicate item %s", show(v, inst->items[i]));
    if (d) rq_diag_context(v->s, d, inst->items[j]->span, "first listed here");
}

/* uniqueItems: every item that equals an earlier one is reported against
 * the first.  Long arrays go through a hash table so that a list of a
 * million ports is not a million-squared comparisons. */
static void check_unique(vctx *v, const rq_node *inst)
{
    size_t n = inst->n;
    if (n <= 16) {
        for (size_t i = 1; i < n; i++)
            for (size_t j = 0; j < i; j++)
                if (node_equal(inst->items[i], inst->items[j])) {
                    report_duplicate(v, inst, i, j);
                    break;
                }
        return;
    }
    size_t cap = 32;
    while (cap < 2 * n) cap *= 2;
    size_t *slot = rq_calloc(cap, sizeof *slot); /* index + 1 of a first occurrence */
    uint64_t *hash = rq_malloc_array(n, sizeof *hash);
    if (!slot || !hash) {
        v->s->oom = 1;
        v->errors++;
        rq_free(slot);
        rq_free(hash);
        return;
    }
    for (size_t i = 0; i < n; i++) {
        hash[i] = node_hash(inst->items[i]);
        size_t h = (size_t)hash[i] & (cap - 1);
        for (; slot[h]; h = (h + 1) & (cap - 1)) {
            size_t j = slot[h] - 1;
            if (hash[j] == hash[i] && node_equal(inst->items[i], inst->items[j])) break;
        }
        if (slot[h]) report_duplicate(v, inst, i, slot[h] - 1);
        else slot[h] = i + 1;
    }
    rq_free(slot);
    rq_free(hash);
}

static int regex_match(const char *pattern, const char *text)
{
    regex_t re;
    if (regcomp(&re, pattern, REG_EXTENDED | REG_NOSUB) != 0) return 1; /* unusable pattern: accept */
    int ok = regexec(&re, text, 0, NULL, 0) == 0;
    regfree(&re);
    return ok;
}

static int check(vctx *v, const rq_node *inst, const rq_node *schema, const char *file);

/* Quiet trial: errors inst would have against schema. */
static int trial(vctx *v, const rq_node *inst, const rq_node *schema, const char *file)
{
    vctx q = *v;
    q.quiet = 1;
    q.errors = 0;
    check(&q, inst, schema, file);
    return q.errors;
}

static void check_alternatives(vctx *v, const rq_node *inst, const rq_node *alts, const rq_node *parent,
                               const char *file, int one_of)
{
    if (!alts || alts->type != RQ_SEQ || alts->n == 0) return;
    int passing = 0;
    size_t best = 0;
    int best_err = -1, best_typed = 0;
    for (size_t i = 0; i < alts->n; i++) {
        int e = trial(v, inst, alts->items[i], file);
        if (e == 0) passing++;
        int typed = schema_type_accepts(alts->items[i], inst);
        if (best_err < 0 || (typed && !best_typed) || (typed == best_typed && e < best_err)) {
            best = i;
            best_err = e;
            best_typed = typed;
        }
    }
    if (passing == 1 || (passing > 1 && !one_of)) return;
    if (passing > 1) {
        verr(v, inst->span, "ambiguous", NULL, "value matches more than one alternative");
        return;
    }
    if (!best_typed || rq_map_get(parent, "x-expected")) {
        verr(v, inst->span, "type", NULL, "expected %s, got %s", expected_phrase(v, parent),
             rq_type_phrase(inst));
        return;
    }
    check(v, inst, alts->items[best], file);
}

static void check_object(vctx *v, const rq_node *inst, const rq_node *schema, const char *file)
{
    const rq_node *props = rq_map_get(schema, "properties");
    const rq_node *pattern = rq_map_get(schema, "patternProperties");
    const rq_node *addl = rq_map_get(schema, "additionalProperties");
    const rq_node *names = rq_map_get(schema, "propertyNames");
    const rq_node *req = rq_map_get(schema, "required");
    if (req && req->type == RQ_SEQ) {
        for (size_t i = 0; i < req->n; i++) {
            const char *k = req->items[i]->text;
            if (!rq_map_get(inst, k))
                verr(v, inst->span, "missing-key", NULL, "missing required key '%s'", k);
        }
    }
    const rq_node *minp = rq_map_get(schema, "minProperties");
    if (minp && (double)inst->n < minp->num) {
        if (inst->n == 0) verr(v, inst->span, "empty", NULL, "expected a non-empty mapping");
        else verr(v, inst->span, "too-few", NULL, "expected at least %g keys, got %zu", minp->num, inst->n);
    }
    const rq_node *maxp = rq_map_get(schema, "maxProperties");
    if (maxp && (double)inst->n > maxp->num)
        verr(v, inst->span, "too-many", NULL, "expected at most %g keys, got %zu", maxp->num, inst->n);
    for (size_t i = 0; i < inst->n; i++) {
        const rq_node *key = inst->pairs[i].key, *val = inst->pairs[i].val;
        if (names) check(v, key, names, file);
        int matched = 0;
        const rq_node *ps = rq_map_get(props, key->text);
        if (ps) {
            matched = 1;
            check(v, val, ps, file);
        }
        if (pattern && pattern->type == RQ_MAP) {
            for (size_t j = 0; j < pattern->n; j++) {
                if (regex_match(pattern->pairs[j].key->text, key->text)) {
                    matched = 1;
                    check(v, val, pattern->pairs[j].val, file);
                }
            }
        }
        if (matched || !addl) continue;
        if (addl->type == RQ_BOOL && !addl->boolean) {
            rq_diag *d;
            verr(v, key->span, "unknown-key", &d, "unknown key '%s'", key->text);
            if (d && props && props->type == RQ_MAP) {
                const char *cands[64];
                size_t nc = 0;
                for (size_t j = 0; j < props->n && nc < 64; j++) cands[nc++] = props->pairs[j].key->text;
                const char *best = rq_suggest(key->text, cands, nc);
                if (best) {
                    rq_diag_note(v->s, d, "did you mean '%s'?", best);
                } else if (nc > 0 && nc <= 12) {
                    char buf[512];
                    size_t off = 0;
                    for (size_t j = 0; j < nc && off < sizeof buf - 40; j++)
                        off += (size_t)snprintf(buf + off, sizeof buf - off, "%s%s", j ? ", " : "", cands[j]);
                    rq_diag_note(v->s, d, "allowed keys here: %s", buf);
                }
            }
        } else if (addl->type == RQ_MAP) {
            check(v, val, addl, file);
        }
    }
}

static void check_array(vctx *v, const rq_node *inst, const rq_node *schema, const char *file)
{
    const rq_node *prefix = rq_map_get(schema, "prefixItems");
    const rq_node *items = rq_map_get(schema, "items");
    size_t np = prefix && prefix->type == RQ_SEQ ? prefix->n : 0;
    const rq_node *mn = rq_map_get(schema, "minItems"), *mx = rq_map_get(schema, "maxItems");
    if (mn && mx && mn->num == mx->num && (double)inst->n != mn->num)
        verr(v, inst->span, "count", NULL, "expected exactly %g item%s, got %zu", mn->num,
             mn->num == 1 ? "" : "s", inst->n);
    else if (mn && (double)inst->n < mn->num)
        verr(v, inst->span, "count", NULL, "expected at least %g item%s, got %zu", mn->num,
             mn->num == 1 ? "" : "s", inst->n);
    else if (mx && (double)inst->n > mx->num)
        verr(v, inst->span, "count", NULL, "expected at most %g item%s, got %zu", mx->num,
             mx->num == 1 ? "" : "s", inst->n);
    for (size_t i = 0; i < inst->n; i++) {
        if (i < np) check(v, inst->items[i], prefix->items[i], file);
        else if (items && items->type == RQ_MAP) check(v, inst->items[i], items, file);
        else if (items && items->type == RQ_BOOL && !items->boolean)
            verr(v, inst->items[i]->span, "count", NULL, "unexpected extra item");
    }
    const rq_node *uniq = rq_map_get(schema, "uniqueItems");
    if (uniq && uniq->type == RQ_BOOL && uniq->boolean) check_unique(v, inst);
}

static void check_number(vctx *v, const rq_node *inst, const rq_node *schema)
{
    double x = inst->num;
    const rq_node *k;
    if ((k = rq_map_get(schema, "minimum")) && x < k->num)
        verr(v, inst->span, "range", NULL, "value must be at least %g, got %s", k->num, inst->text);
    if ((k = rq_map_get(schema, "exclusiveMinimum")) && !(x > k->num))
        verr(v, inst->span, "range", NULL, "value must be greater than %g, got %s", k->num, inst->text);
    if ((k = rq_map_get(schema, "maximum")) && x > k->num)
        verr(v, inst->span, "range", NULL, "value must be at most %g, got %s", k->num, inst->text);
    if ((k = rq_map_get(schema, "exclusiveMaximum")) && !(x < k->num))
        verr(v, inst->span, "range", NULL, "value must be less than %g, got %s", k->num, inst->text);
}

static size_t utf8_chars(const char *t, size_t len)
{
    size_t n = 0;
    for (size_t i = 0; i < len; i++)
        if (((unsigned char)t[i] & 0xC0) != 0x80) n++;
    return n;
}

static void check_string(vctx *v, const rq_node *inst, const rq_node *schema)
{
    const rq_node *k;
    size_t n = utf8_chars(inst->text, inst->len);
    if ((k = rq_map_get(schema, "minLength")) && (double)n < k->num) {
        if (n == 0) verr(v, inst->span, "empty", NULL, "expected %s, got an empty string", expected_phrase(v, schema));
        else verr(v, inst->span, "length", NULL, "string must have at least %g characters", k->num);
    }
    if ((k = rq_map_get(schema, "maxLength")) && (double)n > k->num)
        verr(v, inst->span, "length", NULL, "string must have at most %g characters", k->num);
    if ((k = rq_map_get(schema, "pattern")) && k->type == RQ_STR && !regex_match(k->text, inst->text))
        verr(v, inst->span, "pattern", NULL, "expected %s, got '%s'", expected_phrase(v, schema), inst->text);
}

static int check(vctx *v, const rq_node *inst, const rq_node *schema, const char *file)
{
    if (!schema) return 0;
    if (schema->type == RQ_BOOL) {
        if (!schema->boolean) verr(v, inst->span, "not-allowed", NULL, "no value is allowed here");
        return 0;
    }
    if (schema->type != RQ_MAP) return 0;
    if (++v->depth > 200) {
        v->depth--;
        return 0;
    }
    int before = v->errors;
    const rq_node *k;
    if ((k = rq_map_get(schema, "$ref")) && k->type == RQ_STR) {
        const char *f = file;
        const rq_node *target = resolve_ref(v, k->text, &f);
        if (target) check(v, inst, target, f);
        else verr(v, inst->span, "schema", NULL, "internal error: schema reference '%s' not found", k->text);
        if (v->errors > before) goto done; /* do not pile type errors on top */
    }
    if (!schema_type_accepts(schema, inst)) {
        verr(v, inst->span, "type", NULL, "expected %s, got %s", expected_phrase(v, schema), rq_type_phrase(inst));
        goto done;
    }
    if ((k = rq_map_get(schema, "const")) && !node_equal(inst, k)) {
        verr(v, inst->span, "const", NULL, "expected %s, got %s", show(v, k), show(v, inst));
        goto done;
    }
    if ((k = rq_map_get(schema, "enum")) && k->type == RQ_SEQ) {
        int found = 0;
        for (size_t i = 0; i < k->n && !found; i++) found = node_equal(inst, k->items[i]);
        if (!found) {
            rq_diag *d;
            char buf[512];
            size_t off = 0;
            const char *cands[64];
            size_t nc = 0;
            for (size_t i = 0; i < k->n && off < sizeof buf - 40; i++) {
                off += (size_t)snprintf(buf + off, sizeof buf - off, "%s%s", i ? ", " : "", k->items[i]->text);
                if (nc < 64 && k->items[i]->type == RQ_STR) cands[nc++] = k->items[i]->text;
            }
            verr(v, inst->span, "enum", &d, "expected one of %s, got %s", buf, show(v, inst));
            if (d && inst->type == RQ_STR) rq_diag_suggest(v->s, d, inst->text, cands, nc);
            goto done;
        }
    }
    if (inst->type == RQ_MAP) check_object(v, inst, schema, file);
    else if (inst->type == RQ_SEQ) check_array(v, inst, schema, file);
    else if (inst->type == RQ_INT || inst->type == RQ_FLOAT) check_number(v, inst, schema);
    else if (inst->type == RQ_STR) check_string(v, inst, schema);
    if ((k = rq_map_get(schema, "allOf")) && k->type == RQ_SEQ)
        for (size_t i = 0; i < k->n; i++) check(v, inst, k->items[i], file);
    if ((k = rq_map_get(schema, "anyOf"))) check_alternatives(v, inst, k, schema, file, 0);
    if ((k = rq_map_get(schema, "oneOf"))) check_alternatives(v, inst, k, schema, file, 1);
    if ((k = rq_map_get(schema, "not")) && trial(v, inst, k, file) == 0)
        verr(v, inst->span, "not-allowed", NULL, "%s is not allowed here", show(v, inst));
    if ((k = rq_map_get(schema, "if"))) {
        const rq_node *branch = trial(v, inst, k, file) == 0 ? rq_map_get(schema, "then") : rq_map_get(schema, "else");
        if (branch) check(v, inst, branch, file);
    }
done:
    v->depth--;
    return v->errors - before;
}

int rq_validate(rq_session *s, const rq_node *node, const char *schema_ref)
{
    vctx v = {s, 0, 0, 0};
    const char *file = NULL;
    const rq_node *schema = resolve_ref(&v, schema_ref, &file);
    if (!schema) {
        rq_error(s, node ? node->span : rq_nospan, "schema", "internal error: no schema '%s'", schema_ref);
        return 1;
    }
    check(&v, node, schema, file);
    return v.errors;
}
