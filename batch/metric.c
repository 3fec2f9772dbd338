/*
 * metric.c — the metrics a batch reports and optimises: "CONF:QUANTITY.AGG"
 * and "CONF:SEAT.QUANTITY" names parsed against a study's configurations
 * and seats, and evaluated on a point's record (docs/batch.md, "Metrics").
 */
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "mem.h"
#include "sweep.h"

/* ---- metrics ----------------------------------------------------------------- */

static long find_name(char *const *names, size_t n, const char *t, size_t len)
{
    for (size_t i = 0; i < n; i++)
        if (strlen(names[i]) == len && !strncmp(names[i], t, len)) return (long)i;
    return -1;
}

int rq_metric_parse(const rq_batch *b, const char *text, rq_metric *m, char *err, size_t errlen)
{
    memset(m, 0, sizeof *m);
    const char *colon = strrchr(text, ':'), *body = text;
    long conf = 0;
    if (colon) {
        conf = find_name(b->conf_name, b->nconf, text, (size_t)(colon - text));
        if (conf < 0) {
            snprintf(err, errlen, "metric '%s': the study has no configuration '%.*s'", text, (int)(colon - text), text);
            return -1;
        }
        body = colon + 1;
    } else if (b->nconf != 1) {
        snprintf(err, errlen, "metric '%s': name the configuration, e.g. '%s:%s'", text, b->conf_name[0], text);
        return -1;
    }
    m->conf = (size_t)conf;
    m->agg = RQ_AGG_NONE;
    const char *dot = strchr(body, '.');
    size_t head = dot ? (size_t)(dot - body) : strlen(body);
    const char *rest = dot ? dot + 1 : "";
    static const char *const seatm[] = {"a_v", "vdv", "vdv_rel"};
    if (!strcmp(body, "pi")) m->kind = RQ_MET_PI;
    else if (!strcmp(body, "rcond")) m->kind = RQ_MET_RCOND;
    else if (!strncmp(body, "overall.", 8)) {
        if (!strcmp(rest, "pi_max")) m->kind = RQ_MET_OV_MAX;
        else if (!strcmp(rest, "pi_min")) m->kind = RQ_MET_OV_MIN;
        else if (!strcmp(rest, "pi_mean")) m->kind = RQ_MET_OV_MEAN;
        else {
            snprintf(err, errlen, "metric '%s': the overall rating gives pi_max, pi_min and pi_mean", text);
            return -1;
        }
        if (!b->overall) {
            snprintf(err, errlen, "metric '%s' needs the overall rating: add evaluate: {overall: true} to the study", text);
            return -1;
        }
    } else if ((head == 3 && !strncmp(body, "acc", 3)) || (head == 4 && !strncmp(body, "disp", 4))) {
        m->kind = head == 3 ? RQ_MET_ACC : RQ_MET_DISP;
        const char *ax = strrchr(rest, '.');
        long seat = ax ? find_name(b->seat_name, b->nseats, rest, (size_t)(ax - rest)) : -1;
        if (!ax || seat < 0 || strlen(ax + 1) != 1 || ax[1] < 'x' || ax[1] > 'z') {
            snprintf(err, errlen, "metric '%s': write %.*s.SEAT.x|y|z with a seat of the seat map", text, (int)head, body);
            return -1;
        }
        m->agg = RQ_AGG_SEAT;
        m->seat = (size_t)seat;
        m->axis = ax[1] - 'x';
    } else {
        int k = 0;
        while (k < 3 && !(strlen(seatm[k]) == head && !strncmp(seatm[k], body, head))) k++;
        if (k == 3 || !dot) {
            snprintf(err, errlen,
                     "unknown metric '%s' (pi, rcond, a_v.*, vdv.*, vdv_rel.* with max, mean, crew_mean, "
                     "passenger_mean or a seat, acc.SEAT.z, disp.SEAT.z, overall.pi_max|pi_min|pi_mean)",
                     text);
            return -1;
        }
        m->kind = k == 0 ? RQ_MET_AV : k == 1 ? RQ_MET_VDV : RQ_MET_VDVREL;
        if (!strcmp(rest, "max")) m->agg = RQ_AGG_MAX;
        else if (!strcmp(rest, "mean")) m->agg = RQ_AGG_MEAN;
        else if (!strcmp(rest, "crew_mean")) m->agg = RQ_AGG_CREW_MEAN;
        else if (!strcmp(rest, "passenger_mean")) m->agg = RQ_AGG_PAX_MEAN;
        else {
            long seat = find_name(b->seat_name, b->nseats, rest, strlen(rest));
            if (seat < 0) {
                snprintf(err, errlen, "metric '%s': no seat '%s' and not max, mean, crew_mean or passenger_mean", text,
                         rest);
                return -1;
            }
            m->agg = RQ_AGG_SEAT;
            m->seat = (size_t)seat;
        }
    }
    size_t len = strlen(b->conf_name[m->conf]) + strlen(body) + 2;
    m->name = rq_malloc(len);
    if (!m->name) {
        snprintf(err, errlen, "out of memory");
        return -1;
    }
    snprintf(m->name, len, "%s:%s", b->conf_name[m->conf], body);
    return 0;
}

/* crew flags are recorded with the seat values: RQ_PT_OCC holds 1 occupied
 * passenger, 2 occupied crew, 0 empty. */
double rq_metric_value(const rq_metric *m, const rq_pt_record *r)
{
    if (!r->ok || m->conf >= r->nconf) return NAN;
    const rq_pt_conf *c = &r->conf[m->conf];
    switch (m->kind) {
    case RQ_MET_PI: return c->pi;
    case RQ_MET_RCOND: return c->rcond;
    case RQ_MET_OV_MAX: return c->has_overall ? c->ov[0] : NAN;
    case RQ_MET_OV_MIN: return c->has_overall ? c->ov[1] : NAN;
    case RQ_MET_OV_MEAN: return c->has_overall ? c->ov[2] : NAN;
    case RQ_MET_ACC: return c->seat[m->seat * RQ_PT_NSEAT + RQ_PT_ACC + (size_t)m->axis];
    case RQ_MET_DISP: return c->seat[m->seat * RQ_PT_NSEAT + RQ_PT_DISP + (size_t)m->axis];
    default: break;
    }
    size_t col = m->kind == RQ_MET_AV ? RQ_PT_AV : m->kind == RQ_MET_VDV ? RQ_PT_VDV : RQ_PT_VDVREL;
    if (m->agg == RQ_AGG_SEAT) return c->seat[m->seat * RQ_PT_NSEAT + col];
    double acc = m->agg == RQ_AGG_MAX ? -INFINITY : 0;
    size_t n = 0;
    for (size_t s = 0; s < r->nseats; s++) {
        double occ = c->seat[s * RQ_PT_NSEAT + RQ_PT_OCC], v = c->seat[s * RQ_PT_NSEAT + col];
        if (occ == 0) continue;
        if (m->agg == RQ_AGG_CREW_MEAN && occ != 2) continue;
        if (m->agg == RQ_AGG_PAX_MEAN && occ != 1) continue;
        if (m->agg == RQ_AGG_MAX) acc = v > acc ? v : acc;
        else acc += v;
        n++;
    }
    if (!n) return NAN;
    return m->agg == RQ_AGG_MAX ? acc : acc / (double)n;
}

