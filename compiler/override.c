/*
 * override.c — parameter overrides: PATH = value on a session, applied as
 * the documents they name are loaded (docs/batch.md; `rideq run --set`,
 * and every point of a sweep, population or tuning).
 *
 * A session holds a table of PATH = value.  The first segment of a path
 * names a document by its role in the study; the hook in rq_doc_load
 * (rq_override_apply) resolves each path lazily, as the documents it walks
 * through are loaded, into "references": the position of the YAML node a
 * document is loaded from (the study's `loads:` value, a device's `use:`, the
 * seat map's `occupant: {use: ...}`).  When a document is later loaded from
 * that position, its param is replaced by a number (or, for the study,
 * loads, seat map and plant, a numeric field is replaced in a copy of the
 * tree).  Positions are stable across sessions, which is what lets every
 * sweep point run in a session of its own with the same table.
 *
 *   study.P | loads.P | seatmap.P | plant.P   a param, or a dotted field path
 *   plant.network.P                           the plant's stick-model network
 *   device.NAME.P                             devices named NAME (a glob) in
 *                                             any configuration
 *   occupant.P | seat.P                       every occupant / seat network
 *   seat.SEAT.occupant.P | seat.SEAT.seat.P   one seat's
 *
 * A seat map loads its default occupant once per seat, from the same
 * position, in seat order; a per-seat override takes the k-th of those loads
 * (k = the seat's rank among the seats using the default), which mirrors
 * compiler/study.c's load_seats.
 */
#include <fnmatch.h>
#include <math.h>
#include <stdlib.h>
#include <string.h>

#include "front.h"
#include "studyc.h"

/* ---- the override table ------------------------------------------------- */

typedef struct ovr_sym {
    const char *path;
    double value;
    rq_span origin;
    int probe;
    long applied;          /* loads that took it */
    int has_probed;
    double probed;
    const char *expr;      /* --set: the VALUE text, evaluated over the study's params */
    int reported;          /* its resolution error was reported (a device in two
                              configurations is loaded twice: say it once) */
    struct ovr_sym *next;
} ovr_sym;

enum { DEFER_NONE, DEFER_SEATMAP, DEFER_PLANT };

typedef struct ovr_res {
    int root;              /* the top-level document */
    const char *ref_file;  /* else: documents loaded from this position */
    int ref_line, ref_col;
    long occurrence;       /* -1: every load from ref; else only the k-th */
    long seen;
    int defer;             /* the rest is resolved when that document loads */
    const char *rest;      /* param name or field path (or the deferred path) */
    int fields_ok;         /* rest may be a field path */
    const char *what;      /* "device 'msa_fl'" */
    ovr_sym *sym;
    struct ovr_res *next;
} ovr_res;

struct rq_ovr_table {
    ovr_sym *syms, **symtail;
    ovr_res *res, **restail;
    long nsyms;
    int root_done;
};

static struct rq_ovr_table *table(rq_session *s)
{
    if (!s->ovr) {
        s->ovr = rq_salloc(s, sizeof *s->ovr);
        if (!s->ovr) return NULL;
        s->ovr->symtail = &s->ovr->syms;
        s->ovr->restail = &s->ovr->res;
    }
    return s->ovr;
}

static int is_ident_path(const char *p)
{
    /* segments of [A-Za-z0-9_.*?[]-] separated by '.', none empty */
    if (!*p || *p == '.') return 0;
    for (const char *q = p; *q; q++) {
        if (*q == '.' && (q[1] == '.' || q[1] == '\0')) return 0;
        if (!(*q == '.' || *q == '_' || *q == '-' || *q == '*' || *q == '?' || *q == '[' || *q == ']' ||
              (*q >= 'a' && *q <= 'z') || (*q >= 'A' && *q <= 'Z') || (*q >= '0' && *q <= '9')))
            return 0;
    }
    return 1;
}

