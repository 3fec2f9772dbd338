/*
 * contact.c — the seat map's contact points and the study's `rating: {pi}`
 * (issue 16; runtime/contact.c rates them, docs/iso.md).
 *
 *   contacts:                       # every seat's (a seat's own replace
 *     backrest: {from: surface}     # them point by point)
 *     feet: {from: floor}
 *     hands: {node: grip_l, axes: [x, y, z]}
 *
 * A point's acceleration is the seat's rated one (from: surface), the
 * seat's floor (from: floor) or plant outputs (node: N for N.x, N.y, N.z, or
 * channels: {x: CH, ...}; node: N with offset: [dx, dy, dz], a point rigidly
 * offset from N, also rates N.rx, N.ry, N.rz); the outputs become hidden stations, evaluated by
 * the coupled solve with the named ones.  Each axis must have an ISO factor
 * for the study's rating (backrest and feet: ISO 2631-1 Table 1; hands:
 * ISO 5349-1 Wh), else a positioned error says why.
 */
#include <string.h>

#include "contact.h"
#include "front.h"
#include "mem.h"
#include "plant.h"
#include "studyc.h"

static int nomem(rq_session *s)
{
    s->oom = 1;
    return -1;
}

static const char *const point_key[RQ_CP_COUNT] = {"backrest", "feet", "hands"};

/* One point spec p of seat si: appends st->contact (and a hidden station). */
static int load_point(rq_session *s, rq_rt_study *st, rq_scope *scope, size_t si, int point, const rq_node *p)
{
    const rq_rt_seat *seat = &st->seat[si];
    const rq_node *from = rq_map_get(p, "from"), *node = rq_map_get(p, "node"), *ch = rq_map_get(p, "channels");
    const rq_node *axes = rq_map_get(p, "axes"), *off = rq_map_get(p, "offset");
    if ((from != NULL) + (node != NULL) + (ch != NULL) != 1) {
        rq_diag_note(s, rq_error(s, p->span, "contact", "seat '%s': the %s point needs one of 'from', 'node' or 'channels'",
                                 seat->name, point_key[point]),
                     "from: surface or floor; node: N rates the plant outputs N.x, N.y, N.z; channels: {z: CH} names them");
        return -1;
    }
    rq_rt_contact *ct = &st->contact[st->ncontacts];
    memset(ct, 0, sizeof *ct);
    ct->seat = si;
    ct->point = point;
    for (int a = 0; a < 3; a++) ct->axis[a] = axes ? 0 : ch ? rq_map_get(ch, (char[2]){(char)('x' + a), 0}) != NULL : 1;
    for (size_t i = 0; axes && i < axes->n; i++) ct->axis[axes->items[i]->text[0] - 'x'] = 1;
    int bad = 0;
    for (int a = 0; a < 3; a++) {
        rq_weighting w;
        double k;
        const char *why = NULL;
        if (!ct->axis[a]) continue;
        if (rq_contact_factor(st, point, a, &w, &k, &why) != RQ_OK || k == 0) {
            rq_error(s, axes ? axes->span : p->span, "contact", "seat '%s': the %s point has no ISO factor for %c with purpose %s: %s",
                     seat->name, point_key[point], 'x' + a, rq_iso_purpose_name(st->rating.purpose), why ? why : "none");
            return -1;
        }
    }
    if (from) {
        ct->from = !strcmp(from->text, "surface") ? RQ_CP_FROM_SURFACE : RQ_CP_FROM_FLOOR;
        for (int a = 0; a < 3; a++) {
            int have = a == 2 ? (ct->from == RQ_CP_FROM_SURFACE || seat->empty.at.nports == 1) : seat->floor_out[a] >= 0;
            if (ct->axis[a] && !have) {
                rq_diag_note(s, rq_error(s, from->span, "contact", "seat '%s': the %s point from the %s has no %c acceleration",
                                         seat->name, point_key[point], from->text, 'x' + a),
                             a == 2 ? "the floor's z is the seat's single floor port" : "the seat's floor x and y are the axes the seat rates (rating: {axes})");
                bad = 1;
            }
        }
        if (bad) return -1;
        if (!(ct->source = rq_strdup(from->text))) return nomem(s);
        st->ncontacts++;
        return 0;
    }
    /* plant outputs: a hidden station */
    rq_rt_station *sta = &st->station[rq_study_nsta(st)];
    for (int a = 0; a < 3; a++) sta->out[a] = -1;
    for (int a = 0; a < 3; a++) {
        char ax[2] = {(char)('x' + a), 0};
        const rq_node *cn = ch ? rq_map_get(ch, ax) : node;
        if (!ct->axis[a]) continue;
        if (!cn) {
            rq_error(s, ch->span, "contact", "seat '%s': the %s point rates %c but names no channel for it", seat->name,
                     point_key[point], 'x' + a);
            return -1;
        }
        const char *name = ch ? cn->text : rq_sprintf(s, "%s.%c", node->text, 'x' + a);
        if (!name) return nomem(s);
        sta->out[a] = rq_plant_find_output(st->plant, name);
        if (sta->out[a] < 0) {
            rq_diag *d = rq_error(s, cn->span, "unknown-channel", "seat '%s': the plant has no output '%s' for the %s point's %c",
                                  seat->name, name, point_key[point], 'x' + a);
            size_t n = st->plant->p;
            const char **c = rq_salloc(s, (n + 1) * sizeof *c);
            if (!c) return nomem(s);
            for (size_t i = 0; i < n; i++) c[i] = st->plant->out_name[i];
            rq_diag_suggest(s, d, name, c, n);
            return -1;
        }
    }
    if (off) {
        if (!node) {
            rq_error(s, off->span, "contact", "seat '%s': the %s point's offset is from a node (node: N), not from channels",
                     seat->name, point_key[point]);
            return -1;
        }
        rq_rt_station *rot = sta + 1;
        for (int a = 0; a < 3; a++) {
            if (rq_eval(s, scope, off->items[a], &ct->offset[a]) != 0) return -1;
            const char *name = rq_sprintf(s, "%s.r%c", node->text, 'x' + a);
            if (!name) return nomem(s);
            rot->out[a] = rq_plant_find_output(st->plant, name);
            if (rot->out[a] < 0) {
                rq_diag_note(s, rq_error(s, off->span, "unknown-channel",
                                         "seat '%s': an offset from node '%s' needs its rotation output '%s'", seat->name,
                                         node->text, name),
                             "a point offset from a node moves with the node's rotations; the plant has none for it");
                return -1;
            }
        }
        ct->has_offset = 1;
        ct->sta_rot = rq_study_nsta(st) + 1;
        const char *rname = rq_sprintf(s, "%s/%s/rotation", seat->name, point_key[point]);
        if (!rname || !(rot->name = rq_strdup(rname))) return nomem(s);
        st->nsta_hidden++;
    }
    ct->from = RQ_CP_FROM_OUTPUTS;
    ct->sta = st->nstations + st->nsta_hidden - (off ? 1 : 0);
    ct->source = rq_strdup(node ? node->text : "channels");
    const char *sname = rq_sprintf(s, "%s/%s", seat->name, point_key[point]);
    sta->name = sname ? rq_strdup(sname) : NULL;
    if (!ct->source || !sta->name) return nomem(s);
    st->nsta_hidden++;
    st->ncontacts++;
    return 0;
}

