/*
 * info.c — `rideq info FILE`: what a document of any kind offers to the
 * documents that use it, so that a user can write the next file without
 * reading this one's source:
 *
 *   plant    its form, order (states), inputs and outputs (the channels a
 *            study attaches devices and loads to) with their quantities
 *   network  its ports, nodes, params (evaluated), outputs, states and a
 *            summary of the modes with the ports held fixed
 *   seatmap  the seats (role, floor channel, position), the seat and
 *            occupant networks and the rating point
 *   loads    the harmonics: frequency and the channels they force
 *   study    the plant, loads and seat map it references, its params, its
 *            configurations with their devices (the network each uses and
 *            the plant channels it attaches to) and its seats
 *
 * The document is loaded, validated and resolved as `rideq check` does (a
 * plant, network or study is also compiled), so that what info prints is
 * what a run would use: params are shown evaluated.  The description is
 * built once as a small tree in the session's arena and rendered either as
 * text or as JSON (schemas/info.schema.json).
 */
#include <stdio.h>
#include <string.h>

#include "net.h"
#include "studyc.h"

/* ---- the tree ----------------------------------------------------------------- */

typedef enum { I_OBJ, I_ARR, I_STR, I_NUM, I_INT, I_BOOL, I_NULL } itype;

typedef struct inode {
    itype type;
    const char *key; /* member name; NULL in an array */
    const char *str;
    double num;
    long long i;
    struct inode *first, *last, *next;
    size_t n;
    int only; /* 0: in both renderings, 1: JSON only, 2: text only */
} inode;

typedef struct ictx {
    rq_session *s;
    int oom;
} ictx;

static inode *add(ictx *c, inode *parent, const char *key, itype t)
{
    inode *n = rq_salloc(c->s, sizeof *n);
    if (!n) {
        c->oom = 1;
        return NULL;
    }
    memset(n, 0, sizeof *n);
    n->type = t;
    n->key = key;
    if (parent) {
        if (parent->last) parent->last->next = n;
        else parent->first = n;
        parent->last = n;
        parent->n++;
    }
    return n;
}

static void add_str(ictx *c, inode *p, const char *key, const char *v)
{
    if (!v) {
        add(c, p, key, I_NULL);
        return;
    }
    inode *n = add(c, p, key, I_STR);
    if (n) n->str = v;
}

static void add_num(ictx *c, inode *p, const char *key, double v)
{
    inode *n = add(c, p, key, I_NUM);
    if (n) n->num = v;
}

static void add_int(ictx *c, inode *p, const char *key, long long v)
{
    inode *n = add(c, p, key, I_INT);
    if (n) n->i = v;
}

static void add_bool(ictx *c, inode *p, const char *key, int v)
{
    inode *n = add(c, p, key, I_BOOL);
    if (n) n->i = v != 0;
}

/* A document's text field: the first sentence (or line), for a summary. */
static const char *summary(ictx *c, const rq_node *doc)
{
    if (!doc || doc->type != RQ_STR) return NULL;
    const char *t = doc->text;
    while (*t == ' ' || *t == '\n') t++;
    size_t n = 0;
    while (t[n] && t[n] != '\n' && !(t[n] == '.' && (t[n + 1] == ' ' || t[n + 1] == '\n' || !t[n + 1]))) n++;
    char *out = rq_salloc(c->s, n + 1);
    if (!out) return NULL;
    memcpy(out, t, n);
    out[n] = '\0';
    return out;
}

/* A scalar node as a string (its text), or NULL. */
static const char *text_of(const rq_node *n)
{
    return n && n->type != RQ_MAP && n->type != RQ_SEQ ? n->text : NULL;
}

/* The params of a scope, evaluated, as an object. */
static void add_params(ictx *c, inode *p, rq_scope *sc)
{
    inode *o = add(c, p, "params", I_OBJ);
    if (!o || !sc) return;
    const char *names[512];
    size_t n = rq_scope_names(sc, names, sizeof names / sizeof names[0]);
    for (size_t k = 0; k < n; k++) {
        double v;
        if (rq_scope_get(c->s, sc, names[k], &v) == 0) add_num(c, o, names[k], v);
        else add(c, o, names[k], I_NULL);
    }
}

