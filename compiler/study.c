/*
 * study.c — elaborate a `kind: study` with its plant, loads and seat map
 * into a runtime study (runtime/study.h).
 *
 *   plant     compiler/plantc.c
 *   loads     harmonics: frequency, complex amplitude per plant input
 *   seatmap   seats -> seat network (+ occupant network composed onto the
 *             seat's surface node) attached at the seat's floor channels
 *   study     configurations of devices (networks attached to plant
 *             channels), compositions `compose: [a, b]`, the baseline, the
 *             rating settings
 *
 * Every name that refers to something (a plant channel, a device port, a
 * configuration) is checked here with a positioned error and a "did you
 * mean"; the runtime only sees indices.
 */
#include <math.h>
#include <string.h>

#include "front.h"
#include "net.h"
#include "plant.h"
#include "study.h"
#include "studyc.h"

/* An allocation failed: the session reports "out of memory". */
static int nomem(rq_session *s)
{
    s->oom = 1;
    return -1;
}

/* "did you mean" over the plant's input (or output) names */
static void suggest_channel(rq_session *s, rq_diag *d, const rq_plant *pl, const char *name, int inputs)
{
    size_t n = inputs ? pl->m : pl->p;
    const char **c = rq_salloc(s, (n + 1) * sizeof *c);
    if (!c) return;
    for (size_t i = 0; i < n; i++) c[i] = inputs ? pl->in_name[i] : pl->out_name[i];
    rq_diag_suggest(s, d, name, c, n);
}

/* ---- loads ------------------------------------------------------------------ */

static int load_loads(rq_session *s, rq_rt_study *st, const rq_doc *ld)
{
    const rq_node *hs = rq_map_get(ld->root, "harmonics");
    const rq_node *psd = rq_map_get(ld->root, "psd");
    int bad = 0;
    /* random loads (issue 17, compiler/loadsc.c): a spectrum instead of harmonics */
    const rq_node *th = rq_map_get(ld->root, "time_history");
    if (th && (hs || psd)) {
        rq_diag_note(s, rq_error(s, th->span, "loads-kind", "the loads give '%s' and 'time_history:'", hs ? "harmonics:" : "psd:"),
                     "a loads file gives one kind of excitation; rate them in two studies");
        return -1;
    }
    if (th) return rq_loads_time_history(s, st, ld, th);
    if (psd && hs) {
        rq_diag_note(s, rq_error(s, psd->span, "loads-kind", "the loads give both 'harmonics:' and 'psd:'"),
                     "a loads file is either harmonic or random; rate them in two studies");
        return -1;
    }
    if (psd) return rq_loads_psd(s, st, ld, psd);
    if (!hs) {
        rq_error(s, ld->root->span, "loads-kind", "the loads give none of 'harmonics:', 'psd:' and 'time_history:'");
        return -1;
    }
    st->h = rq_calloc(hs->n, sizeof *st->h);
    if (!st->h) return nomem(s);
    st->nh = hs->n;
    for (size_t i = 0; i < hs->n; i++) {
        const rq_node *h = hs->items[i];
        rq_rt_harmonic *rh = &st->h[i];
        const rq_node *fn = rq_map_get(h, "frequency");
        if (rq_eval(s, ld->scope, fn, &rh->f_hz) != 0) {
            bad++;
            continue;
        }
        if (!(rh->f_hz > 0)) {
            rq_error(s, fn->span, "range", "a harmonic frequency must be positive, got %.17g Hz", rh->f_hz);
            bad++;
        } else if (!(rh->f_hz <= RQ_FREQ_MAX_HZ)) {
            rq_error(s, fn->span, "range",
                     "a harmonic frequency of %.17g Hz is beyond %g Hz, the highest frequency rideq evaluates "
                     "(no structural model holds there)",
                     rh->f_hz, RQ_FREQ_MAX_HZ);
            bad++;
        }
        for (size_t j = 0; j < i; j++)
            if (st->h[j].f_hz == rh->f_hz) {
                rq_error(s, fn->span, "duplicate", "two harmonics at %.17g Hz; list each frequency once", rh->f_hz);
                bad++;
            }
        const rq_node *forces = rq_map_get(h, "forces");
        rh->in = rq_malloc(forces->n * sizeof *rh->in);
        rh->amp = rq_malloc(forces->n * sizeof *rh->amp);
        if (!rh->in || !rh->amp) return nomem(s);
        for (size_t k = 0; k < forces->n; k++) {
            const rq_pair *fp = &forces->pairs[k];
            long in = st->plant ? rq_plant_find_input(st->plant, fp->key->text) : 0; /* no plant: `check` */
            if (in < 0) {
                rq_diag *d = rq_error(s, fp->key->span, "unknown-channel", "the plant has no input '%s'", fp->key->text);
                suggest_channel(s, d, st->plant, fp->key->text, 1);
                bad++;
                continue;
            }
            double amp = 0, ph = 0;
            const rq_node *an = fp->val, *pn = NULL;
            if (fp->val->type == RQ_MAP) {
                an = rq_map_get(fp->val, "amplitude");
                pn = rq_map_get(fp->val, "phase");
            }
            if (rq_eval(s, ld->scope, an, &amp) != 0 || (pn && rq_eval(s, ld->scope, pn, &ph) != 0)) {
                bad++;
                continue;
            }
            if (!(fabs(amp) <= RQ_LOAD_MAX)) {
                rq_error(s, an->span, "range",
                         "a load amplitude of %.17g is beyond %g (N or N m): the squares of the accelerations "
                         "it causes would overflow the ISO rating",
                         amp, RQ_LOAD_MAX);
                bad++;
                continue;
            }
            if (!(fabs(ph) <= RQ_PHASE_MAX_DEG)) {
                rq_error(s, pn->span, "range",
                         "a phase of %.17g degrees is beyond %g: reduced to one turn it would keep no digits",
                         ph, RQ_PHASE_MAX_DEG);
                bad++;
                continue;
            }
            rh->in[rh->nf] = (size_t)in;
            rh->amp[rh->nf] = amp * cexp(I * ph * M_PI / 180.0);
            rh->nf++;
        }
    }
    return bad ? -1 : 0;
}