/* rating: {pi: ...} of the study. */
static int load_pi(rq_session *s, rq_rt_study *st, const rq_doc *sd)
{
    const rq_node *pi = rq_map_get(rq_map_get(sd->root, "rating"), "pi");
    if (!pi) return 0;
    static const char *const names[] = {"seat", "total", "backrest", "feet", "hands"};
    for (int k = 0; k < 5; k++)
        if (!strcmp(pi->text, names[k])) st->pi_point = k;
    if (st->pi_point == RQ_PI_SEAT) return 0;
    if (st->band.worst || st->eval_overall) {
        rq_error(s, pi->span, "pi", "pi: %s is for the configurations' PI at the nominal rotor speed; %s rates the seat surface",
                 pi->text, st->band.worst ? "rotor_speed: worst" : "the overall rating over seating distributions");
        return -1;
    }
    if (st->pi_point < RQ_PI_BACKREST) return 0;
    int point = st->pi_point - RQ_PI_BACKREST, bad = 0;
    for (size_t si = 0; si < st->nseats; si++) {
        int has = 0;
        for (size_t i = 0; i < st->ncontacts; i++) has |= st->contact[i].seat == si && st->contact[i].point == point;
        if (!has) {
            rq_diag_note(s, rq_error(s, pi->span, "pi", "pi: %s, but seat '%s' has no %s point", pi->text, st->seat[si].name,
                                     pi->text),
                         "give it one in the seat map's contacts, or use pi: total");
            bad = 1;
            break;
        }
    }
    return bad ? -1 : 0;
}

int rq_contacts_load(rq_session *s, rq_rt_study *st, const rq_doc *sm, const rq_doc *sd)
{
    const rq_node *seats = rq_map_get(sm->root, "seats"), *dflt = rq_map_get(sm->root, "contacts");
    size_t max = 0;
    for (size_t i = 0; i < seats->n; i++) max += 2 * RQ_CP_COUNT; /* a point with an offset has two stations */
    if (st->plant && max) {
        st->contact = rq_calloc(max, sizeof *st->contact);
        rq_rt_station *ns = rq_realloc(st->station, (st->nstations + max + 1) * sizeof *ns);
        if (!st->contact || !ns) return nomem(s);
        st->station = ns;
        memset(st->station + st->nstations, 0, (max + 1) * sizeof *ns);
        int bad = 0;
        for (size_t si = 0; si < st->nseats && si < seats->n; si++) {
            const rq_node *own = rq_map_get(seats->items[si], "contacts");
            for (int p = 0; p < RQ_CP_COUNT; p++) {
                const rq_node *spec = rq_map_get(own, point_key[p]);
                if (!spec) spec = rq_map_get(dflt, point_key[p]);
                if (spec && load_point(s, st, sm->scope, si, p, spec) != 0) bad = 1;
            }
        }
        if (bad) return -1;
    }
    return load_pi(s, st, sd);
}