/* The keys of a mapping as an array of strings. */
static void add_keys(ictx *c, inode *p, const char *key, const rq_node *map)
{
    inode *a = add(c, p, key, I_ARR);
    for (size_t k = 0; a && map && map->type == RQ_MAP && k < map->n; k++) add_str(c, a, NULL, map->pairs[k].key->text);
}

/* A sequence of scalars as an array of strings. */
static void add_seq(ictx *c, inode *p, const char *key, const rq_node *seq)
{
    inode *a = add(c, p, key, I_ARR);
    for (size_t k = 0; a && seq && seq->type == RQ_SEQ && k < seq->n; k++) add_str(c, a, NULL, text_of(seq->items[k]));
}

/* ---- per kind ------------------------------------------------------------------ */

static const char *quantity_name(int order)
{
    return order == 0 ? "displacement" : order == 1 ? "velocity" : "acceleration";
}

static int describe_plant(ictx *c, inode *root, const rq_doc *doc)
{
    rq_plant *p = NULL;
    if (rq_plant_from_doc(c->s, doc, &p) != RQ_OK) return -1;
    static const char *const forms[] = {"statespace", "structural", "modal", "sparse"};
    const rq_node *src = rq_map_get(doc->root, "source");
    add_str(c, root, "source", src && src->type == RQ_MAP && src->n ? src->pairs[0].key->text : NULL);
    add_str(c, root, "form", forms[p->form]);
    size_t states = p->form == RQ_PLANT_SS ? p->n : 2 * p->n;
    add_int(c, root, "states", (long long)states);
    if (p->form != RQ_PLANT_SS) add_int(c, root, p->form == RQ_PLANT_MODAL ? "modes" : "dofs", (long long)p->n);
    if (p->form == RQ_PLANT_MODAL) { /* the truncation check (docs/theory.md, "Residual flexibility") */
        const rq_node *mod = rq_map_get(src, "modal");
        inode *t = add(c, root, "truncation", I_OBJ);
        add_num(c, t, "highest_mode_hz", rq_plant_highest_mode_hz(p));
        add_str(c, t, "residual", !p->Rf ? "none" : rq_map_get(mod, "static") ? "computed" : "given");
        if (p->Gs) {
            inode *sh = add(c, t, "static_share", I_OBJ);
            for (size_t k = 0; sh && k < p->m; k++)
                add_num(c, sh, rq_sstrdup(c->s, p->in_name[k]), rq_plant_static_share(p, k));
        }
    }
    inode *in = add(c, root, "inputs", I_ARR);
    for (size_t k = 0; in && k < p->m; k++) add_str(c, in, NULL, rq_sstrdup(c->s, p->in_name[k]));
    inode *out = add(c, root, "outputs", I_ARR);
    for (size_t k = 0; out && k < p->p; k++) {
        inode *o = add(c, out, NULL, I_OBJ);
        add_str(c, o, "name", rq_sstrdup(c->s, p->out_name[k]));
        add_str(c, o, "quantity", quantity_name(p->out_order ? p->out_order[k] : 0));
    }
    /* the ports: channels that are both an input and an output, where
     * devices and seats attach */
    inode *ports = add(c, root, "ports", I_ARR);
    for (size_t k = 0; ports && k < p->m; k++) {
        size_t o;
        if (rq_plant_find_port(p, p->in_name[k], &o) >= 0) add_str(c, ports, NULL, rq_sstrdup(c->s, p->in_name[k]));
    }
    if (ports && ports->n == p->m && p->m == p->p) { /* text: not the same list three times */
        ports->only = 1;
        inode *t = add(c, root, "ports", I_STR);
        if (t) {
            t->str = "every channel (each input has the output of the same name)";
            t->only = 2;
        }
    }
    add_params(c, root, doc->scope);
    rq_plant_free(p);
    return 0;
}