/* ---- networks attached to the plant ---------------------------------------- */

/* Attach net's ports to plant channels.  map (a mapping port -> channel or
 * node) or, when map is NULL, prefix: channel "<prefix>.<comp>" for each
 * port.  where names the attachment in messages. */
static int attach_net(rq_session *s, const rq_plant *pl, rq_rt_attach *a, const rq_node *map, const char *prefix,
                      rq_span prefix_span, const char *where)
{
    size_t np = rq_network_port_count(a->net);
    int bad = 0;
    a->nports = np;
    a->chan = rq_malloc((np + 1) * sizeof *a->chan);
    a->pout = rq_malloc((np + 1) * sizeof *a->pout);
    if (!a->chan || !a->pout) return nomem(s);
    if (map) {
        /* every key must be a port (node name or label) */
        for (size_t i = 0; i < map->n; i++) {
            const char *key = map->pairs[i].key->text;
            int found = 0;
            for (size_t p = 0; p < np && !found; p++)
                found = !strcmp(rq_network_port_label(a->net, p), key) || !strcmp(rq_network_port_node(a->net, p), key);
            if (!found) {
                rq_diag *d = rq_error(s, map->pairs[i].key->span, "unknown-port", "%s has no port '%s'", where, key);
                const char **c = rq_salloc(s, (np + 1) * sizeof *c);
                if (c) {
                    for (size_t p = 0; p < np; p++) c[p] = rq_network_port_node(a->net, p);
                    rq_diag_suggest(s, d, key, c, np);
                }
                bad++;
            }
        }
    }
    for (size_t p = 0; p < np; p++) {
        const char *label = rq_network_port_label(a->net, p), *node = rq_network_port_node(a->net, p);
        const char *comp = rq_network_port_comp(a->net, p);
        const char *chan = NULL;
        rq_span sp = prefix_span;
        if (map) {
            const rq_pair *pp = rq_map_pair(map, label);
            if (!pp) pp = rq_map_pair(map, node);
            if (!pp) {
                rq_error(s, map->span, "missing-port", "%s: port '%s' is not attached", where, label);
                bad++;
                continue;
            }
            sp = pp->val->span;
            if (pp->val->type == RQ_SEQ) {
                /* a list of channels, one per DOF of the node, in port order */
                size_t k = 0;
                for (size_t q = 0; q < p; q++) k += !strcmp(rq_network_port_node(a->net, q), node);
                if (k >= pp->val->n) {
                    rq_error(s, pp->val->span, "count", "%s: port '%s' has more DOFs than channels listed", where, node);
                    bad++;
                    continue;
                }
                chan = pp->val->items[k]->text;
                sp = pp->val->items[k]->span;
            } else if (rq_plant_find_input(pl, pp->val->text) >= 0 || rq_plant_find_output(pl, pp->val->text) >= 0) {
                chan = pp->val->text; /* a channel of its own ("strut_fl_top", "hub.z") */
            } else {
                chan = rq_sprintf(s, "%s.%s", pp->val->text, comp); /* a node: its DOF */
            }
        } else {
            chan = rq_sprintf(s, "%s.%s", prefix, comp);
        }
        if (!chan) return nomem(s);
        size_t out;
        long in = rq_plant_find_port(pl, chan, &out);
        if (in < 0) {
            long i2 = rq_plant_find_input(pl, chan), o2 = rq_plant_find_output(pl, chan);
            rq_diag *d;
            if (i2 < 0 && o2 < 0) {
                const char *given = map ? chan : prefix;
                if (map) {
                    const rq_pair *pp = rq_map_pair(map, label) ? rq_map_pair(map, label) : rq_map_pair(map, node);
                    if (pp && pp->val->type == RQ_STR) given = pp->val->text;
                }
                if (strcmp(given, chan) != 0)
                    d = rq_error(s, sp, "unknown-channel", "%s: the plant has no channel '%s' nor '%s'", where, given, chan);
                else
                    d = rq_error(s, sp, "unknown-channel", "%s: the plant has no channel '%s'", where, chan);
                suggest_channel(s, d, pl, given, 1);
            } else {
                d = rq_error(s, sp, "not-a-port", "%s: plant channel '%s' is not a port (it needs both an input and an output)",
                             where, chan);
            }
            bad++;
            continue;
        }
        a->chan[p] = (size_t)in;
        a->pout[p] = out;
    }
    return bad ? -1 : 0;
}

