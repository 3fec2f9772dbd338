/*
 * criteria.c — `kind: criteria` (issue 16; docs/criteria.md): vibration
 * limits per station class (crew, passenger, station), per axis, per
 * harmonic order (of 1/rev or of the blade passage N_b/rev) or per
 * frequency band [from, to) Hz (flat, or `constant: velocity`: rising in
 * proportion to frequency from its value at `from`), in g or m/s^2 (peak).
 * A study names one or more (`criteria: FILE` or a list, with `rotor:
 * {frequency, blades}` when the limits are per order); they are resolved
 * here to one limit per class, harmonic and axis of the study
 * (rq_rt_criteria), a harmonic-order limit before a band within a file, the
 * strictest of the files.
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
    double *lim_f = NULL; /* this file's limits; merged into st->crit's at the end */
    int has_f[RQ_CRIT_NCLASS] = {0};
    if (st) {
        const char *dname = doc->name ? doc->name : "criteria";
        if (!st->crit) {
            cr = rq_calloc(1, sizeof *cr);
            if (!cr) return -1;
            st->crit = cr;
            cr->limit = rq_calloc(RQ_CRIT_NCLASS * st->nh * 3 + 1, sizeof *cr->limit);
            cr->name = rq_strdup(dname);
        } else { /* a further file: "first + second" */
            cr = st->crit;
            size_t n = strlen(cr->name) + strlen(dname) + 4;
            char *nm = rq_malloc(n);
            if (nm) snprintf(nm, n, "%s + %s", cr->name, dname);
            rq_free(cr->name);
            cr->name = nm;
        }
        lim_f = rq_calloc(RQ_CRIT_NCLASS * st->nh * 3 + 1, sizeof *lim_f);
        if (!cr->limit || !cr->name || !lim_f) {
            rq_free(lim_f);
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
                rq_free(lim_f);
                return -1;
            }
            double f = order * (bp ? blades : 1) * f_rev;
            for (size_t h = 0; h < st->nh; h++)
                if (fabs(st->h[h].f_hz - f) <= 1e-6 * f)
                    for (int a = 0; a < 3; a++) lim_f[(size_t)a + 3 * (h + st->nh * (size_t)ci)] = lim[a];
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
            /* constant: velocity - the limit given holds at `from` and rises
             * with frequency above it, L(f) = L f / from (a constant peak
             * velocity L / (2 pi from)) */
            const rq_node *cn = rq_map_get(e, "constant");
            int vel = cn && !strcmp(cn->text, "velocity");
            if (vel && !(lo > 0)) {
                rq_error(s, fn->span, "range", "a constant-velocity band starts above 0 Hz (its limit holds at 'from')");
                bad++;
                continue;
            }
            if (!st) continue;
            for (size_t h = 0; h < st->nh; h++) {
                double f = st->h[h].f_hz;
                if (!(f >= lo && f < hi)) continue;
                double *L = lim_f + 3 * (h + st->nh * (size_t)ci);
                if (L[0] || L[1] || L[2]) continue; /* an order limit applies */
                for (int a = 0; a < 3; a++) L[a] = vel ? lim[a] * (f / lo) : lim[a];
            }
        }
        has_f[ci] = 1;
    }
    if (cr) {
        /* several files: the strictest limit of each class, harmonic and axis */
        for (size_t i = 0; i < RQ_CRIT_NCLASS * st->nh * 3; i++)
            if (lim_f[i] > 0) cr->limit[i] = cr->limit[i] > 0 ? fmin(cr->limit[i], lim_f[i]) : lim_f[i];
        for (int c = 0; c < RQ_CRIT_NCLASS; c++) cr->has_class[c] |= has_f[c];
        rq_free(lim_f);
    }
    return bad ? -1 : 0;
}

/* The classes of the points of st: 1 for each the study has (crew,
 * passenger seats, stations). */
static void classes_present(const rq_rt_study *st, int have[RQ_CRIT_NCLASS])
{
    for (int c = 0; c < RQ_CRIT_NCLASS; c++) have[c] = 0;
    for (size_t i = 0; i < st->nseats; i++) have[st->seat[i].crew ? RQ_CRIT_CREW : RQ_CRIT_PASSENGER] = 1;
    if (st->nstations) have[RQ_CRIT_STATION] = 1;
}

/* Every class the criteria of file doc give must have a point in the
 * study (a class without one is a warning); none at all is an error:
 * nothing would be rated. */
static int check_classes(rq_session *s, const rq_doc *doc, const rq_rt_study *st, rq_span at)
{
    const rq_node *cls = rq_map_get(doc->root, "classes");
    int have[RQ_CRIT_NCLASS], used = 0;
    classes_present(st, have);
    const char *cands[RQ_CRIT_NCLASS];
    size_t nc = 0;
    for (int c = 0; c < RQ_CRIT_NCLASS; c++)
        if (have[c]) cands[nc++] = rq_criteria_class_name(c);
    for (size_t i = 0; i < cls->n; i++) {
        int ci = 0;
        while (ci < RQ_CRIT_NCLASS && strcmp(rq_criteria_class_name(ci), cls->pairs[i].key->text) != 0) ci++;
        if (ci < RQ_CRIT_NCLASS && have[ci]) used = 1;
    }
    if (used) {
        for (size_t i = 0; i < cls->n; i++) {
            int ci = 0;
            while (ci < RQ_CRIT_NCLASS && strcmp(rq_criteria_class_name(ci), cls->pairs[i].key->text) != 0) ci++;
            if (ci < RQ_CRIT_NCLASS && !have[ci])
                rq_warning(s, cls->pairs[i].key->span, "criteria-class",
                           "class %s: the study has no %s, so these limits rate nothing", cls->pairs[i].key->text,
                           ci == RQ_CRIT_STATION ? "stations" : ci == RQ_CRIT_CREW ? "crew seat" : "passenger seat");
        }
        return 0;
    }
    for (size_t i = 0; i < cls->n; i++) {
        rq_diag *d = rq_error(s, cls->pairs[i].key->span, "criteria-class",
                              "class %s: no seat or station of the study has it, and no other class of the criteria "
                              "applies", cls->pairs[i].key->text);
        rq_diag_suggest(s, d, cls->pairs[i].key->text, cands, nc);
        rq_diag_context(s, d, at, "the study names the criteria here");
    }
    return -1;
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
    /* one file or a list: the strictest limit of all applies */
    size_t nf = cn->type == RQ_SEQ ? cn->n : 1;
    int rc = 0;
    for (size_t i = 0; i < nf; i++) {
        const rq_node *fnode = cn->type == RQ_SEQ ? cn->items[i] : cn;
        rq_doc *doc = rq_doc_load(s, fnode->text, "criteria", NULL, NULL, fnode->span);
        if (!doc) {
            rc = -1;
            continue;
        }
        if (criteria_build(s, doc, st, f_rev, blades, fnode->span) != 0 ||
            check_classes(s, doc, st, fnode->span) != 0)
            rc = -1;
        rq_scope_warn_unused(s, doc->scope);
    }
    return rc;
}

int rq_kind_check_criteria(rq_session *s, const rq_doc *doc)
{
    return criteria_build(s, doc, NULL, 0, 1, rq_nospan);
}