static int describe_network(ictx *c, inode *root, const rq_doc *doc)
{
    rq_scope_eval_all(c->s, doc->scope);
    if (rq_session_error_count(c->s)) return -1;
    rq_network *net = rq_net_compile_doc(c->s, doc);
    if (!net || rq_session_error_count(c->s)) {
        rq_network_free(net);
        return -1;
    }
    add_str(c, root, "space", rq_network_is_3d(net) ? "3d" : "1d");
    inode *ports = add(c, root, "ports", I_ARR);
    for (size_t k = 0; ports && k < rq_network_port_count(net); k++)
        add_str(c, ports, NULL, rq_sstrdup(c->s, rq_network_port_label(net, k)));
    add_keys(c, root, "nodes", rq_map_get(doc->root, "nodes"));
    const rq_node *el = rq_map_get(doc->root, "elements");
    add_int(c, root, "elements", el && el->type == RQ_SEQ ? (long long)el->n : 0);
    add_params(c, root, doc->scope);
    inode *outs = add(c, root, "outputs", I_ARR);
    for (size_t k = 0; outs && k < rq_network_output_count(net); k++) {
        inode *o = add(c, outs, NULL, I_OBJ);
        add_str(c, o, "name", rq_sstrdup(c->s, rq_network_output_name(net, k)));
        add_str(c, o, "quantity", rq_net_quantity_name(rq_network_output_quantity(net, k)));
    }
    rq_statespace_view ss;
    rq_network_statespace(net, &ss);
    add_int(c, root, "dofs", (long long)rq_network_dof_count(net));
    add_int(c, root, "states", (long long)ss.nx);
    const rq_net_mode *modes;
    const double *real;
    size_t nm = rq_network_modes(net, &modes), nr = rq_network_real_poles(net, &real);
    inode *m = add(c, root, "modes", I_OBJ);
    add_int(c, m, "count", (long long)nm);
    if (nm) {
        double lo = modes[0].frequency_hz, hi = lo;
        for (size_t k = 1; k < nm; k++) {
            if (modes[k].frequency_hz < lo) lo = modes[k].frequency_hz;
            if (modes[k].frequency_hz > hi) hi = modes[k].frequency_hz;
        }
        add_num(c, m, "lowest_hz", lo);
        add_num(c, m, "highest_hz", hi);
    } else {
        add(c, m, "lowest_hz", I_NULL);
        add(c, m, "highest_hz", I_NULL);
    }
    add_int(c, m, "real_poles", (long long)nr);
    add_int(c, m, "rigid_body_modes", (long long)rq_network_rigid_body_modes(net));
    rq_network_free(net);
    return 0;
}

/* A network reference {use: FILE, ...} as {use, and the given keys}. */
static void add_ref(ictx *c, inode *p, const char *key, const rq_node *ref, const char *const *fields)
{
    if (!ref) return;
    inode *o = add(c, p, key, I_OBJ);
    add_str(c, o, "use", text_of(rq_map_get(ref, "use")));
    for (size_t k = 0; fields && fields[k]; k++) {
        const rq_node *v = rq_map_get(ref, fields[k]);
        if (v && v->type == RQ_SEQ) add_seq(c, o, fields[k], v);
        else if (v) add_str(c, o, fields[k], text_of(v));
    }
}

static void seat_list(ictx *c, inode *root, const rq_doc *doc)
{
    static const char *const seat_f[] = {"floor", "surface", NULL};
    static const char *const occ_f[] = {"port", NULL};
    static const char *const rate_f[] = {"node", "posture", "location", "axes", NULL};
    add_ref(c, root, "seat", rq_map_get(doc->root, "seat"), seat_f);
    add_ref(c, root, "occupant", rq_map_get(doc->root, "occupant"), occ_f);
    const rq_node *rating = rq_map_get(doc->root, "rating");
    if (rating) {
        inode *r = add(c, root, "rating", I_OBJ);
        for (size_t k = 0; rate_f[k]; k++) {
            const rq_node *v = rq_map_get(rating, rate_f[k]);
            if (v && v->type == RQ_SEQ) add_seq(c, r, rate_f[k], v);
            else if (v) add_str(c, r, rate_f[k], text_of(v));
        }
    }
    const rq_node *seats = rq_map_get(doc->root, "seats");
    inode *a = add(c, root, "seats", I_ARR);
    for (size_t k = 0; a && seats && seats->type == RQ_SEQ && k < seats->n; k++) {
        const rq_node *st = seats->items[k];
        inode *o = add(c, a, NULL, I_OBJ);
        add_str(c, o, "name", text_of(rq_map_get(st, "name")));
        const rq_node *role = rq_map_get(st, "role");
        add_str(c, o, "role", role ? text_of(role) : "passenger");
        add_str(c, o, "floor", text_of(rq_map_get(st, "floor")));
        const rq_node *at = rq_map_get(st, "at");
        inode *ar = at && at->type == RQ_SEQ ? add(c, o, "at", I_ARR) : NULL;
        for (size_t j = 0; ar && j < at->n; j++) {
            double v;
            if (rq_eval(c->s, doc->scope, at->items[j], &v) == 0) add_num(c, ar, NULL, v);
        }
        /* a seat of its own network or occupant */
        const rq_node *sn = rq_map_get(st, "seat"), *on = rq_map_get(st, "occupant");
        if (sn) add_str(c, o, "seat", text_of(rq_map_get(sn, "use")));
        if (on) add_str(c, o, "occupant", on->type == RQ_MAP ? text_of(rq_map_get(on, "use")) : text_of(on));
    }
}