static int compile_ref(rq_session *s, const rq_node *ref, rq_scope *caller, rq_network **out)
{
    const rq_node *use = rq_map_get(ref, "use");
    rq_doc *doc = rq_doc_load(s, use->text, "network", rq_map_get(ref, "params"), caller, use->span);
    if (!doc) return -1;
    *out = rq_net_compile_doc(s, doc);
    return *out ? 0 : -1;
}

/* ---- seat map ------------------------------------------------------------------ */

static int load_seats(rq_session *s, rq_rt_study *st, const rq_doc *sm)
{
    const rq_node *seats = rq_map_get(sm->root, "seats");
    const rq_node *dseat = rq_map_get(sm->root, "seat"), *docc = rq_map_get(sm->root, "occupant");
    const rq_node *rating = rq_map_get(sm->root, "rating");
    const rq_node *rnode = rq_map_get(rating, "node"), *axes = rq_map_get(rating, "axes");
    int want[3] = {1, 1, 1};
    if (axes) {
        want[0] = want[1] = want[2] = 0;
        for (size_t i = 0; i < axes->n; i++) want[axes->items[i]->text[0] - 'x'] = 1;
    }
    int bad = 0;
    st->seat = rq_calloc(seats->n, sizeof *st->seat);
    if (!st->seat) return nomem(s);
    st->nseats = seats->n;
    for (size_t i = 0; i < seats->n; i++) {
        const rq_node *sn = seats->items[i];
        rq_rt_seat *seat = &st->seat[i];
        const rq_node *name = rq_map_get(sn, "name"), *floor = rq_map_get(sn, "floor");
        seat->name = rq_strdup(name->text);
        if (!seat->name) return nomem(s);
        for (size_t j = 0; j < i; j++)
            if (!strcmp(st->seat[j].name, name->text)) {
                rq_diag *d = rq_error(s, name->span, "duplicate", "duplicate seat name '%s'", name->text);
                rq_diag_context(s, d, rq_map_get(seats->items[j], "name")->span, "first defined here");
                bad++;
            }
        const rq_node *role = rq_map_get(sn, "role");
        seat->crew = role && !strcmp(role->text, "crew");
        const rq_node *at = rq_map_get(sn, "at");
        if (at) {
            seat->has_at = 1;
            for (int k = 0; k < 2; k++)
                if (rq_eval(s, sm->scope, at->items[k], &seat->at[k]) != 0) bad++;
        }
        const rq_node *sref = rq_map_get(sn, "seat") ? rq_map_get(sn, "seat") : dseat;
        const rq_node *oref = rq_map_get(sn, "occupant") ? rq_map_get(sn, "occupant") : docc;
        rq_network *seatnet = NULL, *occnet = NULL;
        if (compile_ref(s, sref, sm->scope, &seatnet) != 0) {
            bad++;
            continue;
        }
        const rq_node *fport = rq_map_get(sref, "floor");
        const rq_node *surf = rq_map_get(sref, "surface");
        const char *rate_node = rnode ? rnode->text : surf ? surf->text : NULL;
        if (!rate_node) {
            rq_error(s, rating ? rating->span : sref->span, "missing-key", "seat '%s': name the rating node (rating: {node: ...}) or the seat's surface",
                     seat->name);
            rq_network_free(seatnet);
            bad++;
            continue;
        }
        rq_span where = sref->span, rate_where = rnode ? rnode->span : surf ? surf->span : sref->span;
        if (rq_net_seat(s, seatnet, fport->text, NULL, NULL, surf ? surf->text : NULL, rate_node, where, rate_where,
                        &seat->empty.at.net) != RQ_OK) {
            rq_network_free(seatnet);
            bad++;
            continue;
        }
        if (oref) {
            const rq_node *oport = rq_map_get(oref, "port");
            if (!surf) {
                rq_error(s, sref->span, "missing-key", "seat '%s': an occupant needs the seat's 'surface' node", seat->name);
                bad++;
            } else if (compile_ref(s, oref, sm->scope, &occnet) != 0) {
                bad++;
            } else if (rq_net_seat(s, seatnet, fport->text, occnet, oport->text, surf->text, rate_node, oport->span,
                                   rate_where, &seat->occupied.at.net) != RQ_OK) {
                bad++;
            } else {
                seat->has_occupant = 1;
            }
            rq_network_free(occnet);
        }
        rq_network_free(seatnet);
        rq_rt_seatnet *states[2] = {&seat->empty, &seat->occupied};
        int floor_bad = 0; /* reported once, for the empty seat: the occupied one has the same floor */
        for (int k = 0; k < 2; k++) {
            rq_rt_seatnet *sn2 = states[k];
            if (!sn2->at.net) continue;
            sn2->at.name = rq_strdup(seat->name);
            sn2->rate_out = rq_network_find_output(sn2->at.net, "rating");
            sn2->rate_order = 2;
            if (!sn2->at.name) return nomem(s);
            if (st->plant && !floor_bad &&
                attach_net(s, st->plant, &sn2->at, NULL, floor->text, floor->span,
                           rq_sprintf(s, "seat '%s'", seat->name)) != 0) {
                floor_bad = 1;
                bad++;
            }
        }
        if (floor_bad) continue; /* no floor: its x and y outputs would only repeat that */
        for (int a = 0; a < 2; a++) {
            seat->floor_out[a] = -1;
            seat->rate_axis[a] = want[a];
            if (!want[a] || !st->plant) continue;
            char *ch = rq_sprintf(s, "%s.%c", floor->text, 'x' + a);
            if (!ch) return nomem(s);
            seat->floor_out[a] = rq_plant_find_output(st->plant, ch);
            if (seat->floor_out[a] < 0) {
                rq_diag *d = rq_error(s, floor->span, "unknown-channel",
                                      "seat '%s': the plant has no output '%s' for the %c rating", seat->name, ch, 'x' + a);
                rq_diag_note(s, d, "declare it in the plant, or rate fewer axes (rating: {axes: [z]})");
                bad++;
            }
        }
        seat->rate_axis[2] = want[2];
    }
    return bad ? -1 : 0;
}