long rq_override_add(rq_session *s, const char *path, double value, rq_span origin, int probe)
{
    struct rq_ovr_table *t = table(s);
    if (!t) return -1;
    if (!is_ident_path(path) || !strchr(path, '.')) {
        rq_diag *d = rq_error(s, origin, "override-path", "malformed parameter path '%s'", path);
        rq_diag_note(s, d, "a path is ROLE.NAME, e.g. study.f_target, device.msa_fl.m_b, occupant.m1, plant.damping.modal");
        return -1;
    }
    ovr_sym *o = rq_salloc(s, sizeof *o);
    if (!o || !(o->path = rq_sstrdup(s, path))) return -1;
    o->value = value;
    o->origin = origin;
    if (origin.start.file) {
        o->origin.start.file = o->origin.end.file = rq_sstrdup(s, origin.start.file);
        if (!o->origin.start.file) return -1;
    }
    o->probe = probe;
    *t->symtail = o;
    t->symtail = &o->next;
    return t->nsyms++;
}

size_t rq_override_list(const rq_session *s, const char **paths, double *values, size_t max)
{
    size_t n = 0;
    for (const ovr_sym *o = s->ovr ? s->ovr->syms : NULL; o; o = o->next) {
        if (o->probe) continue;
        if (n < max) {
            paths[n] = o->path;
            values[n] = o->value;
        }
        n++;
    }
    return n;
}

static ovr_sym *sym_by_id(const rq_session *s, long id)
{
    if (!s->ovr) return NULL;
    ovr_sym *o = s->ovr->syms;
    for (long i = 0; o && i < id; i++) o = o->next;
    return o;
}

int rq_override_probed(const rq_session *s, long id, double *out)
{
    ovr_sym *o = sym_by_id(s, id);
    if (!o || !o->has_probed) return -1;
    *out = o->probed;
    return 0;
}

rq_status rq_session_set_override(rq_session *s, const char *path, double value)
{
    if (!isfinite(value)) {
        rq_error(s, rq_nospan, "override-value", "override '%s': the value must be finite", path);
        return RQ_ERR_INPUT;
    }
    return rq_override_add(s, path, value, rq_nospan, 0) < 0 ? (s->oom ? RQ_ERR_NOMEM : RQ_ERR_INPUT) : RQ_OK;
}

/* `--set PATH=VALUE` of the command line.  The diagnostics of the argument
 * (its path, its value, and later the path's resolution when the study
 * loads) carry the argument itself as their "file" with no line, so they
 * read "--set PATH=VALUE: error: ...".  VALUE is evaluated in the scope of
 * the study as the file gives it (its params, overridden by nothing), like
 * the values of a sweep; the study document is loaded for that with the
 * session's overrides put aside, so the extra load applies none of them. */
rq_status rq_session_set_override_arg(rq_session *s, const char *study_path, const char *arg, double *value)
{
    const char *label = rq_sprintf(s, "--set %s", arg);
    if (!label) return RQ_ERR_NOMEM;
    rq_span sp = {{label, 0, 0}, {label, 0, 0}};
    const char *eq = strchr(arg, '=');
    if (!eq || eq == arg || !eq[1]) {
        rq_diag *d = rq_error(s, sp, "override-arg", "expected PATH=VALUE, e.g. device.msa_fl.m_b=20");
        (void)d;
        return RQ_ERR_INPUT;
    }
    const char *path = rq_sstrndup(s, arg, (size_t)(eq - arg)), *text = eq + 1;
    if (!path) return RQ_ERR_NOMEM;
    for (ovr_sym *o = s->ovr ? s->ovr->syms : NULL; o; o = o->next)
        if (!strcmp(o->path, path)) {
            rq_diag *d = rq_error(s, sp, "duplicate", "'%s' is set twice", path);
            if (o->origin.start.file) rq_diag_note(s, d, "first by %s", o->origin.start.file);
            return RQ_ERR_INPUT;
        }
    if (!is_ident_path(path) || !strchr(path, '.')) {
        rq_diag *d = rq_error(s, sp, "override-path", "malformed parameter path '%s'", path);
        rq_diag_note(s, d, "a path is ROLE.NAME, e.g. study.f_target, device.msa_fl.m_b, occupant.m1, plant.damping.modal");
        return RQ_ERR_INPUT;
    }
    struct rq_ovr_table *keep = s->ovr;
    s->ovr = NULL;
    int errors = rq_session_error_count(s);
    rq_doc *doc = rq_doc_load(s, study_path, "study", NULL, NULL, rq_nospan);
    s->ovr = keep;
    if (!doc) return s->oom ? RQ_ERR_NOMEM : RQ_ERR_INPUT;
    double v;
    if (rq_eval_text(s, doc->scope, text, sp, &v) != 0 || rq_session_error_count(s) != errors)
        return s->oom ? RQ_ERR_NOMEM : RQ_ERR_INPUT;
    if (!isfinite(v)) {
        rq_error(s, sp, "override-value", "the value of '%s' must be finite", path);
        return RQ_ERR_INPUT;
    }
    long id = rq_override_add(s, path, v, sp, 0);
    if (id < 0) return s->oom ? RQ_ERR_NOMEM : RQ_ERR_INPUT;
    ovr_sym *o = sym_by_id(s, id);
    if (o && !(o->expr = rq_sstrdup(s, text))) return RQ_ERR_NOMEM;
    if (value) *value = v;
    return RQ_OK;
}