static int describe_seatmap(ictx *c, inode *root, const rq_doc *doc)
{
    rq_scope_eval_all(c->s, doc->scope);
    if (rq_session_error_count(c->s)) return -1;
    seat_list(c, root, doc);
    add_params(c, root, doc->scope);
    return rq_session_error_count(c->s) ? -1 : 0;
}

static int describe_loads(ictx *c, inode *root, const rq_doc *doc)
{
    rq_scope_eval_all(c->s, doc->scope);
    if (rq_session_error_count(c->s)) return -1;
    const rq_node *h = rq_map_get(doc->root, "harmonics");
    inode *a = add(c, root, "harmonics", I_ARR);
    for (size_t k = 0; a && h && h->type == RQ_SEQ && k < h->n; k++) {
        const rq_node *hk = h->items[k];
        inode *o = add(c, a, NULL, I_OBJ);
        add_str(c, o, "name", text_of(rq_map_get(hk, "name")));
        double f;
        const rq_node *fn = rq_map_get(hk, "frequency");
        if (fn && rq_eval(c->s, doc->scope, fn, &f) == 0) add_num(c, o, "frequency_hz", f);
        else add(c, o, "frequency_hz", I_NULL);
        add_keys(c, o, "forces", rq_map_get(hk, "forces"));
    }
    add_params(c, root, doc->scope);
    return rq_session_error_count(c->s) ? -1 : 0;
}

/* kind: criteria (docs/criteria.md): checked as a study would use it, then
 * the unit and per class the number of harmonic-order and band limits. */
static int describe_criteria(ictx *c, inode *root, const rq_doc *doc)
{
    if (rq_kind_check_criteria(c->s, doc) != 0 || rq_session_error_count(c->s)) return -1;
    add_str(c, root, "unit", text_of(rq_map_get(doc->root, "unit")));
    const rq_node *cls = rq_map_get(doc->root, "classes");
    inode *o = add(c, root, "classes", I_OBJ);
    for (size_t k = 0; o && cls && cls->type == RQ_MAP && k < cls->n; k++) {
        const rq_node *hs = rq_map_get(cls->pairs[k].val, "harmonics"), *bs = rq_map_get(cls->pairs[k].val, "bands");
        inode *e = add(c, o, cls->pairs[k].key->text, I_OBJ);
        add_num(c, e, "harmonic_limits", hs ? (double)hs->n : 0);
        add_num(c, e, "band_limits", bs ? (double)bs->n : 0);
    }
    add_params(c, root, doc->scope);
    return rq_session_error_count(c->s) ? -1 : 0;
}