/* The seats of seat map sm into st (floor records, compiler/floorc.c: no
 * plant, so nothing is attached). */
int rq_study_seats(rq_session *s, rq_rt_study *st, const rq_doc *sm) { return load_seats(s, st, sm); }

/* ---- stations --------------------------------------------------------------- */

/* `stations:` of the study (issue 16): named plant outputs rated without an
 * occupant, `{name, node: N}` (N.x, N.y, N.z) or `{name, channels: {x: CH,
 * y: CH, z: CH}}` (any of the axes). */
static int load_stations(rq_session *s, rq_rt_study *st, const rq_doc *sd)
{
    const rq_node *list = rq_map_get(sd->root, "stations");
    if (!list || !st->plant) return 0;
    st->station = rq_calloc(list->n + 1, sizeof *st->station);
    if (!st->station) return nomem(s);
    int bad = 0;
    for (size_t i = 0; i < list->n; i++) {
        const rq_node *it = list->items[i];
        const rq_node *nm = rq_map_get(it, "name"), *node = rq_map_get(it, "node"), *ch = rq_map_get(it, "channels");
        rq_rt_station *sta = &st->station[st->nstations];
        for (int a = 0; a < 3; a++) sta->out[a] = -1;
        int dup = 0;
        for (size_t k = 0; k < st->nseats && !dup; k++) dup = !strcmp(st->seat[k].name, nm->text);
        for (size_t k = 0; k < i && !dup; k++)
            dup = !strcmp(rq_map_get(list->items[k], "name")->text, nm->text) ? 2 : 0;
        if (dup) {
            rq_error(s, nm->span, "duplicate", "station '%s': the name is already %s", nm->text,
                     dup == 2 ? "another station's" : "a seat's");
            bad++;
            continue;
        }
        if (!node == !ch) {
            rq_diag_note(s, rq_error(s, it->span, "station", node ? "station '%s': give 'node' or 'channels', not both"
                                                                  : "station '%s' needs 'node' or 'channels'", nm->text),
                         "node: N rates N.x, N.y and N.z; channels: {z: CH} names the plant output of each axis");
            bad++;
            continue;
        }
        int sbad = 0;
        for (int a = 0; a < 3; a++) {
            char ax[2] = {(char)('x' + a), 0};
            const rq_node *cn = ch ? rq_map_get(ch, ax) : node;
            if (!cn) continue;
            const char *name = ch ? cn->text : rq_sprintf(s, "%s.%c", node->text, 'x' + a);
            if (!name) return nomem(s);
            sta->out[a] = rq_plant_find_output(st->plant, name);
            if (sta->out[a] < 0) {
                rq_diag *d = rq_error(s, cn->span, "unknown-channel", "station '%s': the plant has no output '%s' for %c",
                                      nm->text, name, 'x' + a);
                suggest_channel(s, d, st->plant, name, 0);
                sbad = 1;
                if (node) break; /* one error for the node: the other axes would repeat it */
            }
        }
        if (sbad) {
            bad++;
            continue;
        }
        if (!(sta->name = rq_strdup(nm->text))) return nomem(s);
        st->nstations++;
    }
    return bad ? -1 : 0;
}

/* ---- configurations ------------------------------------------------------------- */

static long conf_index(const rq_node *confs, const char *name)
{
    for (size_t i = 0; i < confs->n; i++)
        if (!strcmp(confs->pairs[i].key->text, name)) return (long)i;
    return -1;
}

/* The configurations on the compose path (the recursion of collect_devices),
 * to name a cycle by its members: "a -> b -> a". */
typedef struct {
    size_t *at;     /* configuration indices, outermost first */
    size_t depth;
    unsigned char *reported; /* a cycle through it was reported */
} compose_path;

static void cycle_error(rq_session *s, const rq_node *confs, const compose_path *cp, size_t j, rq_span span)
{
    size_t from = 0;
    while (cp->at[from] != j) from++;
    int seen = 1;
    for (size_t k = from; k < cp->depth; k++) seen &= cp->reported[cp->at[k]];
    if (seen) return; /* the same cycle, entered from another of its members */
    if (from + 1 == cp->depth) {
        rq_error(s, span, "compose-cycle", "configuration '%s' composes itself", confs->pairs[j].key->text);
    } else {
        char path[512];
        size_t n = 0;
        path[0] = '\0';
        for (size_t k = from; k < cp->depth && n < sizeof path; k++)
            n += (size_t)snprintf(path + n, sizeof path - n, "%s -> ", confs->pairs[cp->at[k]].key->text);
        rq_error(s, span, "compose-cycle", "configurations compose each other in a cycle: %s%s", path,
                 confs->pairs[j].key->text);
    }
    for (size_t k = from; k < cp->depth; k++) cp->reported[cp->at[k]] = 1;
}