int rq_session_check_overrides(rq_session *s)
{
    int bad = 0;
    for (ovr_sym *o = s->ovr ? s->ovr->syms : NULL; o; o = o->next)
        if (!o->applied) {
            rq_error(s, o->origin, "override-unused", "'%s' was not applied: no document loaded names it", o->path);
            bad++;
        }
    return bad;
}

static ovr_res *res_add(rq_session *s, ovr_sym *o, const rq_node *ref, long occurrence, int defer, const char *rest,
                        int fields_ok, const char *what)
{
    struct rq_ovr_table *t = s->ovr;
    ovr_res *r = rq_salloc(s, sizeof *r);
    if (!r) return NULL;
    if (ref) {
        r->ref_file = ref->span.start.file;
        r->ref_line = ref->span.start.line;
        r->ref_col = ref->span.start.col;
    } else {
        r->root = 1;
    }
    r->occurrence = occurrence;
    r->defer = defer;
    r->rest = rest;
    r->fields_ok = fields_ok;
    r->what = what;
    r->sym = o;
    *t->restail = r;
    t->restail = &r->next;
    return r;
}

static void suggest_list(rq_session *s, rq_diag *d, const char *word, const char **cands, size_t n, const char *what)
{
    if (!d) return;
    const char *best = rq_suggest(word, cands, n);
    if (best) {
        rq_diag_note(s, d, "did you mean '%s'?", best);
        return;
    }
    char buf[320];
    size_t off = 0;
    for (size_t i = 0; i < n && off < sizeof buf - 40; i++)
        off += (size_t)snprintf(buf + off, sizeof buf - off, "%s%s", i ? ", " : "", cands[i]);
    if (n) rq_diag_note(s, d, "%s: %s", what, buf);
}

/* Device entries of every configuration (compose reuses the same nodes). */
static int resolve_devices(rq_session *s, ovr_sym *o, const rq_doc *doc, const char *rest)
{
    const rq_node *confs = rq_map_get(doc->root, "configurations");
    const char *dot = strrchr(rest, '.');
    if (!dot) {
        rq_diag *d = rq_error(s, o->origin, "override-path", "'%s' names no parameter: write device.NAME.PARAM", o->path);
        (void)d;
        return 1;
    }
    const char *pat = rq_sstrndup(s, rest, (size_t)(dot - rest));
    const char *param = dot + 1;
    const char *names[256];
    size_t nn = 0, hits = 0;
    for (size_t c = 0; confs && c < confs->n; c++) {
        const rq_node *devs = rq_map_get(confs->pairs[c].val, "devices");
        for (size_t k = 0; devs && k < devs->n; k++) {
            const rq_node *nm = rq_map_get(devs->items[k], "name");
            const rq_node *use = rq_map_get(devs->items[k], "use");
            if (!nm || !use) continue;
            if (nn < 256) names[nn++] = nm->text;
            if (!pat || fnmatch(pat, nm->text, 0) != 0) continue;
            if (!res_add(s, o, use, -1, DEFER_NONE, param, 0, rq_sprintf(s, "device '%s'", nm->text))) return 1;
            hits++;
        }
    }
    if (!hits) {
        rq_diag *d = rq_error(s, o->origin, "override-path", "no device named '%s' in the study's configurations",
                              pat ? pat : rest);
        suggest_list(s, d, pat ? pat : rest, names, nn, "devices");
        return 1;
    }
    return 0;
}

