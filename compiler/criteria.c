/*
 * criteria.c — `kind: criteria` (issue 16; docs/criteria.md): vibration
 * limits per station class (crew, passenger, station), per axis, per
 * harmonic order (of 1/rev or of the blade passage N_b/rev) or per
 * frequency band [from, to) Hz, in g or m/s^2 (peak).  A study names one
 * (`criteria: FILE`, with `rotor: {frequency, blades}` when the limits are
 * per order); they are resolved here to one limit per class, harmonic and
 * axis of the study (rq_rt_criteria), a harmonic-order limit before a band.
 */
#include <math.h>
#include <stdio.h>
#include <string.h>

#include "front.h"
#include "rideq.h"
#include "mem.h"
#include "study.h"
#include "studyc.h"

/* The limits of one entry (x, y, z; 0: none) in m/s^2; -1 on an error. */
static int entry_limits(rq_session *s, rq_scope *scope, const rq_node *e, double unit, double lim[3])
{
    int bad = 0;
    for (int a = 0; a < 3; a++) {
        char ax[2] = {(char)('x' + a), 0};
        const rq_node *n = rq_map_get(e, ax);
        lim[a] = 0;
        if (!n) continue;
        double v;
        if (rq_eval(s, scope, n, &v) != 0) {
            bad = 1;
            continue;
        }
        if (!(v > 0) || !(v < 1e9)) {
            char b[RQ_NUM_BUFSIZE];
            rq_num_format(b, v);
            rq_error(s, n->span, "range", "a limit is a positive acceleration, got %s", b);
            bad = 1;
            continue;
        }
        lim[a] = v * unit;
    }
    if (!bad && !lim[0] && !lim[1] && !lim[2]) {
        rq_error(s, e->span, "criteria", "the entry gives no limit: name at least one axis (x, y, z)");
        bad = 1;
    }
    return bad ? -1 : 0;
}

/* Checks the document; with st (and its harmonics) also resolves the
 * limits into st->crit.  f_rev (Hz) and blades: the rotor (f_rev <= 0: not
 * given; `at` is where the study names the criteria, for that error). */