static int describe_study(ictx *c, inode *root, const rq_doc *doc, const char *path)
{
    rq_study *st = NULL;
    /* the whole study, compiled as `rideq run` would, so that what is shown
     * is known to work */
    if (rq_study_load(c->s, path, &st) != RQ_OK) return -1;
    const rq_node *r = doc->root;
    inode *refs = add(c, root, "references", I_OBJ);
    add_str(c, refs, "plant", text_of(rq_map_get(r, "plant")));
    add_str(c, refs, "loads", text_of(rq_map_get(r, "loads")));
    add_str(c, refs, "seatmap", text_of(rq_map_get(r, "seatmap")));
    add_params(c, root, doc->scope);
    add_str(c, root, "baseline", rq_sstrdup(c->s, rq_study_config_name(st, rq_study_baseline(st))));
    const rq_node *confs = rq_map_get(r, "configurations");
    inode *ca = add(c, root, "configurations", I_ARR);
    for (size_t k = 0; ca && confs && confs->type == RQ_MAP && k < confs->n; k++) {
        const rq_node *cf = confs->pairs[k].val;
        inode *o = add(c, ca, NULL, I_OBJ);
        add_str(c, o, "name", confs->pairs[k].key->text);
        const rq_node *comp = rq_map_get(cf, "compose");
        if (comp) add_seq(c, o, "compose", comp);
        const rq_node *devs = rq_map_get(cf, "devices");
        inode *da = add(c, o, "devices", I_ARR);
        for (size_t j = 0; da && devs && devs->type == RQ_SEQ && j < devs->n; j++) {
            const rq_node *d = devs->items[j];
            inode *dv = add(c, da, NULL, I_OBJ);
            add_str(c, dv, "name", text_of(rq_map_get(d, "name")));
            if (rq_device_is_active(d)) { /* issue 23: the form and the channels */
                static const char *const forms[] = {"statespace", "transfer", "zpk", "frf", "hoc"};
                for (size_t f = 0; f < sizeof forms / sizeof *forms; f++)
                    if (rq_map_get(d, forms[f])) add_str(c, dv, "form", forms[f]);
                const rq_node *sn = rq_map_get(d, "sensors");
                inode *sa = add(c, dv, "sensors", I_ARR);
                for (size_t q = 0; sa && sn && sn->type == RQ_SEQ && q < sn->n; q++) {
                    const rq_node *it = sn->items[q];
                    const rq_node *qn = it->type == RQ_MAP ? rq_map_get(it, "quantity") : NULL;
                    const char *ch = text_of(it->type == RQ_MAP ? rq_map_get(it, "channel") : it);
                    add_str(c, sa, NULL, rq_sprintf(c->s, "%s (%s)", ch ? ch : "?", qn ? qn->text : "displacement"));
                }
                add_seq(c, dv, "actuators", rq_map_get(d, "actuators"));
                continue;
            }
            add_str(c, dv, "use", text_of(rq_map_get(d, "use")));
            const rq_node *at = rq_map_get(d, "attach");
            inode *ao = add(c, dv, "attach", I_OBJ);
            for (size_t q = 0; ao && at && at->type == RQ_MAP && q < at->n; q++)
                add_str(c, ao, at->pairs[q].key->text, text_of(at->pairs[q].val));
        }
    }
    /* the seats the study rates, from its seat map */
    const rq_node *smn = rq_map_get(r, "seatmap");
    rq_doc *sm = smn && smn->type == RQ_STR ? rq_doc_load(c->s, smn->text, "seatmap", NULL, NULL, smn->span) : NULL;
    if (sm) seat_list(c, root, sm);
    inode *b = add(c, root, "batch", I_OBJ);
    add_bool(c, b, "sweep", rq_map_get(r, "sweep") != NULL);
    add_bool(c, b, "population", rq_map_get(r, "population") != NULL);
    add_bool(c, b, "optimize", rq_map_get(r, "optimize") != NULL);
    add_int(c, root, "harmonics", (long long)rq_study_harmonic_count(st));
    rq_study_free(st);
    return rq_session_error_count(c->s) ? -1 : 0;
}

/* ---- rendering --------------------------------------------------------------------- */

static void json_node(rq_jsonw *w, const inode *n)
{
    if (n->only == 2) return;
    if (n->key) rq_jsonw_key(w, n->key);
    switch (n->type) {
    case I_OBJ:
        rq_jsonw_obj_begin(w);
        for (const inode *k = n->first; k; k = k->next) json_node(w, k);
        rq_jsonw_obj_end(w);
        break;
    case I_ARR: {
        int flat = 1;
        for (const inode *k = n->first; k; k = k->next) flat &= k->type != I_OBJ && k->type != I_ARR;
        rq_jsonw_arr_begin(w, flat);
        for (const inode *k = n->first; k; k = k->next) json_node(w, k);
        rq_jsonw_arr_end(w);
        break;
    }
    case I_STR: rq_jsonw_str(w, n->str); break;
    case I_NUM: rq_jsonw_num(w, n->num); break;
    case I_INT: rq_jsonw_int(w, n->i); break;
    case I_BOOL: rq_jsonw_bool(w, (int)n->i); break;
    case I_NULL: rq_jsonw_null(w); break;
    }
}