/* Collect the device entries of configuration ci (following compose) into
 * list; returns the count or -1. */
static int collect_devices(rq_session *s, const rq_node *confs, size_t ci, const rq_node **list, size_t max,
                           size_t *n, int *visiting, compose_path *cp)
{
    visiting[ci] = 1;
    cp->at[cp->depth++] = ci;
    const rq_node *c = confs->pairs[ci].val;
    const rq_node *devs = rq_map_get(c, "devices"), *comp = rq_map_get(c, "compose");
    int rc = 0;
    for (size_t i = 0; comp && i < comp->n && rc == 0; i++) {
        long j = conf_index(confs, comp->items[i]->text);
        if (j < 0) {
            rq_diag *d = rq_error(s, comp->items[i]->span, "unknown-configuration", "no configuration named '%s'",
                                  comp->items[i]->text);
            const char *cands[64];
            size_t nc = 0;
            for (size_t k = 0; k < confs->n && nc < 64; k++) cands[nc++] = confs->pairs[k].key->text;
            rq_diag_suggest(s, d, comp->items[i]->text, cands, nc);
            rc = -1;
        } else if (visiting[j] == 1) {
            cycle_error(s, confs, cp, (size_t)j, comp->items[i]->span);
            rc = -1;
        } else {
            rc = collect_devices(s, confs, (size_t)j, list, max, n, visiting, cp);
        }
    }
    for (size_t i = 0; devs && i < devs->n && rc == 0; i++)
        if (*n < max) list[(*n)++] = devs->items[i];
    visiting[ci] = 2;
    cp->depth--;
    return rc;
}

static int load_configs(rq_session *s, rq_rt_study *st, const rq_doc *sd)
{
    const rq_node *confs = rq_map_get(sd->root, "configurations");
    int bad = 0;
    st->conf = rq_calloc(confs->n, sizeof *st->conf);
    if (!st->conf) return nomem(s);
    st->nconf = confs->n;
    size_t max = 0;
    for (size_t i = 0; i < confs->n; i++) {
        const rq_node *devs = rq_map_get(confs->pairs[i].val, "devices");
        max += devs ? devs->n : 0;
    }
    const rq_node **list = rq_salloc(s, (max + 1) * sizeof *list);
    int *visiting = rq_salloc(s, (confs->n + 1) * sizeof *visiting);
    compose_path cp = {rq_salloc(s, (confs->n + 1) * sizeof *cp.at), 0, rq_salloc(s, confs->n + 1)};
    if (!list || !visiting || !cp.at || !cp.reported) return nomem(s);
    memset(cp.reported, 0, confs->n + 1);
    for (size_t ci = 0; ci < confs->n; ci++) {
        rq_rt_config *c = &st->conf[ci];
        c->name = rq_strdup(confs->pairs[ci].key->text);
        if (!c->name) return nomem(s);
        size_t n = 0;
        memset(visiting, 0, confs->n * sizeof *visiting);
        cp.depth = 0;
        if (collect_devices(s, confs, ci, list, max, &n, visiting, &cp) != 0) {
            bad++;
            continue;
        }
        c->dev = rq_calloc(n + 1, sizeof *c->dev);
        c->act = rq_calloc(n + 1, sizeof *c->act);
        if (!c->dev || !c->act) return nomem(s);
        for (size_t k = 0; k < n; k++) {
            const rq_node *dn = list[k];
            if (rq_device_is_active(dn)) { /* devicec.c */
                if (rq_device_active(s, sd, dn, st, &c->act[c->nact++]) != 0) {
                    bad++;
                } else if (c->act[c->nact - 1].kind == RQ_DEV_SS && st->plant->form == RQ_PLANT_SPARSE) {
                    /* the closed-loop pole check (runtime/stability.c) needs
                     * the plant's state space */
                    rq_diag_note(s,
                                 rq_error(s, dn->span, "active-sparse",
                                          "device '%s' closes a loop, and the closed-loop poles of a sparse plant "
                                          "are not computed (it has no dense state space)",
                                          c->act[c->nact - 1].name),
                                 "a measured table (frf:) or harmonic optimal control (hoc:) needs no pole check; "
                                 "or give the plant as modal data");
                    bad++;
                }
                continue;
            }
            const rq_node *nm = rq_map_get(dn, "name");
            rq_rt_attach *a = &c->dev[c->ndev];
            if (compile_ref(s, dn, sd->scope, &a->net) != 0) {
                bad++;
                continue;
            }
            c->ndev++;
            a->name = rq_strdup(nm ? nm->text : rq_network_name(a->net));
            if (!a->name) return nomem(s);
            if (attach_net(s, st->plant, a, rq_map_get(dn, "attach"), NULL, dn->span,
                           rq_sprintf(s, "device '%s'", a->name)) != 0)
                bad++;
        }
    }
    const rq_node *base = rq_map_get(sd->root, "baseline");
    if (base) {
        long b = conf_index(confs, base->text);
        if (b < 0) {
            rq_diag *d = rq_error(s, base->span, "unknown-configuration", "no configuration named '%s'", base->text);
            const char *cands[64];
            size_t nc = 0;
            for (size_t k = 0; k < confs->n && nc < 64; k++) cands[nc++] = confs->pairs[k].key->text;
            rq_diag_suggest(s, d, base->text, cands, nc);
            bad++;
        } else {
            st->baseline = (size_t)b;
        }
    } else {
        long b = conf_index(confs, "baseline");
        st->baseline = b >= 0 ? (size_t)b : 0;
    }
    return bad ? -1 : 0;
}