/* Paths of the top-level study. */
static int resolve_root(rq_session *s, ovr_sym *o, const rq_doc *doc)
{
    static const char *const roles[] = {"study", "loads", "seatmap", "plant", "device", "occupant", "seat"};
    const char *dot = strchr(o->path, '.');
    size_t n = (size_t)(dot - o->path);
    const char *rest = dot + 1;
    size_t r = 0;
    while (r < 7 && !(strlen(roles[r]) == n && !strncmp(roles[r], o->path, n))) r++;
    if (r == 7) {
        char word[64];
        snprintf(word, sizeof word, "%.*s", (int)(n < 60 ? n : 60), o->path);
        rq_diag *d = rq_error(s, o->origin, "override-path", "unknown document role '%s' in '%s'", word, o->path);
        suggest_list(s, d, word, (const char **)roles, 7, "roles");
        return 1;
    }
    if (strcmp(doc->kind, "study") != 0) {
        rq_error(s, o->origin, "override-path", "'%s' needs a study; the file loaded is a %s", o->path, doc->kind);
        return 1;
    }
    switch (r) {
    case 0: return res_add(s, o, NULL, -1, DEFER_NONE, rest, 1, "the study") ? 0 : 1;
    case 1:
    case 2: {
        const rq_node *ref = rq_map_get(doc->root, roles[r]);
        return res_add(s, o, ref, -1, DEFER_NONE, rest, 1, r == 1 ? "the loads" : "the seat map") ? 0 : 1;
    }
    case 3: {
        const rq_node *ref = rq_map_get(doc->root, "plant");
        if (!strncmp(rest, "network.", 8))
            return res_add(s, o, ref, -1, DEFER_PLANT, rest + 8, 0, "the plant's network") ? 0 : 1;
        return res_add(s, o, ref, -1, DEFER_NONE, rest, 1, "the plant") ? 0 : 1;
    }
    case 4: return resolve_devices(s, o, doc, rest);
    default: return res_add(s, o, rq_map_get(doc->root, "seatmap"), -1, DEFER_SEATMAP, o->path, 0, "") ? 0 : 1;
    }
}

/* occupant.P, seat.P, seat.SEAT.occupant.P, seat.SEAT.seat.P against the
 * seat map just loaded. */
static int resolve_seatmap(rq_session *s, ovr_sym *o, const rq_doc *sm, const char *path)
{
    const rq_node *seats = rq_map_get(sm->root, "seats");
    const char *which, *param, *seatname = NULL;
    size_t seatlen = 0;
    if (!strncmp(path, "occupant.", 9)) {
        which = "occupant";
        param = path + 9;
    } else {
        const char *after = path + 5, *dot = strchr(after, '.');
        which = "seat";
        param = after;
        if (dot && (!strncmp(dot + 1, "occupant.", 9) || !strncmp(dot + 1, "seat.", 5))) {
            seatname = after;
            seatlen = (size_t)(dot - after);
            which = !strncmp(dot + 1, "occupant.", 9) ? "occupant" : "seat";
            param = dot + 1 + strlen(which) + 1;
        }
    }
    if (strchr(param, '.')) {
        rq_error(s, o->origin, "override-path", "'%s': a seat or occupant override names one parameter", o->path);
        return 1;
    }
    const rq_node *dflt = rq_map_get(sm->root, which);
    const rq_node *dflt_use = dflt ? rq_map_get(dflt, "use") : NULL;
    if (!seatname) {
        int hits = 0;
        if (dflt_use && res_add(s, o, dflt_use, -1, DEFER_NONE, param, 0, rq_sprintf(s, "the %s network", which)))
            hits++;
        for (size_t i = 0; seats && i < seats->n; i++) {
            const rq_node *own = rq_map_get(seats->items[i], which);
            if (!own) continue;
            const rq_node *nm = rq_map_get(seats->items[i], "name");
            if (res_add(s, o, rq_map_get(own, "use"), -1, DEFER_NONE, param, 0,
                        rq_sprintf(s, "the %s of seat '%s'", which, nm->text)))
                hits++;
        }
        if (!hits) {
            rq_error(s, o->origin, "override-path", "'%s': the seat map has no %s", o->path, which);
            return 1;
        }
        return 0;
    }
    long rank = 0;
    const char *names[256];
    size_t nn = 0;
    for (size_t i = 0; seats && i < seats->n; i++) {
        const rq_node *nm = rq_map_get(seats->items[i], "name");
        const rq_node *own = rq_map_get(seats->items[i], which);
        if (nn < 256) names[nn++] = nm->text;
        if (strlen(nm->text) == seatlen && !strncmp(nm->text, seatname, seatlen)) {
            const char *what = rq_sprintf(s, "the %s of seat '%s'", which, nm->text);
            if (own) return res_add(s, o, rq_map_get(own, "use"), -1, DEFER_NONE, param, 0, what) ? 0 : 1;
            if (!dflt_use) {
                rq_error(s, o->origin, "override-path", "seat '%s' has no %s", nm->text, which);
                return 1;
            }
            return res_add(s, o, dflt_use, rank, DEFER_NONE, param, 0, what) ? 0 : 1;
        }
        if (!own) rank++;
    }
    char word[128];
    snprintf(word, sizeof word, "%.*s", (int)(seatlen < 120 ? seatlen : 120), seatname);
    rq_diag *d = rq_error(s, o->origin, "override-path", "the seat map has no seat '%s'", word);
    suggest_list(s, d, word, names, nn, "seats");
    return 1;
}