static int criteria_build(rq_session *s, const rq_doc *doc, rq_rt_study *st, double f_rev, double blades, rq_span at)
{
    const rq_node *root = doc->root;
    const rq_node *un = rq_map_get(root, "unit"), *cls = rq_map_get(root, "classes");
    double unit = un && !strcmp(un->text, "g") ? RQ_CRIT_G : 1.0;
    int bad = 0;
    rq_rt_criteria *cr = NULL;
    if (st) {
        cr = rq_calloc(1, sizeof *cr);
        if (!cr) return -1;
        cr->limit = rq_calloc(RQ_CRIT_NCLASS * st->nh * 3 + 1, sizeof *cr->limit);
        cr->name = rq_strdup(doc->name ? doc->name : "criteria");
        st->crit = cr;
        if (!cr->limit || !cr->name) {
            s->oom = 1;
            return -1;
        }
    }
    for (size_t i = 0; i < cls->n; i++) {
        const char *cname = cls->pairs[i].key->text;
        const rq_node *c = cls->pairs[i].val;
        int ci = 0;
        while (ci < RQ_CRIT_NCLASS && strcmp(rq_criteria_class_name(ci), cname) != 0) ci++;
        if (ci == RQ_CRIT_NCLASS) continue; /* the schema refused it */
        const rq_node *hs = rq_map_get(c, "harmonics"), *bs = rq_map_get(c, "bands");
        /* per harmonic order */
        for (size_t j = 0; hs && j < hs->n; j++) {
            const rq_node *e = hs->items[j], *on = rq_map_get(e, "order"), *of = rq_map_get(e, "of");
            double order, lim[3];
            if (rq_eval(s, doc->scope, on, &order) != 0) {
                bad++;
                continue;
            }
            if (!(order > 0) || !(order < 1e6)) {
                char b[RQ_NUM_BUFSIZE];
                rq_num_format(b, order);
                rq_error(s, on->span, "range", "a harmonic order is a positive multiple, got %s", b);
                bad++;
                continue;
            }
            int bp = of && !strcmp(of->text, "blade_passage");
            for (size_t k = 0; k < j; k++) {
                const rq_node *e2 = hs->items[k], *o2 = rq_map_get(e2, "order"), *of2 = rq_map_get(e2, "of");
                double order2;
                if (rq_eval(s, doc->scope, o2, &order2) != 0) continue;
                int bp2 = of2 && !strcmp(of2->text, "blade_passage");
                if (bp == bp2 && order2 == order) {
                    rq_error(s, on->span, "duplicate", "class %s: the order %.6g of %s is already limited", cname,
                             order, bp ? "the blade passage" : "1/rev");
                    bad++;
                }
            }
            if (entry_limits(s, doc->scope, e, unit, lim) != 0) {
                bad++;
                continue;
            }
            if (!st) continue;
            if (!(f_rev > 0)) {
                rq_diag_note(s, rq_error(s, at, "criteria", "the criteria give limits per harmonic order: the study "
                                                            "needs its rotor"),
                             "add 'rotor: {frequency: HZ_OF_1_PER_REV, blades: N_B}' to the study");
                return -1;
            }
            double f = order * (bp ? blades : 1) * f_rev;
            for (size_t h = 0; h < st->nh; h++)
                if (fabs(st->h[h].f_hz - f) <= 1e-6 * f)
                    for (int a = 0; a < 3; a++) cr->limit[(size_t)a + 3 * (h + st->nh * (size_t)ci)] = lim[a];
        }
        /* per band [from, to) Hz, where no order limit applies */
        for (size_t j = 0; bs && j < bs->n; j++) {
            const rq_node *e = bs->items[j], *fn = rq_map_get(e, "from"), *tn = rq_map_get(e, "to");
            double lo, hi, lim[3];
            if (rq_eval(s, doc->scope, fn, &lo) != 0 || rq_eval(s, doc->scope, tn, &hi) != 0) {
                bad++;
                continue;
            }
            if (!(lo >= 0) || !(hi > lo) || !(hi < 1e9)) {
                rq_error(s, e->span, "range", "a band is 0 <= from < to (Hz), got from %.6g to %.6g", lo, hi);
                bad++;
                continue;
            }
            int over = 0;
            for (size_t k = 0; k < j && !over; k++) {
                double lo2, hi2;
                const rq_node *e2 = bs->items[k];
                if (rq_eval(s, doc->scope, rq_map_get(e2, "from"), &lo2) != 0 ||
                    rq_eval(s, doc->scope, rq_map_get(e2, "to"), &hi2) != 0)
                    continue;
                if (lo < hi2 && lo2 < hi) {
                    rq_diag_note(s, rq_error(s, e->span, "overlap",
                                             "class %s: the band %.6g-%.6g Hz overlaps the band %.6g-%.6g Hz", cname,
                                             lo, hi, lo2, hi2),
                                 "bands are [from, to): one may start where another ends");
                    over = 1;
                }
            }
            if (over) {
                bad++;
                continue;
            }
            if (entry_limits(s, doc->scope, e, unit, lim) != 0) {
                bad++;
                continue;
            }
            if (!st) continue;
            for (size_t h = 0; h < st->nh; h++) {
                double f = st->h[h].f_hz;
                if (!(f >= lo && f < hi)) continue;
                double *L = cr->limit + 3 * (h + st->nh * (size_t)ci);
                if (L[0] || L[1] || L[2]) continue; /* an order limit applies */
                for (int a = 0; a < 3; a++) L[a] = lim[a];
            }
        }
        if (cr) cr->has_class[ci] = 1;
    }
    return bad ? -1 : 0;
}

int rq_criteria_load(rq_session *s, rq_rt_study *st, const rq_doc *sd)
{
    const rq_node *cn = rq_map_get(sd->root, "criteria");
    if (!cn) return 0;
    double f_rev = 0, blades = 1;
    const rq_node *rot = rq_map_get(sd->root, "rotor");
    if (rot) {
        const rq_node *fn = rq_map_get(rot, "frequency"), *bn = rq_map_get(rot, "blades");
        if (rq_eval(s, sd->scope, fn, &f_rev) != 0) return -1;
        if (!(f_rev > 0) || !(f_rev < 1e6)) {
            rq_error(s, fn->span, "range", "the rotor frequency (1/rev, Hz) is positive, got %.17g", f_rev);
            return -1;
        }
        if (bn) {
            if (rq_eval(s, sd->scope, bn, &blades) != 0) return -1;
            if (!(blades >= 1) || blades != floor(blades) || blades > 100) {
                rq_error(s, bn->span, "range", "the number of blades is a whole number from 1 to 100, got %.17g",
                         blades);
                return -1;
            }
        }
    }
    rq_doc *doc = rq_doc_load(s, cn->text, "criteria", NULL, NULL, cn->span);
    if (!doc) return -1;
    int rc = criteria_build(s, doc, st, f_rev, blades, cn->span);
    rq_scope_warn_unused(s, doc->scope);
    return rc;
}

int rq_kind_check_criteria(rq_session *s, const rq_doc *doc)
{
    return criteria_build(s, doc, NULL, 0, 1, rq_nospan);
}