/* ---- rotor-speed band and take-off mass of the loads ------------------------ */

/* A number node for value v at span (the rotor speed given to the loads). */
static rq_node *speed_node(rq_session *s, double v, rq_span span)
{
    rq_node *n = rq_salloc(s, sizeof *n);
    if (!n) return NULL;
    memset(n, 0, sizeof *n);
    n->type = RQ_FLOAT;
    n->span = span;
    n->text = rq_sprintf(s, "%.17g", v);
    if (!n->text) return NULL;
    n->len = strlen(n->text);
    n->finite = 1;
    n->num = v;
    return n;
}

/* `rotor_speed: {param, band: {from, to, points} | speeds: [...]}`: the loads
 * evaluated again at every speed of the band with the param set to it (the
 * nominal loads are st->h).  The speeds are values of the param; a band's
 * `from` and `to` are percent of the nominal value. */
static int load_band(rq_session *s, rq_rt_study *st, const rq_doc *ld)
{
    const rq_node *rs = rq_map_get(ld->root, "rotor_speed");
    if (!rs) return 0;
    if (st->psd || st->th) {
        rq_error(s, rs->span, "rotor-speed", "a rotor-speed band needs harmonics; these loads are %s",
                 st->psd ? "a spectrum" : "a time history");
        return -1;
    }
    const rq_node *pn = rq_map_get(rs, "param"), *bn = rq_map_get(rs, "band"), *sp = rq_map_get(rs, "speeds");
    rq_rt_band *b = &st->band;
    if (rq_scope_get(s, ld->scope, pn->text, &b->nominal) != 0) {
        rq_error(s, pn->span, "unknown-param", "the loads have no param '%s' to take as the rotor speed", pn->text);
        return -1;
    }
    if (!(b->nominal > 0)) {
        rq_error(s, pn->span, "range", "the rotor speed '%s' must be positive, got %.17g", pn->text, b->nominal);
        return -1;
    }
    if ((bn != NULL) == (sp != NULL)) {
        rq_error(s, rs->span, "rotor-speed", "give the rotor-speed band as either 'band:' or 'speeds:'");
        return -1;
    }
    size_t n = 0;
    double from = 0, to = 0, pts = 0;
    if (bn) {
        const rq_node *fn = rq_map_get(bn, "from"), *tn = rq_map_get(bn, "to"), *np = rq_map_get(bn, "points");
        if (rq_eval(s, ld->scope, fn, &from) != 0 || rq_eval(s, ld->scope, tn, &to) != 0 ||
            rq_eval(s, ld->scope, np, &pts) != 0)
            return -1;
        if (!(from > 0) || !(to > from) || !(to <= 1000)) {
            rq_error(s, bn->span, "range",
                     "a rotor-speed band runs from a positive percentage of the nominal speed to a larger one "
                     "(at most 1000), got %.17g to %.17g",
                     from, to);
            return -1;
        }
        if (!(pts >= 2) || !(pts <= 10000) || pts != floor(pts)) {
            rq_error(s, np->span, "range", "a rotor-speed band needs a whole number of points from 2 to 10000, got %.17g",
                     pts);
            return -1;
        }
        n = (size_t)pts;
    } else {
        n = sp->n;
        if (n > 10000) {
            rq_error(s, sp->span, "range", "at most 10000 rotor speeds, got %zu", n);
            return -1;
        }
    }
    b->param = rq_strdup(pn->text);
    b->speed = rq_calloc(n + 1, sizeof *b->speed);
    b->percent = rq_calloc(n + 1, sizeof *b->percent);
    b->h = rq_calloc(n * st->nh + 1, sizeof *b->h);
    if (!b->param || !b->speed || !b->percent || !b->h) return nomem(s);
    int bad = 0;
    for (size_t i = 0; i < n; i++) {
        if (bn) {
            /* percent first, so that the nominal point of a band through 100 % is the nominal speed exactly */
            b->percent[i] = from + (to - from) * (double)i / (double)(n - 1);
            b->speed[i] = b->nominal * b->percent[i] / 100.0;
        } else {
            if (rq_eval(s, ld->scope, sp->items[i], &b->speed[i]) != 0) {
                bad++;
                continue;
            }
            if (!(b->speed[i] > 0)) {
                rq_error(s, sp->items[i]->span, "range", "a rotor speed must be positive, got %.17g", b->speed[i]);
                bad++;
                continue;
            }
            if (i && !(b->speed[i] > b->speed[i - 1])) {
                rq_error(s, sp->items[i]->span, "order", "rotor speeds must increase, %.17g follows %.17g", b->speed[i],
                         b->speed[i - 1]);
                bad++;
                continue;
            }
            b->percent[i] = 100.0 * b->speed[i] / b->nominal;
        }
    }
    if (bad) return -1;
    b->n = n;
    for (size_t i = 0; i < n && !bad; i++) {
        const rq_node *v = speed_node(s, b->speed[i], pn->span);
        if (!v) return nomem(s);
        rq_scope *vs = NULL;
        rq_scope_exchange(ld->scope, b->param, &v, &vs);
        rq_rt_study t;
        memset(&t, 0, sizeof t);
        t.plant = st->plant;
        if (load_loads(s, &t, ld) != 0) {
            rq_diag_note(s, rq_error(s, pn->span, "rotor-speed", "the loads cannot be evaluated at %s = %.17g", b->param,
                                     b->speed[i]),
                         "every speed of the band evaluates the loads with the param set to it");
            bad++;
        } else if (t.nh != st->nh) {
            bad++;
        }
        for (size_t h = 0; h < t.nh; h++) {
            if (h < st->nh) b->h[i * st->nh + h] = t.h[h];
            else {
                rq_free(t.h[h].in);
                rq_free(t.h[h].amp);
            }
        }
        rq_free(t.h);
        rq_scope_exchange(ld->scope, b->param, &v, &vs);
    }
    return bad ? -1 : 0;
}