static int resolve_plant(rq_session *s, ovr_sym *o, const rq_doc *pd, const char *param)
{
    const rq_node *net = rq_map_get(rq_map_get(pd->root, "source"), "network");
    if (!net) {
        rq_error(s, o->origin, "override-path", "'%s': the plant is not a network plant", o->path);
        return 1;
    }
    return res_add(s, o, net, -1, DEFER_NONE, param, 0, "the plant's network") ? 0 : 1;
}

static rq_node *number_node(rq_session *s, double v, rq_span origin)
{
    rq_node *n = rq_salloc(s, sizeof *n);
    if (!n) return NULL;
    n->type = RQ_FLOAT;
    n->span = origin;
    n->text = rq_sprintf(s, "%.17g", v);
    n->len = n->text ? strlen(n->text) : 0;
    n->finite = 1;
    n->num = v;
    if (v == floor(v) && fabs(v) < 9e15) {
        n->type = RQ_INT;
        n->ival = (long long)v;
    }
    return n->text ? n : NULL;
}

/* Copy of tree n with the scalar at the dotted path replaced by value (NULL
 * when the path does not lead to a scalar; *why says what it found). */
static const rq_node *replace_field(rq_session *s, const rq_node *n, const char *path, const rq_node *value,
                                    const rq_node **found, const char **why)
{
    const char *dot = strchr(path, '.');
    size_t len = dot ? (size_t)(dot - path) : strlen(path);
    rq_node *copy = rq_salloc(s, sizeof *copy);
    if (!copy) return NULL;
    *copy = *n;
    const rq_node **slot = NULL;
    if (n->type == RQ_MAP) {
        copy->pairs = rq_salloc(s, (n->n + 1) * sizeof *copy->pairs);
        if (!copy->pairs) return NULL;
        memcpy(copy->pairs, n->pairs, n->n * sizeof *n->pairs);
        for (size_t i = 0; i < n->n; i++)
            if (strlen(n->pairs[i].key->text) == len && !strncmp(n->pairs[i].key->text, path, len))
                slot = (const rq_node **)&copy->pairs[i].val;
    } else if (n->type == RQ_SEQ) {
        char *end;
        unsigned long k = strtoul(path, &end, 10);
        if (end == path + len && k < n->n) {
            copy->items = rq_salloc(s, (n->n + 1) * sizeof *copy->items);
            if (!copy->items) return NULL;
            memcpy(copy->items, n->items, n->n * sizeof *n->items);
            slot = (const rq_node **)&copy->items[k];
        }
    }
    if (!slot) {
        *why = "absent";
        return NULL;
    }
    if (!dot) {
        *found = *slot;
        if ((*slot)->type != RQ_INT && (*slot)->type != RQ_FLOAT && (*slot)->type != RQ_STR) {
            *why = rq_type_phrase(*slot);
            return NULL;
        }
        *slot = value;
        return copy;
    }
    const rq_node *sub = replace_field(s, *slot, dot + 1, value, found, why);
    if (!sub) return NULL;
    *slot = sub;
    return copy;
}