static void text_scalar(FILE *out, const inode *n)
{
    switch (n->type) {
    case I_STR: fputs(n->str, out); break;
    case I_NUM: fprintf(out, "%.15g", n->num); break;
    case I_INT: fprintf(out, "%lld", n->i); break;
    case I_BOOL: fputs(n->i ? "yes" : "no", out); break;
    case I_NULL: fputs("-", out); break;
    default: break;
    }
}

/* an object on one line: "name: a, use: b, attach: {A: x, B: y}" */
static void text_inline(FILE *out, const inode *n)
{
    if (n->type == I_OBJ || n->type == I_ARR) {
        int obj = n->type == I_OBJ;
        fputc(obj ? '{' : '[', out);
        for (const inode *k = n->first; k; k = k->next) {
            if (k != n->first) fputs(", ", out);
            if (k->key) fprintf(out, "%s: ", k->key);
            text_inline(out, k);
        }
        fputc(obj ? '}' : ']', out);
    } else {
        text_scalar(out, n);
    }
}

/* Words after a "key (N):" head, wrapped at 100 columns under it. */
typedef struct wrap {
    FILE *out;
    int col, indent;
} wrap;

static void word(wrap *w, const char *text, const char *paren)
{
    int len = (int)strlen(text) + (paren ? (int)strlen(paren) + 3 : 0);
    if (w->col + 1 + len > 100 && w->col > w->indent + 4) {
        fprintf(w->out, "\n%*s", w->indent + 4, "");
        w->col = w->indent + 4;
    } else {
        fputc(' ', w->out);
        w->col++;
    }
    fputs(text, w->out);
    if (paren) fprintf(w->out, " (%s)", paren);
    w->col += len;
}

static const char *scalar_text(const inode *n, char *buf, size_t size)
{
    switch (n->type) {
    case I_STR: return n->str;
    case I_NUM: snprintf(buf, size, "%.15g", n->num); return buf;
    case I_INT: snprintf(buf, size, "%lld", n->i); return buf;
    case I_BOOL: return n->i ? "yes" : "no";
    default: return "-";
    }
}

/* An array of {name, X} pairs: "name (x)" words, or the names alone under
 * "(N, X: x)" when every x is the same.  0 when the array is not one. */
static int text_pairs(FILE *out, const inode *k, int indent)
{
    const inode *first = k->first;
    if (!first || first->type != I_OBJ || first->n != 2) return 0;
    for (const inode *e = first; e; e = e->next)
        if (e->type != I_OBJ || e->n != 2 || e->first->type != I_STR || strcmp(e->first->key, "name") ||
            e->last->type != I_STR || strcmp(e->last->key, first->last->key))
            return 0;
    int same = 1;
    for (const inode *e = first; e; e = e->next) same &= !strcmp(e->last->str, first->last->str);
    int col = indent + (int)strlen(k->key);
    if (same) col += fprintf(out, " (%zu, %s: %s):", k->n, first->last->key, first->last->str);
    else col += fprintf(out, " (%zu):", k->n);
    wrap w = {out, col, indent};
    for (const inode *e = first; e; e = e->next) word(&w, e->first->str, same ? NULL : e->last->str);
    fputc('\n', out);
    return 1;
}

static int is_list_of_objects(const inode *n)
{
    return n->type == I_ARR && n->first && n->first->type == I_OBJ;
}

static void text_node(FILE *out, const inode *n, int indent);

/* One element of a list: "- name: a: x, b: [..]", then its own lists of
 * objects (a configuration's devices) below it. */
static void text_elem(FILE *out, const inode *e, int indent)
{
    fprintf(out, "%*s- ", indent, "");
    if (e->type != I_OBJ) {
        text_inline(out, e);
        fputc('\n', out);
        return;
    }
    const inode *m = e->first;
    int any = 0;
    if (m && m->type == I_STR && !strcmp(m->key, "name")) {
        fputs(m->str, out);
        m = m->next;
        any = 1;
    }
    for (const inode *k = m; k; k = k->next) {
        if (k->only == 1 || is_list_of_objects(k)) continue;
        fputs(any == 1 ? ": " : any ? ", " : "", out);
        any = 2;
        fprintf(out, "%s: ", k->key);
        text_inline(out, k);
    }
    fputc('\n', out);
    for (const inode *k = m; k; k = k->next) {
        if (k->only == 1 || !is_list_of_objects(k)) continue;
        fprintf(out, "%*s%s (%zu):\n", indent + 2, "", k->key, k->n);
        for (const inode *d = k->first; d; d = d->next) text_elem(out, d, indent + 4);
    }
}