/* Random and time-history loads (issue 17) rate the seat surfaces of
 * passive configurations: refuse what they do not evaluate (active
 * devices, contact points, stations, criteria) rather than leave it out of
 * the results without a word.  0, or -1 with errors on s. */
static int excitation_guard(rq_session *s, const rq_rt_study *st, const rq_doc *sd, const rq_doc *sm)
{
    if (!st->psd && !st->th) return 0;
    const char *what = st->psd ? "a spectrum (psd:)" : "a time history (time_history:)";
    int bad = 0;
    const rq_node *confs = rq_map_get(sd->root, "configurations");
    for (size_t c = 0; c < st->nconf; c++)
        if (st->conf[c].nact) {
            const rq_node *at = confs && confs->type == RQ_MAP && c < confs->n ? confs->pairs[c].key : sd->root;
            rq_error(s, at->span, "loads-kind",
                     "configuration '%s' has an active device; with loads given as %s only passive devices are rated",
                     st->conf[c].name, what);
            bad = -1;
        }
    const rq_node *n;
    if (st->ncontacts) {
        n = rq_map_get(sm->root, "contacts");
        rq_error(s, (n ? n : sm->root)->span, "loads-kind",
                 "contact points are rated for harmonic loads only; these loads are %s", what);
        bad = -1;
    }
    if (st->nstations && (n = rq_map_get(sd->root, "stations"))) {
        rq_error(s, n->span, "loads-kind", "stations are rated for harmonic loads only; these loads are %s", what);
        bad = -1;
    }
    if (st->crit && (n = rq_map_get(sd->root, "criteria"))) {
        rq_error(s, n->span, "loads-kind", "criteria apply to harmonic loads only; these loads are %s", what);
        bad = -1;
    }
    return bad;
}