static int apply_one(rq_session *s, ovr_res *r, rq_doc *doc)
{
    ovr_sym *o = r->sym;
    const char *name = r->rest;
    rq_node *val = number_node(s, o->value, o->origin);
    if (!val) return 1;
    if (!strchr(name, '.')) {
        double v;
        if (o->probe) {
            const char *all[512];
            size_t na = rq_scope_names(doc->scope, all, 512), have = 0;
            for (size_t i = 0; i < na; i++) have |= !strcmp(all[i], name);
            if (have) {
                if (rq_scope_get(s, doc->scope, name, &v) != 0) return 1;
                o->probed = v;
                o->has_probed = 1;
                o->applied++;
                return 0;
            }
        } else if (rq_scope_set(doc->scope, name, val) == 0) {
            o->applied++;
            return 0;
        }
    }
    if (r->fields_ok) {
        const rq_node *found = NULL;
        const char *why = "absent";
        const rq_node *root = replace_field(s, doc->root, name, val, &found, &why);
        if (root) {
            if (o->probe) {
                double v;
                if (rq_eval(s, doc->scope, found, &v) != 0) return 1;
                o->probed = v;
                o->has_probed = 1;
            } else {
                doc->root = root;
            }
            o->applied++;
            return 0;
        }
        if (strcmp(why, "absent") != 0) {
            rq_diag *d = rq_error(s, o->origin, "override-path", "'%s': field '%s' of %s is %s, not a number",
                                  o->path, name, r->what, why);
            rq_diag_note(s, d, "name a number inside it, e.g. %s.%s", o->path,
                         found && found->type == RQ_MAP && found->n ? found->pairs[0].key->text : "0");
            return 1;
        }
    }
    if (o->reported++) return 1;
    const char *cands[512];
    size_t nc = rq_scope_names(doc->scope, cands, 512);
    rq_diag *d = rq_error(s, o->origin, "override-path", "'%s' is not a parameter%s of %s (%s)", name,
                          r->fields_ok ? " or field" : "", r->what, doc->path);
    suggest_list(s, d, name, cands, nc, "its parameters");
    return 1;
}

/* The params a --set expression named were used (by the command line),
 * though this load never evaluates the expression: no "never used" warning
 * for them.  Names that are not params (pi, sqrt) are skipped. */
static void mark_used(rq_session *s, rq_doc *doc, const char *expr)
{
    for (const char *p = expr; *p;) {
        if (!((*p >= 'a' && *p <= 'z') || (*p >= 'A' && *p <= 'Z') || *p == '_')) {
            p++;
            continue;
        }
        const char *q = p;
        while ((*q >= 'a' && *q <= 'z') || (*q >= 'A' && *q <= 'Z') || (*q >= '0' && *q <= '9') || *q == '_') q++;
        char name[128];
        double v;
        if ((size_t)(q - p) < sizeof name) {
            snprintf(name, sizeof name, "%.*s", (int)(q - p), p);
            const char *all[512];
            size_t na = rq_scope_names(doc->scope, all, 512);
            for (size_t i = 0; i < na; i++)
                if (!strcmp(all[i], name)) {
                    (void)rq_scope_get(s, doc->scope, name, &v);
                    break;
                }
        }
        p = q;
    }
}

int rq_override_apply(rq_session *s, rq_doc *doc, rq_span from)
{
    struct rq_ovr_table *t = s->ovr;
    int bad = 0;
    int top = s->include_depth == 0 && !from.start.file;
    if (top && !t->root_done) {
        t->root_done = 1;
        for (ovr_sym *o = t->syms; o; o = o->next) {
            bad += resolve_root(s, o, doc);
            if (o->expr) mark_used(s, doc, o->expr);
        }
    }
    for (ovr_res *r = t->res; r; r = r->next) {
        int match = r->root ? top
                            : from.start.file && from.start.line == r->ref_line && from.start.col == r->ref_col &&
                                  !strcmp(from.start.file, r->ref_file);
        if (!match) continue;
        long k = r->seen++;
        if (r->occurrence >= 0 && k != r->occurrence) continue;
        if (r->defer == DEFER_SEATMAP) {
            if (k == 0) bad += resolve_seatmap(s, r->sym, doc, r->rest);
        } else if (r->defer == DEFER_PLANT) {
            if (k == 0) bad += resolve_plant(s, r->sym, doc, r->rest);
        } else {
            bad += apply_one(s, r, doc);
        }
    }
    return bad;
}