static void text_node(FILE *out, const inode *n, int indent)
{
    for (const inode *k = n->first; k; k = k->next) {
        if (k->only == 1) continue;
        fprintf(out, "%*s%s", indent, "", k->key ? k->key : "-");
        if (k->type == I_OBJ) {
            if (!k->first) {
                fputs(": (none)\n", out);
                continue;
            }
            fputs(":\n", out);
            text_node(out, k, indent + 2);
        } else if (k->type == I_ARR) {
            int flat = 1;
            for (const inode *e = k->first; e; e = e->next) flat &= e->type != I_OBJ && e->type != I_ARR;
            if (!k->first) {
                fputs(": (none)\n", out);
            } else if (flat) {
                int col = indent + (int)strlen(k->key) + fprintf(out, " (%zu):", k->n);
                wrap w = {out, col, indent};
                char buf[64];
                for (const inode *e = k->first; e; e = e->next) word(&w, scalar_text(e, buf, sizeof buf), NULL);
                fputc('\n', out);
            } else if (!text_pairs(out, k, indent)) {
                fprintf(out, " (%zu):\n", k->n);
                for (const inode *e = k->first; e; e = e->next) text_elem(out, e, indent + 2);
            }
        } else {
            fputs(": ", out);
            text_scalar(out, k);
            fputc('\n', out);
        }
    }
}

/* ---- the entry point ---------------------------------------------------------------- */

rq_status rq_document_info(rq_session *s, const char *path, int json, FILE *out)
{
    ictx c = {s, 0};
    rq_doc *doc = rq_doc_load(s, path, NULL, NULL, NULL, rq_nospan);
    if (!doc || rq_session_error_count(s)) return s->oom ? RQ_ERR_NOMEM : RQ_ERR_INPUT;
    inode *root = add(&c, NULL, NULL, I_OBJ);
    if (!root) return RQ_ERR_NOMEM;
    add_str(&c, root, "file", path);
    add_str(&c, root, "kind", doc->kind);
    add_str(&c, root, "name", doc->name);
    add_str(&c, root, "summary", summary(&c, rq_map_get(doc->root, "doc")));
    int rc;
    if (!strcmp(doc->kind, "plant")) rc = describe_plant(&c, root, doc);
    else if (!strcmp(doc->kind, "network")) rc = describe_network(&c, root, doc);
    else if (!strcmp(doc->kind, "seatmap")) rc = describe_seatmap(&c, root, doc);
    else if (!strcmp(doc->kind, "loads")) rc = describe_loads(&c, root, doc);
    else if (!strcmp(doc->kind, "study")) rc = describe_study(&c, root, doc, path);
    else if (!strcmp(doc->kind, "criteria")) rc = describe_criteria(&c, root, doc);
    else {
        rq_error(s, rq_nospan, "info-kind", "%s: no description for a '%s' document", path, doc->kind);
        rc = -1;
    }
    if (c.oom || s->oom) return RQ_ERR_NOMEM;
    if (rc != 0 || rq_session_error_count(s)) return RQ_ERR_INPUT;
    if (json) {
        rq_jsonw w;
        rq_jsonw_init(&w, out);
        json_node(&w, root);
        rq_jsonw_end(&w);
        return w.nonfinite ? RQ_ERR_NUMERIC : RQ_OK;
    }
    /* text: a headline, then the fields */
    fprintf(out, "%s %s (%s)\n", doc->kind, doc->name, path);
    inode *body = root->first;
    while (body && body->key && (!strcmp(body->key, "file") || !strcmp(body->key, "kind") || !strcmp(body->key, "name")))
        body = body->next;
    inode view = *root;
    view.first = body;
    text_node(out, &view, 2);
    return RQ_OK;
}