rq_status rq_study_elaborate(rq_session *s, const rq_doc *sd, rq_rt_study **out)
{
    *out = NULL;
    rq_rt_study *st = rq_calloc(1, sizeof *st);
    if (!st) return RQ_ERR_NOMEM;
    st->name = rq_strdup(sd->name);
    st->rating.posture = RQ_POSTURE_SEATED;
    st->rating.location = RQ_LOC_SEAT;
    st->rating.purpose = RQ_PURPOSE_COMFORT;
    st->rating.exposure_s = 3600;
    const rq_node *pn = rq_map_get(sd->root, "plant");
    const rq_node *ln = rq_map_get(sd->root, "loads");
    const rq_node *sn = rq_map_get(sd->root, "seatmap");
    const rq_doc *pdoc = NULL;
    if (!pn || !ln) { /* a study of floor records (floorc.c) has neither */
        rq_diag_note(s,
                     rq_error(s, sd->root->span, "missing-key", "this study needs 'plant:' and 'loads:'%s",
                              rq_map_get(sd->root, "floor") ? ", or is a study of floor records run by 'rideq run'" : ""),
                     "a study of measured floor accelerations ('floor:') is rated by 'rideq run' only");
        goto fail;
    }
    if (rq_plant_load_doc(s, pn->text, pn->span, &st->plant, &pdoc) != RQ_OK) goto fail;
    rq_doc *ld = rq_doc_load(s, ln->text, "loads", NULL, NULL, ln->span);
    if (!ld || load_loads(s, st, ld) != 0 || load_band(s, st, ld) != 0) goto fail;
    rq_plant_check_truncation(s, pdoc, st, ln->span); /* modal plants: the harmonics against the modes */
    st->tow_kg = -1;
    const rq_node *tow = rq_map_get(ld->root, "take_off_mass");
    if (tow) {
        if (rq_eval(s, ld->scope, tow, &st->tow_kg) != 0) goto fail;
        if (!(st->tow_kg > 0) || !(st->tow_kg <= 1e9)) {
            rq_error(s, tow->span, "range", "take_off_mass is a positive mass in kg up to 1e9, got %.17g", st->tow_kg);
            goto fail;
        }
    }
    rq_doc *sm = rq_doc_load(s, sn->text, "seatmap", NULL, NULL, sn->span);
    if (!sm) goto fail;
    const rq_node *rating = rq_map_get(sm->root, "rating");
    const rq_node *post = rq_map_get(rating, "posture"), *loc = rq_map_get(rating, "location");
    if (post) rq_iso_posture_parse(post->text, &st->rating.posture);
    if (loc) rq_iso_location_parse(loc->text, &st->rating.location);
    if (load_seats(s, st, sm) != 0) goto fail;
    if (load_configs(s, st, sd) != 0) goto fail;
    if (load_stations(s, st, sd) != 0 || rq_criteria_load(s, st, sd) != 0) goto fail;
    const rq_node *r = rq_map_get(sd->root, "rating");
    const rq_node *pu = rq_map_get(r, "purpose"), *ex = rq_map_get(r, "exposure");
    const rq_node *rsp = rq_map_get(r, "rotor_speed");
    if (pu) rq_iso_purpose_parse(pu->text, &st->rating.purpose);
    if (rsp && !strcmp(rsp->text, "worst")) {
        if (!st->band.n) {
            rq_diag_note(s, rq_error(s, rsp->span, "rotor-speed", "rotor_speed: worst needs a rotor-speed band"),
                         "give the loads a 'rotor_speed: {param: ..., band: {from: 97, to: 103, points: 13}}'");
            goto fail;
        }
        st->band.worst = 1;
    }
    if (ex) {
        if (rq_eval(s, sd->scope, ex, &st->rating.exposure_s) != 0) goto fail;
        if (!(st->rating.exposure_s > 0) || !(st->rating.exposure_s <= RQ_EXPOSURE_MAX_S)) {
            rq_error(s, ex->span, "range", "exposure must be a positive time in seconds up to %g (32 years), got %.17g",
                     RQ_EXPOSURE_MAX_S, st->rating.exposure_s);
            goto fail;
        }
    }
    const rq_node *ev = rq_map_get(sd->root, "evaluate");
    const rq_node *ov = rq_map_get(ev, "overall"), *oc = rq_map_get(ev, "occupied");
    st->eval_overall = ov && ov->boolean;
    if (oc) {
        st->eval_occ = rq_calloc(st->nseats + 1, 1);
        if (!st->eval_occ) {
            nomem(s);
            goto fail;
        }
        for (size_t i = 0; i < oc->n; i++) {
            size_t k = 0;
            while (k < st->nseats && strcmp(st->seat[k].name, oc->items[i]->text) != 0) k++;
            if (k == st->nseats) {
                rq_diag *d = rq_error(s, oc->items[i]->span, "unknown-seat", "the seat map has no seat '%s'",
                                      oc->items[i]->text);
                const char **c = rq_salloc(s, (st->nseats + 1) * sizeof *c);
                if (c) {
                    for (size_t j = 0; j < st->nseats; j++) c[j] = st->seat[j].name;
                    rq_diag_suggest(s, d, oc->items[i]->text, c, st->nseats);
                }
                continue;
            }
            st->eval_occ[k] = 1;
        }
    }
    if (rq_contacts_load(s, st, sm, sd) != 0) goto fail;
    if (excitation_guard(s, st, sd, sm) != 0) goto fail;
    rq_scope_warn_unused(s, sd->scope);
    rq_scope_warn_unused(s, ld->scope);
    rq_scope_warn_unused(s, sm->scope);
    if (rq_session_error_count(s)) goto fail;
    *out = st;
    return RQ_OK;
fail:
    rq_rt_study_free(st);
    return s->oom ? RQ_ERR_NOMEM : RQ_ERR_INPUT;
}

rq_status rq_study_load(rq_session *s, const char *path, rq_study **out)
{
    *out = NULL;
    rq_doc *doc = rq_doc_load(s, path, "study", NULL, NULL, rq_nospan);
    if (!doc) return rq_session_fail(s, s->oom ? RQ_ERR_NOMEM : RQ_ERR_INPUT, NULL);
    return rq_session_fail(s, rq_study_elaborate(s, doc, out), NULL);
}

/* `rideq check` of the study-level kinds: elaborate what can stand alone. */
int rq_kind_check_study(rq_session *s, const rq_doc *doc)
{
    int before = rq_session_error_count(s);
    if (!strcmp(doc->kind, "plant")) {
        rq_plant *p = NULL;
        rq_plant_from_doc(s, doc, &p);
        rq_plant_free(p);
    } else if (!strcmp(doc->kind, "loads") || !strcmp(doc->kind, "seatmap")) {
        /* without a plant: every value and every referenced network */
        rq_rt_study *st = rq_calloc(1, sizeof *st);
        if (!st) return 1;
        if (!strcmp(doc->kind, "loads")) {
            if (load_loads(s, st, doc) == 0) load_band(s, st, doc);
        }
        else load_seats(s, st, doc);
        rq_rt_study_free(st);
    } else if (!strcmp(doc->kind, "criteria")) {
        rq_kind_check_criteria(s, doc);
    } else if (!strcmp(doc->kind, "study") && rq_map_get(doc->root, "floor")) {
        /* a study of floor records: checked by rating them (the records are
         * data files read in full, as a plant's matrices are) */
        rq_floor_rating *fr = NULL;
        rq_floor_study_run(s, doc->path, &fr);
        rq_floor_rating_free(fr);
    } else if (!strcmp(doc->kind, "study")) {
        rq_rt_study *st = NULL;
        rq_study_elaborate(s, doc, &st);
        rq_rt_study_free(st);
    }
    return rq_session_error_count(s) - before;
}
